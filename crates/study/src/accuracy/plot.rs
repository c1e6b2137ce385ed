//! `accuracy.svg`: each rung of `vesphase accuracy` as a point — wall seconds (one core)
//! across, its error against the reference down (the difference of the final dispersions,
//! which is blind to the phase of an orbit about the vortex centre; in shear, where the centre
//! does not move, the inclination difference), both
//! logarithmic — with the
//! Pareto front (the rungs no other rung beats on both) drawn as a staircase. Aids on: filled
//! discs; aids off: rings; presets: labelled black diamonds. A rung whose labels differ from
//! the reference's gets a red cross over its marker. Failed rungs and the reference itself
//! (error 0) are not plotted; `accuracy.csv` lists them.

use super::ladder::{RungResult, compare};
use plotters::coord::combinators::LogCoord;
use plotters::prelude::*;
use vesphase_sweep::plot::svg::FONT;

const SIZE: (u32, u32) = (820, 600);
const AIDS_ON: RGBColor = RGBColor(0x1f, 0x5f, 0xa8);
const AIDS_OFF: RGBColor = RGBColor(0xd9, 0x6a, 0x12);
const MISMATCH: RGBColor = RGBColor(0xc8, 0x10, 0x10);

/// The error plotted against wall time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Metric {
    /// |c − c_ref| at the end (R).
    Centre,
    /// |d − d_ref| at the end (R).
    Dispersion,
    /// |inclination − inclination_ref| (degrees), tank-treading runs only.
    Inclination,
}

impl Metric {
    fn label(self) -> &'static str {
        match self {
            Metric::Centre => "final centre error (R)",
            Metric::Dispersion => "final dispersion error (R)",
            Metric::Inclination => "inclination error (degrees)",
        }
    }
}

struct Point {
    wall: f64,
    error: f64,
    aids: bool,
    preset: Option<String>,
    mismatch: bool,
}

/// The points of the rungs that can be plotted.
fn points(results: &[RungResult], reference: &RungResult, metric: Metric) -> Vec<Point> {
    results
        .iter()
        .filter_map(|r| {
            let c = compare(r, reference);
            let error = match metric {
                Metric::Centre => c.center_error,
                Metric::Dispersion => c.dispersion_error,
                Metric::Inclination => c.inclination_error_deg,
            }
            .filter(|e| *e > 0.0)?;
            (r.wall_seconds > 0.0).then(|| Point {
                wall: r.wall_seconds,
                error,
                aids: r.aids,
                preset: (!r.name.starts_with('N')).then(|| r.name.clone()),
                mismatch: !c.labels_match,
            })
        })
        .collect()
}

/// Indices of the Pareto-optimal points (no other point is both faster and more accurate),
/// in order of wall time.
fn pareto(points: &[Point]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| points[a].wall.total_cmp(&points[b].wall));
    let mut best = f64::INFINITY;
    order
        .into_iter()
        .filter(|&i| {
            let keep = points[i].error < best;
            if keep {
                best = points[i].error;
            }
            keep
        })
        .collect()
}

fn decade_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return (1e-3, 1.0);
    }
    (
        10f64.powf(lo.log10().floor()),
        10f64
            .powf((hi.log10() + 1e-9).ceil())
            .max(10f64.powf(lo.log10().floor() + 1.0)),
    )
}

/// The figure as an SVG document.
pub fn render(
    results: &[RungResult],
    reference: &RungResult,
    title: &str,
    metric: Metric,
) -> String {
    let pts = points(results, reference, metric);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, SIZE).into_drawing_area();
        // In-memory SVG with the font-less text layout: drawing cannot fail.
        draw(&root, &pts, reference, title, metric)
            .expect("drawing into an in-memory SVG does not fail");
        root.present()
            .expect("finishing an in-memory SVG does not fail");
    }
    buf
}

/// The plot's chart: wall seconds across, the error up, both logarithmic.
type RungChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<LogCoord<f64>, LogCoord<f64>>>;

/// A drawing step's result on backend `DB`.
type Drawn<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// The whole plot: title and axes, the Pareto front, the rungs' markers, the legend.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    pts: &[Point],
    reference: &RungResult,
    title: &str,
    metric: Metric,
) -> Drawn<DB> {
    root.fill(&WHITE)?;
    let body = root.titled(title, (FONT, 22).into_font())?;
    let xr = decade_range(pts.iter().map(|p| p.wall));
    let yr = decade_range(pts.iter().map(|p| p.error));
    // Two empty decades on top hold the legend clear of the points.
    let yr = (yr.0, yr.1 * 100.0);
    let mut chart = ChartBuilder::on(&body)
        .margin(15)
        .x_label_area_size(55)
        .y_label_area_size(80)
        .caption(
            format!(
                "reference: {} (N = {}, {:.1} s); front: staircase",
                reference.name, reference.points, reference.wall_seconds
            ),
            (FONT, 15).into_font(),
        )
        .build_cartesian_2d((xr.0..xr.1).log_scale(), (yr.0..yr.1).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("wall seconds (one core)")
        .y_desc(metric.label())
        .x_label_formatter(&|v| format!("{v:.0e}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .label_style((FONT, 16).into_font())
        .axis_desc_style((FONT, 18).into_font())
        .light_line_style(RGBColor(0x90, 0x90, 0x90).mix(0.12))
        .bold_line_style(RGBColor(0x90, 0x90, 0x90).mix(0.3))
        .draw()?;
    draw_front(&mut chart, pts, xr.1)?;
    draw_rungs(&mut chart, pts)?;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 14).into_font())
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK.mix(0.4))
        .draw()?;
    Ok(())
}

/// The Pareto front as a staircase: from each front point across to the next one's wall
/// time, down to its error, and on from the last to the right edge `x_end`.
fn draw_front<DB: DrawingBackend>(
    chart: &mut RungChart<DB>,
    pts: &[Point],
    x_end: f64,
) -> Drawn<DB> {
    let front = pareto(pts);
    let mut stairs = Vec::new();
    for (k, &i) in front.iter().enumerate() {
        stairs.push((pts[i].wall, pts[i].error));
        if let Some(&j) = front.get(k + 1) {
            stairs.push((pts[j].wall, pts[i].error));
        }
    }
    if let Some(&last) = front.last() {
        stairs.push((x_end, pts[last].error));
    }
    chart
        .draw_series(LineSeries::new(stairs, BLACK.mix(0.6).stroke_width(2)))?
        .label("Pareto front")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.mix(0.6).stroke_width(2)));
    Ok(())
}

/// The rungs, a series (and legend entry) each: aids on, aids off, the labelled presets, and
/// a red cross over every rung whose labels differ from the reference's.
fn draw_rungs<DB: DrawingBackend>(chart: &mut RungChart<DB>, pts: &[Point]) -> Drawn<DB> {
    let at = |p: &Point| (p.wall, p.error);
    chart
        .draw_series(
            pts.iter()
                .filter(|p| p.aids && p.preset.is_none())
                .map(|p| Circle::new(at(p), 6, AIDS_ON.filled())),
        )?
        .label("aids on (correction + redistribution)")
        .legend(|(x, y)| Circle::new((x + 10, y), 6, AIDS_ON.filled()));
    chart
        .draw_series(
            pts.iter()
                .filter(|p| !p.aids && p.preset.is_none())
                .map(|p| Circle::new(at(p), 6, AIDS_OFF.stroke_width(2))),
        )?
        .label("aids off")
        .legend(|(x, y)| Circle::new((x + 10, y), 6, AIDS_OFF.stroke_width(2)));
    chart
        .draw_series(pts.iter().filter(|p| p.preset.is_some()).map(|p| {
            EmptyElement::at(at(p))
                + Polygon::new(vec![(0, -8), (8, 0), (0, 8), (-8, 0)], BLACK.filled())
                + Text::new(
                    p.preset.clone().unwrap_or_default(),
                    (10, -18),
                    (FONT, 16).into_font(),
                )
        }))?
        .label("preset")
        .legend(|(x, y)| {
            Polygon::new(
                vec![(x + 10, y - 7), (x + 17, y), (x + 10, y + 7), (x + 3, y)],
                BLACK.filled(),
            )
        });
    chart
        .draw_series(pts.iter().filter(|p| p.mismatch).map(|p| {
            EmptyElement::at(at(p))
                + PathElement::new([(-9, -9), (9, 9)], MISMATCH.stroke_width(2))
                + PathElement::new([(-9, 9), (9, -9)], MISMATCH.stroke_width(2))
        }))?
        .label("labels differ from the reference")
        .legend(|(x, y)| {
            PathElement::new([(x + 3, y - 6), (x + 15, y + 6)], MISMATCH.stroke_width(2))
        });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(wall: f64, error: f64) -> Point {
        Point {
            wall,
            error,
            aids: true,
            preset: None,
            mismatch: false,
        }
    }

    #[test]
    fn pareto_front_keeps_only_the_undominated() {
        let pts = [
            p(1.0, 1e-2),
            p(2.0, 1e-1),
            p(3.0, 1e-3),
            p(0.5, 5e-2),
            p(4.0, 2e-3),
        ];
        assert_eq!(pareto(&pts), vec![3, 0, 2]);
    }
}
