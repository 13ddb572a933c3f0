//! `SimError`: why a run cannot go on (bad parameters, a blow-up with its step, particle and
//! likely cause, or a file that cannot be read or written). Every part of the engine may
//! import it; it imports nothing.

/// A run that cannot go on.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// Parameters the engine cannot run with (a message naming the parameter).
    BadParams(String),
    /// NaN/inf or an energy blow-up: the step, the particle and the likely cause.
    BlowUp {
        step: u64,
        particle: usize,
        what: String,
    },
    Io(String),
}

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimError::BadParams(m) => write!(f, "{m}"),
            SimError::BlowUp {
                step,
                particle,
                what,
            } => {
                write!(
                    f,
                    "simulation blew up at step {step}, particle {particle}: {what}"
                )
            }
            SimError::Io(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for SimError {}
