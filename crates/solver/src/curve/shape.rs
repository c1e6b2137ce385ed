//! Initial shapes: an ellipse with exactly the requested reduced area, area π (R = 1),
//! long axis at a given angle.
//!
//! The ellipse is sampled uniformly in its angle parameter t, X(t) = (a cos t, b sin t): its
//! coordinates are single Fourier modes, so the discrete curve has the requested reduced area
//! and area to rounding at every N. (Nodes equispaced in arclength would crowd less at the tips,
//! but that parameterisation is not band-limited: at ν = 0.6 and N = 64 its reduced area is off
//! by about 1e-5, and at ν = 0.4 by 4e-4.) The uniform parameter puts more nodes where the
//! curvature is largest, which is where bending needs them.
use crate::curve::geometry::Geometry;
use crate::curve::spectral::{Spectral, nodes};
use std::f64::consts::PI;

/// Perimeter of the ellipse with semi-axes (a, b), by the trapezoidal rule on 256 nodes
/// (exponentially convergent; exact to rounding for aspect ratios below ~50).
fn ellipse_perimeter(a: f64, b: f64) -> f64 {
    let m = 256;
    let h = 2.0 * PI / m as f64;
    (0..m)
        .map(|j| (a * (j as f64 * h).sin()).hypot(b * (j as f64 * h).cos()))
        .sum::<f64>()
        * h
}

/// Aspect ratio q = a/b ≥ 1 of the ellipse of reduced area ν = 4πA/L², by bisection on
/// log q (ν decreases monotonically in q). ν must lie in (0, 1].
pub fn aspect_ratio_for(reduced_area: f64) -> f64 {
    assert!(
        reduced_area > 0.0 && reduced_area <= 1.0,
        "reduced area must be in (0, 1]"
    );
    if reduced_area >= 1.0 - 1e-15 {
        return 1.0;
    }
    let nu = |q: f64| {
        let (a, b) = (q.sqrt(), 1.0 / q.sqrt());
        let l = ellipse_perimeter(a, b);
        4.0 * PI * PI * a * b / (l * l)
    };
    let (mut lo, mut hi) = (0.0_f64, 12.0_f64); // log q; q = e^12 has ν ≈ 1e-5
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        // Adjacent doubles: every later step would leave 0.5 (lo + hi) where it is, so stop
        // (about 55 steps instead of 200, each 256 perimeter terms: most of a trivial run's
        // set-up). The result is bit for bit the 200-step one (a unit test below).
        if mid <= lo || mid >= hi {
            break;
        }
        if nu(mid.exp()) > reduced_area {
            lo = mid
        } else {
            hi = mid
        }
    }
    (0.5 * (lo + hi)).exp()
}

/// The nodes of an ellipse of reduced area `reduced_area` and area π, centred at `center`,
/// long axis at `angle` radians from the x-axis, counter-clockwise, node 0 at the tip of the
/// long axis (the material marker of the run). Cost O(N) after the aspect-ratio solve.
pub fn ellipse(
    reduced_area: f64,
    center: (f64, f64),
    angle: f64,
    n: usize,
) -> (Vec<f64>, Vec<f64>) {
    let q = aspect_ratio_for(reduced_area);
    let (a, b) = (q.sqrt(), 1.0 / q.sqrt());
    let (cs, sn) = (angle.cos(), angle.sin());
    let t = nodes(n);
    let x = t
        .iter()
        .map(|&t| center.0 + cs * a * t.cos() - sn * b * t.sin())
        .collect();
    let y = t
        .iter()
        .map(|&t| center.1 + sn * a * t.cos() + cs * b * t.sin())
        .collect();
    (x, y)
}

/// Half the long axis of the ellipse of reduced area ν and area π (in units of R).
pub fn semi_major_axis(reduced_area: f64) -> f64 {
    aspect_ratio_for(reduced_area).sqrt()
}

/// Convenience: the [`Geometry`] of [`ellipse`].
pub fn ellipse_geometry(reduced_area: f64, center: (f64, f64), angle: f64, n: usize) -> Geometry {
    let (x, y) = ellipse(reduced_area, center, angle, n);
    Geometry::new(&x, &y, &Spectral::new(n))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bisection run all its 200 steps, as it was before it stopped at adjacent doubles.
    fn two_hundred_steps(reduced_area: f64) -> f64 {
        let nu = |q: f64| {
            let (a, b) = (q.sqrt(), 1.0 / q.sqrt());
            let l = ellipse_perimeter(a, b);
            4.0 * PI * PI * a * b / (l * l)
        };
        let (mut lo, mut hi) = (0.0_f64, 12.0_f64);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if nu(mid.exp()) > reduced_area {
                lo = mid
            } else {
                hi = mid
            }
        }
        (0.5 * (lo + hi)).exp()
    }

    #[test]
    fn stopping_at_adjacent_doubles_changes_no_bit() {
        for nu in [0.05, 0.3, 0.6, 0.65, 0.7, 0.8, 0.9, 0.99, 0.999_999] {
            assert_eq!(
                aspect_ratio_for(nu).to_bits(),
                two_hundred_steps(nu).to_bits(),
                "ν = {nu}"
            );
        }
    }

    #[test]
    fn ellipse_matches_requested_reduced_area_and_unit_radius() {
        for &nu in &[0.4, 0.6, 0.8, 0.95, 1.0] {
            let g = ellipse_geometry(nu, (3.0, -1.0), 0.7, 128);
            assert!(
                (g.reduced_area() - nu).abs() < 1e-10,
                "ν = {nu}: {}",
                g.reduced_area()
            );
            assert!((g.area() - PI).abs() < 1e-10, "ν = {nu}: area {}", g.area());
            let (cx, cy) = g.centroid();
            assert!((cx - 3.0).abs() < 1e-10 && (cy + 1.0).abs() < 1e-10);
            if nu < 1.0 {
                assert!((g.main_axis_angle() - 0.7).abs() < 1e-10);
            }
        }
    }

    #[test]
    fn red_blood_cell_aspect_ratio() {
        // ν = 0.6: Ramanujan's perimeter π[3(a+b) − √((3a+b)(a+3b))] at a/b = 3.4533, ab = 1,
        // gives 8.1082 and ν = 4π²/L² = 0.6000 (to 4 digits).
        let q = aspect_ratio_for(0.6);
        assert!((q - 3.4533).abs() < 1e-3, "{q}");
    }
}
