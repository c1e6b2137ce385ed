//! The drawing of `vesphase figure`: Fig. 1 ([`fields`], then the two Taylor–Green vesicles:
//! trajectory and five snapshots, [`fig1`]), Fig. 2 (Taylor–Couette trajectories and angles),
//! Fig. 3 (dispersion and angles over a background banded by the flow-line curvature at the
//! vesicle's centre), Fig. 5 (shear snapshots with a material marker) and the robustness runs'
//! d(t) ([`series`]). Every function takes stored run data and returns an SVG document;
//! nothing here reads files or simulates.
//!
//! Conventions follow the phase diagram (`vesphase_sweep::plot`): `plotters`' in-memory SVG
//! backend, the font-less text layout, one ink per run. Dashed curves are drawn in a "dash ink"
//! (the run's ink with the lowest blue bit flipped, indistinguishable on screen) and given
//! `stroke-dasharray` after rendering, so a dashed curve stays one `<polyline>`: every curve of
//! a run is exactly one polyline of its ink (legend glyphs are two-point polylines), which the
//! tests count.

pub mod fields;
pub mod fig1;
pub mod series;

use crate::paper::data::Shape;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use vesphase_sweep::plot::svg::{Area, DErr, DResult, FONT, hex};
pub(crate) use vesphase_sweep::plot::svg::{Chart, line, padded_range};

/// A box ((x0, y0), (x1, y1)) in data coordinates.
type Bbox = ((f64, f64), (f64, f64));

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

pub(crate) const GRID_INK: RGBColor = RGBColor(0x90, 0x90, 0x90);

pub(crate) const STREAM_INK: RGBColor = RGBColor(0xB4, 0xB4, 0xB4);

pub(crate) const EDGE_INK: RGBColor = RGBColor(0x00, 0x00, 0x00);

pub(crate) const MARKER_INK: RGBColor = RGBColor(0x10, 0x10, 0x10);

/// The ink a dashed curve of `ink` is drawn with (see the module docs).
pub fn dash_ink(ink: RGBColor) -> RGBColor {
    RGBColor(ink.0, ink.1, ink.2 ^ 1)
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

#[cfg(test)]
mod tests {
    use super::*;
    use vesphase_sweep::plot::svg::{clip_to_box, num};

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
