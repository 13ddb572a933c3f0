//! A dense viscous suspension sheared at imposed pressure and viscous number through the
//! whole engine (examples/scenes/shear_suspension.toml: frictional spheres, lubrication with
//! the Maxwell normal element, Frankel–Acrivos tangential force, rolling and twisting
//! torques), against Boyer, Guazzelli & Pouliquen 2011 (μ1 = 0.32, μ2 = 0.7, I0 = 0.005,
//! φm = 0.585; research/laws.md §5) and the stress split of seed 000 (lubrication takes over
//! the shear stress as Iv grows; Boyer's contact and hydrodynamic parts cross at Iv ≈ 0.14).
//!
//! CI-sized: 200 spheres; strain 3.5 averaged from 2 at Iv = 0.1, 6 from 3 at Iv = 0.3.

use crate::common;
use common::{shear_steady, Sheared};
use rheocal::measure::suspension::{suspension_numbers, SuspensionNumbers};
use rheocal::measure::Rheology;
use rheocal::sim::{SimParams, Simulation};
use rheocal_laws::dilatancy::BoyerPhi;
use rheocal_laws::suspension::BoyerMu;

/// Relative band on μ around Boyer's μ(Iv): the sheet's table is a fit to experiments on
/// PMMA/PS spheres whose friction is not the DEM's 0.5; seed 000 reports agreement of its
/// DEM with Boyer "within the scatter", and our 300-sphere run at Iv = 0.1 gives −6 %.
const MU_BAND: f64 = 0.2;
/// Band on φ around Boyer's φ(Iv) = φm/(1 + Iv^½), absolute.
const PHI_BAND: f64 = 0.03;

fn scene() -> SimParams {
    common::example_params("shear_suspension.toml")
}

/// Run the example scene at viscous number `iv` with `count` spheres; steady rheology from
/// `steady` to `strain`.
fn run(iv: f64, count: usize, strain: f64, steady: f64) -> (Rheology, SuspensionNumbers) {
    let mut p = scene();
    let s = p.suspension.expect("the example scene is a suspension");
    let eta = s.lubrication.unwrap().viscosity;
    let pressure = match p.control.target {
        rheocal::sim::Target::Pressure(pr) => pr,
        _ => unreachable!("the example imposes the pressure"),
    };
    p.control.shear_rate = iv * pressure / eta;
    p.particles.count = count;
    p.run.strain = strain;
    p.run.threads = 1;
    let Sheared {
        sim,
        grains,
        rheology: r,
    } = shear_steady(&p, steady);
    assert!(sim.lubricated());
    let n = suspension_numbers(&r, grains, eta);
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

/// Stability where the naive scheme fails: at roughness ε = 1e-3 the explicit normal dashpot
/// needs Δt < 2m*/ν(εa) ≈ 0.89 ρs a² ε/η_f (sheet §1.7), ten times below the step the
/// contact and the explicit tangential terms allow. Sheared there, the explicit scheme blows
/// up; the Maxwell element stays bounded (finite, no runaway, P and μ of the order of the
/// ε = 0.01 run).
#[test]
fn maxwell_stays_bounded_at_a_roughness_where_the_explicit_normal_dashpot_blows_up() {
    use rheocal::sim::contact::maxwell::explicit_dt_limit;
    use rheocal::sim::NormalLubricationScheme;
    // `at`: run at this Δt (the Maxwell update's) instead of the engine's own, which for the
    // explicit update counts its normal dashpot and would stay below 2m*/ν.
    let shear = |scheme: NormalLubricationScheme, at: Option<f64>| {
        let mut p = scene();
        let s = p.suspension.as_mut().unwrap();
        s.lubrication.as_mut().unwrap().roughness = 1e-3;
        s.normal_scheme = scheme;
        p.particles.count = 200;
        p.control.shear_rate = 0.3 * 100.0 / s.lubrication.unwrap().viscosity;
        p.run.threads = 1;
        let mut sim = Simulation::new(&p).unwrap();
        sim.prepare().unwrap();
        let lub = p.suspension.unwrap().lubrication.unwrap();
        let r_min = sim
            .world()
            .radius
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min);
        let m_eff = 0.5 * p.particles.density * 4.0 / 3.0 * std::f64::consts::PI * r_min.powi(3);
        let limit = explicit_dt_limit(m_eff, lub.normal_resistance(r_min, lub.roughness * r_min));
        if let Some(dt) = at {
            sim.probe_timestep(dt).unwrap();
        }
        let dt = sim.timestep();
        let mut samples = Vec::new();
        let result = sim.run_shear(1.0, 0.02, &mut |s| samples.push(s.clone()));
        (dt, limit, result, samples)
    };
    let (dt, limit, result, samples) = shear(NormalLubricationScheme::Maxwell, None);
    eprintln!("ε = 1e-3: Δt = {dt:.3e} s, explicit normal limit 2m*/ν(εa) = {limit:.3e} s");
    assert!(dt > 5.0 * limit, "Δt {dt} vs explicit limit {limit}");
    result.expect("the Maxwell element runs at this step");
    let late: Vec<_> = samples.iter().filter(|s| s.strain > 0.5).collect();
    let p_mean = late.iter().map(|s| s.stress()[1][1]).sum::<f64>() / late.len() as f64;
    let mu_mean = late.iter().map(|s| s.friction()).sum::<f64>() / late.len() as f64;
    eprintln!("Maxwell: P = {p_mean:.1} Pa (imposed 100), μ = {mu_mean:.3} over strain 0.5–1");
    assert!(samples.iter().all(|s| s.kinetic_energy.is_finite()));
    assert!(p_mean > 50.0 && p_mean < 400.0, "P {p_mean}");
    assert!(mu_mean > 0.5 && mu_mean < 3.0, "μ {mu_mean}");

    let (_, _, result, samples) = shear(NormalLubricationScheme::Explicit, Some(dt));
    let blew_up = match &result {
        Err(e) => {
            eprintln!("explicit: {e}");
            true
        }
        Ok(_) => samples
            .iter()
            .any(|s| !s.stress()[1][1].is_finite() || s.stress()[1][1] > 1e3 * 100.0),
    };
    assert!(
        blew_up,
        "the explicit dashpot should blow up at Δt = {dt:e}"
    );
}

/// The lubrication kernel, its loads and its stress sums are reduced in a fixed order: the
/// same lubricated run on 1 and 2 threads gives bit-identical samples.
#[test]
fn lubricated_runs_do_not_depend_on_the_thread_count() {
    let run_on = |threads: usize| {
        let mut p = scene();
        p.particles.count = 150;
        p.run.threads = threads;
        let mut sim = Simulation::new(&p).unwrap();
        sim.prepare().unwrap();
        let mut samples = Vec::new();
        sim.run_shear(0.2, 0.02, &mut |s| samples.push(s.clone()))
            .unwrap();
        samples
    };
    let (one, two) = (run_on(1), run_on(2));
    assert!(one.len() >= 10);
    assert!(one.last().unwrap().stress_lub_normal[1][1] > 0.0);
    assert_eq!(one, two);
}
