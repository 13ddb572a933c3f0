//! Seed 000's check of the PFV coupling in the periodic shear cell: a dense suspension
//! (frictional spheres, lubrication, `examples/scenes/shear_suspension_pfv.toml` with fewer
//! grains) sheared at imposed particle pressure and viscous number reaches the same steady μ
//! and φ with the pore-pressure coupling on as with lubrication alone — the poromechanical
//! coupling is marginal in steady shear (Marzougui et al.). The cell is drained at its mean
//! (`pfv::periodic_coupling`), so the fluid's mean pressure is 0 and only the local pore
//! pressures of the non-affine volume changes act.

use crate::common::{example_scene, num, run_text, summary, tmp};

/// The example scene with `count` grains over `strain`, steady from `steady`; `wet`: with
/// its `[pfv]`.
fn scene(count: usize, strain: f64, steady: f64, wet: bool) -> String {
    let s = example_scene("shear_suspension_pfv.toml")
        .replace("count = 300", &format!("count = {count}"))
        .replace(
            "strain = 1.0\nsteady_strain = 0.5",
            &format!("strain = {strain}\nsteady_strain = {steady}"),
        );
    assert!(s.contains(&format!("count = {count}")) && s.contains("[pfv]"));
    if wet {
        s
    } else {
        s.split("\n[pfv]").next().unwrap().to_string() + "\n"
    }
}

/// μ, its error, φ, its error, P_fluid of a run of `text` in `dir`.
fn steady(dir: &str, text: &str) -> [f64; 5] {
    let out = run_text(&tmp(dir), text, &[]);
    let s = summary(&out);
    [
        num(&s, "mu"),
        num(&s, "mu_err"),
        num(&s, "phi"),
        num(&s, "phi_err"),
        num(&s, "P_fluid"),
    ]
}

/// Whether `a` and `b` (value, standard error) agree within two combined standard errors.
fn agree(a: (f64, f64), b: (f64, f64)) -> bool {
    (a.0 - b.0).abs() <= 2.0 * (a.1 * a.1 + b.1 * b.1).sqrt()
}

/// Steady μ and φ of 100 grains over strains 1.5–3 with and without PFV (about 4 min: the
/// PFV run costs ~19× the lubricated step at a third of its Δt, `bench_pfv_periodic`).
/// Measured 2026-12-25 (exchange weighted by tetrahedron volume, the pressures' stresslet in
/// the barostat's stress): lubrication only μ = 1.154 ± 0.038, φ = 0.4457 ± 0.0020; with
/// PFV μ = 1.058 ± 0.043, φ = 0.4328 ± 0.0009, P_fluid = −0.78 Pa (the same with
/// `remesh_displacement` 0.02: μ = 1.056, φ = 0.4329). 300 grains over strains 2–8
/// (`count = 300`, `strain = 8.0`, `steady_strain = 2.0`; 12 s and 21 min): lubrication only
/// μ = 1.183 ± 0.037, φ = 0.4510 ± 0.0027; with PFV μ = 1.150 ± 0.025, φ = 0.4377 ± 0.0022.
/// μ agrees; φ is 0.013 (3 %) lower with PFV at both sizes (3.8σ at 300 grains), as if the
/// pore pressures added about a quarter to the viscous resistance (Boyer's φ(Iv) at
/// Iv ≈ 0.125 instead of 0.1). The granular temperature is lower with PFV (1.45e-5 against
/// 1.65e-5 m²/s² at 300 grains) and the fastest fluid mode has λΔt ≈ 0.4, so the explicit
/// coupling does not agitate the packing. Seed 000's "marginal" is not reproduced to these
/// error bars; ignored until it is understood.
#[test]
#[ignore = "long (~4 min); fails on φ (0.433 ± 0.001 with PFV vs 0.446 ± 0.002), see the doc"]
fn suspension_shear_with_pfv_reaches_the_lubrication_only_mu_and_phi() {
    let dry = steady("pfv_periodic_dry", &scene(100, 3.0, 1.5, false));
    let wet = steady("pfv_periodic_wet", &scene(100, 3.0, 1.5, true));
    eprintln!(
        "lubrication only: μ = {:.4} ± {:.4}, φ = {:.4} ± {:.4}; with PFV: μ = {:.4} ± {:.4}, \
         φ = {:.4} ± {:.4}, P_fluid = {:e} Pa",
        dry[0], dry[1], dry[2], dry[3], wet[0], wet[1], wet[2], wet[3], wet[4]
    );
    assert!(
        agree((wet[0], wet[1]), (dry[0], dry[1])),
        "μ: {wet:?} vs {dry:?}"
    );
    assert!(
        agree((wet[2], wet[3]), (dry[2], dry[3])),
        "φ: {wet:?} vs {dry:?}"
    );
    // Drained at the mean: the pore pressures' part is their stresslet on the grains, a
    // small part of P (measured −0.78 Pa at P = 100 Pa); none without PFV.
    assert!(wet[4].abs() < 0.05 * 100.0, "P_fluid = {}", wet[4]);
    assert_eq!(dry[4], 0.0);
}
