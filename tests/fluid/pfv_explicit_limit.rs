//! The stability limit of the explicit PFV coupling where it fails: the pore pressures follow
//! the grains' velocities of the step, a damping F = −C v on all grains at once, stable for
//! Δt ≤ 2/λ_max(M⁻¹C). `PfvCoupling` finds λ_max by power iteration on each new mesh and
//! refuses a Δt over 2/λ with a one-line error; `probe_timestep` runs past it. On the
//! consolidation packing of `pfv_consolidation` (300 grains, η = 0.1 Pa·s, a step of 200 Pa on
//! 1 kPa), 0.9 × 2/λ consolidates as at a small Δt, and 1.1 × 2/λ does not.

use super::pfv_consolidation::{pfv, prepared, top_y, P0, STEP};
use rheocal::sim::engine::simulation::Simulation;

/// 2/λ of the prepared packing's first mesh, s.
fn limit() -> f64 {
    let mut probe = prepared(300, true);
    probe.load_top_wall(P0, 1).expect("one step");
    let rate = pfv(&probe).damping_rate();
    assert!(rate > 0.0 && rate.is_finite(), "λ = {rate}");
    2.0 / rate
}

/// The settlement (m) after `time` s under the load step, and the largest |mean pore pressure|
/// (Pa) seen at the ends of its chunks of about 200 steps, or the run's error.
fn consolidate(sim: &mut Simulation, time: f64) -> Result<(f64, f64), String> {
    let top0 = top_y(sim);
    let steps = (time / sim.timestep()).round() as u64;
    let mut p_max: f64 = 0.0;
    let mut done = 0;
    while done < steps {
        let n = (steps - done).min(200);
        sim.load_top_wall(P0 + STEP, n).map_err(|e| e.to_string())?;
        done += n;
        let p = pfv(sim).pressures();
        p_max = p_max.max((p.iter().sum::<f64>() / p.len() as f64).abs());
    }
    Ok((top0 - top_y(sim), p_max))
}

/// Measured on 2026-12-24 (limit 2/λ = 2.92e-6 s, 2.6 times the contact Δt; 5.3 ms ≈ 2.7
/// H²/c_v of the layer): at the contact Δt the step settles the layer by 0.7 µm with a mean
/// pore pressure under Δσ; at 0.9 × the limit it stays bounded, 1.13 µm with p̄ under Δσ, but
/// 1.6 times the settlement at the contact Δt (the fastest damping mode, at λΔt = 1.8, decays
/// by alternating in sign: stable, not accurate — accuracy wants Δt well under the limit); at
/// 1.1 × the mean pressure rose to 4.7 Δσ and the layer settled by 110 µm, 150 times the
/// drained settlement. So the bound is sharp to ±10 %, and a run at 1.1 × is refused with the
/// fix named.
#[test]
fn the_explicit_coupling_is_stable_under_its_limit_and_refused_over_it() {
    let lim = limit();
    let time = 1800.0 * lim;
    let run = |f: Option<f64>, probe: bool| {
        let mut sim = prepared(300, true);
        match (f, probe) {
            (None, _) => {}
            (Some(f), true) => sim.probe_timestep(f * lim).expect("probe Δt"),
            (Some(f), false) => sim.set_timestep(f * lim).expect("Δt"),
        }
        consolidate(&mut sim, time)
    };
    let reference = run(None, false).expect("the contact Δt runs");
    let under = run(Some(0.9), false).expect("0.9 × the limit runs");
    println!(
        "2/λ = {lim:.4e} s: settlement {:.3e} m at the contact Δt, {:.3e} m at 0.9×; largest |p̄| {:.1} and {:.1} Pa",
        reference.0, under.0, reference.1, under.1
    );
    assert!(reference.0 > 0.0 && reference.1 < STEP, "{reference:?}");
    assert!(
        under.0 > 0.0 && under.0 < 2.0 * reference.0 && under.1 < STEP,
        "0.9 × the limit: {under:?} against {reference:?}"
    );
    let refused = run(Some(1.1), false).expect_err("1.1 × the limit is refused");
    assert!(
        refused.contains("stability limit") && refused.contains("run.timestep_fraction"),
        "{refused}"
    );
    let over = run(Some(1.1), true).expect("a probed Δt runs");
    println!(
        "1.1×, probed: settlement {:.3e} m, largest |p̄| {:.1} Pa",
        over.0, over.1
    );
    assert!(
        over.0 > 10.0 * reference.0 || over.1 > 2.0 * STEP,
        "1.1 × the limit stayed physical: {over:?} against {reference:?}"
    );
}
