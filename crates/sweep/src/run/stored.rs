//! What a run directory holds, checked before it is trusted: a finished run (its
//! `summary.json` parses, is of this scene, and both output files still hold exactly the bytes
//! it records), a checkpoint to resume from (see [`super::checkpoint::inspect`]), nothing yet,
//! or damage — named by file, so the user is told what was found and the run is redone from its
//! start rather than padded, skipped or counted done. `vesphase sweep` and `vesphase status`
//! both judge a point by [`inspect`].

use super::PointStatus;
use super::checkpoint::{self, Damage};
use super::summary::PointSummary;
use std::path::{Path, PathBuf};
use vesphase_solver::Scene;

/// The state of a run directory's files.
#[derive(Debug)]
pub enum Stored {
    /// Finished (completed, stopped early, or failed) and verified.
    Finished(Box<PointSummary>),
    /// Not finished; a verified checkpoint at this step.
    Resumable(u64),
    /// Not finished, nothing to resume from.
    Empty,
    /// Files that cannot be trusted; the run must be redone from its start.
    Damaged(Damage),
}

impl Stored {
    /// Whether the point is finished.
    pub fn is_finished(&self) -> bool {
        matches!(self, Stored::Finished(_))
    }
}

/// Judges the run directory `dir` of `scene`. Reads the summary, the checkpoint and the bytes
/// they cover (one pass over the output files); writes nothing.
pub fn inspect(dir: &Path, scene: &Scene) -> Stored {
    let summary_path = dir.join("summary.json");
    let damaged = |file: PathBuf, problem: String| Stored::Damaged(Damage { file, problem });
    match std::fs::read_to_string(&summary_path) {
        Ok(text) => {
            let s: PointSummary = match serde_json::from_str(&text) {
                Ok(s) => s,
                Err(e) => return damaged(summary_path, format!("is not a valid summary: {e}")),
            };
            if s.scene != *scene {
                return damaged(
                    summary_path,
                    "is the summary of another scene than this point's".into(),
                );
            }
            let Some(outputs) = s.outputs else {
                return damaged(
                    summary_path,
                    "records no checksums of the output files (written by an older vesphase), so they cannot be verified".into(),
                );
            };
            for (name, d) in [
                ("trajectory.csv", outputs.trajectory),
                ("shapes.csv", outputs.shapes),
            ] {
                let f = dir.join(name);
                if let Err(problem) = d.verify(&f, true) {
                    return damaged(f, problem);
                }
            }
            if s.status == PointStatus::Interrupted {
                return damaged(
                    summary_path,
                    "records an interrupted run, which has no checkpoint to continue from".into(),
                );
            }
            Stored::Finished(Box::new(s))
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            match checkpoint::inspect(dir, scene) {
                Ok(Some(cp)) => Stored::Resumable(cp.state.step),
                Ok(None) => Stored::Empty,
                Err(d) => Stored::Damaged(d),
            }
        }
        Err(e) => damaged(summary_path, format!("cannot be read: {e}")),
    }
}

/// The run files of `dir`, in the order a run writes them.
const RUN_STATE_FILES: [&str; 4] = [
    "trajectory.csv",
    "shapes.csv",
    "checkpoint.json",
    "summary.json",
];

/// Moves a damaged run's files into `dir/damaged/<unix seconds>-<pid>/` (kept for the user to
/// look at, never deleted), so the run starts afresh; returns that folder.
pub fn set_aside(dir: &Path) -> std::io::Result<PathBuf> {
    let stamp = format!(
        "{}-{}",
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_secs())
            .unwrap_or(0),
        std::process::id()
    );
    let mut to = dir.join("damaged").join(&stamp);
    let mut k = 1;
    while to.exists() {
        to = dir.join("damaged").join(format!("{stamp}.{k}"));
        k += 1;
    }
    std::fs::create_dir_all(&to)?;
    for f in RUN_STATE_FILES {
        let from = dir.join(f);
        if from.exists() {
            std::fs::rename(&from, to.join(f))?;
        }
    }
    Ok(to)
}
