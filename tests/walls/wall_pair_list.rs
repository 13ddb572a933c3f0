//! The Verlet skin check of the wall cell measures displacements beyond the walls' linear
//! profile (`integrate::wall_affine_rate`), so the rigidly moving top wall no longer forces a
//! rebuild every skin/(2 U Δt) steps (the 2000-grain bench cell: 174 builds per 1.5 of strain
//! instead of 246): no touching pair may then be missing from the list, step after step.

use crate::common;
use rheocal::sim::Simulation;
use std::collections::HashSet;
use std::path::Path;

const WALL_SPEED: f64 = 0.5;

fn sheared() -> Simulation {
    let scene = common::grains(150)
        + &format!(
            "[cell]\nkind = \"wall-shear\"\ngap = 6.0\nsize_xz = [6.0, 6.0]\n\n\
             [control]\nwall_velocity = {WALL_SPEED}\npressure = 1000.0\n\n\
             [run]\nstrain = 1.0\nsample_strain = 0.02\nseed = 3\nthreads = 1\n"
        );
    let s = rheocal::scene::parse(&scene, "walls.toml", Path::new("."))
        .unwrap_or_else(|e| panic!("{e}"));
    let mut sim = Simulation::new(s.params()).unwrap();
    sim.prepare().unwrap();
    // Into steady shear first: the check below runs the cell as it is in a measurement.
    sim.run_shear(1.0, 0.02, &mut |_| {}).unwrap();
    sim
}

/// Every touching pair (not both on a wall) by brute force over the minimum images.
fn touching_pairs(sim: &Simulation) -> Vec<(u32, u32)> {
    let w = sim.world();
    let mut out = Vec::new();
    for i in 0..w.len() {
        for j in i + 1..w.len() {
            if !w.is_grain(i) && !w.is_grain(j) {
                continue;
            }
            let d = w
                .cell
                .min_image(rheocal::sim::vec3::sub(w.pos[i], w.pos[j]));
            if rheocal::sim::vec3::norm2(d) < (w.radius[i] + w.radius[j]).powi(2) {
                out.push((w.id[i], w.id[j]));
            }
        }
    }
    out
}

#[test]
fn a_sheared_wall_cell_keeps_every_touching_pair_listed() {
    let mut sim = sheared();
    // Hold the top wall at the imposed speed (the drive's pressure feedback off), so that the
    // wall alone moves U Δt per step.
    sim.world_mut().walls.as_mut().unwrap().top_velocity = [WALL_SPEED, 0.0, 0.0];
    let steps = 3000u64;
    let builds0 = sim.list_builds();
    let mut checked = 0usize;
    for _ in 0..steps {
        sim.run_steps(1).unwrap();
        let w = sim.world();
        let list = sim.pair_list();
        let listed: HashSet<(u32, u32)> = (0..list.len())
            .map(|p| {
                let (a, b) = (w.id[list.i[p] as usize], w.id[list.j[p] as usize]);
                (a.min(b), a.max(b))
            })
            .collect();
        for (a, b) in touching_pairs(&sim) {
            assert!(
                listed.contains(&(a.min(b), a.max(b))),
                "touching pair ({a}, {b}) not listed at step {}",
                w.steps
            );
            checked += 1;
        }
    }
    assert!(checked > 100 * steps as usize, "{checked} contacts checked");
    assert!(
        sim.list_builds() > builds0 + 5,
        "the list was rebuilt along the way"
    );
}
