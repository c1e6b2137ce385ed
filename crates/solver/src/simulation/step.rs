//! One time step as a pipeline of stages, each a method a test can call:
//!
//! 1. [`Simulation::predict`]: the frozen geometry X* and the history term of the scheme
//!    (first order, or variable-step SBDF2);
//! 2. [`Simulation::attempt`]: v∞(X*), then the implicit solve for X^{n+1} and σ^{n+1}
//!    ([`crate::stepping::stepper`]);
//! 3. [`Simulation::judge`] (adaptive stepping only): accept the attempt, or reject it and
//!    retry with a smaller Δt ([`crate::stepping::adaptive`]);
//! 4. [`Simulation::settle_nodes`]: arclength redistribution when due, then the shape filter and
//!    the area/length correction;
//! 5. [`Simulation::advance_clock`], then [`Simulation::check_errors`] against the bounds.
//!
//! The arithmetic of every stage is that of the one-body step it replaced: results are bitwise
//! the same.

use super::{Failure, Simulation};
use crate::curve::correction;
use crate::curve::filter;
use crate::curve::geometry::Geometry;
use crate::curve::redistribute;
use crate::curve::spectral::Spectral;
use crate::flows::Flow;
use crate::scene::params::Numerics;
use crate::scene::resolution::LinearSolver;
use crate::state::State;
use crate::stepping::stepper::{Anchor, StepSolution, Stepper};
use crate::stepping::{adaptive, sbdf};

/// Consecutive steps at the controller's smallest step after which an adaptive run fails as
/// stalled: 1000 steps of 10⁻⁴ of the largest are a tenth of one largest step.
const MAX_STEPS_AT_MIN_DT: u64 = 1000;

/// An adaptive run that has taken this many times the steps its largest step needs for the
/// whole duration fails as stalled (the tolerance is out of reach at its N).
const STALL_FACTOR: u64 = 20;

/// The frozen geometry an attempt is taken on.
pub enum Star {
    /// The current nodes' (first order): the simulation's cached geometry.
    Current,
    /// SBDF2's extrapolation X* = (1+ω) X^n − ω X^{n−1}.
    Extrapolated(Geometry),
}

/// One attempt's scheme: Δt, X*, the history term and β of
/// `β X^{n+1} − (hist β) = F(X*)` in the form [`Stepper::solve`] takes.
pub struct Prediction {
    /// The step size (time units).
    pub dt: f64,
    /// 1, 2 or 3.
    pub order: u8,
    /// The frozen geometry.
    pub star: Star,
    /// The history term, x then y (2N).
    pub hist: Vec<f64>,
    /// a0 / (Δt · time unit).
    pub beta: f64,
}

/// The last rejected attempt of a step (Δt, error, order), to judge its retry by.
type Rejected = Option<(f64, f64, u8)>;

/// What [`Simulation::judge`] made of an attempt.
pub enum Verdict {
    /// Keep it; the geometry of its raw nodes.
    Accept(Geometry),
    /// Try again with the controller's next Δt.
    Retry,
}

impl Simulation {
    /// Takes one time step (with adaptive stepping: one accepted step, after as many rejected
    /// attempts as the tolerance needs). Returns the new geometry, or why the run failed.
    /// Cost per attempt: one matrix-free GMRES solve, or one assembly and one dense LU of
    /// size 3N (see [`Stepper`]).
    pub fn step(&mut self) -> Result<Geometry, Failure> {
        let mut rejected: Rejected = None;
        let (sol, dt, raw) = loop {
            let prediction = self.predict(self.next_dt());
            let sol = self.attempt(&prediction)?;
            if self.numerics.adaptive.is_none() {
                break (sol, prediction.dt, None);
            }
            match self.judge(&prediction, &sol, &mut rejected)? {
                Verdict::Accept(raw) => break (sol, prediction.dt, Some(raw)),
                Verdict::Retry => {}
            }
        };
        if self.numerics.adaptive.is_some() && self.state.step >= STALL_FACTOR * self.total_steps {
            return Err(Failure::Stalled {
                steps: self.state.step,
                factor: STALL_FACTOR,
                t: self.state.t,
            });
        }
        self.settle_nodes(sol, dt, raw);
        self.advance_clock(dt);
        let geom = Geometry::new(&self.state.x, &self.state.y, self.stepper.spectral());
        self.check_errors(&geom)?;
        Ok(geom)
    }

    /// Stage 1: the scheme of an attempt of size `dt`. Third order: variable-step SBDF3, or
    /// its blend with SBDF2 ([`crate::stepping::sbdf`]), once two earlier steps are known,
    /// SBDF2 and order 1 before. Variable-step SBDF2 with
    /// ω = Δt_n/Δt_{n−1}:
    /// ((1+2ω)/(1+ω)) X^{n+1} − (1+ω) X^n + (ω²/(1+ω)) X^{n−1} = Δt_n F(X*),
    /// X* = (1+ω) X^n − ω X^{n−1}; ω = 1 is the constant-step scheme. First order (and the
    /// first step of a second-order run): X^{n+1} − X^n = Δt F(X^n). Cost O(N log N).
    pub fn predict(&mut self, dt: f64) -> Prediction {
        if let Some(p) = self.sbdf3_prediction(dt) {
            return p;
        }
        let n = self.numerics.points;
        let unit = self.flow.time_unit();
        let Some((px, py)) = self
            .state
            .previous
            .as_ref()
            .filter(|_| self.numerics.order >= 2)
        else {
            let hist: Vec<f64> = self.state.x.iter().chain(&self.state.y).copied().collect();
            // The geometry of the current nodes stays cached: a retry or a failure reuses it.
            if self.geometry.is_none() {
                self.geometry = Some(Geometry::new(
                    &self.state.x,
                    &self.state.y,
                    self.stepper.spectral(),
                ));
            }
            let beta = 1.0 / (dt * unit);
            return Prediction {
                dt,
                order: 1,
                star: Star::Current,
                hist,
                beta,
            };
        };
        let omega = if self.state.last_dt > 0.0 {
            dt / self.state.last_dt
        } else {
            1.0
        };
        let (x, y) = (&self.state.x, &self.state.y);
        let (star, hist, a0) = if omega == 1.0 {
            let sx: Vec<f64> = (0..n).map(|j| 2.0 * x[j] - px[j]).collect();
            let sy: Vec<f64> = (0..n).map(|j| 2.0 * y[j] - py[j]).collect();
            let hist: Vec<f64> = (0..n)
                .map(|j| (4.0 * x[j] - px[j]) / 3.0)
                .chain((0..n).map(|j| (4.0 * y[j] - py[j]) / 3.0))
                .collect();
            ((sx, sy), hist, 1.5)
        } else {
            let a0 = (1.0 + 2.0 * omega) / (1.0 + omega);
            let (c1, c2) = ((1.0 + omega) / a0, omega * omega / (1.0 + omega) / a0);
            let sx: Vec<f64> = (0..n)
                .map(|j| (1.0 + omega) * x[j] - omega * px[j])
                .collect();
            let sy: Vec<f64> = (0..n)
                .map(|j| (1.0 + omega) * y[j] - omega * py[j])
                .collect();
            let hist: Vec<f64> = (0..n)
                .map(|j| c1 * x[j] - c2 * px[j])
                .chain((0..n).map(|j| c1 * y[j] - c2 * py[j]))
                .collect();
            ((sx, sy), hist, a0)
        };
        let star = Geometry::new(&star.0, &star.1, self.stepper.spectral());
        let beta = a0 / (dt * unit);
        Prediction {
            dt,
            order: 2,
            star: Star::Extrapolated(star),
            hist,
            beta,
        }
    }

    /// Variable-step SBDF3 ([`crate::stepping::sbdf`]), or its blend with SBDF2
    /// (`sbdf3_weight`): a0 X^{n+1} − a0 hist = Δt F(X*) with
    /// hist = −(a1 X^n + a2 X^{n−1} + a3 X^{n−2})/a0 and X* = e1 X^n + e2 X^{n−1} + e3 X^{n−2};
    /// `None` unless the run is third order and two earlier steps are known. Cost O(N log N).
    fn sbdf3_prediction(&self, dt: f64) -> Option<Prediction> {
        if self.numerics.order != 3 || self.state.dt_before_last <= 0.0 {
            return None;
        }
        let ((px, py), (qx, qy)) = (
            self.state.previous.as_ref()?,
            self.state.previous2.as_ref()?,
        );
        let (h1, h2) = (self.state.last_dt, self.state.dt_before_last);
        let (a, e) = sbdf::blended_weights(self.numerics.sbdf3_weight, dt, h1, h2);
        let (x, y) = (&self.state.x, &self.state.y);
        let n = self.numerics.points;
        let ext = |u: &[f64], p: &[f64], q: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|j| e[0] * u[j] + e[1] * p[j] + e[2] * q[j])
                .collect()
        };
        let hist_of = |u: &[f64], p: &[f64], q: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|j| -(a[1] * u[j] + a[2] * p[j] + a[3] * q[j]) / a[0])
                .collect()
        };
        let star = Geometry::new(&ext(x, px, qx), &ext(y, py, qy), self.stepper.spectral());
        let mut hist = hist_of(x, px, qx);
        hist.extend(hist_of(y, py, qy));
        Some(Prediction {
            dt,
            // A blend below θ = 1 is second order: so its error falls, and so the controller
            // sizes its steps.
            order: if self.numerics.sbdf3_weight == 1.0 {
                3
            } else {
                2
            },
            star: Star::Extrapolated(star),
            hist,
            beta: a[0] / (dt * self.flow.time_unit()),
        })
    }

    /// Stage 2: v∞ at X*, then the implicit solve. Fails if the solution is not finite.
    /// Cost: one GMRES solve O(k N²) or one LU O(N³).
    pub fn attempt(&mut self, p: &Prediction) -> Result<StepSolution, Failure> {
        let star = match &p.star {
            Star::Current => self.geometry.as_ref().expect("predict caches it"),
            Star::Extrapolated(g) => g,
        };
        let vinf = imposed_velocity(&self.flow, star);
        let sol = solve_linear(
            &mut self.stepper,
            &mut self.state,
            self.scene.resolution.linear_solver,
            (star, &p.hist, &vinf, p.beta),
        );
        let finite = sol
            .position
            .iter()
            .chain(&sol.tension)
            .all(|v| v.is_finite());
        if !finite {
            return Err(Failure::NonFinite {
                step: self.state.step + 1,
            });
        }
        Ok(sol)
    }

    /// Stage 3 (adaptive stepping): the attempt's error is its change of area and length,
    /// before any correction; accept it, retry smaller, or — where a retry's error did not
    /// fall like a truncation error, or the smallest step is reached — take it anyway and
    /// count it uncontrolled. Fails when the smallest step has not met the tolerance for
    /// `MAX_STEPS_AT_MIN_DT` (1000) steps in a row. Cost O(N log N).
    pub fn judge(
        &mut self,
        p: &Prediction,
        sol: &StepSolution,
        rejected: &mut Rejected,
    ) -> Result<Verdict, Failure> {
        let n = self.numerics.points;
        let controller = self.numerics.adaptive.expect("judged only when adaptive");
        // The cached geometry, where there is one, is that of the current nodes.
        let (a_now, l_now) = match self.geometry.as_ref() {
            Some(g) => (g.area(), g.length()),
            None => {
                let g = Geometry::new(&self.state.x, &self.state.y, self.stepper.spectral());
                (g.area(), g.length())
            }
        };
        let sp = self.stepper.spectral();
        let raw = Geometry::new(&sol.position[..n], &sol.position[n..], sp);
        let error = ((raw.area() - a_now).abs() / self.state.area0)
            .max((raw.length() - l_now).abs() / self.state.length0);
        let (dt, order) = (p.dt, p.order);
        let decision = controller.judge(dt, order, error);
        self.state.next_dt = decision.next_dt;
        if decision.accept {
            self.state.steps_at_min_dt = 0;
            return Ok(Verdict::Accept(raw));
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
                return Ok(Verdict::Accept(raw));
            }
        }
        if decision.give_up {
            // At the smallest step: take it (a stiff start can need a few), but a run held
            // there is stalled, not resolved.
            self.state.uncontrolled_steps += 1;
            self.state.steps_at_min_dt += 1;
            if self.state.steps_at_min_dt > MAX_STEPS_AT_MIN_DT {
                return Err(Failure::ToleranceUnreachable {
                    tolerance: controller.tolerance,
                    points: n,
                    steps: MAX_STEPS_AT_MIN_DT,
                    dt,
                    change: error,
                });
            }
            return Ok(Verdict::Accept(raw));
        }
        self.state.rejected_steps += 1;
        *rejected = Some((dt, error, order));
        Ok(Verdict::Retry)
    }

    /// Stage 4: the accepted solution's nodes become the state's, after a redistribution
    /// (when due and the spacing has drifted), the shape filter and the area/length
    /// correction, which restores what the filter changes of A and L (`filter` module docs).
    /// The previous nodes (SBDF2's history) and the tension are carried along. Cost
    /// O(N log N).
    pub fn settle_nodes(&mut self, sol: StepSolution, dt: f64, raw: Option<Geometry>) {
        let n = self.numerics.points;
        let (nx, ny) = (sol.position[..n].to_vec(), sol.position[n..].to_vec());
        // The nodal fields a redistribution resamples: X^n (the next step's X^{n−1}), the
        // tension and, third order, X^{n−1} (the next step's X^{n−2}).
        let mut carried = vec![
            std::mem::take(&mut self.state.x),
            std::mem::take(&mut self.state.y),
            sol.tension,
        ];
        if self.numerics.order == 3 {
            if let Some((px, py)) = self.state.previous.take() {
                carried.extend([px, py]);
            }
        }
        let due =
            self.state.step >= self.state.last_redistribution + self.numerics.redistribute_interval;
        let sp = self.stepper.spectral();
        let drifted = || {
            let g = raw.unwrap_or_else(|| Geometry::new(&nx, &ny, sp));
            self.numerics.redistribute_density.spacing_ratio(&g) > self.numerics.redistribute_ratio
        };
        let redistributed = if self.numerics.redistribute && due && drifted() {
            let done =
                redistribute_settled(&nx, &ny, &mut carried, dt, sp, &self.numerics, &self.state);
            if done.is_some() {
                self.state.redistributions += 1;
            }
            // Counted from the attempt, so a refused one is not retried at every step.
            self.state.last_redistribution = self.state.step;
            done
        } else {
            None
        };
        let (x, y) = match redistributed {
            Some(xy) => xy,
            None => {
                let (a0, l0) = (self.state.area0, self.state.length0);
                let (x, y, corrected) = filter_and_correct(nx, ny, dt, sp, &self.numerics, a0, l0);
                if !corrected {
                    self.state.corrections_refused += 1;
                }
                (x, y)
            }
        };
        let mut carried = carried.into_iter();
        let (old_x, old_y) = (carried.next().unwrap(), carried.next().unwrap());
        self.state.tension = carried.next().unwrap();
        self.state.x = x;
        self.state.y = y;
        self.geometry = None; // the nodes moved; the caller gets the new geometry
        if let (Some(px), Some(py)) = (carried.next(), carried.next()) {
            self.state.previous2 = Some((px, py));
        }
        if self.numerics.order >= 2 {
            self.state.previous = Some((old_x, old_y));
        }
    }

    /// Stage 5: the step count and the clock. A fixed-step run's t is step·Δt, not a running
    /// sum, so it does not drift; an adaptive step cut to land on the end or on an output time
    /// lands there exactly. Cost O(1).
    pub fn advance_clock(&mut self, dt: f64) {
        let next_output = self.next_output_time();
        self.state.step += 1;
        if self.numerics.order == 3 {
            self.state.dt_before_last = self.state.last_dt;
        }
        self.state.last_dt = dt;
        self.state.t = match self.numerics.adaptive {
            None => self.state.step as f64 * self.numerics.dt,
            Some(_) if dt == self.end - (self.state.t) => self.end,
            Some(_) if next_output.is_some_and(|o| dt == o - self.state.t) => {
                next_output.unwrap_or_default()
            }
            Some(_) => self.state.t + dt,
        };
    }

    /// Stage 6: the area and length errors of the new nodes, recorded and held to their
    /// bounds. Cost O(1) given the geometry.
    pub fn check_errors(&mut self, geom: &Geometry) -> Result<(), Failure> {
        let area_error = (geom.area() - self.state.area0).abs() / self.state.area0;
        let length_error = (geom.length() - self.state.length0).abs() / self.state.length0;
        self.state.max_area_error = self.state.max_area_error.max(area_error);
        self.state.max_length_error = self.state.max_length_error.max(length_error);
        let t = self.state.t;
        if !(area_error <= self.numerics.max_area_error) {
            let bound = self.numerics.max_area_error;
            return Err(Failure::AreaError {
                error: area_error,
                bound,
                t,
            });
        }
        if !(length_error <= self.numerics.max_length_error) {
            let bound = self.numerics.max_length_error;
            return Err(Failure::LengthError {
                error: length_error,
                bound,
                t,
            });
        }
        Ok(())
    }
}

/// v∞ at the nodes of `star`, x then y (2N). Cost O(N).
pub(crate) fn imposed_velocity(flow: &Flow, star: &Geometry) -> Vec<f64> {
    let n = star.x.len();
    let mut vinf = vec![0.0; 2 * n];
    for j in 0..n {
        let (vx, vy) = flow.velocity(star.x[j], star.y[j]);
        vinf[j] = vx;
        vinf[n + j] = vy;
    }
    vinf
}

/// The shape filter (where on), then the area/length correction (where on); `false` when the
/// correction was refused (the nodes are then returned uncorrected).
fn filter_and_correct(
    x: Vec<f64>,
    y: Vec<f64>,
    dt: f64,
    sp: &Spectral,
    numerics: &Numerics,
    a0: f64,
    l0: f64,
) -> (Vec<f64>, Vec<f64>, bool) {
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
}

/// Redistributes the new nodes `(nx, ny)` and then filters and corrects them; the `carried`
/// nodal fields (previous x, y and the tension) are moved to the new parameter so every nodal
/// history stays consistent. A redistribution must not change the curve: where the 2/3 cut
/// removes a fold the nodes resolve, so that the correction cannot restore the length, it is
/// redone without the cut; where even that cannot be corrected, `None` (the nodes stay where
/// they are).
fn redistribute_settled(
    nx: &[f64],
    ny: &[f64],
    carried: &mut Vec<Vec<f64>>,
    dt: f64,
    sp: &Spectral,
    numerics: &Numerics,
    state: &State,
) -> Option<(Vec<f64>, Vec<f64>)> {
    let cuts: &[bool] = if numerics.redistribute_filter {
        &[true, false]
    } else {
        &[false]
    };
    let density = numerics.redistribute_density;
    for &cut in cuts {
        let fields: Vec<&[f64]> = carried.iter().map(Vec::as_slice).collect();
        let r = redistribute::redistribute(nx, ny, &fields, sp, density, cut);
        let (x, y, corrected) =
            filter_and_correct(r.x, r.y, dt, sp, numerics, state.area0, state.length0);
        if !corrected {
            continue;
        }
        *carried = r.fields;
        return Some((x, y));
    }
    None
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
