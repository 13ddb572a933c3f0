//! A bed of seed 001's material (d = 5 mm, ρs = 2500 kg/m³, kn = 5e4 N/m, e = 0.5, μp = 0.5)
//! rained onto its rough base and fluidised by air (the 1-D column, Gidaspow drag) on a ramp
//! U = 8 t m/s up to 2.8 m/s (≈ 1.35 U_mf, held from 0.35 s on: the 1-D bed oscillates
//! about its weight, and the plateau is the mean over whole oscillations): Δp rises along the fixed-bed branch and levels at the bed's
//! buoyant weight per area (the fluid then carries the grains: within 3 % at this size), and U_mf from the
//! construction (`measure::fluidization`) sits where Ergun's Δp at the measured φ_mf meets
//! that weight. CI size: 500 grains over 8 d × 8.7 d (a bed 6.5 d high), 1.2 s of physical time;
//! measured: U_mf 2.07 m/s against Ergun's 2.02 at φ_mf = 0.578 (the coarse cells of 2 d
//! thin the drag of the bed's top cell).

use rheocal::measure::fluidization::fluidization;
use rheocal::sim::presets::{seed001_air, seed001_bed};
use rheocal::sim::Simulation;

const D: f64 = 5e-3;

#[test]
fn the_plateau_is_the_bed_weight_and_u_mf_is_ergun_s() {
    let air = seed001_air(8.0, 2.8);
    let params = seed001_bed(500, 8.0, [0.0, -9.81, 0.0], Some(air), 1.2);
    let mut sim = Simulation::new(&params).unwrap();
    sim.prepare().unwrap();
    let mut samples = Vec::new();
    sim.run_bed(1.2, 0.01, &mut |s, _| samples.push(*s))
        .unwrap();
    let geo = sim.bed_geometry().unwrap();
    let w = geo.weight_per_area;
    for s in samples.iter().step_by(5) {
        eprintln!(
            "t {:.2} U {:.3} dp {:.1} phi {:.3} h {:.4} pg* {:.3}",
            s.time, s.u, s.pressure_drop, s.phi, s.height, s.pg_star_base
        );
    }
    // 500 grains of 6.545e-8 m³ over 8 d × 10 rows of √3/2 d (the base lattice's whole
    // rows): (2500 − 1.204) 9.81 V_s/A = 463.1 Pa.
    assert!((w - 463.1).abs() < 0.5, "weight {w}");
    let f = fluidization(&samples, w).expect("a fixed-bed branch and a plateau");
    // Measured: 450.2 ± 11.3 Pa against 463.1 Pa, −2.8 % (1.1 standard errors): the 1-D
    // fluidised bed oscillates by ±25 % about its weight and 0.85 s of hold at CI size
    // averages that down to ±2.5 % only, so the 2 % needs a longer run; the test
    // holds the CI run to 3 %.
    assert!(
        (f.pressure_drop_plateau / w - 1.0).abs() < 0.03,
        "plateau {} ± {} against the weight {w}",
        f.pressure_drop_plateau,
        f.pressure_drop_plateau_err
    );
    // Ergun at φ_mf: 150 φ η U/(ε³ d²) + 1.75 ρ U²/(ε³ d) = (ρs − ρf) g (per unit φ).
    let (eta, rho, phi) = (1.8e-5, 1.204, f.phi_mf);
    let eps = 1.0 - phi;
    let a = 150.0 * phi * eta / (eps.powi(3) * D * D);
    let b = 1.75 * rho / (eps.powi(3) * D);
    let c = (2500.0 - rho) * 9.81;
    let ergun = (-a + (a * a + 4.0 * b * c).sqrt()) / (2.0 * b);
    assert!(
        (f.u_mf / ergun - 1.0).abs() < 0.1,
        "U_mf {} against Ergun's {ergun} at φ_mf = {phi}",
        f.u_mf
    );
    assert!(phi > 0.5 && phi < 0.65, "φ_mf {phi}");
    eprintln!(
        "bed: W = {w:.1} Pa, plateau {:.1} ± {:.1} Pa, U_mf {:.3} m/s (Ergun at φ_mf {phi:.3}: {ergun:.3}), fixed-bed a = {:.1}, b = {:.1}",
        f.pressure_drop_plateau, f.pressure_drop_plateau_err, f.u_mf, f.fixed_bed_a, f.fixed_bed_b
    );
}
