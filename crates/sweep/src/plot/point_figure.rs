//! One sweep point's trajectory figure, `points/<key>/trajectory.svg`, from its stored
//! `trajectory.csv` and `shapes.csv` (no simulation), as the HTML page shows it beside the map:
//!
//! * **d(t)** (top) and **θ, α unwrapped** (middle) against time, over a background banded by
//!   |κ_f|, the flow-line curvature at the vesicle's centre (`flow_curvature`), YlGnBu on a
//!   log scale from [`KAPPA_LO`] to [`KAPPA_HI`] — as the paper's Fig. 3 (`vesphase-study`);
//! * **the shape** (bottom): five snapshots at evenly spaced times over the centre's path and,
//!   in Taylor–Green flow, the streamlines ψ = sin(πx/ℓ) sin(πy/ℓ) and the cell edges, as the
//!   paper's Fig. 1c/d. Other flows get the snapshots and path without streamlines.
//!
//! Columns are read by name, so extra columns are fine; an empty cell (θ on a vortex centre, d
//! in shear) leaves a gap in its curve.

use std::collections::BTreeMap;
use std::io;
use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::svg::colour::{BarScale, YLGNBU, draw_colour_bar, level_colour, level_of};
use super::svg::{Area, Chart, DResult, FONT, hex, line, num, padded_range};
use super::taylor_green::{KAPPA_HI, KAPPA_LO, curvature_scaled, draw_cells};

/// Figure size in pixels.
pub const SIZE: (u32, u32) = (1000, 1060);

/// Snapshots drawn.
pub const SNAPSHOTS: usize = 5;

/// The curves' ink (α is its dash ink, drawn dashed).
const INK: RGBColor = RGBColor(0x14, 0x14, 0x14);
const DASH_INK: RGBColor = RGBColor(0x14, 0x14, 0x15);
/// θ's curve: vermillion (Okabe–Ito), so that its key is not d(t)'s, and it stands out of the
/// blue-green curvature bands.
const THETA_INK: RGBColor = RGBColor(0xD5, 0x5E, 0x00);
const HALO: RGBColor = RGBColor(0xFF, 0xFF, 0xFE);
const PATH_INK: RGBColor = RGBColor(0x78, 0x78, 0x78);
const STREAM_INK: RGBColor = RGBColor(0xB4, 0xB4, 0xB4);
/// Snapshots t0 … t4 (plasma, dark to light), as Fig. 1c/d.
const SNAPSHOT_INKS: [RGBColor; SNAPSHOTS] = [
    RGBColor(0x0D, 0x08, 0x88),
    RGBColor(0x6A, 0x00, 0xA8),
    RGBColor(0xB1, 0x2A, 0x90),
    RGBColor(0xE1, 0x64, 0x62),
    RGBColor(0xF0, 0x8A, 0x36),
];

/// One row of a run's `trajectory.csv` (the columns the figures use: this one and the paper's).
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize)]
pub struct Row {
    /// Time, flow units.
    pub t: f64,
    /// Area centroid.
    pub cx: f64,
    /// Area centroid.
    pub cy: f64,
    /// |c − reference| (R); empty in shear.
    pub dispersion: Option<f64>,
    /// Orientation angle, unwrapped (rad).
    pub theta_unwrapped: Option<f64>,
    /// Tank-treading angle of node 0, unwrapped (rad).
    pub alpha_unwrapped: Option<f64>,
    /// Signed flow-line curvature at the centre (1/R).
    pub flow_curvature: Option<f64>,
}

/// The membrane at one output time (`shapes.csv`); node 0 is the material marker.
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    /// Time.
    pub t: f64,
    /// Node coordinates.
    pub x: Vec<f64>,
    /// Node coordinates.
    pub y: Vec<f64>,
}

/// What the figure shows besides the data: its caption lines and the Taylor–Green cell side.
#[derive(Debug, Clone, Default)]
pub struct Context {
    /// Caption lines, the first larger.
    pub caption: Vec<String>,
    /// ℓ when the flow is Taylor–Green: streamlines and cell edges are drawn.
    pub vortex_size: Option<f64>,
    /// The time axis' label.
    pub time_label: String,
}

fn csv_err(e: csv::Error) -> io::Error {
    io::Error::other(e)
}

/// `trajectory.csv`, by column name.
pub fn read_trajectory(path: &Path) -> io::Result<Vec<Row>> {
    trajectory_from(&std::fs::read(path)?, path)
}

/// [`read_trajectory`] of the bytes read from `path` (named in errors).
pub fn trajectory_from(bytes: &[u8], path: &Path) -> io::Result<Vec<Row>> {
    let mut r = csv::Reader::from_reader(bytes);
    let h = r.headers().map_err(csv_err)?.clone();
    let col = |n: &str| h.iter().position(|c| c == n);
    let need = |n: &str| {
        col(n).ok_or_else(|| io::Error::other(format!("{}: no column {n}", path.display())))
    };
    let (t, cx, cy) = (need("t")?, need("cx")?, need("cy")?);
    let (d, th, al, k) = (
        col("dispersion"),
        col("theta_unwrapped"),
        col("alpha_unwrapped"),
        col("flow_curvature"),
    );
    let mut rows = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(csv_err)?;
        let get = |i: Option<usize>| {
            i.and_then(|i| rec.get(i))
                .and_then(|s| s.trim().parse::<f64>().ok())
                .filter(|v| v.is_finite())
        };
        let (Some(tv), Some(x), Some(y)) = (get(Some(t)), get(Some(cx)), get(Some(cy))) else {
            continue;
        };
        rows.push(Row {
            t: tv,
            cx: x,
            cy: y,
            dispersion: get(d),
            theta_unwrapped: get(th),
            alpha_unwrapped: get(al),
            flow_curvature: get(k),
        });
    }
    Ok(rows)
}

/// `shapes.csv` (`t, node, x, y`, long format), one shape per time, in time order.
pub fn read_shapes(path: &Path) -> io::Result<Vec<Shape>> {
    shapes_from(&std::fs::read(path)?, path)
}

/// [`read_shapes`] of the bytes read from `path` (named in errors).
pub fn shapes_from(bytes: &[u8], path: &Path) -> io::Result<Vec<Shape>> {
    let mut r = csv::Reader::from_reader(bytes);
    let h = r.headers().map_err(csv_err)?.clone();
    let need = |n: &str| {
        h.iter()
            .position(|c| c == n)
            .ok_or_else(|| io::Error::other(format!("{}: no column {n}", path.display())))
    };
    let (t, node, x, y) = (need("t")?, need("node")?, need("x")?, need("y")?);
    // Keyed by the time's text: rows of one shape share it exactly.
    // time's bits → (time, [(node, x, y)]).
    type Nodes = Vec<(u64, f64, f64)>;
    let mut by_t: BTreeMap<u64, (f64, Nodes)> = BTreeMap::new();
    for rec in r.records() {
        let rec = rec.map_err(csv_err)?;
        let f = |i: usize| rec.get(i).and_then(|s| s.trim().parse::<f64>().ok());
        let (Some(tv), Some(n), Some(xv), Some(yv)) = (f(t), f(node), f(x), f(y)) else {
            continue;
        };
        if !(tv.is_finite() && xv.is_finite() && yv.is_finite()) {
            continue;
        }
        // Non-negative times order like their bit patterns.
        by_t.entry(tv.max(0.0).to_bits())
            .or_insert_with(|| (tv, Vec::new()))
            .1
            .push((n as u64, xv, yv));
    }
    Ok(by_t
        .into_values()
        .map(|(t, mut nodes)| {
            nodes.sort_by_key(|n| n.0);
            Shape {
                t,
                x: nodes.iter().map(|n| n.1).collect(),
                y: nodes.iter().map(|n| n.2).collect(),
            }
        })
        .collect())
}

/// Up to [`SNAPSHOTS`] shapes nearest to evenly spaced times from the first to the last
/// output, without repeats.
pub fn pick_snapshots(shapes: &[Shape]) -> Vec<&Shape> {
    let (Some(first), Some(last)) = (shapes.first(), shapes.last()) else {
        return Vec::new();
    };
    let mut picked: Vec<usize> = Vec::new();
    for k in 0..SNAPSHOTS {
        let target = first.t + (last.t - first.t) * k as f64 / (SNAPSHOTS - 1) as f64;
        let i = (0..shapes.len())
            .min_by(|&a, &b| {
                (shapes[a].t - target)
                    .abs()
                    .total_cmp(&(shapes[b].t - target).abs())
            })
            .unwrap_or(0);
        if !picked.contains(&i) {
            picked.push(i);
        }
    }
    picked.into_iter().map(|i| &shapes[i]).collect()
}

/// Polyline segments of (t, value) where the value is defined and finite (a gap where it is
/// not): a run's curves here and in the paper's figures (`vesphase-study`).
pub fn segments(rows: &[Row], f: impl Fn(&Row) -> Option<f64>) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for r in rows {
        match f(r) {
            Some(v) if v.is_finite() => cur.push((r.t, v)),
            _ if !cur.is_empty() => out.push(std::mem::take(&mut cur)),
            _ => {}
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

fn chart<'a, 'b>(
    area: &'a Area<'b>,
    xr: (f64, f64),
    yr: (f64, f64),
    x_desc: &str,
    y_desc: &str,
) -> Result<Chart<'a, 'b>, super::svg::DErr> {
    let mut c = ChartBuilder::on(area)
        .margin_right(12)
        .margin_top(6)
        .x_label_area_size(44)
        .y_label_area_size(62)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)?;
    c.configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_labels(8)
        .y_labels(6)
        .label_style((FONT, 14).into_font())
        .axis_desc_style((FONT, 16).into_font())
        .disable_mesh()
        .draw()?;
    Ok(c)
}

/// A curve with a light halo under it, so it reads on dark bands (here and in the paper's
/// Fig. 3).
pub fn haloed(ch: &mut Chart, segs: Vec<Vec<(f64, f64)>>, ink: RGBColor) -> DResult {
    for seg in segs {
        line(ch, seg.clone(), HALO.stroke_width(5))?;
        line(ch, seg, ink.stroke_width(2))?;
    }
    Ok(())
}

/// Background bands, one per output interval coloured by |κ_f| at its start; equal
/// neighbours merged (here and in the paper's Fig. 3).
pub fn bands(ch: &mut Chart, rows: &[Row], yr: (f64, f64)) -> DResult {
    let level = |r: &Row| r.flow_curvature.map(|k| level_of(curvature_scaled(k)));
    let mut rects = Vec::new();
    let mut i = 0;
    while i + 1 < rows.len() {
        let lv = level(&rows[i]);
        let mut j = i + 1;
        while j + 1 < rows.len() && level(&rows[j]) == lv {
            j += 1;
        }
        if let Some(lv) = lv {
            rects.push(Rectangle::new(
                [(rows[i].t, yr.0), (rows[j].t, yr.1)],
                level_colour(YLGNBU, lv).mix(0.8).filled(),
            ));
        }
        i = j;
    }
    ch.draw_series(rects)?;
    Ok(())
}

fn text(area: &Area, s: &str, at: (i32, i32), size: u32, ink: RGBColor, pos: Pos) -> DResult {
    area.draw(&Text::new(
        s.to_string(),
        at,
        (FONT, size).into_font().color(&ink).pos(pos),
    ))?;
    Ok(())
}

/// The figure as an SVG document.
pub fn render(ctx: &Context, rows: &[Row], shapes: &[Shape]) -> String {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        // In memory with the font-less text layout: drawing cannot fail.
        draw(&root, ctx, rows, shapes).expect("drawing into an in-memory SVG does not fail");
        root.present()
            .expect("finishing an in-memory SVG does not fail");
    }
    // Round joins (no miter spikes on noisy data); α dashed.
    buf.replace(
        "<polyline fill=\"none\"",
        "<polyline fill=\"none\" stroke-linejoin=\"round\"",
    )
    .replace(
        &format!("stroke=\"{}\"", hex(DASH_INK)),
        &format!("stroke=\"{}\" stroke-dasharray=\"7 4\"", hex(DASH_INK)),
    )
}

/// The whole figure top to bottom: the caption, d(t) and the angles beside their legend and
/// the curvature colour bar, then the shape panel.
fn draw(root: &Area, ctx: &Context, rows: &[Row], shapes: &[Shape]) -> DResult {
    root.fill(&WHITE)?;
    let cap_h = 10 + 22 * ctx.caption.len().max(1) as u32;
    let (top, body) = root.split_vertically(cap_h);
    draw_caption(&top, &ctx.caption)?;
    let (series, shape_area) = body.split_vertically(500);
    let (series, bar) = series.split_horizontally(SIZE.0 - 140);
    draw_time_series(&series, ctx, rows)?;
    draw_curve_legend(&bar)?;
    draw_curvature_bar(&bar)?;
    shape_panel(&shape_area, ctx, rows, shapes)
}

/// The caption lines, the first larger and black, the others grey.
fn draw_caption(top: &Area, caption: &[String]) -> DResult {
    for (i, l) in caption.iter().enumerate() {
        let (size, ink) = if i == 0 {
            (18, BLACK)
        } else {
            (15, RGBColor(0x30, 0x30, 0x30))
        };
        text(top, l, (10, 6 + 22 * i as i32), size, ink, TOP_LEFT)?;
    }
    Ok(())
}

/// Text anchored at its top-left corner.
const TOP_LEFT: Pos = Pos {
    h_pos: HPos::Left,
    v_pos: VPos::Top,
};

/// Text anchored at its left end, centred vertically.
const MID_LEFT: Pos = Pos {
    h_pos: HPos::Left,
    v_pos: VPos::Center,
};

/// d(t) in the top half and θ, α in the bottom half, both over the curvature bands and on
/// the run's time span; a note instead where there is too little to plot.
fn draw_time_series(series: &Area, ctx: &Context, rows: &[Row]) -> DResult {
    let halves = series.split_evenly((2, 1));
    if rows.len() < 2 {
        return text(
            &halves[0],
            "no trajectory rows stored",
            (80, 40),
            16,
            BLACK,
            TOP_LEFT,
        );
    }
    let tr = (rows[0].t, rows[rows.len() - 1].t.max(rows[0].t + 1e-6));
    draw_dispersion(&halves[0], ctx, rows, tr)?;
    draw_angles(&halves[1], ctx, rows, tr)
}

/// d(t) from 0 up (how near the centre the vesicle gets is the point), or a note where the
/// flow defines no d.
fn draw_dispersion(area: &Area, ctx: &Context, rows: &[Row], tr: (f64, f64)) -> DResult {
    let d = segments(rows, |r| r.dispersion);
    let dr = (0.0, padded_range(d.iter().flatten().map(|p| p.1), 0.06).1);
    let mut ch = chart(area, tr, dr, &ctx.time_label, "dispersion d (R)")?;
    bands(&mut ch, rows, dr)?;
    if d.is_empty() {
        text(
            area,
            "d undefined in this flow",
            (80, 20),
            15,
            BLACK,
            TOP_LEFT,
        )?;
    }
    haloed(&mut ch, d, INK)
}

/// θ (solid, vermillion) over α (dashed), unwrapped, on one range.
fn draw_angles(area: &Area, ctx: &Context, rows: &[Row], tr: (f64, f64)) -> DResult {
    let theta = segments(rows, |r| r.theta_unwrapped);
    let alpha = segments(rows, |r| r.alpha_unwrapped);
    let yr = padded_range(
        theta.iter().chain(alpha.iter()).flatten().map(|p| p.1),
        0.06,
    );
    let mut ch = chart(area, tr, yr, &ctx.time_label, "θ, α unwrapped (rad)")?;
    bands(&mut ch, rows, yr)?;
    haloed(&mut ch, alpha, DASH_INK)?;
    haloed(&mut ch, theta, THETA_INK)
}

/// The key of the time series' curves, at the top of the strip right of them.
fn draw_curve_legend(bar: &Area) -> DResult {
    let entries: [(RGBColor, &str); 3] = [
        (INK, "d(t), top"),
        (THETA_INK, "θ, middle"),
        (DASH_INK, "α, middle"),
    ];
    for (k, (ink, label)) in entries.iter().enumerate() {
        let y = 20 + 22 * k as i32;
        bar.draw(&PathElement::new(
            vec![(4, y), (26, y)],
            ink.stroke_width(2),
        ))?;
        text(bar, label, (32, y), 13, BLACK, MID_LEFT)?;
    }
    Ok(())
}

/// The |κ_f| colour bar of the bands, under the curve legend.
fn draw_curvature_bar(bar: &Area) -> DResult {
    let (_, bh) = bar.dim_in_pixel();
    let strip = bar.margin(96, 50.min(bh.saturating_sub(200)), 10, 0);
    draw_colour_bar(
        &strip,
        YLGNBU,
        BarScale::Log(KAPPA_LO, KAPPA_HI),
        "|κ_f| at the centre (1/R)",
    )
}

/// The snapshots over the centre's path (and the streamlines in Taylor–Green flow) on a
/// square plot, with their legend beside it.
fn shape_panel(area: &Area, ctx: &Context, rows: &[Row], shapes: &[Shape]) -> DResult {
    let snaps = pick_snapshots(shapes);
    let bbox = shape_box(ctx, rows, &snaps);
    let ((xa, ya), (xb, yb)) = bbox;
    // A square plot rectangle: 62 px of y labels, 44 of x labels, 6 + 12 margins.
    let (w, h) = area.dim_in_pixel();
    let side = (h.saturating_sub(44 + 6 + 8))
        .min(w.saturating_sub(300))
        .max(60);
    let (plot, legend) = area.split_horizontally(62 + side + 12 + 40);
    let plot = plot.margin(0, h.saturating_sub(side + 44 + 6), 40, 0);
    let mut ch = chart(&plot, (xa, xb), (ya, yb), "x (R)", "y (R)")?;
    if let Some(l) = ctx.vortex_size {
        let (i0, i1) = ((xa / l).floor() as i64, (xb / l).floor() as i64);
        let (j0, j1) = ((ya / l).floor() as i64, (yb / l).floor() as i64);
        // At most a few cells each way (a vesicle that left far: only the nearest are drawn).
        if (i1 - i0) <= 6 && (j1 - j0) <= 6 {
            draw_cells(&mut ch, l, bbox, 120, STREAM_INK, BLACK)?;
        }
    }
    draw_path_and_snapshots(&mut ch, rows, &snaps)?;
    draw_shape_legend(&legend, ctx, &snaps)
}

/// The square box ((x0, y0), (x1, y1)) that holds the centre's path, every snapshot and, in
/// Taylor–Green flow, the whole start cell, padded by 3 %.
fn shape_box(ctx: &Context, rows: &[Row], snaps: &[&Shape]) -> ((f64, f64), (f64, f64)) {
    let mut xs: Vec<f64> = rows.iter().map(|r| r.cx).collect();
    let mut ys: Vec<f64> = rows.iter().map(|r| r.cy).collect();
    for s in snaps {
        xs.extend(&s.x);
        ys.extend(&s.y);
    }
    if let (Some(l), Some(r0)) = (ctx.vortex_size, rows.first()) {
        let (i, j) = ((r0.cx / l).floor(), (r0.cy / l).floor());
        xs.extend([i * l, (i + 1.0) * l]);
        ys.extend([j * l, (j + 1.0) * l]);
    }
    let (bx, by) = (
        padded_range(xs.into_iter(), 0.03),
        padded_range(ys.into_iter(), 0.03),
    );
    let s = (bx.1 - bx.0).max(by.1 - by.0);
    let (mx, my) = (0.5 * (bx.0 + bx.1), 0.5 * (by.0 + by.1));
    ((mx - 0.5 * s, my - 0.5 * s), (mx + 0.5 * s, my + 0.5 * s))
}

/// The centre's path, then each snapshot's closed outline over it with node 0 as a dot.
fn draw_path_and_snapshots(ch: &mut Chart, rows: &[Row], snaps: &[&Shape]) -> DResult {
    line(
        ch,
        rows.iter().map(|r| (r.cx, r.cy)).collect(),
        PATH_INK.stroke_width(1),
    )?;
    for (k, sh) in snaps.iter().enumerate() {
        let mut pts: Vec<(f64, f64)> = sh.x.iter().copied().zip(sh.y.iter().copied()).collect();
        if let Some(&p) = pts.first() {
            pts.push(p);
        }
        line(ch, pts, SNAPSHOT_INKS[k].stroke_width(2))?;
        if let (Some(&x), Some(&y)) = (sh.x.first(), sh.y.first()) {
            ch.draw_series(std::iter::once(Circle::new(
                (x, y),
                3,
                SNAPSHOT_INKS[k].filled(),
            )))?;
        }
    }
    Ok(())
}

/// A glyph of the shape legend.
enum Key {
    /// A line segment of this ink and width.
    Line(RGBColor, u32),
    /// A black dot (node 0).
    Dot,
    /// None: the label alone, from the glyphs' left edge.
    Blank,
}

/// The shape legend: the snapshot times (or that there are none), the path, node 0 and, in
/// Taylor–Green flow, the streamlines and cell edges, one row every 24 px under a heading.
fn draw_shape_legend(legend: &Area, ctx: &Context, snaps: &[&Shape]) -> DResult {
    let mut rows: Vec<(Key, String)> = snaps
        .iter()
        .enumerate()
        .map(|(k, sh)| {
            (
                Key::Line(SNAPSHOT_INKS[k], 3),
                format!("t{k} = {}", num(sh.t)),
            )
        })
        .collect();
    if snaps.is_empty() {
        rows.push((Key::Blank, "(no shapes stored)".into()));
    }
    rows.push((Key::Line(PATH_INK, 1), "centre's path".into()));
    rows.push((Key::Dot, "node 0 (material marker)".into()));
    if ctx.vortex_size.is_some() {
        rows.push((
            Key::Line(STREAM_INK, 1),
            "streamlines |ψ| = 0.1 … 0.9".into(),
        ));
        rows.push((Key::Line(BLACK, 2), "cell edges; × vortex centres".into()));
    }
    text(legend, "shape snapshots", (10, 30), 15, BLACK, MID_LEFT)?;
    for (i, (key, label)) in rows.iter().enumerate() {
        let y = 30 + 24 * (i as i32 + 1);
        let x = match key {
            Key::Line(ink, w) => {
                legend.draw(&PathElement::new(
                    vec![(12, y), (38, y)],
                    ink.stroke_width(*w),
                ))?;
                46
            }
            Key::Dot => {
                legend.draw(&Circle::new((25, y), 3, BLACK.filled()))?;
                46
            }
            Key::Blank => 12,
        };
        text(legend, label, (x, y), 14, BLACK, MID_LEFT)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snapshots_span_the_run_and_the_curvature_scale_is_logarithmic() {
        let shapes: Vec<Shape> = (0..11)
            .map(|i| Shape {
                t: i as f64,
                x: vec![0.0],
                y: vec![0.0],
            })
            .collect();
        let t: Vec<f64> = pick_snapshots(&shapes).iter().map(|s| s.t).collect();
        assert_eq!(t.first(), Some(&0.0));
        assert_eq!(t.last(), Some(&10.0));
        assert_eq!(t.len(), SNAPSHOTS);
        assert_eq!(pick_snapshots(&shapes[..2]).len(), 2);
        assert_eq!(curvature_scaled(0.001), 0.0);
        assert_eq!(curvature_scaled(-5.0), 1.0);
        assert!((curvature_scaled(0.1) - 0.5).abs() < 1e-12);
    }
}
