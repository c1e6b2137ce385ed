//! What the classifier is fed: one [`Sample`] per output time, and the [`Context`] of the run.

use serde::Serialize;

/// One output time of a simulation.
///
/// Lengths in R, time in the flow's time unit, angles in radians (unwrapped in time).
/// `None` where a quantity is undefined: no reference point (shear), or no orientation frame
/// (|v∞(c)| ≈ 0 at a vortex centre).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Sample {
    /// Time.
    pub t: f64,
    /// Distance of the vesicle centre from the reference point (R).
    pub dispersion: Option<f64>,
    /// Orientation θ of the main axis relative to v∞(c), unwrapped.
    pub theta_unwrapped: Option<f64>,
    /// Tank-treading angle α of a material marker, unwrapped.
    pub alpha_unwrapped: Option<f64>,
    /// |A − A0|/A0.
    pub area_error: f64,
    /// Centroid x (R).
    pub cx: f64,
    /// Centroid y (R).
    pub cy: f64,
}

/// The imposed flow, as far as the classifier needs it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum FlowKind {
    /// γ̇ (y, 0): no reference point, so migration is always undetermined.
    Shear,
    /// Taylor–Green vortices: square cells of side `vortex_size` (R); the start cell is centred
    /// at `cell_center` (R), which is also the reference point of the dispersion.
    TaylorGreen {
        vortex_size: f64,
        cell_center: (f64, f64),
    },
    /// (a/r) e_θ about the origin; the dispersion is the distance from the origin.
    TaylorCouette,
    /// Any other flow; migration is judged on the dispersion column if it has one.
    Other,
}

/// Every threshold of the rules, in R and in the flow's time unit. The defaults and the
/// reasons for them are listed in the crate documentation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Thresholds {
    /// Shortest analysed span (time units) for any dynamics label.
    pub min_dynamics_duration: f64,
    /// Span (time units) after which one completed half-turn of θ is enough for tumbling, and
    /// bounded θ is "bounded for a long time" (tank-treading can settle).
    pub long_duration: f64,
    /// Shortest span of dispersion data (time units) on which a trend is ever called.
    pub min_trend_duration: f64,
    /// Fewest whole oscillation cycles of d a trend is fitted on.
    pub min_cycles: usize,
    /// A trend is significant when |slope| exceeds this many standard errors.
    pub significance: f64,
    /// A trend settles the migration when |slope| exceeds this many standard errors (over
    /// twice `min_cycles` cycles and `min_settle_duration`, or `settle_drift`).
    pub settle_significance: f64,
    /// A trend counts only if the later half of the averages drifts, in the same sense, by at
    /// least this fraction of the whole window's rate (a relaxation onto a steady orbit
    /// does not).
    pub persistence: f64,
    /// The resolution's drift floor (R per time unit): the largest difference between a drift
    /// rate measured at the `balanced` preset and at a finer resolution on the slow points of
    /// the paper's grid. A rate at or below it is not resolved: `none`.
    pub drift_floor: f64,
    /// A drift slower than this (R per time unit) is negligible to the user: `none`, however
    /// significant. 0 (the default) leaves only the floor; a sweep or scene may set it (e.g.
    /// ℓ / (2 · 10⁵): half a cell in 10⁵ time units).
    pub negligible_rate: f64,
    /// A migration settles (the run may stop) only once the cycle averages span this long
    /// (time units), or have drifted `settle_drift` in all.
    pub min_settle_duration: f64,
    /// Total drift of the cycle averages (R) that settles a migration before
    /// `min_settle_duration`.
    pub settle_drift: f64,
    /// The shortest span (time units) on which a migration settles by the sequential
    /// boundary ([`Thresholds::settle_span`]): a drift more significant than
    /// `settle_significance` may settle before `min_settle_duration`, down to this span.
    /// Equal to `min_settle_duration`, the boundary is off (every migration waits for it).
    pub min_early_settle_duration: f64,
    /// No net migration: the cycle averages must span at least this long (time units);
    /// the label settles over twice this.
    pub no_drift_duration: f64,
    /// Below this RMS (R) about a quadratic, d is treated as not oscillating at all.
    pub oscillation_floor: f64,
    /// Taylor–Green: d below this (R) is "at the vortex centre".
    pub center_radius: f64,
    /// Taylor–Green: the orbit ends when d falls below this (R) after having been at twice
    /// this or more; dynamics is judged on the samples before.
    pub orbit_radius: f64,
    /// Taylor–Green: time (time units) d must stay below `center_radius` to count as sitting
    /// at the centre.
    pub center_dwell: f64,
    /// Turns the membrane must wind relative to the main axis (α − θ) after the start
    /// transient, with θ bounded, for tank-treading.
    pub min_membrane_turns: f64,
    /// θ oscillation amplitude (degrees) above which tank-treading is flagged as swinging.
    pub swing_amplitude_deg: f64,
    /// Samples from the first one with a larger relative area error on are not trusted.
    pub max_area_error: f64,
}

/// The default of [`Thresholds::min_early_settle_duration`] (time units).
pub const EARLY_SETTLE_DURATION: f64 = 200.0;

/// The `balanced` preset's measured drift floor (R per time unit), the default of
/// [`Thresholds::drift_floor`]; how it was measured is in the crate documentation.
pub const DRIFT_FLOOR: f64 = 1e-5;

impl Default for Thresholds {
    fn default() -> Self {
        Self {
            min_dynamics_duration: 10.0,
            long_duration: 100.0,
            min_trend_duration: 100.0,
            min_cycles: 4,
            significance: 3.0,
            settle_significance: 5.0,
            persistence: 0.5,
            drift_floor: DRIFT_FLOOR,
            negligible_rate: 0.0,
            min_settle_duration: 200.0,
            settle_drift: 1.0,
            min_early_settle_duration: EARLY_SETTLE_DURATION,
            no_drift_duration: 200.0,
            oscillation_floor: 0.02,
            center_radius: 0.5,
            orbit_radius: 2.0,
            center_dwell: 10.0,
            min_membrane_turns: 0.5,
            swing_amplitude_deg: 10.0,
            max_area_error: 0.01,
        }
    }
}

/// What the classifier knows about the run besides its samples.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Context {
    pub flow: FlowKind,
    pub thresholds: Thresholds,
}

impl Thresholds {
    /// The thresholds for a flow: [`Thresholds::default`], except in Taylor–Couette, where the
    /// two windows sized by the Taylor–Green orbit are shortened (`min_trend_duration` 20,
    /// `long_duration` 30; the crate documentation gives the reasons).
    pub fn for_flow(flow: &FlowKind) -> Self {
        let mut th = Self::default();
        if matches!(flow, FlowKind::TaylorCouette) {
            th.min_trend_duration = 20.0;
            th.long_duration = 30.0;
        }
        th
    }

    /// The span (time units) over which the cycle averages must reach before a drift at `z`
    /// standard errors settles: a group-sequential boundary of O'Brien–Fleming type
    /// (O'Brien & Fleming, Biometrics 35 (1979) 549). A slope's information (1/σ²) over a
    /// span T grows as T³, so the boundary z_req(T) = z_s (T_s/T)^{3/2} — z_s =
    /// `settle_significance` at the horizon T_s = `min_settle_duration` — asks of a shorter
    /// window the significance that holds the false-call rate of the one test at T_s; solved
    /// for the span, T_req(z) = T_s (z_s/z)^{2/3}, clamped to
    /// [`min_early_settle_duration`, T_s]. Cost O(1).
    ///
    /// [`min_early_settle_duration`]: Thresholds::min_early_settle_duration
    pub fn settle_span(&self, z: f64) -> f64 {
        let horizon = self.min_settle_duration;
        let floor = self.min_early_settle_duration.min(horizon);
        if z.is_nan() || z <= self.settle_significance {
            return horizon;
        }
        (horizon * (self.settle_significance / z).powf(2.0 / 3.0)).clamp(floor, horizon)
    }

    /// The rate at or below which a drift is `none` however significant: the larger of
    /// `drift_floor` and `negligible_rate` (R per time unit).
    pub fn rate_threshold(&self) -> f64 {
        self.drift_floor.max(self.negligible_rate)
    }
}

impl Context {
    /// The flow with its thresholds, [`Thresholds::for_flow`].
    pub fn new(flow: FlowKind) -> Self {
        Self {
            thresholds: Thresholds::for_flow(&flow),
            flow,
        }
    }

    /// Dispersion of a sample: the stored value, or in Taylor–Green (where the reference is
    /// known) the distance of the centroid from the start cell's centre. Shear has none.
    pub(crate) fn dispersion(&self, s: &Sample) -> Option<f64> {
        match self.flow {
            FlowKind::Shear => None,
            FlowKind::TaylorGreen { cell_center, .. } => s
                .dispersion
                .filter(|d| d.is_finite())
                .or_else(|| Some((s.cx - cell_center.0).hypot(s.cy - cell_center.1))),
            FlowKind::TaylorCouette | FlowKind::Other => s.dispersion.filter(|d| d.is_finite()),
        }
    }
}
