//! `vesphase run SCENE --out DIR`: one scene, its outputs, its summary.

use crate::output::{RUN_FILES, RunWriter, write_json_atomic};
use crate::progress::RunProgress;
use serde::Serialize;
use std::path::Path;
use std::time::Instant;
use vesphase_solver::{Fanout, Scene, Simulation, Status};

/// `summary.json` of one run.
#[derive(Serialize)]
pub struct RunSummary {
    /// The scene exactly as run.
    pub scene: Scene,
    /// `completed`, `stopped` or `failed`.
    pub status: &'static str,
    /// Why it stopped or failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Time steps taken.
    pub steps: u64,
    /// Final time in the flow's time unit.
    pub final_time: f64,
    /// Wall-clock seconds of the time loop.
    pub wall_seconds: f64,
    /// Steps per wall-clock second.
    pub steps_per_second: f64,
    /// Largest relative area error |A − A0|/A0 over the run.
    pub max_area_error: f64,
    /// Largest relative length error over the run.
    pub max_length_error: f64,
    /// Steps at which the area/length correction was refused (see the solver's `correction`).
    pub corrections_refused: u64,
    /// Whether the double-layer operator was part of the model (λ ≠ 1).
    pub double_layer: bool,
    /// Which tension `mean_tension` in trajectory.csv holds.
    pub tension_convention: &'static str,
}

/// A run's failure for the command line: message and exit code.
#[derive(Debug)]
pub struct CliError {
    /// One line.
    pub message: String,
    /// Process exit code.
    pub code: i32,
}

impl CliError {
    /// Bad input (exit 2).
    pub fn input(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            code: 2,
        }
    }
    /// The run itself failed (exit 1).
    pub fn failed(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            code: 1,
        }
    }
}

/// Reads and validates a scene file.
pub fn load_scene(path: &Path) -> Result<Scene, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::input(format!("{}: cannot read: {e}", path.display())))?;
    Scene::from_json(&text).map_err(|e| CliError::input(format!("{}: {e}", path.display())))
}

/// Makes `dir` ready for a run's files: refuses to overwrite an earlier result unless `force`.
pub fn prepare_output_dir(dir: &Path, force: bool) -> Result<(), CliError> {
    if dir.exists() {
        let existing: Vec<&str> = RUN_FILES
            .iter()
            .copied()
            .filter(|f| dir.join(f).exists())
            .collect();
        if !existing.is_empty() {
            if !force {
                return Err(CliError::input(format!(
                    "{}: already holds results ({}); choose another --out or pass --force to overwrite",
                    dir.display(),
                    existing.join(", ")
                )));
            }
            for f in existing {
                std::fs::remove_file(dir.join(f))
                    .map_err(|e| CliError::input(format!("{}: {e}", dir.join(f).display())))?;
            }
        }
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::input(format!("{}: cannot create: {e}", dir.display())))
}

/// Runs a scene into `dir` and writes its summary. Returns the summary; a failed run is an
/// error (after its files are written).
pub fn run_scene(scene: &Scene, dir: &Path) -> Result<RunSummary, CliError> {
    let io = |e: std::io::Error| CliError::failed(format!("{}: {e}", dir.display()));
    let mut sim = Simulation::new(scene).map_err(|e| CliError::input(e.to_string()))?;
    let mut writer = RunWriter::create(dir, false).map_err(io)?;
    let mut progress = RunProgress::new(scene.duration);
    let start = Instant::now();
    let outcome = sim.run(&mut Fanout(vec![&mut writer, &mut progress]));
    let wall = start.elapsed().as_secs_f64();
    progress.finish();
    writer.flush().map_err(io)?;
    let state = sim.state();
    let (status, reason) = match &outcome.status {
        Status::Completed => ("completed", None),
        Status::Stopped(r) => ("stopped", Some(r.clone())),
        Status::Failed(r) => ("failed", Some(r.clone())),
    };
    let summary = RunSummary {
        scene: scene.clone(),
        status,
        reason: reason.clone(),
        steps: outcome.steps,
        final_time: outcome.t,
        wall_seconds: wall,
        steps_per_second: outcome.steps_this_run as f64 / wall.max(1e-9),
        max_area_error: state.max_area_error,
        max_length_error: state.max_length_error,
        corrections_refused: state.corrections_refused,
        double_layer: sim.has_double_layer(),
        tension_convention: "sigma of f = -kappa X_ssss + (sigma X_s)_s; Helfrich tension = sigma + 1.5 kappa c^2",
    };
    write_json_atomic(&dir.join("summary.json"), &summary).map_err(io)?;
    if status == "failed" {
        return Err(CliError::failed(format!(
            "run failed: {}; outputs so far kept in {}",
            reason.unwrap_or_default(),
            dir.display()
        )));
    }
    Ok(summary)
}
