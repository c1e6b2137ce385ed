//! Whether two vesicles' node polygons overlap.

use super::BoundingBox;
use crate::curve::geometry::Geometry;

/// True when the node polygons of a and b overlap: an edge of one properly crosses an edge of
/// the other (both endpoints of each strictly on opposite sides of the other's line, the test of
/// [`Geometry::self_intersects`] across two curves), or, with no crossing, one polygon lies
/// inside the other (then every node of it is inside, so node 0's winding number about the
/// other polygon decides). Polygons that only touch (a shared vertex, collinear edges) are not
/// reported: their gap is 0, which [`super::pair_gap`] reports. Cost: O(N_a + N_b) for the
/// boxes, O(1) more when they are disjoint, else N_a N_b edge pairs (4 orientation
/// determinants each) and two O(N) winding numbers.
pub fn curves_cross(a: &Geometry, b: &Geometry) -> bool {
    let (ba, bb) = (BoundingBox::of(a), BoundingBox::of(b));
    if ba.distance(&bb) > 0.0 {
        return false;
    }
    let (na, nb) = (a.len(), b.len());
    for k in 0..na {
        let p1 = (a.x[k], a.y[k]);
        let p2 = (a.x[(k + 1) % na], a.y[(k + 1) % na]);
        for l in 0..nb {
            let q1 = (b.x[l], b.y[l]);
            let q2 = (b.x[(l + 1) % nb], b.y[(l + 1) % nb]);
            if orient(p1, p2, q1) * orient(p1, p2, q2) < 0.0
                && orient(q1, q2, p1) * orient(q1, q2, p2) < 0.0
            {
                return true;
            }
        }
    }
    winding(b, (a.x[0], a.y[0])) != 0 || winding(a, (b.x[0], b.y[0])) != 0
}

/// (q − p) × (r − p): positive when r is left of the line p → q.
fn orient(p: (f64, f64), q: (f64, f64), r: (f64, f64)) -> f64 {
    (q.0 - p.0) * (r.1 - p.1) - (q.1 - p.1) * (r.0 - p.0)
}

/// Winding number of the node polygon of g about p (Sunday's crossing rule; +1 inside a
/// counter-clockwise curve). Cost O(N).
fn winding(g: &Geometry, p: (f64, f64)) -> i32 {
    let n = g.len();
    let mut w = 0;
    for k in 0..n {
        let q0 = (g.x[k], g.y[k]);
        let q1 = (g.x[(k + 1) % n], g.y[(k + 1) % n]);
        if q0.1 <= p.1 {
            if q1.1 > p.1 && orient(q0, q1, p) > 0.0 {
                w += 1;
            }
        } else if q1.1 <= p.1 && orient(q0, q1, p) < 0.0 {
            w -= 1;
        }
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::testing::{circle, ellipse};
    use std::f64::consts::PI;

    #[test]
    fn winding_number_of_a_circle() {
        let g = circle(32, 1.0, (0.0, 0.0), 0.0);
        assert_eq!(winding(&g, (0.3, -0.2)), 1);
        assert_eq!(winding(&g, (1.01, 0.0)), 0);
        assert_eq!(winding(&g, (5.0, 5.0)), 0);
    }

    #[test]
    fn crossing_true_and_false_cases() {
        let n = 32;
        let a = circle(n, 1.0, (0.0, 0.0), 0.0);
        // Overlapping by 0.2.
        let b = circle(n, 1.0, (1.8, 0.0), 0.1);
        assert!(curves_cross(&a, &b) && curves_cross(&b, &a));
        // Nested: no edge crosses, node 0 of the small one is inside.
        let inner = circle(n, 0.5, (0.2, 0.1), 0.3);
        assert!(curves_cross(&a, &inner) && curves_cross(&inner, &a));
        // An X of two ellipses with one centre: edges cross, no node of either is a corner case.
        let e1 = ellipse(n, 2.0, 0.5, 0.0, (5.0, 5.0), 0.0);
        let e2 = ellipse(n, 2.0, 0.5, PI / 2.0, (5.0, 5.0), 0.0);
        assert!(curves_cross(&e1, &e2));
        // Facing nodes (node 0 of a at (1, 0), node N/2 of b at (1 ± ε, 0)): overlapping by
        // 1e-6 crosses, apart by 1e-6 does not (and the gap says 1e-6).
        let over = circle(n, 1.0, (2.0 - 1e-6, 0.0), 0.0);
        assert!(curves_cross(&a, &over) && curves_cross(&over, &a));
        let apart = circle(n, 1.0, (2.0 + 1e-6, 0.0), 0.0);
        assert!(!curves_cross(&a, &apart) && !curves_cross(&apart, &a));
        let g = crate::contact::pair_gap(&a, &apart).distance;
        assert!((g - 1e-6).abs() < 1e-15, "gap {g:e}");
        // Apart, with boxes overlapping (a diagonal neighbour) and far apart.
        let diag = circle(n, 1.0, (1.5, 1.5), 0.0);
        assert!(!curves_cross(&a, &diag));
        assert!(!curves_cross(&a, &circle(n, 1.0, (10.0, 0.0), 0.0)));
    }
}
