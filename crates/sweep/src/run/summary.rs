//! `summary.json`: what one run (a sweep point's too) did and what it was labelled.

use super::digest::Digest;
use super::output::Outputs;
use serde::{Deserialize, Serialize};
use vesphase_classify::ensemble::EnsembleReport;
use vesphase_classify::{Dynamics, Migration};
use vesphase_solver::Scene;

/// How a run ended, as `summary.json` and `summary.csv` say it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointStatus {
    /// Reached its end.
    Completed,
    /// Stopped early: its labels were settled.
    Stopped,
    /// The solver failed (`reason` says why, with its numbers).
    Failed,
    /// Ctrl-C during a `vesphase run`, which keeps no checkpoint.
    Interrupted,
}

impl PointStatus {
    /// The serialized (snake_case) name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Completed => "completed",
            Self::Stopped => "stopped",
            Self::Failed => "failed",
            Self::Interrupted => "interrupted",
        }
    }
}

impl std::fmt::Display for PointStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// `summary.json` of one run (a sweep point's too).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PointSummary {
    /// The scene exactly as run.
    pub scene: Scene,
    /// How the run ended.
    pub status: PointStatus,
    /// Why it stopped or failed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Time steps taken.
    pub steps: u64,
    /// Final time in the flow's time unit.
    pub final_time: f64,
    /// Wall-clock seconds of the time loop (over all resumes).
    pub wall_seconds: f64,
    /// Steps per wall-clock second.
    pub steps_per_second: f64,
    /// Largest relative area error |A − A0|/A0 over the run.
    pub max_area_error: f64,
    /// Largest relative length error over the run.
    pub max_length_error: f64,
    /// Steps at which the area/length correction was refused (see the solver's `correction`).
    pub corrections_refused: u64,
    /// Steps after which the nodes were redistributed to equal arclength.
    #[serde(default)]
    pub redistributions: u64,
    /// Adaptive stepping: attempted steps rejected for exceeding the tolerance (0 at a fixed
    /// step).
    #[serde(default)]
    pub rejected_steps: u64,
    /// Adaptive stepping: area/length change per time unit that no Δt removes (the spatial
    /// discretisation's), as last measured; 0 where none showed.
    #[serde(default)]
    pub spatial_error_rate: f64,
    /// Adaptive stepping: steps taken above the tolerance because a smaller Δt did not reduce
    /// their error.
    #[serde(default)]
    pub uncontrolled_steps: u64,
    /// Solves of the implicit step by LU: every solve with `linear_solver: direct`; with
    /// `gmres` the refactorisations of its preconditioner.
    #[serde(default)]
    pub direct_solves: u64,
    /// `linear_solver: gmres`: GMRES iterations over all its solves.
    #[serde(default)]
    pub krylov_iterations: u64,
    /// Whether the double-layer operator was part of the model (λ ≠ 1).
    pub double_layer: bool,
    /// Which tension `mean_tension` in trajectory.csv holds.
    pub tension_convention: String,
    /// `inward`, `outward`, `none` (no net migration, bounded by `drift_bound`) or
    /// `undetermined`.
    pub migration: Migration,
    /// `tumbling`, `tank_treading` or `undetermined`; in Taylor–Green the regime while the
    /// vesicle orbits, before it reaches the centre.
    pub dynamics: Dynamics,
    /// Time at which the vesicle reached the vortex centre and stayed (Taylor–Green); none
    /// when it did not.
    #[serde(default)]
    pub centred_time: Option<f64>,
    /// Mean inclination θ (degrees) over the settled part, tank-treading only.
    pub mean_inclination_deg: Option<f64>,
    /// Time per half-turn of θ (flow time units), tumbling only.
    pub tumbling_period: Option<f64>,
    /// Turns of α per time unit, tank-treading only.
    pub tank_treading_frequency: Option<f64>,
    /// Trend of cycle-averaged dispersion (R per time unit): the drift rate.
    pub drift_rate: Option<f64>,
    /// Standard error of `drift_rate`, corrected for correlated cycle averages.
    pub drift_rate_stderr: Option<f64>,
    /// |drift_rate| / drift_rate_stderr: the drift's significance in standard errors.
    #[serde(default)]
    pub drift_sigmas: Option<f64>,
    /// The drift rate over the later half of the cycle averages (persistence).
    #[serde(default)]
    pub late_drift_rate: Option<f64>,
    /// Upper bound on the drift a `none` rests on, |rate| + 3 standard errors (R per time
    /// unit).
    #[serde(default)]
    pub drift_bound: Option<f64>,
    /// The rate threshold in force (R per time unit): a drift not faster is `none` however
    /// significant (the resolution's drift floor, or the user's negligible rate).
    #[serde(default)]
    pub rate_threshold: Option<f64>,
    /// Whether the classifier stopped the run before its duration.
    pub stopped_early: bool,
    /// Length and checksum of `trajectory.csv` and `shapes.csv` as the run left them: a
    /// re-launch trusts the point as done only if both files still hold exactly these bytes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Outputs<Digest>>,
    /// Steps at which the run resumed from a checkpoint (empty for a run in one go).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub resumed_from: Vec<u64>,
    /// Set when the run was continued past its scene's duration with a label undetermined
    /// there: from where, up to where, and why (`final_time` says how far it went,
    /// `stopped_early` whether its labels settled before `until`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub extension: Option<super::Extension>,
    /// The build that made this result ([`super::provenance`]); absent in results made before
    /// provenance.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub build: Option<super::provenance::Build>,
    /// The classifier's full verdict (a crowd's: its ensemble report).
    pub classification: serde_json::Value,
    /// A crowd's numbers (`run::suspension::crowd`): the ensemble, each vesicle, gaps and contacts;
    /// absent for one vesicle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crowd: Option<Box<CrowdSummary>>,
}

/// Which tension `mean_tension` in trajectory.csv holds.
pub const TENSION_CONVENTION: &str =
    "sigma of f = -kappa X_ssss + (sigma X_s)_s; Helfrich tension = sigma + 1.5 kappa c^2";

/// What a crowd point's `summary.json` holds beyond a one-vesicle point's.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CrowdSummary {
    /// The ensemble's labels and numbers.
    pub ensemble: EnsembleReport,
    /// Each vesicle's labels.
    pub vesicles: Vec<VesicleSummary>,
    /// The smallest gap over the run.
    pub min_gap: PairGap,
    /// Times a pair came closer than `run::suspension::crowd::CLOSE_GAP` (0.5 R) (counted once per approach, at the output
    /// steps).
    pub close_contacts: u64,
    /// Steps at which the repulsion acted.
    pub repulsion_steps: u64,
}

/// A gap between two vesicles.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct PairGap {
    /// Gap (R).
    pub gap: f64,
    /// The pair, as indices into the scene's `vesicles`.
    pub a: usize,
    /// The other of the pair.
    pub b: usize,
    /// When (flow time units).
    pub t: f64,
}

/// One vesicle of a suspension run, labelled.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct VesicleSummary {
    /// Index into the scene's `vesicles`.
    pub vesicle: usize,
    /// Its viscosity contrast.
    pub viscosity_ratio: f64,
    /// Migration label (from its own reference point).
    pub migration: Migration,
    /// Dynamics label.
    pub dynamics: Dynamics,
    /// Trend of its cycle-averaged dispersion (R per time unit), and its standard error.
    pub drift_rate: Option<f64>,
    /// Standard error of `drift_rate`.
    pub drift_rate_stderr: Option<f64>,
    /// Time per half-turn of θ, tumbling only.
    pub tumbling_period: Option<f64>,
    /// Mean inclination (degrees), tank-treading only.
    pub mean_inclination_deg: Option<f64>,
    /// Largest relative area and length errors over the run.
    pub max_area_error: f64,
    /// Largest relative length error.
    pub max_length_error: f64,
}
