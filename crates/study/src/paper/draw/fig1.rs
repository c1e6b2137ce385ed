//! Fig. 1: the two field maps, then the Fig. 1c/d vesicles in the Taylor–Green cell: the
//! centre's trajectory over the streamlines and five snapshots of the shape.

use super::fields::{self, Field};
use super::*;
use crate::paper::data::RunData;
use vesphase_sweep::plot::svg::num;
use vesphase_sweep::plot::svg::raster::embed_rasters;
use vesphase_sweep::plot::taylor_green::draw_cells;

/// Fig. 1: (a) streamlines over the flow speed, (b) the flow-line curvature map, (c) the λ = 1
/// vesicle started near the cell edge and (d) the λ = 10 vesicle started near the centre, each
/// with its centre's trajectory, five snapshots t0 … t4 at evenly spaced times and the cell
/// edges.
pub fn fig1(title_text: &str, c: &RunData, d: &RunData) -> String {
    let l = c.vortex_size().or(d.vortex_size()).unwrap_or(18.0);
    let mut rasters = Vec::new();
    let svg = document((1400, 1290), &[], |root| {
        let body = title(
            root,
            title_text,
            Some(&format!(
                "Taylor–Green cells of side ℓ = {} R, reduced area ν = {}; snapshots t0 … t4 evenly spaced over each run",
                num(l),
                num(c.summary.scene.vesicle.reduced_area)
            )),
        )?;
        let panels = body.split_evenly((2, 2));
        rasters.push(fields::draw_field_panel(
            &panels[0],
            l,
            Field::Speed,
            "(a) streamlines and flow speed",
            fields::PLACEHOLDERS[0],
        )?);
        rasters.push(fields::draw_field_panel(
            &panels[1],
            l,
            Field::Curvature,
            "(b) flow-line curvature κ_f = v × (v·∇)v / |v|³",
            fields::PLACEHOLDERS[1],
        )?);
        trajectory_panel(&panels[2], "(c)", c, l)?;
        trajectory_panel(&panels[3], "(d)", d, l)?;
        Ok(())
    });
    embed_rasters(svg, &rasters)
}

/// Fig. 1c/d: one Taylor–Green run in its cell.
fn trajectory_panel(area: &Area, letter: &str, run: &RunData, l: f64) -> DResult {
    let s = &run.summary.scene;
    let (x0, y0) = (s.vesicle.center[0], s.vesicle.center[1]);
    let cell = ((x0 / l).floor(), (y0 / l).floor());
    let mut lines = vec![format!(
        "{letter} {}, start ({}, {}), {} of {} time units",
        run.parameters(),
        num(x0),
        num(y0),
        format!("{:.1}", run.t_end()),
        num(s.duration)
    )];
    let mut second = format!("{} ({})", run.labels(), run.summary.status);
    if let Some((a, b)) = run.dispersion_ends() {
        second.push_str(&format!("; d: {a:.2} R → {b:.2} R"));
    }
    lines.push(second);
    let body = caption(area, &lines)?;
    // Snapshots at evenly spaced times from 0 to the last output.
    let t_end = run.t_end();
    let snaps: Vec<&Shape> = (0..5)
        .filter_map(|k| run.shape_near(t_end * k as f64 / 4.0))
        .collect();
    // The start cell, grown to hold the whole trajectory and every snapshot.
    let mut xs: Vec<f64> = vec![cell.0 * l, (cell.0 + 1.0) * l];
    let mut ys: Vec<f64> = vec![cell.1 * l, (cell.1 + 1.0) * l];
    xs.extend(run.rows.iter().map(|r| r.cx));
    ys.extend(run.rows.iter().map(|r| r.cy));
    for sh in &snaps {
        xs.extend(&sh.x);
        ys.extend(&sh.y);
    }
    let (bx, by) = (
        padded_range(xs.into_iter(), 0.03),
        padded_range(ys.into_iter(), 0.03),
    );
    let bbox = square(((bx.0, by.0), (bx.1, by.1)));
    let ((xa, ya), (xb, yb)) = bbox;
    let (plot, side) = square_plot(&body, 190);
    let mut ch = chart(&plot, (xa, xb), (ya, yb), "x (R)", "y (R)", false)?;
    // Streamlines of every visible cell, faint, and the cell edges (separatrices).
    draw_cells(&mut ch, l, bbox, 160, STREAM_INK, EDGE_INK)?;
    // The centre's path, then the snapshots over it.
    let path: Vec<(f64, f64)> = run.rows.iter().map(|r| (r.cx, r.cy)).collect();
    line(&mut ch, path.clone(), TRAJECTORY_INK.stroke_width(1))?;
    let centre = ((cell.0 + 0.5) * l, (cell.1 + 0.5) * l);
    let mut placed: Vec<(f64, f64)> = Vec::new();
    let boxes: Vec<Bbox> = snaps
        .iter()
        .map(|s| {
            let (x0, x1) =
                s.x.iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                        (a.min(v), b.max(v))
                    });
            let (y0, y1) =
                s.y.iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                        (a.min(v), b.max(v))
                    });
            ((x0, y0), (x1, y1))
        })
        .collect();
    for (k, sh) in snaps.iter().enumerate() {
        line(
            &mut ch,
            outline(sh, 0.0, 0.0),
            SNAPSHOT_INKS[k].stroke_width(2),
        )?;
        ch.draw_series(std::iter::once(Circle::new(
            (sh.x[0], sh.y[0]),
            3,
            MARKER_INK.filled(),
        )))?;
        // The label goes just outside the membrane on the side away from the vortex centre,
        // or turned round the snapshot until it is clear of the other snapshots' boxes and the
        // earlier labels; if no side is clear (snapshots piled up near the centre), it is
        // pushed out along the ray from the centre with a leader line back to the membrane.
        let (mx, my) = node_mean(sh);
        let (dx, dy) = (mx - centre.0, my - centre.1);
        let base = if dx.hypot(dy) > 0.5 {
            dy.atan2(dx)
        } else {
            std::f64::consts::FRAC_PI_2 + 1.3 * k as f64
        };
        let span = xb - xa;
        let (hw, hh) = (0.025 * span, 0.02 * span);
        let free = |p: (f64, f64)| {
            boxes.iter().enumerate().all(|(j, b): (usize, &Bbox)| {
                j == k
                    || p.0 + hw < b.0.0
                    || p.0 - hw > b.1.0
                    || p.1 + hh < b.0.1
                    || p.1 - hh > b.1.1
            }) && placed
                .iter()
                .all(|q: &(f64, f64)| (q.0 - p.0).abs() > 2.0 * hw || (q.1 - p.1).abs() > 2.0 * hh)
        };
        let beside = |a: f64| {
            let (ux, uy) = (a.cos(), a.sin());
            let reach =
                sh.x.iter()
                    .zip(&sh.y)
                    .map(|(x, y)| (x - mx) * ux + (y - my) * uy)
                    .fold(0.0_f64, f64::max);
            let off = reach + 0.035 * span;
            (mx + ux * off, my + uy * off)
        };
        let turns = [0.0, 0.6, -0.6, 1.2, -1.2, 1.8, -1.8, 2.4, -2.4, 3.1];
        let mut leader = None;
        let spot = match turns.iter().map(|t| beside(base + t)).find(|p| free(*p)) {
            Some(p) => p,
            None => {
                let start = beside(base);
                let (ux, uy) = (base.cos(), base.sin());
                let mut p = start;
                for step in 1..=40 {
                    p = (
                        start.0 + ux * 0.01 * span * step as f64,
                        start.1 + uy * 0.01 * span * step as f64,
                    );
                    if free(p) {
                        break;
                    }
                }
                leader = Some(start);
                p
            }
        };
        if let Some(from) = leader {
            let back = (spot.0 - base.cos() * hw, spot.1 - base.sin() * hw);
            line(&mut ch, vec![from, back], SNAPSHOT_INKS[k].stroke_width(1))?;
        }
        placed.push(spot);
        let (lx, ly) = spot;
        ch.draw_series(std::iter::once(Text::new(
            format!("t{k}"),
            (lx, ly),
            (FONT, 15)
                .into_font()
                .color(&SNAPSHOT_INKS[k])
                .pos(Pos::new(HPos::Center, VPos::Center)),
        )))?;
    }
    if let (Some(a), Some(b)) = (path.first(), path.last()) {
        ch.draw_series([
            Circle::new(*a, 5, TRAJECTORY_INK.stroke_width(2)),
            Circle::new(*b, 4, TRAJECTORY_INK.filled()),
        ])?;
    }
    let mut entries = vec![
        (
            Glyph::Line(TRAJECTORY_INK, 1),
            "centre's trajectory".to_string(),
        ),
        (Glyph::Ring(TRAJECTORY_INK), "start".to_string()),
        (Glyph::Dot(TRAJECTORY_INK), "end".to_string()),
    ];
    for (k, sh) in snaps.iter().enumerate() {
        entries.push((
            Glyph::Line(SNAPSHOT_INKS[k], 2),
            format!("t{k} = {:.1}", sh.t),
        ));
    }
    entries.push((Glyph::Dot(MARKER_INK), "node 0 (material marker)".into()));
    entries.push((Glyph::Line(EDGE_INK, 2), "cell edge (separatrix)".into()));
    entries.push((Glyph::Cross(EDGE_INK), "vortex centre".into()));
    entries.push((Glyph::Line(STREAM_INK, 1), "streamlines".into()));
    legend(&side, (4, 8), &entries)
}
