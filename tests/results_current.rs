//! The committed results are current: each committed sweep table's keys are the keys today's
//! code makes of the sweep file that produced it, and each run of `results/paper/summary.json`
//! has the key today's code makes of its scene file (`grid::current`). A change that alters
//! what a shipped sweep or scene file means — a scene default, a new field, a preset — fails
//! here until the results are regenerated. `.ci/run` runs it with the rest of the tests.

use std::path::Path;
use vesphase_sweep::run::load_scene;
use vesphase_sweep::spec::scene_key;
use vesphase_sweep::tables::current::stale_rows;

fn repo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn text(p: &str) -> String {
    std::fs::read_to_string(repo().join(p)).unwrap_or_else(|e| panic!("{p}: {e}"))
}

#[test]
fn the_committed_sweep_tables_are_of_todays_scenes() {
    for (spec, table) in [
        (
            "sweeps/tg-phase-paper.json",
            "results/paper/fig4-sweep/summary.csv",
        ),
        (
            "sweeps/tg-phase-paper-numerics.json",
            "results/paper/fig4-numerics-sweep/summary.csv",
        ),
        (
            "sweeps/shear-critical-nu.json",
            "results/reduced-area/shear-critical-nu/summary.csv",
        ),
        (
            "sweeps/shear-critical-nu-fine.json",
            "results/reduced-area/shear-critical-nu-fine/summary.csv",
        ),
        (
            "sweeps/shear-critical-ca.json",
            "results/reduced-area/shear-critical-ca/summary.csv",
        ),
        (
            "sweeps/tg-phase-nu.json",
            "results/reduced-area/tg-phase-nu/summary.csv",
        ),
        (
            "sweeps/tg-crowd.json",
            "results/suspension/tg-crowd/summary.csv",
        ),
        (
            "sweeps/tg-crowd-mixture.json",
            "results/suspension/tg-crowd-mixture/summary.csv",
        ),
        (
            "sweeps/tg-crowd-region.json",
            "results/suspension/tg-crowd-region/summary.csv",
        ),
    ] {
        let stale = stale_rows(&text(spec), &text(table)).unwrap();
        assert!(
            stale.is_empty(),
            "{table} is stale against {spec}: regenerate it ({} rows):\n{}",
            stale.len(),
            stale.join("\n")
        );
    }
}

#[test]
fn the_paper_runs_are_of_todays_scene_files() {
    let summary: serde_json::Value =
        serde_json::from_str(&text("results/paper/summary.json")).unwrap();
    let runs = summary["runs"].as_array().expect("runs");
    assert!(runs.len() >= 5, "{} runs", runs.len());
    let mut stale = Vec::new();
    for r in runs {
        let file = r["scene_file"].as_str().unwrap();
        let scene = load_scene(&repo().join(file)).unwrap();
        let today = scene_key(&scene);
        match r["scene_key"].as_str() {
            Some(k) if k == today => {}
            k => stale.push(format!("{}: recorded {k:?}, today {today}", r["name"])),
        }
        assert!(r["build"].as_str().is_some_and(|b| !b.is_empty()), "{r}");
    }
    assert!(
        stale.is_empty(),
        "results/paper/summary.json is stale: rerun `vesphase figure all`:\n{}",
        stale.join("\n")
    );
}

/// Every committed accuracy ladder (`results/accuracy/*/accuracy.json`) is of today's scenes:
/// each rung's recorded key is the key of its scene file, read by today's code, at the ladder's
/// duration and the rung's recorded resolution; a preset rung's resolution is today's preset;
/// each rung names its build.
#[test]
fn the_committed_accuracy_ladders_are_of_todays_scenes() {
    use vesphase_solver::Preset;
    let mut dirs: Vec<_> = std::fs::read_dir(repo().join("results/accuracy"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("accuracy.json").exists())
        .collect();
    dirs.sort();
    assert!(dirs.len() >= 13, "{} ladders", dirs.len());
    let mut stale = Vec::new();
    for dir in &dirs {
        let name = dir.file_name().unwrap().to_string_lossy().into_owned();
        let (source, rungs) = vesphase_study::accuracy::read_results(dir).unwrap();
        let Some(source) = source else {
            stale.push(format!("{name}: written before provenance (no source)"));
            continue;
        };
        let mut base = load_scene(&repo().join(&source.scene_file)).unwrap();
        base.duration = source.duration;
        for r in &rungs {
            let (Some(res), Some(key), Some(_)) = (&r.resolution, &r.scene_key, &r.build) else {
                stale.push(format!("{name}/{}: no resolution, key or build", r.name));
                continue;
            };
            if let Some(p) = Preset::ALL.iter().find(|p| p.name() == r.name) {
                if p.resolution() != *res {
                    stale.push(format!("{name}/{}: the preset has changed", r.name));
                }
            }
            let mut scene = base.clone();
            scene.resolution = res.clone();
            let today = scene_key(&scene);
            if today != *key {
                stale.push(format!("{name}/{}: recorded {key}, today {today}", r.name));
            }
        }
    }
    assert!(
        stale.is_empty(),
        "committed accuracy ladders are stale: rerun them (results/accuracy/*.sh, docs/speed-accuracy.md):\n{}",
        stale.join("\n")
    );
}
