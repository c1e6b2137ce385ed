//! Colour maps (piecewise linear between anchors), their quantised levels, and a vertical
//! colour bar with a linear or logarithmic axis.

use super::{Area, DResult, FONT, num};
use plotters::prelude::*;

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

/// Five distinct inks for categories (Okabe & Ito's palette: colour-blind safe).
pub const OKABE_ITO: [RGBColor; 5] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
];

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

/// The axis of a colour bar.
#[derive(Clone, Copy, Debug)]
pub enum BarScale {
    /// 0 … top.
    Linear(f64),
    /// lo … hi, logarithmic.
    Log(f64, f64),
}

/// A vertical colour bar (levels of `map` bottom to top) with its tick labels on the right
/// and `label` rotated beside them: the bar and its ticks in an 80 px strip at the left of
/// `area`, the label right of the strip.
pub fn draw_colour_bar(area: &Area, map: ColourMap, scale: BarScale, label: &str) -> DResult {
    let strip = area.margin(0, 0, 0, area.dim_in_pixel().0.saturating_sub(80));
    match scale {
        BarScale::Linear(top) => draw_linear_bar(&strip, map, top)?,
        BarScale::Log(lo, hi) => draw_log_bar(&strip, map, lo, hi)?,
    }
    draw_bar_label(area, &strip, label)
}

/// The [`LEVELS`] rectangles of `map` from `lo` (level 0) to `hi`, one unit wide, their
/// edges evenly spaced on a linear axis or, with `log`, a logarithmic one.
fn level_rects(map: ColourMap, lo: f64, hi: f64, log: bool) -> Vec<Rectangle<(f64, f64)>> {
    let edge = |j: usize| {
        let u = j as f64 / LEVELS as f64;
        if log {
            lo * (hi / lo).powf(u)
        } else {
            lo + (hi - lo) * u
        }
    };
    (0..LEVELS)
        .map(|i| {
            Rectangle::new(
                [(0.0, edge(i)), (1.0, edge(i + 1))],
                level_colour(map, i).filled(),
            )
        })
        .collect()
}

/// A bar on 0 … `top`: the levels, then plotters' own six labelled ticks on the right.
fn draw_linear_bar(strip: &Area, map: ColourMap, top: f64) -> DResult {
    let mut chart = ChartBuilder::on(strip)
        .right_y_label_area_size(48)
        .build_cartesian_2d(0.0..1.0, 0.0..top)?;
    chart.draw_series(level_rects(map, 0.0, top, false))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(6)
        .label_style((FONT, 13).into_font())
        .draw()?;
    Ok(())
}

/// A bar on `lo` … `hi`, logarithmic: the levels, then ticks at [`one_three_ticks`] drawn by
/// hand, since plotters' log axis labels decades only (too few on a bar of two decades).
fn draw_log_bar(strip: &Area, map: ColourMap, lo: f64, hi: f64) -> DResult {
    let chart = ChartBuilder::on(strip)
        .right_y_label_area_size(48)
        .build_cartesian_2d(0.0..1.0, (lo..hi).log_scale())?;
    let plot = chart.plotting_area();
    plot.draw(&EmptyElement::at((0.0, lo)))?;
    for r in level_rects(map, lo, hi, true) {
        plot.draw(&r)?;
    }
    let (ox, oy) = strip.get_base_pixel();
    for v in one_three_ticks(lo, hi) {
        let (x, y) = plot.map_coordinate(&(1.0, v));
        let (x, y) = (x - ox, y - oy);
        strip.draw(&PathElement::new(vec![(x, y), (x + 5, y)], BLACK))?;
        strip.draw(&Text::new(
            num(v),
            (x + 8, y),
            (FONT, 13)
                .into_font()
                .color(&BLACK)
                .pos(plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Left,
                    plotters::style::text_anchor::VPos::Center,
                )),
        ))?;
    }
    Ok(())
}

/// The values 1 × 10^k and 3 × 10^k within [`lo`, `hi`] (a relative 10⁻⁹ of slack at both
/// ends), ascending.
fn one_three_ticks(lo: f64, hi: f64) -> Vec<f64> {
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
    ticks
}

/// The bar's label, rotated to run up the right of the tick labels, centred on the strip's
/// height.
fn draw_bar_label(area: &Area, strip: &Area, label: &str) -> DResult {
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
