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

/// Fig. 1c/d: one Taylor–Green run in its cell: the caption, then a square plot of the cells
/// around the run (streamlines and edges), the centre's path, the labelled snapshots, the
/// start and the end, with the legend beside it.
fn trajectory_panel(area: &Area, letter: &str, run: &RunData, l: f64) -> DResult {
    let body = caption(area, &trajectory_caption(letter, run))?;
    let snaps = snapshots(run);
    let cell = start_cell(run, l);
    let bbox = panel_box(run, cell, l, &snaps);
    let ((xa, ya), (xb, yb)) = bbox;
    let (plot, side) = square_plot(&body, 190);
    let mut ch = chart(&plot, (xa, xb), (ya, yb), "x (R)", "y (R)", false)?;
    draw_cells(&mut ch, l, bbox, 160, STREAM_INK, EDGE_INK)?;
    let path: Vec<(f64, f64)> = run.rows.iter().map(|r| (r.cx, r.cy)).collect();
    line(&mut ch, path.clone(), TRAJECTORY_INK.stroke_width(1))?;
    let centre = ((cell.0 + 0.5) * l, (cell.1 + 0.5) * l);
    draw_snapshots(&mut ch, &snaps, centre, xb - xa)?;
    if let (Some(a), Some(b)) = (path.first(), path.last()) {
        ch.draw_series([
            Circle::new(*a, 5, TRAJECTORY_INK.stroke_width(2)),
            Circle::new(*b, 4, TRAJECTORY_INK.filled()),
        ])?;
    }
    legend(&side, (4, 8), &trajectory_legend(&snaps))
}

/// The panel's caption: the run, its start and time; its labels, status and how d went.
fn trajectory_caption(letter: &str, run: &RunData) -> Vec<String> {
    let s = &run.summary.scene;
    let mut lines = vec![format!(
        "{letter} {}, start ({}, {}), {} of {} time units",
        run.parameters(),
        num(s.vesicle.center[0]),
        num(s.vesicle.center[1]),
        format!("{:.1}", run.t_end()),
        num(s.duration)
    )];
    let mut second = format!("{} ({})", run.labels(), run.summary.status);
    if let Some((a, b)) = run.dispersion_ends() {
        second.push_str(&format!("; d: {a:.2} R → {b:.2} R"));
    }
    lines.push(second);
    lines
}

/// Five snapshots at evenly spaced times from 0 to the last output (fewer where the run
/// stored fewer shapes).
fn snapshots(run: &RunData) -> Vec<&Shape> {
    let t_end = run.t_end();
    (0..5)
        .filter_map(|k| run.shape_near(t_end * k as f64 / 4.0))
        .collect()
}

/// The (column, row) of the cell the run started in, as multiples of ℓ.
fn start_cell(run: &RunData, l: f64) -> (f64, f64) {
    let c = run.summary.scene.vesicle.center;
    ((c[0] / l).floor(), (c[1] / l).floor())
}

/// The start cell grown to hold the whole trajectory and every snapshot, padded by 3 % and
/// made square.
fn panel_box(run: &RunData, cell: (f64, f64), l: f64, snaps: &[&Shape]) -> Bbox {
    let mut xs: Vec<f64> = vec![cell.0 * l, (cell.0 + 1.0) * l];
    let mut ys: Vec<f64> = vec![cell.1 * l, (cell.1 + 1.0) * l];
    xs.extend(run.rows.iter().map(|r| r.cx));
    ys.extend(run.rows.iter().map(|r| r.cy));
    for sh in snaps {
        xs.extend(&sh.x);
        ys.extend(&sh.y);
    }
    let (bx, by) = (
        padded_range(xs.into_iter(), 0.03),
        padded_range(ys.into_iter(), 0.03),
    );
    square(((bx.0, by.0), (bx.1, by.1)))
}

/// Each snapshot's outline with node 0 marked and its label t0 … t4 where [`LabelPlacer`]
/// puts it (with a leader line back to the membrane when it had to be pushed out).
fn draw_snapshots(ch: &mut Chart, snaps: &[&Shape], centre: (f64, f64), span: f64) -> DResult {
    let mut labels = LabelPlacer::new(snaps, centre, span);
    for (k, sh) in snaps.iter().enumerate() {
        line(ch, outline(sh, 0.0, 0.0), SNAPSHOT_INKS[k].stroke_width(2))?;
        ch.draw_series(std::iter::once(Circle::new(
            (sh.x[0], sh.y[0]),
            3,
            MARKER_INK.filled(),
        )))?;
        let (spot, leader) = labels.place(k, sh);
        if let Some((from, back)) = leader {
            line(ch, vec![from, back], SNAPSHOT_INKS[k].stroke_width(1))?;
        }
        ch.draw_series(std::iter::once(Text::new(
            format!("t{k}"),
            spot,
            (FONT, 15)
                .into_font()
                .color(&SNAPSHOT_INKS[k])
                .pos(Pos::new(HPos::Center, VPos::Center)),
        )))?;
    }
    Ok(())
}

/// Places the snapshot labels: just outside the membrane on the side away from the vortex
/// centre, or turned round the snapshot until clear of the other snapshots' boxes and the
/// earlier labels; if no side is clear (snapshots piled up near the centre), pushed out along
/// the ray from the centre, with a leader line back to the membrane.
struct LabelPlacer {
    /// Every snapshot's bounding box.
    boxes: Vec<Bbox>,
    /// The labels placed so far.
    placed: Vec<(f64, f64)>,
    /// The start cell's vortex centre.
    centre: (f64, f64),
    /// The plot's side (data units): labels and gaps scale with it.
    span: f64,
}

impl LabelPlacer {
    fn new(snaps: &[&Shape], centre: (f64, f64), span: f64) -> Self {
        let bounds = |v: &[f64]| {
            v.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                    (a.min(v), b.max(v))
                })
        };
        let boxes = snaps
            .iter()
            .map(|s| {
                let ((x0, x1), (y0, y1)) = (bounds(&s.x), bounds(&s.y));
                ((x0, y0), (x1, y1))
            })
            .collect();
        LabelPlacer {
            boxes,
            placed: Vec::new(),
            centre,
            span,
        }
    }

    /// Half the width and height a label takes.
    fn half_size(&self) -> (f64, f64) {
        (0.025 * self.span, 0.02 * self.span)
    }

    /// Whether a label of snapshot `k` at `p` is clear of the other snapshots and the labels.
    fn free(&self, k: usize, p: (f64, f64)) -> bool {
        let (hw, hh) = self.half_size();
        self.boxes.iter().enumerate().all(|(j, b)| {
            j == k || p.0 + hw < b.0.0 || p.0 - hw > b.1.0 || p.1 + hh < b.0.1 || p.1 - hh > b.1.1
        }) && self
            .placed
            .iter()
            .all(|q| (q.0 - p.0).abs() > 2.0 * hw || (q.1 - p.1).abs() > 2.0 * hh)
    }

    /// The spot just beyond the membrane of `sh` (node mean `m`) in direction `a`.
    fn beside(&self, sh: &Shape, (mx, my): (f64, f64), a: f64) -> (f64, f64) {
        let (ux, uy) = (a.cos(), a.sin());
        let reach =
            sh.x.iter()
                .zip(&sh.y)
                .map(|(x, y)| (x - mx) * ux + (y - my) * uy)
                .fold(0.0_f64, f64::max);
        let off = reach + 0.035 * self.span;
        (mx + ux * off, my + uy * off)
    }

    /// The label spot of snapshot `k`, and the leader line (from the membrane, to the label)
    /// where it had to be pushed out; the spot is kept for the later labels.
    fn place(&mut self, k: usize, sh: &Shape) -> ((f64, f64), Option<((f64, f64), (f64, f64))>) {
        let m = node_mean(sh);
        let (dx, dy) = (m.0 - self.centre.0, m.1 - self.centre.1);
        let base = if dx.hypot(dy) > 0.5 {
            dy.atan2(dx)
        } else {
            std::f64::consts::FRAC_PI_2 + 1.3 * k as f64
        };
        let turns = [0.0, 0.6, -0.6, 1.2, -1.2, 1.8, -1.8, 2.4, -2.4, 3.1];
        let (spot, leader) = match turns
            .iter()
            .map(|t| self.beside(sh, m, base + t))
            .find(|p| self.free(k, *p))
        {
            Some(p) => (p, None),
            None => {
                let start = self.beside(sh, m, base);
                let (ux, uy) = (base.cos(), base.sin());
                let mut p = start;
                for step in 1..=40 {
                    p = (
                        start.0 + ux * 0.01 * self.span * step as f64,
                        start.1 + uy * 0.01 * self.span * step as f64,
                    );
                    if self.free(k, p) {
                        break;
                    }
                }
                let hw = self.half_size().0;
                let back = (p.0 - base.cos() * hw, p.1 - base.sin() * hw);
                (p, Some((start, back)))
            }
        };
        self.placed.push(spot);
        (spot, leader)
    }
}

/// The panel's legend: path, start, end, each snapshot's time, node 0 and the cell's marks.
fn trajectory_legend(snaps: &[&Shape]) -> Vec<(Glyph, String)> {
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
    entries
}
