//! The ensemble statistics on trajectories whose answers are known in closed form.

use super::*;
use crate::classifier::classify;
use crate::sample::{Context, FlowKind};

/// A vesicle orbiting at d(t) = 4 + r t + 0.05 sin(0.7 t + p) (R) about (9, 9), sampled every
/// 0.1 up to t = 200: its drift is r, its raw d oscillates as an orbit's does.
fn orbiting(r: f64, p: f64) -> Vec<Sample> {
    (0..=2000)
        .map(|i| {
            let t = 0.1 * i as f64;
            let d = 4.0 + r * t + 0.05 * (0.7 * t + p).sin();
            let a = 0.5 * t + p;
            Sample {
                t,
                dispersion: Some(d),
                theta_unwrapped: None,
                alpha_unwrapped: None,
                area_error: 0.0,
                cx: 9.0 + d * a.cos(),
                cy: 9.0 + d * a.sin(),
            }
        })
        .collect()
}

fn verdict(samples: &[Sample]) -> Verdict {
    let ctx = Context::new(FlowKind::TaylorGreen {
        vortex_size: 18.0,
        cell_center: (9.0, 9.0),
    });
    classify(&ctx, samples)
}

#[test]
fn the_mean_drift_is_the_mean_of_the_vesicles_slopes() {
    // Rates 1, 2, 3, 4 × 10⁻³: r̄ = 2.5 × 10⁻³ exactly; the spread over vesicles, s/√M with
    // s = 1.29 × 10⁻³, is 6.45 × 10⁻⁴ and dominates the time noise of the slopes.
    let rates = [1e-3, 2e-3, 3e-3, 4e-3];
    let runs: Vec<Vec<Sample>> = rates
        .iter()
        .enumerate()
        .map(|(i, &r)| orbiting(r, i as f64))
        .collect();
    let verdicts: Vec<Verdict> = runs.iter().map(|s| verdict(s)).collect();
    let members: Vec<Member> = (0..4)
        .map(|i| Member {
            class: 0,
            verdict: &verdicts[i],
            samples: &runs[i],
        })
        .collect();
    let e = ensemble(&members, &Thresholds::default());
    let r = e.drift_rate.unwrap();
    // The oscillation leaks into a least-squares slope over T at most 12 A / (ω T²) =
    // 12 · 0.05 / (0.7 · 200²) = 2.1 × 10⁻⁵ per vesicle, so into the mean as much.
    assert!((r - 2.5e-3).abs() < 2.1e-5, "{r}");
    let s = e.drift_rate_stderr.unwrap();
    let spread = (1.25e-6 * 4.0 / 3.0 / 4.0_f64).sqrt();
    // Leakage of 2.1 × 10⁻⁵ a vesicle moves a spread of 6.45 × 10⁻⁴ by at most 5 %.
    assert!((s / spread - 1.0).abs() < 0.05, "{s} vs {spread}");
    assert_eq!(e.migration, Migration::Outward);
    assert_eq!(e.classes.len(), 1);
    assert_eq!(e.classes[0].count, 4);
    assert!(e.separation_index.is_none());
}

#[test]
fn two_classes_drifting_apart_have_a_large_separation_index() {
    // Class 0 inward at −2 and −2.4 × 10⁻³, class 1 outward at 2 and 1.6 × 10⁻³.
    let spec = [(0, -2e-3), (0, -2.4e-3), (1, 2e-3), (1, 1.6e-3)];
    let runs: Vec<Vec<Sample>> = spec
        .iter()
        .enumerate()
        .map(|(i, &(_, r))| orbiting(r, i as f64))
        .collect();
    let verdicts: Vec<Verdict> = runs.iter().map(|s| verdict(s)).collect();
    let members: Vec<Member> = (0..4)
        .map(|i| Member {
            class: spec[i].0,
            verdict: &verdicts[i],
            samples: &runs[i],
        })
        .collect();
    let e = ensemble(&members, &Thresholds::default());
    let (a, b) = (&e.classes[0], &e.classes[1]);
    assert!((a.drift_rate.unwrap() + 2.2e-3).abs() < 2.1e-5);
    assert!((b.drift_rate.unwrap() - 1.8e-3).abs() < 2.1e-5);
    // σ of each class: s/√2 = 2 × 10⁻⁴ (two rates 4 × 10⁻⁴ apart), so the classes are
    // 4 × 10⁻³ / (√2 · 2 × 10⁻⁴) = 14.1 σ apart; leakage of 2.1 × 10⁻⁵ a vesicle moves each
    // σ by up to 11 %, the index by up to 1.6.
    let x = e.separation_index.unwrap();
    assert!((x + 14.14).abs() < 1.6, "{x}");
    // Together they do not drift: r̄ = −2 × 10⁻⁴ against a spread of 1 × 10⁻³.
    assert_eq!(e.migration, Migration::Undetermined);
}

#[test]
fn diffusive_spreading_gives_its_diffusivity_and_an_orbit_gives_none() {
    // |c(t) − c(0)|² = 4 D t exactly, with D = 0.05 R² per time unit.
    let walk = |phase: f64| -> Vec<Sample> {
        (0..=1000)
            .map(|i| {
                let t = 0.2 * i as f64;
                let r = (4.0 * 0.05 * t).sqrt();
                Sample {
                    t,
                    dispersion: Some(4.0),
                    theta_unwrapped: None,
                    alpha_unwrapped: None,
                    area_error: 0.0,
                    cx: r * phase.cos(),
                    cy: r * phase.sin(),
                }
            })
            .collect()
    };
    let runs = [walk(0.3), walk(2.0), walk(4.1)];
    let verdicts: Vec<Verdict> = runs.iter().map(|s| verdict(s)).collect();
    let members: Vec<Member> = (0..3)
        .map(|i| Member {
            class: 0,
            verdict: &verdicts[i],
            samples: &runs[i],
        })
        .collect();
    let sp = ensemble(&members, &Thresholds::default()).spreading;
    assert!((sp.diffusivity.unwrap() - 0.05).abs() < 1e-9);
    assert!(sp.r_squared.unwrap() > 1.0 - 1e-9);
    assert!(sp.msd.len() <= MSD_POINTS + 1);
    assert_eq!(sp.msd.last().unwrap()[0], 200.0);
    // An orbit of radius 4 about a fixed centre: MSD = 2·16 (1 − cos ωt), bounded, not linear.
    let orbit = [orbiting(0.0, 0.0)];
    let v = verdict(&orbit[0]);
    let one = [Member {
        class: 0,
        verdict: &v,
        samples: &orbit[0],
    }];
    let sp = ensemble(&one, &Thresholds::default()).spreading;
    assert!(sp.r_squared.unwrap() < LINEAR_R2, "{:?}", sp.r_squared);
    assert!(sp.diffusivity.is_none());
    assert!(sp.final_msd.unwrap() <= 4.0 * (4.3_f64).powi(2));
}

#[test]
fn the_dynamics_label_is_a_strict_majoritys() {
    let run = orbiting(0.0, 0.0);
    let mut tumbling = verdict(&run);
    tumbling.dynamics = Dynamics::Tumbling;
    let mut treading = tumbling.clone();
    treading.dynamics = Dynamics::TankTreading;
    let member = |v| Member {
        class: 0,
        verdict: v,
        samples: &run,
    };
    let three = [member(&tumbling), member(&tumbling), member(&treading)];
    assert_eq!(
        ensemble(&three, &Thresholds::default()).dynamics,
        Dynamics::Tumbling
    );
    let two = [member(&tumbling), member(&treading)];
    assert_eq!(
        ensemble(&two, &Thresholds::default()).dynamics,
        Dynamics::Undetermined
    );
    let report = ensemble(&three, &Thresholds::default());
    assert!((report.classes[0].tumbling - 2.0 / 3.0).abs() < 1e-15);
}
