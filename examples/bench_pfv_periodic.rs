//! The cost of a PFV-coupled step in the periodic shear cell (issue 19) relative to the same
//! suspension with lubrication only: `examples/scenes/shear_suspension_pfv.toml` with N grains
//! (one thread), prepared once per simulation (the same deterministic packing), both sheared at
//! the scene's rate and at the PFV run's Δt (its fluid-damping bound), timed in adjacent pairs
//! (lubrication then PFV, PFV then lubrication, …) so that a shared machine's drifting load
//! cancels within each pair. Prints the particle-steps/s of each, the median and quartiles of
//! the per-pair PFV/lubrication step-time ratios, the meshes built in the timed steps (at the
//! scene's remeshing thresholds: what a run of it pays), the Δt of each scene as written (the
//! PFV scene's is its damping bound, the lubrication scene's its own) and so the cost per unit
//! strain.
//!
//! `cargo run --release --example bench_pfv_periodic [-- N [STEPS_PER_MEASURE [ROUNDS]]]`
//! (defaults 300, 500, 5).

use rheocal::scene::parse;
use rheocal::sim::fluid::pfv::periodic_coupling::PeriodicPfvCoupling;
use rheocal::sim::Simulation;
use std::path::Path;
use std::time::Instant;

fn scene(count: u64, wet: bool) -> String {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes/shear_suspension_pfv.toml");
    let s = std::fs::read_to_string(path)
        .unwrap()
        .replace("count = 300", &format!("count = {count}"))
        .replace("seed = 1", "seed = 1\nthreads = 1");
    if wet {
        s
    } else {
        s.split("\n[pfv]").next().unwrap().to_string() + "\n"
    }
}

fn main() {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<u64>().ok());
    let n = args.next().flatten().unwrap_or(300);
    let steps = args.next().flatten().unwrap_or(500);
    let rounds = args.next().flatten().unwrap_or(5).max(1) as usize;
    let make = |wet: bool| {
        let s = parse(&scene(n, wet), "bench.toml", Path::new(".")).unwrap();
        let mut sim = Simulation::new(s.params()).unwrap();
        sim.prepare().unwrap();
        sim.world_mut().shear_rate = s.params().control.shear_rate;
        sim
    };
    let mut dry = make(false);
    let mut wet = make(true);
    let (dt_dry, dt_wet) = (dry.timestep(), wet.timestep());
    dry.set_timestep(dt_wet).unwrap();
    let timed = |sim: &mut Simulation| {
        let t = Instant::now();
        sim.run_steps(steps).unwrap();
        t.elapsed().as_secs_f64()
    };
    timed(&mut dry);
    timed(&mut wet);
    let meshes = |sim: &Simulation| {
        sim.coupling("pfv")
            .and_then(|c| c.as_any())
            .and_then(|a| a.downcast_ref::<PeriodicPfvCoupling>())
            .map_or(0, |c| c.meshes)
    };
    let meshes_before = meshes(&wet);
    let (mut t_dry, mut t_wet) = (0.0, 0.0);
    let mut ratios = Vec::with_capacity(rounds);
    for round in 0..rounds {
        let (d, w) = if round % 2 == 0 {
            let d = timed(&mut dry);
            (d, timed(&mut wet))
        } else {
            let w = timed(&mut wet);
            (timed(&mut dry), w)
        };
        t_dry += d;
        t_wet += w;
        ratios.push(w / d);
    }
    ratios.sort_by(f64::total_cmp);
    let q = |f: f64| ratios[((ratios.len() - 1) as f64 * f).round() as usize];
    let total = (rounds as u64 * steps) as f64 * n as f64;
    println!(
        "N = {n}: lubrication {:.3e} particle-steps/s, lubrication + pfv {:.3e} particle-steps/s; \
         pfv/lubrication step time: median {:.2} (quartiles {:.2}–{:.2}) over {rounds} pairs of \
         {steps} steps; meshes in the timed steps {}; Δt as written: lubrication {dt_dry:.3e} s, \
         pfv {dt_wet:.3e} s, so per unit strain {:.1}×",
        total / t_dry,
        total / t_wet,
        q(0.5),
        q(0.25),
        q(0.75),
        meshes(&wet) - meshes_before,
        q(0.5) * dt_dry / dt_wet
    );
}
