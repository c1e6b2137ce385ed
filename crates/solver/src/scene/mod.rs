//! The scene file: everything one run needs, as JSON. Unknown fields are rejected, and
//! [`Scene::validate`] names the offending field and its allowed range.
//!
//! ```json
//! {
//!   "flow": { "kind": "taylor_green", "vortex_size": 18 },
//!   "capillary": 17,
//!   "viscosity_ratio": 10,
//!   "vesicle": { "reduced_area": 0.6, "center": [7.2, 9.0], "angle_deg": 90 },
//!   "duration": 60,
//!   "resolution": { "points": 64, "dt": 0.001, "order": 1 },
//!   "output": { "every": 50 }
//! }
//! ```
//! `duration` and `dt` are in the flow's time unit ([`crate::flows::Flow::time_unit`]).

pub mod crowd;
pub mod generate;
pub mod params;
pub mod resolution;
pub mod suspension;

use crate::curve::shape::semi_major_axis;
use crate::flows::FlowSpec;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The discretisation, in its own module; re-exported here with the rest of the scene.
pub use crate::scene::resolution::{DEFAULT_MAX_DT, Preset, Resolution};

/// One run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// The imposed flow.
    pub flow: FlowSpec,
    /// Capillary number Ca = η0 γ̇ R³/κ: the flow's rate scale. Required unless quiescent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub capillary: Option<f64>,
    /// Viscosity contrast λ = η_in/η0.
    #[serde(default = "one")]
    pub viscosity_ratio: f64,
    /// The vesicle at t = 0.
    pub vesicle: VesicleSpec,
    /// Simulated time, in the flow's time unit.
    pub duration: f64,
    /// Discretisation; the `balanced` preset when left out.
    #[serde(default = "balanced")]
    pub resolution: Resolution,
    /// What is written, and how often.
    #[serde(default)]
    pub output: OutputSpec,
    /// A crowd made of this vesicle ([`crowd`]): `count` vesicles of its ν and λ (or of the
    /// generator's classes) placed from a seed around its centre; absent, the one vesicle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub suspension: Option<generate::Generator>,
}

fn one() -> f64 {
    1.0
}

fn balanced() -> Resolution {
    Preset::Balanced.resolution()
}

/// The initial vesicle: an ellipse of the given reduced area, area π.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VesicleSpec {
    /// ν = 4πA/L² in (0, 1].
    pub reduced_area: f64,
    /// Area centroid at t = 0, in units of R.
    pub center: [f64; 2],
    /// Long axis angle from the x-axis, degrees.
    #[serde(default)]
    pub angle_deg: f64,
}

/// Output cadence.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// A trajectory row and a shape every this many steps (≥ 1, default 100); ignored when
    /// `interval` is given.
    #[serde(default = "default_every")]
    pub every: usize,
    /// A row at every multiple of this time (flow time units), whatever the step does: an
    /// adaptive step is cut to land on each multiple; a fixed step must divide it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interval: Option<f64>,
}

fn default_every() -> usize {
    100
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self {
            every: 100,
            interval: None,
        }
    }
}

/// A scene value outside its allowed range, or a file that is not a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneError {
    /// Dotted path of the field, e.g. `vesicle.reduced_area`; `scene` for parse errors.
    pub field: String,
    /// What is wrong, with the allowed range.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for SceneError {}

fn bad(field: &str, message: String) -> Result<(), SceneError> {
    Err(SceneError {
        field: field.to_string(),
        message,
    })
}

/// Smallest reduced area the solver is tested on; below it [`Scene::warnings`] warns.
pub const TESTED_MIN_REDUCED_AREA: f64 = 0.4;

/// Upper bound on N: the dense step costs O(N³) and N = 1024 is already minutes per time unit.
pub const MAX_POINTS: usize = 1024;

impl Scene {
    /// Parses and validates a scene from JSON text.
    pub fn from_json(text: &str) -> Result<Self, SceneError> {
        let scene: Scene = serde_json::from_str(text).map_err(|e| SceneError {
            field: "scene".into(),
            message: e.to_string(),
        })?;
        scene.validate()?;
        Ok(scene)
    }

    /// The capillary number, or 0 for flows that do not use it.
    pub fn capillary_or_zero(&self) -> f64 {
        self.capillary.unwrap_or(0.0)
    }

    /// Values inside the allowed ranges but outside the range the solver was tested on
    /// (docs/stability.md), one line each, naming the field.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        let nu = self.vesicle.reduced_area;
        if nu < TESTED_MIN_REDUCED_AREA {
            w.push(format!(
                "vesicle.reduced_area: {nu} is below the tested range [{TESTED_MIN_REDUCED_AREA}, 1]: the elongated start shape has sharp tips that N = {} may not resolve; check the result against a finer run (vesphase accuracy)",
                self.resolution.points
            ));
        }
        if let Some(ca) = self.capillary.filter(|_| self.flow.needs_capillary()) {
            if !(1e-2..=80.0).contains(&ca) {
                w.push(format!(
                    "capillary: {ca} is outside the tested range [0.01, 80]"
                ));
            }
        }
        if !(1.0..=100.0).contains(&self.viscosity_ratio) {
            w.push(format!(
                "viscosity_ratio: {} is outside the tested range [1, 100]",
                self.viscosity_ratio
            ));
        }
        w
    }

    /// Checks every value against its allowed range; the error names the first bad field,
    /// the sections checked in the order flow, vesicle, resolution, output.
    pub fn validate(&self) -> Result<(), SceneError> {
        self.validate_flow()?;
        self.validate_vesicle()?;
        self.validate_resolution()?;
        self.validate_output()?;
        self.validate_crowd()
    }

    /// The flow and the fluids: Ca where the flow needs one, the flow's own length scale, λ.
    fn validate_flow(&self) -> Result<(), SceneError> {
        if self.flow.needs_capillary() {
            match self.capillary {
                None => {
                    return bad(
                        "capillary",
                        format!(
                            "required for flow kind `{}` (allowed: Ca > 0)",
                            self.flow.kind()
                        ),
                    );
                }
                Some(ca) if !(ca > 0.0 && ca.is_finite()) => {
                    return bad("capillary", format!("must be > 0 and finite, got {ca}"));
                }
                _ => {}
            }
        }
        match &self.flow {
            FlowSpec::TaylorGreen { vortex_size }
                if !(*vortex_size > 0.0 && vortex_size.is_finite()) =>
            {
                return bad(
                    "flow.vortex_size",
                    format!("must be > 0 (in units of R), got {vortex_size}"),
                );
            }
            FlowSpec::Poiseuille { half_width }
                if !(*half_width > 0.0 && half_width.is_finite()) =>
            {
                return bad(
                    "flow.half_width",
                    format!("must be > 0 (in units of R), got {half_width}"),
                );
            }
            _ => {}
        }
        let lambda = self.viscosity_ratio;
        if !(lambda > 0.0 && lambda.is_finite()) {
            return bad(
                "viscosity_ratio",
                format!("must be > 0 and finite, got {lambda}"),
            );
        }
        Ok(())
    }

    /// The start vesicle: ν in (0, 1], a finite placement, and in Taylor–Couette flow a start
    /// clear of the singular axis r = 0.
    fn validate_vesicle(&self) -> Result<(), SceneError> {
        let nu = self.vesicle.reduced_area;
        if !(nu > 0.0 && nu <= 1.0) {
            return bad(
                "vesicle.reduced_area",
                format!("must be in (0, 1], got {nu}"),
            );
        }
        finite("vesicle.center", self.vesicle.center[0])?;
        finite("vesicle.center", self.vesicle.center[1])?;
        finite("vesicle.angle_deg", self.vesicle.angle_deg)?;
        if let FlowSpec::TaylorCouette { .. } = self.flow {
            let r0 = self.vesicle.center[0].hypot(self.vesicle.center[1]);
            let reach = semi_major_axis(nu);
            if r0 <= 2.0 * reach {
                return bad(
                    "vesicle.center",
                    format!(
                        "Taylor–Couette flow is singular at r = 0: the start radius must exceed {:.3} R (twice the vesicle's half-length), got {r0}",
                        2.0 * reach
                    ),
                );
            }
        }
        Ok(())
    }

    /// The duration and the discretisation: N even and in range, 0 < Δt ≤ duration, the
    /// adaptive tolerance in (0, 1), the order 1, 2 or 3.
    fn validate_resolution(&self) -> Result<(), SceneError> {
        if !(self.duration > 0.0 && self.duration.is_finite()) {
            return bad(
                "duration",
                format!(
                    "must be > 0 (in the flow's time unit), got {}",
                    self.duration
                ),
            );
        }
        let n = self.resolution.points;
        if n < 16 || n % 2 != 0 || n > MAX_POINTS {
            return bad(
                "resolution.points",
                format!("must be even and in [16, {MAX_POINTS}], got {n}"),
            );
        }
        let dt = self.resolution.dt;
        if !(dt > 0.0 && dt.is_finite()) {
            return bad(
                "resolution.dt",
                format!("must be > 0 (in the flow's time unit), got {dt}"),
            );
        }
        if dt > self.duration {
            return bad(
                "resolution.dt",
                format!("must not exceed duration ({}), got {dt}", self.duration),
            );
        }
        if let Some(tol) = self.resolution.tolerance {
            if !(tol > 0.0 && tol < 1.0) {
                return bad(
                    "resolution.tolerance",
                    format!(
                        "must be in (0, 1) (relative area and length error over the run), got {tol}"
                    ),
                );
            }
        }
        if !matches!(self.resolution.order, 1..=3) {
            return bad(
                "resolution.order",
                format!("must be 1, 2 or 3, got {}", self.resolution.order),
            );
        }
        if let Some(w) = self.resolution.sbdf3_weight {
            if self.resolution.order != 3 || !(0.0..=1.0).contains(&w) {
                return bad(
                    "resolution.sbdf3_weight",
                    format!(
                        "must be in [0, 1] with \"order\": 3, got {w} with order {}",
                        self.resolution.order
                    ),
                );
            }
        }
        Ok(())
    }

    /// The output cadence: at least one step between outputs; an interval within the
    /// duration, and with a fixed step a whole number of steps.
    fn validate_output(&self) -> Result<(), SceneError> {
        if self.output.every == 0 {
            return bad(
                "output.every",
                "must be >= 1 (steps between outputs), got 0".into(),
            );
        }
        if let Some(i) = self.output.interval {
            if !(i > 0.0 && i.is_finite() && i <= self.duration) {
                return bad(
                    "output.interval",
                    format!(
                        "must be in (0, duration = {}] time units, got {i}",
                        self.duration
                    ),
                );
            }
            if self.resolution.tolerance.is_none() {
                let m = i / self.resolution.dt;
                if m.round() < 1.0 || (m - m.round()).abs() > 1e-9 * m {
                    return bad(
                        "output.interval",
                        format!(
                            "with a fixed step it must be a whole multiple of resolution.dt = {}, got {i}",
                            self.resolution.dt
                        ),
                    );
                }
            }
        }
        Ok(())
    }
}

/// `Ok` for a finite value, else the error naming `field`.
fn finite(field: &str, v: f64) -> Result<(), SceneError> {
    if v.is_finite() {
        Ok(())
    } else {
        bad(field, format!("must be a finite number, got {v}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"{
        "flow": {"kind": "taylor_green"}, "capillary": 17, "viscosity_ratio": 10,
        "vesicle": {"reduced_area": 0.6, "center": [7.2, 9.0], "angle_deg": 90},
        "duration": 60, "resolution": {"points": 64, "dt": 0.001, "order": 1}
    }"#;

    fn with(pointer: &str, value: serde_json::Value) -> Result<Scene, SceneError> {
        let mut v: serde_json::Value = serde_json::from_str(GOOD).unwrap();
        *v.pointer_mut(pointer).unwrap() = value;
        Scene::from_json(&v.to_string())
    }

    #[test]
    fn good_scene_parses_with_defaults() {
        let s = Scene::from_json(GOOD).unwrap();
        assert_eq!(s.flow, FlowSpec::TaylorGreen { vortex_size: 18.0 });
        assert_eq!(s.resolution.order, 1);
        assert_eq!(s.output.every, 100);
    }

    #[test]
    fn bad_values_name_their_field() {
        use serde_json::json;
        let cases = [
            ("/vesicle/reduced_area", json!(1.2), "vesicle.reduced_area"),
            ("/vesicle/reduced_area", json!(0.0), "vesicle.reduced_area"),
            ("/viscosity_ratio", json!(0.0), "viscosity_ratio"),
            ("/capillary", json!(-1.0), "capillary"),
            ("/resolution/points", json!(63), "resolution.points"),
            ("/resolution/points", json!(8), "resolution.points"),
            ("/resolution/dt", json!(0.0), "resolution.dt"),
            ("/resolution/order", json!(4), "resolution.order"),
            ("/duration", json!(-5.0), "duration"),
        ];
        for (pointer, value, field) in cases {
            let err = with(pointer, value.clone()).unwrap_err();
            assert_eq!(err.field, field, "{pointer} = {value}: {err}");
        }
    }

    #[test]
    fn the_sbdf3_weight_needs_order_3_and_a_weight_in_0_1() {
        let res = |r: &str| GOOD.replace(r#"{"points": 64, "dt": 0.001, "order": 1}"#, r);
        let ok = res(r#"{"points": 64, "dt": 0.001, "order": 3, "sbdf3_weight": 0.5}"#);
        assert_eq!(
            Scene::from_json(&ok).unwrap().resolution.sbdf3_weight,
            Some(0.5)
        );
        for bad in [
            r#"{"points": 64, "dt": 0.001, "order": 3, "sbdf3_weight": 1.5}"#,
            r#"{"points": 64, "dt": 0.001, "order": 2, "sbdf3_weight": 0.5}"#,
        ] {
            let err = Scene::from_json(&res(bad)).unwrap_err();
            assert_eq!(err.field, "resolution.sbdf3_weight", "{bad}: {err}");
        }
    }

    #[test]
    fn unknown_fields_and_kinds_are_rejected() {
        let err = Scene::from_json(&GOOD.replace("\"duration\"", "\"durration\"")).unwrap_err();
        assert!(err.message.contains("durration"), "{err}");
        let err = Scene::from_json(&GOOD.replace("taylor_green", "taylor_grin")).unwrap_err();
        assert!(err.message.contains("taylor_grin"), "{err}");
        let err = Scene::from_json(&GOOD.replace(
            "\"kind\": \"taylor_green\"",
            "\"kind\": \"taylor_green\", \"size\": 3",
        ))
        .unwrap_err();
        assert!(err.message.contains("size"), "{err}");
    }

    #[test]
    fn presets_resolve_and_fields_override_them() {
        use serde_json::json;
        let s = with("/resolution", json!({"preset": "balanced"})).unwrap();
        assert_eq!(s.resolution, Preset::Balanced.resolution());
        assert_eq!(s.resolution.points, 48);
        let s = with("/resolution", json!({"preset": "fast", "points": 64})).unwrap();
        assert_eq!(s.resolution.points, 64);
        assert_eq!(s.resolution.tolerance, Preset::Fast.resolution().tolerance);
        // The written form reads back to the same numerics.
        let text = serde_json::to_string(&s).unwrap();
        assert_eq!(Scene::from_json(&text).unwrap(), s);
        // No resolution at all: balanced.
        let mut v: serde_json::Value = serde_json::from_str(GOOD).unwrap();
        v.as_object_mut().unwrap().remove("resolution");
        let s = Scene::from_json(&v.to_string()).unwrap();
        assert_eq!(s.resolution, Preset::Balanced.resolution());
        // A tolerance without a dt: the default largest step.
        let s = with("/resolution", json!({"points": 32, "tolerance": 1e-3})).unwrap();
        assert_eq!(s.resolution.dt, DEFAULT_MAX_DT);
        for (value, needle) in [
            (json!({"dt": 1e-3}), "resolution.points"),
            (json!({"points": 32}), "resolution.dt"),
            (json!({"preset": "quick"}), "quick"),
        ] {
            let err = with("/resolution", value.clone()).unwrap_err();
            assert!(err.message.contains(needle), "{value}: {err}");
        }
        let err = with("/resolution", json!({"points": 32, "tolerance": 2.0})).unwrap_err();
        assert_eq!(err.field, "resolution.tolerance");
    }

    #[test]
    fn taylor_couette_at_the_origin_is_rejected() {
        let text = GOOD
            .replace(
                "{\"kind\": \"taylor_green\"}",
                "{\"kind\": \"taylor_couette\"}",
            )
            .replace("[7.2, 9.0]", "[0.0, 0.0]");
        assert_eq!(Scene::from_json(&text).unwrap_err().field, "vesicle.center");
    }
}
