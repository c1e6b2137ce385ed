//! The error every command returns: one line for the user and the process exit code.

/// A failure for the command line: message and exit code.
#[derive(Debug)]
pub struct CliError {
    /// One line.
    pub message: String,
    /// Process exit code: 2 bad input, 1 failed run, 130 interrupted.
    pub code: i32,
}

impl CliError {
    /// Bad input (exit 2).
    pub fn input(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            code: 2,
        }
    }
    /// The run itself failed (exit 1).
    pub fn failed(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
            code: 1,
        }
    }
}
