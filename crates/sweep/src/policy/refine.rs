//! Refinement of a regime boundary (part of the sweep spec, `"refine"`): after the grid,
//! wherever two neighbours along a refined axis (same value of the other axis, same start)
//! carry different decided values of a named label, the point halfway between them is added —
//! the geometric mean, the map's axes being logarithmic — and this repeats for `levels` rounds. Each
//! round halves the bracket in log: a factor r between neighbours becomes r^(1/2^levels).
//! `"axis"` names one axis or both (`["capillary", "viscosity_ratio"]`): a boundary that runs
//! along λ is located by brackets along Ca, one that runs along Ca by brackets along λ, and a
//! map refined both ways locates both. Points added along one axis on two neighbouring lines
//! can share their new value (the same grid bracket halved on both), and then make a line of
//! the other axis of their own, refined like any other.
//!
//! Added points are ordinary points (keyed by their scene, claimed, checkpointed, resumed).
//! A round is computed only from finished points of the rounds before it, and labels are
//! deterministic, so every process (a Slurm array's tasks, a resumed sweep) computes the same
//! points: a killed refining sweep resumes to the same set.
//!
//! A pair is a bracket only when both ends are finished, not failed, and decided in that label
//! (not `undetermined`): a change from or to "could not tell" is no regime boundary. Points
//! between two decided neighbours that are not decided themselves (a run that failed at the top
//! of its escalation ladder) are stepped over: the change still lies between the decided ends,
//! and `boundary.csv` counts what it stepped over. Such a bracket's midpoint is often the
//! undecided point itself; it is not added again (a point is new only if no point of its line
//! sits within a relative 10⁻⁹ of it), so a failed point ends the refinement of its bracket.

use crate::run::PointStatus;
use crate::spec::fields;
pub use crate::spec::refine::{Decided, Label, MAX_LEVELS, Refine, RefineAxes, RefineAxis};
use crate::spec::{AxisRounding, Point, scene_key};
use std::collections::{HashMap, HashSet};
use vesphase_classify::{Dynamics, Migration};

/// What refinement needs of a finished point: its labels, and whether it failed.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// `migration` of its summary.
    pub migration: Migration,
    /// `dynamics` of its summary.
    pub dynamics: Dynamics,
    /// Whether its run failed (at the top of the escalation ladder).
    pub failed: bool,
}

impl Outcome {
    /// The outcome a finished run's summary records.
    pub fn of(s: &crate::run::PointSummary) -> Self {
        Self {
            migration: s.migration,
            dynamics: s.dynamics,
            failed: s.status == PointStatus::Failed,
        }
    }

    /// The decided value of `label`, if any.
    pub fn decided(&self, label: Label) -> Option<Decided> {
        if self.failed {
            return None;
        }
        match label {
            Label::Migration => self
                .migration
                .is_decided()
                .then_some(Decided::Migration(self.migration)),
            Label::Dynamics => self
                .dynamics
                .is_decided()
                .then_some(Decided::Dynamics(self.dynamics)),
        }
    }
}

/// Neighbours along `axis`: the points grouped by everything but their value of the axis
/// (the other axes' values, facets included, and the start), each group sorted along the
/// axis. Groups in order of first appearance. Cost O(points) scene serialisations, a hash
/// look-up each, and a sort of each line.
pub fn lines<'a>(points: &'a [Point], axis: &RefineAxis) -> Vec<Vec<&'a Point>> {
    let mut index: HashMap<(u64, usize), usize> = HashMap::new();
    let mut groups: Vec<Vec<(f64, &Point)>> = Vec::new();
    for p in points {
        let g = *index.entry(axis.line_of(p)).or_insert_with(|| {
            groups.push(Vec::new());
            groups.len() - 1
        });
        groups[g].push((axis.value(p), p));
    }
    groups
        .into_iter()
        .map(|mut v| {
            // Stable, as before: equal values keep their order of appearance.
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
            v.into_iter().map(|(_, p)| p).collect()
        })
        .collect()
}

/// The brackets of one line in one label: `values[k]` is the decided value of the line's k-th
/// point (`None`: undecided, failed or unfinished). Returns (i, j, stepped over) for each pair of
/// consecutive decided points i < j whose values differ, with the count of undecided points
/// between them. Cost O(len).
pub fn changes<T: PartialEq + Copy>(values: &[Option<T>]) -> Vec<(usize, usize, usize)> {
    let mut out = Vec::new();
    let mut last: Option<(usize, T)> = None;
    for (j, v) in values.iter().enumerate() {
        let Some(v) = *v else { continue };
        if let Some((i, u)) = last {
            if u != v {
                out.push((i, j, j - i - 1));
            }
        }
        last = Some((j, v));
    }
    out
}

/// The points round `round` adds to `points`, given each point's outcome (`None`: not
/// finished). `None` when some point is not finished yet (the round cannot be computed);
/// an empty list when no bracket is left to halve. New points are in line order, each at the
/// geometric mean of its bracket (rounded as the sweep's axis values are: `rounding`),
/// deduplicated against `points` and each other by key.
pub fn next_round(
    refine: &Refine,
    points: &[Point],
    outcome: &dyn Fn(&Point) -> Option<Outcome>,
    round: usize,
    rounding: AxisRounding,
) -> Option<Vec<Point>> {
    let outcomes: HashMap<&str, Outcome> = points
        .iter()
        .map(|p| Some((p.key.as_str(), outcome(p)?)))
        .collect::<Option<_>>()?;
    let of = |p: &Point| &outcomes[p.key.as_str()];
    let mut keys: HashSet<String> = points.iter().map(|p| p.key.clone()).collect();
    let mut new: Vec<Point> = Vec::new();
    for (axis, line) in refine
        .axis
        .0
        .iter()
        .flat_map(|axis| lines(points, axis).into_iter().map(move |l| (axis, l)))
    {
        // The points this line adds start here in `new`.
        let added = new.len();
        // Every label's brackets, sorted by their ends: where no point is stepped over, the
        // order of the adjacent pairs along the line.
        let mut pairs: Vec<(usize, usize)> = refine
            .labels
            .iter()
            .flat_map(|&l| {
                let values: Vec<Option<Decided>> = line.iter().map(|p| of(p).decided(l)).collect();
                changes(&values).into_iter().map(|(i, j, _)| (i, j))
            })
            .collect();
        pairs.sort_unstable();
        pairs.dedup();
        for (i, j) in pairs {
            let (a, b) = (line[i], line[j]);
            let mid = rounding.apply((axis.value(a) * axis.value(b)).sqrt());
            let at_mid = |q: &Point| (axis.value(q) / mid - 1.0).abs() < 1e-9;
            if line.iter().any(|q| at_mid(q)) || new[added..].iter().any(at_mid) {
                continue;
            }
            // Between two valid values, so in range (every range of a scene field is an
            // interval); but a crowd's area fraction may be unreachable by its seed's draws
            // where both ends were reached: such a bracket is left as it is.
            let Some(scene) = fields::with_field(&a.scene, axis.name(), mid, axis.name())
                .ok()
                .filter(|s| s.validate().is_ok())
            else {
                continue;
            };
            let key = scene_key(&scene);
            if !keys.insert(key.clone()) {
                continue;
            }
            new.push(Point {
                key,
                scene,
                start_index: a.start_index,
                round,
            });
        }
    }
    Some(new)
}

#[cfg(test)]
mod tests;
