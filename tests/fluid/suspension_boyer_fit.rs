//! Boyer's μ(Iv) made identifiable (issue 6): its contact part μ1 + (μ2 − μ1)/(1 + I0/Iv)
//! turns over at Iv ≈ I0 = 0.005 (Boyer, Guazzelli & Pouliquen 2011; laws.md §5), so a fit of
//! μ1, μ2 and I0 needs points well below 0.01, where the packing approaches φm and creeps:
//! longer strains. The scene is examples/scenes/shear_suspension.toml; as in the fig. 7 test
//! the step count per strain is held by imposing Iv through P at γ̇ = 10/s (P = η_f γ̇/Iv,
//! kn = κ P d with κ = 1e3), so St = ρs γ̇ d²/η_f = 0.025 at every point (viscous regime;
//! I = (St Iv)^½ ≤ 0.09).
//!
//! Long (ignored): 200 spheres, Iv from 0.002 to 0.3, strain 8 averaged from 3. It prints the
//! fitted φm (boyer-phi) and μ1, μ2, I0 (boyer-mu at that φm) against Boyer's 0.585 and
//! 0.32, 0.7, 0.005, and asserts the fit is identifiable with I0 inside the sampled range.

use crate::common;
use common::{example_params, fit_points, shear_steady, FitSpec};
use rheocal::measure::suspension::suspension_numbers;
use rheocal::measure::Rheology;
use rheocal::sim::{ElasticModel, Target};
use rheocal_calibrate::report::FitReport;

/// κ = kn/(P d) of the example scene.
const STIFFNESS_RATIO: f64 = 1e3;
/// Shear rate of every point, 1/s.
const SHEAR_RATE: f64 = 10.0;

/// Steady rheology and measured Iv at imposed viscous number `iv`.
fn run(iv: f64, count: usize, strain: f64, steady: f64) -> (f64, f64, Rheology) {
    let mut p = example_params("shear_suspension.toml");
    let eta = p
        .suspension
        .as_ref()
        .unwrap()
        .lubrication
        .unwrap()
        .viscosity;
    let pressure = eta * SHEAR_RATE / iv;
    p.control.shear_rate = SHEAR_RATE;
    p.control.target = Target::Pressure(pressure);
    if let ElasticModel::Linear { kn, .. } = &mut p.contact.model {
        *kn = STIFFNESS_RATIO * pressure * p.particles.diameter;
    }
    p.particles.count = count;
    p.run.strain = strain;
    p.run.threads = 1;
    let sheared = shear_steady(&p, steady);
    let r = sheared.rheology;
    let n = suspension_numbers(&r, sheared.grains, eta);
    eprintln!(
        "Iv {iv} (P {pressure:.0} Pa): Iv {:.5} ± {:.5}, μ {:.4} ± {:.4}, φ {:.4} ± {:.4}, contact share {:.3}",
        n.viscous_number.value,
        n.viscous_number.err,
        r.mu.value,
        r.mu.err,
        r.solid_fraction.value,
        r.solid_fraction.err,
        r.tau_contact.value / r.shear_stress.value
    );
    (n.viscous_number.value, n.viscous_number.err, r)
}

/// Fit `law` to (Iv, y ± e) with `fixed` parameters held, profile pass included.
fn fit(law: &str, y: &str, x: &[f64], v: &[f64], e: &[f64], fixed: &[(&str, f64)]) -> FitReport {
    let spec = FitSpec {
        fixed,
        profile: true,
        ..FitSpec::new(law)
    };
    fit_points(&spec, ("Iv", x), (y, v, e))
}

#[test]
#[ignore = "long: 200 spheres, seven viscous numbers down to 0.002, strain 8 (about 30 min release)"]
fn long_boyer_mu_is_identifiable_with_points_below_iv_0_01() {
    let ivs = [0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.3];
    let pts: Vec<_> = ivs.iter().map(|&iv| run(iv, 200, 8.0, 3.0)).collect();
    let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
    let col = |f: &dyn Fn(&Rheology) -> f64| pts.iter().map(|p| f(&p.2)).collect::<Vec<f64>>();
    let (phi, phi_e) = (
        col(&|r| r.solid_fraction.value),
        col(&|r| r.solid_fraction.err),
    );
    let (mu, mu_e) = (col(&|r| r.mu.value), col(&|r| r.mu.err));
    let bp = fit("boyer-phi", "phi", &x, &phi, &phi_e, &[]);
    let phi_m = bp.param("phi_m").unwrap().value;
    let bm = fit("boyer-mu", "mu", &x, &mu, &mu_e, &[("phi_m", phi_m)]);
    let i0 = bm.param("I0").unwrap().value;
    assert!(
        bm.identifiable,
        "boyer-mu not identifiable: {:?}",
        bm.warnings
    );
    assert!(i0 > ivs[0] && i0 < ivs[ivs.len() - 1], "I0 {i0}");
}
