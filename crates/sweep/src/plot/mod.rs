//! The phase diagram from a sweep's stored labels (`summary.csv`), no simulation: the points
//! read back here, the drawing in [`phase_diagram`], the interactive page `phase-diagram.html`
//! in [`html`] with each point's trajectory figure from [`point_figure`]; [`svg`] holds what
//! every figure of the project shares. `vesphase plot` is [`folder::render_figure`], which
//! adds the spec's name and reduced area.

pub mod contour;
pub mod export;
pub mod facet_page;
pub mod folder;
pub mod html;
pub mod phase_diagram;
pub mod point_figure;
pub mod spreading;
pub mod suspension_figure;
pub mod svg;
pub mod taylor_green;

pub use phase_diagram::{
    Frame, PhaseDiagram, PhasePoint, PlotAxes, PlotDynamics, PlotMigration, render_svg,
    render_svg_with_frame,
};

use std::io;
use std::path::Path;

/// Reads a sweep's stored labels as plot points on a map over Ca and λ; none while no point
/// has finished (the sweep has not written `summary.csv` yet).
pub fn points_from_summary(root: &Path) -> io::Result<Vec<PhasePoint>> {
    points_from_table(root, &PlotAxes::default())
}

/// [`points_from_summary`] of the `summary.csv` in `dir`, placed on the map `axes` (its x and
/// y are the columns the axes name).
pub fn points_from_table(root: &Path, axes: &PlotAxes) -> io::Result<Vec<PhasePoint>> {
    if !root.join("summary.csv").exists() {
        return Ok(Vec::new());
    }
    let mut reader = csv::Reader::from_path(root.join("summary.csv")).map_err(io::Error::other)?;
    let headers = reader.headers().map_err(io::Error::other)?.clone();
    let col = |name: &str| {
        headers
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| io::Error::other(format!("summary.csv has no column {name}")))
    };
    // Written by newer sweeps only: a point that ended at the vortex centre has its time.
    let centred = headers.iter().position(|h| h == "centred_time");
    let drift = headers.iter().position(|h| h == "drift_rate");
    let round = headers.iter().position(|h| h == "round");
    let (ca, lam, mig, dyn_, status) = (
        col(&axes.x)?,
        col(&axes.y)?,
        col("migration")?,
        col("dynamics")?,
        col("status")?,
    );
    let mut points = Vec::new();
    for rec in reader.records() {
        let r = rec.map_err(io::Error::other)?;
        let num = |i: usize| {
            r[i].parse::<f64>()
                .map_err(|e| io::Error::other(format!("summary.csv: {e} in {:?}", &r[i])))
        };
        points.push(PhasePoint {
            x: num(ca)?,
            y: num(lam)?,
            migration: match &r[mig] {
                "inward" => PlotMigration::Inward,
                "outward" => PlotMigration::Outward,
                "none" => PlotMigration::None,
                _ => PlotMigration::Undetermined,
            },
            dynamics: match &r[dyn_] {
                "tumbling" => PlotDynamics::Tumbling,
                "tank_treading" => PlotDynamics::TankTreading,
                _ => PlotDynamics::Undetermined,
            },
            centred: centred.is_some_and(|i| !r[i].is_empty()),
            failed: &r[status] == "failed",
            drift_rate: drift.and_then(|i| r[i].parse::<f64>().ok()),
            round: round.and_then(|i| r[i].parse().ok()).unwrap_or(0),
        });
    }
    Ok(points)
}

/// SVG documents placed side by side, left to right, in one SVG (each as a nested `<svg>` at
/// its x offset; the result is as tall as the tallest). For two maps to be read against each
/// other: a converged one and the same grid at other numerics.
pub fn side_by_side(panels: &[String]) -> String {
    tiled(panels, panels.len().max(1))
}

/// SVG documents in rows of `columns`, left to right and top to bottom, in one SVG (each row
/// as tall as its tallest panel): the overview of a sweep's facets.
pub fn tiled(panels: &[String], columns: usize) -> String {
    let size = |svg: &str, attr: &str| -> u32 {
        let head = &svg[..svg.find('>').unwrap_or(svg.len())];
        head.split(&format!(" {attr}=\""))
            .nth(1)
            .and_then(|rest| rest.split('"').next())
            .and_then(|v| v.trim_end_matches("px").parse().ok())
            .unwrap_or(0)
    };
    let (mut width, mut top, mut body) = (0u32, 0u32, String::new());
    for row in panels.chunks(columns.max(1)) {
        let (mut x, mut height) = (0u32, 0u32);
        for svg in row {
            let start = svg.find("<svg").unwrap_or(0);
            let (w, h) = (size(&svg[start..], "width"), size(&svg[start..], "height"));
            // The nested element keeps the panel's own attributes; only the offset is added.
            body.push_str(&svg[start..].replacen(
                "<svg",
                &format!("<svg x=\"{x}\" y=\"{top}\""),
                1,
            ));
            body.push('\n');
            x += w;
            height = height.max(h);
        }
        width = width.max(x);
        top += height;
    }
    format!(
        "<svg width=\"{width}\" height=\"{top}\" viewBox=\"0 0 {width} {top}\" xmlns=\"http://www.w3.org/2000/svg\">\n{body}</svg>\n"
    )
}

#[cfg(test)]
mod side_by_side_tests {
    #[test]
    fn panels_are_offset_by_the_widths_before_them() {
        let a = r#"<svg width="800" height="600" viewBox="0 0 800 600" xmlns="http://www.w3.org/2000/svg"><rect/></svg>"#;
        let b = r#"<?xml version="1.0"?><svg width="300" height="700" xmlns="http://www.w3.org/2000/svg"></svg>"#;
        let s = super::side_by_side(&[a.to_string(), b.to_string()]);
        assert!(s.starts_with(r#"<svg width="1100" height="700""#), "{s}");
        assert!(s.contains(r#"<svg x="0" y="0" width="800""#));
        assert!(s.contains(r#"<svg x="800" y="0" width="300""#));
        assert!(!s.contains("<?xml"));
    }
}
