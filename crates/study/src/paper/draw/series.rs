//! The paper's multi-run figures for `vesphase figure`: Fig. 2 (Taylor–Couette trajectories
//! and angles), Fig. 3 (dispersion and angles over a background banded by the flow-line
//! curvature at the vesicle's centre), Fig. 5 (shear snapshots with a material marker and the
//! critical-λ bracket) and the robustness runs' d(t). Shared helpers are in [`super`], Fig. 1
//! in [`super::fig1`]; as there, each function takes stored runs and returns an SVG document.

use super::*;
use crate::paper::data::{RunData, critical_bracket, fig5_window};
use fields::curvature_label;
use vesphase_sweep::plot::point_figure::{bands, haloed, segments};
use vesphase_sweep::plot::svg::colour::{BarScale, YLGNBU, draw_colour_bar};
use vesphase_sweep::plot::svg::{num, wrap_words};
use vesphase_sweep::plot::taylor_green::{KAPPA_HI, KAPPA_LO};

/// Fig. 2: Taylor–Couette, one row per run: the centre's trajectory (x, y) about the singular
/// core, and θ (solid) and α (dashed) against time.
pub fn fig2(title_text: &str, runs: &[&RunData]) -> String {
    let mut dashed: Vec<RGBColor> = RUN_INKS.iter().map(|c| dash_ink(*c)).collect();
    dashed.push(dash_ink(GRID_INK));
    let height = 70 + 470 * runs.len() as u32;
    document((1350, height), &dashed, |root| {
        let body = title(
            root,
            title_text,
            Some(
                "v∞ = (a/r) e_θ about the origin, a = −Ca r0²/2 (clockwise); time in 1/γ̇ at the start radius r0",
            ),
        )?;
        let rows = body.split_evenly((runs.len().max(1), 1));
        for (k, (run, area)) in runs.iter().zip(rows.iter()).enumerate() {
            fig2_row(area, k, run)?;
        }
        Ok(())
    })
}

/// Row `k` of Fig. 2: its caption, then the trajectory on the left and the angles on the
/// right, in the run's ink.
fn fig2_row(area: &Area, k: usize, run: &RunData) -> DResult {
    let ink = RUN_INKS[k % RUN_INKS.len()];
    let s = &run.summary.scene;
    let r0 = s.vesicle.center[0].hypot(s.vesicle.center[1]);
    let area = area.margin(4, 14, 0, 0);
    let body = caption(&area, &fig2_caption(k, run, r0))?;
    let (left, right) = body.split_horizontally(520);
    fig2_trajectory(&left, run, r0, ink)?;
    fig2_angles(&right, run, r0, ink)
}

/// The caption of row `k`: the run, its start radius, labels, status and time; then why it
/// stopped, wrapped at word boundaries, two lines at most.
fn fig2_caption(k: usize, run: &RunData, r0: f64) -> Vec<String> {
    let mut lines = vec![format!(
        "{} {}, start r0 = {} R: {} ({}, t = {} of {})",
        ["(a)", "(b)", "(c)", "(d)"][k.min(3)],
        run.parameters(),
        num(r0),
        run.labels(),
        run.summary.status,
        format!("{:.1}", run.t_end()),
        num(run.summary.scene.duration)
    )];
    if let Some(r) = &run.summary.reason {
        lines.extend(wrap_words(r.split(' '), 140).into_iter().take(2));
    }
    lines
}

/// The centre's trajectory on a square plot holding the start circle r = r0, with the
/// singular core at the origin and the shapes at the start (grey) and the end (black).
fn fig2_trajectory(left: &Area, run: &RunData, r0: f64, ink: RGBColor) -> DResult {
    let ext = r0 * 1.15;
    let mut xs: Vec<f64> = vec![-ext, ext];
    let mut ys: Vec<f64> = vec![-ext, ext];
    xs.extend(run.rows.iter().map(|r| r.cx));
    ys.extend(run.rows.iter().map(|r| r.cy));
    let (bx, by) = (
        padded_range(xs.into_iter(), 0.02),
        padded_range(ys.into_iter(), 0.02),
    );
    let ((xa, ya), (xb, yb)) = square(((bx.0, by.0), (bx.1, by.1)));
    let (plot, _) = square_plot(left, 0);
    let mut ch = chart(&plot, (xa, xb), (ya, yb), "x (R)", "y (R)", true)?;
    let circle: Vec<(f64, f64)> = (0..=180)
        .map(|m| {
            let p = 2.0 * std::f64::consts::PI * m as f64 / 180.0;
            (r0 * p.cos(), r0 * p.sin())
        })
        .collect();
    line(&mut ch, circle, dash_ink(GRID_INK).stroke_width(1))?;
    ch.draw_series(std::iter::once(Cross::new(
        (0.0, 0.0),
        6,
        EDGE_INK.stroke_width(2),
    )))?;
    let path: Vec<(f64, f64)> = run.rows.iter().map(|r| (r.cx, r.cy)).collect();
    line(&mut ch, path, ink.stroke_width(2))?;
    if let Some(sh) = run.shapes.first() {
        line(&mut ch, outline(sh, 0.0, 0.0), GRID_INK.stroke_width(2))?;
    }
    if let Some(sh) = run.shapes.last() {
        line(&mut ch, outline(sh, 0.0, 0.0), BLACK.stroke_width(2))?;
    }
    Ok(())
}

/// θ (solid) and α (dashed) against time, and the row's legend right of them.
fn fig2_angles(right: &Area, run: &RunData, r0: f64, ink: RGBColor) -> DResult {
    let (plot, side) = right.split_horizontally(right.dim_in_pixel().0.saturating_sub(230));
    let theta = segments(&run.rows, |r| r.theta_unwrapped);
    let alpha = segments(&run.rows, |r| r.alpha_unwrapped);
    let yr = padded_range(
        theta.iter().chain(alpha.iter()).flatten().map(|p| p.1),
        0.05,
    );
    let tr = (0.0, run.t_end().max(1e-6));
    let mut ch = chart(&plot, tr, yr, run.time_label(), "angle (rad)", true)?;
    for seg in theta {
        line(&mut ch, seg, ink.stroke_width(2))?;
    }
    for seg in alpha {
        line(&mut ch, seg, dash_ink(ink).stroke_width(2))?;
    }
    legend(
        &side,
        (4, 8),
        &[
            (Glyph::Line(ink, 2), "centre's trajectory".into()),
            (Glyph::Line(ink, 2), "θ unwrapped (orientation)".into()),
            (Glyph::Line(dash_ink(ink), 2), "α unwrapped (node 0)".into()),
            (
                Glyph::Line(dash_ink(GRID_INK), 1),
                format!("start radius {} R", num(r0)),
            ),
            (Glyph::Cross(EDGE_INK), "singular core r = 0".into()),
            (Glyph::Line(GRID_INK, 2), "shape at t = 0".into()),
            (
                Glyph::Line(BLACK, 2),
                format!("shape at t = {:.1}", run.t_end()),
            ),
        ],
    )
}

/// The run's dynamics numbers for a caption: mean inclination, half-turn period, and the
/// tank-treading frequency as `tank_treading` words it; those the run has.
fn dynamics_numbers(run: &RunData, tank_treading: impl Fn(f64) -> String) -> Vec<String> {
    let mut numbers = Vec::new();
    if let Some(i) = run.summary.mean_inclination_deg {
        numbers.push(format!("mean inclination {i:.1}°"));
    }
    if let Some(p) = run.summary.tumbling_period {
        numbers.push(format!("half-turn period {p:.1}"));
    }
    if let Some(f) = run.summary.tank_treading_frequency {
        numbers.push(tank_treading(f));
    }
    numbers
}

// ---------------------------------------------------------------------------------------------
// Fig. 3

/// Fig. 3: for each run (a row), d(t) and θ(t) (solid) with α(t) (dashed), over bands coloured
/// by |κ_f| at the vesicle's centre during each output interval (Fig. 1b's scale).
pub fn fig3(title_text: &str, runs: &[&RunData]) -> String {
    let height = 70 + 430 * runs.len() as u32;
    document((1400, height), &[dash_ink(FIG3_INK)], |root| {
        let body = title(
            root,
            title_text,
            Some(
                "background: |κ_f| of the flow line at the vesicle's centre (yellow: straight, blue: strongly curved), as in Fig. 1b",
            ),
        )?;
        let (main, bar) = body.split_horizontally(1400 - 200);
        let rows = main.split_evenly((runs.len().max(1), 1));
        for (k, (run, area)) in runs.iter().zip(rows.iter()).enumerate() {
            fig3_row(area, k, run)?;
        }
        fig3_key(&bar)
    })
}

/// Row `k` of Fig. 3: its caption, then d(t) on the left and the angles on the right, each
/// over the curvature bands, on the run's time span.
fn fig3_row(area: &Area, k: usize, run: &RunData) -> DResult {
    let area = area.margin(4, 14, 0, 0);
    let body = caption(&area, &fig3_caption(k, run))?;
    let halves = body.split_evenly((1, 2));
    let tr = (0.0, run.t_end().max(1e-6));
    fig3_dispersion(&halves[0], run, tr)?;
    fig3_angles(&halves[1], run, tr)
}

/// The caption of row `k`: the run, its start, labels, status and time; then its dynamics
/// numbers.
fn fig3_caption(k: usize, run: &RunData) -> Vec<String> {
    let mut lines = vec![format!(
        "{} {}, start ({}, {}): {} ({}, t = {} of {})",
        ["(a, b)", "(c, d)", "(e, f)"][k.min(2)],
        run.parameters(),
        num(run.summary.scene.vesicle.center[0]),
        num(run.summary.scene.vesicle.center[1]),
        run.labels(),
        run.summary.status,
        format!("{:.1}", run.t_end()),
        num(run.summary.scene.duration)
    )];
    let extra = dynamics_numbers(run, |f| format!("tank-treading {f:.3} turns per time unit"));
    if !extra.is_empty() {
        lines.push(extra.join(", "));
    }
    lines
}

/// d(t) from 0 up (how near the vortex centre the vesicle gets is the point).
fn fig3_dispersion(area: &Area, run: &RunData, tr: (f64, f64)) -> DResult {
    let d = segments(&run.rows, |r| r.dispersion);
    let dr = (0.0, padded_range(d.iter().flatten().map(|p| p.1), 0.06).1);
    let mut ch = chart(area, tr, dr, run.time_label(), "dispersion d (R)", false)?;
    bands(&mut ch, &run.rows, dr)?;
    haloed(&mut ch, d, FIG3_INK)
}

/// θ (solid) over α (dashed), unwrapped, on one range.
fn fig3_angles(area: &Area, run: &RunData, tr: (f64, f64)) -> DResult {
    let theta = segments(&run.rows, |r| r.theta_unwrapped);
    let alpha = segments(&run.rows, |r| r.alpha_unwrapped);
    let yr = padded_range(
        theta.iter().chain(alpha.iter()).flatten().map(|p| p.1),
        0.06,
    );
    let mut ch = chart(area, tr, yr, run.time_label(), "angle (rad)", false)?;
    bands(&mut ch, &run.rows, yr)?;
    haloed(&mut ch, alpha, dash_ink(FIG3_INK))?;
    haloed(&mut ch, theta, FIG3_INK)
}

/// The legend over the colour bar, both right of the panels (clear of the data).
fn fig3_key(bar: &Area) -> DResult {
    let (_, bh) = bar.dim_in_pixel();
    legend(
        bar,
        (6, 20),
        &[
            (Glyph::Line(FIG3_INK, 2), "d(t), left".into()),
            (Glyph::Line(FIG3_INK, 2), "θ unwrapped, right".into()),
            (
                Glyph::Line(dash_ink(FIG3_INK), 2),
                "α unwrapped, right".into(),
            ),
        ],
    )?;
    let bar = bar.margin(120, bh.saturating_sub(120 + 420).max(40), 40, 0);
    draw_colour_bar(
        &bar,
        YLGNBU,
        BarScale::Log(KAPPA_LO, KAPPA_HI),
        &curvature_label("|κ_f| at the centre"),
    )
}

// ---------------------------------------------------------------------------------------------
// Fig. 5

/// Snapshots per Fig. 5 strip.
pub const FIG5_SNAPSHOTS: usize = 6;

/// Spacing of the Fig. 5 snapshots along x (R).
const FIG5_SPACING: f64 = 5.0;

/// Fig. 5: shear flow, one strip per run of [`FIG5_SNAPSHOTS`] snapshots (each centred on its
/// own centroid and shifted 5 R further right), node 0 marked, so a turning marker on a steady
/// shape (tank-treading) is told from a turning shape (tumbling).
pub fn fig5(title_text: &str, runs: &[&RunData]) -> String {
    let height = 110 + 250 * runs.len() as u32;
    document((1400, height), &[dash_ink(GRID_INK)], |root| {
        let body = title(root, title_text, Some(&fig5_bracket(runs)))?;
        let (main, side) = body.split_horizontally(1400 - 230);
        let strips = main.split_evenly((runs.len().max(1), 1));
        for (k, (run, area)) in runs.iter().zip(strips.iter()).enumerate() {
            fig5_strip(area, k, run)?;
        }
        legend(&side, (4, 30), &fig5_legend(runs))
    })
}

/// The subtitle: the critical-λ bracket the runs' dynamics labels give, against the paper's.
fn fig5_bracket(runs: &[&RunData]) -> String {
    let labels: Vec<(f64, &str)> = runs
        .iter()
        .map(|r| (r.summary.scene.viscosity_ratio, r.summary.dynamics.name()))
        .collect();
    match critical_bracket(&labels) {
        Some((a, b)) => format!(
            "tank-treading up to λ = {}, tumbling from λ = {}: critical λ between {} and {} (the paper: between 3 and 4)",
            num(a),
            num(b),
            num(a),
            num(b)
        ),
        None => {
            "no clean critical-λ bracket: tank-treading and tumbling λ overlap or one is missing"
                .into()
        }
    }
}

/// Strip `k`: its caption, then the snapshots evenly spaced over the run's window
/// ([`fig5_window`]), each centred on its node mean and shifted 5 R right of the last, node 0
/// marked, its time above it, over the flow direction.
fn fig5_strip(area: &Area, k: usize, run: &RunData) -> DResult {
    let ink = RUN_INKS[k % RUN_INKS.len()];
    let (a, b, why) = fig5_window(run);
    let area = area.margin(4, 14, 0, 0);
    let body = caption(&area, &[fig5_caption(run, (a, b), &why)])?;
    let n = FIG5_SNAPSHOTS;
    let xr = (-3.2, FIG5_SPACING * (n - 1) as f64 + 3.2);
    let yr = (-2.6, 2.6);
    let mut ch = chart(
        &body,
        xr,
        yr,
        "x − x_c(t) + 5k (R), snapshot k = 0 … 5",
        "y − y_c (R)",
        false,
    )?;
    line(
        &mut ch,
        vec![(xr.0, 0.0), (xr.1, 0.0)],
        dash_ink(GRID_INK).stroke_width(1),
    )?;
    for m in 0..n {
        let t = a + (b - a) * m as f64 / (n - 1) as f64;
        let Some(sh) = run.shape_near(t) else {
            continue;
        };
        let (mx, my) = node_mean(sh);
        let dx = FIG5_SPACING * m as f64 - mx;
        line(&mut ch, outline(sh, dx, -my), ink.stroke_width(2))?;
        ch.draw_series(std::iter::once(Circle::new(
            (sh.x[0] + dx, sh.y[0] - my),
            5,
            MARKER_INK.filled(),
        )))?;
        ch.draw_series(std::iter::once(Text::new(
            format!("t = {:.1}", sh.t),
            (FIG5_SPACING * m as f64, 2.25),
            (FONT, 14)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Center)),
        )))?;
    }
    Ok(())
}

/// A strip's caption: λ, the dynamics, status and numbers, the window (a, b) shown and why.
fn fig5_caption(run: &RunData, (a, b): (f64, f64), why: &str) -> String {
    let detail = dynamics_numbers(run, |f| format!("membrane turn every {:.1}", 1.0 / f));
    format!(
        "λ = {}: {} ({}{}); t = {:.1} … {:.1}, {}",
        num(run.summary.scene.viscosity_ratio),
        run.summary.dynamics.name().replace('_', "-"),
        run.summary.status,
        if detail.is_empty() {
            String::new()
        } else {
            format!("; {}", detail.join(", "))
        },
        a,
        b,
        why
    )
}

/// The legend: each run's ink by its λ, node 0, the flow direction.
fn fig5_legend(runs: &[&RunData]) -> Vec<(Glyph, String)> {
    let mut entries: Vec<(Glyph, String)> = runs
        .iter()
        .enumerate()
        .map(|(k, r)| {
            (
                Glyph::Line(RUN_INKS[k % RUN_INKS.len()], 2),
                format!("λ = {}", num(r.summary.scene.viscosity_ratio)),
            )
        })
        .collect();
    entries.push((Glyph::Dot(MARKER_INK), "node 0 (material marker)".into()));
    entries.push((
        Glyph::Line(dash_ink(GRID_INK), 1),
        "flow direction, v∞ = γ̇ (y, 0)".into(),
    ));
    entries
}

// ---------------------------------------------------------------------------------------------
// Robustness

/// The robustness runs' dispersion against time, one curve per run.
pub fn robustness(title_text: &str, runs: &[&RunData]) -> String {
    document((1150, 620), &[], |root| {
        let body = title(
            root,
            title_text,
            Some(
                "the paper's claims: inward from 5 % of the vortex size off the edge; outward from 5 % off the centre; outward under a 10× smaller time step",
            ),
        )?;
        let (plot, side) = body.split_horizontally(1150 - 400);
        let t_max = runs.iter().map(|r| r.t_end()).fold(1e-6, f64::max);
        let dr = padded_range(
            runs.iter()
                .flat_map(|r| r.rows.iter().filter_map(|x| x.dispersion)),
            0.05,
        );
        let mut ch = chart(
            &plot,
            (0.0, t_max),
            (dr.0.max(0.0), dr.1),
            "time t (π/γ̇)",
            "dispersion d (R)",
            true,
        )?;
        let mut entries = Vec::new();
        for (k, run) in runs.iter().enumerate() {
            let ink = RUN_INKS[k % RUN_INKS.len()];
            for seg in segments(&run.rows, |r| r.dispersion) {
                line(&mut ch, seg, ink.stroke_width(2))?;
            }
            let s = &run.summary.scene;
            let dt = if s.resolution.dt < 1e-3 {
                format!(", Δt ≤ {}", num(s.resolution.dt))
            } else {
                String::new()
            };
            entries.push((
                Glyph::Line(ink, 2),
                format!(
                    "{}, start ({}, {}){}",
                    run.parameters(),
                    num(s.vesicle.center[0]),
                    num(s.vesicle.center[1]),
                    dt
                ),
            ));
            entries.push((
                Glyph::Line(WHITE, 1),
                format!(
                    "   → {} ({}, t = {:.0})",
                    run.labels(),
                    run.summary.status,
                    run.t_end()
                ),
            ));
        }
        legend(&side, (6, 20), &entries)
    })
}
