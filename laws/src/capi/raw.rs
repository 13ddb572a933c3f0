//! The raw-pointer helpers both C layers share: optional out-pointers, message buffers,
//! constructor results and batch evaluation over C arrays.

use super::status::{code, RHEOCAL_ERR_DOMAIN, RHEOCAL_ERR_NULL, RHEOCAL_OK};
use crate::error::LawError;
use crate::law::Law1;
use std::ffi::{c_char, c_int};

/// Copies `msg` (truncated, NUL-terminated) into the caller's buffer, if there is one.
///
/// # Safety
/// `buf` is NULL or points to `len` writable bytes.
pub(super) unsafe fn write_message(buf: *mut c_char, len: usize, msg: &str) {
    if buf.is_null() || len == 0 {
        return;
    }
    let n = msg.len().min(len - 1);
    std::ptr::copy_nonoverlapping(msg.as_ptr() as *const c_char, buf, n);
    *buf.add(n) = 0;
}

/// Result of a constructor → status code, writing the value on success.
///
/// # Safety
/// `out` is NULL or valid for writes.
pub(super) unsafe fn store<T>(r: Result<T, LawError>, out: *mut T) -> c_int {
    if out.is_null() {
        return RHEOCAL_ERR_NULL;
    }
    match r {
        Ok(v) => {
            out.write(v);
            RHEOCAL_OK
        }
        Err(e) => code(&e),
    }
}

/// Pointwise value and derivative into optional out-pointers; DOMAIN if the value is NaN.
///
/// # Safety
/// `value` and `deriv` are NULL or valid for writes.
pub(super) unsafe fn write_point(v: f64, d: f64, value: *mut f64, deriv: *mut f64) -> c_int {
    if !value.is_null() {
        *value = v;
    }
    if !deriv.is_null() {
        *deriv = d;
    }
    if v.is_nan() {
        RHEOCAL_ERR_DOMAIN
    } else {
        RHEOCAL_OK
    }
}

/// A batch evaluation over raw arrays: `nx` arguments in `x`, `n` values (and derivatives
/// if `deriv` is not NULL) out; DOMAIN if any value is NaN.
///
/// # Safety
/// `x` points to `nx` doubles, `value` to `n`, `deriv` is NULL or points to `n`.
pub(super) unsafe fn batch(
    x: *const f64,
    nx: usize,
    n: usize,
    value: *mut f64,
    deriv: *mut f64,
    eval: impl Fn(&[f64], &mut [f64]),
    slope: impl Fn(&[f64], &mut [f64]),
) -> c_int {
    if x.is_null() || value.is_null() {
        return RHEOCAL_ERR_NULL;
    }
    let xs = std::slice::from_raw_parts(x, nx);
    let vs = std::slice::from_raw_parts_mut(value, n);
    eval(xs, vs);
    if !deriv.is_null() {
        slope(xs, std::slice::from_raw_parts_mut(deriv, n));
    }
    if vs.iter().any(|v| v.is_nan()) {
        RHEOCAL_ERR_DOMAIN
    } else {
        RHEOCAL_OK
    }
}

/// Batch of a one-argument law.
///
/// # Safety
/// As for `batch` with `nx = n`.
pub(super) unsafe fn batch1<L: Law1>(
    law: &L,
    x: *const f64,
    n: usize,
    value: *mut f64,
    deriv: *mut f64,
) -> c_int {
    batch(
        x,
        n,
        n,
        value,
        deriv,
        |xs, o| law.eval_slice(xs, o),
        |xs, o| law.deriv_slice(xs, o),
    )
}

/// NaN for an absent law, else the value.
///
/// # Safety
/// `law` is NULL or points to a valid law.
#[inline]
pub(super) unsafe fn value_or_nan<L>(law: *const L, f: impl Fn(&L) -> f64) -> f64 {
    match law.as_ref() {
        Some(l) => f(l),
        None => f64::NAN,
    }
}
