//! Our fits against `scipy.optimize.curve_fit` on the committed fixtures
//! (`fixtures/make_fixtures.py` made the CSVs and the expected values): parameters to
//! 1e-6 relative, standard errors to 1e-3 relative.

use rheocal_calibrate::data::Records;
use rheocal_calibrate::lawfit::{fit_law, LawRequest, Settings, SigmaChoice};
use serde_json::Value;
use std::path::PathBuf;

/// Agreement asked of the parameter values.
const VALUE_REL: f64 = 1e-6;
/// Agreement asked of the standard errors.
const STDERR_REL: f64 = 1e-3;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

fn check(case: &str) {
    let expected: Value = serde_json::from_str(
        &std::fs::read_to_string(fixture(&format!("{case}.expected.json"))).unwrap(),
    )
    .unwrap();
    let records = Records::read(&fixture(expected["csv"].as_str().unwrap())).unwrap();
    let mut req = LawRequest::new(expected["law"].as_str().unwrap());
    req.sigma = match expected["sigma"].as_str() {
        Some(c) => SigmaChoice::Column(c.into()),
        None => SigmaChoice::Unweighted,
    };
    for (k, v) in expected["fixed"].as_object().unwrap() {
        req.fixed.push((k.clone(), v.as_f64().unwrap()));
    }
    let want = expected["params"].as_object().unwrap();
    // The optional parameters scipy fitted are freed here too.
    let law = rheocal_laws::registry::find(&req.law).unwrap();
    for p in law.params {
        if want.contains_key(p.name) && p.default.is_some() {
            req.freed.push(p.name.into());
        }
    }
    let settings = Settings {
        profile: false,
        ..Settings::default()
    };
    let report = fit_law(&records, &req, settings).unwrap();
    assert_eq!(
        report.free.len(),
        want.len(),
        "{case}: free parameters {:?}",
        report.free
    );
    for (name, w) in want {
        let got = report.param(name).unwrap();
        let (v, s) = (w["value"].as_f64().unwrap(), w["stderr"].as_f64().unwrap());
        let dv = (got.value - v).abs() / v.abs();
        let ds = (got.stderr.unwrap() - s).abs() / s;
        eprintln!("{case} {name}: value rel diff {dv:.1e}, stderr rel diff {ds:.1e}");
        assert!(
            dv < VALUE_REL,
            "{case} {name}: value {} vs scipy {v} (rel {dv:.2e})",
            got.value
        );
        assert!(
            ds < STDERR_REL,
            "{case} {name}: stderr {} vs scipy {s} (rel {ds:.2e})",
            got.stderr.unwrap()
        );
    }
    assert!(report.identifiable, "{case}: {:?}", report.warnings);
}

#[test]
fn jop_matches_scipy() {
    check("jop");
}

#[test]
fn hm_matches_scipy() {
    check("hm");
}

#[test]
fn barker_matches_scipy() {
    check("barker");
}

#[test]
fn phi_hyperbolic_matches_scipy_with_chi2_scaled_errors() {
    check("phi_hyperbolic");
}

#[test]
fn boyer_mu_matches_scipy() {
    check("boyer_mu");
}

#[test]
fn krieger_dougherty_matches_scipy_with_intrinsic_freed() {
    check("krieger_dougherty");
}
