//! One scene in one directory: the simulation with its observers (output writer, checkpoints,
//! classifier with early stop, Ctrl-C, progress), and its `summary.json`. Used by
//! `vesphase run` and by every point of a sweep.

use crate::checkpoint::{self, Checkpointer};
use crate::output::{RUN_FILES, RunWriter, write_json_atomic};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;
use vesphase_classify::{Classifier, Context, FlowKind};
use vesphase_solver::flows::Reference;
use vesphase_solver::{
    Fanout, Flow, FlowSpec, Observer, ObserverError, Sample, Scene, Simulation, State, Status,
};

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Whether Ctrl-C (SIGINT/SIGTERM) was received: running points stop at their next sample,
/// write a checkpoint and leave no summary, so the next launch resumes them.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// Installs the Ctrl-C handler (once per process).
pub fn install_interrupt_handler() {
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed));
}

/// `summary.json` of one run (a sweep point's too).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PointSummary {
    /// The scene exactly as run.
    pub scene: Scene,
    /// `completed`, `stopped` (early, labels settled) or `failed`.
    pub status: String,
    /// Why it stopped or failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Time steps taken.
    pub steps: u64,
    /// Final time in the flow's time unit.
    pub final_time: f64,
    /// Wall-clock seconds of the time loop (over all resumes).
    pub wall_seconds: f64,
    /// Steps per wall-clock second.
    pub steps_per_second: f64,
    /// Largest relative area error |A − A0|/A0 over the run.
    pub max_area_error: f64,
    /// Largest relative length error over the run.
    pub max_length_error: f64,
    /// Steps at which the area/length correction was refused (see the solver's `correction`).
    pub corrections_refused: u64,
    /// Steps after which the nodes were redistributed to equal arclength.
    #[serde(default)]
    pub redistributions: u64,
    /// Adaptive stepping: attempted steps rejected for exceeding the tolerance (0 at a fixed
    /// step).
    #[serde(default)]
    pub rejected_steps: u64,
    /// Adaptive stepping: area/length change per time unit that no Δt removes (the spatial
    /// discretisation's), as last measured; 0 where none showed.
    #[serde(default)]
    pub spatial_error_rate: f64,
    /// Adaptive stepping: steps taken above the tolerance because a smaller Δt did not reduce
    /// their error.
    #[serde(default)]
    pub uncontrolled_steps: u64,
    /// Whether the double-layer operator was part of the model (λ ≠ 1).
    pub double_layer: bool,
    /// Which tension `mean_tension` in trajectory.csv holds.
    pub tension_convention: String,
    /// `inward`, `outward` or `undetermined`.
    pub migration: String,
    /// `tumbling`, `tank_treading` or `undetermined`.
    pub dynamics: String,
    /// Mean inclination θ (degrees) over the settled part, tank-treading only.
    pub mean_inclination_deg: Option<f64>,
    /// Time per half-turn of θ (flow time units), tumbling only.
    pub tumbling_period: Option<f64>,
    /// Turns of α per time unit, tank-treading only.
    pub tank_treading_frequency: Option<f64>,
    /// Trend of cycle-averaged dispersion (R per time unit) and its standard error.
    pub drift_rate: Option<f64>,
    /// Standard error of `drift_rate`.
    pub drift_rate_stderr: Option<f64>,
    /// Whether the classifier stopped the run before its duration.
    pub stopped_early: bool,
    /// The classifier's full verdict.
    pub classification: serde_json::Value,
}

/// A failure for the command line: message and exit code.
#[derive(Debug)]
pub struct CliError {
    /// One line.
    pub message: String,
    /// Process exit code: 2 bad input, 1 failed run, 130 interrupted.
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

/// The classifier's view of a scene's flow.
pub fn classifier_context(scene: &Scene) -> Context {
    let start = (scene.vesicle.center[0], scene.vesicle.center[1]);
    let flow = Flow::new(&scene.flow, scene.capillary_or_zero(), start);
    let kind = match (&scene.flow, flow.reference) {
        (FlowSpec::Shear, _) => FlowKind::Shear,
        (FlowSpec::TaylorGreen { vortex_size }, Reference::Point(x, y)) => FlowKind::TaylorGreen {
            vortex_size: *vortex_size,
            cell_center: (x, y),
        },
        (FlowSpec::TaylorCouette { .. }, _) => FlowKind::TaylorCouette,
        _ => FlowKind::Other,
    };
    Context::new(kind)
}

/// The classifier's sample of a solver sample.
pub fn classifier_sample(s: &Sample) -> vesphase_classify::Sample {
    vesphase_classify::Sample {
        t: s.t,
        dispersion: s.dispersion,
        theta_unwrapped: s.theta_unwrapped,
        alpha_unwrapped: s.alpha_unwrapped,
        area_error: s.area_error,
        cx: s.cx,
        cy: s.cy,
    }
}

/// Observer feeding the classifier; with early stop it ends the run once the labels are
/// settled. The verdict is asked for every `check_every` samples (it costs O(samples)).
pub struct ClassifyObserver {
    /// The incremental classifier.
    pub classifier: Classifier,
    early_stop: bool,
    pushed: usize,
    settled_reason: Option<String>,
}

impl ClassifyObserver {
    /// A fresh classifier for `scene`.
    pub fn new(scene: &Scene, early_stop: bool) -> Self {
        Self {
            classifier: Classifier::new(classifier_context(scene)),
            early_stop,
            pushed: 0,
            settled_reason: None,
        }
    }
}

const CHECK_EVERY: usize = 10;

impl Observer for ClassifyObserver {
    fn observe(&mut self, sample: &Sample, _: &State) -> Result<bool, ObserverError> {
        self.classifier.push(classifier_sample(sample));
        self.pushed += 1;
        if self.early_stop && self.pushed % CHECK_EVERY == 0 {
            let v = self.classifier.verdict();
            if v.settled {
                self.settled_reason = Some(format!("labels settled: {}", v.reason));
                return Ok(false);
            }
        }
        Ok(true)
    }

    fn stop_reason(&self) -> Option<String> {
        self.settled_reason.clone()
    }
}

/// Stops the run at the next sample after Ctrl-C.
struct InterruptObserver;

impl Observer for InterruptObserver {
    fn observe(&mut self, _: &Sample, _: &State) -> Result<bool, ObserverError> {
        Ok(!interrupted())
    }
    fn stop_reason(&self) -> Option<String> {
        interrupted().then(|| "interrupted".to_string())
    }
}

/// How to run a scene.
pub struct RunOptions<'a> {
    /// Continue from `checkpoint.json` if the directory has one.
    pub resume: bool,
    /// Save a checkpoint every this many steps.
    pub checkpoint_every: Option<u64>,
    /// Stop when the classifier's labels are settled.
    pub early_stop: bool,
    /// More observers (progress, heartbeat), called after the writer and the classifier.
    pub extra: Vec<&'a mut dyn Observer>,
}

/// Runs `scene` into `dir` (which must exist) and writes `summary.json`. A failed run writes
/// its summary and returns an error; an interrupted one writes a checkpoint, no summary, and
/// returns an error with code 130.
pub fn execute(scene: &Scene, dir: &Path, opts: RunOptions<'_>) -> Result<PointSummary, CliError> {
    let io = |e: std::io::Error| CliError::failed(format!("{}: {e}", dir.display()));
    let restored = if opts.resume {
        checkpoint::restore(dir).map_err(io)?
    } else {
        None
    };
    let mut classify = ClassifyObserver::new(scene, opts.early_stop);
    let (mut sim, mut writer, wall_before) = match restored {
        Some(cp) => {
            let text = std::fs::read_to_string(dir.join("trajectory.csv")).map_err(io)?;
            let rows = vesphase_classify::parse_trajectory(&text)
                .map_err(|e| CliError::failed(format!("{}: {e}", dir.display())))?;
            for r in rows {
                classify.classifier.push(r);
                classify.pushed += 1;
            }
            let sim =
                Simulation::resume(scene, cp.state).map_err(|e| CliError::input(e.to_string()))?;
            (
                sim,
                RunWriter::create(dir, true).map_err(io)?,
                cp.wall_seconds,
            )
        }
        None => (
            Simulation::new(scene).map_err(|e| CliError::input(e.to_string()))?,
            RunWriter::create(dir, false).map_err(io)?,
            0.0,
        ),
    };
    let mut checkpointer = opts
        .checkpoint_every
        .map(|k| Checkpointer::new(dir, k, sim.state().step, wall_before));
    let mut interrupt = InterruptObserver;
    let mut extra = opts.extra;
    let start = Instant::now();
    let outcome = {
        let mut observers: Vec<&mut dyn Observer> = vec![&mut writer];
        if let Some(c) = checkpointer.as_mut() {
            observers.push(c);
        }
        observers.push(&mut classify);
        observers.push(&mut interrupt);
        for e in extra.iter_mut() {
            observers.push(&mut **e);
        }
        sim.run(&mut Fanout(observers))
    };
    let wall = wall_before + start.elapsed().as_secs_f64();
    writer.flush().map_err(io)?;
    // Ctrl-C, unless the classifier settled at the same sample (then the run is finished).
    let settled = classify.stop_reason().is_some();
    if interrupted() && !settled && matches!(outcome.status, Status::Stopped(_)) {
        if sim.state().step > 0 {
            checkpoint::save(dir, sim.state(), wall).map_err(io)?;
        } else {
            // Nothing simulated yet: the next launch starts afresh (and rewrites the t = 0 row).
            let _ = std::fs::remove_file(checkpoint::path(dir));
        }
        return Err(CliError {
            message: format!(
                "interrupted at t = {:.3}; resume by running the same command again",
                outcome.t
            ),
            code: 130,
        });
    }
    let verdict = classify.classifier.verdict();
    let state = sim.state();
    let (status, reason, stopped_early) = match &outcome.status {
        Status::Completed => ("completed", None, false),
        Status::Stopped(r) => ("stopped", Some(r.clone()), true),
        Status::Failed(r) => ("failed", Some(r.clone()), false),
    };
    let summary = PointSummary {
        scene: scene.clone(),
        status: status.into(),
        reason: reason.clone(),
        steps: outcome.steps,
        final_time: outcome.t,
        wall_seconds: wall,
        steps_per_second: outcome.steps as f64 / wall.max(1e-9),
        max_area_error: state.max_area_error,
        max_length_error: state.max_length_error,
        corrections_refused: state.corrections_refused,
        redistributions: state.redistributions,
        rejected_steps: state.rejected_steps,
        spatial_error_rate: state.spatial_error_rate,
        uncontrolled_steps: state.uncontrolled_steps,
        double_layer: sim.has_double_layer(),
        tension_convention:
            "sigma of f = -kappa X_ssss + (sigma X_s)_s; Helfrich tension = sigma + 1.5 kappa c^2"
                .into(),
        migration: label_of(&verdict.migration),
        dynamics: label_of(&verdict.dynamics),
        mean_inclination_deg: verdict.dynamics_report.inclination_deg,
        tumbling_period: verdict.dynamics_report.tumbling_period,
        tank_treading_frequency: verdict.dynamics_report.tank_treading_frequency,
        drift_rate: verdict.migration_report.drift_rate,
        drift_rate_stderr: verdict.migration_report.drift_rate_stderr,
        stopped_early,
        classification: serde_json::to_value(&verdict).unwrap_or(serde_json::Value::Null),
    };
    write_json_atomic(&dir.join("summary.json"), &summary).map_err(io)?;
    let _ = std::fs::remove_file(checkpoint::path(dir));
    if status == "failed" {
        return Err(CliError::failed(format!(
            "run failed: {}; outputs so far kept in {}",
            reason.unwrap_or_default(),
            dir.display()
        )));
    }
    Ok(summary)
}

/// A label's snake_case name, as it serialises.
fn label_of<T: Serialize>(v: &T) -> String {
    match serde_json::to_value(v) {
        Ok(serde_json::Value::String(s)) => s,
        _ => "undetermined".into(),
    }
}
