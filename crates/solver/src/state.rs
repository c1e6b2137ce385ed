//! The solver's state between two steps: everything needed to continue a run bit for bit.
//! A checkpoint is this, serialised; observers receive it beside each [`crate::Sample`], so they
//! can save it without knowing the simulation that produced it.

use crate::measure::Monitor;
use serde::{Deserialize, Serialize};

/// Everything needed to continue a run bit for bit (a checkpoint is this, serialised).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// Steps taken.
    pub step: u64,
    /// Time in the flow's time unit.
    pub t: f64,
    /// Node x coordinates.
    pub x: Vec<f64>,
    /// Node y coordinates.
    pub y: Vec<f64>,
    /// Nodes one step back (second- and third-order schemes).
    pub previous: Option<(Vec<f64>, Vec<f64>)>,
    /// Nodes two steps back (third-order scheme only). Written only when present, so the
    /// checkpoints of first- and second-order runs are those they always were.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub previous2: Option<(Vec<f64>, Vec<f64>)>,
    /// Size of the accepted step before the last (time units; third-order scheme only, 0
    /// before its second step).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub dt_before_last: f64,
    /// Tension of the last step.
    pub tension: Vec<f64>,
    /// Area at t = 0.
    pub area0: f64,
    /// Length at t = 0.
    pub length0: f64,
    /// Angle unwrapping.
    pub monitor: Monitor,
    /// Largest relative area error so far.
    pub max_area_error: f64,
    /// Largest relative length error so far.
    pub max_length_error: f64,
    /// Steps at which the area/length correction was refused (did not converge, or would have
    /// moved a node by more than a tenth of the node spacing).
    #[serde(default)]
    pub corrections_refused: u64,
    /// Steps after which the nodes were redistributed to equal arclength.
    #[serde(default)]
    pub redistributions: u64,
    /// Step of the last redistribution.
    #[serde(default)]
    pub last_redistribution: u64,
    /// Size of the last accepted step (time units); 0 before the first.
    #[serde(default)]
    pub last_dt: f64,
    /// Adaptive stepping: the size of the next step to try (time units); 0 before the first.
    #[serde(default)]
    pub next_dt: f64,
    /// Adaptive stepping: attempted steps rejected for exceeding the tolerance.
    #[serde(default)]
    pub rejected_steps: u64,
    /// Adaptive stepping: the relative area/length change per time unit that does not fall
    /// with Δt (the spatial discretisation's; see [`crate::stepping::adaptive`]), as last measured; 0
    /// where none showed.
    #[serde(default)]
    pub spatial_error_rate: f64,
    /// Adaptive stepping: steps taken above the tolerance because a retry at a smaller Δt
    /// did not reduce the error (see [`Simulation::step`](crate::Simulation::step)).
    #[serde(default)]
    pub uncontrolled_steps: u64,
    /// Adaptive stepping: consecutive steps taken at the smallest step size.
    #[serde(default)]
    pub steps_at_min_dt: u64,
    /// `linear_solver: gmres`: the system whose LU preconditions the steps
    /// ([`crate::stepping::stepper::Anchor`]); `None` before the first step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub anchor: Option<crate::stepping::stepper::Anchor>,
    /// `linear_solver: gmres`: GMRES iterations over all solves (rejected attempts included).
    #[serde(default)]
    pub krylov_iterations: u64,
    /// Solves by LU: every solve with `direct`, and with `gmres` the refactorisations.
    #[serde(default)]
    pub direct_solves: u64,
}

/// Whether a step size is unset (serde: left out of checkpoints that do not need it).
fn is_zero(v: &f64) -> bool {
    *v == 0.0
}
