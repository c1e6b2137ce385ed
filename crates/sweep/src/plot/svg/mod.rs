//! SVG helpers every figure of the project shares (the phase diagram here, the studies'
//! figures in `vesphase-study`): the drawing area and its error types, the font, inks as
//! `#RRGGBB`, short numbers, clipping; colour maps and colour bars in [`colour`], raster
//! images embedded as PNG in [`raster`], logarithmic axis ticks in [`ticks`].
//!
//! Text is laid out without font files (`plotters`' SVG backend writes the family name only),
//! so no system font library is linked.

pub mod colour;
pub mod raster;
pub mod ticks;

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// A drawing area of the SVG backend.
pub type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// Drawing errors (none happen in memory; they are passed up, not unwrapped, in the helpers).
pub type DErr = DrawingAreaErrorKind<std::io::Error>;

/// Result of a drawing step.
pub type DResult = Result<(), DErr>;

/// The font family (text is laid out without font files).
pub const FONT: FontFamily<'static> = FontFamily::SansSerif;

/// `#RRGGBB` of an ink, as the SVG backend writes it.
pub fn hex(ink: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", ink.0, ink.1, ink.2)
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

/// `words` joined by single spaces into lines of at most `width` characters (a longer word
/// stands on a line of its own), for captions.
pub fn wrap_words<'a>(words: impl Iterator<Item = &'a str>, width: usize) -> Vec<String> {
    let mut line = String::new();
    let mut lines = Vec::new();
    for w in words {
        if line.chars().count() + w.chars().count() > width && !line.is_empty() {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(w);
    }
    lines.push(line);
    lines
}

/// A chart with linear f64 axes on the SVG backend.
pub type Chart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

pub fn line(chart: &mut Chart, pts: Vec<(f64, f64)>, style: ShapeStyle) -> DResult {
    chart.draw_series(std::iter::once(PathElement::new(pts, style)))?;
    Ok(())
}

/// [lo, hi] of finite values padded by `pad` of the span (a flat or empty set gets ±1).
pub fn padded_range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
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
