//! Coverage: data drawn from known parameters with Gaussian noise of known σ, fitted over
//! many seeds. With honest standard errors the truth lies within 1 σ̂ in ≈ 68.3 % of the
//! fits and within 3 σ̂ in ≈ 99.7 % — a test of the uncertainties, not of one lucky draw.

use rheocal_calibrate::lawfit::{fit_law, LawRequest, Settings};
use rheocal_calibrate::synth::{geomspace, noisy};
use rheocal_laws::registry::AnyLaw;

/// Independent data sets.
const SEEDS: u64 = 500;
/// Records per data set.
const N: usize = 30;
/// Noise on μ (absolute, known).
const SIGMA: f64 = 0.004;

#[test]
fn jop_errors_cover_the_truth_at_the_nominal_rates() {
    let truth = [0.38186287, 0.64346838, 0.279];
    let names = ["mu_s", "mu_2", "I0"];
    let law = AnyLaw::build("jop", &truth).unwrap();
    let i = geomspace(1e-3, 1.0, N);
    let (mut within1, mut within3, mut total) = (0usize, 0usize, 0usize);
    for seed in 0..SEEDS {
        let rec = noisy(&law, &[i.clone()], &[SIGMA; N], seed);
        let settings = Settings {
            profile: false,
            ..Settings::default()
        };
        let fit = fit_law(&rec, &LawRequest::new("jop"), settings).unwrap();
        assert!(fit.absolute_sigma);
        for (name, t) in names.iter().zip(truth) {
            let p = fit.param(name).unwrap();
            let z = (p.value - t).abs() / p.stderr.unwrap();
            within1 += (z < 1.0) as usize;
            within3 += (z < 3.0) as usize;
            total += 1;
        }
    }
    let f1 = within1 as f64 / total as f64;
    let f3 = within3 as f64 / total as f64;
    eprintln!(
        "coverage over {SEEDS} seeds: 1σ {f1:.3} (nominal 0.683), 3σ {f3:.4} (nominal 0.9973)"
    );
    // 1500 parameter estimates: about 4 binomial standard deviations around the nominal rates.
    assert!(f3 >= 0.98, "3σ coverage {f3}");
    assert!((0.63..=0.74).contains(&f1), "1σ coverage {f1}");
}
