//! The drawing of `vesphase figure`: the paper's Fig. 1 (field maps in `paper_fields`, then the
//! two Taylor–Green vesicles: trajectory and five snapshots), Fig. 2 (Taylor–Couette
//! trajectories and angles), Fig. 3 (dispersion and angles over a background banded by the
//! flow-line curvature at the vesicle's centre), Fig. 5 (shear snapshots with a material
//! marker) and the robustness runs' d(t). Every function takes stored run data and returns an
//! SVG document; nothing here reads files or simulates.
//!
//! Conventions follow `plot.rs`: `plotters`' in-memory SVG backend, the font-less text layout
//! (`FONT`), one ink per run. Dashed curves are drawn in a "dash ink" (the run's ink with the
//! lowest blue bit flipped, indistinguishable on screen) and given `stroke-dasharray` after
//! rendering, so a dashed curve stays one `<polyline>`: every curve of a run is exactly one
//! polyline of its ink (legend glyphs are two-point polylines), which the tests count.

use crate::paper_fields::{self, Field};
use crate::run::PointSummary;
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A drawing area of the SVG backend.
pub type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
/// Drawing errors (none happen in memory; they are passed up, not unwrapped, in the helpers).
pub type DErr = DrawingAreaErrorKind<std::io::Error>;
/// Result of a drawing step.
pub type DResult = Result<(), DErr>;
/// A box ((x0, y0), (x1, y1)) in data coordinates.
type Bbox = ((f64, f64), (f64, f64));
pub(crate) type Chart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The font family (text is laid out without font files, as in `plot.rs`).
pub const FONT: FontFamily<'static> = FontFamily::SansSerif;

/// Inks of the runs of one figure, in order (Okabe–Ito; blue channels even, so that
/// [`dash_ink`] never collides with a solid ink).
pub const RUN_INKS: [RGBColor; 6] = [
    RGBColor(0x00, 0x72, 0xB2),
    RGBColor(0xD5, 0x5E, 0x00),
    RGBColor(0x00, 0x9E, 0x72),
    RGBColor(0xCC, 0x79, 0xA6),
    RGBColor(0xE6, 0x9F, 0x00),
    RGBColor(0x56, 0xB4, 0xE8),
];
/// The centre's trajectory in Fig. 1c/d (the paper's grey lines).
pub const TRAJECTORY_INK: RGBColor = RGBColor(0x78, 0x78, 0x78);
/// Fig. 1c/d snapshots t0 … t4 (plasma, dark to light).
pub const SNAPSHOT_INKS: [RGBColor; 5] = [
    RGBColor(0x0D, 0x08, 0x88),
    RGBColor(0x6A, 0x00, 0xA8),
    RGBColor(0xB1, 0x2A, 0x90),
    RGBColor(0xE1, 0x64, 0x62),
    RGBColor(0xF0, 0x8A, 0x36),
];
/// θ and d in Fig. 3 (α is its dash ink); near-black, used by nothing else.
pub const FIG3_INK: RGBColor = RGBColor(0x14, 0x14, 0x14);
/// Light halo under the Fig. 3 curves, so they read on dark bands.
pub(crate) const HALO: RGBColor = RGBColor(0xFF, 0xFF, 0xFE);
pub(crate) const GRID_INK: RGBColor = RGBColor(0x90, 0x90, 0x90);
pub(crate) const STREAM_INK: RGBColor = RGBColor(0xB4, 0xB4, 0xB4);
pub(crate) const EDGE_INK: RGBColor = RGBColor(0x00, 0x00, 0x00);
pub(crate) const MARKER_INK: RGBColor = RGBColor(0x10, 0x10, 0x10);

/// The ink a dashed curve of `ink` is drawn with (see the module docs).
pub fn dash_ink(ink: RGBColor) -> RGBColor {
    RGBColor(ink.0, ink.1, ink.2 ^ 1)
}

/// `#RRGGBB` of an ink, as the SVG backend writes it.
pub fn hex(ink: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", ink.0, ink.1, ink.2)
}

/// Adds `stroke-dasharray` to every polyline stroked with one of `inks`.
pub(crate) fn apply_dashes(svg: String, inks: &[RGBColor]) -> String {
    let mut out = svg;
    for ink in inks {
        let from = format!("stroke=\"{}\"", hex(*ink));
        let to = format!("{from} stroke-dasharray=\"7 4\"");
        out = out.replace(&from, &to);
    }
    out
}

/// One row of a run's `trajectory.csv` (the columns the figures use).
#[derive(Clone, Debug, serde::Deserialize)]
pub struct TrajRow {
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
#[derive(Clone, Debug)]
pub struct Shape {
    /// Time.
    pub t: f64,
    /// Node coordinates.
    pub x: Vec<f64>,
    /// Node coordinates.
    pub y: Vec<f64>,
}

/// One stored run, as the figures need it.
#[derive(Clone, Debug)]
pub struct RunData {
    /// Run name (`<out>/runs/<name>`).
    pub name: String,
    /// Its `summary.json`.
    pub summary: PointSummary,
    /// Its `trajectory.csv`.
    pub rows: Vec<TrajRow>,
    /// Its `shapes.csv`, in time order.
    pub shapes: Vec<Shape>,
}

impl RunData {
    /// The stored shape nearest in time to `t`.
    pub fn shape_near(&self, t: f64) -> Option<&Shape> {
        self.shapes
            .iter()
            .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
    }
    /// Last output time.
    pub fn t_end(&self) -> f64 {
        self.rows.last().map(|r| r.t).unwrap_or(0.0)
    }
    /// "λ = 1, Ca = 17".
    pub fn parameters(&self) -> String {
        let s = &self.summary.scene;
        format!(
            "λ = {}, Ca = {}",
            num(s.viscosity_ratio),
            num(s.capillary_or_zero())
        )
    }
    /// "inward, tank-treading" (the classifier's labels).
    pub fn labels(&self) -> String {
        format!(
            "{}, {}",
            self.summary.migration.replace('_', "-"),
            self.summary.dynamics.replace('_', "-")
        )
    }
    /// (first, last) dispersion, where defined.
    pub fn dispersion_ends(&self) -> Option<(f64, f64)> {
        let d: Vec<f64> = self.rows.iter().filter_map(|r| r.dispersion).collect();
        Some((*d.first()?, *d.last()?))
    }
    /// The Taylor–Green cell size, if the run is in Taylor–Green flow.
    pub fn vortex_size(&self) -> Option<f64> {
        match self.summary.scene.flow {
            vesphase_solver::FlowSpec::TaylorGreen { vortex_size } => Some(vortex_size),
            _ => None,
        }
    }
    /// Time axis label in the run's flow unit.
    pub fn time_label(&self) -> &'static str {
        match self.summary.scene.flow {
            vesphase_solver::FlowSpec::TaylorGreen { .. } => "time t (π/γ̇)",
            _ => "time t (1/γ̇)",
        }
    }
}

/// A number as a short decimal: 17, 40.5, 2.16.
pub fn num(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// Splits a polyline into the runs of consecutive points inside the box (x0, y0)–(x1, y1).
pub fn clip_to_box(pts: &[(f64, f64)], b: ((f64, f64), (f64, f64))) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: &(f64, f64)| p.0 >= b.0.0 && p.0 <= b.1.0 && p.1 >= b.0.1 && p.1 <= b.1.1;
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for p in pts {
        if inside(p) {
            cur.push(*p);
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out.retain(|s| s.len() >= 2);
    out
}

/// Polyline segments of (t, value) where the value is defined (a gap where it is not).
pub(crate) fn segments(
    rows: &[TrajRow],
    f: impl Fn(&TrajRow) -> Option<f64>,
) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for r in rows {
        match f(r) {
            Some(v) if v.is_finite() => cur.push((r.t, v)),
            _ => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// [lo, hi] of finite values padded by `pad` of the span (a flat or empty set gets ±1).
pub(crate) fn padded_range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-9 {
        return (lo - 1.0, hi + 1.0);
    }
    let p = pad * (hi - lo);
    (lo - p, hi + p)
}

/// Grows the shorter side of a box around its middle so the box is square.
pub(crate) fn square(b: ((f64, f64), (f64, f64))) -> ((f64, f64), (f64, f64)) {
    let ((x0, y0), (x1, y1)) = b;
    let s = (x1 - x0).max(y1 - y0);
    let (mx, my) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    ((mx - 0.5 * s, my - 0.5 * s), (mx + 0.5 * s, my + 0.5 * s))
}

/// Renders one figure of `size` into an SVG string, then dashes the curves in `dashed`.
pub(crate) fn document(
    size: (u32, u32),
    dashed: &[RGBColor],
    draw: impl FnOnce(&Area) -> DResult,
) -> String {
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        // In-memory SVG with the font-less text layout: drawing cannot fail.
        root.fill(&WHITE)
            .expect("drawing into an in-memory SVG does not fail");
        draw(&root).expect("drawing into an in-memory SVG does not fail");
        root.present()
            .expect("finishing an in-memory SVG does not fail");
    }
    // Round joins: a thick line over noisy data would otherwise grow miter spikes.
    let buf = buf.replace(
        "<polyline fill=\"none\"",
        "<polyline fill=\"none\" stroke-linejoin=\"round\"",
    );
    apply_dashes(buf, dashed)
}

/// The figure title, centred at the top; returns the area below it.
pub(crate) fn title<'a>(root: &Area<'a>, text: &str, sub: Option<&str>) -> Result<Area<'a>, DErr> {
    let (w, _) = root.dim_in_pixel();
    let height = if sub.is_some() { 62 } else { 40 };
    let (top, rest) = root.split_vertically(height);
    top.draw(&Text::new(
        text.to_string(),
        (w as i32 / 2, 10),
        (FONT, 22)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    if let Some(s) = sub {
        top.draw(&Text::new(
            s.to_string(),
            (w as i32 / 2, 38),
            (FONT, 15)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))?;
    }
    Ok(rest)
}

/// A panel caption line, left-aligned at the top of `area`; returns the area below it.
pub(crate) fn caption<'a>(area: &Area<'a>, lines: &[String]) -> Result<Area<'a>, DErr> {
    let h = 8 + 20 * lines.len() as u32;
    let (top, rest) = area.split_vertically(h);
    for (i, l) in lines.iter().enumerate() {
        let (size, colour) = if i == 0 {
            (17, BLACK)
        } else {
            (14, RGBColor(0x30, 0x30, 0x30))
        };
        top.draw(&Text::new(
            l.clone(),
            (8, 4 + 20 * i as i32),
            (FONT, size)
                .into_font()
                .color(&colour)
                .pos(Pos::new(HPos::Left, VPos::Top)),
        ))?;
    }
    Ok(rest)
}

/// A legend glyph.
#[derive(Clone, Copy)]
pub enum Glyph {
    /// A line segment of this ink and width (a dash ink draws it dashed).
    Line(RGBColor, u32),
    /// A filled dot.
    Dot(RGBColor),
    /// A ring.
    Ring(RGBColor),
    /// A filled square.
    Swatch(RGBColor),
    /// A small ×.
    Cross(RGBColor),
}

/// A boxed legend with its top-left corner at `at` (pixels of `area`).
pub(crate) fn legend(area: &Area, at: (i32, i32), entries: &[(Glyph, String)]) -> DResult {
    if entries.is_empty() {
        return Ok(());
    }
    let font = (FONT, 14).into_font();
    let width = 36
        + entries
            .iter()
            .map(|(_, s)| (s.chars().count() as i32) * 7 + 4)
            .max()
            .unwrap_or(40);
    let height = 10 + 21 * entries.len() as i32;
    area.draw(&Rectangle::new(
        [at, (at.0 + width, at.1 + height)],
        WHITE.mix(0.9).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [at, (at.0 + width, at.1 + height)],
        BLACK.mix(0.4).stroke_width(1),
    ))?;
    for (k, (g, label)) in entries.iter().enumerate() {
        let y = at.1 + 15 + 21 * k as i32;
        let x = at.0 + 8;
        match *g {
            Glyph::Line(ink, w) => area.draw(&PathElement::new(
                vec![(x, y), (x + 22, y)],
                ink.stroke_width(w),
            ))?,
            Glyph::Dot(ink) => area.draw(&Circle::new((x + 11, y), 4, ink.filled()))?,
            Glyph::Ring(ink) => area.draw(&Circle::new((x + 11, y), 5, ink.stroke_width(2)))?,
            Glyph::Swatch(ink) => area.draw(&Rectangle::new(
                [(x + 3, y - 7), (x + 19, y + 7)],
                ink.filled(),
            ))?,
            Glyph::Cross(ink) => area.draw(&Cross::new((x + 11, y), 5, ink.stroke_width(2)))?,
        }
        area.draw(&Text::new(
            label.clone(),
            (x + 30, y),
            font.color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    Ok(())
}

/// A Cartesian chart on `area` with labelled axes and a light grid.
pub(crate) fn chart<'a, 'b>(
    area: &'a Area<'b>,
    xr: (f64, f64),
    yr: (f64, f64),
    x_desc: &str,
    y_desc: &str,
    grid: bool,
) -> Result<Chart<'a, 'b>, DErr> {
    let mut c = ChartBuilder::on(area)
        .margin_right(12)
        .margin_top(6)
        .x_label_area_size(46)
        .y_label_area_size(62)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)?;
    let mut mesh = c.configure_mesh();
    mesh.x_desc(x_desc)
        .y_desc(y_desc)
        .x_labels(8)
        .y_labels(7)
        .label_style((FONT, 14).into_font())
        .axis_desc_style((FONT, 16).into_font())
        .light_line_style(TRANSPARENT)
        .bold_line_style(GRID_INK.mix(0.3));
    if !grid {
        mesh.disable_mesh();
    }
    mesh.draw()?;
    Ok(c)
}

/// The sub-area of `area` (from its top-left) whose plot rectangle, after the 62 px y labels
/// and 46 px x labels of [`chart`], is square; the rest of the width is returned for a legend.
pub(crate) fn square_plot<'a>(area: &Area<'a>, legend_width: u32) -> (Area<'a>, Area<'a>) {
    let (w, h) = area.dim_in_pixel();
    let side = (w.saturating_sub(62 + 12 + legend_width))
        .min(h.saturating_sub(46 + 6))
        .max(40);
    let (left, right) = area.split_horizontally(62 + side + 12);
    let left = left.margin(0, h.saturating_sub(side + 46 + 6), 0, 0);
    (left, right)
}

pub(crate) fn line(chart: &mut Chart, pts: Vec<(f64, f64)>, style: ShapeStyle) -> DResult {
    chart.draw_series(std::iter::once(PathElement::new(pts, style)))?;
    Ok(())
}

/// A membrane outline (closed) shifted by (dx, dy).
pub(crate) fn outline(s: &Shape, dx: f64, dy: f64) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> =
        s.x.iter()
            .zip(&s.y)
            .map(|(x, y)| (x + dx, y + dy))
            .collect();
    if let Some(&p) = pts.first() {
        pts.push(p);
    }
    pts
}

/// Centroid of the nodes (near the area centroid for equispaced nodes; used for placing
/// labels and centring snapshots only).
pub(crate) fn node_mean(s: &Shape) -> (f64, f64) {
    let n = s.x.len().max(1) as f64;
    (s.x.iter().sum::<f64>() / n, s.y.iter().sum::<f64>() / n)
}

// ---------------------------------------------------------------------------------------------
// Fig. 1

/// Fig. 1: (a) streamlines over the flow speed, (b) the flow-line curvature map, (c) the λ = 1
/// vesicle started near the cell edge and (d) the λ = 10 vesicle started near the centre, each
/// with its centre's trajectory, five snapshots t0 … t4 at evenly spaced times and the cell
/// edges.
pub fn fig1(title_text: &str, c: &RunData, d: &RunData) -> String {
    let l = c.vortex_size().or(d.vortex_size()).unwrap_or(18.0);
    let mut rasters = Vec::new();
    let svg = document((1400, 1290), &[], |root| {
        let body = title(
            root,
            title_text,
            Some(&format!(
                "Taylor–Green cells of side ℓ = {} R, reduced area ν = {}; snapshots t0 … t4 evenly spaced over each run",
                num(l),
                num(c.summary.scene.vesicle.reduced_area)
            )),
        )?;
        let panels = body.split_evenly((2, 2));
        rasters.push(paper_fields::draw_field_panel(
            &panels[0],
            l,
            Field::Speed,
            "(a) streamlines and flow speed",
            paper_fields::PLACEHOLDERS[0],
        )?);
        rasters.push(paper_fields::draw_field_panel(
            &panels[1],
            l,
            Field::Curvature,
            "(b) flow-line curvature κ_f = v × (v·∇)v / |v|³",
            paper_fields::PLACEHOLDERS[1],
        )?);
        trajectory_panel(&panels[2], "(c)", c, l)?;
        trajectory_panel(&panels[3], "(d)", d, l)?;
        Ok(())
    });
    paper_fields::embed_rasters(svg, &rasters)
}

/// Fig. 1c/d: one Taylor–Green run in its cell.
fn trajectory_panel(area: &Area, letter: &str, run: &RunData, l: f64) -> DResult {
    let s = &run.summary.scene;
    let (x0, y0) = (s.vesicle.center[0], s.vesicle.center[1]);
    let cell = ((x0 / l).floor(), (y0 / l).floor());
    let mut lines = vec![format!(
        "{letter} {}, start ({}, {}), {} of {} time units",
        run.parameters(),
        num(x0),
        num(y0),
        format!("{:.1}", run.t_end()),
        num(s.duration)
    )];
    let mut second = format!("{} ({})", run.labels(), run.summary.status);
    if let Some((a, b)) = run.dispersion_ends() {
        second.push_str(&format!("; d: {a:.2} R → {b:.2} R"));
    }
    lines.push(second);
    let body = caption(area, &lines)?;
    // Snapshots at evenly spaced times from 0 to the last output.
    let t_end = run.t_end();
    let snaps: Vec<&Shape> = (0..5)
        .filter_map(|k| run.shape_near(t_end * k as f64 / 4.0))
        .collect();
    // The start cell, grown to hold the whole trajectory and every snapshot.
    let mut xs: Vec<f64> = vec![cell.0 * l, (cell.0 + 1.0) * l];
    let mut ys: Vec<f64> = vec![cell.1 * l, (cell.1 + 1.0) * l];
    xs.extend(run.rows.iter().map(|r| r.cx));
    ys.extend(run.rows.iter().map(|r| r.cy));
    for sh in &snaps {
        xs.extend(&sh.x);
        ys.extend(&sh.y);
    }
    let (bx, by) = (
        padded_range(xs.into_iter(), 0.03),
        padded_range(ys.into_iter(), 0.03),
    );
    let bbox = square(((bx.0, by.0), (bx.1, by.1)));
    let ((xa, ya), (xb, yb)) = bbox;
    let (plot, side) = square_plot(&body, 190);
    let mut ch = chart(&plot, (xa, xb), (ya, yb), "x (R)", "y (R)", false)?;
    // Streamlines of every visible cell, faint, and the cell edges (separatrices).
    let (i0, i1) = ((xa / l).floor() as i64, (xb / l).floor() as i64);
    let (j0, j1) = ((ya / l).floor() as i64, (yb / l).floor() as i64);
    for i in i0..=i1 {
        for j in j0..=j1 {
            for m in 1..=9 {
                let pts = paper_fields::streamline(l, (i, j), m as f64 / 10.0, 160);
                for seg in clip_to_box(&pts, bbox) {
                    line(&mut ch, seg, STREAM_INK.stroke_width(1))?;
                }
            }
            let (xc, yc) = ((i as f64 + 0.5) * l, (j as f64 + 0.5) * l);
            if xc > xa && xc < xb && yc > ya && yc < yb {
                ch.draw_series(std::iter::once(Cross::new(
                    (xc, yc),
                    5,
                    EDGE_INK.stroke_width(2),
                )))?;
            }
        }
    }
    for i in (i0 + 1)..=i1 {
        let x = i as f64 * l;
        line(&mut ch, vec![(x, ya), (x, yb)], EDGE_INK.stroke_width(2))?;
    }
    for j in (j0 + 1)..=j1 {
        let y = j as f64 * l;
        line(&mut ch, vec![(xa, y), (xb, y)], EDGE_INK.stroke_width(2))?;
    }
    // The centre's path, then the snapshots over it.
    let path: Vec<(f64, f64)> = run.rows.iter().map(|r| (r.cx, r.cy)).collect();
    line(&mut ch, path.clone(), TRAJECTORY_INK.stroke_width(1))?;
    let centre = ((cell.0 + 0.5) * l, (cell.1 + 0.5) * l);
    let mut placed: Vec<(f64, f64)> = Vec::new();
    let boxes: Vec<Bbox> = snaps
        .iter()
        .map(|s| {
            let (x0, x1) =
                s.x.iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                        (a.min(v), b.max(v))
                    });
            let (y0, y1) =
                s.y.iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                        (a.min(v), b.max(v))
                    });
            ((x0, y0), (x1, y1))
        })
        .collect();
    for (k, sh) in snaps.iter().enumerate() {
        line(
            &mut ch,
            outline(sh, 0.0, 0.0),
            SNAPSHOT_INKS[k].stroke_width(2),
        )?;
        ch.draw_series(std::iter::once(Circle::new(
            (sh.x[0], sh.y[0]),
            3,
            MARKER_INK.filled(),
        )))?;
        // The label goes just outside the membrane on the side away from the vortex centre,
        // or turned round the snapshot until it is clear of the other snapshots' boxes and the
        // earlier labels; if no side is clear (snapshots piled up near the centre), it is
        // pushed out along the ray from the centre with a leader line back to the membrane.
        let (mx, my) = node_mean(sh);
        let (dx, dy) = (mx - centre.0, my - centre.1);
        let base = if dx.hypot(dy) > 0.5 {
            dy.atan2(dx)
        } else {
            std::f64::consts::FRAC_PI_2 + 1.3 * k as f64
        };
        let span = xb - xa;
        let (hw, hh) = (0.025 * span, 0.02 * span);
        let free = |p: (f64, f64)| {
            boxes.iter().enumerate().all(|(j, b): (usize, &Bbox)| {
                j == k
                    || p.0 + hw < b.0.0
                    || p.0 - hw > b.1.0
                    || p.1 + hh < b.0.1
                    || p.1 - hh > b.1.1
            }) && placed
                .iter()
                .all(|q: &(f64, f64)| (q.0 - p.0).abs() > 2.0 * hw || (q.1 - p.1).abs() > 2.0 * hh)
        };
        let beside = |a: f64| {
            let (ux, uy) = (a.cos(), a.sin());
            let reach =
                sh.x.iter()
                    .zip(&sh.y)
                    .map(|(x, y)| (x - mx) * ux + (y - my) * uy)
                    .fold(0.0_f64, f64::max);
            let off = reach + 0.035 * span;
            (mx + ux * off, my + uy * off)
        };
        let turns = [0.0, 0.6, -0.6, 1.2, -1.2, 1.8, -1.8, 2.4, -2.4, 3.1];
        let mut leader = None;
        let spot = match turns.iter().map(|t| beside(base + t)).find(|p| free(*p)) {
            Some(p) => p,
            None => {
                let start = beside(base);
                let (ux, uy) = (base.cos(), base.sin());
                let mut p = start;
                for step in 1..=40 {
                    p = (
                        start.0 + ux * 0.01 * span * step as f64,
                        start.1 + uy * 0.01 * span * step as f64,
                    );
                    if free(p) {
                        break;
                    }
                }
                leader = Some(start);
                p
            }
        };
        if let Some(from) = leader {
            let back = (spot.0 - base.cos() * hw, spot.1 - base.sin() * hw);
            line(&mut ch, vec![from, back], SNAPSHOT_INKS[k].stroke_width(1))?;
        }
        placed.push(spot);
        let (lx, ly) = spot;
        ch.draw_series(std::iter::once(Text::new(
            format!("t{k}"),
            (lx, ly),
            (FONT, 15)
                .into_font()
                .color(&SNAPSHOT_INKS[k])
                .pos(Pos::new(HPos::Center, VPos::Center)),
        )))?;
    }
    if let (Some(a), Some(b)) = (path.first(), path.last()) {
        ch.draw_series([
            Circle::new(*a, 5, TRAJECTORY_INK.stroke_width(2)),
            Circle::new(*b, 4, TRAJECTORY_INK.filled()),
        ])?;
    }
    let mut entries = vec![
        (
            Glyph::Line(TRAJECTORY_INK, 1),
            "centre's trajectory".to_string(),
        ),
        (Glyph::Ring(TRAJECTORY_INK), "start".to_string()),
        (Glyph::Dot(TRAJECTORY_INK), "end".to_string()),
    ];
    for (k, sh) in snaps.iter().enumerate() {
        entries.push((
            Glyph::Line(SNAPSHOT_INKS[k], 2),
            format!("t{k} = {:.1}", sh.t),
        ));
    }
    entries.push((Glyph::Dot(MARKER_INK), "node 0 (material marker)".into()));
    entries.push((Glyph::Line(EDGE_INK, 2), "cell edge (separatrix)".into()));
    entries.push((Glyph::Cross(EDGE_INK), "vortex centre".into()));
    entries.push((Glyph::Line(STREAM_INK, 1), "streamlines".into()));
    legend(&side, (4, 8), &entries)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_keeps_inside_runs_and_dashes_touch_only_their_ink() {
        let pts = [
            (0.0, 0.0),
            (1.0, 1.0),
            (5.0, 5.0),
            (1.5, 1.0),
            (1.0, 0.5),
            (0.5, 0.5),
        ];
        let segs = clip_to_box(&pts, ((0.0, 0.0), (2.0, 2.0)));
        assert_eq!(segs.len(), 2);
        assert_eq!(segs[0].len(), 2);
        assert_eq!(segs[1].len(), 3);
        let svg = format!(
            "<polyline stroke=\"{}\"/>\n<polyline stroke=\"{}\"/>",
            hex(RUN_INKS[0]),
            hex(dash_ink(RUN_INKS[0]))
        );
        let out = apply_dashes(svg, &[dash_ink(RUN_INKS[0])]);
        assert_eq!(out.matches("stroke-dasharray").count(), 1);
        for ink in RUN_INKS.iter().chain(SNAPSHOT_INKS.iter()) {
            assert_eq!(ink.2 % 2, 0, "solid inks keep the dash bit clear");
        }
        assert_eq!(num(17.0), "17");
        assert_eq!(num(40.5), "40.5");
        assert_eq!(num(2.16), "2.16");
    }
}
