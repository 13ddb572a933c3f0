//! Seed 002 §4 (fig. 4.4) in the wall-shear cell at constant wall force: cohesion between the
//! large grains lowers the granular flux f_g = Δz ∫ v_x dy, and what small non-cohesive
//! lubricant grains (friction 0.05, also against the large grains) do to it depends on their
//! size: seed 002 finds a rise only for size ratios s ≲ 0.07 (fig. 4.7) and a fall for coarse
//! lubricant (§3.2). CI runs the reduced cell dry, cohesive, and cohesive with a coarse
//! lubricant (s = 0.5, the fall); `flux_against_the_number_ratio` (ignored, long) prints the
//! curve.
//!
//! The cell is seed 002's reduced and held at a normal stress instead of a fixed gap (adding
//! lubricant at a fixed gap raises φ towards jamming, a different experiment): 6d × 6.9d walls
//! of glued 2d spheres, gap 8d, P = 10 Pa, f = 1.8e-5 N per top-wall particle (τ/P ≈ 0.52),
//! Hertz–Mindlin E = 50 MPa, ν = 0.24, e = 0.88, μ = 0.5, μr = 0.01 (seed 002 table 2.1).

use crate::common;
use common::{large_and_lubricant, run_text, summary, tmp};

/// SJKR energy density between large grains, J/m³ (Bond number ≈ 2 at P = 10 Pa).
const COHESION: f64 = 2.0e5;

/// How long a run is: total strain (top-wall displacement / gap), averaging from `steady`,
/// Δt/t_c, seed.
#[derive(Clone, Copy)]
struct Run {
    strain: f64,
    steady: f64,
    timestep_fraction: f64,
    seed: u64,
}

/// A scene of the cell at number ratio `n` and size ratio `s`, with cohesion or dry.
fn scene(n: f64, s: f64, cohesive: bool, r: Run) -> String {
    let Run {
        strain,
        steady,
        timestep_fraction,
        seed,
    } = r;
    let cohesion = if cohesive {
        format!(
            "[[pair]]\nspecies = [\"large\", \"large\"]\ncohesion = true\n\n[cohesion]\nmodel = \"sjkr\"\nenergy_density = {COHESION:e}\n"
        )
    } else {
        String::new()
    };
    let particles = large_and_lubricant(300, "friction = 0.05\n");
    format!(
        r#"{particles}
[mixture]
number_ratio = {n:?}
size_ratio = {s:?}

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
timestep_fraction = {timestep_fraction:?}
seed = {seed}
threads = 1
"#
    )
}

/// Granular flux and its block-averaging error, m³/s, and the wall velocity, m/s.
fn flux(name: &str, text: &str) -> (f64, f64, f64) {
    let out = run_text(&tmp(&format!("wall_shear_lubricant/{name}")), text, &[]);
    let s = summary(&out);
    let f = |k: &str| s[k].as_f64().unwrap_or_else(|| panic!("{name}: no {k}"));
    (
        f("granular_flux"),
        f("granular_flux_err"),
        f("wall_velocity"),
    )
}

/// (a − b) in units of the combined standard error.
fn sigmas(a: (f64, f64, f64), b: (f64, f64, f64)) -> f64 {
    (a.0 - b.0) / (a.1 * a.1 + b.1 * b.1).sqrt()
}

/// The reduced runs of CI: strain 2 (averaged from 0.7), Δt/t_c = 0.1.
const CI: Run = Run {
    strain: 2.0,
    steady: 0.7,
    timestep_fraction: 0.1,
    seed: 11,
};

#[test]
fn a_coarse_lubricant_lowers_the_flux_of_cohesive_grains() {
    // Measured in this reduced run (load ~13 on 2 cores): dry 9.36e-7 ± 0.27e-7 m³/s,
    // cohesive 8.74e-7 ± 0.55e-7, lubricated (s = 0.5, n = 1) 5.03e-7 ± 0.30e-7 (5.64e-7 ± 0.35e-7
    // before the fine-level re-sort of `neighbour_levels` changed its trajectory). The start-up
    // from rest is not over by strain 0.7, and the cohesion effect (−20 %, > 10σ in the long
    // runs of `flux_against_the_number_ratio`) is resolved here at ~1σ only.
    let dry = flux("dry", &scene(0.0, 0.5, false, CI));
    let cohesive = flux("cohesive", &scene(0.0, 0.5, true, CI));
    let lubricated = flux("lubricated", &scene(1.0, 0.5, true, CI));
    eprintln!("dry {dry:?}\ncohesive {cohesive:?}\nlubricated (s = 0.5, n = 1) {lubricated:?}");
    // Seed 002 §4.1: cohesion between the large grains lowers the flux at constant wall force.
    assert!(cohesive.0 < dry.0, "dry {dry:?} vs cohesive {cohesive:?}");
    // Seed 002 §3.2 and fig. 4.7: a lubricant above a critical size does not lubricate — the
    // coarse small grains fill the voids (φ rises) and the flux drops below the unlubricated.
    assert!(
        sigmas(cohesive, lubricated) > 3.0,
        "lubricated {lubricated:?} vs cohesive {cohesive:?}"
    );
}

/// The long runs of the curve: strain 4 (averaged from 1.5), Δt/t_c = 0.05.
const LONG: Run = Run {
    strain: 4.0,
    steady: 1.5,
    timestep_fraction: 0.05,
    seed: 5,
};

#[test]
#[ignore = "long: the flux curve of seed 002 fig. 4.4 (~1 h on one core)"]
fn flux_against_the_number_ratio() {
    for s in [0.5] {
        let dry = flux(&format!("curve_s{s}_dry"), &scene(0.0, s, false, LONG));
        println!(
            "s = {s} dry          f_g = {:.4e} ± {:.1e} m³/s, V = {:.4} m/s",
            dry.0, dry.1, dry.2
        );
        let mut cohesive = Vec::new();
        for n in [0.0, 0.5, 1.0, 2.0] {
            let c = flux(&format!("curve_s{s}_n{n}"), &scene(n, s, true, LONG));
            cohesive.push(c);
            println!(
                "s = {s} cohesive n = {n:<4} f_g = {:.4e} ± {:.1e} m³/s, V = {:.4} m/s, f_g/f_dry = {:.3}",
                c.0,
                c.1,
                c.2,
                c.0 / dry.0
            );
        }
        // Measured at s = 0.5: dry 1.60e-6 ± 0.02e-6, cohesive n = 0 1.28e-6 ± 0.02e-6.
        assert!(
            sigmas(dry, cohesive[0]) > 3.0,
            "dry {dry:?} vs {:?}",
            cohesive[0]
        );
    }
}
