//! Accuracy tests of the near-singular rows against exact exterior Stokes fields (design §3.4).
//! Run in release: `cargo test --release -p vesphase-solver --lib near_singular`.
//! The accuracy table: `cargo test --release -p vesphase-solver --lib near_singular -- --ignored
//! --nocapture accuracy_table`.

use super::*;
use crate::curve::shape::aspect_ratio_for;
use crate::curve::spectral::nodes;

/// Test shapes, both band-limited so the N-node interpolant *is* the curve: the ν = 0.65 start
/// ellipse (semi-axes √q, 1/√q, area π) and the same ellipse with the radial perturbation
/// 1 + 0.12 cos 3θ + 0.05 sin 5θ (non-elliptic, with concave parts).
#[derive(Clone, Copy, Debug)]
enum Shape {
    Ellipse,
    Perturbed,
}

impl Shape {
    /// (X(θ), X'(θ)).
    fn at(self, t: f64) -> ([f64; 2], [f64; 2]) {
        let q = aspect_ratio_for(0.65);
        let (a, b) = (q.sqrt(), 1.0 / q.sqrt());
        let (e3, e5) = match self {
            Shape::Ellipse => (0.0, 0.0),
            Shape::Perturbed => (0.12, 0.05),
        };
        let r = 1.0 + e3 * (3.0 * t).cos() + e5 * (5.0 * t).sin();
        let dr = -3.0 * e3 * (3.0 * t).sin() + 5.0 * e5 * (5.0 * t).cos();
        let (c, s) = (t.cos(), t.sin());
        (
            [a * r * c, b * r * s],
            [a * (dr * c - r * s), b * (dr * s + r * c)],
        )
    }

    fn normal(self, t: f64) -> [f64; 2] {
        let (_, d) = self.at(t);
        let s = d[0].hypot(d[1]);
        [d[1] / s, -d[0] / s]
    }

    fn geometry(self, n: usize) -> Geometry {
        let (x, y): (Vec<f64>, Vec<f64>) = nodes(n)
            .iter()
            .map(|&t| self.at(t).0)
            .map(|p| (p[0], p[1]))
            .unzip();
        Geometry::new(&x, &y, &Spectral::new(n))
    }
}

const Z: [f64; 2] = [0.3, 0.1];
const F: [f64; 2] = [1.0, -0.7];

/// Stokeslet u(x) = G(x − z)F, G = (1/4π)(−log ρ I + r⊗r/ρ²).
fn stokeslet(x: [f64; 2]) -> [f64; 2] {
    let r = [x[0] - Z[0], x[1] - Z[1]];
    let rho2 = r[0] * r[0] + r[1] * r[1];
    let rf = (r[0] * F[0] + r[1] * F[1]) / rho2;
    let l = -0.5 * rho2.ln();
    [
        (l * F[0] + rf * r[0]) / (4.0 * PI),
        (l * F[1] + rf * r[1]) / (4.0 * PI),
    ]
}

/// Its traction on a surface with normal n at y: t_k = −(1/π)(r·n)(r·F) r_k/ρ⁴, r = y − z
/// (stress σ_ik = T_ijk F_j, T_ijk = −(1/π) r_i r_j r_k/ρ⁴; pressure r·F/(2πρ²)).
fn traction(y: [f64; 2], n: [f64; 2]) -> [f64; 2] {
    let r = [y[0] - Z[0], y[1] - Z[1]];
    let rho2 = r[0] * r[0] + r[1] * r[1];
    let c = -(r[0] * n[0] + r[1] * n[1]) * (r[0] * F[0] + r[1] * F[1]) / (PI * rho2 * rho2);
    [c * r[0], c * r[1]]
}

/// Rigid motion U + ω × (y − c), c = 0 the centroid of both shapes.
fn rigid(y: [f64; 2]) -> [f64; 2] {
    [0.4 - 0.8 * y[1], -0.3 + 0.8 * y[0]]
}

/// The four densities at the nodes of γ, [x…; y…]: n, Stokeslet traction t, u|γ, rigid.
fn densities(g: &Geometry) -> [Vec<f64>; 4] {
    let n = g.len();
    let mut out: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0; 2 * n]);
    for k in 0..n {
        let y = [g.x[k], g.y[k]];
        let nk = [g.normal(k).0, g.normal(k).1];
        for (o, v) in out
            .iter_mut()
            .zip([nk, traction(y, nk), stokeslet(y), rigid(y)])
        {
            o[k] = v[0];
            o[n + k] = v[1];
        }
    }
    out
}

/// Targets X(α_t) + δh n(α_t), α_t = (k + 0.37)·2π/64, k < 64 (off the nodes).
fn targets(shape: Shape, delta_h: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let a: Vec<f64> = (0..64)
        .map(|k| (k as f64 + 0.37) * 2.0 * PI / 64.0)
        .collect();
    let (x, y) = a
        .iter()
        .map(|&t| {
            let (p, _) = shape.at(t);
            let nn = shape.normal(t);
            (p[0] + delta_h * nn[0], p[1] + delta_h * nn[1])
        })
        .unzip();
    (x, y, a)
}

/// The plain N-point trapezoidal rows at every target, written out independently of the module
/// (same floating-point expression as its far zone, so the far zone must match bit for bit).
fn plain_rows(g: &Geometry, tx: &[f64], ty: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let (n, t_count) = (g.len(), tx.len());
    let (mut s, mut d) = (vec![0.0; 4 * n * t_count], vec![0.0; 4 * n * t_count]);
    for t in 0..t_count {
        let (r0, r1) = (t * 2 * n, (t_count + t) * 2 * n);
        for q in 0..n {
            let (rx, ry) = (tx[t] - g.x[q], ty[t] - g.y[q]);
            let rho2 = rx * rx + ry * ry;
            let w = g.speed[q] * g.h();
            let c = w / (4.0 * PI);
            let ls = -0.5 * rho2.ln();
            let (xx, xy, yy) = (rx * rx / rho2, rx * ry / rho2, ry * ry / rho2);
            s[r0 + q] = c * (ls + xx);
            s[r0 + n + q] = c * xy;
            s[r1 + q] = c * xy;
            s[r1 + n + q] = c * (ls + yy);
            let (nx, ny) = g.normal(q);
            let f = w / PI * (rx * nx + ry * ny) / rho2;
            d[r0 + q] = f * xx;
            d[r0 + n + q] = f * xy;
            d[r1 + q] = f * xy;
            d[r1 + n + q] = f * yy;
        }
    }
    (s, d)
}

/// Reference S and D of the *interpolated* density: trapezoid on the curve and density both
/// FFT-upsampled to 1024·N points (error ~ e^{−2π·0.01·1024} at 0.01h: none).
fn reference(g: &Geometry, dens: &[f64], tx: &[f64], ty: &[f64], double: bool) -> Vec<f64> {
    let n = g.len();
    let m = 1024 * n;
    let sp = Spectral::new(n);
    let gu = Geometry::new(
        &sp.upsample(&g.x, m),
        &sp.upsample(&g.y, m),
        &Spectral::new(m),
    );
    let (fx, fy) = (sp.upsample(&dens[..n], m), sp.upsample(&dens[n..], m));
    let t_count = tx.len();
    let mut out = vec![0.0; 2 * t_count];
    for t in 0..t_count {
        let (mut ux, mut uy) = (0.0, 0.0);
        for q in 0..m {
            let (rx, ry) = (tx[t] - gu.x[q], ty[t] - gu.y[q]);
            let rho2 = rx * rx + ry * ry;
            let w = gu.speed[q] * gu.h();
            let rf = (rx * fx[q] + ry * fy[q]) / rho2;
            if double {
                let (nx, ny) = gu.normal(q);
                let c = w / PI * (rx * nx + ry * ny) / rho2 * rf;
                ux += c * rx;
                uy += c * ry;
            } else {
                let l = -0.5 * rho2.ln();
                ux += w / (4.0 * PI) * (l * fx[q] + rf * rx);
                uy += w / (4.0 * PI) * (l * fy[q] + rf * ry);
            }
        }
        out[t] = ux;
        out[t_count + t] = uy;
    }
    out
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
}

/// Errors at one (shape, N, distance), each relative to the max |field| over the targets:
/// S\[t\] vs reference, D\[u\] vs reference, the identity D\[u\] − S\[t\] − u_exact (rel. max|u|),
/// S\[n\] (rel. max|S_ref\[t\]|·max|t|⁻¹… i.e. absolute, |n| = 1) and D\[rigid\] (absolute, rel.
/// max|rigid| on γ); [near-singular, plain trapezoid] for each.
#[derive(Debug)]
struct Errors {
    s: [f64; 2],
    d: [f64; 2],
    identity: [f64; 2],
    s_normal: [f64; 2],
    d_rigid: [f64; 2],
    /// S and D of the band-limited density (cos 2α + 0.5, sin α + 0.3 cos 3α) vs reference.
    smooth: [[f64; 2]; 2],
    zones: [usize; 3],
}

fn measure(shape: Shape, n: usize, delta: f64) -> Errors {
    measure_with(shape, n, delta, OnCurve::ShiftedKress)
}

fn measure_with(shape: Shape, n: usize, delta: f64, on_curve: OnCurve) -> Errors {
    let g = shape.geometry(n);
    let src = SourceCurve::new(&g).with_on_curve(on_curve);
    let (tx, ty, _) = targets(shape, delta * src.h());
    let rows = src.rows(&tx, &ty);
    assert!(rows.inside.iter().all(|i| !i), "targets are outside");
    let (ps, pd) = plain_rows(&g, &tx, &ty);
    let [nrm, trac, u, rig] = densities(&g);
    let s_ref = reference(&g, &trac, &tx, &ty, false);
    let d_ref = reference(&g, &u, &tx, &ty, true);
    let exact: Vec<f64> = {
        let e: Vec<[f64; 2]> = tx
            .iter()
            .zip(&ty)
            .map(|(&x, &y)| stokeslet([x, y]))
            .collect();
        e.iter()
            .map(|v| v[0])
            .chain(e.iter().map(|v| v[1]))
            .collect()
    };
    let rig_scale = max_abs(&rig);
    let mut e = Errors {
        s: [0.0; 2],
        d: [0.0; 2],
        identity: [0.0; 2],
        s_normal: [0.0; 2],
        d_rigid: [0.0; 2],
        smooth: [[0.0; 2]; 2],
        zones: [0; 3],
    };
    let al = nodes(n);
    let smooth: Vec<f64> = al
        .iter()
        .map(|&a| (2.0 * a).cos() + 0.5)
        .chain(al.iter().map(|&a| a.sin() + 0.3 * (3.0 * a).cos()))
        .collect();
    let smooth_ref = [
        reference(&g, &smooth, &tx, &ty, false),
        reference(&g, &smooth, &tx, &ty, true),
    ];
    for (i, (s, d)) in [(&rows.single, &rows.double), (&ps, &pd)]
        .into_iter()
        .enumerate()
    {
        let st = mat_vec(s, &trac);
        let du = mat_vec(d, &u);
        e.s[i] = max_diff(&st, &s_ref) / max_abs(&s_ref);
        e.d[i] = max_diff(&du, &d_ref) / max_abs(&d_ref);
        let id: Vec<f64> = du.iter().zip(&st).map(|(a, b)| a - b).collect();
        e.identity[i] = max_diff(&id, &exact) / max_abs(&exact);
        e.s_normal[i] = max_abs(&mat_vec(s, &nrm));
        e.d_rigid[i] = max_abs(&mat_vec(d, &rig)) / rig_scale;
        for (j, m) in [s, d].into_iter().enumerate() {
            e.smooth[j][i] =
                max_diff(&mat_vec(m, &smooth), &smooth_ref[j]) / max_abs(&smooth_ref[j]);
        }
    }
    for z in &rows.zone {
        match z {
            Zone::Far => e.zones[0] += 1,
            Zone::Intermediate => e.zones[1] += 1,
            Zone::Near { .. } => e.zones[2] += 1,
            Zone::Inside => unreachable!(),
        }
    }
    e
}

#[test]
fn stokeslet_identity_holds_at_far_targets() {
    // Re-derivation check of design §3.4 (identity 3), and identities 1–2, with a 512-node source
    // at targets 0.5 … 2 R outside (plain trapezoid there: exact to rounding).
    for shape in [Shape::Ellipse, Shape::Perturbed] {
        let g = shape.geometry(512);
        let [nrm, trac, u, rig] = densities(&g);
        for off in [0.5, 1.0, 2.0] {
            let (tx, ty, _) = targets(shape, off);
            let (s, d) = plain_rows(&g, &tx, &ty);
            let (st, du) = (mat_vec(&s, &trac), mat_vec(&d, &u));
            let exact: Vec<f64> = {
                let e: Vec<[f64; 2]> = tx
                    .iter()
                    .zip(&ty)
                    .map(|(&x, &y)| stokeslet([x, y]))
                    .collect();
                e.iter()
                    .map(|v| v[0])
                    .chain(e.iter().map(|v| v[1]))
                    .collect()
            };
            let id: Vec<f64> = du.iter().zip(&st).map(|(a, b)| a - b).collect();
            let err = max_diff(&id, &exact) / max_abs(&exact);
            // The wrong sign of either layer is O(1) off.
            let sum: Vec<f64> = du.iter().zip(&st).map(|(a, b)| a + b).collect();
            let wrong = max_diff(&sum, &exact) / max_abs(&exact);
            let (sn, dr) = (max_abs(&mat_vec(&s, &nrm)), max_abs(&mat_vec(&d, &rig)));
            eprintln!(
                "{shape:?} at {off}: identity {err:.1e} (D + S: {wrong:.1e}), S[n] {sn:.1e}, D[rigid] {dr:.1e}"
            );
            assert!(err < 1e-12 && wrong > 0.1 && sn < 1e-13 && dr < 1e-13);
        }
    }
}

#[test]
fn far_zone_is_the_plain_trapezoidal_rule_bit_for_bit() {
    for shape in [Shape::Ellipse, Shape::Perturbed] {
        let g = shape.geometry(48);
        let src = SourceCurve::new(&g);
        let (tx, ty, _) = targets(shape, 5.5 * src.h());
        let (tx2, ty2, _) = targets(shape, 3.0);
        let (tx, ty) = ([tx, tx2].concat(), [ty, ty2].concat());
        let rows = src.rows(&tx, &ty);
        // Near a concave part the normal lines converge, so not every 5.5h target is far.
        let far: Vec<usize> = (0..tx.len())
            .filter(|&t| rows.zone[t] == Zone::Far)
            .collect();
        assert!(far.len() > 100, "{shape:?}: {} far", far.len());
        let (s, d) = plain_rows(&g, &tx, &ty);
        let w = 2 * g.len();
        for &t in &far {
            for r in [t, tx.len() + t] {
                assert!(rows.single[r * w..(r + 1) * w] == s[r * w..(r + 1) * w]);
                assert!(rows.double[r * w..(r + 1) * w] == d[r * w..(r + 1) * w]);
            }
        }
    }
}

#[test]
fn closest_point_and_distance_are_the_constructed_ones() {
    // Targets built along the exact normal at α_t: the closest parameter is α_t, the distance δh.
    for shape in [Shape::Ellipse, Shape::Perturbed] {
        let src = SourceCurve::new(&shape.geometry(32));
        for delta in [0.01, 0.1, 1.0, 3.0] {
            let (tx, ty, a) = targets(shape, delta * src.h());
            let rows = src.rows(&tx, &ty);
            for t in 0..tx.len() {
                // The closest distance never exceeds the constructed one; it equals it (and the
                // foot is α_t) below the local radius of curvature, certainly at δ ≤ 0.1.
                assert!(rows.distance[t] <= delta * src.h() * (1.0 + 1e-12));
                if delta <= 0.1 {
                    assert!(
                        (rows.closest[t] - a[t]).abs() < 1e-12,
                        "{shape:?} {delta} {t}"
                    );
                    assert!((rows.distance[t] - delta * src.h()).abs() < 1e-14);
                }
            }
        }
    }
}

#[test]
fn targets_inside_the_source_are_reported_not_panicked_on() {
    let src = SourceCurve::new(&Shape::Perturbed.geometry(32));
    let (mut tx, mut ty, _) = targets(Shape::Perturbed, -0.01 * src.h());
    tx.extend([0.0, 0.2, 10.0]);
    ty.extend([0.0, -0.1, 0.0]);
    let rows = src.rows(&tx, &ty);
    let k = tx.len();
    assert!(rows.inside[..k - 1].iter().all(|&i| i), "{:?}", rows.inside);
    assert!(!rows.inside[k - 1] && rows.zone[k - 1] == Zone::Far);
    assert!(
        rows.single
            .iter()
            .chain(&rows.double)
            .all(|v| v.is_finite())
    );
}

#[test]
fn near_singular_rows_match_exact_fields_where_the_plain_rule_fails() {
    // Bounds: ~3× the largest error measured over both shapes and δ ∈ {0.01, 0.1, 0.5, 1}h
    // (docs/many-vesicles-near-singular.md, made by `accuracy_table`). `quad`: S[t], D[u],
    // S[smooth], D[smooth] against the 1024N reference (quadrature error alone; measured max
    // 1.1e-2, 5.2e-3, 2.8e-3 at N = 32, 48, 64); `exact`: the identity, S[n], D[rigid], which
    // also carry the N-point density's own error (measured max 2.1e-2, 1.7e-3, 3.4e-4).
    let bound = |n: usize| match n {
        32 => (3e-2, 6e-2),
        48 => (1.5e-2, 5e-3),
        _ => (8e-3, 1e-3),
    };
    for shape in [Shape::Ellipse, Shape::Perturbed] {
        for n in [32, 48, 64] {
            for delta in [0.01, 0.1, 1.0] {
                let e = measure(shape, n, delta);
                eprintln!("{shape:?} N={n} {delta}h: {e:?}");
                let quad = e.s[0].max(e.d[0]).max(e.smooth[0][0]).max(e.smooth[1][0]);
                let exact = e.identity[0].max(e.s_normal[0]).max(e.d_rigid[0]);
                let (bq, be) = bound(n);
                assert!(
                    quad < bq && exact < be,
                    "{shape:?} N = {n} at {delta}h: {e:?}"
                );
                if delta == 0.01 {
                    // The plain rule is O(1) wrong for D and the identity, and ≥ 30× worse for S.
                    assert!(e.d[1] > 0.3 && e.identity[1] > 0.3, "{e:?}");
                    assert!(e.s[1] > 30.0 * e.s[0] && e.smooth[1][1] > 0.3, "{e:?}");
                }
            }
        }
    }
}

#[test]
#[ignore]
fn accuracy_table() {
    println!(
        "| shape | N | δ/h | zones F/I/N | S[t] near | S[t] plain | D[u] near | D[u] plain | identity near | identity plain | S[n] near | S[n] plain | D[rigid] near | D[rigid] plain | S[smooth] near | S[smooth] plain | D[smooth] near | D[smooth] plain |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for shape in [Shape::Ellipse, Shape::Perturbed] {
        for n in [32, 48, 64] {
            for delta in [0.01, 0.1, 0.5, 1.0, 2.0, 4.0] {
                let e = measure(shape, n, delta);
                if delta < 1.5 {
                    let o = measure_with(shape, n, delta, OnCurve::InterpolatedSelf);
                    println!(
                        "interpolated-self | {shape:?} | {n} | {delta} | S {:.1e} | D {:.1e} | id {:.1e} | S[n] {:.1e} | D[rigid] {:.1e} | S[smooth] {:.1e} | D[smooth] {:.1e} |",
                        o.s[0],
                        o.d[0],
                        o.identity[0],
                        o.s_normal[0],
                        o.d_rigid[0],
                        o.smooth[0][0],
                        o.smooth[1][0]
                    );
                }
                println!(
                    "| {shape:?} | {n} | {delta} | {}/{}/{} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} |",
                    e.zones[0],
                    e.zones[1],
                    e.zones[2],
                    e.s[0],
                    e.s[1],
                    e.d[0],
                    e.d[1],
                    e.identity[0],
                    e.identity[1],
                    e.s_normal[0],
                    e.s_normal[1],
                    e.d_rigid[0],
                    e.d_rigid[1],
                    e.smooth[0][0],
                    e.smooth[0][1],
                    e.smooth[1][0],
                    e.smooth[1][1]
                );
            }
        }
    }
}
