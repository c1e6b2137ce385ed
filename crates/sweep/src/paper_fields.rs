//! The Taylor–Green field maps of the paper's Fig. 1a and 1b, in closed form: the stream
//! function ψ (whose contours are the streamlines), the flow speed |v∞|/(γ̇ℓ/π) and the
//! flow-line curvature κ_f = (v × (v·∇)v)/|v|³; the colour maps they are drawn with
//! (viridis for the speed; yellow-green-blue for the curvature, as the paper's "yellow is zero
//! curvature and blue is the maximum"); and the drawing of those two panels and their colour
//! bars. The flow is v∞ = U (sin kx cos ky, −cos kx sin ky) with k = π/ℓ and U = γ̇ℓ/π
//! (`crates/solver/src/flows.rs`); everything here is in units of R and of that U.

use crate::paper_plot::{Area, DErr, DResult, FONT, clip_to_box};
use plotters::prelude::*;
use std::f64::consts::PI;

/// ψ/(Uℓ/π) = sin(πx/ℓ) sin(πy/ℓ): v = (∂ψ/∂y, −∂ψ/∂x) with ψ = (U/k) sin kx sin ky.
pub fn stream_function(l: f64, x: f64, y: f64) -> f64 {
    let k = PI / l;
    (k * x).sin() * (k * y).sin()
}

/// |v∞|/U with U = γ̇ℓ/π: 1 at the middle of each cell edge, 0 at centres and corners.
pub fn speed_ratio(l: f64, x: f64, y: f64) -> f64 {
    let k = PI / l;
    let (sx, cx, sy, cy) = ((k * x).sin(), (k * x).cos(), (k * y).sin(), (k * y).cos());
    (sx * sx * cy * cy + cx * cx * sy * sy).sqrt()
}

/// Signed flow-line curvature κ_f (1/R) of the Taylor–Green flow, in closed form: with
/// v = U(s_x c_y, −c_x s_y), (v·∇)v = γ̇U (s_x c_x, s_y c_y), so
/// κ_f = k s_x s_y (c_x² + c_y²) / (s_x² c_y² + c_x² s_y²)^{3/2}, independent of γ̇ (a
/// streamline's shape does not depend on the flow's strength). Positive in cells whose vortex
/// turns anticlockwise (cell (0, 0)); `None` where v = 0 to rounding (vortex centres and corners), where it
/// is undefined — near a centre it grows like 1/r.
pub fn flow_line_curvature(l: f64, x: f64, y: f64) -> Option<f64> {
    let k = PI / l;
    let (sx, cx, sy, cy) = ((k * x).sin(), (k * x).cos(), (k * y).sin(), (k * y).cos());
    let q = sx * sx * cy * cy + cx * cx * sy * sy;
    // |v|/U below 1e-12: a centre or corner up to rounding (cos(π/2) is 6e-17, not 0).
    if q <= 1e-24 {
        return None;
    }
    Some(k * sx * sy * (cx * cx + cy * cy) / (q * q.sqrt()))
}

/// The closed streamline |ψ|/ψ_max = `level` (0 < level < 1) of cell (i, j), as a closed
/// polyline of `n` points. Along each ray from the vortex centre |ψ| = cos(kr cos φ)·cos(kr
/// sin φ) falls monotonically from 1 to 0 at the cell edge (both factors are positive and
/// decreasing there), so bisection on the ray finds the one crossing.
pub fn streamline(l: f64, cell: (i64, i64), level: f64, n: usize) -> Vec<(f64, f64)> {
    let (x0, y0) = ((cell.0 as f64 + 0.5) * l, (cell.1 as f64 + 0.5) * l);
    let mut pts: Vec<(f64, f64)> = (0..n)
        .map(|m| {
            let phi = 2.0 * PI * m as f64 / n as f64;
            let (c, s) = (phi.cos(), phi.sin());
            let r_edge = 0.5 * l / c.abs().max(s.abs());
            let (mut lo, mut hi) = (0.0, r_edge);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if stream_function(l, x0 + mid * c, y0 + mid * s).abs() > level {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let r = 0.5 * (lo + hi);
            (x0 + r * c, y0 + r * s)
        })
        .collect();
    if let Some(&p) = pts.first() {
        pts.push(p);
    }
    pts
}

/// A colour map: piecewise-linear between equally spaced anchors.
#[derive(Clone, Copy)]
pub struct ColourMap(&'static [(u8, u8, u8)]);

impl ColourMap {
    /// The colour at t ∈ [0, 1] (clamped).
    pub fn at(&self, t: f64) -> RGBColor {
        let a = self.0;
        let t = if t.is_finite() {
            t.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let s = t * (a.len() - 1) as f64;
        let i = (s.floor() as usize).min(a.len() - 2);
        let f = s - i as f64;
        let mix = |p: u8, q: u8| (p as f64 + f * (q as f64 - p as f64)).round() as u8;
        let (p, q) = (a[i], a[i + 1]);
        RGBColor(mix(p.0, q.0), mix(p.1, q.1), mix(p.2, q.2))
    }
}

/// Viridis (matplotlib's), for the flow speed.
pub const VIRIDIS: ColourMap = ColourMap(&[
    (0x44, 0x01, 0x54),
    (0x47, 0x2d, 0x7b),
    (0x3b, 0x52, 0x8b),
    (0x2c, 0x72, 0x8e),
    (0x21, 0x91, 0x8c),
    (0x28, 0xae, 0x80),
    (0x5e, 0xc9, 0x62),
    (0xad, 0xdc, 0x30),
    (0xfd, 0xe7, 0x25),
]);

/// ColorBrewer YlGnBu: yellow at zero curvature, dark blue at the largest (the paper's Fig. 1b
/// and Fig. 3 backgrounds).
pub const YLGNBU: ColourMap = ColourMap(&[
    (0xff, 0xff, 0xd9),
    (0xed, 0xf8, 0xb1),
    (0xc7, 0xe9, 0xb4),
    (0x7f, 0xcd, 0xbb),
    (0x41, 0xb6, 0xc4),
    (0x1d, 0x91, 0xc0),
    (0x22, 0x5e, 0xa8),
    (0x25, 0x34, 0x94),
    (0x08, 0x1d, 0x58),
]);

/// Colour levels of the field maps and bands: few enough that equal neighbours merge into one
/// rectangle (the SVG stays small), many enough that the steps do not show.
pub const LEVELS: usize = 40;

/// Range of the |κ_f| colour scale (1/R), logarithmic: κ_f runs from 0 on the separatrices to
/// ∞ at a vortex centre (like 1/r) and at the corners, so a linear scale shows either the
/// centre or the rest. Below [`KAPPA_LO`] (flow lines straighter than a circle of radius
/// 100 R) is yellow; above [`KAPPA_HI`] (tighter than a circle of radius R, the vesicle's own
/// size — within about R of a centre) the scale is clipped (Fig. 1b, Fig. 3 bands).
pub const KAPPA_LO: f64 = 0.01;
/// Upper end of the |κ_f| scale (1/R); see [`KAPPA_LO`].
pub const KAPPA_HI: f64 = 1.0;

/// |κ_f| on the colour scale, in [0, 1].
pub fn curvature_scaled(kappa: f64) -> f64 {
    let k = kappa.abs();
    if k.is_nan() || k <= KAPPA_LO {
        return 0.0;
    }
    ((k / KAPPA_LO).log10() / (KAPPA_HI / KAPPA_LO).log10()).min(1.0)
}

/// The label of the curvature colour scale.
pub fn curvature_label(what: &str) -> String {
    format!(
        "{what} (1/R), log scale, clipped to [{}, {}]",
        KAPPA_LO, KAPPA_HI
    )
}

/// The quantised colour level (0 … LEVELS − 1) of t ∈ [0, 1].
pub fn level_of(t: f64) -> usize {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((t * LEVELS as f64) as usize).min(LEVELS - 1)
}

/// The colour drawn for level `i`: the map at the level's middle.
pub fn level_colour(map: ColourMap, i: usize) -> RGBColor {
    map.at((i as f64 + 0.5) / LEVELS as f64)
}

/// Which quantity a field map shows.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Field {
    /// |v∞|/(γ̇ℓ/π), viridis, 0 … 1.
    Speed,
    /// |κ_f| (1/R), YlGnBu, logarithmic from [`KAPPA_LO`] to [`KAPPA_HI`].
    Curvature,
}

impl Field {
    fn map(self) -> ColourMap {
        match self {
            Field::Speed => VIRIDIS,
            Field::Curvature => YLGNBU,
        }
    }
    /// The value at (x, y) scaled to [0, 1] of the colour scale.
    fn scaled(self, l: f64, x: f64, y: f64) -> f64 {
        match self {
            Field::Speed => speed_ratio(l, x, y),
            // Undefined only at isolated points (centres, corners): show them saturated.
            Field::Curvature => flow_line_curvature(l, x, y)
                .map(curvature_scaled)
                .unwrap_or(1.0),
        }
    }
    /// Colour-bar label.
    pub fn label(self) -> String {
        match self {
            Field::Speed => "flow speed |v∞| / (γ̇ℓ/π)".into(),
            Field::Curvature => curvature_label("|κ_f|"),
        }
    }
    /// Its colour bar's axis.
    fn bar(self) -> BarScale {
        match self {
            Field::Speed => BarScale::Linear(1.0),
            Field::Curvature => BarScale::Log(KAPPA_LO, KAPPA_HI),
        }
    }
}

/// Pixels per side of a field map's raster.
const RASTER: usize = 180;

/// A field map rendered as an RGB raster, to be put in place of its placeholder rectangle
/// (see [`embed_rasters`]): an SVG of one rectangle per grid cell would be megabytes.
pub struct Raster {
    /// The placeholder's fill, unique in the figure.
    pub placeholder: RGBColor,
    /// The PNG file, base64-encoded.
    pub png_base64: String,
}

/// Placeholder fills of the field maps (used by nothing else).
pub const PLACEHOLDERS: [RGBColor; 2] = [RGBColor(0x01, 0x02, 0x03), RGBColor(0x01, 0x02, 0x05)];

/// The field over [0, span]² as a `RASTER`² PNG, row 0 at the top (largest y).
fn field_png(l: f64, span: f64, field: Field) -> Vec<u8> {
    let map = field.map();
    let mut rgb = Vec::with_capacity(RASTER * RASTER * 3);
    for row in 0..RASTER {
        let y = span * (1.0 - (row as f64 + 0.5) / RASTER as f64);
        for col in 0..RASTER {
            let x = span * (col as f64 + 0.5) / RASTER as f64;
            let c = map.at(field.scaled(l, x, y));
            rgb.extend_from_slice(&[c.0, c.1, c.2]);
        }
    }
    png_rgb(RASTER, RASTER, &rgb)
}

/// A PNG (8-bit RGB, no filtering) with the image data in stored (uncompressed) deflate
/// blocks: no compression library needed, and a 180² map is under 100 kB.
pub fn png_rgb(width: usize, height: usize, rgb: &[u8]) -> Vec<u8> {
    fn crc32(bytes: &[u8]) -> u32 {
        let mut c = 0xFFFF_FFFFu32;
        for &b in bytes {
            c ^= b as u32;
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
        }
        !c
    }
    fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend_from_slice(data);
        out.extend_from_slice(&body);
        out.extend_from_slice(&crc32(&body).to_be_bytes());
    }
    // Scanlines, each led by filter type 0.
    let mut raw = Vec::with_capacity(height * (1 + 3 * width));
    for r in 0..height {
        raw.push(0);
        raw.extend_from_slice(&rgb[r * 3 * width..(r + 1) * 3 * width]);
    }
    let mut z = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = raw.chunks(65_535).collect();
    for (i, b) in blocks.iter().enumerate() {
        z.push(u8::from(i + 1 == blocks.len()));
        z.extend_from_slice(&(b.len() as u16).to_le_bytes());
        z.extend_from_slice(&(!(b.len() as u16)).to_le_bytes());
        z.extend_from_slice(b);
    }
    let (mut a, mut b) = (1u32, 0u32);
    for &x in &raw {
        a = (a + x as u32) % 65_521;
        b = (b + a) % 65_521;
    }
    z.extend_from_slice(&((b << 16) | a).to_be_bytes());
    let mut out = vec![0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A];
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&(width as u32).to_be_bytes());
    ihdr.extend_from_slice(&(height as u32).to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(&mut out, b"IDAT", &z);
    chunk(&mut out, b"IEND", &[]);
    out
}

/// Standard base64 with padding.
pub fn base64(bytes: &[u8]) -> String {
    const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                s.push(T[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

/// Replaces each raster's placeholder `<rect>` with an `<image>` of the same box.
pub fn embed_rasters(svg: String, rasters: &[Raster]) -> String {
    let mut out = String::with_capacity(svg.len());
    for line in svg.split_inclusive('\n') {
        let hit = rasters.iter().find(|r| {
            line.starts_with("<rect ")
                && line.contains(&format!(
                    "fill=\"{}\"",
                    crate::paper_plot::hex(r.placeholder)
                ))
        });
        match hit {
            Some(r) => {
                let attr = |name: &str| {
                    let key = format!(" {name}=\"");
                    line.find(&key).and_then(|i| {
                        let rest = &line[i + key.len()..];
                        rest.find('"').map(|j| rest[..j].to_string())
                    })
                };
                let (x, y, w, h) = (attr("x"), attr("y"), attr("width"), attr("height"));
                out.push_str(&format!(
                    "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\" href=\"data:image/png;base64,{}\"/>\n",
                    x.unwrap_or_default(),
                    y.unwrap_or_default(),
                    w.unwrap_or_default(),
                    h.unwrap_or_default(),
                    r.png_base64
                ));
            }
            None => out.push_str(line),
        }
    }
    out
}

/// Fig. 1a or 1b on `area`: the field over the 2 × 2 block of cells [0, 2ℓ]² (a hyperbolic
/// stagnation point in its middle, four vortices around it) as a raster behind `placeholder`,
/// the streamlines |ψ| = 0.1 … 0.9 of ψ_max, the separatrices (cell edges), arrows for the
/// sense of rotation, and a colour bar on the right. Returns the raster to embed.
pub fn draw_field_panel(
    area: &Area,
    l: f64,
    field: Field,
    title: &str,
    placeholder: RGBColor,
) -> Result<Raster, DErr> {
    let body = area.titled(title, (FONT, 19).into_font())?;
    let (w, h) = body.dim_in_pixel();
    // Square plot: left labels 62, bottom 48, colour bar strip on the right.
    let side = (w as i32 - 62 - 130).min(h as i32 - 48 - 8).max(50) as u32;
    let (plot_area, bar_area) = body.split_horizontally(62 + side + 10);
    let plot_area = plot_area.margin(0, h.saturating_sub(side + 48 + 4), 0, 10);
    let span = 2.0 * l;
    let mut chart = ChartBuilder::on(&plot_area)
        .x_label_area_size(48)
        .y_label_area_size(62)
        .build_cartesian_2d(0.0..span, 0.0..span)?;
    chart.draw_series(std::iter::once(Rectangle::new(
        [(0.0, 0.0), (span, span)],
        placeholder.filled(),
    )))?;
    let raster = Raster {
        placeholder,
        png_base64: base64(&field_png(l, span, field)),
    };
    let map = field.map();
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x (R)")
        .y_desc("y (R)")
        .label_style((FONT, 14).into_font())
        .axis_desc_style((FONT, 16).into_font())
        .draw()?;
    let line_ink = match field {
        Field::Speed => RGBColor(0xff, 0xff, 0xff).mix(0.75),
        Field::Curvature => RGBColor(0x30, 0x30, 0x30).mix(0.45),
    };
    let rect = ((0.0, 0.0), (span, span));
    for i in 0..2 {
        for j in 0..2 {
            for m in 1..=9 {
                let pts = streamline(l, (i, j), m as f64 / 10.0, 160);
                for seg in clip_to_box(&pts, rect) {
                    chart.draw_series(std::iter::once(PathElement::new(seg, line_ink)))?;
                }
            }
            // Sense of rotation: an arrowhead on the |ψ| = 0.5 streamline, right of the centre.
            let (xc, yc) = ((i as f64 + 0.5) * l, (j as f64 + 0.5) * l);
            let p = streamline(l, (i, j), 0.5, 4)[0];
            let k = PI / l;
            let (vx, vy) = (
                (k * p.0).sin() * (k * p.1).cos(),
                -(k * p.0).cos() * (k * p.1).sin(),
            );
            let n = vx.hypot(vy);
            let (ux, uy) = (vx / n, vy / n);
            let s = 0.045 * span;
            let tip = (p.0 + ux * s, p.1 + uy * s);
            let back = (p.0 - ux * s * 0.2, p.1 - uy * s * 0.2);
            let arrow = vec![
                tip,
                (back.0 - uy * s * 0.55, back.1 + ux * s * 0.55),
                (back.0 + uy * s * 0.55, back.1 - ux * s * 0.55),
            ];
            let arrow_ink = match field {
                Field::Speed => WHITE,
                Field::Curvature => BLACK,
            };
            chart.draw_series(std::iter::once(Polygon::new(arrow, arrow_ink.filled())))?;
            chart.draw_series(std::iter::once(Cross::new((xc, yc), 4, arrow_ink)))?;
        }
    }
    // Separatrices: the cell edges, where ψ = 0.
    let sep = BLACK.stroke_width(2);
    for v in [0.0, l, span] {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(v, 0.0), (v, span)],
            sep,
        )))?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, v), (span, v)],
            sep,
        )))?;
    }
    let bar = bar_area.margin(10, h.saturating_sub(side + 48 + 4) + 48, 0, 0);
    draw_colour_bar(&bar, map, field.bar(), &field.label())?;
    Ok(raster)
}

/// The axis of a colour bar.
#[derive(Clone, Copy, Debug)]
pub enum BarScale {
    /// 0 … top.
    Linear(f64),
    /// lo … hi, logarithmic.
    Log(f64, f64),
}

/// A vertical colour bar (levels of `map` bottom to top) with its tick labels on the right
/// and `label` rotated beside them.
pub fn draw_colour_bar(area: &Area, map: ColourMap, scale: BarScale, label: &str) -> DResult {
    let strip = area.margin(0, 0, 0, area.dim_in_pixel().0.saturating_sub(80));
    let levels = |lo: f64, hi: f64, log: bool| -> Vec<Rectangle<(f64, f64)>> {
        (0..LEVELS)
            .map(|i| {
                let f = |j: usize| {
                    let u = j as f64 / LEVELS as f64;
                    if log {
                        lo * (hi / lo).powf(u)
                    } else {
                        lo + (hi - lo) * u
                    }
                };
                Rectangle::new(
                    [(0.0, f(i)), (1.0, f(i + 1))],
                    level_colour(map, i).filled(),
                )
            })
            .collect()
    };
    match scale {
        BarScale::Linear(top) => {
            let mut chart = ChartBuilder::on(&strip)
                .right_y_label_area_size(48)
                .build_cartesian_2d(0.0..1.0, 0.0..top)?;
            chart.draw_series(levels(0.0, top, false))?;
            chart
                .configure_mesh()
                .disable_mesh()
                .disable_x_axis()
                .y_labels(6)
                .label_style((FONT, 13).into_font())
                .draw()?;
        }
        BarScale::Log(lo, hi) => {
            let chart = ChartBuilder::on(&strip)
                .right_y_label_area_size(48)
                .build_cartesian_2d(0.0..1.0, (lo..hi).log_scale())?;
            let plot = chart.plotting_area();
            plot.draw(&EmptyElement::at((0.0, lo)))?;
            for r in levels(lo, hi, true) {
                plot.draw(&r)?;
            }
            // Ticks at 1, 3 × 10^k: plotters' log axis labels decades only, too few here.
            let mut ticks = Vec::new();
            let mut d = 10f64.powf(lo.log10().floor());
            while d <= hi * (1.0 + 1e-9) {
                for m in [1.0, 3.0] {
                    let v = m * d;
                    if v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9) {
                        ticks.push(v);
                    }
                }
                d *= 10.0;
            }
            let (ox, oy) = strip.get_base_pixel();
            for v in ticks {
                let (x, y) = plot.map_coordinate(&(1.0, v));
                let (x, y) = (x - ox, y - oy);
                strip.draw(&PathElement::new(vec![(x, y), (x + 5, y)], BLACK))?;
                strip.draw(&Text::new(
                    crate::paper_plot::num(v),
                    (x + 8, y),
                    (FONT, 13).into_font().color(&BLACK).pos(
                        plotters::style::text_anchor::Pos::new(
                            plotters::style::text_anchor::HPos::Left,
                            plotters::style::text_anchor::VPos::Center,
                        ),
                    ),
                ))?;
            }
        }
    }
    // The label runs up the right of the tick labels, rotated.
    let (_, h) = strip.dim_in_pixel();
    area.draw(&Text::new(
        label.to_string(),
        (84, h as i32 / 2),
        (FONT, 14)
            .into_font()
            .transform(FontTransform::Rotate90)
            .color(&BLACK)
            .pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Center,
                plotters::style::text_anchor::VPos::Top,
            )),
    ))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use vesphase_solver::{Flow, FlowSpec};

    const L: f64 = 18.0;

    fn tg(rate: f64) -> Flow {
        Flow::new(&FlowSpec::TaylorGreen { vortex_size: L }, rate, (2.16, 9.0))
    }

    fn probe_points() -> Vec<(f64, f64)> {
        let mut v = Vec::new();
        for i in 0..13 {
            for j in 0..11 {
                // Off the lattice of centres and corners, across 2 × 2 cells.
                v.push((0.37 + i as f64 * 2.81, 0.53 + j as f64 * 3.29));
            }
        }
        v
    }

    #[test]
    fn stream_function_generates_the_solvers_velocity() {
        let (rate, h) = (17.0, 1e-6);
        let f = tg(rate);
        let scale = rate * L / PI * L / PI; // ψ = (U/k) ψ̂ with U = γ̇ℓ/π, 1/k = ℓ/π
        for (x, y) in probe_points() {
            let dpsi_dy =
                scale * (stream_function(L, x, y + h) - stream_function(L, x, y - h)) / (2.0 * h);
            let dpsi_dx =
                scale * (stream_function(L, x + h, y) - stream_function(L, x - h, y)) / (2.0 * h);
            let (vx, vy) = f.velocity(x, y);
            assert!((dpsi_dy - vx).abs() < 1e-6 * rate, "vx at ({x}, {y})");
            assert!((-dpsi_dx - vy).abs() < 1e-6 * rate, "vy at ({x}, {y})");
            let speed = vx.hypot(vy) / (rate * L / PI);
            assert!((speed - speed_ratio(L, x, y)).abs() < 1e-12);
        }
        // Extremes: 1 at an edge's middle, 0 at a centre.
        assert!((speed_ratio(L, 0.0, 9.0) - 1.0).abs() < 1e-12);
        assert!(speed_ratio(L, 9.0, 9.0) < 1e-12);
    }

    #[test]
    fn closed_form_curvature_matches_the_solvers_flow_line_curvature() {
        for rate in [0.5, 17.0, 40.5] {
            let f = tg(rate);
            for (x, y) in probe_points() {
                let want = f.flow_line_curvature(x, y).unwrap();
                let got = flow_line_curvature(L, x, y).unwrap();
                assert!(
                    (got - want).abs() <= 1e-10 * (1.0 + want.abs()),
                    "({x}, {y}): {got} vs {want}"
                );
            }
        }
        // Straight separatrices, 1/r near a centre, undefined at the centre itself.
        assert!(flow_line_curvature(L, 0.0, 5.0).unwrap().abs() < 1e-12);
        let r = 0.01;
        let k = flow_line_curvature(L, 9.0 + r, 9.0).unwrap();
        assert!((k * r - 1.0).abs() < 1e-3, "{k}");
        assert_eq!(flow_line_curvature(L, 9.0, 9.0), None);
        // Neighbouring cells turn the other way.
        assert!(flow_line_curvature(L, 20.0, 5.0).unwrap() < 0.0);
    }

    #[test]
    fn streamlines_lie_on_their_level_and_close() {
        for cell in [(0, 0), (1, 0), (1, 1)] {
            for level in [0.1, 0.5, 0.9] {
                let pts = streamline(L, cell, level, 64);
                assert_eq!(pts.len(), 65);
                assert_eq!(pts[0], pts[64]);
                for &(x, y) in &pts {
                    assert!((stream_function(L, x, y).abs() - level).abs() < 1e-9);
                    assert!(x >= cell.0 as f64 * L && x <= (cell.0 + 1) as f64 * L);
                }
            }
        }
    }

    #[test]
    fn png_and_base64_are_well_formed() {
        assert_eq!(base64(b"Man"), "TWFu");
        assert_eq!(base64(b"Ma"), "TWE=");
        assert_eq!(base64(b"M"), "TQ==");
        let png = png_rgb(2, 1, &[255, 0, 0, 0, 0, 255]);
        assert_eq!(&png[..8], &[0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A]);
        // IHDR's CRC is the one every 2×1 8-bit RGB PNG carries.
        assert_eq!(&png[12..16], b"IHDR");
        assert_eq!(&png[29..33], &[0x7B, 0x40, 0xE8, 0xDD]);
        assert!(png.ends_with(&[0x49, 0x45, 0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82]));
        let svg = format!(
            "<svg>\n<rect x=\"3\" y=\"4\" width=\"5\" height=\"6\" opacity=\"1\" fill=\"{}\" stroke=\"none\"/>\n</svg>\n",
            crate::paper_plot::hex(PLACEHOLDERS[0])
        );
        let out = embed_rasters(
            svg,
            &[Raster {
                placeholder: PLACEHOLDERS[0],
                png_base64: "QQ==".into(),
            }],
        );
        assert!(
            out.contains("<image x=\"3\" y=\"4\" width=\"5\" height=\"6\""),
            "{out}"
        );
        assert!(!out.contains("<rect"));
    }

    #[test]
    fn colour_maps_hit_their_ends_and_levels_stay_in_range() {
        assert_eq!(YLGNBU.at(0.0), RGBColor(0xff, 0xff, 0xd9));
        assert_eq!(YLGNBU.at(1.0), RGBColor(0x08, 0x1d, 0x58));
        assert_eq!(VIRIDIS.at(2.0), VIRIDIS.at(1.0));
        assert_eq!(level_of(-1.0), 0);
        assert_eq!(level_of(1.0), LEVELS - 1);
        assert_eq!(level_of(f64::NAN), 0);
    }
}
