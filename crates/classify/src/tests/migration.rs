//! Drift of the cycle-averaged dispersion, and the Taylor–Green decisive events.

use super::*;
use crate::*;
use std::f64::consts::PI;

/// A drift of `rate` R per time unit from `d0` under the oscillation of period 12.5 (4 per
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
        &drifting(6.0, -0.01, false, 11),
        -0.01,
        Migration::Inward,
    );
    check_drift(
        "inward, orbit-modulated",
        &drifting(6.0, -0.01, true, 12),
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
    let s = tg_series(400.0, 0.1, d, 0.1, 47);
    let ctx = tg();
    let v = classify(&ctx, &s);
    let m = &v.migration_report;
    eprintln!(
        "relaxation: {} drift {:.5} ± {:.5} late {:.5} total {:.3}; {}",
        v.migration,
        m.drift_rate.unwrap(),
        m.drift_rate_stderr.unwrap(),
        m.late_drift_rate.unwrap(),
        m.total_drift.unwrap(),
        m.reason
    );
    assert_eq!(v.migration, Migration::Undetermined);
    assert!(m.late_drift_rate.unwrap().abs() < 0.001);
    let (stop, _, _) = early_stop(&ctx, &s);
    assert_eq!(stop, None);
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
        let s = tg_series(400.0, 0.1, d, 0.1, 19);
        let v = classify(&ctx, &s);
        let m = &v.migration_report;
        eprintln!(
            "no drift ({name}): {} drift {:.6} ± {:.6} total {:.4} R; {}",
            v.migration,
            m.drift_rate.unwrap(),
            m.drift_rate_stderr.unwrap(),
            m.total_drift.unwrap(),
            m.reason
        );
        assert_eq!(v.migration, Migration::Undetermined);
        assert!(m.drift_rate.unwrap().abs() < 0.001);
        assert!(m.total_drift.unwrap().abs() < ctx.thresholds.min_drift);
        assert!(!v.settled);
        let (stop, _, _) = early_stop(&ctx, &s);
        assert_eq!(stop, None);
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
    // Spirals in from 4 R, enters the 0.5 R disc near t = 70 and sits at 0.2 R from t = 76 on.
    let d = |t: f64| (4.0 - 0.05 * t).max(0.2) + 0.05 * (2.0 * PI * t / 12.5).sin();
    let mut s = tg_series(200.0, 0.1, d, 0.01, 31);
    for x in s.iter_mut().filter(|x| x.t > 76.0) {
        // Inside the disc the frame spins with the core: θ would wind; it must not count.
        x.theta_unwrapped = Some(0.25 + PI * (x.t - 76.0));
    }
    let v = classify(&ctx, &s);
    let m = &v.migration_report;
    eprintln!(
        "centre: {} arrived {:?} end {:?} dynamics {} ({:.2} half-turns)",
        v.migration,
        m.reached_center_at,
        v.analysis_end,
        v.dynamics,
        v.dynamics_report.theta_half_turns
    );
    assert_eq!(v.migration, Migration::Inward);
    assert!(v.settled);
    let arrived = m.reached_center_at.unwrap();
    assert!((arrived - 70.0).abs() < 1.5, "arrived {arrived}");
    assert!((v.analysis_end.unwrap() - arrived - ctx.thresholds.center_dwell).abs() < 0.2);
    assert_eq!(v.dynamics, Dynamics::TankTreading);
    let (stop, _, _) = early_stop(&ctx, &s);
    assert!(stop.is_some());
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
