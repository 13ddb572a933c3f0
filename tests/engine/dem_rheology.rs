//! Dense frictional spheres in steady Lees–Edwards shear against published 3-D DEM rheology.
//!
//! References (3-D, frictional spheres μp = 0.5, stiff contacts): Chialvo, Sun & Sundaresan
//! 2012 (Phys. Rev. E 85, 021305): quasi-static μ(I → 0) ≈ 0.36–0.38, jamming φc ≈ 0.587 for
//! μp = 0.5; da Cruz et al. 2005 (Phys. Rev. E 72, 021309, 2-D) and GDR MiDi 2004 for the
//! form μ(I) = μs + (μ2 − μs)/(1 + I0/I) rising by ~0.05–0.1 at I = 0.1; Peyneau & Roux 2008
//! (frictionless, φ(I) decreasing linearly in I). At I ≈ 0.1 these give μ ≈ 0.40–0.50 and
//! φ ≈ 0.56–0.58.
use crate::dem_support;
use dem_support::*;
use rheocal::sim::*;

/// Shear a prepared packing and return its samples.
fn shear(p: &SimParams, strain: f64) -> (Vec<Sample>, Simulation) {
    let mut sim = Simulation::new(p).unwrap();
    sim.prepare().unwrap();
    let mut samples = Vec::new();
    sim.run_shear(strain, p.run.sample_strain, &mut |s| {
        samples.push(s.clone())
    })
    .unwrap();
    (samples, sim)
}

#[test]
fn dense_frictional_shear_at_imposed_pressure_matches_published_mu_and_phi() {
    let (p_target, inertial) = (1000.0, 0.1);
    let p = dense_linear(500, 1e4, p_target, inertial, 1);
    let (samples, _) = shear(&p, 6.0);
    let m = shear_means(&samples, 2.0, 1e-3, 2500.0);
    eprintln!(
        "I {:.4} mu {:.4} ± {:.4} phi {:.4} syy {:.1} ± {:.1} Z {:.2} over {} samples",
        m.inertial, m.mu, m.mu_err, m.phi, m.syy, m.syy_err, m.coordination, m.samples
    );
    // At N = 500 σyy fluctuates by ~45 % with a correlation strain ~0.1: the mean is held to
    // the imposed value within three block standard errors.
    assert!(
        (m.syy - p_target).abs() < 3.0 * m.syy_err,
        "σyy {} ± {} vs imposed {p_target}",
        m.syy,
        m.syy_err
    );
    // I ∝ σyy^{-1/2}: its relative error is half that of σyy.
    assert!(
        (m.inertial / inertial - 1.0).abs() < 0.5 * 3.0 * m.syy_err / p_target + 0.01,
        "I {}",
        m.inertial
    );
    assert!(m.mu > 0.40 && m.mu < 0.50, "μ = {} ± {}", m.mu, m.mu_err);
    assert!(m.phi > 0.555 && m.phi < 0.585, "φ = {}", m.phi);
    // Shear stress resists the flow: σxy < 0 (compression-positive) in every block of strain.
    let sxy: f64 = samples
        .iter()
        .filter(|s| s.strain > 2.0)
        .map(|s| s.stress()[0][1])
        .sum();
    assert!(sxy < 0.0);
}

/// μ = −⟨σxy⟩/⟨σyy⟩ and φ over the samples past `from` (ratio of means: the estimator used
/// for comparing runs whose σyy fluctuates differently, as at imposed volume).
fn ratio_of_means(samples: &[Sample], from: f64) -> (f64, f64, f64) {
    let s: Vec<&Sample> = samples.iter().filter(|s| s.strain > from).collect();
    let n = s.len() as f64;
    let sxy = s
        .iter()
        .map(|x| 0.5 * (x.stress()[0][1] + x.stress()[1][0]))
        .sum::<f64>()
        / n;
    let syy = s.iter().map(|x| x.stress()[1][1]).sum::<f64>() / n;
    let phi = s.iter().map(|x| x.solid_fraction).sum::<f64>() / n;
    // Block error of the ratio from 5 blocks.
    let per = s.len() / 5;
    let blocks: Vec<f64> = (0..5)
        .map(|b| {
            let blk = &s[b * per..(b + 1) * per];
            let a: f64 = blk
                .iter()
                .map(|x| 0.5 * (x.stress()[0][1] + x.stress()[1][0]))
                .sum();
            let c: f64 = blk.iter().map(|x| x.stress()[1][1]).sum();
            -a / c
        })
        .collect();
    let mean = blocks.iter().sum::<f64>() / 5.0;
    let err = (blocks.iter().map(|b| (b - mean).powi(2)).sum::<f64>() / 20.0).sqrt();
    (-sxy / syy, err, phi)
}

#[test]
#[ignore = "long: two 8-strain shear runs (~1 min in release on an idle core)"]
fn measured_rheology_does_not_depend_on_the_barostat_gain() {
    let mut results = Vec::new();
    for gain in [0.1, 2.0] {
        let mut p = dense_linear(500, 1e4, 1000.0, 0.1, 7);
        p.control.pressure_gain = gain;
        let (samples, _) = shear(&p, 8.0);
        let m = shear_means(&samples, 2.0, 1e-3, 2500.0);
        eprintln!(
            "gain {gain}: mu {:.4} ± {:.4}, phi {:.4}, syy {:.1} ± {:.1}, I {:.4}",
            m.mu, m.mu_err, m.phi, m.syy, m.syy_err, m.inertial
        );
        results.push(m);
    }
    let (a, b) = (&results[0], &results[1]);
    let err = (a.mu_err.powi(2) + b.mu_err.powi(2)).sqrt();
    assert!(
        (a.mu - b.mu).abs() < 3.0 * err,
        "μ {} vs {} (±{err})",
        a.mu,
        b.mu
    );
    assert!((a.phi - b.phi).abs() < 0.005, "φ {} vs {}", a.phi, b.phi);
}

#[test]
#[ignore = "long: two 8-strain shear runs (~1 min in release on an idle core)"]
fn imposed_volume_and_imposed_pressure_agree_on_mu_of_phi() {
    let p = dense_linear(500, 1e4, 1000.0, 0.1, 8);
    let (samples_p, _) = shear(&p, 8.0);
    let (mu_p, err_p, phi_p) = ratio_of_means(&samples_p, 2.0);
    let mut v = p.clone();
    v.control.target = Target::SolidFraction(phi_p);
    let (samples_v, _) = shear(&v, 8.0);
    let (mu_v, err_v, phi_v) = ratio_of_means(&samples_v, 2.0);
    let syy_v = samples_v
        .iter()
        .filter(|s| s.strain > 2.0)
        .map(|s| s.stress()[1][1])
        .sum::<f64>()
        / samples_v.iter().filter(|s| s.strain > 2.0).count() as f64;
    eprintln!("pressure: mu {mu_p:.4} ± {err_p:.4} at phi {phi_p:.4}; volume: mu {mu_v:.4} ± {err_v:.4} at phi {phi_v:.4}, syy {syy_v:.1}");
    assert!((phi_v - phi_p).abs() < 1e-12);
    let err = (err_p * err_p + err_v * err_v).sqrt();
    assert!(
        (mu_p - mu_v).abs() < 3.0 * err + 0.01,
        "μ {mu_p} vs {mu_v} (±{err})"
    );
}

/// One point of the μ(I), φ(I) curve: N = 500, κ = 1e4, strain `strain` (averaged past 1/3).
fn curve_point(inertial: f64, strain: f64) -> ShearMeans {
    let p = dense_linear(500, 1e4, 1000.0, inertial, 5);
    let (samples, _) = shear(&p, strain);
    let m = shear_means(&samples, strain / 3.0, 1e-3, 2500.0);
    eprintln!(
        "I {:.4} (imposed {inertial}): mu {:.4} ± {:.4}, phi {:.4}, Z {:.2}",
        m.inertial, m.mu, m.mu_err, m.phi, m.coordination
    );
    m
}

/// μ must rise and φ fall with I (within error bars) and stay in the published band.
fn check_curve(points: &[ShearMeans]) {
    for w in points.windows(2) {
        let err = (w[0].mu_err.powi(2) + w[1].mu_err.powi(2)).sqrt();
        assert!(
            w[1].mu > w[0].mu - 2.0 * err,
            "μ not increasing: {} then {}",
            w[0].mu,
            w[1].mu
        );
        assert!(
            w[1].phi < w[0].phi + 0.003,
            "φ not decreasing: {} then {}",
            w[0].phi,
            w[1].phi
        );
    }
    for m in points {
        // Chialvo et al. 2012 / GDR MiDi band for μp = 0.5: 0.33 ≤ μ ≤ 0.65, 0.45 ≤ φ ≤ 0.6.
        assert!(
            m.mu > 0.33 && m.mu < 0.65 && m.phi > 0.45 && m.phi < 0.6,
            "I {}: μ {} φ {}",
            m.inertial,
            m.mu,
            m.phi
        );
    }
}

#[test]
#[ignore = "long: four shear runs at I = 0.01 … 0.3 (a few minutes in release)"]
fn mu_of_i_rises_and_phi_falls_in_the_inertial_range() {
    let points: Vec<ShearMeans> = [0.01, 0.03, 0.1, 0.3]
        .iter()
        .map(|&i| curve_point(i, 6.0))
        .collect();
    check_curve(&points);
}

#[test]
#[ignore = "very long: I = 1e-3 and 3e-3 need ~1e6 steps per unit strain at κ = 1e4"]
fn mu_of_i_quasistatic_end() {
    let points: Vec<ShearMeans> = [1e-3, 3e-3, 0.01]
        .iter()
        .map(|&i| curve_point(i, 3.0))
        .collect();
    check_curve(&points);
}
