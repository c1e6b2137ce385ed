//! Arclength redistribution (Kabacaoglu, Quaife & Biros 2018, §3.2): move the nodes along the
//! curve so they are equispaced in arclength, without changing the curve.
//!
//! Nodes move with the membrane velocity, so tank-treading carries them round and bunches them
//! up: in Taylor–Green flow at N = 32 the spacing ratio reached 7 (0.06 to 0.41 R) before a
//! λ = 10 run blew up. Redistribution is a change of parameter α → α′ with α′ = 2π s(α)/L: the
//! curve's trigonometric interpolant is evaluated at the old parameters α_k where
//! s(α_k) = kL/N, counted from node 0, which stays where it is: node 0 is the material marker of
//! the tank-treading angle, and since it is neither moved here nor by anything but the membrane
//! velocity, it stays one material point.

use crate::spectral::Spectral;
use rustfft::num_complex::Complex64;
use std::f64::consts::PI;

/// Trigonometric interpolant of nodal values: f(α) = Σ_k c_k e^{ikα}, |k| ≤ N/2 (the Nyquist
/// mode split evenly between ±N/2 so the interpolant is real).
pub struct Interpolant {
    coeffs: Vec<(f64, Complex64)>,
}

impl Interpolant {
    /// From nodal values. Cost O(N log N).
    pub fn new(f: &[f64], sp: &Spectral) -> Self {
        let c = sp.coefficients(f);
        Self {
            coeffs: (0..f.len()).map(|j| (sp.wavenumber(j), c[j])).collect(),
        }
    }

    /// f(α). Cost O(N): one sin/cos, the other modes by the recurrence e^{ikα} = e^{iα} e^{i(k−1)α}.
    pub fn eval(&self, a: f64) -> f64 {
        let n = self.coeffs.len();
        let step = Complex64::new(a.cos(), a.sin());
        let mut e = Complex64::new(1.0, 0.0);
        let mut s = self.coeffs[0].1.re;
        for j in 1..=n / 2 {
            e *= step;
            let c = self.coeffs[j].1;
            if j == n / 2 {
                // The Nyquist mode, split evenly between ±N/2: c cos(Nα/2).
                s += c.re * e.re;
            } else {
                // c_k e^{ikα} + c_{−k} e^{−ikα} = 2 Re(c_k e^{ikα}) for real data.
                s += 2.0 * (c.re * e.re - c.im * e.im);
            }
        }
        s
    }

    /// ∫₀^α f: the antiderivative of the interpolant without its Nyquist mode,
    /// c₀ α + Σ_{0<k<N/2} 2 Re[c_k (e^{ikα} − 1)/(ik)]. Cost O(N).
    pub fn integral(&self, a: f64) -> f64 {
        let n = self.coeffs.len();
        let step = Complex64::new(a.cos(), a.sin());
        let mut e = Complex64::new(1.0, 0.0);
        let mut s = self.coeffs[0].1.re * a;
        for j in 1..n / 2 {
            e *= step;
            let c = self.coeffs[j].1;
            let k = j as f64;
            // Re[c (e − 1)/(ik)] = (c.re e.im + c.im (e.re − 1))/k
            s += 2.0 * (c.re * e.im + c.im * (e.re - 1.0)) / k;
        }
        s
    }
}

/// Result of a redistribution.
pub struct Redistributed {
    /// New node coordinates.
    pub x: Vec<f64>,
    /// New node coordinates.
    pub y: Vec<f64>,
    /// The other nodal fields, re-evaluated at the new nodes' parameters, in order.
    pub fields: Vec<Vec<f64>>,
}

/// Redistributes `x, y` to equal arclength; `fields` (the previous step of a two-step scheme,
/// the tension) are re-evaluated at the same parameters so nodal histories stay consistent.
/// Node 0 is kept in place. Cost O(N²) (direct interpolant evaluation
/// at N parameters, a few Newton iterations each).
pub fn redistribute(x: &[f64], y: &[f64], fields: &[&[f64]], sp: &Spectral) -> Redistributed {
    let n = x.len();
    let xa = sp.derivative(x, 1);
    let ya = sp.derivative(y, 1);
    let speed: Vec<f64> = (0..n).map(|j| xa[j].hypot(ya[j])).collect();
    let spd = Interpolant::new(&speed, sp);
    let length = 2.0 * PI * spd.coeffs[0].1.re;
    let h = 2.0 * PI / n as f64;
    let mut params = Vec::with_capacity(n);
    for k in 0..n {
        // Node 0 stays where it is; the others follow at equal arclength from it (s(0) = 0).
        let target = length * k as f64 / n as f64;
        let mut a = k as f64 * h;
        for _ in 0..30 {
            let step = (spd.integral(a) - target) / spd.eval(a);
            a -= step;
            if step.abs() < 1e-14 {
                break;
            }
        }
        params.push(a);
    }
    let at_params = |f: &[f64]| {
        let i = Interpolant::new(f, sp);
        params.iter().map(|&a| i.eval(a)).collect::<Vec<f64>>()
    };
    Redistributed {
        x: at_params(x),
        y: at_params(y),
        fields: fields.iter().map(|f| at_params(f)).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Geometry;
    use crate::spectral::nodes;

    #[test]
    fn equalises_spacing_and_keeps_the_curve() {
        let n = 64;
        let sp = Spectral::new(n);
        let t = nodes(n);
        // An ellipse sampled in its angle parameter: spacing varies by the aspect ratio 3.
        let x: Vec<f64> = t.iter().map(|&t| 3.0 * t.cos()).collect();
        let y: Vec<f64> = t.iter().map(|&t| t.sin()).collect();
        let g0 = Geometry::new(&x, &y, &sp);
        let r = redistribute(&x, &y, &[], &sp);
        let (nx, ny) = (&r.x, &r.y);
        let g = Geometry::new(nx, ny, &sp);
        let mean = g.speed.iter().sum::<f64>() / n as f64;
        let spread = g.speed.iter().map(|w| (w - mean).abs()).fold(0.0, f64::max) / mean;
        // From a 3:1 spread to 0.5 %: what remains is the resolution of the arclength-parameterised
        // ellipse at N = 64 (not band-limited), not the redistribution.
        assert!(spread < 1e-2, "spacing spread {spread}");
        // Measured: area +3.2e-8, length −1.2e-6 for this drastic move (spacing ratio 3 → 1); in a
        // run nodes are redistributed only past a spacing ratio of 2.
        let (da, dl) = (g.area() / g0.area() - 1.0, g.length() / g0.length() - 1.0);
        assert!(
            da.abs() < 1e-7 && dl.abs() < 5e-6,
            "area {da:e}, length {dl:e}"
        );
        // Every new node lies on the ellipse x²/9 + y² = 1.
        for j in 0..n {
            assert!(
                (nx[j] * nx[j] / 9.0 + ny[j] * ny[j] - 1.0).abs() < 1e-8,
                "node {j} left the curve"
            );
        }
        // Node 0 stays put.
        assert!((nx[0] - 3.0).abs() < 1e-12 && ny[0].abs() < 1e-12);
    }
}
