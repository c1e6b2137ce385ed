//! Helpers shared by the end-to-end tests (each test crate uses some of them).
#![allow(dead_code)]

pub mod label_cases;
pub mod svg_audit;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};

/// The tiny grid of `sweep_command.rs` and `damage.rs`: 2 Ca × 2 λ in shear, 16 nodes, 30 000
/// steps a point (~1.5 s each); λ = 1 tank-treads, λ = 5 tumbles at ν = 0.6.
pub const TINY_SWEEP: &str = r#"{ "name": "tiny",
  "base": { "flow": {"kind": "shear"}, "vesicle": {"reduced_area": 0.6, "center": [0, 0], "angle_deg": 45},
    "duration": 60, "resolution": {"points": 16, "dt": 0.002, "order": 2}, "output": {"every": 20} },
  "capillary": [1, 2], "viscosity_ratio": [1, 5], "checkpoint_every": 100, "early_stop": false }"#;
/// Its `name`.
pub const TINY_NAME: &str = "tiny";
/// Its number of points.
pub const TINY_POINTS: usize = 4;

/// Runs the `vesphase` binary with `args` and waits for it.
pub fn vesphase(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_vesphase"))
        .args(args)
        .output()
        .expect("run vesphase")
}

/// The arguments of `vesphase sweep SPEC --results RESULTS --jobs N`.
fn sweep_args(spec: &str, results: &Path, jobs: usize) -> Vec<String> {
    let results = results.to_str().unwrap();
    [
        "sweep",
        spec,
        "--results",
        results,
        "--jobs",
        &jobs.to_string(),
    ]
    .map(String::from)
    .to_vec()
}

/// `vesphase sweep SPEC --results RESULTS --jobs N` run to completion.
pub fn sweep(spec: &str, results: &Path, jobs: usize) -> Output {
    let args = sweep_args(spec, results, jobs);
    vesphase(&args.iter().map(String::as_str).collect::<Vec<_>>())
}

/// The same, as a child process; its stderr goes to `log` (`None`: discarded).
pub fn spawn_sweep(spec: &str, results: &Path, jobs: usize, log: Option<&Path>) -> Child {
    let stderr = match log {
        Some(log) => Stdio::from(std::fs::File::create(log).unwrap()),
        None => Stdio::null(),
    };
    Command::new(env!("CARGO_BIN_EXE_vesphase"))
        .args(sweep_args(spec, results, jobs))
        .stdout(Stdio::null())
        .stderr(stderr)
        .spawn()
        .expect("spawn vesphase sweep")
}

/// A fresh, empty scratch folder named after the test process and `name`.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vesphase-e2e-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub fn write_spec(dir: &Path, text: &str) -> String {
    let p = dir.join("spec.json");
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

/// `points/<key>/` directories of a sweep's results folder, by key.
pub fn point_dirs(root: &Path) -> BTreeMap<String, PathBuf> {
    let Ok(entries) = std::fs::read_dir(root.join("points")) else {
        return BTreeMap::new();
    };
    entries
        .map(|e| e.unwrap())
        .filter(|e| e.file_type().unwrap().is_dir())
        .map(|e| (e.file_name().into_string().unwrap(), e.path()))
        .collect()
}

pub fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

pub fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            copy_tree(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

/// Every point finished, and summary.csv and every trajectory.csv and shapes.csv byte-identical
/// to the reference's; no NUL byte anywhere.
pub fn assert_same_results(root: &Path, reference: &Path) {
    let got = point_dirs(root);
    let want = point_dirs(reference);
    assert_eq!(
        got.keys().collect::<Vec<_>>(),
        want.keys().collect::<Vec<_>>()
    );
    for (key, dir) in &got {
        assert!(dir.join("summary.json").exists(), "{key}: not finished");
        for f in ["trajectory.csv", "shapes.csv"] {
            let bytes = read(&dir.join(f));
            assert!(!bytes.contains(&0), "{key}/{f} holds NUL bytes");
            assert!(
                bytes == read(&want[key].join(f)),
                "{key}/{f} differs from the reference"
            );
        }
    }
    assert_eq!(
        String::from_utf8(read(&root.join("summary.csv"))).unwrap(),
        String::from_utf8(read(&reference.join("summary.csv"))).unwrap(),
        "summary.csv differs from the reference"
    );
}

/// Waits while `child` runs until `ready()` holds (checked every 10 ms, for at most 300 s),
/// then kills it (SIGKILL) and reaps it. `what` names what is waited for, in the failure.
pub fn kill_when(child: &mut Child, what: &str, ready: impl Fn() -> bool) {
    let start = std::time::Instant::now();
    while !ready() {
        assert!(
            start.elapsed() < std::time::Duration::from_secs(300),
            "{what} never happened"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "the sweep ended before {what}"
        );
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    child.kill().unwrap();
    child.wait().unwrap();
}

/// Resumes the sweep `spec` into `dir` (one job) and asserts that it ends well with the results
/// of `reference`: every point's outputs, `summary.csv` and `boundary.csv` byte-identical.
pub fn resume_to_the_same_results(spec: &str, dir: &Path, root: &Path, reference: &Path) {
    let o = sweep(spec, dir, 1);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert_same_results(root, reference);
    assert_eq!(
        read(&root.join("boundary.csv")),
        read(&reference.join("boundary.csv"))
    );
}

/// Writes `text` as `dir/scene.json`; its path.
pub fn write_scene(dir: &Path, text: &str) -> String {
    let p = dir.join("scene.json");
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}
