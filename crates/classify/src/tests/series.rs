//! The series as a whole: gaps, error screening, repeated rows, batch against incremental.

use super::*;
use crate::*;
use std::f64::consts::PI;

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
        Migration::None,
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
            "none",
            "undetermined",
            "tumbling",
            "tank_treading",
            "undetermined"
        ]
    );
}
