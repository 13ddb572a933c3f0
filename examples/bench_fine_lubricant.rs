//! Cost of a wall-shear scene with a fine lubricant (seed 002 fig. 4.4: size ratio 0.05): the
//! time step, particle count, neighbour-list size and particle-steps per second of the grains
//! as inserted between the walls (low φ, settling, no preparation), for each scene given, and
//! the p-steps a run would need: N × (strain · gap / V_wall) / Δt for a guessed wall speed.
//!
//! `cargo run --release --example bench_fine_lubricant -- SCENE.toml [SCENE.toml ...] [--steps K] [--wall-speed V]`

use rheocal::sim::Simulation;
use std::path::Path;
use std::time::Instant;

/// The value after `flag`, or a one-line error naming the flag (exit 2).
fn value<T: std::str::FromStr>(arg: Option<String>, flag: &str, what: &str) -> T {
    match arg.as_deref().map(str::parse) {
        Some(Ok(v)) => v,
        _ => {
            eprintln!(
                "error: {flag} takes {what}, got {:?}",
                arg.unwrap_or_default()
            );
            std::process::exit(2);
        }
    }
}

fn main() {
    let mut files = Vec::new();
    let mut steps = 2000u64;
    let mut wall_speed = 0.03;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--steps" => steps = value(args.next(), "--steps", "a whole number of steps"),
            "--wall-speed" => wall_speed = value(args.next(), "--wall-speed", "a speed in m/s"),
            _ => files.push(a),
        }
    }
    for f in files {
        let scene = match rheocal::scene::load(Path::new(&f)) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{e}");
                std::process::exit(2);
            }
        };
        let p = scene.params();
        let mut sim = Simulation::new(p).unwrap_or_else(|e| {
            eprintln!("error: {f}: {e}");
            std::process::exit(1);
        });
        // Settle a little first (the first list build and the insertion transient).
        sim.run_steps(steps / 10).unwrap();
        let t = Instant::now();
        let builds0 = sim.list_builds();
        sim.run_steps(steps).unwrap();
        let wall = t.elapsed().as_secs_f64();
        let n = sim.particle_count();
        let rate = n as f64 * steps as f64 / wall;
        let gap = match &p.cell.kind {
            rheocal::sim::CellKind::WallShear(wp) => wp.gap,
            _ => f64::NAN,
        };
        let shear_steps = p.run.strain * gap / wall_speed / sim.timestep();
        println!(
            "{f}: N {n}, dt {:.4e} s, pairs {}, list builds {} in {steps} steps, {rate:.3e} p-steps/s; strain {} at V = {wall_speed} m/s: {shear_steps:.3e} steps = {:.3e} p-steps = {:.0} s at this rate",
            sim.timestep(),
            sim.pair_list().len(),
            sim.list_builds() - builds0,
            p.run.strain,
            shear_steps * n as f64,
            shear_steps * n as f64 / rate
        );
    }
}
