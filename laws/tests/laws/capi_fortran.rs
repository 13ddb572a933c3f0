//! Compiles the Fortran interface module `include/rheocal_laws.f90` and the program
//! `tests/c/capi_check.f90` with gfortran against a static library of this crate (see
//! `native`), runs it, and compares every value it prints with the Rust API, bit for bit.

#![cfg(feature = "capi")]

use crate::native;

use rheocal_laws::closure::{Regularisation, ViscosityClosure};
use rheocal_laws::mu_i::{BarkerGray, HolyoakeMcElwaine, Jop, DEFAULT_ALPHA};
use rheocal_laws::AnyLaw;
use std::ffi::OsStr;
use std::path::PathBuf;

#[test]
fn fortran_program_agrees_with_rust() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("capi_fortran");
    std::fs::create_dir_all(&dir).unwrap();
    let (lib, exe) = (native::staticlib(&dir), dir.join("capi_check"));
    let module = native::manifest().join("include/rheocal_laws.f90");
    let program = native::manifest().join("tests/c/capi_check.f90");
    let fc = std::env::var("FC").unwrap_or_else(|_| "gfortran".to_string());
    let args: Vec<&OsStr> = [
        OsStr::new("-std=f2008"),
        OsStr::new("-Wall"),
        OsStr::new("-Werror"),
        OsStr::new("-J"),
        dir.as_os_str(),
        module.as_os_str(),
        program.as_os_str(),
        lib.as_os_str(),
        OsStr::new("-lpthread"),
        OsStr::new("-ldl"),
        OsStr::new("-lm"),
        OsStr::new("-o"),
        exe.as_os_str(),
    ]
    .to_vec();
    let stdout = native::compile_and_run(&fc, &args, &exe);

    let jop = Jop::new(0.38, 0.64, 0.28).unwrap();
    let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
    let bhm = BarkerGray::new(hm, DEFAULT_ALPHA, None).unwrap();
    let none = Regularisation::new(0.0, 0.0, f64::MAX).unwrap();
    let closure = ViscosityClosure::new(jop, 0.5e-3, 2450.0, none)
        .unwrap()
        .eval(10.0, 1000.0);
    let gid = AnyLaw::build("gidaspow", &[1.8e-5, 1.2, 1e-3]).unwrap();
    native::assert_same_bits(
        &stdout,
        &[
            ("jop_mu_0.1", jop.eval(0.1)),
            ("jop_dmu_0.1", jop.deriv(0.1)),
            ("jop_batch_2", jop.eval(2.0)),
            ("hm_mu_10", hm.eval(10.0)),
            ("barker_hm_i1", bhm.i1()),
            ("barker_hm_mu_1e-6", bhm.eval(1e-6)),
            ("closure_eta", closure.eta),
            ("gidaspow_0.9", gid.eval(&[0.9, 1.0])),
        ],
    );
}
