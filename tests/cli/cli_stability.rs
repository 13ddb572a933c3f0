//! `rheocal stability` end to end (issue 21), about 20 s in release.
//!
//! **Contact step.** 100 equal frictionless spheres (linear spring–dashpot, e = 0.5, κ = 1e4)
//! sheared slowly (I = 0.01) at imposed pressure. The engine's update holds a damped
//! oscillator of frequency ω and damping ratio ζ while Ω = ωΔt < 2(√(1+4ζ²) − 2ζ) (the
//! crossing at z = −1 of its characteristic cubic, `tests/engine/stability_limits.rs`, where
//! the chain finds it within 2 %; undamped Verlet's 2/ω). Two analytic bounds bracket the
//! packing's limit: (1) the stiffest normal mode of the prepared contact network (ω² =
//! λ_max(K)/m by power iteration; with equal spheres C = (γn/kn) K, so ζ = ζ_pair ω/ω_pair):
//! below its limit every mode decays; (2) the lone pair (ω_pair² = 2kn/m): K ≥ K_pair, so
//! the network's linear limit is below the pair's. The bisection's limit lies between them:
//! it is above (1) because a linearly unstable mode first only chatters — its contacts open
//! once its amplitude reaches the overlap δ ~ d/κ, holding ~1/κ of the energy bound — and the
//! energy bound fires only when the instability pumps energy through the opening and
//! closing contacts, which it does before the lone pair's limit (2).
//!
//! **Lubrication.** A lubricated copy of the same grains (films down to ε = 0.001 a): the
//! explicit film update fails below the lone film's limit 2m*/ν(εa) (the damping matrix is
//! a sum of positive pair blocks, so the network's rate is at least one pair's) and far below
//! the Maxwell update; the engine's own Δt of each scheme lies inside its stable range.

use crate::common;
use common::{bin, tmp};
use rheocal::sim::contact::normal::damping_ratio;
use rheocal::sim::{ElasticModel, Simulation};
use serde_json::Value;
use std::path::Path;

pub const SCENE: &str = r#"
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
[control]
pressure = 1000.0
inertial_number = 0.01
[run]
strain = 1.0
seed = 3
"#;

/// The same grains in a viscous fluid at Iv = 0.01 with films down to ε = 0.001 a.
pub fn wet_scene() -> String {
    SCENE.replace(
        "[control]\npressure = 1000.0\ninertial_number = 0.01",
        "[fluid]\nviscosity = 1.0\ndensity = 1000.0\n[lubrication]\nroughness = 0.001\ncutoff = 0.5\n[control]\npressure = 1000.0\nviscous_number = 0.01",
    )
}

fn stability(scenes: &[&Path], extra: &[&str]) -> (Option<i32>, String, String) {
    let o = bin()
        .arg("stability")
        .args(scenes)
        .args(["--quiet"])
        .args(extra)
        .output()
        .unwrap();
    common::outcome(o)
}

/// Largest eigenvalue of the normal-spring stiffness matrix K of the touching pairs, N/m
/// (power iteration; K u|_i = Σ kn n (n·(u_i − u_j)), its top mode is a zigzag).
fn stiffest_mode(sim: &Simulation, kn: f64) -> f64 {
    let w = sim.world();
    let list = sim.pair_list();
    let n = w.len();
    let normals: Vec<(usize, usize, [f64; 3])> = (0..list.len())
        .filter(|&p| list.touching[p])
        .map(|p| {
            let (i, j) = (list.i[p] as usize, list.j[p] as usize);
            let d = [0, 1, 2].map(|a| w.pos[j][a] - w.pos[i][a]);
            let d = w.cell.min_image(d);
            let r = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            (i, j, d.map(|x| x / r))
        })
        .collect();
    assert!(
        normals.len() > n,
        "a jammed network: {} contacts",
        normals.len()
    );
    // A deterministic, non-symmetric start.
    let mut u: Vec<[f64; 3]> = (0..n)
        .map(|k| [0, 1, 2].map(|a| ((k * 7 + a * 3) % 11) as f64 - 5.0))
        .collect();
    let mut lambda = 0.0;
    for _ in 0..3000 {
        let mut ku = vec![[0.0; 3]; n];
        for &(i, j, e) in &normals {
            let s: f64 = (0..3).map(|a| e[a] * (u[i][a] - u[j][a])).sum::<f64>() * kn;
            for a in 0..3 {
                ku[i][a] += s * e[a];
                ku[j][a] -= s * e[a];
            }
        }
        let norm = ku.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
        let unorm = u.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
        lambda = norm / unorm;
        u = ku.iter().map(|v| v.map(|x| x / norm)).collect();
    }
    lambda
}

/// The contact step's linear limits as Δt/t_c: (the stiffest network mode's, the lone pair's).
fn predicted_fraction(scene: &Path) -> (f64, f64) {
    let sc = rheocal::scene::load(scene).unwrap();
    let p = sc.params();
    let ElasticModel::Linear { kn, .. } = p.contact.model else {
        panic!("a linear scene")
    };
    let mut sim = Simulation::new(p).unwrap();
    sim.prepare().unwrap();
    let d = p.particles.diameter;
    let m = p.particles.density * std::f64::consts::PI / 6.0 * d.powi(3);
    let omega = (stiffest_mode(&sim, kn) / m).sqrt();
    let omega_pair = (2.0 * kn / m).sqrt();
    let zeta = damping_ratio(p.contact.restitution) * omega / omega_pair;
    let limit = 2.0 * ((1.0 + 4.0 * zeta * zeta).sqrt() - 2.0 * zeta) / omega;
    let pair_zeta = damping_ratio(p.contact.restitution);
    let pair = 2.0 * ((1.0 + 4.0 * pair_zeta * pair_zeta).sqrt() - 2.0 * pair_zeta) / omega_pair;
    let t_c = sim.collision_time();
    (limit / t_c, pair / t_c)
}

/// (scheme, limit, smallest unstable value, the engine's own Δt/t_c) of each scheme.
/// 2m*/ν(εa) of two equal spheres at the film floor, as Δt/t_c of the scene.
fn lone_film_fraction(scene: &Path) -> f64 {
    let sc = rheocal::scene::load(scene).unwrap();
    let p = sc.params();
    let lub = p.suspension.unwrap().lubrication.unwrap();
    let a = 0.5 * p.particles.diameter;
    let m = p.particles.density * 4.0 / 3.0 * std::f64::consts::PI * a.powi(3);
    let nu = lub.normal_resistance(a, lub.roughness * a);
    let sim = Simulation::new(p).unwrap();
    2.0 * (0.5 * m) / nu / sim.collision_time()
}

fn limits(json: &str) -> Vec<(String, f64, Option<f64>, f64)> {
    let v: Value = serde_json::from_str(json).unwrap();
    v["schemes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            (
                s["scheme"].as_str().unwrap().to_string(),
                s["limit"].as_f64().unwrap(),
                s["unstable"].as_f64(),
                s["engine_timestep_fraction"].as_f64().unwrap(),
            )
        })
        .collect()
}

#[test]
fn contact_step_limit_lies_between_the_network_and_the_pair_and_maxwell_outlasts_explicit() {
    let dir = tmp("cli_stability");
    let (dry, wet) = (dir.join("dry.toml"), dir.join("wet.toml"));
    std::fs::write(&dry, SCENE).unwrap();
    std::fs::write(&wet, wet_scene()).unwrap();
    assert!(wet_scene().contains("viscous_number"));
    let out = dir.join("out");
    let (code, stdout, stderr) = stability(
        &[&dry, &wet],
        &[
            "--strain",
            "0.05",
            "--range",
            "0.005,1",
            "--json",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(code, Some(0), "{stderr}");
    for f in ["stability.csv", "stability.svg", "stability.png"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let rows = limits(&stdout);
    assert_eq!(rows.len(), 3, "{stdout}");
    let (network, pair) = predicted_fraction(&dry);
    let (name, found, unstable, _) = &rows[0];
    assert_eq!(name, "contact step (linear)");
    assert!(
        unstable.is_some(),
        "the contact step must fail within the range"
    );
    eprintln!("contact step: bisection {found:.4}, stiffest network mode {network:.4}, lone pair {pair:.4}");
    assert!(
        *found > network && *found < pair,
        "bisection {found} outside (network {network}, pair {pair})"
    );
    let (maxwell, explicit) = (&rows[1], &rows[2]);
    assert!(maxwell.0.starts_with("Maxwell") && explicit.0.starts_with("explicit"));
    let film = lone_film_fraction(&wet);
    eprintln!(
        "lubrication: Maxwell {:.4}, explicit {:.4}, lone film 2m*/ν(εa) {film:.4} (Δt/t_c)",
        maxwell.1, explicit.1
    );
    assert!(
        explicit.1 < film,
        "explicit {} past the lone film's {film}",
        explicit.1
    );
    assert!(
        maxwell.1 > 10.0 * explicit.1,
        "Maxwell {} against explicit {}",
        maxwell.1,
        explicit.1
    );
    // The engine's own Δt for each scheme is inside its stable range (the explicit update's
    // bound counts its normal dashpot).
    for (name, limit, _, engine) in &rows {
        assert!(
            engine < limit,
            "{name}: the engine runs at {engine}, past {limit}"
        );
    }
}

#[test]
fn bad_stability_input_is_one_line_and_exit_2() {
    let dir = tmp("cli_stability_bad");
    let scene = dir.join("dry.toml");
    std::fs::write(&scene, SCENE).unwrap();
    for (extra, says) in [
        (
            &["--knob", "contact.stiffness_ratio"][..],
            "only run.timestep_fraction",
        ),
        (&["--range", "0.5,0.1"][..], "--range must be LO,HI"),
        (&["--strain=-1"][..], "--strain must be a positive number"),
    ] {
        let (code, _, stderr) = stability(&[&scene], extra);
        assert_eq!(code, Some(2), "{extra:?}: {stderr}");
        assert!(stderr.contains(says), "{extra:?}: {stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    }
    let missing = dir.join("nope.toml");
    let (code, _, stderr) = stability(&[&missing], &[]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("nope.toml"), "{stderr}");
}
