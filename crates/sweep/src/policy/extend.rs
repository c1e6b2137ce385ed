//! Extension instead of giving up: a point whose run reaches its scene's duration with a label
//! `undetermined` is continued from its last state — not rerun — up to `extend_up_to` times the
//! duration (the spec's field, default [`DEFAULT_UP_TO`]; 1 turns it off), and early stop ends
//! the continuation as soon as its labels settle. Next to a regime boundary the slowest
//! dynamics decide last (the tumbling period grows without bound at the transition), so a
//! fixed horizon would leave exactly the points a boundary needs undecided.
//!
//! The labels that count: `dynamics` always, `migration` wherever the flow has a reference
//! point to migrate from (not shear, where it is undetermined by definition).
//!
//! How it runs (the same for every process and every resume, since it follows from verified
//! files alone): a run that may be continued keeps its final state as `checkpoint.json` beside
//! its summary ([`wants_final_state`]). A settled-looking point whose summary is completed,
//! undetermined and not yet extended, and whose checkpoint holds the state of its last step, is
//! due ([`due`]); [`begin`] writes the extension into the checkpoint and then removes the
//! summary, so the point is an ordinary resumable run (claims, checkpoints, kill -9, Slurm)
//! whose end is the checkpoint's `until`. A crash between the two writes leaves both files; the
//! point is then still due, and [`begin`] is idempotent. A result without its final state (made
//! before extension existed, or by a run that kept none) stands as it is.

use crate::atomic::write_json_atomic;
use crate::run::PointStatus;
use crate::run::checkpoint::{self, Checkpoint};
use crate::run::{Extension, PointSummary};
use crate::spec::SweepSpec;
use std::path::Path;
use vesphase_solver::FlowSpec;

pub use crate::spec::{DEFAULT_UP_TO, MAX_UP_TO};

/// The labels of `s` that are undetermined and could be decided, each with the classifier's
/// reason where it gives one. Empty for a decided point.
pub fn undetermined(s: &PointSummary) -> Vec<String> {
    let reason = |label: &str| {
        s.classification
            .get(format!("{label}_report"))
            .and_then(|v| v.get("reason"))
            .and_then(|r| r.as_str())
            .map(|r| format!("{label} undetermined ({r})"))
            .unwrap_or_else(|| format!("{label} undetermined"))
    };
    let mut out = Vec::new();
    if !s.migration.is_decided() && !matches!(s.scene.flow, FlowSpec::Shear) {
        out.push(reason("migration"));
    }
    if !s.dynamics.is_decided() {
        out.push(reason("dynamics"));
    }
    out
}

/// Whether a run of this sweep that ends with summary `s` keeps its final state: it could
/// be extended (extension on, not an extension itself, a label undetermined).
pub fn wants_final_state(spec: &SweepSpec, s: &PointSummary) -> bool {
    spec.extend_up_to > 1.0 && s.extension.is_none() && !undetermined(s).is_empty()
}

/// The extension the point in `dir` with the verified summary `s` is due, if any: a completed
/// run (reached its duration, not stopped early, not failed), not extended yet, with a label
/// undetermined, and with its final state in `checkpoint.json` (the step of its summary).
/// Cost: one read of the checkpoint, only for an undecided point.
pub fn due(spec: &SweepSpec, dir: &Path, s: &PointSummary) -> Option<Extension> {
    if s.status != PointStatus::Completed || s.stopped_early || !wants_final_state(spec, s) {
        return None;
    }
    let cp = read_checkpoint(dir)?;
    // (A checkpoint that already records this extension is a `begin` cut short by a crash.)
    // Another build's final state is not continued (`run::provenance`): the point stands.
    if cp.state.step != s.steps || cp.build != Some(crate::run::provenance::Build::current()) {
        return None;
    }
    Some(Extension {
        from: s.final_time,
        until: spec.extend_up_to * s.scene.duration,
        reason: undetermined(s).join("; "),
        wall_seconds_before: s.wall_seconds,
    })
}

fn read_checkpoint(dir: &Path) -> Option<Checkpoint> {
    let text = std::fs::read_to_string(checkpoint::path(dir)).ok()?;
    serde_json::from_str(&text).ok()
}

/// Starts the extension `e` of the point in `dir`: records it in the checkpoint (atomically),
/// then removes the summary; the point then resumes from its final state up to `e.until`.
/// Idempotent (see the module's crash note).
pub fn begin(dir: &Path, e: &Extension) -> std::io::Result<()> {
    let mut cp = read_checkpoint(dir)
        .ok_or_else(|| std::io::Error::other("checkpoint.json is gone or unreadable"))?;
    if cp.extension.as_ref() != Some(e) {
        cp.extension = Some(e.clone());
        write_json_atomic(&checkpoint::path(dir), &cp)?;
    }
    match std::fs::remove_file(dir.join("summary.json")) {
        Err(err) if err.kind() != std::io::ErrorKind::NotFound => Err(err),
        _ => Ok(()),
    }
}
