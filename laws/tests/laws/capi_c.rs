//! Compiles `tests/c/capi_check.c` with the system C compiler against the checked-in header
//! and a static library of this crate (see `native`), runs it, and compares every value it
//! prints with the Rust API, bit for bit: the C ABI adds no arithmetic.

#![cfg(feature = "capi")]

use crate::native;

use rheocal_laws::closure::{Regularisation, ViscosityClosure};
use rheocal_laws::mu_i::{BarkerGray, HolyoakeMcElwaine, Jop, DEFAULT_ALPHA};
use rheocal_laws::AnyLaw;
use std::ffi::OsStr;
use std::path::PathBuf;

/// The Rust results for the C program's tags, from the same parameters.
fn rust_values(mu_s: f64, mu_2: f64) -> Vec<(&'static str, f64)> {
    let glass = Jop::new(mu_s, mu_2, 0.279).unwrap();
    let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
    let bhm = BarkerGray::new(hm, DEFAULT_ALPHA, None).unwrap();
    let bj = BarkerGray::new(glass, DEFAULT_ALPHA, None).unwrap();
    let none = Regularisation::new(0.0, 0.0, f64::INFINITY).unwrap();
    let cl = ViscosityClosure::new(glass, 0.5e-3, 2450.0, none).unwrap();
    let closure = cl.eval(10.0, 1000.0);
    let mut grad = [[0.0; 3]; 3];
    grad[1][0] = 10.0;
    let sigma = cl.stress(&grad, 1000.0).0;
    let gid = AnyLaw::build("gidaspow", &[1.8e-5, 1.2, 1e-3]).unwrap();
    let kd = AnyLaw::build("krieger-dougherty", &[0.64]).unwrap();
    vec![
        ("jop_mu_0.1", glass.eval(0.1)),
        ("jop_dmu_0.1", glass.deriv(0.1)),
        ("hm_mu_10", hm.eval(10.0)),
        ("barker_hm_i1", bhm.i1()),
        ("barker_hm_mu_1e-6", bhm.eval(1e-6)),
        ("barker_i1", bj.i1()),
        ("closure_eta", closure.eta),
        ("closure_i", closure.i),
        ("stress_xy", sigma[0][1]),
        ("gidaspow_0.4", gid.eval(&[0.4, 1.0])),
        ("gidaspow_0.9", gid.eval(&[0.9, 1.0])),
        ("kd_0.3", kd.eval(&[0.3])),
    ]
}

#[test]
fn c_program_agrees_with_rust() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("capi_c");
    std::fs::create_dir_all(&dir).unwrap();
    let (lib, exe) = (native::staticlib(&dir), dir.join("capi_check"));
    let (include, source) = (
        native::manifest().join("include"),
        native::manifest().join("tests/c/capi_check.c"),
    );
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let args: Vec<&OsStr> = [
        OsStr::new("-std=c99"),
        OsStr::new("-D_DEFAULT_SOURCE"),
        OsStr::new("-Wall"),
        OsStr::new("-Wextra"),
        OsStr::new("-Werror"),
        OsStr::new("-O1"),
        OsStr::new("-I"),
        include.as_os_str(),
        source.as_os_str(),
        lib.as_os_str(),
        OsStr::new("-lm"),
        OsStr::new("-lpthread"),
        OsStr::new("-ldl"),
        OsStr::new("-o"),
        exe.as_os_str(),
    ]
    .to_vec();
    let stdout = native::compile_and_run(&cc, &args, &exe);
    let (mu_s, mu_2) = (
        native::printed(&stdout, "glass_mu_s"),
        native::printed(&stdout, "glass_mu_2"),
    );
    assert!(
        (mu_s - 20.9f64.to_radians().tan()).abs() < 1e-15
            && (mu_2 - 32.76f64.to_radians().tan()).abs() < 1e-15
    );
    native::assert_same_bits(&stdout, &rust_values(mu_s, mu_2));
}
