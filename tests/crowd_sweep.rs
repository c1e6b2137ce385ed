//! End-to-end: a sweep whose points are crowds (a `suspension` in the base scene, the area
//! fraction an axis). Each point's ensemble labels and numbers reach summary.csv and the
//! page; a rerun counts every point done and changes no byte; a sweep killed (SIGKILL) mid-point
//! and resumed ends with the same bytes as one run in one go; a damaged crowd is rerun; an
//! unreachable area fraction is refused naming the axis, with exit 2.

mod common;
use common::{
    assert_same_results, kill_when, point_dirs, read, resume_to_the_same_results, scratch,
    spawn_sweep, sweep, write_spec,
};

/// Three vesicles of λ = 10 in Taylor–Green at Ca = 1.7, at two area fractions, N = 16.
fn spec(duration: f64) -> String {
    format!(
        r#"{{
  "name": "crowd",
  "base": {{
    "flow": {{ "kind": "taylor_green", "vortex_size": 18 }},
    "capillary": 1.7,
    "vesicle": {{ "reduced_area": 0.6, "center": [9.0, 9.0] }},
    "suspension": {{ "count": 3, "area_fraction": 0.05, "seed": 4 }},
    "duration": {duration},
    "resolution": {{ "points": 16, "dt": 0.01, "order": 2 }},
    "output": {{ "every": 10 }}
  }},
  "viscosity_ratio": [10],
  "axes": {{ "suspension.area_fraction": [0.02, 0.08] }},
  "map": {{ "x": "suspension.area_fraction", "y": "viscosity_ratio" }},
  "escalation": [],
  "extend_up_to": 1
}}"#
    )
}

fn column<'a>(head: &'a str, row: &'a str, name: &str) -> &'a str {
    let i = head
        .split(',')
        .position(|c| c == name)
        .unwrap_or_else(|| panic!("no column {name}"));
    row.split(',').nth(i).unwrap()
}

#[test]
fn a_crowd_sweep_reports_its_ensembles_and_reruns_to_the_same_bytes() {
    let dir = scratch("crowd");
    let spec = write_spec(&dir, &spec(3.0));
    let o = sweep(&spec, &dir, 2);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let root = dir.join("crowd");
    let table = String::from_utf8(read(&root.join("summary.csv"))).unwrap();
    let mut lines = table.lines();
    let head = lines.next().unwrap();
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 2);
    for row in &rows {
        let key = column(head, row, "key");
        let s: serde_json::Value =
            serde_json::from_slice(&read(&root.join("points").join(key).join("summary.json")))
                .unwrap();
        let e = &s["crowd"]["ensemble"];
        assert_eq!(e["vesicles"], 3);
        assert_eq!(column(head, row, "vesicles"), "3");
        // The table's drift is the ensemble's, to the 12 digits the table prints.
        let rate: f64 = column(head, row, "drift_rate").parse().unwrap();
        let want = e["drift_rate"].as_f64().unwrap();
        assert!((rate / want - 1.0).abs() < 1e-11, "{rate} vs {want}");
        // Each vesicle is counted once among in / out / none / undetermined.
        let c = &e["classes"][0];
        let total: f64 = ["inward", "outward", "none", "undetermined"]
            .iter()
            .map(|k| c[k].as_f64().unwrap())
            .sum();
        assert!((total - 1.0).abs() < 1e-15, "{total}");
        assert_eq!(column(head, row, "class0_viscosity_ratio"), "10");
        let gap: f64 = column(head, row, "min_gap").parse().unwrap();
        assert!(gap >= 0.5 - 1e-9 || s["crowd"]["close_contacts"].as_u64() > Some(0));
    }
    // The page shows a crowd's numbers, and each point's figure is drawn as a suspension.
    let page = String::from_utf8(read(&root.join("phase-diagram.html"))).unwrap();
    assert!(page.contains("in / out / none") && page.contains("smallest gap"));
    for (_, d) in point_dirs(&root) {
        let svg = String::from_utf8(read(&d.join("trajectory.svg"))).unwrap();
        assert!(svg.contains("3 vesicles, Ca = 1.7"), "{}", d.display());
    }
    // The spreading figure: one panel (λ = 10), one ink per area fraction.
    let spreading = String::from_utf8(read(&root.join("spreading.svg"))).unwrap();
    for want in ["λ = 10", "φ = 0.02", "φ = 0.08", "MSD of the centroids"] {
        assert!(spreading.contains(want), "spreading.svg lacks {want}");
    }
    // A rerun finds both points done and verified, and writes the same table.
    let o = sweep(&spec, &dir, 2);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("2 already done"), "{err}");
    assert_eq!(read(&root.join("summary.csv")), table.as_bytes());
    // A crowd whose trajectory was cut short is set aside and run again, to the same bytes.
    let reference = scratch("crowd-reference");
    common::copy_tree(&root, &reference);
    let (_, victim) = point_dirs(&root).into_iter().next().unwrap();
    let t = read(&victim.join("trajectory.csv"));
    std::fs::write(victim.join("trajectory.csv"), &t[..t.len() / 2]).unwrap();
    let o = sweep(&spec, &dir, 1);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("run again from its start"), "{err}");
    assert_same_results(&root, &reference);
}

#[test]
fn a_crowd_sweep_killed_mid_point_resumes_to_the_same_bytes() {
    let text = spec(12.0);
    let reference = scratch("crowd-kill-reference");
    let spec_ref = write_spec(&reference, &text);
    let o = sweep(&spec_ref, &reference, 1);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let dir = scratch("crowd-kill");
    let spec = write_spec(&dir, &text);
    let root = dir.join("crowd");
    let mut child = spawn_sweep(&spec, &dir, 1, None);
    // Killed once the first crowd has written rows but before it finishes.
    kill_when(&mut child, "a crowd's first rows", || {
        point_dirs(&root).values().any(|d| {
            std::fs::metadata(d.join("trajectory.csv")).is_ok_and(|m| m.len() > 20_000)
                && !d.join("summary.json").exists()
        })
    });
    resume_to_the_same_results(&spec, &dir, &root, &reference.join("crowd"));
}

#[test]
fn an_unreachable_area_fraction_is_refused_naming_the_axis() {
    let dir = scratch("crowd-bad");
    let text = spec(3.0).replace(
        r#""count": 3, "area_fraction": 0.05"#,
        r#""count": 10, "area_fraction": 0.05"#,
    );
    let text = text.replace("[0.02, 0.08]", "[0.02, 0.45]");
    let spec = write_spec(&dir, &text);
    let o = sweep(&spec, &dir, 1);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("axes.suspension.area_fraction") && err.contains("not reachable"),
        "{err}"
    );
    assert!(!dir.join("crowd").join("summary.csv").exists());
}
