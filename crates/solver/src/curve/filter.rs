//! Fourier filters of nodal fields: the sharp 2/3 cut a redistribution applies to what it
//! resamples ([`low_pass`]), and the smooth filter applied to the membrane after every step
//! ([`smooth`]).
//!
//! **Why a filter every step.** A vesicle at high Ca and λ > 1 folds sharply as it tumbles,
//! and its nodes can develop an odd–even zig-zag, the Fourier mode k = N/2 of the coordinates.
//! A grid-scale mode is not physics at any N, and where the bending force (∝ k⁴/Ca) is weak
//! nothing in the step damps it: it grows, the area/length change of a step then falls only in
//! proportion to Δt, and the step size is driven to its smallest. [`smooth`] after every step
//! removes that mode (measured on Taylor–Green Ca = 80, λ = 7.2: docs/corner.md, "The shape
//! filter").
//!
//! **Which filter.** The exponential filter of Hou & Li (J. Comput. Phys. 226 (2007) 379),
//! σ(k) = exp(−36 (|k|/(N/2))³⁶), made for nearly singular interfaces computed by
//! pseudo-spectral methods: it leaves the modes below 2/3 of the Nyquist wavenumber within
//! 2·10⁻⁵ and removes the top one to round-off (e^{−36} ≈ 2·10⁻¹⁶). Here it is applied in
//! proportion to the step, σ(k)^{Δt/τ} with τ = 5·10⁻³ (the presets' largest step): the exact
//! solution over Δt of a damping ∂_t X̂_k = −(36/τ)(|k|/(N/2))³⁶ X̂_k, so the run solves one
//! equation whatever its step. At a fixed strength per step the damping would grow with the
//! number of steps and the answer would not converge as Δt → 0; the sharp [`low_pass`] after
//! every step cuts a third of the modes at any N and does not keep a fold resolved (both
//! measured on docs/corner.md). The filter follows the step as a split (Lie) step, first order
//! in the modes it damps, and before the area/length correction, which restores what it
//! changes of A and L; the step controller measures the step's own error, before either.

use crate::curve::spectral::Spectral;
use rustfft::num_complex::Complex64;

/// Fraction of the N/2 resolved wavenumbers [`low_pass`] keeps: the "2/3 rule" (Orszag), the
/// modes a quadratic product does not alias into.
pub const FILTER_FRACTION: f64 = 2.0 / 3.0;

/// The nodal values with every Fourier mode |k| > [`FILTER_FRACTION`]·N/2 removed (N = 48:
/// modes 17…24). Cost O(N log N).
pub fn low_pass(f: &[f64], sp: &Spectral) -> Vec<f64> {
    let n = f.len();
    let cut = FILTER_FRACTION * (n / 2) as f64;
    let mut c = sp.coefficients(f);
    for (j, cj) in c.iter_mut().enumerate() {
        if sp.wavenumber(j).abs() > cut {
            *cj = Complex64::new(0.0, 0.0);
        }
    }
    // The inverse transform of the kept modes is real up to rounding: the filter is symmetric.
    sp.synthesize(&c)
}

/// Strength of [`smooth`] over one [`SMOOTH_TIME`]: σ(N/2) = e^{−36} ≈ 2·10⁻¹⁶.
pub const SMOOTH_STRENGTH: f64 = 36.0;
/// Order of [`smooth`]: the larger, the sharper its fall; 36 keeps |k| ≤ N/3 within 2·10⁻⁵
/// per [`SMOOTH_TIME`].
pub const SMOOTH_ORDER: i32 = 36;
/// The time (flow time units) over which [`smooth`] applies its full strength: the presets'
/// largest step.
pub const SMOOTH_TIME: f64 = 5e-3;

/// The nodal values after a step of `dt` (flow time units), the Fourier mode k multiplied by
///
/// ```text
///     σ(k) = exp(−36 (|k|/(N/2))³⁶ · Δt/τ),    τ = SMOOTH_TIME
/// ```
///
/// (Hou & Li 2007; module docs). Cost O(N log N).
pub fn smooth(f: &[f64], dt: f64, sp: &Spectral) -> Vec<f64> {
    let kmax = (f.len() / 2) as f64;
    let strength = SMOOTH_STRENGTH * dt / SMOOTH_TIME;
    let mut c = sp.coefficients(f);
    for (j, cj) in c.iter_mut().enumerate() {
        let r = sp.wavenumber(j).abs() / kmax;
        *cj *= (-strength * r.powi(SMOOTH_ORDER)).exp();
    }
    sp.synthesize(&c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::spectral::nodes;

    /// Each mode of a sum of cosines comes out scaled by its own σ(k), and two half steps
    /// filter as one whole step.
    #[test]
    fn smooth_scales_each_mode_by_the_hou_li_factor() {
        let n = 48;
        let sp = Spectral::new(n);
        let t = nodes(n);
        let modes = [1usize, 8, 16, 20, 22, 24];
        let f: Vec<f64> = t
            .iter()
            .map(|&a| modes.iter().map(|&k| (k as f64 * a).cos()).sum())
            .collect();
        let g = smooth(&f, SMOOTH_TIME, &sp);
        let c = sp.coefficients(&g);
        for &k in &modes {
            let sigma = (-36.0 * (k as f64 / 24.0).powi(36)).exp();
            // A cosine's coefficient at +k is 1/2 (the Nyquist mode's, unpaired, is 1).
            let amp = if k == 24 { c[k].re } else { 2.0 * c[k].re };
            assert!(
                (amp - sigma).abs() < 1e-14,
                "mode {k}: {amp} against σ = {sigma}"
            );
        }
        // The modes up to N/3 are kept within 2·10⁻⁵, the Nyquist mode is gone.
        assert!(2.0 * c[16].re > 1.0 - 2e-5);
        assert!(c[24].re.abs() < 1e-15);
        let halves = smooth(&smooth(&f, 0.5 * SMOOTH_TIME, &sp), 0.5 * SMOOTH_TIME, &sp);
        for (a, b) in halves.iter().zip(&g) {
            assert!((a - b).abs() < 1e-13);
        }
    }

    #[test]
    fn low_pass_keeps_two_thirds_of_the_modes() {
        let n = 48;
        let sp = Spectral::new(n);
        let t = nodes(n);
        let f: Vec<f64> = t
            .iter()
            .map(|&a| (16.0 * a).sin() + (17.0 * a).cos())
            .collect();
        let g = low_pass(&f, &sp);
        for (j, &a) in t.iter().enumerate() {
            assert!((g[j] - (16.0 * a).sin()).abs() < 1e-13);
        }
    }
}
