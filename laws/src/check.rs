//! Parameter checks shared by every checked constructor: each returns the value when it
//! passes and a `LawError` naming the parameter when it does not.

use crate::error::LawError;

/// `value` must be finite.
pub(crate) fn finite(param: &'static str, value: f64) -> Result<f64, LawError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(LawError::NotFinite { param, value })
    }
}

/// `value` must be finite and strictly positive.
pub(crate) fn positive(param: &'static str, value: f64) -> Result<f64, LawError> {
    at_least(param, finite(param, value)?, 0.0, true)
}

/// `value` must be finite and not negative.
pub(crate) fn non_negative(param: &'static str, value: f64) -> Result<f64, LawError> {
    at_least(param, finite(param, value)?, 0.0, false)
}

/// `value` must be a finite volume fraction in (0, 1].
pub(crate) fn fraction(param: &'static str, value: f64) -> Result<f64, LawError> {
    let v = positive(param, value)?;
    at_most(param, v, 1.0, false)
}

/// `value >= min` (`strict`: `value > min`).
pub(crate) fn at_least(
    param: &'static str,
    value: f64,
    min: f64,
    strict: bool,
) -> Result<f64, LawError> {
    let ok = if strict { value > min } else { value >= min };
    if ok {
        Ok(value)
    } else {
        Err(LawError::TooSmall {
            param,
            value,
            min,
            strict,
        })
    }
}

/// `value <= max` (`strict`: `value < max`).
pub(crate) fn at_most(
    param: &'static str,
    value: f64,
    max: f64,
    strict: bool,
) -> Result<f64, LawError> {
    let ok = if strict { value < max } else { value <= max };
    if ok {
        Ok(value)
    } else {
        Err(LawError::TooLarge {
            param,
            value,
            max,
            strict,
        })
    }
}

/// `value` must be finite and strictly greater than `other` (already checked).
pub(crate) fn greater(
    param: &'static str,
    value: f64,
    other: &'static str,
    other_value: f64,
) -> Result<f64, LawError> {
    let v = finite(param, value)?;
    if v > other_value {
        Ok(v)
    } else {
        Err(LawError::NotGreater {
            param,
            value: v,
            other,
            other_value,
        })
    }
}

/// Adds `new(phi_m)` (checked: 0 < φm ≤ 1) and `phi_m()` to laws whose only parameter is a
/// jamming or maximum fraction φm held in a field `phi_m`.
macro_rules! phi_m_ctor {
    ($($t:ident),*) => {$(
        impl $t {
            /// Checked constructor: 0 < φm ≤ 1.
            pub fn new(phi_m: f64) -> Result<Self, crate::error::LawError> {
                Ok($t { phi_m: crate::check::fraction("phi_m", phi_m)? })
            }
            /// φm.
            pub fn phi_m(&self) -> f64 {
                self.phi_m
            }
        }
    )*};
}
pub(crate) use phi_m_ctor;
