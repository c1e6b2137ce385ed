//! Escalation instead of failure: a point whose run fails at its N (the adaptive step's stall
//! guard, an area or length error past its bound, a blow-up: at the resolutions of a sweep
//! these are under-resolution until shown otherwise) is rerun from its start at the next N of
//! the spec's ladder (`"escalation"`, default 64 then 96 above the base N), and recorded with
//! the N it finished at (`points` in `summary.csv`). `failed` is left for a run that fails at
//! the top of the ladder.
//!
//! On disk the point's folder always holds its current attempt; each failed attempt is moved,
//! verified, into `escalated/n<N>/` first (summary last, so a crash mid-move leaves either the
//! failed attempt in place or the folder to be judged damaged and rerun). Which attempt is
//! current follows from those folders alone, so a resumed sweep, another process or
//! `vesphase status` all find the same one, and the result is the same whatever the schedule.

use crate::run::PointStatus;
use crate::run::stored::{self, Stored};
use std::path::{Path, PathBuf};
use vesphase_solver::Scene;

pub use crate::spec::DEFAULT_LADDER;

/// The node counts a point is tried at: its scene's N, then the ladder's larger ones.
pub fn attempts(scene: &Scene, ladder: &[usize]) -> Vec<usize> {
    let n0 = scene.resolution.points;
    let mut v = vec![n0];
    v.extend(ladder.iter().copied().filter(|&n| n > n0));
    v
}

/// The scene of an attempt at `n` nodes.
pub fn at(scene: &Scene, n: usize) -> Scene {
    let mut s = scene.clone();
    s.resolution.points = n;
    s
}

fn attempt_dir(dir: &Path, n: usize) -> PathBuf {
    dir.join("escalated").join(format!("n{n}"))
}

/// Whether `escalated/n<N>/` holds a failed attempt at `n` (its summary says so).
fn failed_at(dir: &Path, n: usize) -> bool {
    std::fs::read_to_string(attempt_dir(dir, n).join("summary.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<crate::run::PointSummary>(&t).ok())
        .is_some_and(|s| s.status == PointStatus::Failed && s.scene.resolution.points == n)
}

/// The current attempt of the point in `dir`: its N, its scene, and what its files hold.
pub struct Current {
    /// Node count of the attempt.
    pub points: usize,
    /// The scene run at it.
    pub scene: Scene,
    /// The judgement of the folder's files for that scene.
    pub stored: Stored,
    /// Whether a larger N remains on the ladder after this one.
    pub can_escalate: bool,
    /// The extension a finished, undecided attempt is due (set by `folder::standing`).
    pub extend: Option<crate::run::Extension>,
}

/// The attempt that stands for the point: the first N of [`attempts`] without a failed run
/// set aside in `escalated/`.
pub fn current(dir: &Path, scene: &Scene, ladder: &[usize]) -> Current {
    let ns = attempts(scene, ladder);
    let k = ns
        .iter()
        .take(ns.len() - 1)
        .take_while(|&&n| failed_at(dir, n))
        .count();
    let s = at(scene, ns[k]);
    Current {
        points: ns[k],
        stored: stored::inspect(dir, &s),
        scene: s,
        can_escalate: k + 1 < ns.len(),
        extend: None,
    }
}

/// Moves the current (failed, verified) attempt of `dir` at `n` nodes into
/// `escalated/n<n>/`, so the next attempt starts afresh in `dir`.
pub fn set_aside_failed(dir: &Path, n: usize) -> std::io::Result<PathBuf> {
    let to = attempt_dir(dir, n);
    if to.exists() {
        // A move cut short by a crash: its summary never arrived, so nothing there counts.
        std::fs::remove_dir_all(&to)?;
    }
    std::fs::create_dir_all(&to)?;
    for f in [
        "trajectory.csv",
        "shapes.csv",
        "checkpoint.json",
        "summary.json",
    ] {
        let from = dir.join(f);
        if from.exists() {
            std::fs::rename(&from, to.join(f))?;
        }
    }
    Ok(to)
}
