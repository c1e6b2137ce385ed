//! The sweep file's `"refine"` section: which map axes a regime boundary is refined along,
//! for which labels, and for how many rounds. What refinement does with it is
//! [`crate::policy::refine`].

use super::fields;
use super::point::{Point, fnv1a};
use serde::{Deserialize, Serialize};
use vesphase_classify::{Dynamics, Migration};
use vesphase_solver::SceneError;

/// An axis refined along, by its path in the scene (`viscosity_ratio`, `capillary`, or a
/// map axis such as `vesicle.reduced_area`).
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(transparent)]
pub struct RefineAxis(pub String);

impl RefineAxis {
    /// Ca.
    pub fn capillary() -> Self {
        Self(fields::CAPILLARY.into())
    }
    /// λ.
    pub fn viscosity_ratio() -> Self {
        Self(fields::VISCOSITY_RATIO.into())
    }
    /// The path (as in the spec and `boundary.csv`).
    pub fn name(&self) -> &str {
        &self.0
    }
    /// This axis's value of a point (NaN where its scene has no such field).
    pub fn value(&self, p: &Point) -> f64 {
        fields::field_value(&p.scene, &self.0).unwrap_or(f64::NAN)
    }
    /// What identifies `p`'s line along this axis: a 64-bit hash of its scene with this field
    /// blanked, and its start. Two points are neighbours along the axis exactly when they
    /// differ in nothing else. Cost: one serialisation of the scene.
    pub fn line_of(&self, p: &Point) -> (u64, usize) {
        let text = fields::without_field(&p.scene, &self.0);
        (fnv1a(text.as_bytes()), p.start_index)
    }
}

/// A label a boundary is drawn for. Ordered by name, as the tables and figures list them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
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

    /// The label a name names.
    pub fn parse(name: &str) -> Option<Self> {
        [Label::Migration, Label::Dynamics]
            .into_iter()
            .find(|l| l.name() == name)
    }
}

impl Ord for Label {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.name().cmp(other.name())
    }
}

impl PartialOrd for Label {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl std::fmt::Display for Label {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A value of a label on either side of a boundary: decided (refinement's brackets never
/// end in `undetermined`), or `undetermined` where an older `boundary.csv` says so.
/// Ordered by name, as the tables and figures list them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Decided {
    /// A migration label.
    Migration(Migration),
    /// A dynamics label.
    Dynamics(Dynamics),
}

impl Decided {
    /// Which label it is a value of.
    pub fn label(self) -> Label {
        match self {
            Decided::Migration(_) => Label::Migration,
            Decided::Dynamics(_) => Label::Dynamics,
        }
    }

    /// Its serialized name (`inward`, `tank_treading`, …).
    pub fn name(self) -> &'static str {
        match self {
            Decided::Migration(m) => m.name(),
            Decided::Dynamics(d) => d.name(),
        }
    }

    /// The value of `label` a name names (`None` for a stranger). `undetermined` parses too:
    /// `boundary.csv` files written before brackets had two decided ends still draw.
    pub fn parse(label: Label, name: &str) -> Option<Self> {
        use Dynamics as D;
        use Migration as M;
        let v = match label {
            Label::Migration => [M::Inward, M::Outward, M::None, M::Undetermined]
                .into_iter()
                .find(|m| m.name() == name)
                .map(Decided::Migration),
            Label::Dynamics => [D::Tumbling, D::TankTreading, D::Undetermined]
                .into_iter()
                .find(|d| d.name() == name)
                .map(Decided::Dynamics),
        };
        v
    }
}

impl Ord for Decided {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.name().cmp(other.name())
    }
}

impl PartialOrd for Decided {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl std::fmt::Display for Decided {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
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
            serde::de::Error::custom(
                "must be a map axis (\"capillary\", \"viscosity_ratio\", a path) or a list of them",
            )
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
                "is empty; name one of the map's axes or both".into(),
            )),
            [a, b] if a == b => Err(bad("axis", "names one axis twice".into())),
            [_] | [_, _] => Ok(()),
            _ => Err(bad("axis", "names more than the two axes".into())),
        }
    }
}
