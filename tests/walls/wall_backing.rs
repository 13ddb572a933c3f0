//! The fine backing layer of the wall-shear cell (`cell.backing_diameter`): lubricant grains of
//! size ratio 0.05 pass the 2d wall lattice (hole 0.31 d) but not the backing behind it. Under
//! strong gravity (5 g) towards the bottom wall the fine grains settle into the wall's crevices
//! and none crosses the backing; the top wall's backing is its mirror image.

use crate::common;
use common::large_and_lubricant;
use rheocal::sim::world::{BOTTOM_WALL, GRAIN};
use rheocal::sim::Simulation;
use std::path::Path;

const D: f64 = 1.0e-3;
/// Backing diameter: 0.25 d, triangular holes of ≈ 0.039 d < 0.0475 d (smallest fine grain).
const BACKING: f64 = 0.25e-3;

fn scene(backing: Option<f64>) -> String {
    let backing = backing.map_or(String::new(), |b| format!("backing_diameter = {b:e}\n"));
    let grains = large_and_lubricant(410, "friction = 0.05");
    format!(
        r#"{grains}
[mixture]
number_ratio = 40.0
size_ratio = 0.05

[contact]
model = "hertz-mindlin"
youngs_modulus = 5.0e6
poisson_ratio = 0.24
restitution = 0.5
friction = 0.5

[cell]
kind = "wall-shear"
gap = 3.0
size_xz = [6.0, 6.0]
{backing}
[control]
wall_velocity = 0.01

[gravity]
vector = [0.0, -50.0, 0.0]

[run]
strain = 1.0
timestep_fraction = 0.1
seed = 3
threads = 1
"#
    )
}

#[test]
fn fine_grains_settle_into_the_wall_crevices_and_do_not_cross_the_backing() {
    let s = rheocal::scene::parse(&scene(Some(BACKING)), "backing.toml", Path::new("."))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut sim = Simulation::new(s.params()).unwrap();
    let w = sim.world();
    let bottom_y = w.walls.unwrap().bottom_y;
    // The backing plane: the bottom wall's small particles.
    let backing_y = (0..w.len())
        .filter(|&i| w.kind[i] == BOTTOM_WALL && w.radius[i] < 0.2 * D)
        .map(|i| w.pos[i][1])
        .fold(f64::NAN, f64::max);
    assert!(backing_y.is_finite(), "no backing particles");
    // Fall time over the gap at 50 m/s² ≈ 16 ms; run 30 ms.
    let steps = (0.03 / sim.timestep()).ceil() as u64;
    sim.run_steps(steps).unwrap();
    let w = sim.world();
    let fine: Vec<usize> = (0..w.len())
        .filter(|&i| w.kind[i] == GRAIN && w.radius[i] < 0.1 * D)
        .collect();
    assert_eq!(fine.len(), 400);
    // A grain crossing the backing passes its centre plane; one resting in a dimple of the
    // backing lattice (on three backing particles) has its centre
    // √((R_b + r)² − s²/3) ≈ 0.04 d above it.
    let lowest = fine
        .iter()
        .map(|&i| w.pos[i][1] - backing_y)
        .fold(f64::INFINITY, f64::min);
    assert!(
        lowest > 0.0,
        "a fine grain crossed the backing: its centre {lowest:e} m from the backing plane"
    );
    // And they did reach into the wall lattice (below the wall particles' tops, 2d walls).
    let in_crevices = fine.iter().filter(|&&i| w.pos[i][1] < bottom_y + D).count();
    assert!(
        in_crevices > 50,
        "only {in_crevices} fine grains entered the wall lattice"
    );
    eprintln!("steps {steps}, lowest centre {lowest:e} m above the backing plane, {in_crevices} in the crevices");
}

#[test]
fn without_a_backing_a_lattice_with_holes_is_refused() {
    let e = rheocal::scene::parse(&scene(None), "nobacking.toml", Path::new("."))
        .err()
        .expect("a lattice the fine grains fall through is refused");
    let msg = e.to_string();
    assert!(msg.contains("cell.backing_diameter"), "{msg}");
    assert_eq!(msg.lines().count(), 1, "{msg}");
}
