//! Tumbling, tank-treading and swinging on synthetic θ and α series.

use super::*;
use crate::*;
use std::f64::consts::PI;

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

#[test]
fn half_a_membrane_turn_with_theta_bounded_is_tank_treading() {
    // θ steady at 0.3 rad; the membrane turns `turns` times over 60 time units, after the
    // 10-unit start transient (α − θ is what counts: a rigid rotation keeps it constant).
    let case = |turns: f64| {
        let rate = turns * 2.0 * PI / 50.0;
        let s = shear_series(60.0, 0.1, |_| 0.3, |t| -rate * t);
        classify(&shear(), &s)
    };
    let tt = case(0.6);
    assert_eq!(
        tt.dynamics,
        Dynamics::TankTreading,
        "{}",
        tt.dynamics_report.reason
    );
    assert!((tt.dynamics_report.membrane_turns - 0.6).abs() < 0.01);
    let slow = case(0.3);
    assert_eq!(
        slow.dynamics,
        Dynamics::Undetermined,
        "{}",
        slow.dynamics_report.reason
    );
    assert!((slow.dynamics_report.membrane_turns - 0.3).abs() < 0.01);
    // A rigid rotation (θ and α turning together) has no membrane motion: never tank-treading.
    let rigid = shear_series(60.0, 0.1, |t| 0.3 + 0.001 * t, |t| 0.3 + 0.001 * t);
    let v = classify(&shear(), &rigid);
    assert_ne!(
        v.dynamics,
        Dynamics::TankTreading,
        "{}",
        v.dynamics_report.reason
    );
}

#[test]
fn a_tumbler_creeping_towards_its_flip_is_not_tank_treading_in_shear() {
    // Near the transition θ relaxes to a fixed point θ* = 0.03 (tank-treading) or creeps past
    // where it was towards the flow direction before turning over (tumbling, much later): the
    // creep is θ = 0.047 − 0.00006 t here, seen from t = 50 to 100 as in a run at λ = 3.19.
    let ctx = shear();
    let relaxing = shear_series(100.0, 0.1, |t| 0.03 + 0.2 * (-t / 8.0).exp(), |t| -0.5 * t);
    let v = classify(&ctx, &relaxing);
    assert_eq!(
        v.dynamics,
        Dynamics::TankTreading,
        "{}",
        v.dynamics_report.reason
    );
    let creeping = shear_series(
        100.0,
        0.1,
        |t| 0.2 * (-t / 8.0).exp() + 0.047 * (1.0 - t / 110.0),
        |t| -0.5 * t,
    );
    let v = classify(&ctx, &creeping);
    let reason = &v.dynamics_report.reason;
    assert_eq!(v.dynamics, Dynamics::Undetermined, "{reason}");
    assert!(reason.contains("still moving"), "{reason}");
    // A slow but geometric approach (time constant 20) is settled: its limit keeps its sign.
    let slow = shear_series(
        100.0,
        0.1,
        |t| 0.03 + 0.05 * (-t / 20.0).exp(),
        |t| -0.5 * t,
    );
    let v = classify(&ctx, &slow);
    assert_eq!(
        v.dynamics,
        Dynamics::TankTreading,
        "{}",
        v.dynamics_report.reason
    );
}
