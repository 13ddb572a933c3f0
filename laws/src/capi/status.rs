//! The C ABI's status codes (`RHEOCAL_*`), the code of each `LawError`, and
//! `rheocal_status_message`.

use crate::error::LawError;
use std::ffi::{c_char, c_int};

/// Success.
pub const RHEOCAL_OK: c_int = 0;
/// A required pointer was NULL.
pub const RHEOCAL_ERR_NULL: c_int = 1;
/// A parameter was rejected by the checked constructor.
pub const RHEOCAL_ERR_PARAM: c_int = 2;
/// `rheocal_law_build` does not know the law name.
pub const RHEOCAL_ERR_UNKNOWN_LAW: c_int = 3;
/// Wrong number of parameters or arguments.
pub const RHEOCAL_ERR_ARITY: c_int = 4;
/// At least one input was outside the law's domain (its outputs are NaN).
pub const RHEOCAL_ERR_DOMAIN: c_int = 5;
/// A derived parameter (Barker I1) could not be derived.
pub const RHEOCAL_ERR_UNDERIVABLE: c_int = 6;
/// A `RheocalLaw` handle was not filled by `rheocal_law_build`.
pub const RHEOCAL_ERR_BAD_HANDLE: c_int = 7;

/// The status code of a `LawError`.
pub(super) fn code(e: &LawError) -> c_int {
    match e {
        LawError::UnknownLaw { .. } => RHEOCAL_ERR_UNKNOWN_LAW,
        LawError::WrongParamCount { .. } | LawError::MissingParam { .. } => RHEOCAL_ERR_ARITY,
        LawError::Underivable { .. } => RHEOCAL_ERR_UNDERIVABLE,
        _ => RHEOCAL_ERR_PARAM,
    }
}

/// A static description of a status code.
#[no_mangle]
pub extern "C" fn rheocal_status_message(status: c_int) -> *const c_char {
    let msg: &'static [u8] = match status {
        RHEOCAL_OK => b"ok\0",
        RHEOCAL_ERR_NULL => b"a required pointer is NULL\0",
        RHEOCAL_ERR_PARAM => b"a parameter is outside its domain\0",
        RHEOCAL_ERR_UNKNOWN_LAW => b"unknown law name\0",
        RHEOCAL_ERR_ARITY => b"wrong number of parameters or arguments\0",
        RHEOCAL_ERR_DOMAIN => b"an input is outside the law's domain (NaN returned)\0",
        RHEOCAL_ERR_UNDERIVABLE => b"a derived parameter could not be derived\0",
        RHEOCAL_ERR_BAD_HANDLE => b"the law handle was not filled by rheocal_law_build\0",
        _ => b"unknown status\0",
    };
    msg.as_ptr() as *const c_char
}
