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
