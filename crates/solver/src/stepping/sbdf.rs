//! The coefficients of the variable-step semi-implicit BDF schemes (SBDF-k).
//!
//! SBDF-k approximates dX/dt = F(X; X) at t_{n+1} by the derivative of the polynomial through
//! X^{n+1}, X^n, …, X^{n+1−k}, and freezes the geometry F depends on at the extrapolation X*
//! of the polynomial through X^n, …, X^{n+1−k} (Ascher, Ruuth & Wetton, SIAM J. Numer. Anal.
//! 32 (1995) 797; for vesicles, Veerapaneni et al., J. Comput. Phys. 228 (2009) 2334, §4):
//!
//! ```text
//!     Σ_{j=0..k} a_j X^{n+1−j} = h F(X^{n+1}; X*),     X* = Σ_{j=1..k} e_j X^{n+1−j},
//! ```
//!
//! with h = t_{n+1} − t_n. Both the BDF weights a_j and the extrapolation weights e_j are those
//! of Lagrange interpolation on the actual time levels, so a changing step keeps the order.
//! The local error of both parts is O(h^{k+1}), so the scheme is of order k.
//!
//! **Stability under changing steps.** Variable-step BDF2 is stable on arbitrary time grids
//! and variable-step BDF3 while almost all ratios of adjacent steps stay below 2.553 (Li & Liao,
//! *Stability of variable-step BDF2 and BDF3 methods*, arXiv:2201.00527); the step controller
//! never grows a step by more than [`crate::stepping::adaptive::Controller::max_growth`]
//! (1.5), and `tests/sbdf3.rs` runs the scheme through a controller-driven sequence of
//! growing and shrinking steps.

/// The weights of variable-step SBDF3 for the step `h` after steps `h1` and `h2` (newest
/// first): `a` of X^{n+1}, X^n, X^{n−1}, X^{n−2} (multiplied by h, so constant steps give
/// BDF3's 11/6, −3, 3/2, −1/3) and `e` of X^n, X^{n−1}, X^{n−2} (constant steps: 3, −3, 1).
/// Cost O(1).
pub fn sbdf3_weights(h: f64, h1: f64, h2: f64) -> ([f64; 4], [f64; 3]) {
    // The time levels relative to t_{n+1}.
    let tau = [0.0, -h, -(h + h1), -(h + h1 + h2)];
    let mut a = [0.0; 4];
    for (j, aj) in a.iter_mut().enumerate() {
        // l_j'(0) = Σ_{m≠j} 1/(τ_j − τ_m) Π_{k≠j,m} (0 − τ_k)/(τ_j − τ_k).
        let mut d = 0.0;
        for m in (0..4).filter(|&m| m != j) {
            let mut prod = 1.0 / (tau[j] - tau[m]);
            for k in (0..4).filter(|&k| k != j && k != m) {
                prod *= -tau[k] / (tau[j] - tau[k]);
            }
            d += prod;
        }
        *aj = h * d;
    }
    let mut e = [0.0; 3];
    for (j, ej) in e.iter_mut().enumerate() {
        // The extrapolation to 0 through τ_1, τ_2, τ_3: l_j(0) = Π_{k≠j} (0 − τ_k)/(τ_j − τ_k).
        let tj = tau[j + 1];
        *ej = (1..4)
            .filter(|&k| k != j + 1)
            .map(|k| -tau[k] / (tj - tau[k]))
            .product();
    }
    (a, e)
}

/// Variable-step SBDF2's weights on the same levels as [`sbdf3_weights`] (ω = h/h1; the
/// weight of X^{n−2} is 0): a = ((1+2ω)/(1+ω), −(1+ω), ω²/(1+ω), 0), e = (1+ω, −ω, 0).
/// Cost O(1).
pub fn sbdf2_weights(h: f64, h1: f64) -> ([f64; 4], [f64; 3]) {
    let w = h / h1;
    (
        [
            (1.0 + 2.0 * w) / (1.0 + w),
            -(1.0 + w),
            w * w / (1.0 + w),
            0.0,
        ],
        [1.0 + w, -w, 0.0],
    )
}

/// θ × SBDF3's weights + (1 − θ) × SBDF2's, on the levels of the step `h` after `h1` and
/// `h2`: a consistent three-level IMEX scheme for every θ in [0, 1], third order at θ = 1 and
/// second order below (its error is the blend of the two schemes' errors at leading order).
/// θ = 1 returns [`sbdf3_weights`] bit for bit. Cost O(1).
pub fn blended_weights(theta: f64, h: f64, h1: f64, h2: f64) -> ([f64; 4], [f64; 3]) {
    let (a3, e3) = sbdf3_weights(h, h1, h2);
    if theta == 1.0 {
        return (a3, e3);
    }
    let (a2, e2) = sbdf2_weights(h, h1);
    let mix = |x3: f64, x2: f64| theta * x3 + (1.0 - theta) * x2;
    (
        std::array::from_fn(|k| mix(a3[k], a2[k])),
        std::array::from_fn(|k| mix(e3[k], e2[k])),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_steps_give_bdf3() {
        // Exact: BDF3 is (11/6, −3, 3/2, −1/3); the quadratic extrapolation (3, −3, 1).
        let (a, e) = sbdf3_weights(0.1, 0.1, 0.1);
        let want = [11.0 / 6.0, -3.0, 1.5, -1.0 / 3.0];
        for (x, w) in a.iter().zip(want) {
            assert!((x - w).abs() < 1e-13, "{a:?}");
        }
        for (x, w) in e.iter().zip([3.0, -3.0, 1.0]) {
            assert!((x - w).abs() < 1e-13, "{e:?}");
        }
    }

    #[test]
    fn variable_steps_are_exact_on_cubics() {
        // Exact: the weights differentiate (a) and extrapolate (e) every polynomial of
        // degree ≤ 3 (≤ 2) exactly, whatever the steps.
        let (h, h1, h2) = (0.013, 0.02, 0.0071);
        let (a, e) = sbdf3_weights(h, h1, h2);
        let t = [1.0, 1.0 - h, 1.0 - h - h1, 1.0 - h - h1 - h2];
        let p = |x: f64| 2.0 - 3.0 * x + 0.5 * x * x + 4.0 * x * x * x;
        let dp = |x: f64| -3.0 + x + 12.0 * x * x;
        let lhs: f64 = a.iter().zip(t).map(|(aj, tj)| aj * p(tj)).sum();
        assert!(
            (lhs - h * dp(1.0)).abs() < 1e-12,
            "{lhs} vs {}",
            h * dp(1.0)
        );
        let q = |x: f64| 1.0 + 2.0 * x - 7.0 * x * x;
        let ext: f64 = e.iter().zip(&t[1..]).map(|(ej, tj)| ej * q(*tj)).sum();
        assert!((ext - q(1.0)).abs() < 1e-11, "{ext}");
        // Consistency: the weights of a derivative sum to 0, of an extrapolation to 1.
        assert!(a.iter().sum::<f64>().abs() < 1e-12);
        assert!((e.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn blends_are_consistent_and_end_at_the_two_schemes() {
        // Exact: every blend differentiates and extrapolates linear functions exactly (the
        // consistency of a two-level-or-more scheme), θ = 0 is SBDF2 and θ = 1 SBDF3.
        let (h, h1, h2) = (0.013, 0.02, 0.0071);
        for theta in [0.0, 0.25, 0.5, 1.0] {
            let (a, e) = blended_weights(theta, h, h1, h2);
            let t = [1.0, 1.0 - h, 1.0 - h - h1, 1.0 - h - h1 - h2];
            let lhs: f64 = a.iter().zip(t).map(|(aj, tj)| aj * (3.0 - 2.0 * tj)).sum();
            assert!((lhs + 2.0 * h).abs() < 1e-13, "θ = {theta}: {lhs}");
            let ext: f64 = e
                .iter()
                .zip(&t[1..])
                .map(|(ej, tj)| ej * (3.0 - 2.0 * tj))
                .sum();
            assert!((ext - 1.0).abs() < 1e-12, "θ = {theta}: {ext}");
        }
        assert_eq!(blended_weights(0.0, h, h1, h2), sbdf2_weights(h, h1));
        assert_eq!(blended_weights(1.0, h, h1, h2), sbdf3_weights(h, h1, h2));
    }
}
