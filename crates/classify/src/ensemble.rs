//! Labels of a crowd: what the vesicles of one suspension do together.
//!
//! Each vesicle keeps its own [`Verdict`] (the one-vesicle rules, from its own reference
//! point). On top of them, for the ensemble and for each class of a mixture:
//!
//! - **fractions** of the vesicles labelled inward, outward, `none` and undetermined, and
//!   tumbling and tank-treading — each a count over M, whose binomial σ is √(f(1 − f)/M);
//! - **the drift rate** r̄, the mean over the vesicles of each one's drift r_i: the least-squares
//!   slope of its dispersion d_i(t) averaged over [`DRIFT_BLOCKS`] equal blocks of the run (one
//!   estimator for every vesicle, whether or not its own classifier could fit a cycle-averaged
//!   trend), with the standard error σ_i of that slope corrected for lag-1 autocorrelation of
//!   the block means (Santer et al. 2000). Its σ is the larger of the spread over vesicles,
//!   s/√M, and the propagated time noise, √(Σ σ_i²)/M: "over vesicles and time";
//! - **the ensemble migration label**, the one-vesicle rule applied to r̄ and its σ: inward or
//!   outward where |r̄| exceeds [`Thresholds::significance`] σ and the rate threshold in force,
//!   `none` where |r̄| + `significance` σ is below that threshold, undetermined otherwise;
//! - **the ensemble dynamics label**, the label a strict majority of the vesicles carry
//!   (undetermined where none does);
//! - **the separation index** of a mixture, (r̄_0 − r̄_1)/√(σ_0² + σ_1²) over its first two
//!   classes: how many σ apart the classes drift;
//! - **spreading**: the mean squared displacement of the centroids from their starts,
//!   MSD(t) = ⟨|c_i(t) − c_i(0)|²⟩, and an effective diffusivity D = slope / 4 (two dimensions)
//!   of a line fitted to its later half, reported only where that half is linear (R² ≥
//!   [`LINEAR_R2`]). In Taylor–Green a vesicle that stays in its cell has a bounded MSD (its
//!   orbit), so D is small or not linear; hopping between cells makes it grow.
//!
//! Cost: O(M S) for M vesicles of S samples.

use crate::classifier::Verdict;
use crate::dynamics::Dynamics;
use crate::migration::Migration;
use crate::sample::{Sample, Thresholds};
use crate::stats::{fit_line, fit_trend};
use serde::{Deserialize, Serialize};

/// The later half of MSD(t) is linear, and D is reported, when its line fit has at least
/// this R².
pub const LINEAR_R2: f64 = 0.9;

/// Blocks of time a vesicle's d(t) is averaged over before its drift is fitted.
pub const DRIFT_BLOCKS: usize = 20;

/// Points of MSD(t) kept in the report (evenly thinned).
pub const MSD_POINTS: usize = 64;

/// One vesicle of the ensemble: its class, its verdict and its samples.
#[derive(Clone, Copy, Debug)]
pub struct Member<'a> {
    /// Index of its class (0 for a one-class suspension).
    pub class: usize,
    /// Its one-vesicle verdict.
    pub verdict: &'a Verdict,
    /// Its samples, at the same output times as every other member's.
    pub samples: &'a [Sample],
}

/// The labels of a crowd and the numbers behind them (module docs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnsembleReport {
    /// M, the vesicles.
    pub vesicles: usize,
    /// The ensemble migration label, from `drift_rate` and its σ.
    pub migration: Migration,
    /// The majority dynamics label.
    pub dynamics: Dynamics,
    /// r̄ (R per time unit), over every vesicle.
    pub drift_rate: Option<f64>,
    /// Its σ.
    pub drift_rate_stderr: Option<f64>,
    /// |r̄| / σ.
    pub drift_sigmas: Option<f64>,
    /// |r̄| + `significance` σ: the largest drift the ensemble is consistent with.
    pub drift_bound: Option<f64>,
    /// The rate threshold in force (R per time unit).
    pub rate_threshold: f64,
    /// Every class, in the generator's order.
    pub classes: Vec<ClassReport>,
    /// (r̄_0 − r̄_1)/√(σ_0² + σ_1²), for two classes or more.
    pub separation_index: Option<f64>,
    /// How far the centroids spread.
    pub spreading: Spreading,
}

/// One class of the ensemble.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClassReport {
    /// Its vesicles.
    pub count: usize,
    /// Fractions of them labelled inward, outward, none, undetermined.
    pub inward: f64,
    /// Outward.
    pub outward: f64,
    /// No net migration.
    pub none: f64,
    /// Not decided.
    pub undetermined: f64,
    /// Fractions tumbling and tank-treading.
    pub tumbling: f64,
    /// Tank-treading.
    pub tank_treading: f64,
    /// r̄ of the class (R per time unit).
    pub drift_rate: Option<f64>,
    /// Its σ.
    pub drift_rate_stderr: Option<f64>,
}

/// Mean squared displacement of the centroids, and the diffusivity where it grows linearly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Spreading {
    /// (t, MSD in R²), at most [`MSD_POINTS`] of them.
    pub msd: Vec<[f64; 2]>,
    /// MSD at the last sample (R²).
    pub final_msd: Option<f64>,
    /// D (R² per time unit), where the later half is linear.
    pub diffusivity: Option<f64>,
    /// Its standard error (lag-1 corrected).
    pub diffusivity_stderr: Option<f64>,
    /// R² of the line through the later half.
    pub r_squared: Option<f64>,
}

/// A drift r_i with its σ_i.
type Drift = (f64, f64);

/// The ensemble's labels and numbers. `thresholds` are the one-vesicle classifier's (its
/// significance and rate threshold). Cost O(M S).
pub fn ensemble(members: &[Member], thresholds: &Thresholds) -> EnsembleReport {
    let drifts: Vec<Option<Drift>> = members.iter().map(|m| drift(m.samples)).collect();
    let threshold = thresholds.drift_floor.max(thresholds.negligible_rate);
    let all: Vec<Drift> = drifts.iter().flatten().copied().collect();
    let (rate, sigma) = mean_drift(&all).unzip();
    let n_classes = members.iter().map(|m| m.class + 1).max().unwrap_or(0);
    let classes: Vec<ClassReport> = (0..n_classes)
        .map(|c| {
            let of: Vec<usize> = (0..members.len())
                .filter(|&i| members[i].class == c)
                .collect();
            let ds: Vec<Drift> = of.iter().filter_map(|&i| drifts[i]).collect();
            class_report(&of.iter().map(|&i| members[i]).collect::<Vec<_>>(), &ds)
        })
        .collect();
    let separation_index = match classes.as_slice() {
        [a, b, ..] => match (
            a.drift_rate,
            a.drift_rate_stderr,
            b.drift_rate,
            b.drift_rate_stderr,
        ) {
            (Some(ra), Some(sa), Some(rb), Some(sb)) if sa.hypot(sb) > 0.0 => {
                Some((ra - rb) / sa.hypot(sb))
            }
            _ => None,
        },
        _ => None,
    };
    EnsembleReport {
        vesicles: members.len(),
        migration: migration_label(rate, sigma, thresholds.significance, threshold),
        dynamics: majority_dynamics(members),
        drift_rate: rate,
        drift_rate_stderr: sigma,
        drift_sigmas: rate.zip(sigma).map(|(r, s)| r.abs() / s),
        drift_bound: rate
            .zip(sigma)
            .map(|(r, s)| r.abs() + thresholds.significance * s),
        rate_threshold: threshold,
        classes,
        separation_index,
        spreading: spreading(members),
    }
}

/// r_i and σ_i of one vesicle: the lag-1-corrected least-squares slope of its d(t) averaged
/// over [`DRIFT_BLOCKS`] equal blocks of time (the raw samples, a tenth of a time unit apart,
/// are so correlated by the orbit that the corrected error of their slope is no error at all).
/// `None` with fewer than four blocks holding a sample.
fn drift(samples: &[Sample]) -> Option<Drift> {
    let (t, d): (Vec<f64>, Vec<f64>) = samples
        .iter()
        .filter_map(|s| s.dispersion.map(|d| (s.t, d)))
        .unzip();
    let (t0, t1) = (*t.first()?, *t.last()?);
    let width = (t1 - t0) / DRIFT_BLOCKS as f64;
    let mut blocks = vec![(0.0, 0.0, 0usize); DRIFT_BLOCKS];
    for (&ti, &di) in t.iter().zip(&d) {
        let k = (((ti - t0) / width) as usize).min(DRIFT_BLOCKS - 1);
        blocks[k] = (blocks[k].0 + ti, blocks[k].1 + di, blocks[k].2 + 1);
    }
    let (bt, bd): (Vec<f64>, Vec<f64>) = blocks
        .iter()
        .filter(|b| b.2 > 0)
        .map(|b| (b.0 / b.2 as f64, b.1 / b.2 as f64))
        .unzip();
    if bt.len() < 4 {
        return None;
    }
    let fit = fit_trend(&bt, &bd)?;
    fit.slope_stderr
        .is_finite()
        .then_some((fit.slope, fit.slope_stderr))
}

/// r̄ and its σ = max(s/√M, √(Σσ_i²)/M); `None` without a drift. With one vesicle, σ is its
/// own σ_1.
fn mean_drift(ds: &[Drift]) -> Option<Drift> {
    if ds.is_empty() {
        return None;
    }
    let m = ds.len() as f64;
    let mean = ds.iter().map(|d| d.0).sum::<f64>() / m;
    let time = ds.iter().map(|d| d.1 * d.1).sum::<f64>().sqrt() / m;
    let spread = if ds.len() > 1 {
        let var = ds.iter().map(|d| (d.0 - mean).powi(2)).sum::<f64>() / (m - 1.0);
        (var / m).sqrt()
    } else {
        0.0
    };
    Some((mean, spread.max(time)))
}

/// The one-vesicle rule on a rate and its σ (module docs).
fn migration_label(rate: Option<f64>, sigma: Option<f64>, z: f64, threshold: f64) -> Migration {
    let (Some(r), Some(s)) = (rate, sigma) else {
        return Migration::Undetermined;
    };
    if r.abs() > z * s && r.abs() > threshold {
        if r > 0.0 {
            Migration::Outward
        } else {
            Migration::Inward
        }
    } else if r.abs() + z * s < threshold {
        Migration::None
    } else {
        Migration::Undetermined
    }
}

/// The dynamics label of more than half of `members`, else undetermined.
fn majority_dynamics(members: &[Member]) -> Dynamics {
    for label in [Dynamics::Tumbling, Dynamics::TankTreading] {
        let k = members
            .iter()
            .filter(|m| m.verdict.dynamics == label)
            .count();
        if 2 * k > members.len() {
            return label;
        }
    }
    Dynamics::Undetermined
}

/// The fractions and drift of one class.
fn class_report(members: &[Member], ds: &[Drift]) -> ClassReport {
    let m = members.len().max(1) as f64;
    let share_m =
        |l: Migration| members.iter().filter(|x| x.verdict.migration == l).count() as f64 / m;
    let share_d =
        |l: Dynamics| members.iter().filter(|x| x.verdict.dynamics == l).count() as f64 / m;
    let (rate, sigma) = mean_drift(ds).unzip();
    ClassReport {
        count: members.len(),
        inward: share_m(Migration::Inward),
        outward: share_m(Migration::Outward),
        none: share_m(Migration::None),
        undetermined: share_m(Migration::Undetermined),
        tumbling: share_d(Dynamics::Tumbling),
        tank_treading: share_d(Dynamics::TankTreading),
        drift_rate: rate,
        drift_rate_stderr: sigma,
    }
}

/// MSD(t) over the members' common samples, and D from its later half.
fn spreading(members: &[Member]) -> Spreading {
    let s = members.iter().map(|m| m.samples.len()).min().unwrap_or(0);
    if s == 0 {
        return Spreading {
            msd: Vec::new(),
            final_msd: None,
            diffusivity: None,
            diffusivity_stderr: None,
            r_squared: None,
        };
    }
    let t: Vec<f64> = members[0].samples[..s].iter().map(|x| x.t).collect();
    let msd: Vec<f64> = (0..s)
        .map(|k| {
            members
                .iter()
                .map(|m| {
                    let (a, b) = (m.samples[0], m.samples[k]);
                    (b.cx - a.cx).powi(2) + (b.cy - a.cy).powi(2)
                })
                .sum::<f64>()
                / members.len() as f64
        })
        .collect();
    let half = s / 2;
    let (tl, yl) = (&t[half..], &msd[half..]);
    let r2 = fit_line(tl, yl).and_then(|f| r_squared(tl, yl, f.slope));
    let linear = r2.is_some_and(|r| r >= LINEAR_R2);
    let fit = fit_trend(tl, yl).filter(|_| linear);
    let every = s.div_ceil(MSD_POINTS).max(1);
    Spreading {
        msd: (0..s)
            .step_by(every)
            .chain(((s - 1) % every != 0).then_some(s - 1))
            .map(|k| [t[k], msd[k]])
            .collect(),
        final_msd: Some(msd[s - 1]),
        diffusivity: fit.map(|f| f.slope / 4.0),
        diffusivity_stderr: fit.map(|f| f.slope_stderr / 4.0),
        r_squared: r2,
    }
}

/// R² of the least-squares line of slope `slope` through (t, y).
fn r_squared(t: &[f64], y: &[f64], slope: f64) -> Option<f64> {
    let n = t.len() as f64;
    let (mt, my) = (t.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let total: f64 = y.iter().map(|v| (v - my).powi(2)).sum();
    let resid: f64 = t
        .iter()
        .zip(y)
        .map(|(a, b)| (b - my - slope * (a - mt)).powi(2))
        .sum();
    (total > 0.0).then(|| 1.0 - resid / total)
}

#[cfg(test)]
mod tests;
