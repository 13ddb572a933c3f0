//! Speed benchmark of the DEM engine: particle-steps per second of dense frictional
//! Lees–Edwards shear at imposed pressure (μp = 0.5, e = 0.5, polydispersity 0.1,
//! I = 0.05, linear κ = kn/(P d) = 1e4 or Hertz–Mindlin E = 50 MPa at P = 1 kPa), for
//! N = 2000 and 16000, 1 and 2 threads, measured side by side on the same sheared state.
//!
//! `cargo run --release --example bench_dem [-- STEPS_PER_MEASURE]`
//! Each configuration is measured twice (1, 2, 1, 2 threads) to show the run-to-run noise
//! of a shared machine.

use rheocal::sim::presets;
use rheocal::sim::*;
use std::time::Instant;

fn params(count: usize, hertz: bool) -> SimParams {
    let model = if hertz {
        presets::hertz_mindlin()
    } else {
        presets::linear_springs(1e4, 1000.0)
    };
    presets::dense_shear(count, model, 1000.0, 0.05, 1)
}

fn main() {
    let steps: u64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(2000);
    println!(
        "{:>6} {:>14} {:>8} {:>16} {:>10} {:>12}",
        "N", "model", "threads", "particle-steps/s", "Z", "pairs/part"
    );
    for &n in &[2000usize, 16000] {
        // The prepared packing is cached in the temp directory (shared with `profile_dem`,
        // same parameters), so repeated benchmarks skip the preparation.
        let packing = std::env::temp_dir().join(format!("rheocal-profile-{n}.json"));
        if !packing.exists() {
            let t = Instant::now();
            let mut prep = Simulation::new(&params(n, false)).unwrap();
            let report = prep.prepare().unwrap();
            prep.save_packing(&packing).unwrap();
            eprintln!(
                "N = {n}: prepared in {:.1} s ({} steps, φ = {:.4})",
                t.elapsed().as_secs_f64(),
                report.steps,
                report.solid_fraction
            );
        }
        for hertz in [false, true] {
            let mut sim = Simulation::new(&params(n, hertz)).unwrap();
            sim.load_packing(&packing).unwrap();
            // Reach a sheared state first (not timed).
            sim.run_shear(0.1, 0.1, &mut |_| {}).unwrap();
            for threads in [1usize, 2, 1, 2] {
                sim.set_threads(threads).unwrap();
                let rate = sim.shear_speed(steps).unwrap();
                let z = sim.sample_now().unwrap().coordination;
                let pairs = sim.pair_list().len() as f64 / n as f64;
                let name = if hertz { "hertz-mindlin" } else { "linear" };
                println!("{n:>6} {name:>14} {threads:>8} {rate:>16.3e} {z:>10.2} {pairs:>12.2}");
            }
        }
    }
}
