//! `rheocal plan --measure` (issue 21): the wall-time estimate from a rate measured on the
//! scene with its physics. A lubricated scene (100 grains, films to ε = 0.001 a, cut-off
//! 0.5 a) is estimated at its measured rate, which the probe also times dry on the same
//! packing at the same Δt, side by side: its estimate is the dry estimate times the measured
//! cost factor, and that factor is well above 1 (each grain carries several films, each
//! costlier than a contact). A dry scene is estimated at its own rate, factor 1. About 2 s.

use crate::common;
use common::{bin, tmp};
use serde_json::Value;

const WET: &str = r#"
[particles]
count = 100
diameter = 1.0e-3
polydispersity = 0.0
density = 2500.0
[contact]
model = "linear"
stiffness_ratio = 1.0e4
restitution = 0.5
friction = 0.0
[fluid]
viscosity = 1.0
density = 1000.0
[lubrication]
roughness = 0.001
cutoff = 0.5
[control]
pressure = 1000.0
viscous_number = 0.01
[run]
strain = 1.0
seed = 3
"#;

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
    let wet = plan_measured("plan_measure_wet", WET);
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
    assert!(factor > 1.5, "lubrication costs {factor}× a dry step");
    assert!(num(&wet, "nominal_estimated_wall_s") > 0.0);

    let dry = plan_measured("plan_measure_dry", &WET.replace("[fluid]\nviscosity = 1.0\ndensity = 1000.0\n[lubrication]\nroughness = 0.001\ncutoff = 0.5\n", "").replace("viscous_number = 0.01", "inertial_number = 0.01"));
    assert!(dry["measured"]["dry_particle_steps_per_s"].is_null());
    assert_eq!(num(&dry, "cost_factor"), 1.0);
    let own = num(&dry, "particles") * num(&dry, "shear_steps")
        / num(&dry["measured"], "particle_steps_per_s");
    assert!((num(&dry, "estimated_wall_s") / own - 1.0).abs() < 1e-9);
}
