//! Migration: decisive events (Taylor–Green: leaving the start cell, sitting at the vortex
//! centre) and the trend of the cycle-averaged dispersion.

use crate::sample::{Context, FlowKind, Sample, Thresholds};
use crate::stats::{Primitive, TrendFit, fit_trend, quadratic_residuals, upward_crossings};
use serde::{Deserialize, Serialize};

/// Migration label.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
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

struct Trend {
    label: Migration,
    settled: bool,
    reason: String,
    whole: Option<TrendFit>,
    late: Option<TrendFit>,
    total: Option<f64>,
    bound: Option<f64>,
    relaxing: bool,
    period: Option<f64>,
    points: usize,
}

impl Trend {
    fn undetermined(reason: String) -> Self {
        Self {
            label: Migration::Undetermined,
            settled: false,
            reason,
            whole: None,
            late: None,
            total: None,
            bound: None,
            relaxing: false,
            period: None,
            points: 0,
        }
    }
}

/// Averages of d over whole oscillation cycles (or over blocks where d does not oscillate),
/// as (mid-time, mean) points, with the span they cover and the mean cycle length.
struct Averages {
    mid: Vec<f64>,
    mean: Vec<f64>,
    span: f64,
    period: Option<f64>,
    /// d never turns back over the window: its direction is not in doubt.
    monotone: bool,
}

/// The cycle averages of d with the lines fitted through them: the evidence a trend is
/// judged on.
struct Evidence {
    avg: Averages,
    /// The line through all averages.
    fit: TrendFit,
    /// The line through the later half of the averages, by time (from index `k`): the
    /// persistence check, and the rate of a relaxation; `None` with fewer than three.
    late: Option<TrendFit>,
    k: usize,
}

impl Evidence {
    /// Averages d over its cycles (or blocks) and fits both lines; why not, if it cannot.
    fn fit(t: &[f64], d: &[f64], th: &Thresholds, duration: f64) -> Result<Self, String> {
        let Some(avg) = averages(t, d, th) else {
            return Err(format!(
                "the oscillation of d does not resolve into {} whole cycles over {duration:.1} time units",
                th.min_cycles
            ));
        };
        let Some(mut fit) = fit_trend(&avg.mid, &avg.mean) else {
            return Err("cycle averages could not be fitted".into());
        };
        // A monotone d (no oscillation, as into the core of Taylor–Couette) leaves autocorrelated
        // residuals about a line only through its curvature, not through noise, and its direction
        // is certain: the correction, which guards against noise read as a trend, is not applied.
        if avg.monotone {
            fit.slope_stderr = fit.slope_stderr_iid;
        }
        let half = 0.5 * (avg.mid[0] + avg.mid[avg.mid.len() - 1]);
        let k = avg.mid.partition_point(|&m| m < half);
        let mut late = fit_trend(&avg.mid[k..], &avg.mean[k..]).filter(|_| avg.mid.len() - k >= 3);
        if let (true, Some(l)) = (avg.monotone, late.as_mut()) {
            l.slope_stderr = l.slope_stderr_iid;
        }
        Ok(Self { avg, fit, late, k })
    }

    /// Slope times the span the averages cover (R).
    fn total(&self) -> f64 {
        self.fit.slope * self.avg.span
    }

    /// The fitted numbers every reason starts with.
    fn describe(&self) -> String {
        let (avg, fit, late) = (&self.avg, self.fit, self.late);
        let what = match avg.period {
            Some(p) => format!("{} cycles of period {p:.2}", avg.mid.len()),
            None => format!("{} block means (d does not oscillate)", avg.mid.len()),
        };
        format!(
            "drift {:.3e} ± {:.1e} R per time unit ({:.1}σ, {}) over {what}; later half {}",
            fit.slope,
            fit.slope_stderr,
            fit.slope.abs() / fit.slope_stderr,
            if avg.monotone {
                "d monotone: σ of independent residuals".to_string()
            } else {
                format!(
                    "autocorrelation-corrected; {:.1e} if independent",
                    fit.slope_stderr_iid
                )
            },
            late.map_or("–".to_string(), |l| format!(
                "{:.3e} ± {:.1e}",
                l.slope, l.slope_stderr
            )),
        )
    }
}

/// When a fitted slope counts: significant beyond `z` standard errors, resolved when also
/// faster than the rate threshold `floor` (the drift floor, or the user's negligible rate).
struct Rules {
    z: f64,
    floor: f64,
}

impl Rules {
    fn significant(&self, f: &TrendFit) -> bool {
        f.slope.abs() > self.z * f.slope_stderr
    }

    fn resolved(&self, f: &TrendFit) -> bool {
        self.significant(f) && f.slope.abs() > self.floor
    }
}

/// The trend rules of the crate documentation ("Migration", steps 3–5) on one series of d:
/// a resolved and persistent drift is a migration ([`migrating`]); otherwise the judged fit,
/// the whole window's or for a relaxation its later half's, is bounded ([`not_migrating`]).
fn trend(t: &[f64], d: &[f64], th: &Thresholds) -> Trend {
    let n = t.len();
    if n < 8 {
        return Trend::undetermined(format!("only {n} dispersion samples"));
    }
    let duration = t[n - 1] - t[0];
    let e = match Evidence::fit(t, d, th, duration) {
        Ok(e) => e,
        Err(why) => return Trend::undetermined(why),
    };
    let rules = Rules {
        z: th.significance,
        floor: th.rate_threshold(),
    };
    let (fit, late) = (e.fit, e.late);
    let sense = fit.slope.signum();
    let persistent = late.is_some_and(|l| sense * l.slope >= th.persistence * fit.slope.abs());
    let relaxing = rules.resolved(&fit) && late.is_some() && !persistent;
    // The fit a `none` rests on: the whole window, or for a relaxation its later half.
    let judged = if relaxing { late } else { Some(fit) };
    let mut out = Trend {
        label: Migration::Undetermined,
        settled: false,
        reason: String::new(),
        whole: Some(fit),
        late,
        total: Some(e.total()),
        bound: judged
            .map(|f| f.slope.abs() + rules.z * f.slope_stderr)
            .filter(|b| b.is_finite()),
        relaxing,
        period: e.avg.period,
        points: e.avg.mid.len(),
    };
    let numbers = e.describe();
    if duration < th.min_trend_duration {
        out.reason = format!(
            "{numbers}; series covers {duration:.1} < {} time units",
            th.min_trend_duration
        );
    } else if rules.resolved(&fit) && persistent {
        migrating(&mut out, &e, &rules, th, &numbers);
    } else if let Some(j) = judged {
        not_migrating(&mut out, &e, j, &rules, th, &numbers);
    } else {
        out.reason = format!("{numbers}; relaxing, too few later averages to judge");
    }
    out
}

/// A resolved, persistent drift: inward or outward by its sign. Final beyond the settling
/// confidence and clear of the floor at it, over enough cycles and time, and the later half
/// significant on its own in the same sense.
fn migrating(out: &mut Trend, e: &Evidence, rules: &Rules, th: &Thresholds, numbers: &str) {
    let (fit, avg, z, floor) = (e.fit, &e.avg, rules.z, rules.floor);
    let sense = fit.slope.signum();
    out.label = if fit.slope < 0.0 {
        Migration::Inward
    } else {
        Migration::Outward
    };
    let zs = th.settle_significance;
    out.settled = fit.slope.abs() > zs * fit.slope_stderr
        && fit.slope.abs() - z * fit.slope_stderr > floor
        && avg.mid.len() >= 2 * th.min_cycles
        && (avg.span >= th.min_settle_duration || e.total().abs() >= th.settle_drift)
        && e.late.is_some_and(|l| sense * l.slope > z * l.slope_stderr);
    out.reason = format!(
        "{numbers}; significant, persistent and above {floor:.1e}{}",
        if out.settled { ", settled" } else { "" }
    );
}

/// Not a migration: `none`, bounded near zero, if the judged fit `j` is not significant or
/// not faster than the floor over a long enough span and enough effectively independent
/// averages; otherwise undetermined, the reason saying what is missing.
fn not_migrating(
    out: &mut Trend,
    e: &Evidence,
    j: TrendFit,
    rules: &Rules,
    th: &Thresholds,
    numbers: &str,
) {
    let (avg, z, floor) = (&e.avg, rules.z, rules.floor);
    let span = if out.relaxing {
        avg.mid[avg.mid.len() - 1] - avg.mid[e.k]
    } else {
        avg.span
    };
    let bound = j.slope.abs() + z * j.slope_stderr;
    let what = if out.relaxing {
        "relaxing (the later half keeps less than the persistence fraction); the later half"
    } else {
        "the drift"
    };
    if !j.slope_stderr.is_finite() || j.effective_points < th.min_cycles as f64 {
        // Too few effectively independent averages to bound anything (a smooth curve
        // through the averages, e.g. an accelerating drift, reads as autocorrelation).
        out.reason = format!(
            "{numbers}; {what} rests on {:.1} effectively independent averages (lag-1 autocorrelation {:.2}, {} needed): no bound yet",
            j.effective_points, j.lag1, th.min_cycles
        );
    } else if !rules.resolved(&j)
        && avg.span >= th.no_drift_duration
        && avg.mid.len() >= 2 * th.min_cycles
    {
        out.label = Migration::None;
        // Final once the window spans twice the `none` span and its later half shows no
        // resolved drift either (a drift building up late would).
        out.settled = avg.span >= 2.0 * th.no_drift_duration
            && e.late
                .is_some_and(|l| l.slope_stderr.is_finite() && !rules.resolved(&l));
        out.reason = format!(
            "{numbers}; no net migration: {what} is {} over {span:.1} time units, bound {bound:.2e} R per time unit{}",
            if rules.significant(&j) {
                format!("below the rate threshold {floor:.1e}")
            } else {
                format!("not significant (< {z}σ)")
            },
            if out.settled { ", settled" } else { "" }
        );
    } else if !rules.resolved(&j) {
        out.reason = format!(
            "{numbers}; {what} is not resolved (bound {bound:.2e}) but the averages span {:.1} < {} time units",
            avg.span, th.no_drift_duration
        );
    } else {
        out.reason = format!(
            "{numbers}; {what} still drifts at {:.3e} ± {:.1e}: neither a persistent migration nor bounded yet",
            j.slope, j.slope_stderr
        );
    }
}

fn averages(t: &[f64], d: &[f64], th: &Thresholds) -> Option<Averages> {
    let resid = quadratic_residuals(t, d)?;
    let prim = Primitive::new(t, d);
    let rms = (resid.iter().map(|r| r * r).sum::<f64>() / resid.len() as f64).sqrt();
    // A monotone d has no oscillation to average out, however badly a quadratic fits it (an
    // accelerating drift, as into the core of Taylor–Couette).
    let monotone = d.windows(2).all(|w| w[1] <= w[0]) || d.windows(2).all(|w| w[1] >= w[0]);
    if rms < th.oscillation_floor || monotone {
        // No oscillation worth the name: d is its own cycle average; fit block means.
        let blocks = (2 * th.min_cycles).max(4);
        let (t0, t1) = (t[0], t[t.len() - 1]);
        let w = (t1 - t0) / blocks as f64;
        let mid = (0..blocks).map(|k| t0 + (k as f64 + 0.5) * w).collect();
        let mean = (0..blocks)
            .map(|k| {
                let a = t0 + k as f64 * w;
                prim.mean(a, a + w)
            })
            .collect();
        return Some(Averages {
            mid,
            mean,
            span: t1 - t0,
            period: None,
            monotone,
        });
    }
    // Pass 1: cycles of the residual about a quadratic trend.
    let pass1 = upward_crossings(t, &resid);
    if pass1.len() < 3 {
        return None;
    }
    // Pass 2: residual about a moving average over one cycle, which follows a curved trend
    // (an accelerating drift) that a quadratic cannot.
    let mut lengths: Vec<f64> = pass1.windows(2).map(|w| w[1] - w[0]).collect();
    lengths.sort_by(f64::total_cmp);
    let period = lengths[lengths.len() / 2];
    let (t0, t1) = (t[0], t[t.len() - 1]);
    let inner: Vec<usize> = (0..t.len())
        .filter(|&i| t[i] - 0.5 * period >= t0 && t[i] + 0.5 * period <= t1)
        .collect();
    let mut bounds = pass1;
    if inner.len() >= 4 {
        let ti: Vec<f64> = inner.iter().map(|&i| t[i]).collect();
        let ri: Vec<f64> = inner
            .iter()
            .map(|&i| d[i] - prim.mean(t[i] - 0.5 * period, t[i] + 0.5 * period))
            .collect();
        let pass2 = upward_crossings(&ti, &ri);
        if pass2.len() >= bounds.len() {
            bounds = pass2;
        }
    }
    let cycles = bounds.len() - 1;
    if cycles < th.min_cycles.max(3) {
        return None;
    }
    let mid = bounds.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    let mean = bounds.windows(2).map(|w| prim.mean(w[0], w[1])).collect();
    let span = bounds[cycles] - bounds[0];
    Some(Averages {
        mid,
        mean,
        span,
        period: Some(span / cycles as f64),
        monotone: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn cycle_means_remove_oscillation() {
        let t: Vec<f64> = (0..4001).map(|i| i as f64 * 0.1).collect();
        let d: Vec<f64> = t
            .iter()
            .map(|&x| 6.0 - 0.01 * x + 0.7 * (2.0 * PI * x / 12.5).sin())
            .collect();
        let th = Thresholds::default();
        let avg = averages(&t, &d, &th).unwrap();
        let period = avg.period.unwrap();
        eprintln!(
            "cycles {} period {period:.4} span {:.2}",
            avg.mid.len(),
            avg.span
        );
        assert!((period - 12.5).abs() < 0.05);
        for (m, v) in avg.mid.iter().zip(&avg.mean) {
            assert!((v - (6.0 - 0.01 * m)).abs() < 0.01, "mean {v} at {m}");
        }
    }
}
