//! Every numerical knob of a run, in one place, with the reason for each default.

use crate::scene::Scene;
use serde::{Deserialize, Serialize};

/// The numerical parameters of one run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Numerics {
    /// Membrane nodes N.
    pub points: usize,
    /// Time step in the flow's time unit.
    pub dt: f64,
    /// 1: semi-implicit Euler; 2: SBDF2 (first step by order 1).
    pub order: u8,
    /// Restore A0 and L0 after every step.
    pub area_length_correction: bool,
    /// Redistribute the nodes to equal arclength when their spacing drifts apart.
    pub redistribute: bool,
    /// ... when the largest node spacing exceeds the smallest by this factor. Resampling costs a
    /// little area and length each time (about 1e-6 of the length for a 3:1 spacing ratio), so
    /// it is done only when needed: at 1.5 a λ = 10 Taylor–Green run at N = 32 that otherwise
    /// blows up (spacing ratio 7 after 35 time units) stays stable.
    pub redistribute_ratio: f64,
    /// Steps between samples sent to observers.
    pub output_every: usize,
    /// A run whose relative area error exceeds this fails: the membrane no longer represents
    /// the vesicle it started as. 5 % is far above any resolved run (1e-3 and below).
    pub max_area_error: f64,
    /// Same bound for the relative length error (inextensibility).
    pub max_length_error: f64,
    /// The orientation frame v∞(c)/|v∞(c)| is undefined below this fraction of γ̇R in |v∞(c)|:
    /// a centroid within about 0.01 R of a Taylor–Green vortex centre.
    pub frame_threshold: f64,
}

impl Numerics {
    /// The scene's resolution with the default bounds.
    pub fn from_scene(scene: &Scene) -> Self {
        Self {
            points: scene.resolution.points,
            dt: scene.resolution.dt,
            order: scene.resolution.order,
            area_length_correction: scene.resolution.area_length_correction,
            redistribute: scene.resolution.redistribute,
            redistribute_ratio: 1.5,
            output_every: scene.output.every,
            max_area_error: 0.05,
            max_length_error: 0.05,
            frame_threshold: 1e-2,
        }
    }
}
