//! The film pass alone (issue 22): the lubrication films of the example suspension scene
//! (examples/scenes/shear_suspension.toml) evaluated again and again on one frozen sheared
//! state, so that a change to the kernel is timed without the run's feedback (a variant that
//! changes the forces changes the packing, and with it the cost of every later step) and
//! without the contact pass or the integrator. Prints the time per pass, per film inside the
//! cut-off, the films listed and inside, the rows per chunk and the reactions deferred. The
//! state is re-sorted into cell order before it is frozen, as a run keeps it.
//!
//! `cargo run --release --example bench_film_pass [-- N [PASSES [ROUNDS [THREADS]]]]`
//! (defaults 2000, 50, 9, 1): the median of ROUNDS timings of PASSES passes each.

use rheocal::sim::fluid::lubrication::{lubricated_normal, LubricationStage};
use rheocal::sim::Simulation;
use std::path::Path;
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<usize>().ok());
    let mut next = |default: usize| args.next().flatten().unwrap_or(default);
    let (n, passes, rounds, threads) = (next(2000), next(50), next(9), next(1));
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes/shear_suspension.toml");
    let mut p = rheocal::scene::load(&path).unwrap().params().clone();
    p.particles.count = n;
    p.run.threads = 1;
    let mut dry = p.clone();
    dry.suspension = None;
    // The packing of `bench_lubrication`, prepared dry and sheared wet to strain 0.05.
    let packing = std::env::temp_dir().join(format!("rheocal-bench-lub-{n}.json"));
    if !packing.exists() {
        let mut prep = Simulation::new(&dry).unwrap();
        prep.prepare().unwrap();
        prep.save_packing(&packing).unwrap();
    }
    let mut sim = Simulation::new(&p).unwrap();
    sim.load_packing(&packing).unwrap();
    sim.run_shear(0.05, 0.05, &mut |_| {}).unwrap();
    // In cell order, as a run keeps it (a re-sort every 20 list builds): the state loaded from
    // the packing is not, and at N = 16000 its film pass took 1.5–2.5× as long per film.
    sim.resort_now().unwrap();
    let (dt, margin, w) = (sim.timestep(), sim.pair_list().skin, sim.world().clone());
    let suspension = p.suspension.as_ref().expect("the scene is a suspension");
    let lubrication = suspension.lubrication.expect("the scene has lubrication");
    let law = lubricated_normal(&p, lubrication).unwrap();
    let r_max = w.radius.iter().cloned().fold(0.0, f64::max);
    let density = p.particles.density;
    let mut stage = LubricationStage::new(law, suspension.normal_scheme, r_max, margin, density);
    stage.build(&w);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let mut times: Vec<f64> = pool.install(|| {
        // The Maxwell forces settle on the frozen state within a few passes.
        for _ in 0..20 {
            stage.forces(&w, dt);
        }
        (0..rounds)
            .map(|_| {
                let t = Instant::now();
                for _ in 0..passes {
                    stage.forces(&w, dt);
                }
                t.elapsed().as_secs_f64() / passes as f64
            })
            .collect()
    });
    times.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let t = times[times.len() / 2];
    let inside = stage.totals.pairs;
    let (rows, deferred) = stage.chunking();
    println!(
        "N {n} threads {threads}: film pass {:.1} us ({:.2} ns per film inside; {} listed, {inside:.0} inside; {} rows per chunk, {deferred} reactions deferred)",
        t * 1e6,
        t * 1e9 / inside,
        stage.list.len(),
        rows.unwrap_or(0)
    );
}
