//! Sweep axes over any scene field, named by its dotted path in the scene's JSON
//! (`capillary`, `viscosity_ratio`, `vesicle.reduced_area`, `flow.vortex_size`,
//! `vesicle.center.0`): reading a point's value of an axis and making the scene with another
//! value. The two axes a map is drawn over are [`MapAxes`] (default Ca and λ); every further
//! axis is a *facet*: one map per value (see [`Facet`]).
//!
//! A field is set through the scene's JSON, then the scene is read back and checked as a scene
//! file would be, so a value out of its range is refused by the scene's own rules with the
//! path named. A path names a field only if the base scene's JSON has it (or it is
//! `capillary`, which a base may leave out): a misspelt path is refused, never added.

use serde::{Deserialize, Serialize};
use serde_json::Value;
use vesphase_solver::{Scene, SceneError};

/// The paths of the two axes of a map: `x` across, `y` up.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapAxes {
    /// The horizontal axis (default `capillary`).
    pub x: String,
    /// The vertical axis (default `viscosity_ratio`).
    pub y: String,
}

impl Default for MapAxes {
    fn default() -> Self {
        Self {
            x: CAPILLARY.into(),
            y: VISCOSITY_RATIO.into(),
        }
    }
}

/// The path of Ca.
pub const CAPILLARY: &str = "capillary";
/// The path of λ.
pub const VISCOSITY_RATIO: &str = "viscosity_ratio";

/// One value of every facet axis (in the spec's order): which map a point belongs to.
#[derive(Clone, Debug, PartialEq)]
pub struct Facet(pub Vec<(String, f64)>);

impl Facet {
    /// `vesicle.reduced_area=0.75` (several joined by `,`): the facet's folder name under
    /// `facets/` and its name on the page; empty for the one map of a sweep without facets.
    pub fn label(&self) -> String {
        self.0
            .iter()
            .map(|(p, v)| format!("{p}={}", crate::number::show(*v)))
            .collect::<Vec<_>>()
            .join(",")
    }

    /// `ν = 0.75`-style caption (the path where it has no symbol).
    pub fn caption(&self) -> String {
        self.0
            .iter()
            .map(|(p, v)| format!("{} = {v}", symbol(p)))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The facet of `scene` over the facet axes `paths`.
    pub fn of(scene: &Scene, paths: &[String]) -> Self {
        Self(
            paths
                .iter()
                .map(|p| (p.clone(), field_value(scene, p).unwrap_or(f64::NAN)))
                .collect(),
        )
    }

    /// Whether `scene` lies in this facet (bitwise equal values).
    pub fn holds(&self, scene: &Scene) -> bool {
        self.0
            .iter()
            .all(|(p, v)| field_value(scene, p).is_some_and(|x| x.to_bits() == v.to_bits()))
    }
}

/// The usual symbol of a field, for captions and axis titles; the path itself otherwise.
pub fn symbol(path: &str) -> &str {
    match path {
        CAPILLARY => "Ca",
        VISCOSITY_RATIO => "λ",
        "vesicle.reduced_area" => "ν",
        "flow.vortex_size" => "ℓ/R",
        "vesicle.angle_deg" => "θ₀ (°)",
        "suspension.area_fraction" => "φ",
        "suspension.count" => "M",
        "suspension.seed" => "seed",
        p => p,
    }
}

/// An axis title: `capillary number Ca`, `reduced area ν`, or the path.
pub fn title(path: &str) -> String {
    match path {
        CAPILLARY => "capillary number Ca".into(),
        VISCOSITY_RATIO => "viscosity contrast λ".into(),
        "vesicle.reduced_area" => "reduced area ν".into(),
        "flow.vortex_size" => "vortex size ℓ/R".into(),
        "suspension.area_fraction" => "area fraction φ".into(),
        "suspension.count" => "vesicles M".into(),
        "suspension.seed" => "seed".into(),
        p => p.into(),
    }
}

fn lookup<'a>(v: &'a Value, path: &str) -> Option<&'a Value> {
    path.split('.').try_fold(v, |v, k| match v {
        Value::Object(m) => m.get(k),
        Value::Array(a) => a.get(k.parse::<usize>().ok()?),
        _ => None,
    })
}

/// The value of the numeric field at `path` of `scene`, `None` where there is none (Ca of a
/// quiescent scene reads as `None`). Cost: one serialisation of the scene.
pub fn field_value(scene: &Scene, path: &str) -> Option<f64> {
    match path {
        CAPILLARY => scene.capillary,
        VISCOSITY_RATIO => Some(scene.viscosity_ratio),
        _ => lookup(&serde_json::to_value(scene).ok()?, path)?.as_f64(),
    }
}

/// `scene` with the field at `path` set to `value`, checked as a scene file is; errors name
/// `field` (how the spec spells the axis, e.g. `axes.vesicle.reduced_area`). Cost: one
/// serialisation and one parse of the scene.
pub fn with_field(scene: &Scene, path: &str, value: f64, field: &str) -> Result<Scene, SceneError> {
    let err = |message: String| SceneError {
        field: field.to_string(),
        message,
    };
    if path == CAPILLARY || path == VISCOSITY_RATIO {
        let mut s = scene.clone();
        if path == CAPILLARY {
            s.capillary = Some(value);
        } else {
            s.viscosity_ratio = value;
        }
        return Ok(s);
    }
    let mut json = serde_json::to_value(scene).map_err(|e| err(e.to_string()))?;
    let Some(slot) = lookup_mut(&mut json, path) else {
        return Err(err(format!(
            "the scene has no field {path:?} (fields are named by their path in the scene's JSON, \
             e.g. vesicle.reduced_area, flow.vortex_size, capillary)"
        )));
    };
    if !slot.is_number() {
        return Err(err(format!(
            "the scene's field {path:?} is not a number (it holds {slot}); only numeric fields can be swept"
        )));
    }
    // A count or a seed is a whole number in the scene's JSON and stays one.
    *slot = if slot.is_u64() {
        if !(value >= 0.0 && value.fract() == 0.0 && value < 2f64.powi(53)) {
            return Err(err(format!(
                "the scene's field {path:?} is a whole number ≥ 0; got {value}"
            )));
        }
        Value::Number((value as u64).into())
    } else {
        serde_json::Number::from_f64(value)
            .map(Value::Number)
            .ok_or_else(|| err(format!("values must be finite, got {value}")))?
    };
    serde_json::from_value(json).map_err(|e| err(e.to_string()))
}

/// Whether the field at `path` of `scene` is a whole number in its JSON (a count, a seed).
pub fn is_whole(scene: &Scene, path: &str) -> bool {
    serde_json::to_value(scene)
        .ok()
        .and_then(|v| lookup(&v, path).map(Value::is_u64))
        .unwrap_or(false)
}

/// The scene's JSON with the field at `path` nulled: equal for two scenes exactly when they
/// differ in nothing but that field. Cost: one serialisation.
pub fn without_field(scene: &Scene, path: &str) -> String {
    let mut json = serde_json::to_value(scene).expect("a scene always serialises");
    if let Some(v) = lookup_mut(&mut json, path) {
        *v = Value::Null;
    }
    json.to_string()
}

fn lookup_mut<'a>(v: &'a mut Value, path: &str) -> Option<&'a mut Value> {
    path.split('.').try_fold(v, |v, k| match v {
        Value::Object(m) => m.get_mut(k),
        Value::Array(a) => a.get_mut(k.parse::<usize>().ok()?),
        _ => None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene() -> Scene {
        serde_json::from_str(
            r#"{"flow": {"kind": "taylor_green", "vortex_size": 18}, "capillary": 2,
                "vesicle": {"reduced_area": 0.6, "center": [4.5, 9]}, "duration": 1}"#,
        )
        .unwrap()
    }

    #[test]
    fn reads_and_sets_fields_by_path() {
        let s = scene();
        assert_eq!(field_value(&s, "vesicle.reduced_area"), Some(0.6));
        assert_eq!(field_value(&s, "vesicle.center.1"), Some(9.0));
        assert_eq!(field_value(&s, "capillary"), Some(2.0));
        let t = with_field(&s, "vesicle.reduced_area", 0.8, "axes.vesicle.reduced_area").unwrap();
        assert_eq!(t.vesicle.reduced_area, 0.8);
        assert_eq!(t.viscosity_ratio, s.viscosity_ratio);
        let t = with_field(&s, "flow.vortex_size", 24.0, "f").unwrap();
        assert_eq!(field_value(&t, "flow.vortex_size"), Some(24.0));
        let f = Facet(vec![("vesicle.reduced_area".into(), 0.75)]);
        assert_eq!(f.label(), "vesicle.reduced_area=0.75");
        assert_eq!(f.caption(), "ν = 0.75");
        assert!(!f.holds(&s));
    }

    #[test]
    fn a_missing_or_non_numeric_field_is_refused_by_name() {
        let s = scene();
        let e =
            with_field(&s, "vesicle.reduced_aera", 0.8, "axes.vesicle.reduced_aera").unwrap_err();
        assert_eq!(e.field, "axes.vesicle.reduced_aera");
        assert!(e.message.contains("no field"), "{e}");
        let e = with_field(&s, "flow.kind", 1.0, "axes.flow.kind").unwrap_err();
        assert!(e.message.contains("not a number"), "{e}");
    }

    const SPEC: &str = r#"{
      "name": "t", "base": {"flow": {"kind": "shear"}, "vesicle": {"reduced_area": 0.6, "center": [0, 0]},
        "duration": 1, "resolution": {"points": 16, "dt": 0.01}},
      "capillary": [1, 4], "viscosity_ratio": [1, 10]
    }"#;

    #[test]
    fn a_spec_said_with_axes_makes_the_same_points_and_keys() {
        use crate::spec::SweepSpec;
        let (_, old) = SweepSpec::from_json(SPEC).unwrap();
        let said = SPEC.replace(
            r#""capillary": [1, 4], "viscosity_ratio": [1, 10]"#,
            r#""axes": {"capillary": [1, 4], "viscosity_ratio": [1, 10]}"#,
        );
        let (_, new) = SweepSpec::from_json(&said).unwrap();
        assert_eq!(old, new);
    }

    #[test]
    fn a_third_axis_makes_facets_outermost() {
        use crate::spec::SweepSpec;
        let spec = SPEC.replace(
            r#""viscosity_ratio": [1, 10]"#,
            r#""viscosity_ratio": [1, 10], "axes": {"vesicle.reduced_area": {"min": 0.6, "max": 0.9, "count": 3, "spacing": "linear"}}"#,
        );
        let (spec, points) = SweepSpec::from_json(&spec).unwrap();
        assert_eq!(points.len(), 12);
        let nu: Vec<f64> = points
            .iter()
            .map(|p| p.scene.vesicle.reduced_area)
            .collect();
        assert_eq!(&nu[..4], [0.6; 4]);
        assert_eq!((nu[4], nu[11]), (0.75, 0.9), "{nu:?}");
        // Linear values are as a user writes them: 0.6 + 0.3·5/6 is 0.85.
        let seven = crate::spec::Axis::Range {
            min: 0.6,
            max: 0.9,
            count: 7,
            spacing: crate::spec::Spacing::Linear,
        };
        assert_eq!(
            seven
                .values("v", true, crate::spec::AxisRounding::TwelveDigits)
                .unwrap(),
            [0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9]
        );
        let facets = spec.facets().unwrap();
        assert_eq!(facets.len(), 3);
        assert_eq!(facets[0].label(), "vesicle.reduced_area=0.6");
        assert_eq!(
            points.iter().filter(|p| facets[1].holds(&p.scene)).count(),
            4
        );
        // Only the first facet's points keep the keys of the two-axis spec.
        let (_, plain) = SweepSpec::from_json(SPEC).unwrap();
        let keys: Vec<&str> = plain.iter().map(|p| p.key.as_str()).collect();
        assert_eq!(
            points[..4]
                .iter()
                .map(|p| p.key.as_str())
                .collect::<Vec<_>>(),
            keys
        );
    }

    #[test]
    fn bad_axes_and_maps_name_their_field() {
        use crate::spec::SweepSpec;
        let with = |axes: &str| SPEC.replace(r#""viscosity_ratio": [1, 10]"#, axes);
        let cases = [
            (
                with(r#""viscosity_ratio": [1], "axes": {"vesicle.reduced_aera": [0.6]}"#),
                "axes.vesicle.reduced_aera",
                "no field",
            ),
            (
                with(r#""viscosity_ratio": [1], "axes": {"vesicle.reduced_area": [0.6, 1.2]}"#),
                "axes.vesicle.reduced_area",
                "",
            ),
            (
                with(r#""viscosity_ratio": [1], "axes": {"flow.kind": [1]}"#),
                "axes.flow.kind",
                "not a number",
            ),
            (
                with(r#""viscosity_ratio": [1], "axes": {"viscosity_ratio": [1]}"#),
                "axes.viscosity_ratio",
                "both",
            ),
            (
                with(
                    r#""viscosity_ratio": [1], "map": {"x": "capillary", "y": "vesicle.reduced_area"}"#,
                ),
                "map.y",
                "not an axis",
            ),
            (
                with(
                    r#""viscosity_ratio": [1], "axes": {"vesicle.reduced_area": {"min": 0.6, "max": 0.5, "count": 2, "spacing": "linear"}}"#,
                ),
                "axes.vesicle.reduced_area",
                "min <= max",
            ),
        ];
        for (text, field, words) in cases {
            let e = SweepSpec::from_json(&text).unwrap_err();
            assert_eq!(e.field, field, "{e}");
            assert!(e.message.contains(words), "{e}");
        }
    }
}
