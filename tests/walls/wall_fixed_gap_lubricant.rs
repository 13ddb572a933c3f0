//! The fixed-gap, force-driven wall cell of seed 002 §4.2 with a 20:1 lubricant: its time step
//! is the Hertz contact time of the lightest pair at the velocity scale √(τw/ρs) of the wall's
//! shear stress (the cell has no other), and its preparation — the top wall brought down onto
//! a loose fill of large grains and fines — ends at the gap without crushing a fine between
//! two large grains (the loose-fill wall speed is capped in smallest radii per collision time).

use crate::common;
use common::{large_and_lubricant, num, run_text, tmp};
use rheocal::sim::contact::normal::HertzMindlin;

const E: f64 = 5.0e6;
const NU: f64 = 0.24;
const RHO: f64 = 2500.0;
/// N per wall particle of the triangular wall lattice.
const WALL_FORCE: f64 = 8.66e-6;

fn scene(strain: f64) -> String {
    let particles = large_and_lubricant(150 * 21, "friction = 0.05");
    format!(
        r#"{particles}
[mixture]
number_ratio = 20.0
size_ratio = 0.05

[[pair]]
species = ["large", "lubricant"]
friction = 0.05

[contact]
model = "hertz-mindlin"
youngs_modulus = {E:e}
poisson_ratio = {NU}
restitution = 0.88
friction = 0.5

[cell]
kind = "wall-shear"
gap = 4.0
size_xz = [6.0, 6.0]
backing_diameter = 2.5e-4

[control]
wall_force = {WALL_FORCE:e}

[run]
strain = {strain}
steady_strain = 0.0
sample_strain = 2.0e-4
timestep_fraction = 0.1
seed = 3
threads = 1
"#
    )
}

#[test]
fn fixed_gap_force_drive_time_step_and_preparation_of_a_20_to_1_lubricant() {
    let out = run_text(&tmp("wall_fixed_gap_lubricant"), &scene(0.02), &[]);
    let s = common::summary(&out);
    // Δt/t_c = 0.1 with t_c the Hertz time of two of the smallest fines (5 % polydisperse
    // about 0.05 mm: r_min ≥ 0.95 × 2.5e-5 m) at v = √(τw/ρs), τw = f/(√3/2 s²).
    // √3/2 s² = wall area per wall particle.
    let tau_w = WALL_FORCE * num(&s, "wall_particles") / num(&s, "wall_area");
    let v = (tau_w / RHO).sqrt();
    let h = HertzMindlin::new(E, NU, 0.88);
    let t_c = |r: f64| {
        let m = RHO * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        h.collision_time(0.5 * m, 0.5 * r, v)
    };
    let (t_lo, t_hi) = (t_c(0.95 * 2.5e-5), t_c(2.5e-5));
    let t = num(&s, "collision_time");
    assert!(
        t >= t_lo * (1.0 - 1e-12) && t <= t_hi,
        "t_c = {t:e} s, Hertz at √(τw/ρs) = {v:.4e} m/s: [{t_lo:e}, {t_hi:e}]"
    );
    assert!((num(&s, "timestep") / t - 0.1).abs() < 1e-12);
    // The preparation reached the gap without blowing up; the grains fill it at the volume
    // fraction their mass and the gap give.
    let gap = num(&s, "gap");
    assert!((gap / 1e-3 - 4.0).abs() < 1e-9, "gap {gap:e} m");
    let phi = num(&s, "phi");
    let expected = num(&s, "grain_mass") / RHO / (num(&s, "wall_area") * gap);
    assert!(
        (phi / expected - 1.0).abs() < 1e-9,
        "φ {phi} vs {expected} from the grain mass and the gap"
    );
}
