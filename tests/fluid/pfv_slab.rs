//! The pore network of a cell periodic in x and z with walls in y (`pfv::periodic_network::
//! build_slab`, the wall cell's mesh): the grains and their x, z images in a ghost layer,
//! closed by the bottom (no-flux) and top (drained) boundary spheres. On fixed random
//! packings: the pores' tetrahedra tile one period of the layer between the walls, the pores'
//! fluid fill it around the grains, four neighbours per pore listed back with the opposite
//! image, the top pores drained; translating every grain along x (and z) gives the same
//! network up to relabelling. Packings from `sim::state::box_packing::box_packing`: every
//! centre a radius from each face, so they do not overlap across the periodic faces and stay
//! a radius from the walls.

use rheocal::sim::fluid::pfv::network::PoreKind;
use rheocal::sim::fluid::pfv::periodic_network::{build_slab, PeriodicNetwork};
use rheocal::sim::fluid::pfv::slab_walls::SlabWalls;
use rheocal::sim::state::box_packing::box_packing;

use super::pfv_periodic::{check_tiling, same_up_to_relabelling};

const ETA: f64 = 1.0e-3;
/// Cell edges: 8 mm along x and z, a layer of 6 mm (grains of ≈ 1 mm).
const L: [f64; 3] = [0.008, 0.006, 0.008];

fn packing(seed: u64) -> (Vec<[f64; 3]>, Vec<f64>, SlabWalls) {
    let (x, r) = box_packing(400, 0.55, 0.2, [0.0; 3], L, seed);
    (x, r, SlabWalls { lo: 0.0, hi: L[1] })
}

/// The sum rules, the neighbours and the drained top of a slab network.
fn check(pn: &PeriodicNetwork, r: &[f64], walls: &SlabWalls) {
    let drained = pn
        .net
        .kind
        .iter()
        .filter(|k| **k == PoreKind::Outlet)
        .count();
    let n = r.len() as u32;
    let bottom = pn
        .net
        .vertices
        .iter()
        .filter(|t| t.contains(&(n + 2)))
        .count();
    let note = format!("{drained} drained, {bottom} on the bottom, ");
    check_tiling(pn, r, walls.layer_volume(L), &note);
    assert_eq!(pn.net.facets, 4 * pn.pores());
    for nb in &pn.neighbour {
        assert!(
            nb.iter().all(|(_, i)| i[1] == 0),
            "an image along the walled axis"
        );
    }
    // The pores touching the top wall, and only those, are drained; both walls are meshed
    // over the whole period (a wall pore at least every grain cross-section).
    for (t, k) in pn.net.vertices.iter().zip(&pn.net.kind) {
        assert_eq!(t.contains(&(n + 3)), *k == PoreKind::Outlet);
    }
    let per_wall = L[0] * L[2] / (std::f64::consts::PI * 0.25e-6);
    assert!(drained as f64 > per_wall && bottom as f64 > per_wall);
}

#[test]
fn slab_pores_tile_the_layer_around_the_grains_with_four_neighbours_each() {
    for seed in [21, 22] {
        let (x, r, walls) = packing(seed);
        let pn = build_slab(&x, &r, L, walls, ETA).expect("slab mesh");
        check(&pn, &r, &walls);
    }
}

#[test]
fn translating_every_grain_along_the_periodic_axes_gives_the_same_slab_network() {
    let (x, r, walls) = packing(23);
    let a = build_slab(&x, &r, L, walls, ETA).expect("mesh");
    for d in [
        [0.3183 * L[0], 0.0, 0.0],
        [0.6180 * L[0], 0.0, 0.7071 * L[2]],
    ] {
        let moved: Vec<[f64; 3]> = x
            .iter()
            .map(|p| {
                let mut q = [p[0] + d[0], p[1], p[2] + d[2]];
                q[0] -= (q[0] / L[0]).floor() * L[0];
                q[2] -= (q[2] / L[2]).floor() * L[2];
                q
            })
            .collect();
        let b = build_slab(&moved, &r, L, walls, ETA).expect("mesh");
        check(&b, &r, &walls);
        same_up_to_relabelling(&a, &b);
        let count = |pn: &PeriodicNetwork| {
            pn.net
                .kind
                .iter()
                .filter(|k| **k == PoreKind::Outlet)
                .count()
        };
        assert_eq!(count(&a), count(&b));
    }
}

/// The wall cell's coupling (`PfvCoupling`) on `x`, `r` moving with `v`: the pore pressures
/// of one evaluation, Pa.
fn coupled_pressures(x: &[[f64; 3]], r: &[f64], v: &[[f64; 3]]) -> Vec<f64> {
    use rheocal::sim::base::params::PfvParams;
    use rheocal::sim::fluid::pfv::coupling::PfvCoupling;
    use rheocal::sim::state::cell::LeesEdwardsCell;
    use rheocal::sim::state::world::World;
    use rheocal::sim::step::coupling::{Coupling, LoadsMut};
    // The wall cell's Lees–Edwards cell: offset 0, far taller than the layer.
    let cell = LeesEdwardsCell {
        l: [L[0], 10.0 * L[1], L[2]],
        offset: 0.0,
    };
    let mut w = World::new(cell, x.to_vec(), r.to_vec(), 2500.0);
    w.vel = v.to_vec();
    let mut c = PfvCoupling::new(PfvParams {
        viscosity: ETA,
        fluid_bulk_modulus: None,
        remesh_volumetric_strain: 0.05,
        remesh_displacement: 1.0e-4,
        sealed: false,
    });
    let (mut f, mut t) = (vec![[0.0; 3]; x.len()], vec![[0.0; 3]; x.len()]);
    c.probe_timesteps();
    c.add_loads(
        &w,
        1.0e-7,
        true,
        LoadsMut {
            force: &mut f,
            torque: &mut t,
        },
    );
    assert_eq!(c.failure(), None);
    c.pressures().to_vec()
}

#[test]
fn grains_streaming_along_the_periodic_axes_make_no_pore_pressure() {
    // Every grain moving at the same velocity along x and z (the wall cell's grains
    // streaming through its periodic faces) changes no pore's volume: no pressure. (On the box
    // mesh with no-flux x and z faces this compressed the downstream pores: the bias of
    // `pfv_wall_bias`.) The reference: the pressures of the same speed with random directions.
    let (x, r, _) = packing(24);
    let u = 1.0e-3;
    let stream = vec![[u, 0.0, 0.5 * u]; x.len()];
    let random: Vec<[f64; 3]> = (0..x.len())
        .map(|i| std::array::from_fn(|a| u * (((3 * i + a) as f64) * 1.618).sin()))
        .collect();
    let max_abs = |p: &[f64]| p.iter().map(|p| p.abs()).fold(0.0, f64::max);
    let (ps, pr) = (
        max_abs(&coupled_pressures(&x, &r, &stream)),
        max_abs(&coupled_pressures(&x, &r, &random)),
    );
    eprintln!("largest |p|: streaming {ps:.3e} Pa, random {pr:.3e} Pa");
    assert!(pr > 0.0);
    assert!(
        ps < 1e-9 * pr,
        "streaming grains make {ps:e} Pa against {pr:e}"
    );
}
