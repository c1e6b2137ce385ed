//! End-to-end: the `vesphase run` command on real scene files — outputs, bad input, a run that
//! blows up, and never overwriting a result.

mod common;
use common::{scratch, vesphase, write_scene};

const SHEAR: &str = r#"{
  "flow": {"kind": "shear"}, "capillary": 2, "viscosity_ratio": 1,
  "vesicle": {"reduced_area": 0.6, "center": [0, 0], "angle_deg": 45},
  "duration": 0.5, "resolution": {"points": 32, "dt": 0.005}, "output": {"every": 10}
}"#;

#[test]
fn run_writes_trajectory_shapes_and_summary() {
    let dir = scratch("ok");
    let scene = write_scene(&dir, SHEAR);
    let out = dir.join("out");
    let o = vesphase(&["run", &scene, "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let traj = std::fs::read_to_string(out.join("trajectory.csv")).unwrap();
    let mut lines = traj.lines();
    let header = lines.next().unwrap();
    for col in [
        "t",
        "cx",
        "cy",
        "dispersion",
        "theta",
        "theta_unwrapped",
        "alpha_unwrapped",
        "area_error",
        "length_error",
        "flow_curvature",
        "mean_tension",
    ] {
        assert!(
            header.split(',').any(|c| c == col),
            "missing column {col} in {header}"
        );
    }
    // 100 steps, a row every 10 and one at t = 0.
    assert_eq!(lines.count(), 11);
    let shapes = std::fs::read_to_string(out.join("shapes.csv")).unwrap();
    assert_eq!(shapes.lines().count(), 1 + 11 * 32);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "completed");
    assert_eq!(summary["steps"], 100);
    assert_eq!(summary["double_layer"], false);
    assert!((summary["final_time"].as_f64().unwrap() - 0.5).abs() < 1e-12);
    assert!(summary["max_area_error"].as_f64().unwrap() < 1e-3);
    assert_eq!(summary["scene"]["capillary"], 2.0);
}

#[test]
fn bad_input_names_the_field_and_writes_nothing() {
    let cases: [(&str, &str, &str); 11] = [
        ("malformed", "{ not json", "scene"),
        ("unknown field", r#""duration": 0.5"#, "unknown field"),
        ("unknown kind", r#""kind": "shear""#, "unknown variant"),
        (
            "reduced area",
            r#""reduced_area": 0.6"#,
            "vesicle.reduced_area",
        ),
        ("lambda", r#""viscosity_ratio": 1"#, "viscosity_ratio"),
        ("capillary", r#""capillary": 2"#, "capillary"),
        ("odd N", r#""points": 32"#, "resolution.points"),
        ("small N", r#""points": 32"#, "resolution.points"),
        ("dt", r#""dt": 0.005"#, "resolution.dt"),
        ("duration", r#""duration": 0.5"#, "duration"),
        ("couette origin", r#"{"kind": "shear"}"#, "vesicle.center"),
    ];
    let replacements = [
        "{ not json",
        r#""duration": 0.5, "colour": "red""#,
        r#""kind": "sheer""#,
        r#""reduced_area": 1.5"#,
        r#""viscosity_ratio": 0"#,
        r#""capillary": -3"#,
        r#""points": 33"#,
        r#""points": 8"#,
        r#""dt": 0"#,
        r#""duration": -1"#,
        r#"{"kind": "taylor_couette"}"#,
    ];
    for ((name, find, expect), replace) in cases.iter().zip(replacements) {
        let dir = scratch(&format!("bad-{}", name.replace(' ', "-")));
        let text = if *name == "malformed" {
            replace.to_string()
        } else {
            SHEAR.replacen(find, replace, 1)
        };
        assert_ne!(text, SHEAR, "{name}: replacement did not apply");
        let scene = write_scene(&dir, &text);
        let out = dir.join("out");
        let o = vesphase(&["run", &scene, "--out", out.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert!(
            err.contains(expect),
            "{name}: expected '{expect}' in: {err}"
        );
        assert_eq!(err.trim().lines().count(), 1, "{name}: not one line: {err}");
        assert!(
            !out.exists(),
            "{name}: output directory created for bad input"
        );
    }
}

#[test]
fn blown_up_run_fails_cleanly_and_keeps_its_output() {
    // Ca = 80 in Taylor–Green with Δt = 0.05 time units: the explicit part of the step
    // (rotation at vorticity 2γ̇) inflates the area by ~10 % per step.
    let dir = scratch("blowup");
    let scene = write_scene(
        &dir,
        r#"{"flow": {"kind": "taylor_green"}, "capillary": 80, "vesicle": {"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90},
            "duration": 5, "resolution": {"points": 16, "dt": 0.05}, "output": {"every": 1}}"#,
    );
    let out = dir.join("out");
    let o = vesphase(&["run", &scene, "--out", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("area error"), "{err}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "failed");
    assert!(summary["reason"].as_str().unwrap().contains("area error"));
    let rows = std::fs::read_to_string(out.join("trajectory.csv"))
        .unwrap()
        .lines()
        .count()
        - 1;
    assert_eq!(
        rows as u64,
        summary["steps"].as_u64().unwrap() + 1,
        "every step up to the failure has its row"
    );
}

#[test]
fn existing_results_are_never_silently_overwritten() {
    let dir = scratch("overwrite");
    let scene = write_scene(&dir, SHEAR);
    let out = dir.join("out");
    assert!(
        vesphase(&["run", &scene, "--out", out.to_str().unwrap()])
            .status
            .success()
    );
    let before = std::fs::read(out.join("summary.json")).unwrap();
    let o = vesphase(&["run", &scene, "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--force"));
    assert_eq!(std::fs::read(out.join("summary.json")).unwrap(), before);
    let o = vesphase(&["run", &scene, "--out", out.to_str().unwrap(), "--force"]);
    assert!(o.status.success());
}
