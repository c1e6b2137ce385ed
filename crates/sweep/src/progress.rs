//! A one-line progress bar for a single run, on a terminal only: nothing is printed when stderr
//! is not a terminal (logs and CI stay quiet).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use vesphase_solver::{Observer, ObserverError, Sample, State};

/// Observer that moves a bar in simulated time.
pub struct RunProgress {
    bar: Option<ProgressBar>,
}

impl RunProgress {
    /// A bar up to `duration` (flow time units) if stderr is a terminal, otherwise nothing.
    pub fn new(duration: f64) -> Self {
        if !std::io::stderr().is_terminal() {
            return Self { bar: None };
        }
        let bar = ProgressBar::with_draw_target(
            Some((duration * 1000.0).ceil() as u64),
            ProgressDrawTarget::stderr(),
        );
        bar.set_style(
            ProgressStyle::with_template("{spinner} t = {msg} [{bar:40}] {percent}% ETA {eta}")
                .unwrap()
                .progress_chars("=> "),
        );
        Self { bar: Some(bar) }
    }

    /// Clears the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

impl Observer for RunProgress {
    fn observe(&mut self, sample: &Sample, _: &State) -> Result<bool, ObserverError> {
        if let Some(b) = &self.bar {
            b.set_position((sample.t * 1000.0) as u64);
            b.set_message(format!("{:.2}", sample.t));
        }
        Ok(true)
    }
}
