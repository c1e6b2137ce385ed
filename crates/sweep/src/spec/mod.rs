//! The sweep file (`sweeps/*.json`): a base scene and axes — Ca and λ, and any other scene
//! field named by its path (`"axes": {"vesicle.reduced_area": [0.6, 0.8]}`, see
//! [`fields`]) — optionally a list of starts. [`SweepSpec::points`] expands it into
//! scenes, each keyed by a hash of its full JSON (as signac keys its jobs by state point):
//! change any physics field and the key changes, so a stale result is never reused; a spec
//! that says the same with `"axes"` as an older one with top-level `capillary` and
//! `viscosity_ratio` makes the same scenes, so the same keys.

pub mod fields;
pub mod identity;
pub mod point;
pub mod range;
pub mod refine;

use fields::{Facet, MapAxes};
pub use identity::{AxisRounding, NOT_RESULT_FIELDS};
pub use point::{Point, scene_key};
pub use range::{Axis, AxisValues, Spacing};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use vesphase_solver::{Scene, SceneError};

/// A grid over Ca, λ and any further scene fields.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// Names the results folder `results/<name>/`: 1 to [`MAX_NAME_CHARS`] letters, digits, `-`
    /// and `_`.
    pub name: String,
    /// Every field of a point's scene except those the axes set.
    pub base: Scene,
    /// Capillary numbers (or give them in `axes`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub capillary: Option<Axis>,
    /// Viscosity contrasts (or give them in `axes`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viscosity_ratio: Option<Axis>,
    /// Axes over any numeric scene field, by path: `{"vesicle.reduced_area": [0.6, 0.8]}`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub axes: BTreeMap<String, Axis>,
    /// The two axes each map is drawn over (default Ca across, λ up); every other axis makes
    /// one map per value (a facet).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub map: Option<MapAxes>,
    /// Optional starts (centre and angle); default: the base scene's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub starts: Option<Vec<Start>>,
    /// Steps between checkpoints of a running point.
    #[serde(default = "default_checkpoint_every")]
    pub checkpoint_every: u64,
    /// Stop each point as soon as its labels are settled.
    #[serde(default = "default_true")]
    pub early_stop: bool,
    /// Seconds without a sign of life after which another process's claim on a point is
    /// abandoned and taken over (see `schedule::claims`); in [1, 86400].
    #[serde(default = "default_claim_timeout")]
    pub claim_timeout: f64,
    /// Whether `vesphase plot` (and a sweep's last step) draws every point's
    /// `points/<key>/trajectory.svg` for the page; `false` keeps a large sweep's folders to
    /// their results (the figure is 32 of a trivial point's 56 kB on disk). Decides no result.
    #[serde(default = "default_true", skip_serializing_if = "is_true")]
    pub point_figures: bool,
    /// How axis values are rounded ([`AxisRounding`]): twelve significant digits unless a
    /// results folder made before this field existed says otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axis_rounding: Option<AxisRounding>,
    /// Refinement of the regime boundary after the grid ([`crate::policy::refine`]); none by default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub refine: Option<refine::Refine>,
    /// Node counts a failed point is rerun at, in order, above its own N
    /// ([`crate::policy::escalate`]); `[]` turns escalation off.
    #[serde(default = "default_escalation")]
    pub escalation: Vec<usize>,
    /// A point undetermined at its scene's duration is continued from its last state up to
    /// this many times the duration ([`crate::policy::extend`]); in [1, 64], 1 turns it off.
    #[serde(default = "default_extend_up_to")]
    pub extend_up_to: f64,
}

/// `extend_up_to` by default: a continuation to four times the scene's duration.
pub const DEFAULT_UP_TO: f64 = 4.0;

/// Largest `extend_up_to`.
pub const MAX_UP_TO: f64 = 64.0;

/// The default escalation ladder above a point's own N.
pub const DEFAULT_LADDER: [usize; 2] = [64, 96];

/// Heartbeats older than this mark a claim from another host as abandoned (seconds), unless the
/// sweep's spec sets `claim_timeout`. A running point beats every tenth of the timeout
/// (`schedule::claims::beat_every`), so this is ten missed beats.
pub const STALE_AFTER: f64 = 300.0;

fn default_extend_up_to() -> f64 {
    DEFAULT_UP_TO
}

fn default_escalation() -> Vec<usize> {
    DEFAULT_LADDER.to_vec()
}

fn default_claim_timeout() -> f64 {
    STALE_AFTER
}

fn default_checkpoint_every() -> u64 {
    20_000
}
fn default_true() -> bool {
    true
}

fn is_true(b: &bool) -> bool {
    *b
}

/// Most values one axis may hold, and most points a grid may hold: a grid is run point by point
/// for minutes each, so anything larger is a mistake (a count of 10¹² would otherwise exhaust
/// memory before a message could say so).
pub const MAX_AXIS_VALUES: usize = 10_000;

/// Longest sweep name: it names the results folder, whose name (and the atomic writes' temporary
/// names inside it) must stay well within the 255 bytes a file name may have.
pub const MAX_NAME_CHARS: usize = 100;
/// See [`MAX_AXIS_VALUES`].
pub const MAX_GRID_POINTS: usize = 100_000;

/// A start position and angle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Start {
    /// Centre (R).
    pub center: [f64; 2],
    /// Long-axis angle, degrees.
    #[serde(default)]
    pub angle_deg: f64,
}

impl SweepSpec {
    /// Parses a sweep file and checks every point's scene, before anything runs.
    pub fn from_json(text: &str) -> Result<(Self, Vec<Point>), SceneError> {
        let spec: SweepSpec = crate::json::parse(text, "sweep")?;
        let points = spec.points()?;
        Ok((spec, points))
    }

    /// Expands the grid; errors name the field (`capillary`, `starts[1].center`, `base.…`).
    pub fn points(&self) -> Result<Vec<Point>, SceneError> {
        self.check_fields()?;
        let axes = self.axes_values()?;
        self.check_map_and_size(&axes)?;
        let starts = self.start_list()?;
        self.check_base(&axes)?;
        self.expand(&axes, &starts)
    }

    /// The spec's own fields (name, claim timeout, refine, extension, escalation, checkpoints)
    /// in their ranges.
    fn check_fields(&self) -> Result<(), SceneError> {
        if self.name.is_empty()
            || self.name.len() > MAX_NAME_CHARS
            || !self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
        {
            let got = if self.name.chars().count() > MAX_NAME_CHARS {
                format!("{} characters", self.name.chars().count())
            } else {
                format!("{:?}", self.name)
            };
            return Err(SceneError {
                field: "name".into(),
                message: format!(
                    "must be 1 to {MAX_NAME_CHARS} letters, digits, '-' or '_', got {got}"
                ),
            });
        }
        if !(1.0..=86_400.0).contains(&self.claim_timeout) {
            return Err(SceneError {
                field: "claim_timeout".into(),
                message: format!("must be in [1, 86400] seconds, got {}", self.claim_timeout),
            });
        }
        if let Some(r) = &self.refine {
            r.validate()?;
        }
        let up_to = MAX_UP_TO;
        if !(1.0..=up_to).contains(&self.extend_up_to) {
            return Err(SceneError {
                field: "extend_up_to".into(),
                message: format!(
                    "must be in [1, {up_to}] (times the scene's duration; 1 turns extension off), got {}",
                    self.extend_up_to
                ),
            });
        }
        if let Some(w) = self.escalation.windows(2).find(|w| w[1] <= w[0]) {
            return Err(SceneError {
                field: "escalation".into(),
                message: format!("node counts must increase, got {} then {}", w[0], w[1]),
            });
        }
        if let Some(&n) = self
            .escalation
            .iter()
            .find(|&&n| !(16..=vesphase_solver::scene::MAX_POINTS).contains(&n) || n % 2 != 0)
        {
            return Err(SceneError {
                field: "escalation".into(),
                message: format!(
                    "node counts must be even and in [16, {}], got {n}",
                    vesphase_solver::scene::MAX_POINTS
                ),
            });
        }
        if self.checkpoint_every == 0 {
            return Err(SceneError {
                field: "checkpoint_every".into(),
                message: "must be >= 1 (steps), got 0".into(),
            });
        }
        Ok(())
    }

    /// Refinement runs along a map axis, and the grid is not larger than [`MAX_GRID_POINTS`].
    fn check_map_and_size(&self, axes: &[AxisValues]) -> Result<(), SceneError> {
        let map = self.map_axes();
        if let Some(r) = &self.refine {
            if let Some(a) = r.axis.0.iter().find(|a| a.0 != map.x && a.0 != map.y) {
                return Err(SceneError {
                    field: "refine.axis".into(),
                    message: format!(
                        "{:?} is not an axis of the map (x = {}, y = {}); refinement runs along a map axis",
                        a.0, map.x, map.y
                    ),
                });
            }
            if let Some(a) = r.axis.0.iter().find(|a| fields::is_whole(&self.base, &a.0)) {
                return Err(SceneError {
                    field: "refine.axis".into(),
                    message: format!(
                        "{:?} is a whole number (a count or a seed); refinement adds the geometric mean of a bracket, so it runs along real-valued axes",
                        a.0
                    ),
                });
            }
        }
        let n_starts = self.starts.as_ref().map_or(1, |s| s.len().max(1));
        let total = axes
            .iter()
            .fold(n_starts, |n, a| n.saturating_mul(a.values.len()));
        if total > MAX_GRID_POINTS {
            let sizes: Vec<String> = axes
                .iter()
                .map(|a| format!("{} {}", a.values.len(), fields::symbol(&a.path)))
                .collect();
            return Err(SceneError {
                field: "sweep".into(),
                message: format!(
                    "{} × {n_starts} starts = {total} points; at most {MAX_GRID_POINTS} are allowed",
                    sizes.join(" × ")
                ),
            });
        }
        Ok(())
    }

    /// The starts: the listed ones, or the base scene's centre and angle.
    fn start_list(&self) -> Result<Vec<Start>, SceneError> {
        Ok(match &self.starts {
            None => vec![Start {
                center: self.base.vesicle.center,
                angle_deg: self.base.vesicle.angle_deg,
            }],
            Some(s) if s.is_empty() => {
                return Err(SceneError {
                    field: "starts".into(),
                    message: "is empty; omit it or give at least one start".into(),
                });
            }
            Some(s) => s.clone(),
        })
    }

    /// The base scene is valid with the first Ca of the axes (errors name `base.…`).
    fn check_base(&self, axes: &[AxisValues]) -> Result<(), SceneError> {
        let mut base = self.base.clone();
        if base.capillary.is_none() {
            base.capillary = axes
                .iter()
                .find(|a| a.path == fields::CAPILLARY)
                .map(|a| a.values[0]);
        }
        base.validate().map_err(|e| SceneError {
            field: format!("base.{}", e.field),
            message: e.message,
        })
    }

    /// Every point: facet axes outermost, then the map's x and y, then the starts — a spec
    /// without facets lists its points Ca-major. Each point's scene is validated; an error
    /// names the axis or start that made it.
    fn expand(&self, axes: &[AxisValues], starts: &[Start]) -> Result<Vec<Point>, SceneError> {
        let map = self.map_axes();
        let facets = self.facet_paths(axes);
        let order: Vec<&AxisValues> = facets
            .iter()
            .chain([&map.x, &map.y])
            .map(|p| {
                axes.iter()
                    .find(|a| &a.path == p)
                    .expect("checked in axes_values")
            })
            .collect();
        let mut index = vec![0usize; order.len()];
        let mut points = Vec::new();
        'grid: loop {
            let mut scene = self.base.clone();
            for (a, &i) in order.iter().zip(&index) {
                scene = fields::with_field(&scene, &a.path, a.values[i], &a.field)?;
            }
            for (i, start) in starts.iter().enumerate() {
                let mut scene = scene.clone();
                scene.vesicle.center = start.center;
                scene.vesicle.angle_deg = start.angle_deg;
                scene.validate().map_err(|e| {
                    let field = match axes.iter().find(|a| a.path == e.field) {
                        Some(a) => a.field.clone(),
                        None if e.field.starts_with("vesicle.") && self.starts.is_some() => {
                            format!("starts[{i}].{}", &e.field[8..])
                        }
                        None => format!("base.{}", e.field),
                    };
                    SceneError {
                        field,
                        message: e.message,
                    }
                })?;
                points.push(Point {
                    key: scene_key(&scene),
                    scene,
                    start_index: i,
                    round: 0,
                });
            }
            // The next index, last axis fastest.
            for k in (0..index.len()).rev() {
                index[k] += 1;
                if index[k] < order[k].values.len() {
                    continue 'grid;
                }
                index[k] = 0;
            }
            break;
        }
        Ok(points)
    }
}

impl SweepSpec {
    /// The map's two axes (default Ca across, λ up).
    pub fn map_axes(&self) -> MapAxes {
        self.map.clone().unwrap_or_default()
    }

    /// Every axis with its values: the top-level `capillary` and `viscosity_ratio` first, then
    /// `axes` in path order. Errors: an empty or bad axis, a path given twice or naming no
    /// numeric scene field, a map axis that is not an axis (each naming the field).
    pub fn axes_values(&self) -> Result<Vec<AxisValues>, SceneError> {
        let map = self.map_axes();
        let mut out: Vec<AxisValues> = Vec::new();
        let top = [
            (fields::CAPILLARY, &self.capillary),
            (fields::VISCOSITY_RATIO, &self.viscosity_ratio),
        ];
        let listed = top
            .iter()
            .filter_map(|(p, a)| a.as_ref().map(|a| (p.to_string(), p.to_string(), a)))
            .chain(
                self.axes
                    .iter()
                    .map(|(p, a)| (p.clone(), format!("axes.{p}"), a)),
            );
        for (path, field, axis) in listed {
            if out.iter().any(|a| a.path == path) {
                return Err(SceneError {
                    field,
                    message: format!(
                        "{path} is given both at the top level and in axes; give it once"
                    ),
                });
            }
            let on_log = path == fields::CAPILLARY
                || path == fields::VISCOSITY_RATIO
                || path == map.x
                || path == map.y;
            let values = axis.values(&field, on_log, self.rounding())?;
            // The path must name a numeric field of the scene: try the first value.
            let mut probe = self.base.clone();
            probe.capillary = probe.capillary.or(Some(1.0));
            fields::with_field(&probe, &path, values[0], &field)?;
            out.push(AxisValues {
                path,
                field,
                values,
            });
        }
        for (which, p) in [("x", &map.x), ("y", &map.y)] {
            if !out.iter().any(|a| &a.path == p) {
                return Err(SceneError {
                    field: format!("map.{which}"),
                    message: format!(
                        "{p:?} is not an axis of the sweep; its axes are {}",
                        out.iter()
                            .map(|a| a.path.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                });
            }
        }
        if map.x == map.y {
            return Err(SceneError {
                field: "map".into(),
                message: format!("x and y are both {:?}; a map needs two axes", map.x),
            });
        }
        Ok(out)
    }

    /// The facet axes' paths (every axis but the map's two), in the order of [`Self::axes_values`].
    pub fn facet_paths(&self, axes: &[AxisValues]) -> Vec<String> {
        let map = self.map_axes();
        axes.iter()
            .filter(|a| a.path != map.x && a.path != map.y)
            .map(|a| a.path.clone())
            .collect()
    }

    /// Every facet of the grid, in order (one, empty, for a sweep without facet axes).
    pub fn facets(&self) -> Result<Vec<Facet>, SceneError> {
        let axes = self.axes_values()?;
        let paths = self.facet_paths(&axes);
        let mut out = vec![Facet(Vec::new())];
        for p in &paths {
            let a = axes.iter().find(|a| &a.path == p).expect("a facet axis");
            out = out
                .into_iter()
                .flat_map(|f| {
                    a.values.iter().map(move |&v| {
                        let mut f = f.clone();
                        f.0.push((p.clone(), v));
                        f
                    })
                })
                .collect();
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPEC: &str = r#"{
      "name": "t", "base": {"flow": {"kind": "shear"}, "vesicle": {"reduced_area": 0.6, "center": [0, 0]},
        "duration": 1, "resolution": {"points": 16, "dt": 0.01}},
      "capillary": {"min": 0.01, "max": 100, "count": 5}, "viscosity_ratio": [1, 10]
    }"#;

    #[test]
    fn expands_log_axes_and_keys_points_by_scene() {
        let (_, points) = SweepSpec::from_json(SPEC).unwrap();
        assert_eq!(points.len(), 10);
        let cas: Vec<f64> = points
            .iter()
            .step_by(2)
            .map(|p| p.scene.capillary.unwrap())
            .collect();
        for (c, e) in cas.iter().zip([0.01, 0.1, 1.0, 10.0, 100.0]) {
            assert!((c / e - 1.0).abs() < 1e-12, "{c} vs {e}");
        }
        let mut keys: Vec<&str> = points.iter().map(|p| p.key.as_str()).collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), 10, "keys must be distinct");
        // Changing a physics field changes every key.
        let (_, edited) = SweepSpec::from_json(&SPEC.replace("0.6", "0.65")).unwrap();
        assert!(points.iter().zip(&edited).all(|(a, b)| a.key != b.key));
    }

    #[test]
    fn bad_specs_name_their_field() {
        let cases = [
            (SPEC.replace("[1, 10]", "[]"), "viscosity_ratio"),
            (SPEC.replace("[1, 10]", "[1, -10]"), "viscosity_ratio"),
            (SPEC.replace("\"count\": 5", "\"count\": 0"), "capillary"),
            (SPEC.replace("\"min\": 0.01", "\"min\": -0.01"), "capillary"),
            (
                SPEC.replace("\"name\": \"t\"", "\"name\": \"t\", \"colour\": 1"),
                "colour",
            ),
            (SPEC.replace("[1, 10]", "[1, 10, 1.0]"), "viscosity_ratio"),
            (
                SPEC.replace("\"count\": 5", "\"count\": 5, \"step\": 2"),
                "capillary.step",
            ),
            (SPEC.replace("[1, 10]", "[1, \"10\"]"), "viscosity_ratio[1]"),
            (
                SPEC.replace("\"points\": 16", "\"points\": 15"),
                "base.resolution.points",
            ),
            (SPEC.replace("\"name\": \"t\"", "\"name\": \"a/b\""), "name"),
            (
                SPEC.replace("\"name\": \"t\"", "\"name\": \"t\", \"extend_up_to\": 0.5"),
                "extend_up_to",
            ),
            (
                SPEC.replace(
                    "\"name\": \"t\"",
                    &format!("\"name\": \"{}\"", "a".repeat(300)),
                ),
                "name",
            ),
        ];
        for (text, field) in cases {
            let e = SweepSpec::from_json(&text).unwrap_err();
            assert_eq!(e.field, field, "{e}");
        }
    }
}
