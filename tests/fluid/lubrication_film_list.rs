//! The film list misses no film (issue 22): a lubricated scene lists the pairs within the
//! cut-off plus a margin (the contact list's Verlet skin, `SKIN_FRACTION`) and rebuilds as
//! soon as 2 × the largest displacement + the affine motion over the list's reach exceeds
//! it. If that check were loose a pair could enter its cut-off unlisted and
//! lose its film; so at every step of a sheared suspension the kernel's count of pairs
//! inside the cut-off must equal a brute-force count over all pairs (h < cutoff·a, a the
//! mean radius of the pair: |l| < (R_i + R_j)(1 + cutoff/2), the same test and the same
//! minimum image, so the counts agree exactly).

use crate::common;
use rheocal::sim::simulation::SKIN_FRACTION;
use rheocal::sim::vec3::{norm2, sub};
use rheocal::sim::world::World;
use rheocal::sim::Simulation;

/// Pairs with h < cutoff·a, over all pairs.
fn films_by_brute_force(w: &World, cutoff: f64) -> usize {
    let factor = 1.0 + 0.5 * cutoff;
    let images = w.cell.images();
    let mut count = 0;
    for i in 0..w.len() {
        for j in i + 1..w.len() {
            let r2 = norm2(images.apply(sub(w.pos[i], w.pos[j])));
            let reach = (w.radius[i] + w.radius[j]) * factor;
            count += (r2 < reach * reach) as usize;
        }
    }
    count
}

#[test]
fn every_pair_inside_the_cut_off_is_listed_at_every_step_across_rebuilds() {
    let mut p = common::example_params("shear_suspension.toml");
    p.particles.count = 300;
    p.run.threads = 1;
    let cutoff = p.suspension.unwrap().lubrication.unwrap().cutoff;
    let mut sim = Simulation::new(&p).unwrap();
    sim.prepare().unwrap();
    sim.run_shear(0.02, 0.02, &mut |_| {}).unwrap();
    assert!(sim.lubricated());
    // The margin this test covers: the contact list's skin.
    assert_eq!(sim.pair_list().skin, SKIN_FRACTION * p.particles.diameter);
    let builds = sim.list_builds();
    for _ in 0..4000 {
        sim.run_steps(1).unwrap();
        let brute = films_by_brute_force(sim.world(), cutoff);
        assert!(
            brute > p.particles.count,
            "a dense suspension: {brute} films"
        );
        assert_eq!(
            sim.lubrication_pair_count(),
            brute,
            "step {}",
            sim.world().steps
        );
    }
    // The run crossed several builds, so the margin was used up and renewed.
    assert!(
        sim.list_builds() >= builds + 2,
        "{} builds",
        sim.list_builds() - builds
    );
}
