//! Numbers as people write them (issue "figure"): a log range's values and every number a
//! sweep prints carry no float noise (`0.010000000000000004`), in the committed tables and in
//! a fresh sweep's progress lines and tables; and a results folder made before values were
//! rounded keeps its points' keys, so a resume runs none of them again.

use std::path::Path;
use vesphase_sweep::number::is_noisy;

mod common;
use common::{point_dirs, scratch, sweep, write_spec};

fn repo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// Every field of every row of a CSV text that carries float noise, as `file: column = value`.
fn noisy_cells(name: &str, text: &str) -> Vec<String> {
    let mut r = csv::Reader::from_reader(text.as_bytes());
    let head = r.headers().unwrap().clone();
    let mut out = Vec::new();
    for row in r.records() {
        for (h, v) in head.iter().zip(row.unwrap().iter()) {
            if is_noisy(v) {
                out.push(format!("{name}: {h} = {v}"));
            }
        }
    }
    out
}

/// Every number in `text` (a run's messages) with float noise.
fn noisy_words(text: &str) -> Vec<String> {
    text.split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
        .filter(|w| w.contains('.') && is_noisy(w))
        .map(String::from)
        .collect()
}

#[test]
fn no_committed_table_carries_float_noise() {
    let mut tables = Vec::new();
    for dir in [
        "results/paper",
        "results/reduced-area",
        "results/suspension",
    ] {
        let walk = walk(&repo().join(dir));
        tables.extend(walk.into_iter().filter(|p| {
            let n = p.file_name().unwrap().to_str().unwrap();
            n == "summary.csv" || n == "boundary.csv"
        }));
    }
    assert!(tables.len() >= 10, "{} tables found", tables.len());
    let noisy: Vec<String> = tables
        .iter()
        .flat_map(|p| {
            noisy_cells(
                &p.display().to_string(),
                &std::fs::read_to_string(p).unwrap(),
            )
        })
        .collect();
    assert!(
        noisy.is_empty(),
        "{} noisy values:\n{}",
        noisy.len(),
        noisy[..noisy.len().min(20)].join("\n")
    );
}

fn walk(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(walk(&p));
        } else {
            out.push(p);
        }
    }
    out
}

/// A log range whose inner values are noisy as exp(ln …) gives them, refined once.
const SPEC: &str = r#"{ "name": "numbers",
  "base": {"flow": {"kind": "shear"}, "vesicle": {"reduced_area": 0.8, "center": [0, 0], "angle_deg": 45},
    "duration": 0.3, "resolution": {"points": 16, "dt": 0.01, "order": 1}},
  "capillary": {"min": 0.01, "max": 80, "count": 3}, "viscosity_ratio": {"min": 1, "max": 30, "count": 3} }"#;

#[test]
fn a_log_sweeps_messages_and_tables_carry_no_float_noise() {
    let dir = scratch("numbers");
    let spec = write_spec(&dir, SPEC);
    let out = sweep(&spec, &dir.join("results"), 2);
    let said = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "{said}");
    // exp(ln 0.01 + ln 8000 / 2) is 0.894427190999916 unrounded: 0.894427191 as kept.
    let table = std::fs::read_to_string(dir.join("results/numbers/summary.csv")).unwrap();
    assert!(table.contains(",0.894427191,"), "{table}");
    assert!(noisy_cells("summary.csv", &table).is_empty(), "{table}");
    assert_eq!(noisy_words(&said), Vec::<String>::new(), "{said}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_folder_made_before_rounding_keeps_its_keys_and_resumes_every_point() {
    let dir = scratch("numbers-legacy");
    // A folder as an older build made it: the same sweep with unrounded log values, its
    // stored spec.json naming no rounding.
    let old = SPEC.replace(
        r#""name": "numbers","#,
        r#""name": "numbers", "axis_rounding": "linear_only","#,
    );
    let out = sweep(&write_spec(&dir, &old), &dir.join("results"), 2);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let root = dir.join("results/numbers");
    let stored = std::fs::read_to_string(root.join("spec.json")).unwrap();
    let mut stored: serde_json::Value = serde_json::from_str(&stored).unwrap();
    assert_eq!(stored["axis_rounding"], "linear_only");
    stored.as_object_mut().unwrap().remove("axis_rounding");
    std::fs::write(root.join("spec.json"), stored.to_string()).unwrap();
    let keys = point_dirs(&root);
    assert_eq!(keys.len(), 9);
    // Today's sweep file, naming no rounding either: every point is found done.
    let out = sweep(&write_spec(&dir, SPEC), &dir.join("results"), 2);
    let said = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{said}");
    assert!(said.contains("9 already done, 0 run now"), "{said}");
    assert_eq!(point_dirs(&root), keys);
    // The folder now names its rounding; a file asking for the other one is another sweep.
    let stored: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(root.join("spec.json")).unwrap()).unwrap();
    assert_eq!(stored["axis_rounding"], "linear_only");
    let twelve = SPEC.replace(
        r#""name": "numbers","#,
        r#""name": "numbers", "axis_rounding": "twelve_digits","#,
    );
    let out = sweep(&write_spec(&dir, &twelve), &dir.join("results"), 2);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("axis_rounding"));
    let _ = std::fs::remove_dir_all(&dir);
}
