//! The page's HTML audited without a browser: escaping, one marker per point where the SVG
//! had one, markers on the SVG's own marker positions, the boundary's brackets.

use super::*;
use crate::plot::PlotMigration;
use crate::plot::phase_diagram::render_svg_string;
use std::path::Path;

fn point(
    key: &str,
    ca: &str,
    lambda: &str,
    migration: &str,
    dynamics: &str,
    status: &str,
) -> PagePoint {
    let row: BTreeMap<String, String> = [
        ("key", key),
        ("capillary", ca),
        ("viscosity_ratio", lambda),
        ("migration", migration),
        ("dynamics", dynamics),
        ("status", status),
        ("drift_rate", "-0.0372182869"),
        ("drift_rate_stderr", "0.00324904681"),
        ("tumbling_period", "23.683889159633047"),
        ("final_time", "122.5"),
    ]
    .iter()
    .map(|(k, v)| (k.to_string(), v.to_string()))
    .collect();
    PagePoint {
        phase: PhasePoint {
            x: ca.parse().unwrap_or(f64::NAN),
            y: lambda.parse().unwrap_or(f64::NAN),
            migration: if migration == "inward" {
                PlotMigration::Inward
            } else {
                PlotMigration::Undetermined
            },
            dynamics: if dynamics == "tumbling" {
                PlotDynamics::Tumbling
            } else {
                PlotDynamics::Undetermined
            },
            centred: false,
            failed: status == "failed",
            drift_rate: None,
            round: 0,
        },
        row,
        reason: Some("area error <b>5%</b> & \"worse\"".into()),
        resolution: Some(16),
        duration: Some(250.0),
        figure: true,
    }
}

fn points() -> Vec<PagePoint> {
    vec![
        point("aaaa", "1", "1", "inward", "undetermined", "stopped"),
        point("bbbb", "1", "4", "undetermined", "tumbling", "completed"),
        point("cccc", "10", "4", "undetermined", "undetermined", "failed"),
        // Two starts at one (Ca, λ): two markers, spread apart.
        point("dddd", "10", "10", "outward", "tumbling", "completed"),
        point("eeee", "10", "10", "outward", "tumbling", "completed"),
        // Not on a log axis: listed, no marker.
        point("ffff", "0", "10", "none", "tumbling", "completed"),
    ]
}

fn page_of(points: &[PagePoint], boundary: &[Bracket], title: &str) -> String {
    render_page(&Page {
        title: Some(title.into()),
        base: None,
        axes: Default::default(),
        reduced_area: Some(0.6),
        points,
        boundary,
    })
}

#[test]
fn escaping_covers_markup_and_quotes_and_numbers_keep_four_digits() {
    assert_eq!(
        escape(r#"<a href="x">&'</a>"#),
        "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;"
    );
    assert_eq!(sig(-0.0372182869), "-0.03722");
    assert_eq!(sig(23.683889159633047), "23.68");
    assert_eq!(sig(250.0), "250");
    assert_eq!(sig(-0.00035637285445700134), "-3.564e-4");
    assert_eq!(sig(0.0), "0");
    assert!(!safe_key("../x") && !safe_key("") && safe_key("297b3e8b93e50d29"));

    let mut pts = points();
    pts[0]
        .row
        .insert("migration".into(), "<script>alert(1)</script>".into());
    let page = page_of(&pts, &[], "a <b>bold</b> & \"quoted\" sweep");
    assert!(!page.contains("<script>alert"), "labels are escaped");
    assert!(!page.contains("<b>"), "title and reason are escaped");
    assert!(page.contains("a &lt;b&gt;bold&lt;/b&gt; &amp; &quot;quoted&quot; sweep"));
    // The embedded JSON has no raw markup either: its one `</script>` closes its own tag.
    let data = page.split("id=\"vesphase-data\">").nth(1).unwrap();
    let data = data.split("</script>").next().unwrap();
    assert!(!data.contains('<') && !data.contains('>') && !data.contains('&'));
    let v: serde_json::Value = serde_json::from_str(data).unwrap();
    assert_eq!(v[0]["migration"], "<script>alert(1)</script>");
    assert_eq!(
        v[0]["rows"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r[0] == "reason")
            .unwrap()[2],
        "area error <b>5%</b> & \"worse\""
    );
    // Nothing from outside: no URL of any network scheme (the SVG namespace is a name only).
    let rest = page.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    for scheme in ["http:", "https:", "src=\"//", "href=\"//"] {
        assert!(!rest.contains(scheme), "{scheme} in the page");
    }
}

#[test]
fn every_point_is_listed_and_every_plottable_one_has_one_marker_where_the_svg_had_it() {
    let pts = points();
    let page = page_of(&pts, &[], "t");
    for p in &pts {
        assert_eq!(page.matches(&format!("<tr data-i=\"")).count(), pts.len());
        assert!(
            page.contains(&format!("data-key=\"{}\"", p.key())),
            "{}",
            p.key()
        );
    }
    assert_eq!(page.matches("<g class=\"pt\"").count(), pts.len() - 1);
    assert!(
        !page.contains("data-key=\"ffff\" data-migration"),
        "no marker off the axes"
    );
    assert!(page.contains("5 of 6 points") || page.contains("1 not on the log axes"));
    // The SVG's own markers are gone from the page's map (the page draws its own).
    for ink in MARKER_INKS {
        assert!(!page.contains(&format!("\"{}\"", hex(ink))), "{}", hex(ink));
    }
    // Markers sit where the SVG draws them: the tumbling circle of bbbb.
    let phase: Vec<PhasePoint> = pts.iter().map(|p| p.phase).collect();
    let svg = render_svg_string(&PhaseDiagram {
        axes: Default::default(),
        points: &phase,
        reduced_area: Some(0.6),
        title: Some("t".into()),
        boundary: &[],
    });
    let (_, frame) = render_svg_with_frame(&PhaseDiagram {
        axes: Default::default(),
        points: &phase,
        reduced_area: Some(0.6),
        title: Some("t".into()),
        boundary: &[],
    });
    let (x, y) = frame.markers[1].unwrap();
    assert!(
        svg.contains(&format!("<circle cx=\"{x}\" cy=\"{y}\" r=\"5\"")),
        "{x} {y}"
    );
    assert!(page.contains(&format!("data-key=\"bbbb\"")));
    assert!(page.contains(&format!("translate({:.1} {:.1})", x as f64, y as f64)));
    // The frame's log mapping agrees with plotters' to a pixel.
    for (p, m) in phase.iter().zip(&frame.markers) {
        if let Some((mx, my)) = m {
            let (fx, fy) = frame.pixel(p.x, p.y);
            assert!((fx - *mx as f64).abs() <= 1.0 && (fy - *my as f64).abs() <= 1.0);
        }
    }
    // The two points at one place are 12 px apart about it.
    let (x, y) = frame.markers[3].unwrap();
    assert!(page.contains(&format!("translate({:.1} {:.1})", x as f64 - 6.0, y as f64)));
    assert!(page.contains(&format!("translate({:.1} {:.1})", x as f64 + 6.0, y as f64)));
    // Figures by relative path; the filters offer every label found.
    assert!(page.contains("href=\"points/bbbb/trajectory.svg\""));
    assert!(page.contains("<option value=\"none\">none (1)</option>"));
    assert!(page.contains("<option value=\"tank_treading\">tank-treading (0)</option>"));
    assert!(page.contains("id=\"no-boundary\""));
}

#[test]
fn brackets_become_segments_and_a_line_through_their_midpoints() {
    let dir = std::env::temp_dir().join(format!("vesphase-html-boundary-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("boundary.csv");
    std::fs::write(
        &path,
        "axis,fixed_axis,fixed_value,label,low,high,label_low,label_high,extra\n\
         viscosity_ratio,capillary,1,migration,4,10,inward,outward,x\n\
         viscosity_ratio,capillary,10,migration,4,10,inward,outward,x\n\
         capillary,viscosity_ratio,4,dynamics,1,10,tumbling,tank_treading,x\n\
         viscosity_ratio,capillary,oops,migration,1,4,inward,outward,x\n",
    )
    .unwrap();
    let b = read_boundary(&path).unwrap();
    assert_eq!(b.len(), 3, "the row with a bad number is skipped");
    assert_eq!(read_boundary(&dir.join("none.csv")).unwrap(), vec![]);
    std::fs::remove_dir_all(&dir).unwrap();
    let page = page_of(&points(), &b, "t");
    assert_eq!(page.matches("<g class=\"bracket b-migration\"").count(), 2);
    assert_eq!(page.matches("<g class=\"bracket b-dynamics\"").count(), 1);
    assert_eq!(
        page.matches("<polyline class=\"bcurve b-migration\"")
            .count(),
        1
    );
    assert!(page.contains("id=\"f-boundary\" checked"));
    assert!(
        page.contains("migration: inward at viscosity_ratio = 4 → outward at 10, capillary = 10")
    );
}

/// Copies a folder tree.
fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            copy_tree(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

#[test]
fn the_fixture_sweep_gives_a_page_and_a_figure_per_point_and_new_columns_are_used() {
    let fixture = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/sweep-page");
    let root = std::env::temp_dir().join(format!("vesphase-html-page-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    copy_tree(&fixture, &root);
    // summary.csv gains columns: `points` (used when set, else summary.json's) and others.
    let csv = std::fs::read_to_string(root.join("summary.csv")).unwrap();
    let mut lines: Vec<String> = Vec::new();
    for (i, l) in csv.lines().enumerate() {
        lines.push(match i {
            0 => format!("{l},points,centred_time"),
            1 => format!("{l},32,4.5"),
            _ => format!("{l},,"),
        });
    }
    std::fs::write(root.join("summary.csv"), lines.join("\n") + "\n").unwrap();
    let points = read_points(&root).unwrap();
    assert_eq!(points.len(), 9);
    assert_eq!(points[0].resolution, Some(32));
    assert!(points[1..].iter().all(|p| p.resolution == Some(16)));
    let stopped = points
        .iter()
        .find(|p| p.get("status") == "stopped")
        .unwrap();
    assert!(
        stopped
            .reason
            .as_deref()
            .unwrap()
            .starts_with("labels settled")
    );

    let page = write_page(&root, Some(0.6), Some("sweep-page (9 points)".into())).unwrap();
    let html = std::fs::read_to_string(&page).unwrap();
    for p in &points {
        assert!(
            html.contains(&format!("data-key=\"{}\" data-migration", p.key())),
            "{}",
            p.key()
        );
        let fig = root.join("points").join(p.key()).join(POINT_FIGURE);
        let svg = std::fs::read_to_string(&fig).unwrap();
        let (stamp, drawing) = svg.split_once('\n').unwrap();
        assert!(
            stamp.starts_with("<!-- vesphase point figure sha256:")
                && drawing.starts_with("<svg")
                && svg.contains("streamlines"),
            "{}",
            fig.display()
        );
    }
    assert!(html.contains("N = 32 nodes"));
    assert!(html.len() < 200_000, "{} bytes", html.len());

    // A figure whose first line records its inputs is kept; one whose inputs changed is drawn
    // again (figures::write_point_figure).
    let dir = |k: usize| root.join("points").join(points[k].key());
    let stamp_of = |k: usize| {
        let svg = std::fs::read_to_string(dir(k).join(POINT_FIGURE)).unwrap();
        svg.split_once('\n').unwrap().0.to_string()
    };
    let (kept, changed) = (stamp_of(0), stamp_of(1));
    std::fs::write(dir(0).join(POINT_FIGURE), format!("{kept}\nkept as it was")).unwrap();
    std::fs::write(dir(1).join(POINT_FIGURE), format!("{changed}\nout of date")).unwrap();
    let mut trajectory = std::fs::read(dir(1).join("trajectory.csv")).unwrap();
    trajectory.extend_from_slice(b"\n");
    std::fs::write(dir(1).join("trajectory.csv"), trajectory).unwrap();
    write_page(&root, Some(0.6), Some("sweep-page (9 points)".into())).unwrap();
    let read = |k: usize| std::fs::read_to_string(dir(k).join(POINT_FIGURE)).unwrap();
    assert_eq!(read(0), format!("{kept}\nkept as it was"));
    assert!(read(1).contains("streamlines") && stamp_of(1) != changed);
    let _ = std::fs::remove_dir_all(&root);
}
