//! A run from a scene: initial shape, one time step with its failure checks; the time loop
//! that steps to the duration and hands samples to observers is [`Simulation::run`].
//!
//! The pipeline per step: frozen geometry X* → v∞(X*) → assemble and solve
//! ([`crate::stepping::stepper`]) → new nodes → checks (finite, area and length errors) → measures
//! ([`crate::measure`]) → every `output.every` steps a sample to the observer.

use crate::curve::geometry::Geometry;
use crate::curve::shape;
use crate::flows::Flow;
use crate::measure::{self, Angles, Monitor, Sample};
use crate::scene::params::Numerics;
use crate::scene::{Scene, SceneError};
use crate::state::State;
use crate::stepping::stepper::Stepper;

mod failure;
mod run_loop;
mod step;

pub use failure::Failure;
pub(crate) use step::imposed_velocity;
pub use step::{Prediction, Star, Verdict};

pub use run_loop::{Outcome, Status};

/// One vesicle in one imposed flow.
pub struct Simulation {
    scene: Scene,
    flow: Flow,
    numerics: Numerics,
    stepper: Stepper,
    state: State,
    /// The time the run ends at: the scene's duration, or later for a continuation
    /// ([`Simulation::run_until`]).
    end: f64,
    /// ⌈end/Δt⌉.
    total_steps: u64,
    /// Geometry of the current nodes, kept from the end of the last step: it is the frozen
    /// geometry X* of the next first-order step. Derived, so not part of [`State`].
    geometry: Option<Geometry>,
}

impl Simulation {
    /// Validates the scene and builds the initial state. Cost: operators O(N²) memory.
    pub fn new(scene: &Scene) -> Result<Self, SceneError> {
        scene.validate()?;
        let v = &scene.vesicle;
        let n = scene.resolution.points;
        let (x, y) = shape::ellipse(
            v.reduced_area,
            (v.center[0], v.center[1]),
            v.angle_deg.to_radians(),
            n,
        );
        let sim = Self::assemble(scene, None, x, y);
        Ok(sim)
    }

    /// Continues from a saved state (a checkpoint of the same scene).
    pub fn resume(scene: &Scene, state: State) -> Result<Self, SceneError> {
        scene.validate()?;
        if state.x.len() != scene.resolution.points || state.y.len() != state.x.len() {
            return Err(SceneError {
                field: "checkpoint".into(),
                message: format!(
                    "has {} nodes, scene has {}",
                    state.x.len(),
                    scene.resolution.points
                ),
            });
        }
        let (x, y) = (state.x.clone(), state.y.clone());
        Ok(Self::assemble(scene, Some(state), x, y))
    }

    fn assemble(scene: &Scene, state: Option<State>, x: Vec<f64>, y: Vec<f64>) -> Self {
        let numerics = Numerics::from_scene(scene);
        let start = (scene.vesicle.center[0], scene.vesicle.center[1]);
        let flow = Flow::new(&scene.flow, scene.capillary_or_zero(), start);
        let stepper = Stepper::with_antialias(
            numerics.points,
            scene.viscosity_ratio,
            scene.resolution.anti_alias,
        );
        let state = state.unwrap_or_else(|| {
            let g = Geometry::new(&x, &y, stepper.spectral());
            State {
                step: 0,
                t: 0.0,
                area0: g.area(),
                length0: g.length(),
                x,
                y,
                previous: None,
                previous2: None,
                dt_before_last: 0.0,
                tension: Vec::new(),
                monitor: Monitor::default(),
                max_area_error: 0.0,
                max_length_error: 0.0,
                corrections_refused: 0,
                redistributions: 0,
                last_redistribution: 0,
                last_dt: 0.0,
                next_dt: 0.0,
                rejected_steps: 0,
                spatial_error_rate: 0.0,
                uncontrolled_steps: 0,
                steps_at_min_dt: 0,
                anchor: None,
                krylov_iterations: 0,
                direct_solves: 0,
            }
        });
        let total_steps = steps_to(scene.duration, numerics.dt);
        Self {
            scene: scene.clone(),
            flow,
            numerics,
            stepper,
            state,
            end: scene.duration,
            total_steps,
            geometry: None,
        }
    }

    /// The scene as run.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The imposed flow with its strength fixed.
    pub fn flow(&self) -> &Flow {
        &self.flow
    }

    /// The numerical parameters.
    pub fn numerics(&self) -> &Numerics {
        &self.numerics
    }

    /// The current state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Steps the run's end takes at the fixed step: ⌈end/Δt⌉ (with adaptive stepping, the
    /// count at the largest step: a lower bound).
    pub fn total_steps(&self) -> u64 {
        self.total_steps
    }

    /// The time the run ends at (the scene's duration unless [`Simulation::run_until`] moved it).
    pub fn end(&self) -> f64 {
        self.end
    }

    /// Moves the run's end to `end` ≥ the scene's duration: the continuation of a run that
    /// reached its duration undecided (a sweep's extension). Everything else stays as the
    /// scene says, the adaptive controller's error budget included: ε per scene duration, so
    /// the continuation steps at the rate the run did (a budget spread over `end` would step
    /// it more finely than its own first part). A run continued from its duration's state is
    /// therefore the run that would have gone on, except that its step at the duration was cut
    /// to land there. Cost O(1).
    pub fn run_until(&mut self, end: f64) {
        self.end = end.max(self.scene.duration);
        self.total_steps = steps_to(self.end, self.numerics.dt);
    }

    /// Whether the run has reached its end.
    pub fn finished(&self) -> bool {
        match self.numerics.adaptive {
            None => self.state.step >= self.total_steps,
            // The last adaptive step is cut to end exactly at the end.
            Some(_) => self.state.t >= self.end,
        }
    }

    /// The size of the next step (time units): the fixed step, or the controller's, cut to end
    /// exactly at the duration.
    pub(crate) fn next_dt(&self) -> f64 {
        match &self.numerics.adaptive {
            None => self.numerics.dt,
            Some(c) => {
                let dt = if self.state.next_dt > 0.0 {
                    self.state.next_dt
                } else {
                    c.initial_dt()
                };
                let dt = dt.min(self.end - self.state.t);
                match self.next_output_time() {
                    // Land on the next output time; two equal steps where one would leave a
                    // sliver, so that the step ratio of variable-step SBDF2 stays within
                    // [1/2, 2] (its zero-stability needs ω < 1 + √2).
                    Some(next) => {
                        let r = next - self.state.t;
                        if r <= dt {
                            r
                        } else if r <= 2.0 * dt {
                            0.5 * r
                        } else {
                            dt
                        }
                    }
                    None => dt,
                }
            }
        }
    }

    /// Adaptive stepping with `output.interval`: the first multiple of it after t.
    fn next_output_time(&self) -> Option<f64> {
        let i = self.numerics.output_interval?;
        Some(((self.state.t / i + 1e-9).floor() + 1.0) * i)
    }

    /// Whether the current step is one whose sample goes to the observers.
    pub(crate) fn at_output(&self) -> bool {
        if self.finished() {
            return true;
        }
        match self.numerics.output_interval {
            Some(i) => {
                let k = (self.state.t / i).round();
                k >= 1.0 && (self.state.t - k * i).abs() <= 1e-9 * i
            }
            None => self.state.step % self.numerics.output_every as u64 == 0,
        }
    }

    /// Whether the model contains a double-layer operator (only for λ ≠ 1).
    pub fn has_double_layer(&self) -> bool {
        self.stepper.has_double_layer()
    }

    /// θ and α of the current geometry; `advance` moves the unwrapping on (once per step),
    /// otherwise the angles are measured against it without changing it.
    pub(crate) fn angles(&mut self, geom: &Geometry, advance: bool) -> Angles {
        let centre = geom.centroid();
        // Node 0 is the material marker (see [`crate::curve::redistribute`]).
        let marker = (geom.x[0], geom.y[0]);
        let threshold = self.numerics.frame_threshold;
        if advance {
            self.state
                .monitor
                .update(geom, marker, centre, &self.flow, threshold)
        } else {
            self.state
                .monitor
                .clone()
                .update(geom, marker, centre, &self.flow, threshold)
        }
    }

    /// The sample observers receive, from the geometry and its angles.
    pub(crate) fn sample(&self, geom: &Geometry, angles: Angles) -> Sample {
        let dt = if self.state.last_dt > 0.0 {
            self.state.last_dt
        } else {
            self.next_dt()
        };
        measure::sample(
            self.state.step,
            self.state.t,
            dt,
            geom,
            angles,
            &self.flow,
            self.state.area0,
            self.state.length0,
            &self.state.tension,
        )
    }
}

/// ⌈t/Δt⌉ steps, at least 1 (a sliver of 10⁻⁹ steps is round-off, not a step).
fn steps_to(t: f64, dt: f64) -> u64 {
    ((t / dt) - 1e-9).ceil().max(1.0) as u64
}

/// What the many-vesicle step ([`crate::suspension`]) needs of each vesicle's simulation
/// beyond its public stages.
impl Simulation {
    /// The frozen geometry X* of `p`.
    pub(crate) fn star_of<'a>(&'a self, p: &'a Prediction) -> &'a Geometry {
        match &p.star {
            Star::Current => self.geometry.as_ref().expect("predict caches it"),
            Star::Extrapolated(g) => g,
        }
    }

    /// The FFT plans of this resolution.
    pub(crate) fn spectral(&self) -> &crate::curve::spectral::Spectral {
        self.stepper.spectral()
    }

    /// The implicit step's workspace.
    pub(crate) fn stepper_mut(&mut self) -> &mut Stepper {
        &mut self.stepper
    }

    /// Keeps `geom` as the geometry of the current nodes (the next first-order X*).
    pub(crate) fn keep_geometry(&mut self, geom: Geometry) {
        self.geometry = Some(geom);
    }
}
