//! The pair list over the hierarchical grids (`levels`) against brute force: a 20:1 mixture,
//! a re-sort, and wall particles of different sizes.

use super::grid::listed;
use super::levels::*;
use super::PairList;
use crate::sim::base::rng::Rng;
use crate::sim::state::cell::LeesEdwardsCell;
use crate::sim::state::world::{WallMotion, BOTTOM_WALL, TOP_WALL};
use crate::sim::state::world::{World, GRAIN};

/// A 20:1 mixture (large d = 1 ± 10 %, small d = 0.05 ± 5 %, 40 small per large) at
/// random positions in a sheared Lees–Edwards cell.
fn mixture(offset: f64, seed: u64) -> World {
    let mut rng = Rng::new(seed);
    let l = [4.0, 5.0, 4.5];
    let mut pos = Vec::new();
    let mut radius = Vec::new();
    for k in 0..40 * 41 {
        let r = if k % 41 == 0 {
            0.5 * (0.9 + 0.2 * rng.uniform())
        } else {
            0.025 * (0.95 + 0.1 * rng.uniform())
        };
        pos.push(std::array::from_fn(|a| l[a] * rng.uniform()));
        radius.push(r);
    }
    World::new(LeesEdwardsCell { l, offset }, pos, radius, 1.0)
}

/// The pairs of the list as (i, j), i < j, in list order.
fn pairs(list: &PairList) -> Vec<(u32, u32)> {
    list.i.iter().cloned().zip(list.j.iter().cloned()).collect()
}

/// Every pair within Ri + Rj + skin by brute force (minimum image), sorted, without the
/// pairs `skip` rejects.
fn brute(w: &World, skin: f64, skip: impl Fn(usize, usize) -> bool) -> Vec<(u32, u32)> {
    let mut out = Vec::new();
    for i in 0..w.len() {
        for j in i + 1..w.len() {
            if listed(w, i, j, skin) && !skip(i, j) {
                out.push((i as u32, j as u32));
            }
        }
    }
    out
}

#[test]
fn a_20_to_1_mixture_lists_exactly_the_brute_force_pairs() {
    for (offset, seed) in [(0.0, 1), (1.37, 2), (3.9, 3)] {
        let w = mixture(offset, seed);
        assert!(applies(&w));
        for skin in [0.0075, 0.15] {
            let mut list = PairList::new(skin, false);
            list.build(&w);
            assert!(list.levels.levels() >= 2);
            let want = brute(&w, skin, |_, _| false);
            assert!(want.len() > 400, "{}", want.len());
            assert_eq!(pairs(&list), want, "offset {offset}, skin {skin}");
        }
    }
}

#[test]
fn a_resort_keeps_the_pair_set() {
    let mut w = mixture(0.8, 4);
    let mut list = PairList::new(0.05, false);
    list.build(&w);
    let before: Vec<(u32, u32)> = pairs(&list)
        .iter()
        .map(|&(i, j)| {
            let (a, b) = (w.id[i as usize], w.id[j as usize]);
            (a.min(b), a.max(b))
        })
        .collect();
    list.resort(&mut w);
    list.build(&w);
    let mut after: Vec<(u32, u32)> = pairs(&list)
        .iter()
        .map(|&(i, j)| {
            let (a, b) = (w.id[i as usize], w.id[j as usize]);
            (a.min(b), a.max(b))
        })
        .collect();
    let mut before = before;
    before.sort_unstable();
    after.sort_unstable();
    assert_eq!(before, after);
    assert_eq!(pairs(&list), brute(&w, 0.05, |_, _| false));
}

#[test]
fn wall_particles_are_not_paired_with_wall_particles() {
    let mut w = mixture(0.0, 5);
    // Two overlapping sheets of wall particles (coarse and fine) at y = 0.6 and 4.4.
    for (k, y) in [(BOTTOM_WALL, 0.6), (TOP_WALL, 4.4)] {
        for a in 0..8 {
            for b in 0..8 {
                for (r, dy) in [(0.5, 0.0), (0.1, -0.3)] {
                    w.pos.push([0.5 * a as f64, y + dy, 0.5625 * b as f64]);
                    w.radius.push(r);
                }
            }
        }
        let n = w.pos.len();
        w.kind.resize(n, k);
    }
    let n = w.pos.len();
    let grains = 40 * 41;
    w.kind[..grains].fill(GRAIN);
    w.vel.resize(n, [0.0; 3]);
    // Glued wall particles: infinite mass (the list stores each pair's effective mass).
    w.inv_mass.resize(n, 0.0);
    w.id = (0..n as u32).collect();
    w.walls = Some(WallMotion::default());
    let mut list = PairList::new(0.15, false);
    list.build(&w);
    let (kind, radius) = (w.kind.clone(), w.radius.clone());
    let want = brute(&w, 0.15, |i, j| kind[i] != GRAIN && kind[j] != GRAIN);
    assert!(want
        .iter()
        .any(|&(i, j)| kind[i as usize] != GRAIN || kind[j as usize] != GRAIN));
    // Same-size wall neighbours touch (spacing 0.5 < 2 × 0.5 + skin) and are still not listed.
    assert!(brute(&w, 0.15, |_, _| false)
        .iter()
        .any(|&(i, j)| kind[i as usize] != GRAIN
            && kind[j as usize] != GRAIN
            && radius[i as usize] == radius[j as usize]));
    let got = pairs(&list);
    let missing: Vec<_> = want.iter().filter(|p| !got.contains(p)).collect();
    let extra: Vec<_> = got.iter().filter(|p| !want.contains(p)).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "missing {missing:?}, extra {extra:?}"
    );
    assert_eq!(got, want);
}

#[test]
fn walls_of_one_particle_size_take_the_plain_cells_with_the_same_pairs() {
    // Grains of d = 1 ± 10 % between two square sheets of wall particles of d = 1 (spacing
    // 1: the lattice neighbours touch), in a cell tall enough for the linked cells.
    let mut rng = Rng::new(6);
    let l = [8.0, 12.0, 8.0];
    let (mut pos, mut radius) = (Vec::new(), Vec::new());
    for _ in 0..300 {
        pos.push([
            l[0] * rng.uniform(),
            1.0 + 7.0 * rng.uniform(),
            l[2] * rng.uniform(),
        ]);
        radius.push(0.5 * (0.9 + 0.2 * rng.uniform()));
    }
    let mut w = World::new(LeesEdwardsCell { l, offset: 0.0 }, pos, radius, 1.0);
    let grains = w.len();
    for (k, y) in [(BOTTOM_WALL, 0.5), (TOP_WALL, 8.5)] {
        for a in 0..8 {
            for b in 0..8 {
                w.pos.push([a as f64 + 0.5, y, b as f64 + 0.5]);
                w.radius.push(0.5);
            }
        }
        let n = w.pos.len();
        w.kind.resize(n, k);
    }
    let n = w.pos.len();
    w.kind[..grains].fill(GRAIN);
    w.vel.resize(n, [0.0; 3]);
    w.inv_mass.resize(n, 0.0);
    w.id = (0..n as u32).collect();
    w.walls = Some(WallMotion::default());
    assert!(
        !applies(&w),
        "one wall particle size, radii within 2: plain cells"
    );
    let mut plain = PairList::new(0.1, false);
    plain.build(&w);
    assert_eq!(plain.levels.levels(), 0, "the level grids were not built");
    // The level grids list the very same pairs in the same order.
    let mut levels = PairList::new(0.1, false);
    levels.build_levels(&w);
    let from_levels: Vec<(u32, u32)> = levels.i.iter().cloned().zip(levels.j.clone()).collect();
    assert_eq!(pairs(&plain), from_levels);
    let walls = |i: usize, j: usize| w.kind[i] != GRAIN && w.kind[j] != GRAIN;
    assert_eq!(pairs(&plain), brute(&w, 0.1, walls));
    // The touching lattice neighbours of a wall are left out.
    assert!(brute(&w, 0.1, |_, _| false)
        .iter()
        .any(|&(i, j)| walls(i as usize, j as usize)));
}
