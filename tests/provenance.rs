//! End-to-end: provenance. A fresh run's `summary.json` records the build (version, commit,
//! dirty) and `summary.csv` names it per point; `vesphase status` lists the points another
//! build made; and a checkpoint written by another build is not continued: the point's files
//! are set aside (kept) and it is rerun from its start by the running build, to the same
//! results as an uninterrupted run (the resume policy of `run::provenance`).

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

mod common;
use common::{
    TINY_NAME, TINY_SWEEP, assert_same_results, copy_tree, kill_when, point_dirs, read, scratch,
    spawn_sweep, sweep, vesphase, write_spec,
};

/// The tiny sweep run in one go.
fn reference() -> &'static Path {
    static REF: OnceLock<PathBuf> = OnceLock::new();
    REF.get_or_init(|| {
        let dir = scratch("provenance-reference");
        let o = sweep(&write_spec(&dir, TINY_SWEEP), &dir, 2);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        dir.join(TINY_NAME)
    })
}

fn json(p: &Path) -> serde_json::Value {
    serde_json::from_slice(&read(p)).unwrap()
}

#[test]
fn a_fresh_summary_records_its_build_and_status_names_another_builds_points() {
    let root = reference();
    let dirs = point_dirs(root);
    let first = dirs.values().next().unwrap();
    let build = json(&first.join("summary.json"))["build"].clone();
    assert_eq!(build["version"], env!("CARGO_PKG_VERSION"), "{build}");
    let commit = build["commit"].as_str().unwrap();
    assert!(
        commit.len() == 40 && commit.chars().all(|c| c.is_ascii_hexdigit()),
        "{build}"
    );
    assert!(build["dirty"].is_boolean(), "{build}");
    // summary.csv: the same label on every row; `vesphase --version` names the same commit.
    let csv = String::from_utf8(read(&root.join("summary.csv"))).unwrap();
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().ends_with(",build"));
    let label = format!("{} {}", env!("CARGO_PKG_VERSION"), &commit[..12]);
    assert!(
        lines.all(|l| l.rsplit(',').next().unwrap().starts_with(&label)),
        "{csv}"
    );
    let v = vesphase(&["--version"]);
    assert!(String::from_utf8_lossy(&v.stdout).contains(commit));

    // A point made by another build: kept, and listed by `vesphase status`.
    let dir = scratch("provenance-status");
    copy_tree(root.parent().unwrap(), &dir);
    let copy = dir.join(TINY_NAME);
    let summary = copy
        .join("points")
        .join(first.file_name().unwrap())
        .join("summary.json");
    let mut s = json(&summary);
    s["build"]["commit"] = serde_json::Value::String("0".repeat(40));
    std::fs::write(&summary, serde_json::to_vec(&s).unwrap()).unwrap();
    let o = vesphase(&["status", copy.to_str().unwrap()]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{out}");
    assert!(
        out.contains(&format!(
            "made by another build: 1 of the done and failed points (1 by vesphase {} 000000000000",
            env!("CARGO_PKG_VERSION")
        )),
        "{out}"
    );
    assert!(out.contains("4 done"), "kept as done: {out}");
}

#[test]
fn a_checkpoint_of_another_build_is_rerun_from_its_start_not_continued() {
    let reference = reference();
    let dir = scratch("provenance-foreign-checkpoint");
    let spec = write_spec(&dir, TINY_SWEEP);
    let root = dir.join(TINY_NAME);
    let mut child = spawn_sweep(&spec, &dir, 1, None);
    kill_when(&mut child, "a checkpoint", || {
        point_dirs(&root)
            .values()
            .any(|d| d.join("checkpoint.json").exists() && !d.join("summary.json").exists())
    });
    // Pretend another build wrote the checkpoints left behind.
    let mut foreign = 0;
    for d in point_dirs(&root).values() {
        let p = d.join("checkpoint.json");
        if p.exists() && !d.join("summary.json").exists() {
            let mut cp = json(&p);
            cp["build"]["commit"] = serde_json::Value::String("f".repeat(40));
            std::fs::write(&p, serde_json::to_vec(&cp).unwrap()).unwrap();
            foreign += 1;
        }
    }
    assert!(foreign >= 1);
    let o = sweep(&spec, &dir, 2);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    let said = format!(
        "was written by vesphase {} ffffffffffff",
        env!("CARGO_PKG_VERSION")
    );
    assert_eq!(err.matches(&said).count(), foreign, "{err}");
    assert!(err.contains("rerun from its start"), "{err}");
    // The set-aside files are kept, and the rerun is the uninterrupted run, byte for byte.
    let kept = point_dirs(&root)
        .values()
        .filter(|d| d.join("damaged").exists())
        .count();
    assert_eq!(kept, foreign);
    assert_same_results(&root, reference);
}
