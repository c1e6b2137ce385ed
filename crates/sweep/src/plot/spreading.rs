//! How far a crowd spreads (`spreading.svg` at the root of a sweep of crowds): the mean squared
//! displacement of each point's centroids against time, MSD(t) = ⟨|c_i(t) − c_i(0)|²⟩
//! ([`vesphase_classify::ensemble`]), on a log scale, one panel per value of the map's y axis
//! and one ink per value of its x axis (every facet's point of that value in the same ink).
//! Drawn from each point's `summary.json`, which keeps MSD(t) at up to 64 times; a sweep
//! without crowds has no such figure.

use super::svg::colour::OKABE_ITO;
use super::svg::{Area, DResult, FONT, num};
use crate::run::PointSummary;
use crate::spec::SweepSpec;
use crate::spec::fields::{field_value, symbol};
use plotters::prelude::*;
use std::io;
use std::path::Path;

/// The figure's file name at a sweep's root.
pub const SPREADING_FIGURE: &str = "spreading.svg";

/// Panel size (pixels).
const PANEL: (u32, u32) = (420, 420);

/// The lowest MSD drawn (R²): the log axis starts here.
const MSD_FLOOR: f64 = 0.1;

/// One point's curve: its x and y values on the map, and MSD(t).
struct Curve {
    x: f64,
    y: f64,
    msd: Vec<(f64, f64)>,
}

/// The figure of the sweep in `root`, or `None` when its points are not crowds. Cost: a read of
/// every point's `summary.json`.
pub fn render_spreading(root: &Path, spec: &SweepSpec) -> io::Result<Option<String>> {
    if spec.base.suspension.is_none() {
        return Ok(None);
    }
    let map = spec.map_axes();
    let mut curves = Vec::new();
    for entry in std::fs::read_dir(root.join("points"))? {
        let dir = entry?.path();
        let Ok(text) = std::fs::read_to_string(dir.join("summary.json")) else {
            continue;
        };
        let Ok(s) = serde_json::from_str::<PointSummary>(&text) else {
            continue;
        };
        let (Some(c), Some(x), Some(y)) = (
            s.crowd.as_ref(),
            field_value(&s.scene, &map.x),
            field_value(&s.scene, &map.y),
        ) else {
            continue;
        };
        let msd = c
            .ensemble
            .spreading
            .msd
            .iter()
            .map(|p| (p[0], p[1]))
            .collect();
        curves.push(Curve { x, y, msd });
    }
    // Directory order is the file system's: sort, so the figure is the same bytes every time.
    curves.sort_by(|a, b| (a.y, a.x).partial_cmp(&(b.y, b.x)).unwrap());
    let values = |f: fn(&Curve) -> f64| {
        let mut v: Vec<f64> = curves.iter().map(f).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    let (xs, ys) = (values(|c| c.x), values(|c| c.y));
    let size = (PANEL.0 * ys.len().max(1) as u32, PANEL.1 + 70);
    let mut buf = String::new();
    {
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        draw(&root, &curves, (&xs, &ys), (&map.x, &map.y))
            .map_err(|e| io::Error::other(e.to_string()))?;
        root.present()
            .map_err(|e| io::Error::other(e.to_string()))?;
    }
    Ok(Some(buf))
}

/// The panels side by side, then the legend of the x values below them.
fn draw(
    root: &Area,
    curves: &[Curve],
    (xs, ys): (&[f64], &[f64]),
    (xp, yp): (&str, &str),
) -> DResult {
    root.fill(&WHITE)?;
    let (plots, legend) = root.split_vertically(PANEL.1);
    let t_end = curves
        .iter()
        .filter_map(|c| c.msd.last().map(|p| p.0))
        .fold(1.0, f64::max);
    let top = curves
        .iter()
        .flat_map(|c| c.msd.iter().map(|p| p.1))
        .fold(10.0 * MSD_FLOOR, f64::max)
        * 2.0;
    let ink = |x: f64| OKABE_ITO[xs.iter().position(|&v| v == x).unwrap_or(0) % OKABE_ITO.len()];
    for (panel, &y) in plots.split_evenly((1, ys.len().max(1))).iter().zip(ys) {
        let mut ch = ChartBuilder::on(panel)
            .margin(12)
            .caption(format!("{} = {}", symbol(yp), y), (FONT, 18))
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_end, (MSD_FLOOR..top).log_scale())?;
        ch.configure_mesh()
            .x_labels(5)
            .x_label_formatter(&|v| num(*v))
            .y_label_formatter(&|v| num(*v))
            .x_desc("time t")
            .y_desc("MSD of the centroids (R²)")
            .label_style((FONT, 14).into_font())
            .axis_desc_style((FONT, 15).into_font())
            .disable_mesh()
            .draw()?;
        for c in curves.iter().filter(|c| c.y == y) {
            let pts: Vec<(f64, f64)> = c.msd.iter().map(|&(t, m)| (t, m.max(MSD_FLOOR))).collect();
            ch.draw_series(std::iter::once(PathElement::new(
                pts,
                ink(c.x).stroke_width(2),
            )))?;
        }
    }
    for (k, &x) in xs.iter().enumerate() {
        let at = (20 + 170 * k as i32, 20);
        legend.draw(&Rectangle::new(
            [at, (at.0 + 26, at.1 + 4)],
            ink(x).filled(),
        ))?;
        legend.draw(&Text::new(
            format!("{} = {x}", symbol(xp)),
            (at.0 + 34, at.1 - 8),
            (FONT, 16).into_font(),
        ))?;
    }
    Ok(())
}
