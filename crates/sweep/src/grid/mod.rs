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
use crate::run::{PointSummary, RunOptions, execute, interrupted, stored};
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
    /// The sweep's results folder.
    pub root: PathBuf,
    /// Points in the grid.
    pub total: usize,
    /// Points finished before this invocation.
    pub already_done: usize,
    /// Points this invocation ran to the end.
    pub ran: usize,
    /// Points that failed (diverged), this invocation or before.
    pub failed: usize,
    /// Points whose stored files were found damaged and were rerun from their start.
    pub damaged: usize,
    /// Whether Ctrl-C stopped it.
    pub interrupted: bool,
    /// The phase diagram written at the end (not when interrupted).
    pub figure: Option<PathBuf>,
}

/// Estimated relative cost of a point: steps × N³ (the dense solve), ×1.2 with a double layer.
fn cost(p: &Point) -> f64 {
    let s = &p.scene;
    let steps = s.duration / s.resolution.dt;
    let n = s.resolution.points as f64;
    steps * n.powi(3) * if s.viscosity_ratio != 1.0 { 1.2 } else { 1.0 }
}

/// Reads and checks a sweep file: every error names the file and the field.
pub fn load_spec(path: &Path) -> Result<(SweepSpec, Vec<Point>), CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::input(format!("{}: cannot read: {e}", path.display())))?;
    SweepSpec::from_json(&text).map_err(|e| CliError::input(format!("{}: {e}", path.display())))
}

/// Refuses to mix two different sweeps of one name in one results folder: the stored
/// `spec.json` must describe the same sweep (the axes may grow; see
/// [`SweepSpec::identity_differences`]).
fn check_identity(root: &Path, spec: &SweepSpec) -> Result<(), CliError> {
    let stored_path = root.join("spec.json");
    let Ok(text) = std::fs::read_to_string(&stored_path) else {
        return Ok(());
    };
    let stored: SweepSpec = crate::json::parse(&text, "spec.json").map_err(|e| {
        CliError::input(format!(
            "{}: the stored spec cannot be read ({e}); move it away if this folder's results are to be redone",
            stored_path.display()
        ))
    })?;
    let d = spec.identity_differences(&stored);
    if d.is_empty() {
        return Ok(());
    }
    Err(CliError::input(format!(
        "{}: holds the results of a different sweep named {:?}: {}. Its points would be mixed with this one's. \
         Give this sweep another \"name\", or another --results folder; or, to redo the stored sweep with this spec, remove {} first",
        stored_path.display(),
        spec.name,
        d.join("; "),
        root.display()
    )))
}

/// Runs (or resumes) the sweep; returns once every point is done or Ctrl-C was pressed.
/// Every stored file is checked before it is trusted ([`crate::run::stored::inspect`]): a point
/// whose files are damaged is said so by name and path, its files are set aside, and it is
/// run again from its start.
pub fn run_sweep(args: &SweepArgs, progress: &dyn Reporter) -> Result<SweepReport, CliError> {
    let (spec, points) = load_spec(&args.spec_path)?;
    let root = args.results.join(&spec.name);
    let io = |p: &Path, e: std::io::Error| CliError::failed(format!("{}: {e}", p.display()));
    check_identity(&root, &spec)?;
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
        root: root.clone(),
        total: points.len(),
        ..Default::default()
    };
    let mut pending: Vec<&Point> = points
        .iter()
        .filter(|p| !stored::inspect(&point_dir(&root, p), &p.scene).is_finished())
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
    let waiting = Mutex::new(claims::Waiting::default());
    let table_lock = Mutex::new(());
    progress.begin(points.len(), report.already_done);
    let ran = std::sync::atomic::AtomicUsize::new(0);
    let damaged = std::sync::atomic::AtomicUsize::new(0);
    let timeout = spec.claim_timeout;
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
                // (A summary's presence is enough here: it is written last, and the point is
                // checked in full when the table is built.)
                let waiting_on: Vec<&Point> = std::mem::take(&mut *elsewhere.lock().unwrap());
                let waiting_on: Vec<&Point> = waiting_on
                    .into_iter()
                    .filter(|p| !point_dir(&root, p).join("summary.json").exists())
                    .collect();
                if waiting_on.is_empty() {
                    return;
                }
                std::thread::sleep(Duration::from_millis(500));
                queue.lock().unwrap().extend(waiting_on);
                continue;
            };
            let dir = point_dir(&root, point);
            if dir.join("summary.json").exists()
                && stored::inspect(&dir, &point.scene).is_finished()
            {
                continue;
            }
            let abandoned = |b: &[u8]| waiting.lock().unwrap().unchanged_for(&dir, b, timeout);
            let mut held = match claims::try_claim_judged(&dir, timeout, &abandoned) {
                Ok(Attempt::Won(h)) => h,
                Ok(Attempt::Busy(claim, bytes)) => {
                    if waiting.lock().unwrap().observe(&dir, &bytes) {
                        progress.log(&wait_message(point, &claim, timeout));
                    }
                    elsewhere.lock().unwrap().push(point);
                    continue;
                }
                Err(e) => {
                    progress.log(&format!("point {}: cannot claim: {e}", point.key));
                    continue;
                }
            };
            // Ours now: judge what is stored (another process may have finished the point
            // between the check above and our claim).
            match stored::inspect(&dir, &point.scene) {
                stored::Stored::Finished(_) => {
                    drop(held);
                    continue;
                }
                stored::Stored::Damaged(d) => {
                    damaged.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    match stored::set_aside(&dir) {
                        Ok(to) => progress.log(&format!(
                            "point {} (Ca = {}, λ = {}): {d}; its files are moved to {} and it is run again from its start",
                            point.key,
                            point.scene.capillary_or_zero(),
                            point.scene.viscosity_ratio,
                            to.display()
                        )),
                        Err(e) => {
                            progress.log(&format!(
                                "point {}: {d}; cannot set its files aside ({e}): skipped, fix or remove {} by hand",
                                point.key,
                                dir.display()
                            ));
                            continue;
                        }
                    }
                }
                stored::Stored::Resumable(_) | stored::Stored::Empty => {}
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
                    if dir.join("summary.json").exists() {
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
    let finished = write_table(&root, &points).map_err(|e| io(&root, e))?;
    report.ran = ran.into_inner();
    report.damaged = damaged.into_inner();
    report.interrupted = interrupted();
    report.failed = finished.iter().filter(|s| s.status == "failed").count();
    if !report.interrupted {
        report.figure = Some(render_figure(&root).map_err(|e| io(&root, e))?);
    }
    Ok(report)
}

/// What a waiting sweep says, once per claim it waits on.
fn wait_message(point: &Point, claim: &claims::Claim, timeout: f64) -> String {
    let now = claims::now();
    let who = format!("{} pid {}", claim.host, claim.pid);
    let until = match claim.future_by(timeout, now) {
        Some(ahead) => format!(
            "its heartbeat is {ahead:.0} s in the future (a clock ahead, or a hand-written claim), so it is judged by whether it changes: taken over at {} unless it does",
            claims::utc_clock(now + timeout)
        ),
        None => format!(
            "taken over at {} if it gives no sign of life by then (last heartbeat {:.0} s ago, timeout {timeout:.0} s)",
            claims::utc_clock(claim.heartbeat.max(now - timeout) + timeout),
            (now - claim.heartbeat).max(0.0)
        ),
    };
    format!(
        "point {} (Ca = {}, λ = {}) is held by {who}; waiting for it to finish; {until}",
        point.key,
        point.scene.capillary_or_zero(),
        point.scene.viscosity_ratio
    )
}

/// `points/<key>/` of a point.
pub fn point_dir(root: &Path, p: &Point) -> PathBuf {
    root.join("points").join(&p.key)
}

/// The verified summaries of the finished points, in grid order, with their start indices.
pub fn finished_points(root: &Path, points: &[Point]) -> Vec<(usize, PointSummary)> {
    points
        .iter()
        .filter_map(|p| match stored::inspect(&point_dir(root, p), &p.scene) {
            stored::Stored::Finished(s) => Some((p.start_index, *s)),
            _ => None,
        })
        .collect()
}

/// Rebuilds `summary.csv` from every finished, verified point, in grid order; returns their
/// summaries.
pub fn write_table(root: &Path, points: &[Point]) -> std::io::Result<Vec<PointSummary>> {
    let rows = finished_points(root, points);
    write_bytes_atomic(
        &root.join("summary.csv"),
        table::summary_csv(&rows)?.as_bytes(),
    )?;
    write_bytes_atomic(
        &root.join("timing.csv"),
        table::timing_csv(points, &rows)?.as_bytes(),
    )?;
    Ok(rows.into_iter().map(|(_, s)| s).collect())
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
