//! The one error type every subcommand returns, and its exit code:
//! 2 for bad input (a file, a key, a flag, a value), 1 for a run that failed.

use rheocal::sim::SimError;
use std::fmt;

/// A user-facing error: one line, and the exit code it maps to.
#[derive(Debug)]
pub enum CliError {
    /// The input was wrong: exit code 2.
    BadInput(String),
    /// The input was fine but the work failed (blow-up, I/O): exit code 1.
    Failed(String),
    /// Whoever read stdout stopped reading (`rheocal ... | head`): not a failure, the
    /// command ends quietly with exit code 0.
    ClosedStdout,
}

impl CliError {
    pub fn bad(msg: impl Into<String>) -> Self {
        CliError::BadInput(msg.into())
    }
    pub fn failed(msg: impl Into<String>) -> Self {
        CliError::Failed(msg.into())
    }
    pub fn exit_code(&self) -> i32 {
        match self {
            CliError::BadInput(_) => 2,
            CliError::Failed(_) => 1,
            CliError::ClosedStdout => 0,
        }
    }
    /// True for the closed-stdout case, which prints nothing.
    pub fn is_closed_stdout(&self) -> bool {
        matches!(self, CliError::ClosedStdout)
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::BadInput(m) | CliError::Failed(m) => {
                // Keep it to one line whatever the source error looked like.
                let one_line: String = m.replace('\n', "; ");
                write!(f, "{one_line}")
            }
            CliError::ClosedStdout => write!(f, "stdout closed"),
        }
    }
}

impl std::error::Error for CliError {}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            return CliError::ClosedStdout;
        }
        CliError::Failed(format!("I/O error: {e}"))
    }
}

/// Engine errors: refused parameters are bad input (exit 2), the rest a failed run (exit 1).
pub fn sim_error(e: SimError) -> CliError {
    match e {
        SimError::BadParams(m) => CliError::bad(m),
        other => CliError::failed(other.to_string()),
    }
}
