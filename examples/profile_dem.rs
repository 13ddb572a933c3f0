//! A fixed dense-shear workload for profilers (perf, callgrind): prepares N spheres
//! (linear springs, κ = 1e4, μp = 0.5, I = 0.05 unless given) and shears them for a number
//! of steps on one thread unless given, printing the stage times (wall time, so on several
//! threads they show which stage scales). The packing is cached between runs.
//!
//! `cargo run --release --example profile_dem -- N STEPS [THREADS [I]]`

use rheocal::sim::presets;
use rheocal::sim::*;
use std::time::Instant;

/// Argument `k` (0-based) parsed as a T, or `default` when absent; a one-line error naming
/// the argument when it does not parse.
fn arg<T: std::str::FromStr>(
    args: &[String],
    k: usize,
    name: &str,
    default: T,
) -> Result<T, String> {
    match args.get(k) {
        None => Ok(default),
        Some(a) => a
            .parse()
            .map_err(|_| format!("{name} = {a:?}: not a number")),
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = arg(&args, 0, "N", 2000)?;
    let steps: f64 = arg(&args, 1, "STEPS", 5000.0)?;
    let threads: usize = arg(&args, 2, "THREADS", 1)?;
    let inertial: f64 = arg(&args, 3, "I", 0.05)?;
    if !(steps >= 1.0) {
        return Err(format!("STEPS = {steps}: must be at least 1"));
    }
    if !(inertial > 0.0) {
        return Err(format!("I = {inertial}: must be positive"));
    }
    let e = |e: SimError| e.to_string();
    let params = presets::dense_shear(n, presets::linear_springs(1e4, 1000.0), 1000.0, inertial, 1);
    let mut sim = Simulation::new(&params).map_err(e)?;
    let t = Instant::now();
    // The prepared packing is cached in the temp directory so that repeated profiles of the
    // shear phase skip preparation.
    let cache = std::env::temp_dir().join(format!("rheocal-profile-{n}-I{inertial}.json"));
    if cache.exists() {
        sim.load_packing(&cache).map_err(e)?;
    } else {
        sim.prepare().map_err(e)?;
        sim.save_packing(&cache).map_err(e)?;
    }
    let prep = t.elapsed().as_secs_f64();
    sim.set_threads(threads).map_err(e)?;
    let before = sim.stage_times();
    let strain = steps * sim.timestep() * params.control.shear_rate;
    let t = Instant::now();
    sim.run_shear(strain, strain, &mut |_| {}).map_err(e)?;
    let wall = t.elapsed().as_secs_f64();
    let after = sim.stage_times();
    println!(
        "N {n}: prep {prep:.2} s; shear {steps} steps {wall:.2} s = {:.3e} particle-steps/s",
        n as f64 * steps / wall
    );
    println!(
        "stages: integrate {:.2} s, cell {:.2} s, neighbours {:.2} s, forces {:.2} s; list builds {}",
        after.integrate - before.integrate,
        after.cell - before.cell,
        after.neighbours - before.neighbours,
        after.forces - before.forces,
        sim.list_builds()
    );
    let s = sim.sample_now().map_err(e)?;
    println!(
        "coordination Z {:.2}, solid fraction {:.4} (threads {threads}, I {inertial})",
        s.coordination, s.solid_fraction
    );
    Ok(())
}

fn main() {
    if let Err(msg) = run() {
        eprintln!("profile_dem: {msg}");
        std::process::exit(2);
    }
}
