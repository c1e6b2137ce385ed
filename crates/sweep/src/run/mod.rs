//! One scene in one directory: the simulation with its observers (output writer, checkpoints,
//! classifier with early stop, Ctrl-C, progress), and its `summary.json`. Used by
//! `vesphase run` and by every point of a sweep.

pub mod checkpoint;
pub mod classify;
pub mod digest;
pub mod extension;
pub mod interrupt;
pub mod output;
pub mod progress;
pub mod provenance;
pub mod stored;
pub mod summary;
pub mod suspension;

pub use classify::{ClassifyObserver, classifier_context, classifier_sample};
pub use extension::Extension;
pub use interrupt::{install_interrupt_handler, interrupted};
pub use progress::{NoProgress, ProgressFactory, RunProgress, no_progress};
pub use summary::{PointStatus, PointSummary};

use crate::atomic::write_json_atomic;
use crate::error::SweepError;
use checkpoint::Checkpointer;
use interrupt::InterruptObserver;
use output::{RUN_FILES, RunWriter};
use std::path::Path;
use std::time::Instant;
use vesphase_solver::scene::suspension::SceneFile;
use vesphase_solver::{Fanout, Observer, Outcome, Scene, Simulation, Status};

/// Reads and validates a scene file; every error names its field (JSON path) and, for values,
/// the allowed range.
pub fn load_scene(path: &Path) -> Result<Scene, SweepError> {
    let text = std::fs::read_to_string(path).map_err(|source| SweepError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    let at = |source| SweepError::Spec {
        path: path.to_path_buf(),
        source,
    };
    let scene: Scene = crate::json::parse(&text, "scene").map_err(at)?;
    scene.validate().map_err(at)?;
    Ok(scene)
}

/// Reads and validates a scene file with one vesicle (`"vesicle"`, with or without the crowd
/// of a `"suspension"`, or a one-entry `"vesicles"`) or several; every error names its field.
pub fn load_scene_file(path: &Path) -> Result<SceneFile, SweepError> {
    let text = std::fs::read_to_string(path).map_err(|source| SweepError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    // A `suspension` beside `vesicle` is a crowd of that vesicle (a one-vesicle scene, see
    // `vesphase_solver::scene::crowd`); beside no `vesicle`, a suspension scene.
    let is_suspension = serde_json::from_str::<serde_json::Value>(&text).is_ok_and(|v| {
        v.get("vesicles").is_some() || (v.get("suspension").is_some() && v.get("vesicle").is_none())
    });
    if !is_suspension {
        return load_scene(path).map(SceneFile::Single);
    }
    SceneFile::from_json(&text).map_err(|source| SweepError::Spec {
        path: path.to_path_buf(),
        source,
    })
}

/// Makes `dir` ready for a run's files: refuses to overwrite an earlier result unless `force`.
pub fn prepare_output_dir(dir: &Path, force: bool) -> Result<(), SweepError> {
    if dir.exists() {
        // A single run's files, then those only a suspension writes.
        let existing: Vec<&str> = RUN_FILES
            .iter()
            .chain(
                suspension::SUSPENSION_FILES
                    .iter()
                    .filter(|f| !RUN_FILES.contains(f)),
            )
            .copied()
            .filter(|f| dir.join(f).exists())
            .collect();
        if !existing.is_empty() {
            if !force {
                return Err(SweepError::AlreadyHoldsResults {
                    dir: dir.to_path_buf(),
                    files: existing.iter().map(|f| f.to_string()).collect(),
                });
            }
            for f in existing {
                std::fs::remove_file(dir.join(f)).map_err(|source| SweepError::Remove {
                    path: dir.join(f),
                    source,
                })?;
            }
        }
    }
    std::fs::create_dir_all(dir).map_err(|source| SweepError::Create {
        path: dir.to_path_buf(),
        source,
    })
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
    /// With checkpoints: keep the final state of a run that completes (reaches its end, not
    /// stopped early) with a summary this says yes to, as `checkpoint.json`, so that it can be
    /// continued (a sweep's extension of an undecided point). `None`: never.
    pub keep_final_state: Option<&'a dyn Fn(&PointSummary) -> bool>,
}

/// Runs `scene` into `dir` (which must exist) and writes `summary.json`. A failed run writes
/// its summary and returns [`SweepError::RunFailed`]; an interrupted one writes a checkpoint
/// (with `checkpoint_every`) or its summary (without), and returns
/// [`SweepError::Interrupted`]. The pipeline: `start` (fresh or from the checkpoint), the
/// time loop with its observers, then `summarise` and `store`. A crowd (a scene with a
/// `suspension`) runs as [`suspension::crowd::execute_crowd`] instead: without checkpoints, extension or
/// the extra observers.
pub fn execute(
    scene: &Scene,
    dir: &Path,
    opts: RunOptions<'_>,
) -> Result<PointSummary, SweepError> {
    match scene.suspension {
        Some(_) => suspension::crowd::execute_crowd(scene, dir, &mut |_| {}),
        None => execute_one(scene, dir, opts),
    }
}

/// [`execute`] of a one-vesicle scene: the pipeline its documentation describes.
fn execute_one(
    scene: &Scene,
    dir: &Path,
    opts: RunOptions<'_>,
) -> Result<PointSummary, SweepError> {
    let io = |source: std::io::Error| SweepError::Io {
        path: dir.to_path_buf(),
        source,
    };
    let RunOptions {
        resume,
        checkpoint_every,
        early_stop,
        mut extra,
        keep_final_state,
    } = opts;
    let mut classify = ClassifyObserver::new(scene, early_stop);
    let Started {
        mut sim,
        mut writer,
        wall_before,
        resumed_from,
        extension,
    } = start(scene, dir, resume, &mut classify)?;
    let mut checkpointer = checkpoint_every.map(|k| {
        Checkpointer::new(
            dir,
            k,
            sim.state().step,
            wall_before,
            writer.digest_handles(),
            resumed_from.clone(),
            extension.clone(),
        )
    });
    let start_time = Instant::now();
    let outcome = {
        let mut interrupt = InterruptObserver;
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
    let wall = wall_before + start_time.elapsed().as_secs_f64();
    writer.flush().map_err(io)?;
    // Ctrl-C, unless the classifier settled at the same sample (then the run is finished).
    let settled = classify.stop_reason().is_some();
    let was_interrupted = interrupted() && !settled && matches!(outcome.status, Status::Stopped(_));
    let record = Record {
        dir,
        wall,
        resumed_from: &resumed_from,
        extension: extension.as_ref(),
    };
    if was_interrupted && checkpoint_every.is_some() {
        return Err(keep_interrupted(&sim, &writer, &record, outcome.t));
    }
    let verdict = classify.classifier.verdict();
    let summary = summarise(
        scene,
        &sim,
        &writer,
        &outcome,
        was_interrupted,
        &verdict,
        &record,
    );
    let keep = checkpoint_every.is_some()
        && summary.status == PointStatus::Completed
        && keep_final_state.is_some_and(|keep| keep(&summary));
    store(&summary, &sim, &writer, &record, keep)
}

/// A run ready to go: the simulation (fresh, or restored from the checkpoint with the
/// classifier fed the stored trajectory), its writer, and what the checkpoint recorded.
struct Started {
    sim: Simulation,
    writer: RunWriter,
    wall_before: f64,
    resumed_from: Vec<u64>,
    extension: Option<Extension>,
}

/// Starts a run in `dir`: from its checkpoint when `resume` and there is one (every stored
/// file checked first), else from the scene's start.
fn start(
    scene: &Scene,
    dir: &Path,
    resume: bool,
    classify: &mut ClassifyObserver,
) -> Result<Started, SweepError> {
    let io = |source: std::io::Error| SweepError::Io {
        path: dir.to_path_buf(),
        source,
    };
    let restored = if resume {
        checkpoint::restore(dir, scene)?
    } else {
        None
    };
    let Some(cp) = restored else {
        return Ok(Started {
            sim: Simulation::new(scene)?,
            writer: RunWriter::create(dir, None).map_err(io)?,
            wall_before: 0.0,
            resumed_from: Vec::new(),
            extension: None,
        });
    };
    let extension = cp.extension.clone();
    let mut resumed_from = cp.resumed_from.clone();
    resumed_from.push(cp.state.step);
    let text = std::fs::read_to_string(dir.join("trajectory.csv")).map_err(io)?;
    let rows =
        vesphase_classify::parse_trajectory(&text).map_err(|source| SweepError::Trajectory {
            dir: dir.to_path_buf(),
            source,
        })?;
    for r in rows {
        classify.classifier.push(r);
        classify.pushed += 1;
    }
    let mut sim = Simulation::resume(scene, cp.state)?;
    if let Some(e) = &extension {
        sim.run_until(e.until);
    }
    Ok(Started {
        sim,
        writer: RunWriter::create(dir, cp.outputs).map_err(io)?,
        wall_before: cp.wall_seconds,
        resumed_from,
        extension,
    })
}

/// What a run's records carry beside its state: where, how long, its resumes and extension.
struct Record<'a> {
    dir: &'a Path,
    wall: f64,
    resumed_from: &'a [u64],
    extension: Option<&'a Extension>,
}

/// A sweep point interrupted by Ctrl-C: its checkpoint (nothing to keep before the first step:
/// the next launch starts afresh). Returns the error that says so.
fn keep_interrupted(sim: &Simulation, writer: &RunWriter, r: &Record, t: f64) -> SweepError {
    let io = |source: std::io::Error| SweepError::Io {
        path: r.dir.to_path_buf(),
        source,
    };
    if sim.state().step > 0 {
        let saved = checkpoint::save(
            r.dir,
            sim.state(),
            writer.digests(),
            r.wall,
            r.resumed_from,
            r.extension,
        );
        if let Err(e) = saved {
            return io(e);
        }
    } else {
        let _ = std::fs::remove_file(checkpoint::path(r.dir));
    }
    SweepError::Interrupted { t, kept_in: None }
}

/// The run's `summary.json`: how it ended, its counters, its labels and the numbers behind them.
fn summarise(
    scene: &Scene,
    sim: &Simulation,
    writer: &RunWriter,
    outcome: &Outcome,
    was_interrupted: bool,
    verdict: &vesphase_classify::Verdict,
    r: &Record,
) -> PointSummary {
    let state = sim.state();
    let (status, reason, stopped_early) = match &outcome.status {
        // Without checkpoints (`vesphase run`) an interrupted run ends like a failed one: its
        // summary says so, its outputs are kept and `vesphase classify` reads them.
        _ if was_interrupted => (
            PointStatus::Interrupted,
            Some(format!("interrupted (Ctrl-C) at t = {:.3}", outcome.t)),
            false,
        ),
        Status::Completed => (PointStatus::Completed, None, false),
        Status::Stopped(r) => (PointStatus::Stopped, Some(r.clone()), true),
        Status::Failed(f) => (PointStatus::Failed, Some(f.to_string()), false),
    };
    PointSummary {
        scene: scene.clone(),
        status,
        reason,
        steps: outcome.steps,
        final_time: outcome.t,
        wall_seconds: r.wall,
        steps_per_second: outcome.steps as f64 / r.wall.max(1e-9),
        max_area_error: state.max_area_error,
        max_length_error: state.max_length_error,
        corrections_refused: state.corrections_refused,
        redistributions: state.redistributions,
        rejected_steps: state.rejected_steps,
        spatial_error_rate: state.spatial_error_rate,
        uncontrolled_steps: state.uncontrolled_steps,
        direct_solves: state.direct_solves,
        krylov_iterations: state.krylov_iterations,
        double_layer: sim.has_double_layer(),
        tension_convention: summary::TENSION_CONVENTION.into(),
        migration: verdict.migration,
        dynamics: verdict.dynamics,
        mean_inclination_deg: verdict.dynamics_report.inclination_deg,
        tumbling_period: verdict.dynamics_report.tumbling_period,
        tank_treading_frequency: verdict.dynamics_report.tank_treading_frequency,
        drift_rate: verdict.migration_report.drift_rate,
        drift_rate_stderr: verdict.migration_report.drift_rate_stderr,
        drift_sigmas: verdict.migration_report.drift_sigmas,
        late_drift_rate: verdict.migration_report.late_drift_rate,
        drift_bound: verdict.migration_report.drift_bound,
        rate_threshold: Some(verdict.migration_report.rate_threshold),
        centred_time: verdict.centred,
        stopped_early,
        outputs: Some(writer.digests()),
        resumed_from: r.resumed_from.to_vec(),
        extension: r.extension.cloned(),
        build: Some(provenance::Build::current()),
        classification: serde_json::to_value(verdict).unwrap_or(serde_json::Value::Null),
        crowd: None,
    }
}

/// Writes `summary.json` — after the final state where `keep` (a run to be continued: so a
/// finished run that is to be continued always has it) — and says how the run ended.
fn store(
    summary: &PointSummary,
    sim: &Simulation,
    writer: &RunWriter,
    r: &Record,
    keep: bool,
) -> Result<PointSummary, SweepError> {
    let io = |source: std::io::Error| SweepError::Io {
        path: r.dir.to_path_buf(),
        source,
    };
    if keep {
        checkpoint::save(
            r.dir,
            sim.state(),
            writer.digests(),
            r.wall,
            r.resumed_from,
            r.extension,
        )
        .map_err(io)?;
    }
    write_json_atomic(&r.dir.join("summary.json"), summary).map_err(io)?;
    if !keep {
        let _ = std::fs::remove_file(checkpoint::path(r.dir));
    }
    match summary.status {
        PointStatus::Interrupted => Err(SweepError::Interrupted {
            t: summary.final_time,
            kept_in: Some(r.dir.to_path_buf()),
        }),
        PointStatus::Failed => Err(SweepError::RunFailed {
            reason: summary.reason.clone().unwrap_or_default(),
            dir: r.dir.to_path_buf(),
        }),
        _ => Ok(summary.clone()),
    }
}
