//! Seed 000 fig. 7 (Marzougui, Chareyre & Chauchat 2015): the dilatancy of a sheared dense
//! suspension comes from the tangential lubrication force. With the normal lubrication term
//! alone (`lubrication.tangential = "off"`, no rolling or twisting torque) the solid fraction
//! at imposed pressure is nearly flat above Iv ≈ 0.02; with the Frankel–Acrivos tangential
//! force (and the torques) it decreases monotonically with Iv, as Boyer's φm/(1 + Iv^½).
//!
//! As in seed 000 (wall-driven cell at fixed plate velocity and T_y = 750 Pa, Iv changed
//! through the viscosity: a = 0.025 m, ρ = 2500 kg/m³, γ̇ = V/H = 3.3/s, so I = γ̇ d/√(P/ρ)
//! ≈ 0.3 at every Iv), Iv is varied through η_f at fixed γ̇ and P, i.e. at a fixed inertial
//! number I: without a tangential lubrication force the grains' sliding is resisted only by
//! contact friction, so their dilatancy follows I (the dry μ(I), Φ(I) of granular flows), not
//! Iv. Varying Iv through γ̇ instead moves I = (St Iv)^½ too, and the normal-only φ then
//! falls with I (measured: 0.5755 → 0.539 from Iv = 0.03 to 0.3 with I from 0.027 to 0.15).
//!
//! The scene is examples/scenes/shear_suspension.toml (P = 100 Pa, κ = kn/(P d) = 1e3) at
//! I = 0.1 (γ̇ = 20/s), η_f = Iv P/γ̇: the Stokes number St = I²/Iv runs from 0.33 at
//! Iv = 0.03 to 0.033 at Iv = 0.3.
//!
//! CI-sized: 200 spheres, three viscous numbers, strain 3 averaged from 1.5 (4 from 2 at the
//! highest Iv, which dilates most); the longer runs are `#[ignore]`d.

use crate::common;
use common::{example_params, shear_steady};
use rheocal::measure::suspension::suspension_numbers;
use rheocal::measure::Estimate;
use rheocal::sim::contact::lubrication::TangentialLubrication;
use rheocal::sim::Target;

/// The inertial number I = γ̇ d/√(P/ρs) held at every Iv (seed 000's runs: ≈ 0.3).
const INERTIAL_NUMBER: f64 = 0.1;

/// Which lubrication terms act.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Terms {
    /// Normal squeeze film only.
    NormalOnly,
    /// Normal + Frankel–Acrivos tangential force + rolling and twisting torques.
    All,
}

/// Steady (Iv, φ) of one run: `count` spheres, strain `strain` averaged from `steady`.
fn run(terms: Terms, iv: f64, count: usize, strain: f64, steady: f64) -> (Estimate, Estimate) {
    let mut p = example_params("shear_suspension.toml");
    let s = p.suspension.as_mut().expect("a suspension scene");
    if terms == Terms::NormalOnly {
        s.lubrication.as_mut().unwrap().tangential = TangentialLubrication::Off;
        s.lubrication.as_mut().unwrap().rolling = false;
        s.lubrication.as_mut().unwrap().twisting = false;
    }
    let Target::Pressure(pressure) = p.control.target else {
        unreachable!("the example imposes the pressure")
    };
    // I = γ̇ d/√(P/ρs) fixed, then Iv = η_f γ̇/P through η_f.
    let rate = INERTIAL_NUMBER * (pressure / p.particles.density).sqrt() / p.particles.diameter;
    let eta = iv * pressure / rate;
    s.lubrication.as_mut().unwrap().viscosity = eta;
    p.control.shear_rate = rate;
    p.particles.count = count;
    p.run.strain = strain;
    p.run.threads = 1;
    let sheared = shear_steady(&p, steady);
    let r = &sheared.rheology;
    let n = suspension_numbers(r, sheared.grains, eta);
    eprintln!(
        "{terms:?} Iv {iv} (γ̇ {rate}, η_f {eta:.3}): Iv {:.4} ± {:.4}, φ {:.4} ± {:.4}, μ {:.3} ± {:.3}, St {:.3}, Δt {:.2e} s",
        n.viscous_number.value,
        n.viscous_number.err,
        r.solid_fraction.value,
        r.solid_fraction.err,
        r.mu.value,
        r.mu.err,
        n.stokes_number,
        sheared.sim.timestep()
    );
    (n.viscous_number, r.solid_fraction)
}

/// The φ(Iv) curve of both term sets at the viscous numbers `ivs`.
fn curves(ivs: &[f64], count: usize, strains: &[(f64, f64)]) -> [Vec<(Estimate, Estimate)>; 2] {
    [Terms::NormalOnly, Terms::All].map(|t| {
        ivs.iter()
            .zip(strains)
            .map(|(&iv, &(strain, steady))| run(t, iv, count, strain, steady))
            .collect()
    })
}

/// Difference a − b of two estimates with its standard error.
fn drop(a: Estimate, b: Estimate) -> (f64, f64) {
    (a.value - b.value, (a.err * a.err + b.err * b.err).sqrt())
}

/// The claims of seed 000 fig. 7 on the two curves (Iv increasing).
fn check_fig7(normal: &[(Estimate, Estimate)], all: &[(Estimate, Estimate)]) {
    let n = all.len();
    // With the tangential term: φ decreases at every step, by more than twice its error.
    for k in 1..n {
        let (d, e) = drop(all[k - 1].1, all[k].1);
        assert!(
            d > 2.0 * e,
            "φ not decreasing from Iv step {k}: drop {d} ± {e}"
        );
    }
    let (d_all, e_all) = drop(all[0].1, all[n - 1].1);
    let (d_norm, e_norm) = drop(normal[0].1, normal[n - 1].1);
    eprintln!(
        "φ(Iv_lo) − φ(Iv_hi): normal only {d_norm:.4} ± {e_norm:.4}, with tangential {d_all:.4} ± {e_all:.4}"
    );
    // Seed 000: "the normal lubrication alone ... overestimate[s] the solid fraction".
    for (k, (a, b)) in normal.iter().zip(all).enumerate() {
        let (d, e) = drop(a.1, b.1);
        assert!(
            d > 3.0 * e,
            "normal-only φ not above at Iv step {k}: {d} ± {e}"
        );
    }
    // Normal term alone: nearly flat, the drop a small fraction of the other's.
    assert!(
        d_norm.abs() < FLAT_FRACTION * d_all + 2.0 * e_norm,
        "normal-only φ drops {d_norm} ± {e_norm}, tangential {d_all}"
    );
}

/// "Nearly flat": the normal-only curve drops by less than this fraction of the drop with the
/// tangential term over the same Iv range (plus two standard errors). Measured (CI run):
/// 0.0239 ± 0.0015 against 0.0917 ± 0.0018, i.e. 0.26; varying Iv through γ̇ instead (I not
/// fixed) gives 0.40 and fails.
const FLAT_FRACTION: f64 = 1.0 / 3.0;

#[test]
fn ci_dilatancy_comes_from_the_tangential_lubrication_term() {
    let ivs = [0.03, 0.1, 0.3];
    let [normal, all] = curves(&ivs, 200, &[(3.0, 1.5), (3.0, 1.5), (4.0, 2.0)]);
    check_fig7(&normal, &all);
}

#[test]
#[ignore = "long: 500 spheres, five viscous numbers, strain 8 (about 20 min release)"]
fn long_dilatancy_comes_from_the_tangential_lubrication_term() {
    let ivs = [0.02, 0.05, 0.1, 0.2, 0.4];
    let [normal, all] = curves(&ivs, 500, &[(8.0, 3.0); 5]);
    check_fig7(&normal, &all);
}
