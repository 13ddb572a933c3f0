//! A dense viscous suspension sheared at imposed pressure and viscous number through the
//! whole engine (examples/scenes/shear_suspension.toml: frictional spheres, lubrication with
//! the Maxwell normal element, Frankel–Acrivos tangential force, rolling and twisting
//! torques), against Boyer, Guazzelli & Pouliquen 2011 (μ1 = 0.32, μ2 = 0.7, I0 = 0.005,
//! φm = 0.585; research/laws.md §5) and the stress split of seed 000 (lubrication takes over
//! the shear stress as Iv grows; Boyer's contact and hydrodynamic parts cross at Iv ≈ 0.14).
//!
//! CI-sized: 200 spheres; strain 3.5 averaged from 2 at Iv = 0.1, 6 from 3 at Iv = 0.3.

use rheocal::measure::suspension::{suspension_numbers, SuspensionNumbers};
use rheocal::measure::{analyse, Grains, Rheology};
use rheocal::sim::{SimParams, Simulation};
use rheocal_laws::dilatancy::BoyerPhi;
use rheocal_laws::suspension::BoyerMu;
use std::path::Path;

/// Relative band on μ around Boyer's μ(Iv): the sheet's table is a fit to experiments on
/// PMMA/PS spheres whose friction is not the DEM's 0.5; seed 000 reports agreement of its
/// DEM with Boyer "within the scatter", and our 300-sphere run at Iv = 0.1 gives −6 %.
const MU_BAND: f64 = 0.2;
/// Band on φ around Boyer's φ(Iv) = φm/(1 + Iv^½), absolute.
const PHI_BAND: f64 = 0.03;

fn scene() -> SimParams {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes/shear_suspension.toml");
    rheocal::scene::load(&path).unwrap().params().clone()
}

/// Run the example scene at viscous number `iv` with `count` spheres; steady rheology from
/// `steady` to `strain`.
fn run(iv: f64, count: usize, strain: f64, steady: f64) -> (Rheology, SuspensionNumbers) {
    let mut p = scene();
    let s = p.suspension.expect("the example scene is a suspension");
    let eta = s.lubrication.viscosity;
    let pressure = match p.control.target {
        rheocal::sim::Target::Pressure(pr) => pr,
        _ => unreachable!("the example imposes the pressure"),
    };
    p.control.shear_rate = iv * pressure / eta;
    p.particles.count = count;
    p.run.strain = strain;
    p.run.threads = 1;
    let mut sim = Simulation::new(&p).unwrap();
    sim.prepare().unwrap();
    assert!(sim.lubricated());
    let mut samples = Vec::new();
    sim.run_shear(strain, p.run.sample_strain, &mut |s| {
        samples.push(s.clone())
    })
    .unwrap();
    let g = Grains {
        diameter: p.particles.diameter,
        density: p.particles.density,
    };
    let r = analyse(&samples, g, Some(steady)).unwrap();
    let n = suspension_numbers(&r, g, eta);
    (r, n)
}

fn lubrication_share(r: &Rheology) -> f64 {
    (r.tau_lub_normal.value + r.tau_lub_shear.value) / r.shear_stress.value
}

#[test]
fn ci_suspension_follows_boyer_mu_and_phi_and_lubrication_takes_over_the_shear_stress() {
    let boyer = BoyerMu::new(0.32, 0.7, 0.005, 0.585).unwrap();
    let boyer_phi = BoyerPhi::new(0.585).unwrap();
    let mut shares = Vec::new();
    // (Iv, strain, start of the average): the dilation to φ(0.3) takes longer in strain.
    for (iv, strain, steady) in [(0.1, 3.5, 2.0), (0.3, 6.0, 3.0)] {
        let (r, n) = run(iv, 200, strain, steady);
        let iv_run = n.viscous_number.value;
        let (mu_b, phi_b) = (boyer.eval(iv_run), boyer_phi.eval(iv_run));
        let share = lubrication_share(&r);
        eprintln!(
            "Iv {iv_run:.4} ± {:.4} (imposed {iv}), St {:.3}: μ {:.3} ± {:.3} (Boyer {mu_b:.3}), \
             φ {:.4} ± {:.4} (Boyer {phi_b:.4}), η_s {:.2}, η_n {:.2}; τ parts: contact {:.3}, \
             lub normal {:.3}, lub shear {:.3}, kinetic {:.4} (lubrication share {share:.3})",
            n.viscous_number.err,
            n.stokes_number,
            r.mu.value,
            r.mu.err,
            r.solid_fraction.value,
            r.solid_fraction.err,
            n.eta_s.value,
            n.eta_n.value,
            r.tau_contact.value / r.shear_stress.value,
            r.tau_lub_normal.value / r.shear_stress.value,
            r.tau_lub_shear.value / r.shear_stress.value,
            r.tau_kinetic.value / r.shear_stress.value,
        );
        // The barostat holds P (Iv within 10 % of the imposed one) in the viscous regime.
        assert!((iv_run / iv - 1.0).abs() < 0.1, "Iv {iv_run} vs {iv}");
        assert!(n.stokes_number < 0.1);
        assert!(
            (r.mu.value / mu_b - 1.0).abs() < MU_BAND,
            "μ {} vs Boyer {mu_b}",
            r.mu.value
        );
        assert!(
            (r.solid_fraction.value - phi_b).abs() < PHI_BAND,
            "φ {} vs Boyer {phi_b}",
            r.solid_fraction.value
        );
        // The four parts add up to τ (seed 000 eq. 13), and η_s/η_n = μ.
        let parts = r.tau_contact.value
            + r.tau_lub_normal.value
            + r.tau_lub_shear.value
            + r.tau_kinetic.value;
        assert!((parts / r.shear_stress.value - 1.0).abs() < 1e-9);
        assert!((n.eta_s.value / n.eta_n.value / r.mu.value - 1.0).abs() < 1e-9);
        // A viscous, not inertial, flow: the kinetic part is below 1 % of τ.
        assert!(r.tau_kinetic.value < 0.01 * r.shear_stress.value);
        shares.push(share);
    }
    // Lubrication takes a larger share of τ at the higher Iv and carries most of it there
    // (Boyer: hydrodynamic part 0.45 of μ at Iv = 0.1, 0.61 at Iv = 0.3).
    assert!(shares[1] > shares[0], "{shares:?}");
    assert!(shares[1] > 0.5, "{shares:?}");
}
