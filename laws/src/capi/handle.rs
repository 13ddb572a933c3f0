//! The generic C handle: `RheocalLaw`, filled by `rheocal_law_build` from a registry name,
//! and its pointwise and batch evaluation, arity and the list of law names.

use super::raw::{batch, write_message, write_point};
use super::status::{
    code, RHEOCAL_ERR_ARITY, RHEOCAL_ERR_BAD_HANDLE, RHEOCAL_ERR_NULL, RHEOCAL_OK,
};
use crate::registry::{laws, AnyLaw, C_NAMES};
use std::ffi::{c_char, c_int, CStr};

/// Words of storage in a `RheocalLaw` handle (checked below against `AnyLaw`).
const HANDLE_WORDS: usize = 9;
/// Marks a handle written by `rheocal_law_build` ("rheoLAW1").
const HANDLE_MAGIC: u64 = 0x7268_656f_4c41_5731;

/// A generic law handle: opaque to C, copied by value, filled by `rheocal_law_build`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct RheocalLaw {
    magic: u64,
    storage: [u64; HANDLE_WORDS],
}

const _: () = assert!(std::mem::size_of::<AnyLaw>() <= 8 * HANDLE_WORDS);
const _: () = assert!(std::mem::align_of::<AnyLaw>() <= 8);

/// Builds any registry law by CLI name from `n_values` parameters (registry order; NaN =
/// default or derived). On failure, writes the one-line reason into `err` (if not NULL).
///
/// # Safety
/// `name` is a NUL-terminated string; `values` points to `n_values` doubles (or is NULL with
/// `n_values` 0); `out` is valid for writes; `err` is NULL or points to `err_len` bytes.
#[no_mangle]
pub unsafe extern "C" fn rheocal_law_build(
    name: *const c_char,
    values: *const f64,
    n_values: usize,
    out: *mut RheocalLaw,
    err: *mut c_char,
    err_len: usize,
) -> c_int {
    if name.is_null() || out.is_null() || (values.is_null() && n_values > 0) {
        write_message(err, err_len, "a required pointer is NULL");
        return RHEOCAL_ERR_NULL;
    }
    let name = CStr::from_ptr(name).to_string_lossy();
    let vals: &[f64] = if n_values == 0 {
        &[]
    } else {
        std::slice::from_raw_parts(values, n_values)
    };
    match AnyLaw::build(&name, vals) {
        Ok(law) => {
            let mut handle = RheocalLaw {
                magic: HANDLE_MAGIC,
                storage: [0; HANDLE_WORDS],
            };
            std::ptr::write(handle.storage.as_mut_ptr() as *mut AnyLaw, law);
            out.write(handle);
            RHEOCAL_OK
        }
        Err(e) => {
            write_message(err, err_len, &e.to_string());
            code(&e)
        }
    }
}

/// The law inside a handle, if the handle is one `rheocal_law_build` wrote.
///
/// # Safety
/// `h` is NULL or points to a readable `RheocalLaw`.
unsafe fn law_of(h: *const RheocalLaw) -> Option<AnyLaw> {
    let h = h.as_ref()?;
    // The tag is the leading u32 of the repr(u32) enum; payloads are f64 fields only, so any
    // bit pattern behind a valid tag is a valid AnyLaw.
    let tag = h.storage[0] as u32;
    let tag = if cfg!(target_endian = "big") {
        (h.storage[0] >> 32) as u32
    } else {
        tag
    };
    if h.magic != HANDLE_MAGIC || tag as usize >= laws().len() {
        return None;
    }
    Some(std::ptr::read(h.storage.as_ptr() as *const AnyLaw))
}

/// The law of a handle, or the status to return (NULL or not filled by `rheocal_law_build`).
///
/// # Safety
/// As for `law_of`.
unsafe fn handle(law: *const RheocalLaw) -> Result<AnyLaw, c_int> {
    match law_of(law) {
        Some(l) => Ok(l),
        None if law.is_null() => Err(RHEOCAL_ERR_NULL),
        None => Err(RHEOCAL_ERR_BAD_HANDLE),
    }
}

/// Value and ∂/∂(first argument) of a handle's law at the `n_args` arguments `x`.
///
/// # Safety
/// `law` is NULL or a handle; `x` points to `n_args` doubles; `value`, `deriv` are NULL or
/// valid for writes.
#[no_mangle]
pub unsafe extern "C" fn rheocal_law_eval(
    law: *const RheocalLaw,
    x: *const f64,
    n_args: usize,
    value: *mut f64,
    deriv: *mut f64,
) -> c_int {
    let l = match handle(law) {
        Ok(l) => l,
        Err(status) => return status,
    };
    if x.is_null() {
        return RHEOCAL_ERR_NULL;
    }
    if n_args != l.spec().args.len() {
        return RHEOCAL_ERR_ARITY;
    }
    let xs = std::slice::from_raw_parts(x, n_args);
    write_point(l.eval(xs), l.deriv(xs), value, deriv)
}

/// Values (and derivatives if `deriv` is not NULL) at `n_points` argument vectors packed
/// row-major in `x` (`n_points × n_args` doubles, `n_args` = `rheocal_law_n_args`).
///
/// # Safety
/// `x` points to `n_points × n_args` doubles, `value` to `n_points`, `deriv` is NULL or
/// points to `n_points`.
#[no_mangle]
pub unsafe extern "C" fn rheocal_law_eval_batch(
    law: *const RheocalLaw,
    x: *const f64,
    n_points: usize,
    value: *mut f64,
    deriv: *mut f64,
) -> c_int {
    let l = match handle(law) {
        Ok(l) => l,
        Err(status) => return status,
    };
    let nx = n_points * l.spec().args.len();
    batch(
        x,
        nx,
        n_points,
        value,
        deriv,
        |xs, o| l.eval_slice(xs, o),
        |xs, o| l.deriv_slice(xs, o),
    )
}

/// Number of arguments of a handle's law (0 for a NULL or bad handle).
///
/// # Safety
/// `law` is NULL or points to a readable `RheocalLaw`.
#[no_mangle]
pub unsafe extern "C" fn rheocal_law_n_args(law: *const RheocalLaw) -> usize {
    law_of(law).map_or(0, |l| l.spec().args.len())
}

/// Number of registered laws.
#[no_mangle]
pub extern "C" fn rheocal_law_count() -> usize {
    laws().len()
}

/// The CLI name of law `k` (0-based, static NUL-terminated string), or NULL out of range.
#[no_mangle]
pub extern "C" fn rheocal_law_name(k: usize) -> *const c_char {
    match C_NAMES.get(k) {
        Some(n) => n.as_ptr() as *const c_char,
        None => std::ptr::null(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::capi::status::RHEOCAL_ERR_PARAM;
    use crate::mu_i::Jop;

    #[test]
    fn names_follow_the_registry() {
        assert_eq!(rheocal_law_count(), laws().len());
        for (k, s) in laws().iter().enumerate() {
            assert!(
                s.name.len() < crate::registry::C_NAME_LEN,
                "{} is too long for C_NAMES",
                s.name
            );
            let name = unsafe { CStr::from_ptr(rheocal_law_name(k)) };
            assert_eq!(name.to_str().unwrap(), s.name);
        }
        assert!(rheocal_law_name(laws().len()).is_null());
    }

    #[test]
    fn handles_round_trip_and_reject_garbage() {
        let mut h = RheocalLaw {
            magic: 0,
            storage: [0; HANDLE_WORDS],
        };
        let vals = [0.38, 0.64, 0.28];
        let st = unsafe {
            rheocal_law_build(
                c"jop".as_ptr(),
                vals.as_ptr(),
                3,
                &mut h,
                std::ptr::null_mut(),
                0,
            )
        };
        assert_eq!(st, RHEOCAL_OK);
        let (mut v, mut d) = (0.0, 0.0);
        assert_eq!(
            unsafe { rheocal_law_eval(&h, [0.1].as_ptr(), 1, &mut v, &mut d) },
            RHEOCAL_OK
        );
        let jop = Jop::new(0.38, 0.64, 0.28).unwrap();
        assert_eq!((v, d), (jop.eval(0.1), jop.deriv(0.1)));
        let mut bad = h;
        bad.storage[0] = 999;
        assert_eq!(
            unsafe { rheocal_law_eval(&bad, [0.1].as_ptr(), 1, &mut v, &mut d) },
            RHEOCAL_ERR_BAD_HANDLE
        );
        bad = h;
        bad.magic = 1;
        assert_eq!(unsafe { rheocal_law_n_args(&bad) }, 0);
        let mut msg = [0 as c_char; 128];
        let st = unsafe {
            rheocal_law_build(
                c"jop".as_ptr(),
                [0.4, 0.3, 0.3].as_ptr(),
                3,
                &mut h,
                msg.as_mut_ptr(),
                128,
            )
        };
        assert_eq!(st, RHEOCAL_ERR_PARAM);
        let text = unsafe { CStr::from_ptr(msg.as_ptr()) }.to_str().unwrap();
        assert_eq!(
            text,
            "mu_2 must be greater than mu_s (got mu_2 = 0.3, mu_s = 0.4)"
        );
        let mut tiny = [0 as c_char; 5];
        unsafe {
            rheocal_law_build(
                c"nope".as_ptr(),
                std::ptr::null(),
                0,
                &mut h,
                tiny.as_mut_ptr(),
                5,
            )
        };
        assert_eq!(
            unsafe { CStr::from_ptr(tiny.as_ptr()) }.to_str().unwrap(),
            "unkn"
        );
    }
}
