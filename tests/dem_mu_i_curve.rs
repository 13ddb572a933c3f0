//! The whole μ(I), φ(I) curve of dense frictional spheres, I = 1e-3 … 0.3 (six points, half
//! a decade apart), measured with the estimator `rheocal run` reports (`measure::analyse`)
//! and held against published 3-D DEM rheology. Ignored (≈ 15 min in release on one core):
//! `cargo test --release --test dem_mu_i_curve -- --ignored --nocapture`
//!
//! Scene: N = 500 (reduced from the 2000 to fit the shared machine), d = 1 mm,
//! polydispersity 0.1, ρs = 2500, linear springs κ = kn/(P d) = 1e4 at P = 1 kPa, e = 0.5,
//! μp = 0.5, imposed σyy and I, Δt = 0.05 t_c.
//!
//! Published values the bands below come from (frictional spheres, μp = 0.5 unless said):
//! - Chialvo, Sun & Sundaresan 2012 (Phys. Rev. E 85, 021305, 3-D, linear springs):
//!   quasi-static friction μ(I → 0) ≈ 0.36–0.38 and jamming φc ≈ 0.587 for μp = 0.5.
//!   These are recalled from the paper's figures and table; `shared/research/laws.md` marks
//!   Chialvo's fit constants as not re-checked, hence bands rather than digits.
//! - GDR MiDi 2004 / Jop, Forterre & Pouliquen 2006: μ = μs + (μ2 − μs)/(1 + I0/I) with
//!   μs = 0.38, μ2 = 0.64, I0 = 0.279 (glass beads, confirmed in the research sheet), which
//!   gives μ(0.3) = 0.52; 3-D DEM at μp = 0.5 sits near it (μ(0.3) ≈ 0.5–0.6).
//! - da Cruz et al. 2005 (Phys. Rev. E 72, 021309; 2-D, for the form only): φ falls linearly,
//!   φ ≈ φmax − a I with a ≈ 0.3, so φ(0.3) ≈ φc − 0.06…0.09 ≈ 0.50–0.53 in 3-D.

mod dem_support;
use dem_support::dense_linear;
use rheocal::measure::{analyse, Grains, Rheology};
use rheocal::sim::Simulation;
use rheocal_calibrate::data::Records;
use rheocal_calibrate::lawfit::{fit_law, LawRequest, Settings};
use std::time::Instant;

/// The inertial numbers of the issue, half a decade apart.
const INERTIAL: [f64; 6] = [1e-3, 3e-3, 0.01, 0.03, 0.1, 0.3];
/// Shear strain per point: the slow end costs ~1.4e6 steps per unit strain, so it gets the
/// least (still 4 strain units, ≥ 10 decorrelation strains there); the fast end gets 10.
const STRAIN: [f64; 6] = [4.0, 5.0, 8.0, 10.0, 10.0, 10.0];
/// Averaging starts after the start-up peak of the stress ratio (≈ 0.3–0.5 strain).
const STEADY_STRAIN: f64 = 1.0;
/// μ at I = 1e-3: Chialvo et al. 2012 μ(I → 0) ≈ 0.36–0.38 for μp = 0.5, widened by the
/// N = 500 scatter and the residual rise of μ(1e-3) above μs.
const MU_QUASISTATIC: (f64, f64) = (0.33, 0.41);
/// φ at I = 1e-3: just below φc ≈ 0.587 (Chialvo et al. 2012).
const PHI_QUASISTATIC: (f64, f64) = (0.575, 0.595);
/// μ and φ at I = 0.3: the Jop form (0.52 with the glass-bead constants) ± the spread of 3-D
/// DEM fits; φc − a·0.3 with a ≈ 0.2–0.3 (da Cruz et al. 2005 form).
const MU_AT_0_3: (f64, f64) = (0.48, 0.62);
const PHI_AT_0_3: (f64, f64) = (0.50, 0.56);
/// Smoothness: the fitted Jop and Φ = Φmax/(1 + aI) curves describe the six points with
/// χ²/dof below the 99.9 % quantile of χ² with 3 and 4 dof (5.4 and 4.6), doubled because
/// block errors from ~10 blocks are themselves uncertain by ~25 %.
const MU_CHI2_DOF_MAX: f64 = 10.8;
const PHI_CHI2_DOF_MAX: f64 = 9.2;

struct Point {
    imposed: f64,
    r: Rheology,
    wall_s: f64,
}

fn point(inertial: f64, strain: f64) -> Point {
    let mut p = dense_linear(500, 1e4, 1000.0, inertial, 5);
    p.run.threads = 1;
    let t = Instant::now();
    let mut sim = Simulation::new(&p).unwrap();
    sim.prepare().unwrap();
    let mut samples = Vec::new();
    sim.run_shear(strain, p.run.sample_strain, &mut |s| {
        samples.push(s.clone())
    })
    .unwrap();
    let g = Grains {
        diameter: p.particles.diameter,
        density: p.particles.density,
    };
    let r = analyse(&samples, g, Some(STEADY_STRAIN)).unwrap();
    let wall_s = t.elapsed().as_secs_f64();
    eprintln!(
        "I {:.4e} (imposed {inertial:e}): mu {:.4} ± {:.4}, phi {:.4} ± {:.4}, P {:.0} ± {:.0} Pa, \
         Z {:.2}, {} blocks, strain {strain}, wall {wall_s:.0} s",
        r.inertial_number.value,
        r.mu.value,
        r.mu.err,
        r.solid_fraction.value,
        r.solid_fraction.err,
        r.pressure.value,
        r.pressure.err,
        r.coordination.value,
        r.n_blocks
    );
    Point {
        imposed: inertial,
        r,
        wall_s,
    }
}

fn within(x: f64, band: (f64, f64)) -> bool {
    x > band.0 && x < band.1
}

/// Fit `law` to (I, y ± err) and return (χ²/dof, parameter values).
fn fit(
    law: &str,
    y: &str,
    pts: &[Point],
    pick: impl Fn(&Rheology) -> (f64, f64),
) -> (f64, Vec<(String, f64)>) {
    let i: Vec<f64> = pts.iter().map(|p| p.r.inertial_number.value).collect();
    let v: Vec<f64> = pts.iter().map(|p| pick(&p.r).0).collect();
    let e: Vec<f64> = pts.iter().map(|p| pick(&p.r).1).collect();
    let err = format!("{y}_err");
    let rec = Records::from_columns(&[("I", &i), (y, &v), (&err, &e)]);
    let settings = Settings {
        profile: false,
        ..Settings::default()
    };
    let rep = fit_law(&rec, &LawRequest::new(law), settings).unwrap();
    let params = rep
        .params
        .iter()
        .map(|p| (p.name.clone(), p.value))
        .collect();
    (rep.chi2_dof, params)
}

#[test]
#[ignore = "very long: six shear runs, I = 1e-3 … 0.3 (≈ 15 min in release on one core)"]
fn mu_of_i_curve_from_quasistatic_to_inertial_matches_published_3d_dem() {
    let pts: Vec<Point> = INERTIAL
        .iter()
        .zip(STRAIN)
        .map(|(&i, s)| point(i, s))
        .collect();
    eprintln!("| I imposed | I | mu | phi | wall s |");
    for p in &pts {
        eprintln!(
            "| {:e} | {:.4e} ± {:.1e} | {:.4} ± {:.4} | {:.4} ± {:.4} | {:.0} |",
            p.imposed,
            p.r.inertial_number.value,
            p.r.inertial_number.err,
            p.r.mu.value,
            p.r.mu.err,
            p.r.solid_fraction.value,
            p.r.solid_fraction.err,
            p.wall_s
        );
    }
    // The imposed σyy holds I at the imposed value (within 3 errors and 5 %).
    for p in &pts {
        let i = p.r.inertial_number;
        assert!(
            (i.value / p.imposed - 1.0).abs() < 0.05 + 3.0 * i.err / p.imposed,
            "I {} ± {} vs imposed {}",
            i.value,
            i.err,
            p.imposed
        );
    }
    // Monotone: μ rises and φ falls from each point to the next, within 2 combined errors.
    for w in pts.windows(2) {
        let (a, b) = (&w[0].r, &w[1].r);
        let mu_err = (a.mu.err.powi(2) + b.mu.err.powi(2)).sqrt();
        assert!(
            b.mu.value > a.mu.value - 2.0 * mu_err,
            "μ not increasing: {} then {}",
            a.mu.value,
            b.mu.value
        );
        let phi_err = (a.solid_fraction.err.powi(2) + b.solid_fraction.err.powi(2)).sqrt();
        assert!(
            b.solid_fraction.value < a.solid_fraction.value + 2.0 * phi_err,
            "φ not decreasing: {} then {}",
            a.solid_fraction.value,
            b.solid_fraction.value
        );
    }
    // The two ends against the published 3-D values.
    let (lo, hi) = (&pts[0].r, &pts[5].r);
    assert!(
        within(lo.mu.value, MU_QUASISTATIC),
        "μ(1e-3) = {}",
        lo.mu.value
    );
    assert!(
        within(lo.solid_fraction.value, PHI_QUASISTATIC),
        "φ(1e-3) = {}",
        lo.solid_fraction.value
    );
    assert!(within(hi.mu.value, MU_AT_0_3), "μ(0.3) = {}", hi.mu.value);
    assert!(
        within(hi.solid_fraction.value, PHI_AT_0_3),
        "φ(0.3) = {}",
        hi.solid_fraction.value
    );
    // Smooth: one Jop curve and one Φmax/(1 + aI) curve through all six points.
    let (mu_chi2, mu_params) = fit("jop", "mu", &pts, |r| (r.mu.value, r.mu.err));
    let (phi_chi2, phi_params) = fit("phi-hyperbolic", "phi", &pts, |r| {
        (r.solid_fraction.value, r.solid_fraction.err)
    });
    eprintln!("jop fit: {mu_params:?}, chi2/dof {mu_chi2:.2}; phi-hyperbolic fit: {phi_params:?}, chi2/dof {phi_chi2:.2}");
    assert!(
        mu_chi2 < MU_CHI2_DOF_MAX,
        "μ(I) not smooth: Jop χ²/dof = {mu_chi2}"
    );
    assert!(
        phi_chi2 < PHI_CHI2_DOF_MAX,
        "φ(I) not smooth: χ²/dof = {phi_chi2}"
    );
}
