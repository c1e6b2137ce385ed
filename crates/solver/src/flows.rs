//! Imposed flows v∞: what a scene may ask for, and their velocity, gradient, rate scale,
//! time unit and reference point (physics contract, table "Imposed flows").
//!
//! Every flow's strength follows from the scene's capillary number: in the contract's units
//! (R = 1, η0 = 1, κ = 1) Ca = η0 γ̇ R³/κ is the rate scale γ̇ itself. Adding a flow is one
//! place: a [`FlowSpec`] variant and the arms of [`Flow`]'s methods below.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// A flow as a scene names it (`"flow": {"kind": "...", ...}`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum FlowSpec {
    /// v∞ = γ̇ (y, 0).
    Shear,
    /// v∞ = (γ̇ℓ/π)(sin(πx/ℓ) cos(πy/ℓ), −cos(πx/ℓ) sin(πy/ℓ)), cells of side ℓ.
    TaylorGreen {
        /// Vortex (cell) size ℓ in units of R; the paper's ratio is 18.
        #[serde(default = "default_vortex_size")]
        vortex_size: f64,
    },
    /// v∞ = (a/r) e_θ about the origin, with |a| = Ca r0²/2 at the start radius r0.
    TaylorCouette {
        /// Sense of rotation; the paper's a = −40 is clockwise.
        #[serde(default = "default_true")]
        clockwise: bool,
    },
    /// v∞ = U (1 − y²/w², 0), unbounded, with U = Ca w/2.
    Poiseuille {
        /// Half-width w in units of R.
        #[serde(default = "default_half_width")]
        half_width: f64,
    },
    /// v∞ = γ̇ (x, −y).
    Extensional,
    /// v∞ = 0 (relaxation); Ca unused.
    Quiescent,
}

fn default_vortex_size() -> f64 {
    18.0
}
fn default_true() -> bool {
    true
}
fn default_half_width() -> f64 {
    10.0
}

impl FlowSpec {
    /// The scene's name for this kind.
    pub fn kind(&self) -> &'static str {
        match self {
            FlowSpec::Shear => "shear",
            FlowSpec::TaylorGreen { .. } => "taylor_green",
            FlowSpec::TaylorCouette { .. } => "taylor_couette",
            FlowSpec::Poiseuille { .. } => "poiseuille",
            FlowSpec::Extensional => "extensional",
            FlowSpec::Quiescent => "quiescent",
        }
    }

    /// Whether the flow's strength comes from Ca (all but quiescent).
    pub fn needs_capillary(&self) -> bool {
        !matches!(self, FlowSpec::Quiescent)
    }
}

/// What the dispersion d(t) is measured from.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Reference {
    /// No reference (shear, quiescent): dispersion is not defined.
    None,
    /// A point: the centre of the start's vortex cell, or the origin.
    Point(f64, f64),
    /// The line y = 0 (Poiseuille centreline).
    Centreline,
}

/// A flow with its strength fixed: ready to evaluate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Flow {
    /// What the scene asked for.
    pub spec: FlowSpec,
    /// Rate scale γ̇ (= Ca); 0 for quiescent.
    pub rate: f64,
    /// Taylor–Couette circulation constant a (v_θ = a/r); 0 otherwise.
    pub circulation: f64,
    /// The reference of the dispersion.
    pub reference: Reference,
}

impl Flow {
    /// Fixes the flow's strength from Ca and the vesicle's start centre (which selects the
    /// Taylor–Green cell and the Taylor–Couette radius).
    pub fn new(spec: &FlowSpec, capillary: f64, start: (f64, f64)) -> Self {
        let rate = if spec.needs_capillary() {
            capillary
        } else {
            0.0
        };
        let (mut circulation, reference) = (
            0.0,
            match spec {
                FlowSpec::Shear | FlowSpec::Quiescent => Reference::None,
                FlowSpec::TaylorGreen { vortex_size: l } => {
                    let (i, j) = ((start.0 / l).floor(), (start.1 / l).floor());
                    Reference::Point((i + 0.5) * l, (j + 0.5) * l)
                }
                FlowSpec::TaylorCouette { .. } | FlowSpec::Extensional => {
                    Reference::Point(0.0, 0.0)
                }
                FlowSpec::Poiseuille { .. } => Reference::Centreline,
            },
        );
        if let FlowSpec::TaylorCouette { clockwise } = spec {
            let r0_sq = start.0 * start.0 + start.1 * start.1;
            circulation = if *clockwise { -1.0 } else { 1.0 } * rate * r0_sq / 2.0;
        }
        Self {
            spec: spec.clone(),
            rate,
            circulation,
            reference,
        }
    }

    /// v∞(x, y).
    pub fn velocity(&self, x: f64, y: f64) -> (f64, f64) {
        let g = self.rate;
        match self.spec {
            FlowSpec::Shear => (g * y, 0.0),
            FlowSpec::TaylorGreen { vortex_size: l } => {
                let (k, u) = (PI / l, g * l / PI);
                (
                    u * (k * x).sin() * (k * y).cos(),
                    -u * (k * x).cos() * (k * y).sin(),
                )
            }
            FlowSpec::TaylorCouette { .. } => {
                let r2 = x * x + y * y;
                (-self.circulation * y / r2, self.circulation * x / r2)
            }
            FlowSpec::Poiseuille { half_width: w } => (0.5 * g * w * (1.0 - y * y / (w * w)), 0.0),
            FlowSpec::Extensional => (g * x, -g * y),
            FlowSpec::Quiescent => (0.0, 0.0),
        }
    }

    /// Velocity gradient G_ij = ∂v_i/∂x_j at (x, y), as [[G_xx, G_xy], [G_yx, G_yy]].
    pub fn gradient(&self, x: f64, y: f64) -> [[f64; 2]; 2] {
        let g = self.rate;
        match self.spec {
            FlowSpec::Shear => [[0.0, g], [0.0, 0.0]],
            FlowSpec::TaylorGreen { vortex_size: l } => {
                let k = PI / l;
                let (cc, ss) = ((k * x).cos() * (k * y).cos(), (k * x).sin() * (k * y).sin());
                [[g * cc, -g * ss], [g * ss, -g * cc]]
            }
            FlowSpec::TaylorCouette { .. } => {
                let (a, r2) = (self.circulation, x * x + y * y);
                let r4 = r2 * r2;
                [
                    [2.0 * a * x * y / r4, a * (y * y - x * x) / r4],
                    [a * (y * y - x * x) / r4, -2.0 * a * x * y / r4],
                ]
            }
            FlowSpec::Poiseuille { half_width: w } => [[0.0, -g * y / w], [0.0, 0.0]],
            FlowSpec::Extensional => [[g, 0.0], [0.0, -g]],
            FlowSpec::Quiescent => [[0.0; 2]; 2],
        }
    }

    /// The flow's time unit in the contract's time R³η0/κ: 1/γ̇, π/γ̇ for Taylor–Green
    /// (the paper's π/U), 1 for quiescent.
    pub fn time_unit(&self) -> f64 {
        match self.spec {
            FlowSpec::Quiescent => 1.0,
            FlowSpec::TaylorGreen { .. } => PI / self.rate,
            _ => 1.0 / self.rate,
        }
    }

    /// Dispersion d = |c − reference| (distance to the centreline for Poiseuille); `None` where
    /// the flow has no reference.
    pub fn dispersion(&self, c: (f64, f64)) -> Option<f64> {
        match self.reference {
            Reference::None => None,
            Reference::Point(x, y) => Some((c.0 - x).hypot(c.1 - y)),
            Reference::Centreline => Some(c.1.abs()),
        }
    }

    /// Direction from which orientation angles are measured at the centre c: the x-axis for
    /// flows without a reference (shear, quiescent), else v∞(c)/|v∞(c)|. `None` where
    /// |v∞(c)| < `threshold` γ̇ R: there the frame is undefined (a vesicle at a vortex centre),
    /// and it is flagged rather than invented.
    pub fn frame_angle(&self, c: (f64, f64), threshold: f64) -> Option<f64> {
        if matches!(self.reference, Reference::None) {
            return Some(0.0);
        }
        let (vx, vy) = self.velocity(c.0, c.1);
        if vx.hypot(vy) < threshold * self.rate {
            None
        } else {
            Some(vy.atan2(vx))
        }
    }

    /// Signed curvature of the flow line through (x, y): κ_f = (v × (v·∇)v)/|v|³;
    /// `None` where v = 0.
    pub fn flow_line_curvature(&self, x: f64, y: f64) -> Option<f64> {
        let (vx, vy) = self.velocity(x, y);
        let speed = vx.hypot(vy);
        if speed <= 1e-300 {
            return None;
        }
        let g = self.gradient(x, y);
        let (ax, ay) = (g[0][0] * vx + g[0][1] * vy, g[1][0] * vx + g[1][1] * vy);
        Some((vx * ay - vy * ax) / speed.powi(3))
    }

    /// Taylor–Green only: the (i, j) index of the vortex cell holding (x, y).
    pub fn cell(&self, x: f64, y: f64) -> Option<(i64, i64)> {
        match self.spec {
            FlowSpec::TaylorGreen { vortex_size: l } => {
                Some(((x / l).floor() as i64, (y / l).floor() as i64))
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all_flows() -> Vec<Flow> {
        [
            FlowSpec::Shear,
            FlowSpec::TaylorGreen { vortex_size: 18.0 },
            FlowSpec::TaylorCouette { clockwise: true },
            FlowSpec::Poiseuille { half_width: 5.0 },
            FlowSpec::Extensional,
        ]
        .iter()
        .map(|s| Flow::new(s, 1.3, (4.0, 7.0)))
        .collect()
    }

    #[test]
    fn gradients_match_finite_differences_and_flows_are_divergence_free() {
        let h = 1e-6;
        for f in all_flows() {
            for &(x, y) in &[(4.0, 7.0), (1.1, -2.3), (9.5, 3.3)] {
                let g = f.gradient(x, y);
                let (xp, xm) = (f.velocity(x + h, y), f.velocity(x - h, y));
                let (yp, ym) = (f.velocity(x, y + h), f.velocity(x, y - h));
                let fd = [
                    [(xp.0 - xm.0) / (2.0 * h), (yp.0 - ym.0) / (2.0 * h)],
                    [(xp.1 - xm.1) / (2.0 * h), (yp.1 - ym.1) / (2.0 * h)],
                ];
                for i in 0..2 {
                    for j in 0..2 {
                        assert!(
                            (g[i][j] - fd[i][j]).abs() < 1e-7,
                            "{:?} at ({x},{y}) [{i}][{j}]",
                            f.spec
                        );
                    }
                }
                assert!((g[0][0] + g[1][1]).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn rate_scales_match_the_contract() {
        // Taylor–Couette: shear rate 2|a|/r0² = Ca at the start; the paper's a = −40 at r0 = 10.
        let tc = Flow::new(
            &FlowSpec::TaylorCouette { clockwise: true },
            0.8,
            (10.0, 0.0),
        );
        assert!((tc.circulation + 40.0).abs() < 1e-12);
        // Taylor–Green: |∇v| at a vortex centre equals γ̇, time unit π/γ̇, reference is the cell centre.
        let tg = Flow::new(
            &FlowSpec::TaylorGreen { vortex_size: 18.0 },
            17.0,
            (4.5, 9.0),
        );
        assert_eq!(tg.reference, Reference::Point(9.0, 9.0));
        assert!((tg.gradient(9.0, 9.0)[0][1] + 17.0).abs() < 1e-12);
        assert!((tg.time_unit() - PI / 17.0).abs() < 1e-15);
        // Poiseuille: wall shear 2U/w = Ca.
        let p = Flow::new(&FlowSpec::Poiseuille { half_width: 5.0 }, 2.0, (0.0, 0.0));
        assert!((p.gradient(0.0, 5.0)[0][1] + 2.0).abs() < 1e-12);
    }

    #[test]
    fn flow_line_curvature_of_a_circular_flow_is_one_over_radius() {
        let tc = Flow::new(
            &FlowSpec::TaylorCouette { clockwise: false },
            1.0,
            (3.0, 0.0),
        );
        let k = tc.flow_line_curvature(0.0, 2.0).unwrap();
        assert!((k - 0.5).abs() < 1e-12, "{k}");
        let shear = Flow::new(&FlowSpec::Shear, 1.0, (0.0, 0.0));
        assert_eq!(shear.flow_line_curvature(0.3, 1.0), Some(0.0));
    }

    #[test]
    fn frame_is_undefined_at_a_vortex_centre() {
        let tg = Flow::new(
            &FlowSpec::TaylorGreen { vortex_size: 18.0 },
            17.0,
            (4.5, 9.0),
        );
        assert_eq!(tg.frame_angle((9.0, 9.0), 1e-2), None);
        let a = tg.frame_angle((4.5, 9.0), 1e-2).unwrap();
        assert!(
            (a + PI / 2.0).abs() < 1e-12,
            "flow at the default start points down: {a}"
        );
    }
}
