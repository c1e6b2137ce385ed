//! End-to-end: a third axis. A shear sweep over λ ∈ {2, 16} and ν ∈ {0.6, 0.8} (Ca = 2, N = 32)
//! refined twice along λ on the dynamics label makes one map per ν: per-facet `summary.csv`,
//! `boundary.csv` (one dynamics bracket each, with the facet's ν in its column), figures and
//! pages, an overview and a selector page at the root; resuming it changes nothing. A spec that
//! says the committed Fig. 4 sweep with `"axes"` keys its points as the committed
//! `summary.csv` does; bad axis paths and values are refused naming the path, exit 2, nothing
//! written.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

mod common;
use common::{read, scratch, sweep, write_spec};

const SPEC: &str = r#"{
  "name": "shear-facets",
  "base": {
    "flow": { "kind": "shear" },
    "vesicle": { "reduced_area": 0.6, "center": [0.0, 0.0], "angle_deg": 45 },
    "duration": 100,
    "resolution": { "points": 32, "dt": 0.004, "order": 2 },
    "output": { "every": 25 }
  },
  "capillary": [2],
  "viscosity_ratio": [2, 16],
  "axes": { "vesicle.reduced_area": [0.6, 0.8] },
  "checkpoint_every": 10000,
  "refine": { "axis": "viscosity_ratio", "levels": 2, "labels": ["dynamics"] }
}"#;

fn text(p: &Path) -> String {
    String::from_utf8(read(p)).unwrap()
}

/// The sweep, run once for the tests that read it.
fn reference() -> &'static Path {
    static REF: OnceLock<PathBuf> = OnceLock::new();
    REF.get_or_init(|| {
        let dir = scratch("axes-reference");
        let spec = write_spec(&dir, SPEC);
        let o = sweep(&spec, &dir.join("results"), 2);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        dir.join("results/shear-facets")
    })
}

/// `boundary.csv` rows as maps from column to value.
fn rows(p: &Path) -> Vec<std::collections::BTreeMap<String, String>> {
    let mut r = csv::Reader::from_path(p).unwrap();
    let head = r.headers().unwrap().clone();
    r.records()
        .map(|rec| {
            let rec = rec.unwrap();
            head.iter()
                .zip(rec.iter())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}

#[test]
fn a_third_axis_makes_a_map_per_value_with_its_own_boundary() {
    let root = reference();
    // summary.csv: a column for ν after λ, all 8 points (4 grid, 2 per round).
    let summary = rows(&root.join("summary.csv"));
    assert_eq!(summary.len(), 8);
    let nus: Vec<&str> = summary
        .iter()
        .map(|r| r["vesicle.reduced_area"].as_str())
        .collect();
    assert_eq!(nus.iter().filter(|v| **v == "0.6").count(), 4, "{nus:?}");
    assert!(
        text(&root.join("summary.csv"))
            .starts_with("key,capillary,viscosity_ratio,vesicle.reduced_area,start,")
    );
    let mut critical = Vec::new();
    for nu in ["0.6", "0.8"] {
        let dir = root.join(format!("facets/vesicle.reduced_area={nu}"));
        let facet = rows(&dir.join("summary.csv"));
        assert_eq!(facet.len(), 4, "ν = {nu}");
        assert!(facet.iter().all(|r| r["vesicle.reduced_area"] == nu));
        let b = rows(&dir.join("boundary.csv"));
        assert_eq!(b.len(), 1, "ν = {nu}: {b:?}");
        let b = &b[0];
        assert_eq!(
            (
                b["axis"].as_str(),
                b["label"].as_str(),
                b["vesicle.reduced_area"].as_str()
            ),
            ("viscosity_ratio", "dynamics", nu)
        );
        assert_eq!(
            (b["label_low"].as_str(), b["label_high"].as_str()),
            ("tank_treading", "tumbling")
        );
        let (low, high): (f64, f64) = (b["low"].parse().unwrap(), b["high"].parse().unwrap());
        // Two halvings of [2, 16] in log: the bracket is a factor 8^(1/4) wide.
        assert!(
            (high / low - 8f64.powf(0.25)).abs() < 1e-9,
            "ν = {nu}: [{low}, {high}]"
        );
        critical.push((low, high));
        let svg = text(&dir.join("phase-diagram.svg"));
        assert!(
            svg.contains(&format!(
                "reduced area ν = {:.2}",
                nu.parse::<f64>().unwrap()
            )),
            "ν = {nu}"
        );
        let page = text(&dir.join("phase-diagram.html"));
        assert!(page.contains("<base href=\"../../\">"));
        for r in &facet {
            assert!(
                page.contains(&format!("points/{}/", r["key"])),
                "ν = {nu}: {}",
                r["key"]
            );
        }
    }
    eprintln!(
        "critical λ at Ca = 2: ν = 0.6 in {:?}, ν = 0.8 in {:?}",
        critical[0], critical[1]
    );
    // A rounder vesicle tumbles at a larger λ (Kaoui et al. 2009, 2D).
    assert!(critical[0].1 <= critical[1].0, "{critical:?}");
    // The root: both facets' brackets, the overview with one panel per facet, the selector.
    assert_eq!(rows(&root.join("boundary.csv")).len(), 2);
    let overview = text(&root.join("phase-diagram.svg"));
    assert_eq!(overview.matches("<svg x=").count(), 2);
    let page = text(&root.join("phase-diagram.html"));
    assert_eq!(page.matches("<option ").count(), 2);
    assert!(page.contains("src=\"facets/vesicle.reduced_area=0.6/phase-diagram.html\""));
}

#[test]
fn a_facet_sweep_resumes_to_the_same_tables() {
    let root = reference();
    let copy = scratch("axes-resume");
    common::copy_tree(root, &copy.join("results/shear-facets"));
    let spec = write_spec(&copy, SPEC);
    let o = sweep(&spec, &copy.join("results"), 1);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(err.contains("8 points, 8 already done, 0 run now"), "{err}");
    for f in [
        "summary.csv",
        "boundary.csv",
        "facets/vesicle.reduced_area=0.8/boundary.csv",
    ] {
        assert_eq!(
            read(&copy.join("results/shear-facets").join(f)),
            read(&root.join(f)),
            "{f}"
        );
    }
}

#[test]
fn the_committed_fig4_sweep_said_with_axes_keeps_its_keys() {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let old = text(&repo.join("sweeps/tg-phase-paper.json"));
    let mut v: serde_json::Value = serde_json::from_str(&old).unwrap();
    let o = v.as_object_mut().unwrap();
    let axes = serde_json::json!({
        "capillary": o.remove("capillary").unwrap(),
        "viscosity_ratio": o.remove("viscosity_ratio").unwrap(),
    });
    o.insert("axes".into(), axes);
    let (_, points) = vesphase_sweep::spec::SweepSpec::from_json(&v.to_string()).unwrap();
    let table = rows(&repo.join("results/paper/fig4-sweep/summary.csv"));
    let grid_keys: Vec<&str> = table
        .iter()
        .filter(|r| r["round"] == "0")
        .map(|r| r["key"].as_str())
        .collect();
    let keys: Vec<&str> = points.iter().map(|p| p.key.as_str()).collect();
    assert_eq!(keys.len(), 64);
    assert_eq!(keys, grid_keys);
}

#[test]
fn bad_axes_are_refused_naming_the_path_and_nothing_is_written() {
    let cases = [
        (
            r#""vesicle.reduced_area": [0.6, 0.8]"#,
            r#""vesicle.reduced_aera": [0.6, 0.8]"#,
            "axes.vesicle.reduced_aera: the scene has no field",
        ),
        (
            r#""vesicle.reduced_area": [0.6, 0.8]"#,
            r#""vesicle.reduced_area": [0.6, 1.5]"#,
            "axes.vesicle.reduced_area: ",
        ),
        (
            r#""vesicle.reduced_area": [0.6, 0.8]"#,
            r#""flow.kind": [1]"#,
            "axes.flow.kind: the scene's field \"flow.kind\" is not a number",
        ),
        (
            r#""axes": {"#,
            r#""map": {"x": "capillary", "y": "flow.vortex_size"}, "axes": {"#,
            "map.y: \"flow.vortex_size\" is not an axis",
        ),
        (
            r#""axis": "viscosity_ratio""#,
            r#""axis": "vesicle.reduced_area""#,
            "refine.axis: \"vesicle.reduced_area\" is not an axis of the map",
        ),
    ];
    for (find, replace, expect) in cases {
        let dir = scratch("axes-bad");
        let text = SPEC.replacen(find, replace, 1);
        assert_ne!(text, SPEC, "{replace}: did not apply");
        let spec = write_spec(&dir, &text);
        let results = dir.join("results");
        std::fs::create_dir_all(&results).unwrap();
        let o = sweep(&spec, &results, 1);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{replace}: {err}");
        assert!(
            err.contains(expect),
            "{replace}: expected {expect:?} in: {err}"
        );
        assert_eq!(
            std::fs::read_dir(&results).unwrap().count(),
            0,
            "{replace}: something written"
        );
    }
}
