//! The page's map: the phase diagram's SVG with its data markers and boundary taken out and
//! drawn again over it as interactive elements (the module docs of [`super`]).

use std::collections::BTreeMap;

use super::data::{PagePoint, sig};
use super::escape;
use crate::plot::phase_diagram::{BOUNDARY_INKS, Frame, MARKER_INKS, grid_values};
use crate::plot::svg::hex;
use crate::plot::{PhaseDiagram, PhasePoint, PlotDynamics, contour, render_svg_with_frame};
use crate::spec::refine::Label;
use crate::tables::boundary::Bracket;

/// The map: the figure's SVG without its data markers, the boundary and the interactive
/// markers added on top. Returns the SVG and how many points got a marker.
pub(super) fn map_svg(page: &super::Page) -> (String, usize) {
    let phase: Vec<PhasePoint> = page.points.iter().map(|p| p.phase).collect();
    let (svg, frame) = render_svg_with_frame(&PhaseDiagram {
        axes: page.axes.clone(),
        points: &phase,
        reduced_area: page.reduced_area,
        title: page.title.clone(),
        boundary: page.boundary,
    });
    let mut out = String::with_capacity(svg.len() + 300 * page.points.len());
    out.push_str(&figure_without_overlays(&svg, page.points.len()));
    if !page.boundary.is_empty() {
        out.push_str(&boundary_svg(page.boundary, &phase, &frame));
    }
    let (points, drawn) = points_svg(page.points, &frame);
    out.push_str(&points);
    out.push_str("</svg>\n");
    (out, drawn)
}

/// The figure's SVG up to (without) its closing tag, less every line drawn in a marker or
/// boundary ink (the page draws those itself), its root tagged as the page's map of `n`
/// points.
fn figure_without_overlays(svg: &str, n: usize) -> String {
    let inks: Vec<String> = MARKER_INKS
        .iter()
        .chain(BOUNDARY_INKS.iter())
        .map(|c| format!("\"{}\"", hex(*c)))
        .collect();
    let mut out = String::with_capacity(svg.len());
    for line in svg.lines() {
        if line.starts_with("</svg>") {
            break;
        }
        if inks.iter().any(|ink| line.contains(ink.as_str())) {
            continue;
        }
        if let Some(rest) = line.strip_prefix("<svg ") {
            out.push_str(&format!(
                "<svg id=\"map-svg\" role=\"group\" aria-label=\"{}\" {rest}\n",
                escape(&format!("phase diagram, {n} points"))
            ));
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// The class of a bracket's or contour segment's label: `dynamics`, else `migration`.
fn label_class(label: &str) -> &'static str {
    if label == "dynamics" {
        "dynamics"
    } else {
        "migration"
    }
}

/// The boundary group: a titled segment per bracket shown on the grid, then the contour
/// through them (`plot::contour`), as the figure draws it.
fn boundary_svg(boundary: &[Bracket], phase: &[PhasePoint], frame: &Frame) -> String {
    let mut out = String::from("<g id=\"boundary\">\n");
    let (cas, lambdas) = grid_values(phase);
    for b in boundary {
        if !contour::shown(b, &cas, &lambdas) {
            continue;
        }
        if let Some(segment) = bracket_svg(b, frame) {
            out.push_str(&segment);
        }
    }
    for seg in contour::contour(boundary, &cas, &lambdas) {
        let (p, q) = (frame.pixel(seg.a.0, seg.a.1), frame.pixel(seg.b.0, seg.b.1));
        out.push_str(&format!(
            "<polyline class=\"bcurve b-{}\" points=\"{:.1},{:.1} {:.1},{:.1}\"/>\n",
            label_class(seg.label.name()),
            p.0,
            p.1,
            q.0,
            q.1
        ));
    }
    out.push_str("</g>\n");
    out
}

/// One bracket as a line from its low to its high end with its labels as a tooltip; `None`
/// for a bracket without both ends. Migration and dynamics brackets on one line are drawn
/// 3 px either side of it, so both show.
fn bracket_svg(b: &Bracket, frame: &Frame) -> Option<String> {
    let (a, z) = b.ends()?;
    let shift = if b.label == Label::Dynamics {
        3.0
    } else {
        -3.0
    };
    let off = |p: (f64, f64)| {
        if b.along_y {
            (p.0 + shift, p.1)
        } else {
            (p.0, p.1 + shift)
        }
    };
    let (p, q) = (off(frame.pixel(a.0, a.1)), off(frame.pixel(z.0, z.1)));
    Some(format!(
        "<g class=\"bracket b-{}\" data-label=\"{}\"><title>{}</title>\
         <line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\"/></g>\n",
        label_class(b.label.name()),
        escape(b.label.name()),
        escape(&format!(
            "{}: {} at {} = {} → {} at {}, {} = {}",
            b.label,
            b.label_low.name().replace('_', "-"),
            b.axis,
            sig(b.low),
            b.label_high.name().replace('_', "-"),
            sig(b.high),
            b.fixed_axis,
            sig(b.fixed_value)
        )),
        p.0,
        p.1,
        q.0,
        q.1
    ))
}

/// The points group: a focusable marker per point on the log axes, at its (spread) place,
/// carrying its key and labels for the script. Returns it and how many points it holds.
fn points_svg(points: &[PagePoint], frame: &Frame) -> (String, usize) {
    let mut out = String::from("<g id=\"points\">\n");
    let mut drawn = 0;
    let places = spread(points, &frame.markers);
    let hits = hit_radii(&places);
    // The figure's marker size; where it left them out (a dense map) the page draws them at
    // 0.4 so that a filtered subset still shows, the hover targets doing the rest.
    let scale = if frame.marker_scale > 0.0 {
        frame.marker_scale
    } else {
        0.4
    };
    for (i, ((p, at), hit)) in points.iter().zip(&places).zip(hits).enumerate() {
        let Some((x, y)) = *at else { continue };
        drawn += 1;
        out.push_str(&format!(
            "<g class=\"pt\" id=\"pt-{i}\" data-i=\"{i}\" data-key=\"{}\" data-migration=\"{}\" \
             data-dynamics=\"{}\" data-status=\"{}\" tabindex=\"0\" role=\"button\" \
             aria-label=\"{}\" transform=\"translate({x:.1} {y:.1})\">\
             <circle class=\"halo\" r=\"10\"/>{}<circle class=\"hit\" r=\"{hit:.1}\"/></g>\n",
            escape(p.key()),
            escape(p.get("migration")),
            escape(p.get("dynamics")),
            escape(p.get("status")),
            escape(&format!(
                "{}: {}, {}, {}",
                p.title(),
                p.get("migration"),
                p.get("dynamics"),
                p.get("status")
            )),
            marker_svg(&p.phase, scale),
        ));
    }
    out.push_str("</g>\n");
    (out, drawn)
}

/// The radius (px) of each marker's hover and click target: 10, or half the distance to its
/// nearest neighbour where that is less (at least 1.5), so that no two targets overlap and a
/// dense map (thousands of points, a few pixels apart) still hovers the point under the
/// pointer; the marker shapes themselves take no pointer events (`page.css`). Neighbours are
/// found in buckets of the largest radius' diameter: cost O(points · points per bucket).
fn hit_radii(places: &[Option<(f64, f64)>]) -> Vec<f64> {
    const R: f64 = 10.0;
    let cell = |(x, y): (f64, f64)| {
        (
            (x / (2.0 * R)).floor() as i64,
            (y / (2.0 * R)).floor() as i64,
        )
    };
    let mut buckets: std::collections::HashMap<(i64, i64), Vec<usize>> = Default::default();
    for (i, p) in places.iter().enumerate() {
        if let Some(p) = p {
            buckets.entry(cell(*p)).or_default().push(i);
        }
    }
    places
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let Some((x, y)) = *p else { return R };
            let (cx, cy) = cell((x, y));
            let mut nearest = 2.0 * R;
            for dx in -1..=1 {
                for dy in -1..=1 {
                    for &j in buckets.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                        if let (true, Some((u, v))) = (j != i, places[j]) {
                            nearest = nearest.min((u - x).hypot(v - y));
                        }
                    }
                }
            }
            (0.5 * nearest).clamp(1.5, R)
        })
        .collect()
}

/// Pixel offset of each point's marker: points sharing (Ca, λ) (several starts) are spread
/// 12 px apart horizontally about the true place, in order.
fn spread(points: &[PagePoint], markers: &[Option<(i32, i32)>]) -> Vec<Option<(f64, f64)>> {
    let mut groups: BTreeMap<(i32, i32), Vec<usize>> = BTreeMap::new();
    for (i, m) in markers.iter().enumerate() {
        if let Some(m) = m {
            groups.entry(*m).or_default().push(i);
        }
    }
    let mut out = vec![None; points.len()];
    for (m, members) in groups {
        let n = members.len() as f64;
        for (k, i) in members.into_iter().enumerate() {
            let dx = 12.0 * (k as f64 - 0.5 * (n - 1.0));
            out[i] = Some((m.0 as f64 + dx, m.1 as f64));
        }
    }
    out
}

/// The marker shape, in pixels about (0, 0), as the SVG draws it at `s` times full size
/// (the figure's [`Frame::marker_scale`]): coordinates scaled here rather than by a nested
/// transform, one element fewer per point on a page of thousands.
fn marker_svg(p: &PhasePoint, s: f64) -> String {
    let pts = |v: &[(f64, f64)]| {
        v.iter()
            .map(|(x, y)| format!("{:.1},{:.1}", x * s, y * s))
            .collect::<Vec<_>>()
            .join(" ")
    };
    if p.failed {
        let h = 6.0;
        let cross = [(-h, -h), (h, h), (0.0, 0.0), (-h, h), (h, -h)];
        return format!(r#"<polyline class="mk failed" points="{}"/>"#, pts(&cross));
    }
    match p.dynamics {
        PlotDynamics::Tumbling => format!(r#"<circle class="mk tumbling" r="{:.1}"/>"#, 5.0 * s),
        PlotDynamics::TankTreading => format!(
            r#"<polygon class="mk tank" points="{}"/>"#,
            pts(&[(0.0, -7.0), (6.0, 4.0), (-6.0, 4.0)])
        ),
        PlotDynamics::Undetermined => format!(
            r#"<polyline class="mk undet" points="{}"/>"#,
            pts(&[
                (0.0, -6.0),
                (6.0, 0.0),
                (0.0, 6.0),
                (-6.0, 0.0),
                (0.0, -6.0)
            ])
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::hit_radii;

    #[test]
    fn hover_targets_shrink_to_half_the_spacing_and_never_overlap() {
        // A dense 30 × 30 block 3 px apart, and one point far from it: the block's targets
        // are 1.5 px (half of 3), the lone point's the full 10.
        let mut places: Vec<Option<(f64, f64)>> = (0..900)
            .map(|k| Some((100.0 + 3.0 * (k % 30) as f64, 100.0 + 3.0 * (k / 30) as f64)))
            .collect();
        places.push(Some((500.0, 500.0)));
        places.push(None);
        let r = hit_radii(&places);
        assert!(
            r[..900].iter().all(|&x| (x - 1.5).abs() < 1e-12),
            "{:?}",
            &r[..5]
        );
        assert_eq!(r[900], 10.0);
        // Two points 12 px apart (the spread of two starts): 6 each, touching, not overlapping.
        let r = hit_radii(&[Some((0.0, 0.0)), Some((12.0, 0.0))]);
        assert_eq!(r, vec![6.0, 6.0]);
    }
}
