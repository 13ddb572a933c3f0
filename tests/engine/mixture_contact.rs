//! Contacts between unlike species (`sim::contact::mixture`): binary collisions of a large
//! dense stiff-soft pair reproduce the restitution and the series-spring contact time, an
//! unlike Hertz pair collides with its mixed E*, a sliding oblique impact transfers the pair's
//! friction (J_t = μ_pair J_n, from the pair table or the geometric mean), the time step
//! follows the stiffest, lightest pair of species, and a mixture whose species share one
//! material runs bit for bit like the one-material scene.
use crate::dem_support;
use dem_support::*;
use rheocal::sim::cell::LeesEdwardsCell;
use rheocal::sim::contact::{HertzMindlin, LinearSpringDashpot};
use rheocal::sim::world::World;
use rheocal::sim::*;
use std::f64::consts::PI;

const D: f64 = 1e-3;
const RHO: f64 = 2500.0;

fn mass(rho: f64, d: f64) -> f64 {
    rho * PI / 6.0 * d.powi(3)
}

/// Species "large" (d = 1 mm, ρ = 2500, kn = `kn` N/m, μ 0.5) and "small" (d = 0.5 mm,
/// ρ = 1000, kn = 3 `kn`, μ 0.05) on top of `p` (linear), with `pair_mu` set in the pair table
/// if given. Their series kn is 1.5 `kn`.
fn two_species(mut p: SimParams, kn: f64, pair_mu: Option<f64>) -> SimParams {
    let sp = |name: &str, d: f64, rho: f64| SpeciesParams {
        name: name.into(),
        diameter: d,
        polydispersity: 0.0,
        count: 1,
        density: Some(rho),
    };
    p.particles.species = vec![sp("large", D, RHO), sp("small", 0.5 * D, 1000.0)];
    let ElasticModel::Linear {
        tangential_ratio,
        tangential_damping_ratio,
        ..
    } = p.contact.model
    else {
        panic!("linear parameters expected")
    };
    let lin = |kn: f64, mu: f64| SpeciesMaterial {
        model: ElasticModel::Linear {
            kn,
            tangential_ratio,
            tangential_damping_ratio,
        },
        friction: mu,
        rolling_friction: 0.0,
    };
    p.contact.species = Some(SpeciesContacts {
        materials: vec![lin(kn, 0.5), lin(3.0 * kn, 0.05), lin(kn, 0.5)],
        pairs: pair_mu
            .map(|mu| PairFriction {
                species: [0, 1],
                friction: Some(mu),
                rolling_friction: None,
            })
            .into_iter()
            .collect(),
    });
    p
}

/// A large (species 0) and a small (species 1) sphere at `pos`, with their species' masses.
fn unlike_world(p: &SimParams, pos: [[f64; 3]; 2]) -> World {
    let l = 10.0 * D;
    let cell = LeesEdwardsCell {
        l: [l, l, l],
        offset: 0.0,
    };
    let mut w = World::new(cell, pos.to_vec(), vec![0.5 * D, 0.25 * D], RHO);
    w.species = vec![0, 1];
    w.set_species_densities(|s| p.particles.species_density(s));
    w
}

/// Relative normal speed `vn` along x, tangential `vt` along y, touching at the line of
/// centres along x, Δt = `fraction` × the engine's t_c: the velocities of both spheres after
/// the collision, their masses, the contact steps and Δt.
fn collide_unlike(
    p: &SimParams,
    vn: f64,
    vt: f64,
    fraction: f64,
) -> ([[f64; 3]; 2], [f64; 2], u64, f64) {
    let gap = 5e-4 * D;
    let y_offset = vt * gap / vn;
    let w = unlike_world(
        p,
        [
            [2.0 * D, 5.0 * D - y_offset, 5.0 * D],
            [2.75 * D + gap, 5.0 * D, 5.0 * D],
        ],
    );
    let m = [1.0 / w.inv_mass[0], 1.0 / w.inv_mass[1]];
    let mut sim = Simulation::with_world(p, w).unwrap();
    let t_c = sim.collision_time();
    sim.set_timestep(fraction * t_c).unwrap();
    // Centre-of-mass frame: momentum zero before, so it must stay zero.
    let (ma, mb) = (m[0], m[1]);
    sim.world_mut().vel[0] = [mb / (ma + mb) * vn, mb / (ma + mb) * vt, 0.0];
    sim.world_mut().vel[1] = [-ma / (ma + mb) * vn, -ma / (ma + mb) * vt, 0.0];
    let steps = collide(&mut sim, 10_000_000);
    let w = sim.world();
    ([w.vel[0], w.vel[1]], m, steps, sim.timestep())
}

#[test]
fn unlike_linear_pair_restitution_and_series_spring_contact_time() {
    for e in [0.3, 0.5, 0.9] {
        let p = two_species(binary_linear(1e4, e, 0.0, 0.5, 0.5, 0.05), 1e4, None);
        let v = 0.1;
        let (vel, m, steps, dt) = collide_unlike(&p, v, 0.0, 2e-5);
        let e_measured = -(vel[0][0] - vel[1][0]) / v;
        // kn = 2·1e4·3e4/(1e4 + 3e4) = 1.5e4 N/m with the pair's m*.
        let m_eff = m[0] * m[1] / (m[0] + m[1]);
        let unit = LinearSpringDashpot::new(1.5e4, 0.5, 0.5, e);
        let t_c = unit.collision_time(m_eff);
        // The dashpot force jumps to γn|vn| at first and last contact, between two steps: the
        // restitution is off by at most 2ζωΔt (ω = π/t_c), the leapfrog error being far less.
        let zeta = rheocal::sim::contact::normal::damping_ratio(e);
        let bound = 2.0 * zeta * std::f64::consts::PI / t_c * dt;
        assert!(
            (e_measured - e).abs() < bound,
            "e = {e}: {e_measured} (bound {bound:e})"
        );
        let momentum = m[0] * vel[0][0] + m[1] * vel[1][0];
        assert!(momentum.abs() < 1e-12 * m[0] * v, "momentum {momentum:e}");
        let t_contact = steps as f64 * dt;
        assert!(
            (t_contact - t_c).abs() <= 1.01 * dt,
            "contact {t_contact:e} vs series t_c {t_c:e}"
        );
        // Neither like pair's spring gives this contact time.
        let t_large = LinearSpringDashpot::new(1e4, 0.5, 0.5, e).collision_time(m_eff);
        assert!(t_large / t_c > 1.2, "{t_large:e} vs {t_c:e}");
    }
}

#[test]
fn unlike_hertz_pair_collides_with_the_mixed_e_star() {
    let (ea, na, eb, nb) = (5e7, 0.24, 2e8, 0.3);
    let hertz = |e, nu| ElasticModel::HertzMindlin {
        youngs_modulus: e,
        poisson_ratio: nu,
    };
    for (e, v) in [(0.5, 0.3), (0.9, 0.3)] {
        let mut p = two_species(binary_linear(1e4, e, 0.0, 0.5, 0.5, 0.2), 1e4, None);
        p.contact.model = hertz(ea, na);
        let m = p.contact.species.as_mut().unwrap();
        m.materials[0].model = hertz(ea, na);
        m.materials[1].model = hertz(eb, nb);
        m.materials[2].model = hertz(ea, na);
        let probe = unlike_world(
            &p,
            [[2.0 * D, 5.0 * D, 5.0 * D], [2.8 * D, 5.0 * D, 5.0 * D]],
        );
        let (m0, m1) = (1.0 / probe.inv_mass[0], 1.0 / probe.inv_mass[1]);
        let m_eff = m0 * m1 / (m0 + m1);
        let r_eff = 0.5 * D * 0.25 * D / (0.75 * D);
        // Seed 002 eq. 2.15.
        let e_star = 1.0 / ((1.0 - na * na) / ea + (1.0 - nb * nb) / eb);
        let mut h = HertzMindlin::new(ea, na, 1.0);
        h.e_star = e_star;
        let t_hertz = h.collision_time(m_eff, r_eff, v);
        let mut sim = Simulation::with_world(&p, probe).unwrap();
        sim.set_timestep((t_hertz / 2000.0).min(0.2 * sim.collision_time()))
            .unwrap();
        let ma_share = m1 / (m0 + m1);
        sim.world_mut().vel[0] = [ma_share * v, 0.0, 0.0];
        sim.world_mut().vel[1] = [-(1.0 - ma_share) * v, 0.0, 0.0];
        let steps = collide(&mut sim, 10_000_000);
        let w = sim.world();
        let e_measured = -(w.vel[0][0] - w.vel[1][0]) / v;
        // Tsuji damping gives the restitution to ~2 % (as for like spheres, dem_collision).
        assert!((e_measured / e - 1.0).abs() < 0.02, "e {e}: {e_measured}");
        if e == 0.9 {
            let t = steps as f64 * sim.timestep();
            assert!((t / t_hertz - 1.0).abs() < 0.05, "contact {t} vs {t_hertz}");
            // The large sphere's E alone would give a contact (E*_mixed/E*_large)^{2/5} ≈ 1.21×
            // longer: E* is mixed.
            let t_large = HertzMindlin::new(ea, na, 1.0).collision_time(m_eff, r_eff, v);
            assert!(t_large / t > 1.15, "{t_large} vs {t}");
        }
    }
}

#[test]
fn sliding_unlike_impact_transfers_the_pair_friction() {
    // Sliding throughout (ψ = vt/(μ(1+e)vn) > 7/2 for any two solid spheres): J_t = μ J_n.
    // e = 1: no tensile end phase of the damped spring (see dem_collision).
    let (vn, vt) = (0.1, 0.8);
    for (pair_mu, expect) in [(Some(0.1), 0.1), (None, (0.5f64 * 0.05).sqrt())] {
        let p = two_species(binary_linear(1e8, 1.0, 0.5, 0.5, 0.5, 0.01), 1e8, pair_mu);
        let (vel, m, _, _) = collide_unlike(&p, vn, vt, 0.01);
        let (m0, m1) = (m[0], m[1]);
        let share = m1 / (m0 + m1);
        // Impulses on the large sphere, normal (x) and tangential (y).
        let j_n = m0 * (vel[0][0] - share * vn).abs();
        let j_t = m0 * (vel[0][1] - share * vt).abs();
        assert!(
            (j_t / j_n / expect - 1.0).abs() < 2e-3,
            "μ_pair {expect}: J_t/J_n = {}",
            j_t / j_n
        );
        // The normal impulse is m*(1 + e) vn.
        let j_expect = m0 * m1 / (m0 + m1) * 2.0 * vn;
        assert!(
            (j_n / j_expect - 1.0).abs() < 1e-3,
            "J_n {j_n} vs {j_expect}"
        );
    }
}

#[test]
fn time_step_follows_the_stiffest_lightest_pair() {
    let p = two_species(binary_linear(1e4, 0.5, 0.5, 0.5, 0.5, 0.05), 1e4, None);
    let w = unlike_world(
        &p,
        [[2.0 * D, 5.0 * D, 5.0 * D], [5.0 * D, 5.0 * D, 5.0 * D]],
    );
    let m_small = 1.0 / w.inv_mass[1];
    let sim = Simulation::with_world(&p, w).unwrap();
    // The small, light, stiff species against itself: kn 3e4, m* = m_small/2.
    let expect = LinearSpringDashpot::new(3e4, 0.5, 0.5, 0.5).collision_time(0.5 * m_small);
    assert_eq!(sim.collision_time(), expect);
    assert!((m_small / mass(1000.0, 0.5 * D) - 1.0).abs() < 1e-14);
    // Species 0 alone (one material) would allow a Δt ~4.3× longer.
    let one = binary_linear(1e4, 0.5, 0.5, 0.5, 0.5, 0.05);
    let like = Simulation::with_world(
        &one,
        pair_world(
            D,
            10.0,
            RHO,
            [[2.0 * D, 5.0 * D, 5.0 * D], [5.0 * D, 5.0 * D, 5.0 * D]],
        ),
    )
    .unwrap();
    assert!(like.collision_time() / sim.collision_time() > 4.0);
}

/// Two species of the same size and material, given explicitly (the mixture law runs).
fn equal_mixture(mut p: SimParams) -> SimParams {
    let n = p.particles.count;
    let sp = |name: &str, count| SpeciesParams {
        name: name.into(),
        diameter: p.particles.diameter,
        polydispersity: p.particles.polydispersity,
        count,
        density: Some(p.particles.density),
    };
    p.particles.species = vec![sp("a", n / 2), sp("b", n - n / 2)];
    let one = SpeciesMaterial {
        model: p.contact.model.clone(),
        friction: p.contact.friction,
        rolling_friction: p.contact.rolling_friction,
    };
    p.contact.species = Some(SpeciesContacts {
        materials: vec![one.clone(), one.clone(), one],
        pairs: Vec::new(),
    });
    p
}

fn bits(w: &World) -> Vec<u64> {
    w.pos
        .iter()
        .chain(&w.vel)
        .chain(&w.omega)
        .flatten()
        .map(|x| x.to_bits())
        .collect()
}

#[test]
fn a_mixture_of_one_material_runs_bit_for_bit_like_one_species() {
    for (name, model, rolling) in [
        ("linear", presets::linear_springs(1e4, 1000.0), 0.0),
        ("hertz+rolling", presets::hertz_mindlin(), 0.1),
    ] {
        let mut one = presets::dense_shear(200, model, 1000.0, 0.05, 3);
        one.contact.rolling_friction = rolling;
        one.run.threads = 1;
        let mix = equal_mixture(one.clone());
        let mut runs = Vec::new();
        for p in [&one, &mix] {
            let mut sim = Simulation::new(p).unwrap();
            sim.prepare().unwrap();
            let mut mu = Vec::new();
            sim.run_shear(0.2, 0.05, &mut |s| {
                mu.push(s.stress_contact[0][1].to_bits())
            })
            .unwrap();
            runs.push((bits(sim.world()), mu, sim.timestep().to_bits()));
        }
        assert!(runs[0].0 == runs[1].0, "{name}: states differ");
        assert_eq!(runs[0].1, runs[1].1, "{name}: stresses differ");
        assert_eq!(runs[0].2, runs[1].2, "{name}: time steps differ");
    }
}
