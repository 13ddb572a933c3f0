//! The energy bound (`sim::blowup`) guards the wall-shear cell as it guards the periodic one:
//! grains given a speed far above the cell's velocity scale (the imposed wall speed and
//! √(P/ρs)), but below the one-step runaway check, stop the run on the very next step with
//! the energy message, naming the most energetic grain.

use rheocal::sim::blowup::ENERGY_BOUND_FACTOR;
use rheocal::sim::world::GRAIN;
use rheocal::sim::{SimError, Simulation};
use std::path::Path;

const WALL_SPEED: f64 = 0.1;
const PRESSURE: f64 = 100.0;
const DENSITY: f64 = 2500.0;

fn prepared() -> Simulation {
    let scene = format!(
        r#"
[particles]
count = 150
diameter = 1.0e-3
polydispersity = 0.1
density = {DENSITY}
[contact]
model = "linear"
stiffness_ratio = 1.0e4
restitution = 0.5
friction = 0.5
[cell]
kind = "wall-shear"
gap = 6.0
size_xz = [6.0, 6.0]
[control]
wall_velocity = {WALL_SPEED}
pressure = {PRESSURE}
[run]
strain = 1.0
sample_strain = 0.02
seed = 7
threads = 1
"#
    );
    let s = rheocal::scene::parse(&scene, "walls.toml", Path::new("."))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut sim = Simulation::new(s.params()).unwrap();
    sim.prepare().unwrap();
    sim
}

#[test]
fn a_wall_shear_run_that_gains_energy_stops_on_the_energy_bound_within_one_step() {
    let mut sim = prepared();
    let mut quiet = Vec::new();
    sim.run_shear(0.04, 0.02, &mut |s| quiet.push(s.clone()))
        .unwrap();
    // The wall cell's strain is measured, so the sample count of 0.04 at 0.02 is 2 or 3.
    assert!(
        (2..=3).contains(&quiet.len()) && quiet.iter().all(|s| s.strain > 0.0),
        "an undisturbed wall cell shears on: {} samples",
        quiet.len()
    );
    let dt = sim.timestep();
    let w = sim.world();
    // Every 10th grain along z at 0.4 radius per step: below the runaway check (half a radius).
    let kicked: Vec<usize> = (0..w.len())
        .filter(|&k| w.kind[k] == GRAIN)
        .step_by(10)
        .collect();
    let speed = |k: usize| 0.4 * w.radius[k] / dt;
    let energy = |k: usize| 0.5 * speed(k).powi(2) / w.inv_mass[k];
    let injected: f64 = kicked.iter().map(|&k| energy(k)).sum();
    let top = *kicked
        .iter()
        .max_by(|&&a, &&b| energy(a).total_cmp(&energy(b)))
        .unwrap();
    let top_id = w.id[top] as usize;
    let grain_mass = sim.wall_layout().unwrap().grain_mass;
    let bound = ENERGY_BOUND_FACTOR * 0.5 * grain_mass * (WALL_SPEED.powi(2) + PRESSURE / DENSITY);
    assert!(injected > 5.0 * bound, "the kick must exceed the bound");
    let step = sim.world().steps;
    let speeds: Vec<f64> = kicked.iter().map(|&k| speed(k)).collect();
    let w = sim.world_mut();
    for (&k, &v) in kicked.iter().zip(&speeds) {
        w.vel[k] = [0.0, 0.0, v];
    }
    match sim.run_shear(0.04, 0.02, &mut |_| {}) {
        Err(SimError::BlowUp {
            step: at,
            particle,
            what,
        }) => {
            assert_eq!(at, step + 1, "{what}");
            assert_eq!(particle, top_id);
            assert!(what.contains("kinetic energy") && what.contains("timestep_fraction"));
        }
        other => panic!("expected the energy bound to stop the run, got {other:?}"),
    }
}
