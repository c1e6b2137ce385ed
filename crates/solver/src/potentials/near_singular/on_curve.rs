//! The on-curve (m = 0) value of the near zone: the exterior limit of S and D at the closest
//! point α0, as rows acting on the source's nodal density.

use super::{Rows, SourceCurve};
use rustfft::num_complex::Complex64;
use std::f64::consts::PI;

/// Value at τ of the trigonometric cardinal function of node 0 on N nodes (Nyquist mode split):
/// e_0(τ) = (1/N)[1 + 2 Σ_{0<m<N/2} cos mτ + cos (N/2)τ]. Cost O(N) (recurrence, one sin/cos).
pub(super) fn cardinal(n: usize, t: f64) -> f64 {
    let step = Complex64::new(t.cos(), t.sin());
    let mut z = Complex64::new(1.0, 0.0);
    let mut s = 1.0;
    for _ in 1..n / 2 {
        z *= step;
        s += 2.0 * z.re;
    }
    s += (z * step).re;
    s / n as f64
}

/// How the on-curve (m = 0) value of the near zone is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum OnCurve {
    /// Kress's rule (S) and the trapezoidal rule (D) on the N_up-point grid shifted to α0.
    ShiftedKress,
    /// The design's: the N-point self rows interpolated to α0.
    #[cfg_attr(not(test), allow(dead_code))]
    InterpolatedSelf,
}

impl SourceCurve {
    /// On-curve exterior-limit rows at α0, by the rule of `self.on_curve`.
    pub(super) fn on_curve_rows(&self, alpha: f64, out: &mut Rows) {
        match self.on_curve {
            OnCurve::ShiftedKress => self.shifted_kress_rows(alpha, out),
            OnCurve::InterpolatedSelf => self.interpolated_self_rows(alpha, out),
        }
    }

    /// The design's on-curve rows (§3.2 step 4): e(α0)ᵀ S and e(α0)ᵀ (D_PV + ½I), the nodal
    /// self rows (Kress, N points) interpolated trigonometrically to α0. Kept for comparison:
    /// it limits the near zone to ~1e-3 (module docs). Cost O(N²).
    fn interpolated_self_rows(&self, alpha: f64, out: &mut Rows) {
        let n = self.n;
        let e: Vec<f64> = (0..n)
            .map(|k| cardinal(n, alpha - 2.0 * PI * k as f64 / n as f64))
            .collect();
        for (rows, mat) in [(&mut out.s, &self.self_s), (&mut out.d, &self.self_d_ext)] {
            for (comp, row) in rows.iter_mut().enumerate() {
                row.fill(0.0);
                for (k, &ek) in e.iter().enumerate() {
                    let r = &mat[(comp * n + k) * 2 * n..(comp * n + k + 1) * 2 * n];
                    row.iter_mut().zip(r).for_each(|(a, b)| *a += ek * b);
                }
            }
        }
    }

    /// On-curve exterior-limit rows at α0 by the self-interaction rules *centred at α0*: the
    /// interpolant is sampled on the shifted grid β_q = α0 + 2πq/M, M = N_up (a multiple of N),
    /// so the target is node 0 of that grid, and there
    /// * S: Kress's rule (Kress, *Linear Integral Equations* §12.3, as
    ///   [`crate::potentials::single_layer`]) with the M-point weights R_q;
    /// * D: the trapezoidal rule with the diagonal limit −(c/2π) t⊗t w_0, plus ½ I.
    ///
    /// Both act on the density sampled at β_q, i.e. E·f with E\[q, k\] = e_k(β_q) =
    /// c((q − kM/N) mod M), c_j = e_0(α0 + 2πj/M) the cardinal function, so the row for the
    /// nodal density is K·E. Exact for the band-limited density up to the M-point quadrature
    /// error of the smooth parts. Cost: M evaluations of the interpolant (O(MN)), M logarithms,
    /// 8MN flops.
    fn shifted_kress_rows(&self, alpha: f64, out: &mut Rows) {
        let (n, m) = (self.n, self.up_geom.len());
        let r = m / n;
        let hm = 2.0 * PI / m as f64;
        let c: Vec<f64> = (0..m).map(|j| cardinal(n, alpha + j as f64 * hm)).collect();
        let [x0, d0, dd0] = self.eval(alpha);
        let speed0 = d0[0].hypot(d0[1]);
        let (t0x, t0y) = (d0[0] / speed0, d0[1] / speed0);
        let curv0 = (d0[0] * dd0[1] - d0[1] * dd0[0]) / speed0.powi(3);
        let quad = &self.quad_up;
        for row in out.s.iter_mut().chain(&mut out.d) {
            row.fill(0.0);
        }
        for q in 0..m {
            // Kernel entries at β_q: S (kxx, kxy, kyy) times speed/(4π), D likewise.
            let (s, d) = if q == 0 {
                let g = -0.5 * quad.weights[0] - hm * speed0.ln();
                let ws = speed0 / (4.0 * PI);
                let wd = -0.5 * hm * speed0 * curv0 / PI;
                (
                    [
                        ws * (g + hm * t0x * t0x),
                        ws * hm * t0x * t0y,
                        ws * (g + hm * t0y * t0y),
                    ],
                    [wd * t0x * t0x, wd * t0x * t0y, wd * t0y * t0y],
                )
            } else {
                let [p, dp, _] = self.eval(alpha + q as f64 * hm);
                let (rx, ry) = (x0[0] - p[0], x0[1] - p[1]);
                let rho2 = rx * rx + ry * ry;
                let sp = dp[0].hypot(dp[1]);
                let g = -0.5 * quad.weights[q] - 0.5 * hm * (rho2.ln() - quad.log_four_sin2[q]);
                let inv = hm / rho2;
                let ws = sp / (4.0 * PI);
                // n = (y_α, −x_α)/|X_α|; (w/π)(r·n)/ρ⁴ with w = hm |X_α|.
                let f = hm / PI * (rx * dp[1] - ry * dp[0]) / (rho2 * rho2);
                (
                    [
                        ws * (g + inv * rx * rx),
                        ws * inv * rx * ry,
                        ws * (g + inv * ry * ry),
                    ],
                    [f * rx * rx, f * rx * ry, f * ry * ry],
                )
            };
            for k in 0..n {
                let e = c[(q + m - k * r) % m];
                out.s[0][k] += s[0] * e;
                out.s[0][n + k] += s[1] * e;
                out.s[1][k] += s[1] * e;
                out.s[1][n + k] += s[2] * e;
                out.d[0][k] += d[0] * e;
                out.d[0][n + k] += d[1] * e;
                out.d[1][k] += d[1] * e;
                out.d[1][n + k] += d[2] * e;
            }
        }
        for k in 0..n {
            // + ½ I: the exterior limit; E[0, k] = c[(m − kr) mod m] = e_k(α0).
            let e = 0.5 * c[(m - k * r) % m];
            out.d[0][k] += e;
            out.d[1][n + k] += e;
        }
    }
}
