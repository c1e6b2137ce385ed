//! What can go wrong when running a scene or a sweep, as data: [`SweepError`].
//!
//! Each variant holds what the caller needs to act on it (the path at fault, the underlying
//! error, the time an interrupted run reached); its [`Display`](std::fmt::Display) is the one
//! line a user reads. Which variants are bad input and which are failed runs is for the
//! caller to decide (the command line maps them to exit codes).

use std::fmt;
use std::path::PathBuf;
use vesphase_solver::SceneError;

/// Why stored files cannot be trusted: which file, and what is wrong with it.
#[derive(Clone, Debug, PartialEq)]
pub struct Damage {
    /// The file at fault.
    pub file: PathBuf,
    /// What is wrong, in words.
    pub problem: String,
}

impl std::fmt::Display for Damage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.file.display(), self.problem)
    }
}

impl std::error::Error for Damage {}

/// A failure of [`run`](crate::run) or of a sweep ([`schedule`](crate::schedule)).
#[derive(Debug)]
pub enum SweepError {
    /// A file or folder given as input could not be read.
    Read {
        /// The file or folder.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A scene or sweep file is malformed or has a value out of range.
    Spec {
        /// The file.
        path: PathBuf,
        /// The field at fault and what is wrong with it.
        source: SceneError,
    },
    /// The solver refused a scene (or a checkpoint's state for it).
    Scene(SceneError),
    /// A results folder already holds `spec.json` of a sweep that cannot be read.
    StoredSpec {
        /// The stored `spec.json`.
        path: PathBuf,
        /// Why it cannot be read.
        source: SceneError,
    },
    /// A results folder holds the results of another sweep of the same name.
    OtherSweep {
        /// The stored `spec.json`.
        path: PathBuf,
        /// The sweep's name.
        name: String,
        /// How the two sweeps differ, one phrase each.
        differences: Vec<String>,
        /// The sweep's results folder.
        root: PathBuf,
    },
    /// The sweep file drops axis values (or a whole axis) of the sweep stored under its name.
    ShrunkAxes {
        /// The stored `spec.json`.
        path: PathBuf,
        /// The sweep's name.
        name: String,
        /// What is dropped, one phrase per axis.
        lost: Vec<String>,
    },
    /// An output folder already holds a run's files, and overwriting was not asked for.
    AlreadyHoldsResults {
        /// The folder.
        dir: PathBuf,
        /// The run files it holds.
        files: Vec<String>,
    },
    /// An earlier run's file could not be removed to make way for a new run.
    Remove {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// An output folder could not be created.
    Create {
        /// The folder.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// Reading or writing a run's or a sweep's files failed while it ran.
    Io {
        /// The file or folder.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A stored run's `trajectory.csv` could not be read back to resume the classifier.
    Trajectory {
        /// The run's folder.
        dir: PathBuf,
        /// What is wrong with the file.
        source: vesphase_classify::TrajectoryError,
    },
    /// A checkpoint (or an output file it covers) is damaged: the run cannot resume.
    Damaged(Damage),
    /// The worker threads of a sweep could not be started.
    Threads(rayon::ThreadPoolBuildError),
    /// A folder to report on does not exist.
    NoSuchFolder(PathBuf),
    /// A folder to report on is a file.
    NotAFolder(PathBuf),
    /// A folder to report on is no sweep's results folder and holds none.
    NoSweep(PathBuf),
    /// The run was stopped by Ctrl-C.
    Interrupted {
        /// Simulated time reached.
        t: f64,
        /// Where the outputs and `summary.json` were kept, when the run wrote a summary
        /// rather than a checkpoint to resume from.
        kept_in: Option<PathBuf>,
    },
    /// The run failed (diverged, or the solver gave up); its summary and outputs are kept.
    RunFailed {
        /// The solver's reason.
        reason: String,
        /// The run's folder.
        dir: PathBuf,
    },
}

impl fmt::Display for SweepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Read { path, source } => write!(f, "{}: cannot read: {source}", path.display()),
            Self::Spec { path, source } => write!(f, "{}: {source}", path.display()),
            Self::Scene(e) => write!(f, "{e}"),
            Self::StoredSpec { path, source } => write!(
                f,
                "{}: the stored spec cannot be read ({source}); move it away if this folder's results are to be redone",
                path.display()
            ),
            Self::OtherSweep {
                path,
                name,
                differences,
                root,
            } => write!(
                f,
                "{}: holds the results of a different sweep named {name:?}: {}. Its points would be mixed with this one's. \
                 Give this sweep another \"name\", or another --results folder; or, to redo the stored sweep with this spec, remove {} first",
                path.display(),
                differences.join("; "),
                root.display()
            ),
            Self::ShrunkAxes { path, name, lost } => write!(
                f,
                "{}: the sweep {name:?} stored there has points this sweep file no longer has: {}. \
                 Under one name a sweep's axes may only grow (its finished points would drop out of its tables); \
                 keep those values, or give this sweep another \"name\" or another --results folder",
                path.display(),
                lost.join("; ")
            ),
            Self::AlreadyHoldsResults { dir, files } => write!(
                f,
                "{}: already holds results ({}); choose another --out or pass --force to overwrite",
                dir.display(),
                files.join(", ")
            ),
            Self::Remove { path, source } | Self::Io { path, source } => {
                write!(f, "{}: {source}", path.display())
            }
            Self::Create { path, source } => {
                write!(f, "{}: cannot create: {source}", path.display())
            }
            Self::Trajectory { dir, source } => write!(f, "{}: {source}", dir.display()),
            Self::Damaged(d) => write!(
                f,
                "{d}; cannot resume: move the folder's run files away to start afresh"
            ),
            Self::Threads(e) => write!(f, "{e}"),
            Self::NoSuchFolder(dir) => write!(f, "{}: no such folder", dir.display()),
            Self::NotAFolder(dir) => write!(
                f,
                "{}: is a file; give a sweep's results folder (results/<name>) or the folder given to --results",
                dir.display()
            ),
            Self::NoSweep(dir) => write!(
                f,
                "{}: not a sweep's results folder (no spec.json) and holds none",
                dir.display()
            ),
            Self::Interrupted { t, kept_in: None } => write!(
                f,
                "interrupted at t = {t:.3}; resume by running the same command again"
            ),
            Self::Interrupted {
                t,
                kept_in: Some(dir),
            } => write!(
                f,
                "interrupted at t = {t:.3}; outputs and summary.json kept in {}",
                dir.display()
            ),
            Self::RunFailed { reason, dir } => write!(
                f,
                "run failed: {reason}; outputs so far kept in {}",
                dir.display()
            ),
        }
    }
}

impl std::error::Error for SweepError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Read { source, .. }
            | Self::Remove { source, .. }
            | Self::Create { source, .. }
            | Self::Io { source, .. } => Some(source),
            Self::Spec { source, .. } | Self::StoredSpec { source, .. } => Some(source),
            Self::Scene(e) => Some(e),
            Self::Trajectory { source, .. } => Some(source),
            Self::Damaged(d) => Some(d),
            Self::Threads(e) => Some(e),
            _ => None,
        }
    }
}

impl From<SceneError> for SweepError {
    fn from(e: SceneError) -> Self {
        Self::Scene(e)
    }
}

impl From<Damage> for SweepError {
    fn from(d: Damage) -> Self {
        Self::Damaged(d)
    }
}

impl From<rayon::ThreadPoolBuildError> for SweepError {
    fn from(e: rayon::ThreadPoolBuildError) -> Self {
        Self::Threads(e)
    }
}

impl SweepError {
    /// Whether Ctrl-C stopped the run (as opposed to anything going wrong).
    pub fn is_interrupted(&self) -> bool {
        matches!(self, Self::Interrupted { .. })
    }
}
