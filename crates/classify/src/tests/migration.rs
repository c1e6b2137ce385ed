//! Drift of the cycle-averaged dispersion, and the Taylor–Green decisive events.

use super::*;
use crate::*;
use std::f64::consts::PI;

/// A drift of `rate` R per time unit from `d0` (inward cases start at 7 R so that d stays above
/// `orbit_radius`: the vesicle still orbits at the end) under the oscillation of period 12.5 (4 per
/// orbit), with ±0.1 R noise; `modulated` adds a once-per-orbit component of 0.15 R.
fn drifting(d0: f64, rate: f64, modulated: bool, seed: u64) -> Vec<Sample> {
    let m = if modulated { 0.15 } else { 0.0 };
    let d = move |t: f64| {
        d0 + rate * t + 0.7 * (2.0 * PI * t / 12.5).sin() + m * (2.0 * PI * t / 50.0 + 0.4).sin()
    };
    tg_series(400.0, 0.1, d, 0.1, seed)
}

fn check_drift(name: &str, s: &[Sample], rate: f64, label: Migration) {
    let ctx = tg();
    let v = classify(&ctx, s);
    let m = &v.migration_report;
    let got = m.drift_rate.unwrap();
    eprintln!(
        "{name}: {} drift {got:.5} ± {:.5} R/time (true {rate}, error {:.1} %), late half {:.5}, \
         {} cycles of {:.3}; d {:.3} → {:.3}",
        v.migration,
        m.drift_rate_stderr.unwrap(),
        100.0 * (got - rate).abs() / rate.abs(),
        m.late_drift_rate.unwrap(),
        m.averaged_points,
        m.oscillation_period.unwrap(),
        m.start_dispersion.unwrap(),
        m.end_dispersion.unwrap(),
    );
    assert_eq!(v.migration, label);
    assert_eq!(v.dynamics, Dynamics::TankTreading);
    assert!((got - rate).abs() < 0.2 * rate.abs());
    assert!(m.drift_rate_stderr.unwrap() < 0.1 * rate.abs());
    assert!((m.oscillation_period.unwrap() - 12.5).abs() < 0.25);
    assert!(!m.left_start_cell);
    assert!(v.settled && v.analysis_end.is_none());

    let (stop, early, _) = early_stop(&ctx, s);
    let stop = stop.unwrap();
    eprintln!(
        "{name}: settled at t = {stop:.1} with drift {:.5}",
        early.migration_report.drift_rate.unwrap()
    );
    assert!(stop >= ctx.thresholds.min_trend_duration);
}

#[test]
fn slow_inward_drift_under_large_oscillation() {
    check_drift(
        "inward",
        &drifting(7.0, -0.01, false, 11),
        -0.01,
        Migration::Inward,
    );
    check_drift(
        "inward, orbit-modulated",
        &drifting(7.0, -0.01, true, 12),
        -0.01,
        Migration::Inward,
    );
}

#[test]
fn slow_outward_drift_under_large_oscillation() {
    check_drift(
        "outward",
        &drifting(3.0, 0.01, false, 13),
        0.01,
        Migration::Outward,
    );
    check_drift(
        "outward, orbit-modulated",
        &drifting(3.0, 0.01, true, 14),
        0.01,
        Migration::Outward,
    );
}

#[test]
fn relaxation_onto_a_steady_orbit_is_not_migration() {
    // d falls by 1.5 R in the first ~50 time units (the start transient), then orbits steadily.
    let d = |t: f64| 6.0 + 1.5 * (-t / 20.0).exp() + 0.7 * (2.0 * PI * t / 12.5).sin();
    let ctx = tg();
    // 400 time units: the whole window drifts inward far beyond 3σ, the later half does not:
    // relaxing, judged on the later half, which is bounded near zero: `none`.
    let s = tg_series(400.0, 0.1, d, 0.1, 47);
    let v = classify(&ctx, &s);
    let m = &v.migration_report;
    eprintln!("relaxation, 400: {} {}", v.migration, m.reason);
    // A line through a relaxation leaves systematic residuals (ρ₁ near 1): counted as
    // independent the averages would make the inward slope significant (> 3σ); corrected,
    // it is not. Either way the later half is bounded near zero: `none`, never a migration.
    let (rate, z) = (m.drift_rate.unwrap(), ctx.thresholds.significance);
    assert!(rate < 0.0 && rate.abs() > z * m.drift_rate_stderr_iid.unwrap());
    assert!(m.drift_rate_stderr.unwrap() > 1.5 * m.drift_rate_stderr_iid.unwrap());
    assert!(m.drift_sigmas.unwrap() < z);
    assert_eq!(v.migration, Migration::None);
    let late = m.late_drift_rate.unwrap();
    assert!(late.abs() < z * m.late_drift_rate_stderr.unwrap(), "{late}");
    assert!(late.abs() < 0.05 * rate.abs());
    assert!(!v.settled, "{}", v.reason);
    // At no time along the way is it a migration, nor does it stop early.
    let mut c = Classifier::new(ctx);
    for (i, x) in s.iter().enumerate() {
        c.push(*x);
        if i % 50 == 0 {
            let v = c.verdict();
            assert!(
                matches!(v.migration, Migration::None | Migration::Undetermined),
                "t = {}: {}",
                x.t,
                v.reason
            );
            assert!(!v.settled, "t = {}", x.t);
        }
    }
    // Twice as long: `none` settles.
    let s = tg_series(900.0, 0.1, d, 0.1, 47);
    let (stop, _, full) = early_stop(&ctx, &s);
    eprintln!(
        "relaxation, 900: stop {stop:?}; {}",
        full.migration_report.reason
    );
    assert_eq!(full.migration, Migration::None);
    assert!(stop.is_some_and(|t| t >= 2.0 * ctx.thresholds.no_drift_duration));
}

#[test]
fn significant_slow_drift_is_migration() {
    // 2e-4 R per time unit, 7000 times slower than the oscillation's own speed, and 0.1 R over
    // the window: far below any total the eye would call migration, yet many standard errors
    // from zero and the same over the later half: outward, with its rate.
    let ctx = tg();
    let rate = 2e-4;
    let d = |t: f64| 5.0 + rate * t + 0.7 * (2.0 * PI * t / 12.5).sin();
    let s = tg_series(500.0, 0.1, d, 0.1, 41);
    let (stop, early, v) = early_stop(&ctx, &s);
    let m = &v.migration_report;
    eprintln!("slow drift: {}; stop {stop:?}", m.reason);
    assert_eq!(v.migration, Migration::Outward);
    assert!((m.drift_rate.unwrap() - rate).abs() < 0.1 * rate);
    assert!(m.drift_rate_stderr.unwrap() < 0.1 * rate);
    assert!(m.drift_rate_stderr.unwrap() >= m.drift_rate_stderr_iid.unwrap());
    assert!(m.total_drift.unwrap() < 0.15);
    assert!(!m.relaxing);
    // It settles once the averages span `min_settle_duration`, well before the end.
    let stop = stop.expect("settles");
    assert!(
        (ctx.thresholds.min_settle_duration..300.0).contains(&stop),
        "{stop}"
    );
    assert_eq!(early.migration, Migration::Outward);
    // The same drift below a user's negligible rate is `none`, stating that threshold.
    let mut slow = ctx;
    slow.thresholds.negligible_rate = 5e-4;
    let v = classify(&slow, &s);
    eprintln!("negligible: {}", v.migration_report.reason);
    assert_eq!(v.migration, Migration::None);
    assert_eq!(v.migration_report.rate_threshold, 5e-4);
    assert!(
        v.migration_report
            .reason
            .contains("below the rate threshold")
    );
}

#[test]
fn correlated_cycle_averages_widen_the_standard_error() {
    // d: a steady drift plus a slow wander, an AR(1) process with one value per oscillation
    // cycle (ρ = 0.8, linearly interpolated), under the oscillation. Neighbouring cycle
    // averages then err alike: the i.i.d. slope error understates the scatter by about
    // √((1 + ρ)/(1 − ρ)) = 3; the corrected one must match the slope's true scatter, known
    // here from the model (σ_b² ≈ σ_e² (1 + ρ)/(1 − ρ) / Sxx).
    let ctx = tg();
    let (period, rho, innovation): (f64, f64, f64) = (12.5, 0.8, 0.02);
    let (duration, rate) = (2000.0, -3e-4);
    let cycles = (duration / period) as usize + 2;
    let mut slopes = Vec::new();
    let (mut corrected, mut iid) = (Vec::new(), Vec::new());
    for seed in 0..40u64 {
        let mut noise = Noise(0x9e37_79b9_7f4a_7c15 ^ (seed + 1));
        let mut wander = vec![0.0f64; cycles + 1];
        let sd = innovation / (1.0 - rho * rho).sqrt();
        wander[0] = sd * 3f64.sqrt() * noise.next();
        for k in 1..=cycles {
            wander[k] = rho * wander[k - 1] + innovation * 3f64.sqrt() * noise.next();
        }
        let w = move |t: f64| {
            let x = t / period;
            let k = x.floor() as usize;
            wander[k] + (x - k as f64) * (wander[k + 1] - wander[k])
        };
        let d = move |t: f64| 7.5 + rate * t + 0.7 * (2.0 * PI * t / period).sin() + w(t);
        let v = classify(&ctx, &tg_series(duration, 0.25, d, 0.0, seed));
        let m = &v.migration_report;
        slopes.push(m.drift_rate.unwrap());
        corrected.push(m.drift_rate_stderr.unwrap());
        iid.push(m.drift_rate_stderr_iid.unwrap());
    }
    let n = slopes.len() as f64;
    let mean = slopes.iter().sum::<f64>() / n;
    let scatter = (slopes.iter().map(|b| (b - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    // The model's value: cycle averages at spacing `period`, Sxx = Σ (t − t̄)² over them.
    let m = (duration / period) as f64;
    let sxx = period * period * m * (m * m - 1.0) / 12.0;
    let var_e = innovation * innovation / (1.0 - rho * rho);
    let model = (var_e * (1.0 + rho) / (1.0 - rho) / sxx).sqrt();
    eprintln!(
        "slope {mean:.3e} (true {rate:.1e}); scatter {scatter:.2e}, model {model:.2e}; corrected {:.2e}, iid {:.2e}",
        rms(&corrected),
        rms(&iid)
    );
    assert!((mean - rate).abs() < 3.0 * scatter / n.sqrt() + 1e-6);
    assert!((0.5..2.0).contains(&(scatter / model)), "scatter/model");
    assert!(
        (0.6..1.6).contains(&(rms(&corrected) / scatter)),
        "corrected/scatter"
    );
    assert!(rms(&iid) < 0.5 * scatter, "iid/scatter");
}

#[test]
fn accelerating_outward_drift() {
    // d grows exponentially (leaving an unstable orbit) under an oscillation of period 12.5.
    let d = |t: f64| 2.0 * (t / 250.0).exp() + 0.5 * (2.0 * PI * t / 12.5).sin();
    let s = tg_series(300.0, 0.1, d, 0.01, 17);
    let v = classify(&tg(), &s);
    let m = &v.migration_report;
    eprintln!(
        "accelerating: {} drift {:.5} ± {:.5} (mean rate {:.5})",
        v.migration,
        m.drift_rate.unwrap(),
        m.drift_rate_stderr.unwrap(),
        (d(300.0) - d(0.0)) / 300.0
    );
    assert_eq!(v.migration, Migration::Outward);
    early_stop(&tg(), &s);
}

#[test]
fn no_drift_with_large_oscillation() {
    let ctx = tg();
    let th = ctx.thresholds;
    // One period, and two periods (12.5 within an orbit of 50) with unequal cycles.
    type Dispersion = Box<dyn Fn(f64) -> f64>;
    let cases: [(&str, Dispersion); 2] = [
        (
            "single",
            Box::new(|t| 6.0 + 0.7 * (2.0 * PI * t / 12.5).sin()),
        ),
        (
            "orbit-modulated",
            Box::new(|t| {
                6.0 + 0.35 * (2.0 * PI * t / 12.5).sin() + 0.15 * (2.0 * PI * t / 50.0 + 0.4).sin()
            }),
        ),
    ];
    for (name, d) in cases {
        // 150 time units: cycle averages span less than `no_drift_duration`: undetermined.
        let short = tg_series(150.0, 0.1, &d, 0.1, 19);
        let v = classify(&ctx, &short);
        eprintln!(
            "no drift ({name}, 150): {} {}",
            v.migration, v.migration_report.reason
        );
        assert_eq!(v.migration, Migration::Undetermined);
        assert!(!v.settled);
        // 300: `none`, with its bound, not yet settled (that needs twice the span).
        let s = tg_series(300.0, 0.1, &d, 0.1, 19);
        let v = classify(&ctx, &s);
        let m = &v.migration_report;
        eprintln!(
            "no drift ({name}, 300): {} drift {:.6} ± {:.6} bound {:.6} total {:.4} R; {}",
            v.migration,
            m.drift_rate.unwrap(),
            m.drift_rate_stderr.unwrap(),
            m.drift_bound.unwrap(),
            m.total_drift.unwrap(),
            m.reason
        );
        assert_eq!(v.migration, Migration::None);
        assert!(m.drift_rate.unwrap().abs() < 0.001);
        assert!(m.drift_sigmas.unwrap() < th.significance);
        let bound = m.drift_bound.unwrap();
        assert!(bound < 1e-3, "bound {bound}");
        assert!(
            (bound - m.drift_rate.unwrap().abs() - th.significance * m.drift_rate_stderr.unwrap())
                .abs()
                < 1e-12
        );
        assert!(!v.settled, "{}", v.reason);
        assert_eq!(early_stop(&ctx, &s).0, None);
        // 500: `none` settles once the averages span 2 × `no_drift_duration`, and the
        // early-stopped run says the same.
        let s = tg_series(500.0, 0.1, &d, 0.1, 19);
        let (stop, early, full) = early_stop(&ctx, &s);
        eprintln!(
            "no drift ({name}, 500): {} settled at {stop:?}, bound {:.6}",
            full.migration,
            early.migration_report.drift_bound.unwrap()
        );
        assert_eq!(full.migration, Migration::None);
        let stop = stop.expect("settles");
        assert!(
            (2.0 * th.no_drift_duration..500.0).contains(&stop),
            "stop {stop}"
        );
    }
}

#[test]
fn too_short_series_is_undetermined() {
    let ctx = tg();
    let s = tg_series(2.0, 0.01, |t| 6.0 - 0.5 * t, 0.01, 23);
    let v = classify(&ctx, &s);
    eprintln!("too short: {}", v.reason);
    assert_eq!(v.migration, Migration::Undetermined);
    assert_eq!(v.dynamics, Dynamics::Undetermined);
    assert!(!v.settled);
    assert!(v.dynamics_report.analysed_duration < ctx.thresholds.min_dynamics_duration);
    // Fast tumbling over 2 time units is still too short to say.
    let s = shear_series(2.0, 0.01, |t| -PI * t, |t| -PI * t);
    let v = classify(&shear(), &s);
    assert_eq!(v.dynamics, Dynamics::Undetermined);
    assert!(!v.settled);
    // No samples at all.
    let v = classify(&shear(), &[]);
    assert_eq!(
        (v.migration, v.dynamics, v.settled),
        (Migration::Undetermined, Dynamics::Undetermined, false)
    );
}

#[test]
fn leaving_the_cell_is_outward_and_settled() {
    let ctx = tg();
    let d = |t: f64| 4.0 + 0.05 * t + 0.3 * (2.0 * PI * t / 12.5).sin();
    let s = tg_series(300.0, 0.1, d, 0.01, 29);
    let first_out = s
        .iter()
        .find(|s| (s.cx - CELL.0).abs() > ELL / 2.0 || (s.cy - CELL.1).abs() > ELL / 2.0)
        .unwrap()
        .t;
    let v = classify(&ctx, &s);
    let m = &v.migration_report;
    eprintln!(
        "left cell: {} at {:?} (expected {first_out}), settled {}, drift {:.4}",
        v.migration,
        m.left_cell_at,
        v.settled,
        m.drift_rate.unwrap_or(f64::NAN)
    );
    assert_eq!(v.migration, Migration::Outward);
    assert!(v.settled);
    assert!(m.left_start_cell);
    assert_eq!(m.left_cell_at, Some(first_out));
    assert_eq!(v.analysis_end, Some(first_out));
    assert_eq!(v.dynamics, Dynamics::TankTreading);
    let (stop, _, _) = early_stop(&ctx, &s);
    eprintln!("left cell: settled at t = {stop:?}");
    assert!(stop.is_some_and(|t| t <= first_out));
}

#[test]
fn sitting_at_the_vortex_centre_is_inward_and_settled() {
    let ctx = tg();
    // Spirals in from 4 R, crosses `orbit_radius` (2 R) at t = 40, enters the 0.5 R disc near
    // t = 70 and sits at 0.2 R from t = 76 on.
    let d = |t: f64| (4.0 - 0.05 * t).max(0.2) + 0.05 * (2.0 * PI * t / 12.5).sin();
    let mut s = tg_series(200.0, 0.1, d, 0.01, 31);
    for x in s.iter_mut().filter(|x| x.t > 40.0) {
        // After the orbit the vesicle co-rotates with the core: α stops winding (which alone
        // would leave tank-treading unproven over the last half), and inside the disc the
        // frame spins with the core: θ would wind. Neither may count.
        x.alpha_unwrapped = Some(0.8 * 40.0);
        if x.t > 76.0 {
            x.theta_unwrapped = Some(0.25 + PI * (x.t - 76.0));
        }
    }
    let v = classify(&ctx, &s);
    let m = &v.migration_report;
    eprintln!(
        "centre: {} arrived {:?} centred {:?} end {:?} dynamics {} ({:.2} half-turns, orbit ended {:?}): {}",
        v.migration,
        m.reached_center_at,
        v.centred,
        v.analysis_end,
        v.dynamics,
        v.dynamics_report.theta_half_turns,
        v.dynamics_report.orbit_ended_at,
        v.reason
    );
    assert_eq!(v.migration, Migration::Inward);
    assert!(v.settled);
    let arrived = m.reached_center_at.unwrap();
    assert!((arrived - 70.0).abs() < 1.5, "arrived {arrived}");
    assert_eq!(v.centred, Some(arrived));
    assert!((v.analysis_end.unwrap() - arrived - ctx.thresholds.center_dwell).abs() < 0.2);
    let orbit_end = v.dynamics_report.orbit_ended_at.unwrap();
    assert!((orbit_end - 40.0).abs() < 1.5, "orbit ended {orbit_end}");
    assert_eq!(v.dynamics, Dynamics::TankTreading);
    assert!(v.dynamics_report.analysed_duration < orbit_end);
    let (stop, early, _) = early_stop(&ctx, &s);
    assert!(stop.is_some());
    assert_eq!(early.centred, v.centred);

    // Dynamics is final once the orbit has ended, before the centre is reached.
    let upto: Vec<Sample> = s.iter().copied().filter(|x| x.t <= 60.0).collect();
    let v = classify(&ctx, &upto);
    eprintln!("centre, up to t = 60: {}", v.reason);
    assert_eq!(v.dynamics, Dynamics::TankTreading);
    assert_eq!(v.centred, None);
    assert!(v.reason.contains("orbit ended"));
}

#[test]
fn a_vesicle_that_never_orbits_is_not_centred_without_arriving() {
    // Started at 0.3 R (inside `orbit_radius` and the centre disc) and staying there: no
    // arrival, so not `centred` and no centre event; no orbit end either.
    let ctx = tg();
    let s = tg_series(120.0, 0.1, |_| 0.3, 0.01, 43);
    let v = classify(&ctx, &s);
    eprintln!("never orbits: {}", v.reason);
    assert_eq!(v.centred, None);
    assert_eq!(v.dynamics_report.orbit_ended_at, None);
    assert_eq!(v.dynamics, Dynamics::Undetermined);
}

#[test]
fn tumbling_and_outward_together() {
    // The paper's λ = 10 picture: tumbling while the cycle-averaged d grows.
    let ctx = tg();
    let mut s = tg_series(
        300.0,
        0.1,
        |t| 2.0 + 0.015 * t + 0.4 * (2.0 * PI * t / 6.0).sin(),
        0.01,
        37,
    );
    for x in &mut s {
        x.theta_unwrapped = Some(1.5 - PI * x.t / 6.0);
        x.alpha_unwrapped = Some(1.5 - PI * x.t / 6.0 - 0.1 * x.t);
    }
    let v = classify(&ctx, &s);
    eprintln!(
        "tumbling + outward: {} {} period {:.3} drift {:.5} ± {:.5}",
        v.migration,
        v.dynamics,
        v.dynamics_report.tumbling_period.unwrap(),
        v.migration_report.drift_rate.unwrap(),
        v.migration_report.drift_rate_stderr.unwrap()
    );
    assert_eq!(
        (v.migration, v.dynamics),
        (Migration::Outward, Dynamics::Tumbling)
    );
    assert!((v.migration_report.drift_rate.unwrap() - 0.015).abs() < 0.003);
    let (stop, _, _) = early_stop(&ctx, &s);
    eprintln!("tumbling + outward: settled at t = {stop:?}");
    assert!(stop.is_some());
}

#[test]
fn an_inward_vesicle_past_its_orbit_settles_only_when_centred() {
    // A spiral from 8 R at 0.065 R per time unit: the orbit ends (d < 2 R) near t = 90, before
    // tank-treading could settle on `long_duration`; the trend is settled once its averages
    // cover `min_trend_duration` (t ≈ 100), and the centre disc is entered near t = 115. Both labels are final from t ≈ 100, but the run must go on to the
    // centring so that it is reported.
    let ctx = tg();
    let d = |t: f64| {
        let r = 8.0 - 0.065 * t;
        r.max(0.2) + 0.3 * (2.0 * PI * t / 6.0).sin() * r.clamp(0.0, 1.0)
    };
    let s = tg_series(250.0, 0.1, d, 0.01, 47);
    let upto: Vec<Sample> = s.iter().copied().filter(|x| x.t <= 106.0).collect();
    let v = classify(&ctx, &upto);
    eprintln!("spiral, t ≤ 106: {}", v.reason);
    assert_eq!(
        (v.migration, v.dynamics, v.centred),
        (Migration::Inward, Dynamics::TankTreading, None)
    );
    assert!(v.dynamics_report.orbit_ended_at.is_some());
    assert!(!v.settled, "{}", v.reason);
    assert!(v.reason.contains("not yet centred"), "{}", v.reason);
    let (stop, early, full) = early_stop(&ctx, &s);
    let centred = full.centred.expect("centred");
    eprintln!("spiral: centred at {centred:.2}, settled at {stop:?}");
    assert!((centred - 115.0).abs() < 4.0, "centred at {centred}");
    assert_eq!(early.centred, Some(centred));
    assert!((stop.unwrap() - centred - ctx.thresholds.center_dwell).abs() < 0.2);
}

#[test]
fn a_monotone_accelerating_drift_is_migration_and_an_unboundable_one_is_not_none() {
    // d falls ever faster without oscillating (into the core of a Taylor–Couette flow): its
    // block means curve away from any line, so their residuals are correlated; the direction is
    // not in doubt, and the label is inward with the independent-residual σ.
    let ctx = tg();
    let s = tg_series(400.0, 0.1, |t| 7.0 - 2e-5 * t * t, 0.0, 5);
    let v = classify(&ctx, &s);
    let m = &v.migration_report;
    eprintln!("monotone: {}", m.reason);
    assert_eq!(v.migration, Migration::Inward, "{}", m.reason);
    assert_eq!(m.drift_rate_stderr, m.drift_rate_stderr_iid);
    // Noisy cycle averages that wander as one (a slow swing spanning the whole window, period
    // 800 under the 12.5 oscillation): few effectively independent averages. Whatever the
    // verdict, a `none` must state a finite bound.
    let d = |t: f64| 6.0 + 0.3 * (2.0 * PI * t / 800.0).sin() + 0.7 * (2.0 * PI * t / 12.5).sin();
    let v = classify(&ctx, &tg_series(400.0, 0.1, d, 0.05, 9));
    let m = &v.migration_report;
    eprintln!("wander: {} {}", v.migration, m.reason);
    if v.migration == Migration::None {
        assert!(m.drift_bound.is_some_and(f64::is_finite), "{}", m.reason);
    }
    assert!(m.drift_rate_stderr.is_none_or(f64::is_finite));
}

#[test]
fn the_sequential_boundary_shortens_the_settling_span_only_when_asked() {
    // Exact: T_req(z) = 200 (5/z)^{2/3}, clamped to [floor, 200]; off by default.
    let th = Thresholds::default();
    assert_eq!(th.settle_span(40.0), 200.0);
    let early = Thresholds {
        min_early_settle_duration: 100.0,
        ..th
    };
    assert_eq!(early.settle_span(5.0), 200.0);
    assert_eq!(early.settle_span(f64::NAN), 200.0);
    // z = 5 · 2^{3/2}: the boundary reaches the floor exactly.
    let z_floor = 5.0 * 2f64.powf(1.5);
    assert!((early.settle_span(z_floor) - 100.0).abs() < 1e-9);
    assert_eq!(early.settle_span(1e3), 100.0);
    let z = 10.0;
    assert!((early.settle_span(z) - 200.0 * 0.5f64.powf(2.0 / 3.0)).abs() < 1e-9);
    // A steady drift (2e-3 R per time unit under ±0.7 R oscillations) settles earlier under it
    // (measured: t = 115.9 against 213.9), with the same label.
    let s = drifting(4.5, 2e-3, false, 3);
    let stop = |th: Thresholds| {
        let mut ctx = tg();
        ctx.thresholds = th;
        let mut c = Classifier::new(ctx);
        for (i, x) in s.iter().enumerate() {
            c.push(*x);
            if i % 10 == 9 && c.verdict().settled {
                return (x.t, c.verdict().migration);
            }
        }
        (f64::INFINITY, c.verdict().migration)
    };
    let (t_default, m_default) = stop(tg().thresholds);
    let (t_early, m_early) = stop(Thresholds {
        min_early_settle_duration: 100.0,
        ..tg().thresholds
    });
    eprintln!("settled at {t_default} by default, {t_early} with the boundary");
    assert_eq!(
        (m_default, m_early),
        (Migration::Outward, Migration::Outward)
    );
    assert!(
        t_default >= 200.0 && t_early < t_default,
        "{t_early} vs {t_default}"
    );
}
