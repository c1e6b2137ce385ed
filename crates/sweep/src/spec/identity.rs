//! Which sweep a results folder holds: the fields of a sweep file that decide its points'
//! results (compared with the folder's stored `spec.json` before anything runs), and how its
//! generated axis values are rounded (which decides its points' keys).

use super::SweepSpec;
use serde::{Deserialize, Serialize};

impl SweepSpec {
    /// How this spec differs from `stored` in what decides its points' results; empty when they
    /// are the same sweep. Each entry names the field. Every field of the sweep file takes
    /// part except [`NOT_RESULT_FIELDS`] — so a field added later decides results until it is
    /// listed there on purpose.
    pub fn identity_differences(&self, stored: &SweepSpec) -> Vec<String> {
        let identity = |s: &SweepSpec| {
            let mut v = serde_json::to_value(s).unwrap_or_default();
            if let Some(o) = v.as_object_mut() {
                o.retain(|k, _| !NOT_RESULT_FIELDS.contains(&k.as_str()));
            }
            v
        };
        let (here, there) = (identity(self), identity(stored));
        let null = serde_json::Value::Null;
        let keys: std::collections::BTreeSet<&String> = here
            .as_object()
            .into_iter()
            .chain(there.as_object())
            .flat_map(|o| o.keys())
            .collect();
        let mut d = Vec::new();
        for k in keys {
            let (a, b) = (here.get(k).unwrap_or(&null), there.get(k).unwrap_or(&null));
            if a == b {
                continue;
            }
            if k == "base" {
                let mut fields = Vec::new();
                differing_fields("base", a, b, &mut fields);
                d.push(format!("{} differ", fields.join(", ")));
            } else {
                d.push(format!("{k}: {a} here, {b} stored"));
            }
        }
        d
    }
}

/// The fields of a sweep file that decide no point's result: the axes and `refine` (they may
/// add points: a sweep's axes may grow), the map (how it is drawn), and `checkpoint_every` and
/// `claim_timeout` (how it is run), and `point_figures` (what is drawn).
pub const NOT_RESULT_FIELDS: [&str; 8] = [
    "capillary",
    "viscosity_ratio",
    "axes",
    "map",
    "refine",
    "checkpoint_every",
    "claim_timeout",
    "point_figures",
];

/// Dotted paths at which two JSON values differ (objects compared key by key).
fn differing_fields(
    path: &str,
    a: &serde_json::Value,
    b: &serde_json::Value,
    out: &mut Vec<String>,
) {
    match (a, b) {
        (serde_json::Value::Object(x), serde_json::Value::Object(y)) => {
            let mut keys: Vec<&String> = x.keys().chain(y.keys()).collect();
            keys.sort();
            keys.dedup();
            for k in keys {
                let null = serde_json::Value::Null;
                differing_fields(
                    &format!("{path}.{k}"),
                    x.get(k).unwrap_or(&null),
                    y.get(k).unwrap_or(&null),
                    out,
                );
            }
        }
        _ if a != b => out.push(format!("{path} ({a} here, {b} stored)")),
        _ => {}
    }
}

/// How a sweep's axis values are rounded before they enter its scenes, and so which keys its
/// points have ([`crate::number`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AxisRounding {
    /// Every axis value — a list's, a log or linear range's, a refinement's midpoint — to
    /// 12 significant digits: `0.01`, not `exp(ln 0.01) = 0.010000000000000004`. Every new
    /// results folder's.
    #[default]
    TwelveDigits,
    /// Linear ranges only, as vesphase did before it recorded this field: the rounding of
    /// a results folder whose `spec.json` names none, kept so that its points keep their keys
    /// and a sweep resumes them rather than running them again.
    LinearOnly,
}

impl AxisRounding {
    /// A generated or listed axis value `x` as this rounding enters it into a scene: to 12
    /// significant digits ([`crate::number::round`]), or as it is for
    /// [`AxisRounding::LinearOnly`] (whose linear ranges are rounded where they are made).
    pub fn apply(self, x: f64) -> f64 {
        match self {
            AxisRounding::TwelveDigits => crate::number::round(x),
            AxisRounding::LinearOnly => x,
        }
    }
}

impl SweepSpec {
    /// The spec's rounding of axis values (twelve digits unless it says otherwise).
    pub fn rounding(&self) -> AxisRounding {
        self.axis_rounding.unwrap_or_default()
    }

    /// The spec as a results folder's stored `spec.json` means it: one that names no rounding
    /// was written before vesphase rounded log values, so its points were made with
    /// [`AxisRounding::LinearOnly`].
    pub fn as_stored(mut self) -> Self {
        self.axis_rounding.get_or_insert(AxisRounding::LinearOnly);
        self
    }

    /// This spec (a sweep file) about to run into a folder whose stored spec is `stored`: a
    /// file that names no rounding takes the folder's (twelve digits for a new folder), so
    /// that an existing folder's points keep their keys. Whether the expansion changed.
    pub fn adopt_rounding(&mut self, stored: Option<&SweepSpec>) -> bool {
        if self.axis_rounding.is_some() {
            return false;
        }
        let r = stored.map_or(AxisRounding::default(), |s| s.rounding());
        self.axis_rounding = Some(r);
        r != AxisRounding::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPEC: &str = r#"{"name": "r", "base": {"flow": {"kind": "taylor_green", "vortex_size": 18},
        "vesicle": {"reduced_area": 0.6, "center": [4.5, 9.0]}, "duration": 1,
        "resolution": {"points": 16, "dt": 0.01, "order": 1}},
        "capillary": {"min": 0.01, "max": 80, "count": 8}, "viscosity_ratio": [1]}"#;

    #[test]
    fn log_values_are_rounded_unless_the_folder_predates_it() {
        let (spec, grid) = SweepSpec::from_json(SPEC).unwrap();
        assert_eq!(spec.rounding(), AxisRounding::TwelveDigits);
        let ca: Vec<f64> = grid.iter().map(|p| p.scene.capillary_or_zero()).collect();
        // exp(ln 0.01 + i/7 · ln 8000) to 12 digits; the ends are as written.
        assert_eq!((ca[0], ca[7]), (0.01, 80.0));
        assert_eq!(ca[1], 0.0361064078764);
        // A stored spec.json without the field means the unrounded values: its keys stay.
        let old = spec.clone().as_stored();
        assert_eq!(old.rounding(), AxisRounding::LinearOnly);
        let old_grid = old.points().unwrap();
        let raw = old_grid[0].scene.capillary_or_zero();
        assert_eq!(raw, (0.01f64.ln()).exp());
        assert_ne!(old_grid[0].key, grid[0].key);
        // A sweep file naming none takes the folder's rounding, and says the grid changed.
        let mut file = spec.clone();
        assert!(file.adopt_rounding(Some(&old)));
        assert_eq!(file.points().unwrap()[0].key, old_grid[0].key);
        let mut new = spec.clone();
        assert!(!new.adopt_rounding(None));
        assert_eq!(new.axis_rounding, Some(AxisRounding::TwelveDigits));
        // A file that names a rounding other than the folder's is another sweep.
        assert_eq!(
            new.identity_differences(&old).len(),
            1,
            "{:?}",
            new.identity_differences(&old)
        );
    }
}
