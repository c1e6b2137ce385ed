//! The map's regions as cells. Each point's cell is the part of the plotting rectangle nearer
//! to it than to any other point, distance measured in the logs of both axes scaled to the
//! rectangle: its Voronoi cell in `u = (log x − log x₀) / (log x₁ − log x₀)` and likewise `v`
//! (so both axes weigh the same however many decades they span). The cells tile the
//! rectangle with straight edges: a region's edge is the perpendicular bisector between two
//! neighbouring points of different labels, which on a refined line passes through the
//! bracket's geometric midpoint — the same place the boundary's contour crosses it
//! ([`crate::plot::contour`]). This replaces a raster of nearest-point pixels, whose edges
//! were staircases.
//!
//! A cell is the rectangle clipped by the half-plane of each neighbour (Sutherland–Hodgman
//! on a convex polygon). Neighbours come from a bucket grid, ring by ring, until no farther
//! point can cut the cell: one farther than twice the cell's radius cannot. Cost O(n · k) for
//! n points with k neighbours considered each: O(n) on a grid, a few ms for 10,000 points.

/// A point in the normalised plane `[0, 1]²`.
pub(super) type Uv = (f64, f64);

/// The cell of every site (a convex polygon, anticlockwise, in `[0, 1]²`), in order; `None`
/// for a site at the same place as an earlier one (several starts at one (Ca, λ)): the
/// earlier one's cell stands for both, as ties go to the earlier point.
pub(super) fn cells(sites: &[Uv]) -> Vec<Option<Vec<Uv>>> {
    let n = sites.len();
    let g = ((n as f64).sqrt().ceil() as usize).clamp(1, 512);
    let bucket = |(u, v): Uv| {
        let b = |x: f64| ((x * g as f64).floor().max(0.0) as usize).min(g - 1);
        (b(u), b(v))
    };
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); g * g];
    let mut first = std::collections::HashMap::new();
    for (i, &s) in sites.iter().enumerate() {
        let (bx, by) = bucket(s);
        grid[by * g + bx].push(i);
        first.entry((s.0.to_bits(), s.1.to_bits())).or_insert(i);
    }
    (0..n)
        .map(|i| {
            let s = sites[i];
            if first[&(s.0.to_bits(), s.1.to_bits())] != i {
                return None;
            }
            Some(cell_of(i, sites, &grid, g, bucket(s)))
        })
        .collect()
}

/// Site `i`'s cell: the unit square cut by its neighbours, taken ring by ring of buckets
/// (`grid`, `g` × `g`, the site in bucket `home`) until the next ring is too far to cut.
fn cell_of(i: usize, sites: &[Uv], grid: &[Vec<usize>], g: usize, home: (usize, usize)) -> Vec<Uv> {
    let s = sites[i];
    let mut poly = vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
    let w = 1.0 / g as f64;
    for r in 0..=g {
        // Every point of ring r and beyond is at least r − 1 bucket widths away (the site
        // is anywhere in its bucket), and one beyond twice the cell's radius cannot cut it.
        let radius = poly
            .iter()
            .map(|p| (p.0 - s.0).hypot(p.1 - s.1))
            .fold(0.0, f64::max);
        if r >= 1 && (r - 1) as f64 * w > 2.0 * radius {
            break;
        }
        for (bx, by) in ring(home, r, g) {
            for &j in &grid[by * g + bx] {
                let t = sites[j];
                if j == i || t == s {
                    continue;
                }
                // Nearer to s than to t: (t − s)·q ≤ (|t|² − |s|²) / 2.
                let nrm = (t.0 - s.0, t.1 - s.1);
                let c = 0.5 * ((t.0 * t.0 + t.1 * t.1) - (s.0 * s.0 + s.1 * s.1));
                poly = clip(&poly, nrm, c);
            }
        }
    }
    poly
}

/// The buckets at Chebyshev distance `r` from `home` inside the `g` × `g` grid.
fn ring(home: (usize, usize), r: usize, g: usize) -> Vec<(usize, usize)> {
    let (hx, hy) = (home.0 as i64, home.1 as i64);
    let r = r as i64;
    let mut out = Vec::new();
    for dy in -r..=r {
        for dx in -r..=r {
            if dx.abs().max(dy.abs()) != r {
                continue;
            }
            let (x, y) = (hx + dx, hy + dy);
            if (0..g as i64).contains(&x) && (0..g as i64).contains(&y) {
                out.push((x as usize, y as usize));
            }
        }
    }
    out
}

/// The part of convex `poly` where `n·q ≤ c` (Sutherland–Hodgman against one line).
fn clip(poly: &[Uv], n: (f64, f64), c: f64) -> Vec<Uv> {
    let f = |p: Uv| n.0 * p.0 + n.1 * p.1 - c;
    let mut out = Vec::with_capacity(poly.len() + 1);
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        let (fa, fb) = (f(a), f(b));
        if fa <= 0.0 {
            out.push(a);
        }
        if (fa <= 0.0) != (fb <= 0.0) {
            let t = fa / (fa - fb);
            out.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
        }
    }
    out
}

/// Area of a polygon (shoelace formula).
#[cfg(test)]
pub(super) fn area(poly: &[Uv]) -> f64 {
    let n = poly.len();
    0.5 * (0..n)
        .map(|k| {
            let (a, b) = (poly[k], poly[(k + 1) % n]);
            a.0 * b.1 - b.0 * a.1
        })
        .sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_tile_the_square_and_each_holds_only_points_nearest_its_site() {
        // A jittered 17 × 13 grid (a refined map's irregular spacing) and a duplicate site.
        let mut sites: Vec<Uv> = (0..17 * 13)
            .map(|k| {
                let (i, j) = ((k % 17) as f64, (k / 17) as f64);
                let jitter = ((k * 7919 % 101) as f64 / 101.0 - 0.5) * 0.03;
                ((i + 0.5) / 17.0 + jitter, (j + 0.5) / 13.0 - jitter)
            })
            .collect();
        sites.push(sites[5]);
        let cs = cells(&sites);
        assert!(
            cs[sites.len() - 1].is_none(),
            "a repeated site has no cell of its own"
        );
        let total: f64 = cs.iter().flatten().map(|c| area(c)).sum();
        assert!(
            (total - 1.0).abs() < 1e-12,
            "cells cover the square once: {total}"
        );
        // Every vertex of a cell is at least as near its site as to any other (within
        // rounding): the defining property, checked against all sites by brute force.
        for (i, c) in cs.iter().enumerate() {
            let Some(c) = c else { continue };
            for &q in c {
                let d = |s: Uv| (q.0 - s.0).hypot(q.1 - s.1);
                let nearest = sites.iter().map(|&s| d(s)).fold(f64::INFINITY, f64::min);
                assert!(d(sites[i]) <= nearest + 1e-12, "site {i}, vertex {q:?}");
            }
        }
    }

    #[test]
    fn two_sites_split_the_square_at_their_bisector() {
        let cs = cells(&[(0.25, 0.5), (0.75, 0.5)]);
        let (a, b) = (cs[0].as_ref().unwrap(), cs[1].as_ref().unwrap());
        assert!((area(a) - 0.5).abs() < 1e-15 && (area(b) - 0.5).abs() < 1e-15);
        assert!(a.iter().all(|p| p.0 <= 0.5 + 1e-15), "{a:?}");
        // One site: the whole square.
        assert_eq!(area(cells(&[(0.3, 0.9)])[0].as_ref().unwrap()), 1.0);
    }
}
