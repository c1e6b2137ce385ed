//! A sweep point whose scene has a `suspension` ([`vesphase_solver::scene::crowd`]): the crowd
//! run as a suspension (its files as [`super`] writes them), each vesicle labelled
//! as a single vesicle is, and the point labelled by its ensemble
//! ([`vesphase_classify::ensemble`]). Its `summary.json` is a [`PointSummary`] like every
//! point's — the ensemble's labels and drift in the fields a one-vesicle run fills, so that
//! tables, maps, refinement and the page read it as they read any point — with the crowd's
//! numbers in [`PointSummary::crowd`].
//!
//! A crowd keeps no checkpoint: an interrupted one leaves no summary and is run again from
//! its start (its CSVs are overwritten). It is not extended (an extension continues a
//! checkpoint); a failed one climbs the escalation ladder like any point.

use super::{label, run_with_files, status_of};
use crate::atomic::write_json_atomic;
use crate::error::SweepError;
use crate::run::digest::{Digest, Hasher};
use crate::run::output::Outputs;
use crate::run::summary::{CrowdSummary, PairGap};
use crate::run::{PointStatus, PointSummary, interrupted, provenance};
use std::collections::HashSet;
use std::path::Path;
use vesphase_classify::ensemble::{Member, ensemble};
use vesphase_solver::Scene;
use vesphase_solver::scene::suspension::SuspensionScene;

/// Two membranes closer than this (R) are in close contact: the generator's default start gap.
pub const CLOSE_GAP: f64 = 0.5;

/// Runs the crowd of `scene` into `dir` and writes its `summary.json`; `beat` is called with
/// the time at every output step (a sweep's heartbeat and progress). Errors: as
/// [`crate::run::execute`]'s; an interrupted crowd writes no summary.
pub fn execute_crowd(
    scene: &Scene,
    dir: &Path,
    beat: &mut dyn FnMut(f64),
) -> Result<PointSummary, SweepError> {
    let io = |source: std::io::Error| SweepError::Io {
        path: dir.to_path_buf(),
        source,
    };
    let crowd = scene
        .crowd()?
        .ok_or_else(|| SweepError::Scene(not_a_crowd()))?;
    let mut close: HashSet<(usize, usize)> = HashSet::new();
    let mut contacts = 0u64;
    let ran = run_with_files(&crowd, dir, &mut |s| {
        for &(a, b, g) in &s.gaps {
            let near = g < CLOSE_GAP;
            if near && close.insert((a, b)) {
                contacts += 1;
            } else if !near {
                close.remove(&(a, b));
            }
        }
        beat(s.members[0].t);
        !interrupted()
    })?;
    let (status, reason) = status_of(&ran.outcome.status);
    if status == PointStatus::Stopped {
        return Err(SweepError::Interrupted {
            t: ran.outcome.t,
            kept_in: None,
        });
    }
    let (vesicles, verdicts, rows) = label(&crowd, &ran.sim, &ran.samples);
    let classes = class_of(&crowd);
    let members: Vec<Member> = (0..vesicles.len())
        .map(|k| Member {
            class: classes[k],
            verdict: &verdicts[k],
            samples: &rows[k],
        })
        .collect();
    let thresholds = crate::run::classifier_context(scene).thresholds;
    let report = ensemble(&members, &thresholds);
    let (gap, a, b, t) = ran.sim.min_gap();
    let crowd_summary = CrowdSummary {
        ensemble: report,
        vesicles,
        min_gap: PairGap { gap, a, b, t },
        close_contacts: contacts,
        repulsion_steps: ran.sim.repulsion_steps(),
    };
    let summary = summarise(scene, &ran, (status, reason), crowd_summary, dir).map_err(io)?;
    write_json_atomic(&dir.join("summary.json"), &summary).map_err(io)?;
    if status == PointStatus::Failed {
        return Err(SweepError::RunFailed {
            reason: summary.reason.clone().unwrap_or_default(),
            dir: dir.to_path_buf(),
        });
    }
    Ok(summary)
}

fn not_a_crowd() -> vesphase_solver::SceneError {
    vesphase_solver::SceneError {
        field: "suspension".into(),
        message: "is missing: this scene is one vesicle".into(),
    }
}

/// Each vesicle's class: the first class of the generator with its λ and ν.
fn class_of(crowd: &SuspensionScene) -> Vec<usize> {
    let classes = crowd
        .suspension
        .as_ref()
        .map(|g| g.classes.clone())
        .unwrap_or_default();
    crowd
        .vesicles
        .iter()
        .map(|v| {
            classes
                .iter()
                .position(|c| {
                    c.lambda().to_bits() == v.viscosity_ratio.to_bits()
                        && c.nu().to_bits() == v.reduced_area.to_bits()
                })
                .unwrap_or(0)
        })
        .collect()
}

/// The point's summary: the run's counters summed over the vesicles (errors their largest),
/// the ensemble's labels and drift in the one-vesicle fields, and the crowd's numbers.
fn summarise(
    scene: &Scene,
    ran: &super::Ran,
    (status, reason): (PointStatus, Option<String>),
    crowd: CrowdSummary,
    dir: &Path,
) -> std::io::Result<PointSummary> {
    let states: Vec<_> = ran.sim.members().iter().map(|m| m.state()).collect();
    let max =
        |f: fn(&vesphase_solver::State) -> f64| states.iter().map(|s| f(s)).fold(0.0, f64::max);
    let sum = |f: fn(&vesphase_solver::State) -> u64| states.iter().map(|s| f(s)).sum::<u64>();
    let e = &crowd.ensemble;
    let outputs = Outputs {
        trajectory: digest_of(&dir.join("trajectory.csv"))?,
        shapes: digest_of(&dir.join("shapes.csv"))?,
    };
    Ok(PointSummary {
        scene: scene.clone(),
        status,
        reason,
        steps: ran.outcome.steps,
        final_time: ran.outcome.t,
        wall_seconds: ran.wall,
        steps_per_second: ran.outcome.steps as f64 / ran.wall.max(1e-9),
        max_area_error: max(|s| s.max_area_error),
        max_length_error: max(|s| s.max_length_error),
        corrections_refused: sum(|s| s.corrections_refused),
        redistributions: sum(|s| s.redistributions),
        rejected_steps: 0,
        spatial_error_rate: 0.0,
        uncontrolled_steps: 0,
        direct_solves: sum(|s| s.direct_solves),
        krylov_iterations: ran.sim.krylov_iterations(),
        double_layer: ran.sim.members().iter().any(|m| m.has_double_layer()),
        tension_convention: crate::run::summary::TENSION_CONVENTION.into(),
        migration: e.migration,
        dynamics: e.dynamics,
        centred_time: None,
        mean_inclination_deg: None,
        tumbling_period: None,
        tank_treading_frequency: None,
        drift_rate: e.drift_rate,
        drift_rate_stderr: e.drift_rate_stderr,
        drift_sigmas: e.drift_sigmas,
        late_drift_rate: None,
        drift_bound: e.drift_bound,
        rate_threshold: Some(e.rate_threshold),
        stopped_early: false,
        outputs: Some(outputs),
        resumed_from: Vec::new(),
        extension: None,
        build: Some(provenance::Build::current()),
        classification: serde_json::to_value(&crowd.ensemble).unwrap_or_default(),
        crowd: Some(Box::new(crowd)),
    })
}

/// The digest of a whole file. Cost: one read of it.
fn digest_of(path: &Path) -> std::io::Result<Digest> {
    let len = std::fs::metadata(path)?.len();
    Hasher::of_prefix(path, len)?
        .map(|(h, _)| h.digest())
        .ok_or_else(|| std::io::Error::other(format!("{} shrank while read", path.display())))
}
