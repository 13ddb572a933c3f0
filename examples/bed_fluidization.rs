//! Seed 001's fluidised bed (d = 5 mm, ρs = 2500 kg/m³, kn = 5e4 N/m, e = 0.5, μp = 0.5, air
//! 1.8e-5 Pa s and 1.204 kg/m³, Gidaspow drag, column cells of 2 d) rained onto its base and
//! run on the seed's ramp U = 0.2 t m/s (or the one given), writing `fluidization.csv` and
//! `summary.json` (`measure::bed_records`) into OUT, and printing U_mf from the run against
//! Ergun's at the measured φ_mf, Wen & Yu's (1966) correlation and the seed's 1.85 m/s.
//!
//! `cargo run --release --example bed_fluidization -- OUT [N [SIDE_D [RATE [MAX [TIME]]]]]`
//! (defaults: 2000 grains over 10 d × 10 d, 0.5 m/s², 3 m/s, 7 s).

use rheocal::measure::bed_records::{bed_summary, fluidization_csv};
use rheocal::measure::fluidization::fluidization;
use rheocal::sim::presets::{seed001_air, seed001_bed};
use rheocal::sim::Simulation;
use std::path::PathBuf;

/// Wen & Yu (1966): Re_mf = √(33.7² + 0.0408 Ar) − 33.7, Ar = ρf (ρs − ρf) g d³/η².
fn wen_yu_u_mf(d: f64, rho_s: f64, rho_f: f64, eta: f64, g: f64) -> f64 {
    let ar = rho_f * (rho_s - rho_f) * g * d.powi(3) / (eta * eta);
    let re = (33.7f64 * 33.7 + 0.0408 * ar).sqrt() - 33.7;
    re * eta / (rho_f * d)
}

/// Ergun (1952) at minimum fluidisation: 150 φ η U/(ε³ d²) + 1.75 ρf U²/(ε³ d) = (ρs − ρf) g.
fn ergun_u_mf(phi: f64, d: f64, rho_s: f64, rho_f: f64, eta: f64, g: f64) -> f64 {
    let eps = 1.0 - phi;
    let a = 150.0 * phi * eta / (eps.powi(3) * d * d);
    let b = 1.75 * rho_f / (eps.powi(3) * d);
    (-a + (a * a + 4.0 * b * (rho_s - rho_f) * g).sqrt()) / (2.0 * b)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let out = PathBuf::from(args.next().unwrap_or_else(|| "bed-out".into()));
    let mut num = |default: f64| args.next().and_then(|a| a.parse().ok()).unwrap_or(default);
    let (n, side, rate, max, time) = (num(2000.0), num(10.0), num(0.5), num(3.0), num(7.0));
    let params = seed001_bed(
        n as usize,
        side,
        [0.0, -9.81, 0.0],
        Some(seed001_air(rate, max)),
        time,
    );
    let mut sim = Simulation::new(&params).expect("the bed");
    let prep = sim.prepare().expect("raining");
    eprintln!("rained {} grains in {:.1} s", n, prep.wall_s);
    let mut samples = Vec::new();
    let report = sim
        .run_bed(time, 0.01, &mut |s, _| samples.push(*s))
        .expect("the run");
    let w = sim.bed_geometry().expect("a bed").weight_per_area;
    std::fs::create_dir_all(&out).expect("OUT");
    std::fs::write(out.join("fluidization.csv"), fluidization_csv(&samples)).expect("csv");
    let summary = bed_summary(&samples, w);
    let text = serde_json::to_string_pretty(&summary).expect("json");
    std::fs::write(out.join("summary.json"), text).expect("summary");
    let (d, rho_s, rho_f, eta, g) = (5e-3, 2500.0, 1.204, 1.8e-5, 9.81);
    eprintln!(
        "{} steps in {:.0} s; bed weight per area {w:.1} Pa",
        report.steps, report.wall_s
    );
    match fluidization(&samples, w) {
        Some(f) => println!(
            "U_mf = {:.3} m/s (Ergun at phi_mf = {:.3}: {:.3}; Wen-Yu: {:.3}; seed 001: 1.85), plateau {:.1} +- {:.1} Pa = {:.4} W",
            f.u_mf,
            f.phi_mf,
            ergun_u_mf(f.phi_mf, d, rho_s, rho_f, eta, g),
            wen_yu_u_mf(d, rho_s, rho_f, eta, g),
            f.pressure_drop_plateau,
            f.pressure_drop_plateau_err,
            f.pressure_drop_plateau / w
        ),
        None => println!("no plateau reached (ramp to {max} m/s)"),
    }
}
