//! Two spheres pushed together by a constant force through the engine's own lubrication
//! stage (pair list, Maxwell history, kernel, per-particle loads) and integrator
//! (`integrate::advance`): the fluid gap must follow the Reynolds squeeze film of seed 000 eq. 3,
//! F = (3/2) π η a² (−u̇)/u ⇒ u(t) = u₀ exp(−2F t/(3π η a²)), to 1 %, at a step where the
//! explicit dashpot F = ν(h)·vn diverges once the gap falls below (3/2)πηa²Δt/(2m*).

use crate::common;
use rheocal::sim::cell::LeesEdwardsCell;
use rheocal::sim::contact::maxwell::explicit_dt_limit;
use rheocal::sim::coupling::LoadsMut;
use rheocal::sim::integrate::advance;
use rheocal::sim::loads::ParticleLoads;
use rheocal::sim::lubrication_stage::LubricationStage;
use rheocal::sim::world::World;
use rheocal::sim::NormalLubricationScheme;
use std::f64::consts::PI;

const A: f64 = 1e-3;
/// A light grain: the inertial correction m* ü/F to the quasi-steady film stays below 0.3 %.
const RHO: f64 = 250.0;
const ETA: f64 = 1.0;
const FORCE: f64 = 1e-3;
/// Initial and final fluid gaps, m (0.1 a and 0.005 a).
const U0: f64 = 0.1 * A;
const U_END: f64 = 0.005 * A;
/// Roughness ε (the floor ε a = 1e-6 m stays below every gap reached).
const ROUGHNESS: f64 = 1e-3;
/// Maxwell spring, N/m (its explicit bound 2√(m*/k) = 1.4e-5 s is above Δt).
const STIFFNESS: f64 = 1e4;
const DT: f64 = 5e-6;

fn squeeze_film(t: f64) -> f64 {
    U0 * (-2.0 * FORCE * t / (3.0 * PI * ETA * A * A)).exp()
}

fn nu(u: f64) -> f64 {
    1.5 * PI * ETA * A * A / u
}

/// Run the pair under the constant force; returns (time, fluid gap) after each step, stopping
/// early if the motion turns non-finite.
fn squeeze(scheme: NormalLubricationScheme, steps: usize) -> Vec<(f64, f64)> {
    let law = common::full_lubrication(ETA, ROUGHNESS, STIFFNESS);
    let spring = match scheme {
        NormalLubricationScheme::Maxwell => FORCE / STIFFNESS,
        NormalLubricationScheme::Explicit => 0.0,
    };
    let h0 = U0 - spring;
    let cell = LeesEdwardsCell {
        l: [20.0 * A; 3],
        offset: 0.0,
    };
    let c = 10.0 * A;
    let half = A + 0.5 * h0;
    let mut w = World::new(
        cell,
        vec![[c, c - half, c], [c, c + half, c]],
        vec![A, A],
        RHO,
    );
    let m = 1.0 / w.inv_mass[0];
    // Start on the quasi-steady film: each sphere moves in at half the closing rate F/ν(u₀).
    let v = 0.5 * FORCE / nu(U0);
    w.vel = vec![[0.0, v, 0.0], [0.0, -v, 0.0]];
    let mut stage = LubricationStage::new(law, scheme, A, 0.15 * A, RHO);
    stage.build(&w);
    assert_eq!(stage.list.len(), 1);
    // The Maxwell element already carries F (along n, apart).
    stage.list.normal[0] = FORCE;
    let (mut disp, mut partial) = (vec![[0.0; 3]; 2], Vec::new());
    let mut loads = ParticleLoads::default();
    let mut out = Vec::with_capacity(steps);
    for k in 0..steps {
        stage.forces(&w, DT);
        loads.force = vec![[0.0; 3]; 2];
        loads.torque = vec![[0.0; 3]; 2];
        stage.add_pair_loads(
            &w,
            LoadsMut {
                force: &mut loads.force,
                torque: &mut loads.torque,
            },
        );
        // The constant external force: its kick F Δt/m on each sphere, towards the other, in
        // the same leapfrog step as the lubrication force (before the drift).
        w.vel[0][1] += FORCE * DT / m;
        w.vel[1][1] -= FORCE * DT / m;
        // The spheres never touch: the lubrication loads are all the loads.
        advance(&mut w, &loads, &mut disp, &mut partial, DT);
        let h = w.pos[1][1] - w.pos[0][1] - 2.0 * A;
        let f = stage.list.normal[0];
        let u = match scheme {
            NormalLubricationScheme::Maxwell => h + f / STIFFNESS,
            NormalLubricationScheme::Explicit => h,
        };
        if !u.is_finite() {
            break;
        }
        out.push(((k + 1) as f64 * DT, u));
    }
    out
}

fn worst_error(run: &[(f64, f64)]) -> f64 {
    run.iter()
        .map(|&(t, u)| (u / squeeze_film(t) - 1.0).abs())
        .fold(0.0, f64::max)
}

#[test]
fn maxwell_pair_follows_the_reynolds_squeeze_film_where_the_explicit_dashpot_diverges() {
    let t_end = 1.5 * PI * ETA * A * A / FORCE * (U0 / U_END).ln();
    let steps = (t_end / DT).round() as usize;
    let m_eff = 0.5 * RHO * 4.0 / 3.0 * PI * A.powi(3);
    // The explicit bound 2m*/ν(u) falls below Δt at u = 0.0225 a, inside the run.
    let u_unstable = 1.5 * PI * ETA * A * A * DT / (2.0 * m_eff);
    assert!((explicit_dt_limit(m_eff, nu(u_unstable)) / DT - 1.0).abs() < 1e-12);
    assert!(u_unstable > U_END && u_unstable < U0);

    let maxwell = squeeze(NormalLubricationScheme::Maxwell, steps);
    assert_eq!(maxwell.len(), steps);
    let err = worst_error(&maxwell);
    let (t_last, u_last) = *maxwell.last().unwrap();
    eprintln!(
        "squeeze film, {steps} steps of {DT:e} s: explicit limit 2m*/ν reached at u = {:.2e} a; \
         Maxwell worst gap error {err:.2e}, final u = {:.4e} a (analytic {:.4e} a)",
        u_unstable / A,
        u_last / A,
        squeeze_film(t_last) / A
    );
    assert!(err < 1e-2, "Maxwell squeeze film off by {err}");
    assert!((u_last / U_END - 1.0).abs() < 1e-2);

    // Forward Euler on the same pair: on the film while Δt < 2m*/ν(u), then it diverges.
    let explicit = squeeze(NormalLubricationScheme::Explicit, steps);
    let still_stable = explicit
        .iter()
        .take_while(|(_, u)| *u > 1.5 * u_unstable)
        .cloned()
        .collect::<Vec<_>>();
    assert!(still_stable.len() > steps / 4 && worst_error(&still_stable) < 2e-2);
    let diverged = explicit.len() < steps || worst_error(&explicit) > 1.0;
    eprintln!(
        "explicit: {} finite steps of {steps}, worst gap error {:.2e}",
        explicit.len(),
        worst_error(&explicit)
    );
    assert!(
        diverged,
        "the explicit dashpot should diverge below u = {u_unstable:e}"
    );
}
