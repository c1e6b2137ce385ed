//! Ctrl-C (SIGINT, SIGTERM): running points stop at their next sample, checkpoint and leave no
//! summary, so the next launch resumes them. One flag per process, set by the handler.

use std::sync::atomic::{AtomicBool, Ordering};
use vesphase_solver::{Observer, ObserverError, Sample, State};

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Whether Ctrl-C (SIGINT/SIGTERM) was received: running points stop at their next sample,
/// write a checkpoint and leave no summary, so the next launch resumes them.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// Installs the Ctrl-C handler (once per process).
pub fn install_interrupt_handler() {
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed));
}

/// Stops the run at the next sample after Ctrl-C.
pub(crate) struct InterruptObserver;

impl Observer for InterruptObserver {
    fn observe(&mut self, _: &Sample, _: &State) -> Result<bool, ObserverError> {
        Ok(!interrupted())
    }
    fn stop_reason(&self) -> Option<String> {
        interrupted().then(|| "interrupted".to_string())
    }
}
