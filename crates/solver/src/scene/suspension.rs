//! A scene with several vesicles: `"vesicles": [ {…}, {…} ]` in place of `"vesicle"`, each
//! with its own reduced area, centre, angle and viscosity contrast (a mixture is a scene), in
//! one flow, at one resolution. The physics contract's section "Many vesicles" gives the
//! equations; docs/many-vesicles.md the method.
//!
//! A one-vesicle list is today's [`Scene`] ([`SuspensionScene::into_single`]): it runs the
//! one-vesicle code, bit for bit. Several vesicles run as a [`crate::suspension::Suspension`].

use super::generate::Generator;
use super::{OutputSpec, Resolution, Scene, SceneError, VesicleSpec};
use crate::contact::{self, ContactLaw, ContactOverrides};
use crate::curve::geometry::Geometry;
use crate::curve::shape;
use crate::curve::spectral::Spectral;
use crate::flows::FlowSpec;
use serde::{Deserialize, Serialize};

/// Several vesicles in one flow.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuspensionScene {
    /// The imposed flow.
    pub flow: FlowSpec,
    /// Capillary number Ca = η0 γ̇ R³/κ (R of a vesicle of area π). Required unless quiescent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub capillary: Option<f64>,
    /// The vesicles at t = 0 (at least one): listed, or made by `suspension`.
    #[serde(default)]
    pub vesicles: Vec<Member>,
    /// The generator the list was made from ([`super::generate`]): a file giving it and no
    /// list gets the list it makes; a file giving both (a stored scene) must give that list.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub suspension: Option<Generator>,
    /// Simulated time, in the flow's time unit.
    pub duration: f64,
    /// Discretisation, shared by every vesicle; the `balanced` preset when left out. A
    /// suspension steps at a fixed Δt (`resolution.dt`).
    #[serde(default = "super::balanced")]
    pub resolution: Resolution,
    /// What is written, and how often.
    #[serde(default)]
    pub output: OutputSpec,
    /// The short-range repulsion that keeps vesicles apart.
    #[serde(default)]
    pub contact: ContactSpec,
}

/// One vesicle of a suspension.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Member {
    /// ν = 4πA/L² in (0, 1].
    pub reduced_area: f64,
    /// Area centroid at t = 0, in units of R.
    pub center: [f64; 2],
    /// Long axis angle from the x-axis, degrees.
    #[serde(default)]
    pub angle_deg: f64,
    /// Viscosity contrast λ = η_in/η0 of this vesicle.
    #[serde(default = "super::one")]
    pub viscosity_ratio: f64,
}

/// Whether two lists give the same vesicles, to 10⁻¹² (a list read back from JSON may differ
/// from the one written in the last bit where the parser does not round-trip).
fn same_members(a: &[Member], b: &[Member]) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * x.abs().max(y.abs()).max(1.0);
    a.len() == b.len()
        && a.iter().zip(b).all(|(p, q)| {
            close(p.reduced_area, q.reduced_area)
                && close(p.center[0], q.center[0])
                && close(p.center[1], q.center[1])
                && close(p.angle_deg, q.angle_deg)
                && close(p.viscosity_ratio, q.viscosity_ratio)
        })
}

/// The repulsion's law ([`crate::contact`]): range δ = `range` × the larger node spacing L0/N
/// of a pair, strength from `strength` (F*) and Ca. Zero beyond δ.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// Range factor, in (0, 4].
    #[serde(default = "default_range")]
    pub range: f64,
    /// F*, dimensionless, in [0, 10⁴]; 0 turns the repulsion off.
    #[serde(default = "default_strength")]
    pub strength: f64,
}

/// One node spacing: the range at which the trapezoid rule over the other curve still sees
/// more than one of its nodes (at half a spacing the force flickers as nodes slide past each
/// other; the contact module's tests show it).
fn default_range() -> f64 {
    1.0
}

fn default_strength() -> f64 {
    contact::DEFAULT_STRENGTH
}

impl Default for ContactSpec {
    fn default() -> Self {
        Self {
            range: default_range(),
            strength: default_strength(),
        }
    }
}

/// A scene file: one vesicle or several.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneFile {
    /// `"vesicle"`, or `"vesicles"` with one entry.
    Single(Scene),
    /// `"vesicles"` with more than one entry.
    Suspension(SuspensionScene),
}

impl SceneFile {
    /// Parses and validates a scene file by its keys: `"vesicles"` or `"suspension"` makes a
    /// suspension (one vesicle: a single scene), `"vesicle"` a single scene — with a
    /// `"suspension"` beside it, the crowd of that vesicle ([`super::crowd`]); `"vesicles"`
    /// beside `"vesicle"` is refused naming the fields.
    pub fn from_json(text: &str) -> Result<Self, SceneError> {
        let value: serde_json::Value = serde_json::from_str(text).map_err(|e| SceneError {
            field: "scene".into(),
            message: e.to_string(),
        })?;
        let has = |k: &str| value.get(k).is_some();
        if has("vesicles") && has("vesicle") {
            return Err(SceneError {
                field: "vesicles".into(),
                message: "and `vesicle` both given: give one vesicle as `vesicle`, several as `vesicles` or `suspension`".into(),
            });
        }
        let many = has("vesicles") || (has("suspension") && !has("vesicle"));
        if !many {
            return Scene::from_json(text).map(SceneFile::Single);
        }
        let mut s: SuspensionScene = serde_json::from_value(value).map_err(|e| SceneError {
            field: "scene".into(),
            message: e.to_string(),
        })?;
        s.generate()?;
        s.validate()?;
        Ok(match s.vesicles.len() {
            1 => SceneFile::Single(s.into_single(0)),
            _ => SceneFile::Suspension(s),
        })
    }
}

impl SuspensionScene {
    /// The one-vesicle scene of vesicle `i`: its shape and λ, everything else shared.
    pub fn into_single(&self, i: usize) -> Scene {
        let m = &self.vesicles[i];
        Scene {
            flow: self.flow.clone(),
            capillary: self.capillary,
            viscosity_ratio: m.viscosity_ratio,
            vesicle: VesicleSpec {
                reduced_area: m.reduced_area,
                center: m.center,
                angle_deg: m.angle_deg,
            },
            duration: self.duration,
            resolution: self.resolution.clone(),
            output: self.output.clone(),
            suspension: None,
        }
    }

    /// Makes the vesicles of `suspension`, where it is given: the list, or (a stored scene
    /// giving both) the check that the list is the one it makes. Cost: the generator's.
    pub fn generate(&mut self) -> Result<(), SceneError> {
        let Some(g) = &self.suspension else {
            return Ok(());
        };
        let made = g.generate(
            self.resolution.points,
            self.capillary_or_zero(),
            ContactOverrides {
                range: Some(self.contact.range),
                strength: Some(self.contact.strength),
            },
        )?;
        let made: Vec<Member> = made
            .into_iter()
            .map(|p| Member {
                reduced_area: p.reduced_area,
                center: p.center,
                angle_deg: p.angle_deg,
                viscosity_ratio: p.viscosity_ratio,
            })
            .collect();
        if self.vesicles.is_empty() {
            self.vesicles = made;
        } else if !same_members(&self.vesicles, &made) {
            return Err(SceneError {
                field: "vesicles".into(),
                message: format!(
                    "is not the list `suspension` (seed {}) makes: give one of the two",
                    g.seed
                ),
            });
        }
        Ok(())
    }

    /// The capillary number, or 0 for flows that do not use it.
    pub fn capillary_or_zero(&self) -> f64 {
        self.capillary.unwrap_or(0.0)
    }

    /// Each vesicle as a scene (errors name `vesicles[i].…`), the suspension's own fields,
    /// then every pair's start: overlapping or closer than the contact range is refused,
    /// naming both. Cost O(M² N²) for the pairs.
    pub fn validate(&self) -> Result<(), SceneError> {
        if self.vesicles.is_empty() {
            return Err(SceneError {
                field: "vesicles".into(),
                message: "is empty; give at least one vesicle, or a `suspension` to make them"
                    .into(),
            });
        }
        for i in 0..self.vesicles.len() {
            self.into_single(i).validate().map_err(|e| SceneError {
                field: match e.field.strip_prefix("vesicle") {
                    Some(rest) => format!("vesicles[{i}]{rest}"),
                    None if e.field == "viscosity_ratio" => {
                        format!("vesicles[{i}].viscosity_ratio")
                    }
                    None => e.field,
                },
                message: e.message,
            })?;
        }
        self.validate_own()?;
        if self.vesicles.len() > 1 {
            self.validate_starts()?;
        }
        Ok(())
    }

    /// The fields a single scene does not have.
    fn validate_own(&self) -> Result<(), SceneError> {
        let bad = |field: &str, message: String| {
            Err(SceneError {
                field: field.into(),
                message,
            })
        };
        if self.vesicles.len() > 1 && matches!(self.flow, FlowSpec::TaylorCouette { .. }) {
            return bad(
                "flow.kind",
                "taylor_couette takes its strength from the start radius of one vesicle; use it with one vesicle".into(),
            );
        }
        if self.vesicles.len() > 1 && self.resolution.tolerance.is_some() {
            return bad(
                "resolution.tolerance",
                "a suspension steps at a fixed Δt (resolution.dt); leave the tolerance out".into(),
            );
        }
        if !(self.contact.range > 0.0 && self.contact.range <= 4.0) {
            return bad(
                "contact.range",
                format!(
                    "must be in (0, 4] node spacings, got {}",
                    self.contact.range
                ),
            );
        }
        if !(0.0..=1e4).contains(&self.contact.strength) {
            return bad(
                "contact.strength",
                format!("must be in [0, 10000], got {}", self.contact.strength),
            );
        }
        Ok(())
    }

    /// No two start shapes overlap or come within their contact range.
    fn validate_starts(&self) -> Result<(), SceneError> {
        let shapes = self.start_shapes();
        for i in 0..shapes.len() {
            for j in i + 1..shapes.len() {
                let clash = |message: String| {
                    Err(SceneError {
                        field: "vesicles".into(),
                        message: format!("vesicles[{i}] and vesicles[{j}] {message}"),
                    })
                };
                if contact::curves_cross(&shapes[i], &shapes[j]) {
                    return clash("overlap at the start".into());
                }
                let gap = contact::pair_gap(&shapes[i], &shapes[j]).distance;
                let range = self.contact_law(i, j, &shapes).range;
                if gap < range {
                    return clash(format!(
                        "start {gap:.3} R apart, closer than the contact range {range:.3} R"
                    ));
                }
            }
        }
        Ok(())
    }

    /// The start ellipses at the scene's N. Cost O(M N log N).
    pub fn start_shapes(&self) -> Vec<Geometry> {
        let n = self.resolution.points;
        let sp = Spectral::new(n);
        self.vesicles
            .iter()
            .map(|m| {
                let (x, y) = shape::ellipse(
                    m.reduced_area,
                    (m.center[0], m.center[1]),
                    m.angle_deg.to_radians(),
                    n,
                );
                Geometry::new(&x, &y, &sp)
            })
            .collect()
    }

    /// The repulsion law of pair (i, j), from the start lengths (the membrane is
    /// inextensible, so L0/N holds for the whole run).
    pub fn contact_law(&self, i: usize, j: usize, shapes: &[Geometry]) -> ContactLaw {
        let n = self.resolution.points;
        let h = |k: usize| contact::node_spacing(shapes[k].length(), n);
        ContactLaw::new(
            h(i),
            h(j),
            self.capillary_or_zero(),
            ContactOverrides {
                range: Some(self.contact.range),
                strength: Some(self.contact.strength),
            },
        )
    }
}
