//! `results/paper/summary.json`: one record per run (its scene file, labels and the numbers
//! the paper quotes), and the one-line report printed for each.

use crate::paper::data::RunData;
use crate::paper::runs::{FigureName, RunDef};
use serde::Serialize;
use std::path::Path;
use vesphase_sweep::plot::svg::num;

/// One run in `<out>/summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct RunRecord {
    /// Run name.
    pub name: String,
    /// What it is for.
    pub purpose: String,
    /// Figures that draw it.
    pub figures: Vec<String>,
    /// Its scene file.
    pub scene_file: String,
    /// The key of the scene as run (`vesphase_sweep::spec::scene_key`): the committed-results
    /// check compares it with the key today's code gives the scene file.
    pub scene_key: String,
    /// The build that ran it (`vesphase_sweep::run::provenance`).
    pub build: String,
    /// Whether it may stop once its labels are settled.
    pub early_stop: bool,
    /// Flow kind.
    pub flow: String,
    /// Ca.
    pub capillary: f64,
    /// λ.
    pub viscosity_ratio: f64,
    /// Start centre (R).
    pub start: [f64; 2],
    /// Requested duration.
    pub duration: f64,
    /// Membrane nodes.
    pub points: usize,
    /// Largest (or fixed) time step.
    pub max_dt: f64,
    /// `completed`, `stopped` or `failed`.
    pub status: String,
    /// Why it stopped or failed.
    pub reason: Option<String>,
    /// Final simulated time.
    pub final_time: f64,
    /// Time steps.
    pub steps: u64,
    /// Mean step (final time / steps).
    pub mean_dt: f64,
    /// Wall seconds of the time loop.
    pub wall_seconds: f64,
    /// Migration label.
    pub migration: String,
    /// Dynamics label.
    pub dynamics: String,
    /// Dispersion at t = 0 (R).
    pub start_dispersion: Option<f64>,
    /// Dispersion at the last output (R).
    pub end_dispersion: Option<f64>,
    /// Largest dispersion over the run (R).
    pub max_dispersion: Option<f64>,
    /// Mean inclination, tank-treading (degrees).
    pub mean_inclination_deg: Option<f64>,
    /// Half-turn period of θ, tumbling.
    pub tumbling_period: Option<f64>,
    /// Membrane turns per time unit, tank-treading.
    pub tank_treading_frequency: Option<f64>,
    /// Trend of the cycle-averaged dispersion (R per time unit).
    pub drift_rate: Option<f64>,
    /// Largest relative area error.
    pub max_area_error: f64,
    /// Largest relative length error.
    pub max_length_error: f64,
}

pub(crate) fn record(def: &RunDef, scene_file: &Path, run: &RunData) -> RunRecord {
    let s = &run.summary;
    let d: Vec<f64> = run.rows.iter().filter_map(|r| r.dispersion).collect();
    let figures = FigureName::All
        .expand()
        .into_iter()
        .filter(|f| f.runs().contains(&def.name))
        .map(|f| f.name().to_string())
        .collect();
    RunRecord {
        name: def.name.into(),
        purpose: def.purpose.into(),
        figures,
        scene_file: scene_file.display().to_string(),
        scene_key: vesphase_sweep::spec::scene_key(&s.scene),
        build: vesphase_sweep::run::provenance::label_of(s.build.as_ref()),
        early_stop: def.early_stop,
        flow: s.scene.flow.kind().into(),
        capillary: s.scene.capillary_or_zero(),
        viscosity_ratio: s.scene.viscosity_ratio,
        start: s.scene.vesicle.center,
        duration: s.scene.duration,
        points: s.scene.resolution.points,
        max_dt: s.scene.resolution.dt,
        status: s.status.to_string(),
        reason: s.reason.clone(),
        final_time: s.final_time,
        steps: s.steps,
        mean_dt: s.final_time / (s.steps.max(1) as f64),
        wall_seconds: s.wall_seconds,
        migration: s.migration.to_string(),
        dynamics: s.dynamics.to_string(),
        start_dispersion: d.first().copied(),
        end_dispersion: d.last().copied(),
        max_dispersion: d.iter().copied().reduce(f64::max),
        mean_inclination_deg: s.mean_inclination_deg,
        tumbling_period: s.tumbling_period,
        tank_treading_frequency: s.tank_treading_frequency,
        drift_rate: s.drift_rate,
        max_area_error: s.max_area_error,
        max_length_error: s.max_length_error,
    }
}

/// One line per run: name, status and time, labels, dispersion, the dynamics' number.
pub(crate) fn one_line(r: &RunRecord) -> String {
    let mut parts = vec![format!(
        "{:<26} {:<9} t = {:>5.1} of {:<4} {}, {}",
        r.name,
        r.status,
        r.final_time,
        num(r.duration),
        r.migration,
        r.dynamics
    )];
    if let (Some(a), Some(b)) = (r.start_dispersion, r.end_dispersion) {
        parts.push(format!("d {a:.2} → {b:.2} R"));
    }
    if let Some(i) = r.mean_inclination_deg {
        parts.push(format!("inclination {i:.2}°"));
    }
    if let Some(p) = r.tumbling_period {
        parts.push(format!("half-turn period {p:.2}"));
    }
    parts.join("; ")
}

/// `<out>/summary.json`.
#[derive(Serialize)]
pub(crate) struct PaperSummary {
    /// Every stored run of [`RUNS`].
    pub(crate) runs: Vec<RunRecord>,
    /// Fig. 5's critical-λ bracket, when its runs are stored.
    pub(crate) fig5_critical_lambda: Option<[f64; 2]>,
    /// SVGs in the folder.
    pub(crate) figures: Vec<String>,
}
