//! Refinement of a regime boundary (part of the sweep spec, `"refine"`): after the grid,
//! wherever two neighbours along `axis` (same value of the other axis, same start) carry
//! different decided values of a named label, the point halfway between them is added — the
//! geometric mean, both axes being logarithmic — and this repeats for `levels` rounds. Each
//! round halves the bracket in log: a factor r between neighbours becomes r^(1/2^levels).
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

use super::point::{Point, scene_key};
use serde::{Deserialize, Serialize};
use vesphase_solver::SceneError;

/// The axis refined along.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RefineAxis {
    /// Ca, at fixed λ.
    Capillary,
    /// λ, at fixed Ca.
    ViscosityRatio,
}

impl RefineAxis {
    /// The field name (as in the spec and `boundary.csv`).
    pub fn name(self) -> &'static str {
        match self {
            RefineAxis::Capillary => "capillary",
            RefineAxis::ViscosityRatio => "viscosity_ratio",
        }
    }
    /// The other axis.
    pub fn other(self) -> RefineAxis {
        match self {
            RefineAxis::Capillary => RefineAxis::ViscosityRatio,
            RefineAxis::ViscosityRatio => RefineAxis::Capillary,
        }
    }
    /// This axis's value of a point.
    pub fn value(self, p: &Point) -> f64 {
        match self {
            RefineAxis::Capillary => p.scene.capillary_or_zero(),
            RefineAxis::ViscosityRatio => p.scene.viscosity_ratio,
        }
    }
}

/// A label a boundary is drawn for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Label {
    /// Inward / outward / none.
    Migration,
    /// Tumbling / tank-treading.
    Dynamics,
}

impl Label {
    /// The label's name (a `summary.csv` column).
    pub fn name(self) -> &'static str {
        match self {
            Label::Migration => "migration",
            Label::Dynamics => "dynamics",
        }
    }
}

/// `"refine": {"axis": "viscosity_ratio", "levels": 3, "labels": ["migration", "dynamics"]}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Refine {
    /// The axis refined along.
    pub axis: RefineAxis,
    /// Rounds of halving, in [1, 8]: 8 rounds shrink a factor-2 bracket to 0.3 %.
    pub levels: usize,
    /// The labels whose changes are refined.
    pub labels: Vec<Label>,
}

/// Most refinement rounds.
pub const MAX_LEVELS: usize = 8;

impl Refine {
    /// Checks the ranges; errors name the field.
    pub fn validate(&self) -> Result<(), SceneError> {
        let bad = |field: &str, message: String| SceneError {
            field: format!("refine.{field}"),
            message,
        };
        if !(1..=MAX_LEVELS).contains(&self.levels) {
            return Err(bad(
                "levels",
                format!("must be in [1, {MAX_LEVELS}], got {}", self.levels),
            ));
        }
        if self.labels.is_empty() {
            return Err(bad(
                "labels",
                "is empty; name \"migration\", \"dynamics\" or both".into(),
            ));
        }
        if self.labels.len() == 2 && self.labels[0] == self.labels[1] {
            return Err(bad("labels", "names one label twice".into()));
        }
        Ok(())
    }
}

/// What refinement needs of a finished point: its labels, and whether it failed.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// `migration` of its summary.
    pub migration: String,
    /// `dynamics` of its summary.
    pub dynamics: String,
    /// Whether its run failed (at the top of the escalation ladder).
    pub failed: bool,
}

impl Outcome {
    /// The outcome a finished run's summary records.
    pub fn of(s: &crate::run::PointSummary) -> Self {
        Self {
            migration: s.migration.clone(),
            dynamics: s.dynamics.clone(),
            failed: s.status == "failed",
        }
    }

    /// The decided value of `label`, if any.
    pub fn decided(&self, label: Label) -> Option<&str> {
        if self.failed {
            return None;
        }
        let v = match label {
            Label::Migration => &self.migration,
            Label::Dynamics => &self.dynamics,
        };
        (v != "undetermined").then_some(v.as_str())
    }
}

/// Neighbours along `axis`: the points grouped by (other axis's value, start), each group
/// sorted along the axis. Groups in order of first appearance.
pub fn lines<'a>(points: &'a [Point], axis: RefineAxis) -> Vec<Vec<&'a Point>> {
    let mut groups: Vec<((u64, usize), Vec<&Point>)> = Vec::new();
    for p in points {
        let id = (axis.other().value(p).to_bits(), p.start_index);
        match groups.iter_mut().find(|(g, _)| *g == id) {
            Some((_, v)) => v.push(p),
            None => groups.push((id, vec![p])),
        }
    }
    groups
        .into_iter()
        .map(|(_, mut v)| {
            v.sort_by(|a, b| axis.value(a).total_cmp(&axis.value(b)));
            v
        })
        .collect()
}

/// The brackets of one line in one label: `values[k]` is the decided value of the line's k-th
/// point (`None`: undecided, failed or unfinished). Returns (i, j, stepped over) for each pair of
/// consecutive decided points i < j whose values differ, with the count of undecided points
/// between them. Cost O(len).
pub fn changes(values: &[Option<&str>]) -> Vec<(usize, usize, usize)> {
    let mut out = Vec::new();
    let mut last: Option<(usize, &str)> = None;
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
/// geometric mean of its bracket, deduplicated against `points` and each other by key.
pub fn next_round(
    refine: &Refine,
    points: &[Point],
    outcome: &dyn Fn(&Point) -> Option<Outcome>,
    round: usize,
) -> Option<Vec<Point>> {
    let outcomes: Vec<Outcome> = points.iter().map(outcome).collect::<Option<_>>()?;
    let of = |p: &Point| {
        let i = points
            .iter()
            .position(|q| q.key == p.key)
            .expect("a listed point");
        &outcomes[i]
    };
    let mut new: Vec<Point> = Vec::new();
    for line in lines(points, refine.axis) {
        // The points this line adds start here in `new`.
        let added = new.len();
        // Every label's brackets, sorted by their ends: where no point is stepped over, the
        // order of the adjacent pairs along the line.
        let mut pairs: Vec<(usize, usize)> = refine
            .labels
            .iter()
            .flat_map(|&l| {
                let values: Vec<Option<&str>> = line.iter().map(|p| of(p).decided(l)).collect();
                changes(&values).into_iter().map(|(i, j, _)| (i, j))
            })
            .collect();
        pairs.sort_unstable();
        pairs.dedup();
        for (i, j) in pairs {
            let (a, b) = (line[i], line[j]);
            let mid = (refine.axis.value(a) * refine.axis.value(b)).sqrt();
            let at_mid = |q: &Point| (refine.axis.value(q) / mid - 1.0).abs() < 1e-9;
            if line.iter().any(|q| at_mid(q)) || new[added..].iter().any(at_mid) {
                continue;
            }
            let mut scene = a.scene.clone();
            match refine.axis {
                RefineAxis::Capillary => scene.capillary = Some(mid),
                RefineAxis::ViscosityRatio => scene.viscosity_ratio = mid,
            }
            let key = scene_key(&scene);
            if points.iter().chain(&new).any(|q| q.key == key) {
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
mod tests {
    use super::*;

    fn grid(lambdas: &[f64]) -> Vec<Point> {
        let base = vesphase_solver::Scene::from_json(
            r#"{"flow": {"kind": "shear"}, "capillary": 2, "vesicle": {"reduced_area": 0.6, "center": [0, 0]}, "duration": 1}"#,
        )
        .unwrap();
        lambdas
            .iter()
            .map(|&l| {
                let mut scene = base.clone();
                scene.viscosity_ratio = l;
                Point {
                    key: scene_key(&scene),
                    scene,
                    start_index: 0,
                    round: 0,
                }
            })
            .collect()
    }

    /// Tank-treading below `critical`, tumbling above.
    fn outcome(critical: f64) -> impl Fn(&Point) -> Option<Outcome> {
        move |p: &Point| {
            Some(Outcome {
                migration: "undetermined".into(),
                dynamics: if p.scene.viscosity_ratio < critical {
                    "tank_treading".into()
                } else {
                    "tumbling".into()
                },
                failed: false,
            })
        }
    }

    #[test]
    fn rounds_halve_the_bracket_in_log_around_the_transition() {
        let refine = Refine {
            axis: RefineAxis::ViscosityRatio,
            levels: 4,
            labels: vec![Label::Dynamics],
        };
        let mut points = grid(&[2.0, 3.0, 4.0, 5.0]);
        let critical = 3.3;
        for round in 1..=4 {
            let new = next_round(&refine, &points, &outcome(critical), round).unwrap();
            assert_eq!(new.len(), 1, "one bracket, one new point a round");
            points.extend(new);
        }
        let line = &lines(&points, RefineAxis::ViscosityRatio)[0];
        let below = line
            .iter()
            .map(|p| p.scene.viscosity_ratio)
            .filter(|&l| l < critical);
        let above = line
            .iter()
            .map(|p| p.scene.viscosity_ratio)
            .filter(|&l| l >= critical);
        let (lo, hi) = (
            below.fold(0.0, f64::max),
            above.fold(f64::INFINITY, f64::min),
        );
        // (4/3)^(1/16) = 1.0181: the bracket is 1.8 % wide after four rounds.
        assert!(
            (hi / lo - (4.0f64 / 3.0).powf(1.0 / 16.0)).abs() < 1e-12,
            "{lo} {hi}"
        );
        assert!(lo < critical && critical <= hi);
        // Not computable while a point is unfinished; nothing to add without a change.
        assert!(next_round(&refine, &points, &|_| None, 5).is_none());
        let flat = grid(&[2.0, 3.0]);
        assert!(
            next_round(&refine, &flat, &outcome(10.0), 1)
                .unwrap()
                .is_empty()
        );
        // An undetermined or failed end is no bracket.
        let undecided = |p: &Point| {
            Some(Outcome {
                migration: "undetermined".into(),
                dynamics: if p.scene.viscosity_ratio < 2.5 {
                    "undetermined".into()
                } else {
                    "tumbling".into()
                },
                failed: false,
            })
        };
        assert!(
            next_round(&refine, &flat, &undecided, 1)
                .unwrap()
                .is_empty()
        );
    }

    #[test]
    fn changes_step_over_undecided_points() {
        let (tt, tu) = (Some("tank_treading"), Some("tumbling"));
        assert_eq!(changes(&[tt, tt, tu]), vec![(1, 2, 0)]);
        assert_eq!(changes(&[tt, None, None, tu, tu]), vec![(0, 3, 2)]);
        assert_eq!(changes(&[None, tt, None, tt]), vec![]);
        assert_eq!(changes(&[tu, tt, None, tu]), vec![(0, 1, 0), (1, 3, 1)]);
    }

    #[test]
    fn a_failed_point_inside_a_bracket_is_stepped_over_not_rerun() {
        let refine = Refine {
            axis: RefineAxis::ViscosityRatio,
            levels: 3,
            labels: vec![Label::Dynamics],
        };
        // Tank-treading below 5, tumbling above; the point at `failed` failed.
        let with_failure = |failed: f64| {
            move |p: &Point| {
                let mut o = outcome(5.0)(p)?;
                o.failed = p.scene.viscosity_ratio == failed;
                Some(o)
            }
        };
        // The failed point is the bracket's geometric midpoint (√(2·8) = 4): nothing to add,
        // and boundary.csv keeps the bracket [2, 8] with one undecided point inside.
        let points = grid(&[2.0, 4.0, 8.0]);
        let of = with_failure(4.0);
        assert!(next_round(&refine, &points, &of, 1).unwrap().is_empty());
        let b = super::super::boundary::brackets(
            &points,
            RefineAxis::ViscosityRatio,
            &[Label::Dynamics],
            &of,
        );
        assert_eq!(b.len(), 1);
        assert_eq!(
            (b[0].low.0, b[0].high.0, b[0].undecided_between),
            (2.0, 8.0, 1)
        );
        assert_eq!(
            (b[0].low.1.as_str(), b[0].high.1.as_str()),
            ("tank_treading", "tumbling")
        );
        // Elsewhere in the bracket the midpoint is new, and is added.
        let points = grid(&[2.0, 3.0, 8.0]);
        let new = next_round(&refine, &points, &with_failure(3.0), 1).unwrap();
        assert_eq!(new.len(), 1);
        assert!((new[0].scene.viscosity_ratio - 4.0).abs() < 1e-12);
    }
}
