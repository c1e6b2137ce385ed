//! Measured quantities of the physics contract, per step: centre, dispersion, orientation θ,
//! tank-treading angle α, flow-line curvature, area and length errors, tension.
//!
//! θ is the angle from the imposed velocity direction at the centre to the main axis, modulo π;
//! α is the angle of the material marker about the centre, in the same rotated frame. The marker is
//! node 0 (the tip of the long axis at t = 0): nodes move with the membrane velocity and
//! arclength redistribution keeps node 0 in place ([`crate::curve::redistribute`]), so it stays one
//! material point. Both are unwrapped
//! every time step, where increments are far below the wrapping ambiguity (π/2 for θ, π for α).

use crate::curve::geometry::{Geometry, wrap_full_turn, wrap_half_turn};
use crate::flows::Flow;
use serde::{Deserialize, Serialize};

/// Unwrapping state carried from step to step (part of a checkpoint).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Monitor {
    last_theta: Option<f64>,
    theta_unwrapped: f64,
    last_alpha: Option<f64>,
    alpha_unwrapped: f64,
}

/// Orientation of the vesicle in the flow's frame at one instant; `None` where the frame is
/// undefined (|v∞(c)| too small).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angles {
    /// θ wrapped to (−π/2, π/2].
    pub theta: Option<f64>,
    /// θ unwrapped in time.
    pub theta_unwrapped: Option<f64>,
    /// α unwrapped in time.
    pub alpha_unwrapped: Option<f64>,
}

impl Monitor {
    /// Measures θ and α for the current geometry (`marker`: position of the material marker)
    /// and advances the unwrapping.
    pub fn update(
        &mut self,
        geom: &Geometry,
        marker: (f64, f64),
        centre: (f64, f64),
        flow: &Flow,
        frame_threshold: f64,
    ) -> Angles {
        let Some(frame) = flow.frame_angle(centre, frame_threshold) else {
            return Angles {
                theta: None,
                theta_unwrapped: None,
                alpha_unwrapped: None,
            };
        };
        let theta = wrap_half_turn(geom.main_axis_angle() - frame);
        let alpha = wrap_full_turn((marker.1 - centre.1).atan2(marker.0 - centre.0) - frame);
        self.theta_unwrapped = match self.last_theta {
            Some(last) => self.theta_unwrapped + wrap_half_turn(theta - last),
            None => theta,
        };
        self.alpha_unwrapped = match self.last_alpha {
            Some(last) => self.alpha_unwrapped + wrap_full_turn(alpha - last),
            None => alpha,
        };
        self.last_theta = Some(theta);
        self.last_alpha = Some(alpha);
        Angles {
            theta: Some(theta),
            theta_unwrapped: Some(self.theta_unwrapped),
            alpha_unwrapped: Some(self.alpha_unwrapped),
        }
    }
}

/// One row of a trajectory: what observers receive.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Steps taken.
    pub step: u64,
    /// Time in the flow's time unit.
    pub t: f64,
    /// Area centroid.
    pub cx: f64,
    /// Area centroid.
    pub cy: f64,
    /// |c − reference| (R); `None` for flows without a reference.
    pub dispersion: Option<f64>,
    /// Orientation θ in (−π/2, π/2] (radians).
    pub theta: Option<f64>,
    /// θ unwrapped (radians).
    pub theta_unwrapped: Option<f64>,
    /// Tank-treading angle α unwrapped (radians).
    pub alpha_unwrapped: Option<f64>,
    /// |A − A0|/A0.
    pub area_error: f64,
    /// |L − L0|/L0.
    pub length_error: f64,
    /// Curvature of the flow line through the centre (1/R); `None` where v∞(c) = 0.
    pub flow_curvature: Option<f64>,
    /// Arclength mean of σ in f = −κX_ssss + (σX_s)_s (not the Helfrich tension σ + 3κc²/2).
    pub mean_tension: f64,
    /// ν = 4πA/L² now.
    pub reduced_area: f64,
    /// Step size in the flow's time unit.
    pub dt: f64,
}

/// Builds the sample of the current geometry.
#[allow(clippy::too_many_arguments)]
pub fn sample(
    step: u64,
    t: f64,
    dt: f64,
    geom: &Geometry,
    angles: Angles,
    flow: &Flow,
    area0: f64,
    length0: f64,
    tension: &[f64],
) -> Sample {
    let (cx, cy) = geom.centroid();
    Sample {
        step,
        t,
        cx,
        cy,
        dispersion: flow.dispersion((cx, cy)),
        theta: angles.theta,
        theta_unwrapped: angles.theta_unwrapped,
        alpha_unwrapped: angles.alpha_unwrapped,
        area_error: (geom.area() - area0).abs() / area0,
        length_error: (geom.length() - length0).abs() / length0,
        flow_curvature: flow.flow_line_curvature(cx, cy),
        mean_tension: if tension.is_empty() {
            0.0
        } else {
            geom.mean(tension)
        },
        reduced_area: geom.reduced_area(),
        dt,
    }
}
