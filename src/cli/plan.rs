//! `rheocal plan SCENE.toml [--json]`: the scene's dimensionless numbers (I, κ, Δt/t_c),
//! strain per block, expected steps and run time, and which physics matter, before running.

use super::run::sim_error;
use super::CliError;
use rheocal::scene::{self, plan::plan};
use rheocal::sim::Simulation;
use std::path::PathBuf;

/// Arguments of `rheocal plan`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The scene file (TOML).
    pub scene: PathBuf,
    /// Print the plan as JSON.
    #[arg(long)]
    pub json: bool,
}

fn opt(v: Option<f64>, fmt: impl Fn(f64) -> String, none: &str) -> String {
    v.map(fmt).unwrap_or_else(|| none.to_string())
}

pub fn main(args: &Args) -> Result<(), CliError> {
    let scene = scene::load(&args.scene).map_err(|e| CliError::bad(e.to_string()))?;
    // The engine owns the collision time (the stiffest, lightest pair) and the time step.
    let sim = Simulation::new(scene.params()).map_err(sim_error)?;
    let p = plan(
        &scene.config,
        &scene.resolved,
        sim.collision_time(),
        sim.timestep(),
    );
    if args.json {
        let v = serde_json::to_value(&p).map_err(|e| CliError::failed(format!("JSON: {e}")))?;
        println!("{v:#}");
        return Ok(());
    }
    println!("scene {} (hash {})", scene.file, scene.hash);
    println!(
        "  particles            {} ({} contacts)",
        p.particles, p.model
    );
    println!(
        "  control              {}, {}",
        match (p.pressure, p.solid_fraction) {
            (Some(pr), _) => format!("imposed σyy = {pr:e} Pa"),
            (_, Some(phi)) => format!("imposed φ = {phi}"),
            _ => String::new(),
        },
        if p.wall_force_estimate.is_some() || p.shear_rate == 0.0 {
            "shear rate not imposed (force-driven wall)".to_string()
        } else {
            format!("shear rate {:.4e} 1/s", p.shear_rate)
        }
    );
    match &p.wall_force_estimate {
        Some(e) => {
            println!(
                "  wall force           {:e} N per wall particle: τ = {:.4e} Pa, τ/P = {:.4}",
                e.wall_force, e.wall_shear_stress, e.stress_ratio
            );
            println!(
                "  I (estimate)         {}",
                match (e.inertial_number, e.shear_rate, e.wall_velocity) {
                    (Some(i), Some(g), Some(u)) if i > 0.0 =>
                        format!("{i:.4e}: shear rate ≈ {g:.4e} 1/s, wall velocity ≈ {u:.4e} m/s"),
                    (Some(_), _, _) => "0: τ/P below μs, the cell creeps or stops".to_string(),
                    _ => "none: τ/P at or above μ2, no steady flow".to_string(),
                }
            );
            println!("                       ({})", e.basis);
        }
        None => println!(
            "  I = γ̇ d/√(P/ρs)      {}",
            opt(
                p.inertial_number,
                |i| format!("{i:.4e}"),
                "set by the measured P"
            )
        ),
    }
    println!(
        "  κ = kn/(P d)         {}",
        opt(
            p.stiffness_number,
            |k| format!("{k:.4e}"),
            "set by the measured P"
        )
    );
    if let Some(bo) = p.bond_number {
        println!("  Bo = F_c/(P d²)      {bo:.4e}");
    }
    println!("  Δt/t_c               {}", p.timestep_fraction);
    println!(
        "  collision time t_c   {:.4e} s (Δt = {:.4e} s)",
        p.collision_time, p.timestep
    );
    println!(
        "  strain               {} (averaging from {}), ~{} strain per block (guess), ~{:.0} blocks",
        p.strain, p.steady_strain, p.block_strain, p.expected_blocks
    );
    if p.shear_steps.is_finite() {
        println!(
            "  shear steps          {:.3e} (plus preparation)",
            p.shear_steps
        );
        println!(
            "  estimated wall time  {:.3e} s at a nominal {:.1e} particle-steps/s",
            p.estimated_wall_s, p.nominal_particle_steps_per_s
        );
    } else {
        println!("  shear steps          unknown (no steady shear rate expected)");
    }
    if let Some(rows) = &p.pairs {
        let unit = if p.model == "linear" {
            "kn N/m"
        } else {
            "E* Pa"
        };
        println!("pair table:");
        println!(
            "  {:<24} {:>9} {:>9} {:>11} {:>9}",
            "species", "friction", "rolling", unit, "cohesion"
        );
        for r in rows {
            println!(
                "  {:<24} {:>9.4} {:>9.4} {:>11.4e} {:>9}",
                format!("{}–{}", r.species[0], r.species[1]),
                r.friction,
                r.rolling_friction,
                r.stiffness,
                if r.cohesive { "yes" } else { "no" }
            );
        }
    }
    println!("physics:");
    for l in &p.physics {
        println!("  - {l}");
    }
    if !p.warnings.is_empty() {
        println!("warnings:");
        for w in &p.warnings {
            println!("  - {w}");
        }
    }
    Ok(())
}
