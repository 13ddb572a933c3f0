//! η_s(φ) of a dense viscous suspension from imposed-volume runs (issue 6;
//! examples/scenes/shear_suspension_volume.toml, lubricated frictional spheres at γ̇ = 10/s):
//! the normalised shear viscosity η_s = τ/(η_f γ̇) rises steeply towards the jamming fraction
//! and is fitted by Krieger–Dougherty (1 − φ/φm)^(−[η]φm) (laws.md §6).
//!
//! The band on the fitted φm: above the densest φ sampled (the divergence lies beyond the
//! data) and below random close packing of frictionless spheres, 0.64 monodisperse and
//! ≈ 0.66 for these ±20 % sizes, which no jamming point of frictional grains exceeds; the
//! literature values quoted in laws.md §6 (KD φm 0.58–0.64, Boyer 0.585) sit inside it.
//!
//! The one-body Stokes drag (`fluid.drag = "stokes"`) adds the resistance of every sphere's
//! non-affine motion: at φ = 0.5 it must raise η_s, the reason a user has to say which physics
//! they compare.
//!
//! CI-sized: 128 spheres, φ = 0.45, 0.50, 0.55, strain 2 averaged from 0.8, with kn = 3e3 N/m
//! instead of the scene's 1e4 (κ = kn/(P d) ≥ 1e3 still at P ≲ 3 kPa, φ ≤ 0.55; the step is
//! then the lubrication's, 1.8 times the contact's at 1e4). The five-point curve of
//! sweep_suspension_volume.toml is the `#[ignore]`d test.

use crate::common;
use common::{example_params, fit_points, shear_steady, FitSpec};
use rheocal::measure::suspension::suspension_numbers;
use rheocal::measure::Estimate;
use rheocal::sim::stokes_drag::StokesDrag;
use rheocal::sim::{ElasticModel, Target};
use rheocal_calibrate::report::FitReport;

/// Band on the Krieger–Dougherty φm (module doc): the densest φ sampled … RCP of ±20 % spheres.
const PHI_M_BAND: (f64, f64) = (0.55, 0.66);

/// Normal spring stiffness of the CI runs, N/m (module doc).
const CI_STIFFNESS: f64 = 3e3;

/// Steady η_s (and η_n) at solid fraction `phi`; `kn` replaces the scene's spring if given.
fn run(
    phi: f64,
    count: usize,
    (strain, steady): (f64, f64),
    kn: Option<f64>,
    drag: bool,
) -> (Estimate, Estimate) {
    let mut p = example_params("shear_suspension_volume.toml");
    if let (Some(k), ElasticModel::Linear { kn, .. }) = (kn, &mut p.contact.model) {
        *kn = k;
    }
    p.control.target = Target::SolidFraction(phi);
    p.particles.count = count;
    p.run.strain = strain;
    p.run.threads = 1;
    let s = p.suspension.as_mut().expect("a suspension scene");
    let eta = s.lubrication.unwrap().viscosity;
    s.drag = drag.then_some(StokesDrag { viscosity: eta });
    let sheared = shear_steady(&p, steady);
    let r = &sheared.rheology;
    let n = suspension_numbers(r, sheared.grains, eta);
    eprintln!(
        "φ {phi} (drag {drag}): η_s {:.2} ± {:.2}, η_n {:.2} ± {:.2}, μ {:.3}, St {:.3}, Δt {:.2e} s; τ parts contact {:.3}, lub normal {:.3}, lub shear {:.3}",
        n.eta_s.value,
        n.eta_s.err,
        n.eta_n.value,
        n.eta_n.err,
        r.mu.value,
        n.stokes_number,
        sheared.sim.timestep(),
        r.tau_contact.value / r.shear_stress.value,
        r.tau_lub_normal.value / r.shear_stress.value,
        r.tau_lub_shear.value / r.shear_stress.value,
    );
    (n.eta_s, n.eta_n)
}

/// Fit `law` (with `free` optional parameters freed, `fixed` held) to (φ, η_s ± err).
fn fit(
    law: &str,
    free: &[&str],
    fixed: &[(&str, f64)],
    phi: &[f64],
    eta: &[Estimate],
) -> FitReport {
    let v: Vec<f64> = eta.iter().map(|e| e.value).collect();
    let e: Vec<f64> = eta.iter().map(|e| e.err).collect();
    let spec = FitSpec {
        freed: free,
        fixed,
        ..FitSpec::new(law)
    };
    fit_points(&spec, ("phi", phi), ("eta_s", &v, &e))
}

/// η_s rises with φ at every step (by more than twice the error of the difference).
fn assert_increasing(phi: &[f64], eta: &[Estimate]) {
    for k in 1..eta.len() {
        let d = eta[k].value - eta[k - 1].value;
        let e = eta[k].err.hypot(eta[k - 1].err);
        assert!(
            d > 2.0 * e,
            "η_s({}) − η_s({}) = {d} ± {e}",
            phi[k],
            phi[k - 1]
        );
    }
}

fn phi_m(rep: &FitReport) -> f64 {
    rep.param("phi_m").unwrap().value
}

#[test]
fn ci_shear_viscosity_diverges_towards_a_plausible_jamming_fraction() {
    let phi = [0.45, 0.50, 0.55];
    let ci = |phi, drag| run(phi, 128, (2.0, 0.8), Some(CI_STIFFNESS), drag).0;
    let eta: Vec<Estimate> = phi.iter().map(|&f| ci(f, false)).collect();
    assert_increasing(&phi, &eta);
    // Steeper than linear: the second difference is positive (a divergence ahead).
    assert!(eta[2].value - eta[1].value > eta[1].value - eta[0].value);
    let kd = fit("krieger-dougherty", &["intrinsic"], &[], &phi, &eta);
    let m = phi_m(&kd);
    assert!(
        m > PHI_M_BAND.0 && m < PHI_M_BAND.1,
        "Krieger–Dougherty φm {m} outside {PHI_M_BAND:?}"
    );
    // The one-body drag raises η_s at φ = 0.5.
    let with_drag = ci(0.50, true);
    let e = with_drag.err.hypot(eta[1].err);
    assert!(
        with_drag.value - eta[1].value > 2.0 * e,
        "η_s with drag {} vs without {}",
        with_drag.value,
        eta[1].value
    );
}

#[test]
#[ignore = "long: 300 spheres, five solid fractions, strain 4 (about 10 min release)"]
fn long_shear_viscosity_curve_and_its_fits() {
    let phi = [0.40, 0.45, 0.50, 0.53, 0.55];
    let eta: Vec<Estimate> = phi
        .iter()
        .map(|&f| run(f, 300, (4.0, 1.5), None, false).0)
        .collect();
    assert_increasing(&phi, &eta);
    for rep in [
        fit("krieger-dougherty", &[], &[], &phi, &eta),
        fit("krieger-dougherty", &["intrinsic"], &[], &phi, &eta),
        fit("maron-pierce", &[], &[], &phi, &eta),
    ] {
        let m = phi_m(&rep);
        assert!(m > PHI_M_BAND.0 && m < PHI_M_BAND.1, "{}: φm {m}", rep.law);
    }
    fit("boyer-eta-s", &[], &[("I0", 0.005)], &phi, &eta);
}
