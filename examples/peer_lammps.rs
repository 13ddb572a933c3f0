//! The rheocal side of the LAMMPS cross-check (`peers/lammps/`, driven by `compare.sh`).
//!
//! `cargo run --release --example peer_lammps -- export SCENE.toml PACKING.json DATA.lmp`
//!   writes rheocal's prepared packing as a LAMMPS `atom_style sphere` data file (triclinic,
//!   tilt = the Lees–Edwards offset) and prints, on one line, the `-var NAME VALUE` pairs
//!   that `in.shear` and `in.collision` take: the same Δt, strain, sampling and contact law.
//! `cargo run --release --example peer_lammps -- table SCENE.toml SUMMARY.json SERIES LOG`
//!   reads the LAMMPS time series (`fix ave/time` of `in.shear`) into `Sample`s, measures them
//!   with the estimator `rheocal run` uses (`measure::analyse`: same steady strain, blocks and
//!   standard errors), and prints μ, P, p, N1, Z, φ and particle-steps/s of both codes side
//!   by side with the difference in combined standard errors.
//! Bad input gets one line naming the file and the problem, exit code 2.

use rheocal::measure::{analyse, Estimate, Grains, Rheology};
use rheocal::scene::{self, Scene};
use rheocal::sim::packing::Packing;
use rheocal::sim::params::ElasticModel;
use rheocal::sim::{Sample, Simulation, Target};
use serde_json::Value;
use std::path::Path;
use std::process::ExitCode;

/// LAMMPS neighbour skin, in mean diameters (rheocal's Verlet skin is 0.15 d; the skin only
/// changes speed, not answers).
const LAMMPS_SKIN_DIAMETERS: f64 = 0.2;
/// Bisection steps inverting the Tsuji fit (2⁻⁶⁰ of the unit interval: below f64 round-off).
const TSUJI_BISECTION_STEPS: usize = 60;
/// Columns of one row of the `in.shear` series: step, 6 total-stress components, 6 virial
/// components, mean contacts per atom.
const SERIES_COLUMNS: usize = 14;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("export") if args.len() == 4 => export(&args[1], &args[2], &args[3]),
        Some("table") if args.len() == 5 => table(&args[1], &args[2], &args[3], &args[4]),
        _ => Err(
            "usage: peer_lammps export SCENE PACKING DATA | table SCENE SUMMARY SERIES LOG".into(),
        ),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(m) => {
            eprintln!("error: {m}");
            ExitCode::from(2)
        }
    }
}

/// Damping ratio of a linear spring–dashpot with restitution e: ζ = −ln e/√(π² + ln² e)
/// (the relation `sim::contact::normal::damping_ratio` uses).
fn damping_ratio(e: f64) -> f64 {
    rheocal::sim::contact::normal::damping_ratio(e)
}

/// LAMMPS `damping tsuji` turns its input e into α(e) by the Tsuji et al. (1992) polynomial
/// fit (pair_granular.cpp, `damping tsuji`) and sets η_n = α √(m* kn) — the form of rheocal's
/// γn = 2ζ√(m* kn). Return the input whose α equals 2ζ(e), so both codes damp alike.
fn tsuji_input_for(restitution: f64) -> f64 {
    let alpha = |c: f64| {
        1.2728 - 4.2783 * c + 11.087 * c.powi(2) - 22.348 * c.powi(3) + 27.467 * c.powi(4)
            - 18.022 * c.powi(5)
            + 4.8218 * c.powi(6)
    };
    let target = 2.0 * damping_ratio(restitution);
    // α falls monotonically from 1.2728 at c = 0 to 3e-4 at c = 1.
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..TSUJI_BISECTION_STEPS {
        let mid = 0.5 * (lo + hi);
        if alpha(mid) > target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn load_scene(path: &str) -> Result<Scene, String> {
    scene::load(Path::new(path)).map_err(|e| e.to_string())
}

/// The linear contact constants, or why this scene cannot be run by `in.shear`.
fn linear_law(scene: &Scene) -> Result<(f64, f64, f64), String> {
    let c = &scene.params().contact;
    if c.rolling_friction != 0.0 || c.cohesion.is_some() {
        return Err(format!(
            "{}: in.shear has no rolling resistance or cohesion",
            scene.file
        ));
    }
    match c.model {
        ElasticModel::Linear {
            kn,
            tangential_ratio,
            tangential_damping_ratio,
        } => Ok((kn, tangential_ratio * kn, tangential_damping_ratio)),
        _ => Err(format!(
            "{}: contact.model must be \"linear\" for in.shear",
            scene.file
        )),
    }
}

fn export(scene_path: &str, packing_path: &str, data_path: &str) -> Result<(), String> {
    let scene = load_scene(scene_path)?;
    let p = scene.params();
    if !matches!(p.control.target, Target::SolidFraction(_)) {
        return Err(format!(
            "{scene_path}: control.solid_fraction is needed (the comparison is at imposed volume)"
        ));
    }
    let (kn, kt, xgt) = linear_law(&scene)?;
    let packing = Packing::load(Path::new(packing_path)).map_err(|e| e.to_string())?;
    let mut sim = Simulation::new(p).map_err(|e| e.to_string())?;
    sim.load_packing(Path::new(packing_path))
        .map_err(|e| e.to_string())?;
    let dt = sim.timestep();
    let rate = p.control.shear_rate;
    let steps = (p.run.strain / (rate * dt)).round() as u64;
    let nsamp = ((p.run.sample_strain / (rate * dt)).round() as u64).max(1);
    std::fs::write(data_path, lammps_data(&packing, p.particles.density))
        .map_err(|e| format!("cannot write {data_path}: {e}"))?;
    let d = p.particles.diameter;
    println!(
        "-var data {data_path} -var dt {dt:.17e} -var steps {steps} -var nsamp {nsamp} \
         -var rate {rate:.17e} -var vtop {:.17e} -var kn {kn:.17e} -var damp {:.17e} \
         -var kt {kt:.17e} -var xgt {xgt:.17e} -var mu {:.17e} -var skin {:.17e} \
         -var d {d:.17e} -var rho {:.17e}",
        rate * packing.cell[1],
        tsuji_input_for(p.contact.restitution),
        p.contact.friction,
        LAMMPS_SKIN_DIAMETERS * d,
        p.particles.density,
    );
    Ok(())
}

/// A LAMMPS data file (atom_style sphere: id type diameter density x y z) of a packing.
/// The Lees–Edwards offset becomes the tilt xy, wrapped into [−Lx/2, Lx/2) as LAMMPS wants.
fn lammps_data(packing: &Packing, density: f64) -> String {
    let [lx, ly, lz] = packing.cell;
    let tilt = packing.offset - lx * (packing.offset / lx).round();
    let mut s = format!(
        "LAMMPS data file: rheocal packing ({} spheres)\n\n{} atoms\n1 atom types\n\n\
         0 {lx:.17e} xlo xhi\n0 {ly:.17e} ylo yhi\n0 {lz:.17e} zlo zhi\n\
         {tilt:.17e} 0 0 xy xz yz\n\nAtoms # sphere\n\n",
        packing.positions.len(),
        packing.positions.len()
    );
    for (k, (x, d)) in packing.positions.iter().zip(&packing.diameters).enumerate() {
        s += &format!(
            "{} 1 {d:.17e} {density:.17e} {:.17e} {:.17e} {:.17e}\n",
            k + 1,
            x[0],
            x[1],
            x[2]
        );
    }
    s
}

/// Solid fraction of a packing: sphere volumes over the cell volume.
fn solid_fraction(packing: &Packing) -> f64 {
    let v: f64 = packing
        .diameters
        .iter()
        .map(|d| std::f64::consts::PI / 6.0 * d.powi(3))
        .sum();
    v / packing.cell.iter().product::<f64>()
}

/// A symmetric tensor from LAMMPS order xx yy zz xy xz yz.
fn tensor(c: &[f64]) -> [[f64; 3]; 3] {
    [[c[0], c[3], c[4]], [c[3], c[1], c[5]], [c[4], c[5], c[2]]]
}

/// The `in.shear` series as rheocal samples (contact part = the pair virial; kinetic part =
/// total − virial, the temp/deform kinetic tensor). T is not in the series: it is left at 0
/// and Θ is not compared.
fn read_series(
    path: &str,
    rate: f64,
    dt: f64,
    phi: f64,
    cell: [f64; 3],
) -> Result<Vec<Sample>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {path}: {e}"))?;
    let mut samples = Vec::new();
    for (no, line) in text.lines().enumerate() {
        if line.starts_with('#') || line.trim().is_empty() {
            continue;
        }
        let v: Vec<f64> = line
            .split_whitespace()
            .map(str::parse)
            .collect::<Result<_, _>>()
            .map_err(|e| format!("{path}:{}: {e}", no + 1))?;
        if v.len() != SERIES_COLUMNS {
            return Err(format!(
                "{path}:{}: {} columns, expected {SERIES_COLUMNS} (step, 6 total, 6 virial, Z)",
                no + 1,
                v.len()
            ));
        }
        let total = tensor(&v[1..7]);
        let contact = tensor(&v[7..13]);
        let mut kinetic = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                kinetic[a][b] = total[a][b] - contact[a][b];
            }
        }
        samples.push(Sample {
            strain: v[0] * rate * dt,
            time: v[0] * dt,
            stress_contact: contact,
            stress_kinetic: kinetic,
            solid_fraction: phi,
            coordination: v[13],
            shear_rate: rate,
            cell,
            ..Default::default()
        });
    }
    if samples.len() < 2 {
        return Err(format!("{path}: fewer than two samples"));
    }
    Ok(samples)
}

/// N·steps/loop time of the last `Loop time of T on P procs for S steps with N atoms` line.
fn lammps_speed(log: &str) -> Result<(f64, u64), String> {
    let text = std::fs::read_to_string(log).map_err(|e| format!("cannot read {log}: {e}"))?;
    let line = text
        .lines()
        .rfind(|l| l.starts_with("Loop time of"))
        .ok_or_else(|| format!("{log}: no \"Loop time of\" line (did the run finish?)"))?;
    let w: Vec<&str> = line.split_whitespace().collect();
    let num = |i: usize| -> Result<f64, String> {
        w.get(i)
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| format!("{log}: cannot read \"{line}\""))
    };
    let (t, procs, steps, atoms) = (num(3)?, num(5)?, num(8)?, num(11)?);
    Ok((atoms * steps / t, procs as u64))
}

/// One row: both values with errors and the difference in combined standard errors.
fn row(name: &str, ours: (f64, f64), peer: Estimate) {
    let err = (ours.1.powi(2) + peer.err.powi(2)).sqrt();
    let z = if err > 0.0 {
        (ours.0 - peer.value) / err
    } else {
        f64::NAN
    };
    println!(
        "  {name:<14} {:>12.5e} ± {:<10.2e} {:>12.5e} ± {:<10.2e} {z:>+7.2}",
        ours.0, ours.1, peer.value, peer.err
    );
}

fn table(scene_path: &str, summary: &str, series: &str, log: &str) -> Result<(), String> {
    let scene = load_scene(scene_path)?;
    let p = scene.params();
    let text =
        std::fs::read_to_string(summary).map_err(|e| format!("cannot read {summary}: {e}"))?;
    let ours: Value =
        serde_json::from_str(&text).map_err(|e| format!("{summary} is not JSON: {e}"))?;
    let get = |k: &str| -> Result<f64, String> {
        ours.get(k)
            .and_then(Value::as_f64)
            .ok_or_else(|| format!("{summary}: no number \"{k}\""))
    };
    let pair = |k: &str| -> Result<(f64, f64), String> { Ok((get(k)?, get(&format!("{k}_err"))?)) };
    let packing_path =
        p.run.save_packing.as_ref().ok_or_else(|| {
            format!("{scene_path}: run.save_packing names the packing LAMMPS ran")
        })?;
    let packing = Packing::load(packing_path).map_err(|e| e.to_string())?;
    let dt = get("timestep")?;
    let phi = solid_fraction(&packing);
    let samples = read_series(series, p.control.shear_rate, dt, phi, packing.cell)?;
    let g = Grains {
        diameter: p.particles.diameter,
        density: p.particles.density,
    };
    let r: Rheology = analyse(&samples, g, p.run.steady_strain)?;
    let (speed, procs) = lammps_speed(log)?;
    println!(
        "phi = {phi:.4}, shear rate {} 1/s, {} particles, steady from strain {:.2} (LAMMPS {:.2}), blocks {} / {}",
        p.control.shear_rate,
        packing.positions.len(),
        get("steady_strain")?,
        r.steady_strain,
        get("n_blocks")?,
        r.n_blocks
    );
    println!(
        "  {:<14} {:>25} {:>25} {:>7}",
        "quantity", "rheocal", "LAMMPS", "diff/σ"
    );
    row("mu=-sxy/syy", pair("mu_yy")?, r.mu);
    row("P=syy (Pa)", pair("P")?, r.pressure);
    row("p=tr/3 (Pa)", pair("p")?, r.mean_pressure);
    row("tau (Pa)", pair("tau")?, r.shear_stress);
    row("N1 (Pa)", pair("N1")?, r.n1);
    row("I", pair("I")?, r.inertial_number);
    row("Z", pair("coordination")?, r.coordination);
    println!(
        "  particle-steps/s: rheocal {:.3e} ({} thread(s)), LAMMPS {speed:.3e} ({procs} rank(s)), ratio {:.2}",
        get("particle_steps_per_s")?,
        get("threads")?,
        get("particle_steps_per_s")? / speed
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn tsuji_input_reproduces_the_linear_damping_ratio() {
        // e = 0.5: 2ζ = 0.4309075; the Tsuji fit gives it at an input of 0.41139535.
        let c = tsuji_input_for(0.5);
        assert!((c - 0.411_395_354_970_357_9).abs() < 1e-12, "{c}");
    }
}
