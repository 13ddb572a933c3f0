//! Helpers of the `rheocal fit` / `rheocal export` CLI tests: synthetic CSVs written to a
//! scratch directory and the binary run on them.

// Each test crate uses a subset of the helpers.
#![allow(dead_code)]
use rheocal_calibrate::synth::{noisy, to_csv};
use rheocal_laws::registry::AnyLaw;
use std::path::PathBuf;
use std::process::{Command, Output};

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-fit-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes records of `law` (parameters `values`) at `args` with noise σ into `dir/name`.
pub fn write_law_csv(
    dir: &std::path::Path,
    name: &str,
    law: &str,
    values: &[f64],
    args: &[Vec<f64>],
    sigma: &[f64],
    seed: u64,
) -> PathBuf {
    let law = AnyLaw::build(law, values).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, to_csv(&noisy(&law, args, sigma, seed))).unwrap();
    path
}

/// Jop glass beads (laws.md §1).
pub const JOP: [f64; 3] = [0.38186287, 0.64346838, 0.279];
/// Holyoake–McElwaine, OpenFOAM-muI tutorial set (laws.md §2, set A).
pub const HM: [f64; 4] = [0.342, 0.557, 0.05, 0.069];

/// 40 hm records over 1e-3 ≤ I ≤ 3 with σ = 0.004, written to `dir/hm.csv`.
pub fn hm_csv(dir: &std::path::Path, seed: u64) -> PathBuf {
    let i = rheocal_calibrate::synth::geomspace(1e-3, 3.0, 40);
    write_law_csv(dir, "hm.csv", "hm", &HM, &[i], &[0.004; 40], seed)
}

/// Runs `rheocal` with arguments.
pub fn rheocal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rheocal"))
        .args(args)
        .output()
        .unwrap()
}

/// Runs `rheocal fit ... --json` and parses its output; panics with stderr on failure.
pub fn fit_json(args: &[&str]) -> serde_json::Value {
    let mut a = vec!["fit"];
    a.extend_from_slice(args);
    a.push("--json");
    let out = rheocal(&a);
    assert!(
        out.status.success(),
        "rheocal {a:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// A parameter's value and standard error from the JSON report.
pub fn param(report: &serde_json::Value, name: &str) -> (f64, f64) {
    let p = &report["params"][name];
    (
        p["value"].as_f64().unwrap(),
        p["stderr"].as_f64().unwrap_or(f64::NAN),
    )
}

/// The warnings of the JSON report.
pub fn warnings(report: &serde_json::Value) -> Vec<String> {
    report["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap().to_string())
        .collect()
}
