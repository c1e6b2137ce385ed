//! End-to-end: `vesphase figure` on the stored fixture runs of `tests/fixtures/paper/` (tiny
//! real runs of the scenes in its `scenes/` folder: N = 16, 2–3 time units, about 20 rows
//! each). Every figure is re-plotted without simulating, and each SVG carries its axis
//! labels, legend entries, title and exactly one curve per run (counted by the run's ink, as
//! `vesphase_study::paper::draw` draws it); a missing run is simulated, `--rerun` and an edited scene force a
//! new run, and bad input exits 2 naming the path. Every figure of `vesphase plot` and
//! `vesphase figure` is also a PDF and a PNG of the same drawing (`--format`): their page and
//! pixel sizes follow the SVG's and they are not blank (the PDF rendered by poppler's
//! `pdftoppm`, which `.ci/run` installs).

use std::path::{Path, PathBuf};
use vesphase_study::paper::draw::{FIG3_INK, RUN_INKS, SNAPSHOT_INKS, TRAJECTORY_INK, dash_ink};
use vesphase_sweep::plot::svg::hex;

mod common;
use common::{scratch, vesphase};

fn fixture() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/paper")
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let p = e.path();
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()));
        } else {
            std::fs::copy(&p, to.join(e.file_name())).unwrap();
        }
    }
}

/// A scratch output folder holding a copy of the fixture runs (and scenes).
fn stored(name: &str) -> (PathBuf, PathBuf) {
    let dir = scratch(name);
    let out = dir.join("paper");
    copy_dir(&fixture().join("runs"), &out.join("runs"));
    let scenes = dir.join("scenes");
    copy_dir(&fixture().join("scenes"), &scenes);
    (out, scenes)
}

/// Runs `vesphase figure NAME --out OUT --scenes SCENES [extra]`; returns (stdout, stderr).
fn figure(name: &str, out: &Path, scenes: &Path, extra: &[&str]) -> (String, String) {
    let mut args = vec![
        "figure",
        name,
        "--out",
        out.to_str().unwrap(),
        "--scenes",
        scenes.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = vesphase(&args);
    let (stdout, stderr) = (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    );
    assert!(o.status.success(), "figure {name}: {stderr}");
    (stdout, stderr)
}

/// The text of every `<text>` element (plotters writes the content on the next line),
/// XML entities decoded.
fn texts(svg: &str) -> Vec<String> {
    let lines: Vec<&str> = svg.lines().collect();
    lines
        .windows(2)
        .filter(|w| w[0].starts_with("<text "))
        .map(|w| {
            w[1].replace("&apos;", "'")
                .replace("&quot;", "\"")
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&")
        })
        .collect()
}

fn assert_texts(svg: &str, want: &[&str]) {
    let t = texts(svg);
    for w in want {
        assert!(t.iter().any(|x| x == w), "missing text {w:?} in {t:?}");
    }
}

fn assert_text_containing(svg: &str, part: &str) {
    assert!(
        texts(svg).iter().any(|x| x.contains(part)),
        "no text containing {part:?}"
    );
}

/// Polylines stroked with `ink` that are curves (legend glyphs have two points).
fn curves(svg: &str, ink: plotters::style::RGBColor) -> usize {
    let stroke = format!("stroke=\"{}\"", hex(ink));
    svg.lines()
        .filter(|l| l.starts_with("<polyline") && l.contains(&stroke))
        .filter(|l| {
            l.split("points=\"")
                .nth(1)
                .and_then(|p| p.split('"').next())
                .map(|p| p.split_whitespace().count() >= 3)
                .unwrap_or(false)
        })
        .count()
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn assert_svg(path: &Path) -> String {
    let svg = read(path);
    assert!(svg.starts_with("<svg "), "{}", path.display());
    assert!(svg.trim_end().ends_with("</svg>"), "{}", path.display());
    svg
}

#[test]
fn fig1_replots_the_stored_runs_without_simulating() {
    let (out, scenes) = stored("fig1");
    let before = read(&out.join("runs/tg-l1-ca17-edge/trajectory.csv"));
    let (stdout, stderr) = figure("fig1", &out, &scenes, &[]);
    assert!(!stderr.contains("simulating"), "{stderr}");
    assert_eq!(
        read(&out.join("runs/tg-l1-ca17-edge/trajectory.csv")),
        before
    );
    // One printed line per run of the figure.
    assert_eq!(stdout.lines().count(), 4, "{stdout}");
    for (file, ca) in [("fig1.svg", "17"), ("fig1-ca40.5.svg", "40.5")] {
        let svg = assert_svg(&out.join(file));
        assert_texts(
            &svg,
            &[
                &format!(
                    "Fig. 1 (vesphase, after Kabacaoglu & Lushi): a vesicle in Taylor–Green vortices, Ca = {ca}"
                ),
                "x (R)",
                "y (R)",
                "(a) streamlines and flow speed",
                "flow speed |v∞| / (γ̇ℓ/π)",
                "|κ_f| (1/R), log scale, clipped to [0.01, 1]",
                "centre's trajectory",
                "t0 = 0.0",
                "node 0 (material marker)",
                "cell edge (separatrix)",
                "vortex centre",
            ],
        );
        assert_text_containing(&svg, &format!("(c) λ = 1, Ca = {ca}, start (2.16, 9)"));
        assert_text_containing(&svg, &format!("(d) λ = 10, Ca = {ca}, start (7.2, 9)"));
        // The two field maps are embedded rasters; one trajectory per run; five snapshots
        // per run, one per snapshot ink.
        assert_eq!(svg.matches("<image ").count(), 2);
        assert!(svg.contains("data:image/png;base64,iVBORw0KGgo"));
        assert_eq!(curves(&svg, TRAJECTORY_INK), 2);
        for ink in SNAPSHOT_INKS {
            assert_eq!(curves(&svg, ink), 2, "snapshot ink {}", hex(ink));
        }
        assert!(svg.len() < 700_000, "{file}: {} bytes", svg.len());
    }
    // The same stored runs re-plot to the same bytes.
    let first = read(&out.join("fig1.svg"));
    figure("fig1", &out, &scenes, &[]);
    assert_eq!(read(&out.join("fig1.svg")), first);
}

#[test]
fn fig2_has_a_trajectory_and_both_angles_per_run() {
    let (out, scenes) = stored("fig2");
    let (_, stderr) = figure("fig2", &out, &scenes, &[]);
    assert!(!stderr.contains("simulating"), "{stderr}");
    let svg = assert_svg(&out.join("fig2.svg"));
    assert_texts(
        &svg,
        &[
            "x (R)",
            "y (R)",
            "angle (rad)",
            "time t (1/γ̇)",
            "centre's trajectory",
            "θ unwrapped (orientation)",
            "α unwrapped (node 0)",
            "singular core r = 0",
            "start radius 10 R",
        ],
    );
    assert_text_containing(&svg, "Fig. 2 (vesphase");
    assert_text_containing(&svg, "(a) λ = 1, Ca = 0.8");
    assert_text_containing(&svg, "(b) λ = 10, Ca = 0.8");
    for ink in &RUN_INKS[..2] {
        // The trajectory and θ solid, α dashed.
        assert_eq!(curves(&svg, *ink), 2, "{}", hex(*ink));
        assert_eq!(curves(&svg, dash_ink(*ink)), 1, "{}", hex(*ink));
    }
    assert!(svg.contains(&format!(
        "stroke=\"{}\" stroke-dasharray",
        hex(dash_ink(RUN_INKS[0]))
    )));
}

#[test]
fn fig3_bands_the_background_by_flow_line_curvature() {
    let (out, scenes) = stored("fig3");
    let (stdout, stderr) = figure("fig3", &out, &scenes, &[]);
    assert!(!stderr.contains("simulating"), "{stderr}");
    assert_eq!(stdout.lines().count(), 2, "{stdout}");
    let svg = assert_svg(&out.join("fig3.svg"));
    assert_texts(
        &svg,
        &[
            "dispersion d (R)",
            "angle (rad)",
            "time t (π/γ̇)",
            "d(t), left",
            "θ unwrapped, right",
            "α unwrapped, right",
            "|κ_f| at the centre (1/R), log scale, clipped to [0.01, 1]",
        ],
    );
    assert_text_containing(&svg, "Fig. 3 (vesphase");
    // Per run: d(t) and θ(t) solid, α(t) dashed.
    assert_eq!(curves(&svg, FIG3_INK), 4);
    assert_eq!(curves(&svg, dash_ink(FIG3_INK)), 2);
    // Bands: the fixture's centres move through differently curved flow lines.
    assert!(svg.lines().filter(|l| l.starts_with("<rect ")).count() > 10);
}

#[test]
fn fig5_strips_mark_the_material_node_and_state_the_bracket() {
    let (out, scenes) = stored("fig5");
    figure("fig5", &out, &scenes, &[]);
    let svg = assert_svg(&out.join("fig5.svg"));
    assert_texts(
        &svg,
        &[
            "y − y_c (R)",
            "x − x_c(t) + 5k (R), snapshot k = 0 … 5",
            "λ = 2",
            "λ = 3",
            "λ = 4",
            "λ = 5",
            "node 0 (material marker)",
        ],
    );
    assert_text_containing(&svg, "Fig. 5 (vesphase");
    // The fixture runs are too short to label: the title says there is no bracket.
    assert_text_containing(&svg, "no clean critical-λ bracket");
    for ink in &RUN_INKS[..4] {
        assert_eq!(
            curves(&svg, *ink),
            vesphase_study::paper::draw::series::FIG5_SNAPSHOTS
        );
    }
}

#[test]
fn robustness_and_all_write_every_figure_and_the_summary() {
    let (out, scenes) = stored("all");
    let (stdout, stderr) = figure("all", &out, &scenes, &[]);
    assert!(!stderr.contains("simulating"), "{stderr}");
    assert_eq!(stdout.lines().count(), 13, "{stdout}");
    assert!(stdout.contains("tg-l10-ca17-centre-dt2e-4"));
    let svg = assert_svg(&out.join("robustness.svg"));
    assert_texts(&svg, &["dispersion d (R)", "time t (π/γ̇)"]);
    assert_text_containing(&svg, "λ = 1, Ca = 17, start (0.9, 9)");
    assert_text_containing(&svg, "λ = 10, Ca = 17, start (8.1, 9)");
    for ink in &RUN_INKS[..3] {
        assert_eq!(curves(&svg, *ink), 1);
    }
    for f in [
        "fig1.svg",
        "fig1-ca40.5.svg",
        "fig2.svg",
        "fig3.svg",
        "fig5.svg",
        "robustness.svg",
    ] {
        assert_svg(&out.join(f));
    }
    let s: serde_json::Value = serde_json::from_str(&read(&out.join("summary.json"))).unwrap();
    let runs = s["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 13);
    for r in runs {
        for key in [
            "name",
            "scene_file",
            "status",
            "final_time",
            "migration",
            "dynamics",
            "start_dispersion",
            "end_dispersion",
            "mean_inclination_deg",
            "tumbling_period",
        ] {
            assert!(r.get(key).is_some(), "{key} missing in {r}");
        }
    }
    let tc = runs.iter().find(|r| r["name"] == "tc-l1").unwrap();
    assert_eq!(tc["early_stop"], false);
    assert_eq!(tc["figures"], serde_json::json!(["fig2"]));
    assert!(
        tc["scene_file"]
            .as_str()
            .unwrap()
            .ends_with("scenes/tc-l1.json")
    );
    assert!((tc["start_dispersion"].as_f64().unwrap() - 10.0).abs() < 1e-9);
    let shear = runs.iter().find(|r| r["name"] == "shear-l2").unwrap();
    assert!(shear["start_dispersion"].is_null());
    assert_eq!(
        s["figures"].as_array().unwrap().len(),
        6,
        "{}",
        s["figures"]
    );
}

#[test]
fn a_missing_run_is_simulated_and_rerun_or_an_edited_scene_runs_again() {
    let (out, scenes) = stored("missing");
    std::fs::remove_dir_all(out.join("runs/tc-l10")).unwrap();
    let (_, stderr) = figure("fig2", &out, &scenes, &[]);
    assert!(
        stderr.contains("tc-l10: simulating (not stored yet; early stop on)"),
        "{stderr}"
    );
    assert!(!stderr.contains("tc-l1: simulating"), "{stderr}");
    for f in ["trajectory.csv", "shapes.csv", "summary.json", "scene.json"] {
        assert!(out.join("runs/tc-l10").join(f).exists(), "{f}");
    }
    // Stored now: the next call only re-plots.
    let (_, stderr) = figure("fig2", &out, &scenes, &[]);
    assert!(!stderr.contains("simulating"), "{stderr}");
    // --rerun simulates both runs of the figure.
    let (_, stderr) = figure("fig2", &out, &scenes, &["--rerun"]);
    assert_eq!(
        stderr.matches(": simulating (--rerun").count(),
        2,
        "{stderr}"
    );
    // An edited scene file makes its stored run stale.
    let p = scenes.join("tc-l1.json");
    let mut scene: serde_json::Value = serde_json::from_str(&read(&p)).unwrap();
    scene["duration"] = serde_json::json!(2.5);
    std::fs::write(&p, scene.to_string()).unwrap();
    let (_, stderr) = figure("fig2", &out, &scenes, &[]);
    assert!(
        stderr.contains("tc-l1: simulating (its scene file changed since it was run"),
        "{stderr}"
    );
    let s: serde_json::Value =
        serde_json::from_str(&read(&out.join("runs/tc-l1/summary.json"))).unwrap();
    assert_eq!(s["scene"]["duration"], 2.5);
}

#[test]
fn bad_input_exits_2_naming_the_path() {
    let dir = scratch("bad");
    let out = dir.join("paper");
    let o = vesphase(&["figure", "fig9", "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    // Nothing stored and no scenes: the error names the scene file it needed.
    let missing = dir.join("no-scenes");
    let o = vesphase(&[
        "figure",
        "fig2",
        "--out",
        out.to_str().unwrap(),
        "--scenes",
        missing.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains(&format!("{}", missing.join("tc-l1.json").display())),
        "{err}"
    );
    assert!(!out.join("fig2.svg").exists());
    // A stored run whose files are damaged: the error names the file.
    let (out, scenes) = stored("damaged");
    std::fs::write(out.join("runs/tc-l1/shapes.csv"), "nonsense\n").unwrap();
    let o = vesphase(&[
        "figure",
        "fig2",
        "--out",
        out.to_str().unwrap(),
        "--scenes",
        scenes.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("runs/tc-l1/shapes.csv"), "{err}");
    let o = vesphase(&[
        "figure",
        "fig2",
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "0",
    ]);
    assert_eq!(o.status.code(), Some(2));
}

/// `width` and `height` of an SVG's root element, in px.
fn svg_size(svg: &str) -> (f64, f64) {
    let head = &svg[..svg.find('>').unwrap()];
    let attr = |name: &str| -> f64 {
        let v = head.split(&format!(" {name}=\"")).nth(1).unwrap();
        v[..v.find('"').unwrap()]
            .trim_end_matches("px")
            .parse()
            .unwrap()
    };
    (attr("width"), attr("height"))
}

/// The page's `/MediaBox` in pt (svg2pdf leaves the page dictionary uncompressed).
fn media_box(pdf: &[u8]) -> Vec<f64> {
    let text = String::from_utf8_lossy(pdf);
    let rest = text
        .split("/MediaBox [")
        .nth(1)
        .expect("the PDF has a /MediaBox");
    let nums = rest[..rest.find(']').unwrap()].split_whitespace();
    nums.map(|n| n.parse().unwrap()).collect()
}

/// A PNG's width, height and fraction of pixels that are not white.
fn png_ink(bytes: &[u8]) -> (u32, u32, f64) {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let samples = info.color_type.samples();
    let pixels = buf[..info.buffer_size()].chunks(samples);
    // Grey or RGB, alpha ignored: white is every colour sample at 255.
    let colour = samples - usize::from(samples % 2 == 0);
    let inked = pixels
        .filter(|p| p[..colour].iter().any(|&v| v < 250))
        .count();
    let total = f64::from(info.width) * f64::from(info.height);
    (info.width, info.height, inked as f64 / total)
}

/// The PDF rendered by poppler at 30 dpi: the fraction of its pixels that are not white.
/// Fails, not skips, without `pdftoppm`: a PDF nobody looked at is not checked.
fn pdf_ink(pdf: &Path) -> f64 {
    let prefix = pdf.with_extension("rendered");
    let o = std::process::Command::new("pdftoppm")
        .args(["-png", "-r", "30", "-singlefile"])
        .arg(pdf)
        .arg(&prefix)
        .output()
        .unwrap_or_else(|e| {
            panic!("pdftoppm ({e}): install poppler-utils (Debian: apt-get install poppler-utils)")
        });
    assert!(
        o.status.success(),
        "pdftoppm: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    png_ink(&std::fs::read(prefix.with_extension("rendered.png")).unwrap()).2
}

#[test]
fn plot_writes_the_figure_as_pdf_and_png_too_and_format_picks() {
    let dir = scratch("formats");
    let sweep = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/sweep-page");
    let root = dir.join("all");
    copy_dir(&sweep, &root);
    let o = vesphase(&["plot", root.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (w, h) = svg_size(&assert_svg(&root.join("phase-diagram.svg")));
    // PDF: the SVG's size at 1 px = 0.75 pt, and something on the page.
    let pdf = std::fs::read(root.join("phase-diagram.pdf")).unwrap();
    assert!(pdf.starts_with(b"%PDF-"));
    assert_eq!(media_box(&pdf), [0.0, 0.0, w * 0.75, h * 0.75]);
    let ink = pdf_ink(&root.join("phase-diagram.pdf"));
    assert!(ink > 0.01, "the PDF renders blank: {ink}");
    // PNG: twice the SVG's pixels, not blank.
    let (pw, ph, ink) = png_ink(&std::fs::read(root.join("phase-diagram.png")).unwrap());
    assert_eq!((f64::from(pw), f64::from(ph)), (2.0 * w, 2.0 * h));
    assert!(ink > 0.01, "the PNG is blank: {ink}");
    // Point figures stay SVG only.
    let points = std::fs::read_dir(root.join("points")).unwrap();
    for p in points.map(|e| e.unwrap().path()) {
        assert!(p.join("trajectory.svg").exists() && !p.join("trajectory.pdf").exists());
    }

    // --format pdf: the PDF alone.
    let only = dir.join("pdf");
    copy_dir(&sweep, &only);
    let o = vesphase(&["plot", only.to_str().unwrap(), "--format", "pdf"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(only.join("phase-diagram.pdf").exists());
    assert!(!only.join("phase-diagram.svg").exists() && !only.join("phase-diagram.png").exists());

    // A format that is none: exit 2 naming the flag and the allowed ones, nothing drawn.
    let bad = dir.join("bad");
    copy_dir(&sweep, &bad);
    let o = vesphase(&["plot", bad.to_str().unwrap(), "--format", "svg,bmp"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--format") && err.contains("\"bmp\"") && err.contains("svg, pdf, png"),
        "{err}"
    );
    assert!(!bad.join("phase-diagram.svg").exists() && !bad.join("phase-diagram.html").exists());
}

#[test]
fn figure_writes_the_formats_asked_for() {
    let (out, scenes) = stored("figure-formats");
    figure("fig5", &out, &scenes, &["--format", "png,pdf"]);
    assert!(!out.join("fig5.svg").exists());
    // One drawing: the PNG is 2 px, the PDF 0.75 pt, to a pixel of the SVG.
    let (w, h, ink) = png_ink(&std::fs::read(out.join("fig5.png")).unwrap());
    let page = media_box(&std::fs::read(out.join("fig5.pdf")).unwrap());
    assert_eq!(page, [0.0, 0.0, f64::from(w) * 0.375, f64::from(h) * 0.375]);
    assert!(ink > 0.01, "{ink}");
    let o = vesphase(&[
        "figure",
        "fig5",
        "--out",
        out.to_str().unwrap(),
        "--format",
        "bmp",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--format"));
}
