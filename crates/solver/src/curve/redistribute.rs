//! Arclength redistribution (Kabacaoglu, Quaife & Biros 2018, §3.2): move the nodes along the
//! curve to a prescribed density, without changing the curve.
//!
//! Nodes move with the membrane velocity, so tank-treading carries them round and bunches them
//! up until the run blows up. Redistribution is a change of parameter α → α′ with
//! α′ = 2π M(α)/M(2π), M(α) = ∫₀^α ρ ds, ρ the target node density: the curve's trigonometric
//! interpolant is evaluated at the old parameters α_k where M(α_k) = k M(2π)/N, counted from
//! node 0, which stays where it is: node 0 is the material marker of the tank-treading angle,
//! and since it is not moved here, only by the membrane velocity, the correction's normal
//! displacement and the shape filter's removal of grid-scale modes ([`crate::curve::filter`]), it
//! stays one material point.
//!
//! **Which density** ([`Density`]). Equal arclength (ρ = 1) is the textbook target, but it is
//! the wrong one for a deflated vesicle at low N: the start ellipse, sampled in its angle, has
//! its nodes denser at the tips than on the flanks and a spectrum that falls to round-off, while
//! the arclength parameterisation of its pointed tips is not resolved by few nodes. Resampled
//! to equal arclength its upper modes gain energy and the node speed |X_α| a sawtooth at the
//! Nyquist mode; local inextensibility then preserves that sawtooth at the nodes, the products
//! |X_α|⁻¹ ∂_α X alias the large low modes into the top ones, those grow, the nodes bunch and
//! the run fails (measured at ν = 0.6, N = 48: docs/corner.md, "Redistribution").
//! [`Density::Curvature`] places the nodes as the start ellipse does:
//! ρ = (c̄² + c²)^{1/6}, c̄ = 2π/L, so the spacing h ∝ c^{−1/3} where the curvature dominates (an
//! ellipse sampled in its angle has exactly h ∝ c^{−1/3}, since |X_θ| = (ab/c)^{1/3}), and
//! tends to equal arclength on a nearly round or flat membrane. ρ is smooth (c² is), so the
//! new parameter is as smooth as the curve.
//!
//! **Filter.** Whatever the density, the resampled coordinates are values of the old
//! interpolant at non-equispaced parameters, and in the new parameter they are not band-limited:
//! what N nodes cannot resolve of the new parameterisation folds into the top modes. A
//! tank-treading vesicle carries its dense nodes off the tips, so the curvature density must be
//! restored every half turn, and without a filter those folds accumulate until the correction
//! can no longer restore A and L. Removing the modes above N/3 of every resampled field after
//! the resampling ([`low_pass`]) keeps the errors at round-off (docs/corner.md). The area/length
//! correction that follows restores what the filter changes of A and L; where it cannot (the cut
//! removed part of a sharp fold), the simulation redoes the resampling without the cut, or keeps
//! the old nodes ([`crate::simulation`]).
use crate::curve::filter::low_pass;
use crate::curve::geometry::Geometry;
use crate::curve::spectral::Spectral;
use rustfft::num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The node density a redistribution moves the nodes to.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Density {
    /// ρ = 1: equal arclength (the method of Kabacaoglu et al. 2018).
    Arclength,
    /// ρ = (c̄² + c²)^{1/6}, c̄ = 2π/L: denser where the membrane is curved (module docs).
    #[default]
    Curvature,
}

impl Density {
    /// ρ at the nodes of `geom`. Cost O(N).
    pub fn at_nodes(self, geom: &Geometry) -> Vec<f64> {
        match self {
            Density::Arclength => vec![1.0; geom.len()],
            Density::Curvature => {
                // ∮ c ds = 2π for a closed curve, so c̄ = 2π/L is its mean curvature.
                let cbar = 2.0 * PI / geom.length();
                geom.curvature
                    .iter()
                    .map(|c| (cbar * cbar + c * c).powf(1.0 / 6.0))
                    .collect()
            }
        }
    }

    /// How far the nodes are from this density: the largest over the smallest of
    /// |X_{j+1} − X_j| (ρ_j + ρ_{j+1})/2 (chord length times density: 1 everywhere when the
    /// nodes follow ρ exactly). Cost O(N).
    pub fn spacing_ratio(self, geom: &Geometry) -> f64 {
        let rho = self.at_nodes(geom);
        let n = geom.len();
        let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
        for j in 0..n {
            let k = (j + 1) % n;
            let d = (geom.x[k] - geom.x[j]).hypot(geom.y[k] - geom.y[j]) * 0.5 * (rho[j] + rho[k]);
            lo = lo.min(d);
            hi = hi.max(d);
        }
        hi / lo
    }
}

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

/// Redistributes `x, y` to the node density `density` (module docs), then, with `filter`,
/// removes the modes above [`crate::curve::filter::FILTER_FRACTION`]·N/2 of every resampled field; `fields` (the previous
/// step of a two-step scheme, the tension) are re-evaluated at the same parameters so nodal
/// histories stay consistent. Node 0 is kept in place. The new parameters solve
/// M(α_k) = k M(2π)/N with M(α) = ∫₀^α ρ|X_α| dα by Newton's method on the interpolant of
/// ρ|X_α|. Cost O(N²) (direct interpolant evaluation at N parameters, a few Newton iterations
/// each).
pub fn redistribute(
    x: &[f64],
    y: &[f64],
    fields: &[&[f64]],
    sp: &Spectral,
    density: Density,
    filter: bool,
) -> Redistributed {
    let n = x.len();
    let geom = Geometry::new(x, y, sp);
    let rho = density.at_nodes(&geom);
    let speed: Vec<f64> = (0..n).map(|j| rho[j] * geom.speed[j]).collect();
    let spd = Interpolant::new(&speed, sp);
    let length = 2.0 * PI * spd.coeffs[0].1.re;
    let h = 2.0 * PI / n as f64;
    let mut params = Vec::with_capacity(n);
    for k in 0..n {
        // Node 0 stays where it is; the others follow at equal increments of M from it.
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
    // The resampled values are not band-limited in the new parameter: their modes above
    // N/3 hold what 48 nodes cannot resolve of the new parameterisation, aliased. Dropped when
    // `filter` (module docs, "Filter").
    let filt = |f: Vec<f64>| -> Vec<f64> { if filter { low_pass(&f, sp) } else { f } };
    Redistributed {
        x: filt(at_params(x)),
        y: filt(at_params(y)),
        fields: fields.iter().map(|f| filt(at_params(f))).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::geometry::Geometry;
    use crate::curve::spectral::nodes;

    #[test]
    fn equalises_spacing_and_keeps_the_curve() {
        let n = 64;
        let sp = Spectral::new(n);
        let t = nodes(n);
        // An ellipse sampled in its angle parameter: spacing varies by the aspect ratio 3.
        let x: Vec<f64> = t.iter().map(|&t| 3.0 * t.cos()).collect();
        let y: Vec<f64> = t.iter().map(|&t| t.sin()).collect();
        let g0 = Geometry::new(&x, &y, &sp);
        let r = redistribute(&x, &y, &[], &sp, Density::Arclength, false);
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

    #[test]
    fn curvature_density_keeps_the_start_ellipse_resolved() {
        // The ν = 0.6 start ellipse at N = 48, sampled in its angle (nodes 3.4 × denser at the
        // tips; its modes above N/4 are round-off, 1e-31 of the energy). Redistributed to
        // equal arclength that upper half holds 1.2e-5 of the energy; to the
        // curvature density 3.6e-8, 330 × less (measured).
        let n = 48;
        let sp = Spectral::new(n);
        let (x, y) = crate::curve::shape::ellipse(0.6, (0.0, 0.0), 0.0, n);
        let high = |x: &[f64], y: &[f64]| {
            let (cx, cy) = (sp.coefficients(x), sp.coefficients(y));
            let (mut tot, mut hi) = (0.0, 0.0);
            for j in 1..n {
                let e = cx[j].norm_sqr() + cy[j].norm_sqr();
                tot += e;
                if sp.wavenumber(j).abs() >= (n / 4) as f64 {
                    hi += e;
                }
            }
            hi / tot
        };
        let e0 = high(&x, &y);
        let arc = redistribute(&x, &y, &[], &sp, Density::Arclength, false);
        let cur = redistribute(&x, &y, &[], &sp, Density::Curvature, false);
        let (ea, ec) = (high(&arc.x, &arc.y), high(&cur.x, &cur.y));
        eprintln!("high-mode energy: start {e0:.2e}, arclength {ea:.2e}, curvature {ec:.2e}");
        assert!(e0 < 1e-20 && ea > 1e-5, "start {e0:e}, arclength {ea:e}");
        assert!(ec < 1e-7 && ec < 1e-2 * ea, "curvature {ec:e}");
        // The spacing follows the density: ratio near 1 after, and the curve is unchanged.
        let g = Geometry::new(&cur.x, &cur.y, &sp);
        let ratio = Density::Curvature.spacing_ratio(&g);
        assert!(ratio < 1.05, "density spacing ratio {ratio}");
        let g0 = Geometry::new(&x, &y, &sp);
        let (da, dl) = (g.area() / g0.area() - 1.0, g.length() / g0.length() - 1.0);
        let ga = Geometry::new(&arc.x, &arc.y, &sp);
        let (daa, dla) = (ga.area() / g0.area() - 1.0, ga.length() / g0.length() - 1.0);
        eprintln!("area/length change: curvature {da:.1e}/{dl:.1e}, arclength {daa:.1e}/{dla:.1e}");
        // Measured: curvature −2.8e-11 / −1.3e-7, arclength +1.3e-6 / −6.2e-5.
        assert!(
            da.abs() < 1e-9 && dl.abs() < 1e-6 && dl.abs() < 0.01 * dla.abs(),
            "{da:e} {dl:e}"
        );
    }
}
