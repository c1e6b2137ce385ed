//! `vesphase sweep SPEC [--results DIR] [--jobs N]`: launch or resume a grid.
//!
//! Layout under `<results>/<name>/`: `spec.json`, `points/<key>/` (scene, summary, trajectory,
//! shapes, checkpoint, claim) and `summary.csv`, rebuilt from the per-point summaries whenever a
//! point finishes (written to a temporary name and renamed, never appended to). Points run
//! longest first on a pool of `--jobs` threads, each simulation single-threaded; a point's
//! result depends only on its scene, so results are bitwise identical whatever `--jobs` is and
//! however often the sweep was interrupted.

pub mod claims;
pub mod report;
pub mod spec;
pub mod status;
pub mod table;

pub use report::{Reporter, Silent};
pub use spec::{Point, SweepSpec};

use crate::atomic::{write_bytes_atomic, write_json_atomic};
use crate::error::CliError;
use crate::plot::{self, points_from_summary};
use crate::run::{PointSummary, RunOptions, execute, interrupted};
use claims::Attempt;
use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;
use vesphase_solver::{Observer, ObserverError, Sample, State};

/// What `vesphase sweep` was asked to do.
pub struct SweepArgs {
    /// The sweep file.
    pub spec_path: PathBuf,
    /// Parent of `<name>/` (default `results`).
    pub results: PathBuf,
    /// Worker threads (default: all cores).
    pub jobs: usize,
}

/// Counts at the end of a sweep invocation.
#[derive(Debug, Default)]
pub struct SweepReport {
    /// Points in the grid.
    pub total: usize,
    /// Points finished before this invocation.
    pub already_done: usize,
    /// Points this invocation ran to the end.
    pub ran: usize,
    /// Points that failed (diverged), this invocation or before.
    pub failed: usize,
    /// Whether Ctrl-C stopped it.
    pub interrupted: bool,
}

/// Estimated relative cost of a point: steps × N³ (the dense solve), ×1.2 with a double layer.
fn cost(p: &Point) -> f64 {
    let s = &p.scene;
    let steps = s.duration / s.resolution.dt;
    let n = s.resolution.points as f64;
    steps * n.powi(3) * if s.viscosity_ratio != 1.0 { 1.2 } else { 1.0 }
}

/// Runs (or resumes) the sweep; returns once every point is done or Ctrl-C was pressed.
pub fn run_sweep(args: &SweepArgs, progress: &dyn Reporter) -> Result<SweepReport, CliError> {
    let text = std::fs::read_to_string(&args.spec_path)
        .map_err(|e| CliError::input(format!("{}: cannot read: {e}", args.spec_path.display())))?;
    let (spec, points) = SweepSpec::from_json(&text)
        .map_err(|e| CliError::input(format!("{}: {e}", args.spec_path.display())))?;
    let root = args.results.join(&spec.name);
    let io = |p: &Path, e: std::io::Error| CliError::failed(format!("{}: {e}", p.display()));
    std::fs::create_dir_all(root.join("points")).map_err(|e| io(&root, e))?;
    write_json_atomic(&root.join("spec.json"), &spec).map_err(|e| io(&root, e))?;
    for p in &points {
        let dir = point_dir(&root, p);
        std::fs::create_dir_all(&dir).map_err(|e| io(&dir, e))?;
        if !dir.join("scene.json").exists() {
            write_json_atomic(&dir.join("scene.json"), &p.scene).map_err(|e| io(&dir, e))?;
        }
    }
    let mut report = SweepReport {
        total: points.len(),
        ..Default::default()
    };
    let mut pending: Vec<&Point> = points
        .iter()
        .filter(|p| !is_done(&point_dir(&root, p)))
        .collect();
    report.already_done = points.len() - pending.len();
    // Longest first, ties by key: the last core is not left alone with the slowest point.
    pending.sort_by(|a, b| {
        cost(b)
            .partial_cmp(&cost(a))
            .unwrap()
            .then_with(|| a.key.cmp(&b.key))
    });
    let queue = Mutex::new(pending.into_iter().collect::<VecDeque<_>>());
    let elsewhere: Mutex<Vec<&Point>> = Mutex::new(Vec::new());
    let table_lock = Mutex::new(());
    progress.begin(points.len(), report.already_done);
    let ran = std::sync::atomic::AtomicUsize::new(0);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.max(1))
        .build()
        .map_err(|e| CliError::failed(e.to_string()))?;
    let worker = || {
        loop {
            if interrupted() {
                return;
            }
            let next = queue.lock().unwrap().pop_front();
            let Some(point) = next else {
                // Drained: wait for points other processes hold; take them over if they die.
                let waiting: Vec<&Point> = std::mem::take(&mut *elsewhere.lock().unwrap());
                let waiting: Vec<&Point> = waiting
                    .into_iter()
                    .filter(|p| !is_done(&point_dir(&root, p)))
                    .collect();
                if waiting.is_empty() {
                    return;
                }
                std::thread::sleep(Duration::from_millis(500));
                queue.lock().unwrap().extend(waiting);
                continue;
            };
            let dir = point_dir(&root, point);
            if is_done(&dir) {
                continue;
            }
            let mut held = match claims::try_claim(&dir) {
                Ok(Attempt::Won(h)) => h,
                Ok(Attempt::Busy(_)) => {
                    elsewhere.lock().unwrap().push(point);
                    continue;
                }
                Err(e) => {
                    progress.log(&format!("point {}: cannot claim: {e}", point.key));
                    continue;
                }
            };
            // Another process may have finished the point between the check above and our claim.
            if is_done(&dir) {
                drop(held);
                continue;
            }
            progress.started(point);
            let mut beat = Heartbeat {
                held: &mut held,
                point,
                progress,
            };
            let result = execute(
                &point.scene,
                &dir,
                RunOptions {
                    resume: true,
                    checkpoint_every: Some(spec.checkpoint_every),
                    early_stop: spec.early_stop,
                    extra: vec![&mut beat],
                },
            );
            progress.finished(point);
            match result {
                Ok(_) => {
                    ran.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    progress.point_done();
                }
                Err(e) if e.code == 130 => {}
                Err(e) => {
                    progress.log(&format!(
                        "point {} (Ca = {}, λ = {}): {}",
                        point.key,
                        point.scene.capillary_or_zero(),
                        point.scene.viscosity_ratio,
                        e.message
                    ));
                    if is_done(&dir) {
                        progress.point_done();
                    }
                }
            }
            drop(held);
            let _guard = table_lock.lock().unwrap();
            if let Err(e) = write_table(&root, &points) {
                progress.log(&format!("summary.csv: {e}"));
            }
        }
    };
    pool.scope(|s| {
        for _ in 0..args.jobs.max(1) {
            s.spawn(|_| worker());
        }
    });
    progress.end();
    write_table(&root, &points).map_err(|e| io(&root, e))?;
    report.ran = ran.into_inner();
    report.interrupted = interrupted();
    report.failed = points
        .iter()
        .filter(|p| read_summary(&point_dir(&root, p)).is_some_and(|s| s.status == "failed"))
        .count();
    if !report.interrupted {
        render_figure(&root).map_err(|e| io(&root, e))?;
    }
    Ok(report)
}

/// `points/<key>/` of a point.
pub fn point_dir(root: &Path, p: &Point) -> PathBuf {
    root.join("points").join(&p.key)
}

/// A point is done when its final summary exists (completed, stopped early, or failed).
pub fn is_done(dir: &Path) -> bool {
    dir.join("summary.json").exists()
}

/// The point's summary, if finished.
pub fn read_summary(dir: &Path) -> Option<PointSummary> {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).ok()?).ok()
}

/// Rebuilds `summary.csv` from every finished point's summary, in grid order.
pub fn write_table(root: &Path, points: &[Point]) -> std::io::Result<()> {
    let rows: Vec<(usize, PointSummary)> = points
        .iter()
        .filter_map(|p| read_summary(&point_dir(root, p)).map(|s| (p.start_index, s)))
        .collect();
    write_bytes_atomic(
        &root.join("summary.csv"),
        table::summary_csv(&rows)?.as_bytes(),
    )?;
    write_bytes_atomic(
        &root.join("timing.csv"),
        table::timing_csv(points, &rows)?.as_bytes(),
    )
}

/// `vesphase plot results/<name>`: writes `<root>/phase-diagram.svg` from the stored results
/// alone (`spec.json` for the name and reduced area, `summary.csv` for the labels); returns
/// its path.
pub fn render_figure(root: &Path) -> std::io::Result<PathBuf> {
    let spec_text = std::fs::read_to_string(root.join("spec.json"))?;
    let spec: SweepSpec = serde_json::from_str(&spec_text).map_err(std::io::Error::other)?;
    let points = points_from_summary(root)?;
    let out = root.join("phase-diagram.svg");
    let title = Some(format!("{} ({} points)", spec.name, points.len()));
    plot::html::write_page(root, spec.base.vesicle.reduced_area, title.clone())?;
    plot::render_svg(
        &plot::PhaseDiagram {
            points: &points,
            reduced_area: spec.base.vesicle.reduced_area,
            title,
        },
        &out,
    )?;
    Ok(out)
}

/// Heartbeat of the claim and the point's progress, as an observer of the run.
struct Heartbeat<'a> {
    held: &'a mut claims::Held,
    point: &'a Point,
    progress: &'a dyn Reporter,
}

impl Observer for Heartbeat<'_> {
    fn observe(&mut self, sample: &Sample, _: &State) -> Result<bool, ObserverError> {
        self.held.beat();
        self.progress.advanced(self.point, sample.t);
        Ok(true)
    }
}
