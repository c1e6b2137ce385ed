//! The Stokes single-layer potential on the membrane, assembled as a dense 2N × 2N matrix.
//!
//! S\[f\](x) = 1/(4π η0) ∮ (−log ρ I + r⊗r/ρ²) f(y) ds(y), r = x − y, ρ = |r| (physics contract,
//! "Membrane force and flow"; η0 = 1). The log term uses Kress's rule ([`crate::potentials::log_quadrature`]);
//! r⊗r/ρ² is bounded and smooth, with diagonal limit t⊗t, and uses the trapezoidal rule.
//!
//! Layout: unknown index j is the x-component at node j, N + j the y-component; the matrix
//! maps nodal force densities (force per length) to nodal velocities.

use crate::curve::geometry::Geometry;
use crate::potentials::log_quadrature::LogQuadrature;
use faer::MatMut;
use faer::prelude::ReborrowMut;
use std::f64::consts::PI;

/// Writes S into `out` (2N × 2N). Cost: N(N − 1)/2 logarithms and O(N²) flops.
///
/// S = K diag(w), w_j = |X_α(j)| h/(4π), with K symmetric in the two nodes: −log ρ, r⊗r/ρ² and
/// Kress's weight R_m (m = (i − j) mod N, R_m = R_{N−m}) do not change when i and j swap. So
/// each pair is evaluated once, when column j < i is written, and read back for column i.
pub fn assemble(geom: &Geometry, quad: &LogQuadrature, mut out: MatMut<'_, f64>) {
    let n = geom.len();
    assert_eq!(quad.len(), n);
    assert!(out.nrows() == 2 * n && out.ncols() == 2 * n);
    let h = geom.h();
    let scale = 1.0 / (4.0 * PI);
    let (x, y) = (&geom.x[..], &geom.y[..]);
    // K's three blocks without w: column j at [j n .. (j + 1) n], rows i > j evaluated there,
    // rows i < j copied from column i.
    let mut kxx = vec![0.0; n * n];
    let mut kxy = vec![0.0; n * n];
    let mut kyy = vec![0.0; n * n];
    for j in 0..n {
        let (xj, yj) = (x[j], y[j]);
        let c = j * n;
        for i in j + 1..n {
            let m = i - j;
            let (rx, ry) = (x[i] - xj, y[i] - yj);
            let rho2 = rx * rx + ry * ry;
            let inv = h / rho2;
            // −log ρ = −½ log(4 sin²) − ½ [log ρ² − log(4 sin²)].
            let g = -0.5 * quad.weights[m] - 0.5 * h * (rho2.ln() - quad.log_four_sin2[m]);
            kxx[c + i] = g + inv * rx * rx;
            kxy[c + i] = inv * rx * ry;
            kyy[c + i] = g + inv * ry * ry;
        }
        for i in 0..j {
            kxx[c + i] = kxx[i * n + j];
            kxy[c + i] = kxy[i * n + j];
            kyy[c + i] = kyy[i * n + j];
        }
        // The diagonal: Kress's weight R_0 and −log |X_α|, and r⊗r/ρ² → t⊗t.
        let (tx, ty) = (geom.tx[j], geom.ty[j]);
        let g = -0.5 * quad.weights[0] - h * geom.speed[j].ln();
        kxx[c + j] = g + h * tx * tx;
        kxy[c + j] = h * tx * ty;
        kyy[c + j] = g + h * ty * ty;
        // Column j holds the response to a unit x-force at node j, column N + j to a y-force.
        let w = scale * geom.speed[j];
        write_node_columns(
            out.rb_mut(),
            j,
            w,
            [&kxx[c..c + n], &kxy[c..c + n], &kyy[c..c + n]],
        );
    }
}

/// Writes node j's kernel blocks, scaled by `w`, into a layer matrix in the layout above
/// (both layers share it): column j is [w k_xx; w k_xy], the response to an x-force at node j,
/// and column N + j is [w k_xy; w k_yy]. Cost O(N).
pub(crate) fn write_node_columns(
    mut out: MatMut<'_, f64>,
    j: usize,
    w: f64,
    [kxx, kxy, kyy]: [&[f64]; 3],
) {
    let n = kxx.len();
    let (left, right) = out.rb_mut().split_at_col_mut(n);
    for (mut block, (top, bottom)) in [(left, (kxx, kxy)), (right, (kxy, kyy))] {
        let col = block
            .rb_mut()
            .col_mut(j)
            .try_as_col_major_mut()
            .unwrap()
            .as_slice_mut();
        for i in 0..n {
            col[i] = w * top[i];
            col[n + i] = w * bottom[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::spectral::{Spectral, nodes};
    use faer::Mat;

    /// Ellipse with semi-axes (2, 1) and the smooth density f = (cos 3α + 0.5, sin α · e^{cos α}).
    fn single_layer_on_ellipse(n: usize) -> (Vec<f64>, Vec<f64>) {
        let t = nodes(n);
        let x: Vec<f64> = t.iter().map(|&t| 2.0 * t.cos()).collect();
        let y: Vec<f64> = t.iter().map(|&t| t.sin()).collect();
        let g = Geometry::new(&x, &y, &Spectral::new(n));
        let mut s = Mat::<f64>::zeros(2 * n, 2 * n);
        assemble(&g, &LogQuadrature::new(n), s.as_mut());
        let f: Vec<f64> = t
            .iter()
            .map(|&t| (3.0 * t).cos() + 0.5)
            .chain(t.iter().map(|&t| t.sin() * t.cos().exp()))
            .collect();
        let u: Vec<f64> = (0..2 * n)
            .map(|a| (0..2 * n).map(|b| s[(a, b)] * f[b]).sum())
            .collect();
        (u[..n].to_vec(), u[n..].to_vec())
    }

    /// Punctured trapezoidal rule (singular node dropped): what Kress's rule replaces.
    fn trapezoidal_on_ellipse(n: usize) -> Vec<f64> {
        let t = nodes(n);
        let h = 2.0 * PI / n as f64;
        (0..n)
            .map(|i| {
                let (xi, yi) = (2.0 * t[i].cos(), t[i].sin());
                let mut u = 0.0;
                for j in (0..n).filter(|&j| j != i) {
                    let (rx, ry) = (xi - 2.0 * t[j].cos(), yi - t[j].sin());
                    let rho2 = rx * rx + ry * ry;
                    let w = (4.0 * t[j].sin().powi(2) + t[j].cos().powi(2)).sqrt() * h / (4.0 * PI);
                    let (fx, fy) = ((3.0 * t[j]).cos() + 0.5, t[j].sin() * t[j].cos().exp());
                    u += w * ((-0.5 * rho2.ln() + rx * rx / rho2) * fx + rx * ry / rho2 * fy);
                }
                u
            })
            .collect()
    }

    #[test]
    fn converges_exponentially_and_beats_the_trapezoidal_rule() {
        let (reference, _) = single_layer_on_ellipse(512);
        let error = |n: usize| {
            let (ux, _) = single_layer_on_ellipse(n);
            (0..n)
                .map(|i| (ux[i] - reference[i * 512 / n]).abs())
                .fold(0.0, f64::max)
        };
        let errs: Vec<f64> = [16, 32, 64, 128].iter().map(|&n| error(n)).collect();
        eprintln!("single layer errors N = 16, 32, 64, 128: {errs:?}");
        assert!(errs[0] < 1e-2, "{errs:?}");
        assert!(errs[1] < 1e-5, "{errs:?}");
        assert!(errs[2] < 1e-11, "{errs:?}");
        assert!(errs[3] < 1e-13, "{errs:?}");
        let trap = trapezoidal_on_ellipse(64);
        let trap_err = (0..64)
            .map(|i| (trap[i] - reference[i * 8]).abs())
            .fold(0.0, f64::max);
        eprintln!("punctured trapezoidal error at N = 64: {trap_err:e}");
        assert!(
            trap_err > 1e6 * errs[2],
            "trapezoidal {trap_err:e} vs Kress {:e}",
            errs[2]
        );
    }
}
