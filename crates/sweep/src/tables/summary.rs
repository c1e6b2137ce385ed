//! `summary.csv` (one row per point, physics only, so that it is byte-identical however the
//! sweep was scheduled or interrupted) and `timing.csv` (wall seconds, which are not).

use crate::run::PointSummary;

/// One settled point: its key (of the scene it was asked for), start, refinement round, and
/// the summary of the run that stands for it (at the N it finished at).
#[derive(Clone, Debug)]
pub struct Row {
    /// The point's key.
    pub key: String,
    /// Index of its start.
    pub start: usize,
    /// 0 for the grid, r for the r-th refinement round.
    pub round: usize,
    /// Its summary.
    pub summary: PointSummary,
}

/// A number as the tables print every number: 12 significant digits, no float noise.
use crate::number::{show, show_opt as opt};

/// `summary.csv`'s columns before the axes' and the crowd's are inserted (docs/outputs.md).
const SUMMARY_COLUMNS: [&str; 29] = [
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
    "drift_sigmas",
    "late_drift_rate",
    "drift_bound",
    "rate_threshold",
    "centred_time",
    "status",
    "stopped_early",
    "steps",
    "final_time",
    "extended_from",
    "max_area_error",
    "max_length_error",
    "points",
    "round",
    "build",
];

/// The rows, in order (the grid's, then each refinement round's), as CSV text. `points` is the
/// N the point finished at (above the scene's after escalation); `round` its refinement round;
/// `extended_from` the scene's duration where the run was continued past it (`final_time`
/// is where it ended); `build` the build that made it (`run::provenance`). `axes` are the
/// sweep's axes other than Ca and λ (`vesicle.reduced_area`): a column each, named by its path,
/// after `viscosity_ratio` (none for a sweep over Ca and λ alone, whose table is as it was).
pub fn summary_csv(rows: &[Row], axes: &[String]) -> std::io::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let summaries: Vec<&PointSummary> = rows.iter().map(|r| &r.summary).collect();
    let crowd = super::crowd::crowd_columns(&summaries);
    let mut head = with_axes(&SUMMARY_COLUMNS, 3, axes);
    if let Some((extra, _)) = &crowd {
        head.extend(extra.iter().cloned());
    }
    w.write_record(head)?;
    for (i, row) in rows.iter().enumerate() {
        let (start, s) = (row.start, &row.summary);
        let sc = &s.scene;
        let record = [
            row.key.clone(),
            show(sc.capillary_or_zero()),
            show(sc.viscosity_ratio),
            start.to_string(),
            show(sc.vesicle.center[0]),
            show(sc.vesicle.center[1]),
            show(sc.vesicle.angle_deg),
            s.migration.to_string(),
            s.dynamics.to_string(),
            opt(s.mean_inclination_deg),
            opt(s.tumbling_period),
            opt(s.tank_treading_frequency),
            opt(s.drift_rate),
            opt(s.drift_rate_stderr),
            opt(s.drift_sigmas),
            opt(s.late_drift_rate),
            opt(s.drift_bound),
            opt(s.rate_threshold),
            opt(s.centred_time),
            s.status.to_string(),
            s.stopped_early.to_string(),
            s.steps.to_string(),
            show(s.final_time),
            opt(s.extension.as_ref().map(|e| e.from)),
            show(s.max_area_error),
            show(s.max_length_error),
            sc.resolution.points.to_string(),
            row.round.to_string(),
            crate::run::provenance::label_of(s.build.as_ref()),
        ];
        let mut record = with_axes(&record, 3, &axis_values(sc, axes));
        if let Some((_, values)) = &crowd {
            record.extend(values[i].iter().cloned());
        }
        w.write_record(record)?;
    }
    String::from_utf8(w.into_inner().map_err(|e| e.into_error())?).map_err(std::io::Error::other)
}

/// `record` with `extra` inserted before position `at`.
fn with_axes<S: AsRef<str>, T: AsRef<str>>(record: &[S], at: usize, extra: &[T]) -> Vec<String> {
    let mut out: Vec<String> = record[..at]
        .iter()
        .map(|s| s.as_ref().to_string())
        .collect();
    out.extend(extra.iter().map(|s| s.as_ref().to_string()));
    out.extend(record[at..].iter().map(|s| s.as_ref().to_string()));
    out
}

/// A scene's values of the axes `paths`, as text.
fn axis_values(scene: &vesphase_solver::Scene, paths: &[String]) -> Vec<String> {
    paths
        .iter()
        .map(|p| opt(crate::spec::fields::field_value(scene, p)))
        .collect()
}

/// Wall-clock cost per finished point; for an extended point also the part its extension
/// cost and the time it reached.
pub fn timing_csv(rows: &[Row], axes: &[String]) -> std::io::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let head = [
        "key",
        "capillary",
        "viscosity_ratio",
        "wall_seconds",
        "steps_per_second",
        "extended_from",
        "extended_to",
        "extension_wall_seconds",
    ];
    w.write_record(with_axes(&head, 3, axes))?;
    for row in rows {
        let s = &row.summary;
        let record = [
            row.key.clone(),
            show(s.scene.capillary_or_zero()),
            show(s.scene.viscosity_ratio),
            format!("{:.3}", s.wall_seconds),
            format!("{:.0}", s.steps_per_second),
            opt(s.extension.as_ref().map(|e| e.from)),
            s.extension
                .as_ref()
                .map(|_| show(s.final_time))
                .unwrap_or_default(),
            s.extension
                .as_ref()
                .map(|e| format!("{:.3}", s.wall_seconds - e.wall_seconds_before))
                .unwrap_or_default(),
        ];
        w.write_record(with_axes(&record, 3, &axis_values(&s.scene, axes)))?;
    }
    String::from_utf8(w.into_inner().map_err(|e| e.into_error())?).map_err(std::io::Error::other)
}
