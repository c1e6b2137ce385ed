//! The sweep's figures: the phase diagram of one sweep folder, or two side by side, drawn
//! from its stored results alone (`spec.json`, `summary.csv`, `boundary.csv`), over the map's
//! two axes (`"map"` of the spec; Ca and λ by default). A sweep with facet axes has one map per
//! facet (`facets/<label>/phase-diagram.svg` and its page), an overview of them all at the root
//! (`phase-diagram.svg`, three to a row) and a page that selects among them
//! (`phase-diagram.html`, [`plot::facet_page`]). A sweep of crowds also has the spreading of
//! its points ([`plot::spreading`]).

use crate::atomic::write_bytes_atomic;
use crate::plot::{self, PlotAxes};
use crate::spec::SweepSpec;
use crate::spec::fields::{self as axes, Facet};
use crate::tables::facet_dir;
use std::path::{Path, PathBuf};

/// Facets to a row in the overview.
const OVERVIEW_COLUMNS: usize = 3;

/// `vesphase plot results/<name>`: writes `<root>/phase-diagram.svg` and the page from the
/// stored results alone (`spec.json` for the name, axes and reduced area, `summary.csv` for the
/// labels), per facet too where the sweep has facet axes; returns its path. Each figure in
/// each of `formats`, beside the SVG ([`plot::export::write_formats`]).
pub fn render_figure(root: &Path, formats: &[plot::export::Format]) -> std::io::Result<PathBuf> {
    let spec = read_spec(root)?;
    let facets = spec.facets().map_err(std::io::Error::other)?;
    let out = root.join("phase-diagram.svg");
    let mut panels = Vec::new();
    let mut entries = Vec::new();
    for facet in &facets {
        let dir = map_dir(root, &facets, facet);
        std::fs::create_dir_all(&dir)?;
        let (svg, points) = draw_map(&dir, root, &spec, facet, true)?;
        plot::export::write_formats(&dir.join("phase-diagram.svg"), &svg.labels, formats)?;
        plot::export::write_formats(&dir.join(RATES_FIGURE), &svg.rates, formats)?;
        let svg = svg.labels;
        panels.push(svg);
        entries.push(plot::facet_page::FacetEntry {
            label: facet.label(),
            caption: facet.caption(),
            points,
        });
    }
    if let Some(svg) = plot::spreading::render_spreading(root, &spec)? {
        let path = root.join(plot::spreading::SPREADING_FIGURE);
        plot::export::write_formats(&path, &svg, formats)?;
    }
    if !unfaceted(&facets) {
        plot::export::write_formats(&out, &plot::tiled(&panels, OVERVIEW_COLUMNS), formats)?;
        let title = format!("{}: {} maps", spec.name, facets.len());
        let page = plot::facet_page::render(&title, &entries);
        write_bytes_atomic(&root.join(plot::html::PAGE), page.as_bytes())?;
    }
    Ok(out)
}

/// The rates figure beside each `phase-diagram.svg`: the same cells coloured by drift rate.
pub const RATES_FIGURE: &str = "drift-rate.svg";

/// A map's two figures: the labels (`phase-diagram.svg`) and the rates ([`RATES_FIGURE`]).
struct MapFigures {
    labels: String,
    rates: String,
}

/// Whether a sweep has no facet axis: its one map (facet of no axis) is at its root.
fn unfaceted(facets: &[Facet]) -> bool {
    facets.len() == 1 && facets[0].0.is_empty()
}

/// The folder of a facet's map: the root without facets, else `facets/<label>/`.
fn map_dir(root: &Path, facets: &[Facet], facet: &Facet) -> PathBuf {
    if unfaceted(facets) {
        root.to_path_buf()
    } else {
        facet_dir(root, facet)
    }
}

/// The map of the table in `dir` (the root, or a facet's folder): its two figures and its
/// number of points; writes its page there when `page`.
fn draw_map(
    dir: &Path,
    root: &Path,
    spec: &SweepSpec,
    facet: &Facet,
    page: bool,
) -> std::io::Result<(MapFigures, usize)> {
    let axes = plot_axes(spec);
    let points = plot::points_from_table(dir, &axes)?;
    let boundary =
        crate::tables::boundary::read_boundary_on(&dir.join("boundary.csv"), (&axes.x, &axes.y))?;
    // ν is in every title already: a facet over ν says it there.
    // The facet's ν where ν is a facet axis, none where it is a map axis, else the base's.
    let nu_path = "vesicle.reduced_area";
    let map = spec.map_axes();
    let reduced_area = match facet.0.iter().find(|(p, _)| p == nu_path) {
        Some((_, v)) => Some(*v),
        None if map.x == nu_path || map.y == nu_path => None,
        None => Some(spec.base.vesicle.reduced_area),
    };
    let others = Facet(
        facet
            .0
            .iter()
            .filter(|(p, _)| p != nu_path)
            .cloned()
            .collect(),
    );
    let name = format!("{}{}", spec.name, crowd_caption(spec));
    let title = Some(match others.0.is_empty() {
        true => format!("{name} ({} points)", points.len()),
        false => format!("{name}, {} ({} points)", others.caption(), points.len()),
    });
    if page {
        plot::html::write_page_from(
            dir,
            root,
            &axes,
            reduced_area,
            title.clone(),
            spec.point_figures,
        )?;
    }
    let diagram = plot::PhaseDiagram {
        axes,
        points: &points,
        reduced_area,
        title,
        boundary: &boundary,
    };
    let figures = MapFigures {
        labels: plot::phase_diagram::render_svg_string(&diagram),
        rates: plot::phase_diagram::render_rates_svg_string(&diagram),
    };
    Ok((figures, points.len()))
}

/// `, M = 4, Ca = 1.7` for a sweep of crowds (what no axis states of its points),
/// empty otherwise.
fn crowd_caption(spec: &SweepSpec) -> String {
    let Some(g) = &spec.base.suspension else {
        return String::new();
    };
    let is_axis = |p: &str| {
        spec.axes.contains_key(p)
            || (p == crate::spec::fields::CAPILLARY && spec.capillary.is_some())
    };
    let mut parts = Vec::new();
    if !is_axis("suspension.count") {
        parts.push(format!("M = {}", g.count));
    }
    match spec.base.capillary {
        Some(ca) if !is_axis(crate::spec::fields::CAPILLARY) => parts.push(format!("Ca = {ca}")),
        _ => {}
    }
    parts.iter().map(|p| format!(", {p}")).collect()
}

/// The spec's map as the plot draws it.
fn plot_axes(spec: &SweepSpec) -> PlotAxes {
    let map = spec.map_axes();
    PlotAxes {
        x_title: axes::title(&map.x),
        y_title: axes::title(&map.y),
        x: map.x,
        y: map.y,
    }
}

fn read_spec(root: &Path) -> std::io::Result<SweepSpec> {
    let spec_text = std::fs::read_to_string(root.join("spec.json"))?;
    let spec: SweepSpec = serde_json::from_str(&spec_text).map_err(std::io::Error::other)?;
    Ok(spec.as_stored())
}

/// The phase diagrams of two sweeps side by side in one SVG at `out` (e.g. a converged map and
/// the same grid at the paper's numerics), each panel as [`render_figure`] draws it (its
/// overview, for a sweep with facets), in each of `formats`; nothing is written into the two
/// folders.
pub fn render_side_by_side(
    left: &Path,
    right: &Path,
    out: &Path,
    formats: &[plot::export::Format],
) -> std::io::Result<()> {
    let panel = |root: &Path| -> std::io::Result<String> {
        let spec = read_spec(root)?;
        let facets = spec.facets().map_err(std::io::Error::other)?;
        let mut panels = facets
            .iter()
            .map(|f| {
                Ok(draw_map(&map_dir(root, &facets, f), root, &spec, f, false)?
                    .0
                    .labels)
            })
            .collect::<std::io::Result<Vec<_>>>()?;
        Ok(match unfaceted(&facets) {
            true => panels.remove(0),
            false => plot::tiled(&panels, OVERVIEW_COLUMNS),
        })
    };
    let svg = plot::side_by_side(&[panel(left)?, panel(right)?]);
    plot::export::write_formats(out, &svg, formats)
}
