//! The trend of a vesicle's dispersion: cycle averages of d (one per tumble or orbit, so the
//! oscillation within a cycle is not mistaken for migration), their fitted drift with its
//! standard error, and the rules that turn the evidence into a migration label.

use super::Migration;
use crate::sample::Thresholds;
use crate::stats::{Primitive, TrendFit, fit_trend, quadratic_residuals, upward_crossings};

pub(super) struct Trend {
    pub(super) label: Migration,
    pub(super) settled: bool,
    pub(super) reason: String,
    pub(super) whole: Option<TrendFit>,
    pub(super) late: Option<TrendFit>,
    pub(super) total: Option<f64>,
    pub(super) bound: Option<f64>,
    pub(super) relaxing: bool,
    pub(super) period: Option<f64>,
    pub(super) points: usize,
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
pub(super) fn trend(t: &[f64], d: &[f64], th: &Thresholds) -> Trend {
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
        && (avg.span >= th.settle_span(fit.slope.abs() / fit.slope_stderr)
            || e.total().abs() >= th.settle_drift)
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
