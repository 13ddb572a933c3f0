//! Speed benchmark of the DEM engine: particle-steps per second of dense frictional
//! Lees–Edwards shear at imposed pressure (μp = 0.5, e = 0.5, polydispersity 0.1,
//! I = 0.05, linear κ = kn/(P d) = 1e4 or Hertz–Mindlin E = 50 MPa at P = 1 kPa), for
//! N = 2000 and 16000, 1 and 2 threads, measured side by side on the same sheared state.
//!
//! `cargo run --release --example bench_dem [-- STEPS_PER_MEASURE]`
//! Each configuration is measured twice (1, 2, 1, 2 threads) to show the run-to-run noise
//! of a shared machine. Before and after, it times a cache line passed back and forth
//! between two threads: on a virtual machine that round trip can change several-fold from
//! minute to minute (where the host puts the two virtual cores), and the two-thread figures
//! move with it.

use rheocal::sim::presets;
use rheocal::sim::*;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// Mean time for a cache line to go from one thread to another and back, ns.
fn cross_core_round_trip_ns() -> f64 {
    const TRIPS: u64 = 100_000;
    let flag = AtomicU64::new(0);
    let wait_for = |v: u64| {
        while flag.load(Ordering::Acquire) != v {
            std::hint::spin_loop();
        }
    };
    std::thread::scope(|s| {
        s.spawn(|| {
            for k in 0..TRIPS {
                wait_for(2 * k + 1);
                flag.store(2 * k + 2, Ordering::Release);
            }
        });
        let t = Instant::now();
        for k in 0..TRIPS {
            flag.store(2 * k + 1, Ordering::Release);
            wait_for(2 * k + 2);
        }
        t.elapsed().as_secs_f64() * 1e9 / TRIPS as f64
    })
}

fn params(count: usize, hertz: bool) -> SimParams {
    let model = if hertz {
        presets::hertz_mindlin()
    } else {
        presets::linear_springs(1e4, 1000.0)
    };
    presets::dense_shear(count, model, 1000.0, 0.05, 1)
}

fn main() {
    let steps: u64 = match std::env::args().nth(1) {
        None => 2000,
        Some(a) => match a.parse() {
            Ok(s) if s > 0 => s,
            _ => {
                eprintln!("bench_dem: STEPS_PER_MEASURE = {a:?}: not a positive whole number");
                std::process::exit(2);
            }
        },
    };
    println!(
        "cross-core round trip {:.0} ns before the measurements",
        cross_core_round_trip_ns()
    );
    println!(
        "{:>6} {:>14} {:>8} {:>16} {:>10} {:>12}",
        "N", "model", "threads", "particle-steps/s", "Z", "pairs/part"
    );
    for &n in &[2000usize, 16000] {
        // The prepared packing is cached in the temp directory (shared with `profile_dem`,
        // same parameters), so repeated benchmarks skip the preparation.
        let packing = std::env::temp_dir().join(format!("rheocal-profile-{n}-I0.05.json"));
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
    println!(
        "cross-core round trip {:.0} ns after the measurements",
        cross_core_round_trip_ns()
    );
}
