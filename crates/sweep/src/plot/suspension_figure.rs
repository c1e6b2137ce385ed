//! The figure of a run with several vesicles (`suspension.svg`): every vesicle's centroid path
//! on the flow's streamlines (Taylor–Green cells where that is the flow), its start and final
//! shapes, coloured by its viscosity contrast; the legend names each vesicle's labels and the
//! caption the smallest gap. Drawn from the run's `trajectory.csv`, `shapes.csv` and
//! `summary.json` alone.

use super::svg::colour::OKABE_ITO;
use super::svg::{Area, DResult, FONT, line, padded_range};
use super::taylor_green::draw_cells;
use crate::run::suspension::SuspensionSummary;
use plotters::prelude::*;
use std::io;
use std::path::Path;
use vesphase_solver::FlowSpec;

/// Figure size (pixels) with up to four vesicles; the legend grows a row per two more.
pub const SIZE: (u32, u32) = (900, 980);

/// The figure's size for `m` vesicles: the square plot, the caption, a legend row per two.
fn size_for(m: usize) -> (u32, u32) {
    let rows = m.div_ceil(2).max(2) as u32;
    (SIZE.0, SIZE.1 + 22 * (rows - 2))
}

/// Inks of the distinct viscosity contrasts, in increasing λ.
const INKS: [RGBColor; 5] = OKABE_ITO;

/// One vesicle's path and its first and last shapes.
struct Track {
    path: Vec<(f64, f64)>,
    first: Vec<(f64, f64)>,
    last: Vec<(f64, f64)>,
}

/// Reads the run in `dir` and writes `suspension.svg` beside its files; returns its path.
pub fn render_suspension(dir: &Path) -> io::Result<std::path::PathBuf> {
    let buf = render_suspension_string(dir)?;
    let out = dir.join("suspension.svg");
    crate::atomic::write_bytes_atomic(&out, buf.as_bytes())?;
    Ok(out)
}

/// The figure of the run in `dir` (a suspension run's, or a crowd point's) as SVG text.
pub fn render_suspension_string(dir: &Path) -> io::Result<String> {
    let summary = read_summary(dir)?;
    let tracks = read_tracks(dir, summary.vesicles.len())?;
    let mut buf = String::new();
    {
        let size = size_for(summary.vesicles.len());
        let root = SVGBackend::with_string(&mut buf, size).into_drawing_area();
        draw(&root, &summary, &tracks).map_err(|e| io::Error::other(e.to_string()))?;
        root.present()
            .map_err(|e| io::Error::other(e.to_string()))?;
    }
    Ok(buf)
}

/// `summary.json` of `dir` as a suspension run's: as written by one, or made from a crowd
/// point's ([`crate::run::suspension::crowd`]: the crowd its scene makes, its vesicles and gaps).
fn read_summary(dir: &Path) -> io::Result<SuspensionSummary> {
    let text = std::fs::read_to_string(dir.join("summary.json"))?;
    if let Ok(s) = serde_json::from_str::<SuspensionSummary>(&text) {
        return Ok(s);
    }
    let p: crate::run::PointSummary = serde_json::from_str(&text).map_err(io::Error::other)?;
    let crowd = p
        .crowd
        .ok_or_else(|| io::Error::other("summary.json is of one vesicle"))?;
    let scene = p
        .scene
        .crowd()
        .map_err(io::Error::other)?
        .ok_or_else(|| io::Error::other("summary.json's scene has no suspension"))?;
    Ok(SuspensionSummary {
        contact: scene.contact.clone(),
        scene,
        status: p.status,
        reason: p.reason,
        steps: p.steps,
        final_time: p.final_time,
        wall_seconds: p.wall_seconds,
        min_gap: crowd.min_gap,
        repulsion_steps: crowd.repulsion_steps,
        krylov_iterations: p.krylov_iterations,
        vesicles: crowd.vesicles,
        build: p
            .build
            .unwrap_or_else(crate::run::provenance::Build::current),
    })
}

/// Each vesicle's centroid path (trajectory.csv) and its first and last stored shapes.
fn read_tracks(dir: &Path, m: usize) -> io::Result<Vec<Track>> {
    let mut tracks: Vec<Track> = (0..m)
        .map(|_| Track {
            path: Vec::new(),
            first: Vec::new(),
            last: Vec::new(),
        })
        .collect();
    let mut r = csv::Reader::from_path(dir.join("trajectory.csv")).map_err(io::Error::other)?;
    for rec in r.records() {
        let rec = rec.map_err(io::Error::other)?;
        let f = |i: usize| rec.get(i).and_then(|v| v.parse::<f64>().ok());
        if let (Some(k), Some(x), Some(y)) = (f(0), f(3), f(4)) {
            tracks[k as usize].path.push((x, y));
        }
    }
    let mut r = csv::Reader::from_path(dir.join("shapes.csv")).map_err(io::Error::other)?;
    let (mut first, mut last): (Vec<Option<u64>>, Vec<Option<u64>>) =
        (vec![None; m], vec![None; m]);
    for rec in r.records() {
        let rec = rec.map_err(io::Error::other)?;
        let (Some(k), Some(step)) = (
            rec.get(0)
                .and_then(|v| v.parse::<usize>().ok())
                .filter(|&k| k < m),
            rec.get(1).and_then(|v| v.parse::<u64>().ok()),
        ) else {
            continue;
        };
        let coord = |i: usize| rec.get(i).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN);
        let (p, t) = ((coord(4), coord(5)), &mut tracks[k]);
        if *first[k].get_or_insert(step) == step {
            t.first.push(p);
        }
        if last[k] != Some(step) {
            last[k] = Some(step);
            t.last.clear();
        }
        t.last.push(p);
    }
    Ok(tracks)
}

/// The distinct viscosity contrasts, in increasing order, and each vesicle's ink.
fn inks(summary: &SuspensionSummary) -> (Vec<f64>, Vec<RGBColor>) {
    let mut lambdas: Vec<f64> = summary.vesicles.iter().map(|v| v.viscosity_ratio).collect();
    lambdas.sort_by(|a, b| a.total_cmp(b));
    lambdas.dedup();
    let ink = summary
        .vesicles
        .iter()
        .map(|v| {
            let i = lambdas
                .iter()
                .position(|&l| l == v.viscosity_ratio)
                .unwrap_or(0);
            INKS[i % INKS.len()]
        })
        .collect();
    (lambdas, ink)
}

/// The chart: streamlines, paths, shapes, then the legend and caption below.
fn draw(root: &Area, summary: &SuspensionSummary, tracks: &[Track]) -> DResult {
    root.fill(&WHITE)?;
    let (plot, legend) = root.split_vertically(SIZE.0);
    let all = || {
        tracks
            .iter()
            .flat_map(|t| t.path.iter().chain(&t.first).chain(&t.last))
    };
    let (xr, yr) = (
        padded_range(all().map(|p| p.0), 0.08),
        padded_range(all().map(|p| p.1), 0.08),
    );
    // Equal scales: the wider span sets both.
    let span = (xr.1 - xr.0).max(yr.1 - yr.0);
    let (cx, cy) = (0.5 * (xr.0 + xr.1), 0.5 * (yr.0 + yr.1));
    let (xr, yr) = (
        (cx - span / 2.0, cx + span / 2.0),
        (cy - span / 2.0, cy + span / 2.0),
    );
    let mut ch = ChartBuilder::on(&plot)
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(56)
        .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)?;
    ch.configure_mesh()
        .x_desc("x (R)")
        .y_desc("y (R)")
        .label_style((FONT, 15).into_font())
        .axis_desc_style((FONT, 17).into_font())
        .disable_mesh()
        .draw()?;
    if let FlowSpec::TaylorGreen { vortex_size } = summary.scene.flow {
        let bbox = ((xr.0, yr.0), (xr.1, yr.1));
        draw_cells(
            &mut ch,
            vortex_size,
            bbox,
            200,
            RGBColor(200, 200, 200),
            RGBColor(120, 120, 120),
        )?;
    }
    let (_, ink) = inks(summary);
    for (t, &c) in tracks.iter().zip(&ink) {
        line(&mut ch, t.path.clone(), c.mix(0.8).stroke_width(2))?;
        let closed = |s: &[(f64, f64)]| s.iter().chain(s.first()).copied().collect::<Vec<_>>();
        line(&mut ch, closed(&t.first), c.mix(0.5).stroke_width(1))?;
        ch.draw_series(std::iter::once(Polygon::new(
            t.last.clone(),
            c.mix(0.35).filled(),
        )))?;
        line(&mut ch, closed(&t.last), c.stroke_width(2))?;
    }
    draw_legend(&legend, summary, &ink)
}

/// One line per vesicle (its λ ink, its labels) and the run's smallest gap.
fn draw_legend(area: &Area, s: &SuspensionSummary, ink: &[RGBColor]) -> DResult {
    let style = (FONT, 17).into_font();
    let gap = &s.min_gap;
    let head = format!(
        "{} vesicles, Ca = {}, t = 0 … {:.1} ({}); smallest gap {:.3} R (vesicles {} and {}, t = {:.1}); thin: start, filled: end",
        s.vesicles.len(),
        s.scene.capillary_or_zero(),
        s.final_time,
        s.status,
        gap.gap,
        gap.a,
        gap.b,
        gap.t
    );
    area.draw(&Text::new(head, (20, 4), style.clone()))?;
    for (k, v) in s.vesicles.iter().enumerate() {
        let (x, y) = (20 + 430 * (k % 2) as i32, 28 + 22 * (k / 2) as i32);
        area.draw(&Rectangle::new(
            [(x, y + 3), (x + 16, y + 15)],
            ink[k].filled(),
        ))?;
        let text = format!(
            "{k}: λ = {}, {}, {}",
            v.viscosity_ratio, v.migration, v.dynamics
        );
        area.draw(&Text::new(text, (x + 24, y), style.clone()))?;
    }
    Ok(())
}
