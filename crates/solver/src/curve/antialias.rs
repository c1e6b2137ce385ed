//! Anti-aliased products of nodal fields (Kabacaoglu, Quaife & Biros 2018, §3.1; Ves2D's
//! `antiAlias`): a product g·f of two fields resolved by N nodes has modes up to N, and formed
//! at the N nodes its modes above N/2 fold back onto low ones. Formed instead on M = r·N
//! equispaced points of the interpolants and truncated back to N modes,
//!
//! ```text
//!     (g ⊛ f) = R diag(P g) P f,      P: N → M trigonometric interpolation,
//!                                      R: M → N truncation to the modes |k| ≤ N/2,
//! ```
//!
//! the folding is removed for r ≥ 3/2 (Orszag's rule; r = 2 here by default when on).
//! The implicit step uses it for the products of the geometry with derivatives:
//! D_s = R diag(1/|P X_α|) P D_α (and so B = D_s⁴), the tension operator D_s R diag(P t) P and
//! the divergence R diag(P t) P D_s.

use crate::curve::spectral::Spectral;
use faer::Mat;
use rustfft::num_complex::Complex64;

/// The interpolation and truncation matrices of one (N, M) pair.
pub struct AntiAlias {
    n: usize,
    m: usize,
    /// P (M × N).
    prolong: Mat<f64>,
    /// R (N × M).
    restrict: Mat<f64>,
    /// diag(g) P workspace (M × N).
    scaled: Mat<f64>,
}

impl AntiAlias {
    /// P and R for N nodes and the factor `rate` (M = rate·N). Cost O(N M log M), once.
    pub fn new(n: usize, rate: usize) -> Self {
        let m = rate * n;
        let sp = Spectral::new(n);
        let spm = Spectral::new(m);
        let mut prolong = Mat::zeros(m, n);
        let mut restrict = Mat::zeros(n, m);
        let mut e = vec![0.0; n];
        for k in 0..n {
            e.iter_mut().for_each(|v| *v = 0.0);
            e[k] = 1.0;
            let col = sp.upsample(&e, m);
            for i in 0..m {
                prolong[(i, k)] = col[i];
            }
        }
        let mut e = vec![0.0; m];
        for i in 0..m {
            e.iter_mut().for_each(|v| *v = 0.0);
            e[i] = 1.0;
            let c = spm.coefficients(&e);
            // Keep |k| < N/2; the two coefficients ±N/2 both land on the N-grid's Nyquist mode.
            let mut d = vec![Complex64::new(0.0, 0.0); n];
            for j in 0..m {
                let k = spm.wavenumber(j);
                if k.abs() < (n / 2) as f64 {
                    let idx = if k >= 0.0 {
                        k as usize
                    } else {
                        (n as f64 + k) as usize
                    };
                    d[idx] += c[j];
                } else if k.abs() == (n / 2) as f64 {
                    d[n / 2] += c[j];
                }
            }
            let col = sp.synthesize(&d);
            for k in 0..n {
                restrict[(k, i)] = col[k];
            }
        }
        Self {
            n,
            m,
            prolong,
            restrict,
            scaled: Mat::zeros(m, n),
        }
    }

    /// P f: the interpolant of nodal `f` at the M points. Cost 2MN.
    pub fn up(&self, f: &[f64]) -> Vec<f64> {
        (0..self.m)
            .map(|i| (0..self.n).map(|k| self.prolong[(i, k)] * f[k]).sum())
            .collect()
    }

    /// The anti-aliased multiplication matrix R diag(g_up) P (N × N) into `out`, from `g_up`
    /// given at the M points. Cost 2N²M flops (one N × M × N product).
    pub fn multiplication(&mut self, g_up: &[f64], out: &mut Mat<f64>) {
        for k in 0..self.n {
            for i in 0..self.m {
                self.scaled[(i, k)] = g_up[i] * self.prolong[(i, k)];
            }
        }
        faer::linalg::matmul::matmul(
            out.as_mut(),
            faer::Accum::Replace,
            self.restrict.as_ref(),
            self.scaled.as_ref(),
            1.0,
            faer::Par::Seq,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::spectral::nodes;

    #[test]
    fn removes_the_folding_of_a_product() {
        // g = cos(10α), f = cos(12α) at N = 32: g f = ½cos(2α) + ½cos(22α). At the nodes mode 22
        // folds onto mode 10; anti-aliased it is truncated, leaving ½cos(2α) exactly.
        let n = 32;
        let a = nodes(n);
        let g: Vec<f64> = a.iter().map(|&t| (10.0 * t).cos()).collect();
        let f: Vec<f64> = a.iter().map(|&t| (12.0 * t).cos()).collect();
        let mut aa = AntiAlias::new(n, 2);
        let mut m = Mat::zeros(n, n);
        aa.multiplication(&aa.up(&g), &mut m);
        for j in 0..n {
            let v: f64 = (0..n).map(|k| m[(j, k)] * f[k]).sum();
            assert!((v - 0.5 * (2.0 * a[j]).cos()).abs() < 1e-12, "{j}: {v}");
        }
    }
}
