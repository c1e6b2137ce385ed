//! One claimed point's turn: judge what is stored, move it on (a failure up the escalation
//! ladder, an undecided run into its extension, damaged files aside), run or resume its
//! current attempt with the claim's heartbeat, and judge again until it is settled.

use super::claims;
use super::report::Reporter;
use crate::folder::{point_dir, standing};
use crate::policy::{escalate, extend};
use crate::run::PointStatus;
use crate::run::suspension::crowd;
use crate::run::{RunOptions, execute, interrupted, stored};
use crate::spec::{Point, SweepSpec};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use vesphase_solver::{Observer, ObserverError, Sample, State};

/// What the points of one invocation came to, counted across its workers.
#[derive(Debug, Default)]
pub struct Counts {
    /// Points run to their end (completed or stopped early).
    pub ran: AtomicUsize,
    /// Points whose stored files were found damaged and were rerun from their start.
    pub damaged: AtomicUsize,
    /// Points continued from a checkpoint a run before this one left.
    pub resumed: AtomicUsize,
}

/// How one claimed point's turn ended.
pub(super) enum PointRun {
    /// Another process had finished it in the meantime.
    AlreadySettled,
    /// Run to its end (completed or stopped early).
    Ran,
    /// Failed at the top of the escalation ladder.
    Failed,
    /// Interrupted, or its files could not be set aside.
    Stopped,
}

/// Runs the claimed point in `dir` until it is settled: judges what is stored ([`settle`]:
/// damaged files are named and set aside, a failure climbs the escalation ladder, an undecided
/// run begins its extension), resumes or starts its current attempt, and judges again. A
/// point found with a checkpoint of an earlier run (not its extension's) counts in
/// `counts.resumed`, one whose files are damaged in `counts.damaged`.
pub(super) fn run_point(
    spec: &SweepSpec,
    root: &Path,
    point: &Point,
    held: &mut claims::Held,
    progress: &dyn Reporter,
    counts: &Counts,
) -> PointRun {
    let dir = &point_dir(root, point);
    let mut ran = false;
    loop {
        let current = standing(root, point, spec);
        if !ran && matches!(current.stored, stored::Stored::Resumable(_)) {
            counts.resumed.fetch_add(1, Ordering::Relaxed);
        }
        match settle(&current, point, dir, progress, &counts.damaged) {
            Turn::Again => continue,
            Turn::Done(failed) => {
                return match (ran, failed) {
                    (false, _) => PointRun::AlreadySettled,
                    (true, true) => PointRun::Failed,
                    (true, false) => PointRun::Ran,
                };
            }
            Turn::Stop => return PointRun::Stopped,
            Turn::Run => {}
        }
        let mut beat = Heartbeat {
            held: &mut *held,
            point,
            progress,
        };
        let result = if current.scene.suspension.is_some() {
            crowd::execute_crowd(&current.scene, dir, &mut |t| beat.advanced(t))
        } else {
            execute(
                &current.scene,
                dir,
                RunOptions {
                    resume: true,
                    checkpoint_every: Some(spec.checkpoint_every),
                    early_stop: spec.early_stop,
                    extra: vec![&mut beat],
                    keep_final_state: Some(&|s| extend::wants_final_state(spec, s)),
                },
            )
        };
        ran = true;
        match result {
            Ok(_) => {}
            Err(e) if e.is_interrupted() => return PointRun::Stopped,
            Err(e) => {
                progress.log(&format!("{}: {e}", point_label(point, current.points)));
                // A failure that left no summary (an I/O error, a scene the solver refuses) is
                // not a run's verdict: leave the point for a later sweep instead of retrying.
                if !dir.join("summary.json").exists() {
                    return PointRun::Stopped;
                }
            }
        }
        if interrupted() {
            return PointRun::Stopped;
        }
    }
}

/// What to do next with a claimed point, given what is stored.
enum Turn {
    /// Run (or resume) its current attempt.
    Run,
    /// Look again: its files were just moved on (a failure set aside, an extension begun).
    Again,
    /// Settled; whether it failed.
    Done(bool),
    /// Leave it (its files could not be moved on).
    Stop,
}

/// Judges what is stored for a point and moves it on: a failure with a finer N left is set
/// aside for the next rung, an undecided finished run begins its extension, damaged files are
/// set aside for a rerun from the start.
fn settle(
    current: &escalate::Current,
    point: &Point,
    dir: &Path,
    progress: &dyn Reporter,
    damaged: &AtomicUsize,
) -> Turn {
    let label = point_label(point, current.points);
    match &current.stored {
        stored::Stored::Finished(s) if s.status == PointStatus::Failed && current.can_escalate => {
            match escalate::set_aside_failed(dir, current.points) {
                Ok(to) => progress.log(&format!(
                    "{label}: failed ({}); kept in {}, rerun from its start at the next N",
                    s.reason.as_deref().unwrap_or("no reason given"),
                    to.display()
                )),
                Err(e) => {
                    progress.log(&format!("{label}: cannot set the failed run aside: {e}"));
                    return Turn::Stop;
                }
            }
            Turn::Again
        }
        stored::Stored::Finished(_) if current.extend.is_some() => {
            let e = current.extend.as_ref().unwrap();
            if let Err(err) = extend::begin(dir, e) {
                progress.log(&format!("{label}: cannot start its extension: {err}"));
                return Turn::Stop;
            }
            progress.log(&format!(
                "{label}: {} at t = {}; continued from its last state up to t = {}",
                e.reason, e.from, e.until
            ));
            Turn::Again
        }
        stored::Stored::Finished(s) => Turn::Done(s.status == PointStatus::Failed),
        stored::Stored::Damaged(d) => {
            damaged.fetch_add(1, Ordering::Relaxed);
            match stored::set_aside(dir) {
                Ok(to) => {
                    progress.log(&format!(
                        "{label}: {d}; its files are moved to {} and it is run again from its start",
                        to.display()
                    ));
                    Turn::Run
                }
                Err(e) => {
                    progress.log(&format!(
                        "{label}: {d}; cannot set its files aside ({e}): skipped, fix or remove {} by hand",
                        dir.display()
                    ));
                    Turn::Stop
                }
            }
        }
        stored::Stored::Resumable(_) | stored::Stored::Empty => Turn::Run,
    }
}

/// How messages name a point at N nodes.
fn point_label(point: &Point, n: usize) -> String {
    format!(
        "point {} (Ca = {}, λ = {}{}, N = {n})",
        point.key,
        crate::number::show(point.scene.capillary_or_zero()),
        crate::number::show(point.scene.viscosity_ratio),
        point.crowd_note()
    )
}

/// Heartbeat of the claim and the point's progress, as an observer of the run.
struct Heartbeat<'a> {
    held: &'a mut claims::Held,
    point: &'a Point,
    progress: &'a dyn Reporter,
}

impl Heartbeat<'_> {
    /// The claim's heartbeat, and the point's progress to `t`.
    fn advanced(&mut self, t: f64) {
        self.held.beat();
        self.progress.advanced(self.point, t);
    }
}

impl Observer for Heartbeat<'_> {
    fn observe(&mut self, sample: &Sample, _: &State) -> Result<bool, ObserverError> {
        self.advanced(sample.t);
        Ok(true)
    }
}
