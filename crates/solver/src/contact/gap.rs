//! The gap of a pair of vesicles: min over the two curves of |x − y|.

use super::{BoundingBox, FAR};
use crate::curve::geometry::Geometry;
use rustfft::num_complex::Complex64;
use std::f64::consts::PI;

/// The gap of one pair of curves a, b.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gap {
    /// min |X_a(α) − X_b(β)| over the two trigonometric interpolants (in R). When `far`, the
    /// distance of the bounding boxes instead: a lower bound, more than [`FAR`].
    pub distance: f64,
    /// Node of a in the closest node pair (0 when `far`).
    pub node_a: usize,
    /// Node of b in the closest node pair (0 when `far`).
    pub node_b: usize,
    /// Parameter α ∈ [0, 2π) of the closest point on a (the node's when Newton was not kept;
    /// NaN when `far`).
    pub alpha_a: f64,
    /// Parameter of the closest point on b (likewise).
    pub alpha_b: f64,
    /// The boxes are more than [`FAR`] apart: `distance` is only their distance.
    pub far: bool,
}

/// [`pair_gap_boxed`] with the boxes computed here (O(N_a + N_b) more).
pub fn pair_gap(a: &Geometry, b: &Geometry) -> Gap {
    pair_gap_boxed(a, &BoundingBox::of(a), b, &BoundingBox::of(b))
}

/// The gap of curves a and b with bounding boxes `box_a`, `box_b`.
///
/// * Boxes more than [`FAR`] apart: their distance, flagged `far`. Cost O(1).
/// * Otherwise the closest node pair (k, l) by all N_a N_b squared distances, then a damped
///   2-D Newton descent on the trigonometric interpolants of the nodes (the curves the spectral
///   method represents), from (α_k, β_l). With r = X_a(α) − X_b(β), d = |r|, the gradient
///   g = (r·X_a′, −r·X_b′) and the Hessian of F = ½d²,
///   H_F = [[X_a′·X_a′ + r·X_a″, −X_a′·X_b′], [−X_a′·X_b′, X_b′·X_b′ − r·X_b″]], each iteration
///   tries two steps: Newton on d (Hessian (H_F − g gᵀ/d²)/d: quadratic convergence from a
///   node or two away even when the gap is far below the node spacing, where Newton on F alone
///   crawls at a rate 2/3, d being ~quartic in the tangential offset there) and Newton on F
///   (what converges to a crossing point, d = 0, where d is not smooth). It takes whichever
///   lowers d more among those whose Hessian is positive definite and that stay within two
///   nodes (±4π/N, `BRACKET`) of (α_k, β_l); it stops when neither lowers d, the step is below 1e-15 or
///   after 30 iterations (4–6 in practice). The distance never exceeds the node–node one,
///   which is returned when no step was taken (an upper bound, error O(h²) for smooth curves).
///   On a band-limited curve (a circle, an ellipse in its angle parameter) the interpolant is
///   the curve and the result is exact to rounding; otherwise its error is the interpolation
///   error, which falls spectrally with N. Curves that cross give ~0: use
///   [`super::curves_cross`] to tell. Cost: N_a N_b squared distances + O(N_a² + N_b²) for
///   the interpolants' coefficients (direct DFT) + O(N_a + N_b) per Newton trial.
///   Measured (release, ignored test `cost_per_pair`, a loaded 2-core machine): ~12 µs per near pair at N = 32, ~21 µs at
///   N = 48 (4–5 Newton iterations; the node–node scan is ~1 µs resp. ~3 µs of it, the rest the
///   DFTs and interpolant evaluations); 0.01 µs per far pair once the boxes are known.
pub fn pair_gap_boxed(a: &Geometry, box_a: &BoundingBox, b: &Geometry, box_b: &BoundingBox) -> Gap {
    let bd = box_a.distance(box_b);
    if bd > FAR {
        return Gap {
            distance: bd,
            node_a: 0,
            node_b: 0,
            alpha_a: f64::NAN,
            alpha_b: f64::NAN,
            far: true,
        };
    }
    let at_nodes = closest_nodes(a, b);
    if at_nodes.distance == 0.0 {
        return at_nodes;
    }
    let (s, t, d) = refine_closest(a, b, &at_nodes);
    if d <= at_nodes.distance {
        Gap {
            distance: d,
            alpha_a: s.rem_euclid(2.0 * PI),
            alpha_b: t.rem_euclid(2.0 * PI),
            ..at_nodes
        }
    } else {
        at_nodes
    }
}

/// The closest pair of nodes, by brute force. Cost N_a N_b distances.
fn closest_nodes(a: &Geometry, b: &Geometry) -> Gap {
    let (na, nb) = (a.len(), b.len());
    let (mut best2, mut kb, mut lb) = (f64::INFINITY, 0, 0);
    for k in 0..na {
        let (xk, yk) = (a.x[k], a.y[k]);
        for l in 0..nb {
            let (dx, dy) = (xk - b.x[l], yk - b.y[l]);
            let d2 = dx * dx + dy * dy;
            if d2 < best2 {
                best2 = d2;
                kb = k;
                lb = l;
            }
        }
    }
    Gap {
        distance: (a.x[kb] - b.x[lb]).hypot(a.y[kb] - b.y[lb]),
        node_a: kb,
        node_b: lb,
        alpha_a: kb as f64 * a.h(),
        alpha_b: lb as f64 * b.h(),
        far: false,
    }
}

/// 2-D Newton on the two trigonometric interpolants from the closest nodes, minimising the
/// distance: each iteration tries a step on d and one on ½d² (the second still finds a
/// crossing) and keeps whichever lowers d more, within [`BRACKET`] nodes of the start.
/// Returns (α_a, α_b, d). Cost O(N) per iteration (the interpolants' evaluation).
fn refine_closest(a: &Geometry, b: &Geometry, start: &Gap) -> (f64, f64, f64) {
    let (ha, hb) = (a.h(), b.h());
    let (a0, b0) = (start.alpha_a, start.alpha_b);
    let (pa, pb) = (TrigCurve::new(&a.x, &a.y), TrigCurve::new(&b.x, &b.y));
    let dot = |u: Complex64, v: Complex64| u.re * v.re + u.im * v.im;
    let dist = |s: f64, t: f64| (pa.eval(s)[0] - pb.eval(t)[0]).norm();
    let inside = |s: f64, t: f64| (s - a0).abs() <= BRACKET * ha && (t - b0).abs() <= BRACKET * hb;
    let (mut s, mut t, mut d) = (a0, b0, dist(a0, b0));
    for _ in 0..MAX_NEWTON {
        let [p, p1, p2] = pa.eval(s);
        let [q, q1, q2] = pb.eval(t);
        let r = p - q;
        let g = [dot(r, p1), -dot(r, q1)];
        let hf = [
            dot(p1, p1) + dot(r, p2),
            -dot(p1, q1),
            dot(q1, q1) - dot(r, q2),
        ];
        let r2 = dot(r, r);
        let hd = [
            hf[0] - g[0] * g[0] / r2,
            hf[1] - g[0] * g[1] / r2,
            hf[2] - g[1] * g[1] / r2,
        ];
        let mut next: Option<(f64, f64, f64)> = None;
        for h in [hd, hf] {
            let det = h[0] * h[2] - h[1] * h[1];
            if !(det > 0.0 && h[0] > 0.0) {
                continue;
            }
            let (cs, ct) = (
                s - (h[2] * g[0] - h[1] * g[1]) / det,
                t - (h[0] * g[1] - h[1] * g[0]) / det,
            );
            if !inside(cs, ct) {
                continue;
            }
            let cd = dist(cs, ct);
            if cd < next.map_or(d, |n| n.2) {
                next = Some((cs, ct, cd));
            }
        }
        let Some((ns, nt, nd)) = next else { break };
        let moved = (ns - s).abs().max((nt - t).abs());
        (s, t, d) = (ns, nt, nd);
        if moved < 1e-15 {
            break;
        }
    }
    (s, t, d)
}

/// How far (in nodes, each curve in its own parameter) the refined closest points may lie from
/// the closest node pair. The node pair can be off by more than one node: node k of a is within
/// half a node of the true closest point, but l is the node of b nearest to X_a,k, whose
/// projection on b is itself displaced by up to half a node of a (in b's parameter, scaled by
/// the ratio of the arclength elements): for two circles of radii 1 and 0.7 on equal N that is
/// up to 1.2 nodes (`circle_gap_is_exact_at_every_n`, N = 48, gap 1e-6).
const BRACKET: f64 = 2.0;

/// Newton iterations of [`pair_gap_boxed`] at most.
const MAX_NEWTON: usize = 30;

/// The gaps of all pairs i < j, in the order (0, 1), (0, 2), …, (1, 2), …: the per-step monitor.
/// Cost: one box per curve (O(Σ N_i)), then O(1) per far pair and [`pair_gap_boxed`]'s cost per
/// near pair.
pub fn all_gaps(geometries: &[&Geometry]) -> Vec<(usize, usize, Gap)> {
    let boxes: Vec<BoundingBox> = geometries.iter().map(|g| BoundingBox::of(g)).collect();
    let m = geometries.len();
    let mut out = Vec::with_capacity(m * m.saturating_sub(1) / 2);
    for i in 0..m {
        for j in i + 1..m {
            let g = pair_gap_boxed(geometries[i], &boxes[i], geometries[j], &boxes[j]);
            out.push((i, j, g));
        }
    }
    out
}

/// The trigonometric interpolant z(α) = Σ_{|k|<N/2} ẑ_k e^{ikα} + ẑ_{N/2} cos(Nα/2) of the
/// nodes z_j = x_j + i y_j (the Nyquist mode split evenly between ±N/2, as in
/// [`crate::curve::redistribute::Interpolant`], so x and y are real), with its exact first and
/// second derivatives (the Nyquist term included, so Newton finds stationary points of this
/// very function).
struct TrigCurve {
    /// ẑ in FFT order.
    c: Vec<Complex64>,
}

impl TrigCurve {
    /// ẑ_k = (1/N) Σ_j z_j e^{−2πijk/N}, by a direct DFT with an exact twiddle table. Cost
    /// O(N²).
    fn new(x: &[f64], y: &[f64]) -> Self {
        let n = x.len();
        let tw: Vec<Complex64> = (0..n)
            .map(|m| Complex64::from_polar(1.0, -2.0 * PI * m as f64 / n as f64))
            .collect();
        let z: Vec<Complex64> = x
            .iter()
            .zip(y)
            .map(|(&x, &y)| Complex64::new(x, y))
            .collect();
        let c = (0..n)
            .map(|k| {
                let (mut s, mut m) = (Complex64::new(0.0, 0.0), 0);
                for zj in &z {
                    s += zj * tw[m];
                    m += k;
                    if m >= n {
                        m -= n;
                    }
                }
                s / n as f64
            })
            .collect();
        Self { c }
    }

    /// [z, z′, z″] at α. Cost O(N): one sin/cos, the other modes by e^{ikα} = e^{iα}e^{i(k−1)α}.
    fn eval(&self, a: f64) -> [Complex64; 3] {
        let n = self.c.len();
        let step = Complex64::from_polar(1.0, a);
        let mut e = Complex64::new(1.0, 0.0);
        let (mut z, mut z1, mut z2) = (
            self.c[0],
            Complex64::new(0.0, 0.0),
            Complex64::new(0.0, 0.0),
        );
        for k in 1..n / 2 {
            e *= step;
            let kf = k as f64;
            let (plus, minus) = (self.c[k] * e, self.c[n - k] * e.conj());
            z += plus + minus;
            z1 += Complex64::new(0.0, kf) * (plus - minus);
            z2 -= kf * kf * (plus + minus);
        }
        let h = (n / 2) as f64;
        let (cn, sn) = ((h * a).cos(), (h * a).sin());
        let cny = self.c[n / 2];
        z += cny * cn;
        z1 -= cny * (h * sn);
        z2 -= cny * (h * h * cn);
        [z, z1, z2]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::testing::{circle, ellipse};

    #[test]
    fn interpolant_reproduces_nodes_and_derivatives() {
        let g = ellipse(32, 2.0, 0.5, 0.3, (1.0, -1.0), 0.1);
        let p = TrigCurve::new(&g.x, &g.y);
        for j in [0, 5, 17, 31] {
            let [z, z1, _] = p.eval(j as f64 * g.h());
            assert!((z.re - g.x[j]).abs() < 1e-13 && (z.im - g.y[j]).abs() < 1e-13);
            assert!((z1.re - g.xa[j]).abs() < 1e-12 && (z1.im - g.ya[j]).abs() < 1e-12);
        }
        // Between nodes: the ellipse is band-limited, so the interpolant is the curve.
        let a = 0.777;
        let [z, _, z2] = p.eval(a);
        let t = a + 0.1;
        let (xe, ye) = (2.0 * t.cos(), 0.5 * t.sin());
        let (c, s) = (0.3f64.cos(), 0.3f64.sin());
        assert!((z.re - (1.0 + c * xe - s * ye)).abs() < 1e-13);
        assert!((z.im - (-1.0 + s * xe + c * ye)).abs() < 1e-13);
        // z'' = −(z − centre) for an ellipse in its angle parameter.
        assert!((z2.re + (z.re - 1.0)).abs() < 1e-12 && (z2.im + (z.im + 1.0)).abs() < 1e-12);
    }

    /// Two circles at centre distance D: gap D − r1 − r2 exactly. A circle's coordinates are
    /// single Fourier modes, so its interpolant is the circle and the refined gap is exact up
    /// to rounding of coordinates of size ~|c| ≤ 5 (a few 1e-16 each, and Newton's last step
    /// below 1e-15): tolerance 1e-12 at every N. The closest points lie between nodes (the line
    /// of centres is at 0.4 rad, phases off the grid), so the node–node value alone is off by
    /// O(h²) and the test also checks that the refinement matters.
    #[test]
    fn circle_gap_is_exact_at_every_n() {
        let (r1, r2, dir) = (1.0, 0.7, 0.4f64);
        let mut worst = 0.0f64;
        for &n in &[16usize, 32, 48, 64] {
            for &g in &[1e-6, 1e-3, 0.05, 0.5, 3.0] {
                let d = r1 + r2 + g;
                let c2 = (0.3 + d * dir.cos(), -0.2 + d * dir.sin());
                let a = circle(n, r1, (0.3, -0.2), 0.123);
                let b = circle(n, r2, c2, -0.456);
                let gap = pair_gap(&a, &b);
                let err = (gap.distance - g).abs();
                worst = worst.max(err);
                assert!(!gap.far && err < 1e-12, "N = {n}, g = {g}: error {err:e}");
                // Closest points: on a at angle `dir` (α = dir − phase), on b at dir + π.
                let ea = (gap.alpha_a + 0.123 - dir).rem_euclid(2.0 * PI);
                assert!(
                    ea.min(2.0 * PI - ea) < 1e-6,
                    "N = {n}, g = {g}: α_a {}",
                    gap.alpha_a
                );
                let node =
                    (a.x[gap.node_a] - b.x[gap.node_b]).hypot(a.y[gap.node_a] - b.y[gap.node_b]);
                if n <= 32 {
                    assert!(
                        node - g > 1e-4,
                        "N = {n}: node–node error only {:e}",
                        node - g
                    );
                }
                // Symmetric.
                let back = pair_gap(&b, &a);
                assert!((back.distance - gap.distance).abs() < 1e-13);
            }
        }
        eprintln!("circles: largest |gap − exact| {worst:.1e}");
        // Far pairs: the box distance, a lower bound, flagged.
        let a = circle(32, 1.0, (0.0, 0.0), 0.0);
        let b = circle(32, 1.0, (20.0, 0.0), 0.0);
        let gap = pair_gap(&a, &b);
        assert!(gap.far && gap.distance <= 18.0 && gap.distance > FAR && gap.alpha_a.is_nan());
    }

    /// Windowed brute force on the exact parameterisations: a global 2000 × 2000 search
    /// locates the closest pair, then all pairs of 100 000-per-curve equispaced parameters in
    /// ±0.05 rad windows about it (1 592 × 1 592 points). Sampled points lie on the curve, so
    /// the brute force is an upper bound of the true gap, above it by at most ~½ H_d (Δ/2)²
    /// (Δ = 2π/10⁵, H_d the Hessian of the distance, ≲ 10² here): ~1e-7.
    fn brute_force(pa: &dyn Fn(f64) -> (f64, f64), pb: &dyn Fn(f64) -> (f64, f64)) -> f64 {
        let search = |m: usize, a0: f64, b0: f64, w: f64| {
            let (mut best, mut sa, mut sb) = (f64::INFINITY, 0.0, 0.0);
            let pts = |p: &dyn Fn(f64) -> (f64, f64), c: f64| -> Vec<(f64, f64, f64)> {
                let k = (w * m as f64 / (2.0 * PI)).ceil() as i64;
                (-k..=k)
                    .map(|i| {
                        let t = c + i as f64 * 2.0 * PI / m as f64;
                        let (x, y) = p(t);
                        (t, x, y)
                    })
                    .collect()
            };
            let (qa, qb) = (pts(pa, a0), pts(pb, b0));
            for &(s, x, y) in &qa {
                for &(t, u, v) in &qb {
                    let d = (x - u).hypot(y - v);
                    if d < best {
                        (best, sa, sb) = (d, s, t);
                    }
                }
            }
            (best, sa, sb)
        };
        let (_, a0, b0) = search(2000, 0.0, 0.0, PI);
        search(100_000, a0, b0, 0.05).0
    }

    fn ellipse_fn(a: f64, b: f64, phi: f64, c: (f64, f64)) -> impl Fn(f64) -> (f64, f64) {
        move |t: f64| {
            let (cs, sn) = (phi.cos(), phi.sin());
            let (x, y) = (a * t.cos(), b * t.sin());
            (c.0 + cs * x - sn * y, c.1 + sn * x + cs * y)
        }
    }

    #[test]
    fn ellipse_gap_matches_dense_sampling() {
        // Two ν ≈ 0.6-like ellipses (semi-axes 1.86 × 0.54), tilted, at gaps 0.49 and 0.35,
        // and moved along the first direction to a gap of 0.02 (bisection on the N = 64 gap).
        let (mut lo, mut hi) = (0.5, 1.0);
        for _ in 0..50 {
            let m = 0.5 * (lo + hi);
            let b = ellipse(64, 1.86, 0.54, -1.1, (2.6 * m, 1.2 * m), 0.0);
            let a = ellipse(64, 1.86, 0.54, 0.3, (0.0, 0.0), 0.0);
            if crate::contact::curves_cross(&a, &b) || pair_gap(&a, &b).distance < 0.02 {
                lo = m
            } else {
                hi = m
            }
        }
        for &(cx, cy) in &[(2.6, 1.2), (2.2, 1.6), (2.6 * hi, 1.2 * hi)] {
            let ea = ellipse_fn(1.86, 0.54, 0.3, (0.0, 0.0));
            let eb = ellipse_fn(1.86, 0.54, -1.1, (cx, cy));
            let reference = brute_force(&ea, &eb);
            for &n in &[32usize, 48] {
                let a = ellipse(n, 1.86, 0.54, 0.3, (0.0, 0.0), 0.0);
                let b = ellipse(n, 1.86, 0.54, -1.1, (cx, cy), 0.0);
                let gap = pair_gap(&a, &b);
                assert!(!crate::contact::curves_cross(&a, &b) && gap.distance > 1e-3);
                let diff = reference - gap.distance;
                eprintln!(
                    "ellipses at ({cx}, {cy}), N = {n}: gap {:.12}, brute − gap {diff:.2e}",
                    gap.distance
                );
                assert!(
                    (-1e-12..2e-7).contains(&diff),
                    "N = {n}: brute force − gap = {diff:e}"
                );
            }
        }
    }

    /// A curve that is not band-limited, r(θ) = exp(0.25 cos 3θ) sampled in θ, beside an
    /// ellipse: the refined gap converges spectrally to the N = 256 value (itself checked
    /// against the dense sampling of the exact curve).
    #[test]
    fn gap_converges_spectrally_on_a_curve_that_is_not_band_limited() {
        let star = |t: f64| {
            let r = (0.25 * (3.0 * t).cos()).exp();
            (r * t.cos(), r * t.sin())
        };
        let (c, phi) = ((2.75, 0.4), 0.5);
        let curve = |n: usize| {
            let t = crate::curve::spectral::nodes(n);
            let (x, y): (Vec<f64>, Vec<f64>) = t.iter().map(|&t| star(t)).unzip();
            Geometry::new(&x, &y, &crate::curve::spectral::Spectral::new(n))
        };
        let fine = pair_gap(&curve(256), &ellipse(256, 1.2, 0.6, phi, c, 0.0)).distance;
        let brute = brute_force(&star, &ellipse_fn(1.2, 0.6, phi, c));
        eprintln!(
            "star–ellipse gap {fine:.12} (N = 256), brute force − it {:.2e}",
            brute - fine
        );
        assert!((-1e-12..2e-7).contains(&(brute - fine)));
        let mut errs = Vec::new();
        for &n in &[16usize, 24, 32, 48, 64] {
            let g = pair_gap(&curve(n), &ellipse(n, 1.2, 0.6, phi, c, 0.0));
            errs.push((n, (g.distance - fine).abs()));
        }
        eprintln!("errors vs N = 256: {errs:?}");
        assert!(errs[4].1 < 1e-10 && errs[2].1 < 1e-5, "{errs:?}");
        assert!(
            errs.windows(2).all(|w| w[1].1 < w[0].1 || w[1].1 < 1e-13),
            "{errs:?}"
        );
    }

    /// Cost per near pair (run with `--ignored --nocapture`, release).
    #[test]
    #[ignore]
    fn cost_per_pair() {
        for &n in &[32usize, 48] {
            let a = ellipse(n, 1.86, 0.54, 0.3, (0.0, 0.0), 0.0);
            let b = ellipse(n, 1.86, 0.54, -1.1, (2.6, 1.2), 0.0);
            let far = ellipse(n, 1.86, 0.54, -1.1, (30.0, 0.9), 0.0);
            let (ba, bb, bf) = (
                BoundingBox::of(&a),
                BoundingBox::of(&b),
                BoundingBox::of(&far),
            );
            let reps = 20_000;
            let t0 = std::time::Instant::now();
            let mut s = 0.0;
            for _ in 0..reps {
                s += pair_gap_boxed(&a, &ba, &b, &bb).distance;
            }
            let near = t0.elapsed().as_secs_f64() / reps as f64;
            let t0 = std::time::Instant::now();
            for _ in 0..reps {
                s += pair_gap_boxed(&a, &ba, &far, &bf).distance;
            }
            let farc = t0.elapsed().as_secs_f64() / reps as f64;
            let t0 = std::time::Instant::now();
            for _ in 0..reps {
                s += crate::contact::repulsion(&[&a, &b], |_, _| crate::contact::ContactLaw {
                    range: 0.1,
                    strength: 1.0,
                })[0]
                    .0[0];
            }
            let rep = t0.elapsed().as_secs_f64() / reps as f64;
            eprintln!(
                "N = {n}: near pair gap {:.2} µs, far pair (boxes given) {:.3} µs, repulsion of a near pair {:.2} µs ({s:.1})",
                near * 1e6,
                farc * 1e6,
                rep * 1e6
            );
        }
    }
}
