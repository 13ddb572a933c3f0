//! Cost of cohesion relative to the dry contact law, measured side by side in one run:
//! particle-steps per second of dense Hertz–Mindlin Lees–Edwards shear (N = 2000, P = 1 kPa,
//! I = 0.05) dry, with SJKR (k = 4e5 J/m³) and with full JKR (Γ = 0.85 J/m²) — both at a Bond
//! number F_c/(P d²) ≈ 1 — and dry with the mixture law (two species of frictions 0.5 and
//! 0.05 alternating by particle id: the pair-table lookup per contact), from the same prepared
//! packing, alternating the four twice.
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

/// Dry grains of two species differing in friction (0.5 and 0.05; the walls' species 2 keeps
/// the scene's): the `Mixture` law.
fn mixture_params() -> SimParams {
    let mut p = params(None);
    let material = |friction| SpeciesMaterial {
        model: p.contact.model.clone(),
        friction,
        rolling_friction: 0.0,
    };
    let species = |name: &str| SpeciesParams {
        name: name.into(),
        diameter: p.particles.diameter,
        polydispersity: p.particles.polydispersity,
        count: N / 2,
        density: None,
    };
    p.contact.species = Some(SpeciesContacts {
        materials: vec![material(0.5), material(0.05), material(0.5)],
        pairs: Vec::new(),
    });
    p.particles.species = vec![species("rough"), species("lubricant")];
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
    let mut scenes: Vec<(&str, SimParams)> =
        models.iter().map(|(name, c)| (*name, params(*c))).collect();
    scenes.push(("mixture", mixture_params()));
    let mut sims: Vec<Simulation> = scenes
        .iter()
        .map(|(_, p)| {
            let mut s = Simulation::new(p).unwrap();
            s.load_packing(&packing).unwrap();
            if p.contact.species.is_some() {
                // Species by particle id parity (the packing holds one species).
                let w = s.world_mut();
                for k in 0..w.len() {
                    w.species[k] = (w.id[k] % 2) as u8;
                }
            }
            // Reach a sheared state first (not timed).
            s.run_shear(0.05, 0.05, &mut |_| {}).unwrap();
            s
        })
        .collect();
    let mut rates = vec![Vec::new(); scenes.len()];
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
    for (k, (name, _)) in scenes.iter().enumerate() {
        let r = best(&rates[k]);
        println!("{name:>6} {r:>18.3e} {:>14.3}", dry / r);
    }
}
