//! `rheocal plan`: the dimensionless numbers it prints are the scene's, computed
//! independently here (I = γ̇ d/√(P/ρs), κ = kn/(P d), Hertz κ from E*), its regimes follow
//! them, and bad input is refused with exit code 2.

use crate::common;
use common::plan_json;

fn plan(args: &[&str]) -> (Option<i32>, String, String) {
    let o = common::plan(args);
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stdout).into(),
        String::from_utf8_lossy(&o.stderr).into(),
    )
}

#[test]
fn linear_scene_numbers() {
    let p = plan_json("examples/scenes/shear_linear.toml");
    assert!((p["inertial_number"].as_f64().unwrap() - 0.01).abs() < 1e-14);
    assert!((p["stiffness_number"].as_f64().unwrap() - 1.0e4).abs() < 1e-8);
    let physics = p["physics"].to_string();
    assert!(
        physics.contains("dense inertial")
            && physics.contains("rigid-grain limit")
            && physics.contains("dry grains")
    );
}

#[test]
fn hertz_scene_effective_kappa() {
    let p = plan_json("examples/scenes/shear_hertz.toml");
    // κ = (3/2)^{1/3} (E*/P)^{2/3}, E* = E/(2(1 − ν²)) = 5e7/(2·0.9424)
    let e_star: f64 = 5.0e7 / (2.0 * (1.0 - 0.24 * 0.24));
    let kappa = 1.5f64.cbrt() * (e_star / 1000.0).powf(2.0 / 3.0);
    assert!((p["stiffness_number"].as_f64().unwrap() / kappa - 1.0).abs() < 1e-12);
    // I = 10 · 1e-3 / sqrt(1000/2500)
    assert!((p["inertial_number"].as_f64().unwrap() - 0.01 / 0.4f64.sqrt()).abs() < 1e-14);
    assert!(p["physics"].to_string().contains("moderately stiff"));
}

#[test]
fn volume_scene_leaves_i_to_the_measurement() {
    let p = plan_json("examples/scenes/shear_volume.toml");
    assert!(p["inertial_number"].is_null() && p["stiffness_number"].is_null());
    assert_eq!(p["solid_fraction"].as_f64(), Some(0.58));
}

#[test]
fn text_output_and_bad_input() {
    let (code, out, _) = plan(&["examples/scenes/shear_linear.toml"]);
    assert_eq!(code, Some(0));
    assert!(out.contains("I = γ̇ d/√(P/ρs)      1.0000e-2"), "{out}");
    let (code, _, err) = plan(&["tests/bad_inputs/restitution_above_one.toml"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("contact.restitution must be in (0, 1], got 1.3"));
    let (code, _, err) = plan(&["no/such/scene.toml"]);
    assert_eq!(code, Some(2));
    assert!(
        err.contains("no/such/scene.toml: cannot read the file"),
        "{err}"
    );
}

#[test]
fn collision_time_and_step_count_follow_the_linear_spring_dashpot() {
    // Lightest pair: d_min ≈ d(1 − p) = 0.9 mm, m* = m_min/2; linear spring–dashpot with
    // restitution e: t_c = π/ω_d = sqrt(m*/kn)·sqrt(π² + ln² e) (e.g. Schäfer, Dippel & Wolf
    // 1996, J. Phys. I France 6). The drawn minimum diameter of 2000 grains lies within
    // 0.1 % of d(1 − p), so t_c agrees to 0.5 %.
    let p = plan_json("examples/scenes/shear_linear.toml");
    let d_min: f64 = 1.0e-3 * 0.9;
    let m_star = 2500.0 * std::f64::consts::PI / 6.0 * d_min.powi(3) / 2.0;
    let e: f64 = 0.5;
    let t_c = (m_star / 1.0e4).sqrt() * (std::f64::consts::PI.powi(2) + e.ln().powi(2)).sqrt();
    let got = p["collision_time"].as_f64().unwrap();
    assert!((got / t_c - 1.0).abs() < 5e-3, "t_c {got} vs {t_c}");
    let dt = p["timestep"].as_f64().unwrap();
    assert!((dt / (0.05 * got) - 1.0).abs() < 1e-12);
    // shear steps = strain / (γ̇ Δt)
    let steps = 20.0 / (p["shear_rate"].as_f64().unwrap() * dt);
    assert!((p["shear_steps"].as_f64().unwrap() / steps - 1.0).abs() < 1e-12);
    let wall = p["particles"].as_f64().unwrap() * steps
        / p["nominal_particle_steps_per_s"].as_f64().unwrap();
    assert!((p["estimated_wall_s"].as_f64().unwrap() / wall - 1.0).abs() < 1e-12);
}

#[test]
fn a_fluid_scene_reports_its_stokes_and_viscous_numbers() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("scene_plan_fluid");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("fluid.toml");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/bad_inputs/restitution_above_one.toml"
    ))
    .unwrap()
    .replace("restitution = 1.3", "restitution = 0.5")
    .replace("inertial_number = 0.05", "shear_rate = 1.0")
        + "[fluid]\nviscosity = 1.0\ndensity = 1000.0\n";
    std::fs::write(&file, text).unwrap();
    let p = plan_json(file.to_str().unwrap());
    let physics = p["physics"][0].as_str().unwrap();
    // St = ρs γ̇ d²/η_f = 2500 · 1 · 1e-6 / 1 = 2.5e-3; Iv = η_f γ̇/P = 1e-3
    assert!(
        physics.contains("St = ρs γ̇ d²/η_f = I²/Iv = 2.500e-3 (viscous regime, St < 2)"),
        "{physics}"
    );
    // I = γ̇ d/√(P/ρs) = 1.581e-3 and Iv = 1e-3: St = I²/Iv = 2.5e-3 < 2, so the flow is
    // viscous (Trulsson et al. 2012), not "dense inertial" as I alone would say;
    // Im = √(I² + 2 Iv) = √(2.5e-6 + 2e-3) = 4.475e-2.
    let regime = p["physics"].to_string();
    assert!(
        regime.contains("flow regime: dense viscous") && !regime.contains("dense inertial"),
        "{regime}"
    );
    let im = (2.5e-6f64 + 2.0e-3).sqrt();
    assert!((p["mixed_number"].as_f64().unwrap() / im - 1.0).abs() < 1e-12);
    assert!((p["viscous_number"].as_f64().unwrap() - 1.0e-3).abs() < 1e-15);
    assert!(physics.contains("Iv = η_f γ̇/P = 1.000e-3"), "{physics}");
    let dry = plan_json("examples/scenes/shear_linear.toml");
    assert!(dry["physics"][0]
        .as_str()
        .unwrap()
        .starts_with("dry grains"));
}

#[test]
fn a_mixture_plan_shows_its_pair_table() {
    // The lubricated wall-shear scene of seed 002: lubricant friction 0.05, large 0.5, the
    // large–lubricant pair set to 0.05 in the pair table, cohesion large–large only.
    let p = plan_json("examples/scenes/wall_shear_lubricated.toml");
    let rows = p["pairs"].as_array().expect("a pair table");
    let row = |a: &str, b: &str| {
        rows.iter()
            .find(|r| r["species"][0] == a && r["species"][1] == b)
            .unwrap_or_else(|| panic!("no row {a}–{b}: {rows:?}"))
    };
    // Three species with the walls: 6 unordered pairs.
    assert_eq!(rows.len(), 6);
    assert_eq!(row("large", "large")["friction"], 0.5);
    assert_eq!(row("large", "large")["cohesive"], true);
    assert_eq!(row("large", "lubricant")["friction"], 0.05);
    assert_eq!(row("large", "lubricant")["cohesive"], false);
    assert_eq!(row("lubricant", "lubricant")["friction"], 0.05);
    // Unlisted unlike pair: the geometric mean √(0.05 · 0.5).
    let mixed = row("lubricant", "wall")["friction"].as_f64().unwrap();
    assert!((mixed - 0.025f64.sqrt()).abs() < 1e-15, "{mixed}");
    // E* = E/(2(1 − ν²)) for like materials.
    let e_star = row("large", "lubricant")["stiffness"].as_f64().unwrap();
    assert!((e_star / (5e7 / (2.0 * (1.0 - 0.24f64.powi(2)))) - 1.0).abs() < 1e-14);
    let (code, text, err) = plan(&["examples/scenes/wall_shear_lubricated.toml"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        text.contains("pair table:") && text.contains("large–lubricant"),
        "{text}"
    );
}

/// A force-driven wall cell of 1 mm grains (ρs = 2500) between walls of 2 mm particles at
/// 2 mm spacing, 8d × 8d: 4 × 4 wall particles over A = 8 mm × 4√3 mm, P = 100 Pa.
fn force_scene(f: f64) -> std::path::PathBuf {
    let file = common::tmp("scene_plan_force").join("force.toml");
    let text = common::grains(300)
        + &format!(
            "[cell]\nkind = \"wall-shear\"\nwall_particle_diameter = 2.0e-3\nsize_xz = [8.0, 8.0]\ngap = 10.0\n\n\
             [control]\nwall_force = {f:e}\npressure = 100.0\n\n[run]\nstrain = 4.0\nseed = 1\n"
        );
    std::fs::write(&file, text).unwrap();
    file
}

/// The JSON plan of `force_scene(f)`.
fn force_driven(f: f64) -> serde_json::Value {
    plan_json(force_scene(f).to_str().unwrap())
}

#[test]
fn a_force_driven_wall_plan_estimates_its_shear_rate_from_the_wall_stress() {
    let area = 8e-3 * 4.0 * 3f64.sqrt() * 1e-3;
    // τ/P = 0.45: f = 0.45 P A / 16 (I ≈ 0.1 on the glass-bead μ(I)).
    let f = 0.45 * 100.0 * area / 16.0;
    let p = force_driven(f);
    assert!(p["inertial_number"].is_null(), "no imposed I: {p:#}");
    let e = &p["wall_force_estimate"];
    let num = |k: &str| e[k].as_f64().unwrap_or_else(|| panic!("no {k}: {e:#}"));
    assert!((num("wall_shear_stress") / 45.0 - 1.0).abs() < 1e-12);
    assert!((num("stress_ratio") - 0.45).abs() < 1e-12);
    // Jop μ(I) with the glass-bead constants gives back τ/P at the estimated I.
    let (ms, m2, i0) = (0.38186287, 0.64346838, 0.279);
    let i = num("inertial_number");
    assert!(
        (ms + (m2 - ms) * i / (i0 + i) - 0.45).abs() < 1e-12,
        "I = {i}"
    );
    let rate = i * (100.0f64 / 2500.0).sqrt() / 1e-3;
    assert!((num("shear_rate") / rate - 1.0).abs() < 1e-12);
    assert!((num("wall_velocity") / (rate * 10e-3) - 1.0).abs() < 1e-12);
    assert!(e["basis"].as_str().unwrap().contains("estimate"));
    // The step count follows the estimated rate, and the regime is the dense inertial one.
    let steps = 4.0 / (rate * p["timestep"].as_f64().unwrap());
    assert!((p["shear_steps"].as_f64().unwrap() / steps - 1.0).abs() < 1e-12);
    let physics = p["physics"].to_string();
    assert!(
        physics.contains("flow regime (estimate") && physics.contains("dense inertial"),
        "{physics}"
    );
    assert!(!physics.contains("quasi-static"), "{physics}");

    // Below μs the estimate says the cell creeps; at μ2 and above it says no steady flow.
    let creep = force_driven(0.3 / 0.45 * f);
    assert_eq!(creep["wall_force_estimate"]["inertial_number"], 0.0);
    assert!(creep["physics"].to_string().contains("below μs"));
    let runaway = force_driven(0.7 / 0.45 * f);
    assert!(runaway["wall_force_estimate"]["inertial_number"].is_null());
    assert!(runaway["shear_steps"].is_null());
    assert!(runaway["physics"]
        .to_string()
        .contains("keeps accelerating"));

    // The text plan labels the figure an estimate.
    let file = force_scene(f);
    let (code, text, err) = plan(&[file.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        text.contains("I (estimate)") && text.contains("shear rate ≈"),
        "{text}"
    );
}

/// Example scenes of every kind the plan's collision time must match the engine's on: linear,
/// Hertz, imposed volume, lubricated (Δt below the contact one), walled, walled mixture.
const ENGINE_SCENES: [&str; 6] = [
    "shear_linear.toml",
    "shear_hertz.toml",
    "shear_volume.toml",
    "shear_suspension.toml",
    "wall_shear.toml",
    "wall_shear_lubricated.toml",
];

#[test]
fn the_collision_time_and_step_are_the_engines_bit_for_bit() {
    for name in ENGINE_SCENES {
        let params = common::example_params(name);
        let sim = rheocal::sim::Simulation::new(&params).unwrap();
        let ts = rheocal::scene::plan_timestep::timestep(&params).unwrap();
        assert_eq!(
            ts.collision_time.to_bits(),
            sim.collision_time().to_bits(),
            "{name}"
        );
        assert_eq!(ts.timestep.to_bits(), sim.timestep().to_bits(), "{name}");
        // What `rheocal plan` prints is that value (JSON parsing may move the last bit).
        let p = plan_json(&format!("examples/scenes/{name}"));
        let rel = |k: &str, v: f64| (p[k].as_f64().unwrap() / v - 1.0).abs();
        assert!(
            rel("collision_time", sim.collision_time()) < 1e-15,
            "{name}"
        );
        assert!(rel("timestep", sim.timestep()) < 1e-15, "{name}");
    }
}

#[test]
fn plan_does_not_insert_the_particles() {
    // Ten million grains: the engine's insertion would take minutes and gigabytes; the plan
    // draws their radii only (for the smallest grain) and answers in well under a second.
    let file = common::tmp("scene_plan_huge").join("huge.toml");
    let text = common::example_scene("shear_linear.toml");
    let count = text
        .lines()
        .find(|l| l.starts_with("count"))
        .unwrap()
        .to_string();
    std::fs::write(&file, text.replace(&count, "count = 10000000")).unwrap();
    let t = std::time::Instant::now();
    let p = plan_json(file.to_str().unwrap());
    assert!(t.elapsed().as_secs_f64() < 20.0, "{:?}", t.elapsed());
    assert_eq!(p["particles"].as_u64(), Some(10_000_000));
    assert!(p["collision_time"].as_f64().unwrap() > 0.0);
}

#[test]
fn a_step_set_by_lubrication_says_so_and_by_how_much() {
    let params = common::example_params("shear_suspension.toml");
    let sim = rheocal::sim::Simulation::new(&params).unwrap();
    let contact = params.run.timestep_fraction * sim.collision_time();
    assert!(
        sim.timestep() < contact,
        "the example must be lubrication-limited"
    );
    let p = plan_json("examples/scenes/shear_suspension.toml");
    let l = &p["timestep_limit"];
    assert!(l["by"].as_str().unwrap().contains("lubrication"), "{l}");
    let factor = contact / sim.timestep();
    assert!(
        (l["factor"].as_f64().unwrap() / factor - 1.0).abs() < 1e-12,
        "{l}"
    );
    let (code, text, _) = plan(&["examples/scenes/shear_suspension.toml"]);
    assert_eq!(code, Some(0));
    assert!(
        text.contains(&format!("Δt set by            the explicit lubrication")),
        "{text}"
    );
    assert!(text.contains(&format!("{factor:.3}× shorter")), "{text}");
    // A dry scene: Δt is the contact one, no limit reported.
    assert!(plan_json("examples/scenes/shear_linear.toml")["timestep_limit"].is_null());
}

#[test]
fn wall_particles_and_lengths_carry_their_units() {
    let p = plan_json("examples/scenes/wall_shear.toml");
    let params = common::example_params("wall_shear.toml");
    let sim = rheocal::sim::Simulation::new(&params).unwrap();
    let walls = p["wall_particles"].as_u64().unwrap() as usize;
    assert_eq!(
        p["particles"].as_u64().unwrap() as usize + walls,
        sim.particle_count()
    );
    assert!(walls > 0);
    let d = params.particles.diameter;
    let lengths = p["lengths"].as_array().unwrap();
    let find = |k: &str| lengths.iter().find(|l| l["key"] == k).unwrap().clone();
    let gap = find("cell.gap");
    assert_eq!(gap["unit"], "mean diameters");
    assert!(
        (gap["value"].as_f64().unwrap() * d / gap["metres"].as_f64().unwrap() - 1.0).abs() < 1e-12
    );
    assert_eq!(find("cell.wall_particle_diameter")["unit"], "m");
    let (code, text, _) = plan(&["examples/scenes/wall_shear.toml"]);
    assert_eq!(code, Some(0));
    assert!(
        text.contains(&format!("grains + {walls} wall particles")),
        "{text}"
    );
    assert!(
        text.contains("cell.gap") && text.contains("mean diameters ="),
        "{text}"
    );
}

#[test]
fn a_sweep_plan_gives_its_total_cost_and_names_each_point() {
    let file = "examples/scenes/sweep_suspension.toml";
    let v = plan_json(file);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 5);
    let sum: f64 = points
        .iter()
        .map(|pt| pt["plan"]["estimated_wall_s"].as_f64().unwrap())
        .sum();
    assert!((v["total_estimated_wall_s"].as_f64().unwrap() / sum - 1.0).abs() < 1e-12);
    let (code, text, err) = plan(&[file]);
    assert_eq!(code, Some(0), "{err}");
    assert!(
        text.starts_with(&format!(
            "sweep {file} (5 points over control.viscous_number)"
        )),
        "{text}"
    );
    assert!(
        text.contains("point 4 (control.viscous_number = 0.4)"),
        "{text}"
    );
    // 300 grains draw the few-particles warning at every point, each naming its point.
    assert!(
        text.contains("  - point 0 (control.viscous_number = 0.02): 300 particles"),
        "{text}"
    );
}
