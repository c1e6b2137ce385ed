//! The signed drift rate as a colour: a diverging scale on log₁₀ |rate|, purple inward and
//! green outward (the paper's colours), one ColorBrewer PRGn class colour per decade (Brewer,
//! *ColorBrewer.org*, 2003: the 11-class PRGn scheme, whose halves step evenly in lightness), and
//! the colour bar that reads it back.
//!
//! A rate r maps to s = sign(r) · (log₁₀ |r| − log₁₀ [`RATE_RANGE`].0) / decades ∈ [−1, 1]
//! (clamped: slower than 10⁻⁶ R per time unit is the palest step, faster than 10⁻¹ the darkest).
//! Within a decade the colour is interpolated linearly between the two class colours, so a
//! factor of 2 (0.3 decade) is a third of a class step: on the figure's bar of 30 px per decade,
//! 9 px.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::plot::svg::FONT;

/// |rate| range of the scale (R per time unit): one colour class per decade.
pub const RATE_RANGE: (f64, f64) = (1e-6, 1e-1);

/// PRGn's outward (green) half, palest first: 10⁻⁶ … 10⁻¹.
const GREENS: [RGBColor; 6] = [
    RGBColor(0xf0, 0xf7, 0xee),
    RGBColor(0xd9, 0xf0, 0xd3),
    RGBColor(0xa6, 0xdb, 0xa0),
    RGBColor(0x5a, 0xae, 0x61),
    RGBColor(0x1b, 0x78, 0x37),
    RGBColor(0x00, 0x44, 0x1b),
];

/// PRGn's inward (purple) half, palest first: −10⁻⁶ … −10⁻¹.
const PURPLES: [RGBColor; 6] = [
    RGBColor(0xf3, 0xee, 0xf5),
    RGBColor(0xe7, 0xd4, 0xe8),
    RGBColor(0xc2, 0xa5, 0xcf),
    RGBColor(0x99, 0x70, 0xab),
    RGBColor(0x76, 0x2a, 0x83),
    RGBColor(0x40, 0x00, 0x4b),
];

/// Position of `rate` on the scale, s ∈ [−1, 1] (module docs); 0 for a zero or non-finite rate.
pub fn scale_position(rate: f64) -> f64 {
    if !rate.is_finite() || rate == 0.0 {
        return 0.0;
    }
    let (lo, hi) = (RATE_RANGE.0.log10(), RATE_RANGE.1.log10());
    let u = ((rate.abs().log10() - lo) / (hi - lo)).clamp(0.0, 1.0);
    rate.signum() * u
}

/// The colour of a signed drift rate (R per time unit).
pub fn rate_colour(rate: f64) -> RGBColor {
    let s = scale_position(rate);
    let ramp = if rate < 0.0 { &PURPLES } else { &GREENS };
    let x = s.abs() * (ramp.len() - 1) as f64;
    let k = (x.floor() as usize).min(ramp.len() - 2);
    let w = x - k as f64;
    let mix = |a: u8, b: u8| (a as f64 + w * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (ramp[k], ramp[k + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Height of the colour bar (pixels).
pub(super) const BAR_HEIGHT: i32 = 300;

/// Width of the colour bar (pixels).
const BAR_WIDTH: i32 = 22;

/// Decades of |rate| the scale spans on each side of its centre.
fn decades() -> i32 {
    (RATE_RANGE.1.log10() - RATE_RANGE.0.log10()).round() as i32
}

/// Text at `at`, anchored at its left end and centred vertically (every text of the bar).
fn left_text<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    at: (i32, i32),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let style = (FONT, 15)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    area.draw(&Text::new(text, at, style))
}

/// The colour bar in the legend strip from pixel row `y0` down: what it colours above it,
/// then the bar (outward rates on top, 10⁻¹ at the top edge, inward below), its decade ticks
/// and labels, and which half is which sign.
pub(super) fn draw_colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    x0: i32,
    y0: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    for (k, line) in [
        "drift rate (R per time",
        "unit) of the point in",
        "each cell:",
    ]
    .into_iter()
    .enumerate()
    {
        left_text(area, line, (x0, y0 + 16 * k as i32))?;
    }
    let top = y0 + 50;
    draw_rate_strip(area, x0, top)?;
    draw_decade_ticks(area, x0, top)?;
    let half = BAR_HEIGHT / 2;
    left_text(area, "+ outward", (x0 + BAR_WIDTH + 80, top + half / 2))?;
    left_text(
        area,
        "− inward",
        (x0 + BAR_WIDTH + 80, top + half + half / 2),
    )
}

/// The bar itself from pixel row `top` down, framed: one 1-px row per step of the scale
/// position s, from +1 at the top to −1 at the bottom, each in its rate's colour.
fn draw_rate_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    x0: i32,
    top: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let decades = decades();
    for py in 0..BAR_HEIGHT {
        let s = 1.0 - 2.0 * (py as f64 + 0.5) / BAR_HEIGHT as f64;
        let rate = if s == 0.0 {
            0.0
        } else {
            let lg = RATE_RANGE.0.log10() + s.abs() * decades as f64;
            s.signum() * 10f64.powf(lg)
        };
        area.draw(&Rectangle::new(
            [(x0, top + py), (x0 + BAR_WIDTH, top + py + 1)],
            rate_colour(rate).filled(),
        ))?;
    }
    area.draw(&Rectangle::new(
        [(x0, top), (x0 + BAR_WIDTH, top + BAR_HEIGHT)],
        BLACK.stroke_width(1),
    ))
}

/// The ticks right of the bar: a labelled major tick per decade on either side of the
/// centre (the two scales meet there, so one label "±1e-6" stands for both), and minor
/// ticks at 2× and 5× within each decade.
fn draw_decade_ticks<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    x0: i32,
    top: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (half, decades) = (BAR_HEIGHT / 2, decades());
    let tick = |y: i32, major: bool| {
        let len = if major { 6 } else { 3 };
        PathElement::new(
            vec![(x0 + BAR_WIDTH, y), (x0 + BAR_WIDTH + len, y)],
            BLACK.stroke_width(1),
        )
    };
    let step = half as f64 / decades as f64;
    for k in 0..=decades {
        let exponent = RATE_RANGE.0.log10().round() as i32 + k;
        let ends: &[(&str, i32)] = if k == 0 {
            &[("±", top + half)]
        } else {
            &[
                ("+", top + half - (k as f64 * step).round() as i32),
                ("−", top + half + (k as f64 * step).round() as i32),
            ]
        };
        for &(sign, y) in ends {
            area.draw(&tick(y, true))?;
            left_text(
                area,
                &format!("{sign}1e{exponent}"),
                (x0 + BAR_WIDTH + 9, y),
            )?;
        }
        if k < decades {
            for m in [2f64, 5.0] {
                let off = ((k as f64 + m.log10()) * step).round() as i32;
                area.draw(&tick(top + half - off, false))?;
                area.draw(&tick(top + half + off, false))?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lightness(c: RGBColor) -> f64 {
        0.2126 * c.0 as f64 + 0.7152 * c.1 as f64 + 0.0722 * c.2 as f64
    }

    #[test]
    fn decades_hit_the_class_colours_and_darken_with_speed() {
        for k in 0..=5 {
            let r = 10f64.powi(-6 + k as i32);
            assert_eq!(rate_colour(r), GREENS[k], "outward 1e{}", -6 + k as i32);
            assert_eq!(rate_colour(-r), PURPLES[k], "inward 1e{}", -6 + k as i32);
        }
        // Clamped outside the range, signed, and strictly darker with every factor of 2.
        assert_eq!(rate_colour(1e-9), GREENS[0]);
        assert_eq!(rate_colour(-3.0), PURPLES[5]);
        assert_eq!(scale_position(-1e-1), -1.0);
        assert!((scale_position(1e-3) - 0.6).abs() < 1e-12);
        let mut r = 1.01e-6;
        while r < 0.099 {
            for sign in [1.0, -1.0] {
                let (a, b) = (rate_colour(sign * r), rate_colour(sign * 2.0 * r));
                assert!(
                    lightness(b) < lightness(a) - 2.0,
                    "{} vs {}",
                    sign * r,
                    sign * 2.0 * r
                );
            }
            r *= 2.0;
        }
        // Hue tells the sign: green dominates outward, red+blue inward.
        let (g, p) = (rate_colour(3e-4), rate_colour(-3e-4));
        assert!(g.1 > g.0 && g.1 > g.2);
        assert!(p.0 > p.1 && p.2 > p.1);
    }
}
