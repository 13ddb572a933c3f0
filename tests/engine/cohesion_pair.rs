//! Two-particle cohesion tests through the pair kernel (`sim::forces::pair_forces`): the
//! quasi-static JKR pull test (largest tension = F_po = 1.5 π Γ R*, laws.md §11), the JKR
//! hysteresis loop (snap-in at contact, snap-off at δ_c < 0), and SJKR F = k·A in the kernel.

use crate::dem_support;

use rheocal::sim::contact::{ContactModel, Jkr};
use rheocal::sim::forces::{pair_forces, ContactSums};
use rheocal::sim::loads::ParticleLoads;
use rheocal::sim::neighbour::PairList;
use rheocal::sim::world::World;
use rheocal::sim::*;

const D: f64 = 1e-3;
const RHO: f64 = 2500.0;
/// Γ, J/m², and a soft Hertz material so that the JKR length scales are resolvable.
const GAMMA: f64 = 0.1;
const YOUNG: f64 = 1e7;
const POISSON: f64 = 0.3;

fn contact(cohesion: CohesionModel) -> ContactParams {
    ContactParams {
        model: ElasticModel::HertzMindlin {
            youngs_modulus: YOUNG,
            poisson_ratio: POISSON,
        },
        // e = 1: no normal dashpot, the contact force is a function of the overlap alone.
        restitution: 1.0,
        friction: 0.5,
        rolling_friction: 0.0,
        cohesion: Some(CohesionParams {
            model: cohesion,
            pairs: None,
        }),
        species: None,
    }
}

fn jkr_model() -> (ContactModel, Jkr) {
    let m = ContactModel::new(&contact(CohesionModel::Jkr {
        work_of_adhesion: GAMMA,
    }))
    .unwrap();
    let j = match &m {
        ContactModel::HertzJkr(c) => c.cohesion,
        other => panic!("expected the Hertz+JKR kernel, got {other:?}"),
    };
    (m, j)
}

/// Normal force on particle 1 along +x (repulsive positive) at centre distance `x` after one
/// kernel pass; the pair's slot keeps its bond state across calls.
fn force_at(model: &ContactModel, w: &mut World, list: &mut PairList, x: f64) -> f64 {
    w.pos[1] = [w.pos[0][0] + x, w.pos[0][1], w.pos[0][2]];
    let mut partial: Vec<ContactSums> = Vec::new();
    let mut loads = ParticleLoads::default();
    rheocal::with_contact_law!(*model, law => pair_forces(&law, w, list, &mut loads, &mut partial, 1e-7, true));
    // The pair's force is on i = 0 (n from 1 to 0 = −x): the force on 1 along +x is +slot.force[0]·(−1)·(−1).
    -list.force[0][0]
}

fn pair() -> (World, PairList) {
    let c = 10.0 * D;
    let w = dem_support::pair_world(D, 20.0, RHO, [[c, c, c], [c + D, c, c]]);
    let mut list = PairList::new(0.1 * D, false);
    list.build(&w);
    assert_eq!(list.len(), 1);
    (w, list)
}

#[test]
fn quasi_static_pull_reproduces_the_jkr_pull_off_force_within_one_percent() {
    let (model, jkr) = jkr_model();
    let (mut w, mut list) = pair();
    let r_eff = 0.25 * D;
    let f_po = 1.5 * std::f64::consts::PI * GAMMA * r_eff;
    assert!((jkr.pull_off_force(r_eff) / f_po - 1.0).abs() < 1e-14);
    // Particle 0 held; particle 1 (mass m) pulled by a slowly rising external load F(t)
    // (load control) with a viscous drag c·v keeping it quasi-static.
    let m = RHO * std::f64::consts::PI / 6.0 * D.powi(3);
    let k_contact = 2.0 * jkr.e_star * jkr.zero_load_radius(r_eff);
    let omega = (k_contact / m).sqrt();
    let drag = m * omega; // damping ratio 1/2
    let dt = 0.02 / omega;
    let ramp_time = 2000.0 * 2.0 * std::f64::consts::PI / omega;
    let load_rate = 1.2 * f_po / ramp_time;
    let a0 = jkr.zero_load_radius(r_eff);
    let mut x = D - jkr.overlap_at_radius(a0, r_eff); // start at zero load, in contact
    let mut v = 0.0;
    let (mut max_tension, mut load_at_break, mut t) = (0.0f64, f64::NAN, 0.0);
    let mut f = force_at(&model, &mut w, &mut list, x);
    while t < ramp_time {
        let load = load_rate * t;
        v += (f + load - drag * v) / m * dt;
        x += v * dt;
        t += dt;
        f = force_at(&model, &mut w, &mut list, x);
        max_tension = max_tension.max(-f);
        if f == 0.0 {
            load_at_break = load;
            break;
        }
    }
    eprintln!(
        "JKR pull: largest tension / F_po = {:.5}, load at break / F_po = {:.5}",
        max_tension / f_po,
        load_at_break / f_po
    );
    assert!(
        (max_tension / f_po - 1.0).abs() < 0.01,
        "largest tension {max_tension:e} N vs F_po {f_po:e} N"
    );
    // The bond broke, under a load just above F_po (the load-controlled instability).
    assert!(
        load_at_break >= 0.99 * f_po && load_at_break < 1.05 * f_po,
        "broke at {load_at_break:e} N, F_po {f_po:e} N"
    );
}

#[test]
fn jkr_hysteresis_loop_snap_in_at_contact_snap_off_past_it() {
    let (model, jkr) = jkr_model();
    let (mut w, mut list) = pair();
    let r_eff = 0.25 * D;
    let dc = jkr.pull_off_distance(r_eff);
    let f_po = jkr.pull_off_force(r_eff);
    let steps = 400;
    let delta_max = 2.0 * dc;
    // Approach from δ = −2 δ_c to δ_max, then retreat to −2 δ_c, quasi-statically.
    let path: Vec<f64> = (0..=steps)
        .map(|k| -2.0 * dc + (delta_max + 2.0 * dc) * k as f64 / steps as f64)
        .chain((0..=steps).map(|k| delta_max - (delta_max + 2.0 * dc) * k as f64 / steps as f64))
        .collect();
    let mut loop_work = 0.0;
    let mut last: Option<(f64, f64)> = None;
    for (k, &delta) in path.iter().enumerate() {
        let f = force_at(&model, &mut w, &mut list, D - delta);
        // The overlap the kernel saw (positions round off; the JKR curve is steep near δ_c).
        let delta = D - (w.pos[1][0] - w.pos[0][0]);
        let approaching = k <= steps;
        if approaching && delta < 0.0 {
            assert_eq!(f, 0.0, "no force before first contact (δ = {delta:e})");
        }
        if delta >= 0.0 || (!approaching && delta > -dc) {
            // In contact or bonded: the JKR curve.
            let expect = jkr.normal_force(delta, r_eff);
            assert!(
                (f - expect).abs() < 1e-9 * f_po,
                "δ {delta:e}: F {f:e} vs JKR {expect:e}"
            );
            assert!(f != 0.0);
        }
        if !approaching && delta < -dc {
            assert_eq!(f, 0.0, "bond broken past δ_c (δ = {delta:e})");
        }
        if let Some((d0, f0)) = last {
            loop_work += 0.5 * (f + f0) * (delta - d0);
        }
        last = Some((delta, f));
    }
    // Snap-in force at contact: F(a(0)) = −(4/3) π Γ R* = −(8/9) F_po (a(0)³ = 2π Γ R*²/E*).
    let snap_in = jkr.normal_force(0.0, r_eff);
    assert!(
        (snap_in / (-8.0 / 9.0 * f_po) - 1.0).abs() < 1e-9,
        "{snap_in:e}"
    );
    // The loop dissipates the work of the bonded stretch: ∮ F dδ = −∫_{δc}^0 F dδ > 0 per cycle
    // (path integral in δ; F < 0 there), ≈ the area under the tensile branch past contact.
    let n = 2000;
    let branch: f64 = (0..n)
        .map(|k| {
            let d = -dc * (1.0 - (k as f64 + 0.5) / n as f64);
            jkr.normal_force(d, r_eff) * dc / n as f64
        })
        .sum();
    assert!(loop_work > 0.0);
    assert!(
        (loop_work / -branch - 1.0).abs() < 0.05,
        "loop work {loop_work:e} J vs tensile-branch work {:e} J",
        -branch
    );
}

#[test]
fn sjkr_in_the_kernel_is_k_times_the_intersection_area_and_only_while_overlapping() {
    let k = 3e5;
    let m = ContactModel::new(&contact(CohesionModel::Sjkr { energy_density: k })).unwrap();
    let dry = ContactModel::new(&ContactParams {
        cohesion: None,
        ..contact(CohesionModel::Sjkr { energy_density: k })
    })
    .unwrap();
    let (mut w, mut list) = pair();
    let (mut wd, mut ld) = pair();
    let delta = 1e-5;
    let f = force_at(&m, &mut w, &mut list, D - delta);
    let f_dry = force_at(&dry, &mut wd, &mut ld, D - delta);
    // laws.md §11 (equal spheres): A = π(Rδ − δ²/4).
    let area = std::f64::consts::PI * (0.5 * D * delta - 0.25 * delta * delta);
    assert!(
        ((f_dry - f) / (k * area) - 1.0).abs() < 1e-9,
        "cohesion {:e} vs kA {:e}",
        f_dry - f,
        k * area
    );
    // No bond past contact: zero force just apart, although the pair was touching.
    assert_eq!(force_at(&m, &mut w, &mut list, D + 1e-9), 0.0);
}
