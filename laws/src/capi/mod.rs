//! The C ABI (feature `capi`; header `include/rheocal_laws.h`): plain `extern "C"`
//! functions over `#[repr(C)]` parameter structs, pointwise and batch, that never allocate
//! on the evaluation path and never unwind. Every function that can fail returns a
//! `RHEOCAL_*` status code; value functions return NaN on bad input.
//!
//! Two layers: typed μ(I) laws (`rheocal_jop_*`, `rheocal_hm_*`, `rheocal_barker_*`,
//! `rheocal_barker_hm_*`) and the effective-viscosity closure for fast host loops, and a
//! generic handle (`RheocalLaw`, filled by `rheocal_law_build`) for every registry law.
//! The status codes are in `status`, the pointer helpers both layers share in `raw`.

mod handle;
mod mu_i;
mod raw;
mod status;

pub use handle::*;
pub use mu_i::*;
pub use status::{
    rheocal_status_message, RHEOCAL_ERR_ARITY, RHEOCAL_ERR_BAD_HANDLE, RHEOCAL_ERR_DOMAIN,
    RHEOCAL_ERR_NULL, RHEOCAL_ERR_PARAM, RHEOCAL_ERR_UNDERIVABLE, RHEOCAL_ERR_UNKNOWN_LAW,
    RHEOCAL_OK,
};

use crate::closure::{Closure, Regularisation};
use crate::mu_i::{BarkerGrayClassical, BarkerGrayHm, HolyoakeMcElwaine, Jop};
use std::ffi::c_int;

/// Byte sizes of the ABI structs, for a host to check its header: 0 Jop, 1 HM, 2 Barker,
/// 3 Barker-HM, 4 regularisation, 5 closure, 6 law handle; 0 for an unknown id.
#[no_mangle]
pub extern "C" fn rheocal_sizeof(which: c_int) -> usize {
    use std::mem::size_of;
    match which {
        0 => size_of::<Jop>(),
        1 => size_of::<HolyoakeMcElwaine>(),
        2 => size_of::<BarkerGrayClassical>(),
        3 => size_of::<BarkerGrayHm>(),
        4 => size_of::<Regularisation>(),
        5 => size_of::<Closure>(),
        6 => size_of::<RheocalLaw>(),
        _ => 0,
    }
}
