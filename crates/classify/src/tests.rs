//! Synthetic trajectories with known answers, and the early-stop property on each.

use crate::*;
use std::f64::consts::PI;

/// Deterministic noise in [−1, 1] (xorshift).
struct Noise(u64);

impl Noise {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

const CELL: (f64, f64) = (9.0, 9.0);
const ELL: f64 = 18.0;

fn tg() -> Context {
    Context::new(FlowKind::TaylorGreen {
        vortex_size: ELL,
        cell_center: CELL,
    })
}

fn shear() -> Context {
    Context::new(FlowKind::Shear)
}

/// Shear samples every `dt` over [0, duration]: θ and α from closures.
fn shear_series(
    duration: f64,
    dt: f64,
    theta: impl Fn(f64) -> f64,
    alpha: impl Fn(f64) -> f64,
) -> Vec<Sample> {
    let n = (duration / dt).round() as usize;
    (0..=n)
        .map(|i| {
            let t = i as f64 * dt;
            Sample {
                t,
                dispersion: None,
                theta_unwrapped: Some(theta(t)),
                alpha_unwrapped: Some(alpha(t)),
                area_error: 1e-12,
                cx: t,
                cy: 0.0,
            }
        })
        .collect()
}

/// Taylor–Green samples: the centre orbits the cell centre once per 50 time units at
/// distance d(t) plus uniform noise of ±`noise` R; the vesicle tank-treads (θ ≈ 0.25 with a
/// small swing, α winding at 0.8 rad/time).
fn tg_series(duration: f64, dt: f64, d: impl Fn(f64) -> f64, noise: f64, seed: u64) -> Vec<Sample> {
    let amplitude = noise;
    let mut noise = Noise(seed);
    let n = (duration / dt).round() as usize;
    (0..=n)
        .map(|i| {
            let t = i as f64 * dt;
            let di = d(t) + amplitude * noise.next();
            let phi = 2.0 * PI * t / 50.0;
            Sample {
                t,
                dispersion: Some(di),
                theta_unwrapped: Some(
                    0.25 + 0.03 * (2.0 * PI * t / 12.5).sin() + 0.005 * noise.next(),
                ),
                alpha_unwrapped: Some(0.8 * t),
                area_error: 1e-10,
                cx: CELL.0 + di * phi.cos(),
                cy: CELL.1 + di * phi.sin(),
            }
        })
        .collect()
}

/// Feeds samples one by one, stops at the first settled verdict, and checks its labels equal
/// the full series' labels. Returns (time of the early stop, early verdict, full verdict).
fn early_stop(ctx: &Context, samples: &[Sample]) -> (Option<f64>, Verdict, Verdict) {
    let full = classify(ctx, samples);
    let mut c = Classifier::new(*ctx);
    for s in samples {
        c.push(*s);
        let v = c.verdict();
        if v.settled {
            assert_eq!(
                (v.migration, v.dynamics),
                (full.migration, full.dynamics),
                "early stop at t = {} disagrees with the full run:\nearly: {}\nfull: {}",
                s.t,
                v.reason,
                full.reason
            );
            return (Some(s.t), v, full);
        }
    }
    let v = c.verdict();
    assert_eq!(v, full, "pushing everything must equal classify");
    (None, v, full)
}

#[test]
fn steady_tank_treading_with_noise() {
    let mut noise = Noise(7);
    let mut jitter = Vec::new();
    for _ in 0..=2000 {
        jitter.push(0.02 * noise.next());
    }
    let s = shear_series(
        200.0,
        0.1,
        |t| 0.3 + jitter[(t * 10.0).round() as usize],
        |t| -0.5 * t,
    );
    let ctx = shear();
    let v = classify(&ctx, &s);
    let r = &v.dynamics_report;
    eprintln!(
        "tank-treading: {} inclination {:.3}° swing {:.3}° frequency {:.5} turns/time",
        v.dynamics,
        r.inclination_deg.unwrap(),
        r.swing_amplitude_deg.unwrap(),
        r.tank_treading_frequency.unwrap()
    );
    assert_eq!(v.dynamics, Dynamics::TankTreading);
    assert_eq!(v.migration, Migration::Undetermined);
    assert!((r.inclination_deg.unwrap() - 0.3f64.to_degrees()).abs() < 0.5);
    assert!(!r.swinging);
    assert!(r.swing_amplitude_deg.unwrap() < 2.0);
    assert!((r.tank_treading_frequency.unwrap() - 0.5 / (2.0 * PI)).abs() < 1e-3);
    assert!(r.tumbling_period.is_none());

    let (stop, early, _) = early_stop(&ctx, &s);
    eprintln!("tank-treading: settled at t = {stop:?}");
    let stop = stop.expect("steady tank-treading in shear settles");
    assert!(
        (100.0..=101.0).contains(&stop),
        "settles once bounded for 100: {stop}"
    );
    assert!((early.dynamics_report.inclination_deg.unwrap() - 17.19).abs() < 0.5);
}

#[test]
fn tumbling_at_several_periods() {
    let ctx = shear();
    for period in [5.0, 10.0, 20.0] {
        let duration = 20.0 * period;
        // θ decreases by π per period; the membrane also creeps (α = θ − 0.05 t).
        let s = shear_series(
            duration,
            period / 100.0,
            |t| 1.2 - PI * t / period,
            |t| 1.2 - PI * t / period - 0.05 * t,
        );
        let v = classify(&ctx, &s);
        let got = v.dynamics_report.tumbling_period.unwrap();
        eprintln!(
            "tumbling π per {period}: {} period {got:.4} ({} half-turns)",
            v.dynamics, v.dynamics_report.theta_half_turns
        );
        assert_eq!(v.dynamics, Dynamics::Tumbling);
        assert!((got - period).abs() < 0.05 * period);
        assert!(v.dynamics_report.inclination_deg.is_none());
        assert!(v.dynamics_report.tank_treading_frequency.is_none());

        let (stop, early, _) = early_stop(&ctx, &s);
        let stop = stop.expect("tumbling in shear settles");
        eprintln!("tumbling π per {period}: settled at t = {stop:.3}");
        // Three half-turns, but never before the minimum span.
        assert!((stop - (3.0 * period).max(10.0)).abs() < 0.02 * period);
        let early_period = early.dynamics_report.tumbling_period.unwrap();
        assert!((early_period - period).abs() < 0.05 * period);
    }
}

#[test]
fn non_uniform_tumbling_period() {
    // Tumbling that lingers near the flow direction: θ = −φ + 0.3 sin 2φ, φ = π t / 8, so θ
    // loses π every 8 time units but not at a constant rate.
    let s = shear_series(
        120.0,
        0.05,
        |t| {
            let phi = PI * t / 8.0;
            -phi + 0.3 * (2.0 * phi).sin()
        },
        |t| -PI * t / 8.0,
    );
    let v = classify(&shear(), &s);
    let got = v.dynamics_report.tumbling_period.unwrap();
    eprintln!("non-uniform tumbling: period {got:.4} (8)");
    assert_eq!(v.dynamics, Dynamics::Tumbling);
    assert!((got - 8.0).abs() < 0.05 * 8.0);
}

#[test]
fn swinging_is_tank_treading_with_flag() {
    let omega = 2.0 * PI / 10.0;
    let s = shear_series(150.0, 0.1, |t| 0.2 + 0.4 * (omega * t).sin(), |t| -0.5 * t);
    let ctx = shear();
    let v = classify(&ctx, &s);
    let r = &v.dynamics_report;
    eprintln!(
        "swinging: {} swing {:.3}° (expect {:.3}) inclination {:.3}° (expect {:.3})",
        v.dynamics,
        r.swing_amplitude_deg.unwrap(),
        0.4f64.to_degrees(),
        r.inclination_deg.unwrap(),
        0.2f64.to_degrees()
    );
    assert_eq!(v.dynamics, Dynamics::TankTreading);
    assert!(r.swinging);
    assert!((r.swing_amplitude_deg.unwrap() - 0.4f64.to_degrees()).abs() < 1.0);
    assert!((r.inclination_deg.unwrap() - 0.2f64.to_degrees()).abs() < 0.5);
    let (stop, early, _) = early_stop(&ctx, &s);
    eprintln!("swinging: settled at t = {stop:?}");
    assert!(stop.is_some());
    assert!(early.dynamics_report.swinging);
}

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

#[test]
fn undefined_frame_gaps_are_stitched() {
    // θ steady at 0.3 but undefined for stretches; the solver's unwrapped θ resumes a half-turn
    // off after each gap (what unwrapping across an undefined frame can do). Still bounded.
    let mut s = shear_series(200.0, 0.1, |_| 0.3, |t| -0.5 * t);
    let mut offset = 0.0;
    for (i, x) in s.iter_mut().enumerate() {
        if i % 300 < 20 {
            x.theta_unwrapped = None;
            x.alpha_unwrapped = None;
            if i % 300 == 19 {
                offset -= PI;
            }
        } else {
            x.theta_unwrapped = x.theta_unwrapped.map(|v| v + offset);
        }
    }
    let v = classify(&shear(), &s);
    eprintln!(
        "gaps: {} {:.3} half-turns, inclination {:.3}°",
        v.dynamics,
        v.dynamics_report.theta_half_turns,
        v.dynamics_report.inclination_deg.unwrap()
    );
    assert_eq!(v.dynamics, Dynamics::TankTreading);
    assert!(v.dynamics_report.theta_half_turns < 0.01);
    assert!((v.dynamics_report.inclination_deg.unwrap() - 17.19).abs() < 0.1);
}

#[test]
fn area_error_stops_the_analysis() {
    let ctx = tg();
    let mut s = tg_series(
        300.0,
        0.1,
        |t| 6.0 - 0.01 * t + 0.7 * (2.0 * PI * t / 12.5).sin(),
        0.01,
        41,
    );
    for x in s.iter_mut().filter(|x| x.t >= 50.0) {
        x.area_error = 0.02;
    }
    let v = classify(&ctx, &s);
    eprintln!("area error: {}", v.reason);
    assert_eq!(v.unreliable_from, Some(50.0));
    assert!(v.settled);
    assert!(v.analysis_end.unwrap() < 50.0);
    // 50 time units are too few for a trend.
    assert_eq!(v.migration, Migration::Undetermined);
}

#[test]
fn repeated_rows_are_ignored_and_batch_equals_incremental() {
    let ctx = tg();
    let s = tg_series(
        150.0,
        0.1,
        |t| 5.0 + 0.7 * (2.0 * PI * t / 12.5).sin(),
        0.01,
        43,
    );
    let mut c = Classifier::new(ctx);
    for x in &s[..800] {
        c.push(*x);
    }
    for x in &s[700..] {
        c.push(*x); // a resumed run repeating 100 rows
    }
    let v = c.verdict();
    assert_eq!(v.ignored_samples, 100);
    assert_eq!(v.samples, s.len());
    let mut batch = classify(&ctx, &s);
    batch.ignored_samples = 100;
    assert_eq!(v, batch);
}

#[test]
fn labels_display_as_their_serialized_names() {
    let names: Vec<String> = [
        Migration::Inward,
        Migration::Outward,
        Migration::Undetermined,
    ]
    .iter()
    .map(|m| m.to_string())
    .chain(
        [
            Dynamics::Tumbling,
            Dynamics::TankTreading,
            Dynamics::Undetermined,
        ]
        .iter()
        .map(|d| d.to_string()),
    )
    .collect();
    assert_eq!(
        names,
        [
            "inward",
            "outward",
            "undetermined",
            "tumbling",
            "tank_treading",
            "undetermined"
        ]
    );
}
