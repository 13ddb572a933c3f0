//! Conservation laws of the integrator: energy of an elastic frictionless gas, linear
//! momentum of a dissipative frictional packing.
use crate::dem_support;
use dem_support::*;
use rheocal::sim::*;

/// A dilute gas of `n` spheres with random velocities, elastic and frictionless.
fn elastic_gas(n: usize, fraction: f64) -> Simulation {
    let mut p = dense_linear(n, 1e4, 1000.0, 0.0, 11);
    p.contact.restitution = 1.0;
    p.contact.friction = 0.0;
    p.control.shear_rate = 0.0;
    p.control.target = Target::SolidFraction(0.2);
    p.run.timestep_fraction = fraction;
    let mut sim = Simulation::new(&p).unwrap();
    let mut rng = rheocal::sim::rng::Rng::new(5);
    let w = sim.world_mut();
    for v in w.vel.iter_mut() {
        *v = [
            3.0 * (rng.uniform() - 0.5),
            3.0 * (rng.uniform() - 0.5),
            3.0 * (rng.uniform() - 0.5),
        ];
    }
    sim
}

#[test]
fn elastic_frictionless_gas_conserves_energy_over_1e5_steps() {
    let mut sim = elastic_gas(40, 0.001);
    let s0 = sim.sample_now().unwrap();
    let e0 = s0.kinetic_energy + s0.elastic_energy;
    let mut worst: f64 = 0.0;
    let mut collisions_seen = 0.0;
    for _ in 0..100 {
        sim.run_steps(1000).unwrap();
        let s = sim.sample_now().unwrap();
        collisions_seen += s.coordination;
        worst = worst.max(((s.kinetic_energy + s.elastic_energy) / e0 - 1.0).abs());
    }
    eprintln!("worst relative energy error {worst:e}, contacts seen {collisions_seen}");
    assert!(
        collisions_seen > 0.0,
        "the gas must collide for the test to mean anything"
    );
    // Velocity Verlet: the energy error during contacts scales as (Δt/t_c)² (2.4e-6 at
    // Δt = t_c/500, 6.6e-7 at t_c/1000) and does not drift between collisions.
    assert!(worst < 1e-6, "relative energy error {worst:e}");
}

#[test]
fn momentum_is_conserved_to_round_off_in_a_dissipative_frictional_packing() {
    let p = dense_linear(300, 1e3, 1000.0, 0.0, 3);
    let mut p = p;
    p.control.shear_rate = 0.0;
    p.control.target = Target::SolidFraction(0.58);
    let mut sim = Simulation::new(&p).unwrap();
    sim.prepare().unwrap();
    let mut rng = rheocal::sim::rng::Rng::new(9);
    // Stir the packing so that many frictional, damped contacts act.
    for x in sim.world_mut().vel.iter_mut() {
        *x = [
            rng.uniform() - 0.5,
            rng.uniform() - 0.5,
            rng.uniform() - 0.5,
        ];
    }
    let momentum = |sim: &Simulation| {
        let w = sim.world();
        let mut p = [0.0f64; 3];
        let mut scale = 0.0;
        for i in 0..w.len() {
            let m = 1.0 / w.inv_mass[i];
            for a in 0..3 {
                p[a] += m * w.vel[i][a];
            }
            scale += m * (w.vel[i][0].abs() + w.vel[i][1].abs() + w.vel[i][2].abs());
        }
        (p, scale)
    };
    let (p0, scale) = momentum(&sim);
    sim.run_steps(20_000).unwrap();
    let contacts = sim.sample_now().unwrap().coordination;
    assert!(
        contacts > 0.1,
        "coordination {contacts}: the packing must be in contact"
    );
    let (p1, _) = momentum(&sim);
    for a in 0..3 {
        // Pair forces are applied as ±f: only round-off remains (~1e-16 per step, random walk).
        assert!(
            (p1[a] - p0[a]).abs() < 1e-12 * scale,
            "axis {a}: {} → {}",
            p0[a],
            p1[a]
        );
    }
}
