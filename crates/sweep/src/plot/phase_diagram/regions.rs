//! The map's regions: the plotting rectangle cut into cells uniform in the logs of both axes,
//! each taking the migration label of the point nearest its centre, drawn as horizontal runs
//! of equal cells (the module docs of [`super`]).

use super::Placed;
use super::marks::{Region, region_style};
use plotters::prelude::*;

/// Region label of every grid cell, `cells[row][col]`, row 0 at the bottom (smallest λ),
/// column 0 at the left (smallest Ca). Empty when there are no points.
pub(super) fn region_grid(
    points: &[Placed],
    xr: (f64, f64),
    yr: (f64, f64),
    n: usize,
) -> Vec<Vec<Region>> {
    if points.is_empty() {
        return Vec::new();
    }
    let (x0, x1) = (xr.0.log10(), xr.1.log10());
    let (y0, y1) = (yr.0.log10(), yr.1.log10());
    let (sx, sy) = (x1 - x0, y1 - y0);
    let logs: Vec<(f64, f64, Region)> = points
        .iter()
        .map(|p| (p.ca.log10() / sx, p.lambda.log10() / sy, p.region))
        .collect();
    (0..n)
        .map(|row| {
            let y = (y0 + (row as f64 + 0.5) / n as f64 * sy) / sy;
            (0..n)
                .map(|col| {
                    let x = (x0 + (col as f64 + 0.5) / n as f64 * sx) / sx;
                    let mut best = (f64::INFINITY, Region::Neutral);
                    for &(px, py, r) in &logs {
                        let d = (x - px).powi(2) + (y - py).powi(2);
                        if d < best.0 {
                            best = (d, r);
                        }
                    }
                    best.1
                })
                .collect()
        })
        .collect()
}

/// Cell edges of a log axis: `n + 1` values from `lo` to `hi`, exactly `lo` and `hi` at the
/// ends. Neighbouring cells share the same edge value, so they map to the same pixel: no seams
/// and no overlaps between translucent rectangles.
pub(super) fn edges(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let (a, b) = (lo.log10(), hi.log10());
    let mut e: Vec<f64> = (0..=n)
        .map(|i| 10f64.powf(a + (b - a) * i as f64 / n as f64))
        .collect();
    e[0] = lo;
    e[n] = hi;
    e
}

/// The region cells of `points` on the ranges `xr`, `yr` as rectangles in data coordinates:
/// one per horizontal run of equal cells, so the SVG stays small.
pub(super) fn region_runs(
    points: &[Placed],
    xr: (f64, f64),
    yr: (f64, f64),
    n: usize,
) -> Vec<Rectangle<(f64, f64)>> {
    let xe = edges(xr.0, xr.1, n);
    let ye = edges(yr.0, yr.1, n);
    let grid = region_grid(points, xr, yr, n);
    let mut runs = Vec::new();
    for (row, cells) in grid.iter().enumerate() {
        let mut start = 0;
        for col in 1..=cells.len() {
            if col == cells.len() || cells[col] != cells[start] {
                runs.push(Rectangle::new(
                    [(xe[start], ye[row]), (xe[col], ye[row + 1])],
                    region_style(cells[start]),
                ));
                start = col;
            }
        }
    }
    runs
}
