//! `vesphase status DIR`: where a sweep stands, read from its results folder alone, so a user can
//! watch a sweep that processes on other machines (a Slurm job array) are running from a login
//! node. Every point of the grid in `spec.json` is one of: done (`summary.json`, completed or
//! stopped early), failed (`summary.json` with status `failed`), running (`claim.json`: host,
//! pid, claim age, heartbeat, how far its trajectory got; a stale claim is flagged), damaged
//! (stored files that do not check out: the next sweep sets them aside and reruns the point) or
//! pending (nothing yet, or a checkpoint a later sweep resumes from). Points are judged by the
//! same functions as `vesphase sweep` ([`standing`]: the current attempt on the
//! escalation ladder, judged by [`crate::run::stored::inspect`]); the points are the grid and
//! the refinement rounds computable from finished points ([`crate::folder::all_points`]). A failed
//! point with a larger N left on its ladder is pending. Nothing is written.
//!
//! DIR is a sweep's results folder (`results/<name>`, holding `spec.json`) or the folder given
//! to `vesphase sweep --results`, in which case every sweep in it is reported.

use crate::error::SweepError;
use crate::run::PointStatus;
use crate::run::stored::Stored;
use crate::schedule::claims::{self, Claim, UNREADABLE_AFTER};
use crate::schedule::{is_settled, point_dir, standing};
use crate::spec::{Point, SweepSpec};
use std::fmt::Write as _;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};

/// Where one sweep stands.
#[derive(Debug)]
pub struct SweepStatus {
    /// The sweep's name (from its `spec.json`).
    pub name: String,
    /// Its results folder.
    pub root: PathBuf,
    /// Points in the grid.
    pub total: usize,
    /// Finished points (completed or stopped early).
    pub done: usize,
    /// Of those, stopped early because their labels were settled.
    pub stopped_early: usize,
    /// Points held by a claim, live or stale, in grid order.
    pub running: Vec<Running>,
    /// Failed points and why, in grid order.
    pub failed: Vec<(Point, String)>,
    /// Points whose stored files do not check out, and what is wrong, in grid order.
    pub damaged: Vec<(Point, String)>,
    /// Finished points made by another build than the running one, with its label
    /// (`run::provenance`), in grid order.
    pub other_builds: Vec<(Point, String)>,
    /// Points nobody holds and nobody has finished.
    pub pending: usize,
    /// Of those, points with a checkpoint to resume from.
    pub pending_checkpointed: usize,
    /// Folders under `points/` that are not in the grid (left by an earlier, edited grid).
    pub outside_grid: usize,
    /// The sweep's claim timeout (seconds; `claim_timeout` in its spec).
    pub claim_timeout: f64,
}

/// A claimed, unfinished point.
#[derive(Debug)]
pub struct Running {
    /// The point.
    pub point: Point,
    /// Its claim; `None` when `claim.json` is empty or torn (being written, or its writer died).
    pub claim: Option<Claim>,
    /// Why the claim is stale (its holder is gone and the next sweep takes the point over).
    pub stale: Option<String>,
    /// Time of the last complete row of the point's trajectory.
    pub t: Option<f64>,
    /// Where the run continues to when it is an extension (its checkpoint says so).
    pub extension: Option<crate::run::Extension>,
}

impl SweepStatus {
    /// Running points whose claim is stale.
    pub fn stale(&self) -> usize {
        self.running.iter().filter(|r| r.stale.is_some()).count()
    }

    /// The one-line total.
    pub fn total_line(&self) -> String {
        format!(
            "total: {} points: {} done, {} running ({} stale), {} failed, {}{} pending",
            self.total,
            self.done,
            self.running.len(),
            self.stale(),
            self.failed.len(),
            if self.damaged.is_empty() {
                String::new()
            } else {
                format!("{} damaged, ", self.damaged.len())
            },
            self.pending
        )
    }

    /// The report: a header, one line per category, one line per running or failed point, the
    /// total. Done and pending points are only counted: a grid can hold hundreds of them.
    pub fn render(&self, now: f64) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "{}: {}", self.name, self.root.display());
        let early = if self.stopped_early > 0 {
            format!(" ({} stopped early, labels settled)", self.stopped_early)
        } else {
            String::new()
        };
        let _ = writeln!(s, "  done     {}{early}", self.done);
        let _ = writeln!(s, "  running  {}", self.running.len());
        for r in &self.running {
            let _ = writeln!(
                s,
                "    {}: {}",
                label(&r.point),
                running_detail(r, now, self.claim_timeout)
            );
        }
        let _ = writeln!(s, "  failed   {}", self.failed.len());
        for (p, reason) in &self.failed {
            let _ = writeln!(s, "    {}: {reason}", label(p));
        }
        if !self.damaged.is_empty() {
            let _ = writeln!(
                s,
                "  damaged  {} (the next sweep sets their files aside and reruns them)",
                self.damaged.len()
            );
            for (p, what) in &self.damaged {
                let _ = writeln!(s, "    {}: {what}", label(p));
            }
        }
        let resumable = if self.pending_checkpointed > 0 {
            format!(" ({} with a checkpoint)", self.pending_checkpointed)
        } else {
            String::new()
        };
        let _ = writeln!(s, "  pending  {}{resumable}", self.pending);
        if !self.other_builds.is_empty() {
            let mut builds: Vec<(&str, usize)> = Vec::new();
            for (_, b) in &self.other_builds {
                match builds.iter_mut().find(|(l, _)| *l == b.as_str()) {
                    Some((_, n)) => *n += 1,
                    None => builds.push((b.as_str(), 1)),
                }
            }
            let list: Vec<String> = builds
                .iter()
                .map(|(l, n)| format!("{n} by vesphase {l}"))
                .collect();
            let _ = writeln!(
                s,
                "  made by another build: {} of the done and failed points ({}; this is vesphase {}); kept as they are, rerun them by removing their folders",
                self.other_builds.len(),
                list.join(", "),
                crate::run::provenance::Build::current().label()
            );
        }
        if self.outside_grid > 0 {
            let _ = writeln!(
                s,
                "  ({} folders under points/ are not in the current grid)",
                self.outside_grid
            );
        }
        let _ = writeln!(s, "{}", self.total_line());
        s
    }
}

/// `Ca = …, λ = … [key]` (with the start when the grid has several).
fn label(p: &Point) -> String {
    let start = if p.start_index > 0 {
        format!(", start {}", p.start_index)
    } else {
        String::new()
    };
    format!(
        "Ca = {}, λ = {}{}{start} [{}]",
        short(p.scene.capillary_or_zero()),
        short(p.scene.viscosity_ratio),
        p.crowd_note(),
        p.key
    )
}

/// Four decimals at most, trailing zeros dropped: log-spaced axes have long values.
fn short(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// `12 s`, `3 min 4 s`, `2 h 5 min`.
pub fn age(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    match s {
        0..60 => format!("{s} s"),
        60..3600 => format!("{} min {} s", s / 60, s % 60),
        _ => format!("{} h {} min", s / 3600, (s % 3600) / 60),
    }
}

fn running_detail(r: &Running, now: f64, timeout: f64) -> String {
    let mut s = match &r.claim {
        Some(c) => format!(
            "host {}, pid {}, claimed {} ago, last heartbeat {} ago",
            c.host,
            c.pid,
            age(now - c.since),
            age(now - c.heartbeat)
        ),
        None => "unreadable claim.json".to_string(),
    };
    if let Some(t) = r.t {
        let _ = match &r.extension {
            Some(e) => write!(
                s,
                ", at t = {} of {} (extended from {}: {})",
                short(t),
                short(e.until),
                short(e.from),
                e.reason
            ),
            None => write!(
                s,
                ", at t = {} of {}",
                short(t),
                short(r.point.scene.duration)
            ),
        };
    }
    if let Some(why) = &r.stale {
        let _ = write!(s, " — STALE ({why}): the next sweep takes it over");
    } else if let Some(ahead) = r.claim.as_ref().and_then(|c| c.future_by(timeout, now)) {
        let _ = write!(
            s,
            " — SUSPECT (heartbeat {} in the future: a clock ahead, or a hand-written claim): a waiting sweep takes it over once it has seen it unchanged for {}",
            age(ahead),
            age(timeout)
        );
    }
    s
}

/// Why `claim` is stale, or `None` while its holder may be alive. [`Claim::stale_reason`]
/// decides; this words it for the report. A heartbeat far in the future is flagged suspect:
/// a sweep takes such a claim over once it has seen it unchanged for the timeout.
fn stale_reason(claim: &Claim, now: f64, timeout: f64) -> Option<String> {
    claim.stale_reason(timeout, now)?;
    let silent = now - claim.heartbeat;
    if silent > timeout {
        Some(format!(
            "no heartbeat for {}, more than {}",
            age(silent),
            age(timeout)
        ))
    } else {
        Some(format!("pid {} is gone on this host", claim.pid))
    }
}

/// `t` of the last complete row of a trajectory that is being appended to. Reads only the
/// file's tail: a trajectory can be megabytes.
fn last_time(path: &Path) -> Option<f64> {
    let mut f = std::fs::File::open(path).ok()?;
    let len = f.metadata().ok()?.len();
    let from = len.saturating_sub(8192);
    f.seek(SeekFrom::Start(from)).ok()?;
    let mut bytes = Vec::new();
    f.read_to_end(&mut bytes).ok()?;
    let tail = String::from_utf8_lossy(&bytes);
    // The last line may be half-written: keep only what ends in a newline.
    let complete = &tail[..tail.rfind('\n')?];
    let row = complete.rsplit('\n').next()?;
    row.split(',').next()?.parse().ok()
}

/// Reads where the sweep in `root` (a folder holding `spec.json`) stands.
pub fn sweep_status(root: &Path) -> Result<SweepStatus, SweepError> {
    let (spec, grid) = crate::folder::load_stored(&root.join("spec.json"))?;
    let (points, _) = crate::folder::scan_points(&spec, &grid, root);
    let now = claims::now();
    let mut st = SweepStatus {
        name: spec.name.clone(),
        root: root.to_path_buf(),
        total: points.len(),
        done: 0,
        stopped_early: 0,
        running: Vec::new(),
        failed: Vec::new(),
        damaged: Vec::new(),
        other_builds: Vec::new(),
        pending: 0,
        pending_checkpointed: 0,
        outside_grid: 0,
        claim_timeout: spec.claim_timeout,
    };
    for p in &points {
        // A summary wins over a claim: a finishing holder writes its summary before it drops
        // the claim. A claimed point's checkpoint is not judged: its holder is writing it.
        let dir = point_dir(root, p);
        if !dir.join("summary.json").exists() && dir.join("claim.json").exists() {
            st.count_claimed(root, p, &spec, now);
        } else {
            st.count_at_rest(root, p, &spec);
        }
    }
    st.outside_grid = outside_grid(root, &points);
    Ok(st)
}

impl SweepStatus {
    /// A claimed point: running — or, where its claim is stale (its holder is gone, so its
    /// files are at rest and can be judged), damaged.
    fn count_claimed(&mut self, root: &Path, p: &Point, spec: &SweepSpec, now: f64) {
        let dir = point_dir(root, p);
        let claim_path = dir.join("claim.json");
        let claim = claims::read(&dir);
        let stale = match &claim {
            Some(c) => stale_reason(c, now, spec.claim_timeout),
            None => claims::file_age(&claim_path)
                .filter(|a| *a > UNREADABLE_AFTER)
                .map(|a| format!("unreadable for {}", age(a))),
        };
        if let Some(why) = &stale {
            if let Stored::Damaged(d) = standing(root, p, spec).stored {
                self.damaged
                    .push((p.clone(), format!("{d} (its claim is stale: {why})")));
                return;
            }
        }
        self.running.push(Running {
            point: p.clone(),
            claim,
            stale,
            t: last_time(&dir.join("trajectory.csv")),
            // Written atomically by its holder: whole or absent, never half.
            extension: std::fs::read_to_string(dir.join("checkpoint.json"))
                .ok()
                .and_then(|t| serde_json::from_str::<crate::run::checkpoint::Checkpoint>(&t).ok())
                .and_then(|cp| cp.extension),
        });
    }

    /// A point nobody holds: done, failed, damaged or pending, by what is stored; a finished
    /// one made by another build is also listed as such.
    fn count_at_rest(&mut self, root: &Path, p: &Point, spec: &SweepSpec) {
        let standing = standing(root, p, spec);
        if !is_settled(&standing) && matches!(standing.stored, Stored::Finished(_)) {
            // Failed at an N below the ladder's top: the next sweep reruns it at the next N.
            self.pending += 1;
            return;
        }
        if let Stored::Finished(s) = &standing.stored {
            let current = crate::run::provenance::Build::current();
            if s.build.as_ref() != Some(&current) {
                let label = crate::run::provenance::label_of(s.build.as_ref());
                self.other_builds.push((p.clone(), label));
            }
        }
        match standing.stored {
            Stored::Finished(s) if s.status == PointStatus::Failed => self.failed.push((
                p.clone(),
                s.reason.unwrap_or_else(|| "no reason given".into()),
            )),
            Stored::Finished(s) => {
                self.done += 1;
                if s.stopped_early {
                    self.stopped_early += 1;
                }
            }
            Stored::Damaged(d) => self.damaged.push((p.clone(), d.to_string())),
            Stored::Resumable(_) => {
                self.pending += 1;
                self.pending_checkpointed += 1;
            }
            Stored::Empty => self.pending += 1,
        }
    }
}

/// Folders under `points/` that belong to no point of the sweep.
fn outside_grid(root: &Path, points: &[Point]) -> usize {
    let Ok(entries) = std::fs::read_dir(root.join("points")) else {
        return 0;
    };
    entries
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_dir())
        .filter(|e| {
            let name = e.file_name();
            !points.iter().any(|p| name.to_str() == Some(p.key.as_str()))
        })
        .count()
}

/// The sweep folders `dir` stands for: itself if it holds `spec.json`, else its subfolders
/// that do (sorted by name). A missing folder, a file, or a folder with no sweep is an error.
pub fn sweep_roots(dir: &Path) -> Result<Vec<PathBuf>, SweepError> {
    if !dir.exists() {
        return Err(SweepError::NoSuchFolder(dir.to_path_buf()));
    }
    if !dir.is_dir() {
        return Err(SweepError::NotAFolder(dir.to_path_buf()));
    }
    if dir.join("spec.json").exists() {
        return Ok(vec![dir.to_path_buf()]);
    }
    let entries = std::fs::read_dir(dir).map_err(|source| SweepError::Read {
        path: dir.to_path_buf(),
        source,
    })?;
    let mut roots: Vec<PathBuf> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.join("spec.json").is_file())
        .collect();
    roots.sort();
    if roots.is_empty() {
        return Err(SweepError::NoSweep(dir.to_path_buf()));
    }
    Ok(roots)
}

/// `vesphase status DIR`: the report of every sweep `DIR` stands for, a blank line between.
pub fn status_report(dir: &Path) -> Result<String, SweepError> {
    let roots = sweep_roots(dir)?;
    let now = claims::now();
    let mut out = String::new();
    for (i, root) in roots.iter().enumerate() {
        if i > 0 {
            out.push('\n');
        }
        out.push_str(&sweep_status(root)?.render(now));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ages_and_numbers_read_short() {
        assert_eq!(age(0.4), "0 s");
        assert_eq!(age(59.4), "59 s");
        assert_eq!(age(125.0), "2 min 5 s");
        assert_eq!(age(7320.0), "2 h 2 min");
        assert_eq!(short(1.0), "1");
        assert_eq!(short(0.31622776601683794), "0.3162");
        assert_eq!(short(10.0), "10");
    }

    #[test]
    fn last_time_skips_a_half_written_row() {
        let dir = std::env::temp_dir().join(format!("vesphase-status-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("trajectory.csv");
        std::fs::write(&p, "t,cx\n0,1\n0.5,1\n1.25,1\n2.5,0.9").unwrap();
        assert_eq!(last_time(&p), Some(1.25));
        std::fs::write(&p, "t,cx\n").unwrap();
        assert_eq!(last_time(&p), None, "a header alone is no time");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
