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
//! **Errors no Δt controls.** The measured change is not all time-stepping error. When a step
//! is rejected and retried at a smaller Δt, the two attempts give the error's observed order
//! q = ln(e₁/e₂)/ln(Δt₁/Δt₂) ([`observed_order`]); a truncation error's local part falls at
//! least as Δt² (q ≥ 2), so a retry with q < 1 shows an error the step size does not control:
//! the stiffest bending modes relaxing fully within any step (q ≈ 0: the start ellipse at small
//! Ca), or a rate set by the spatial discretisation (q ≈ 1: a discrete velocity whose flux
//! ∮u·n ds is not zero, at an under-resolved N). The retry is taken and the next step goes back
//! to the size that was rejected (the smaller one did not help); the rate e₂/Δt₂ of the second
//! kind is reported (`spatial_error_rate`): with the area/length correction on it is removed
//! after every step, without it it accumulates, and the answer is a finer N, not a smaller Δt.
//! A run that still ends up at the smallest step for 1000 steps in a row fails and says so.

use serde::{Deserialize, Serialize};

/// The smallest per-step error the controller asks for. Below ~10⁻¹³ the change of area and
/// length from one step to the next is round-off (seen at N = 96 on a 10⁻⁷-long first step);
/// up to ~10⁻¹⁰ the first steps from the start ellipse at small Ca show changes that do not
/// fall with Δt at all (the stiffest bending modes relax fully within any step; seen at
/// Ca = 10⁻², ν = 0.95, N = 48: 3.5·10⁻¹¹ at Δt = 2·10⁻⁷), which no step size controls. A run
/// of 10⁵ steps all at this floor gathers at most 10⁻⁵, the finest preset's tolerance.
pub const ERROR_FLOOR: f64 = 1e-10;

/// Below this observed order a retry's error is not one the step size controls.
pub const CONTROLLED_ORDER: f64 = 1.0;

/// q = ln(e₁/e₂)/ln(Δt₁/Δt₂) for two attempts of one step (Δt₂ < Δt₁); `None` if an error
/// is zero. Cost O(1).
pub fn observed_order(dt1: f64, e1: f64, dt2: f64, e2: f64) -> Option<f64> {
    (e1 > 0.0 && e2 > 0.0 && dt1 > dt2).then(|| (e1 / e2).ln() / (dt1 / dt2).ln())
}

/// Above this observed order an uncontrolled error grows with Δt: a spatial rate, not the
/// stiff relaxation (q ≈ 0).
pub const SPATIAL_ORDER: f64 = 0.5;

/// Whether a retry (`dt2`, `e2`) of a rejected attempt (`dt1`, `e1`) shows an error the step
/// size does not control (observed order below [`CONTROLLED_ORDER`]): `None` if it is
/// controlled, else `Some` of its spatial rate e₂/Δt₂ per time unit where the error grows with
/// Δt (order above [`SPATIAL_ORDER`]), `Some(None)` where it does not (stiff relaxation).
pub fn uncontrolled(dt1: f64, e1: f64, dt2: f64, e2: f64) -> Option<Option<f64>> {
    let q = observed_order(dt1, e1, dt2, e2)?;
    (q < CONTROLLED_ORDER).then(|| (q > SPATIAL_ORDER).then_some(e2 / dt2))
}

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

    /// Judges a step of size `dt` and order `order` (1, 2 or 3) that changed area and length by
    /// the relative amount `error`. Cost O(1).
    pub fn judge(&self, dt: f64, order: u8, error: f64) -> Decision {
        let allowed = (self.tolerance * dt / self.duration).max(ERROR_FLOOR);
        let ratio = error / allowed;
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
        let d = c.judge(0.01, 2, 1e-6 / 8.0);
        assert!(d.accept);
        assert!((d.ratio - 0.125).abs() < 1e-12);
        assert!((d.next_dt - 0.015).abs() < 1e-15);
        // r = 0.81 at order 2: factor 0.9/0.9 = 1.
        let d = c.judge(0.01, 2, 0.81e-6);
        assert!(d.accept);
        assert!((d.next_dt - 0.01).abs() < 1e-15, "{}", d.next_dt);
        // Order 1, r = 0.5: factor 0.9 · 2 = 1.8, clamped to 1.5.
        assert!((c.judge(0.01, 1, 0.5e-6).next_dt - 0.015).abs() < 1e-15);
    }

    #[test]
    fn rejects_above_tolerance_and_shrinks() {
        let c = Controller::new(1e-3, 10.0, 1.0);
        // r = 4 at order 2: factor 0.9/2 = 0.45.
        let d = c.judge(0.01, 2, 4e-6);
        assert!(!d.accept);
        assert!((d.next_dt - 0.0045).abs() < 1e-15, "{}", d.next_dt);
        // r = 1e6: the shrink bound.
        let d = c.judge(0.01, 2, 1.0);
        assert!(!d.accept);
        assert!((d.next_dt - 0.002).abs() < 1e-15);
        // Just above 1: retried at no more than the safety factor.
        let d = c.judge(0.01, 2, 1.01e-6);
        assert!(!d.accept);
        assert!(d.next_dt <= 0.009 + 1e-15);
    }

    #[test]
    fn retries_tell_controlled_from_uncontrolled_errors() {
        // Truncation of an order-2 step: e ∝ Δt³, q = 3; of an order-1 step, q = 2.
        let t = |dt: f64| 10.0 * dt.powi(3);
        assert!((observed_order(0.01, t(0.01), 0.004, t(0.004)).unwrap() - 3.0).abs() < 1e-12);
        assert_eq!(uncontrolled(0.01, t(0.01), 0.004, t(0.004)), None);
        assert_eq!(uncontrolled(0.01, 1e-4, 0.005, 2.5e-5), None);
        // Constant (q = 0): stiff, no rate; proportional to Δt with a little truncation
        // (q < 1): a spatial rate e₂/Δt₂.
        assert_eq!(uncontrolled(0.01, 3e-10, 0.004, 3e-10), Some(None));
        let rate = uncontrolled(0.01, 1.1e-6, 0.004, 4.5e-7).unwrap().unwrap();
        assert!((rate - 4.5e-7 / 0.004).abs() < 1e-18);
        assert_eq!(observed_order(0.01, 0.0, 0.004, 1e-9), None);
    }

    #[test]
    fn bounded_by_the_largest_and_smallest_step() {
        let c = Controller::new(1e-3, 10.0, 0.01);
        assert_eq!(c.judge(0.01, 2, 0.0).next_dt, 0.01);
        // Rejected at the smallest step: no smaller step is tried.
        let d = c.judge(c.min_dt, 2, 1.0);
        assert!(!d.accept && d.give_up);
        assert_eq!(d.next_dt, c.min_dt);
        assert!(!c.judge(10.0 * c.min_dt, 2, 1.0).give_up);
    }
}
