//! Area and length correction (Kabacaoglu, Quaife & Biros, J. Comput. Phys. 357 (2018) 43, §3.3):
//! after a step, move the nodes the least along the normal that restores the initial area A0
//! and length L0.
//!
//! The first variations of area and length under a normal displacement δ n are
//! δA = ∮ δ ds and δL = ∮ c δ ds, so the smallest displacement that changes both is
//! δ = a + b c. Newton's method on (a, b) with the Jacobian
//! [[∮ ds, ∮ c ds], [∮ c ds, ∮ c² ds]] = [[L, 2π], [2π, ∮c² ds]] converges in 2–3 iterations
//! because the errors it removes are those of one step. On a circle the Jacobian is singular
//! (n and c n are parallel) and the minimum-norm solution is used.

use crate::curve::geometry::Geometry;
use crate::curve::spectral::Spectral;

/// Returns the corrected nodes and the number of Newton iterations, or `None` when the
/// correction does not converge in 8 iterations or would move a node by more than a tenth of
/// the mean node spacing: then the step's own errors are smaller than the harm a large normal
/// displacement b·c n does where the curvature is under-resolved (seen at N = 32 in
/// Taylor–Green at Ca = 17: an unguarded correction collapsed the membrane after 64 time units).
/// Cost: O(N log N) per iteration (one geometry evaluation).
pub fn restore_area_and_length(
    x0: &[f64],
    y0: &[f64],
    sp: &Spectral,
    area0: f64,
    length0: f64,
) -> Option<(Vec<f64>, Vec<f64>, usize)> {
    let (mut x, mut y) = (x0.to_vec(), y0.to_vec());
    let spacing = length0 / x0.len() as f64;
    for iter in 0..8 {
        let g = Geometry::new(&x, &y, sp);
        let (ra, rl) = (g.area() - area0, g.length() - length0);
        if ra.abs() <= 1e-12 * area0 && rl.abs() <= 1e-12 * length0 {
            let moved = (0..x.len())
                .map(|k| (x[k] - x0[k]).hypot(y[k] - y0[k]))
                .fold(0.0, f64::max);
            return (moved <= 0.1 * spacing).then_some((x, y, iter));
        }
        let h = g.h();
        let (mut j11, mut j12, mut j22) = (0.0, 0.0, 0.0);
        for k in 0..g.len() {
            let w = g.speed[k] * h;
            j11 += w;
            j12 += g.curvature[k] * w;
            j22 += g.curvature[k] * g.curvature[k] * w;
        }
        let (a, b) = solve_symmetric_2x2(j11, j12, j22, -ra, -rl);
        for k in 0..g.len() {
            let d = a + b * g.curvature[k];
            let (nx, ny) = g.normal(k);
            x[k] += d * nx;
            y[k] += d * ny;
        }
    }
    None
}

/// Minimum-norm solution of [[p, q], [q, r]] z = (u, v) (pseudo-inverse when nearly singular).
fn solve_symmetric_2x2(p: f64, q: f64, r: f64, u: f64, v: f64) -> (f64, f64) {
    let det = p * r - q * q;
    let scale = p * r + q * q;
    if det.abs() > 1e-10 * scale {
        return ((r * u - q * v) / det, (p * v - q * u) / det);
    }
    // Rank one: the matrix is ≈ s e eᵀ with e ∝ (p, q) (or (q, r)); solve along e.
    let (ex, ey) = if p.abs() >= r.abs() { (p, q) } else { (q, r) };
    let norm2 = ex * ex + ey * ey;
    let s = (p * ex * ex + 2.0 * q * ex * ey + r * ey * ey) / norm2;
    let t = (u * ex + v * ey) / (norm2.sqrt() * s);
    (t * ex / norm2.sqrt(), t * ey / norm2.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::shape::ellipse;

    #[test]
    fn restores_area_and_length_of_a_perturbed_shape() {
        let n = 64;
        let sp = Spectral::new(n);
        let (x, y) = ellipse(0.6, (0.0, 0.0), 0.2, n);
        let g0 = Geometry::new(&x, &y, &sp);
        // Inflate by 0.1 % and add a mode-3 wrinkle (node spacing ≈ 0.13, so moves ≤ 0.013).
        let xp: Vec<f64> = x
            .iter()
            .enumerate()
            .map(|(j, v)| v * 1.001 + 1e-3 * (3.0 * j as f64 * sp.wavenumber(1) * g0.h()).sin())
            .collect();
        let yp: Vec<f64> = y.iter().map(|v| v * 1.001).collect();
        let (xc, yc, iters) =
            restore_area_and_length(&xp, &yp, &sp, g0.area(), g0.length()).unwrap();
        let g = Geometry::new(&xc, &yc, &sp);
        assert!(
            (g.area() / g0.area() - 1.0).abs() < 1e-13
                && (g.length() / g0.length() - 1.0).abs() < 1e-13,
            "{iters} iterations"
        );
        assert!(iters <= 4, "{iters}");
        let moved = (0..n)
            .map(|j| (xc[j] - xp[j]).hypot(yc[j] - yp[j]))
            .fold(0.0, f64::max);
        assert!(moved < 5e-3, "correction moved a node by {moved}");
        // A perturbation that needs a large displacement is refused, not forced.
        let big: Vec<f64> = x.iter().map(|v| v * 1.2).collect();
        assert!(restore_area_and_length(&big, &y, &sp, g0.area(), g0.length()).is_none());
    }

    #[test]
    fn circle_is_rescaled() {
        let n = 32;
        let sp = Spectral::new(n);
        let (x, y) = ellipse(1.0, (0.0, 0.0), 0.0, n);
        let xp: Vec<f64> = x.iter().map(|v| v * 1.01).collect();
        let yp: Vec<f64> = y.iter().map(|v| v * 1.01).collect();
        let (xc, yc, _) = restore_area_and_length(
            &xp,
            &yp,
            &sp,
            std::f64::consts::PI,
            2.0 * std::f64::consts::PI,
        )
        .unwrap();
        for j in 0..n {
            assert!((xc[j] - x[j]).abs() < 1e-12 && (yc[j] - y[j]).abs() < 1e-12);
        }
    }
}
