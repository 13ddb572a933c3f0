//! Property-based fuzzing of every law of the registry (issue 8), with proptest: arbitrary
//! parameter vectors (typical values rescaled, arbitrary doubles with NaN, ±∞, subnormals and
//! ±1e308, too few or too many values) and arbitrary argument vectors (the example point
//! rescaled, arbitrary doubles, wrong arity) never make `AnyLaw::build`, `eval`, `deriv`,
//! the slice forms or a law's `inverse` panic. Where the law is built:
//! - a NaN argument or a wrong arity gives NaN (NaN is outside every domain);
//! - a negative inertial or viscous number, solid fraction or Θ gives NaN (their domains
//!   start at 0);
//! - the slice forms equal the scalar ones bit for bit;
//! - where f is finite around x, `deriv` matches a central difference loosely (`FD_*`);
//! - `inverse` of NaN is NaN, and where `inverse(f(x))` is finite, f of it gives f(x) back.
//!
//! `cargo test --release -p rheocal-laws --test laws fuzz_laws:: -- --nocapture` prints the case
//! counts.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use rheocal_laws::{laws, AnyLaw, LawSpec};

/// Cases per law (34 laws: about 100 000 cases, a second or two in release).
const CASES_PER_LAW: u32 = 3000;
/// Relative step of the central difference, and a second, smaller one tried when the first
/// straddles a kink or sits near a divergence.
const FD_STEP: f64 = 1e-6;
const FD_SMALL_STEP: f64 = 1e-8;
/// Relative tolerance of the derivative check ("loosely": the difference quotient's
/// truncation error grows near divergences such as φ → φm).
const FD_TOLERANCE: f64 = 1e-3;
/// Decades of magnitude around 1 within which the derivative is checked.
const FD_RANGE: f64 = 50.0;
/// Round-off allowance of the difference quotient in units of ε |f| / h.
const FD_ROUNDOFF: f64 = 1e3;
/// Relative tolerance of f(inverse(f(x))) = f(x).
const INVERSE_TOLERANCE: f64 = 1e-6;
/// Arguments whose domain starts at 0.
const NON_NEGATIVE_ARGS: [&str; 4] = ["I", "Iv", "phi", "Theta"];

/// Doubles of every class, edge values more often than uniform bits would give them.
fn any_double() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => proptest::num::f64::ANY,
        1 => prop::sample::select(vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            1e308,
            -1e308,
            1e-300,
        ]),
    ]
}

/// `v` rescaled by a log-uniform factor in [1e-`decades`, 1e`decades`], sign kept.
fn rescaled(v: f64, decades: f64) -> impl Strategy<Value = f64> {
    (-decades..decades).prop_map(move |e| v * 10f64.powf(e))
}

/// A parameter vector for `spec`: mostly near the typical values (so that most vectors
/// build), sometimes arbitrary, sometimes short (defaults) or long (refused).
fn params(spec: &'static LawSpec) -> impl Strategy<Value = Vec<f64>> {
    let n = spec.params.len();
    let near: Vec<_> = spec
        .params
        .iter()
        .map(|p| {
            prop_oneof![
                12 => rescaled(p.typical, 0.2).boxed(),
                1 => any_double().boxed(),
            ]
        })
        .collect();
    (near, 0..=n + 1, 0u8..10).prop_map(move |(mut v, len, mode)| {
        if mode == 0 {
            v.truncate(len);
        } else if mode == 1 {
            v.push(1.0);
        }
        v
    })
}

/// An argument vector for `spec`: the example point rescaled, or arbitrary, per argument;
/// now and then of the wrong length.
fn args(spec: &'static LawSpec) -> impl Strategy<Value = Vec<f64>> {
    let near: Vec<_> = spec
        .example
        .iter()
        .map(|&x| {
            prop_oneof![
                4 => rescaled(x, 3.0).boxed(),
                1 => rescaled(-x, 3.0).boxed(),
                2 => any_double().boxed(),
            ]
        })
        .collect();
    (near, 0u8..20, 0usize..4).prop_map(|(mut v, mode, len)| {
        if mode == 0 {
            v.truncate(len.min(v.len().saturating_sub(1)));
        } else if mode == 1 {
            v.resize(v.len() + 1 + len, 0.5);
        }
        v
    })
}

/// The law's own inverse in its first argument, where it has one: x such that
/// f(x, rest) = y.
fn inverse(law: &AnyLaw, y: f64, rest: &[f64]) -> Option<f64> {
    let second = rest.first().copied().unwrap_or(f64::NAN);
    Some(match law {
        AnyLaw::Jop(l) => l.inverse(y),
        AnyLaw::Hm(l) => l.inverse(y),
        AnyLaw::Barker(l) => l.inverse(y),
        AnyLaw::BarkerHm(l) => l.inverse(y),
        AnyLaw::PhiHyperbolic(l) => l.inverse(y),
        AnyLaw::PhiLinear(l) => l.inverse(y),
        AnyLaw::BoyerPhi(l) => l.inverse(y),
        AnyLaw::BoyerMu(l) => l.inverse(y),
        AnyLaw::BoyerEtaS(l) => l.inverse(y),
        AnyLaw::BoyerEtaN(l) => l.inverse(y),
        AnyLaw::BoyerHydro(l) => l.inverse(y),
        AnyLaw::Einstein(l) => l.inverse(y),
        AnyLaw::KriegerDougherty(l) => l.inverse(y),
        AnyLaw::MaronPierce(l) => l.inverse(y),
        AnyLaw::Zarraga(l) => l.inverse(y),
        AnyLaw::MorrisBoulayS(l) => l.inverse(y),
        AnyLaw::MorrisBoulayN(l) => l.inverse(y),
        AnyLaw::StokesDrag(l) => l.inverse(y),
        AnyLaw::MuEffPg(l) => l.inverse(y, second),
        AnyLaw::MuEffPs(l) => l.inverse(y, second),
        AnyLaw::KimKamrin(l) => l.inverse(y, second),
        _ => return None,
    })
}

/// Within `FD_RANGE` decades of 1, or zero.
fn moderate_value(v: f64) -> bool {
    v.is_finite() && (v == 0.0 || v.abs().log10().abs() < FD_RANGE)
}

fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// The central difference of `law` in its first argument at `x` with step `h`, if f is
/// finite at both ends.
fn central(law: &AnyLaw, x: &[f64], h: f64) -> Option<(f64, f64)> {
    let (mut up, mut down) = (x.to_vec(), x.to_vec());
    up[0] += h;
    down[0] -= h;
    let (fu, fd) = (law.eval(&up), law.eval(&down));
    (fu.is_finite() && fd.is_finite()).then(|| ((fu - fd) / (2.0 * h), fu.abs() + fd.abs()))
}

/// Every property of the module doc for one law, parameter vector and argument vector.
/// Returns how many of the optional checks (derivative, inverse) applied.
fn check(spec: &'static LawSpec, p: &[f64], x: &[f64]) -> Result<[u32; 3], TestCaseError> {
    let law = match AnyLaw::build(spec.name, p) {
        Ok(law) => law,
        Err(e) => {
            let m = e.to_string();
            prop_assert!(
                !m.is_empty() && !m.contains('\n'),
                "{}: error {m:?}",
                spec.name
            );
            return Ok([0, 0, 0]);
        }
    };
    let (f, d) = (law.eval(x), law.deriv(x));
    let mut out = [0.0; 1];
    law.eval_slice(x, &mut out);
    let arity = spec.args.len();
    if x.len() == arity {
        prop_assert!(
            same(out[0], f),
            "{}: eval_slice {} vs eval {f}",
            spec.name,
            out[0]
        );
        law.deriv_slice(x, &mut out);
        prop_assert!(
            same(out[0], d),
            "{}: deriv_slice {} vs {d}",
            spec.name,
            out[0]
        );
    } else {
        prop_assert!(
            f.is_nan() && d.is_nan(),
            "{}: arity {} gave {f}, {d}",
            spec.name,
            x.len()
        );
        return Ok([1, 0, 0]);
    }
    if x.iter().any(|v| v.is_nan()) {
        prop_assert!(
            f.is_nan() && d.is_nan(),
            "{}({x:?}) = {f}, deriv {d}",
            spec.name
        );
    }
    for (k, name) in spec.args.iter().enumerate() {
        if NON_NEGATIVE_ARGS.contains(name) && x[k] < 0.0 {
            prop_assert!(f.is_nan(), "{}: {name} = {} < 0 gave {f}", spec.name, x[k]);
        }
    }
    let mut applied = [1, 0, 0];
    // Difference quotients (and the analytic forms' intermediate products) overflow or
    // underflow at extreme magnitudes: check the derivative and the inverse where arguments,
    // parameters and value are within `FD_RANGE` decades of 1.
    let moderate = |v: &f64| moderate_value(*v);
    let moderate = x.iter().all(moderate) && x[0] != 0.0 && law.params().iter().all(moderate);
    let moderate = moderate && moderate_value(f);
    if d.is_finite() && moderate {
        let tries = [FD_STEP, FD_SMALL_STEP].map(|r| central(&law, x, r * x[0].abs()));
        if tries.iter().all(Option::is_some) {
            applied[1] = 1;
            let ok = tries.iter().zip([FD_STEP, FD_SMALL_STEP]).any(|(t, r)| {
                let (num, scale) = t.unwrap();
                let roundoff = FD_ROUNDOFF * f64::EPSILON * scale / (r * x[0].abs());
                (num - d).abs() <= FD_TOLERANCE * d.abs().max(num.abs()) + roundoff
            });
            prop_assert!(
                ok,
                "{}: deriv {d:e} at {x:?} vs differences {tries:?}",
                spec.name
            );
        }
    }
    if let Some(nan_in) = inverse(&law, f64::NAN, &x[1..]) {
        prop_assert!(nan_in.is_nan(), "{}: inverse(NaN) = {nan_in}", spec.name);
        // An arbitrary value: any answer, but no panic.
        let _ = inverse(&law, x[0], &x[1..]);
        if moderate {
            let xi = inverse(&law, f, &x[1..]).unwrap();
            if xi.is_finite() {
                applied[2] = 1;
                let mut back = x.to_vec();
                back[0] = xi;
                let fb = law.eval(&back);
                prop_assert!(
                    (fb - f).abs() <= INVERSE_TOLERANCE * f.abs().max(1e-300),
                    "{}: f({x:?}) = {f}, inverse {xi}, f of it {fb}",
                    spec.name
                );
            }
        }
    }
    Ok(applied)
}

#[test]
fn every_law_survives_arbitrary_parameters_and_arguments() {
    let mut totals = [0u64; 4];
    for spec in laws() {
        // A fixed seed: a failure replays, CI sees the same cases.
        let config = Config {
            cases: CASES_PER_LAW,
            failure_persistence: None,
            ..Config::default()
        };
        let rng = TestRng::deterministic_rng(RngAlgorithm::ChaCha);
        let mut runner = TestRunner::new_with_rng(config, rng);
        let counts = std::cell::Cell::new([0u64; 4]);
        runner
            .run(&(params(spec), args(spec)), |(p, x)| {
                let a = check(spec, &p, &x)?;
                let mut c = counts.get();
                c[0] += 1;
                for k in 0..3 {
                    c[k + 1] += a[k] as u64;
                }
                counts.set(c);
                Ok(())
            })
            .unwrap_or_else(|e| panic!("{}: {e}", spec.name));
        let c = counts.get();
        println!(
            "{:<22} {:>6} cases, {:>6} built, {:>6} derivative checks, {:>6} inverse round trips",
            spec.name, c[0], c[1], c[2], c[3]
        );
        for k in 0..4 {
            totals[k] += c[k];
        }
        // Most vectors must build and most built points must be checked: the generator
        // would otherwise test only refusals.
        assert!(
            c[1] * 4 > c[0],
            "{}: only {} of {} built",
            spec.name,
            c[1],
            c[0]
        );
    }
    println!(
        "laws fuzz: {} laws, {} cases, {} built, {} derivative checks, {} inverse round trips",
        laws().len(),
        totals[0],
        totals[1],
        totals[2],
        totals[3]
    );
    assert!(totals[2] > 0 && totals[3] > 0);
}
