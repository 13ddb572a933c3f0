//! Determinism through the CLI: the same scene and seed give bit-identical summaries with 1
//! and 2 threads (issue 8), every number except the wall-clock timings; and a different seed
//! gives a different trajectory (so the comparison can fail).

use crate::common;
use common::{physics, run_text, tmp};
use serde_json::Value;
use std::path::Path;

/// 300 test grains at I = 0.1, P = 1 kPa for 1.5 of strain, seed 3.
fn scene() -> String {
    common::grains(300)
        + r#"[control]
inertial_number = 0.1
pressure = 1000.0
[run]
strain = 1.5
steady_strain = 0.5
seed = 3
"#
}

/// The summary of `scene` run on `threads` threads in `DIR/NAME`, without the timings.
fn run(dir: &Path, name: &str, threads: &str, scene: &str) -> Value {
    physics(&run_text(&dir.join(name), scene, &["--threads", threads]))
}

#[test]
fn one_and_two_threads_give_the_same_summary_bit_for_bit() {
    let dir = tmp("cli_run_determinism");
    let scene = scene();
    let one = run(&dir, "one", "1", &scene);
    let two = run(&dir, "two", "2", &scene);
    assert_eq!(one, two);
    let other = run(&dir, "seed4", "2", &scene.replace("seed = 3", "seed = 4"));
    assert_ne!(one["mu"], other["mu"]);
    assert_ne!(one["scene_hash"], other["scene_hash"]);
}
