//! The regime boundary as one line through brackets along both axes: a marching-squares
//! contour on the sweep's grid whose crossings sit where refinement put them.
//!
//! Each bracket of `boundary.csv` on a grid line says that a label changes between two points
//! of that line; its crossing is the bracket's geometric midpoint (both axes are logarithmic),
//! on the grid edge that holds it. Within each grid cell the crossings of one label are joined
//! by the kind of change they mark (the unordered pair of labels on its two sides): two
//! crossings of one kind make one segment; four (a saddle) make two, paired so that they are
//! shortest in log space; an odd count (three kinds meeting, or a change whose other crossing is
//! hidden behind an undecided corner) is joined to the cell's junction, the geometric mean of
//! those crossings. A bracket on a line that is no grid line (two refinement points that happen
//! to share a value) refines nothing here: it is drawn as its bar only. Cost O(brackets ·
//! log(grid)) plus O(cells with crossings).

use crate::spec::refine::{Decided, Label};
use crate::tables::boundary::Bracket;
use std::collections::BTreeMap;

/// One piece of the boundary: from `a` to `b`, each (Ca, λ).
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// The label whose boundary it is part of.
    pub label: Label,
    /// One end.
    pub a: (f64, f64),
    /// The other end.
    pub b: (f64, f64),
}

/// Index of `v` among the sorted `grid` (within a relative 10⁻⁹), if it is a grid value.
fn on_grid(grid: &[f64], v: f64) -> Option<usize> {
    grid.iter().position(|g| (g / v - 1.0).abs() < 1e-9)
}

/// The interval [grid[k], grid[k+1]) holding `v`, if inside the grid.
fn interval(grid: &[f64], v: f64) -> Option<usize> {
    let k = grid.partition_point(|&g| g <= v);
    (k >= 1 && k < grid.len()).then(|| k - 1)
}

/// Whether a bracket is worth its bar: on a grid line, or within one grid interval along its
/// axis. Two refinement points that happen to share a value make a line of their own, whose
/// neighbours can be a decade apart; such a bracket says little and would cross the map.
pub fn shown(b: &Bracket, cas: &[f64], lambdas: &[f64]) -> bool {
    let (across, along) = if b.along_y {
        (cas, lambdas)
    } else {
        (lambdas, cas)
    };
    on_grid(across, b.fixed_value).is_some() || {
        let k = along.partition_point(|&g| g <= b.low * (1.0 + 1e-9));
        k == along.partition_point(|&g| g < b.high * (1.0 - 1e-9))
    }
}

/// Distance in log space.
fn log_dist(p: (f64, f64), q: (f64, f64)) -> f64 {
    ((p.0 / q.0).ln().powi(2) + (p.1 / q.1).ln().powi(2)).sqrt()
}

/// The boundary's segments from `brackets` on the grid of Ca values `cas` and λ values
/// `lambdas` (each sorted ascending, the sweep's grid before refinement).
pub fn contour(brackets: &[Bracket], cas: &[f64], lambdas: &[f64]) -> Vec<Segment> {
    // (label, start, cell i, cell j) → crossings (point, kind).
    type Cells = BTreeMap<(Label, usize, usize, usize), Vec<((f64, f64), (Decided, Decided))>>;
    let mut cells: Cells = BTreeMap::new();
    for b in brackets {
        let Some((lo, hi)) = b.ends() else { continue };
        let p = ((lo.0 * hi.0).sqrt(), (lo.1 * hi.1).sqrt());
        let mut kind = (b.label_low, b.label_high);
        if kind.0 > kind.1 {
            std::mem::swap(&mut kind.0, &mut kind.1);
        }
        // The two cells either side of the edge holding the crossing.
        let sides: Vec<Option<(usize, usize)>> = match b.along_y {
            true => match (on_grid(cas, p.0), interval(lambdas, p.1)) {
                (Some(i), Some(j)) => [i.checked_sub(1).map(|l| (l, j)), Some((i, j))].to_vec(),
                _ => continue,
            },
            false => match (interval(cas, p.0), on_grid(lambdas, p.1)) {
                (Some(i), Some(j)) => [j.checked_sub(1).map(|b| (i, b)), Some((i, j))].to_vec(),
                _ => continue,
            },
        };
        // A crossing on the grid's outer edge has one cell, inside.
        for (i, j) in sides.into_iter().flatten() {
            if i + 1 < cas.len() && j + 1 < lambdas.len() {
                cells
                    .entry((b.label, b.start, i, j))
                    .or_default()
                    .push((p, kind));
            }
        }
    }
    let mut out = Vec::new();
    for ((label, ..), crossings) in cells {
        let seg = |a, b| Segment { label, a, b };
        let mut kinds: BTreeMap<&(Decided, Decided), Vec<(f64, f64)>> = BTreeMap::new();
        for (p, k) in &crossings {
            kinds.entry(k).or_default().push(*p);
        }
        let mut odd: Vec<(f64, f64)> = Vec::new();
        for ps in kinds.values() {
            match ps.as_slice() {
                [a, b] => out.push(seg(*a, *b)),
                [a, b, c, d] => {
                    let pairs = [((a, b), (c, d)), ((a, c), (b, d)), ((a, d), (b, c))];
                    let len = |((p, q), (r, s)): &(
                        (&(f64, f64), &(f64, f64)),
                        (&(f64, f64), &(f64, f64)),
                    )| { log_dist(**p, **q) + log_dist(**r, **s) };
                    let best = pairs
                        .iter()
                        .min_by(|x, y| len(x).total_cmp(&len(y)))
                        .expect("three pairings");
                    out.push(seg(*best.0.0, *best.0.1));
                    out.push(seg(*best.1.0, *best.1.1));
                }
                many => odd.extend_from_slice(many),
            }
        }
        if odd.len() >= 2 {
            let n = odd.len() as f64;
            let junction = (
                odd.iter().map(|p| p.0.ln()).sum::<f64>() / n,
                odd.iter().map(|p| p.1.ln()).sum::<f64>() / n,
            );
            let junction = (junction.0.exp(), junction.1.exp());
            for p in odd {
                out.push(seg(p, junction));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A label's decided value by its name.
    fn decided(name: &str) -> crate::spec::refine::Decided {
        use crate::spec::refine::{Decided, Label};
        Decided::parse(Label::Dynamics, name)
            .or(Decided::parse(Label::Migration, name))
            .expect("a decided label")
    }

    fn bracket(axis: &str, fixed: f64, low: f64, high: f64, kinds: (&str, &str)) -> Bracket {
        Bracket {
            axis: axis.into(),
            fixed_axis: if axis == "capillary" {
                "viscosity_ratio".into()
            } else {
                "capillary".into()
            },
            fixed_value: fixed,
            label: Label::Dynamics,
            low,
            high,
            label_low: decided(kinds.0),
            label_high: decided(kinds.1),
            start: 0,
            along_y: axis != "capillary",
        }
    }

    #[test]
    fn crossings_along_both_axes_join_into_one_line_through_their_cells() {
        let (cas, lambdas) = ([1.0, 4.0, 16.0], [1.0, 4.0, 16.0]);
        let tt = ("tank_treading", "tumbling");
        // λ_c rising with Ca: crossings along λ at Ca = 1 (λ ≈ 2) and Ca = 4 (λ ≈ 7.9), along Ca
        // at λ = 4 (Ca ≈ 2) and λ = 16 (Ca ≈ 5.9).
        let b = [
            bracket("viscosity_ratio", 1.0, 1.9, 2.1, tt),
            bracket("capillary", 4.0, 1.9, 2.1, ("tumbling", "tank_treading")),
            bracket("viscosity_ratio", 4.0, 7.0, 9.0, tt),
            bracket("capillary", 16.0, 5.0, 7.0, ("tumbling", "tank_treading")),
        ];
        let s = contour(&b, &cas, &lambdas);
        // Cells (0, 0), (0, 1) and (1, 1) each hold two crossings of one kind (the order of
        // the two labels does not matter): three segments, one connected line.
        assert_eq!(s.len(), 3, "{s:?}");
        let p = |b: &Bracket| {
            let (lo, hi) = b.ends().unwrap();
            ((lo.0 * hi.0).sqrt(), (lo.1 * hi.1).sqrt())
        };
        let has = |x: (f64, f64), y: (f64, f64)| {
            s.iter()
                .any(|g| (g.a == x && g.b == y) || (g.a == y && g.b == x))
        };
        assert!(has(p(&b[0]), p(&b[1])));
        assert!(has(p(&b[1]), p(&b[2])));
        assert!(has(p(&b[2]), p(&b[3])));
    }

    #[test]
    fn three_kinds_meet_at_a_junction_and_off_grid_brackets_are_left_out() {
        let (cas, lambdas) = ([1.0, 4.0], [1.0, 4.0]);
        let mut b = [
            bracket("viscosity_ratio", 1.0, 1.5, 2.5, ("inward", "none")),
            bracket("capillary", 4.0, 1.5, 2.5, ("none", "outward")),
            bracket("viscosity_ratio", 4.0, 1.5, 2.5, ("inward", "outward")),
            // On the line λ = 3, which is no grid line.
            bracket("capillary", 3.0, 1.5, 2.5, ("inward", "none")),
        ];
        for x in &mut b {
            x.label = Label::Migration;
        }
        let s = contour(&b, &cas, &lambdas);
        assert_eq!(s.len(), 3, "{s:?}");
        // The off-grid bracket spans no more than one grid interval: its bar is drawn.
        assert!(shown(&b[3], &cas, &lambdas));
        let long = bracket("capillary", 3.0, 1.0, 16.0, ("inward", "none"));
        assert!(
            !shown(&long, &[1.0, 4.0, 16.0], &lambdas),
            "off the grid and long"
        );
        assert!(shown(&b[0], &cas, &lambdas));
        let j = s[0].b;
        assert!(s.iter().all(|g| g.b == j), "one junction: {s:?}");
        assert!(j.0 > 1.0 && j.0 < 4.0 && j.1 > 1.0 && j.1 < 4.0, "{j:?}");
    }

    #[test]
    fn crossings_on_the_grids_outer_edge_belong_to_the_one_cell_inside() {
        // Two changes on the left edge (Ca = 1) of the only cell: they meet at a junction inside
        // it, and no cell beyond the grid is formed (nor does its index underflow).
        let (cas, lambdas) = ([1.0, 4.0], [1.0, 4.0]);
        let mut b = [
            bracket("viscosity_ratio", 1.0, 1.2, 1.6, ("inward", "none")),
            bracket("viscosity_ratio", 1.0, 2.6, 3.5, ("none", "outward")),
        ];
        for x in &mut b {
            x.label = Label::Migration;
        }
        let s = contour(&b, &cas, &lambdas);
        assert_eq!(s.len(), 2, "{s:?}");
        assert!(s.iter().all(|g| g.b.0 >= 1.0 && g.b.0 <= 4.0), "{s:?}");
    }
}
