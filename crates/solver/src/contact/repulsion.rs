//! The short-range repulsion: the first penalty layer of Harmon, Vouga, Smith, Tamstorf &
//! Grinspun, "Asynchronous contact mechanics", ACM Trans. Graph. 28 (2009) 87 (as in Ves2Dpy's
//! `capsules.repulsionForce`), written as an arclength integral so it does not grow with N.

use super::{BoundingBox, ContactLaw};
use crate::curve::geometry::Geometry;

/// Repulsive force density on every vesicle, (f_x, f_y) at its nodes, in κ/R³:
///
/// f_rep,i(X_i,k) = Σ_{j≠i} W_ij Σ_l (δ_ij − ρ_kl)₊ (X_i,k − X_j,l)/ρ_kl · |X_j,α(α_l)| 2π/N_j,
///
/// ρ_kl = |X_i,k − X_j,l|: the trapezoid rule of [`ContactLaw`]'s integral, with
/// (δ_ij, W_ij) = `law(i, j)` (called for i < j only; the law is symmetric). It points from
/// γ_j to γ_i, i.e. it pushes the fluid at γ_i away from γ_j (f is the force the membrane
/// exerts on the fluid).
///
/// * **Exactly zero beyond the range.** Only node pairs with ρ_kl² < δ² write anything; every
///   other entry stays the +0.0 it was created with, and pairs whose boxes are ≥ δ apart are
///   not looked at. So where no node pair is within δ the result is bitwise +0.0. To keep such a
///   run bitwise equal to one without repulsion, the caller should *skip* adding an all-zero
///   force (x + 0.0 = x for every x but −0.0).
/// * **Momentum.** Each node pair is evaluated once and given to both vesicles with opposite
///   signs, so Σ_i Σ_k f_rep,i,k |X_i,α| 2π/N_i = 0 and the torque Σ X × f ds = 0 up to
///   rounding.
/// * **Caveat (measured in the tests):** the trapezoid rule sees a source patch of width 2δ = h
///   (one node spacing at the default range), so the force depends on how the nodes of the two
///   curves line up: two unit circles at gap δ/2 with facing nodes feel a peak W δ² =
///   √(δ/8) F*·max(Ca,1) (0.111 at N = 32); staggered by half a node spacing, nothing at all.
///
/// Cost: O(Σ N_i) for the boxes, O(1) per pair whose boxes are ≥ δ apart, N_i N_j squared
/// distances for the others (plus a square root per node pair within δ): measured ~1.7 µs per
/// near pair at N = 32, ~3.8 µs at N = 48 (ignored test `gap::tests::cost_per_pair`).
pub fn repulsion(
    geometries: &[&Geometry],
    law: impl Fn(usize, usize) -> ContactLaw,
) -> Vec<(Vec<f64>, Vec<f64>)> {
    let m = geometries.len();
    let boxes: Vec<BoundingBox> = geometries.iter().map(|g| BoundingBox::of(g)).collect();
    let mut out: Vec<(Vec<f64>, Vec<f64>)> = geometries
        .iter()
        .map(|g| (vec![0.0; g.len()], vec![0.0; g.len()]))
        .collect();
    for i in 0..m {
        for j in i + 1..m {
            let ContactLaw {
                range: delta,
                strength: w,
            } = law(i, j);
            if boxes[i].distance(&boxes[j]) >= delta {
                continue;
            }
            let (gi, gj) = (geometries[i], geometries[j]);
            let (hi, hj) = (gi.h(), gj.h());
            let (left, right) = out.split_at_mut(j);
            let (fi, fj) = (&mut left[i], &mut right[0]);
            for k in 0..gi.len() {
                for l in 0..gj.len() {
                    let (rx, ry) = (gi.x[k] - gj.x[l], gi.y[k] - gj.y[l]);
                    let rho2 = rx * rx + ry * ry;
                    if rho2 < delta * delta && rho2 > 0.0 {
                        let rho = rho2.sqrt();
                        let c = w * (delta - rho) / rho;
                        let (ci, cj) = (c * gj.speed[l] * hj, c * gi.speed[k] * hi);
                        fi.0[k] += ci * rx;
                        fi.1[k] += ci * ry;
                        fj.0[l] -= cj * rx;
                        fj.1[l] -= cj * ry;
                    }
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::testing::{circle, ellipse};
    use crate::contact::{ContactOverrides, DEFAULT_STRENGTH, node_spacing};
    use std::f64::consts::PI;

    /// The law of two unit circles on n nodes (h = 2π/n, δ = π/n).
    fn unit_law(n: usize, ca: f64) -> ContactLaw {
        let h = node_spacing(2.0 * PI, n);
        ContactLaw::new(h, h, ca, ContactOverrides::default())
    }

    /// Unit circles, node 0 of a at (1, 0) facing node n/2 of b across `gap` (b's nodes turned
    /// by `shift` node spacings).
    fn facing(n: usize, gap: f64, shift: f64) -> (Geometry, Geometry) {
        let a = circle(n, 1.0, (0.0, 0.0), 0.0);
        let b = circle(n, 1.0, (2.0 + gap, 0.0), shift * 2.0 * PI / n as f64);
        (a, b)
    }

    #[test]
    fn law_formula_and_units() {
        // ν = 0.65 (L0 = 7.79), N = 32: δ = 0.122 (design §4.2), W = 10·max(Ca,1)/(√8 δ^1.5).
        let h = node_spacing(7.79, 32);
        let law = ContactLaw::new(h, 0.5 * h, 0.27, ContactOverrides::default());
        assert!((law.range - 0.5 * 7.79 / 32.0).abs() < 1e-15);
        assert!((law.strength - 10.0 / (8f64.sqrt() * law.range.powf(1.5))).abs() < 1e-9);
        assert!((law.strength - 84.0).abs() < 1.0, "W = {}", law.strength);
        let o = ContactOverrides {
            range: Some(1.0),
            strength: Some(5.0),
        };
        let l2 = ContactLaw::new(h, h, 10.0, o);
        assert_eq!(l2.range, h);
        assert!((l2.strength - 50.0 / (8f64.sqrt() * h.powf(1.5))).abs() < 1e-9);
    }

    #[test]
    fn exactly_zero_beyond_range() {
        let n = 32;
        let law = unit_law(n, 1.0);
        for &gap in &[1.0001 * law.range, 0.3, 10.0] {
            let (a, b) = facing(n, gap, 0.0);
            let f = repulsion(&[&a, &b], |_, _| law);
            let bits_zero = f
                .iter()
                .all(|(x, y)| x.iter().chain(y).all(|v| v.to_bits() == 0));
            assert!(bits_zero, "gap {gap}: not bitwise +0.0");
        }
        // Just inside the range it acts.
        let (a, b) = facing(n, 0.9999 * law.range, 0.0);
        let f = repulsion(&[&a, &b], |_, _| law);
        assert!(f[0].0[0] != 0.0 && f[1].0[n / 2] != 0.0);
    }

    /// At gap δ/2 with facing nodes, node 0 of a has exactly one source node within δ (the
    /// next are ≥ 2δ away), so the peak is the one-term sum W (δ − δ/2) · 2π/N = W δ² (δ = π/N), i.e.
    /// √(δ/8) F*·max(Ca, 1): 0.111 at N = 32, 0.078 at 64, 0.055 at 128 — not the design's
    /// F*·max(Ca, 1). The continuous integral (source curve sampled on 8192 nodes, same δ, W)
    /// is 0.455 W δ² at N = 32 (flat-wall limit: (asinh √3 − √3/2) W δ² = 0.451 W δ²).
    #[test]
    fn peak_force_density_pushes_apart() {
        for &n in &[32usize, 64, 128] {
            for &ca in &[0.3, 1.0, 10.0] {
                let law = unit_law(n, ca);
                let (a, b) = facing(n, 0.5 * law.range, 0.0);
                let f = repulsion(&[&a, &b], |_, _| law);
                let peak = f[0]
                    .0
                    .iter()
                    .zip(&f[0].1)
                    .map(|(x, y)| x.hypot(*y))
                    .fold(0.0, f64::max);
                let scale = DEFAULT_STRENGTH * ca.max(1.0);
                let ratio = peak / scale;
                let expect = (law.range / 8.0).sqrt();
                assert!(
                    (ratio / expect - 1.0).abs() < 1e-12,
                    "N = {n}: {ratio} vs {expect}"
                );
                // It acts at the facing nodes only, pushing each away from the other: on a at
                // (1, 0) towards −x, on b towards +x, equal and opposite.
                assert!(f[0].0[0] < 0.0 && f[0].1[0].abs() < 1e-12 * peak);
                assert!((f[1].0[n / 2] + f[0].0[0]).abs() < 1e-12 * peak);
                // Neighbouring node pairs (1, N/2 − 1), … are closer than δ too (the curves
                // separate as g + s²), node 0 feels only node N/2: the peak is at node 0.
                assert!((1..n).all(|k| f[0].0[k].hypot(f[0].1[k]) < peak));
                if ca == 1.0 {
                    eprintln!(
                        "N = {n}: δ = {:.4}, peak/(F* max(Ca,1)) = {ratio:.4}",
                        law.range
                    );
                }
            }
        }
        // The continuous value, for comparison.
        let law = unit_law(32, 1.0);
        let a = circle(32, 1.0, (0.0, 0.0), 0.0);
        let b = circle(8192, 1.0, (2.0 + 0.5 * law.range, 0.0), 0.0);
        let f = repulsion(&[&a, &b], |_, _| law);
        let cont = -f[0].0[0] / (law.strength * law.range * law.range);
        eprintln!("continuous peak at N = 32: {cont:.4} W δ²");
        assert!((cont - 0.451).abs() < 0.02, "{cont}");
    }

    /// The quadrature sees one node spacing: staggered by half a spacing, two circles at gap
    /// δ/2 feel nothing (node pairs ≥ √(g² + δ²) > δ apart).
    #[test]
    fn staggered_nodes_feel_nothing_at_half_range() {
        let n = 32;
        let law = unit_law(n, 1.0);
        let (a, b) = facing(n, 0.5 * law.range, 0.5);
        let f = repulsion(&[&a, &b], |_, _| law);
        assert!(
            f.iter()
                .all(|(x, y)| x.iter().chain(y).all(|v| v.to_bits() == 0))
        );
    }

    /// Three vesicles of different N, all within range of each other: Σ_i ∮ f_i ds = 0 and
    /// Σ_i ∮ X × f_i ds = 0 to rounding, relative to Σ_i ∮ |f_i| ds (and to Σ |X||f| ds).
    #[test]
    fn momentum_and_torque_conserved() {
        let a = circle(32, 1.0, (0.0, 0.0), 0.1);
        let b = ellipse(48, 0.9, 0.75, 0.8, (1.8, 0.5), 0.2);
        let c = circle(40, 0.6, (0.75, 1.5), 0.3);
        let geoms = [&a, &b, &c];
        let hs = [
            node_spacing(a.length(), 32),
            node_spacing(b.length(), 48),
            node_spacing(c.length(), 40),
        ];
        let law =
            |i: usize, j: usize| ContactLaw::new(hs[i], hs[j], 2.0, ContactOverrides::default());
        // Widen the range so that every pair interacts at these positions.
        let wide = |i: usize, j: usize| ContactLaw {
            range: 3.0 * law(i, j).range,
            ..law(i, j)
        };
        let f = repulsion(&geoms, wide);
        let (mut fx, mut fy, mut tq, mut mag, mut tmag) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (g, (x, y)) in geoms.iter().zip(&f) {
            for k in 0..g.len() {
                let w = g.speed[k] * g.h();
                fx += x[k] * w;
                fy += y[k] * w;
                tq += (g.x[k] * y[k] - g.y[k] * x[k]) * w;
                mag += x[k].hypot(y[k]) * w;
                tmag += g.x[k].hypot(g.y[k]) * x[k].hypot(y[k]) * w;
            }
        }
        let active: Vec<usize> = f
            .iter()
            .map(|(x, y)| {
                x.iter()
                    .zip(y)
                    .filter(|(a, b)| **a != 0.0 || **b != 0.0)
                    .count()
            })
            .collect();
        eprintln!(
            "active nodes {active:?}; net ({fx:.1e}, {fy:.1e}), torque {tq:.1e}, ∮|f| {mag:.3e}"
        );
        assert!(active.iter().all(|&k| k > 0), "{active:?}");
        assert!(fx.abs() < 1e-14 * mag && fy.abs() < 1e-14 * mag && tq.abs() < 1e-14 * tmag);
        for (i, g) in geoms.iter().enumerate() {
            for (j, h) in geoms.iter().enumerate().skip(i + 1) {
                let gap = crate::contact::pair_gap(g, h).distance;
                assert!(
                    !crate::contact::curves_cross(g, h) && gap < wide(i, j).range,
                    "{i} {j}: {gap}"
                );
            }
        }
    }

    /// Two ν ≈ 0.65 ellipses side by side at gap δ/2, default law: every nonzero force
    /// density points into its own vesicle (f·n < 0: the membrane pushes the fluid away from
    /// the neighbour, so the two separate), and the two net forces point apart.
    #[test]
    fn pushes_apart() {
        let n = 32;
        let a0 = ellipse(n, 1.6, 0.62, 1.4, (0.0, 0.0), 0.0);
        let h = node_spacing(a0.length(), n);
        let law = ContactLaw::new(h, h, 1.0, ContactOverrides::default());
        // Place b to the right of a at gap δ/2 (a's and b's extreme x are at the tilted axes).
        let bx = |cx: f64| ellipse(n, 1.6, 0.62, -1.2, (cx, 0.3), 0.1);
        let (mut lo, mut hi) = (1.0, 4.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if crate::contact::pair_gap(&a0, &bx(mid)).distance < 0.5 * law.range {
                lo = mid
            } else {
                hi = mid
            }
        }
        let b0 = bx(hi);
        let f = repulsion(&[&a0, &b0], |_, _| law);
        let mut net = [(0.0, 0.0); 2];
        let mut active = 0;
        for (v, g) in [&a0, &b0].iter().enumerate() {
            for k in 0..n {
                let (fx, fy) = (f[v].0[k], f[v].1[k]);
                if fx != 0.0 || fy != 0.0 {
                    active += 1;
                    let (nx, ny) = g.normal(k);
                    assert!(fx * nx + fy * ny < 0.0, "vesicle {v} node {k}");
                }
                net[v].0 += fx * g.speed[k] * g.h();
                net[v].1 += fy * g.speed[k] * g.h();
            }
        }
        eprintln!("active nodes {active}, net force on a {:?}", net[0]);
        assert!(active >= 2 && net[0].0 < 0.0 && net[1].0 > 0.0);
    }
}
