//! The map's layers under the boundary: each point's cell in its label's or rate's ink, and
//! the markers at the size the points' spacing allows.

use super::chart::MapChart;
use super::marks::*;
use super::{Kind, MARKER_SPACING, MIN_MARKER_SCALE, Marker, Placed, cells, rate_scale};
use plotters::prelude::*;

/// Each point's cell ([`cells`]) filled with its migration (labels) or its drift rate
/// (rates), at the opacity that tags it as a cell: [`seal_cells`] outlines each in its own ink
/// afterwards, in the same element, so that neighbours meet without an antialiasing seam.
pub(super) fn draw_cells<DB: DrawingBackend>(
    chart: &mut MapChart<DB>,
    points: &[Placed],
    (xr, yr): ((f64, f64), (f64, f64)),
    kind: Kind,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (lx, ly) = ((xr.0.log10(), xr.1.log10()), (yr.0.log10(), yr.1.log10()));
    let to_uv = |p: &Placed| {
        (
            (p.ca.log10() - lx.0) / (lx.1 - lx.0),
            (p.lambda.log10() - ly.0) / (ly.1 - ly.0),
        )
    };
    let back = |(u, v): (f64, f64)| {
        (
            10f64.powf(lx.0 + u * (lx.1 - lx.0)),
            10f64.powf(ly.0 + v * (ly.1 - ly.0)),
        )
    };
    let sites: Vec<_> = points.iter().map(to_uv).collect();
    for (p, cell) in points.iter().zip(cells::cells(&sites)) {
        // A cell holds its site, so it has three corners at least; guard all the same.
        let Some(cell) = cell.filter(|c| c.len() >= 3) else {
            continue;
        };
        let ink = match (kind, p.rate) {
            (Kind::Labels, _) => region_ink(p.region),
            (Kind::Rates, Some(r)) => rate_scale::rate_colour(r),
            (Kind::Rates, None) => CELL_INKS[3],
        };
        let poly: Vec<(f64, f64)> = cell.into_iter().map(back).collect();
        chart.draw_series([Polygon::new(poly, ink.mix(CELL_OPACITY).filled())])?;
    }
    Ok(())
}

/// Marker scale: the median distance (px) from each point to its nearest neighbour, over
/// [`MARKER_SPACING`], at most 1; 0 (left out) below [`MIN_MARKER_SCALE`], where a circle and
/// a triangle could no longer be told apart. Points sharing a place (several starts) do not
/// count. Neighbours are looked for in buckets of [`MARKER_SPACING`]: cost O(points).
pub(super) fn marker_scale<DB: DrawingBackend>(chart: &MapChart<DB>, points: &[Placed]) -> f64 {
    let px: Vec<(f64, f64)> = points
        .iter()
        .map(|p| {
            let c = chart.backend_coord(&(p.ca, p.lambda));
            (c.0 as f64, c.1 as f64)
        })
        .collect();
    let b = MARKER_SPACING;
    let key = |(x, y): (f64, f64)| ((x / b).floor() as i64, (y / b).floor() as i64);
    let mut buckets: std::collections::HashMap<(i64, i64), Vec<usize>> = Default::default();
    for (i, &p) in px.iter().enumerate() {
        buckets.entry(key(p)).or_default().push(i);
    }
    let mut nearest: Vec<f64> = (0..px.len())
        .map(|i| {
            let (x, y) = px[i];
            let (cx, cy) = key(px[i]);
            let mut d = b;
            for (dx, dy) in (-1..=1).flat_map(|dx| (-1..=1).map(move |dy| (dx, dy))) {
                for &j in buckets.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    let e = (px[j].0 - x).hypot(px[j].1 - y);
                    if e > 0.0 {
                        d = d.min(e);
                    }
                }
            }
            d
        })
        .collect();
    if nearest.is_empty() {
        return 1.0;
    }
    nearest.sort_by(f64::total_cmp);
    let s = (nearest[nearest.len() / 2] / b).min(1.0);
    if s < MIN_MARKER_SCALE { 0.0 } else { s }
}

/// The markers at `scale` ([`marker_scale`]), one series per shape (tumbling, tank-treading,
/// undetermined, failed), then the rings of the centred points over them. At scale 0 a dot
/// per tumbling point and the failed runs' crosses, small.
pub(super) fn draw_markers<DB: DrawingBackend>(
    chart: &mut MapChart<DB>,
    points: &[Placed],
    scale: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let at = |m: Marker| {
        points
            .iter()
            .filter(move |p| p.marker == m)
            .map(|p| EmptyElement::at((p.ca, p.lambda)))
    };
    if scale > 0.0 {
        let s = scale;
        chart.draw_series(at(Marker::Tumbling).map(|e| e + circle_marker(&INK_TUMBLING, s)))?;
        chart.draw_series(
            at(Marker::TankTreading).map(|e| e + triangle_marker(&INK_TANK_TREADING, s)),
        )?;
        chart.draw_series(
            at(Marker::Undetermined).map(|e| e + diamond_marker(&INK_UNDETERMINED, s)),
        )?;
        chart.draw_series(
            points
                .iter()
                .filter(|p| p.centred)
                .map(|p| EmptyElement::at((p.ca, p.lambda)) + ring(&INK_CENTRED, s)),
        )?;
    }
    if scale == 0.0 {
        // Too dense for shapes: a dot per tumbling point shows the dynamics as a texture.
        chart.draw_series(at(Marker::Tumbling).map(|e| e + dot(&INK_TUMBLING)))?;
    }
    draw_failed(chart, points, scale)
}

/// The failed runs' crosses at `scale` (small where the markers were left out).
pub(super) fn draw_failed<DB: DrawingBackend>(
    chart: &mut MapChart<DB>,
    points: &[Placed],
    scale: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let s = if scale > 0.0 { scale } else { 0.5 };
    chart.draw_series(
        points
            .iter()
            .filter(|p| p.marker == Marker::Failed)
            .map(|p| EmptyElement::at((p.ca, p.lambda)) + cross_marker(&INK_FAILED, s)),
    )?;
    Ok(())
}

/// The opacity cells are drawn at: a tag [`seal_cells`] finds them by (plotters writes each
/// element on one line with its opacity), not a visible translucency.
pub(super) const CELL_OPACITY: f64 = 0.999;

/// The SVG with every cell (a polygon at [`CELL_OPACITY`]) made opaque and stroked 1 px in its
/// own fill: one element a cell instead of a polygon and an outline (a 10,000-point map's page
/// is 3 MB and seconds of layout lighter). Cost O(length of the SVG).
pub(super) fn seal_cells(svg: String) -> String {
    let tag = format!("<polygon opacity=\"{CELL_OPACITY}\" fill=\"");
    let mut out = String::with_capacity(svg.len() + svg.len() / 8);
    for line in svg.lines() {
        match line.strip_prefix(tag.as_str()) {
            Some(rest) => {
                let ink = &rest[..rest.find('"').unwrap_or(0)];
                out.push_str(&format!(
                    "<polygon opacity=\"1\" fill=\"{ink}\" stroke=\"{ink}\" stroke-width=\"1\"{}",
                    &rest[ink.len() + 1..]
                ));
            }
            None => out.push_str(line),
        }
        out.push('\n');
    }
    out
}
