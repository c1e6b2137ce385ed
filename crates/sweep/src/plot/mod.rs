//! The phase diagram from a sweep's stored labels (`summary.csv`), no simulation: the points
//! read back here, the drawing in [`phase_diagram`], the interactive page `phase-diagram.html`
//! in [`html`] with each point's trajectory figure from [`point_figure`]; [`svg`] holds what
//! every figure of the project shares. `vesphase plot` is `crate::grid::render_figure`, which
//! adds the spec's name and reduced area.

pub mod boundary;
pub mod html;
pub mod phase_diagram;
pub mod point_figure;
pub mod svg;
pub mod taylor_green;

pub use phase_diagram::{
    Frame, PhaseDiagram, PhasePoint, PlotDynamics, PlotMigration, render_svg, render_svg_with_frame,
};

use std::io;
use std::path::Path;

/// Reads a sweep's stored labels as plot points.
pub fn points_from_summary(root: &Path) -> io::Result<Vec<PhasePoint>> {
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
    let (ca, lam, mig, dyn_, status) = (
        col("capillary")?,
        col("viscosity_ratio")?,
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
            capillary: num(ca)?,
            viscosity_ratio: num(lam)?,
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
        });
    }
    Ok(points)
}
