//! Near-singular evaluation of the layer potentials of one closed curve γ (the *source*) at
//! target points off it (another vesicle's nodes): Quaife & Biros, J. Comput. Phys. 274 (2014)
//! 245, §3.4 (the Ying–Biros–Zorin interpolation along the normal, as libinVes2D's
//! `poten.nearSingInt`), with two spectral upgrades: the closest point by Newton on the
//! trigonometric interpolant of the curve, and the on-curve value by Kress's rule on the
//! upsampled grid shifted to the closest parameter (`on_curve`).
//!
//! Everything is a *row*: the 2 × 2N matrix mapping the source's nodal density to the velocity
//! at one target, so the scheme is linear in the density and can sit inside an implicit solve.
//! Layout as in [`crate::potentials::single_layer`]: column k is the x-density at node k, N + k the
//! y-density; of the 2T rows for T targets, row t is the x-velocity at target t, T + t the
//! y-velocity. Matrices here are row-major `Vec<f64>` (2T × 2N: entry (r, c) at r·2N + c).
//!
//! S\[f\](x) = 1/(4π) ∮ (−log ρ I + r⊗r/ρ²) f ds, D\[u\](x) = 1/π ∮ (r·n) r⊗r/ρ⁴ u ds, r = x − y,
//! n outward (physics contract). D\[const c\] = −c/2 on the curve (principal value), 0 outside,
//! −c inside; the exterior limit on the curve is D_PV + ½I.
//!
//! **Zones.** h = the largest node spacing max_k |X_α(k)|·2π/N of the source, h(α0) the local
//! spacing |X_α(α0)|·2π/N at the closest point, d_node the distance to the nearest node, d the
//! distance to the curve:
//! * far, d_node ≥ [`FAR`]·h = 5h: the plain N-point trapezoidal rule (measured: ≤ 2e-6 relative
//!   at 4h for N ≥ 32 on the test fields, module tests; the error decays like e^{−2πd/h});
//! * intermediate, d ≥ [`NEAR`]·h(α0) (and d_node < 5h): the trapezoidal rule on the curve
//!   upsampled to N_up = N⌈√N⌉ points (measured 1e-14 from 1h(α0) on);
//! * near, d < h(α0): interpolation along the normal through the on-curve value and the
//!   upsampled values at the [`LAGRANGE_POINTS`] = 6 points x0 + m·β·h(α0)·n, m = 1…6, β = [`BETA`].
//!
//! The *local* spacing h(α0) sets the near zone and the Lagrange spacing, not the design's h:
//! with h the segment 6.6h reached 2.1 R past the tips of the ν = 0.65 ellipse at N = 32, whose
//! fields (continued inward) are singular near the foci, 0.11 R inside the tips, and the
//! interpolation error there was 1e-2–4e-2 (3–10× the errors with h(α0)). The 2h node screen of
//! the design ([`SCREEN`]): d_node ≥ 2h implies d > h ≥ h(α0) (the closest point lies within half
//! a node spacing along the curve of a node), so such a target is never near; it is used to
//! choose how "inside" is decided ([`SourceCurve::locate`]).
//!
//! **Accuracy** (docs/many-vesicles-near-singular.md): 1e-3–1e-2 of max|u| at N = 32 in the near
//! zone, 3e-4–3e-3 at N = 64, against the 1e-1 (S) to 1e1 (D) of the plain rule. The error is the
//! degree-6 interpolation along the normal (it vanishes like d as d → 0 and the on-curve value is
//! accurate to 1e-5); it is limited by how fast the field varies over the 6.6h(α0) segment, not
//! by the quadratures.

use crate::curve::geometry::Geometry;
use crate::curve::spectral::Spectral;
use crate::potentials::{double_layer, log_quadrature::LogQuadrature, single_layer};
use faer::Mat;
use rustfft::num_complex::Complex64;
use std::f64::consts::PI;

/// Lagrange points off the curve (m = 1..=6), at m·β·h; with the on-curve value a degree-6
/// polynomial in the distance (QB 2014 §3.4, libinVes2D: 6 + 1 points).
pub const LAGRANGE_POINTS: usize = 6;
/// Spacing of the Lagrange points in units of h: just above 1, so every point is outside the
/// near zone (QB 2014, libinVes2D `beta = 1.1`).
pub const BETA: f64 = 1.1;
/// Targets closer than NEAR·h to the curve are near (QB 2014: one node spacing).
pub const NEAR: f64 = 1.0;
/// Node screen in units of h: beyond it a target cannot be near, and "inside" is decided by the
/// winding number of the node polygon.
pub const SCREEN: f64 = 2.0;
/// From FAR·h (node distance) on, the plain N-point trapezoidal rule is used.
pub const FAR: f64 = 5.0;

mod on_curve;
#[cfg(test)]
mod tests;

pub(crate) use on_curve::OnCurve;

/// Upsampled size for the intermediate zone: N⌈√N⌉ (192, 336, 512 for N = 32, 48, 64), made even.
pub fn upsampled_size(n: usize) -> usize {
    let m = n * (n as f64).sqrt().ceil() as usize;
    m + m % 2
}

/// Zone of one target relative to the source (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Zone {
    /// Plain N-point trapezoidal rule.
    Far,
    /// Upsampled trapezoidal rule.
    Intermediate,
    /// Interpolation along the normal. `crowded`: a Lagrange point lies within h of the curve's
    /// nodes or inside it (a concave or thin part of γ folds back onto the segment): the rows
    /// are still the interpolated ones, but their accuracy is not guaranteed.
    Near {
        /// The Lagrange segment comes back near γ.
        crowded: bool,
    },
    /// The target is inside the source curve (or exactly on it): contact. Its rows are the
    /// on-curve exterior-limit rows at the closest point (finite, not meaningful).
    Inside,
}

/// Where one target is relative to the source.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Location {
    /// The zone.
    pub zone: Zone,
    /// Distance to the curve (the trigonometric interpolant of the nodes), ≥ 0.
    pub distance: f64,
    /// Parameter α0 ∈ [0, 2π) of the closest point (node k sits at 2πk/N).
    pub alpha: f64,
    /// Distance to the nearest node.
    pub node_distance: f64,
    /// Local node spacing at the closest point, h(α0) = |X_α(α0)|·2π/N (≤ h).
    pub local_spacing: f64,
}

/// The rows of the source's layer operators at T targets (layout in the module docs).
#[derive(Clone, Debug)]
pub struct NearRows {
    /// Number of targets T.
    pub targets: usize,
    /// Number of source nodes N.
    pub n: usize,
    /// Single layer, 2T × 2N row-major.
    pub single: Vec<f64>,
    /// Double layer (exterior field), 2T × 2N row-major.
    pub double: Vec<f64>,
    /// Distance of each target to the curve.
    pub distance: Vec<f64>,
    /// Closest parameter α0 of each target.
    pub closest: Vec<f64>,
    /// Target inside the source (contact): its rows are not meaningful.
    pub inside: Vec<bool>,
    /// Zone of each target.
    pub zone: Vec<Zone>,
}

impl NearRows {
    /// Velocity [u_x(t…); u_y(t…)] (2T) of the single layer for a nodal density [f_x; f_y] (2N).
    /// Cost 4TN.
    pub fn apply_single(&self, density: &[f64]) -> Vec<f64> {
        mat_vec(&self.single, density)
    }

    /// As [`NearRows::apply_single`] for the double layer.
    pub fn apply_double(&self, density: &[f64]) -> Vec<f64> {
        mat_vec(&self.double, density)
    }
}

fn mat_vec(a: &[f64], v: &[f64]) -> Vec<f64> {
    a.chunks_exact(v.len())
        .map(|row| row.iter().zip(v).map(|(a, b)| a * b).sum())
        .collect()
}

/// A source curve at its frozen geometry, prepared for evaluation at targets.
pub struct SourceCurve {
    n: usize,
    h: f64,
    geom: Geometry,
    /// Fourier coefficients of x and y (FFT order).
    cx: Vec<Complex64>,
    cy: Vec<Complex64>,
    up_geom: Geometry,
    /// N_up × N row-major: column k is the upsampled cardinal function of node k.
    up: Vec<f64>,
    /// S (Kress), 2N × 2N row-major.
    self_s: Vec<f64>,
    /// D_PV + ½I, 2N × 2N row-major.
    self_d_ext: Vec<f64>,
    /// Kress weights for N_up points.
    quad_up: LogQuadrature,
    on_curve: OnCurve,
}

/// Row pair (x-row, y-row) of one target, each 2N (or 2N_up) long, for S and D.
struct Rows {
    s: [Vec<f64>; 2],
    d: [Vec<f64>; 2],
}

impl Rows {
    fn zeros(len: usize) -> Self {
        let z = || [vec![0.0; len], vec![0.0; len]];
        Self { s: z(), d: z() }
    }

    fn add_scaled(&mut self, w: f64, o: &Rows) {
        for (a, b) in self
            .s
            .iter_mut()
            .chain(&mut self.d)
            .zip(o.s.iter().chain(&o.d))
        {
            a.iter_mut().zip(b).for_each(|(a, b)| *a += w * b);
        }
    }
}

impl SourceCurve {
    /// Prepares the source γ given by `geom` (the nodes and their spectral geometry, at X*):
    /// Fourier coefficients of the curve, the upsampled curve (N_up = N⌈√N⌉, by FFT zero
    /// padding, exact for the interpolant), the N_up × N interpolation matrix, and the self
    /// matrices S (Kress's rule) and D_PV + ½I for the on-curve values.
    /// Cost: O(N² + N_up N) (the two self matrices, N_up·N for the interpolation matrix built
    /// column by column in O(N · N_up log N_up)); memory 8N² + N_up N doubles.
    pub fn new(geom: &Geometry) -> Self {
        let n = geom.len();
        let sp = Spectral::new(n);
        let n_up = upsampled_size(n);
        let xu = sp.upsample(&geom.x, n_up);
        let yu = sp.upsample(&geom.y, n_up);
        let up_geom = Geometry::new(&xu, &yu, &Spectral::new(n_up));
        let mut up = vec![0.0; n_up * n];
        let mut e = vec![0.0; n];
        for k in 0..n {
            e.fill(0.0);
            e[k] = 1.0;
            for (q, v) in sp.upsample(&e, n_up).into_iter().enumerate() {
                up[q * n + k] = v;
            }
        }
        let mut s = Mat::<f64>::zeros(2 * n, 2 * n);
        single_layer::assemble(geom, &LogQuadrature::new(n), s.as_mut());
        let mut d = Mat::<f64>::zeros(2 * n, 2 * n);
        double_layer::assemble(geom, d.as_mut());
        let row_major = |m: &Mat<f64>, half: f64| {
            let mut v = vec![0.0; 4 * n * n];
            for r in 0..2 * n {
                for c in 0..2 * n {
                    v[r * 2 * n + c] = m[(r, c)] + if r == c { half } else { 0.0 };
                }
            }
            v
        };
        Self {
            n,
            h: geom.speed.iter().fold(0.0_f64, |m, s| m.max(*s)) * geom.h(),
            cx: sp.coefficients(&geom.x),
            cy: sp.coefficients(&geom.y),
            geom: geom.clone(),
            up_geom,
            up,
            self_s: row_major(&s, 0.0),
            self_d_ext: row_major(&d, 0.5),
            quad_up: LogQuadrature::new(n_up),
            on_curve: OnCurve::ShiftedKress,
        }
    }

    /// The same source with another on-curve rule (for the accuracy comparison).
    #[cfg(test)]
    pub(crate) fn with_on_curve(mut self, on_curve: OnCurve) -> Self {
        self.on_curve = on_curve;
        self
    }

    /// The source's h: the largest local node spacing max_k |X_α(k)|·2π/N.
    pub fn h(&self) -> f64 {
        self.h
    }

    /// Number of source nodes.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Always false.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// (X, X_α, X_αα) of the trigonometric interpolant at α: the Nyquist mode split between
    /// ±N/2 for X (as `Spectral::upsample`) and dropped from the derivatives (as `Spectral`).
    /// Cost O(N).
    fn eval(&self, a: f64) -> [[f64; 2]; 3] {
        let n = self.n;
        let step = Complex64::new(a.cos(), a.sin());
        let mut e = Complex64::new(1.0, 0.0);
        let mut out = [[self.cx[0].re, self.cy[0].re], [0.0; 2], [0.0; 2]];
        for k in 1..=n / 2 {
            e *= step;
            let kf = k as f64;
            for (c, d) in [(&self.cx, 0), (&self.cy, 1)] {
                if k == n / 2 {
                    out[0][d] += c[k].re * e.re;
                    continue;
                }
                let z = c[k] * e; // c_k e^{ikα} + conj = 2 Re z; ∂_α^p by (ik)^p
                out[0][d] += 2.0 * z.re;
                out[1][d] -= 2.0 * kf * z.im;
                out[2][d] -= 2.0 * kf * kf * z.re;
            }
        }
        out
    }

    /// Closest point of the curve to x: Newton on g(α) = (X(α) − x)·X_α(α) = 0 from the nearest
    /// node, g' = |X_α|² + (X − x)·X_αα, kept inside ±1 node step (≤ 12 iterations, stop at
    /// |Δα| < 1e-14); if Newton leaves that bracket or g' ≤ 0, golden-section search on
    /// |X(α) − x|² in the bracket. Returns (α0, distance). Cost O(N) per iteration.
    fn closest(&self, x: [f64; 2], k: usize) -> (f64, f64) {
        let step = 2.0 * PI / self.n as f64;
        let a_node = k as f64 * step;
        let dist2 = |a: f64| {
            let p = self.eval(a)[0];
            (p[0] - x[0]).powi(2) + (p[1] - x[1]).powi(2)
        };
        let mut a = a_node;
        let mut ok = false;
        for _ in 0..12 {
            let [p, d1, d2] = self.eval(a);
            let r = [p[0] - x[0], p[1] - x[1]];
            let g = r[0] * d1[0] + r[1] * d1[1];
            let dg = d1[0] * d1[0] + d1[1] * d1[1] + r[0] * d2[0] + r[1] * d2[1];
            if dg <= 0.0 {
                break;
            }
            let da = g / dg;
            a -= da;
            if (a - a_node).abs() > step {
                break;
            }
            if da.abs() < 1e-14 {
                ok = true;
                break;
            }
        }
        if !ok || dist2(a) > dist2(a_node) {
            // Golden section on [α_k − step, α_k + step].
            let r = 0.5 * (5f64.sqrt() - 1.0);
            let (mut lo, mut hi) = (a_node - step, a_node + step);
            let (mut c, mut d) = (hi - r * (hi - lo), lo + r * (hi - lo));
            let (mut fc, mut fd) = (dist2(c), dist2(d));
            for _ in 0..90 {
                if fc < fd {
                    hi = d;
                    d = c;
                    fd = fc;
                    c = hi - r * (hi - lo);
                    fc = dist2(c);
                } else {
                    lo = c;
                    c = d;
                    fc = fd;
                    d = lo + r * (hi - lo);
                    fd = dist2(d);
                }
            }
            a = 0.5 * (lo + hi);
            if dist2(a_node) < dist2(a) {
                a = a_node;
            }
        }
        (a.rem_euclid(2.0 * PI), dist2(a).sqrt())
    }

    /// Nearest node and its distance. Cost O(N).
    fn nearest_node(&self, x: [f64; 2]) -> (usize, f64) {
        let g = &self.geom;
        (0..self.n)
            .map(|k| (k, (x[0] - g.x[k]).hypot(x[1] - g.y[k])))
            .fold((0, f64::INFINITY), |b, c| if c.1 < b.1 { c } else { b })
    }

    /// Winding number of the node polygon about x ≠ 0 ⇔ x inside (valid away from the curve,
    /// d_node ≥ 2h, where polygon and curve agree). Cost O(N).
    fn polygon_contains(&self, x: [f64; 2]) -> bool {
        let g = &self.geom;
        let mut w = 0.0;
        for k in 0..self.n {
            let j = (k + 1) % self.n;
            let (ax, ay) = (g.x[k] - x[0], g.y[k] - x[1]);
            let (bx, by) = (g.x[j] - x[0], g.y[j] - x[1]);
            w += (ax * by - ay * bx).atan2(ax * bx + ay * by);
        }
        w.abs() > PI
    }

    /// Locates target x: nearest node, closest point (always, for the gap monitor), inside test
    /// (d_node < 2h: sign of (x − X(α0))·n(α0), n = (y_α, −x_α)/|X_α| outward; otherwise the
    /// winding number of the node polygon) and zone (module docs). Cost O(N) (Newton: ≤ 12 O(N)
    /// evaluations).
    pub fn locate(&self, x: [f64; 2]) -> Location {
        let (k, node_distance) = self.nearest_node(x);
        let (alpha, distance) = self.closest(x, k);
        let h = self.h;
        let [p, d1, _] = self.eval(alpha);
        let local_spacing = d1[0].hypot(d1[1]) * 2.0 * PI / self.n as f64;
        let inside = if node_distance < SCREEN * h {
            (x[0] - p[0]) * d1[1] - (x[1] - p[1]) * d1[0] <= 0.0 || distance == 0.0
        } else {
            self.polygon_contains(x)
        };
        let zone = if inside {
            Zone::Inside
        } else if node_distance >= FAR * h {
            Zone::Far
        } else if distance >= NEAR * local_spacing {
            Zone::Intermediate
        } else {
            Zone::Near { crowded: false }
        };
        Location {
            zone,
            distance,
            alpha,
            node_distance,
            local_spacing,
        }
    }

    /// Kernel rows at x by the trapezoidal rule on the curve `g` with weights |X_α| 2π/M:
    /// S: (w/4π)(−log ρ I + r⊗r/ρ²), D: (w/π)(r·n) r⊗r/ρ⁴. Cost: M logarithms, O(M) flops.
    fn kernel_rows(g: &Geometry, x: [f64; 2], out: &mut Rows) {
        let m = g.len();
        let h = g.h();
        for q in 0..m {
            let (rx, ry) = (x[0] - g.x[q], x[1] - g.y[q]);
            let rho2 = rx * rx + ry * ry;
            let w = g.speed[q] * h;
            let c = w / (4.0 * PI);
            let ls = -0.5 * rho2.ln();
            let (xx, xy, yy) = (rx * rx / rho2, rx * ry / rho2, ry * ry / rho2);
            out.s[0][q] = c * (ls + xx);
            out.s[0][m + q] = c * xy;
            out.s[1][q] = c * xy;
            out.s[1][m + q] = c * (ls + yy);
            let (nx, ny) = g.normal(q);
            let f = w / PI * (rx * nx + ry * ny) / rho2;
            out.d[0][q] = f * xx;
            out.d[0][m + q] = f * xy;
            out.d[1][q] = f * xy;
            out.d[1][m + q] = f * yy;
        }
    }

    /// Far rows at x: the plain N-point trapezoidal rule (QB 2014 eq. for the smooth kernel).
    /// Cost: N logarithms.
    fn far_rows(&self, x: [f64; 2], out: &mut Rows) {
        Self::kernel_rows(&self.geom, x, out);
    }

    /// Intermediate rows at x: the trapezoidal rule on the upsampled curve applied to the
    /// upsampled density, K_up(x)·blockdiag(U, U) with U the N_up × N interpolation matrix.
    /// Cost: N_up logarithms and 8 N_up N flops.
    fn upsampled_rows(&self, x: [f64; 2], scratch: &mut Rows, out: &mut Rows) {
        let (n, m) = (self.n, self.up_geom.len());
        Self::kernel_rows(&self.up_geom, x, scratch);
        for (o, s) in out
            .s
            .iter_mut()
            .chain(&mut out.d)
            .zip(scratch.s.iter().chain(&scratch.d))
        {
            o.fill(0.0);
            let (ox, oy) = o.split_at_mut(n);
            for q in 0..m {
                let u = &self.up[q * n..(q + 1) * n];
                let (a, b) = (s[q], s[m + q]);
                for k in 0..n {
                    ox[k] += a * u[k];
                    oy[k] += b * u[k];
                }
            }
        }
    }

    /// Near rows at x (distance d < h, closest parameter α0): with x0 = X(α0), n0 the outward
    /// normal there and the Lagrange points p_m = x0 + m β h n0, m = 1…6,
    /// row(x) = Σ_{m=0}^{6} ℓ_m(d) w_m, ℓ_m the Lagrange basis on the distances s_m = m β h,
    /// w_0 = the on-curve exterior-limit rows at α0, w_m = the upsampled rows at p_m
    /// (QB 2014 §3.4). The interpolation error is O((6βh)^7 ∂⁷_n u/7!): QB observe 5th order.
    /// Returns whether the segment is crowded (a p_m within h of a node, or inside γ).
    /// Cost: 6 upsampled rows (6 N_up logarithms, 48 N_up N flops) and O(N²).
    fn near_rows(
        &self,
        alpha: f64,
        d: f64,
        h: f64,
        scratch: &mut Rows,
        tmp: &mut Rows,
        out: &mut Rows,
    ) -> bool {
        let s: [f64; LAGRANGE_POINTS + 1] = std::array::from_fn(|m| m as f64 * BETA * h);
        let ell: [f64; LAGRANGE_POINTS + 1] = std::array::from_fn(|m| {
            (0..=LAGRANGE_POINTS)
                .filter(|&k| k != m)
                .map(|k| (d - s[k]) / (s[m] - s[k]))
                .product()
        });
        let [x0, d1, _] = self.eval(alpha);
        let speed = d1[0].hypot(d1[1]);
        let n0 = [d1[1] / speed, -d1[0] / speed];
        self.on_curve_rows(alpha, tmp);
        for r in out.s.iter_mut().chain(&mut out.d) {
            r.fill(0.0);
        }
        out.add_scaled(ell[0], tmp);
        let mut crowded = false;
        for m in 1..=LAGRANGE_POINTS {
            let p = [x0[0] + s[m] * n0[0], x0[1] + s[m] * n0[1]];
            crowded |= self.nearest_node(p).1 < h || self.polygon_contains(p);
            self.upsampled_rows(p, scratch, tmp);
            out.add_scaled(ell[m], tmp);
        }
        crowded
    }

    /// The rows of S and D of this source at the targets (tx\[t\], ty\[t\]), each target in its
    /// zone (module docs), with the distances, closest parameters and the contact flags.
    /// Cost per target: far N logs; intermediate N_up logs + 8 N_up N; near 7× that + O(N²);
    /// plus O(N) to locate it. Memory 8TN doubles for the result. Deterministic, sequential.
    pub fn rows(&self, tx: &[f64], ty: &[f64]) -> NearRows {
        assert_eq!(tx.len(), ty.len());
        let (t_count, n) = (tx.len(), self.n);
        let w = 2 * n;
        let mut res = NearRows {
            targets: t_count,
            n,
            single: vec![0.0; 2 * t_count * w],
            double: vec![0.0; 2 * t_count * w],
            distance: Vec::with_capacity(t_count),
            closest: Vec::with_capacity(t_count),
            inside: Vec::with_capacity(t_count),
            zone: Vec::with_capacity(t_count),
        };
        let mut rows = Rows::zeros(w);
        let mut tmp = Rows::zeros(w);
        let mut scratch = Rows::zeros(2 * self.up_geom.len());
        for t in 0..t_count {
            let x = [tx[t], ty[t]];
            let loc = self.locate(x);
            let mut zone = loc.zone;
            match loc.zone {
                Zone::Far => self.far_rows(x, &mut rows),
                Zone::Intermediate => self.upsampled_rows(x, &mut scratch, &mut rows),
                Zone::Near { .. } => {
                    let crowded = self.near_rows(
                        loc.alpha,
                        loc.distance,
                        loc.local_spacing,
                        &mut scratch,
                        &mut tmp,
                        &mut rows,
                    );
                    zone = Zone::Near { crowded };
                }
                Zone::Inside => self.on_curve_rows(loc.alpha, &mut rows),
            }
            for c in 0..2 {
                let r = (c * t_count + t) * w;
                res.single[r..r + w].copy_from_slice(&rows.s[c]);
                res.double[r..r + w].copy_from_slice(&rows.d[c]);
            }
            res.distance.push(loc.distance);
            res.closest.push(loc.alpha);
            res.inside.push(zone == Zone::Inside);
            res.zone.push(zone);
        }
        res
    }
}
