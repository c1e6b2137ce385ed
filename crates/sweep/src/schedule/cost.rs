//! How long a point will take, to run the longest first so that the cores finish together.
//!
//! A point's cost is its expected steps × N³ (the scale of a step), ×1.2 with a double layer.
//! The expected steps come from the point's finished neighbours along the refinement axis where
//! it has some — a point added between two brackets ends is near a boundary, where labels are
//! slowest to settle, so the larger of its two nearest neighbours' step counts is the estimate
//! — and otherwise from the scene: its duration over its largest step (early stop makes most
//! points cheaper than this, all alike).

use crate::spec::Point;
use crate::spec::refine::RefineAxis;
use std::collections::HashMap;

/// A finished point and the steps it took.
pub struct Finished<'a> {
    pub point: &'a Point,
    pub steps: u64,
}

/// The finished points by their line along the refinement axis, each line's (value, steps):
/// built once per scheduling, so that costing P pending points against F finished ones takes
/// O(P + F) scene serialisations, not O(P·F).
pub struct Neighbours<'a> {
    axis: Option<&'a RefineAxis>,
    lines: HashMap<(u64, usize), Vec<(f64, u64)>>,
}

impl<'a> Neighbours<'a> {
    /// `finished` are the sweep's finished points, `axis` the refinement axis, if any.
    pub fn new(finished: &[Finished<'_>], axis: Option<&'a RefineAxis>) -> Self {
        let mut lines: HashMap<(u64, usize), Vec<(f64, u64)>> = HashMap::new();
        if let Some(a) = axis {
            for f in finished {
                lines
                    .entry(a.line_of(f.point))
                    .or_default()
                    .push((a.value(f.point), f.steps));
            }
        }
        Self { axis, lines }
    }

    /// The relative cost of `p` (see the module docs). Cost O(its line's length).
    pub fn estimate(&self, p: &Point) -> f64 {
        let s = &p.scene;
        let n = s.resolution.points as f64;
        let layer = if s.viscosity_ratio != 1.0 { 1.2 } else { 1.0 };
        let steps = self
            .neighbour_steps(p)
            .unwrap_or(s.duration / s.resolution.dt);
        steps * n.powi(3) * layer
    }

    /// The larger step count of `p`'s nearest finished neighbours below and above it along the
    /// axis (the same in every other field, start included); `None` without any.
    fn neighbour_steps(&self, p: &Point) -> Option<f64> {
        let axis = self.axis?;
        let x = axis.value(p);
        let row = self.lines.get(&axis.line_of(p))?;
        let (mut below, mut above): (Option<(f64, u64)>, Option<(f64, u64)>) = (None, None);
        for &(v, steps) in row {
            if v < x && below.is_none_or(|(b, _)| v > b) {
                below = Some((v, steps));
            } else if v > x && above.is_none_or(|(a, _)| v < a) {
                above = Some((v, steps));
            }
        }
        [below, above]
            .into_iter()
            .flatten()
            .map(|(_, steps)| steps as f64)
            .reduce(f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::scene_key;
    use vesphase_solver::Scene;

    fn point(ca: f64, lambda: f64) -> Point {
        let scene = Scene::from_json(&format!(
            r#"{{"flow": {{"kind": "shear"}}, "capillary": {ca}, "viscosity_ratio": {lambda},
                "vesicle": {{"reduced_area": 0.6, "center": [0, 0], "angle_deg": 45}},
                "duration": 100, "resolution": {{"preset": "fast"}}}}"#
        ))
        .unwrap();
        Point {
            key: scene_key(&scene),
            scene,
            start_index: 0,
            round: 1,
        }
    }

    #[test]
    fn a_point_between_finished_neighbours_costs_the_slower_of_them() {
        let (a, b, c, other_row) = (
            point(2.0, 2.0),
            point(2.0, 8.0),
            point(2.0, 16.0),
            point(4.0, 4.0),
        );
        let finished = [
            Finished {
                point: &a,
                steps: 3_000,
            },
            Finished {
                point: &b,
                steps: 50_000,
            },
            Finished {
                point: &c,
                steps: 90_000,
            },
            Finished {
                point: &other_row,
                steps: 1_000_000,
            },
        ];
        let lambda_axis = RefineAxis::viscosity_ratio();
        let costs = Neighbours::new(&finished, Some(&lambda_axis));
        let plain = Neighbours::new(&finished, None);
        let n3 = 32f64.powi(3) * 1.2;
        // Between λ = 2 and 8: the λ = 8 neighbour's 50,000 steps; the λ = 16 point and the
        // other row do not count.
        let mid = point(2.0, 4.0);
        assert_eq!(costs.estimate(&mid), 50_000.0 * n3);
        // Past the last finished point of its row: that one neighbour.
        assert_eq!(costs.estimate(&point(2.0, 32.0)), 90_000.0 * n3);
        // No neighbour in its row, or no refinement axis: duration / Δt.
        let lone = point(8.0, 4.0);
        let static_steps = 100.0 / lone.scene.resolution.dt;
        assert_eq!(costs.estimate(&lone), static_steps * n3);
        assert_eq!(plain.estimate(&mid), static_steps * n3);
        // The order it gives: the point beside the slow neighbours (50,000 steps) before the
        // lone one (duration / Δt = 20,000 at `fast`).
        assert_eq!(static_steps, 20_000.0);
        let mut pending = [&lone, &mid];
        pending.sort_by(|x, y| costs.estimate(y).total_cmp(&costs.estimate(x)));
        assert_eq!(pending[0].key, mid.key);
    }
}
