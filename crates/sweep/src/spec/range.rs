//! One axis of a sweep: its values, given as a list or as a range spaced in log or linearly,
//! and checked before anything runs (the error names the axis as the spec spells it).

use super::{AxisRounding, MAX_AXIS_VALUES};
use serde::{Deserialize, Serialize};
use vesphase_solver::SceneError;

/// Values of one axis: a list, or `{"min", "max", "count"}` spaced logarithmically (or
/// linearly, with `"spacing": "linear"`).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Axis {
    /// Explicit values.
    List(Vec<f64>),
    /// `count` values from `min` to `max`, equally spaced in log or linearly.
    Range {
        /// Smallest value (> 0 for log spacing).
        min: f64,
        /// Largest value (≥ min).
        max: f64,
        /// Number of values (≥ 1; 1 gives `min`).
        count: usize,
        /// `log` (default) or `linear`.
        #[serde(default, skip_serializing_if = "Spacing::is_log")]
        spacing: Spacing,
    },
}

/// How a range's values are spaced.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Spacing {
    /// Equal ratios.
    #[default]
    Log,
    /// Equal differences.
    Linear,
}

impl Spacing {
    fn is_log(&self) -> bool {
        *self == Spacing::Log
    }
}

/// The `{"min", "max", "count"}` form, with its own unknown-field check (an untagged enum would
/// drop an unknown field silently).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LogRangeFields {
    min: f64,
    max: f64,
    count: usize,
    #[serde(default)]
    spacing: Spacing,
}

impl<'de> Deserialize<'de> for Axis {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = Axis;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    r#"a list of numbers, or {"min": …, "max": …, "count": …, "spacing": "log" or "linear"}"#,
                )
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, seq: A) -> Result<Axis, A::Error> {
                Vec::<f64>::deserialize(serde::de::value::SeqAccessDeserializer::new(seq))
                    .map(Axis::List)
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<Axis, A::Error> {
                let r =
                    LogRangeFields::deserialize(serde::de::value::MapAccessDeserializer::new(map))?;
                Ok(Axis::Range {
                    min: r.min,
                    max: r.max,
                    count: r.count,
                    spacing: r.spacing,
                })
            }
        }
        d.deserialize_any(V)
    }
}

impl Axis {
    /// The values, or an error naming `field`; `positive`: every value must be > 0 (an axis
    /// drawn on a log scale: Ca, λ, a map's axes). A linear range's values are rounded to
    /// 12 significant digits, and with [`AxisRounding::TwelveDigits`] every value is
    /// ([`crate::number::round`]).
    pub fn values(
        &self,
        field: &str,
        positive: bool,
        rounding: AxisRounding,
    ) -> Result<Vec<f64>, SceneError> {
        let err = |m: String| SceneError {
            field: field.to_string(),
            message: m,
        };
        let v = match self {
            Axis::List(v) => {
                if v.is_empty() {
                    return Err(err("is empty; give at least one value".into()));
                }
                v.clone()
            }
            Axis::Range {
                min,
                max,
                count,
                spacing,
            } => range_values(*min, *max, *count, *spacing).map_err(err)?,
        };
        // Every value to 12 digits (exp(ln 0.01) is 0.010000000000000004), unless the folder
        // was made before values were rounded and its points' keys are those of unrounded ones.
        let v: Vec<f64> = v.into_iter().map(|x| rounding.apply(x)).collect();
        if v.len() > MAX_AXIS_VALUES {
            return Err(err(format!(
                "holds {} values; at most {MAX_AXIS_VALUES} are allowed",
                v.len()
            )));
        }
        if let Some(bad) = v
            .iter()
            .find(|x| !x.is_finite() || (positive && **x <= 0.0))
        {
            return Err(err(format!(
                "values must be {}finite, got {bad}",
                if positive { "> 0 and " } else { "" }
            )));
        }
        // Equal values would be one point listed twice (1, 1.0 and 1e0 are one number).
        for (i, a) in v.iter().enumerate() {
            if let Some(j) = v[..i].iter().position(|b| b == a) {
                return Err(err(format!(
                    "values must be distinct: {a} is given at positions {j} and {i}"
                )));
            }
        }
        Ok(v)
    }
}

/// The values of a `{"min", "max", "count"}` range, or what is wrong with it (the caller names
/// the axis): `count` values equally spaced in log or linearly, a linear range's to 12
/// significant digits. Cost O(count).
fn range_values(min: f64, max: f64, count: usize, spacing: Spacing) -> Result<Vec<f64>, String> {
    if count == 0 || count > MAX_AXIS_VALUES {
        return Err(format!(
            "count must be in [1, {MAX_AXIS_VALUES}], got {count}"
        ));
    }
    let log = spacing == Spacing::Log;
    if !(min.is_finite() && max.is_finite() && max >= min && (min > 0.0 || !log)) {
        return Err(format!(
            "needs {}min <= max ({} spacing), got min = {min}, max = {max}",
            if log { "0 < " } else { "finite " },
            if log { "log" } else { "linear" }
        ));
    }
    // (b − a)·i/(n − 1), in this order: the values, and so the keys of stored
    // points, are bitwise those of every earlier version.
    let step = |a: f64, b: f64, i: usize| a + (b - a) * i as f64 / (count - 1) as f64;
    Ok(if count == 1 {
        vec![min]
    } else if log {
        let (a, b) = (min.ln(), max.ln());
        (0..count).map(|i| step(a, b, i).exp()).collect()
    } else {
        // To 12 significant digits, so that 0.6 + 0.3·5/6 is 0.85, as a user
        // writes it (and names it in a facet's folder), not 0.8500000000000001.
        (0..count)
            .map(|i| crate::number::round(step(min, max, i)))
            .collect()
    })
}

/// One axis of a spec, expanded: the field's path, how the spec names it in errors, and its
/// values in order.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisValues {
    /// The scene field (`capillary`, `vesicle.reduced_area`).
    pub path: String,
    /// How errors name it: `capillary` for a top-level axis, `axes.<path>` for one in `axes`.
    pub field: String,
    /// Its values.
    pub values: Vec<f64>,
}

/// What of the `stored` axes (a results folder's `spec.json`) the axes `here` no longer hold,
/// one phrase per axis: a path that is gone, or values that are not among this axis' values
/// (compared bit for bit, as the points' keys are). Empty when `here` only adds: under one
/// name a sweep's axes may only grow, so that no finished point is left out of its tables.
pub fn lost_values(stored: &[AxisValues], here: &[AxisValues]) -> Vec<String> {
    let mut out = Vec::new();
    for s in stored {
        let Some(h) = here.iter().find(|h| h.path == s.path) else {
            out.push(format!(
                "the axis {} ({} values stored) is gone",
                s.field,
                s.values.len()
            ));
            continue;
        };
        let lost: Vec<String> = s
            .values
            .iter()
            .filter(|v| !h.values.iter().any(|w| w.to_bits() == v.to_bits()))
            .map(|v| crate::number::show(*v))
            .collect();
        if !lost.is_empty() {
            let shown = lost.iter().take(4).cloned().collect::<Vec<_>>().join(", ");
            let more = if lost.len() > 4 { ", …" } else { "" };
            out.push(format!(
                "the axis {} drops {} of its {} stored values ({shown}{more})",
                h.field,
                lost.len(),
                s.values.len()
            ));
        }
    }
    out
}
