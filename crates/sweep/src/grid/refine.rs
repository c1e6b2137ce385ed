//! Refinement of a regime boundary (part of the sweep spec, `"refine"`): after the grid,
//! wherever two neighbours along a refined axis (same value of the other axis, same start)
//! carry different decided values of a named label, the point halfway between them is added —
//! the geometric mean, both axes being logarithmic — and this repeats for `levels` rounds. Each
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

/// The axes refined along: one (`"viscosity_ratio"`) or a list (`["capillary",
/// "viscosity_ratio"]`); one axis is written back as a name, so older `spec.json` files read
/// and write unchanged.
#[derive(Clone, Debug, PartialEq)]
pub struct RefineAxes(pub Vec<RefineAxis>);

impl Serialize for RefineAxes {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.0.as_slice() {
            [one] => one.serialize(s),
            many => many.serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for RefineAxes {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum OneOrMany {
            One(RefineAxis),
            Many(Vec<RefineAxis>),
        }
        match OneOrMany::deserialize(d).map_err(|_| {
            serde::de::Error::custom("must be \"capillary\", \"viscosity_ratio\" or a list of them")
        })? {
            OneOrMany::One(a) => Ok(Self(vec![a])),
            OneOrMany::Many(v) => Ok(Self(v)),
        }
    }
}

impl RefineAxes {
    /// The axes' names joined by " and ", for messages.
    pub fn names(&self) -> String {
        self.0
            .iter()
            .map(|a| a.name())
            .collect::<Vec<_>>()
            .join(" and ")
    }
}

/// `"refine": {"axis": ["capillary", "viscosity_ratio"], "levels": 3, "labels": ["migration",
/// "dynamics"]}` (`"axes"` is accepted for `"axis"`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Refine {
    /// The axes refined along.
    #[serde(alias = "axes")]
    pub axis: RefineAxes,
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
        match self.axis.0.as_slice() {
            [] => Err(bad(
                "axis",
                "is empty; name \"capillary\", \"viscosity_ratio\" or both".into(),
            )),
            [a, b] if a == b => Err(bad("axis", "names one axis twice".into())),
            [_] | [_, _] => Ok(()),
            _ => Err(bad("axis", "names more than the two axes".into())),
        }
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
    for (axis, line) in refine
        .axis
        .0
        .iter()
        .flat_map(|&axis| lines(points, axis).into_iter().map(move |l| (axis, l)))
    {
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
            let mid = (axis.value(a) * axis.value(b)).sqrt();
            let at_mid = |q: &Point| (axis.value(q) / mid - 1.0).abs() < 1e-9;
            if line.iter().any(|q| at_mid(q)) || new[added..].iter().any(at_mid) {
                continue;
            }
            let mut scene = a.scene.clone();
            match axis {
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
                grid_point(scene)
            })
            .collect()
    }

    fn grid_point(scene: vesphase_solver::Scene) -> Point {
        Point {
            key: scene_key(&scene),
            scene,
            start_index: 0,
            round: 0,
        }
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
            axis: RefineAxes(vec![RefineAxis::ViscosityRatio]),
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
            axis: RefineAxes(vec![RefineAxis::ViscosityRatio]),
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

    /// A (Ca, λ) grid of shear points.
    fn plane(cas: &[f64], lambdas: &[f64]) -> Vec<Point> {
        let line = grid(lambdas);
        cas.iter()
            .flat_map(|&ca| {
                line.iter().map(move |p| {
                    let mut scene = p.scene.clone();
                    scene.capillary = Some(ca);
                    grid_point(scene)
                })
            })
            .collect()
    }

    #[test]
    fn refinement_along_capillary_and_both_axes_halves_each_bracket_along_its_own_axis() {
        // Tumbling above the line λ = 3 Ca (a boundary crossing both axes).
        let of = |p: &Point| {
            Some(Outcome {
                migration: "undetermined".into(),
                dynamics: if p.scene.viscosity_ratio > 3.0 * p.scene.capillary_or_zero() {
                    "tumbling".into()
                } else {
                    "tank_treading".into()
                },
                failed: false,
            })
        };
        let both = Refine {
            axis: RefineAxes(vec![RefineAxis::Capillary, RefineAxis::ViscosityRatio]),
            levels: 3,
            labels: vec![Label::Dynamics],
        };
        let mut points = plane(&[1.0, 4.0], &[1.0, 16.0]);
        for round in 1..=3 {
            points.extend(next_round(&both, &points, &of, round).unwrap());
        }
        // Every bracket along either axis holds the line λ = 3 Ca; those along λ on the grid's
        // lines (Ca = 1, critical 3; Ca = 4, critical 12) are 16^(1/8) wide.
        let along = |axis| super::super::boundary::brackets(&points, axis, &[Label::Dynamics], &of);
        let by_lambda = along(RefineAxis::ViscosityRatio);
        for br in &by_lambda {
            let critical = 3.0 * br.fixed_value;
            assert!(br.low.0 < critical && critical <= br.high.0, "{br:?}");
            if br.fixed_value == 1.0 || br.fixed_value == 4.0 {
                assert!(
                    (br.high.0 / br.low.0 - 16f64.powf(0.125)).abs() < 1e-12,
                    "{br:?}"
                );
            }
        }
        assert_eq!(
            by_lambda
                .iter()
                .filter(|b| b.fixed_value == 1.0 || b.fixed_value == 4.0)
                .count(),
            2
        );
        // The round-1 points at λ = 4 (midpoint of [1, 16] on both lines) make a line along
        // Ca whose change (tumbling at Ca = 1, not at 4) is refined towards Ca = 4/3.
        let by_ca = along(RefineAxis::Capillary);
        assert!(!by_ca.is_empty());
        for br in &by_ca {
            let critical = br.fixed_value / 3.0;
            assert!(br.low.0 < critical && critical <= br.high.0, "{br:?}");
            assert_eq!(br.low.1, "tumbling", "{br:?}");
        }
        // Along Ca alone: the change at λ = 8 between Ca = 1 (tumbling: 8 > 3) and Ca = 4 (not:
        // 8 ≤ 12) is halved towards Ca = 8/3; nothing is added along λ.
        let along_ca = Refine {
            axis: RefineAxes(vec![RefineAxis::Capillary]),
            levels: 4,
            labels: vec![Label::Dynamics],
        };
        let mut points = plane(&[1.0, 4.0], &[8.0]);
        for round in 1..=4 {
            let new = next_round(&along_ca, &points, &of, round).unwrap();
            assert_eq!(new.len(), 1, "one bracket along Ca, one point a round");
            assert_eq!(new[0].scene.viscosity_ratio, 8.0);
            points.extend(new);
        }
        let b = super::super::boundary::brackets(
            &points,
            RefineAxis::Capillary,
            &[Label::Dynamics],
            &of,
        );
        assert_eq!(b.len(), 1, "{b:?}");
        let (lo, hi) = (b[0].low.0, b[0].high.0);
        assert!(lo < 8.0 / 3.0 && 8.0 / 3.0 <= hi, "[{lo}, {hi}]");
        assert!(
            (hi / lo - 4f64.powf(1.0 / 16.0)).abs() < 1e-12,
            "[{lo}, {hi}]"
        );
        assert_eq!(
            (b[0].low.1.as_str(), b[0].high.1.as_str()),
            ("tumbling", "tank_treading")
        );
    }

    #[test]
    fn the_axis_field_reads_a_name_or_a_list_and_writes_one_name_back_as_a_name() {
        let one: Refine = serde_json::from_str(
            r#"{"axis": "viscosity_ratio", "levels": 2, "labels": ["dynamics"]}"#,
        )
        .unwrap();
        assert_eq!(one.axis.0, [RefineAxis::ViscosityRatio]);
        assert!(
            serde_json::to_string(&one)
                .unwrap()
                .contains(r#""axis":"viscosity_ratio""#)
        );
        let two: Refine = serde_json::from_str(
            r#"{"axes": ["capillary", "viscosity_ratio"], "levels": 2, "labels": ["dynamics"]}"#,
        )
        .unwrap();
        assert_eq!(
            two.axis.0,
            [RefineAxis::Capillary, RefineAxis::ViscosityRatio]
        );
        let twice = Refine {
            axis: RefineAxes(vec![RefineAxis::Capillary, RefineAxis::Capillary]),
            ..two.clone()
        };
        assert_eq!(twice.validate().unwrap_err().field, "refine.axis");
        assert!(
            serde_json::from_str::<Refine>(
                r#"{"axis": "ca", "levels": 2, "labels": ["dynamics"]}"#
            )
            .is_err()
        );
    }
}
