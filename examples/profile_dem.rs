//! A fixed dense-shear workload for profilers (perf, callgrind): prepares N spheres
//! (linear springs, κ = 1e4, μp = 0.5, I = 0.05 unless given) and shears them for a number
//! of steps on one thread unless given, printing the stage times (wall time, so on several
//! threads they show which stage scales). The packing is cached between runs.
//!
//! `cargo run --release --example profile_dem -- N STEPS [THREADS [I]]`

use rheocal::sim::presets;
use rheocal::sim::*;
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(2000);
    let steps: f64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(5000.0);
    let threads: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
    let inertial: f64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(0.05);
    let params = presets::dense_shear(n, presets::linear_springs(1e4, 1000.0), 1000.0, inertial, 1);
    let mut sim = Simulation::new(&params).unwrap();
    let t = Instant::now();
    // The prepared packing is cached in the temp directory so that repeated profiles of the
    // shear phase skip preparation.
    let cache = std::env::temp_dir().join(format!("rheocal-profile-{n}-I{inertial}.json"));
    if cache.exists() {
        sim.load_packing(&cache).unwrap();
    } else {
        sim.prepare().unwrap();
        sim.save_packing(&cache).unwrap();
    }
    let prep = t.elapsed().as_secs_f64();
    sim.set_threads(threads).unwrap();
    let before = sim.stage_times();
    let strain = steps * sim.timestep() * params.control.shear_rate;
    let t = Instant::now();
    sim.run_shear(strain, strain, &mut |_| {}).unwrap();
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
    let s = sim.sample_now().unwrap();
    println!(
        "coordination Z {:.2}, solid fraction {:.4} (threads {threads}, I {inertial})",
        s.coordination, s.solid_fraction
    );
}
