//! Adaptive time stepping: the step size from the area and length error of each step.
//!
//! The membrane is inextensible and the enclosed fluid incompressible, so the exact motion
//! keeps the area A and the length L; the change a step makes to them is its error, measured
//! for free (Quaife & Biros, J. Comput. Phys. 306 (2016) 478, §3). With `tolerance` ε the
//! error a run may gather over its duration T, a step of size Δt may make
//!
//! ```text
//!     e = max(|A_{n+1} − A_n| / A0, |L_{n+1} − L_n| / L0)  ≤  ε Δt / T,
//! ```
//!
//! measured on the raw solution (before the area/length correction, which would hide it).
//! A step is accepted when the ratio r = e T / (ε Δt) ≤ 1 and repeated from the same state
//! with a smaller Δt otherwise. The local error of an order-p step is O(Δt^{p+1}), so
//! r = O(Δt^p) and the step that would just meet the tolerance is Δt r^{−1/p}; the next step
//! is that times a safety factor, never more than `max_growth` times and never less than
//! `max_shrink` times the last (a noisy e must not swing Δt by orders of magnitude), and never
//! above the scene's `dt`.
//!
//! **The spatial part.** The measured change is not all time-stepping error: a discrete
//! velocity whose flux ∮u·n ds is not exactly zero (the spatial error of an under-resolved N,
//! or of the stiff bending forces at small Ca) changes the area at a rate a per time unit, so
//! e ≈ a Δt + b Δt^{p+1}, and no Δt brings a Δt below ε Δt / T when a > ε / T. When a retry
//! at a smaller step shows this (its error fell by less than the truncation law predicts),
//! a and b are fitted through the two attempts ([`spatial_rate`]) and from then on only the
//! part that Δt controls, e − a Δt, is held to the tolerance; a is reported (the run's
//! `spatial_error_rate`) — with the area/length correction on it is removed after every step,
//! without it it accumulates, and the answer is a finer N, not a smaller Δt.

use serde::{Deserialize, Serialize};

/// The smallest per-step error the controller asks for. Below ~10⁻¹³ the change of area and
/// length from one step to the next is round-off (seen at N = 96 on a 10⁻⁷-long first step);
/// up to ~10⁻¹⁰ the first steps from the start ellipse at small Ca show changes that do not
/// fall with Δt at all (the stiffest bending modes relax fully within any step; seen at
/// Ca = 10⁻², ν = 0.95, N = 48: 3.5·10⁻¹¹ at Δt = 2·10⁻⁷), which no step size controls. A run
/// of 10⁵ steps all at this floor gathers at most 10⁻⁵, the finest preset's tolerance.
pub const ERROR_FLOOR: f64 = 1e-10;

/// The step-size controller's constants.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    /// ε: relative area and length error allowed over the whole run.
    pub tolerance: f64,
    /// T: the run's duration (time units), over which ε is spread.
    pub duration: f64,
    /// Largest step (time units): the scene's `dt`.
    pub max_dt: f64,
    /// Smallest step (time units): a step rejected at this size is taken anyway, and a run
    /// held there fails instead of stalling. An error that does not fall with Δt is the spatial discretisation's (an
    /// under-resolved N, e.g. N = 16 at ν = 0.6, where the first step's area change is
    /// ~1e-6 at any Δt): no step size reaches the tolerance there.
    pub min_dt: f64,
    /// Fraction of the estimated optimal step that is taken: 0.9, the usual margin that keeps
    /// most steps accepted.
    pub safety: f64,
    /// Largest factor between consecutive steps: 1.5.
    pub max_growth: f64,
    /// Smallest factor between consecutive steps: 0.2.
    pub max_shrink: f64,
}

/// What the controller makes of one attempted step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decision {
    /// Keep the step.
    pub accept: bool,
    /// Rejected at the smallest step: no smaller step is tried (the run takes this one, and
    /// fails if it stays there).
    pub give_up: bool,
    /// The step size to try next (after an accepted step: the next step; after a rejected
    /// one: the retry).
    pub next_dt: f64,
    /// r = e / (ε Δt / T).
    pub ratio: f64,
}

impl Controller {
    /// A controller with the default safety and growth bounds. `min_dt` is 10⁻⁴ of `max_dt`:
    /// a run forced down there would take 10⁴ times its planned steps.
    pub fn new(tolerance: f64, duration: f64, max_dt: f64) -> Self {
        Self {
            tolerance,
            duration,
            max_dt,
            min_dt: 1e-4 * max_dt,
            safety: 0.9,
            max_growth: 1.5,
            max_shrink: 0.2,
        }
    }

    /// Judges a step of size `dt` and order `order` (1 or 2) that changed area and length by
    /// the relative amount `error`, of which `spatial_rate · dt` is the spatial part (0 if not
    /// known). Cost O(1).
    pub fn judge(&self, dt: f64, order: u8, error: f64, spatial_rate: f64) -> Decision {
        let allowed = (self.tolerance * dt / self.duration).max(ERROR_FLOOR);
        let ratio = (error - spatial_rate * dt).max(0.0) / allowed;
        let p = f64::from(order.max(1));
        // r = 0 (an exact step) grows by the most allowed.
        let optimal = if ratio > 0.0 {
            self.safety * ratio.powf(-1.0 / p)
        } else {
            self.max_growth
        };
        let accept = ratio <= 1.0;
        let give_up = !accept && dt <= self.min_dt * (1.0 + 1e-12);
        let factor = if accept {
            optimal.clamp(self.max_shrink, self.max_growth)
        } else {
            // A rejected step is retried smaller, whatever the estimate says.
            optimal.clamp(self.max_shrink, self.safety)
        };
        Decision {
            accept,
            give_up,
            next_dt: (dt * factor).clamp(self.min_dt, self.max_dt),
            ratio,
        }
    }

    /// The spatial error rate a (per time unit) from two attempts of the same step, at `dt1`
    /// with error `e1` and at `dt2 < dt1` with `e2`, when they show one: e/Δt = a + b Δt^p
    /// through both points gives a > 0 only if the error fell by less than the truncation
    /// law Δt^{p+1} alone predicts. `None` otherwise. Cost O(1).
    pub fn spatial_rate(dt1: f64, e1: f64, dt2: f64, e2: f64, order: u8) -> Option<f64> {
        let p = i32::from(order.max(1));
        let (y1, y2) = (e1 / dt1, e2 / dt2);
        let (x1, x2) = (dt1.powi(p), dt2.powi(p));
        if !(x1 > x2) {
            return None;
        }
        let b = (y1 - y2) / (x1 - x2);
        let a = y1 - b * x1;
        (a > 0.0 && a.is_finite()).then_some(a.min(y2))
    }

    /// The first step: a tenth of the largest, so that the first order-1 step of an SBDF2 run
    /// (whose error is an order larger) rarely needs a retry.
    pub fn initial_dt(&self) -> f64 {
        0.1 * self.max_dt
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_within_tolerance_and_grows_by_the_error_law() {
        let c = Controller::new(1e-3, 10.0, 1.0);
        // Allowed per step at dt = 0.01: 1e-6. An error of 1e-6/8 at order 2: r = 1/8,
        // optimal factor 0.9 · 8^{1/2} = 2.55, clamped to 1.5.
        let d = c.judge(0.01, 2, 1e-6 / 8.0, 0.0);
        assert!(d.accept);
        assert!((d.ratio - 0.125).abs() < 1e-12);
        assert!((d.next_dt - 0.015).abs() < 1e-15);
        // r = 0.81 at order 2: factor 0.9/0.9 = 1.
        let d = c.judge(0.01, 2, 0.81e-6, 0.0);
        assert!(d.accept);
        assert!((d.next_dt - 0.01).abs() < 1e-15, "{}", d.next_dt);
        // Order 1, r = 0.5: factor 0.9 · 2 = 1.8, clamped to 1.5.
        assert!((c.judge(0.01, 1, 0.5e-6, 0.0).next_dt - 0.015).abs() < 1e-15);
    }

    #[test]
    fn rejects_above_tolerance_and_shrinks() {
        let c = Controller::new(1e-3, 10.0, 1.0);
        // r = 4 at order 2: factor 0.9/2 = 0.45.
        let d = c.judge(0.01, 2, 4e-6, 0.0);
        assert!(!d.accept);
        assert!((d.next_dt - 0.0045).abs() < 1e-15, "{}", d.next_dt);
        // r = 1e6: the shrink bound.
        let d = c.judge(0.01, 2, 1.0, 0.0);
        assert!(!d.accept);
        assert!((d.next_dt - 0.002).abs() < 1e-15);
        // Just above 1: retried at no more than the safety factor.
        let d = c.judge(0.01, 2, 1.01e-6, 0.0);
        assert!(!d.accept);
        assert!(d.next_dt <= 0.009 + 1e-15);
    }

    #[test]
    fn the_spatial_part_is_fitted_and_left_out_of_the_budget() {
        // e = a Δt + b Δt³ (order 2) with a = 1e-4, b = 10.
        let e = |dt: f64| 1e-4 * dt + 10.0 * dt.powi(3);
        let a = Controller::spatial_rate(0.01, e(0.01), 0.004, e(0.004), 2).unwrap();
        assert!((a - 1e-4).abs() < 1e-12, "{a}");
        // A pure truncation error shows no spatial part.
        let t = |dt: f64| 10.0 * dt.powi(3);
        assert_eq!(
            Controller::spatial_rate(0.01, t(0.01), 0.004, t(0.004), 2),
            None
        );
        // With a known, only b Δt³ counts: at Δt = 0.001 it is 1e-8, allowed 1e-7 (ε = 1e-3,
        // T = 10): accepted, where the whole error (1.1e-7) would have been rejected.
        let c = Controller::new(1e-3, 10.0, 1.0);
        assert!(!c.judge(0.001, 2, e(0.001), 0.0).accept);
        assert!(c.judge(0.001, 2, e(0.001), 1e-4).accept);
    }

    #[test]
    fn bounded_by_the_largest_and_smallest_step() {
        let c = Controller::new(1e-3, 10.0, 0.01);
        assert_eq!(c.judge(0.01, 2, 0.0, 0.0).next_dt, 0.01);
        // Rejected at the smallest step: no smaller step is tried.
        let d = c.judge(c.min_dt, 2, 1.0, 0.0);
        assert!(!d.accept && d.give_up);
        assert_eq!(d.next_dt, c.min_dt);
        assert!(!c.judge(10.0 * c.min_dt, 2, 1.0, 0.0).give_up);
    }
}
