//! `vesphase plot results/<name>`: the phase diagram regenerated from stored results alone
//! (`spec.json` for the reduced area, `summary.csv` for the labels), no simulation.

use crate::plot::{PhaseDiagram, PhasePoint, PlotDynamics, PlotMigration, render_svg};
use crate::spec::SweepSpec;
use std::io;
use std::path::{Path, PathBuf};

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
                _ => PlotMigration::Undetermined,
            },
            dynamics: match &r[dyn_] {
                "tumbling" => PlotDynamics::Tumbling,
                "tank_treading" => PlotDynamics::TankTreading,
                _ => PlotDynamics::Undetermined,
            },
            failed: &r[status] == "failed",
        });
    }
    Ok(points)
}

/// Writes `<root>/phase-diagram.svg`; returns its path.
pub fn render_from_results(root: &Path) -> io::Result<PathBuf> {
    let spec_text = std::fs::read_to_string(root.join("spec.json"))?;
    let spec: SweepSpec = serde_json::from_str(&spec_text).map_err(io::Error::other)?;
    let points = points_from_summary(root)?;
    let out = root.join("phase-diagram.svg");
    let title = Some(format!("{} ({} points)", spec.name, points.len()));
    render_svg(
        &PhaseDiagram {
            points: &points,
            reduced_area: spec.base.vesicle.reduced_area,
            title,
        },
        &out,
    )?;
    Ok(out)
}
