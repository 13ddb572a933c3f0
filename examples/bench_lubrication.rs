//! The cost of a lubricated step relative to a dry one at the same N (issue 6): the example
//! suspension scene (examples/scenes/shear_suspension.toml, lubrication cut-off 0.5 a) and
//! the same scene without `[lubrication]`, sheared from the same prepared packing at the
//! same Δt (the lubricated one's). On 1 and then 2 threads the two run in alternating slices
//! of STEPS_PER_MEASURE/ROUNDS steps (dry, wet, dry, wet, …), so that a change in the shared
//! machine's speed meets both; each pair of slices gives a ratio, and the rows print the
//! medians of the slices' particle-steps/s and of their ratios, then the pairs per particle
//! of each list.
//!
//! `cargo run --release --example bench_lubrication [-- N [STEPS_PER_MEASURE [ROUNDS]]]`
//! (defaults 2000, 1000, 10)

use rheocal::sim::{SimParams, Simulation};
use std::path::Path;
use std::time::Instant;

fn scene(count: usize) -> SimParams {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes/shear_suspension.toml");
    let mut p = rheocal::scene::load(&path).unwrap().params().clone();
    p.particles.count = count;
    p.run.threads = 1;
    p
}

fn main() {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<u64>().ok());
    let n = args.next().flatten().unwrap_or(2000) as usize;
    let steps = args.next().flatten().unwrap_or(1000);
    let rounds = args.next().flatten().unwrap_or(10);
    let wet_params = scene(n);
    let mut dry_params = wet_params.clone();
    dry_params.suspension = None;

    let packing = std::env::temp_dir().join(format!("rheocal-bench-lub-{n}.json"));
    let t = Instant::now();
    let mut prep = Simulation::new(&dry_params).unwrap();
    prep.prepare().unwrap();
    prep.save_packing(&packing).unwrap();
    eprintln!("N = {n}: prepared in {:.1} s", t.elapsed().as_secs_f64());

    let mut wet = Simulation::new(&wet_params).unwrap();
    wet.load_packing(&packing).unwrap();
    let mut dry = Simulation::new(&dry_params).unwrap();
    dry.load_packing(&packing).unwrap();
    dry.set_timestep(wet.timestep()).unwrap();
    // Reach a sheared state first (not timed).
    for sim in [&mut dry, &mut wet] {
        sim.run_shear(0.05, 0.05, &mut |_| {}).unwrap();
    }
    println!(
        "{:>6} {:>8} {:>12} {:>16} {:>16} {:>8}",
        "N", "threads", "case", "particle-steps/s", "pairs/particle", "wet/dry"
    );
    let rounds = rounds.max(1);
    let slice = (steps / rounds).max(1);
    for threads in [1usize, 2, 1, 2] {
        dry.set_threads(threads).unwrap();
        wet.set_threads(threads).unwrap();
        let (mut r_dry, mut r_wet, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..rounds {
            let (d, w) = (
                dry.shear_speed(slice).unwrap(),
                wet.shear_speed(slice).unwrap(),
            );
            r_dry.push(d);
            r_wet.push(w);
            ratio.push(w / d);
        }
        let (r_dry, r_wet, ratio) = (median(r_dry), median(r_wet), median(ratio));
        let pairs = |s: &Simulation| s.pair_list().len() as f64 / n as f64;
        let lub_pairs = wet.lubrication_pair_count() as f64 / n as f64;
        println!(
            "{n:>6} {threads:>8} {:>12} {r_dry:>16.3e} {:>16.2} {:>8}",
            "dry",
            pairs(&dry),
            ""
        );
        println!(
            "{n:>6} {threads:>8} {:>12} {r_wet:>16.3e} {:>16.2} {ratio:>8.3}",
            "lubricated", lub_pairs,
        );
    }
}

/// The median of `v` (the mean of the middle two for an even count).
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}
