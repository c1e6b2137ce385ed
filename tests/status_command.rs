//! End-to-end: `vesphase status` on a finished tiny sweep, then on the same folder with its points
//! put by hand into every state a cluster sweep shows — done, failed, running under a live claim
//! of this host and of another host, stale (dead pid here; silent heartbeat elsewhere) and
//! pending — and on bad folders.
//!
//! The sweep is 2 Ca × 4 λ in shear at 16 nodes and 2 500 steps per point: well under a second
//! each.

use std::path::Path;
use std::process::{Command, Output};

mod common;
use common::{scratch, vesphase};

const SPEC: &str = r#"{ "name": "tiny-status",
  "base": { "flow": {"kind": "shear"}, "vesicle": {"reduced_area": 0.6, "center": [0, 0], "angle_deg": 45},
    "duration": 5, "resolution": {"points": 16, "dt": 0.002, "order": 2}, "output": {"every": 20} },
  "capillary": [1, 2], "viscosity_ratio": [1, 2, 3, 5], "checkpoint_every": 500, "early_stop": false, "extend_up_to": 1,
  "escalation": [] }"#;
const NAME: &str = "tiny-status";
const POINTS: usize = 8;

fn stdout(o: &Output, what: &str) -> String {
    assert!(
        o.status.success(),
        "{what}: {:?}\n{}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn now() -> f64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_secs_f64()
}

fn hostname() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .unwrap()
        .trim()
        .to_string()
}

/// Writes `claim.json` as a sweep process `pid` on `host` would have, claimed `since_ago`
/// seconds ago with its last heartbeat `beat_ago` seconds ago.
fn write_claim(dir: &Path, host: &str, pid: u32, since_ago: f64, beat_ago: f64) {
    let t = now();
    let claim = serde_json::json!({"host": host, "pid": pid, "since": t - since_ago,
        "heartbeat": t - beat_ago});
    std::fs::write(dir.join("claim.json"), claim.to_string()).unwrap();
}

/// The line under `running` that names point `key`.
fn line_of<'s>(out: &'s str, key: &str) -> &'s str {
    out.lines()
        .find(|l| l.contains(&format!("[{key}]")))
        .unwrap_or_else(|| panic!("no line for point {key} in:\n{out}"))
}

#[test]
fn status_counts_done_running_stale_failed_and_pending() {
    let dir = scratch("status");
    let spec = dir.join("spec.json");
    std::fs::write(&spec, SPEC).unwrap();
    let results = dir.join("results");
    let o = vesphase(&[
        "sweep",
        spec.to_str().unwrap(),
        "--results",
        results.to_str().unwrap(),
        "--jobs",
        "2",
    ]);
    stdout(&o, "tiny sweep");
    let root = results.join(NAME);

    // Finished: everything done, whether asked about the sweep's folder or its parent.
    let out = stdout(&vesphase(&["status", root.to_str().unwrap()]), "status");
    eprintln!("{out}");
    assert!(
        out.starts_with(&format!("{NAME}: {}\n", root.display())),
        "{out}"
    );
    let total =
        format!("total: {POINTS} points: {POINTS} done, 0 running (0 stale), 0 failed, 0 pending");
    assert_eq!(out.lines().last(), Some(total.as_str()), "{out}");
    let parent = stdout(
        &vesphase(&["status", results.to_str().unwrap()]),
        "status of --results",
    );
    assert_eq!(parent, out, "the --results folder reports its one sweep");

    // Put the points, in grid order, into every state by hand.
    let summary_csv = std::fs::read_to_string(root.join("summary.csv")).unwrap();
    let keys: Vec<String> = summary_csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().to_string())
        .collect();
    assert_eq!(keys.len(), POINTS);
    let point = |i: usize| root.join("points").join(&keys[i]);
    let unfinish = |i: usize| std::fs::remove_file(point(i).join("summary.json")).unwrap();
    // 0, 1: done. 2: failed.
    let failed = point(2).join("summary.json");
    let mut s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&failed).unwrap()).unwrap();
    s["status"] = "failed".into();
    s["reason"] = "area error 6.1e-2 above 5e-2 at t = 3.2".into();
    std::fs::write(&failed, s.to_string()).unwrap();
    // 3: running here, under a live process, claimed 2 min 5 s ago.
    let mut holder = Command::new("sleep").arg("60").spawn().unwrap();
    unfinish(3);
    write_claim(&point(3), &hostname(), holder.id(), 125.0, 10.0);
    // 4: running on another host, heartbeat fresh: live, though no pid can be checked from here.
    unfinish(4);
    write_claim(&point(4), "node017", 4242, 30.0, 5.0);
    // 5: claimed here by a process that is gone (pid above pid_max): stale at once.
    unfinish(5);
    write_claim(&point(5), &hostname(), 4_194_304 + 7, 40.0, 40.0);
    // 6: claimed on another host whose heartbeat stopped 10 minutes ago: stale.
    unfinish(6);
    write_claim(&point(6), "node018", 4343, 900.0, 600.0);
    // 7: unfinished, with a checkpoint that does not check out: damaged, listed with its file.
    unfinish(7);
    std::fs::write(point(7).join("checkpoint.json"), "{}").unwrap();

    let o = vesphase(&["status", root.to_str().unwrap()]);
    let _ = holder.kill();
    let _ = holder.wait();
    let out = stdout(&o, "status of the mixed sweep");
    eprintln!("{out}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines.last().copied(),
        Some("total: 8 points: 2 done, 4 running (2 stale), 1 failed, 1 damaged, 0 pending"),
        "{out}"
    );
    assert!(lines.contains(&"  done     2"), "{out}");
    assert!(lines.contains(&"  running  4"), "{out}");
    assert!(lines.contains(&"  failed   1"), "{out}");
    assert!(lines.contains(&"  pending  0"), "{out}");
    assert!(
        lines.contains(&"  damaged  1 (the next sweep sets their files aside and reruns them)"),
        "{out}"
    );
    let damaged = line_of(&out, &keys[7]);
    assert!(
        damaged.contains("checkpoint.json: is not a valid checkpoint"),
        "{damaged}"
    );

    let live = line_of(&out, &keys[3]);
    assert!(
        live.contains(&format!("host {}, pid {}", hostname(), holder.id())),
        "{live}"
    );
    assert!(live.contains("claimed 2 min 5 s ago"), "{live}");
    assert!(
        live.contains("at t = 5 of 5"),
        "its trajectory is read: {live}"
    );
    assert!(!live.contains("STALE"), "{live}");
    let remote = line_of(&out, &keys[4]);
    assert!(
        remote.contains("host node017, pid 4242, claimed 30 s ago"),
        "{remote}"
    );
    assert!(!remote.contains("STALE"), "{remote}");
    let dead = line_of(&out, &keys[5]);
    assert!(
        dead.contains("STALE (pid 4194311 is gone on this host)"),
        "{dead}"
    );
    let silent = line_of(&out, &keys[6]);
    assert!(silent.contains("host node018"), "{silent}");
    assert!(
        silent.contains("STALE (no heartbeat for 10 min 0 s"),
        "{silent}"
    );
    let fail = line_of(&out, &keys[2]);
    assert!(
        fail.contains("area error 6.1e-2 above 5e-2 at t = 3.2"),
        "{fail}"
    );
    // Done points are counted, not listed.
    for i in [0, 1] {
        assert!(!out.contains(&keys[i]), "point {i} listed:\n{out}");
    }

    // Bad folders: one line naming the path, exit code 2.
    let missing = dir.join("nowhere");
    let file = spec.clone();
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    for (bad, expect) in [
        (&missing, "no such folder"),
        (&file, "is a file"),
        (&empty, "not a sweep's results folder"),
    ] {
        let o = vesphase(&["status", bad.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        eprintln!("{}", err.trim());
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert_eq!(err.trim().lines().count(), 1, "not one line: {err}");
        assert!(
            err.contains(&bad.display().to_string()) && err.contains(expect),
            "{err}"
        );
        assert!(o.stdout.is_empty());
    }
    let _ = std::fs::remove_dir_all(&dir); // kept only when the test fails
}
