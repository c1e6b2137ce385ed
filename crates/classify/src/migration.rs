//! Migration: decisive events (Taylor–Green: leaving the start cell, sitting at the vortex
//! centre) and the trend of the cycle-averaged dispersion.

use crate::sample::{Context, FlowKind, Sample, Thresholds};
use serde::{Deserialize, Serialize};

/// Migration label.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Migration {
    /// Cycle-averaged d trends down, or the vesicle sits at the vortex centre.
    Inward,
    /// Cycle-averaged d trends up, or the vesicle left its starting cell.
    Outward,
    /// No net migration: over at least [`Thresholds::no_drift_duration`] the drift of
    /// cycle-averaged d is not significant, or not faster than the rate threshold (the drift
    /// floor, or the user's negligible rate); the bound is [`MigrationReport::drift_bound`].
    None,
    /// Not enough evidence either way.
    Undetermined,
}

impl Migration {
    /// The serialized (snake_case) name, as `summary.csv` and `summary.json` hold it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Inward => "inward",
            Self::Outward => "outward",
            Self::None => "none",
            Self::Undetermined => "undetermined",
        }
    }

    /// Whether the label says something (not `undetermined`).
    pub fn is_decided(self) -> bool {
        self != Self::Undetermined
    }
}

impl std::fmt::Display for Migration {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// How the migration label was reached, with the numbers behind it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MigrationReport {
    pub reason: String,
    /// First and last dispersion of the analysed samples (R, raw).
    pub start_dispersion: Option<f64>,
    pub end_dispersion: Option<f64>,
    /// Least-squares slope of the cycle-averaged d (R per time unit): the drift rate.
    pub drift_rate: Option<f64>,
    /// Its standard error, corrected for serially correlated cycle averages (lag-1
    /// autocorrelation; see the crate documentation).
    pub drift_rate_stderr: Option<f64>,
    /// The standard error as if the cycle averages were independent (for comparison).
    pub drift_rate_stderr_iid: Option<f64>,
    /// |drift_rate| / drift_rate_stderr: how many corrected standard errors from zero.
    pub drift_sigmas: Option<f64>,
    /// Slope times the span the averages cover (R).
    pub total_drift: Option<f64>,
    /// Upper confidence bound on the size of the drift the label rests on (the whole window's,
    /// or the later half's for a relaxing one), |slope| + `significance` × its corrected
    /// standard error (R per time unit): what a `none` states.
    pub drift_bound: Option<f64>,
    /// Slope over the later half of the averages (R per time unit): the persistence check.
    pub late_drift_rate: Option<f64>,
    /// Its corrected standard error.
    pub late_drift_rate_stderr: Option<f64>,
    /// The whole window drifts significantly but the later half keeps less than
    /// `persistence` of its rate: a relaxation (onto an orbit), judged on the later half.
    pub relaxing: bool,
    /// The rate below which a drift is `none` whatever its significance: the larger of
    /// `drift_floor` and `negligible_rate` (R per time unit), the threshold in force.
    pub rate_threshold: f64,
    /// Mean length of the oscillation cycles of d that were averaged over (time units);
    /// `None` where d does not oscillate (block averages) or no trend was fitted.
    pub oscillation_period: Option<f64>,
    /// Number of averages (whole cycles, or blocks) the slope was fitted on.
    pub averaged_points: usize,
    /// Taylor–Green: the centroid left the start cell.
    pub left_start_cell: bool,
    pub left_cell_at: Option<f64>,
    /// Taylor–Green: time the vesicle entered the centre disc it then stayed in.
    pub reached_center_at: Option<f64>,
}

/// A decisive Taylor–Green event: the analysis window ends at sample `index`.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Decisive {
    LeftCell { index: usize, t: f64 },
    Center { index: usize, arrived: f64 },
}

impl Decisive {
    pub fn index(&self) -> usize {
        match *self {
            Self::LeftCell { index, .. } | Self::Center { index, .. } => index,
        }
    }
}

/// The earliest decisive event in `samples`, if any.
pub(crate) fn decisive_event(ctx: &Context, samples: &[Sample]) -> Option<Decisive> {
    let FlowKind::TaylorGreen {
        vortex_size,
        cell_center,
    } = ctx.flow
    else {
        return None;
    };
    let th = &ctx.thresholds;
    let half = 0.5 * vortex_size;
    let left = samples
        .iter()
        .position(|s| (s.cx - cell_center.0).abs() > half || (s.cy - cell_center.1).abs() > half)
        .map(|index| Decisive::LeftCell {
            index,
            t: samples[index].t,
        });
    // The centre rule needs an arrival: a vesicle started inside twice the centre radius may
    // be leaving an unstable centre slowly, so there only the trend speaks.
    let start_d = samples.iter().find_map(|s| ctx.dispersion(s));
    let mut center = None;
    if start_d.is_some_and(|d| d >= 2.0 * th.center_radius) {
        let mut run_start: Option<f64> = None;
        for (index, s) in samples.iter().enumerate() {
            match ctx.dispersion(s) {
                Some(d) if d < th.center_radius => {
                    let t0 = *run_start.get_or_insert(s.t);
                    if s.t - t0 >= th.center_dwell {
                        center = Some(Decisive::Center { index, arrived: t0 });
                        break;
                    }
                }
                _ => run_start = None,
            }
        }
    }
    match (left, center) {
        (Some(a), Some(b)) => Some(if a.index() <= b.index() { a } else { b }),
        (a, b) => a.or(b),
    }
}

pub(crate) struct MigrationAnalysis {
    pub label: Migration,
    pub report: MigrationReport,
    /// The label can no longer change under the rules.
    pub is_final: bool,
}

/// Analyses the window (already cut at the decisive event, if any): the trend of d is fitted
/// and reported whatever decides the label; a decisive event decides it if there is one
/// ([`decided`]), else the trend rules.
pub(crate) fn analyse(
    ctx: &Context,
    window: &[Sample],
    decisive: Option<Decisive>,
) -> MigrationAnalysis {
    let (t, d): (Vec<f64>, Vec<f64>) = window
        .iter()
        .filter_map(|s| ctx.dispersion(s).map(|d| (s.t, d)))
        .unzip();
    let mut report = MigrationReport::empty(&d, ctx.thresholds.rate_threshold());
    if matches!(ctx.flow, FlowKind::Shear) {
        report.reason = "shear flow has no reference point: no migration to judge".into();
        return MigrationAnalysis {
            label: Migration::Undetermined,
            report,
            is_final: true,
        };
    }
    let trend = trend(&t, &d, &ctx.thresholds);
    report.record(&trend);
    match decisive {
        Some(event) => decided(event, report, &ctx.thresholds),
        None => {
            report.reason = trend.reason;
            MigrationAnalysis {
                label: trend.label,
                report,
                is_final: trend.settled,
            }
        }
    }
}

impl MigrationReport {
    /// The report before any analysis: the first and last dispersion `d` and the rate
    /// threshold in force.
    fn empty(d: &[f64], rate_threshold: f64) -> Self {
        Self {
            reason: String::new(),
            start_dispersion: d.first().copied(),
            end_dispersion: d.last().copied(),
            drift_rate: None,
            drift_rate_stderr: None,
            drift_rate_stderr_iid: None,
            drift_sigmas: None,
            total_drift: None,
            drift_bound: None,
            late_drift_rate: None,
            late_drift_rate_stderr: None,
            relaxing: false,
            rate_threshold,
            oscillation_period: None,
            averaged_points: 0,
            left_start_cell: false,
            left_cell_at: None,
            reached_center_at: None,
        }
    }

    /// The numbers of the trend fit, all but its reason.
    fn record(&mut self, trend: &Trend) {
        self.drift_rate = trend.whole.map(|f| f.slope);
        // An infinite standard error (fewer than three effectively independent averages) is
        // reported as none: the rate stands without a significance.
        let finite = |x: f64| (x.is_finite() && x > 0.0).then_some(x);
        self.drift_rate_stderr = trend.whole.and_then(|f| finite(f.slope_stderr));
        self.drift_rate_stderr_iid = trend.whole.and_then(|f| finite(f.slope_stderr_iid));
        self.drift_sigmas = trend
            .whole
            .and_then(|f| finite(f.slope_stderr).map(|e| f.slope.abs() / e));
        self.total_drift = trend.total;
        self.drift_bound = trend.bound;
        self.late_drift_rate = trend.late.map(|f| f.slope);
        self.late_drift_rate_stderr = trend.late.and_then(|f| finite(f.slope_stderr));
        self.relaxing = trend.relaxing;
        self.oscillation_period = trend.period;
        self.averaged_points = trend.points;
    }
}

/// The label a decisive Taylor–Green event gives, final: leaving the start cell is outward,
/// settling at the vortex centre inward.
fn decided(event: Decisive, mut report: MigrationReport, th: &Thresholds) -> MigrationAnalysis {
    let label = match event {
        Decisive::LeftCell { t, .. } => {
            report.left_start_cell = true;
            report.left_cell_at = Some(t);
            report.reason = format!("left its starting cell at t = {t:.3} (decisive)");
            Migration::Outward
        }
        Decisive::Center { arrived, .. } => {
            report.reached_center_at = Some(arrived);
            report.reason = format!(
                "reached the vortex centre (d < {} R) at t = {arrived:.3} and stayed {} time units (decisive)",
                th.center_radius, th.center_dwell
            );
            Migration::Inward
        }
    };
    MigrationAnalysis {
        label,
        report,
        is_final: true,
    }
}

mod trend;

use trend::{Trend, trend};
