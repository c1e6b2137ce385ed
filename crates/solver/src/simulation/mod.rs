//! A run from a scene: initial shape, one time step with its failure checks; the time loop
//! that steps to the duration and hands samples to observers is [`Simulation::run`].
//!
//! The pipeline per step: frozen geometry X* → v∞(X*) → assemble and solve
//! ([`crate::stepping::stepper`]) → new nodes → checks (finite, area and length errors) → measures
//! ([`crate::measure`]) → every `output.every` steps a sample to the observer.

use crate::curve::correction;
use crate::curve::filter;
use crate::curve::geometry::Geometry;
use crate::curve::redistribute;
use crate::curve::shape;
use crate::flows::Flow;
use crate::measure::{self, Angles, Monitor, Sample};
use crate::scene::params::Numerics;
use crate::scene::resolution::LinearSolver;
use crate::scene::{Scene, SceneError};
use crate::state::State;
use crate::stepping::adaptive;
use crate::stepping::stepper::{Anchor, StepSolution, Stepper};

mod run_loop;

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
    fn next_dt(&self) -> f64 {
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
    fn at_output(&self) -> bool {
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
    fn angles(&mut self, geom: &Geometry, advance: bool) -> Angles {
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
    fn sample(&self, geom: &Geometry, angles: Angles) -> Sample {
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

    /// Takes one time step (with adaptive stepping: one accepted step, after as many rejected
    /// attempts as the tolerance needs). Returns the new geometry, or the reason the run
    /// failed. Cost per attempt: one assembly and one dense LU of size 3N (see [`Stepper`]).
    pub fn step(&mut self) -> Result<Geometry, String> {
        let n = self.numerics.points;
        // The last rejected attempt of this step (Δt, error, order), to judge its retry by.
        let mut rejected: Option<(f64, f64, u8)> = None;
        // The solution, its step size and (adaptive stepping) the geometry of its raw nodes.
        let (sol, dt, raw) = loop {
            let dt = self.next_dt();
            let second = self.numerics.order == 2 && self.state.previous.is_some();
            let star_owned;
            let (star, hist, beta) = if second {
                let (px, py) = self.state.previous.as_ref().unwrap();
                // Variable-step SBDF2 with ω = Δt_n/Δt_{n−1}:
                // ((1+2ω)/(1+ω)) X^{n+1} − (1+ω) X^n + (ω²/(1+ω)) X^{n−1} = Δt_n F(X*),
                // X* = (1+ω) X^n − ω X^{n−1}. ω = 1 is the constant-step scheme.
                let omega = if self.state.last_dt > 0.0 {
                    dt / self.state.last_dt
                } else {
                    1.0
                };
                let (star, hist, a0) = if omega == 1.0 {
                    let sx: Vec<f64> = (0..n).map(|j| 2.0 * self.state.x[j] - px[j]).collect();
                    let sy: Vec<f64> = (0..n).map(|j| 2.0 * self.state.y[j] - py[j]).collect();
                    let hist: Vec<f64> = (0..n)
                        .map(|j| (4.0 * self.state.x[j] - px[j]) / 3.0)
                        .chain((0..n).map(|j| (4.0 * self.state.y[j] - py[j]) / 3.0))
                        .collect();
                    ((sx, sy), hist, 1.5)
                } else {
                    let a0 = (1.0 + 2.0 * omega) / (1.0 + omega);
                    let (c1, c2) = ((1.0 + omega) / a0, omega * omega / (1.0 + omega) / a0);
                    let sx: Vec<f64> = (0..n)
                        .map(|j| (1.0 + omega) * self.state.x[j] - omega * px[j])
                        .collect();
                    let sy: Vec<f64> = (0..n)
                        .map(|j| (1.0 + omega) * self.state.y[j] - omega * py[j])
                        .collect();
                    let hist: Vec<f64> = (0..n)
                        .map(|j| c1 * self.state.x[j] - c2 * px[j])
                        .chain((0..n).map(|j| c1 * self.state.y[j] - c2 * py[j]))
                        .collect();
                    ((sx, sy), hist, a0)
                };
                star_owned = Geometry::new(&star.0, &star.1, self.stepper.spectral());
                (&star_owned, hist, a0 / (dt * self.flow.time_unit()))
            } else {
                let hist: Vec<f64> = self.state.x.iter().chain(&self.state.y).copied().collect();
                if self.geometry.is_none() {
                    self.geometry = Some(Geometry::new(
                        &self.state.x,
                        &self.state.y,
                        self.stepper.spectral(),
                    ));
                }
                // The geometry of the current nodes stays cached: a retry or a failure
                // reuses it.
                let star = self.geometry.as_ref().unwrap();
                (star, hist, 1.0 / (dt * self.flow.time_unit()))
            };
            let mut vinf = vec![0.0; 2 * n];
            for j in 0..n {
                let (vx, vy) = self.flow.velocity(star.x[j], star.y[j]);
                vinf[j] = vx;
                vinf[n + j] = vy;
            }
            let sol = solve_linear(
                &mut self.stepper,
                &mut self.state,
                self.scene.resolution.linear_solver,
                (star, &hist, &vinf, beta),
            );
            if !sol
                .position
                .iter()
                .chain(&sol.tension)
                .all(|v| v.is_finite())
            {
                return Err(format!(
                    "non-finite solution at step {}",
                    self.state.step + 1
                ));
            }
            let Some(controller) = self.numerics.adaptive else {
                break (sol, dt, None);
            };
            // The step's error: its change of area and length, before any correction.
            // The cached geometry, where there is one, is that of the current nodes.
            let (a_now, l_now) = match self.geometry.as_ref() {
                Some(g) => (g.area(), g.length()),
                None => {
                    let g = Geometry::new(&self.state.x, &self.state.y, self.stepper.spectral());
                    (g.area(), g.length())
                }
            };
            let raw = Geometry::new(
                &sol.position[..n],
                &sol.position[n..],
                self.stepper.spectral(),
            );
            let error = ((raw.area() - a_now).abs() / self.state.area0)
                .max((raw.length() - l_now).abs() / self.state.length0);
            let order = if second { 2 } else { 1 };
            let decision = controller.judge(dt, order, error);
            self.state.next_dt = decision.next_dt;
            if decision.accept {
                self.state.steps_at_min_dt = 0;
                break (sol, dt, Some(raw));
            }
            // A retry whose error did not fall like a truncation error: no smaller step helps
            // (see `adaptive`); take it, and try the rejected size again next.
            if let Some((dt1, e1, _)) = rejected.filter(|r| r.2 == order) {
                if let Some(rate) = adaptive::uncontrolled(dt1, e1, dt, error) {
                    if let Some(rate) = rate {
                        self.state.spatial_error_rate = rate;
                    }
                    self.state.uncontrolled_steps += 1;
                    self.state.next_dt = dt1;
                    break (sol, dt, Some(raw));
                }
            }
            if decision.give_up {
                // At the smallest step: take it (a stiff start can need a few), but a run
                // held there is stalled, not resolved.
                self.state.uncontrolled_steps += 1;
                self.state.steps_at_min_dt += 1;
                if self.state.steps_at_min_dt > MAX_STEPS_AT_MIN_DT {
                    return Err(format!(
                        "adaptive step: tolerance {:e} not reachable at N = {n}: {MAX_STEPS_AT_MIN_DT} steps in a row at the smallest step {dt:.2e} still changed area/length by {error:.2e}; raise resolution.tolerance or resolution.points",
                        controller.tolerance
                    ));
                }
                break (sol, dt, Some(raw));
            }
            self.state.rejected_steps += 1;
            rejected = Some((dt, error, order));
        };
        if self.numerics.adaptive.is_some() && self.state.step >= STALL_FACTOR * self.total_steps {
            return Err(format!(
                "adaptive step: stalled: {} steps, {STALL_FACTOR} times as many as the largest step needs for the whole duration, at t = {:.4}; raise resolution.tolerance or resolution.points",
                self.state.step, self.state.t
            ));
        }

        let (mut nx, mut ny) = (sol.position[..n].to_vec(), sol.position[n..].to_vec());
        let (mut old_x, mut old_y, mut tension) = (
            std::mem::take(&mut self.state.x),
            std::mem::take(&mut self.state.y),
            sol.tension,
        );
        let due =
            self.state.step >= self.state.last_redistribution + self.numerics.redistribute_interval;
        let density = self.numerics.redistribute_density;
        // After the step (and a redistribution): the shape filter, then the correction, which
        // restores what the filter changes of A and L (`filter` module docs).
        let (a0, l0) = (self.state.area0, self.state.length0);
        let (sp, numerics) = (self.stepper.spectral(), &self.numerics);
        let finish = |x: Vec<f64>, y: Vec<f64>| -> (Vec<f64>, Vec<f64>, bool) {
            let (x, y) = if numerics.shape_filter {
                (filter::smooth(&x, dt, sp), filter::smooth(&y, dt, sp))
            } else {
                (x, y)
            };
            if !numerics.area_length_correction {
                return (x, y, true);
            }
            match correction::restore_area_and_length(&x, &y, sp, a0, l0) {
                Some((cx, cy, _)) => (cx, cy, true),
                None => (x, y, false),
            }
        };
        let mut finished = None;
        if self.numerics.redistribute
            && due
            && density.spacing_ratio(&raw.unwrap_or_else(|| Geometry::new(&nx, &ny, sp)))
                > self.numerics.redistribute_ratio
        {
            // The new nodes define the new parameter; the previous step (for SBDF2) and the
            // tension are carried to it so every nodal history stays consistent. A
            // redistribution must not change the curve: where its cut removes a fold the nodes
            // resolve (Ca = 80, λ = 7.2, N = 48: a 0.8 % length change the correction cannot
            // restore, after which every correction was refused and the run stalled), it is
            // redone without the cut, and where even that cannot be corrected the nodes are
            // left where they are.
            let cuts: &[bool] = if self.numerics.redistribute_filter {
                &[true, false]
            } else {
                &[false]
            };
            for &cut in cuts {
                let r = redistribute::redistribute(
                    &nx,
                    &ny,
                    &[&old_x, &old_y, &tension],
                    sp,
                    density,
                    cut,
                );
                let (x, y, corrected) = finish(r.x, r.y);
                if !corrected {
                    continue;
                }
                finished = Some((x, y));
                let mut f = r.fields.into_iter();
                (old_x, old_y, tension) = (f.next().unwrap(), f.next().unwrap(), f.next().unwrap());
                self.state.redistributions += 1;
                break;
            }
            // Counted from the attempt, so a refused one is not retried at every step.
            self.state.last_redistribution = self.state.step;
        }
        (nx, ny) = match finished {
            Some(xy) => xy,
            None => {
                let (x, y, corrected) = finish(nx, ny);
                if !corrected {
                    self.state.corrections_refused += 1;
                }
                (x, y)
            }
        };
        self.state.x = nx;
        self.state.y = ny;
        self.geometry = None; // the nodes moved; the caller gets the new geometry
        if self.numerics.order == 2 {
            self.state.previous = Some((old_x, old_y));
        }
        self.state.tension = tension;
        let next_output = self.next_output_time();
        self.state.step += 1;
        self.state.last_dt = dt;
        self.state.t = match self.numerics.adaptive {
            // t = step·Δt, not a running sum, so a fixed-step run's clock does not drift.
            None => self.state.step as f64 * self.numerics.dt,
            // The last step was cut to land on the duration: land there exactly.
            Some(_) if dt == self.end - (self.state.t) => self.end,
            // Likewise on an output time, so its row sits at an exact multiple.
            Some(_) if next_output.is_some_and(|o| dt == o - self.state.t) => {
                next_output.unwrap_or_default()
            }
            Some(_) => self.state.t + dt,
        };
        let geom = Geometry::new(&self.state.x, &self.state.y, self.stepper.spectral());
        let area_error = (geom.area() - self.state.area0).abs() / self.state.area0;
        let length_error = (geom.length() - self.state.length0).abs() / self.state.length0;
        self.state.max_area_error = self.state.max_area_error.max(area_error);
        self.state.max_length_error = self.state.max_length_error.max(length_error);
        if !(area_error <= self.numerics.max_area_error) {
            return Err(format!(
                "area error {area_error:.3e} above the bound {:.0e} at t = {:.4}",
                self.numerics.max_area_error, self.state.t
            ));
        }
        if !(length_error <= self.numerics.max_length_error) {
            return Err(format!(
                "length error {length_error:.3e} above the bound {:.0e} at t = {:.4}",
                self.numerics.max_length_error, self.state.t
            ));
        }
        Ok(geom)
    }
}

/// One solve of the implicit step with the scene's [`LinearSolver`]: with `gmres`, by GMRES
/// preconditioned with the anchor's LU (refactorised first after a resume), and where that does
/// not converge, directly: the step becomes the new anchor.
fn solve_linear(
    stepper: &mut Stepper,
    state: &mut State,
    solver: LinearSolver,
    (star, hist, vinf, beta): (&Geometry, &[f64], &[f64], f64),
) -> StepSolution {
    if solver == LinearSolver::Gmres {
        if let Some(anchor) = state.anchor.as_ref().filter(|a| !a.stale) {
            if !stepper.has_preconditioner() {
                stepper.factor_anchor(anchor);
            }
            if let Some((sol, iterations)) =
                stepper.solve_preconditioned(star, hist, vinf, beta, anchor, &state.tension)
            {
                state.krylov_iterations += iterations as u64;
                if iterations > crate::stepping::stepper::REFRESH_ITERATIONS {
                    state.anchor.as_mut().unwrap().stale = true;
                }
                return sol;
            }
        }
    }
    state.direct_solves += 1;
    let sol = stepper.solve(star, hist, vinf, beta);
    if solver == LinearSolver::Gmres {
        stepper.keep_as_preconditioner();
        state.anchor = Some(Anchor {
            x: star.x.clone(),
            y: star.y.clone(),
            beta,
            stale: false,
        });
    }
    sol
}

/// Consecutive steps at the controller's smallest step after which an adaptive run fails as
/// stalled: 1000 steps of 10⁻⁴ of the largest are a tenth of one largest step.
const MAX_STEPS_AT_MIN_DT: u64 = 1000;

/// ⌈t/Δt⌉ steps, at least 1 (a sliver of 10⁻⁹ steps is round-off, not a step).
fn steps_to(t: f64, dt: f64) -> u64 {
    ((t / dt) - 1e-9).ceil().max(1.0) as u64
}

/// An adaptive run that has taken this many times the steps its largest step needs for the
/// whole duration fails as stalled (the tolerance is out of reach at its N).
const STALL_FACTOR: u64 = 20;
