//! Geometry of a closed membrane curve X(α), α ∈ [0, 2π), sampled on N equispaced nodes.
//!
//! Conventions (physics contract, "Shape"): the curve runs counter-clockwise; the unit tangent is
//! t = X_s = X_α/|X_α|; the outward normal is n = (t_y, −t_x); the curvature is
//! c = x_s y_ss − y_s x_ss, so a circle of radius r has c = +1/r and X_ss = −c n.
//! All integrals are the periodic trapezoidal rule in α, which is spectrally accurate.

use crate::curve::spectral::Spectral;

/// A closed curve and its spectrally computed differential geometry.
#[derive(Clone, Debug)]
pub struct Geometry {
    /// Node coordinates.
    pub x: Vec<f64>,
    /// Node coordinates.
    pub y: Vec<f64>,
    /// Parametric derivatives X_α.
    pub xa: Vec<f64>,
    /// Parametric derivatives X_α.
    pub ya: Vec<f64>,
    /// Arclength element |X_α| (ds = |X_α| dα).
    pub speed: Vec<f64>,
    /// Unit tangent.
    pub tx: Vec<f64>,
    /// Unit tangent.
    pub ty: Vec<f64>,
    /// Signed curvature (+1/r on a counter-clockwise circle).
    pub curvature: Vec<f64>,
}

impl Geometry {
    /// Computes tangent, arclength element and curvature from the nodes by FFT.
    /// Cost: three FFTs ([`Spectral::curve_derivatives`]), O(N log N).
    pub fn new(x: &[f64], y: &[f64], sp: &Spectral) -> Self {
        let n = x.len();
        assert_eq!(y.len(), n);
        assert_eq!(sp.len(), n);
        let [xa, ya, xaa, yaa] = sp.curve_derivatives(x, y);
        let mut speed = vec![0.0; n];
        let mut tx = vec![0.0; n];
        let mut ty = vec![0.0; n];
        let mut curvature = vec![0.0; n];
        for j in 0..n {
            let w = xa[j].hypot(ya[j]);
            speed[j] = w;
            tx[j] = xa[j] / w;
            ty[j] = ya[j] / w;
            curvature[j] = (xa[j] * yaa[j] - ya[j] * xaa[j]) / (w * w * w);
        }
        Self {
            x: x.to_vec(),
            y: y.to_vec(),
            xa,
            ya,
            speed,
            tx,
            ty,
            curvature,
        }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Always false: a curve has nodes.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Quadrature step h = 2π/N.
    pub fn h(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.len() as f64
    }

    /// Outward normal at node j: n = (t_y, −t_x).
    pub fn normal(&self, j: usize) -> (f64, f64) {
        (self.ty[j], -self.tx[j])
    }

    /// Enclosed area A = ½ ∮ (x dy − y dx).
    pub fn area(&self) -> f64 {
        let s: f64 = (0..self.len())
            .map(|j| self.x[j] * self.ya[j] - self.y[j] * self.xa[j])
            .sum();
        0.5 * self.h() * s
    }

    /// Length L = ∮ ds.
    pub fn length(&self) -> f64 {
        self.h() * self.speed.iter().sum::<f64>()
    }

    /// Reduced area ν = 4πA/L² (1 for a circle; the contract's definition, no square root).
    pub fn reduced_area(&self) -> f64 {
        let l = self.length();
        4.0 * std::f64::consts::PI * self.area() / (l * l)
    }

    /// Area centroid c = (1/A) ∫ x dA = (1/A) (∮ ½x² dy, −∮ ½y² dx).
    pub fn centroid(&self) -> (f64, f64) {
        let a = self.area();
        let mut cx = 0.0;
        let mut cy = 0.0;
        for j in 0..self.len() {
            cx += 0.5 * self.x[j] * self.x[j] * self.ya[j];
            cy -= 0.5 * self.y[j] * self.y[j] * self.xa[j];
        }
        (self.h() * cx / a, self.h() * cy / a)
    }

    /// Inertia tensor J = ∫ (|r|² I − r⊗r) dA about the centroid, by the paper's boundary form
    /// J = ¼ ∮ (r·n)(|r|² I − r⊗r) ds. Returned as (J_xx, J_xy, J_yy).
    pub fn inertia(&self) -> (f64, f64, f64) {
        let (cx, cy) = self.centroid();
        let (mut jxx, mut jxy, mut jyy) = (0.0, 0.0, 0.0);
        for j in 0..self.len() {
            let (rx, ry) = (self.x[j] - cx, self.y[j] - cy);
            // (r·n) ds = (r_x y_α − r_y x_α) dα for the outward normal.
            let rn = rx * self.ya[j] - ry * self.xa[j];
            let r2 = rx * rx + ry * ry;
            jxx += rn * (r2 - rx * rx);
            jxy -= rn * rx * ry;
            jyy += rn * (r2 - ry * ry);
        }
        let s = 0.25 * self.h();
        (s * jxx, s * jxy, s * jyy)
    }

    /// Angle in (−π/2, π/2] of the main axis: the eigenvector of the smallest eigenvalue of J
    /// (the long axis). For J = [[a, b], [b, d]] the smallest-eigenvalue direction is
    /// ½ atan2(−2b, d − a).
    pub fn main_axis_angle(&self) -> f64 {
        let (a, b, d) = self.inertia();
        wrap_half_turn(0.5 * (-2.0 * b).atan2(d - a))
    }

    /// Bending energy E = (κ/2) ∮ c² ds with κ = 1.
    pub fn bending_energy(&self) -> f64 {
        let s: f64 = (0..self.len())
            .map(|j| self.curvature[j].powi(2) * self.speed[j])
            .sum();
        0.5 * self.h() * s
    }

    /// Arclength-weighted mean of a nodal quantity: ∮ q ds / L.
    pub fn mean(&self, q: &[f64]) -> f64 {
        let num: f64 = q.iter().zip(&self.speed).map(|(a, w)| a * w).sum();
        num / self.speed.iter().sum::<f64>()
    }

    /// True when two non-adjacent polygon edges of the nodes cross: the membrane has
    /// self-intersected (a failed run). Cost O(N²).
    pub fn self_intersects(&self) -> bool {
        let n = self.len();
        let seg = |i: usize| {
            (
                (self.x[i], self.y[i]),
                (self.x[(i + 1) % n], self.y[(i + 1) % n]),
            )
        };
        let orient = |p: (f64, f64), q: (f64, f64), r: (f64, f64)| {
            (q.0 - p.0) * (r.1 - p.1) - (q.1 - p.1) * (r.0 - p.0)
        };
        for i in 0..n {
            let (p1, p2) = seg(i);
            for j in i + 2..n {
                if i == 0 && j == n - 1 {
                    continue;
                }
                let (q1, q2) = seg(j);
                let d1 = orient(p1, p2, q1);
                let d2 = orient(p1, p2, q2);
                let d3 = orient(q1, q2, p1);
                let d4 = orient(q1, q2, p2);
                if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
                    return true;
                }
            }
        }
        false
    }
}

/// Wraps an angle to (−π/2, π/2]: the orientation of an axis without a head lives modulo π.
pub fn wrap_half_turn(a: f64) -> f64 {
    use std::f64::consts::PI;
    let mut w = a.rem_euclid(PI);
    if w > PI / 2.0 {
        w -= PI;
    }
    w
}

/// Wraps an angle to (−π, π].
pub fn wrap_full_turn(a: f64) -> f64 {
    use std::f64::consts::PI;
    let mut w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w -= 2.0 * PI;
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::spectral::nodes;
    use std::f64::consts::PI;

    fn ellipse(n: usize, a: f64, b: f64, phi: f64) -> Geometry {
        let sp = Spectral::new(n);
        let (c, s) = (phi.cos(), phi.sin());
        let t = nodes(n);
        let x: Vec<f64> = t
            .iter()
            .map(|&t| 1.0 + c * a * t.cos() - s * b * t.sin())
            .collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| -2.0 + s * a * t.cos() + c * b * t.sin())
            .collect();
        Geometry::new(&x, &y, &sp)
    }

    #[test]
    fn circle_has_unit_curvature_area_and_reduced_area() {
        let g = ellipse(32, 1.0, 1.0, 0.0);
        assert!((g.area() - PI).abs() < 1e-13);
        assert!((g.length() - 2.0 * PI).abs() < 1e-13);
        assert!((g.reduced_area() - 1.0).abs() < 1e-13);
        assert!(g.curvature.iter().all(|&c| (c - 1.0).abs() < 1e-12));
        // Outward normal at α = 0 points along +x.
        let (nx, ny) = g.normal(0);
        assert!((nx - 1.0).abs() < 1e-13 && ny.abs() < 1e-13);
    }

    #[test]
    fn ellipse_moments_centroid_and_axis() {
        let (a, b, phi) = (2.0, 0.5, 0.3);
        let g = ellipse(64, a, b, phi);
        assert!((g.area() - PI * a * b).abs() < 1e-12);
        let (cx, cy) = g.centroid();
        assert!((cx - 1.0).abs() < 1e-12 && (cy + 2.0).abs() < 1e-12);
        assert!((g.main_axis_angle() - phi).abs() < 1e-12);
        // Polar moment tr J... J_xx + J_yy = ∫ |r|² dA = πab(a² + b²)/4.
        let (jxx, _, jyy) = g.inertia();
        assert!((jxx + jyy - PI * a * b * (a * a + b * b) / 4.0).abs() < 1e-11);
        assert!(!g.self_intersects());
    }

    #[test]
    fn figure_eight_self_intersects() {
        let n = 64;
        let sp = Spectral::new(n);
        let t = nodes(n);
        let x: Vec<f64> = t.iter().map(|&t| t.sin()).collect();
        let y: Vec<f64> = t.iter().map(|&t| (2.0 * t).sin()).collect();
        assert!(Geometry::new(&x, &y, &sp).self_intersects());
    }

    #[test]
    fn angle_wrapping() {
        assert!((wrap_half_turn(PI / 2.0 + 0.1) - (-PI / 2.0 + 0.1)).abs() < 1e-15);
        assert!((wrap_half_turn(-PI / 2.0) - PI / 2.0).abs() < 1e-15);
        assert!((wrap_full_turn(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
    }
}
