//! The stability map's bisection (`measure::stability`) against analytic limits of the
//! project's own updates (issue 21).
//!
//! **Contact step.** A periodic chain of 8 equal spheres along x, each pressed on its two
//! neighbours by linear spring–dashpot contacts (kn, γn), oscillating in its zigzag mode
//! u_j = (−1)^j u: each sphere is a pair oscillator m ü = −4kn u − 4γn u̇ (ω² = 4kn/m,
//! γ = 4γn/m). The engine's update (`step::integrate`): w_n = w_{n−1} + Δt a_n (w the
//! half-step velocity), x_{n+1} = x_n + Δt w_n, and the damping at t_n reads the predicted
//! velocity u_n = w_{n−1} + (Δt/2) a_{n−1}, so a_n = −ω² x_n − γ u_n. With x, w, a ∝ z^n:
//!
//! ```text
//!     z³ + (Ω² + 3g/2 − 2) z² + (1 − 2g) z + g/2 = 0,    Ω = ωΔt, g = γΔt,
//! ```
//!
//! undamped z² − (2 − Ω²) z + 1 = 0, stable for Ω < 2 (Verlet's Δt < 2/ω); damped, the limit
//! is where the largest root reaches |z| = 1 (found here from the cubic's roots; it is the
//! crossing at z = −1, Ω² + 4g = 4). The bisection over the engine's runs must find both
//! within 2 %.
//!
//! **Lubrication.** Two spheres at a fixed gap h with only the explicit dashpot F = ν(h)·vn
//! (vn from the half-step velocities): w_n = (1 − νΔt/m*) w_{n−1}, stable for Δt < 2m*/ν —
//! found within 2 %; the Maxwell update of the same film stays stable 20× past it.

use crate::common;
use rheocal::measure::stability::largest_stable;
use rheocal::sim::cell::LeesEdwardsCell;
use rheocal::sim::contact::maxwell::explicit_dt_limit;
use rheocal::sim::coupling::LoadsMut;
use rheocal::sim::integrate::advance;
use rheocal::sim::loads::ParticleLoads;
use rheocal::sim::lubrication_stage::LubricationStage;
use rheocal::sim::world::World;
use rheocal::sim::*;
use std::f64::consts::PI;

const D: f64 = 1e-3;
const RHO: f64 = 2500.0;
const KN: f64 = 1e3;
const CHAIN: usize = 8;
/// Neighbour spacing of the chain: overlaps of 1 % of d.
const SPACING: f64 = 0.99 * D;
/// Steps per probe: an instability 0.5 % past the limit grows by 10^80 in this many.
const PROBE_STEPS: u64 = 2000;

/// Largest |root| of the monic cubic z³ + b z² + c z + e (Durand–Kerner iteration).
fn spectral_radius(b: f64, c: f64, e: f64) -> f64 {
    type C = (f64, f64);
    let mul = |x: C, y: C| (x.0 * y.0 - x.1 * y.1, x.0 * y.1 + x.1 * y.0);
    let sub = |x: C, y: C| (x.0 - y.0, x.1 - y.1);
    let div = |x: C, y: C| {
        let d = y.0 * y.0 + y.1 * y.1;
        ((x.0 * y.0 + x.1 * y.1) / d, (x.1 * y.0 - x.0 * y.1) / d)
    };
    let p = |z: C| {
        let z2 = mul(z, z);
        let z3 = mul(z2, z);
        (z3.0 + b * z2.0 + c * z.0 + e, z3.1 + b * z2.1 + c * z.1)
    };
    let mut r: [C; 3] = [(0.4, 0.9), (-0.65, 0.72), (0.9, -0.3)];
    for _ in 0..500 {
        for k in 0..3 {
            let others = (0..3)
                .filter(|&j| j != k)
                .fold((1.0, 0.0), |acc, j| mul(acc, sub(r[k], r[j])));
            r[k] = sub(r[k], div(p(r[k]), others));
        }
    }
    r.iter().map(|z| z.0.hypot(z.1)).fold(0.0, f64::max)
}

/// The analytic limit Ω = ωΔt of the engine's update for damping ratio ζ = γ/(2ω).
fn analytic_limit(zeta: f64) -> f64 {
    let radius = |omega: f64| {
        let g = 2.0 * zeta * omega;
        spectral_radius(omega * omega + 1.5 * g - 2.0, 1.0 - 2.0 * g, 0.5 * g)
    };
    let (mut a, mut b) = (0.1, 3.0);
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if radius(m) <= 1.0 + 1e-12 {
            a = m;
        } else {
            b = m;
        }
    }
    a
}

/// The chain's parameters: linear contacts of stiffness KN and restitution `e`, no friction.
fn chain_params(e: f64) -> SimParams {
    let mut p = crate::dem_support::binary_linear(KN, e, 0.0, 0.5, 0.5, 0.05);
    p.particles.count = CHAIN;
    p
}

/// Whether the chain's zigzag mode decays (or holds) over `PROBE_STEPS` at Δt = `dt`.
fn chain_stable(p: &SimParams, dt: f64) -> Result<bool, String> {
    let cell = LeesEdwardsCell {
        l: [CHAIN as f64 * SPACING, 6.0 * D, 6.0 * D],
        offset: 0.0,
    };
    let pos = (0..CHAIN)
        .map(|j| [(j as f64 + 0.5) * SPACING, 3.0 * D, 3.0 * D])
        .collect();
    let w = World::new(cell, pos, vec![0.5 * D; CHAIN], RHO);
    let mut sim = Simulation::with_world(p, w).map_err(|e| e.to_string())?;
    let m = RHO * PI / 6.0 * D.powi(3);
    // An amplitude of 1e-3 of the overlap: the contacts stay closed while the mode is stable.
    let v0 = 1e-3 * (D - SPACING) * (4.0 * KN / m).sqrt();
    for j in 0..CHAIN {
        sim.world_mut().vel[j] = [if j % 2 == 0 { v0 } else { -v0 }, 0.0, 0.0];
    }
    sim.probe_timestep(dt).map_err(|e| e.to_string())?;
    if sim.run_steps(PROBE_STEPS).is_err() {
        return Ok(false); // the engine's own blow-up guard fired
    }
    let v2: f64 = sim
        .world()
        .vel
        .iter()
        .map(|v| v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
        .sum();
    // A bounded mode keeps |v| within a few v0 (Verlet's velocities swing more near the limit).
    Ok(v2.is_finite() && v2 <= 1e4 * CHAIN as f64 * v0 * v0)
}

#[test]
fn contact_step_limit_matches_the_characteristic_equation_of_the_update() {
    let m = RHO * PI / 6.0 * D.powi(3);
    let omega = (4.0 * KN / m).sqrt();
    for e in [1.0, 0.5, 0.2] {
        let p = chain_params(e);
        // γn = 2ζ√(m* kn) with m* = m/2; the mode's γ = 4γn/m, its ζ = γ/(2ω).
        let zeta_pair = rheocal::sim::contact::normal::damping_ratio(e);
        let gamma_n = 2.0 * zeta_pair * (0.5 * m * KN).sqrt();
        let zeta = 4.0 * gamma_n / m / (2.0 * omega);
        let expected = analytic_limit(zeta) / omega;
        if e == 1.0 {
            assert!(
                (expected * omega - 2.0).abs() < 1e-9,
                "undamped Verlet: Ω = 2"
            );
        } else {
            // The cubic's limit is its crossing at z = −1: Ω² + 8ζΩ = 4.
            let closed = 2.0 * ((1.0 + 4.0 * zeta * zeta).sqrt() - 2.0 * zeta);
            assert!((expected * omega / closed - 1.0).abs() < 1e-6, "e = {e}");
        }
        let b = largest_stable(
            0.2 * expected,
            3.0 * expected,
            0.005,
            |dt| chain_stable(&p, dt),
            |x| format!("unstable at {x}"),
        )
        .unwrap();
        let found = b.limit();
        eprintln!("e = {e}: ζ = {zeta:.4}, analytic Δt_max = {expected:.4e} s (Ω = {:.4}), bisection {found:.4e} s", expected * omega);
        assert!(
            (found / expected - 1.0).abs() < 0.02,
            "e = {e}: bisection {found:e} against {expected:e}"
        );
    }
}

const A: f64 = 1e-3;
const LUB_RHO: f64 = 250.0;
const ETA: f64 = 10.0;
const GAP: f64 = 0.01 * A;
/// Maxwell spring, N/m: its own bound 2√(m*/k) is 65× the explicit dashpot's.
const STIFFNESS: f64 = 1e4;

/// Whether the normal relative velocity of a lubricated pair at gap GAP holds over 1000
/// steps of Δt = `dt` under `scheme` (the engine's stage and integrator, no contact): it
/// must never grow 1000-fold and end at most at its start.
fn film_stable(scheme: NormalLubricationScheme, dt: f64) -> Result<bool, String> {
    let law = common::full_lubrication(ETA, 1e-3, STIFFNESS);
    let cell = LeesEdwardsCell {
        l: [20.0 * A; 3],
        offset: 0.0,
    };
    let (c, half) = (10.0 * A, A + 0.5 * GAP);
    let mut w = World::new(
        cell,
        vec![[c, c - half, c], [c, c + half, c]],
        vec![A, A],
        LUB_RHO,
    );
    let v0 = 1e-9 * GAP / dt;
    w.vel = vec![[0.0, v0, 0.0], [0.0, -v0, 0.0]];
    let mut stage = LubricationStage::new(law, scheme, A, 0.15 * A, LUB_RHO);
    stage.build(&w);
    let (mut disp, mut partial) = (vec![[0.0; 3]; 2], Vec::new());
    let mut loads = ParticleLoads::default();
    for _ in 0..1000 {
        // Growth by 1e3 ends the probe while the gap has moved by 1e-6 of itself (later the
        // film's ν(h) would change and the pair leave the linear regime).
        if (w.vel[0][1] - w.vel[1][1]).abs() > 2e3 * v0 {
            return Ok(false);
        }
        stage.forces(&w, dt);
        loads.force = vec![[0.0; 3]; 2];
        loads.torque = vec![[0.0; 3]; 2];
        stage.add_pair_loads(
            &w,
            LoadsMut {
                force: &mut loads.force,
                torque: &mut loads.torque,
            },
        );
        advance(&mut w, &loads, &mut disp, &mut partial, dt);
    }
    let v = (w.vel[0][1] - w.vel[1][1]).abs();
    Ok(v.is_finite() && v <= 2.0 * v0)
}

#[test]
fn explicit_lubrication_limit_is_two_m_over_nu_and_maxwell_holds_far_past_it() {
    let m_eff = 0.5 * LUB_RHO * 4.0 / 3.0 * PI * A.powi(3);
    let nu = common::full_lubrication(ETA, 1e-3, STIFFNESS)
        .lubrication
        .normal_resistance(A, GAP);
    let limit = explicit_dt_limit(m_eff, nu);
    let b = largest_stable(
        0.1 * limit,
        10.0 * limit,
        0.005,
        |dt| film_stable(NormalLubricationScheme::Explicit, dt),
        |x| format!("unstable at {x}"),
    )
    .unwrap();
    eprintln!(
        "explicit dashpot: 2m*/ν = {limit:.4e} s, bisection {:.4e} s",
        b.limit()
    );
    assert!(
        (b.limit() / limit - 1.0).abs() < 0.02,
        "{} against {limit}",
        b.limit()
    );
    for factor in [2.0, 5.0, 20.0] {
        assert!(
            film_stable(NormalLubricationScheme::Maxwell, factor * limit).unwrap(),
            "Maxwell at {factor}× 2m*/ν"
        );
        assert!(!film_stable(NormalLubricationScheme::Explicit, factor * limit).unwrap());
    }
}

/// The time-step bound of the lubrication coupling counts the explicit normal dashpot under
/// the explicit update — its pair rate 2/(2m*/ν(εa)) on top of the tangential, rolling and
/// twisting rates, times `LUBRICATED_NEIGHBOURS_AT_FLOOR` — and not under the Maxwell
/// update, which integrates it exactly. Before, the explicit update got the Maxwell update's
/// Δt and ran far past 2m*/ν (the stability map found it blew up there).
#[test]
fn explicit_rate_counts_the_normal_dashpot_only_under_the_explicit_update() {
    use rheocal::sim::coupling::Coupling;
    use rheocal::sim::lubrication_stage::LUBRICATED_NEIGHBOURS_AT_FLOOR;
    let law = common::full_lubrication(ETA, 1e-3, STIFFNESS);
    let cell = LeesEdwardsCell {
        l: [20.0 * A; 3],
        offset: 0.0,
    };
    let w = World::new(
        cell,
        vec![[5.0 * A; 3], [12.0 * A; 3]],
        vec![A, 0.8 * A],
        LUB_RHO,
    );
    let rate = |scheme| {
        let stage = LubricationStage::new(law, scheme, A, 0.15 * A, LUB_RHO);
        (stage.explicit_rate(&w), stage.explicit_terms())
    };
    let (maxwell, maxwell_terms) = rate(NormalLubricationScheme::Maxwell);
    let (explicit, explicit_terms) = rate(NormalLubricationScheme::Explicit);
    // The lightest sphere (r = 0.8 a) against its twin: m* = m/2, ν at the floor εa.
    let (r, m) = (0.8 * A, LUB_RHO * 4.0 / 3.0 * PI * (0.8 * A).powi(3));
    let nu = law.lubrication.normal_resistance(r, 1e-3 * r);
    let normal_rate = 2.0 / explicit_dt_limit(0.5 * m, nu);
    let added = (explicit - maxwell) / LUBRICATED_NEIGHBOURS_AT_FLOOR;
    assert!(
        (added / normal_rate - 1.0).abs() < 1e-12,
        "added pair rate {added} against ν/m* = {normal_rate}"
    );
    assert!(
        maxwell > 0.0 && explicit_terms.contains("normal") && !maxwell_terms.contains("normal")
    );
}
