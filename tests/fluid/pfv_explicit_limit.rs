//! The stability limit of the explicit PFV coupling where it fails: the pore pressures follow
//! the grains' velocities of the step, a damping F = −C v on all grains at once, stable for
//! Δt ≤ 2/λ_max(M⁻¹C) alone. `PfvCoupling` finds λ_max by power iteration on each new mesh and
//! refuses a Δt over `COUPLING_DT_SAFETY` × 2/λ with a one-line error; `probe_timestep` runs
//! past it. On the thin consolidation packing of `pfv_consolidation` (300 grains, a step of 200 Pa
//! on 1 kPa) with η = `ETA`: 0.9 × the accepted limit consolidates as at the contact Δt, 1.1 ×
//! is refused, and 2/λ itself (probed) does not consolidate.

use super::pfv_consolidation::{pfv, prepared_with, top_y, P0, STEP};
use rheocal::sim::engine::simulation::Simulation;
use rheocal::sim::step::coupling::COUPLING_DT_SAFETY;

/// The fluid's viscosity, Pa·s: λ ∝ η, and at η = 1 the limit is near twice the contact Δt.
/// (With the consolidation test's 0.1 Pa·s it was 2.6 times the contact Δt while the pore
/// mesh had no-flux x and z faces — the sealed pores against them were the stiffest mode — and
/// is 22 times since the mesh is periodic in x and z, above the contact bound 0.2 t_c that
/// `set_timestep` accepts.)
const ETA: f64 = 1.0;

fn prepared(count: usize, _wet: bool) -> Simulation {
    prepared_with(count, Some(ETA))
}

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

/// Measured on 2026-12-25 (2/λ = 2.48e-6 s, 2.2 times the contact Δt, on the pore mesh
/// periodic in x and z): at the contact Δt the step settles the layer by 0.60 µm with a mean
/// pore pressure under Δσ; probed at 0.3, 0.5, 0.7 and 0.8 × 2/λ the same 0.60 µm and
/// p̄ ≤ 160 Pa, at 0.9 × 4.6–5.7 µm and p̄ = 220–340 Pa, at 1.0 × 18–26 µm and p̄ ≈ 1.9 kPa. The
/// contact springs share the step, so the scheme fails between 0.8 and 0.9 × 2/λ, and the
/// coupling accepts Δt ≤ `COUPLING_DT_SAFETY` (0.8) × 2/λ. (Session 14, on the box mesh with
/// no-flux x and z faces at η = 0.1 Pa·s: 2/λ = 2.92e-6 s, 0.9 × bounded, 1.1 × not; on the
/// periodic mesh the sealed pores against those faces are gone, and at η = 0.1 the limit is
/// over the contact bound 0.2 t_c that `set_timestep` accepts.)
#[test]
fn the_explicit_coupling_is_stable_under_its_limit_and_refused_over_it() {
    let lim = COUPLING_DT_SAFETY * limit();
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
        "{COUPLING_DT_SAFETY} × 2/λ = {lim:.4e} s: settlement {:.3e} m at the contact Δt, {:.3e} m at 0.9×; largest |p̄| {:.1} and {:.1} Pa",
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
    let over = run(Some(1.1 / COUPLING_DT_SAFETY), true).expect("a probed Δt runs");
    println!(
        "1.1 × 2/λ, probed: settlement {:.3e} m, largest |p̄| {:.1} Pa",
        over.0, over.1
    );
    assert!(
        over.0 > 10.0 * reference.0 || over.1 > 2.0 * STEP,
        "1.1 × 2/λ stayed physical: {over:?} against {reference:?}"
    );
}
