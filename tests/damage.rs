//! End-to-end: damaged results and odd specs never give a silent wrong answer. What a node
//! crash, a disk or a hand can leave — a CSV cut short of its checkpoint, a corrupt summary, a
//! missing or corrupt checkpoint — is named by file, set aside and rerun from the start, giving
//! the uninterrupted run's bytes; a bad or changed spec is refused naming its field and
//! leaving the results as they were; a claim with a heartbeat from the future is taken over once
//! it has been seen unchanged for the timeout. Last, a fault-injection run: random SIGKILLs, each
//! followed by damage of the kind a crash leaves, until 8 damages are made, then a resume to
//! the reference's bytes.
//!
//! The grid is `common::TINY_SWEEP`, as in `sweep_command.rs`: 2 × 2 shear points of 16 nodes,
//! ~1.5 s each.

use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

mod common;
use common::{
    TINY_NAME as NAME, TINY_POINTS as POINTS, TINY_SWEEP as SPEC, assert_same_results, copy_tree,
    point_dirs, read, scratch, spawn_sweep, sweep, vesphase, write_spec,
};

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn assert_exit(o: &Output, code: i32, what: &str) {
    assert_eq!(o.status.code(), Some(code), "{what}: {}", stderr(o));
}

/// The spec run once, uninterrupted (shared by the tests).
fn reference() -> &'static Path {
    static REF: OnceLock<PathBuf> = OnceLock::new();
    REF.get_or_init(|| {
        let dir = scratch("damage-reference");
        let spec = write_spec(&dir, SPEC);
        let o = sweep(&spec, &dir.join("results"), 2);
        assert_exit(&o, 0, "reference sweep");
        let root = dir.join("results").join(NAME);
        assert_eq!(point_dirs(&root).len(), POINTS);
        root
    })
}

/// A copy of the finished reference folder to damage.
fn finished_copy(name: &str) -> (PathBuf, String, PathBuf) {
    let dir = scratch(name);
    let spec = write_spec(&dir, SPEC);
    let results = dir.join("results");
    copy_tree(reference(), &results.join(NAME));
    let root = results.join(NAME);
    (results, spec, root)
}

fn checkpoint_step(dir: &Path) -> Option<u64> {
    let cp: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("checkpoint.json")).ok()?).ok()?;
    cp["state"]["step"].as_u64()
}

/// Launches the sweep and SIGKILLs it once some unfinished point has a checkpoint past
/// step 300; returns that point's folder.
fn killed_mid_run(spec: &str, results: &Path) -> PathBuf {
    let root = results.join(NAME);
    let mut child = spawn_sweep(spec, results, 2, None);
    let start = Instant::now();
    let dir = loop {
        let found = point_dirs(&root).into_values().find(|d| {
            !d.join("summary.json").exists() && checkpoint_step(d).is_some_and(|s| s >= 300)
        });
        if let Some(d) = found {
            break d;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "no checkpoint appeared"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "the sweep ended before a checkpoint"
        );
        std::thread::sleep(Duration::from_millis(5));
    };
    child.kill().unwrap();
    child.wait().unwrap();
    dir
}

#[test]
fn csv_cut_short_of_its_checkpoint_is_rerun_not_padded() {
    let dir = scratch("cut-short");
    let spec = write_spec(&dir, SPEC);
    let results = dir.join("results");
    let point = killed_mid_run(&spec, &results);
    let cp: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(point.join("checkpoint.json")).unwrap())
            .unwrap();
    let recorded = cp["trajectory_bytes"].as_u64().unwrap();
    // What a node crash can leave: the fsynced checkpoint, a CSV whose last rows never landed.
    let cut = recorded - 150;
    std::fs::OpenOptions::new()
        .write(true)
        .open(point.join("trajectory.csv"))
        .unwrap()
        .set_len(cut)
        .unwrap();
    let status = vesphase(&["status", results.join(NAME).to_str().unwrap()]);
    let report = String::from_utf8_lossy(&status.stdout).into_owned();
    assert!(report.contains("damaged  1"), "{report}");
    assert!(
        report.contains(&format!(
            "is {cut} bytes, the checkpoint records {recorded}"
        )),
        "{report}"
    );
    let o = sweep(&spec, &results, 2);
    assert_exit(&o, 0, "resume");
    let err = stderr(&o);
    let traj = point.join("trajectory.csv");
    assert!(
        err.contains(&format!("{}: is {cut} bytes", traj.display())),
        "{err}"
    );
    assert!(err.contains("run again from its start"), "{err}");
    assert!(err.contains("1 found damaged and rerun"), "{err}");
    assert!(
        point.join("damaged").is_dir(),
        "the damaged files are kept aside"
    );
    assert_same_results(&results.join(NAME), reference());
}

#[test]
fn corrupt_summary_is_not_counted_done() {
    let (results, spec, root) = finished_copy("corrupt-summary");
    let (key, point) = point_dirs(&root).into_iter().nth(1).unwrap();
    std::fs::write(point.join("summary.json"), "{\"scene\": tru").unwrap();
    let status = vesphase(&["status", root.to_str().unwrap()]);
    let report = String::from_utf8_lossy(&status.stdout).into_owned();
    assert!(report.contains("damaged  1"), "{report}");
    assert!(
        report.contains("summary.json: is not a valid summary"),
        "{report}"
    );
    assert!(report.contains("3 done"), "{report}");
    let o = sweep(&spec, &results, 2);
    assert_exit(&o, 0, "rerun");
    let err = stderr(&o);
    assert!(
        err.contains(&key) && err.contains("summary.json: is not a valid summary"),
        "{err}"
    );
    assert!(err.contains("3 already done, 1 run now"), "{err}");
    assert_same_results(&root, reference());
    // A finished point whose CSV is changed afterwards is caught by the summary's checksum.
    let traj = point.join("trajectory.csv");
    let mut bytes = read(&traj);
    let last = bytes.len() - 2;
    bytes[last] = if bytes[last] == b'1' { b'2' } else { b'1' };
    std::fs::write(&traj, &bytes).unwrap();
    let o = sweep(&spec, &results, 2);
    assert_exit(&o, 0, "rerun after an edit");
    assert!(stderr(&o).contains("checksum mismatch"), "{}", stderr(&o));
    assert_same_results(&root, reference());
}

#[test]
fn unusable_checkpoints_are_named_and_rerun_from_the_start() {
    for (case, damage) in [
        ("trajectory deleted", "trajectory.csv"),
        ("checkpoint corrupt", "checkpoint.json"),
    ] {
        let dir = scratch(&format!("checkpoint-{}", damage.replace('.', "-")));
        let spec = write_spec(&dir, SPEC);
        let results = dir.join("results");
        let point = killed_mid_run(&spec, &results);
        if damage == "trajectory.csv" {
            std::fs::remove_file(point.join(damage)).unwrap();
        } else {
            std::fs::write(point.join(damage), "{\"state\": {\"step\": 3").unwrap();
        }
        let o = sweep(&spec, &results, 2);
        assert_exit(&o, 0, case);
        let err = stderr(&o);
        let named = point.join(damage);
        assert!(err.contains(&named.display().to_string()), "{case}: {err}");
        assert!(err.contains("run again from its start"), "{case}: {err}");
        assert_same_results(&results.join(NAME), reference());
        // Nothing is skipped later: the next launch finds all done and runs nothing.
        let again = sweep(&spec, &results, 2);
        assert_exit(&again, 0, case);
        assert!(
            stderr(&again).contains("4 already done, 0 run now"),
            "{}",
            stderr(&again)
        );
    }
}

#[test]
fn bad_specs_name_their_field_and_write_nothing() {
    let dir = scratch("bad-fields");
    let results = dir.join("results");
    let huge_center = format!("[{}]", vec!["0.5"; 25_000_000].join(","));
    let cases: [(&str, &str, &str, &str); 9] = [
        (
            "duplicates",
            r#""capillary": [1, 2]"#,
            r#""capillary": [1, 1.0, 1e0]"#,
            "capillary: values must be distinct",
        ),
        (
            "range field",
            r#""capillary": [1, 2]"#,
            r#""capillary": {"min": 1, "max": 10, "count": 2, "scale": "linear"}"#,
            "capillary.scale: unknown field `scale`",
        ),
        (
            "huge count",
            r#""capillary": [1, 2]"#,
            r#""capillary": {"min": 1, "max": 10, "count": 1000000000000}"#,
            "capillary: count must be in [1, 10000], got 1000000000000",
        ),
        (
            "string",
            r#""capillary": [1, 2]"#,
            r#""capillary": "2""#,
            "capillary: invalid type: string \"2\"",
        ),
        (
            "overflow",
            r#""capillary": [1, 2]"#,
            r#""capillary": [1, 1e400]"#,
            "capillary[1]: number out of range",
        ),
        (
            "nan",
            r#""capillary": [1, 2]"#,
            r#""capillary": [1, NaN]"#,
            "capillary[1]: expected value",
        ),
        (
            "fraction",
            r#""points": 16"#,
            r#""points": 24.5"#,
            "base.resolution.points: invalid type: floating point `24.5`",
        ),
        (
            "center",
            r#""center": [0, 0]"#,
            &format!(r#""center": {huge_center}"#),
            "base.vesicle.center: holds more elements than it takes",
        ),
        (
            "timeout",
            r#""early_stop": false"#,
            r#""early_stop": false, "claim_timeout": 0"#,
            "claim_timeout: must be in [1, 86400] seconds, got 0",
        ),
    ];
    for (what, from, to, expect) in cases {
        assert!(SPEC.contains(from), "{what}");
        let spec = write_spec(&dir, &SPEC.replace(from, to));
        let o = sweep(&spec, &results, 2);
        assert_exit(&o, 2, what);
        let first = stderr(&o).lines().next().unwrap_or_default().to_string();
        assert!(first.contains(expect), "{what}: {first}");
        assert!(
            first.len() < 400,
            "{what}: the message quotes too much: {} chars",
            first.len()
        );
        assert!(
            !results.exists(),
            "{what}: a refused spec wrote {}",
            results.display()
        );
    }
    // A scene file's errors name their field too.
    let scene = dir.join("scene.json");
    std::fs::write(
        &scene,
        r#"{"flow": {"kind": "shear"}, "capillary": 2, "vesicle": {"reduced_area": 0.6, "center": [0, 0]},
            "duration": 1, "resolution": {"points": 24.5, "dt": 0.001, "order": 2}}"#,
    )
    .unwrap();
    let o = vesphase(&[
        "run",
        scene.to_str().unwrap(),
        "--out",
        dir.join("run").to_str().unwrap(),
    ]);
    assert_exit(&o, 2, "scene");
    assert!(
        stderr(&o).contains("resolution.points: invalid type"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_changed_spec_under_the_same_name_is_refused() {
    let (results, spec, root) = finished_copy("changed-spec");
    let stored = read(&root.join("spec.json"));
    for (what, from, to, expect) in [
        (
            "early_stop",
            r#""early_stop": false"#,
            r#""early_stop": true"#,
            "early_stop: true here, false stored",
        ),
        (
            "base",
            r#""duration": 60"#,
            r#""duration": 80"#,
            "base.duration (80.0 here, 60.0 stored)",
        ),
    ] {
        std::fs::write(&spec, SPEC.replace(from, to)).unwrap();
        let o = sweep(&spec, &results, 2);
        assert_exit(&o, 2, what);
        let err = stderr(&o);
        assert!(
            err.contains("holds the results of a different sweep named \"tiny\""),
            "{what}: {err}"
        );
        assert!(err.contains(expect), "{what}: {err}");
        assert!(
            err.contains("another \"name\""),
            "{what}: the remedy is missing: {err}"
        );
        assert_eq!(
            read(&root.join("spec.json")),
            stored,
            "{what}: spec.json was overwritten"
        );
    }
    assert_same_results(&root, reference());
    // A grown grid of the same sweep is accepted: the new points are added.
    std::fs::write(
        &spec,
        SPEC.replace(r#""capillary": [1, 2]"#, r#""capillary": [1, 2, 3]"#),
    )
    .unwrap();
    let o = sweep(&spec, &results, 2);
    assert_exit(&o, 0, "grown grid");
    assert!(
        stderr(&o).contains("6 points, 4 already done, 2 run now"),
        "{}",
        stderr(&o)
    );
    // A shrunk one is refused, naming the axis and the values it drops, and nothing is
    // written: its finished points would drop out of the tables.
    let stored = read(&root.join("spec.json"));
    let summary = read(&root.join("summary.csv"));
    std::fs::write(
        &spec,
        SPEC.replace(r#""capillary": [1, 2]"#, r#""capillary": [1, 3]"#),
    )
    .unwrap();
    let o = sweep(&spec, &results, 2);
    assert_exit(&o, 2, "shrunk grid");
    let err = stderr(&o);
    assert!(
        err.contains("the axis capillary drops 1 of its 3 stored values (2)")
            && err.contains("may only grow"),
        "{err}"
    );
    assert_eq!(
        read(&root.join("spec.json")),
        stored,
        "spec.json was overwritten"
    );
    assert_eq!(
        read(&root.join("summary.csv")),
        summary,
        "summary.csv was rewritten"
    );
}

#[test]
fn a_claim_from_the_future_is_taken_over_once_seen_unchanged() {
    let dir = scratch("future-claim");
    let spec = write_spec(
        &dir,
        &SPEC.replace(
            r#""early_stop": false"#,
            r#""early_stop": false, "claim_timeout": 2"#,
        ),
    );
    let results = dir.join("results");
    // Let the sweep lay out its folders, then plant the claim on one point before it runs.
    let plan = vesphase(&[
        "sweep",
        &spec,
        "--results",
        results.to_str().unwrap(),
        "--jobs",
        "1",
    ]);
    assert_exit(&plan, 0, "first sweep");
    let root = results.join(NAME);
    let (_, point) = point_dirs(&root).into_iter().next().unwrap();
    for f in ["summary.json", "trajectory.csv", "shapes.csv"] {
        std::fs::remove_file(point.join(f)).unwrap();
    }
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_secs_f64();
    let claim =
        serde_json::json!({"host": "elsewhere", "pid": 1, "since": now, "heartbeat": now + 3600.0});
    std::fs::write(point.join("claim.json"), claim.to_string()).unwrap();
    let status = vesphase(&["status", root.to_str().unwrap()]);
    let report = String::from_utf8_lossy(&status.stdout).into_owned();
    assert!(
        report.contains("SUSPECT (heartbeat ") && report.contains(" in the future"),
        "{report}"
    );
    let t = Instant::now();
    let o = sweep(&spec, &results, 2);
    let waited = t.elapsed().as_secs_f64();
    assert_exit(&o, 0, "sweep over the future claim");
    let err = stderr(&o);
    assert!(
        err.contains("is held by elsewhere pid 1; waiting for it to finish"),
        "{err}"
    );
    assert!(
        err.contains(" s in the future") && err.contains("taken over at"),
        "{err}"
    );
    // At least the timeout, by construction (the claim must be seen unchanged for 2 s); no
    // upper bound: how much longer depends on the machine's load.
    assert!(waited >= 2.0, "waited {waited:.1} s for a 2 s timeout");
    assert!(!point.join("claim.json").exists());
    assert_same_results(&root, reference());
}

/// xorshift64: the fault schedule is random but the same on every run of the test.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

/// Damages the fault-injection test makes before it resumes, and the kills it may spend on
/// them. How many damages a kill leaves depends on where it lands (before the first point has
/// a folder, or after a point has finished and dropped its checkpoint, there may be nothing to
/// damage), and that depends on the machine's load: so the test kills until it has made its
/// damages, under a cap, and asserts nothing about how many kills that took (the earlier
/// fixed 20 kills made 12 damages on an idle machine and 7 on a loaded one). Measured: 8
/// damages in 14 kills, 14 s. Each round leaves a damage with probability ≈ 1/2 once point
/// folders exist, so 60 kills fall short of 8 with probability < 10⁻⁶.
const DAMAGES: usize = 8;
const MAX_KILLS: usize = 60;

#[test]
fn kills_with_crash_damage_resume_to_the_reference_bytes() {
    let reference = reference();
    let dir = scratch("fault-injection");
    let spec = write_spec(&dir, SPEC);
    let results = dir.join("results");
    let root = results.join(NAME);
    let mut rng = Rng(0x5eed_1234_abcd_ef01);
    let mut damaged = Vec::new();
    let mut kills = 0;
    while damaged.len() < DAMAGES {
        assert!(
            kills < MAX_KILLS,
            "{MAX_KILLS} kills made only {} damages: {damaged:?}",
            damaged.len()
        );
        let round = kills;
        kills += 1;
        let mut child = spawn_sweep(&spec, &results, 2, None);
        std::thread::sleep(Duration::from_millis(150 + rng.below(1200)));
        child.kill().unwrap();
        child.wait().unwrap();
        // One file of the kind a crash can leave: a CSV's tail cut off (some rows never reached
        // the disk), or the checkpoint missing.
        let dirs: Vec<PathBuf> = point_dirs(&root).into_values().collect();
        if dirs.is_empty() {
            continue;
        }
        let d = &dirs[rng.below(dirs.len() as u64) as usize];
        if rng.below(2) == 0 {
            let f = d.join(if rng.below(2) == 0 {
                "trajectory.csv"
            } else {
                "shapes.csv"
            });
            if let Ok(m) = std::fs::metadata(&f) {
                let cut = m.len().saturating_sub(1 + rng.below(400));
                std::fs::OpenOptions::new()
                    .write(true)
                    .open(&f)
                    .unwrap()
                    .set_len(cut)
                    .unwrap();
                damaged.push(format!("{round}: cut {} to {cut}", f.display()));
            }
        } else if d.join("checkpoint.json").exists() {
            std::fs::remove_file(d.join("checkpoint.json")).unwrap();
            damaged.push(format!("{round}: removed {}/checkpoint.json", d.display()));
        }
    }
    let o = sweep(&spec, &results, 2);
    assert_exit(&o, 0, "final resume");
    eprintln!(
        "fault injection: {kills} kills for {} damages",
        damaged.len()
    );
    assert_same_results(&root, reference);
}
