//! The film kernel's per-particle loads on a lattice of 512 lubricated spheres (two row
//! chunks of 256, so that some films join two particles of one chunk, whose reaction the
//! chunk adds at once, and some join two chunks, whose reaction waits for the scatter):
//! the films conserve momentum (Σ F = 0: every reaction lands once, on its particle), and
//! each particle's load does not depend on the order of the particles (the same world
//! shuffled, where each chunk holds other particles and other films join two of its own,
//! gives the same loads).

use crate::common;
use rheocal::sim::cell::LeesEdwardsCell;
use rheocal::sim::lubrication_stage::LubricationStage;
use rheocal::sim::world::World;
use rheocal::sim::NormalLubricationScheme;

const A: f64 = 1e-3;
const RHO: f64 = 2500.0;
/// Spheres per lattice edge: 8³ = 512 particles, two row chunks.
const EDGE: usize = 8;
/// Surface gap of the unperturbed lattice, m (inside the cut-off 0.5 a).
const GAP: f64 = 0.1 * A;

/// A number in [−1, 1) from a 64-bit LCG (deterministic, no dependency).
fn next(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    (*state >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// The perturbed periodic lattice, in lattice order (x fastest), moving and spinning.
fn lattice() -> World {
    let spacing = 2.0 * A + GAP;
    let cell = LeesEdwardsCell {
        l: [EDGE as f64 * spacing; 3],
        offset: 0.0,
    };
    let mut s = 7u64;
    let mut pos = Vec::new();
    for z in 0..EDGE {
        for y in 0..EDGE {
            for x in 0..EDGE {
                let c = [x, y, z].map(|k| (k as f64 + 0.5) * spacing);
                pos.push(c.map(|v| v + 0.2 * GAP * next(&mut s)));
            }
        }
    }
    let n = pos.len();
    let mut w = World::new(cell, pos, vec![A; n], RHO);
    for k in 0..n {
        w.vel[k] = [0.0; 3].map(|_| 1e-3 * next(&mut s));
        w.omega[k] = [0.0; 3].map(|_| 1.0 * next(&mut s));
    }
    w
}

/// Each particle's film force and torque after one evaluation from a fresh history.
fn film_loads(w: &World) -> (Vec<[f64; 3]>, Vec<[f64; 3]>, usize) {
    let law = common::full_lubrication(1.0, 1e-3, 1e4);
    let mut stage = LubricationStage::new(law, NormalLubricationScheme::Maxwell, A, 0.15 * A, RHO);
    stage.build(w);
    stage.forces(w, 1e-6);
    let n = w.len();
    let (mut force, mut torque) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
    stage.add_pair_loads(
        w,
        rheocal::sim::coupling::LoadsMut {
            force: &mut force,
            torque: &mut torque,
        },
    );
    (force, torque, stage.totals.pairs as usize)
}

#[test]
fn films_of_one_chunk_and_of_two_conserve_momentum_and_ignore_the_particle_order() {
    let w = lattice();
    let n = w.len();
    let (force, torque, pairs) = film_loads(&w);
    // Every sphere has its six lattice neighbours inside the cut-off (gaps 0.06–0.14 a).
    assert_eq!(pairs, 3 * n, "films inside the cut-off");
    // Films within one chunk (x, y neighbours and z within a chunk's four layers) and across
    // chunks (z between layers 3 and 4, and 7 and 0 through the periodic face) both occur.
    let chunk = |k: usize| k / 256;
    let across = (0..n)
        .filter(|&k| chunk(k) != chunk((k + EDGE * EDGE) % n))
        .count();
    assert_eq!(across, 2 * EDGE * EDGE, "films joining two chunks");
    let largest = force
        .iter()
        .map(|f| f.map(f64::abs))
        .fold(0.0f64, |m, f| m.max(f[0]).max(f[1]).max(f[2]));
    assert!(largest > 0.0, "the films carry loads");
    for a in 0..3 {
        let (sum, abs) = force
            .iter()
            .fold((0.0, 0.0), |(s, b), f| (s + f[a], b + f[a].abs()));
        assert!(
            sum.abs() <= 1e-12 * abs,
            "Σ F_{a} = {sum:e} against Σ |F_{a}| = {abs:e}"
        );
    }
    // The same world shuffled (Fisher–Yates): new particle k is old particle order[k].
    let mut order: Vec<u32> = (0..n as u32).collect();
    let mut s = 11u64;
    for k in (1..n).rev() {
        let pick = ((next(&mut s) + 1.0) * 0.5 * (k + 1) as f64) as usize;
        order.swap(k, pick.min(k));
    }
    let mut shuffled = w.clone();
    shuffled.permute(&order);
    let (force_r, torque_r, pairs_r) = film_loads(&shuffled);
    assert_eq!(pairs_r, pairs);
    let largest_t = torque
        .iter()
        .map(|t| t.map(f64::abs))
        .fold(0.0f64, |m, t| m.max(t[0]).max(t[1]).max(t[2]));
    for (k, &old) in order.iter().enumerate() {
        let old = old as usize;
        for a in 0..3 {
            let (f, fr) = (force[old][a], force_r[k][a]);
            assert!(
                (f - fr).abs() <= 1e-10 * largest,
                "particle {old} force {a}: {f:e} against {fr:e} shuffled"
            );
            let (t, tr) = (torque[old][a], torque_r[k][a]);
            assert!(
                (t - tr).abs() <= 1e-10 * largest_t,
                "particle {old} torque {a}: {t:e} against {tr:e} shuffled"
            );
        }
    }
}
