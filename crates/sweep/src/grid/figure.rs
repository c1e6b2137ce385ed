//! The sweep's figures: the phase diagram of one sweep folder, or two side by side, drawn
//! from its stored results alone (`spec.json`, `summary.csv`, `boundary.csv`).

use super::spec::SweepSpec;
use crate::plot::{self, points_from_summary};
use std::path::{Path, PathBuf};

/// `vesphase plot results/<name>`: writes `<root>/phase-diagram.svg` from the stored results
/// alone (`spec.json` for the name and reduced area, `summary.csv` for the labels); returns
/// its path.
pub fn render_figure(root: &Path) -> std::io::Result<PathBuf> {
    let (spec, points, boundary) = read_figure_data(root)?;
    let out = root.join("phase-diagram.svg");
    let title = Some(figure_title(&spec, &points));
    plot::html::write_page(root, spec.base.vesicle.reduced_area, title.clone())?;
    plot::render_svg(
        &plot::PhaseDiagram {
            points: &points,
            reduced_area: spec.base.vesicle.reduced_area,
            title,
            boundary: &boundary,
        },
        &out,
    )?;
    Ok(out)
}

/// The phase diagrams of two sweeps side by side in one SVG at `out` (e.g. a converged map and
/// the same grid at the paper's numerics), each panel as [`render_figure`] draws it.
pub fn render_side_by_side(left: &Path, right: &Path, out: &Path) -> std::io::Result<()> {
    let panel = |root: &Path| -> std::io::Result<String> {
        let (spec, points, boundary) = read_figure_data(root)?;
        Ok(plot::phase_diagram::render_svg_string(
            &plot::PhaseDiagram {
                points: &points,
                reduced_area: spec.base.vesicle.reduced_area,
                title: Some(figure_title(&spec, &points)),
                boundary: &boundary,
            },
        ))
    };
    let svg = plot::side_by_side(&[panel(left)?, panel(right)?]);
    crate::atomic::write_bytes_atomic(out, svg.as_bytes())
}

fn figure_title(spec: &SweepSpec, points: &[plot::PhasePoint]) -> String {
    format!("{} ({} points)", spec.name, points.len())
}

/// A sweep folder's spec, points (from `summary.csv`) and boundary (`boundary.csv`, if any).
fn read_figure_data(
    root: &Path,
) -> std::io::Result<(
    SweepSpec,
    Vec<plot::PhasePoint>,
    Vec<plot::boundary::Bracket>,
)> {
    let spec_text = std::fs::read_to_string(root.join("spec.json"))?;
    let spec: SweepSpec = serde_json::from_str(&spec_text).map_err(std::io::Error::other)?;
    let points = points_from_summary(root)?;
    let boundary = plot::boundary::read_boundary(&root.join("boundary.csv"))?;
    Ok((spec, points, boundary))
}
