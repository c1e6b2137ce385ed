//! A stored run as the figures read it: its summary, its `trajectory.csv` rows and its
//! `shapes.csv` snapshots; and the numbers the figures derive from runs (Fig. 5's window, the
//! critical-λ bracket). Nothing here draws.

use crate::error::StudyError;
use std::path::Path;
use vesphase_sweep::plot::svg::num;
use vesphase_sweep::run::PointSummary;

/// A `trajectory.csv` row and a `shapes.csv` snapshot: the types the run's page figure uses
/// (read here strictly: a malformed file is an error, where the page skips bad rows).
pub use vesphase_sweep::plot::point_figure::{Row as TrajRow, Shape};

/// One stored run, as the figures need it.
#[derive(Clone, Debug)]
pub struct RunData {
    /// Run name (`<out>/runs/<name>`).
    pub name: String,
    /// Its `summary.json`.
    pub summary: PointSummary,
    /// Its `trajectory.csv`.
    pub rows: Vec<TrajRow>,
    /// Its `shapes.csv`, in time order.
    pub shapes: Vec<Shape>,
}

impl RunData {
    /// The stored shape nearest in time to `t`.
    pub fn shape_near(&self, t: f64) -> Option<&Shape> {
        self.shapes
            .iter()
            .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
    }
    /// Last output time.
    pub fn t_end(&self) -> f64 {
        self.rows.last().map(|r| r.t).unwrap_or(0.0)
    }
    /// "λ = 1, Ca = 17".
    pub fn parameters(&self) -> String {
        let s = &self.summary.scene;
        format!(
            "λ = {}, Ca = {}",
            num(s.viscosity_ratio),
            num(s.capillary_or_zero())
        )
    }
    /// "inward, tank-treading" (the classifier's labels).
    pub fn labels(&self) -> String {
        format!(
            "{}, {}",
            self.summary.migration.name().replace('_', "-"),
            self.summary.dynamics.name().replace('_', "-")
        )
    }
    /// (first, last) dispersion, where defined.
    pub fn dispersion_ends(&self) -> Option<(f64, f64)> {
        let d: Vec<f64> = self.rows.iter().filter_map(|r| r.dispersion).collect();
        Some((*d.first()?, *d.last()?))
    }
    /// The Taylor–Green cell size, if the run is in Taylor–Green flow.
    pub fn vortex_size(&self) -> Option<f64> {
        match self.summary.scene.flow {
            vesphase_solver::FlowSpec::TaylorGreen { vortex_size } => Some(vortex_size),
            _ => None,
        }
    }
    /// Time axis label in the run's flow unit.
    pub fn time_label(&self) -> &'static str {
        match self.summary.scene.flow {
            vesphase_solver::FlowSpec::TaylorGreen { .. } => "time t (π/γ̇)",
            _ => "time t (1/γ̇)",
        }
    }
}

/// Reads a stored run's three files.
pub fn load_run(name: &str, dir: &Path) -> Result<RunData, StudyError> {
    fn bad<E: Into<Box<dyn std::error::Error + Send + Sync>>>(p: &Path, e: E) -> StudyError {
        StudyError::StoredRun {
            path: p.to_path_buf(),
            source: e.into(),
        }
    }
    let sp = dir.join("summary.json");
    let text = std::fs::read_to_string(&sp).map_err(|e| bad(&sp, e))?;
    let summary: PointSummary = serde_json::from_str(&text).map_err(|e| bad(&sp, e))?;
    let tp = dir.join("trajectory.csv");
    let mut reader = csv::Reader::from_path(&tp).map_err(|e| bad(&tp, e))?;
    let rows: Vec<TrajRow> = reader
        .deserialize()
        .collect::<Result<_, _>>()
        .map_err(|e| bad(&tp, e))?;
    if rows.is_empty() {
        return Err(StudyError::Empty {
            path: tp,
            what: "rows",
        });
    }
    let shp = dir.join("shapes.csv");
    let text = std::fs::read_to_string(&shp).map_err(|e| bad(&shp, e))?;
    let shapes = parse_shapes(&text).map_err(|e| bad(&shp, e))?;
    if shapes.is_empty() {
        return Err(StudyError::Empty {
            path: shp,
            what: "shapes",
        });
    }
    Ok(RunData {
        name: name.to_string(),
        summary,
        rows,
        shapes,
    })
}

/// `shapes.csv` (`t,node,x,y`, one block of nodes per output time) as shapes in time order.
pub fn parse_shapes(text: &str) -> Result<Vec<Shape>, String> {
    let mut shapes: Vec<Shape> = Vec::new();
    let mut last_t = "";
    for (i, line) in text.lines().enumerate() {
        if i == 0 {
            if line.trim() != "t,node,x,y" {
                return Err(format!("header {line:?}, expected t,node,x,y"));
            }
            continue;
        }
        if line.is_empty() {
            continue;
        }
        let mut f = line.split(',');
        let (Some(t), Some(_), Some(x), Some(y)) = (f.next(), f.next(), f.next(), f.next()) else {
            return Err(format!("line {}: expected 4 fields", i + 1));
        };
        let num = |s: &str| {
            s.parse::<f64>()
                .map_err(|e| format!("line {}: {e} in {s:?}", i + 1))
        };
        if t != last_t || shapes.is_empty() {
            shapes.push(Shape {
                t: num(t)?,
                x: Vec::new(),
                y: Vec::new(),
            });
            last_t = t;
        }
        let s = shapes.last_mut().expect("pushed above");
        s.x.push(num(x)?);
        s.y.push(num(y)?);
    }
    Ok(shapes)
}

/// The window of a Fig. 5 strip: one membrane turn (1 / tank-treading frequency) when
/// tank-treading, one full body turn (two half-turns of θ) when tumbling, else the last 20 time
/// units; it ends at the last output.
pub fn fig5_window(run: &RunData) -> (f64, f64, String) {
    let t_end = run.t_end();
    let s = &run.summary;
    let (span, why) = match (
        s.dynamics.name(),
        s.tank_treading_frequency,
        s.tumbling_period,
    ) {
        ("tank_treading", Some(f), _) if f > 0.0 => (1.0 / f, "one membrane turn".to_string()),
        ("tumbling", _, Some(p)) if p > 0.0 => (2.0 * p, format!("two half-turns of {p:.1}")),
        _ => (20.0, "the last 20 time units".to_string()),
    };
    ((t_end - span).max(0.0), t_end, why)
}

/// The critical-λ bracket of Fig. 5: (largest tank-treading λ, smallest tumbling λ), when
/// every tank-treading λ lies below every tumbling λ.
pub fn critical_bracket(runs: &[(f64, &str)]) -> Option<(f64, f64)> {
    let tt = runs
        .iter()
        .filter(|r| r.1 == "tank_treading")
        .map(|r| r.0)
        .fold(f64::NEG_INFINITY, f64::max);
    let tu = runs
        .iter()
        .filter(|r| r.1 == "tumbling")
        .map(|r| r.0)
        .fold(f64::INFINITY, f64::min);
    (tt.is_finite() && tu.is_finite() && tt < tu).then_some((tt, tu))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_group_by_time() {
        let s = parse_shapes("t,node,x,y\n0,0,1,2\n0,1,3,4\n0.5,0,5,6\n0.5,1,7,8\n").unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(s[1].t, 0.5);
        assert_eq!(s[1].x, vec![5.0, 7.0]);
        assert!(parse_shapes("x\n").is_err());
    }

    #[test]
    fn bracket_needs_tank_treading_below_tumbling() {
        let r = [
            (2.0, "tank_treading"),
            (3.0, "tank_treading"),
            (4.0, "tumbling"),
            (5.0, "tumbling"),
        ];
        assert_eq!(critical_bracket(&r), Some((3.0, 4.0)));
        let r = [
            (2.0, "tank_treading"),
            (3.0, "tumbling"),
            (4.0, "tank_treading"),
        ];
        assert_eq!(critical_bracket(&r), None);
        let r = [(2.0, "tank_treading"), (3.0, "undetermined")];
        assert_eq!(critical_bracket(&r), None);
    }
}
