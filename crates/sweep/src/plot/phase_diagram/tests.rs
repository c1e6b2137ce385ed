//! The phase diagram's SVG audited: ranges, ticks, regions, one marker per point.

use super::*;
use crate::spec::refine::Label;

fn pt(ca: f64, lambda: f64, m: PlotMigration, d: PlotDynamics) -> PhasePoint {
    PhasePoint {
        x: ca,
        y: lambda,
        migration: m,
        dynamics: d,
        centred: false,
        failed: false,
        drift_rate: None,
        round: 0,
    }
}

/// 3 Ca × 3 λ: tank-treading/inward at low λ, tumbling/outward at high λ, one fully
/// undetermined point and one failed run. Markers: 4 triangles, 3 circles, 1 square, 1 ×.
fn fixture() -> Vec<PhasePoint> {
    use PlotDynamics::*;
    use PlotMigration::*;
    let mut failed = pt(10.0, 10.0, Outward, Tumbling);
    failed.failed = true;
    vec![
        pt(0.1, 1.0, Inward, TankTreading),
        pt(0.1, 3.0, Outward, Tumbling),
        pt(0.1, 10.0, Outward, Tumbling),
        pt(1.0, 1.0, Inward, TankTreading),
        pt(
            1.0,
            3.0,
            PlotMigration::Undetermined,
            PlotDynamics::Undetermined,
        ),
        pt(1.0, 10.0, Outward, Tumbling),
        pt(10.0, 1.0, Inward, TankTreading),
        pt(10.0, 3.0, Inward, TankTreading),
        failed,
    ]
}

/// The value of `name="…"` in one SVG element line.
fn attr<'s>(line: &'s str, name: &str) -> Option<&'s str> {
    let key = format!(" {name}=\"");
    let start = line.find(&key)? + key.len();
    let len = line[start..].find('"')?;
    Some(&line[start..start + len])
}

/// Elements `<tag …>` whose `colour_attr` is `ink` (plotters writes one element per line).
fn count(svg: &str, tag: &str, colour_attr: &str, ink: RGBColor) -> usize {
    let hex = format!("#{:02X}{:02X}{:02X}", ink.0, ink.1, ink.2);
    let open = format!("<{tag} ");
    svg.lines()
        .filter(|l| l.starts_with(&open) && attr(l, colour_attr) == Some(hex.as_str()))
        .count()
}

/// Whether `ink` appears anywhere in the SVG.
fn ink_used(svg: &str, ink: RGBColor) -> usize {
    let hex = format!("\"#{:02X}{:02X}{:02X}\"", ink.0, ink.1, ink.2);
    svg.matches(&hex).count()
}

/// The text content of every `<text>` element.
fn texts(svg: &str) -> Vec<String> {
    let lines: Vec<&str> = svg.lines().collect();
    lines
        .windows(2)
        .filter(|w| w[0].starts_with("<text "))
        .map(|w| w[1].to_string())
        .collect()
}

/// (circles, triangles, squares, crosses) drawn with the data-marker inks, after checking
/// that those inks occur nowhere else.
fn markers(svg: &str) -> (usize, usize, usize, usize) {
    let c = count(svg, "circle", "fill", INK_TUMBLING);
    let t = count(svg, "polygon", "fill", INK_TANK_TREADING);
    let s = count(svg, "polyline", "stroke", INK_UNDETERMINED);
    let x = count(svg, "polyline", "stroke", INK_FAILED);
    assert_eq!(ink_used(svg, INK_TUMBLING), c);
    assert_eq!(ink_used(svg, INK_TANK_TREADING), t);
    assert_eq!(ink_used(svg, INK_UNDETERMINED), s);
    assert_eq!(ink_used(svg, INK_FAILED), x);
    (c, t, s, x)
}

#[test]
fn fixture_svg_has_labels_legend_title_and_one_marker_per_point() {
    let points = fixture();
    let diagram = PhaseDiagram {
        axes: Default::default(),
        points: &points,
        reduced_area: Some(0.6),
        title: None,
        boundary: &[],
    };
    let svg = render_svg_string(&diagram);
    assert!(svg.starts_with("<svg "), "{}", &svg[..80]);
    assert!(svg.trim_end().ends_with("</svg>"));
    let texts = texts(&svg);
    for want in [X_LABEL, Y_LABEL, "Phase diagram, reduced area ν = 0.60"] {
        assert!(texts.iter().any(|t| t == want), "missing text {want:?}");
    }
    for entry in LEGEND_ENTRIES {
        assert_eq!(
            texts.iter().filter(|t| *t == entry).count(),
            1,
            "legend entry {entry:?}"
        );
    }
    // Log ticks: decades on Ca ∈ [0.077, 13], 1-2-5 on λ ∈ [0.77, 13].
    for tick in ["0.1", "1", "10", "2", "5"] {
        assert!(texts.iter().any(|t| t == tick), "missing tick {tick}");
    }
    assert!(!texts.iter().any(|t| t.contains("0000")), "{texts:?}");
    // Exactly one marker per point, with the right shape per label.
    assert_eq!(markers(&svg), (3, 4, 1, 1));
    // Regions: both colours are present (inward and outward data exist).
    let inward = format!("#{:02X}{:02X}{:02X}", INWARD.0, INWARD.1, INWARD.2);
    let outward = format!("#{:02X}{:02X}{:02X}", OUTWARD.0, OUTWARD.1, OUTWARD.2);
    assert!(svg.lines().filter(|l| l.starts_with("<rect ")).count() > 2 * GRID_CELLS);
    assert!(svg.contains(&inward) && svg.contains(&outward));

    // A fresh folder of this process, not a fixed path every run (and every user) shares.
    let dir = std::env::temp_dir().join(format!("vesphase-phase-fixture-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("phase-fixture.svg");
    render_svg(&diagram, &path).unwrap();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), svg);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn custom_title_keeps_reduced_area() {
    let points = fixture();
    let svg = render_svg_string(&PhaseDiagram {
        axes: Default::default(),
        points: &points,
        reduced_area: Some(0.75),
        title: Some("Taylor–Green sweep".to_string()),
        boundary: &[],
    });
    let want = "Taylor–Green sweep, reduced area ν = 0.75";
    assert!(texts(&svg).iter().any(|t| t == want));
}

#[test]
fn single_point_renders_one_marker_in_a_sensible_range() {
    let points = [pt(2.0, 5.0, PlotMigration::Inward, PlotDynamics::Tumbling)];
    let svg = render_svg_string(&PhaseDiagram {
        axes: Default::default(),
        points: &points,
        reduced_area: Some(0.6),
        title: None,
        boundary: &[],
    });
    assert_eq!(markers(&svg), (1, 0, 0, 0));
    let (lo, hi) = axis_range([2.0].into_iter());
    assert!(lo < 2.0 && 2.0 < hi);
    assert!(((hi / lo).log10() - 1.0).abs() < 1e-12, "one decade");
    let (ticks, _) = log_ticks(lo, hi);
    assert!(ticks.len() >= 3, "{ticks:?}");
    // The whole plotting area is one region: the point's.
    let grid = region_grid(&place(&points), (lo, hi), (lo, hi), 8);
    assert!(grid.iter().flatten().all(|&r| r == Region::Inward));
}

#[test]
fn empty_and_unplottable_points_render_without_markers() {
    let bad = [
        pt(0.0, 1.0, PlotMigration::Inward, PlotDynamics::Tumbling),
        pt(1.0, f64::NAN, PlotMigration::Inward, PlotDynamics::Tumbling),
        pt(
            -1.0,
            2.0,
            PlotMigration::Outward,
            PlotDynamics::TankTreading,
        ),
    ];
    for points in [&bad[..], &[]] {
        let svg = render_svg_string(&PhaseDiagram {
            axes: Default::default(),
            points,
            reduced_area: Some(0.6),
            title: None,
            boundary: &[],
        });
        assert_eq!(markers(&svg), (0, 0, 0, 0));
        let texts = texts(&svg);
        assert!(LEGEND_ENTRIES.iter().all(|e| texts.iter().any(|t| t == e)));
    }
}

#[test]
fn ranges_pad_by_1_3_and_widen_a_single_value_to_a_decade() {
    let (lo, hi) = axis_range([0.01, 80.0].into_iter());
    assert!((lo - 0.01 / 1.3).abs() < 1e-15 && (hi - 80.0 * 1.3).abs() < 1e-9);
    // Several values keep their padded range, however narrow (ν from 0.6 to 0.9).
    let (lo, hi) = axis_range([0.6, 0.9].into_iter());
    assert!((lo - 0.6 / 1.3).abs() < 1e-12 && (hi - 0.9 * 1.3).abs() < 1e-12);
    let (lo, hi) = axis_range([2.0].into_iter());
    assert!(((hi / lo).log10() - 1.0).abs() < 1e-12);
    assert!((lo * hi - 4.0).abs() < 1e-12, "centred on the value");
}

#[test]
fn log_ticks_are_decades_or_1_2_5_with_clean_labels() {
    let (bold, light) = log_ticks(0.01 / 1.3, 100.0 * 1.3);
    let labels: Vec<String> = bold.iter().map(|&v| format_tick(v)).collect();
    assert_eq!(labels, ["0.01", "0.1", "1", "10", "100"]);
    // 2…9 × 10^k for the four full decades, plus 0.008 and 0.009 below 0.01.
    assert_eq!(light.len(), 4 * 8 + 2);
    assert!(light.iter().all(|v| !bold.contains(v)));
    let (bold, _) = log_ticks(0.77, 13.0);
    let labels: Vec<String> = bold.iter().map(|&v| format_tick(v)).collect();
    assert_eq!(labels, ["1", "2", "5", "10"]);
    assert_eq!(format_tick(0.3), "0.3");
    assert_eq!(format_tick(1e-5), "1e-5");
    assert_eq!(format_tick(2e6), "2e6");
}

#[test]
fn regions_follow_the_nearest_point_in_normalised_log_space() {
    // Ca spans 4 decades, λ one: normalisation makes both axes weigh the same.
    let points = place(&[
        pt(0.01, 1.0, PlotMigration::Inward, PlotDynamics::TankTreading),
        pt(100.0, 10.0, PlotMigration::Outward, PlotDynamics::Tumbling),
        PhasePoint {
            failed: true,
            ..pt(
                100.0,
                1.0,
                PlotMigration::Inward,
                PlotDynamics::TankTreading,
            )
        },
    ]);
    let (xr, yr) = ((0.01, 100.0), (1.0, 10.0));
    let g = region_grid(&points, xr, yr, 10);
    assert_eq!(g[0][0], Region::Inward); // bottom-left
    assert_eq!(g[9][9], Region::Outward); // top-right
    assert_eq!(g[0][9], Region::Neutral); // bottom-right: the failed run
    let e = edges(xr.0, xr.1, 10);
    assert_eq!((e[0], e[10]), (0.01, 100.0));
    assert!(e.windows(2).all(|w| w[0] < w[1]));
}

#[test]
fn render_svg_replaces_the_file_and_leaves_no_temporary() {
    let dir = std::env::temp_dir().join(format!("vesphase-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("phase.svg");
    std::fs::write(&path, "old").unwrap();
    let points = fixture();
    let diagram = PhaseDiagram {
        axes: Default::default(),
        points: &points,
        reduced_area: Some(0.6),
        title: None,
        boundary: &[],
    };
    render_svg(&diagram, &path).unwrap();
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        render_svg_string(&diagram)
    );
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, ["phase.svg"]);
    assert!(render_svg(&diagram, &dir.join("missing/phase.svg")).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn boundary_brackets_centred_rings_and_the_no_migration_region_are_drawn() {
    let mut points = fixture();
    points[0].centred = true;
    points[1].migration = PlotMigration::None;
    let bracket = |ca: f64, low: f64, high: f64| Bracket {
        axis: "viscosity_ratio".into(),
        fixed_axis: "capillary".into(),
        fixed_value: ca,
        label: Label::Dynamics,
        low,
        high,
        label_low: decided("tank_treading"),
        label_high: decided("tumbling"),
        start: 0,
        along_y: true,
    };
    // Along Ca at λ = 3, tumbling at Ca = 0.1 and tank-treading at 10, the undetermined
    // point at Ca = 1 stepped over: its crossing (Ca = 1) and the one along λ at Ca = 1
    // (λ = √30) share the cell [1, 10] × [3, 10], so the contour joins them.
    let along_ca = Bracket {
        axis: "capillary".into(),
        fixed_axis: "viscosity_ratio".into(),
        fixed_value: 3.0,
        low: 0.1,
        high: 10.0,
        label_low: decided("tumbling"),
        label_high: decided("tank_treading"),
        along_y: false,
        ..bracket(0.0, 0.0, 0.0)
    };
    let boundary = [bracket(0.1, 1.0, 3.0), bracket(1.0, 3.0, 10.0), along_ca];
    let svg = render_svg_string(&PhaseDiagram {
        axes: Default::default(),
        points: &points,
        reduced_area: Some(0.6),
        title: None,
        boundary: &boundary,
    });
    // One ring, three bars and one contour segment, in their own inks.
    assert_eq!(count(&svg, "circle", "stroke", INK_CENTRED), 1);
    assert_eq!(count(&svg, "polyline", "stroke", BOUNDARY_INKS[1]), 4);
    assert_eq!(count(&svg, "polyline", "stroke", BOUNDARY_INKS[0]), 0);
    let words = texts(&svg);
    assert!(words.iter().any(|t| t == "dynamics boundary"), "{words:?}");
    assert!(
        !words.iter().any(|t| t == "migration boundary"),
        "{words:?}"
    );
    // The no-net-migration region shows, in its own fill.
    assert!(ink_used(&svg, NO_MIGRATION) > 0, "no amber region");
    // No boundary, no boundary legend.
    let plain = render_svg_string(&PhaseDiagram {
        axes: Default::default(),
        points: &points,
        reduced_area: Some(0.6),
        title: None,
        boundary: &[],
    });
    assert_eq!(count(&plain, "polyline", "stroke", BOUNDARY_INKS[1]), 0);
    assert!(!texts(&plain).iter().any(|t| t.ends_with("boundary")));
}

/// A label's decided value by its name.
fn decided(name: &str) -> crate::spec::refine::Decided {
    use crate::spec::refine::{Decided, Label};
    Decided::parse(Label::Dynamics, name)
        .or(Decided::parse(Label::Migration, name))
        .expect("a decided label")
}
