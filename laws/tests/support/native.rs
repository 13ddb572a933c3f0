//! Helpers of the native-host tests (C and Fortran): build this crate as a static library
//! with feature `capi`, compile a host program against it, run it, read what it printed.
//!
//! The static library is built with `rustc` from `src/lib.rs` (the crate has no dependency,
//! so one rustc call suffices): cargo does not copy a dependency's staticlib to a fixed path,
//! and several hashed copies with different features can sit in `deps/`, so picking one of
//! those would not be reliable.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The crate directory.
pub fn manifest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Builds `librheocal_laws.a` with feature `capi` into `dir` and returns its path.
pub fn staticlib(dir: &Path) -> PathBuf {
    let lib = dir.join("librheocal_laws.a");
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_string());
    let built = Command::new(&rustc)
        .args([
            "--edition",
            "2021",
            "--crate-type",
            "staticlib",
            "--crate-name",
            "rheocal_laws",
        ])
        .args(["--cfg", "feature=\"capi\"", "-C", "opt-level=2", "-o"])
        .arg(&lib)
        .arg(manifest().join("src/lib.rs"))
        .output()
        .unwrap_or_else(|e| panic!("could not run '{rustc}': {e}"));
    assert!(
        built.status.success(),
        "building the static library failed:\n{}",
        String::from_utf8_lossy(&built.stderr)
    );
    lib
}

/// Runs `compiler args...` (the host program's build) and then the program `exe`; returns its
/// standard output, which must end in "failures 0".
pub fn compile_and_run(compiler: &str, args: &[&std::ffi::OsStr], exe: &Path) -> String {
    let compiled = Command::new(compiler)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("could not run the compiler '{compiler}': {e}"));
    assert!(
        compiled.status.success(),
        "{compiler} failed:\n{}",
        String::from_utf8_lossy(&compiled.stderr)
    );
    let run = Command::new(exe).output().expect("run the host program");
    let stdout = String::from_utf8_lossy(&run.stdout).into_owned();
    assert!(
        run.status.success() && stdout.contains("failures 0"),
        "the host program reported failures:\n{stdout}"
    );
    stdout
}

/// The value the host program printed after `tag` ("tag value" lines).
pub fn printed(stdout: &str, tag: &str) -> f64 {
    let line = stdout
        .lines()
        .map(str::trim)
        .find(|l| l.split_whitespace().next() == Some(tag))
        .unwrap_or_else(|| panic!("no {tag} in:\n{stdout}"));
    line[tag.len()..].trim().parse().expect("a number")
}

/// Panics unless every (tag, Rust value) equals the printed value bit for bit.
pub fn assert_same_bits(stdout: &str, expected: &[(&str, f64)]) {
    for &(tag, want) in expected {
        let got = printed(stdout, tag);
        assert_eq!(
            got.to_bits(),
            want.to_bits(),
            "{tag}: host {got:e} vs Rust {want:e}"
        );
    }
}
