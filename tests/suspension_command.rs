//! End-to-end: `vesphase run` on scenes with several vesicles — the files, per-vesicle labels
//! and the figure; bad input refused with exit code 2 naming the field, writing nothing.

mod common;
use common::{scratch, vesphase, write_scene};

/// Quaife & Biros's two-vesicle shear test, shortened to the approach (t ≤ 3) at N = 32.
const PAIR: &str = r#"{
  "flow": { "kind": "shear" }, "capillary": 10, "duration": 3,
  "vesicles": [
    { "reduced_area": 0.658, "center": [-4, 0.1], "angle_deg": 90, "viscosity_ratio": 4 },
    { "reduced_area": 0.658, "center": [0, 0], "angle_deg": 90 }
  ],
  "resolution": { "points": 32, "dt": 0.02, "order": 2 },
  "output": { "every": 10 }
}"#;

#[test]
fn a_suspension_run_writes_every_vesicle_its_labels_gaps_and_figure() {
    let dir = scratch("pair");
    let out = dir.join("out");
    let o = vesphase(&[
        "run",
        &write_scene(&dir, PAIR),
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("vesicle 0 (λ = 4)") && err.contains("vesicle 1 (λ = 1)"),
        "{err}"
    );
    // 150 steps, a row every 10 and at t = 0: 16 output steps, two vesicles each.
    let traj = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    assert!(traj.starts_with("vesicle,step,t,cx,cy,"), "{traj}");
    assert_eq!(traj.lines().count(), 1 + 2 * 16);
    let gaps = std::fs::read_to_string(out.join("gaps.csv")).unwrap();
    assert_eq!(gaps.lines().count(), 1 + 16, "one pair per output step");
    let shapes = std::fs::read_to_string(out.join("shapes.csv")).unwrap();
    assert_eq!(shapes.lines().count(), 1 + 2 * 16 * 32);
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["status"], "completed");
    assert_eq!(s["vesicles"].as_array().unwrap().len(), 2);
    assert_eq!(s["vesicles"][0]["viscosity_ratio"], 4.0);
    // The approach has begun by t = 3: closer than the start's 2.85 R, far from touching.
    let gap = s["min_gap"]["gap"].as_f64().unwrap();
    assert!(gap > 1.0 && gap < 2.85, "{gap}");
    assert_eq!(s["repulsion_steps"], 0);
    let svg = std::fs::read_to_string(out.join("suspension.svg")).unwrap();
    assert!(svg.contains("2 vesicles, Ca = 10"), "caption");
    assert_eq!(
        svg.matches("<polygon").count(),
        2,
        "one filled end shape per vesicle"
    );
    // Running again refuses to overwrite.
    let again = vesphase(&[
        "run",
        &write_scene(&dir, PAIR),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(again.status.code(), Some(2));
}

#[test]
fn bad_suspension_scenes_exit_2_naming_the_field_and_write_nothing() {
    let cases = [
        (r#""vesicles": []"#, "vesicles: is empty"),
        (
            r#""vesicles": [{"reduced_area": 0.8, "center": [0, 0]}, {"reduced_area": 0.8, "center": [0.5, 0]}]"#,
            "vesicles[0] and vesicles[1] overlap",
        ),
        (
            r#""vesicle": {"reduced_area": 0.8, "center": [0, 0]}, "vesicles": [{"reduced_area": 0.8, "center": [9, 0]}]"#,
            "vesicles: and `vesicle` both given",
        ),
        (
            r#""vesicles": [{"reduced_area": 0.8, "center": [0, 0]}, {"reduced_area": 0, "center": [9, 0]}]"#,
            "vesicles[1].reduced_area",
        ),
        (
            r#""suspension": {"count": 10, "area_fraction": 0.45, "seed": 1}"#,
            "suspension.area_fraction: 0.45 is not reachable",
        ),
        (
            r#""suspension": {"count": 4, "area_fraction": 0.7, "seed": 1}"#,
            "suspension.area_fraction: must be in (0, 0.5]",
        ),
        (
            r#""vesicle": {"reduced_area": 0.8, "center": [0, 0]}, "suspension": {"count": 4, "area_fraction": 0.1, "seed": 1, "center": [0, 0]}"#,
            "suspension.center: is the scene's vesicle.center",
        ),
    ];
    for (k, (vesicles, said)) in cases.iter().enumerate() {
        let dir = scratch(&format!("bad{k}"));
        let text = format!(
            r#"{{ "flow": {{ "kind": "shear" }}, "capillary": 1, "duration": 1, {vesicles},
                "resolution": {{ "points": 32, "dt": 0.01, "order": 2 }} }}"#
        );
        let out = dir.join("out");
        let o = vesphase(&[
            "run",
            &write_scene(&dir, &text),
            "--out",
            out.to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{said}: {err}");
        assert!(err.contains(said), "{said}: {err}");
        assert!(!out.exists(), "{said}: wrote {}", out.display());
    }
}

/// Four vesicles of two classes (λ = 1 and 10) placed from a seed in the Taylor–Green cell
/// at (9, 9), φ = 0.05.
const GENERATED: &str = r#"{
  "flow": { "kind": "taylor_green", "vortex_size": 18 }, "capillary": 1.7, "duration": 6,
  "suspension": { "count": 4, "area_fraction": 0.05, "seed": 11, "center": [9, 9],
    "classes": [ { "fraction": 0.5 }, { "fraction": 0.5, "viscosity_ratio": 10 } ] },
  "resolution": { "points": 32, "dt": 0.01, "order": 2 },
  "output": { "every": 20 }
}"#;

#[test]
fn a_seeded_suspension_is_bitwise_the_same_on_rerun_and_after_kill_9() {
    let dir = scratch("generated");
    let scene = write_scene(&dir, GENERATED);
    let run = |out: &std::path::Path| {
        let o = vesphase(&["run", &scene, "--out", out.to_str().unwrap(), "--force"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    };
    let (first, second) = (dir.join("first"), dir.join("second"));
    run(&first);
    run(&second);
    let files = ["trajectory.csv", "shapes.csv", "gaps.csv"];
    let read = |d: &std::path::Path, f: &str| std::fs::read(d.join(f)).unwrap();
    for f in files {
        assert_eq!(read(&first, f), read(&second, f), "{f} differs on rerun");
    }
    // The summary holds the generator and the list it made; the list is the seed's.
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(first.join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(s["scene"]["suspension"]["seed"], 11);
    let list = s["scene"]["vesicles"].as_array().unwrap();
    assert_eq!(list.len(), 4);
    assert_eq!(
        list.iter().filter(|v| v["viscosity_ratio"] == 10.0).count(),
        2
    );
    // Killed (SIGKILL) mid-run, then run again: a suspension keeps no checkpoint, so the rerun
    // starts over and ends with the same bytes.
    let killed = dir.join("killed");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_vesphase"))
        .args(["run", &scene, "--out", killed.to_str().unwrap()])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    while !killed.join("trajectory.csv").exists() && child.try_wait().unwrap().is_none() {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().ok();
    child.wait().unwrap();
    run(&killed);
    for f in files {
        assert_eq!(
            read(&first, f),
            read(&killed, f),
            "{f} differs after kill -9"
        );
    }
}
