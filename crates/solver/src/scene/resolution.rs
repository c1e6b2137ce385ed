//! The `resolution` of a scene: N, the time step (fixed or adaptive), the order and the
//! low-resolution aids, written explicitly or as a named [`Preset`] with overrides.
//!
//! ```
//! use vesphase_solver::{Preset, Resolution};
//! let r: Resolution = serde_json::from_str(r#"{"preset": "fast", "points": 48}"#).unwrap();
//! assert_eq!(r.points, 48);
//! assert_eq!(r.tolerance, Preset::Fast.resolution().tolerance);
//! ```

use crate::curve::redistribute::Density;
use serde::{Deserialize, Serialize};

/// Discretisation of one run.
///
/// In a scene file either explicit — `points` and `dt` (a fixed step) or `tolerance` (an
/// adaptive step, with `dt` its upper bound) — or a named [`Preset`] with any field
/// overriding it: `{"preset": "balanced"}`, `{"preset": "fast", "points": 48}`. The resolved
/// values are what is serialized (with the preset's name, for the record), so a written
/// scene reads back to the same numerics.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ResolutionFile")]
pub struct Resolution {
    /// The preset these values started from, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<Preset>,
    /// Membrane nodes N: even, at least 16.
    pub points: usize,
    /// Time step, in the flow's time unit: the fixed step, or with `tolerance` the largest
    /// step the adaptive control may take.
    pub dt: f64,
    /// Adaptive time stepping ([`crate::stepping::adaptive`]): the area and length error a run may
    /// accumulate over its whole duration. `None`: the fixed step `dt`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// Time-stepping order: 1 (semi-implicit Euler), 2 (SBDF2 with extrapolated geometry) or
    /// 3 (SBDF3, [`crate::stepping::sbdf`]).
    pub order: u8,
    /// After each step, restore the initial area and length by the smallest normal
    /// displacement ([`crate::curve::correction`]). Off by default.
    pub area_length_correction: bool,
    /// After each step, move the nodes along the membrane to equal arclength
    /// ([`crate::curve::redistribute`]); the material marker is tracked through it. On by default:
    /// without it tank-treading bunches the nodes and coarse runs blow up.
    pub redistribute: bool,
    /// The node density redistribution moves to ([`crate::curve::redistribute::Density`]):
    /// `curvature` (default; nodes denser where the membrane is curved, as on the start
    /// ellipse) or `arclength` (equal spacing).
    pub redistribute_density: Density,
    /// After a redistribution, remove the Fourier modes above N/3 of the resampled nodes
    /// ([`crate::curve::filter::low_pass`]); on by default.
    pub redistribute_filter: bool,
    /// After every step, damp the top Fourier modes of the nodes with the exponential filter
    /// of Hou & Li ([`crate::curve::filter::smooth`]): grid-scale zig-zags are not physics, and at high
    /// Ca nothing else damps them. On by default.
    pub shape_filter: bool,
    /// Form the geometry's products with derivatives in the implicit step on `anti_alias`·N
    /// points and truncate back ([`crate::curve::antialias`]); 1 (default): at the nodes.
    pub anti_alias: usize,
    /// Order 3 only: θ, the weight of SBDF3's coefficients against SBDF2's on the same three
    /// time levels ([`crate::stepping::sbdf::blended_weights`]); `None` is 1, SBDF3 itself.
    /// θ = 1/2, the mean of the two schemes, is formally second order; on the slow tumblers
    /// measured the two schemes' drift errors are of opposite sign and nearly equal size, so
    /// the mean's is 20 × smaller at Δt = 10⁻², but at Ca ≤ 0.036 it is not
    /// (docs/speed-accuracy.md, "Higher order"). Written only when given, so the keys of
    /// other scenes are unchanged.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sbdf3_weight: Option<f64>,
    /// How the implicit step's 3N × 3N system is solved ([`LinearSolver`]): `gmres` (default)
    /// or `direct`, the reference. Written only when not the default, so the keys of scenes
    /// written before it existed are unchanged.
    #[serde(default, skip_serializing_if = "LinearSolver::is_default")]
    pub linear_solver: LinearSolver,
}

/// The solve of the implicit step's block system ([`crate::stepping::stepper`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LinearSolver {
    /// GMRES preconditioned by the LU of an earlier step's system, refactorised when GMRES
    /// needs more than [`crate::stepping::stepper::MAX_ITERATIONS`] iterations
    /// ([`crate::stepping::stepper::Stepper::solve_preconditioned`]); agrees with `direct` to 10⁻¹² of a
    /// step's displacement.
    #[default]
    Gmres,
    /// Assemble and LU-factorise the system at every step: the reference.
    Direct,
}

impl LinearSolver {
    /// Whether this is the default (`gmres`).
    pub fn is_default(&self) -> bool {
        *self == LinearSolver::default()
    }
}

/// A named resolution: N, the adaptive tolerance and the low-resolution aids, chosen from the
/// measurements of `vesphase accuracy` (docs/speed-accuracy.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Preset {
    /// N = 32, tolerance 1e-2, steps up to 5e-3: the cheapest setting that keeps the labels.
    Fast,
    /// N = 48, tolerance 1e-3, steps up to 5e-3: the sweep default. Issue #12: SBDF2 at a
    /// fixed Δt = 5e-3 stays within 5.5e-3 R in d and 2.9° in θ of `accurate` after 30 time
    /// units on eight Taylor–Green scenes spanning the grid (1e-2: 2.5e-2 R and 13°; 2e-2 fails
    /// on three); on ten label scenes and the sweep's seven completing hard points this preset
    /// gives the labels of the old one (1e-3, Δt ≤ 2e-3) with 1.4–2.5 × fewer steps. A looser
    /// tolerance (5e-2) let the step sit at the cap but lost the Ca = 22.2, λ = 3.73 point's
    /// label (2 % length error), and Δt ≤ 1e-2 lost Ca = 80, λ = 13.9 (docs/speed-accuracy.md, "The preset limits").
    Balanced,
    /// N = 96, tolerance 1e-5, steps up to 1e-3 (the paper's driver: N = 96, Δt ≤ 1e-3).
    Accurate,
}

impl Preset {
    pub const ALL: [Preset; 3] = [Preset::Fast, Preset::Balanced, Preset::Accurate];

    /// The preset's resolution. All three use SBDF2 with the area/length correction,
    /// redistribution to the curvature density and the shape filter.
    pub fn resolution(self) -> Resolution {
        let (points, dt, tolerance) = match self {
            Preset::Fast => (32, 5e-3, 1e-2),
            Preset::Balanced => (48, 5e-3, 1e-3),
            Preset::Accurate => (96, 1e-3, 1e-5),
        };
        Resolution {
            preset: Some(self),
            points,
            dt,
            tolerance: Some(tolerance),
            order: 2,
            area_length_correction: true,
            redistribute: true,
            redistribute_density: Density::default(),
            redistribute_filter: true,
            shape_filter: true,
            anti_alias: 1,
            sbdf3_weight: None,
            linear_solver: LinearSolver::default(),
        }
    }

    /// The name used in scene files.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Fast => "fast",
            Preset::Balanced => "balanced",
            Preset::Accurate => "accurate",
        }
    }
}

/// Largest step of an adaptive run whose scene gives a tolerance and no `dt` (time units).
pub const DEFAULT_MAX_DT: f64 = 1e-2;

/// `resolution` as written in a scene file: every field optional, resolved by
/// [`Resolution::try_from`].
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ResolutionFile {
    preset: Option<Preset>,
    points: Option<usize>,
    dt: Option<f64>,
    tolerance: Option<f64>,
    order: Option<u8>,
    area_length_correction: Option<bool>,
    redistribute: Option<bool>,
    redistribute_density: Option<Density>,
    redistribute_filter: Option<bool>,
    shape_filter: Option<bool>,
    anti_alias: Option<usize>,
    sbdf3_weight: Option<f64>,
    linear_solver: Option<LinearSolver>,
}

impl TryFrom<ResolutionFile> for Resolution {
    type Error = String;

    fn try_from(f: ResolutionFile) -> Result<Self, String> {
        let mut r = match f.preset {
            Some(p) => p.resolution(),
            None => {
                let points = f.points.ok_or(
                    "resolution.points: required unless a preset is given (\"preset\": \"fast\" | \"balanced\" | \"accurate\")",
                )?;
                let dt = match (f.dt, f.tolerance) {
                    (Some(dt), _) => dt,
                    (None, Some(_)) => DEFAULT_MAX_DT,
                    (None, None) => {
                        return Err("resolution.dt: give a fixed step `dt` or an adaptive `tolerance` (or a preset)".into());
                    }
                };
                Resolution {
                    preset: None,
                    points,
                    dt,
                    tolerance: None,
                    order: 1,
                    area_length_correction: false,
                    redistribute: true,
                    redistribute_density: Density::default(),
                    redistribute_filter: true,
                    shape_filter: true,
                    anti_alias: 1,
                    sbdf3_weight: None,
                    linear_solver: LinearSolver::default(),
                }
            }
        };
        if let Some(n) = f.points {
            r.points = n;
        }
        if let Some(dt) = f.dt {
            r.dt = dt;
        }
        if f.tolerance.is_some() {
            r.tolerance = f.tolerance;
        }
        if let Some(o) = f.order {
            r.order = o;
        }
        if let Some(c) = f.area_length_correction {
            r.area_length_correction = c;
        }
        if let Some(c) = f.redistribute {
            r.redistribute = c;
        }
        if let Some(d) = f.redistribute_density {
            r.redistribute_density = d;
        }
        if let Some(b) = f.redistribute_filter {
            r.redistribute_filter = b;
        }
        if let Some(b) = f.shape_filter {
            r.shape_filter = b;
        }
        if let Some(l) = f.linear_solver {
            r.linear_solver = l;
        }
        if f.sbdf3_weight.is_some() {
            r.sbdf3_weight = f.sbdf3_weight;
        }
        if let Some(a) = f.anti_alias {
            if !(1..=4).contains(&a) {
                return Err(format!("resolution.anti_alias: {a} is outside 1 … 4"));
            }
            r.anti_alias = a;
        }
        Ok(r)
    }
}
