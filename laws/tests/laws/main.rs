//! Integration tests of rheocal-laws: the formula sheets' reference values, well-posedness,
//! the law registry, fuzzed laws and the C ABI from C and Fortran. One module per former test
//! file.

#[path = "../support/common.rs"]
mod common;
#[path = "../support/native.rs"]
mod native;

mod capi_c;
mod capi_fortran;
mod edges;
mod fuzz_laws;
mod registry;
mod sheet_drag_nonlocal;
mod sheet_mu_i;
mod sheet_suspension;
mod well_posedness;
