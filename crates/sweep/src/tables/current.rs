//! Whether committed results are current: the scenes a sweep's stored `summary.csv` records
//! against the scenes today's code makes of the sweep file that produced it. A point's key is
//! the hash of its scene's JSON ([`crate::spec::scene_key`]), so a change that alters what a
//! sweep file asks for — a scene default, a field added, a changed preset — changes the keys,
//! and a stored row whose key today's code no longer gives is stale: its result was made for
//! another scene than the one the sweep file now means. `tests/results_current.rs` runs this on
//! every committed sweep, so a change that makes them stale fails in the same submission.

use crate::spec::fields;
use crate::spec::{SweepSpec, scene_key};

/// The rows of `summary_csv` (a sweep's table) whose key is not what today's code makes of
/// `spec_text` (the sweep file) at their Ca, λ and start, and the grid points that have no row,
/// each said in words; empty when the table is current. Errors: an unreadable spec or table.
/// Cost O(rows · scene JSON).
pub fn stale_rows(spec_text: &str, summary_csv: &str) -> Result<Vec<String>, String> {
    let (spec, grid) =
        SweepSpec::from_json(spec_text).map_err(|e| format!("the sweep file: {e}"))?;
    let axes = spec.axes_values().map_err(|e| e.to_string())?;
    let mut reader = csv::Reader::from_reader(summary_csv.as_bytes());
    let head = reader.headers().map_err(|e| e.to_string())?.clone();
    let col = |name: &str| {
        head.iter()
            .position(|h| h == name)
            .ok_or_else(|| format!("summary.csv has no column {name}"))
    };
    let (key, start) = (col("key")?, col("start")?);
    // Every axis has its column (Ca and λ always, the others by their path).
    let axis_cols: Vec<(usize, &str)> = axes
        .iter()
        .map(|a| Ok((col(&a.path)?, a.path.as_str())))
        .collect::<Result<_, String>>()?;
    let mut stale = Vec::new();
    let mut keys = Vec::new();
    for row in reader.records() {
        let row = row.map_err(|e| e.to_string())?;
        let s: usize = row[start].parse().map_err(|e| format!("start: {e}"))?;
        let Some(g) = grid.iter().find(|p| p.start_index == s) else {
            stale.push(format!("{}: start {s} is not in the sweep file", &row[key]));
            continue;
        };
        // The grid's scene of this start with the row's value of every axis.
        let mut scene = g.scene.clone();
        let mut at = Vec::new();
        for &(i, path) in &axis_cols {
            let v: f64 = row[i]
                .parse()
                .map_err(|e| format!("{e} in {:?}", &row[i]))?;
            scene = fields::with_field(&scene, path, v, path).map_err(|e| e.to_string())?;
            at.push(format!("{} = {}", fields::symbol(path), &row[i]));
        }
        let today = scene_key(&scene);
        if today != row[key] {
            stale.push(format!(
                "{} [{}]: today's code makes key {today} of it",
                at.join(", "),
                &row[key]
            ));
        }
        keys.push(row[key].to_string());
    }
    for p in &grid {
        if !keys.contains(&p.key) {
            stale.push(format!(
                "grid point Ca = {}, λ = {} [{}] has no row",
                crate::number::show(p.scene.capillary_or_zero()),
                crate::number::show(p.scene.viscosity_ratio),
                p.key
            ));
        }
    }
    Ok(stale)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPEC: &str = r#"{"name": "t", "base": {"flow": {"kind": "shear"},
        "vesicle": {"reduced_area": 0.6, "center": [0, 0]}, "duration": 1,
        "resolution": {"points": 16, "dt": 0.01}}, "capillary": [1, 2], "viscosity_ratio": [3]}"#;

    fn table(spec: &str, extra_lambda: Option<f64>) -> String {
        let (_, grid) = SweepSpec::from_json(spec).unwrap();
        let mut rows = vec!["key,capillary,viscosity_ratio,start".to_string()];
        for p in &grid {
            rows.push(format!(
                "{},{},{},0",
                p.key,
                p.scene.capillary_or_zero(),
                p.scene.viscosity_ratio
            ));
        }
        if let Some(l) = extra_lambda {
            // A refinement point: the grid's scene at another λ.
            let mut s = grid[0].scene.clone();
            s.viscosity_ratio = l;
            rows.push(format!("{},1,{l},0", scene_key(&s)));
        }
        rows.join("\n")
    }

    #[test]
    fn a_table_of_todays_scenes_is_current_and_a_changed_scene_makes_every_row_stale() {
        assert_eq!(
            stale_rows(SPEC, &table(SPEC, Some(4.5))).unwrap(),
            Vec::<String>::new()
        );
        // The same table against a sweep file that now means another scene (here its duration;
        // a changed default does the same to every key): every row is stale, and the grid's
        // points have no rows.
        let changed = SPEC.replace("\"duration\": 1", "\"duration\": 2");
        let stale = stale_rows(&changed, &table(SPEC, Some(4.5))).unwrap();
        assert_eq!(stale.len(), 3 + 2, "{stale:?}");
        assert!(stale[0].contains("today's code makes key"), "{stale:?}");
        assert!(stale.iter().any(|s| s.contains("has no row")), "{stale:?}");
        assert!(stale_rows("{", "key").is_err());
    }
}
