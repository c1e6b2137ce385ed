//! What can go wrong in a study, as data: [`StudyError`]. Its [`Display`](std::fmt::Display) is
//! the line a user reads; the command line decides the exit code.

use std::fmt;
use std::path::PathBuf;
use vesphase_sweep::SweepError;

/// A failure of a study ([`paper`](crate::paper), [`accuracy`](crate::accuracy)): reading
/// scenes, running, reading back or writing.
#[derive(Debug)]
pub enum StudyError {
    /// Reading a scene, preparing a run's folder or running it failed.
    Run(SweepError),
    /// The worker threads of the accuracy ladder could not be started.
    Threads(rayon::ThreadPoolBuildError),
    /// Zero runs at a time were asked for.
    NoJobs,
    /// A run must be simulated but its scene file cannot be read.
    MissingScene {
        /// The scene file.
        path: PathBuf,
        /// The run's name.
        run: String,
        /// Why the run must be simulated.
        why: String,
    },
    /// An output folder could not be created.
    Create {
        /// The folder.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A figure, a scene copy or `summary.json` could not be written.
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A stored run's file cannot be read or parsed.
    StoredRun {
        /// The file.
        path: PathBuf,
        /// Why.
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// A stored run's file holds nothing to draw.
    Empty {
        /// The file.
        path: PathBuf,
        /// What it lacks: `rows`, `shapes`.
        what: &'static str,
    },
}

impl fmt::Display for StudyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Run(e) => write!(f, "{e}"),
            Self::Threads(e) => write!(f, "thread pool: {e}"),
            Self::NoJobs => write!(f, "--jobs: must be >= 1, got 0"),
            Self::MissingScene { path, run, why } => write!(
                f,
                "{}: cannot read the scene of run {run} ({why}); pass --scenes DIR",
                path.display()
            ),
            Self::Create { path, source } => {
                write!(f, "{}: cannot create: {source}", path.display())
            }
            Self::Write { path, source } => write!(f, "{}: {source}", path.display()),
            Self::StoredRun { path, source } => write!(f, "{}: {source}", path.display()),
            Self::Empty { path, what } => write!(f, "{}: no {what}", path.display()),
        }
    }
}

impl std::error::Error for StudyError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Run(e) => Some(e),
            Self::Threads(e) => Some(e),
            Self::Create { source, .. } | Self::Write { source, .. } => Some(source),
            Self::StoredRun { source, .. } => Some(source.as_ref()),
            Self::NoJobs | Self::MissingScene { .. } | Self::Empty { .. } => None,
        }
    }
}

impl From<SweepError> for StudyError {
    fn from(e: SweepError) -> Self {
        Self::Run(e)
    }
}
