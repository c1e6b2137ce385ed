//! Dynamics: tumbling (θ winds through half-turns) against tank-treading (θ bounded while
//! the membrane marker α winds).

use crate::sample::{Context, FlowKind, Sample};
use crate::stats::{
    Primitive, fit_line, upward_crossings, weighted_mean_std, wrap_full_turn, wrap_half_turn,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Dynamics label.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dynamics {
    /// θ winds through half-turns in one sense.
    Tumbling,
    /// θ stays bounded while α winds (possibly swinging).
    TankTreading,
    /// Not enough evidence either way.
    Undetermined,
}

impl Dynamics {
    /// The serialized (snake_case) name, as `summary.csv` and `summary.json` hold it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Tumbling => "tumbling",
            Self::TankTreading => "tank_treading",
            Self::Undetermined => "undetermined",
        }
    }

    /// Whether the label says something (not `undetermined`).
    pub fn is_decided(self) -> bool {
        self != Self::Undetermined
    }
}

impl std::fmt::Display for Dynamics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// How the dynamics label was reached, with the numbers behind it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DynamicsReport {
    pub reason: String,
    /// Time span of the samples with a defined orientation frame that were analysed.
    pub analysed_duration: f64,
    /// Range of θ over the analysed samples, in half-turns (max θ − min θ)/π.
    pub theta_half_turns: f64,
    /// Net winding of α over the last half of the analysed span, in turns.
    pub alpha_turns_last_half: f64,
    /// Net winding of the marker relative to the main axis, α − θ, after the start transient
    /// (from `min_dynamics_duration` after the first analysed sample to the last), in turns:
    /// the membrane's circulation, which a rigid rotation (α and θ turning together) lacks.
    pub membrane_turns: f64,
    /// Tumbling: time per half-turn (π) of θ.
    pub tumbling_period: Option<f64>,
    /// Tank-treading: turns of α per time unit (last half).
    pub tank_treading_frequency: Option<f64>,
    /// Tank-treading: mean θ over the last half, wrapped to (−90°, 90°].
    pub inclination_deg: Option<f64>,
    /// Tank-treading: θ oscillation amplitude over the last half (√2 × its RMS about the mean).
    pub swing_amplitude_deg: Option<f64>,
    /// Tank-treading with a swing amplitude above the threshold.
    pub swinging: bool,
    /// Taylor–Green: time the orbit ended (d first fell below `orbit_radius` after being at
    /// 2 `orbit_radius` or more); the label rests on the samples before it and is final from
    /// then on.
    pub orbit_ended_at: Option<f64>,
}

pub(crate) struct DynamicsAnalysis {
    pub label: Dynamics,
    pub report: DynamicsReport,
    /// The label can no longer change under the rules.
    pub is_final: bool,
}

/// θ and α over the samples where the frame is defined, stitched across gaps.
///
/// Between adjacent samples the unwrapped increments are used as given. Across a gap
/// (undefined frame, or — Taylor–Green — a stretch inside the centre disc, where the frame
/// follows the tiny v∞(c) and can spin with the centroid) only the change modulo π (θ) or 2π
/// (α) is kept, since the windings inside the gap are not meaningful.
struct Angles {
    t: Vec<f64>,
    theta: Vec<f64>,
    alpha: Vec<f64>,
}

fn stitched(ctx: &Context, window: &[Sample]) -> Angles {
    let mut out = Angles {
        t: Vec::new(),
        theta: Vec::new(),
        alpha: Vec::new(),
    };
    let mut last: Option<(usize, f64, f64)> = None; // index, raw θ, raw α
    for (i, s) in window.iter().enumerate() {
        let (Some(th), Some(al)) = (s.theta_unwrapped, s.alpha_unwrapped) else {
            continue;
        };
        if !th.is_finite() || !al.is_finite() {
            continue;
        }
        if matches!(ctx.flow, FlowKind::TaylorGreen { .. })
            && ctx
                .dispersion(s)
                .is_some_and(|d| d < ctx.thresholds.center_radius)
        {
            continue;
        }
        match last {
            None => {
                out.theta.push(th);
                out.alpha.push(al);
            }
            Some((j, th0, al0)) => {
                let (dth, dal) = if j + 1 == i {
                    (th - th0, al - al0)
                } else {
                    (wrap_half_turn(th - th0), wrap_full_turn(al - al0))
                };
                let (pt, pa) = (
                    out.theta[out.theta.len() - 1],
                    out.alpha[out.alpha.len() - 1],
                );
                out.theta.push(pt + dth);
                out.alpha.push(pa + dal);
            }
        }
        out.t.push(s.t);
        last = Some((i, th, al));
    }
    out
}

fn span(x: &[f64]) -> f64 {
    let max = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    max - min
}

/// Taylor–Green: index of the first sample with d < `orbit_radius` after one with
/// d ≥ 2 `orbit_radius` (the end of the orbit: an arrival from outside, which the oscillation
/// of d within an orbit does not produce), if any.
fn orbit_end(ctx: &Context, window: &[Sample]) -> Option<usize> {
    if !matches!(ctx.flow, FlowKind::TaylorGreen { .. }) {
        return None;
    }
    let r = ctx.thresholds.orbit_radius;
    let mut outside = false;
    for (i, s) in window.iter().enumerate() {
        match ctx.dispersion(s) {
            Some(d) if d >= 2.0 * r => outside = true,
            Some(d) if d >= r => {}
            Some(_) if outside => return Some(i),
            _ => {}
        }
    }
    None
}

pub(crate) fn analyse(ctx: &Context, window: &[Sample]) -> DynamicsAnalysis {
    let th = &ctx.thresholds;
    let end = orbit_end(ctx, window);
    let orbit_ended_at = end.map(|i| window[i].t);
    let window = &window[..end.unwrap_or(window.len())];
    let mut analysis = analyse_window(ctx, window);
    analysis.report.orbit_ended_at = orbit_ended_at;
    if let Some(t) = orbit_ended_at {
        analysis.is_final = true;
        analysis.report.reason = format!(
            "{} (orbit ended at t = {t:.3}: d < {} R; final, later samples ignored)",
            analysis.report.reason, th.orbit_radius
        );
    }
    analysis
}

impl DynamicsAnalysis {
    /// `undetermined`, not final: more samples may decide it.
    fn undetermined(report: DynamicsReport) -> Self {
        Self {
            label: Dynamics::Undetermined,
            report,
            is_final: false,
        }
    }
}

/// The dynamics rules (crate documentation, "Dynamics") on one window: too short a record is
/// undetermined; a θ that winds through a half-turn or more is judged by [`winding_theta`],
/// a bounded one by [`bounded_theta`].
fn analyse_window(ctx: &Context, window: &[Sample]) -> DynamicsAnalysis {
    let th = &ctx.thresholds;
    let a = stitched(ctx, window);
    let n = a.t.len();
    let mut report = DynamicsReport {
        reason: String::new(),
        analysed_duration: if n > 0 { a.t[n - 1] - a.t[0] } else { 0.0 },
        theta_half_turns: 0.0,
        alpha_turns_last_half: 0.0,
        membrane_turns: 0.0,
        tumbling_period: None,
        tank_treading_frequency: None,
        inclination_deg: None,
        swing_amplitude_deg: None,
        swinging: false,
        orbit_ended_at: None,
    };
    let duration = report.analysed_duration;
    if n < 3 || duration < th.min_dynamics_duration {
        report.reason = format!(
            "{n} samples with a defined frame over {duration:.2} < {} time units",
            th.min_dynamics_duration
        );
        return DynamicsAnalysis::undetermined(report);
    }
    let w = Windings::of(&a, duration, th.min_dynamics_duration);
    report.theta_half_turns = w.half_turns;
    report.alpha_turns_last_half = w.alpha_turns;
    report.membrane_turns = w.membrane;
    if w.half_turns >= 1.0 {
        winding_theta(report, &a, &w)
    } else {
        bounded_theta(ctx, report, &a, &w)
    }
}

/// How far the angles of a window (at least three samples) wind: the numbers the rules read.
struct Windings {
    /// Time span of the window.
    duration: f64,
    /// Range of θ in half-turns.
    half_turns: f64,
    /// Index of the first sample of the last half of the span.
    mid: usize,
    /// Net winding of α over the last half, in turns.
    alpha_turns: f64,
    /// Net winding of α − θ after the start transient, in turns.
    membrane: f64,
}

impl Windings {
    /// The windings of `a` over `duration`, the start transient lasting `transient`.
    fn of(a: &Angles, duration: f64, transient: f64) -> Self {
        let n = a.t.len();
        let half_turns = span(&a.theta) / PI;
        let mid = a.t.partition_point(|&t| t < a.t[0] + 0.5 * duration);
        let all = &a.alpha[mid..];
        let alpha_turns = (all[all.len() - 1] - all[0]).abs() / (2.0 * PI);
        let k = a.t.partition_point(|&t| t < a.t[0] + transient).min(n - 1);
        let membrane =
            ((a.alpha[n - 1] - a.theta[n - 1]) - (a.alpha[k] - a.theta[k])).abs() / (2.0 * PI);
        Self {
            duration,
            half_turns,
            mid,
            alpha_turns,
            membrane,
        }
    }
}

/// θ wound through a half-turn or more. "Winds through π or more, in one sense, repeatedly"
/// (physics contract): tumbling takes two half-turns, final at three. A single flip followed
/// by a locked orientation is not tumbling (the paper's Fig. 1d does that:
/// docs/reproducing.md).
fn winding_theta(mut report: DynamicsReport, a: &Angles, w: &Windings) -> DynamicsAnalysis {
    let (half_turns, duration) = (w.half_turns, w.duration);
    if half_turns >= 2.0 {
        report.tumbling_period = tumbling_period(&a.t, &a.theta);
        let settled = half_turns >= 3.0;
        report.reason = format!(
            "θ wound through {half_turns:.2} half-turns in {duration:.1} time units{}",
            if settled { " (settled: ≥ 3)" } else { "" }
        );
        return DynamicsAnalysis {
            label: Dynamics::Tumbling,
            report,
            is_final: settled,
        };
    }
    report.reason = format!(
        "θ completed one half-turn ({half_turns:.2}) but not repeatedly (tumbling needs two)"
    );
    DynamicsAnalysis::undetermined(report)
}

/// θ stayed within a half-turn. Undetermined while θ still ranges widely over the last half,
/// while the membrane has not wound enough to tell tank-treading from a rigid rotation, or
/// (shear) while θ is still on its way to a flip ([`flip_ahead`]); otherwise tank-treading,
/// with its inclination, swing and frequency over the last half ([`tank_treading`]).
fn bounded_theta(
    ctx: &Context,
    mut report: DynamicsReport,
    a: &Angles,
    w: &Windings,
) -> DynamicsAnalysis {
    let th = &ctx.thresholds;
    let (half_turns, membrane, alpha_turns) = (w.half_turns, w.membrane, w.alpha_turns);
    let (tl, thl) = (&a.t[w.mid..], &a.theta[w.mid..]);
    let late_range = span(thl) / PI;
    if late_range > 0.5 {
        report.reason = format!(
            "θ has not completed a half-turn ({half_turns:.2} of one) but ranges over {late_range:.2} \
             of one in the last half: neither bounded nor tumbling yet"
        );
        return DynamicsAnalysis::undetermined(report);
    }
    if membrane < th.min_membrane_turns || tl.len() < 3 {
        report.reason = format!(
            "θ bounded ({half_turns:.2} half-turns) but the membrane (α − θ) wound only {membrane:.2} turns \
             after the start transient ({alpha_turns:.2} turns of α over the last half)"
        );
        return DynamicsAnalysis::undetermined(report);
    }
    let (mean, std) = whole_cycle_mean_std(tl, thl);
    let amplitude = (2.0f64.sqrt() * std).to_degrees();
    if matches!(ctx.flow, FlowKind::Shear) && amplitude <= th.swing_amplitude_deg {
        if let Some(why) = flip_ahead(tl, thl) {
            report.reason = format!(
                "θ bounded ({half_turns:.2} half-turns) so far, but {why}: a tumbler slowing \
                 by its flip near the transition looks bounded for a long time"
            );
            return DynamicsAnalysis::undetermined(report);
        }
    }
    tank_treading(ctx, report, a, w, mean, amplitude)
}

/// Tank-treading: θ bounded about `mean` with the swing `amplitude` (degrees) while the
/// membrane winds; α's rate over the last half is the frequency. Final once bounded for
/// `long_duration`.
fn tank_treading(
    ctx: &Context,
    mut report: DynamicsReport,
    a: &Angles,
    w: &Windings,
    mean: f64,
    amplitude: f64,
) -> DynamicsAnalysis {
    let th = &ctx.thresholds;
    let (half_turns, membrane, alpha_turns) = (w.half_turns, w.membrane, w.alpha_turns);
    report.inclination_deg = Some(wrap_half_turn(mean).to_degrees());
    report.swing_amplitude_deg = Some(amplitude);
    report.swinging = amplitude > th.swing_amplitude_deg;
    report.tank_treading_frequency =
        fit_line(&a.t[w.mid..], &a.alpha[w.mid..]).map(|f| f.slope.abs() / (2.0 * PI));
    let settled = w.duration >= th.long_duration;
    report.reason = format!(
        "θ bounded ({half_turns:.2} half-turns) while the membrane (α − θ) wound {membrane:.2} turns after \
         the start transient ({alpha_turns:.2} turns of α over the last half){}{}",
        if report.swinging { ", swinging" } else { "" },
        if settled {
            " (settled: bounded for a long time)"
        } else {
            ""
        }
    );
    DynamicsAnalysis {
        label: Dynamics::TankTreading,
        report,
        is_final: settled,
    }
}

/// Shear: whether a steady-looking θ is still on its way to a flip. Below the critical λ the
/// inclination relaxes to its fixed point θ* > 0, geometrically; just above it θ creeps
/// towards the flow direction past where θ* was (the ghost of the fixed point) and then turns
/// over, after a time that grows without bound at the transition. The window (the last half)
/// is cut into thirds with mean inclinations m₁, m₂, m₃; a geometric approach with ratio
/// r = (m₃ − m₂)/(m₂ − m₁) ∈ [0, 0.9) has the limit θ∞ = m₃ + (m₃ − m₂) r/(1 − r). θ counts as
/// settled when it hardly moves any more (|m₃ − m₂| within 1 % of |m₃|, 10⁻⁴ rad, or three
/// standard errors of the difference of two means, from θ's scatter about them), or when
/// m₁, m₃ and θ∞ have one sign and |θ∞| ≥ |m₃|/2 (a θ that crossed the flow direction within
/// the window is on its way over). Otherwise returns why not. Cost O(n).
fn flip_ahead(t: &[f64], theta: &[f64]) -> Option<String> {
    let n = t.len();
    let (a, z) = (t[0], t[n - 1]);
    let cut = |k: f64| t.partition_point(|&x| x < a + k * (z - a) / 3.0);
    let (c1, c2) = (cut(1.0), cut(2.0));
    if c1 < 2 || c2 - c1 < 2 || n - c2 < 2 {
        return None;
    }
    // About the inclination's own branch: θ near 0 mod π, wrapped once for the whole window.
    let shift = theta[n - 1] - wrap_half_turn(theta[n - 1]);
    let theta: Vec<f64> = theta.iter().map(|x| x - shift).collect();
    let thirds = [&theta[..c1], &theta[c1..c2], &theta[c2..]];
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    let m: Vec<f64> = thirds.iter().map(|x| mean(x)).collect();
    // Scatter about each third's own line would hide a drift; about its mean it is an upper
    // bound on the noise, which errs towards "settled" only for a noisy series.
    let var = thirds
        .iter()
        .zip(&m)
        .map(|(x, mu)| x.iter().map(|v| (v - mu).powi(2)).sum::<f64>() / (x.len() - 1) as f64)
        .fold(0.0, f64::max);
    let shortest = thirds.iter().map(|x| x.len()).min().unwrap_or(1) as f64;
    let noise = 3.0 * (2.0 * var / shortest).sqrt();
    let level = m[2];
    let (d1, d2) = (m[1] - m[0], m[2] - m[1]);
    if d2.abs() <= (0.01 * level.abs()).max(1e-4).max(noise) {
        return None;
    }
    let r = if d1 != 0.0 { d2 / d1 } else { f64::INFINITY };
    let limit = (0.0..0.9).contains(&r).then(|| level + d2 * r / (1.0 - r));
    match limit {
        Some(l) if l * level > 0.0 && m[0] * level > 0.0 && l.abs() >= 0.5 * level.abs() => None,
        Some(l) => Some(format!(
            "its mean over the last third, {:.4}°, is still moving ({:+.2e} rad from the third \
             before, {r:.2} times the change before that) towards a limit of {:.4}°",
            level.to_degrees(),
            d2,
            l.to_degrees()
        )),
        None => Some(format!(
            "its mean over the last third, {:.4}°, is still moving ({:+.2e} rad from the third \
             before, {r:.2} times the change before that: not settling)",
            level.to_degrees(),
            d2
        )),
    }
}

/// Time mean and RMS deviation of θ over the whole swing cycles it contains (between its first
/// and last upward crossings of the mean, with hysteresis), so that a swing does not bias the
/// mean by its leftover part-cycle; over all samples when there is less than one cycle.
fn whole_cycle_mean_std(t: &[f64], theta: &[f64]) -> (f64, f64) {
    let (m0, s0) = weighted_mean_std(t, theta);
    let r: Vec<f64> = theta.iter().map(|x| x - m0).collect();
    let b = upward_crossings(t, &r);
    if b.len() < 2 || s0 == 0.0 {
        return (m0, s0);
    }
    let (a, z) = (b[0], b[b.len() - 1]);
    let mean = Primitive::new(t, theta).mean(a, z);
    let sq: Vec<f64> = theta.iter().map(|x| (x - mean) * (x - mean)).collect();
    let var = Primitive::new(t, &sq).mean(a, z);
    (mean, var.max(0.0).sqrt())
}

/// Time per half-turn: first-passage times of θ through θ₀ ± kπ in its dominant sense; the
/// mean spacing of the marks after the first (which may include a start transient), or the
/// time to the first mark when there is only one.
fn tumbling_period(t: &[f64], theta: &[f64]) -> Option<f64> {
    let sense = fit_line(t, theta)?.slope.signum();
    let mut marks = Vec::new();
    let mut next = 1.0;
    for i in 1..t.len() {
        let (a, b) = (
            sense * (theta[i - 1] - theta[0]),
            sense * (theta[i] - theta[0]),
        );
        while b >= next * PI {
            let level = next * PI;
            let w = if b > a {
                ((level - a) / (b - a)).clamp(0.0, 1.0)
            } else {
                1.0
            };
            marks.push(t[i - 1] + w * (t[i] - t[i - 1]));
            next += 1.0;
        }
    }
    match marks.len() {
        0 => None,
        1 => Some(marks[0] - t[0]),
        k => Some((marks[k - 1] - marks[0]) / (k - 1) as f64),
    }
}
