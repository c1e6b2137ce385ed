//! Kress's spectrally accurate quadrature for the logarithmic singularity of the Stokeslet.
//!
//! On a smooth periodic integrand with a log singularity at the target node α_i,
//! split log ρ(α_i, α) = ½ log(4 sin²((α_i − α)/2)) + [log ρ − ½ log(4 sin²(·))];
//! the bracket is smooth (its diagonal limit is log |X_α(α_i)|) and goes to the trapezoidal
//! rule, while the first term is integrated exactly against the trigonometric interpolant
//! of the density (R. Kress, *Linear Integral Equations*, 3rd ed., §12.3, eq. 12.19):
//!
//! ∫₀^{2π} log(4 sin²((α_i − α)/2)) φ(α) dα ≈ Σ_j R_{i−j} φ(α_j),
//! R_m = −(2π/n) Σ_{k=1}^{n−1} cos(k m π/n)/k − (π/n²) cos(m π),   N = 2n.
//!
//! The weights depend only on i − j (mod N): one vector of N numbers per resolution.
//! The plain trapezoidal rule with the singular node dropped converges only like O(h log h).

use std::f64::consts::PI;

/// Kress weights and the smooth-part correction for one resolution N.
#[derive(Clone, Debug)]
pub struct LogQuadrature {
    /// R_m, m = 0 … N−1: weights of ∫ log(4 sin²((α_i − α)/2)) φ dα.
    pub weights: Vec<f64>,
    /// log(4 sin²(mπ/N)) for m = 1 … N−1 (index 0 unused): subtracted from log ρ² to leave the
    /// smooth remainder.
    pub log_four_sin2: Vec<f64>,
}

impl LogQuadrature {
    /// Weights for N nodes (N even). Cost O(N²), once per resolution.
    pub fn new(n: usize) -> Self {
        assert!(n % 2 == 0 && n >= 4);
        let half = n / 2;
        let weights = (0..n)
            .map(|m| {
                let series: f64 = (1..half)
                    .map(|k| ((k * m) as f64 * PI / half as f64).cos() / k as f64)
                    .sum();
                let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
                -2.0 * PI / half as f64 * series - PI / (half * half) as f64 * sign
            })
            .collect();
        let log_four_sin2 = (0..n)
            .map(|m| {
                if m == 0 {
                    0.0
                } else {
                    (4.0 * (m as f64 * PI / n as f64).sin().powi(2)).ln()
                }
            })
            .collect();
        Self {
            weights,
            log_four_sin2,
        }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.weights.len()
    }

    /// Always false.
    pub fn is_empty(&self) -> bool {
        self.weights.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_log_sine_against_fourier_modes_exactly() {
        // ∫ log(4 sin²((t − τ)/2)) cos(kτ) dτ = −(2π/k) cos(kt) for k ≥ 1, and 0 for k = 0.
        let n = 32;
        let q = LogQuadrature::new(n);
        let h = 2.0 * PI / n as f64;
        for k in 0..n / 2 {
            for i in [0, 3, 17] {
                let ti = i as f64 * h;
                let sum: f64 = (0..n)
                    .map(|j| q.weights[(i + n - j) % n] * (k as f64 * j as f64 * h).cos())
                    .sum();
                let exact = if k == 0 {
                    0.0
                } else {
                    -2.0 * PI / k as f64 * (k as f64 * ti).cos()
                };
                assert!(
                    (sum - exact).abs() < 1e-12,
                    "k = {k}, i = {i}: {sum} vs {exact}"
                );
            }
        }
    }
}
