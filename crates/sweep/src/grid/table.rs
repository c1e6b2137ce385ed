//! `summary.csv` (one row per point, physics only, so that it is byte-identical however the
//! sweep was scheduled or interrupted) and `timing.csv` (wall seconds, which are not).

use super::spec::{Point, scene_key};
use crate::run::PointSummary;

fn opt(v: Option<f64>) -> String {
    v.map(|x| x.to_string()).unwrap_or_default()
}

/// The rows, in grid order, as CSV text.
pub fn summary_csv(rows: &[(usize, PointSummary)]) -> std::io::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "key",
        "capillary",
        "viscosity_ratio",
        "start",
        "center_x",
        "center_y",
        "angle_deg",
        "migration",
        "dynamics",
        "mean_inclination_deg",
        "tumbling_period",
        "tank_treading_frequency",
        "drift_rate",
        "drift_rate_stderr",
        "status",
        "stopped_early",
        "steps",
        "final_time",
        "max_area_error",
        "max_length_error",
    ])?;
    for (start, s) in rows {
        let sc = &s.scene;
        w.write_record([
            scene_key(sc),
            sc.capillary_or_zero().to_string(),
            sc.viscosity_ratio.to_string(),
            start.to_string(),
            sc.vesicle.center[0].to_string(),
            sc.vesicle.center[1].to_string(),
            sc.vesicle.angle_deg.to_string(),
            s.migration.clone(),
            s.dynamics.clone(),
            opt(s.mean_inclination_deg),
            opt(s.tumbling_period),
            opt(s.tank_treading_frequency),
            opt(s.drift_rate),
            opt(s.drift_rate_stderr),
            s.status.clone(),
            s.stopped_early.to_string(),
            s.steps.to_string(),
            s.final_time.to_string(),
            s.max_area_error.to_string(),
            s.max_length_error.to_string(),
        ])?;
    }
    String::from_utf8(w.into_inner().map_err(|e| e.into_error())?).map_err(std::io::Error::other)
}

/// Wall-clock cost per finished point.
pub fn timing_csv(points: &[Point], rows: &[(usize, PointSummary)]) -> std::io::Result<String> {
    let _ = points;
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "key",
        "capillary",
        "viscosity_ratio",
        "wall_seconds",
        "steps_per_second",
    ])?;
    for (_, s) in rows {
        w.write_record([
            scene_key(&s.scene),
            s.scene.capillary_or_zero().to_string(),
            s.scene.viscosity_ratio.to_string(),
            format!("{:.3}", s.wall_seconds),
            format!("{:.0}", s.steps_per_second),
        ])?;
    }
    String::from_utf8(w.into_inner().map_err(|e| e.into_error())?).map_err(std::io::Error::other)
}
