//! The phase diagram (the paper's Fig. 4) rendered as SVG with `plotters`.
//!
//! # What is drawn
//!
//! * **Axes.** Capillary number `Ca` on the x axis and viscosity contrast `λ` on the y axis,
//!   both logarithmic (base 10). Each range is the data's `[min / 1.3, max · 1.3]`; a range
//!   narrower than one decade (a single point, or a single `Ca` or `λ` value) is widened
//!   symmetrically in log space to exactly one decade around its geometric centre. With no
//!   plottable point at all the axes default to `[0.1, 10]`.
//! * **Ticks.** Decades (`…, 0.01, 0.1, 1, 10, 100, …`) when at least three fall inside the
//!   range, with light grid lines at `2…9 × 10^k`; otherwise the `1, 2, 5 × 10^k` sequence (a
//!   range of one decade or more always holds at least three of those). Labels are plain
//!   decimals rounded to six significant digits (`0.01`, `0.5`, `100`), switching to `1e-5`
//!   style only below `10^-4` or from `10^6` up.
//! * **Regions.** The plotting rectangle is cut into [`GRID_CELLS`] × [`GRID_CELLS`] cells that
//!   are uniform in `(log10 Ca, log10 λ)`. Each cell takes the migration label of the data
//!   point nearest to its centre in the normalised log metric
//!   `d² = ((log10 Ca − log10 Ca_i) / Sx)² + ((log10 λ − log10 λ_i) / Sy)²`,
//!   where `Sx`, `Sy` are the log10 spans of the plotted axis ranges (so both axes weigh the
//!   same regardless of how many decades they cover). Ties go to the earlier point in
//!   [`PhaseDiagram::points`]. Inward cells are translucent purple and outward cells
//!   translucent green (the paper: purple = inward, green = outward), cells of
//!   [`PlotMigration::None`] (no net migration, bounded) translucent amber; cells whose nearest
//!   point is [`PlotMigration::Undetermined`] or `failed` are a very light translucent grey.
//!   Horizontal runs of equal cells are merged into one rectangle, so the SVG stays small.
//! * **Markers**, drawn above the regions, exactly one per plotted point: tumbling = filled
//!   circle, tank-treading = filled triangle, dynamics undetermined = hollow square, failed =
//!   red `×` (a failed point shows the cross whatever its labels say, and its region is grey).
//!   A point that ended at the vortex centre, co-rotating there ([`PhasePoint::centred`]), has
//!   a ring around its marker.
//! * **Boundary** ([`PhaseDiagram::boundary`], from `boundary.csv`): each bracket in which a
//!   label changes is a bar between its two points (orange for migration, blue for dynamics;
//!   the orange twice as wide, so both show where they coincide),
//!   and the brackets of one label are joined by a line through their geometric midpoints.
//! * **Legend**, in a strip right of the axes, with the entries [`LEGEND_ENTRIES`] in order,
//!   then one entry per label with a boundary.
//! * **Title**: `Phase diagram, reduced area ν = 0.60`, or `<custom title>, reduced area
//!   ν = 0.60` when [`PhaseDiagram::title`] is set (ν printed with two decimals).
//!
//! Points whose `Ca` or `λ` is not finite and positive cannot sit on a log axis; they are left
//! out of the figure (no marker, no region) rather than distorting the ranges.
//!
//! # Auditing the SVG
//!
//! Each data marker is a single SVG element (`<circle>`, `<polygon>`, or `<polyline>`) in an
//! ink colour used by nothing else in the figure — the legend glyphs use plain black and a
//! different red — so markers can be counted in the SVG text by colour. The inks are near-black
//! shades that look identical on screen.

use std::io;
use std::path::Path;

mod marks;
pub mod rate_scale;
mod regions;

use super::svg::FONT;
use super::svg::ticks::{format_tick, log_ticks};
use crate::tables::boundary::Bracket;
use marks::*;
pub use marks::{BOUNDARY_INKS, INK_CENTRED, MARKER_INKS};
use plotters::coord::Shift;
use plotters::coord::combinators::{LogCoord, WithKeyPoints};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use regions::region_runs;
#[cfg(test)]
use regions::{edges, region_grid};

/// Migration direction of a vesicle relative to the vortex centre (shown as the region colour).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotMigration {
    /// Towards the vortex centre (purple region).
    Inward,
    /// Away from the vortex centre, across the vortex array (green region).
    Outward,
    /// No net migration, shown by a bound on the drift (amber region).
    None,
    /// The classifier could not decide (light grey region).
    Undetermined,
}

/// Membrane/orientation dynamics of the vesicle (shown as the marker shape).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotDynamics {
    /// The orientation angle rotates through ±π/2: filled circle.
    Tumbling,
    /// Steady orientation with a rotating membrane: filled triangle.
    TankTreading,
    /// The classifier could not decide: hollow square.
    Undetermined,
}

/// One run of the sweep, as it appears in the phase diagram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhasePoint {
    /// The value of the map's x axis (Ca by default); finite and positive to be plotted.
    pub x: f64,
    /// The value of the map's y axis (λ by default); finite and positive to be plotted.
    pub y: f64,
    pub migration: PlotMigration,
    pub dynamics: PlotDynamics,
    /// The vesicle ended at the vortex centre, co-rotating there: a ring around the marker.
    pub centred: bool,
    /// The run did not finish (or could not be classified at all): red `×`, grey region.
    /// Overrides `migration` and `dynamics`.
    pub failed: bool,
    /// Signed drift rate of the cycle-averaged dispersion (R per time unit): the colour of the
    /// chip under the marker ([`rate_scale`]); `None` draws no chip.
    pub drift_rate: Option<f64>,
    /// 0 for a point of the grid, r for one added by the r-th refinement round: the grid's
    /// values are the cells the boundary's contour runs through ([`super::contour`]).
    pub round: usize,
}

/// The grid's Ca and λ values (of the points of round 0), each sorted and distinct.
pub fn grid_values(points: &[PhasePoint]) -> (Vec<f64>, Vec<f64>) {
    let values = |f: fn(&PhasePoint) -> f64| {
        let mut v: Vec<f64> = (points.iter().filter(|p| p.round == 0).map(f))
            .filter(|v| *v > 0.0 && v.is_finite())
            .collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    (values(|p| p.x), values(|p| p.y))
}

/// Everything the figure shows.
#[derive(Debug, Clone)]
pub struct PhaseDiagram<'a> {
    pub points: &'a [PhasePoint],
    /// The fields across and up, and their titles (default Ca and λ).
    pub axes: PlotAxes,
    /// Reduced area ν of the vesicle shared by all points, printed in the title; `None` where
    /// the points differ in it (ν is an axis of the map).
    pub reduced_area: Option<f64>,
    /// Title text; `None` gives "Phase diagram". The reduced area is always appended.
    pub title: Option<String>,
    /// The regime boundary's brackets (`boundary.csv`); empty draws none.
    pub boundary: &'a [Bracket],
}

/// Figure size in pixels.
pub const SIZE: (u32, u32) = (820, 760);
/// Region cells per axis (uniform in log10 of each axis).
pub const GRID_CELLS: usize = 120;
/// Multiplicative padding on each side of the data range.
const PAD_FACTOR: f64 = 1.3;
/// Width of the legend strip on the right.
const LEGEND_WIDTH: u32 = 236;

/// Legend labels, in order.
pub const LEGEND_ENTRIES: [&str; 8] = [
    "inward",
    "outward",
    "no net migration",
    "tumbling",
    "tank-treading",
    "undetermined",
    "ended at the centre",
    "failed",
];
/// Legend labels of the boundary lines (migration, dynamics), shown when drawn.
pub const BOUNDARY_LEGEND: [&str; 2] = ["migration boundary", "dynamics boundary"];
/// x axis description.
pub const X_LABEL: &str = "capillary number Ca";
/// y axis description.
pub const Y_LABEL: &str = "viscosity contrast λ";

mod plot_axes;
pub use plot_axes::PlotAxes;

/// Writes the figure to `path` atomically: the SVG goes to a hidden temporary file in the same
/// directory, which is then renamed over `path` (so readers never see a half-written file).
pub fn render_svg(diagram: &PhaseDiagram, path: &Path) -> io::Result<()> {
    let svg = render_svg_string(diagram);
    let file_name = path.file_name().ok_or_else(|| {
        io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("not a file path: {}", path.display()),
        )
    })?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        file_name.to_string_lossy(),
        std::process::id()
    ));
    let write = || -> io::Result<()> {
        use std::io::Write as _;
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(svg.as_bytes())?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    };
    write().inspect_err(|_| {
        let _ = std::fs::remove_file(&tmp);
    })
}

/// The figure as an SVG document (exactly what [`render_svg`] writes).
pub fn render_svg_string(diagram: &PhaseDiagram) -> String {
    render_svg_with_frame(diagram).0
}

/// Where the data sit in the figure's pixels: what an overlay on the SVG (the HTML page's
/// interactive markers, the regime boundary) needs to line up with it.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Pixel x of the left and right edge of the plotting rectangle (the ends of the Ca range).
    pub x_px: (i32, i32),
    /// Pixel y of the bottom and top edge (the ends of the λ range; y grows downwards).
    pub y_px: (i32, i32),
    /// Plotted Ca range (log axis).
    pub x_range: (f64, f64),
    /// Plotted λ range (log axis).
    pub y_range: (f64, f64),
    /// The marker centre of each of [`PhaseDiagram::points`], in order, as drawn; `None` for
    /// a point left out (Ca or λ not finite and positive).
    pub markers: Vec<Option<(i32, i32)>>,
}

impl Frame {
    /// Pixel position of (Ca, λ) on the log axes (not rounded; off the plot for values outside
    /// the ranges).
    pub fn pixel(&self, ca: f64, lambda: f64) -> (f64, f64) {
        let f = |v: f64, (lo, hi): (f64, f64), (p0, p1): (i32, i32)| {
            let u = (v.ln() - lo.ln()) / (hi.ln() - lo.ln());
            p0 as f64 + u * (p1 - p0) as f64
        };
        (
            f(ca, self.x_range, self.x_px),
            f(lambda, self.y_range, self.y_px),
        )
    }
}

/// The figure as [`render_svg_string`] draws it, with its [`Frame`].
pub fn render_svg_with_frame(diagram: &PhaseDiagram) -> (String, Frame) {
    let mut buf = String::new();
    let frame;
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        // The in-memory SVG backend has no I/O and the built-in (font-less) text layout never
        // fails, so drawing errors cannot occur here.
        frame = draw(diagram, &root).expect("drawing into an in-memory SVG buffer does not fail");
        root.present()
            .expect("finishing an in-memory SVG buffer does not fail");
    }
    (buf, frame)
}

/// The title text: custom title or "Phase diagram", then the reduced area.
fn title_text(diagram: &PhaseDiagram) -> String {
    full_title(diagram.title.as_deref(), diagram.reduced_area)
}

/// `title` ("Phase diagram" without one) with the reduced area appended where there is one:
/// the figure's title and the page's.
pub(crate) fn full_title(title: Option<&str>, reduced_area: Option<f64>) -> String {
    let title = title.unwrap_or("Phase diagram");
    match reduced_area {
        Some(nu) => format!("{title}, reduced area ν = {nu:.2}"),
        None => title.to_string(),
    }
}

/// Marker shape of a plotted point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Marker {
    Tumbling,
    TankTreading,
    Undetermined,
    Failed,
}

/// A point that can be placed on the log axes.
#[derive(Debug, Clone, Copy)]
struct Placed {
    ca: f64,
    lambda: f64,
    region: Region,
    marker: Marker,
    centred: bool,
    rate: Option<f64>,
}

fn plottable(v: f64) -> bool {
    v.is_finite() && v > 0.0
}

fn place(points: &[PhasePoint]) -> Vec<Placed> {
    points
        .iter()
        .filter(|p| plottable(p.x) && plottable(p.y))
        .map(|p| {
            let (region, marker) = if p.failed {
                (Region::Neutral, Marker::Failed)
            } else {
                let region = match p.migration {
                    PlotMigration::Inward => Region::Inward,
                    PlotMigration::Outward => Region::Outward,
                    PlotMigration::None => Region::NoMigration,
                    PlotMigration::Undetermined => Region::Neutral,
                };
                let marker = match p.dynamics {
                    PlotDynamics::Tumbling => Marker::Tumbling,
                    PlotDynamics::TankTreading => Marker::TankTreading,
                    PlotDynamics::Undetermined => Marker::Undetermined,
                };
                (region, marker)
            };
            Placed {
                ca: p.x,
                lambda: p.y,
                region,
                marker,
                centred: p.centred && !p.failed,
                rate: p.drift_rate.filter(|r| r.is_finite() && !p.failed),
            }
        })
        .collect()
}

/// Plotted range of one log axis: `[min / 1.3, max · 1.3]`, widened to at least one decade.
fn axis_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.1, 10.0);
    }
    let (mut a, mut b) = ((lo / PAD_FACTOR).log10(), (hi * PAD_FACTOR).log10());
    // A single value gets a decade about it; several keep their padded range, however narrow
    // (ν from 0.6 to 0.9 would be a sliver of a decade).
    if lo == hi {
        let mid = 0.5 * (a + b);
        a = mid - 0.5;
        b = mid + 0.5;
    }
    (10f64.powf(a), 10f64.powf(b))
}

/// The boundary's lines: a bar between the two points of each bracket and, per label, the
/// contour through the brackets' midpoints on the grid of `points` ([`super::contour`]), as
/// (ink, width, points); and which labels have any.
fn boundary_paths(
    brackets: &[Bracket],
    points: &[PhasePoint],
) -> (Vec<(ShapeStyle, Vec<(f64, f64)>)>, [bool; 2]) {
    let mut paths = Vec::new();
    let mut drawn = [false; 2];
    let (cas, lambdas) = grid_values(points);
    let segments = super::contour::contour(brackets, &cas, &lambdas);
    for (k, label) in ["migration", "dynamics"].iter().enumerate() {
        let shown = |b: &&Bracket| super::contour::shown(b, &cas, &lambdas);
        for b in brackets
            .iter()
            .filter(|b| b.label.name() == *label)
            .filter(shown)
        {
            let Some((a, z)) = b.ends() else { continue };
            if !(plottable(a.0) && plottable(a.1) && plottable(z.0) && plottable(z.1)) {
                continue;
            }
            // Bars faint, under the contour: a refined map has a hundred of them, most short.
            // Migration bars (drawn first) are wider than dynamics bars, so where both labels
            // change between the same two points the orange shows round the blue.
            let width = if k == 0 { 5 } else { 3 };
            paths.push((BOUNDARY_INKS[k].mix(0.35).stroke_width(width), vec![a, z]));
            drawn[k] = true;
        }
        for s in segments.iter().filter(|s| s.label.name() == *label) {
            paths.push((BOUNDARY_INKS[k].stroke_width(3), vec![s.a, s.b]));
        }
    }
    (paths, drawn)
}

/// The map's chart: both axes logarithmic, ticked as [`log_ticks`] chooses.
type MapChart<'a, DB> =
    ChartContext<'a, DB, Cartesian2d<WithKeyPoints<LogCoord<f64>>, WithKeyPoints<LogCoord<f64>>>>;

/// The whole figure, in the order its layers stack: title, regions, mesh and frame, rate
/// chips, markers, boundary, then the legend beside the plot. Returns where the data sit.
fn draw<DB: DrawingBackend>(
    diagram: &PhaseDiagram,
    root: &DrawingArea<DB, Shift>,
) -> Result<Frame, DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let body = root.titled(&title_text(diagram), (FONT, 24).into_font())?;
    let (plot_area, legend_area) = body.split_horizontally(SIZE.0 - LEGEND_WIDTH);
    let points = place(diagram.points);
    let xr = axis_range(points.iter().map(|p| p.ca));
    let yr = axis_range(points.iter().map(|p| p.lambda));
    let mut chart = map_chart(&plot_area, xr, yr)?;
    // Regions first, so the grid lines and markers stay on top.
    chart.draw_series(region_runs(&points, xr, yr, GRID_CELLS))?;
    draw_mesh(&mut chart, &diagram.axes, xr, yr)?;
    draw_chips(&mut chart, &points)?;
    draw_markers(&mut chart, &points)?;
    let (paths, drawn) = boundary_paths(diagram.boundary, diagram.points);
    for (style, pts) in paths {
        chart.draw_series(std::iter::once(PathElement::new(pts, style)))?;
    }
    let frame = frame_of(&chart, diagram.points, xr, yr);
    draw_legend(&legend_area, drawn)?;
    Ok(frame)
}

/// The chart on the plotting area over the ranges `xr`, `yr`, with room for the tick labels
/// and axis titles left and below.
fn map_chart<'a, DB: DrawingBackend>(
    plot_area: &'a DrawingArea<DB, Shift>,
    xr: (f64, f64),
    yr: (f64, f64),
) -> Result<MapChart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let (x_bold, x_light) = log_ticks(xr.0, xr.1);
    let (y_bold, y_light) = log_ticks(yr.0, yr.1);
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
fn draw_mesh<DB: DrawingBackend>(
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

/// A rate chip under the marker of each point with a drift rate ([`rate_scale::chip`]).
fn draw_chips<DB: DrawingBackend>(
    chart: &mut MapChart<DB>,
    points: &[Placed],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    for p in points.iter() {
        if let Some(r) = p.rate {
            let (fill, edge, disc) = rate_scale::chip(r);
            let chip = EmptyElement::at((p.ca, p.lambda)) + fill + edge + disc;
            chart.draw_series(std::iter::once(chip))?;
        }
    }
    Ok(())
}

/// The markers, one series per shape (tumbling, tank-treading, undetermined, failed), then
/// the rings of the centred points over them.
fn draw_markers<DB: DrawingBackend>(
    chart: &mut MapChart<DB>,
    points: &[Placed],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let at = |m: Marker| {
        points
            .iter()
            .filter(move |p| p.marker == m)
            .map(|p| EmptyElement::at((p.ca, p.lambda)))
    };
    chart.draw_series(at(Marker::Tumbling).map(|e| e + circle_marker(&INK_TUMBLING)))?;
    chart.draw_series(at(Marker::TankTreading).map(|e| e + triangle_marker(&INK_TANK_TREADING)))?;
    chart.draw_series(at(Marker::Undetermined).map(|e| e + square_marker(&INK_UNDETERMINED)))?;
    chart.draw_series(at(Marker::Failed).map(|e| e + cross_marker(&INK_FAILED)))?;
    chart.draw_series(
        points
            .iter()
            .filter(|p| p.centred)
            .map(|p| EmptyElement::at((p.ca, p.lambda)) + ring(&INK_CENTRED)),
    )?;
    Ok(())
}

/// Where the chart put the data: the plot rectangle's pixel edges, the ranges, and every
/// point's marker centre (`None` for a point off the log axes).
fn frame_of<DB: DrawingBackend>(
    chart: &MapChart<DB>,
    points: &[PhasePoint],
    xr: (f64, f64),
    yr: (f64, f64),
) -> Frame {
    let (bottom_left, top_right) = (
        chart.backend_coord(&(xr.0, yr.0)),
        chart.backend_coord(&(xr.1, yr.1)),
    );
    Frame {
        x_px: (bottom_left.0, top_right.0),
        y_px: (bottom_left.1, top_right.1),
        x_range: xr,
        y_range: yr,
        markers: points
            .iter()
            .map(|p| (plottable(p.x) && plottable(p.y)).then(|| chart.backend_coord(&(p.x, p.y))))
            .collect(),
    }
}

/// The legend: [`LEGEND_ENTRIES`], then the boundary lines drawn (`drawn`: migration,
/// dynamics), in pixel coordinates of the legend strip.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    drawn: [bool; 2],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (x0, y0, row_h) = (8, 20, 30);
    let extra: Vec<usize> = (0..2).filter(|&k| drawn[k]).collect();
    let rows = LEGEND_ENTRIES.len() + extra.len();
    let (w, h) = (LEGEND_WIDTH as i32 - 22, row_h * rows as i32 + 14);
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + w, y0 + h)],
        RGBColor(0x60, 0x60, 0x60).stroke_width(1),
    ))?;
    let font = (FONT, 17).into_font();
    let gx = x0 + 20; // glyph centre
    let labels = LEGEND_ENTRIES
        .iter()
        .copied()
        .chain(extra.iter().map(|&k| BOUNDARY_LEGEND[k]));
    for (i, label) in labels.enumerate() {
        let cy = y0 + 7 + row_h * i as i32 + row_h / 2;
        let swatch =
            |style: ShapeStyle| Rectangle::new([(gx - 10, cy - 8), (gx + 10, cy + 8)], style);
        match i {
            0 => area.draw(&swatch(region_style(Region::Inward)))?,
            1 => area.draw(&swatch(region_style(Region::Outward)))?,
            2 => area.draw(&swatch(region_style(Region::NoMigration)))?,
            3 => area.draw(&(EmptyElement::at((gx, cy)) + circle_marker(&LEGEND_INK)))?,
            4 => area.draw(&(EmptyElement::at((gx, cy + 1)) + triangle_marker(&LEGEND_INK)))?,
            5 => area.draw(&(EmptyElement::at((gx, cy)) + square_marker(&LEGEND_INK)))?,
            6 => {
                area.draw(&(EmptyElement::at((gx, cy)) + circle_marker(&LEGEND_INK)))?;
                area.draw(&(EmptyElement::at((gx, cy)) + ring(&LEGEND_INK)))?
            }
            7 => area.draw(&(EmptyElement::at((gx, cy)) + cross_marker(&LEGEND_RED)))?,
            _ => {
                let k = extra[i - LEGEND_ENTRIES.len()];
                area.draw(&PathElement::new(
                    vec![(gx - 11, cy), (gx + 11, cy)],
                    legend_boundary_ink(k).stroke_width(3),
                ))?
            }
        }
        area.draw(&Text::new(
            label,
            (gx + 20, cy),
            font.color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    rate_scale::draw_colour_bar(area, x0 + 2, y0 + h + 24)
}

#[cfg(test)]
mod tests;
