//! `vesphase accuracy SCENE`: the speed-against-accuracy trade of one scene, measured.
//!
//! The scene is run on a ladder of resolutions — every N of `--points` × every tolerance of
//! `--tolerances` × low-resolution aids (area/length correction and arclength
//! redistribution) on and off, plus the three presets — each to the full duration, with no
//! early stop, so that all end at the same time. The finest rung (the `accurate` preset,
//! unless `--reference` names another) is the reference. Per rung, `accuracy.csv` holds the
//! cost (steps, rejected steps, wall seconds on one core, and the time and wall seconds at
//! which an early-stopped run would have ended), the errors (largest area and length error;
//! distance of the final centre from the reference's and difference of the final dispersions,
//! in R; inclination and tumbling-period differences) and the labels, with whether they match the reference's.
//! `accuracy.svg` plots centre error against wall time with the Pareto front
//! ([`plot`]); the rungs and their comparison with the
//! reference are [`ladder`](mod@ladder).
//!
//! `--fixed-dt` adds fixed-step rungs ([`step_rungs`]) at every N of `--step-points` and every
//! order of `--orders` (order 1 with the correction only, orders 2 and 3 with all aids), and
//! `--no-grid` leaves out the N × tolerance rungs; the CSV's `final_dispersion`,
//! `final_angle_deg` and `final_angle_error_deg` columns then give d(T) and θ(T) per step size
//! (`--duration T`).
//!
//! Rungs run in parallel (`--jobs`), one core each; each rung's wall time is its own thread's.

pub mod ladder;
pub mod plot;

pub use ladder::{Rung, RungResult, ladder, run_ladder, run_rung, step_rungs};

use ladder::{accuracy_csv, compare};
use serde::{Deserialize, Serialize};
use std::path::Path;
use vesphase_sweep::atomic::write_bytes_atomic;

/// What a ladder ran: the scene file (as given) and the duration it was run for. Stored in
/// `accuracy.json` beside the rungs, each of which records its resolution, scene key and build,
/// so that `tests/results_current.rs` can rebuild every rung's scene from today's reading of the
/// file and tell a stale ladder from a current one.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Source {
    pub scene_file: String,
    pub duration: f64,
}

/// `accuracy.json`: the source and, per rung, its result and its comparison with the reference.
#[derive(Serialize)]
struct AccuracyFile<'a> {
    source: &'a Source,
    rungs: Vec<serde_json::Value>,
}

/// Writes `accuracy.csv`, `accuracy.json` (every number, for scripts) and `accuracy.svg` into
/// `out`.
pub fn write_outputs(
    out: &Path,
    source: &Source,
    results: &[RungResult],
    reference: &RungResult,
    title: &str,
    metric: plot::Metric,
) -> std::io::Result<()> {
    std::fs::create_dir_all(out)?;
    write_bytes_atomic(
        &out.join("accuracy.csv"),
        accuracy_csv(results, reference)?.as_bytes(),
    )?;
    let rungs: Vec<_> = results
        .iter()
        .map(|r| serde_json::json!({"rung": r, "against_reference": compare(r, reference)}))
        .collect();
    let file = AccuracyFile { source, rungs };
    let text = serde_json::to_string_pretty(&file).map_err(std::io::Error::other)?;
    write_bytes_atomic(&out.join("accuracy.json"), text.as_bytes())?;
    let svg = plot::render(results, reference, title, metric);
    write_bytes_atomic(&out.join("accuracy.svg"), svg.as_bytes())
}

/// The source (absent in files written before provenance, a bare list of rungs) and the rung
/// results stored in `accuracy.json` (to redraw without simulating, or to check them).
pub fn read_results(out: &Path) -> std::io::Result<(Option<Source>, Vec<RungResult>)> {
    #[derive(Deserialize)]
    struct Row {
        rung: RungResult,
    }
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum File {
        WithSource { source: Source, rungs: Vec<Row> },
        Bare(Vec<Row>),
    }
    let text = std::fs::read_to_string(out.join("accuracy.json"))?;
    let file: File = serde_json::from_str(&text).map_err(std::io::Error::other)?;
    let (source, rows) = match file {
        File::WithSource { source, rungs } => (Some(source), rungs),
        File::Bare(rows) => (None, rows),
    };
    Ok((source, rows.into_iter().map(|r| r.rung).collect()))
}
