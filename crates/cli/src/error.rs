//! The error every command returns: one line for the user and the process exit code. The
//! libraries' errors ([`SweepError`], [`StudyError`]) become one here, and only here, which is
//! where it is decided what is bad input and what is a failed run.

use vesphase_study::StudyError;
use vesphase_sweep::SweepError;

/// Exit code of bad input: a missing or malformed file, a value out of range, an output folder
/// that would be overwritten.
pub const EXIT_INPUT: i32 = 2;
/// Exit code of a run or a file operation that failed.
pub const EXIT_FAILED: i32 = 1;
/// Exit code of a command stopped by Ctrl-C.
pub const EXIT_INTERRUPTED: i32 = 130;

/// A failure for the command line: message and exit code.
#[derive(Debug)]
pub struct CliError {
    /// One line.
    pub message: String,
    /// Process exit code: 2 bad input, 1 failed run, 3 failed points, 130 interrupted.
    pub code: i32,
}

impl CliError {
    /// Bad input (exit 2).
    pub fn input(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            code: EXIT_INPUT,
        }
    }
    /// The run itself failed (exit 1).
    pub fn failed(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            code: EXIT_FAILED,
        }
    }
}

/// The exit code of a sweep library error.
pub fn sweep_exit_code(e: &SweepError) -> i32 {
    match e {
        SweepError::Read { .. }
        | SweepError::Spec { .. }
        | SweepError::Scene(_)
        | SweepError::StoredSpec { .. }
        | SweepError::OtherSweep { .. }
        | SweepError::ShrunkAxes { .. }
        | SweepError::AlreadyHoldsResults { .. }
        | SweepError::Remove { .. }
        | SweepError::Create { .. }
        | SweepError::NoSuchFolder(_)
        | SweepError::NotAFolder(_)
        | SweepError::NoSweep(_) => EXIT_INPUT,
        SweepError::Io { .. }
        | SweepError::Trajectory { .. }
        | SweepError::Damaged(_)
        | SweepError::Threads(_)
        | SweepError::RunFailed { .. } => EXIT_FAILED,
        SweepError::Interrupted { .. } => EXIT_INTERRUPTED,
    }
}

/// The exit code of a study library error.
pub fn study_exit_code(e: &StudyError) -> i32 {
    match e {
        StudyError::Run(e) => sweep_exit_code(e),
        StudyError::NoJobs
        | StudyError::MissingScene { .. }
        | StudyError::Create { .. }
        | StudyError::StoredRun { .. }
        | StudyError::Empty { .. } => EXIT_INPUT,
        StudyError::Write { .. } | StudyError::Threads(_) => EXIT_FAILED,
    }
}

impl From<SweepError> for CliError {
    fn from(e: SweepError) -> Self {
        Self {
            code: sweep_exit_code(&e),
            message: e.to_string(),
        }
    }
}

impl From<StudyError> for CliError {
    fn from(e: StudyError) -> Self {
        Self {
            code: study_exit_code(&e),
            message: e.to_string(),
        }
    }
}
