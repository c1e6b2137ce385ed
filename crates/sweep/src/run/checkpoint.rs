//! Checkpoints: the full solver state every K steps, written atomically, with the length and
//! checksum of what the output files held at that moment. Resuming checks both files against
//! the checkpoint (present, at least that long, the same bytes), cuts them back to that length
//! and continues from the state, so a resumed run writes exactly the bytes an uninterrupted one
//! would (the state round-trips through JSON exactly: shortest round-trip floats). A
//! checkpoint that does not check out is never resumed from: [`inspect`] says why, naming the
//! file.
//!
//! Write order (crash consistency): the output files are fsynced before the checkpoint that
//! refers to them is written, so a checkpoint on disk never covers data that is not.

use super::digest::{Digest, Hasher};
use super::extension::Extension;
use super::output::Outputs;
use super::provenance::{Build, label_of};
use crate::atomic::write_json_atomic;
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use vesphase_solver::{Observer, ObserverError, Sample, Scene, State};

/// `checkpoint.json`.
#[derive(Serialize, Deserialize)]
pub struct Checkpoint {
    /// Solver state after the step of the last written row.
    pub state: State,
    /// Bytes of `trajectory.csv` up to and including that row.
    pub trajectory_bytes: u64,
    /// Bytes of `shapes.csv` likewise.
    pub shapes_bytes: u64,
    /// Checksums of those bytes (absent in checkpoints of vesphase before 0.1: never trusted).
    #[serde(default)]
    pub outputs: Option<Outputs<Digest>>,
    /// Wall-clock seconds of the time loop up to this checkpoint (over all resumes).
    #[serde(default)]
    pub wall_seconds: f64,
    /// Steps at which earlier sessions of this run resumed from a checkpoint.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub resumed_from: Vec<u64>,
    /// Set when the run is a continuation past its scene's duration: where it ends.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub extension: Option<Extension>,
    /// The build that wrote it ([`super::provenance`]): only that build continues it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub build: Option<Build>,
}

/// Path of a run directory's checkpoint.
pub fn path(dir: &Path) -> PathBuf {
    dir.join("checkpoint.json")
}

/// fsyncs a file's data (any descriptor of it will do), unless this process commits in groups
/// ([`crate::atomic::commit`]).
fn sync(path: &Path) -> std::io::Result<()> {
    crate::atomic::sync_file(&std::fs::File::open(path)?)
}

/// Saves the state with what the output files hold (the writer must have flushed), after
/// fsyncing them, the wall time spent so far and the run's extension, if it is one.
pub fn save(
    dir: &Path,
    state: &State,
    outputs: Outputs<Digest>,
    wall_seconds: f64,
    resumed_from: &[u64],
    extension: Option<&Extension>,
) -> std::io::Result<()> {
    sync(&dir.join("trajectory.csv"))?;
    sync(&dir.join("shapes.csv"))?;
    let cp = Checkpoint {
        state: state.clone(),
        trajectory_bytes: outputs.trajectory.bytes,
        shapes_bytes: outputs.shapes.bytes,
        outputs: Some(outputs),
        wall_seconds,
        resumed_from: resumed_from.to_vec(),
        extension: extension.cloned(),
        build: Some(Build::current()),
    };
    write_json_atomic(&path(dir), &cp)
}

pub use crate::error::Damage;

/// Reads and checks the checkpoint of `dir` for `scene`, changing nothing: `Ok(None)` without
/// one, `Err` naming the file when it cannot be resumed from (unreadable, written by another
/// build — the resume policy of [`super::provenance`] —, of another scene, or an output file
/// missing, shorter than it records, or with other bytes). Cost: one read of
/// the covered bytes.
pub fn inspect(dir: &Path, scene: &Scene) -> Result<Option<Checkpoint>, Damage> {
    let p = path(dir);
    let damaged = |file: PathBuf, problem: String| Damage { file, problem };
    let text = match std::fs::read_to_string(&p) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(damaged(p, format!("cannot be read: {e}"))),
    };
    let cp: Checkpoint = serde_json::from_str(&text)
        .map_err(|e| damaged(p.clone(), format!("is not a valid checkpoint: {e}")))?;
    let Some(outputs) = cp.outputs else {
        return Err(damaged(
            p,
            "has no checksums of the output files (written by an older vesphase), so what it covers cannot be verified".into(),
        ));
    };
    if outputs.trajectory.bytes != cp.trajectory_bytes || outputs.shapes.bytes != cp.shapes_bytes {
        return Err(damaged(
            p,
            "records two different lengths of one file".into(),
        ));
    }
    let current = Build::current();
    if cp.build.as_ref() != Some(&current) {
        return Err(damaged(
            p,
            format!(
                "was written by vesphase {}, and this is vesphase {}: a run is continued only by the build that started it (its result would be two codes'), so it is rerun from its start",
                label_of(cp.build.as_ref()),
                current.label()
            ),
        ));
    }
    let n = scene.resolution.points;
    if cp.state.x.len() != n || cp.state.y.len() != n {
        return Err(damaged(
            p,
            format!("holds {} nodes, the scene has {n}", cp.state.x.len()),
        ));
    }
    for (name, d) in [
        ("trajectory.csv", outputs.trajectory),
        ("shapes.csv", outputs.shapes),
    ] {
        let f = dir.join(name);
        d.verify(&f, false).map_err(|problem| Damage {
            file: f,
            problem: format!("{problem} (checkpoint at step {})", cp.state.step),
        })?;
    }
    Ok(Some(cp))
}

/// [`inspect`], then cuts the outputs back to what the checkpoint covers (rows written after
/// it are recomputed). `Ok(None)` without a checkpoint.
pub fn restore(dir: &Path, scene: &Scene) -> Result<Option<Checkpoint>, Damage> {
    let Some(cp) = inspect(dir, scene)? else {
        return Ok(None);
    };
    for (f, n) in [
        ("trajectory.csv", cp.trajectory_bytes),
        ("shapes.csv", cp.shapes_bytes),
    ] {
        let file = dir.join(f);
        std::fs::OpenOptions::new()
            .write(true)
            .open(&file)
            .and_then(|h| h.set_len(n))
            .map_err(|e| Damage {
                file,
                problem: format!("cannot be cut back to the checkpoint: {e}"),
            })?;
    }
    Ok(Some(cp))
}

/// Observer that saves a checkpoint at the first sample at least `every` steps after the last.
/// Must come after the output writer in a fan-out (it records what the writer has flushed).
pub struct Checkpointer {
    dir: PathBuf,
    every: u64,
    last: u64,
    wall_before: f64,
    start: std::time::Instant,
    outputs: Outputs<Rc<RefCell<Hasher>>>,
    resumed_from: Vec<u64>,
    extension: Option<Extension>,
}

impl Checkpointer {
    /// Checkpoints into `dir` every `every` steps, counting from `start_step`; `wall_before` is
    /// the wall time of earlier sessions of this run; `outputs` are the writer's digests;
    /// `resumed_from` the steps at which this run was resumed so far; `extension` the run's
    /// extension, if it is one.
    pub fn new(
        dir: &Path,
        every: u64,
        start_step: u64,
        wall_before: f64,
        outputs: Outputs<Rc<RefCell<Hasher>>>,
        resumed_from: Vec<u64>,
        extension: Option<Extension>,
    ) -> Self {
        Self {
            dir: dir.to_path_buf(),
            every,
            last: start_step,
            wall_before,
            start: std::time::Instant::now(),
            outputs,
            resumed_from,
            extension,
        }
    }
}

impl Observer for Checkpointer {
    fn observe(&mut self, _: &Sample, state: &State) -> Result<bool, ObserverError> {
        if state.step >= self.last + self.every {
            let outputs = Outputs {
                trajectory: self.outputs.trajectory.borrow().digest(),
                shapes: self.outputs.shapes.borrow().digest(),
            };
            save(
                &self.dir,
                state,
                outputs,
                self.wall_before + self.start.elapsed().as_secs_f64(),
                &self.resumed_from,
                self.extension.as_ref(),
            )?;
            self.last = state.step;
        }
        Ok(true)
    }
}
