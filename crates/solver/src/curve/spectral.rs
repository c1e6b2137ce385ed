//! Fourier spectral calculus on N equispaced nodes α_j = 2πj/N of a periodic function.
//!
//! Every derivative in the solver is spectral: a periodic function sampled on N nodes is
//! the trigonometric interpolant p(α) = Σ_k f̂_k e^{ikα}, |k| ≤ N/2, and ∂_α acts on it as
//! multiplication by ik. The Nyquist mode k = N/2 is dropped from every derivative: it has
//! no real-valued odd derivative, and dropping it everywhere keeps the FFT path
//! ([`Spectral::derivative`]) and the dense matrix path ([`Spectral::derivative_matrix`])
//! identical to rounding.

use rustfft::num_complex::Complex64;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

/// FFT plans and wavenumbers for one N.
pub struct Spectral {
    n: usize,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
}

impl Spectral {
    /// Plans the FFTs of size `n` (even, ≥ 4). Cost: planning only, O(N log N).
    pub fn new(n: usize) -> Self {
        assert!(
            n >= 4 && n % 2 == 0,
            "spectral grid needs an even N >= 4, got {n}"
        );
        let mut planner = FftPlanner::new();
        Self {
            n,
            forward: planner.plan_fft_forward(n),
            inverse: planner.plan_fft_inverse(n),
        }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Always false: a grid has at least four nodes.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Signed wavenumber of FFT bin `j`: 0, 1, …, N/2 − 1, N/2, −N/2 + 1, …, −1.
    pub fn wavenumber(&self, j: usize) -> f64 {
        if j <= self.n / 2 {
            j as f64
        } else {
            j as f64 - self.n as f64
        }
    }

    /// Fourier coefficients f̂_k = (1/N) Σ_j f_j e^{−ikα_j}, in FFT order. Cost O(N log N).
    pub fn coefficients(&self, f: &[f64]) -> Vec<Complex64> {
        let mut buf: Vec<Complex64> = f.iter().map(|&v| Complex64::new(v, 0.0)).collect();
        self.forward.process(&mut buf);
        let scale = 1.0 / self.n as f64;
        buf.iter_mut().for_each(|c| *c *= scale);
        buf
    }

    /// Nodal values from Fourier coefficients in FFT order (the inverse of
    /// [`Spectral::coefficients`]), real part. Cost O(N log N).
    pub fn synthesize(&self, c: &[Complex64]) -> Vec<f64> {
        assert_eq!(c.len(), self.n);
        let mut buf = c.to_vec();
        self.inverse.process(&mut buf);
        buf.iter().map(|v| v.re).collect()
    }

    /// The p-th derivative ∂_α^p f (p ≥ 1), spectrally, Nyquist mode dropped. Cost O(N log N).
    pub fn derivative(&self, f: &[f64], p: u32) -> Vec<f64> {
        assert_eq!(f.len(), self.n);
        let mut buf: Vec<Complex64> = f.iter().map(|&v| Complex64::new(v, 0.0)).collect();
        self.forward.process(&mut buf);
        let nyquist = self.n / 2;
        for (j, c) in buf.iter_mut().enumerate() {
            if j == nyquist {
                *c = Complex64::new(0.0, 0.0);
                continue;
            }
            *c *= Complex64::new(0.0, self.wavenumber(j)).powu(p);
        }
        self.inverse.process(&mut buf);
        let scale = 1.0 / self.n as f64;
        buf.iter().map(|c| c.re * scale).collect()
    }

    /// First and second derivatives of a curve's two coordinates, (x_α, y_α, x_αα, y_αα), as
    /// [`Spectral::derivative`] gives them: the derivative is a real operator, so x + i y is
    /// transformed once and both orders are read off its spectrum (three FFTs where four
    /// separate derivatives take eight). Cost O(N log N).
    pub fn curve_derivatives(&self, x: &[f64], y: &[f64]) -> [Vec<f64>; 4] {
        let n = self.n;
        assert!(x.len() == n && y.len() == n);
        let mut z: Vec<Complex64> = x
            .iter()
            .zip(y)
            .map(|(&a, &b)| Complex64::new(a, b))
            .collect();
        self.forward.process(&mut z);
        let nyquist = n / 2;
        let scale = 1.0 / n as f64;
        let mut first = z.clone();
        for (j, (c1, c2)) in first.iter_mut().zip(z.iter_mut()).enumerate() {
            if j == nyquist {
                *c1 = Complex64::new(0.0, 0.0);
                *c2 = Complex64::new(0.0, 0.0);
                continue;
            }
            let k = self.wavenumber(j);
            *c1 *= Complex64::new(0.0, k);
            *c2 *= -k * k;
        }
        self.inverse.process(&mut first);
        self.inverse.process(&mut z);
        let re = |v: &[Complex64]| v.iter().map(|c| c.re * scale).collect::<Vec<f64>>();
        let im = |v: &[Complex64]| v.iter().map(|c| c.im * scale).collect::<Vec<f64>>();
        [re(&first), im(&first), re(&z), im(&z)]
    }

    /// Evaluates the trigonometric interpolant of `f` at `m` equispaced points (m ≥ N):
    /// zero-padding in Fourier space. Exact for band-limited data. Cost O(M log M).
    pub fn upsample(&self, f: &[f64], m: usize) -> Vec<f64> {
        assert!(m >= self.n && m % 2 == 0);
        let coeffs = self.coefficients(f);
        let mut padded = vec![Complex64::new(0.0, 0.0); m];
        let half = self.n / 2;
        for j in 0..self.n {
            let k = self.wavenumber(j) as i64;
            if j == half {
                // Split the Nyquist mode evenly between ±N/2 so the interpolant stays real.
                padded[half] += coeffs[j] * 0.5;
                padded[m - half] += coeffs[j] * 0.5;
                continue;
            }
            let idx = if k >= 0 {
                k as usize
            } else {
                (m as i64 + k) as usize
            };
            padded[idx] += coeffs[j];
        }
        let inverse = FftPlanner::new().plan_fft_inverse(m);
        inverse.process(&mut padded);
        padded.iter().map(|c| c.re).collect()
    }

    /// Dense differentiation matrix Dα (N × N, row-major `Vec`): (Dα)_{jk} =
    /// ½ (−1)^{j−k} cot((α_j − α_k)/2) for j ≠ k, 0 on the diagonal (Trefethen, *Spectral
    /// Methods in MATLAB*, eq. 3.10). It equals the FFT derivative with the Nyquist mode dropped.
    /// Circulant and skew-symmetric. Cost O(N²).
    pub fn derivative_matrix(&self) -> Vec<f64> {
        let n = self.n;
        let h = 2.0 * std::f64::consts::PI / n as f64;
        let mut d = vec![0.0; n * n];
        for j in 0..n {
            for k in 0..n {
                if j != k {
                    let m = j as i64 - k as i64;
                    let sign = if m.rem_euclid(2) == 0 { 1.0 } else { -1.0 };
                    d[j * n + k] = 0.5 * sign / (0.5 * m as f64 * h).tan();
                }
            }
        }
        d
    }
}

/// Trapezoidal rule on the periodic grid: (2π/N) Σ_j f_j, spectrally accurate for smooth f.
pub fn periodic_integral(f: impl IntoIterator<Item = f64>, n: usize) -> f64 {
    let h = 2.0 * std::f64::consts::PI / n as f64;
    h * f.into_iter().sum::<f64>()
}

/// Nodes α_j = 2πj/N.
pub fn nodes(n: usize) -> Vec<f64> {
    (0..n)
        .map(|j| 2.0 * std::f64::consts::PI * j as f64 / n as f64)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fft_derivative_of_band_limited_function_is_exact() {
        let n = 32;
        let sp = Spectral::new(n);
        let a = nodes(n);
        let f: Vec<f64> = a
            .iter()
            .map(|&t| (3.0 * t).sin() + 0.5 * (5.0 * t).cos())
            .collect();
        let d1 = sp.derivative(&f, 1);
        let d4 = sp.derivative(&f, 4);
        for (j, &t) in a.iter().enumerate() {
            let e1 = 3.0 * (3.0 * t).cos() - 2.5 * (5.0 * t).sin();
            let e4 = 81.0 * (3.0 * t).sin() + 0.5 * 625.0 * (5.0 * t).cos();
            assert!((d1[j] - e1).abs() < 1e-12, "d1 {j}: {} vs {e1}", d1[j]);
            assert!((d4[j] - e4).abs() < 1e-9, "d4 {j}: {} vs {e4}", d4[j]);
        }
    }

    #[test]
    fn dense_matrix_equals_fft_derivative() {
        let n = 24;
        let sp = Spectral::new(n);
        let d = sp.derivative_matrix();
        let f: Vec<f64> = nodes(n).iter().map(|&t| (t.cos()).exp()).collect();
        let fft = sp.derivative(&f, 1);
        for j in 0..n {
            let dense: f64 = (0..n).map(|k| d[j * n + k] * f[k]).sum();
            assert!(
                (dense - fft[j]).abs() < 1e-12,
                "row {j}: {dense} vs {}",
                fft[j]
            );
        }
    }

    #[test]
    fn derivative_converges_exponentially_for_analytic_function() {
        // f = exp(cos α): error at N = 32 is below 1e-12, at N = 8 above 1e-3.
        let err = |n: usize| {
            let sp = Spectral::new(n);
            let a = nodes(n);
            let f: Vec<f64> = a.iter().map(|&t| t.cos().exp()).collect();
            let d = sp.derivative(&f, 1);
            a.iter()
                .zip(&d)
                .map(|(&t, &v)| (v + t.sin() * t.cos().exp()).abs())
                .fold(0.0, f64::max)
        };
        assert!(err(8) > 1e-3);
        assert!(err(32) < 1e-12, "{}", err(32));
    }

    #[test]
    fn upsampling_reproduces_the_interpolant() {
        let n = 16;
        let sp = Spectral::new(n);
        let f: Vec<f64> = nodes(n)
            .iter()
            .map(|&t| (2.0 * t).sin() + t.cos())
            .collect();
        let g = sp.upsample(&f, 64);
        for (j, &t) in nodes(64).iter().enumerate() {
            assert!((g[j] - ((2.0 * t).sin() + t.cos())).abs() < 1e-13);
        }
    }
}
