//! Cost of cohesion relative to the dry contact law, measured side by side in one run:
//! particle-steps per second of dense Hertz–Mindlin Lees–Edwards shear (N = 2000, P = 1 kPa,
//! I = 0.05) dry, with SJKR (k = 4e5 J/m³) and with full JKR (Γ = 0.85 J/m²) — both at a Bond
//! number F_c/(P d²) ≈ 1 — from the same prepared packing, alternating the three twice.
//!
//! `cargo run --release --example bench_cohesion [-- STEPS_PER_MEASURE]`

use rheocal::sim::presets;
use rheocal::sim::*;

const N: usize = 2000;
const PRESSURE: f64 = 1000.0;

fn params(cohesion: Option<CohesionModel>) -> SimParams {
    let mut p = presets::dense_shear(N, presets::hertz_mindlin(), PRESSURE, 0.05, 1);
    p.contact.cohesion = cohesion.map(|model| CohesionParams { model, pairs: None });
    p.run.threads = 1;
    p
}

fn main() {
    let steps: u64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(2000);
    let packing = std::env::temp_dir().join(format!("rheocal-cohesion-bench-{N}.json"));
    if !packing.exists() {
        let mut prep = Simulation::new(&params(None)).unwrap();
        prep.prepare().unwrap();
        prep.save_packing(&packing).unwrap();
    }
    let models = [
        ("dry", None),
        (
            "sjkr",
            Some(CohesionModel::Sjkr {
                energy_density: 4e5,
            }),
        ),
        (
            "jkr",
            Some(CohesionModel::Jkr {
                work_of_adhesion: 0.85,
            }),
        ),
    ];
    let mut sims: Vec<Simulation> = models
        .iter()
        .map(|(_, c)| {
            let mut s = Simulation::new(&params(*c)).unwrap();
            s.load_packing(&packing).unwrap();
            // Reach a sheared state first (not timed).
            s.run_shear(0.05, 0.05, &mut |_| {}).unwrap();
            s
        })
        .collect();
    let mut rates = vec![Vec::new(); models.len()];
    for _round in 0..2 {
        for (k, sim) in sims.iter_mut().enumerate() {
            rates[k].push(sim.shear_speed(steps).unwrap());
        }
    }
    let best = |r: &[f64]| r.iter().cloned().fold(0.0, f64::max);
    let dry = best(&rates[0]);
    println!(
        "{:>6} {:>18} {:>14}",
        "model", "particle-steps/s", "cost vs dry"
    );
    for (k, (name, _)) in models.iter().enumerate() {
        let r = best(&rates[k]);
        println!("{name:>6} {r:>18.3e} {:>14.3}", dry / r);
    }
}
