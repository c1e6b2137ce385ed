//! A sweep's results folder `<results>/<name>/`: where each point lives (`points/<key>/`),
//! the sweep file it was made from, and where each point stands (finished, failed with a
//! finer N left on the escalation ladder, due an extension) — which also decides the
//! refinement rounds, as they are computed from settled points only. [`Ledger`] remembers
//! the settled points a process has verified.

pub mod ledger;

pub use ledger::Ledger;

use crate::error::SweepError;
use crate::policy::{escalate, extend, refine};
use crate::run::PointStatus;
use crate::run::stored;
use crate::spec::{Point, SweepSpec};
use std::path::{Path, PathBuf};

/// Reads and checks a sweep file: every error names the file and the field.
pub fn load_spec(path: &Path) -> Result<(SweepSpec, Vec<Point>), SweepError> {
    let text = std::fs::read_to_string(path).map_err(|source| SweepError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    SweepSpec::from_json(&text).map_err(|source| SweepError::Spec {
        path: path.to_path_buf(),
        source,
    })
}

/// Reads a results folder's stored `spec.json` as the folder means it
/// ([`SweepSpec::as_stored`]: a file that names no rounding was made with unrounded log
/// values), and expands its grid; errors as [`load_spec`].
pub fn load_stored(path: &Path) -> Result<(SweepSpec, Vec<Point>), SweepError> {
    let (spec, _) = load_spec(path)?;
    let spec = spec.as_stored();
    let grid = spec.points().map_err(|source| SweepError::Spec {
        path: path.to_path_buf(),
        source,
    })?;
    Ok((spec, grid))
}

/// `points/<key>/` of a point.
pub fn point_dir(root: &Path, p: &Point) -> PathBuf {
    root.join("points").join(&p.key)
}

/// Where a point stands: its current attempt on the escalation ladder and what is stored.
/// A finished, undecided point is due its extension ([`extend::due`]).
pub fn standing(root: &Path, p: &Point, spec: &SweepSpec) -> escalate::Current {
    let dir = point_dir(root, p);
    let mut c = escalate::current(&dir, &p.scene, &spec.escalation);
    if let stored::Stored::Finished(s) = &c.stored {
        c.extend = extend::due(spec, &dir, s);
    }
    c
}

/// Whether nothing is left to run for a point: finished, not a failure with a larger N left
/// on the ladder, and not an undecided run due its extension.
pub fn is_settled(c: &escalate::Current) -> bool {
    match &c.stored {
        stored::Stored::Finished(s) => {
            !(s.status == PointStatus::Failed && c.can_escalate) && c.extend.is_none()
        }
        _ => false,
    }
}

/// The sweep's points: the grid, then every refinement round that can be computed from the
/// settled points before it (see [`refine::next_round`]). The same for every process and
/// every resume, since it depends only on stored, verified results: `ledger` must know every
/// settled point (a fresh [`Ledger::scan`], or one brought up to date by [`Ledger::learn`]).
/// Cost: O(points) look-ups per round.
pub fn all_points(spec: &SweepSpec, grid: &[Point], ledger: &Ledger) -> Vec<Point> {
    let mut points = grid.to_vec();
    if let Some(r) = &spec.refine {
        for round in 1..=r.levels {
            match refine::next_round(r, &points, &|p| ledger.outcome(p), round, spec.rounding()) {
                Some(new) if !new.is_empty() => points.extend(new),
                _ => break,
            }
        }
    }
    points
}

/// The sweep's points and the ledger of its settled ones, read from the folder: each round's
/// points are judged once, as that round is computed.
pub fn scan_points(spec: &SweepSpec, grid: &[Point], root: &Path) -> (Vec<Point>, Ledger) {
    let mut ledger = Ledger::scan(root, spec, grid);
    let mut known = grid.len();
    loop {
        let points = all_points(spec, grid, &ledger);
        if points.len() == known {
            return (points, ledger);
        }
        for p in &points[known..] {
            ledger.settle(root, spec, p);
        }
        known = points.len();
    }
}
