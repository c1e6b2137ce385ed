//! End-to-end: the `vesphase sweep` and `vesphase plot` commands on a tiny 2 × 2 grid — resuming
//! after SIGKILL, `--jobs` independence, concurrent launches sharing one results folder, stale
//! and live claims, bad sweep files, and the phase diagram regenerated from stored results.
//!
//! Every point is 16 nodes, 30 000 steps (about 1.5 s of wall clock each), so a whole sweep
//! takes a few seconds and a SIGKILL reliably lands while points are mid-simulation.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Output};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// The tiny grid's steps a point: duration / dt.
const TOTAL_STEPS: u64 = 30_000;

mod common;
use common::svg_audit::{assert_figure, expected_markers, svg_markers};
use common::{
    TINY_NAME as NAME, TINY_POINTS as POINTS, TINY_SWEEP as SPEC, assert_same_results, copy_tree,
    point_dirs, read, scratch, spawn_sweep, sweep, vesphase, write_spec,
};

/// Waits for `child`, killing it and failing the test after `limit`.
fn wait_timeout(child: &mut Child, limit: Duration, what: &str) -> ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what}: still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Polls `cond` every 10 ms; false if it did not hold within `limit`.
fn poll_until(limit: Duration, mut cond: impl FnMut() -> bool) -> bool {
    let start = Instant::now();
    while !cond() {
        if start.elapsed() > limit {
            return false;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    true
}

fn read_json(p: &Path) -> serde_json::Value {
    serde_json::from_slice(&read(p)).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn assert_success(o: &Output, what: &str) {
    assert!(
        o.status.success(),
        "{what}: {:?}\n{}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
}

/// `(already done, run now)` from the sweep's count line
/// `sweep: 4 points, A already done, R run now[ (K continued from a checkpoint)], F failed`.
fn counts(stderr: &str) -> (usize, usize) {
    let line = stderr
        .lines()
        .rev()
        .find(|l| l.starts_with("sweep: ") && l.contains(" run now"))
        .unwrap_or_else(|| panic!("no final sweep line in: {stderr}"));
    let before = |phrase: &str| -> usize {
        let head = &line[..line.find(phrase).unwrap_or_else(|| panic!("{line}"))];
        head.rsplit(' ').next().unwrap().parse().unwrap()
    };
    assert_eq!(before(" points"), POINTS, "{line}");
    (before(" already done"), before(" run now"))
}

/// The reference: the spec run once, uninterrupted, with `--jobs 2` (shared by the tests).
fn reference() -> &'static Path {
    static REF: OnceLock<PathBuf> = OnceLock::new();
    REF.get_or_init(|| {
        let dir = scratch("reference");
        let spec = write_spec(&dir, SPEC);
        let t = Instant::now();
        let o = sweep(&spec, &dir.join("results"), 2);
        assert_success(&o, "reference sweep");
        eprintln!(
            "reference sweep (jobs 2): {:.2} s",
            t.elapsed().as_secs_f64()
        );
        let root = dir.join("results").join(NAME);
        let points = point_dirs(&root);
        assert_eq!(points.len(), POINTS);
        let csv = String::from_utf8(read(&root.join("summary.csv"))).unwrap();
        assert_eq!(csv.lines().count(), 1 + POINTS, "{csv}");
        for (key, dir) in &points {
            let s = read_json(&dir.join("summary.json"));
            assert_eq!(s["status"], "completed", "{key}");
            assert_eq!(s["steps"], TOTAL_STEPS, "{key}");
            assert!(!dir.join("checkpoint.json").exists(), "{key}");
            assert!(!dir.join("claim.json").exists(), "{key}");
        }
        root
    })
}

fn hostname() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .unwrap()
        .trim()
        .to_string()
}

/// Writes a claim on the point in `dir` as process `pid` of this host would.
fn write_claim(dir: &Path, pid: u32) {
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_secs_f64();
    std::fs::create_dir_all(dir).unwrap();
    let claim = serde_json::json!({"host": hostname(), "pid": pid, "since": now, "heartbeat": now});
    std::fs::write(dir.join("claim.json"), claim.to_string()).unwrap();
}

/// The `step` column of a trajectory, after checking it has exactly one header line.
fn trajectory_steps(text: &str, what: &str) -> Vec<u64> {
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    let col = header
        .split(',')
        .position(|c| c == "step")
        .unwrap_or_else(|| panic!("{what}: no step column in {header}"));
    lines
        .map(|l| {
            assert_ne!(l, header, "{what}: a second header line");
            l.split(',').nth(col).unwrap().parse().unwrap_or_else(|e| {
                panic!("{what}: bad step in {l:?}: {e}");
            })
        })
        .collect()
}

/// `state.step` of a point's checkpoint, if it has one.
fn checkpoint_step(dir: &Path) -> Option<u64> {
    let text = std::fs::read_to_string(dir.join("checkpoint.json")).ok()?;
    let cp: serde_json::Value = serde_json::from_str(&text).ok()?;
    cp["state"]["step"].as_u64()
}

#[test]
fn resume_after_sigkill_gives_identical_summary() {
    let reference = reference();
    let dir = scratch("resume");
    let spec = write_spec(&dir, SPEC);
    let results = dir.join("results");
    let root = results.join(NAME);

    let mut child = spawn_sweep(&spec, &results, 2, Some(&dir.join("killed.log")));
    let t = Instant::now();
    // Kill once a point has finished and another is at most half-way with a checkpoint: the
    // resume then has finished points to skip and a point with most of its run ahead.
    let seen = poll_until(Duration::from_secs(60), || {
        let points = point_dirs(&root);
        points.values().any(|d| d.join("summary.json").exists())
            && points.values().any(|d| {
                !d.join("summary.json").exists()
                    && checkpoint_step(d).is_some_and(|s| s <= TOTAL_STEPS / 2)
            })
    });
    child.kill().unwrap();
    let status = child.wait().unwrap();
    assert!(seen, "no checkpoint appeared within 60 s");
    assert!(!status.success(), "killed sweep exited {status:?}");
    eprintln!(
        "SIGKILL after {:.2} s: {status:?}",
        t.elapsed().as_secs_f64()
    );

    // A point killed mid-simulation: checkpointed, not finished.
    let points = point_dirs(&root);
    assert_eq!(points.len(), POINTS);
    let killed: Vec<(&String, &PathBuf)> = points
        .iter()
        .filter(|(_, d)| d.join("checkpoint.json").exists() && !d.join("summary.json").exists())
        .collect();
    assert!(!killed.is_empty(), "no point was killed mid-run");
    let done_before = points
        .values()
        .filter(|d| d.join("summary.json").exists())
        .count();
    // The killed point with most of its run still ahead.
    let (key, point) = *killed
        .iter()
        .min_by_key(|(_, d)| checkpoint_step(d))
        .unwrap();
    let cp = read_json(&point.join("checkpoint.json"));
    let step = cp["state"]["step"].as_u64().unwrap();
    let kept_bytes = cp["trajectory_bytes"].as_u64().unwrap() as usize;
    let traj_len = read(&point.join("trajectory.csv")).len();
    eprintln!(
        "{} point(s) killed mid-run, {done_before} finished before the kill; point {key} \
         checkpointed at step {step} of {TOTAL_STEPS} ({kept_bytes} of {traj_len} trajectory bytes)",
        killed.len()
    );
    assert!(step > 0 && step < TOTAL_STEPS, "checkpoint step {step}");
    assert!(traj_len >= kept_bytes);

    let t = Instant::now();
    let o = sweep(&spec, &results, 2);
    assert_success(&o, "resumed sweep");
    let stderr = String::from_utf8_lossy(&o.stderr);
    let (already, ran) = counts(&stderr);
    eprintln!(
        "resume: {:.2} s, {already} already done, {ran} run now",
        t.elapsed().as_secs_f64()
    );
    assert_eq!(already, done_before, "{stderr}");
    // The count line says how many continued from a checkpoint (every point killed mid-run),
    // and the last line counts the labels and names the table, the figure and the page.
    assert!(
        stderr.contains(&format!("({} continued from a checkpoint)", killed.len())),
        "{stderr}"
    );
    let last = stderr.lines().last().unwrap();
    assert!(
        last.starts_with("results: migration ")
            && last.contains("; dynamics ")
            && last.contains("; 0 failed; ")
            && last.ends_with("phase-diagram.html"),
        "{last}"
    );
    assert!(
        !stderr.contains("damaged"),
        "a plain SIGKILL damages nothing: {stderr}"
    );
    assert_eq!(already + ran, POINTS, "{stderr}");

    // summary.csv is byte-identical to the uninterrupted run's.
    assert_eq!(
        String::from_utf8(read(&root.join("summary.csv"))).unwrap(),
        String::from_utf8(read(&reference.join("summary.csv"))).unwrap()
    );
    // The resumed point continued from its checkpoint (its summary says at which step), and
    // its rows are exactly an uninterrupted run's: nothing duplicated or lost. (Its kept rows
    // are checksummed: a changed byte there would make the point damaged and rerun.)
    let s = read_json(&point.join("summary.json"));
    assert_eq!(s["resumed_from"], serde_json::json!([step]), "{key}");
    let want = read(&reference.join("points").join(key).join("trajectory.csv"));
    let got = read(&point.join("trajectory.csv"));
    assert!(
        got == want,
        "{key}: resumed trajectory is not the kept prefix plus the reference's remainder"
    );
    assert_eq!(s["status"], "completed");
    assert_eq!(s["steps"], TOTAL_STEPS);
    eprintln!(
        "point {key}: resumed from step {step}, re-ran {} of {TOTAL_STEPS} steps",
        TOTAL_STEPS - step
    );
    assert!(!point.join("checkpoint.json").exists());
    assert!(!point.join("claim.json").exists());
    // Every other point (killed or not) matches the reference exactly.
    for (k, d) in &points {
        let refdir = reference.join("points").join(k);
        assert!(d.join("summary.json").exists(), "{k}: not finished");
        assert!(
            read(&d.join("shapes.csv")) == read(&refdir.join("shapes.csv")),
            "{k}: shapes.csv differs"
        );
        if k != key {
            assert!(
                read(&d.join("trajectory.csv")) == read(&refdir.join("trajectory.csv")),
                "{k}: trajectory.csv differs"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir); // kept only when the test fails
}

#[test]
fn jobs_one_and_two_give_identical_results() {
    let reference = reference();
    let dir = scratch("jobs1");
    let spec = write_spec(&dir, SPEC);
    let t = Instant::now();
    let o = sweep(&spec, &dir.join("results"), 1);
    assert_success(&o, "sweep --jobs 1");
    let (already, ran) = counts(&String::from_utf8_lossy(&o.stderr));
    eprintln!(
        "sweep --jobs 1: {:.2} s, {ran} points run",
        t.elapsed().as_secs_f64()
    );
    assert_eq!((already, ran), (0, POINTS));
    assert_same_results(&dir.join("results").join(NAME), reference);
    let _ = std::fs::remove_dir_all(&dir); // kept only when the test fails
}

#[test]
fn two_concurrent_launches_share_the_grid() {
    let reference = reference();
    let dir = scratch("concurrent");
    let spec = write_spec(&dir, SPEC);
    let results = dir.join("results");
    let root = results.join(NAME);
    let t = Instant::now();
    let logs = [dir.join("a.log"), dir.join("b.log")];
    let mut a = spawn_sweep(&spec, &results, 1, Some(&logs[0]));
    let mut b = spawn_sweep(&spec, &results, 1, Some(&logs[1]));
    let limit = Duration::from_secs(90);
    let sa = wait_timeout(&mut a, limit, "first sweep");
    let sb = wait_timeout(&mut b, limit, "second sweep");
    let errs: Vec<String> = logs
        .iter()
        .map(|l| std::fs::read_to_string(l).unwrap())
        .collect();
    assert!(sa.success(), "first: {sa:?}\n{}", errs[0]);
    assert!(sb.success(), "second: {sb:?}\n{}", errs[1]);
    let ran: Vec<usize> = errs.iter().map(|e| counts(e).1).collect();
    eprintln!(
        "two concurrent sweeps (jobs 1 each): {:.2} s, points run {ran:?}",
        t.elapsed().as_secs_f64()
    );
    // Each point ran to the end exactly once, and the work was really shared.
    assert_eq!(ran.iter().sum::<usize>(), POINTS, "{errs:?}");
    assert!(ran.iter().all(|&r| r >= 1), "one process ran everything");

    for (key, d) in point_dirs(&root) {
        assert!(d.join("summary.json").exists(), "{key}: not finished");
        assert!(!d.join("claim.json").exists(), "{key}: claim left behind");
        let text = std::fs::read_to_string(d.join("trajectory.csv")).unwrap();
        let steps = trajectory_steps(&text, &key);
        assert_eq!(steps.len() as u64, TOTAL_STEPS / 20 + 1, "{key}");
        assert_eq!(steps[0], 0, "{key}");
        assert!(
            steps.windows(2).all(|w| w[0] < w[1]),
            "{key}: step column not strictly increasing"
        );
    }
    assert_same_results(&root, reference);
    let _ = std::fs::remove_dir_all(&dir); // kept only when the test fails
}

#[test]
fn stale_claim_is_taken_over() {
    let reference = reference();
    let keys: Vec<String> = point_dirs(reference).into_keys().collect();

    // A claim by a dead process of this host (pid above pid_max) is taken over.
    let dir = scratch("stale");
    let spec = write_spec(&dir, SPEC);
    let results = dir.join("results");
    let root = results.join(NAME);
    let point = root.join("points").join(&keys[0]);
    write_claim(&point, 4_194_304 + 7);
    let mut child = spawn_sweep(&spec, &results, 2, Some(&dir.join("stale.log")));
    let t = Instant::now();
    let status = wait_timeout(
        &mut child,
        Duration::from_secs(60),
        "sweep over a stale claim",
    );
    let err = std::fs::read_to_string(dir.join("stale.log")).unwrap();
    assert!(status.success(), "{status:?}\n{err}");
    eprintln!(
        "stale claim taken over: sweep took {:.2} s",
        t.elapsed().as_secs_f64()
    );
    assert_eq!(counts(&err), (0, POINTS), "{err}");
    assert_eq!(
        read_json(&point.join("summary.json"))["status"],
        "completed"
    );
    assert!(!point.join("claim.json").exists(), "claim not released");
    assert_same_results(&root, reference);
    let _ = std::fs::remove_dir_all(&dir);

    // A live claim (this host, a running process) blocks the point until its process dies.
    let dir = scratch("live");
    let spec = write_spec(&dir, SPEC);
    let results = dir.join("results");
    let root = results.join(NAME);
    let point = root.join("points").join(&keys[0]);
    let mut holder = Command::new("sleep").arg("120").spawn().unwrap();
    write_claim(&point, holder.id());
    let mut child = spawn_sweep(&spec, &results, 2, Some(&dir.join("live.log")));
    let t = Instant::now();
    let others_done = |root: &Path| {
        point_dirs(root)
            .iter()
            .filter(|(k, d)| **k != keys[0] && d.join("summary.json").exists())
            .count()
    };
    if !poll_until(Duration::from_secs(60), || others_done(&root) == POINTS - 1) {
        let _ = holder.kill();
        let _ = holder.wait();
        let _ = child.kill();
        let _ = child.wait();
        panic!("the sweep did not finish the unclaimed points");
    }
    let others = t.elapsed().as_secs_f64();
    // Give the sweep several of its 0.5 s polls: it must keep waiting, not run the point.
    std::thread::sleep(Duration::from_millis(1500));
    let still_running = child.try_wait().unwrap().is_none();
    let untouched = !point.join("trajectory.csv").exists() && !point.join("summary.json").exists();
    let claim_pid = read_json(&point.join("claim.json"))["pid"].as_u64();
    let holder_pid = holder.id();
    holder.kill().unwrap();
    holder.wait().unwrap(); // reaped: /proc/<pid> is gone, the claim is stale now
    let t_release = Instant::now();
    let status = wait_timeout(&mut child, Duration::from_secs(60), "sweep after release");
    let err = std::fs::read_to_string(dir.join("live.log")).unwrap();
    eprintln!(
        "live claim: other points done after {others:.2} s; point finished {:.2} s after the \
         holder died",
        t_release.elapsed().as_secs_f64()
    );
    assert!(still_running, "the sweep gave up on a live claim: {err}");
    assert!(
        untouched,
        "the sweep ran a point another live process holds"
    );
    assert_eq!(
        claim_pid,
        Some(holder_pid as u64),
        "the live claim was replaced"
    );
    assert!(status.success(), "{status:?}\n{err}");
    assert_eq!(counts(&err), (0, POINTS), "{err}");
    assert_eq!(
        read_json(&point.join("summary.json"))["status"],
        "completed"
    );
    assert!(!point.join("claim.json").exists(), "claim not released");
    assert_same_results(&root, reference);
    let _ = std::fs::remove_dir_all(&dir); // kept only when the test fails
}

#[test]
fn bad_specs_are_rejected_before_anything_is_written() {
    let cases = [
        (
            "empty-axis",
            r#""viscosity_ratio": [1, 5]"#,
            r#""viscosity_ratio": []"#,
            "viscosity_ratio: ",
        ),
        (
            "negative-ca",
            r#""capillary": [1, 2]"#,
            r#""capillary": [-1]"#,
            "capillary: ",
        ),
        (
            "count-zero",
            r#""capillary": [1, 2]"#,
            r#""capillary": {"min": 1, "max": 2, "count": 0}"#,
            "capillary: ",
        ),
        (
            "unknown-field",
            r#""name": "tiny","#,
            r#""name": "tiny", "colour": 1,"#,
            "colour",
        ),
        // A name the file system cannot hold as a folder: refused up front, nothing created.
        (
            "long-name",
            r#""name": "tiny","#,
            Box::leak(format!(r#""name": "{}","#, "n".repeat(300)).into_boxed_str()),
            "name: must be 1 to 100",
        ),
    ];
    for (case, find, replace, expect) in cases {
        let dir = scratch(&format!("bad-{case}"));
        let text = SPEC.replacen(find, replace, 1);
        assert_ne!(text, SPEC, "{case}: replacement did not apply");
        let spec = write_spec(&dir, &text);
        let results = dir.join("results");
        std::fs::create_dir_all(&results).unwrap();
        let o = sweep(&spec, &results, 1);
        let err = String::from_utf8_lossy(&o.stderr);
        eprintln!("{case}: {}", err.trim());
        assert_eq!(o.status.code(), Some(2), "{case}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{case}: not one line: {err}");
        assert!(
            err.contains(expect),
            "{case}: expected {expect:?} in: {err}"
        );
        assert!(!results.join(NAME).exists(), "{case}: results written");
        assert_eq!(std::fs::read_dir(&results).unwrap().count(), 0, "{case}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn plot_regenerates_the_figure_from_stored_results() {
    // A finished sweep: delete its figure and regenerate it from the stored results.
    let reference = reference();
    let dir = scratch("plot");
    let root = dir.join(NAME);
    copy_tree(reference, &root);
    let original = std::fs::read_to_string(root.join("phase-diagram.svg")).unwrap();
    std::fs::remove_file(root.join("phase-diagram.svg")).unwrap();
    let t = Instant::now();
    let o = vesphase(&["plot", root.to_str().unwrap()]);
    let took = t.elapsed().as_secs_f64();
    assert_success(&o, "vesphase plot");
    let svg = std::fs::read_to_string(root.join("phase-diagram.svg")).unwrap();
    assert_figure(&svg, "tiny (4 points), reduced area ν = 0.60");
    let csv = std::fs::read_to_string(root.join("summary.csv")).unwrap();
    let want = expected_markers(&csv);
    let got = svg_markers(&svg);
    eprintln!("plot of the sweep: {took:.3} s, markers {got:?} (circles, triangles, squares, ×)");
    assert_eq!(got, want);
    assert_eq!(got.0 + got.1 + got.2 + got.3, POINTS);
    assert!(
        svg == original,
        "regenerated figure differs from the sweep's"
    );

    // A hand-written stored result: 4 points, mixed labels, one failed.
    let fixture = dir.join("fixture");
    std::fs::create_dir_all(&fixture).unwrap();
    std::fs::write(
        fixture.join("spec.json"),
        r#"{"name": "fixture",
  "base": {"flow": {"kind": "taylor_green", "vortex_size": 18},
    "vesicle": {"reduced_area": 0.75, "center": [4.5, 9.0], "angle_deg": 90},
    "duration": 100, "resolution": {"points": 32, "dt": 0.001}},
  "capillary": [0.1, 1], "viscosity_ratio": [1, 10]}"#,
    )
    .unwrap();
    let summary = "\
key,capillary,viscosity_ratio,start,center_x,center_y,angle_deg,migration,dynamics,mean_inclination_deg,tumbling_period,tank_treading_frequency,drift_rate,drift_rate_stderr,status,stopped_early,steps,final_time,max_area_error,max_length_error
00000000000000a1,0.1,1,0,4.5,9,90,inward,tank_treading,21.5,,0.05,-0.01,0.001,stopped,true,40000,40,0.0001,0.0002
00000000000000a2,0.1,10,0,4.5,9,90,outward,tumbling,,12.3,,0.02,0.001,completed,false,100000,100,0.0001,0.0002
00000000000000a3,1,1,0,4.5,9,90,undetermined,undetermined,,,,,,completed,false,100000,100,0.0001,0.0002
00000000000000a4,1,10,0,4.5,9,90,outward,tumbling,,,,,,failed,false,5000,5,0.2,0.1
";
    std::fs::write(fixture.join("summary.csv"), summary).unwrap();
    let t = Instant::now();
    let o = vesphase(&["plot", fixture.to_str().unwrap()]);
    let took = t.elapsed().as_secs_f64();
    assert_success(&o, "vesphase plot on the fixture");
    let svg = std::fs::read_to_string(fixture.join("phase-diagram.svg")).unwrap();
    assert_figure(&svg, "fixture (4 points), reduced area ν = 0.75");
    let got = svg_markers(&svg);
    eprintln!("plot of the fixture: {took:.3} s, markers {got:?}");
    assert_eq!(got, (1, 1, 1, 1));
    assert_eq!(expected_markers(summary), got);
    // Both cell colours: inward and outward points exist.
    use vesphase_sweep::plot::phase_diagram::marks::CELL_INKS;
    for c in &CELL_INKS[..2] {
        assert!(svg.contains(&format!("fill=\"#{:02X}{:02X}{:02X}\"", c.0, c.1, c.2)));
    }
    let _ = std::fs::remove_dir_all(&dir); // kept only when the test fails
}
