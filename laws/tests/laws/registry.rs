//! The registry contract: every law builds from its typical values, evaluates through
//! `AnyLaw` exactly like its struct, reports resolved parameters, checks arity, and turns
//! bad names and values into one-line errors that name the parameter.

use rheocal_laws::mu_i::{HolyoakeMcElwaine, Jop};
use rheocal_laws::{find, laws, AnyLaw, Law1, LawError};

#[test]
fn names_are_unique_kebab_case_and_findable() {
    let all = laws();
    for (k, s) in all.iter().enumerate() {
        assert!(
            s.name
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-'),
            "{}",
            s.name
        );
        assert!(
            all[k + 1..].iter().all(|t| t.name != s.name),
            "duplicate {}",
            s.name
        );
        assert_eq!(find(s.name).unwrap().name, s.name);
        assert!(!s.args.is_empty() && !s.output.is_empty() && !s.summary.is_empty());
        for p in s.params {
            assert!(p.lower <= p.upper, "{}.{}", s.name, p.name);
        }
    }
    assert!(find("no-such-law").is_none());
}

#[test]
fn every_law_builds_from_typical_values_and_never_panics() {
    for s in laws() {
        let law = AnyLaw::build(s.name, &s.typical_values())
            .unwrap_or_else(|e| panic!("{}: {e}", s.name));
        assert_eq!(law.spec().name, s.name);
        let resolved = law.params();
        assert_eq!(resolved.len(), s.params.len());
        assert!(
            resolved.iter().all(|v| v.is_finite()),
            "{}: {resolved:?}",
            s.name
        );
        // Rebuilding from the resolved values gives the same law.
        let again = AnyLaw::build(s.name, &resolved).unwrap();
        assert_eq!(again.params(), resolved);
        // Wrong arity is NaN; hostile inputs give NaN or a number, never a panic.
        assert!(law.eval(&[]).is_nan() && law.deriv(&[0.1; 5]).is_nan());
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1.0, 0.0, 1e308] {
            let x = vec![bad; s.args.len()];
            let _ = (law.eval(&x), law.deriv(&x));
        }
    }
}

#[test]
fn any_law_matches_the_struct() {
    let jop = AnyLaw::build("jop", &[0.38, 0.64, 0.28]).unwrap();
    let direct = Jop::new(0.38, 0.64, 0.28).unwrap();
    for i in [1e-4, 0.01, 0.3, 3.0] {
        assert_eq!(jop.eval(&[i]), direct.eval(i));
        assert_eq!(jop.deriv(&[i]), direct.deriv(i));
    }
    let hm = AnyLaw::build("hm", &[0.342, 0.557, 0.05, 0.069]).unwrap();
    assert_eq!(
        hm.eval(&[0.1]),
        HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069)
            .unwrap()
            .eval(0.1)
    );
    let mut out = [0.0; 3];
    jop.eval_slice(&[0.01, 0.1, 1.0], &mut out);
    assert_eq!(out[1], direct.eval(0.1));
    let mut d = [0.0; 3];
    direct.deriv_slice(&[0.01, 0.1, 1.0], &mut d);
    assert_eq!(d[2], direct.deriv(1.0));
}

#[test]
fn barker_defaults_and_derived_i1() {
    let s = find("barker").unwrap();
    assert_eq!(s.param("alpha").unwrap().default, Some(1.9));
    assert!(s.param("I1").unwrap().default.unwrap().is_nan());
    // Omitted alpha and I1: alpha = 1.9 and I1 derived (sheet §3.1 glass root 1.935009e-2).
    let law = AnyLaw::build(
        "barker",
        &[
            20.9f64.to_radians().tan(),
            32.76f64.to_radians().tan(),
            0.279,
        ],
    )
    .unwrap();
    let p = law.params();
    assert_eq!(p[3], 1.9);
    assert!((p[4] - 1.935009e-2).abs() < 5e-9, "{p:?}");
    // A given I1 is kept.
    let law = AnyLaw::build("barker-hm", &[0.342, 0.557, 0.05, 0.069, 1.9, 4e-3]).unwrap();
    assert_eq!(law.params()[5], 4e-3);
}

#[test]
fn errors_name_the_parameter() {
    let e = AnyLaw::build("jop", &[0.4, 0.3, 0.3]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "mu_2 must be greater than mu_s (got mu_2 = 0.3, mu_s = 0.4)"
    );
    let e = AnyLaw::build("jop", &[0.4, 0.6]).unwrap_err();
    assert_eq!(
        e,
        LawError::MissingParam {
            law: "jop",
            param: "I0"
        }
    );
    assert_eq!(
        e.to_string(),
        "law jop needs parameter I0 (it has no default)"
    );
    let e = AnyLaw::build("jop", &[0.4, 0.6, 0.3, 1.0]).unwrap_err();
    assert_eq!(e.to_string(), "law jop takes 3 parameter values (got 4)");
    let e = AnyLaw::build("muu", &[]).unwrap_err().to_string();
    assert!(
        e.starts_with("unknown law 'muu'; valid laws: jop, hm, barker, barker-hm"),
        "{e}"
    );
    assert!(!e.contains('\n'));
    let e = AnyLaw::build("phi-hyperbolic", &[0.0, 1.0]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "phi_max must be greater than 0 (got phi_max = 0)"
    );
}

/// Relative step of the central difference in `every_derivative_matches_a_central_difference`.
const FD_REL_STEP: f64 = 1e-6;

#[test]
fn every_derivative_matches_a_central_difference() {
    // Every registered law at its typical parameters and example point: the analytic
    // ∂/∂(first argument) against (f(x + h) − f(x − h))/(2h).
    for s in laws() {
        let law = AnyLaw::build(s.name, &s.typical_values()).unwrap();
        assert_eq!(s.example.len(), s.args.len(), "{}", s.name);
        let x = s.example.to_vec();
        let value = law.eval(&x);
        assert!(value.is_finite(), "{} at {x:?}: {value}", s.name);
        let h = FD_REL_STEP * x[0].abs();
        let (mut up, mut down) = (x.clone(), x.clone());
        up[0] += h;
        down[0] -= h;
        let numeric = (law.eval(&up) - law.eval(&down)) / (2.0 * h);
        let analytic = law.deriv(&x);
        let err = (numeric - analytic).abs() / analytic.abs().max(1e-12 * value.abs().max(1.0));
        assert!(
            err < 1e-6,
            "{}: analytic {analytic:e}, central difference {numeric:e}",
            s.name
        );
    }
}

#[test]
fn spec_domains_match_the_constructors() {
    // Each parameter pushed outside its declared [lower, upper] is rejected by `build`, with
    // an error that names that parameter (the contract generic fits rely on for bounds).
    for s in laws() {
        let good = AnyLaw::build(s.name, &s.typical_values()).unwrap().params();
        for (k, p) in s.params.iter().enumerate() {
            for outside in [p.lower - 1.0 - p.lower.abs(), p.upper + 1.0 + p.upper.abs()] {
                if !outside.is_finite() {
                    continue;
                }
                let mut v = good.clone();
                v[k] = outside;
                let e = AnyLaw::build(s.name, &v)
                    .expect_err(&format!("{}.{} = {outside} accepted", s.name, p.name));
                assert!(
                    e.to_string().starts_with(p.name),
                    "{}.{} = {outside}: {e}",
                    s.name,
                    p.name
                );
            }
        }
    }
}
