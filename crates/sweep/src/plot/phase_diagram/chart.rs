//! The map's chart: both axes logarithmic over the padded data range, ticked at the grid's
//! values where they read as written, else at decades ([`crate::plot::svg::ticks`]); the
//! grid lines, tick labels, axis titles and the closed frame.

use super::PlotAxes;
use crate::plot::svg::FONT;
use crate::plot::svg::ticks::{format_tick, grid_ticks, log_ticks};
use plotters::coord::Shift;
use plotters::coord::combinators::{LogCoord, WithKeyPoints};
use plotters::prelude::*;

/// The map's chart: both axes logarithmic.
pub(super) type MapChart<'a, DB> =
    ChartContext<'a, DB, Cartesian2d<WithKeyPoints<LogCoord<f64>>, WithKeyPoints<LogCoord<f64>>>>;

/// Labelled ticks and light lines of one axis over `(lo, hi)`: the grid's values `grid` when
/// they read as written ([`grid_ticks`]: no light lines then), else [`log_ticks`].
fn ticks(grid: &[f64], (lo, hi): (f64, f64)) -> (Vec<f64>, Vec<f64>) {
    match grid_ticks(grid, lo, hi) {
        Some(t) => (t, Vec::new()),
        None => log_ticks(lo, hi),
    }
}

/// The chart on the plotting area over the ranges `xr`, `yr` (the grid's values `gx`, `gy`
/// for the ticks), with room for the tick labels and axis titles left and below.
pub(super) fn map_chart<'a, DB: DrawingBackend>(
    plot_area: &'a DrawingArea<DB, Shift>,
    (xr, yr): ((f64, f64), (f64, f64)),
    (gx, gy): (&[f64], &[f64]),
) -> Result<MapChart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let (x_bold, x_light) = ticks(gx, xr);
    let (y_bold, y_light) = ticks(gy, yr);
    ChartBuilder::on(plot_area)
        .margin_top(10)
        .margin_left(10)
        .margin_right(15)
        .margin_bottom(5)
        .x_label_area_size(55)
        .y_label_area_size(75)
        .build_cartesian_2d(
            (xr.0..xr.1)
                .log_scale()
                .with_key_points(x_bold)
                .with_light_points(x_light),
            (yr.0..yr.1)
                .log_scale()
                .with_key_points(y_bold)
                .with_light_points(y_light),
        )
}

/// The grid lines, tick labels and axis titles, then the frame closed on the top and right
/// (the mesh draws the left and bottom axes only).
pub(super) fn draw_mesh<DB: DrawingBackend>(
    chart: &mut MapChart<DB>,
    axes: &PlotAxes,
    xr: (f64, f64),
    yr: (f64, f64),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let fmt = |v: &f64| format_tick(*v);
    chart
        .configure_mesh()
        .x_desc(axes.x_title.as_str())
        .y_desc(axes.y_title.as_str())
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .label_style((FONT, 19).into_font())
        .axis_desc_style((FONT, 21).into_font())
        .bold_line_style(RGBColor(0x90, 0x90, 0x90).mix(0.35))
        .light_line_style(RGBColor(0x90, 0x90, 0x90).mix(0.15))
        .axis_style(BLACK.stroke_width(1))
        .draw()?;
    chart.draw_series([Rectangle::new(
        [(xr.0, yr.0), (xr.1, yr.1)],
        BLACK.stroke_width(1),
    )])?;
    Ok(())
}
