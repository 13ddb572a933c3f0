//! The cost of a PFV-coupled step (issue 19) relative to a dry step: the thin wall-cell layer
//! of `tests/fluid/pfv_consolidation.rs` (`THIN`, which the explicit-limit test runs on; the
//! consolidation test itself now uses a thicker, softer one; d = 1 mm, kn/(P d) = 1e4, 6 d × 6 d
//! walls, η = 0.1 Pa·s, Δσ = 200 Pa on P0 = 1 kPa, Δt half the contact one) prepared dry once per simulation (the same deterministic packing), then both held
//! under the load step P0 + Δσ at the same Δt — the saturated one consolidating through its
//! pore network — and timed in adjacent pairs (dry then wet, wet then dry, …) so that a shared
//! machine's drifting load cancels within each pair. Prints particle-steps/s of each, the
//! median of the per-pair wet/dry ratios with their quartiles, the meshes built (the test's
//! volumetric strain stays far below the remeshing threshold: no remesh in the timed steps,
//! which is the interval the consolidation test needs), and the time of one mesh (the
//! triangulation, the network and the factorisation) measured by a restore, which rebuilds it.
//!
//! `cargo run --release --example bench_pfv_wall [-- N [STEPS_PER_MEASURE [ROUNDS]]]`
//! (defaults 300, 200, 10; one thread).

use rheocal::scene::parse;
use rheocal::sim::fluid::pfv::coupling::PfvCoupling;
use rheocal::sim::step::coupling::Coupling;
use rheocal::sim::Simulation;
use std::path::Path;
use std::time::Instant;

const P0: f64 = 1000.0;
const STEP: f64 = 200.0;

fn scene(count: u64, wet: bool) -> String {
    let fluid = if wet {
        "[fluid]\nviscosity = 0.1\ndensity = 1000.0\n\n[pfv]\n"
    } else {
        ""
    };
    format!(
        "[particles]\ncount = {count}\ndiameter = 1.0e-3\npolydispersity = 0.1\ndensity = 2500.0\n\n\
         [contact]\nmodel = \"linear\"\nstiffness_ratio = 1.0e4\nrestitution = 0.5\nfriction = 0.5\n\n\
         [cell]\nkind = \"wall-shear\"\ngap = 8.0\nwall_particle_diameter = 2.0e-3\nsize_xz = [6.0, 6.0]\n\n\
         [control]\nwall_velocity = 0.1\npressure = {P0}\n\n[run]\nstrain = 1.0\nseed = 3\nthreads = 1\n\n{fluid}"
    )
}

fn main() {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<u64>().ok());
    let n = args.next().flatten().unwrap_or(300);
    let steps = args.next().flatten().unwrap_or(200);
    let rounds = args.next().flatten().unwrap_or(10).max(1) as usize;
    let make = |wet: bool| {
        let s = parse(&scene(n, wet), "bench.toml", Path::new(".")).unwrap();
        let mut sim = Simulation::new(s.params()).unwrap();
        sim.prepare().unwrap();
        sim
    };
    let t = Instant::now();
    let mut dry = make(false);
    let mut wet = make(true);
    // The test's Δt: half the contact one (the explicit fluid damping's bound).
    let dt = 0.5 * wet.timestep();
    wet.set_timestep(dt).unwrap();
    dry.set_timestep(dt).unwrap();
    eprintln!(
        "N = {n} grains + {} wall particles: both prepared in {:.1} s, couplings {:?} / {:?}",
        wet.particle_count() - n as usize,
        t.elapsed().as_secs_f64(),
        wet.coupling_names(),
        dry.coupling_names()
    );
    let timed = |sim: &mut Simulation| {
        let t = Instant::now();
        sim.load_top_wall(P0 + STEP, steps).unwrap();
        t.elapsed().as_secs_f64()
    };
    // One untimed round each (the wet one builds its mesh in it).
    timed(&mut dry);
    timed(&mut wet);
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
    let total = (rounds as u64 * steps) as f64 * wet.particle_count() as f64;
    let c = wet
        .coupling("pfv")
        .and_then(|c| c.as_any())
        .and_then(|a| a.downcast_ref::<PfvCoupling>())
        .unwrap();
    // One mesh: a restore rebuilds the saved mesh (triangulation, network, factorisation).
    let bytes = c.save(wet.world());
    let params = parse(&scene(n, true), "bench.toml", Path::new("."))
        .unwrap()
        .params()
        .clone();
    let mut fresh = PfvCoupling::new(params.suspension.unwrap().pfv.unwrap());
    let t = Instant::now();
    fresh.restore(&bytes, &[], &[]).unwrap();
    let mesh_s = t.elapsed().as_secs_f64();
    println!(
        "dry {:.3e} particle-steps/s, pfv {:.3e} particle-steps/s; pfv/dry step time: median {:.2} (quartiles {:.2}–{:.2}) over {rounds} pairs of {steps} steps; meshes built {} (none in the timed steps); one mesh {:.3} s = {:.0} dry steps; pores {}",
        total / t_dry,
        total / t_wet,
        q(0.5),
        q(0.25),
        q(0.75),
        c.meshes,
        mesh_s,
        mesh_s / (t_dry / (rounds as u64 * steps) as f64),
        c.pressures().len()
    );
}
