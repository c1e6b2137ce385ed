//! Each resolution preset gives the labels of `accurate` (issue #4) on the paper's two
//! Taylor–Green cases (Fig. 1c: λ = 1 near the cell edge; Fig. 1d: λ = 10 near the centre) and
//! on the shear pair λ = 2 (tank-treads) / λ = 6 (tumbles) at Ca = 2. Every run is what
//! `vesphase run` does: early stop on, so a preset is judged by the labels its user gets.
//! Release mode; 399 s in a clean `.ci/run` on the project's 2-core machine (with the ladder
//! scenes below), dominated by `accurate` (N = 96).
//!
//! Issue #12 set `balanced`'s largest step (5e-3) from the step-size ladder
//! (`results/accuracy/ladder-30.sh`): 30 time units of eight Taylor–Green scenes spanning the
//! grid, against `accurate`. The six grid scenes of that ladder are checked here as the ladder
//! measured them: both cheaper presets stay within the error the cap was chosen for (SBDF2 at a
//! fixed Δt = 5e-3: 5.5e-3 R in d and 2.9° in θ at t = 30, the worst over the ladder) and give
//! `accurate`'s labels at t = 30.

use std::time::Instant;
use vesphase_solver::{Preset, Scene, Simulation};
use vesphase_study::accuracy::ladder::compare;
use vesphase_study::accuracy::{Rung, run_rung};
use vesphase_sweep::run::ClassifyObserver;

fn scene_file(name: &str) -> Scene {
    let path = format!(
        "{}/../../sweeps/scenes/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    Scene::from_json(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// (migration, dynamics, where the run ended, wall seconds) at `preset`.
fn labels(scene: &Scene, preset: Preset) -> (String, String, f64, f64) {
    let mut scene = scene.clone();
    scene.resolution = preset.resolution();
    let mut sim = Simulation::new(&scene).unwrap();
    let mut obs = ClassifyObserver::new(&scene, true);
    let start = Instant::now();
    let outcome = sim.run(&mut obs);
    let wall = start.elapsed().as_secs_f64();
    let v = obs.classifier.verdict();
    (
        v.migration.to_string(),
        v.dynamics.to_string(),
        outcome.t,
        wall,
    )
}

fn check(name: &str, scene: &Scene) {
    let reference = labels(scene, Preset::Accurate);
    eprintln!(
        "[{name}] accurate: {} / {} (ended at t = {:.1}, {:.1} s)",
        reference.0, reference.1, reference.2, reference.3
    );
    for preset in [Preset::Fast, Preset::Balanced] {
        let got = labels(scene, preset);
        eprintln!(
            "[{name}] {}: {} / {} (ended at t = {:.1}, {:.1} s)",
            preset.name(),
            got.0,
            got.1,
            got.2,
            got.3
        );
        assert_eq!(
            (&got.0, &got.1),
            (&reference.0, &reference.1),
            "[{name}] {} disagrees with accurate",
            preset.name()
        );
    }
}

#[test]
fn presets_agree_on_fig1c_lambda1_near_the_edge() {
    check("Fig. 1c", &scene_file("tg-lambda1-ca17"));
}

#[test]
fn presets_agree_on_fig1d_lambda10_near_the_centre() {
    check("Fig. 1d", &scene_file("tg-lambda10-ca17"));
}

#[test]
fn presets_agree_on_the_shear_pair() {
    let mut s = scene_file("shear-lambda2-ca2");
    check("shear λ = 2", &s);
    s.viscosity_ratio = 6.0;
    check("shear λ = 6", &s);
}

/// The ladder's bound on |d − d_accurate| at t = 30 (R): SBDF2 at the cap's fixed step.
const LADDER_DISPERSION_ERROR: f64 = 5.5e-3;
/// The ladder's bound on |θ − θ_accurate| at t = 30 (degrees).
const LADDER_ANGLE_ERROR_DEG: f64 = 2.9;

/// 30 time units of a ladder scene at each preset, as `vesphase accuracy` runs them (no early
/// stop), compared with `accurate`.
fn check_ladder(name: &str) {
    let mut scene = scene_file(name);
    scene.duration = 30.0;
    let rung = |p: Preset| Rung {
        name: p.name().to_string(),
        resolution: p.resolution(),
    };
    let reference = run_rung(&scene, &rung(Preset::Accurate));
    assert_eq!(reference.status, "completed", "[{name}] accurate");
    for preset in [Preset::Fast, Preset::Balanced] {
        let got = run_rung(&scene, &rung(preset));
        let c = compare(&got, &reference);
        let (d, theta) = (
            c.dispersion_error.unwrap(),
            c.final_angle_error_deg.unwrap(),
        );
        eprintln!(
            "[{name}] {}: {} steps ({} for accurate), |Δd| = {d:.2e} R, |Δθ| = {theta:.3}°, \
             labels {} / {} (accurate {} / {})",
            preset.name(),
            got.steps,
            reference.steps,
            got.migration,
            got.dynamics,
            reference.migration,
            reference.dynamics
        );
        assert!(
            d <= LADDER_DISPERSION_ERROR,
            "[{name}] {}: |Δd| = {d:e} R",
            preset.name()
        );
        assert!(
            theta <= LADDER_ANGLE_ERROR_DEG,
            "[{name}] {}: |Δθ| = {theta}°",
            preset.name()
        );
        assert!(
            c.labels_match,
            "[{name}] {}: labels differ from accurate",
            preset.name()
        );
    }
}

#[test]
fn presets_track_accurate_on_ladder_scene_ca0_1_lambda1() {
    check_ladder("tg-grid-ca0.1-lambda1");
}

#[test]
fn presets_track_accurate_on_ladder_scene_ca0_1_lambda26_8() {
    check_ladder("tg-grid-ca0.1-lambda26.8");
}

#[test]
fn presets_track_accurate_on_ladder_scene_ca17_lambda1() {
    check_ladder("tg-grid-ca17-lambda1");
}

#[test]
fn presets_track_accurate_on_ladder_scene_ca17_lambda26_8() {
    check_ladder("tg-grid-ca17-lambda26.8");
}

#[test]
fn presets_track_accurate_on_ladder_scene_ca80_lambda1() {
    check_ladder("tg-grid-ca80-lambda1");
}

#[test]
fn presets_track_accurate_on_ladder_scene_ca80_lambda26_8() {
    check_ladder("tg-grid-ca80-lambda26.8");
}
