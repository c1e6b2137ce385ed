//! The time loop of a [`Simulation`]: steps to the scene's duration, hands samples to the
//! observer, and says how the run ended ([`Outcome`], [`Status`]).

use super::{Failure, Simulation};
use crate::curve::geometry::Geometry;
use crate::measure::Sample;
use crate::observer::Observer;

/// How a run ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// Reached the scene's duration.
    Completed,
    /// An observer stopped it (e.g. the classifier: the answer is settled).
    Stopped(String),
    /// Blew up, or an observer failed: the reason says how, with its numbers. Samples up to
    /// the failure were delivered.
    Failed(Failure),
}

/// The end of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// How it ended.
    pub status: Status,
    /// Steps taken in total (including before a resume).
    pub steps: u64,
    /// Final time, flow units.
    pub t: f64,
    /// Steps taken in this call of [`Simulation::run`].
    pub steps_this_run: u64,
}

impl Simulation {
    /// Runs to the scene's duration, or until an observer stops it, or until it fails.
    /// Samples go to `observer` at t = 0 (fresh runs only), every `output.every` steps and at
    /// the last step. A failure delivers the failing step's sample first, so outputs keep it.
    pub fn run(&mut self, observer: &mut dyn Observer) -> Outcome {
        let start_step = self.state.step;
        let status = self.run_to_end(observer);
        Outcome {
            status,
            steps: self.state.step,
            t: self.state.t,
            steps_this_run: self.state.step - start_step,
        }
    }

    /// The start sample of a fresh run, then one [`Self::advance`] after another until the
    /// duration is reached or a step says how the run ended.
    fn run_to_end(&mut self, observer: &mut dyn Observer) -> Status {
        if self.state.step == 0 {
            if let Some(end) = self.deliver_start(observer) {
                return end;
            }
        }
        while !self.finished() {
            if let Some(end) = self.advance(observer) {
                return end;
            }
        }
        Status::Completed
    }

    /// Measures the start shape, keeps its geometry for the first step and delivers its
    /// sample; the status if the observer stopped or failed on it.
    fn deliver_start(&mut self, observer: &mut dyn Observer) -> Option<Status> {
        let geom = Geometry::new(&self.state.x, &self.state.y, self.stepper.spectral());
        let angles = self.angles(&geom, true);
        let s = self.sample(&geom, angles);
        self.geometry = Some(geom);
        match self.deliver(observer, &s) {
            Ok(true) => None,
            Ok(false) => Some(stopped(observer)),
            Err(e) => Some(Status::Failed(e)),
        }
    }

    /// One step: takes it, checks the new shape for self-intersection at an output, delivers
    /// the sample when it is due (an output, or a failure whose sample was not yet
    /// delivered) and keeps the geometry for the next step; the status if the run ended.
    fn advance(&mut self, observer: &mut dyn Observer) -> Option<Status> {
        let before = self.state.step;
        let result = self.step();
        // A non-finite solution leaves the state at the previous step, whose sample may
        // already have been delivered.
        let advanced = self.state.step > before;
        let (geom, mut failure) = match result {
            Ok(g) => (g, None),
            Err(e) => (self.failed_geometry(advanced), Some(e)),
        };
        let angles = self.angles(&geom, failure.is_none());
        let at_output = self.at_output();
        if failure.is_none() && at_output && geom.self_intersects() {
            failure = Some(Failure::SelfIntersection { t: self.state.t });
        }
        let deliver_now = if advanced {
            at_output || failure.is_some()
        } else {
            failure.is_some() && !at_output
        };
        if deliver_now {
            let s = self.sample(&geom, angles);
            match self.deliver(observer, &s) {
                Ok(true) => {}
                Ok(false) if failure.is_none() => return Some(stopped(observer)),
                Ok(false) => {}
                Err(e) => return Some(Status::Failed(e)),
            }
        }
        if let Some(reason) = failure {
            return Some(Status::Failed(reason));
        }
        self.geometry = Some(geom);
        None
    }

    /// The geometry of the state a failed step left: the kept one if the state did not
    /// advance, else measured afresh.
    fn failed_geometry(&mut self, advanced: bool) -> Geometry {
        match self.geometry.take() {
            Some(g) if !advanced => g,
            _ => Geometry::new(&self.state.x, &self.state.y, self.stepper.spectral()),
        }
    }

    /// Hands `sample` to the observer: whether to go on, or its error as a failure.
    fn deliver(&self, observer: &mut dyn Observer, sample: &Sample) -> Result<bool, Failure> {
        observer
            .observe(sample, &self.state)
            .map_err(|e| Failure::Observer(e.to_string()))
    }
}

/// The status of a run the observer stopped, with its reason.
fn stopped(observer: &dyn Observer) -> Status {
    Status::Stopped(
        observer
            .stop_reason()
            .unwrap_or_else(|| "stopped by observer".into()),
    )
}
