//! Cohesive scenes end to end: `rheocal plan` reports the Bond number F_c/(P d²) computed
//! here independently (laws.md §11), and a cohesive scene runs through the engine.

use crate::common;
use common::plan_json;

#[test]
fn plan_reports_the_jkr_bond_number() {
    let p = plan_json("examples/scenes/shear_cohesive_jkr.toml");
    // F_po = 1.5 π Γ d/4 with Γ = 0.01 J/m², d = 1 mm; P d² = 10 Pa · 1e-6 m².
    let expect = 1.5 * std::f64::consts::PI * 0.01 * 0.25e-3 / (10.0 * 1e-6);
    let bo = p["bond_number"].as_f64().unwrap();
    assert!((bo / expect - 1.0).abs() < 1e-12, "{bo} vs {expect}");
    assert!(p["physics"].to_string().contains("moderate cohesion"));
}

#[test]
fn plan_reports_the_sjkr_bond_number() {
    let p = plan_json("examples/scenes/shear_cohesive_sjkr.toml");
    // Hertz overlap carrying P d²: (4/3) E* √(d/4) δ^{3/2} = P d², E* = E/(2(1 − ν²)).
    let (e, nu, d, pr, k) = (5.0e7, 0.24, 1e-3, 10.0, 5.0e4);
    let e_star = e / (2.0 * (1.0 - nu * nu));
    let delta = (pr * d * d / (4.0 / 3.0 * e_star * (d / 4.0f64).sqrt())).powf(2.0 / 3.0);
    let area = std::f64::consts::PI * (0.5 * d * delta - 0.25 * delta * delta);
    let expect = k * area / (pr * d * d);
    let bo = p["bond_number"].as_f64().unwrap();
    assert!((bo / expect - 1.0).abs() < 1e-10, "{bo} vs {expect}");
}

#[test]
fn dry_scene_has_no_bond_number() {
    let p = plan_json("examples/scenes/shear_hertz.toml");
    assert!(p["bond_number"].is_null());
}
