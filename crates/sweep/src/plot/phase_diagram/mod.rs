//! The phase diagram (the paper's Fig. 4) rendered as SVG with `plotters`.
//!
//! # What is drawn
//!
//! Two figures over the same cells: the **labels** (`phase-diagram.svg`, the paper's Fig. 4)
//! and the **rates** (`drift-rate.svg`). Each encodes a label once ([`marks`]):
//!
//! * **Axes.** Both logarithmic. Each range is the data's `[min / 1.3, max · 1.3]`; a single
//!   value is widened to a decade about it; no plottable point gives `[0.1, 10]`.
//! * **Ticks.** At the grid's values where they read as a user wrote them (a list of 2, 3, 5,
//!   8), else decades with light lines at `2…9 × 10^k`, or `1, 2, 5 × 10^k` on a short range
//!   ([`crate::plot::svg::ticks`]).
//! * **Cells.** Each point's cell is the part of the plot nearer to it than to any other point
//!   in the normalised log plane (its Voronoi cell, [`cells`]): straight-edged regions that
//!   meet at the bisectors between neighbours. In the labels figure a cell's fill is its
//!   point's migration (inward blue, outward orange, no net migration reddish purple,
//!   undetermined or failed light grey); in the rates figure its drift rate on the diverging
//!   scale of [`rate_scale`] (grey: no rate).
//! * **Markers** (labels figure): the dynamics by shape — tumbling ●, tank-treading ▲,
//!   undetermined ◇ — a ring round a point that ended at the vortex centre, a red `×` for a
//!   failed run (whatever its labels). Markers shrink to fit where points are closer than
//!   [`MARKER_SPACING`] px; below [`MIN_MARKER_SCALE`] of it a tumbling point is a dot and
//!   the others have no mark (the dynamics reads as a texture and from its boundary); failed
//!   runs keep a small `×`.
//! * **Boundary** ([`PhaseDiagram::boundary`], from `boundary.csv`): per label, the contour
//!   through its brackets' midpoints on the grid ([`crate::plot::contour`]) — migration
//!   solid black, dynamics dashed vermilion over it, so both show where they coincide.
//! * **Legend**, in a strip right of the axes: a row for every class of mark the figure can
//!   draw, in the legend twin of its ink ([`marks::MARK_CLASSES`]); the rates figure's colour
//!   bar below it.
//! * **Title**: `Phase diagram, reduced area ν = 0.60`, or `<custom title>, reduced area
//!   ν = 0.60` when [`PhaseDiagram::title`] is set (ν printed with two decimals).
//!
//! Points whose `Ca` or `λ` is not finite and positive cannot sit on a log axis; they are left
//! out of the figure (no marker, no region) rather than distorting the ranges.
//!
//! # Auditing the SVG
//!
//! Each data mark is a single SVG element in an ink used by nothing else in the figure, and
//! its legend glyph is in that ink's twin, so marks can be counted and matched to their legend
//! entries by colour ([`marks`]). The inks are near-black shades that look identical.

use std::io;
use std::path::Path;

pub mod cells;
mod chart;
mod layers;
mod legend;
pub mod marks;
pub mod rate_scale;

use super::svg::FONT;
use crate::tables::boundary::Bracket;
use chart::{MapChart, draw_mesh, map_chart};
use layers::{draw_cells, draw_failed, draw_markers, marker_scale};
use legend::Drawn;
use marks::*;
pub use marks::{BOUNDARY_INKS, INK_CENTRED, MARK_CLASSES, MARKER_INKS, legend_twin};
use plotters::coord::Shift;
use plotters::prelude::*;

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
/// Marker spacing (px) at which markers are drawn full size: closer points shrink them.
pub const MARKER_SPACING: f64 = 22.0;
/// The smallest marker scale drawn (a circle of 1.5 px radius, a triangle 4 px wide, for
/// points 6.6 px apart: a 60 × 60 map's are 8); below it markers are left out.
pub const MIN_MARKER_SCALE: f64 = 0.3;
/// Multiplicative padding on each side of the data range.
const PAD_FACTOR: f64 = 1.3;
/// Width of the legend strip on the right.
const LEGEND_WIDTH: u32 = 236;

/// Which of the two figures over the cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `phase-diagram.svg`: migration by cell, dynamics by marker, both boundaries.
    Labels,
    /// `drift-rate.svg`: each cell in its point's drift rate, the migration boundary.
    Rates,
}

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

/// The rates figure (`drift-rate.svg`) as an SVG document: the same cells, each in its
/// point's drift rate ([`rate_scale`]), with the migration boundary and the colour bar.
pub fn render_rates_svg_string(diagram: &PhaseDiagram) -> String {
    render(diagram, Kind::Rates).0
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
    /// The markers' size, 1 for full size ([`MARKER_SPACING`]); 0 where they were left out.
    pub marker_scale: f64,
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
    render(diagram, Kind::Labels)
}

/// The figure of `kind` and its frame.
fn render(diagram: &PhaseDiagram, kind: Kind) -> (String, Frame) {
    let mut buf = String::new();
    let frame;
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        // The in-memory SVG backend has no I/O and the built-in (font-less) text layout never
        // fails, so drawing errors cannot occur here.
        frame =
            draw(diagram, &root, kind).expect("drawing into an in-memory SVG buffer does not fail");
        root.present()
            .expect("finishing an in-memory SVG buffer does not fail");
    }
    (layers::seal_cells(buf), frame)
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

/// One boundary polyline: the label's index (0 migration, 1 dynamics) and its points.
type BoundaryLine = (usize, Vec<(f64, f64)>);

/// The boundary's lines: per label, the contour through its brackets' midpoints on the grid
/// of `points` ([`super::contour`]), its segments chained into polylines (so that a dashed
/// line keeps its rhythm across a dense map's short segments), as (label index, points); and
/// which labels have any.
fn boundary_paths(brackets: &[Bracket], points: &[PhasePoint]) -> (Vec<BoundaryLine>, [bool; 2]) {
    let (cas, lambdas) = grid_values(points);
    let mut drawn = [false; 2];
    let segments = super::contour::contour(brackets, &cas, &lambdas);
    let mut paths = Vec::new();
    for (k, label) in ["migration", "dynamics"].iter().enumerate() {
        let ends: Vec<[(f64, f64); 2]> = segments
            .iter()
            .filter(|s| s.label.name() == *label)
            .map(|s| [s.a, s.b])
            .collect();
        drawn[k] = !ends.is_empty();
        paths.extend(chain(ends).into_iter().map(|p| (k, p)));
    }
    (paths, drawn)
}

/// Segments joined into polylines where one ends exactly where another starts or ends (the
/// contour computes a shared crossing once, so shared ends are bitwise equal). Cost
/// O(segments²), a few hundred on a dense map.
fn chain(mut left: Vec<[(f64, f64); 2]>) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    while let Some([a, b]) = left.pop() {
        let mut line = vec![a, b];
        loop {
            let end = *line.last().expect("a line has two points at least");
            let Some(i) = left.iter().position(|s| s[0] == end || s[1] == end) else {
                break;
            };
            let s = left.swap_remove(i);
            line.push(if s[0] == end { s[1] } else { s[0] });
        }
        out.push(line);
    }
    out
}

/// The whole figure of `kind`, in the order its layers stack: title, cells, mesh and frame,
/// markers (labels) or failed crosses (rates), boundary, then the legend beside the plot.
/// Returns where the data sit.
fn draw<DB: DrawingBackend>(
    diagram: &PhaseDiagram,
    root: &DrawingArea<DB, Shift>,
    kind: Kind,
) -> Result<Frame, DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let title = match kind {
        Kind::Labels => title_text(diagram),
        Kind::Rates => format!("{}: drift rate", title_text(diagram)),
    };
    let body = root.titled(&title, (FONT, 24).into_font())?;
    let (plot_area, legend_area) = body.split_horizontally(SIZE.0 - LEGEND_WIDTH);
    let points = place(diagram.points);
    let xr = axis_range(points.iter().map(|p| p.ca));
    let yr = axis_range(points.iter().map(|p| p.lambda));
    let (gx, gy) = grid_values(diagram.points);
    let mut chart = map_chart(&plot_area, (xr, yr), (&gx, &gy))?;
    draw_cells(&mut chart, &points, (xr, yr), kind)?;
    draw_mesh(&mut chart, &diagram.axes, xr, yr)?;
    let scale = match kind {
        Kind::Labels => marker_scale(&chart, &points),
        Kind::Rates => 0.0,
    };
    match kind {
        Kind::Labels => draw_markers(&mut chart, &points, scale)?,
        Kind::Rates => draw_failed(&mut chart, &points, scale)?,
    }
    let (paths, mut boundary) = boundary_paths(diagram.boundary, diagram.points);
    if kind == Kind::Rates {
        boundary[1] = false;
    }
    for (k, line) in paths.into_iter().filter(|(k, _)| boundary[*k]) {
        let style = BOUNDARY_INKS[k].stroke_width(BOUNDARY_WIDTH[k]);
        if k == 1 {
            let (on, off) = DYNAMICS_DASH;
            chart.draw_series(std::iter::once(plotters::element::DashedPathElement::new(
                line, on as i32, off as i32, style,
            )))?;
        } else {
            chart.draw_series(std::iter::once(PathElement::new(line, style)))?;
        }
    }
    let mut frame = frame_of(&chart, diagram.points, xr, yr);
    frame.marker_scale = scale;
    let drawn = Drawn {
        boundary,
        marker_scale: scale,
    };
    legend::draw_legend(&legend_area, kind, drawn)?;
    Ok(frame)
}

/// Where the chart put the data: the plot rectangle's pixel edges, the ranges, and every
/// point's marker centre (`None` for a point off the log axes); the marker scale is the
/// caller's.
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
        marker_scale: 1.0,
    }
}

#[cfg(test)]
mod tests;
