//! Fig. 1a and 1b: the Taylor–Green field maps (speed in viridis, flow-line curvature in
//! yellow-green-blue, as the paper's "yellow is zero curvature and blue is the maximum"), drawn
//! as embedded rasters under the streamlines, with their colour bars.

use plotters::prelude::*;
use std::f64::consts::PI;
use vesphase_sweep::plot::svg::colour::{BarScale, ColourMap, VIRIDIS, YLGNBU, draw_colour_bar};
use vesphase_sweep::plot::svg::raster::{Raster, base64, png_rgb};
use vesphase_sweep::plot::svg::{Area, Chart, DErr, DResult, FONT, clip_to_box};
use vesphase_sweep::plot::taylor_green::{
    KAPPA_HI, KAPPA_LO, curvature_scaled, flow_line_curvature, speed_ratio, streamline,
};

/// The label of the curvature colour scale.
pub fn curvature_label(what: &str) -> String {
    format!(
        "{what} (1/R), log scale, clipped to [{}, {}]",
        KAPPA_LO, KAPPA_HI
    )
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
    // The raster goes where this placeholder is drawn (`embed_rasters`).
    chart.draw_series(std::iter::once(Rectangle::new(
        [(0.0, 0.0), (span, span)],
        placeholder.filled(),
    )))?;
    let raster = Raster {
        placeholder,
        png_base64: base64(&field_png(l, span, field)),
    };
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x (R)")
        .y_desc("y (R)")
        .label_style((FONT, 14).into_font())
        .axis_desc_style((FONT, 16).into_font())
        .draw()?;
    for i in 0..2 {
        for j in 0..2 {
            draw_cell_streamlines(&mut chart, l, (i, j), field)?;
        }
    }
    draw_separatrices(&mut chart, l)?;
    let bar = bar_area.margin(10, h.saturating_sub(side + 48 + 4) + 48, 0, 0);
    draw_colour_bar(&bar, field.map(), field.bar(), &field.label())?;
    Ok(raster)
}

/// The streamlines |ψ| = 0.1 … 0.9 of cell (i, j), clipped to the block, in an ink that reads
/// on the field's colours; then the sense of rotation: an arrowhead on the |ψ| = 0.5
/// streamline, right of the centre, and a cross on the centre.
fn draw_cell_streamlines(chart: &mut Chart, l: f64, (i, j): (i64, i64), field: Field) -> DResult {
    let span = 2.0 * l;
    let line_ink = match field {
        Field::Speed => RGBColor(0xff, 0xff, 0xff).mix(0.75),
        Field::Curvature => RGBColor(0x30, 0x30, 0x30).mix(0.45),
    };
    let rect = ((0.0, 0.0), (span, span));
    for m in 1..=9 {
        let pts = streamline(l, (i, j), m as f64 / 10.0, 160);
        for seg in clip_to_box(&pts, rect) {
            chart.draw_series(std::iter::once(PathElement::new(seg, line_ink)))?;
        }
    }
    let arrow_ink = match field {
        Field::Speed => WHITE,
        Field::Curvature => BLACK,
    };
    let p = streamline(l, (i, j), 0.5, 4)[0];
    chart.draw_series(std::iter::once(Polygon::new(
        rotation_arrow(l, p),
        arrow_ink.filled(),
    )))?;
    let (xc, yc) = ((i as f64 + 0.5) * l, (j as f64 + 0.5) * l);
    chart.draw_series(std::iter::once(Cross::new((xc, yc), 4, arrow_ink)))?;
    Ok(())
}

/// An arrowhead at `p` pointing along the flow there (v ∝ (sin kx cos ky, −cos kx sin ky),
/// k = π/ℓ), sized to the block of side 2ℓ.
fn rotation_arrow(l: f64, p: (f64, f64)) -> Vec<(f64, f64)> {
    let k = PI / l;
    let (vx, vy) = (
        (k * p.0).sin() * (k * p.1).cos(),
        -(k * p.0).cos() * (k * p.1).sin(),
    );
    let n = vx.hypot(vy);
    let (ux, uy) = (vx / n, vy / n);
    let s = 0.045 * (2.0 * l);
    let tip = (p.0 + ux * s, p.1 + uy * s);
    let back = (p.0 - ux * s * 0.2, p.1 - uy * s * 0.2);
    vec![
        tip,
        (back.0 - uy * s * 0.55, back.1 + ux * s * 0.55),
        (back.0 + uy * s * 0.55, back.1 - ux * s * 0.55),
    ]
}

/// The separatrices: the cell edges x, y = 0, ℓ, 2ℓ, where ψ = 0.
fn draw_separatrices(chart: &mut Chart, l: f64) -> DResult {
    let span = 2.0 * l;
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
    Ok(())
}
