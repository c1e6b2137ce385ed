//! The Taylor–Green flow in closed form, as the figures need it (the paper's field maps and
//! bands, a point's trajectory figure): the stream function ψ (whose contours are the
//! streamlines), the flow speed |v∞|/(γ̇ℓ/π) and the flow-line curvature
//! κ_f = (v × (v·∇)v)/|v|³, the |κ_f| colour scale, and the drawing of the cells' streamlines. The flow is
//! v∞ = U (sin kx cos ky, −cos kx sin ky) with k = π/ℓ and U = γ̇ℓ/π
//! (`crates/solver/src/flows.rs`); everything here is in units of R and of that U.

use super::svg::{Chart, DResult, clip_to_box, line};
use plotters::prelude::*;
use std::f64::consts::PI;

/// ψ/(Uℓ/π) = sin(πx/ℓ) sin(πy/ℓ): v = (∂ψ/∂y, −∂ψ/∂x) with ψ = (U/k) sin kx sin ky.
pub fn stream_function(l: f64, x: f64, y: f64) -> f64 {
    let k = PI / l;
    (k * x).sin() * (k * y).sin()
}

/// |v∞|/U with U = γ̇ℓ/π: 1 at the middle of each cell edge, 0 at centres and corners.
pub fn speed_ratio(l: f64, x: f64, y: f64) -> f64 {
    let k = PI / l;
    let (sx, cx, sy, cy) = ((k * x).sin(), (k * x).cos(), (k * y).sin(), (k * y).cos());
    (sx * sx * cy * cy + cx * cx * sy * sy).sqrt()
}

/// Signed flow-line curvature κ_f (1/R) of the Taylor–Green flow, in closed form: with
/// v = U(s_x c_y, −c_x s_y), (v·∇)v = γ̇U (s_x c_x, s_y c_y), so
/// κ_f = k s_x s_y (c_x² + c_y²) / (s_x² c_y² + c_x² s_y²)^{3/2}, independent of γ̇ (a
/// streamline's shape does not depend on the flow's strength). Positive in cells whose vortex
/// turns anticlockwise (cell (0, 0)); `None` where v = 0 to rounding (vortex centres and corners), where it
/// is undefined — near a centre it grows like 1/r.
pub fn flow_line_curvature(l: f64, x: f64, y: f64) -> Option<f64> {
    let k = PI / l;
    let (sx, cx, sy, cy) = ((k * x).sin(), (k * x).cos(), (k * y).sin(), (k * y).cos());
    let q = sx * sx * cy * cy + cx * cx * sy * sy;
    // |v|/U below 1e-12: a centre or corner up to rounding (cos(π/2) is 6e-17, not 0).
    if q <= 1e-24 {
        return None;
    }
    Some(k * sx * sy * (cx * cx + cy * cy) / (q * q.sqrt()))
}

/// The closed streamline |ψ|/ψ_max = `level` (0 < level < 1) of cell (i, j), as a closed
/// polyline of `n` points. Along each ray from the vortex centre |ψ| = cos(kr cos φ)·cos(kr
/// sin φ) falls monotonically from 1 to 0 at the cell edge (both factors are positive and
/// decreasing there), so bisection on the ray finds the one crossing.
///
/// Cost: 60 bisection steps (120 sines) for each of the `n` rays, so a figure's 9 levels over a
/// few cells were most of `vesphase plot`'s time; the result is a function of its arguments
/// alone and every point figure of a sweep draws the same cells, so it is remembered
/// (`remembered`): the same bits, computed once per process.
pub fn streamline(l: f64, cell: (i64, i64), level: f64, n: usize) -> Vec<(f64, f64)> {
    remembered((l.to_bits(), cell, level.to_bits(), n), || {
        bisected_streamline(l, cell, level, n)
    })
}

/// The key of a remembered streamline: ℓ's and the level's bits, the cell and `n`.
type StreamlineKey = (u64, (i64, i64), u64, usize);

/// Remembered streamlines beyond this many are computed afresh (about 2 kB each at n = 120):
/// a bound on memory for a process drawing far-flung cells.
const REMEMBERED_STREAMLINES: usize = 4096;

/// `make()`'s streamline for `key`, from the process-wide memo when it has it.
fn remembered(key: StreamlineKey, make: impl FnOnce() -> Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    use std::collections::HashMap;
    use std::sync::{Mutex, OnceLock};
    static MEMO: OnceLock<Mutex<HashMap<StreamlineKey, Vec<(f64, f64)>>>> = OnceLock::new();
    let memo = MEMO.get_or_init(Default::default);
    if let Some(pts) = memo.lock().unwrap().get(&key) {
        return pts.clone();
    }
    let pts = make();
    let mut m = memo.lock().unwrap();
    if m.len() < REMEMBERED_STREAMLINES {
        m.insert(key, pts.clone());
    }
    pts
}

fn bisected_streamline(l: f64, cell: (i64, i64), level: f64, n: usize) -> Vec<(f64, f64)> {
    let (x0, y0) = ((cell.0 as f64 + 0.5) * l, (cell.1 as f64 + 0.5) * l);
    let mut pts: Vec<(f64, f64)> = (0..n)
        .map(|m| {
            let phi = 2.0 * PI * m as f64 / n as f64;
            let (c, s) = (phi.cos(), phi.sin());
            let r_edge = 0.5 * l / c.abs().max(s.abs());
            let (mut lo, mut hi) = (0.0, r_edge);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if stream_function(l, x0 + mid * c, y0 + mid * s).abs() > level {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let r = 0.5 * (lo + hi);
            (x0 + r * c, y0 + r * s)
        })
        .collect();
    if let Some(&p) = pts.first() {
        pts.push(p);
    }
    pts
}

/// Range of the |κ_f| colour scale (1/R), logarithmic: κ_f runs from 0 on the separatrices to
/// ∞ at a vortex centre (like 1/r) and at the corners, so a linear scale shows either the
/// centre or the rest. Below [`KAPPA_LO`] (flow lines straighter than a circle of radius
/// 100 R) is yellow; above [`KAPPA_HI`] (tighter than a circle of radius R, the vesicle's own
/// size — within about R of a centre) the scale is clipped (Fig. 1b, Fig. 3 bands).
pub const KAPPA_LO: f64 = 0.01;

/// Upper end of the |κ_f| scale (1/R); see [`KAPPA_LO`].
pub const KAPPA_HI: f64 = 1.0;

/// |κ_f| on the colour scale, in [0, 1].
pub fn curvature_scaled(kappa: f64) -> f64 {
    let k = kappa.abs();
    if k.is_nan() || k <= KAPPA_LO {
        return 0.0;
    }
    ((k / KAPPA_LO).log10() / (KAPPA_HI / KAPPA_LO).log10()).min(1.0)
}

/// Draws on `ch`, clipped to `bbox`, the streamlines |ψ| = 0.1 … 0.9 of every cell the box
/// touches (`n` points each), a cross at each visible vortex centre and the cell edges (the
/// separatrices, ψ = 0), in `stream_ink` and `edge_ink`.
pub fn draw_cells(
    ch: &mut Chart,
    l: f64,
    bbox: ((f64, f64), (f64, f64)),
    n: usize,
    stream_ink: RGBColor,
    edge_ink: RGBColor,
) -> DResult {
    let ((xa, ya), (xb, yb)) = bbox;
    let (i0, i1) = ((xa / l).floor() as i64, (xb / l).floor() as i64);
    let (j0, j1) = ((ya / l).floor() as i64, (yb / l).floor() as i64);
    for i in i0..=i1 {
        for j in j0..=j1 {
            for m in 1..=9 {
                let pts = streamline(l, (i, j), m as f64 / 10.0, n);
                for seg in clip_to_box(&pts, bbox) {
                    line(ch, seg, stream_ink.stroke_width(1))?;
                }
            }
            let (xc, yc) = ((i as f64 + 0.5) * l, (j as f64 + 0.5) * l);
            if xc > xa && xc < xb && yc > ya && yc < yb {
                ch.draw_series(std::iter::once(Cross::new(
                    (xc, yc),
                    5,
                    edge_ink.stroke_width(2),
                )))?;
            }
        }
    }
    for i in (i0 + 1)..=i1 {
        let x = i as f64 * l;
        line(ch, vec![(x, ya), (x, yb)], edge_ink.stroke_width(2))?;
    }
    for j in (j0 + 1)..=j1 {
        let y = j as f64 * l;
        line(ch, vec![(xa, y), (xb, y)], edge_ink.stroke_width(2))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use vesphase_solver::{Flow, FlowSpec};

    const L: f64 = 18.0;

    fn tg(rate: f64) -> Flow {
        Flow::new(&FlowSpec::TaylorGreen { vortex_size: L }, rate, (2.16, 9.0))
    }

    fn probe_points() -> Vec<(f64, f64)> {
        let mut v = Vec::new();
        for i in 0..13 {
            for j in 0..11 {
                // Off the lattice of centres and corners, across 2 × 2 cells.
                v.push((0.37 + i as f64 * 2.81, 0.53 + j as f64 * 3.29));
            }
        }
        v
    }

    #[test]
    fn stream_function_generates_the_solvers_velocity() {
        let (rate, h) = (17.0, 1e-6);
        let f = tg(rate);
        let scale = rate * L / PI * L / PI; // ψ = (U/k) ψ̂ with U = γ̇ℓ/π, 1/k = ℓ/π
        for (x, y) in probe_points() {
            let dpsi_dy =
                scale * (stream_function(L, x, y + h) - stream_function(L, x, y - h)) / (2.0 * h);
            let dpsi_dx =
                scale * (stream_function(L, x + h, y) - stream_function(L, x - h, y)) / (2.0 * h);
            let (vx, vy) = f.velocity(x, y);
            assert!((dpsi_dy - vx).abs() < 1e-6 * rate, "vx at ({x}, {y})");
            assert!((-dpsi_dx - vy).abs() < 1e-6 * rate, "vy at ({x}, {y})");
            let speed = vx.hypot(vy) / (rate * L / PI);
            assert!((speed - speed_ratio(L, x, y)).abs() < 1e-12);
        }
        // Extremes: 1 at an edge's middle, 0 at a centre.
        assert!((speed_ratio(L, 0.0, 9.0) - 1.0).abs() < 1e-12);
        assert!(speed_ratio(L, 9.0, 9.0) < 1e-12);
    }

    #[test]
    fn closed_form_curvature_matches_the_solvers_flow_line_curvature() {
        for rate in [0.5, 17.0, 40.5] {
            let f = tg(rate);
            for (x, y) in probe_points() {
                let want = f.flow_line_curvature(x, y).unwrap();
                let got = flow_line_curvature(L, x, y).unwrap();
                assert!(
                    (got - want).abs() <= 1e-10 * (1.0 + want.abs()),
                    "({x}, {y}): {got} vs {want}"
                );
            }
        }
        // Straight separatrices, 1/r near a centre, undefined at the centre itself.
        assert!(flow_line_curvature(L, 0.0, 5.0).unwrap().abs() < 1e-12);
        let r = 0.01;
        let k = flow_line_curvature(L, 9.0 + r, 9.0).unwrap();
        assert!((k * r - 1.0).abs() < 1e-3, "{k}");
        assert_eq!(flow_line_curvature(L, 9.0, 9.0), None);
        // Neighbouring cells turn the other way.
        assert!(flow_line_curvature(L, 20.0, 5.0).unwrap() < 0.0);
    }

    #[test]
    fn a_remembered_streamline_is_the_bisected_one_bit_for_bit() {
        for _ in 0..2 {
            for cell in [(0, 0), (-1, 2)] {
                let (a, b) = (
                    streamline(L, cell, 0.3, 40),
                    bisected_streamline(L, cell, 0.3, 40),
                );
                let bits = |v: &[(f64, f64)]| -> Vec<(u64, u64)> {
                    v.iter().map(|p| (p.0.to_bits(), p.1.to_bits())).collect()
                };
                assert_eq!(bits(&a), bits(&b));
            }
        }
    }

    #[test]
    fn streamlines_lie_on_their_level_and_close() {
        for cell in [(0, 0), (1, 0), (1, 1)] {
            for level in [0.1, 0.5, 0.9] {
                let pts = streamline(L, cell, level, 64);
                assert_eq!(pts.len(), 65);
                assert_eq!(pts[0], pts[64]);
                for &(x, y) in &pts {
                    assert!((stream_function(L, x, y).abs() - level).abs() < 1e-9);
                    assert!(x >= cell.0 as f64 * L && x <= (cell.0 + 1) as f64 * L);
                }
            }
        }
    }
}
