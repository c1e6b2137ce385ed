//! End-to-end: extension of undecided points, with refinement. The shear sweep of
//! `sweeps/shear-critical.json` (ν = 0.6, Ca = 2, λ ∈ {2, 8}, N = 32, 100 time units, seven
//! rounds on the dynamics label) must bracket the tank-treading / tumbling transition to a
//! width ≤ 0.05 with no undecided point inside. Next to the transition the tumbling period
//! grows without bound, so the points nearest it are undecided at t = 100 and decided only by
//! their continuation; without extension (`"extend_up_to": 1`) the bracket stops wider. A
//! refining, extending sweep killed while a continuation runs resumes to byte-identical
//! `summary.csv` and `boundary.csv`.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::Instant;

mod common;
use common::{
    kill_when, point_dirs, read, resume_to_the_same_results, scratch, spawn_sweep, sweep, vesphase,
    write_spec,
};

fn spec_text() -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sweeps/shear-critical.json");
    String::from_utf8(read(&p)).unwrap()
}

/// Runs the spec (edited by `edit`) into a fresh folder; returns the sweep's root.
fn run(name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let dir = scratch(name);
    let spec = write_spec(&dir, &edit(spec_text()));
    let t = Instant::now();
    let o = sweep(&spec, &dir, 2);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(0), "{err}");
    eprintln!("{name}: {:.1} s", t.elapsed().as_secs_f64());
    dir.join("shear-critical")
}

/// The uninterrupted sweep with extension (the default).
fn reference() -> &'static Path {
    static REF: OnceLock<PathBuf> = OnceLock::new();
    REF.get_or_init(|| run("extend-reference", |s| s))
}

/// (low, high, label_low, label_high, undecided_between) of each `boundary.csv` row.
fn brackets(root: &Path) -> Vec<(f64, f64, String, String, usize)> {
    let text = String::from_utf8(read(&root.join("boundary.csv"))).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(
                &f[..4],
                ["viscosity_ratio", "capillary", "2", "dynamics"],
                "{l}"
            );
            (
                f[4].parse().unwrap(),
                f[5].parse().unwrap(),
                f[6].into(),
                f[7].into(),
                f[9].parse().unwrap(),
            )
        })
        .collect()
}

/// Rows of `summary.csv` as maps from column to value.
fn rows(root: &Path) -> Vec<std::collections::BTreeMap<String, String>> {
    let text = String::from_utf8(read(&root.join("summary.csv"))).unwrap();
    let mut lines = text.lines();
    let head: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    lines
        .map(|l| {
            head.iter()
                .cloned()
                .zip(l.split(',').map(String::from))
                .collect()
        })
        .collect()
}

#[test]
fn extension_decides_the_points_by_the_transition_and_the_bracket_narrows_to_five_hundredths() {
    let root = reference();
    let b = brackets(root);
    assert_eq!(b.len(), 1, "one transition: {b:?}");
    let (low, high, below, above, between) = &b[0];
    eprintln!("critical λ in [{low:.4}, {high:.4}] ({} wide)", high - low);
    assert_eq!(
        (below.as_str(), above.as_str()),
        ("tank_treading", "tumbling")
    );
    assert_eq!(*between, 0, "no undecided point inside the bracket");
    // Seven halvings of the factor 4 in log: 4^(1/128) = 1.0109, about 0.035 at λ ≈ 3.2.
    assert!(
        high - low <= 0.05,
        "bracket [{low}, {high}] is {} wide",
        high - low
    );
    assert!(
        (high / low - 4f64.powf(1.0 / 128.0)).abs() < 1e-9,
        "[{low}, {high}]"
    );
    let rows = rows(root);
    assert_eq!(rows.len(), 9, "2 grid points and 7 rounds of one");
    assert!(rows.iter().all(|r| r["dynamics"] != "undetermined"));
    // The extension at work: some point was continued past t = 100 and decided there, and its
    // summary says from where, to where and why; the rest ended by t = 100.
    let extended: Vec<_> = rows
        .iter()
        .filter(|r| !r["extended_from"].is_empty())
        .collect();
    assert!(!extended.is_empty(), "no point needed its extension");
    for r in &extended {
        assert_eq!(r["extended_from"], "100");
        let t: f64 = r["final_time"].parse().unwrap();
        assert!(t > 100.0 && t <= 400.0, "{r:?}");
        let dir = root.join("points").join(&r["key"]);
        let s: serde_json::Value =
            serde_json::from_slice(&read(&dir.join("summary.json"))).unwrap();
        let e = &s["extension"];
        assert_eq!(
            (e["from"].as_f64(), e["until"].as_f64()),
            (Some(100.0), Some(400.0))
        );
        assert!(
            e["reason"]
                .as_str()
                .unwrap()
                .contains("dynamics undetermined"),
            "{e}"
        );
        assert!(
            !dir.join("checkpoint.json").exists(),
            "a decided point keeps no state"
        );
    }
    let timing = String::from_utf8(read(&root.join("timing.csv"))).unwrap();
    assert!(
        timing
            .lines()
            .next()
            .unwrap()
            .ends_with("extension_wall_seconds")
    );
    let costed = timing.lines().skip(1).filter(|l| !l.ends_with(',')).count();
    assert_eq!(costed, extended.len(), "{timing}");
}

#[test]
fn without_extension_the_bracket_stops_wider_at_an_undecided_point() {
    let root = run("extend-off", |s| {
        s.replace(
            "\"checkpoint_every\"",
            "\"extend_up_to\": 1, \"checkpoint_every\"",
        )
    });
    let b = brackets(&root);
    assert_eq!(b.len(), 1, "{b:?}");
    let (low, high, _, _, between) = &b[0];
    eprintln!("without extension: [{low:.4}, {high:.4}], {between} undecided inside");
    assert!(
        *between >= 1,
        "an undecided point stops the refinement: {b:?}"
    );
    assert!(high - low > 0.05, "[{low}, {high}]");
    let (with_low, with_high, ..) = &brackets(reference())[0];
    assert!(
        low <= with_low && high >= with_high,
        "the extended bracket lies inside"
    );
    for dir in point_dirs(&root).values() {
        assert!(
            !dir.join("checkpoint.json").exists(),
            "nothing to continue: no state kept"
        );
    }
}

#[test]
fn a_refining_sweep_killed_during_an_extension_resumes_to_the_same_results() {
    let reference = reference();
    let dir = scratch("extend-killed");
    let spec = write_spec(&dir, &spec_text());
    let root = dir.join("shear-critical");
    let mut child = spawn_sweep(&spec, &dir, 2, None);
    // Kill once a continuation has checkpointed past t = 100.
    kill_when(&mut child, "a continuation's checkpoint", || {
        point_dirs(&root).values().any(|d| {
            let cp = std::fs::read_to_string(d.join("checkpoint.json")).unwrap_or_default();
            cp.contains("\"extension\"") && !d.join("summary.json").exists()
        })
    });
    // `vesphase status` says where the killed continuation was going, and why.
    let o = vesphase(&["status", root.to_str().unwrap()]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains(" of 400 (extended from 100: dynamics undetermined"),
        "{out}"
    );
    resume_to_the_same_results(&spec, &dir, &root, reference);
}
