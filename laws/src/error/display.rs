//! The one-line message of each `LawError`. Kept apart from the type because the
//! unknown-law message lists the registry's laws, and the registry's constructors return
//! `LawError`: the type itself imports nothing.

use super::LawError;
use crate::registry::laws;
use std::fmt;

impl fmt::Display for LawError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LawError::NotFinite { param, value } => {
                write!(f, "{param} must be a finite number (got {param} = {value})")
            }
            LawError::TooSmall { param, value, min, strict } => {
                let rule = if *strict { "greater than" } else { "at least" };
                write!(f, "{param} must be {rule} {min} (got {param} = {value})")
            }
            LawError::TooLarge { param, value, max, strict } => {
                let rule = if *strict { "less than" } else { "at most" };
                write!(f, "{param} must be {rule} {max} (got {param} = {value})")
            }
            LawError::NotGreater { param, value, other, other_value } => write!(
                f,
                "{param} must be greater than {other} (got {param} = {value}, {other} = {other_value})"
            ),
            LawError::UnknownLaw { name } => {
                let names: Vec<&str> = laws().iter().map(|s| s.name).collect();
                write!(f, "unknown law '{name}'; valid laws: {}", names.join(", "))
            }
            LawError::WrongParamCount { law, expected, got } => {
                write!(f, "law {law} takes {expected} parameter values (got {got})")
            }
            LawError::MissingParam { law, param } => {
                write!(f, "law {law} needs parameter {param} (it has no default)")
            }
            LawError::Underivable { param, reason } => {
                write!(f, "{param} could not be derived: {reason}")
            }
        }
    }
}
