//! A progress display for one run, made by whoever shows it (the command line draws a bar):
//! the run module and the studies ask for one without knowing how it is drawn.

use vesphase_solver::Observer;

/// A display fed by a run's samples and cleared when the run returns.
pub trait RunProgress {
    /// The observer the run feeds.
    fn observer(&mut self) -> &mut dyn Observer;
    /// Clears the display.
    fn finish(&self);
}

/// Makes the display of a run of `duration` time units.
pub type ProgressFactory = fn(duration: f64) -> Box<dyn RunProgress>;

/// No display at all.
pub struct NoProgress;

impl RunProgress for NoProgress {
    fn observer(&mut self) -> &mut dyn Observer {
        self
    }
    fn finish(&self) {}
}

impl Observer for NoProgress {
    fn observe(
        &mut self,
        _: &vesphase_solver::Sample,
        _: &vesphase_solver::State,
    ) -> Result<bool, vesphase_solver::ObserverError> {
        Ok(true)
    }
}

/// A [`ProgressFactory`] of [`NoProgress`].
pub fn no_progress(_: f64) -> Box<dyn RunProgress> {
    Box::new(NoProgress)
}
