//! Lees–Edwards boundaries: the velocity jump across the y faces, the neighbour search
//! against a brute-force all-images reference (at zero and nonzero image offset), and plain
//! periodic behaviour at zero strain rate.
use crate::dem_support;
use dem_support::*;
use rheocal::sim::integrate::gather;
use rheocal::sim::*;

#[test]
fn a_particle_crossing_the_top_face_keeps_the_lees_edwards_velocity_jump() {
    let mut p = binary_linear(1e4, 0.5, 0.5, 0.5, 0.5, 0.05);
    p.control.shear_rate = 50.0;
    let d = 1e-3;
    let w = pair_world(
        d,
        10.0,
        2500.0,
        [[3.0 * d, 9.9 * d, 5.0 * d], [7.0 * d, 3.0 * d, 5.0 * d]],
    );
    let mut sim = Simulation::with_world(&p, w).unwrap();
    sim.world_mut().shear_rate = 50.0;
    sim.world_mut().set_lab_velocity(0, [0.7, 0.5, 0.0]);
    let ly = sim.world().cell.l[1];
    let before = sim.world().lab_velocity(0);
    let mut crossed = false;
    for _ in 0..100_000 {
        let y_old = sim.world().pos[0][1];
        let x_old = sim.world().pos[0][0];
        let offset = sim.world().cell.offset;
        let v_old = sim.world().lab_velocity(0);
        sim.run_steps(1).unwrap();
        let w = sim.world();
        if w.pos[0][1] < y_old {
            // Through the top: lab v_x drops by γ̇ Ly, x is shifted back by the offset δ.
            let v_new = w.lab_velocity(0);
            let jump = v_new[0] - v_old[0];
            assert!(
                (jump + 50.0 * ly).abs() < 1e-9 * 50.0 * ly,
                "jump {jump} vs {}",
                -50.0 * ly
            );
            assert!((v_new[1] - v_old[1]).abs() < 1e-15);
            // x moved by the (constant) lab velocity, then back by the offset δ of the step.
            let got = rheocal::sim::cell::wrap_coord(w.pos[0][0] - x_old, w.cell.l[0]);
            let expect = rheocal::sim::cell::wrap_coord(0.7 * sim.timestep() - offset, w.cell.l[0]);
            let err = (got - expect).abs();
            assert!(
                err.min(w.cell.l[0] - err) < 1e-6 * d,
                "x shift {got} vs {expect}"
            );
            crossed = true;
            break;
        }
    }
    assert!(crossed, "the particle must cross the top face");
    // Lab velocity after the crossing: 0.7 − γ̇ Ly, to O(γ̇ v_y Δt) (half-step velocity).
    let v = sim.world().lab_velocity(0);
    assert!(
        (v[0] - (before[0] - 50.0 * ly)).abs() < 50.0 * 0.5 * 10.0 * sim.timestep(),
        "v_x {}",
        v[0]
    );
    assert_eq!(v[1], 0.5);
}

/// Forces on every particle by brute force over all pairs and the 27 nearest images of the
/// Lees–Edwards lattice (an image n_y cells up is shifted by n_y·δ in x): elastic linear
/// springs, frictionless, at rest — independent of the engine's min-image and cell search.
fn brute_force(w: &rheocal::sim::world::World, kn: f64) -> Vec<[f64; 3]> {
    let l = w.cell.l;
    let mut f = vec![[0.0; 3]; w.len()];
    for i in 0..w.len() {
        for j in 0..w.len() {
            if i == j {
                continue;
            }
            for ny in -1i32..=1 {
                for nx in -2i32..=2 {
                    for nz in -1i32..=1 {
                        let img = [
                            w.pos[j][0] + nx as f64 * l[0] + ny as f64 * w.cell.offset,
                            w.pos[j][1] + ny as f64 * l[1],
                            w.pos[j][2] + nz as f64 * l[2],
                        ];
                        let dd = [
                            w.pos[i][0] - img[0],
                            w.pos[i][1] - img[1],
                            w.pos[i][2] - img[2],
                        ];
                        let r = (dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2]).sqrt();
                        let overlap = w.radius[i] + w.radius[j] - r;
                        if overlap > 0.0 {
                            for a in 0..3 {
                                f[i][a] += kn * overlap * dd[a] / r;
                            }
                        }
                    }
                }
            }
        }
    }
    f
}

fn engine_forces(sim: &mut Simulation) -> Vec<[f64; 3]> {
    sim.sample_now().unwrap(); // computes the forces of the current state
    let w = sim.world();
    (0..w.len())
        .map(|i| gather(sim.pair_list(), w.radius[i], i).0)
        .collect()
}

fn frictionless_params() -> SimParams {
    let mut p = dense_linear(300, 1e4, 1000.0, 0.0, 21);
    p.contact.friction = 0.0;
    p.control.shear_rate = 0.0;
    p
}

/// Random spheres placed without overlap in an LE cell with image offset `offset_fraction`·Lx,
/// then inflated by 8 %: overlapping pairs everywhere, across the sheared faces too, at rest.
fn overlapping(offset_fraction: f64) -> Simulation {
    let d: f64 = 1e-3;
    let n = 300;
    let mut rng = rheocal::sim::rng::Rng::new(77);
    let l = (n as f64 * std::f64::consts::PI / 6.0 * d.powi(3) / 0.35).cbrt();
    let cell = rheocal::sim::cell::LeesEdwardsCell {
        l: [l, 0.9 * l, 1.1 * l],
        offset: offset_fraction * l,
    };
    let mut pos: Vec<[f64; 3]> = Vec::new();
    let mut radius: Vec<f64> = Vec::new();
    while pos.len() < n {
        let x = [
            rng.uniform() * cell.l[0],
            rng.uniform() * cell.l[1],
            rng.uniform() * cell.l[2],
        ];
        let r = 0.5 * d * (1.0 + 0.1 * (2.0 * rng.uniform() - 1.0));
        let free = pos.iter().zip(&radius).all(|(q, rq)| {
            let dd = cell.min_image([x[0] - q[0], x[1] - q[1], x[2] - q[2]]);
            dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2] >= (r + rq) * (r + rq)
        });
        if free {
            pos.push(x);
            radius.push(r);
        }
    }
    let radius = radius.iter().map(|r| 1.08 * r).collect();
    let w = rheocal::sim::world::World::new(cell, pos, radius, 2500.0);
    Simulation::with_world(&frictionless_params(), w).unwrap()
}

fn compressed() -> Simulation {
    // Damped (e = 0.5) so that preparation relaxes.
    let mut sim = Simulation::new(&frictionless_params()).unwrap();
    sim.prepare().unwrap();
    sim
}

#[test]
fn neighbour_search_finds_every_contact_across_sheared_faces() {
    for frac in [0.0, 0.37, 0.93] {
        let mut sim = overlapping(frac);
        let kn = 1e4 * 1000.0 * 1e-3;
        let f = engine_forces(&mut sim);
        let reference = brute_force(sim.world(), kn);
        let scale = reference
            .iter()
            .map(|v| v[0].abs() + v[1].abs() + v[2].abs())
            .fold(0.0, f64::max);
        assert!(scale > 0.0);
        for i in 0..f.len() {
            for a in 0..3 {
                assert!(
                    (f[i][a] - reference[i][a]).abs() < 1e-9 * scale,
                    "offset {frac}: particle {i} axis {a}: {} vs {}",
                    f[i][a],
                    reference[i][a]
                );
            }
        }
    }
}

#[test]
fn lees_edwards_at_zero_strain_rate_is_plain_periodic() {
    // With γ̇ = 0 the offset stays 0 and the cell is plain periodic: translating the whole
    // packing by Ly/2 in y (half the particles cross the y faces) must leave the force on
    // every particle unchanged, and the dynamics with it (up to round-off, which chaotic
    // dense dynamics amplifies slowly — hence the short run).
    let mut a = compressed();
    let mut b = compressed();
    a.world_mut(); // the same reset of the predicted velocities as b gets
    let ly = b.world().cell.l[1];
    for p in b.world_mut().pos.iter_mut() {
        p[1] = rheocal::sim::cell::wrap_coord(p[1] + 0.5 * ly, ly);
    }
    for (steps, tol) in [(0, 1e-9), (30, 1e-6)] {
        a.run_steps(steps).unwrap();
        b.run_steps(steps).unwrap();
        assert_eq!(a.world().cell.offset, 0.0);
        let fa = engine_forces(&mut a);
        let fb = engine_forces(&mut b);
        let scale = fa
            .iter()
            .map(|v| v[0].abs() + v[1].abs() + v[2].abs())
            .fold(0.0, f64::max);
        let mut by_id_b = vec![[0.0; 3]; fb.len()];
        for k in 0..fb.len() {
            by_id_b[b.world().id[k] as usize] = fb[k];
        }
        for k in 0..fa.len() {
            let g = by_id_b[a.world().id[k] as usize];
            for ax in 0..3 {
                assert!(
                    (fa[k][ax] - g[ax]).abs() < tol * scale,
                    "after {steps} steps, particle {}: {:?} vs {:?}",
                    a.world().id[k],
                    fa[k],
                    g
                );
            }
        }
    }
}
