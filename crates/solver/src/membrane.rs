//! Membrane mechanics: bending, tension and inextensibility as operators on nodal values.
//!
//! Traction jump (physics contract): f = −κ X_ssss + (σ X_s)_s, with σ the tension, the Lagrange
//! multiplier of local inextensibility X_s · u_s = 0. This is the tension-form of the paper's
//! Helfrich force (its eq. 2); the two differ by a tension-like term, σ_Helfrich = σ + (3/2)κc².
//! Every tension this crate reports is σ of the form above.
//!
//! Arclength derivatives are ∂_s = |X_α|⁻¹ ∂_α, spectral in α. The dense forms below are what
//! the implicit step assembles; the FFT forms are what everything else evaluates.

use crate::curve::geometry::Geometry;
use crate::curve::spectral::Spectral;
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};

/// Dense arclength derivative D_s = diag(1/|X_α|) Dα (N × N) into `out`, from the row-major
/// spectral matrix Dα. Cost O(N²).
pub fn arclength_derivative(geom: &Geometry, d_alpha: &[f64], out: &mut Mat<f64>) {
    let n = geom.len();
    let inv: Vec<f64> = geom.speed.iter().map(|w| 1.0 / w).collect();
    for k in 0..n {
        let col = out.col_as_slice_mut(k);
        for j in 0..n {
            col[j] = d_alpha[j * n + k] * inv[j];
        }
    }
}

/// Dense bending operator B = D_s⁴ (N × N) into `out`, with `scratch` for D_s²:
/// −κ B X is the bending force of each coordinate. Cost: two N × N × N products, 4N³ flops,
/// sequential.
pub fn bending_matrix(ds: &Mat<f64>, scratch: &mut Mat<f64>, out: &mut Mat<f64>) {
    matmul(
        scratch.as_mut(),
        Accum::Replace,
        ds.as_ref(),
        ds.as_ref(),
        1.0,
        Par::Seq,
    );
    matmul(
        out.as_mut(),
        Accum::Replace,
        scratch.as_ref(),
        scratch.as_ref(),
        1.0,
        Par::Seq,
    );
}

/// ∂_s f at the nodes, by FFT.
pub fn d_s(geom: &Geometry, sp: &Spectral, f: &[f64]) -> Vec<f64> {
    sp.derivative(f, 1)
        .iter()
        .zip(&geom.speed)
        .map(|(d, w)| d / w)
        .collect()
}

/// Bending force −κ X_ssss (κ = 1) of the curve itself, by FFT. Cost O(N log N).
pub fn bending_force(geom: &Geometry, sp: &Spectral) -> (Vec<f64>, Vec<f64>) {
    let mut fx = geom.x.clone();
    let mut fy = geom.y.clone();
    for _ in 0..4 {
        fx = d_s(geom, sp, &fx);
        fy = d_s(geom, sp, &fy);
    }
    (
        fx.iter().map(|v| -v).collect(),
        fy.iter().map(|v| -v).collect(),
    )
}

/// Tension force (σ X_s)_s, by FFT. Cost O(N log N).
pub fn tension_force(geom: &Geometry, sp: &Spectral, sigma: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let sx: Vec<f64> = sigma.iter().zip(&geom.tx).map(|(s, t)| s * t).collect();
    let sy: Vec<f64> = sigma.iter().zip(&geom.ty).map(|(s, t)| s * t).collect();
    (d_s(geom, sp, &sx), d_s(geom, sp, &sy))
}

/// Surface divergence X_s · u_s of a nodal velocity field, by FFT. Zero for an inextensible motion.
pub fn surface_divergence(geom: &Geometry, sp: &Spectral, ux: &[f64], uy: &[f64]) -> Vec<f64> {
    let dx = d_s(geom, sp, ux);
    let dy = d_s(geom, sp, uy);
    (0..geom.len())
        .map(|j| geom.tx[j] * dx[j] + geom.ty[j] * dy[j])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::spectral::nodes;

    #[test]
    fn circle_forces() {
        // Circle of radius r: X_ssss = X/r⁴, so −X_ssss points inward with magnitude 1/r³;
        // (σ X_s)_s with constant σ is σ X_ss = −σ n / r.
        let (n, r) = (32, 1.7);
        let sp = Spectral::new(n);
        let t = nodes(n);
        let x: Vec<f64> = t.iter().map(|&t| r * t.cos()).collect();
        let y: Vec<f64> = t.iter().map(|&t| r * t.sin()).collect();
        let g = Geometry::new(&x, &y, &sp);
        let (bx, by) = bending_force(&g, &sp);
        let (tx, ty) = tension_force(&g, &sp, &vec![2.0; n]);
        for j in 0..n {
            assert!(
                (bx[j] + x[j] / r.powi(4)).abs() < 1e-11
                    && (by[j] + y[j] / r.powi(4)).abs() < 1e-11
            );
            assert!(
                (tx[j] + 2.0 * x[j] / (r * r)).abs() < 1e-11
                    && (ty[j] + 2.0 * y[j] / (r * r)).abs() < 1e-11
            );
        }
        // A rigid rotation is inextensible.
        let div = surface_divergence(&g, &sp, &y.iter().map(|v| -v).collect::<Vec<_>>(), &x);
        assert!(div.iter().all(|d| d.abs() < 1e-12));
    }

    #[test]
    fn dense_bending_equals_fft_bending_on_an_ellipse() {
        let n = 48;
        let sp = Spectral::new(n);
        let t = nodes(n);
        let x: Vec<f64> = t.iter().map(|&t| 1.8 * t.cos()).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| 0.6 * t.sin() + 0.1 * (3.0 * t).cos())
            .collect();
        let g = Geometry::new(&x, &y, &sp);
        let (mut ds, mut scratch, mut b) = (Mat::zeros(n, n), Mat::zeros(n, n), Mat::zeros(n, n));
        arclength_derivative(&g, &sp.derivative_matrix(), &mut ds);
        bending_matrix(&ds, &mut scratch, &mut b);
        let (fx, _) = bending_force(&g, &sp);
        let scale = fx.iter().map(|v| v.abs()).fold(0.0, f64::max);
        for j in 0..n {
            let dense: f64 = (0..n).map(|k| b[(j, k)] * x[k]).sum();
            assert!(
                (dense + fx[j]).abs() < 1e-10 * scale,
                "{j}: {dense} vs {}",
                -fx[j]
            );
        }
    }

    #[test]
    fn forces_of_a_closed_membrane_sum_to_zero() {
        // ∮ f ds = 0 exactly for both force terms (they are arclength derivatives).
        let n = 64;
        let sp = Spectral::new(n);
        let t = nodes(n);
        let x: Vec<f64> = t.iter().map(|&t| 2.0 * t.cos()).collect();
        let y: Vec<f64> = t.iter().map(|&t| t.sin() * (1.0 + 0.2 * t.cos())).collect();
        let g = Geometry::new(&x, &y, &sp);
        let sigma: Vec<f64> = t.iter().map(|&t| 1.0 + (2.0 * t).sin()).collect();
        let (bx, by) = bending_force(&g, &sp);
        let (tx, ty) = tension_force(&g, &sp, &sigma);
        let total = |f: &[f64]| f.iter().zip(&g.speed).map(|(a, w)| a * w).sum::<f64>() * g.h();
        for f in [&bx, &by, &tx, &ty] {
            assert!(total(f).abs() < 1e-10, "{}", total(f));
        }
    }
}
