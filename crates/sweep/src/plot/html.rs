//! `phase-diagram.html`: the phase diagram as one self-contained page (inline SVG, CSS and
//! script; nothing fetched, opens from the file system), written by `vesphase plot` beside
//! `phase-diagram.svg`, with every point's trajectory figure (`points/<key>/trajectory.svg`,
//! [`super::point_figure`]).
//!
//! The map is [`render_svg_with_frame`](super::render_svg_with_frame)'s SVG with its data markers taken out (they are the
//! only elements in [`MARKER_INKS`](super::phase_diagram::MARKER_INKS)) and drawn again, same shapes and places, as focusable
//! groups `<g class="pt" tabindex="0" data-key=…>`; `phase-diagram.svg` itself is untouched.
//! On the page:
//!
//! * hovering or focusing a point shows its Ca, λ, labels, drift rate, its corrected standard
//!   error and significance, the later half's rate, the rate threshold,
//!   inclination / tumbling period / tank-treading frequency, status and why it stopped, the
//!   resolution N it finished at (summary.csv's `points` column when there is one, else
//!   `scene.resolution.points` of its `summary.json`), key and folder;
//! * clicking it (or Enter / Space on a focused point, or a row of the list below the map)
//!   shows the same beside the map with its trajectory figure (`<img>` by relative path);
//! * filters show one migration or dynamics label only and hide failed points;
//! * the regime boundary from `boundary.csv`, when there is one, is drawn on the map: each
//!   bracket as a segment from `low` to `high` along its `axis` at `fixed_value`, the brackets
//!   of one label joined through their geometric midpoints.
//!
//! Every value from the results goes through [`escape`] (or, for the embedded point data,
//! JSON with `<`, `>` and `&` escaped, read by the script as text only).

mod data;
mod figures;
mod map;

pub use crate::tables::boundary::{Bracket, read_boundary};
pub use data::{POINT_FIGURE, PagePoint, read_points, sig};
pub use figures::write_point_figure;

use std::collections::BTreeSet;
use std::io;
use std::path::{Path, PathBuf};

use super::svg::{num, wrap_words};
use crate::atomic::write_bytes_atomic;
use data::safe_key;
use map::map_svg;
// What the tests (`use super::*`) draw and audit the page with.
#[cfg(test)]
use {
    super::phase_diagram::MARKER_INKS,
    super::svg::hex,
    super::{PhaseDiagram, PhasePoint, PlotDynamics, render_svg_with_frame},
    std::collections::BTreeMap,
};

/// The page's file name in a sweep's results folder.
pub const PAGE: &str = "phase-diagram.html";

/// HTML-escapes text for element content and quoted attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// Everything the page shows.
#[derive(Debug, Clone)]
pub struct Page<'a> {
    /// Title as the SVG's (without the reduced area).
    pub title: Option<String>,
    /// The results root relative to the page (`../../` for a facet's page), which the page's
    /// links to the points' folders are relative to; `None` for a page at the root.
    pub base: Option<&'a str>,
    /// The map's axes.
    pub axes: super::PlotAxes,
    /// As [`PhaseDiagram::reduced_area`](super::PhaseDiagram::reduced_area).
    pub reduced_area: Option<f64>,
    pub points: &'a [PagePoint],
    pub boundary: &'a [Bracket],
}

/// Known labels of each filter (others found in the data are added after them).
const MIGRATIONS: [&str; 4] = ["inward", "outward", "none", "undetermined"];
const DYNAMICS: [&str; 3] = ["tumbling", "tank_treading", "undetermined"];

/// Options of a filter: "all", the known labels, then any other label in the data.
fn filter_select(id: &str, name: &str, known: &[&str], points: &[PagePoint], col: &str) -> String {
    let mut labels: Vec<String> = known.iter().map(|s| s.to_string()).collect();
    let seen: BTreeSet<String> = points.iter().map(|p| p.get(col).to_string()).collect();
    for s in seen {
        if !s.is_empty() && !labels.contains(&s) {
            labels.push(s);
        }
    }
    let mut out = format!(
        "<label>{} <select id=\"{id}\"><option value=\"\">all</option>",
        escape(name)
    );
    for l in labels {
        let n = points.iter().filter(|p| p.get(col) == l).count();
        out.push_str(&format!(
            "<option value=\"{}\">{} ({n})</option>",
            escape(&l),
            escape(&l.replace('_', "-"))
        ));
    }
    out.push_str("</select></label>\n");
    out
}

/// The point data the script reads: JSON with `<`, `>`, `&` escaped (safe inside `<script>`).
fn data_json(points: &[PagePoint]) -> String {
    let v: Vec<serde_json::Value> = points
        .iter()
        .map(|p| {
            serde_json::json!({
                "key": p.key(),
                "title": p.title(),
                "migration": p.get("migration"),
                "dynamics": p.get("dynamics"),
                "status": p.get("status"),
                "folder": p.folder(),
                "figure": p.figure_path(),
                "summary": safe_key(p.key()).then(|| format!("points/{}/summary.json", p.key())),
                "rows": p.details().into_iter().map(|(f, l, v)| [f.to_string(), l.to_string(), v]).collect::<Vec<_>>(),
            })
        })
        .collect();
    serde_json::to_string(&v)
        .expect("JSON of strings does not fail")
        .replace('&', "\\u0026")
        .replace('<', "\\u003c")
        .replace('>', "\\u003e")
}

const STYLE: &str = include_str!("html/page.css");
const SCRIPT: &str = include_str!("html/page.js");

/// The page as one HTML document: head, header, filters, then the map and the list of points
/// beside the selected point's detail, then the point data and the script.
pub fn render_page(page: &Page) -> String {
    let (map, drawn) = map_svg(page);
    let title = super::phase_diagram::full_title(page.title.as_deref(), page.reduced_area);
    let n = page.points.len();
    let mut h = String::with_capacity(map.len() + 4000 + 1500 * n);
    h.push_str(&page_head(&title, page.base));
    h.push_str(&page_header(&title, page.points, drawn));
    h.push_str(&filters_form(page));
    // Left: the map and, under it, the list; right: the selected point.
    h.push_str("<main class=\"layout\">\n<div class=\"left\">\n<section id=\"map\">\n");
    h.push_str(&map);
    h.push_str("<div id=\"tip\" role=\"tooltip\" hidden></div>\n</section>\n");
    h.push_str(&point_list(page.points));
    h.push_str("</div>\n");
    h.push_str(
        "<aside id=\"detail\" aria-live=\"polite\"><p class=\"hint\">Click a point (or focus it \
         with Tab and press Enter) to show its trajectory figure here.</p></aside>\n</main>\n",
    );
    h.push_str(&format!(
        "<script type=\"application/json\" id=\"vesphase-data\">{}</script>\n",
        data_json(page.points)
    ));
    h.push_str(&format!("<script>\n{SCRIPT}</script>\n</body>\n</html>\n"));
    h
}

/// The document's start to `<body>`: metadata, no favicon request (there is none to fetch
/// from the file system), the base of the links (a facet's page), the title and the style.
fn page_head(title: &str, base: Option<&str>) -> String {
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
    h.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
    h.push_str("<link rel=\"icon\" href=\"data:,\">\n");
    if let Some(base) = base {
        h.push_str(&format!("<base href=\"{}\">\n", escape(base)));
    }
    h.push_str(&format!("<title>{}</title>\n", escape(title)));
    h.push_str(&format!("<style>\n{STYLE}</style>\n</head>\n<body>\n"));
    h
}

/// The heading and the line under it: how many points (failed, and off the log axes where
/// `drawn` falls short), how to use the page, and what the colours and markers mean.
fn page_header(title: &str, points: &[PagePoint], drawn: usize) -> String {
    let n = points.len();
    let failed = points
        .iter()
        .filter(|p| p.get("status") == "failed")
        .count();
    format!(
        "<header><h1>{}</h1>\n<p class=\"sub\">{n} points ({failed} failed{}) from <code>summary.csv</code>; \
         hover or Tab to a point for its numbers, click it (or Enter) for its trajectory. \
         Cells: blue inward, orange outward, purple no net migration, grey undetermined or \
         failed; markers: ● tumbling, ▲ tank-treading, ◇ dynamics undetermined, \
         <span class=\"red\">×</span> failed; the drift rates are in \
         <a href=\"drift-rate.svg\">drift-rate.svg</a>.</p>\n</header>\n",
        escape(title),
        if drawn < n {
            format!(", {} not on the log axes", n - drawn)
        } else {
            String::new()
        }
    )
}

/// The filters: migration and dynamics labels, hiding failed points, the boundary's switch
/// (or why there is none), and how many points are shown.
fn filters_form(page: &Page) -> String {
    let n = page.points.len();
    let mut h = String::from("<form id=\"filters\" onsubmit=\"return false\">\n");
    h.push_str(&filter_select(
        "f-migration",
        "migration",
        &MIGRATIONS,
        page.points,
        "migration",
    ));
    h.push_str(&filter_select(
        "f-dynamics",
        "dynamics",
        &DYNAMICS,
        page.points,
        "dynamics",
    ));
    h.push_str("<label><input type=\"checkbox\" id=\"f-hide-failed\"> hide failed</label>\n");
    if page.boundary.is_empty() {
        h.push_str("<span class=\"note\" id=\"no-boundary\">no <code>boundary.csv</code>: no regime boundary drawn</span>\n");
    } else {
        h.push_str(&format!(
            "<label><input type=\"checkbox\" id=\"f-boundary\" checked> regime boundary \
             ({} brackets from <code>boundary.csv</code>: <span class=\"bm\">━</span> migration, \
             <span class=\"bd\">╍</span> dynamics)</label>\n",
            page.boundary.len()
        ));
    }
    h.push_str(&format!(
        "<output id=\"shown\">{n} of {n} points shown</output>\n</form>\n"
    ));
    h
}

/// The list of points under the map, a row each, linking every figure and folder.
fn point_list(points: &[PagePoint]) -> String {
    let mut h = String::from(
        "<section id=\"list\"><h2>Points</h2>\n<table id=\"point-list\">\n<thead><tr>\
        <th>Ca</th><th>λ</th><th>migration</th><th>dynamics</th><th>drift (R per time unit)</th>\
        <th>status</th><th>N</th><th>figure</th><th>folder</th></tr></thead>\n<tbody>\n",
    );
    for (i, p) in points.iter().enumerate() {
        h.push_str(&point_row(i, p));
    }
    h.push_str("</tbody>\n</table>\n</section>\n");
    h
}

/// Row `i` of the list: the point's parameters, labels, drift, status, N and links.
fn point_row(i: usize, p: &PagePoint) -> String {
    let field = detail_field(p);
    let figure = match p.figure_path() {
        Some(f) => format!("<a href=\"{0}\">{1}</a>", escape(&f), POINT_FIGURE),
        None => "—".into(),
    };
    let folder = if safe_key(p.key()) {
        format!("<a href=\"{0}\">{0}</a>", escape(&p.folder()))
    } else {
        escape(&p.folder())
    };
    format!(
        "<tr data-i=\"{i}\" data-key=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
         <td>{}</td><td>{}</td><td>{}</td><td>{figure}</td><td>{folder}</td></tr>\n",
        escape(p.key()),
        escape(&field("capillary")),
        escape(&field("viscosity_ratio")),
        escape(&field("migration")),
        escape(&field("dynamics")),
        escape(&p.drift_text()),
        escape(&field("status")),
        p.resolution
            .map(|n| n.to_string())
            .unwrap_or_else(|| "—".into()),
    )
}

/// The value of a point's detail row by its field name ([`PagePoint::details`]); empty for
/// a field it does not show.
fn detail_field(p: &PagePoint) -> impl Fn(&str) -> String {
    let d = p.details();
    move |f: &str| {
        d.iter()
            .find(|r| r.0 == f)
            .map(|r| r.2.clone())
            .unwrap_or_default()
    }
}

/// The caption of a point's figure: its parameters, start, labels, status, time and N; its
/// drift and dynamics numbers; and why it stopped, wrapped at about 125 characters, six
/// lines at most.
pub(crate) fn point_caption(p: &PagePoint) -> Vec<String> {
    let field = detail_field(p);
    let mut caption = vec![format!(
        "{}{}: {}, {} ({}, {}, {})",
        p.title(),
        match (p.num("center_x"), p.num("center_y")) {
            (Some(x), Some(y)) => format!(", start ({}, {})", num(x), num(y)),
            _ => String::new(),
        },
        field("migration"),
        field("dynamics"),
        field("status"),
        field("time"),
        field("resolution"),
    )];
    let mut second = vec![format!("drift {} R per time unit", p.drift_text())];
    for f in ["inclination", "tumbling_period", "tank_treading_frequency"] {
        let v = field(f);
        if !v.is_empty() && v != "—" {
            second.push(format!("{} {v}", f.replace('_', " ")));
        }
    }
    caption.push(second.join("; "));
    if let Some(reason) = &p.reason {
        let mut lines = wrap_words(reason.split_whitespace(), 125);
        // Up to six lines (the figure's header grows with them): an extended run's reasons
        // name both labels and the horizon; longer ones end in " …".
        if lines.len() > 6 {
            lines.truncate(6);
            lines[5].push_str(" …");
        }
        caption.extend(lines);
    }
    caption
}

/// `vesphase plot`'s page: every point's trajectory figure, then `phase-diagram.html` from
/// `summary.csv`, the points' folders and `boundary.csv` (when there is one); returns its
/// path. `title` and `reduced_area` as for the SVG.
pub fn write_page(
    root: &Path,
    reduced_area: Option<f64>,
    title: Option<String>,
) -> io::Result<PathBuf> {
    write_page_from(
        root,
        root,
        &super::PlotAxes::default(),
        reduced_area,
        title,
        true,
    )
}

/// [`write_page`] of the table in `table_dir` (a facet's `facets/<label>/`, two levels below
/// `root`), written there, its links resolved against `root`; the points' figures drawn
/// (where missing or out of date) and linked only when `point_figures`.
pub fn write_page_from(
    table_dir: &Path,
    root: &Path,
    axes: &super::PlotAxes,
    reduced_area: Option<f64>,
    title: Option<String>,
    point_figures: bool,
) -> io::Result<PathBuf> {
    let mut points = data::read_points_from(table_dir, root, axes)?;
    if point_figures {
        figures::write_point_figures(root, &mut points)?;
    }
    let boundary = crate::tables::boundary::read_boundary_on(
        &table_dir.join("boundary.csv"),
        (&axes.x, &axes.y),
    )?;
    let base = (table_dir != root).then(|| {
        let depth = table_dir
            .strip_prefix(root)
            .map_or(2, |rel| rel.components().count());
        "../".repeat(depth)
    });
    let html = render_page(&Page {
        title,
        base: base.as_deref(),
        axes: axes.clone(),
        reduced_area,
        points: &points,
        boundary: &boundary,
    });
    let out = table_dir.join(PAGE);
    write_bytes_atomic(&out, html.as_bytes())?;
    Ok(out)
}

#[cfg(test)]
mod tests;
