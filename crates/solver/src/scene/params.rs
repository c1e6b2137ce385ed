//! Every numerical knob of a run, in one place, with the reason for each default.

use crate::scene::Scene;
use crate::stepping::adaptive::Controller;
use serde::{Deserialize, Serialize};

/// The numerical parameters of one run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Numerics {
    /// Membrane nodes N.
    pub points: usize,
    /// Time step in the flow's time unit: the fixed step, or the largest adaptive one.
    pub dt: f64,
    /// Adaptive stepping ([`crate::stepping::adaptive`]); `None` for the fixed step `dt`.
    pub adaptive: Option<Controller>,
    /// 1: semi-implicit Euler; 2: SBDF2 (first step by order 1); 3: SBDF3 (first steps by
    /// orders 1 and 2).
    pub order: u8,
    /// Order 3: the weight θ of SBDF3's coefficients against SBDF2's (1: SBDF3).
    pub sbdf3_weight: f64,
    /// Restore A0 and L0 after every step.
    pub area_length_correction: bool,
    /// Redistribute the nodes to `redistribute_density` (by default the curvature density,
    /// not equal arclength) when their spacing drifts away from it.
    pub redistribute: bool,
    /// ... when the largest spacing measured against the density exceeds the smallest by this
    /// factor ([`crate::curve::redistribute::Density::spacing_ratio`]), and at most once every
    /// `redistribute_interval` steps. Resampling an under-resolved curve injects grid-scale
    /// noise, so it is done only when needed and bending is given time to damp the noise: too
    /// eager a trigger destabilises a run, none lets the nodes bunch until it blows up
    /// (docs/corner.md, "The redistribution trigger").
    pub redistribute_ratio: f64,
    /// The node density redistribution moves to, and against which the spacing ratio is
    /// measured ([`crate::curve::redistribute::Density`]).
    pub redistribute_density: crate::curve::redistribute::Density,
    /// Low-pass filter every resampled field after a redistribution
    /// ([`crate::curve::filter::low_pass`]).
    pub redistribute_filter: bool,
    /// Damp the top modes of the nodes after every step ([`crate::curve::filter::smooth`]).
    pub shape_filter: bool,
    /// Fewest steps between two redistributions.
    pub redistribute_interval: u64,
    /// Steps between samples sent to observers (a fixed step's `output.interval` in steps).
    pub output_every: usize,
    /// Adaptive stepping: samples at every multiple of this time, which the step is cut to
    /// land on (`output.interval`); `None` samples every `output_every` steps.
    pub output_interval: Option<f64>,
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
            adaptive: scene
                .resolution
                .tolerance
                .map(|tol| Controller::new(tol, scene.duration, scene.resolution.dt)),
            order: scene.resolution.order,
            sbdf3_weight: scene.resolution.sbdf3_weight.unwrap_or(1.0),
            area_length_correction: scene.resolution.area_length_correction,
            redistribute: scene.resolution.redistribute,
            redistribute_ratio: 2.0,
            redistribute_density: scene.resolution.redistribute_density,
            redistribute_filter: scene.resolution.redistribute_filter,
            shape_filter: scene.resolution.shape_filter,
            redistribute_interval: 200,
            output_every: match (scene.output.interval, scene.resolution.tolerance) {
                (Some(i), None) => (i / scene.resolution.dt).round() as usize,
                _ => scene.output.every,
            },
            output_interval: scene
                .output
                .interval
                .filter(|_| scene.resolution.tolerance.is_some()),
            max_area_error: 0.05,
            max_length_error: 0.05,
            frame_threshold: 1e-2,
        }
    }
}
