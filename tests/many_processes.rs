//! End-to-end: eight `vesphase sweep` processes on one results folder of 2,000 trivial points
//! (Taylor–Green, 16 nodes, 20 steps each: the runner's own work is what is left). Every point
//! is run to its end exactly once (the processes' "run now" counts add up to the grid), no
//! claim is left behind, and the tables and every point's files are byte-identical to one
//! process's run of the same sweep: the claims and the per-process ledgers of settled points
//! (`folder::Ledger`) hold under concurrency, and whichever process writes the tables last
//! writes them whole.
//!
//! No process waits on another's tables: each writes its own from its own ledger, whole, to a
//! temporary name and renames it, so the only waits are on points another process holds.

use std::path::Path;
use std::process::Child;
use std::time::{Duration, Instant};

mod common;
use common::{assert_same_results, point_dirs, read, scratch, spawn_sweep, sweep, write_spec};

const NAME: &str = "many-processes";
/// 50 × 40 points.
const POINTS: usize = 2_000;
/// Concurrent processes.
const PROCESSES: usize = 8;

/// 20 steps a point at N = 16, no extension: a few milliseconds of stepping.
const SPEC: &str = r#"{
  "name": "many-processes",
  "base": {
    "flow": { "kind": "taylor_green", "vortex_size": 18 },
    "vesicle": { "reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90 },
    "duration": 0.2,
    "resolution": { "points": 16, "dt": 0.01, "order": 2 },
    "output": { "every": 10 }
  },
  "capillary": { "min": 0.1, "max": 10, "count": 50 },
  "viscosity_ratio": { "min": 1, "max": 10, "count": 40 },
  "extend_up_to": 1,
  "checkpoint_every": 1000
}"#;

/// `run now` of a sweep's final line `sweep: P points, A already done, R run now, F failed`.
fn ran(log: &str) -> usize {
    let line = log
        .lines()
        .rev()
        .find(|l| l.starts_with("sweep: ") && l.contains(" run now"))
        .unwrap_or_else(|| panic!("no final sweep line in: {log}"));
    let nums: Vec<usize> = line
        .split(|c: char| !c.is_ascii_digit())
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().unwrap())
        .collect();
    assert_eq!(nums[0], POINTS, "{line}");
    nums[2]
}

/// Waits for every child, killing all and failing after `limit` (far above the few tens of
/// seconds the test takes on a loaded 2-core machine).
fn wait_all(children: &mut [Child], limit: Duration) {
    let start = Instant::now();
    for (k, c) in children.iter_mut().enumerate() {
        loop {
            if let Some(status) = c.try_wait().unwrap() {
                assert!(status.success(), "process {k}: {status:?}");
                break;
            }
            if start.elapsed() > limit {
                let _ = c.kill();
                panic!("process {k} still running after {limit:?}");
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }
}

fn assert_same_file(root: &Path, reference: &Path, name: &str) {
    assert!(
        read(&root.join(name)) == read(&reference.join(name)),
        "{name} differs from the single process's"
    );
}

#[test]
fn eight_processes_on_one_folder_run_each_point_once_and_write_whole_tables() {
    let dir = scratch("many-processes");
    let spec = write_spec(&dir, SPEC);

    let t = Instant::now();
    let single = sweep(&spec, &dir.join("single"), 2);
    assert!(
        single.status.success(),
        "{}",
        String::from_utf8_lossy(&single.stderr)
    );
    let single_wall = t.elapsed().as_secs_f64();
    let reference = dir.join("single").join(NAME);
    assert_eq!(ran(&String::from_utf8_lossy(&single.stderr)), POINTS);

    let results = dir.join("shared");
    let logs: Vec<_> = (0..PROCESSES)
        .map(|k| dir.join(format!("process-{k}.log")))
        .collect();
    let t = Instant::now();
    let mut children: Vec<Child> = logs
        .iter()
        .map(|log| spawn_sweep(&spec, &results, 1, Some(log)))
        .collect();
    wait_all(&mut children, Duration::from_secs(1200));
    let shared_wall = t.elapsed().as_secs_f64();
    let counts: Vec<usize> = logs
        .iter()
        .map(|l| ran(&std::fs::read_to_string(l).unwrap()))
        .collect();
    eprintln!(
        "{POINTS} points: one process (--jobs 2) {single_wall:.1} s; \
         {PROCESSES} processes (--jobs 1) {shared_wall:.1} s, points run {counts:?}"
    );
    // A process says it waits only once nothing else is left, once per claim (each other
    // process holds one point at a time): not once per point it passed over. No claim is
    // ever read half-written ("? pid 0": an empty claim between its create and its write).
    for l in &logs {
        let log = std::fs::read_to_string(l).unwrap();
        let waits = log.lines().filter(|l| l.contains(" is held by ")).count();
        assert!(
            waits <= 2 * PROCESSES,
            "{waits} wait messages in {}",
            l.display()
        );
        assert!(!log.contains("held by ? pid 0"), "{}", l.display());
    }
    // Each point ran to its end exactly once, and the work was shared.
    assert_eq!(counts.iter().sum::<usize>(), POINTS, "{counts:?}");
    assert!(
        counts.iter().filter(|&&c| c > 0).count() >= 2,
        "one process ran everything: {counts:?}"
    );

    let root = results.join(NAME);
    let points = point_dirs(&root);
    assert_eq!(points.len(), POINTS);
    for (key, d) in &points {
        assert!(!d.join("claim.json").exists(), "{key}: claim left behind");
    }
    // summary.csv (and every point's trajectory and shapes), then the other tables.
    assert_same_results(&root, &reference);
    assert_same_file(&root, &reference, "boundary.csv");
    let rows = |p: &Path| {
        String::from_utf8(read(&p.join("timing.csv")))
            .unwrap()
            .lines()
            .count()
    };
    assert_eq!(rows(&root), 1 + POINTS, "timing.csv is not whole");
    let _ = std::fs::remove_dir_all(&dir); // kept only when the test fails
}
