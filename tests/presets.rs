//! Each resolution preset gives the labels of `accurate` (issue #4) on the paper's two
//! Taylor–Green cases (Fig. 1c: λ = 1 near the cell edge; Fig. 1d: λ = 10 near the centre) and
//! on the shear pair λ = 2 (tank-treads) / λ = 6 (tumbles) at Ca = 2. Every run is what
//! `vesphase run` does: early stop on, so a preset is judged by the labels its user gets.
//! Release mode; 311 s in a clean `.ci/run` on the project's 2-core machine, dominated by
//! `accurate` (N = 96).

use std::time::Instant;
use vesphase_solver::{Preset, Scene, Simulation};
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
