//! Checkpoints: the full solver state every K steps, written atomically, with the lengths the
//! output files had at that moment. Resuming truncates the outputs back to those lengths and
//! continues the run from the state, so a resumed run writes exactly the bytes an uninterrupted
//! one would (the state round-trips through JSON exactly: shortest round-trip floats).

use crate::atomic::write_json_atomic;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use vesphase_solver::{Observer, ObserverError, Sample, State};

/// `checkpoint.json`.
#[derive(Serialize, Deserialize)]
pub struct Checkpoint {
    /// Solver state after the step of the last written row.
    pub state: State,
    /// Bytes of `trajectory.csv` up to and including that row.
    pub trajectory_bytes: u64,
    /// Bytes of `shapes.csv` likewise.
    pub shapes_bytes: u64,
    /// Wall-clock seconds of the time loop up to this checkpoint (over all resumes).
    #[serde(default)]
    pub wall_seconds: f64,
}

/// Path of a run directory's checkpoint.
pub fn path(dir: &Path) -> PathBuf {
    dir.join("checkpoint.json")
}

/// Saves the state with the current output lengths (the writer must have flushed) and the wall
/// time spent so far.
pub fn save(dir: &Path, state: &State, wall_seconds: f64) -> std::io::Result<()> {
    let len = |f: &str| std::fs::metadata(dir.join(f)).map(|m| m.len());
    let cp = Checkpoint {
        state: state.clone(),
        trajectory_bytes: len("trajectory.csv")?,
        shapes_bytes: len("shapes.csv")?,
        wall_seconds,
    };
    write_json_atomic(&path(dir), &cp)
}

/// Loads a checkpoint and truncates the outputs to match it. `None` if there is none.
pub fn restore(dir: &Path) -> std::io::Result<Option<Checkpoint>> {
    let p = path(dir);
    if !p.exists() {
        return Ok(None);
    }
    let cp: Checkpoint =
        serde_json::from_str(&std::fs::read_to_string(&p)?).map_err(std::io::Error::other)?;
    for (f, n) in [
        ("trajectory.csv", cp.trajectory_bytes),
        ("shapes.csv", cp.shapes_bytes),
    ] {
        std::fs::OpenOptions::new()
            .write(true)
            .open(dir.join(f))?
            .set_len(n)?;
    }
    Ok(Some(cp))
}

/// Observer that saves a checkpoint at the first sample at least `every` steps after the last.
/// Must come after the output writer in a fan-out (it records the flushed file lengths).
pub struct Checkpointer {
    dir: PathBuf,
    every: u64,
    last: u64,
    wall_before: f64,
    start: std::time::Instant,
}

impl Checkpointer {
    /// Checkpoints into `dir` every `every` steps, counting from `start_step`; `wall_before` is
    /// the wall time of earlier sessions of this run.
    pub fn new(dir: &Path, every: u64, start_step: u64, wall_before: f64) -> Self {
        Self {
            dir: dir.to_path_buf(),
            every,
            last: start_step,
            wall_before,
            start: std::time::Instant::now(),
        }
    }
}

impl Observer for Checkpointer {
    fn observe(&mut self, _: &Sample, state: &State) -> Result<bool, ObserverError> {
        if state.step >= self.last + self.every {
            save(
                &self.dir,
                state,
                self.wall_before + self.start.elapsed().as_secs_f64(),
            )?;
            self.last = state.step;
        }
        Ok(true)
    }
}
