//! `vesphase sweep SPEC [--results DIR] [--jobs N]`: launch or resume a grid.
//!
//! Layout under `<results>/<name>/`: `spec.json`, `points/<key>/` (scene, summary, trajectory,
//! shapes, checkpoint, claim) and `summary.csv`, rebuilt from the per-point summaries whenever a
//! point finishes (written to a temporary name and renamed, never appended to). Points run
//! longest first on a pool of `--jobs` threads, each simulation single-threaded; a point's
//! result depends only on its scene, so results are bitwise identical whatever `--jobs` is and
//! however often the sweep was interrupted.

use crate::claims::{self, Attempt};
use crate::output::{write_bytes_atomic, write_json_atomic};
use crate::run::{CliError, PointSummary, RunOptions, execute, interrupted};
use crate::spec::{Point, SweepSpec};
use crate::table;
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::collections::VecDeque;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};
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
pub fn run_sweep(args: &SweepArgs) -> Result<SweepReport, CliError> {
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
    let progress = SweepProgress::new(points.len(), report.already_done);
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
            let bar = progress.start(point);
            let mut beat = Heartbeat {
                held: &mut held,
                bar: &bar,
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
            progress.finish(bar);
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
    progress.clear();
    write_table(&root, &points).map_err(|e| io(&root, e))?;
    report.ran = ran.into_inner();
    report.interrupted = interrupted();
    report.failed = points
        .iter()
        .filter(|p| read_summary(&point_dir(&root, p)).is_some_and(|s| s.status == "failed"))
        .count();
    if !report.interrupted {
        crate::figure::render_from_results(&root).map_err(|e| io(&root, e))?;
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

/// Heartbeat of the claim and the point's progress bar, as an observer of the run.
struct Heartbeat<'a, 'b> {
    held: &'a mut claims::Held,
    bar: &'a PointBar<'b>,
}

impl Observer for Heartbeat<'_, '_> {
    fn observe(&mut self, sample: &Sample, _: &State) -> Result<bool, ObserverError> {
        self.held.beat();
        self.bar.set(sample.t);
        Ok(true)
    }
}

/// Progress of a sweep: indicatif bars on a terminal, a log line every 10 s otherwise.
struct SweepProgress {
    multi: Option<MultiProgress>,
    overall: Option<ProgressBar>,
    total: usize,
    done: std::sync::atomic::AtomicUsize,
    last_log: Mutex<Instant>,
    running: Mutex<Vec<(String, f64)>>,
}

/// One running point's bar (terminal) or log entry.
struct PointBar<'a> {
    bar: Option<ProgressBar>,
    label: String,
    progress: &'a SweepProgress,
}

impl SweepProgress {
    fn new(total: usize, done: usize) -> Self {
        let (multi, overall) = if std::io::stderr().is_terminal() {
            let m = MultiProgress::with_draw_target(ProgressDrawTarget::stderr());
            let b = m.add(ProgressBar::new(total as u64));
            b.set_style(
                ProgressStyle::with_template(
                    "points {pos}/{len} [{bar:30}] elapsed {elapsed} ETA {eta}",
                )
                .unwrap()
                .progress_chars("=> "),
            );
            b.set_position(done as u64);
            (Some(m), Some(b))
        } else {
            (None, None)
        };
        Self {
            multi,
            overall,
            total,
            done: done.into(),
            last_log: Mutex::new(Instant::now()),
            running: Mutex::new(Vec::new()),
        }
    }

    fn start(&self, p: &Point) -> PointBar<'_> {
        let label = format!(
            "Ca = {:.4}, λ = {:.4} [{}]",
            p.scene.capillary_or_zero(),
            p.scene.viscosity_ratio,
            p.key
        );
        self.running.lock().unwrap().push((label.clone(), 0.0));
        let bar = self.multi.as_ref().map(|m| {
            let b = m.add(ProgressBar::new((p.scene.duration * 100.0).ceil() as u64));
            b.set_style(
                ProgressStyle::with_template("  {prefix} t = {msg} [{bar:20}]")
                    .unwrap()
                    .progress_chars("=> "),
            );
            b.set_prefix(label.clone());
            b
        });
        PointBar {
            bar,
            label,
            progress: self,
        }
    }

    fn finish(&self, b: PointBar<'_>) {
        if let Some(bar) = &b.bar {
            bar.finish_and_clear();
        }
        self.running.lock().unwrap().retain(|(l, _)| *l != b.label);
    }

    fn point_done(&self) {
        let d = self.done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        if let Some(b) = &self.overall {
            b.set_position(d as u64);
        } else {
            self.log(&format!("{d}/{} points done", self.total));
        }
    }

    fn log(&self, line: &str) {
        match &self.multi {
            Some(m) => {
                let _ = m.println(line);
            }
            None => eprintln!("sweep: {line}"),
        }
    }

    /// Without a terminal: every 10 s, one line with the running points and their times.
    fn tick(&self) {
        if self.multi.is_some() {
            return;
        }
        let mut last = self.last_log.lock().unwrap();
        if last.elapsed() < Duration::from_secs(10) {
            return;
        }
        *last = Instant::now();
        let running: Vec<String> = self
            .running
            .lock()
            .unwrap()
            .iter()
            .map(|(l, t)| format!("{l} at t = {t:.1}"))
            .collect();
        let done = self.done.load(std::sync::atomic::Ordering::Relaxed);
        eprintln!(
            "sweep: {done}/{} points done; running: {}",
            self.total,
            running.join("; ")
        );
    }

    fn clear(&self) {
        if let Some(b) = &self.overall {
            b.finish_and_clear();
        }
    }
}

impl PointBar<'_> {
    fn set(&self, t: f64) {
        if let Some(b) = &self.bar {
            b.set_position((t * 100.0) as u64);
            b.set_message(format!("{t:.1}"));
            return;
        }
        if let Some(e) = self
            .progress
            .running
            .lock()
            .unwrap()
            .iter_mut()
            .find(|(l, _)| *l == self.label)
        {
            e.1 = t;
        }
        self.progress.tick();
    }
}
