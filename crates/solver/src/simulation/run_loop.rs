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
        let finish = |sim: &Self, status: Status| Outcome {
            status,
            steps: sim.state.step,
            t: sim.state.t,
            steps_this_run: sim.state.step - start_step,
        };
        let deliver =
            |sim: &Self, observer: &mut dyn Observer, sample: &Sample| -> Result<bool, Failure> {
                observer
                    .observe(sample, &sim.state)
                    .map_err(|e| Failure::Observer(e.to_string()))
            };
        if self.state.step == 0 {
            let geom = Geometry::new(&self.state.x, &self.state.y, self.stepper.spectral());
            let angles = self.angles(&geom, true);
            let s = self.sample(&geom, angles);
            self.geometry = Some(geom);
            match deliver(self, observer, &s) {
                Ok(true) => {}
                Ok(false) => {
                    return finish(
                        self,
                        Status::Stopped(
                            observer
                                .stop_reason()
                                .unwrap_or_else(|| "stopped by observer".into()),
                        ),
                    );
                }
                Err(e) => return finish(self, Status::Failed(e)),
            }
        }
        while !self.finished() {
            let before = self.state.step;
            let result = self.step();
            // A non-finite solution leaves the state at the previous step, whose sample may
            // already have been delivered.
            let advanced = self.state.step > before;
            let (geom, mut failure) = match result {
                Ok(g) => (g, None),
                Err(e) => {
                    let g = match self.geometry.take() {
                        Some(g) if !advanced => g,
                        _ => Geometry::new(&self.state.x, &self.state.y, self.stepper.spectral()),
                    };
                    (g, Some(e))
                }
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
                match deliver(self, observer, &s) {
                    Ok(true) => {}
                    Ok(false) if failure.is_none() => {
                        return finish(
                            self,
                            Status::Stopped(
                                observer
                                    .stop_reason()
                                    .unwrap_or_else(|| "stopped by observer".into()),
                            ),
                        );
                    }
                    Ok(false) => {}
                    Err(e) => return finish(self, Status::Failed(e)),
                }
            }
            if let Some(reason) = failure {
                return finish(self, Status::Failed(reason));
            }
            self.geometry = Some(geom);
        }
        finish(self, Status::Completed)
    }
}
