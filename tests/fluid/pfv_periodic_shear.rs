//! Seed 000's check of the PFV coupling in the periodic shear cell: a dense suspension
//! (frictional spheres, lubrication, `examples/scenes/shear_suspension_pfv.toml` with fewer
//! grains) sheared at imposed particle pressure and viscous number reaches the same steady μ
//! and φ with the pore-pressure coupling on as with lubrication alone — the poromechanical
//! coupling is marginal in steady shear (Marzougui et al.). The cell is drained at its mean
//! (`pfv::periodic_coupling`), so the fluid's mean pressure is 0 and only the local pore
//! pressures of the non-affine volume changes act.

use crate::common::{example_scene, num, run_text, summary, tmp};
use rheocal::scene::parse;
use rheocal::sim::engine::simulation::Simulation;
use rheocal::sim::fluid::pfv::periodic_coupling::PeriodicPfvCoupling;
use std::path::Path;

/// Seeds of the ensemble: each a different random packing sheared to its own steady state.
const SEEDS: [u64; 6] = [1, 2, 3, 4, 5, 6];

/// The example scene with 100 grains over strains 2–6, seed `seed`; `wet`: with its `[pfv]`.
fn scene(seed: u64, wet: bool) -> String {
    let s = example_scene("shear_suspension_pfv.toml")
        .replace("count = 300", "count = 100")
        .replace(
            "strain = 1.0\nsteady_strain = 0.5",
            "strain = 6.0\nsteady_strain = 4.0",
        )
        .replace("seed = 1", &format!("seed = {seed}"));
    assert!(s.contains("count = 100") && s.contains("strain = 6.0") && s.contains("[pfv]"));
    if wet {
        s
    } else {
        s.split("\n[pfv]").next().unwrap().to_string() + "\n"
    }
}

/// Mean and standard error over the seeds of μ, φ and (last) P_fluid.
fn ensemble(name: &str, wet: bool) -> [(f64, f64); 3] {
    let runs: Vec<[f64; 3]> = SEEDS
        .iter()
        .map(|&seed| {
            let text = scene(seed, wet);
            let s = summary(&run_text(&tmp(&format!("{name}_{seed}")), &text, &[]));
            [num(&s, "mu"), num(&s, "phi"), num(&s, "P_fluid")]
        })
        .collect();
    let n = runs.len() as f64;
    std::array::from_fn(|k| {
        let mean = runs.iter().map(|r| r[k]).sum::<f64>() / n;
        let var = runs.iter().map(|r| (r[k] - mean).powi(2)).sum::<f64>() / (n - 1.0);
        (mean, (var / n).sqrt())
    })
}

/// Whether `a` and `b` (mean, standard error) agree within two combined standard errors.
fn agree(a: (f64, f64), b: (f64, f64)) -> bool {
    (a.0 - b.0).abs() <= 2.0 * (a.1 * a.1 + b.1 * b.1).sqrt()
}

/// Seed 000's steady check as an ensemble: six packings of 100 grains sheared over strains
/// 2–6 at Iv = 0.1 with and without PFV, compared by the means over the seeds and their
/// standard errors from the seeds' scatter. One run's own error bars do not measure this: at
/// 100 grains the seeds' steady φ scatter by 0.008–0.011 (standard deviation), five to ten
/// times the block-average error each run reports (its `window_short` flag says those bars
/// are lower bounds), so the earlier single-run comparisons (φ 0.433 ± 0.001 with PFV against
/// 0.446 ± 0.002; "3.8σ" at 300 grains) read one packing's fluctuation as an effect.
/// Measured 2026-12-25 (the same scenes through `rheocal run`): lubrication only
/// μ = 1.101 ± 0.034, φ = 0.4475 ± 0.0045; with PFV μ = 1.155 ± 0.041,
/// φ = 0.4389 ± 0.0032 — φ 0.009 lower (1.6 standard errors), μ 0.05 higher (1.0), in the
/// direction of the pore network's 8 % share of the dissipation
/// (`the_pore_network_dissipates_a_small_share_of_the_shear_power`). Δt is converged: at
/// Δt/t_c = 0.0029 (5.4e-7 s, half the PFV bound; lubrication only at the same Δt)
/// φ = 0.4412 ± 0.0025 with PFV and 0.4437 ± 0.0041 without. About 12 min (the six PFV runs).
#[test]
#[ignore = "long (~12 min): the seed ensemble of seed 000's steady check"]
fn suspension_shear_with_pfv_reaches_the_lubrication_only_mu_and_phi() {
    let dry = ensemble("pfv_periodic_dry", false);
    let wet = ensemble("pfv_periodic_wet", true);
    eprintln!(
        "lubrication only: μ = {:.4} ± {:.4}, φ = {:.4} ± {:.4}; with PFV: μ = {:.4} ± {:.4}, \
         φ = {:.4} ± {:.4}, P_fluid = {:.3} ± {:.3} Pa (means over {} seeds, standard errors)",
        dry[0].0,
        dry[0].1,
        dry[1].0,
        dry[1].1,
        wet[0].0,
        wet[0].1,
        wet[1].0,
        wet[1].1,
        wet[2].0,
        wet[2].1,
        SEEDS.len()
    );
    assert!(agree(wet[0], dry[0]), "μ: {wet:?} vs {dry:?}");
    assert!(agree(wet[1], dry[1]), "φ: {wet:?} vs {dry:?}");
    // Drained at the mean: the pore pressures' part is their stresslet on the grains, a
    // small part of P (measured −0.78 Pa at P = 100 Pa); none without PFV.
    assert!(wet[2].0.abs() < 0.05 * 100.0, "P_fluid = {:?}", wet[2]);
    assert_eq!(dry[2], (0.0, 0.0));
}

/// How much of the shear power the pore network dissipates: in steady shear the input
/// τ γ̇ V is dissipated by the contacts, the films and the pore network, whose share is
/// −Σ_i p_i dV_i/dt = Σ_throats K (Δp)² (the fluid forces' power to within a few per cent,
/// `the_fluid_forces_dissipate_what_the_pore_network_dissipates`). 100 grains, strains
/// 1.5–3, 75 instants. Measured 2026-12-25: 8.5 % at Iv = 0.01 (η = 0.1 Pa·s), 8.1 % at
/// Iv = 0.1, 7.0 % at Iv = 0.3 — a small share, beside the lubrication's (about 30 % of
/// the stress at Iv = 0.1) and the contacts'. About 1 min per viscous number.
#[test]
#[ignore = "long (~1 min per viscous number): the pore network's share of the dissipation"]
fn the_pore_network_dissipates_a_small_share_of_the_shear_power() {
    for (iv, eta) in [(0.01, 0.1), (0.1, 1.0), (0.3, 1.0)] {
        let text = example_scene("shear_suspension_pfv.toml")
            .replace("count = 300", "count = 100")
            .replace("viscous_number = 0.1 ", &format!("viscous_number = {iv} "))
            .replace("viscosity = 1.0 ", &format!("viscosity = {eta} "));
        assert!(text.contains(&format!("viscous_number = {iv} ")));
        let scene = parse(&text, "pfv.toml", Path::new(".")).expect("the example parses");
        let mut sim = Simulation::new(scene.params()).expect("a simulation");
        sim.prepare().expect("prepared");
        sim.run_shear(1.5, 0.5, &mut |_| {}).expect("sheared");
        let (mut dissipated, mut input) = (0.0, 0.0);
        for _ in 0..75 {
            let mut tau = 0.0;
            sim.run_shear(0.02, 0.02, &mut |s| {
                let t = s.stress();
                tau = -0.5 * (t[0][1] + t[1][0]);
            })
            .expect("sheared");
            let pfv = sim
                .coupling("pfv")
                .and_then(|c| c.as_any())
                .and_then(|a| a.downcast_ref::<PeriodicPfvCoupling>())
                .expect("the PFV coupling");
            dissipated -= pfv
                .pressures()
                .iter()
                .zip(pfv.volume_rates())
                .map(|(p, q)| p * q)
                .sum::<f64>();
            let w = sim.world();
            input += tau * w.shear_rate * w.cell.volume();
        }
        let share = dissipated / input;
        eprintln!("Iv = {iv}: the pore network dissipates {share:.3} of the shear power");
        assert!(share > 0.0 && share < 0.2, "Iv = {iv}: {share}");
    }
}
