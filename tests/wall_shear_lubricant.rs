//! Seed 002 §4.2.1 (fig. 4.4) in the wall-shear cell at constant wall force: cohesion between
//! the large grains lowers the granular flux f_g = Δz ∫ v_x dy, and small non-cohesive
//! lubricant grains (friction 0.05, also against the large grains) raise it again as their
//! number ratio n = N_lubricant/N_large grows. A reduced size runs in CI (dry, cohesive n = 0,
//! and one lubricated ratio); `flux_against_the_number_ratio` (ignored, long) prints the curve.
//!
//! The cell is seed 002's reduced and held at a normal stress instead of a fixed gap (adding
//! lubricant at a fixed gap raises φ towards jamming, a different experiment): 6d × 6.9d walls
//! of glued 2d spheres, gap 8d, P = 10 Pa, f = 1.8e-5 N per top-wall particle (τ/P ≈ 0.52),
//! Hertz–Mindlin E = 50 MPa, ν = 0.24, e = 0.88, μ = 0.5, μr = 0.01 (seed 002 table 2.1),
//! size ratio 0.5 (seed 002 used 0.05; its cost, d⁻¹ in Δt and n in N, is out of CI reach).

use serde_json::Value;
use std::path::Path;
use std::process::Command;

/// SJKR energy density between large grains, J/m³ (Bond number ≈ 2 at P = 10 Pa).
const COHESION: f64 = 2.0e5;

/// A scene of the cell at number ratio `n`, with cohesion or dry, sheared for `strain`
/// (top-wall displacement / gap) and averaged from `steady`.
fn scene(n: f64, cohesive: bool, strain: f64, steady: f64, seed: u64) -> String {
    let cohesion = if cohesive {
        format!(
            "[[pair]]\nspecies = [\"large\", \"large\"]\ncohesion = true\n\n[cohesion]\nmodel = \"sjkr\"\nenergy_density = {COHESION:e}\n"
        )
    } else {
        String::new()
    };
    format!(
        r#"[particles]
count = 300
diameter = 1.0e-3
density = 2500.0

[[species]]
name = "large"
diameter = 1.0e-3
polydispersity = 0.1

[[species]]
name = "lubricant"
polydispersity = 0.05
friction = 0.05

[mixture]
number_ratio = {n:?}
size_ratio = 0.5

[[pair]]
species = ["large", "lubricant"]
friction = 0.05

{cohesion}
[contact]
model = "hertz-mindlin"
youngs_modulus = 5.0e7
poisson_ratio = 0.24
restitution = 0.88
friction = 0.5
rolling_friction = 0.01

[cell]
kind = "wall-shear"
gap = 8.0
size_xz = [6.0, 6.0]

[control]
wall_force = 1.8e-5
pressure = 10.0

[run]
strain = {strain:?}
steady_strain = {steady:?}
sample_strain = 0.02
seed = {seed}
threads = 1
"#
    )
}

/// Granular flux and its block-averaging error, m³/s, and the wall velocity, m/s.
fn flux(name: &str, text: &str) -> (f64, f64, f64) {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("wall_shear_lubricant")
        .join(name);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("scene.toml");
    let out = dir.join("out");
    std::fs::write(&file, text).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_rheocal"))
        .args(["run", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--quiet"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let f = |k: &str| s[k].as_f64().unwrap_or_else(|| panic!("{name}: no {k}"));
    (f("granular_flux"), f("granular_flux_err"), f("wall_velocity"))
}

/// (a − b) in units of the combined standard error.
fn sigmas(a: (f64, f64, f64), b: (f64, f64, f64)) -> f64 {
    (a.0 - b.0) / (a.1 * a.1 + b.1 * b.1).sqrt()
}

#[test]
fn cohesion_lowers_the_flux_and_lubricant_raises_it_again() {
    let (strain, steady) = (3.0, 1.0);
    let dry = flux("dry", &scene(0.0, false, strain, steady, 11));
    let cohesive = flux("cohesive", &scene(0.0, true, strain, steady, 11));
    let lubricated = flux("lubricated", &scene(LUBRICATED_RATIO, true, strain, steady, 11));
    eprintln!("dry {dry:?}\ncohesive {cohesive:?}\nlubricated n = {LUBRICATED_RATIO}: {lubricated:?}");
    assert!(sigmas(dry, cohesive) > 3.0, "dry {dry:?} vs cohesive {cohesive:?}");
    assert!(
        sigmas(lubricated, cohesive) > 3.0,
        "lubricated {lubricated:?} vs cohesive {cohesive:?}"
    );
}

/// The lubricated number ratio of the CI test.
const LUBRICATED_RATIO: f64 = 2.0;

#[test]
#[ignore = "long: the flux curve of seed 002 fig. 4.4 (~1 h on one core)"]
fn flux_against_the_number_ratio() {
    let (strain, steady) = (5.0, 1.5);
    let dry = flux("curve_dry", &scene(0.0, false, strain, steady, 5));
    println!("dry          f_g = {:.4e} ± {:.1e} m³/s, V = {:.4} m/s", dry.0, dry.1, dry.2);
    for n in [0.0, 0.5, 1.0, 2.0, 4.0] {
        let c = flux(&format!("curve_n{n}"), &scene(n, true, strain, steady, 5));
        println!(
            "cohesive n = {n:<4} f_g = {:.4e} ± {:.1e} m³/s, V = {:.4} m/s, f_g/f_dry = {:.3}",
            c.0,
            c.1,
            c.2,
            c.0 / dry.0
        );
    }
}
