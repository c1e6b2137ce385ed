//! A scene with several vesicles in one directory: the coupled run
//! ([`vesphase_solver::suspension`]), its files and its `summary.json`, each vesicle labelled
//! by the classifier as a single vesicle would be (with its own reference point: its own
//! Taylor–Green cell).
//!
//! Files (long form, one row per vesicle and output step, for pandas and the like):
//! `trajectory.csv` (`vesicle`, then a single run's columns), `shapes.csv` (`vesicle, step, t,
//! node, x, y`), `gaps.csv` (`step, t, a, b, gap`: every pair at every output step) and
//! `summary.json`. A suspension keeps no checkpoint: an interrupted one is rerun from its start.

pub mod crowd;

use super::classify::{classifier_context, classifier_sample};
use super::provenance;
pub use super::summary::{PairGap, VesicleSummary};
use crate::atomic::write_json_atomic;
use crate::error::SweepError;
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::Path;
use std::time::Instant;
use vesphase_classify::Verdict;
use vesphase_solver::scene::suspension::{ContactSpec, SuspensionScene};
use vesphase_solver::suspension::{Suspension, SuspensionSample};
use vesphase_solver::{ObserverError, Sample, Status};

/// The files a suspension run writes.
pub const SUSPENSION_FILES: [&str; 4] =
    ["trajectory.csv", "shapes.csv", "gaps.csv", "summary.json"];

/// `summary.json` of a suspension run.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SuspensionSummary {
    /// The scene exactly as run.
    pub scene: SuspensionScene,
    /// How the run ended.
    pub status: super::PointStatus,
    /// Why it failed, where it did.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Time steps taken.
    pub steps: u64,
    /// Final time in the flow's time unit.
    pub final_time: f64,
    /// Wall-clock seconds of the time loop.
    pub wall_seconds: f64,
    /// The smallest gap between two vesicles over the run.
    pub min_gap: PairGap,
    /// The repulsion's law as run, and the steps at which it acted (0: it never changed the
    /// motion).
    pub contact: ContactSpec,
    /// Steps at which the repulsion acted.
    pub repulsion_steps: u64,
    /// GMRES iterations of the coupled solves over the run.
    pub krylov_iterations: u64,
    /// Each vesicle's labels and the numbers behind them.
    pub vesicles: Vec<VesicleSummary>,
    /// The build that made it.
    pub build: provenance::Build,
}

/// A suspension run to its end, its files written and flushed.
pub(super) struct Ran {
    /// The simulation as it ended.
    pub sim: Suspension,
    /// How it ended.
    pub outcome: vesphase_solver::Outcome,
    /// Each vesicle's samples, in the scene's order.
    pub samples: Vec<Vec<Sample>>,
    /// Wall-clock seconds of the time loop.
    pub wall: f64,
}

/// Runs `scene` into `dir` with its three CSV files; `more` sees every sample after it is
/// written and may stop the run (`false`).
pub(super) fn run_with_files(
    scene: &SuspensionScene,
    dir: &Path,
    more: &mut dyn FnMut(&SuspensionSample) -> bool,
) -> Result<Ran, SweepError> {
    let io = |source: std::io::Error| SweepError::Io {
        path: dir.to_path_buf(),
        source,
    };
    let mut sim = Suspension::new(scene)?;
    let mut files = Files::create(dir).map_err(io)?;
    let mut samples: Vec<Vec<Sample>> = vec![Vec::new(); scene.vesicles.len()];
    let start = Instant::now();
    let outcome = sim.run(&mut |s: &SuspensionSample| -> Result<bool, ObserverError> {
        files.write(s)?;
        for (k, m) in s.members.iter().enumerate() {
            samples[k].push(m.clone());
        }
        Ok(more(s))
    });
    files.flush().map_err(io)?;
    Ok(Ran {
        sim,
        outcome,
        samples,
        wall: start.elapsed().as_secs_f64(),
    })
}

/// Runs the suspension `scene` into `dir` (which must exist) and writes its files and
/// `summary.json`. A failed run (vesicles touching, a blow-up) writes its summary and
/// returns [`SweepError::RunFailed`] naming the reason.
pub fn execute_suspension(
    scene: &SuspensionScene,
    dir: &Path,
) -> Result<SuspensionSummary, SweepError> {
    let io = |source: std::io::Error| SweepError::Io {
        path: dir.to_path_buf(),
        source,
    };
    let ran = run_with_files(scene, dir, &mut |_| true)?;
    let (status, reason) = status_of(&ran.outcome.status);
    let (gap, a, b, t) = ran.sim.min_gap();
    let summary = SuspensionSummary {
        scene: scene.clone(),
        status,
        reason: reason.clone(),
        steps: ran.outcome.steps,
        final_time: ran.outcome.t,
        wall_seconds: ran.wall,
        min_gap: PairGap { gap, a, b, t },
        contact: scene.contact.clone(),
        repulsion_steps: ran.sim.repulsion_steps(),
        krylov_iterations: ran.sim.krylov_iterations(),
        vesicles: label(scene, &ran.sim, &ran.samples).0,
        build: provenance::Build::current(),
    };
    write_json_atomic(&dir.join("summary.json"), &summary).map_err(io)?;
    if status == super::PointStatus::Failed {
        return Err(SweepError::RunFailed {
            reason: reason.unwrap_or_default(),
            dir: dir.to_path_buf(),
        });
    }
    Ok(summary)
}

/// The status and reason `summary.json` records for a run that ended so.
pub(super) fn status_of(status: &Status) -> (super::PointStatus, Option<String>) {
    match status {
        Status::Completed => (super::PointStatus::Completed, None),
        Status::Stopped(r) => (super::PointStatus::Stopped, Some(r.clone())),
        Status::Failed(f) => (super::PointStatus::Failed, Some(f.to_string())),
    }
}

/// Each vesicle's labels, by the single-vesicle classifier on its own samples, with the
/// verdicts and the samples as the classifier read them.
pub(super) fn label(
    scene: &SuspensionScene,
    sim: &Suspension,
    samples: &[Vec<Sample>],
) -> (
    Vec<VesicleSummary>,
    Vec<Verdict>,
    Vec<Vec<vesphase_classify::Sample>>,
) {
    let mut out = (Vec::new(), Vec::new(), Vec::new());
    for (k, own) in samples.iter().enumerate() {
        let ctx = classifier_context(&scene.into_single(k));
        let rows: Vec<_> = own.iter().map(classifier_sample).collect();
        let v = vesphase_classify::classify(&ctx, &rows);
        let state = sim.members()[k].state();
        out.0.push(VesicleSummary {
            vesicle: k,
            viscosity_ratio: scene.vesicles[k].viscosity_ratio,
            migration: v.migration,
            dynamics: v.dynamics,
            drift_rate: v.migration_report.drift_rate,
            drift_rate_stderr: v.migration_report.drift_rate_stderr,
            tumbling_period: v.dynamics_report.tumbling_period,
            mean_inclination_deg: v.dynamics_report.inclination_deg,
            max_area_error: state.max_area_error,
            max_length_error: state.max_length_error,
        });
        out.1.push(v);
        out.2.push(rows);
    }
    out
}

/// The three CSV files, written as the run goes.
struct Files {
    trajectory: std::io::BufWriter<std::fs::File>,
    shapes: std::io::BufWriter<std::fs::File>,
    gaps: std::io::BufWriter<std::fs::File>,
}

impl Files {
    /// Creates the files with their headers.
    fn create(dir: &Path) -> std::io::Result<Self> {
        let open = |name: &str, head: &str| -> std::io::Result<std::io::BufWriter<std::fs::File>> {
            let mut w = std::io::BufWriter::new(std::fs::File::create(dir.join(name))?);
            writeln!(w, "{head}")?;
            Ok(w)
        };
        Ok(Self {
            trajectory: open(
                "trajectory.csv",
                "vesicle,step,t,cx,cy,dispersion,theta,theta_unwrapped,alpha_unwrapped,area_error,length_error,mean_tension,reduced_area",
            )?,
            shapes: open("shapes.csv", "vesicle,step,t,node,x,y")?,
            gaps: open("gaps.csv", "step,t,a,b,gap")?,
        })
    }

    /// One output step: a row per vesicle, its nodes, and every pair's gap.
    fn write(&mut self, s: &SuspensionSample) -> std::io::Result<()> {
        let opt = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
        for (k, m) in s.members.iter().enumerate() {
            writeln!(
                self.trajectory,
                "{k},{},{},{},{},{},{},{},{},{},{},{},{}",
                m.step,
                m.t,
                m.cx,
                m.cy,
                opt(m.dispersion),
                opt(m.theta),
                opt(m.theta_unwrapped),
                opt(m.alpha_unwrapped),
                m.area_error,
                m.length_error,
                m.mean_tension,
                m.reduced_area
            )?;
            let (x, y) = &s.shapes[k];
            for (j, (xj, yj)) in x.iter().zip(y).enumerate() {
                writeln!(self.shapes, "{k},{},{},{j},{xj},{yj}", m.step, m.t)?;
            }
        }
        let (step, t) = (s.members[0].step, s.members[0].t);
        for &(a, b, g) in &s.gaps {
            writeln!(self.gaps, "{step},{t},{a},{b},{g}")?;
        }
        Ok(())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.trajectory.flush()?;
        self.shapes.flush()?;
        self.gaps.flush()
    }
}
