//! Binary collisions against their analytic answers: normal restitution and contact time
//! (linear spring–dashpot and Hertz–Mindlin with Tsuji damping), and the sliding and sticking
//! regimes of an oblique frictional impact (Maw, Barber & Fawcett 1976; Foerster, Louge,
//! Chang & Allia 1994, Phys. Fluids 6, 1108).
use crate::dem_support;
use dem_support::*;
use rheocal::sim::*;

const D: f64 = 1e-3;
const RHO: f64 = 2500.0;

/// Two equal spheres approaching head-on along x at relative speed `v`, just apart.
fn head_on(p: &SimParams, v: f64) -> Simulation {
    let w = pair_world(
        D,
        10.0,
        RHO,
        [[2.0 * D, 5.0 * D, 5.0 * D], [3.0005 * D, 5.0 * D, 5.0 * D]],
    );
    let mut sim = Simulation::with_world(p, w).unwrap();
    sim.world_mut().vel[0] = [0.5 * v, 0.0, 0.0];
    sim.world_mut().vel[1] = [-0.5 * v, 0.0, 0.0];
    sim
}

#[test]
fn linear_normal_collision_reproduces_restitution_and_collision_time() {
    for e in [0.3, 0.5, 0.9] {
        let p = binary_linear(1e4, e, 0.0, 0.5, 0.5, 5e-4);
        let v = 0.1;
        let mut sim = head_on(&p, v);
        let steps = collide(&mut sim, 10_000_000);
        let w = sim.world();
        let e_measured = -(w.vel[0][0] - w.vel[1][0]) / v;
        // Verlet error in the restitution ~ (ω Δt)²/24 ≈ 1e-7 at Δt = t_c/2000.
        assert!(
            (e_measured - e).abs() < 1e-6,
            "e = {e}: measured {e_measured}"
        );
        let t_contact = steps as f64 * sim.timestep();
        // t_c = π/√(kn/m* − (γn/2m*)²), to within one step.
        assert!(
            (t_contact - sim.collision_time()).abs() <= 1.01 * sim.timestep(),
            "contact {t_contact} vs t_c {}",
            sim.collision_time()
        );
    }
}

#[test]
fn hertz_tsuji_collision_reproduces_restitution_within_two_percent() {
    let (e_mod, nu) = (5e7, 0.24);
    for (e, v) in [(0.5, 0.1), (0.5, 1.0), (0.9, 0.3)] {
        let mut p = binary_linear(1e4, e, 0.0, 0.5, 0.5, 0.2);
        p.contact.model = ElasticModel::HertzMindlin {
            youngs_modulus: e_mod,
            poisson_ratio: nu,
        };
        let mut sim = head_on(&p, v);
        // Δt from the Hertz time at the actual impact speed (the scene's t_c uses v_c).
        let h = rheocal::sim::contact::HertzMindlin::new(e_mod, nu, 1.0);
        let m = RHO * std::f64::consts::PI / 6.0 * D.powi(3);
        let t_hertz = h.collision_time(0.5 * m, 0.25 * D, v);
        sim.set_timestep((t_hertz / 2000.0).min(0.2 * sim.collision_time()))
            .unwrap();
        let steps = collide(&mut sim, 10_000_000);
        let w = sim.world();
        let e_measured = -(w.vel[0][0] - w.vel[1][0]) / v;
        assert!(
            (e_measured / e - 1.0).abs() < 0.02,
            "e = {e}, v = {v}: measured {e_measured}"
        );
        if e == 0.9 {
            // Weak damping: the contact lasts about the elastic Hertz time (Johnson 1985 §11.4).
            let t = steps as f64 * sim.timestep();
            assert!(
                (t / t_hertz - 1.0).abs() < 0.05,
                "contact {t} vs Hertz {t_hertz}"
            );
        }
    }
}

/// An oblique impact: relative normal speed `vn` along x, tangential `vt` along y, arranged
/// so the line of centres is along x at first contact. Returns (Δ relative tangential
/// velocity of the centres, relative contact-point tangential velocity before/after).
fn oblique(p: &SimParams, vn: f64, vt: f64) -> (f64, f64, f64) {
    let gap = 5e-4 * D;
    let t_gap = gap / vn;
    let y_offset = vt * t_gap; // y1 − y2 at contact becomes 0
    let w = pair_world(
        D,
        10.0,
        RHO,
        [
            [2.0 * D, 5.0 * D - y_offset, 5.0 * D],
            [3.0 * D + gap, 5.0 * D, 5.0 * D],
        ],
    );
    let mut sim = Simulation::with_world(p, w).unwrap();
    sim.world_mut().vel[0] = [0.5 * vn, 0.5 * vt, 0.0];
    sim.world_mut().vel[1] = [-0.5 * vn, -0.5 * vt, 0.0];
    collide(&mut sim, 10_000_000);
    let w = sim.world();
    let dv = w.vel[0][1] - w.vel[1][1];
    // Contact-point velocity: v_rel − (R ω1 + R ω2) × n with n ≈ −ex (from 2 to 1).
    let r = 0.5 * D;
    let wz = w.omega[0][2] + w.omega[1][2];
    let vc_after = dv - r * wz * (-1.0); // (ω × n)_y = ωz n_x... with n = −ex: (ωz ez × −ex)_y = −ωz
    (dv - vt, vt, vc_after)
}

#[test]
fn oblique_sliding_impact_changes_tangential_velocity_by_mu_one_plus_e_vn() {
    // Sliding throughout when ψ = vt/(μ(1+e)vn) > 7/2 (equal solid spheres, Foerster et al.
    // 1994 eq. 9): then J_t = μ J_n with J_n = m*(1+e)vn, so the relative tangential velocity of
    // the centres changes by 2J_t/m = μ(1+e)vn whatever the tangential stiffness.
    // e = 1: a damped linear contact ends with a short tensile phase (Fn < 0) during which the
    // Coulomb cap μ max(Fn, 0) is zero, so J_t = μ J_n holds exactly only without damping.
    let (mu, e, vn, vt) = (0.1, 1.0, 0.1, 0.2);
    let p = binary_linear(1e8, e, mu, 0.5, 0.5, 0.01);
    let (dvt, _, _) = oblique(&p, vn, vt);
    let expect = -mu * (1.0 + e) * vn;
    // The line of centres turns by ~vt·t_c/d ≈ 5e-5 rad during contact: 1e-3 covers it.
    assert!((dvt / expect - 1.0).abs() < 1e-3, "Δvt {dvt} vs {expect}");
}

#[test]
fn oblique_sticking_impact_reverses_the_contact_velocity_when_periods_match() {
    // Sticking (μ large), elastic normal (e = 1), undamped tangential spring with kt = (2/7) kn:
    // the tangential mass of the contact point of two equal solid spheres is m/7 and the normal
    // one m/2, so both springs have the same period and the contact-point tangential velocity
    // is exactly reversed when the contact ends (tangential restitution β = +1; Foerster et
    // al. 1994, β0 = 1 regime).
    let p = binary_linear(1e8, 1.0, 100.0, 2.0 / 7.0, 0.0, 0.005);
    let (_, vc_before, vc_after) = oblique(&p, 0.1, 0.02);
    assert!(
        (vc_after / vc_before + 1.0).abs() < 2e-3,
        "vc {vc_before} → {vc_after}"
    );
}
