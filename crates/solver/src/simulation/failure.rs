//! Why a run failed, as data: each reason carries the numbers that show it. A failure's text
//! (its `Display`) is what `summary.json` records as `reason`.

use std::fmt;

/// Why a run stopped short of its end without an observer asking it to.
#[derive(Clone, Debug, PartialEq)]
pub enum Failure {
    /// The implicit step's solution has a NaN or an infinity: the step at `step` blew up.
    NonFinite {
        /// The step that was being taken (1-based).
        step: u64,
    },
    /// The adaptive controller sat at its smallest step `dt` for `steps` steps in a row and
    /// each still changed area or length by more than the tolerance: the tolerance is out of
    /// reach at this N.
    ToleranceUnreachable {
        /// The scene's tolerance.
        tolerance: f64,
        /// Nodes.
        points: usize,
        /// Consecutive steps at the smallest step.
        steps: u64,
        /// The smallest step.
        dt: f64,
        /// Relative area/length change of the last of them.
        change: f64,
    },
    /// The adaptive run took `factor` times the steps its largest step needs for the whole
    /// duration.
    Stalled {
        /// Steps taken.
        steps: u64,
        /// The stall factor.
        factor: u64,
        /// Time reached.
        t: f64,
    },
    /// The relative area error |A − A0|/A0 passed its bound.
    AreaError {
        /// The error.
        error: f64,
        /// The bound (`Numerics::max_area_error`).
        bound: f64,
        /// When.
        t: f64,
    },
    /// The relative length error passed its bound.
    LengthError {
        /// The error.
        error: f64,
        /// The bound (`Numerics::max_length_error`).
        bound: f64,
        /// When.
        t: f64,
    },
    /// The membrane crosses itself (checked at output steps).
    SelfIntersection {
        /// When.
        t: f64,
    },
    /// An observer returned an error (a full disk, a closed pipe): its message.
    Observer(String),
    /// Two vesicles of a suspension touch or cross despite the repulsion.
    Contact {
        /// The pair (indices into the scene's `vesicles`).
        a: usize,
        /// The other of the pair.
        b: usize,
        /// When.
        t: f64,
        /// Their gap (R); 0 where the curves cross.
        gap: f64,
    },
    /// The coupled solve of a suspension's step did not converge.
    LinearSolve {
        /// GMRES iterations taken.
        iterations: usize,
        /// Relative residual reached.
        residual: f64,
    },
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::NonFinite { step } => write!(f, "non-finite solution at step {step}"),
            Failure::ToleranceUnreachable {
                tolerance,
                points,
                steps,
                dt,
                change,
            } => write!(
                f,
                "adaptive step: tolerance {tolerance:e} not reachable at N = {points}: {steps} steps in a row at the smallest step {dt:.2e} still changed area/length by {change:.2e}; raise resolution.tolerance or resolution.points"
            ),
            Failure::Stalled { steps, factor, t } => write!(
                f,
                "adaptive step: stalled: {steps} steps, {factor} times as many as the largest step needs for the whole duration, at t = {t:.4}; raise resolution.tolerance or resolution.points"
            ),
            Failure::AreaError { error, bound, t } => write!(
                f,
                "area error {error:.3e} above the bound {bound:.0e} at t = {t:.4}"
            ),
            Failure::LengthError { error, bound, t } => write!(
                f,
                "length error {length_error:.3e} above the bound {bound:.0e} at t = {t:.4}",
                length_error = error
            ),
            Failure::SelfIntersection { t } => {
                write!(f, "membrane self-intersects at t = {t:.4}")
            }
            Failure::Observer(e) => write!(f, "observer failed: {e}"),
            Failure::Contact { a, b, t, gap } => write!(
                f,
                "vesicles {a} and {b} touch at t = {t:.4} (gap {gap:.2e} R)"
            ),
            Failure::LinearSolve {
                iterations,
                residual,
            } => write!(
                f,
                "coupled solve: GMRES did not converge in {iterations} iterations (relative residual {residual:.2e})"
            ),
        }
    }
}

impl std::error::Error for Failure {}

#[cfg(test)]
mod tests {
    use super::*;

    /// The texts `summary.json` files already hold: a reason reads the same as before it was
    /// a type (committed results stay byte-identical).
    #[test]
    fn reasons_read_as_the_recorded_texts() {
        let cases = [
            (
                Failure::AreaError {
                    error: 0.0123456,
                    bound: 1e-2,
                    t: 7.15,
                },
                "area error 1.235e-2 above the bound 1e-2 at t = 7.1500",
            ),
            (
                Failure::SelfIntersection { t: 2.5 },
                "membrane self-intersects at t = 2.5000",
            ),
            (
                Failure::NonFinite { step: 12 },
                "non-finite solution at step 12",
            ),
        ];
        for (failure, text) in cases {
            assert_eq!(failure.to_string(), text);
        }
    }
}
