//! What the page shows of each point, read from the results folder: `summary.csv`'s rows (by
//! column name, extra columns kept), each point's `summary.json` (why it stopped, the
//! resolution), and `boundary.csv`'s brackets; and how the numbers are printed.

use std::collections::BTreeMap;
use std::io;
use std::path::Path;

use crate::plot::PhasePoint;
use crate::plot::svg::num;

/// A point's trajectory figure, in its folder.
pub const POINT_FIGURE: &str = "trajectory.svg";

/// A number to four significant digits, trailing zeros dropped (exponent form below 10⁻³ and
/// from 10⁶ up): 0.03722, −3.564e-4, 23.68, 250.
pub fn sig(v: f64) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e6).contains(&a) {
        let s = format!("{v:.3e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.')
        } else {
            m
        };
        return format!("{m}e{e}");
    }
    let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A key safe as a folder name and in a relative URL: hex hashes, or at most letters, digits,
/// `-` and `_`.
pub(crate) fn safe_key(key: &str) -> bool {
    !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
}

/// One point of the page: its row of `summary.csv` (by column name) and what its folder adds.
#[derive(Debug, Clone)]
pub struct PagePoint {
    /// summary.csv's row, column → text.
    pub row: BTreeMap<String, String>,
    /// The point as the map draws it.
    pub phase: PhasePoint,
    /// `reason` of its summary.json (why it stopped or failed).
    pub reason: Option<String>,
    /// The node count N it finished at.
    pub resolution: Option<u64>,
    /// The horizon its run aimed at (for "t = … of …"): the extension's end for an extended
    /// run, else the scene's duration.
    pub duration: Option<f64>,
    /// Whether `points/<key>/trajectory.svg` exists.
    pub figure: bool,
}

impl PagePoint {
    pub(crate) fn get(&self, col: &str) -> &str {
        self.row.get(col).map(|s| s.trim()).unwrap_or("")
    }
    pub(crate) fn num(&self, col: &str) -> Option<f64> {
        self.get(col).parse::<f64>().ok().filter(|v| v.is_finite())
    }
    /// The point's key (its folder's name).
    pub fn key(&self) -> &str {
        self.get("key")
    }
    /// The folder relative to the results root, `points/<key>/`.
    pub fn folder(&self) -> String {
        format!("points/{}/", self.key())
    }
    pub(crate) fn figure_path(&self) -> Option<String> {
        (self.figure && safe_key(self.key()))
            .then(|| format!("points/{}/{POINT_FIGURE}", self.key()))
    }
    /// `Ca = 2, λ = 3.2`, and the value of every further axis of a nested field
    /// (`vesicle.reduced_area = 0.8`: a `summary.csv` column named by a dotted path).
    pub(crate) fn title(&self) -> String {
        let mut t = format!(
            "Ca = {}, λ = {}",
            self.num("capillary")
                .map(num)
                .unwrap_or_else(|| self.get("capillary").into()),
            self.num("viscosity_ratio")
                .map(num)
                .unwrap_or_else(|| self.get("viscosity_ratio").into())
        );
        for (col, v) in self.row.iter().filter(|(c, _)| c.contains('.')) {
            t.push_str(&format!(", {col} = {}", v.trim()));
        }
        t
    }

    /// The drift in one line: rate ± standard error (significance), R per time unit; "—"
    /// without a rate.
    pub fn drift_text(&self) -> String {
        let Some(r) = self.num("drift_rate") else {
            return "—".into();
        };
        let mut t = sig(r);
        if let Some(e) = self.num("drift_rate_stderr") {
            t.push_str(&format!(" ± {}", sig(e)));
        }
        if let Some(z) = self.num("drift_sigmas") {
            t.push_str(&format!(" ({:.1}σ)", z));
        }
        t
    }

    /// The (field, label, value) rows the tooltip and the detail panel show: what the point
    /// is and its labels, the evidence of its migration, the numbers of its dynamics, how its
    /// run went, and where it is.
    pub fn details(&self) -> Vec<(&'static str, &'static str, String)> {
        let mut rows = vec![
            ("capillary", "Ca", self.sig_or_dash("capillary")),
            ("viscosity_ratio", "λ", self.sig_or_dash("viscosity_ratio")),
            ("migration", "migration", self.label("migration")),
            ("dynamics", "dynamics", self.label("dynamics")),
        ];
        rows.extend(self.migration_rows());
        rows.extend(self.dynamics_rows());
        rows.extend(self.crowd_rows());
        rows.extend(self.run_rows());
        rows.push(("key", "key", self.key().to_string()));
        rows.push(("folder", "folder", self.folder()));
        rows
    }

    /// A column's number to four significant digits ([`sig`]); `None` where it has none.
    fn sig(&self, col: &str) -> Option<String> {
        self.num(col).map(sig)
    }

    /// [`Self::sig`], or a dash.
    fn sig_or_dash(&self, col: &str) -> String {
        self.sig(col).unwrap_or_else(dash)
    }

    /// A label column as shown (`tank-treading`), or a dash where it is empty.
    fn label(&self, col: &str) -> String {
        let v = self.get(col);
        if v.is_empty() {
            dash()
        } else {
            v.replace('_', "-")
        }
    }

    /// The migration's evidence: the rate, its corrected standard error and significance,
    /// the later half's rate (persistence), the bound a `none` rests on and the threshold in
    /// force.
    fn migration_rows(&self) -> Vec<(&'static str, &'static str, String)> {
        let per = |v: String| format!("{v} R per time unit");
        let mut rows = vec![(
            "drift_rate",
            "drift rate",
            self.sig("drift_rate").map(per).unwrap_or_else(dash),
        )];
        if let Some(e) = self.sig("drift_rate_stderr") {
            rows.push(("drift_rate_stderr", "standard error", per(e)));
        }
        if let Some(z) = self.sig("drift_sigmas") {
            rows.push(("drift_sigmas", "significance", format!("{z} σ")));
        }
        if let Some(l) = self.sig("late_drift_rate") {
            rows.push(("late_drift_rate", "later half", per(l)));
        }
        if self.get("migration") == "none" {
            if let Some(b) = self.sig("drift_bound") {
                rows.push(("drift_bound", "bound", per(b)));
            }
        }
        if let Some(t) = self.sig("rate_threshold") {
            rows.push(("rate_threshold", "rate threshold", per(t)));
        }
        rows
    }

    /// The dynamics' numbers: the mean inclination (always for a tank-treader), the
    /// tank-treading frequency, the tumbling period (always for a tumbler).
    fn dynamics_rows(&self) -> Vec<(&'static str, &'static str, String)> {
        // A crowd's dynamics is a majority label: its numbers are per vesicle (summary.json).
        if self.num("vesicles").is_some() {
            return Vec::new();
        }
        let dynamics = self.get("dynamics");
        let incl = self.sig("mean_inclination_deg").map(|v| format!("{v}°"));
        let period = self.sig("tumbling_period");
        let freq = self.sig("tank_treading_frequency");
        let mut rows = Vec::new();
        if incl.is_some() || dynamics == "tank_treading" {
            rows.push(("inclination", "mean inclination", incl.unwrap_or_else(dash)));
        }
        if freq.is_some() {
            rows.push((
                "tank_treading_frequency",
                "tank-treading",
                format!("{} turns per time unit", freq.unwrap_or_default()),
            ));
        }
        if period.is_some() || dynamics == "tumbling" {
            rows.push((
                "tumbling_period",
                "tumbling period",
                period
                    .map(|p| format!("{p} per half-turn"))
                    .unwrap_or_else(dash),
            ));
        }
        rows
    }

    /// A crowd's numbers (`summary.csv`'s crowd columns, [`crate::tables::crowd`]): its
    /// vesicles and their fractions, each class's drift, the separation index, the spreading,
    /// the smallest gap and the close contacts. None for one vesicle.
    fn crowd_rows(&self) -> Vec<(&'static str, &'static str, String)> {
        let Some(m) = self.num("vesicles") else {
            return Vec::new();
        };
        let pct = |col: &str| {
            self.num(col)
                .map(|f| format!("{:.0} %", 100.0 * f))
                .unwrap_or_else(dash)
        };
        let mut rows = vec![
            ("vesicles", "vesicles", format!("{m}")),
            (
                "fractions",
                "in / out / none",
                format!(
                    "{} / {} / {}",
                    pct("fraction_inward"),
                    pct("fraction_outward"),
                    pct("fraction_none")
                ),
            ),
            ("fraction_tumbling", "tumbling", pct("fraction_tumbling")),
        ];
        const CLASSES: [(&str, &str); 4] = [
            ("class0", "class 0"),
            ("class1", "class 1"),
            ("class2", "class 2"),
            ("class3", "class 3"),
        ];
        for (k, label) in CLASSES {
            let Some(lambda) = self.num(&format!("{k}_viscosity_ratio")) else {
                break;
            };
            let rate = self.sig(&format!("{k}_drift_rate")).unwrap_or_else(dash);
            let err = self
                .sig(&format!("{k}_drift_rate_stderr"))
                .map(|e| format!(" ± {e}"))
                .unwrap_or_default();
            rows.push((
                k,
                label,
                format!("λ = {}: drift {rate}{err} R per time unit", sig(lambda)),
            ));
        }
        if let Some(x) = self.sig("separation_index") {
            rows.push(("separation_index", "separation index", format!("{x} σ")));
        }
        let spreading = match (self.sig("diffusivity"), self.sig("final_msd")) {
            (Some(d), _) => format!("D = {d} R² per time unit"),
            (None, Some(msd)) => format!("not linear; final MSD {msd} R²"),
            _ => dash(),
        };
        rows.push(("diffusivity", "spreading", spreading));
        rows.push((
            "min_gap",
            "smallest gap",
            self.sig("min_gap")
                .map(|g| format!("{g} R"))
                .unwrap_or_else(dash),
        ));
        rows.push((
            "close_contacts",
            "close contacts",
            self.get("close_contacts").to_string(),
        ));
        rows
    }

    /// How the run went: its status (early stop marked), why it stopped, the time reached of
    /// its duration, the resolution, and its start where the table gives one.
    fn run_rows(&self) -> Vec<(&'static str, &'static str, String)> {
        let mut status = self.label("status");
        if self.get("stopped_early") == "true" {
            status.push_str(" (early)");
        }
        let reason = self
            .reason
            .clone()
            .unwrap_or_else(|| match self.get("status") {
                "completed" => "ran its whole duration".into(),
                _ => dash(),
            });
        let extended = self
            .num("extended_from")
            .map(|f| format!(" (extended from t = {})", sig(f)))
            .unwrap_or_default();
        let time = match (self.num("final_time"), self.duration) {
            (Some(t), Some(d)) => format!("t = {} of {}{extended}", sig(t), sig(d)),
            (Some(t), None) => format!("t = {}", sig(t)),
            _ => dash(),
        };
        let resolution = self
            .resolution
            .map(|n| format!("N = {n} nodes"))
            .unwrap_or_else(dash);
        let mut rows = vec![
            ("status", "status", status),
            ("reason", "why it stopped", reason),
            ("time", "time reached", time),
            ("resolution", "resolution", resolution),
        ];
        let crowd = self.num("vesicles").is_some();
        if let (Some(x), Some(y), true) = (self.num("center_x"), self.num("center_y"), crowd) {
            // A crowd's vesicles are placed around the scene's centre, each at its own angle.
            rows.push((
                "start",
                "region centre",
                format!("({}, {})", num(x), num(y)),
            ));
        } else if let (Some(x), Some(y)) = (self.num("center_x"), self.num("center_y")) {
            let angle = self
                .num("angle_deg")
                .map(|a| format!(", {}°", num(a)))
                .unwrap_or_default();
            rows.push(("start", "start", format!("({}, {}){angle}", num(x), num(y))));
        }
        rows
    }
}

/// What a detail shows without a value.
fn dash() -> String {
    "—".to_string()
}

/// Reads a sweep's points for the page: summary.csv's rows (by column name, extra columns
/// kept) and each point's summary.json.
pub fn read_points(root: &Path) -> io::Result<Vec<PagePoint>> {
    read_points_from(root, root, &crate::plot::PlotAxes::default())
}

/// [`read_points`] of the table in `table_dir` (a facet's `facets/<label>/`), the points'
/// folders under `root`, placed on the map `axes`.
pub fn read_points_from(
    table_dir: &Path,
    root: &Path,
    axes: &crate::plot::PlotAxes,
) -> io::Result<Vec<PagePoint>> {
    if !table_dir.join("summary.csv").exists() {
        return Ok(Vec::new());
    }
    let phase = crate::plot::points_from_table(table_dir, axes)?;
    let mut r = csv::Reader::from_path(table_dir.join("summary.csv")).map_err(io::Error::other)?;
    let h = r.headers().map_err(io::Error::other)?.clone();
    let mut out = Vec::new();
    for (rec, phase) in r.records().zip(phase) {
        let rec = rec.map_err(io::Error::other)?;
        let row: BTreeMap<String, String> = h
            .iter()
            .zip(rec.iter())
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        let key = row.get("key").cloned().unwrap_or_default();
        let summary: Option<serde_json::Value> = safe_key(&key)
            .then(|| {
                std::fs::read_to_string(root.join("points").join(&key).join("summary.json")).ok()
            })
            .flatten()
            .and_then(|t| serde_json::from_str(&t).ok());
        let resolution = row
            .get("points")
            .and_then(|s| s.trim().parse::<u64>().ok())
            .or_else(|| {
                summary
                    .as_ref()?
                    .pointer("/scene/resolution/points")?
                    .as_u64()
            });
        out.push(PagePoint {
            reason: summary
                .as_ref()
                .and_then(|s| s.get("reason")?.as_str().map(String::from)),
            // The horizon it ran to: an extended run's, else the scene's duration.
            duration: summary.as_ref().and_then(|s| {
                s.pointer("/extension/until")
                    .or_else(|| s.pointer("/scene/duration"))?
                    .as_f64()
            }),
            resolution,
            row,
            phase,
            figure: false,
        });
    }
    Ok(out)
}
