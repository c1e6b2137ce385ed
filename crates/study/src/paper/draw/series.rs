//! The paper's multi-run figures for `vesphase figure`: Fig. 2 (Taylor–Couette trajectories
//! and angles), Fig. 3 (dispersion and angles over a background banded by the flow-line
//! curvature at the vesicle's centre), Fig. 5 (shear snapshots with a material marker and the
//! critical-λ bracket) and the robustness runs' d(t). Shared helpers are in [`super`], Fig. 1
//! in [`super::fig1`]; as there, each function takes stored runs and returns an SVG document.

use super::*;
use crate::paper::data::{RunData, critical_bracket, fig5_window};
use fields::curvature_label;
use vesphase_sweep::plot::svg::colour::{
    BarScale, YLGNBU, draw_colour_bar, level_colour, level_of,
};
use vesphase_sweep::plot::svg::num;
use vesphase_sweep::plot::taylor_green::{KAPPA_HI, KAPPA_LO, curvature_scaled};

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
            let ink = RUN_INKS[k % RUN_INKS.len()];
            let s = &run.summary.scene;
            let r0 = s.vesicle.center[0].hypot(s.vesicle.center[1]);
            let mut lines = vec![format!(
                "{} {}, start r0 = {} R: {} ({}, t = {} of {})",
                ["(a)", "(b)", "(c)", "(d)"][k.min(3)],
                run.parameters(),
                num(r0),
                run.labels(),
                run.summary.status,
                format!("{:.1}", run.t_end()),
                num(s.duration)
            )];
            if let Some(r) = &run.summary.reason {
                // Wrapped at word boundaries, two lines at most.
                let mut cur = String::new();
                let mut wrapped = Vec::new();
                for w in r.split(' ') {
                    if cur.chars().count() + w.chars().count() > 140 && !cur.is_empty() {
                        wrapped.push(std::mem::take(&mut cur));
                    }
                    if !cur.is_empty() {
                        cur.push(' ');
                    }
                    cur.push_str(w);
                }
                wrapped.push(cur);
                lines.extend(wrapped.into_iter().take(2));
            }
            let area = area.margin(4, 14, 0, 0);
            let body = caption(&area, &lines)?;
            let (left, right) = body.split_horizontally(520);
            // Trajectory, with the start circle and the core.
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
            let (plot, _) = square_plot(&left, 0);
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
            line(&mut ch, path.clone(), ink.stroke_width(2))?;
            if let Some(sh) = run.shapes.first() {
                line(&mut ch, outline(sh, 0.0, 0.0), GRID_INK.stroke_width(2))?;
            }
            if let Some(sh) = run.shapes.last() {
                line(&mut ch, outline(sh, 0.0, 0.0), BLACK.stroke_width(2))?;
            }
            // Angles against time.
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
            )?;
        }
        Ok(())
    })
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
            let mut extra = Vec::new();
            if let Some(i) = run.summary.mean_inclination_deg {
                extra.push(format!("mean inclination {i:.1}°"));
            }
            if let Some(p) = run.summary.tumbling_period {
                extra.push(format!("half-turn period {p:.1}"));
            }
            if let Some(f) = run.summary.tank_treading_frequency {
                extra.push(format!("tank-treading {f:.3} turns per time unit"));
            }
            if !extra.is_empty() {
                lines.push(extra.join(", "));
            }
            let area = area.margin(4, 14, 0, 0);
            let body = caption(&area, &lines)?;
            let halves = body.split_evenly((1, 2));
            let (left, right) = (&halves[0], &halves[1]);
            let tr = (0.0, run.t_end().max(1e-6));
            let d = segments(&run.rows, |r| r.dispersion);
            let dr = padded_range(d.iter().flatten().map(|p| p.1), 0.06);
            // Dispersion from 0: how near the vortex centre the vesicle gets is the point.
            let dr = (0.0, dr.1);
            let mut ch = chart(left, tr, dr, run.time_label(), "dispersion d (R)", false)?;
            bands(&mut ch, run, dr)?;
            for seg in d {
                line(&mut ch, seg.clone(), HALO.stroke_width(5))?;
                line(&mut ch, seg, FIG3_INK.stroke_width(2))?;
            }
            let theta = segments(&run.rows, |r| r.theta_unwrapped);
            let alpha = segments(&run.rows, |r| r.alpha_unwrapped);
            let yr = padded_range(
                theta.iter().chain(alpha.iter()).flatten().map(|p| p.1),
                0.06,
            );
            let mut ch = chart(right, tr, yr, run.time_label(), "angle (rad)", false)?;
            bands(&mut ch, run, yr)?;
            for seg in alpha {
                line(&mut ch, seg.clone(), HALO.stroke_width(5))?;
                line(&mut ch, seg, dash_ink(FIG3_INK).stroke_width(2))?;
            }
            for seg in theta {
                line(&mut ch, seg.clone(), HALO.stroke_width(5))?;
                line(&mut ch, seg, FIG3_INK.stroke_width(2))?;
            }
        }
        let (_, bh) = bar.dim_in_pixel();
        // The legend over the colour bar, both right of the panels (clear of the data).
        legend(
            &bar,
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
    })
}

/// Background bands: one per output interval, coloured by |κ_f| at its start; equal
/// neighbours merged.
fn bands(ch: &mut Chart, run: &RunData, yr: (f64, f64)) -> DResult {
    let mut rects = Vec::new();
    let level = |r: &TrajRow| r.flow_curvature.map(|k| level_of(curvature_scaled(k)));
    let mut i = 0;
    while i + 1 < run.rows.len() {
        let lv = level(&run.rows[i]);
        let mut j = i + 1;
        while j + 1 < run.rows.len() && level(&run.rows[j]) == lv {
            j += 1;
        }
        if let Some(lv) = lv {
            rects.push(Rectangle::new(
                [(run.rows[i].t, yr.0), (run.rows[j].t, yr.1)],
                level_colour(YLGNBU, lv).mix(0.8).filled(),
            ));
        }
        i = j;
    }
    ch.draw_series(rects)?;
    Ok(())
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
        let labels: Vec<(f64, &str)> = runs
            .iter()
            .map(|r| (r.summary.scene.viscosity_ratio, r.summary.dynamics.name()))
            .collect();
        let bracket = match critical_bracket(&labels) {
            Some((a, b)) => format!(
                "tank-treading up to λ = {}, tumbling from λ = {}: critical λ between {} and {} (the paper: between 3 and 4)",
                num(a),
                num(b),
                num(a),
                num(b)
            ),
            None => "no clean critical-λ bracket: tank-treading and tumbling λ overlap or one is missing".into(),
        };
        let body = title(root, title_text, Some(&bracket))?;
        let (main, side) = body.split_horizontally(1400 - 230);
        let strips = main.split_evenly((runs.len().max(1), 1));
        for (k, (run, area)) in runs.iter().zip(strips.iter()).enumerate() {
            let ink = RUN_INKS[k % RUN_INKS.len()];
            let (a, b, why) = fig5_window(run);
            let mut detail = Vec::new();
            if let Some(i) = run.summary.mean_inclination_deg {
                detail.push(format!("mean inclination {i:.1}°"));
            }
            if let Some(p) = run.summary.tumbling_period {
                detail.push(format!("half-turn period {p:.1}"));
            }
            if let Some(f) = run.summary.tank_treading_frequency {
                detail.push(format!("membrane turn every {:.1}", 1.0 / f));
            }
            let lines = vec![format!(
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
            )];
            let area = area.margin(4, 14, 0, 0);
            let body = caption(&area, &lines)?;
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
            let mut drawn = 0;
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
                drawn += 1;
            }
            let _ = drawn;
        }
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
        legend(&side, (4, 30), &entries)
    })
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
