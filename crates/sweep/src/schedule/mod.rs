//! `vesphase sweep SPEC [--results DIR] [--jobs N]`: launch or resume a grid.
//!
//! Layout under `<results>/<name>/`: `spec.json`, `points/<key>/` (scene, summary, trajectory,
//! shapes, checkpoint, claim) and `summary.csv`, written from the process's [`Ledger`] of
//! settled points (written to a temporary name and renamed, never appended to) at most once a
//! [`TABLE_EVERY`] while points finish, and whole at the end. Points run
//! longest first on a pool of `--jobs` threads, each simulation single-threaded; a point's
//! result depends only on its scene, so results are bitwise identical whatever `--jobs` is and
//! however often the sweep was interrupted.

pub mod claims;
pub mod cost;
mod point;
pub mod report;

pub use point::Counts;
use point::{PointRun, run_point};

pub use report::{Reporter, Silent};

use crate::atomic::{write_derived_atomic, write_json_atomic};
use crate::error::SweepError;
pub use crate::folder::{Ledger, all_points, is_settled, load_spec, point_dir, standing};
use crate::plot::export::Format;
use crate::plot::folder::render_figure;
use crate::run::PointStatus;
use crate::run::interrupted;
use crate::spec::{Point, SweepSpec};
use crate::tables::{Tables, write_table};
use claims::Attempt;
use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// How often, at most, a running sweep rewrites its tables while points finish (and makes
/// what it wrote durable: [`crate::atomic::commit`]). Each rewrite
/// costs O(points) (every row, and a `stat` of each point not yet known to be settled), so
/// rewriting after every point made a sweep's own cost grow like P²; once a second keeps the
/// tables at most a second behind for a user watching them, and is amortised over all the
/// points that finished in that second. The tables are written whole when the sweep ends.
pub const TABLE_EVERY: Duration = Duration::from_secs(1);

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
    /// Points this invocation continued from a checkpoint an earlier run left.
    pub resumed: usize,
    /// Settled points, not failed, whose migration label is undetermined.
    pub undecided_migration: usize,
    /// Settled points, not failed, whose dynamics label is undetermined.
    pub undecided_dynamics: usize,
    /// The spec's `extend_up_to` (how much longer an undecided point was run).
    pub extend_up_to: f64,
    /// Whether Ctrl-C stopped it.
    pub interrupted: bool,
    /// The phase diagram written at the end (not when interrupted), its SVG's path; its PDF and
    /// PNG beside it, so that a finished sweep's figure is ready for a paper or a slide.
    pub figure: Option<PathBuf>,
}

/// Refuses to mix two different sweeps of one name in one results folder: the stored
/// `spec.json` must describe the same sweep ([`SweepSpec::identity_differences`]), and its
/// axes may grow but not lose a value ([`crate::spec::range::lost_values`]).
fn check_identity(
    root: &Path,
    spec: &SweepSpec,
    stored: Option<&SweepSpec>,
) -> Result<(), SweepError> {
    let stored_path = root.join("spec.json");
    let Some(stored) = stored else {
        return Ok(());
    };
    let d = spec.identity_differences(stored);
    if d.is_empty() {
        let axes = |s: &SweepSpec| s.axes_values().unwrap_or_default();
        let lost = crate::spec::range::lost_values(&axes(stored), &axes(spec));
        if lost.is_empty() {
            return Ok(());
        }
        return Err(SweepError::ShrunkAxes {
            path: stored_path,
            name: spec.name.clone(),
            lost,
        });
    }
    Err(SweepError::OtherSweep {
        path: stored_path,
        name: spec.name.clone(),
        differences: d,
        root: root.to_path_buf(),
    })
}

/// The folder's stored `spec.json` as the folder means it ([`SweepSpec::as_stored`]), or
/// `None` for a new folder.
fn stored_spec(root: &Path) -> Result<Option<SweepSpec>, SweepError> {
    let stored_path = root.join("spec.json");
    let Ok(text) = std::fs::read_to_string(&stored_path) else {
        return Ok(None);
    };
    let stored: SweepSpec =
        crate::json::parse(&text, "spec.json").map_err(|source| SweepError::StoredSpec {
            path: stored_path.clone(),
            source,
        })?;
    Ok(Some(stored.as_stored()))
}

/// The sweep file, its grid and its results folder, checked against what the folder already
/// holds: the folder's stored `spec.json` is read once, its rounding adopted (an existing
/// folder's points keep the keys its rounding gave them) and its identity checked.
fn open_folder(args: &SweepArgs) -> Result<(SweepSpec, Vec<Point>, PathBuf), SweepError> {
    let (mut spec, mut grid) = load_spec(&args.spec_path)?;
    let root = args.results.join(&spec.name);
    let stored = stored_spec(&root)?;
    if spec.adopt_rounding(stored.as_ref()) {
        grid = spec.points().map_err(|source| SweepError::Spec {
            path: args.spec_path.clone(),
            source,
        })?;
    }
    check_identity(&root, &spec, stored.as_ref())?;
    Ok((spec, grid, root))
}

/// Runs (or resumes) the sweep; returns once every point is done or Ctrl-C was pressed.
/// Every stored file is checked before it is trusted ([`crate::run::stored::inspect`]): a point
/// whose files are damaged is said so by name and path, its files are set aside, and it is
/// run again from its start. A failed point climbs the escalation ladder ([`crate::policy::escalate`]);
/// after the grid, refinement rounds add points along the spec's boundary ([`crate::policy::refine`]).
pub fn run_sweep(args: &SweepArgs, progress: &dyn Reporter) -> Result<SweepReport, SweepError> {
    let (spec, grid, root) = open_folder(args)?;
    let io = |p: &Path, source: std::io::Error| SweepError::Io {
        path: p.to_path_buf(),
        source,
    };
    crate::atomic::group_commits();
    std::fs::create_dir_all(root.join("points")).map_err(|e| io(&root, e))?;
    write_json_atomic(&root.join("spec.json"), &spec).map_err(|e| io(&root, e))?;
    let mut report = SweepReport {
        root: root.clone(),
        ..Default::default()
    };
    let (first, ledger) = crate::folder::scan_points(&spec, &grid, &root);
    report.already_done = first.iter().filter(|p| ledger.contains(&p.key)).count();
    progress.begin(first.len(), report.already_done);
    let counts = Counts::default();
    let ledger = Mutex::new(ledger);
    let mut points = first;
    loop {
        write_scenes(&root, &points)?;
        run_points(&spec, &root, &points, args.jobs, progress, &counts, &ledger)?;
        if interrupted() {
            break;
        }
        // The next refinement round, now that every point so far is finished (by this process
        // or another: the ledger takes those in first).
        let next = {
            let mut l = ledger.lock().unwrap();
            l.learn(&root, &spec, &points);
            all_points(&spec, &grid, &l)
        };
        if next.len() == points.len() {
            break;
        }
        progress.log(&format!(
            "refinement: {} points added along {} (round {})",
            next.len() - points.len(),
            spec.refine
                .as_ref()
                .map_or(String::new(), |r| r.axis.names()),
            next.last().map_or(0, |p| p.round)
        ));
        points = next;
        progress.grown(points.len());
    }
    progress.end();
    let mut ledger = ledger.into_inner().unwrap();
    ledger.learn(&root, &spec, &points);
    let finished = write_table(&root, &spec, &points, &ledger).map_err(|e| io(&root, e))?;
    // Everything this process wrote is durable before it says what it did.
    crate::atomic::commit(&root).map_err(|e| io(&root, e))?;
    report.total = points.len();
    report.ran = counts.ran.into_inner();
    report.damaged = counts.damaged.into_inner();
    report.resumed = counts.resumed.into_inner();
    report.interrupted = interrupted();
    report.failed = finished
        .iter()
        .filter(|s| s.status == PointStatus::Failed)
        .count();
    let decided = finished.iter().filter(|s| s.status != PointStatus::Failed);
    report.undecided_migration = decided
        .clone()
        .filter(|s| !s.migration.is_decided())
        .count();
    report.undecided_dynamics = decided.filter(|s| !s.dynamics.is_decided()).count();
    report.extend_up_to = spec.extend_up_to;
    if !report.interrupted {
        report.figure = Some(render_figure(&root, &Format::ALL).map_err(|e| io(&root, e))?);
    }
    Ok(report)
}

/// Writes each point's folder and `scene.json` where it has none.
fn write_scenes(root: &Path, points: &[Point]) -> Result<(), SweepError> {
    for p in points {
        let dir = point_dir(root, p);
        let io = |source| SweepError::Io {
            path: dir.clone(),
            source,
        };
        std::fs::create_dir_all(&dir).map_err(io)?;
        // The scene as the spec makes it, for the user: nothing reads it back, so it is
        // written without an fsync (one per point before any runs), and again when a crash
        // of the machine left it empty.
        let scene = dir.join("scene.json");
        if std::fs::metadata(&scene).map_or(true, |m| m.len() == 0) {
            let text = serde_json::to_string_pretty(&p.scene).map_err(std::io::Error::other);
            write_derived_atomic(&scene, format!("{}\n", text.map_err(io)?).as_bytes())
                .map_err(io)?;
        }
    }
    Ok(())
}

/// Runs every unsettled point of `points` on a pool of `jobs` threads, longest first; returns
/// when all are settled, or Ctrl-C was pressed. `counts` counts what became of the points;
/// `ledger` takes in each point as it settles.
fn run_points(
    spec: &SweepSpec,
    root: &Path,
    points: &[Point],
    jobs: usize,
    progress: &dyn Reporter,
    counts: &Counts,
    ledger: &Mutex<Ledger>,
) -> Result<(), SweepError> {
    let pending = longest_first(spec, points, &ledger.lock().unwrap());
    if pending.is_empty() {
        return Ok(());
    }
    let tables = Tables::new(spec, points).map_err(|source| SweepError::Io {
        path: root.to_path_buf(),
        source,
    })?;
    let pool = Pool {
        spec,
        root,
        points,
        tables,
        progress,
        counts,
        queue: Mutex::new(pending.into_iter().collect()),
        elsewhere: Mutex::new(Vec::new()),
        waiting: Mutex::new(claims::Waiting::default()),
        ledger,
        last_table: Mutex::new(Instant::now()),
        draining: AtomicBool::new(false),
        said: Mutex::default(),
    };
    let threads = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()?;
    threads.scope(|s| {
        for _ in 0..jobs.max(1) {
            s.spawn(|_| pool.work());
        }
    });
    Ok(())
}

/// The points `ledger` does not know settled, longest first ([`cost`]: from settled
/// neighbours where there are some), ties by key: the last core is not left alone with the
/// slowest point. Cost O(points) look-ups and one sort.
fn longest_first<'a>(spec: &SweepSpec, points: &'a [Point], ledger: &Ledger) -> Vec<&'a Point> {
    let pending: Vec<&Point> = points.iter().filter(|p| !ledger.contains(&p.key)).collect();
    if pending.is_empty() {
        return pending;
    }
    let finished: Vec<cost::Finished<'_>> = points
        .iter()
        .filter_map(|p| {
            ledger.get(&p.key).map(|s| cost::Finished {
                point: p,
                steps: s.steps,
            })
        })
        .collect();
    let axis = spec.refine.as_ref().map(|r| &r.axis.0[0]);
    let costs = cost::Neighbours::new(&finished, axis);
    let mut costed: Vec<(f64, &Point)> = pending
        .into_iter()
        .map(|p| (costs.estimate(p), p))
        .collect();
    costed.sort_by(|(ca, a), (cb, b)| cb.total_cmp(ca).then_with(|| a.key.cmp(&b.key)));
    costed.into_iter().map(|(_, p)| p).collect()
}

/// What the worker threads of one round share: the queue, the points other processes hold,
/// the claims being waited on, the ledger of settled points and when the tables were last
/// written.
struct Pool<'a> {
    spec: &'a SweepSpec,
    root: &'a Path,
    points: &'a [Point],
    tables: Tables<'a>,
    progress: &'a dyn Reporter,
    counts: &'a Counts,
    queue: Mutex<VecDeque<&'a Point>>,
    elsewhere: Mutex<Vec<&'a Point>>,
    waiting: Mutex<claims::Waiting>,
    ledger: &'a Mutex<Ledger>,
    last_table: Mutex<Instant>,
    /// Whether the queue has run dry and the workers wait on points other processes hold.
    draining: AtomicBool,
    /// The claims whose wait was said.
    said: Mutex<std::collections::HashSet<PathBuf>>,
}

impl<'a> Pool<'a> {
    /// One worker: takes points until none is left (or Ctrl-C), runs each it can claim,
    /// records it in the ledger once settled, and rewrites the tables when they are due.
    fn work(&self) {
        while let Some(point) = self.next() {
            if self.ledger.lock().unwrap().contains(&point.key) {
                continue;
            }
            let dir = point_dir(self.root, point);
            // Judged outside the ledger's lock (a pass over the point's files), so the other
            // workers are not held up by it.
            if dir.join("summary.json").exists() {
                if let Some(s) = crate::folder::ledger::judge(self.root, self.spec, point) {
                    self.ledger.lock().unwrap().record(point, s);
                    continue;
                }
            }
            let Some(mut held) = self.claim(point, &dir) else {
                continue;
            };
            self.progress.started(point);
            let outcome = run_point(
                self.spec,
                self.root,
                point,
                &mut held,
                self.progress,
                self.counts,
            );
            self.progress.finished(point);
            // Judged before the claim goes, so no other process can be moving its files.
            if let Some(s) = crate::folder::ledger::judge(self.root, self.spec, point) {
                self.ledger.lock().unwrap().record(point, s);
            }
            drop(held);
            match outcome {
                PointRun::Ran => {
                    self.counts.ran.fetch_add(1, Ordering::Relaxed);
                    self.progress.point_done();
                }
                PointRun::Failed => self.progress.point_done(),
                PointRun::AlreadySettled | PointRun::Stopped => {}
            }
            self.write_tables_if_due();
        }
    }

    /// Rewrites the tables when [`TABLE_EVERY`] has passed since they last were, taking in the
    /// points other processes settled first. A worker that finds another writing goes on: no
    /// thread waits on a table.
    fn write_tables_if_due(&self) {
        let Ok(mut last) = self.last_table.try_lock() else {
            return;
        };
        if last.elapsed() < TABLE_EVERY {
            return;
        }
        let mut ledger = self.ledger.lock().unwrap();
        ledger.learn(self.root, self.spec, self.points);
        if let Err(e) = self.tables.write(self.root, &ledger) {
            self.progress.log(&format!("summary.csv: {e}"));
        }
        // The second's results made durable in one call (`atomic`'s group commits).
        if let Err(e) = crate::atomic::commit(self.root) {
            self.progress
                .log(&format!("{}: cannot sync: {e}", self.root.display()));
        }
        *last = Instant::now();
    }

    /// The next point to try; once the queue is drained, the points other processes hold, as
    /// long as some are unsettled (taken over if their holder dies). A claim's absence is
    /// enough here: its holder releases it after the summary; the point is judged in full when
    /// it is claimed or the table is built. `None` when all is done or on Ctrl-C.
    fn next(&self) -> Option<&'a Point> {
        loop {
            if interrupted() {
                return None;
            }
            if let Some(p) = self.queue.lock().unwrap().pop_front() {
                return Some(p);
            }
            let waiting_on: Vec<&Point> = std::mem::take(&mut *self.elsewhere.lock().unwrap())
                .into_iter()
                .filter(|p| !is_settled(&standing(self.root, p, self.spec)))
                .collect();
            if waiting_on.is_empty() {
                return None;
            }
            // Only now is this process waiting on others: say so, once per claim.
            self.draining.store(true, Ordering::Relaxed);
            std::thread::sleep(Duration::from_millis(500));
            self.queue.lock().unwrap().extend(waiting_on);
        }
    }

    /// Claims `point` in `dir`; a point another live process holds is put aside to wait on
    /// (said once per claim, once only waiting is left).
    fn claim(&self, point: &'a Point, dir: &Path) -> Option<claims::Held> {
        let timeout = self.spec.claim_timeout;
        let abandoned = |b: &[u8]| self.waiting.lock().unwrap().unchanged_for(dir, b, timeout);
        match claims::try_claim_judged(dir, timeout, &abandoned) {
            Ok(Attempt::Won(h)) => Some(h),
            Ok(Attempt::Busy(claim, bytes)) => {
                // Every sight is recorded (a claim unchanged for the timeout is taken over);
                // it is said only once this process has nothing else to do but wait, and
                // then once per claim (a point passed over while other work remains is not
                // waited on: 8 processes on one folder said so hundreds of times each).
                let news = self.waiting.lock().unwrap().observe(dir, &bytes);
                if self.draining.load(Ordering::Relaxed) {
                    let first = self.said.lock().unwrap().insert(dir.to_path_buf());
                    if news || first {
                        self.progress.log(&wait_message(point, &claim, timeout));
                    }
                }
                self.elsewhere.lock().unwrap().push(point);
                None
            }
            Err(e) => {
                self.progress
                    .log(&format!("point {}: cannot claim: {e}", point.key));
                None
            }
        }
    }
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
        crate::number::show(point.scene.capillary_or_zero()),
        crate::number::show(point.scene.viscosity_ratio)
    )
}
