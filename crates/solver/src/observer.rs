//! Observers: whoever wants each sample of a running simulation (trajectory writer,
//! classifier, progress bar, checkpointer) implements [`Observer`]. Returning `Ok(false)` stops
//! the run cleanly; the simulation does not know who asked.

use crate::measure::Sample;
use crate::state::State;

/// Error an observer may raise (an I/O failure, typically); the run stops with it.
pub type ObserverError = Box<dyn std::error::Error + Send + Sync>;

/// Receives every sample of a run.
pub trait Observer {
    /// Called at t = 0 and every `output.every` steps, and at the last step.
    /// `state` is the full solver state (for checkpoints). `Ok(false)` stops the run.
    fn observe(&mut self, sample: &Sample, state: &State) -> Result<bool, ObserverError>;

    /// Why this observer stopped the run, if it did (recorded in the outcome).
    fn stop_reason(&self) -> Option<String> {
        None
    }
}

impl<F: FnMut(&Sample, &State) -> Result<bool, ObserverError>> Observer for F {
    fn observe(&mut self, sample: &Sample, state: &State) -> Result<bool, ObserverError> {
        self(sample, state)
    }
}

/// Several observers in order; the first to say stop stops the run (the rest still see that
/// sample, so a writer never misses the last row).
pub struct Fanout<'a>(pub Vec<&'a mut dyn Observer>);

impl Observer for Fanout<'_> {
    fn observe(&mut self, sample: &Sample, state: &State) -> Result<bool, ObserverError> {
        let mut go_on = true;
        for o in self.0.iter_mut() {
            go_on &= o.observe(sample, state)?;
        }
        Ok(go_on)
    }

    fn stop_reason(&self) -> Option<String> {
        self.0.iter().find_map(|o| o.stop_reason())
    }
}
