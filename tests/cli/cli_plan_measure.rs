//! `rheocal plan --measure` (issue 21): the wall-time estimate from a rate measured on the
//! scene with its physics. The stability test's lubricated scene (100 grains, films to
//! ε = 0.001 a, cut-off 0.5 a) is estimated at its measured rate, which the probe also times dry on the same
//! packing at the same Δt, side by side: its estimate is the dry estimate times the measured
//! cost factor (a positive number; its size, 2–5 on this machine, is timing and not asserted).
//! Its dry twin is estimated at its own rate, factor 1. About 2 s.

use crate::cli_stability::{wet_scene, SCENE};
use crate::common;
use common::{bin, tmp};
use serde_json::Value;

fn plan_measured(name: &str, text: &str) -> Value {
    let dir = tmp(name);
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, text).unwrap();
    let (code, stdout, stderr) = common::outcome(
        bin()
            .args(["plan", scene.to_str().unwrap(), "--measure", "--json"])
            .output()
            .unwrap(),
    );
    assert_eq!(code, Some(0), "{stderr}");
    serde_json::from_str(&stdout).unwrap()
}

fn num(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k} = {:?}", v[k]))
}

#[test]
fn lubricated_estimate_is_the_dry_one_times_the_measured_cost_factor() {
    let wet = plan_measured("plan_measure_wet", &wet_scene());
    let m = &wet["measured"];
    assert_eq!(m["couplings"], serde_json::json!(["lubrication"]));
    let (rate, dry_rate) = (
        num(m, "particle_steps_per_s"),
        num(m, "dry_particle_steps_per_s"),
    );
    let work = num(&wet, "particles") * num(&wet, "shear_steps");
    let estimate = num(&wet, "estimated_wall_s");
    let dry_estimate = work / dry_rate;
    let factor = num(&wet, "cost_factor");
    eprintln!("wet {rate:.3e}, dry {dry_rate:.3e} particle-steps/s: factor {factor:.2}, estimate {estimate:.3e} s");
    assert!((factor / (dry_rate / rate) - 1.0).abs() < 1e-12);
    assert!(
        (estimate / (dry_estimate * factor) - 1.0).abs() < 1e-9,
        "{estimate} against {dry_estimate} × {factor}"
    );
    // Measured 2.2–4.7 on the shared 2-core machine. No timing is asserted: the tests run in
    // parallel on shared cores, and one loaded run measured the dry rate slower than the wet
    // one (session 14) — the speed itself is the benchmarks' job.
    assert!(
        factor.is_finite() && factor > 0.0,
        "lubrication costs {factor}× a dry step"
    );
    assert!(num(&wet, "nominal_estimated_wall_s") > 0.0);

    let dry = plan_measured("plan_measure_dry", SCENE);
    assert!(dry["measured"]["dry_particle_steps_per_s"].is_null());
    assert_eq!(num(&dry, "cost_factor"), 1.0);
    let own = num(&dry, "particles") * num(&dry, "shear_steps")
        / num(&dry["measured"], "particle_steps_per_s");
    assert!((num(&dry, "estimated_wall_s") / own - 1.0).abs() < 1e-9);
}
