//! The Stokes double-layer potential on the membrane, dense 2N × 2N, used only when λ ≠ 1.
//!
//! D\[u\](x) = 1/π ∮ (r·n(y)) (r⊗r)/ρ⁴ u(y) ds(y), r = x − y, n outward (physics contract).
//! The kernel is smooth on a smooth curve; as y → x along the curve r·n(y) ≈ −½ c ρ², so its
//! diagonal limit is −(c/2) t⊗t / π, with c the curvature. The trapezoidal rule is then
//! spectrally accurate. With these signs D\[const\] = −const/2 on the curve.

use crate::curve::geometry::Geometry;
use crate::potentials::single_layer;
use faer::MatMut;
use faer::prelude::ReborrowMut;
use std::f64::consts::PI;

/// Writes D into `out` (2N × 2N), same layout as [`crate::potentials::single_layer::assemble`].
/// Cost O(N²) flops, no transcendental functions.
pub fn assemble(geom: &Geometry, mut out: MatMut<'_, f64>) {
    let n = geom.len();
    assert!(out.nrows() == 2 * n && out.ncols() == 2 * n);
    let h = geom.h();
    let (x, y) = (&geom.x[..], &geom.y[..]);
    let (mut kxx, mut kxy, mut kyy) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for j in 0..n {
        let w = h * geom.speed[j] / PI;
        let (nx, ny) = geom.normal(j);
        let (xj, yj) = (x[j], y[j]);
        for i in 0..n {
            let (rx, ry) = (x[i] - xj, y[i] - yj);
            let rho2 = rx * rx + ry * ry;
            let f = w * (rx * nx + ry * ny) / (rho2 * rho2);
            kxx[i] = f * rx * rx;
            kxy[i] = f * rx * ry;
            kyy[i] = f * ry * ry;
        }
        let c = -0.5 * w * geom.curvature[j];
        kxx[j] = c * geom.tx[j] * geom.tx[j];
        kxy[j] = c * geom.tx[j] * geom.ty[j];
        kyy[j] = c * geom.ty[j] * geom.ty[j];
        single_layer::write_node_columns(out.rb_mut(), j, 1.0, [&kxx, &kxy, &kyy]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::spectral::{Spectral, nodes};
    use faer::Mat;

    fn ellipse(n: usize) -> Geometry {
        let t = nodes(n);
        let x: Vec<f64> = t
            .iter()
            .map(|&t| 2.0 * t.cos() + 0.3 * (2.0 * t).sin())
            .collect();
        let y: Vec<f64> = t.iter().map(|&t| t.sin()).collect();
        Geometry::new(&x, &y, &Spectral::new(n))
    }

    fn apply(n: usize, u: impl Fn(f64) -> (f64, f64)) -> Vec<f64> {
        let g = ellipse(n);
        let mut d = Mat::<f64>::zeros(2 * n, 2 * n);
        assemble(&g, d.as_mut());
        let t = nodes(n);
        let v: Vec<f64> = t
            .iter()
            .map(|&t| u(t).0)
            .chain(t.iter().map(|&t| u(t).1))
            .collect();
        (0..2 * n)
            .map(|a| (0..2 * n).map(|b| d[(a, b)] * v[b]).sum())
            .collect()
    }

    #[test]
    fn constant_density_gives_minus_one_half() {
        let du = apply(64, |_| (1.5, -0.5));
        for i in 0..64 {
            assert!((du[i] + 0.75).abs() < 1e-12, "x at {i}: {}", du[i]);
            assert!(
                (du[i + 64] - 0.25).abs() < 1e-12,
                "y at {i}: {}",
                du[i + 64]
            );
        }
    }

    #[test]
    fn converges_exponentially_on_a_smooth_density() {
        let density = |t: f64| ((2.0 * t).cos(), t.sin() * t.cos().exp());
        let reference = apply(512, density);
        let error = |n: usize| {
            let d = apply(n, density);
            (0..n)
                .map(|i| {
                    (d[i] - reference[i * 512 / n])
                        .abs()
                        .max((d[i + n] - reference[512 + i * 512 / n]).abs())
                })
                .fold(0.0, f64::max)
        };
        let errs: Vec<f64> = [16, 32, 64, 128].iter().map(|&n| error(n)).collect();
        eprintln!("double layer errors N = 16, 32, 64, 128: {errs:?}");
        assert!(errs[1] < 1e-4, "{errs:?}");
        assert!(errs[2] < 1e-9, "{errs:?}");
        assert!(errs[3] < 1e-13, "{errs:?}");
        assert!(errs[0] > errs[1] && errs[1] > errs[2]);
    }
}
