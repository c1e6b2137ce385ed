//! The point figures a page links to (`points/<key>/trajectory.svg`, [`point_figure`]): drawn
//! in parallel across the machine's cores, and drawn again only when what they show changed.
//!
//! A figure is a function of its inputs (its caption, the flow's vortex size, the bytes of
//! `trajectory.csv` and `shapes.csv`) and of the code that draws it; its first line records
//! the SHA-256 of all of them (`<!-- vesphase point figure sha256:… -->`), so a figure whose
//! record matches is kept as it is. The code is the build's commit and the text of the files
//! that draw the figure (compiled in), so an edit of them, committed or not, redraws every
//! figure once. Without this, `vesphase plot` and every sweep's last step redrew each point's
//! figure (about 0.8 ms each), the most of a 10,000-point folder's plot.

use super::data::safe_key;
use super::{POINT_FIGURE, PagePoint, point_caption};
use crate::atomic::write_derived_atomic;
use crate::plot::{point_figure, suspension_figure};
use rayon::prelude::*;
use sha2::{Digest, Sha256};
use std::io::{self, Read};
use std::path::Path;
use std::sync::OnceLock;

/// The build and the sources that draw a point figure.
const DRAWING_CODE: [&str; 9] = [
    env!("VESPHASE_COMMIT"),
    include_str!("figures.rs"),
    include_str!("../point_figure.rs"),
    include_str!("../suspension_figure.rs"),
    include_str!("../taylor_green.rs"),
    include_str!("../svg/mod.rs"),
    include_str!("../svg/colour.rs"),
    include_str!("../svg/ticks.rs"),
    include_str!("../svg/raster.rs"),
];

/// The hash state after [`DRAWING_CODE`], computed once per process.
fn code_hasher() -> Sha256 {
    static CODE: OnceLock<Sha256> = OnceLock::new();
    CODE.get_or_init(|| {
        let mut h = Sha256::new();
        for part in DRAWING_CODE {
            h.update((part.len() as u64).to_le_bytes());
            h.update(part.as_bytes());
        }
        h
    })
    .clone()
}

/// The first line of a figure drawn from `ctx`, `trajectory` and `shapes` by this build.
fn stamp(ctx: &point_figure::Context, trajectory: &[u8], shapes: &[u8]) -> String {
    let mut h = code_hasher();
    let caption = ctx.caption.join("\n");
    let parts: [&[u8]; 4] = [
        caption.as_bytes(),
        ctx.time_label.as_bytes(),
        trajectory,
        shapes,
    ];
    for part in parts {
        h.update((part.len() as u64).to_le_bytes());
        h.update(part);
    }
    h.update(ctx.vortex_size.map_or(u64::MAX, f64::to_bits).to_le_bytes());
    let hex: String = h.finalize().iter().map(|b| format!("{b:02x}")).collect();
    format!("<!-- vesphase point figure sha256:{hex} -->\n")
}

/// Whether the file at `path` begins with `first_line`.
fn begins_with(path: &Path, first_line: &str) -> bool {
    let mut head = vec![0u8; first_line.len()];
    std::fs::File::open(path)
        .and_then(|mut f| f.read_exact(&mut head))
        .is_ok_and(|()| head == first_line.as_bytes())
}

/// Writes every point's figure that is missing or out of date (see the module docs), in
/// parallel; sets each point's `figure` to whether it has one. Cost: a read and a hash of each
/// point's two CSVs, and the drawing of those whose figure changed.
pub fn write_point_figures(root: &Path, points: &mut [PagePoint]) -> io::Result<()> {
    let drawn: Vec<io::Result<bool>> = points
        .par_iter()
        .map(|p| write_point_figure(root, p))
        .collect();
    for (p, d) in points.iter_mut().zip(drawn) {
        p.figure = d?;
    }
    Ok(())
}

/// Writes `points/<key>/trajectory.svg` of a point from its stored CSVs unless the one there
/// is of the same inputs and code; false when it has no readable `trajectory.csv`.
pub fn write_point_figure(root: &Path, p: &PagePoint) -> io::Result<bool> {
    if !safe_key(p.key()) {
        return Ok(false);
    }
    let dir = root.join("points").join(p.key());
    let trajectory_path = dir.join("trajectory.csv");
    let Ok(trajectory) = std::fs::read(&trajectory_path) else {
        return Ok(false);
    };
    let shapes_path = dir.join("shapes.csv");
    let shapes = std::fs::read(&shapes_path).unwrap_or_default();
    let ctx = context(&dir, p);
    let first_line = stamp(&ctx, &trajectory, &shapes);
    let out = dir.join(POINT_FIGURE);
    if begins_with(&out, &first_line) {
        return Ok(true);
    }
    // A crowd's long-form table (a `vesicle` column first) draws as a suspension.
    let svg = if trajectory.starts_with(b"vesicle,") {
        match suspension_figure::render_suspension_string(&dir) {
            Ok(svg) => svg,
            Err(_) => return Ok(false),
        }
    } else {
        let Ok(rows) = point_figure::trajectory_from(&trajectory, &trajectory_path) else {
            return Ok(false);
        };
        let shapes = point_figure::shapes_from(&shapes, &shapes_path).unwrap_or_default();
        point_figure::render(&ctx, &rows, &shapes)
    };
    write_derived_atomic(&out, format!("{first_line}{svg}").as_bytes())?;
    Ok(true)
}

/// What a point's figure shows besides its CSVs: its caption, and the flow from its
/// `summary.json` (Taylor–Green cells and time unit, or shear's).
fn context(dir: &Path, p: &PagePoint) -> point_figure::Context {
    let summary: Option<serde_json::Value> = std::fs::read_to_string(dir.join("summary.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok());
    let flow = summary.as_ref().and_then(|s| s.pointer("/scene/flow"));
    let tg = flow.and_then(|f| f.get("kind")?.as_str()) == Some("taylor_green");
    let vortex_size = tg.then(|| {
        flow.and_then(|f| f.get("vortex_size")?.as_f64())
            .unwrap_or(18.0)
    });
    point_figure::Context {
        caption: point_caption(p),
        vortex_size,
        time_label: if tg {
            "time t (π/γ̇)"
        } else {
            "time t (1/γ̇)"
        }
        .into(),
    }
}
