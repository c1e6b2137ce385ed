//! The phase diagram's SVG audited: ranges, ticks, cells, one marker per point, and a legend
//! entry for every class of mark drawn (read from the SVG's elements and inks).

use super::*;
use crate::plot::svg::ticks::{format_tick, log_ticks};
use crate::spec::refine::Label;

/// A diagram of `points` with nothing else: default axes, no ν, no title, no boundary.
fn plain(points: &[PhasePoint]) -> PhaseDiagram<'_> {
    PhaseDiagram {
        axes: Default::default(),
        points,
        reduced_area: None,
        title: None,
        boundary: &[],
    }
}

/// The labels figure's legend rows, markers drawn.
const LEGEND: [&str; 9] = [
    "inward",
    "outward",
    "no net migration",
    "undetermined or failed",
    "tumbling",
    "tank-treading",
    "dynamics undetermined",
    "ended at the centre",
    "failed run",
];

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
/// undetermined point and one failed run. Markers: 4 triangles, 3 circles, 1 diamond, 1 ×.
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
    for entry in LEGEND {
        assert_eq!(
            texts.iter().filter(|t| *t == entry).count(),
            1,
            "legend entry {entry:?}"
        );
    }
    // Ticks at the grid's values: Ca 0.1, 1, 10 and λ 1, 3, 10.
    for tick in ["0.1", "1", "10", "3"] {
        assert!(texts.iter().any(|t| t == tick), "missing tick {tick}");
    }
    assert!(!texts.iter().any(|t| t.contains("0000")), "{texts:?}");
    // Exactly one marker per point, with the right shape per label.
    assert_eq!(markers(&svg), (3, 4, 1, 1));
    // Cells: one filled polygon per point, by migration (4 inward, 3 outward, the
    // undetermined point's and the failed run's grey).
    let cells = |k: usize| count(&svg, "polygon", "fill", CELL_INKS[k]);
    assert_eq!((cells(0), cells(1), cells(2), cells(3)), (4, 3, 0, 2));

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
    // The whole plotting area is one cell: the point's.
    assert_eq!(count(&svg, "polygon", "fill", CELL_INKS[0]), 1);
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
        assert!(LEGEND.iter().all(|e| texts.iter().any(|t| t == e)));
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
fn a_failed_runs_cell_is_grey_whatever_its_labels() {
    let points = [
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
    ];
    let svg = render_svg_string(&plain(&points));
    let cells = |k: usize| count(&svg, "polygon", "fill", CELL_INKS[k]);
    assert_eq!((cells(0), cells(1), cells(3)), (1, 1, 1));
    assert_eq!(markers(&svg), (1, 1, 0, 1));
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
    // One ring and the dashed dynamics contour (no bars), in their own inks.
    assert_eq!(count(&svg, "circle", "stroke", INK_CENTRED), 1);
    assert!(
        count(&svg, "polyline", "stroke", BOUNDARY_INKS[1]) >= 2,
        "dashes"
    );
    assert_eq!(count(&svg, "polyline", "stroke", BOUNDARY_INKS[0]), 0);
    let words = texts(&svg);
    assert!(words.iter().any(|t| t == "dynamics boundary"), "{words:?}");
    assert!(
        !words.iter().any(|t| t == "migration boundary"),
        "{words:?}"
    );
    // The no-net-migration cell shows, in its own fill.
    assert_eq!(count(&svg, "polygon", "fill", CELL_INKS[2]), 1);
    assert_legend_covers_every_mark(&svg);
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

/// Every element drawn with a colour, as (x of its first coordinate, `#RRGGBB`): a circle's
/// `cx`, a rect's `x`, a polygon's or polyline's first point.
fn inked(svg: &str) -> Vec<(f64, String)> {
    let mut out = Vec::new();
    for l in svg.lines() {
        let x = if l.starts_with("<circle ") {
            attr(l, "cx")
        } else if l.starts_with("<rect ") {
            attr(l, "x")
        } else if l.starts_with("<polygon ") || l.starts_with("<polyline ") {
            attr(l, "points").and_then(|p| p.split(',').next())
        } else {
            None
        };
        let Some(x) = x.and_then(|x| x.trim().parse::<f64>().ok()) else {
            continue;
        };
        for a in ["fill", "stroke"] {
            if let Some(c) = attr(l, a).filter(|c| c.starts_with('#')) {
                out.push((x, c.to_string()));
            }
        }
    }
    out
}

/// The legend-coverage audit: every ink drawn in the plot (left of the legend strip) that is
/// not the frame's, the mesh's or the background's is a class of [`MARK_CLASSES`], and the
/// legend strip holds that class' twin ink.
fn assert_legend_covers_every_mark(svg: &str) {
    let hex = |c: RGBColor| format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2);
    let legend_left = (SIZE.0 - LEGEND_WIDTH) as f64;
    let elements = inked(svg);
    let plain = ["#000000", "#FFFFFF", "#909090", "#606060"];
    let mut seen = std::collections::BTreeSet::new();
    for (x, ink) in elements.iter().filter(|(x, _)| *x < legend_left) {
        if plain.contains(&ink.as_str()) {
            continue;
        }
        let class = MARK_CLASSES.iter().find(|(_, c)| hex(*c) == *ink);
        let Some((name, c)) = class else {
            panic!("a mark in {ink} at x = {x} belongs to no legend class");
        };
        seen.insert(*name);
        let twin = hex(legend_twin(*c));
        assert!(
            elements
                .iter()
                .any(|(x, i)| *x >= legend_left && *i == twin),
            "{name} is drawn ({ink}) but the legend has no {twin} glyph"
        );
    }
    assert!(!seen.is_empty(), "no mark found at all");
}

#[test]
fn the_legend_covers_every_mark_class_the_figure_draws() {
    // The fixture with a centred point, a no-net-migration point, and both boundaries.
    let mut points = fixture();
    points[0].centred = true;
    points[2].migration = PlotMigration::None;
    let b = |label: Label, ca: f64, lo: f64, hi: f64, names: [&str; 2]| Bracket {
        axis: "viscosity_ratio".into(),
        fixed_axis: "capillary".into(),
        fixed_value: ca,
        label,
        low: lo,
        high: hi,
        label_low: decided(names[0]),
        label_high: decided(names[1]),
        start: 0,
        along_y: true,
    };
    // Each label's brackets as in the boundary test above: two along λ and one along Ca
    // at λ = 3, whose crossings share the cell [1, 10] × [3, 10] (so the contour joins them).
    let mut boundary = Vec::new();
    for (label, names) in [
        (Label::Dynamics, ["tank_treading", "tumbling"]),
        (Label::Migration, ["inward", "outward"]),
    ] {
        boundary.push(b(label, 0.1, 1.0, 3.0, names));
        boundary.push(b(label, 1.0, 3.0, 10.0, names));
        boundary.push(Bracket {
            axis: "capillary".into(),
            fixed_axis: "viscosity_ratio".into(),
            fixed_value: 3.0,
            low: 0.1,
            high: 10.0,
            label_low: decided(names[1]),
            label_high: decided(names[0]),
            along_y: false,
            ..b(label, 0.0, 0.0, 0.0, names)
        });
    }
    let svg = render_svg_string(&PhaseDiagram {
        axes: Default::default(),
        points: &points,
        reduced_area: Some(0.6),
        title: None,
        boundary: &boundary,
    });
    assert_legend_covers_every_mark(&svg);
    let words = texts(&svg);
    for want in ["migration boundary", "dynamics boundary"] {
        assert!(words.iter().any(|t| t == want), "{want}: {words:?}");
    }
    // Every class has its own ink (one encoding each), and no marker is a square: the
    // legend's cell swatches are the only rectangles besides the frames.
    let inks: std::collections::BTreeSet<_> =
        MARK_CLASSES.iter().map(|(_, c)| (c.0, c.1, c.2)).collect();
    assert_eq!(inks.len(), MARK_CLASSES.len());
    for (_, c) in MARK_CLASSES.iter().skip(4) {
        assert_eq!(
            count(&svg, "rect", "fill", *c) + count(&svg, "rect", "stroke", *c),
            0
        );
    }
}

/// A `k` × `k` grid over Ca, λ ∈ [0.1, 10], tumbling and outward above λ = Ca, the rest
/// tank-treading and inward, rates growing with λ / Ca.
fn dense(k: usize) -> Vec<PhasePoint> {
    let v = |i: usize| 10f64.powf(-1.0 + 2.0 * i as f64 / (k - 1) as f64);
    (0..k * k)
        .map(|n| {
            let (ca, lambda) = (v(n % k), v(n / k));
            let above = lambda > ca;
            PhasePoint {
                drift_rate: Some(if above { 1e-3 } else { -1e-3 } * lambda / ca),
                ..pt(
                    ca,
                    lambda,
                    if above {
                        PlotMigration::Outward
                    } else {
                        PlotMigration::Inward
                    },
                    if above {
                        PlotDynamics::Tumbling
                    } else {
                        PlotDynamics::TankTreading
                    },
                )
            }
        })
        .collect()
}

#[test]
fn markers_shrink_to_a_dense_maps_spacing_and_are_left_out_where_none_fits() {
    let render = |k: usize| {
        let points = dense(k);
        let (svg, frame) = render_svg_with_frame(&plain(&points));
        let cells = count(&svg, "polygon", "fill", CELL_INKS[0])
            + count(&svg, "polygon", "fill", CELL_INKS[1]);
        assert_eq!(cells, k * k, "a cell per point");
        assert_legend_covers_every_mark(&svg);
        (svg, frame.marker_scale)
    };
    // 8 × 8 over two decades of a ≈ 500 px plot: ≈ 70 px apart, full size.
    let (svg, s) = render(8);
    assert_eq!(s, 1.0);
    let (c, t, _, _) = markers(&svg);
    assert_eq!(c + t, 64);
    // 60 × 60: ≈ 8 px apart, markers at 8 / 22 of their size, each point still one.
    let (svg, s) = render(60);
    assert!((0.3..0.5).contains(&s), "{s}");
    let (c, t, _, _) = markers(&svg);
    assert_eq!(c + t, 3600);
    // 150 × 150: ≈ 3 px apart, none fits: left out, and the legend says so.
    let (svg, s) = render(150);
    assert_eq!(s, 0.0);
    // Tumbling is above the diagonal λ = Ca: a dot for each of those points, nothing else.
    let above = dense(150)
        .iter()
        .filter(|p| p.dynamics == PlotDynamics::Tumbling)
        .count();
    assert_eq!(markers(&svg), (above, 0, 0, 0));
    assert!(texts(&svg).iter().any(|t| t == "tumbling: a dot each"));
}

#[test]
fn the_rates_figure_colours_each_cell_by_its_rate_and_has_its_colour_bar() {
    let points = dense(8);
    let svg = render_rates_svg_string(&plain(&points));
    let hex = |c: RGBColor| format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2);
    for p in &points {
        let ink = hex(rate_scale::rate_colour(p.drift_rate.unwrap()));
        assert!(svg.contains(&format!("fill=\"{ink}\"")), "{ink}");
    }
    assert_eq!(markers(&svg), (0, 0, 0, 0));
    assert!(texts(&svg).iter().any(|t| t == "drift rate (R per time"));
}

#[test]
fn ticks_sit_at_the_grid_values_of_a_short_list() {
    use PlotDynamics::{TankTreading, Tumbling};
    use PlotMigration::{Inward, Outward};
    let points: Vec<PhasePoint> = [2.0, 3.0, 5.0, 8.0]
        .iter()
        .flat_map(|&l| {
            [
                pt(0.1, l, Inward, TankTreading),
                pt(1.0, l, Outward, Tumbling),
            ]
        })
        .collect();
    let svg = render_svg_string(&plain(&points));
    let words = texts(&svg);
    for tick in ["2", "3", "5", "8", "0.1", "1"] {
        assert!(words.iter().any(|t| t == tick), "tick {tick}: {words:?}");
    }
}
