//! Contact between vesicles: the gap monitor ([`pair_gap`], [`all_gaps`]), the crossing test
//! ([`curves_cross`]) and the short-range repulsion ([`repulsion`]) with its law
//! ([`ContactLaw`]).
//!
//! The continuous problem never lets two vesicles touch (lubrication); the discrete one can, so
//! a suspension run (physics contract, "Many vesicles") adds a repulsion to the traction jump f
//! and reports its range, strength and the minimum gap over time
//! (`notes/suspension-design.md` §4).
//!
//! **Units** (physics contract): R = √(A/π) = 1, κ = 1, η0 = 1, so lengths are in R, the force
//! density f (force the membrane exerts on the fluid per unit length, `u = v∞ + S[f]`) is in
//! κ/R³, and the capillary number Ca = η0 γ̇ R³/κ is the viscous traction scale η0 γ̇ in those
//! units; the bending traction scale is κ/R³ = 1.
//!
//! **Two spacings.** The contact range is set by the *node spacing* h = L0/N (initial length
//! over N, a length in R, fixed for a run because the membrane is inextensible). It is not
//! [`Geometry::h`], which is the quadrature step 2π/N in the parameter α.
//!
//! Cost per pair (measured by the ignored test `gap::tests::cost_per_pair`, release build, on
//! the shared 2-core machine): see [`pair_gap_boxed`] and [`repulsion`]. Pairs whose bounding boxes are more
//! than [`FAR`] apart cost O(1) once the boxes are known ([`BoundingBox`]; [`all_gaps`] and
//! [`repulsion`] compute each box once, O(N)).

mod crossing;
mod gap;
mod repulsion;

pub use crossing::curves_cross;
pub use gap::{Gap, all_gaps, pair_gap, pair_gap_boxed};
pub use repulsion::repulsion;

use crate::curve::geometry::Geometry;

/// Default range factor: δ_ij = 0.5 · max(h_i, h_j) (Ves2Dpy's `eta = 0.5 * length / N`).
pub const DEFAULT_RANGE: f64 = 0.5;

/// Default strength F* (design §4.2): W = F*·max(Ca, 1)/(√8 δ^{3/2}).
pub const DEFAULT_STRENGTH: f64 = 10.0;

/// Pairs whose bounding boxes are farther apart than this (in R) are never near contact: the
/// gap monitor reports the box distance, a lower bound, without looking at the nodes.
pub const FAR: f64 = 5.0;

/// A scene's optional overrides of the contact law (`None`: the default).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactOverrides {
    /// Range factor: δ in units of the larger node spacing of the pair (default
    /// [`DEFAULT_RANGE`]).
    pub range: Option<f64>,
    /// F*, dimensionless (default [`DEFAULT_STRENGTH`]).
    pub strength: Option<f64>,
}

/// The repulsion law of one pair of vesicles (i, j):
///
/// f_rep,i(x) = W ∮_{γ_j} (δ − ρ)₊ (x − y)/ρ ds_y,  ρ = |x − y|, x on γ_i,
///
/// with `range` δ (in R) and `strength` W (in κ R^{−9/2}, so that W δ^{3/2} is a force
/// density in κ/R³). Central and antisymmetric: f_rep,j is the same integral with i and j
/// exchanged, so the pair's net force and torque vanish; it is −δE/δX of
/// E = (W/2) ∬ (δ − ρ)₊² ds_x ds_y. Fixed for a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactLaw {
    /// δ, in R: the force vanishes (exactly) for ρ ≥ δ.
    pub range: f64,
    /// W, in κ R^{−9/2}.
    pub strength: f64,
}

impl ContactLaw {
    /// The law of a pair whose node spacings are `h_a`, `h_b` (h = L0/N, in R; see
    /// [`node_spacing`]) at capillary number `capillary`:
    ///
    /// δ = r·max(h_a, h_b), W = F*·max(Ca, 1)/(√8 δ^{3/2}),
    ///
    /// r = `overrides.range` or 0.5, F* = `overrides.strength` or 10 (design §4.2). The design
    /// motivates W by "peak force density ≈ F*·max(Ca, 1)"; what this W gives is smaller and
    /// shrinks like √δ, because the integral at one point covers only the source points within
    /// δ, a patch of width ~2δ, not the ~2√(2Rδ) over which the two curves are within δ.
    /// Measured (`repulsion::tests::peak_force_density_pushes_apart`, two unit circles at gap
    /// δ/2 with facing nodes): peak |f| = W δ² = √(δ/8) F*·max(Ca, 1), 0.111 at N = 32, 0.078 at
    /// 64, 0.055 at 128; the continuous integral is 0.445 W δ² at N = 32's δ. A law whose peak
    /// is F*·max(Ca, 1) whatever δ would be W = F*·max(Ca, 1)/(c δ²), c ≈ 0.45 — not adopted:
    /// the formula is the design's. Cost O(1).
    pub fn new(h_a: f64, h_b: f64, capillary: f64, overrides: ContactOverrides) -> Self {
        let r = overrides.range.unwrap_or(DEFAULT_RANGE);
        let f_star = overrides.strength.unwrap_or(DEFAULT_STRENGTH);
        let range = r * h_a.max(h_b);
        let strength = f_star * capillary.max(1.0) / (8f64.sqrt() * range.powf(1.5));
        Self { range, strength }
    }
}

/// Node spacing h = L0/N of a vesicle of initial length `initial_length` (in R) on `n` nodes.
pub fn node_spacing(initial_length: f64, n: usize) -> f64 {
    initial_length / n as f64
}

/// Axis-aligned bounding box of a curve's nodes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundingBox {
    /// Smallest node x.
    pub min_x: f64,
    /// Largest node x.
    pub max_x: f64,
    /// Smallest node y.
    pub min_y: f64,
    /// Largest node y.
    pub max_y: f64,
}

impl BoundingBox {
    /// The box of the nodes of `g`. Cost O(N).
    pub fn of(g: &Geometry) -> Self {
        let fold = |v: &[f64]| {
            v.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
                    (lo.min(x), hi.max(x))
                })
        };
        let (min_x, max_x) = fold(&g.x);
        let (min_y, max_y) = fold(&g.y);
        Self {
            min_x,
            max_x,
            min_y,
            max_y,
        }
    }

    /// Euclidean distance between two boxes (0 when they overlap): a lower bound of every
    /// node–node distance between the two curves (every node lies in its box). Cost O(1).
    pub fn distance(&self, other: &Self) -> f64 {
        let dx = (other.min_x - self.max_x)
            .max(self.min_x - other.max_x)
            .max(0.0);
        let dy = (other.min_y - self.max_y)
            .max(self.min_y - other.max_y)
            .max(0.0);
        dx.hypot(dy)
    }
}

#[cfg(test)]
pub(crate) mod testing {
    //! Test curves.
    use crate::curve::geometry::Geometry;
    use crate::curve::spectral::{Spectral, nodes};

    /// Ellipse with semi-axes (a, b), long axis at `phi`, centred at `c`, on `n` nodes sampled
    /// in its angle parameter t shifted by `phase` (counter-clockwise).
    pub fn ellipse(n: usize, a: f64, b: f64, phi: f64, c: (f64, f64), phase: f64) -> Geometry {
        let (cs, sn) = (phi.cos(), phi.sin());
        let t: Vec<f64> = nodes(n).iter().map(|t| t + phase).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|&t| c.0 + cs * a * t.cos() - sn * b * t.sin())
            .collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| c.1 + sn * a * t.cos() + cs * b * t.sin())
            .collect();
        Geometry::new(&x, &y, &Spectral::new(n))
    }

    /// Circle of radius `r` centred at `c`, node 0 at angle `phase`.
    pub fn circle(n: usize, r: f64, c: (f64, f64), phase: f64) -> Geometry {
        ellipse(n, r, r, 0.0, c, phase)
    }
}
