//! The laws at the edges of their domains — I = 0, Iv = 0, φ = 0, subnormal, `LARGE_ARG`
//! and beyond, f64::MAX — return their limits or finite values and raise none of the
//! floating-point exceptions a host may trap (invalid, division by zero, overflow), read
//! from the SSE status register around each call.

use rheocal_laws::dilatancy::{BoyerPhi, PhiHyperbolic, PhiLinear};
use rheocal_laws::edges::{LARGE_ARG, SUBNORMAL_FLOOR};
use rheocal_laws::mu_i::{BarkerGray, HolyoakeMcElwaine, Jop, DEFAULT_ALPHA};
use rheocal_laws::nonlocal::KimKamrin;
use rheocal_laws::suspension::BoyerMu;
use rheocal_laws::AnyLaw;

/// Invalid (0x1), division by zero (0x4) and overflow (0x8) in MXCSR.
#[cfg(target_arch = "x86_64")]
const TRAPPED: u32 = 0x0d;

/// `f()` and the trapped-exception flags it raised.
#[cfg(target_arch = "x86_64")]
#[allow(deprecated)]
fn flags_of(f: impl FnOnce() -> f64) -> (f64, u32) {
    use std::arch::x86_64::{_mm_getcsr, _mm_setcsr};
    unsafe { _mm_setcsr(_mm_getcsr() & !0x3f) };
    let v = std::hint::black_box(f());
    (v, unsafe { _mm_getcsr() } & TRAPPED)
}

/// The edges of an I-like argument.
const EDGES: [f64; 9] = [
    0.0,
    5e-324,
    f64::MIN_POSITIVE,
    1e-300,
    LARGE_ARG,
    1.0000000000000002e150,
    1e200,
    1e300,
    f64::MAX,
];

#[cfg(target_arch = "x86_64")]
#[test]
fn no_trapped_exception_inside_the_domain_at_any_edge() {
    // The laws `rheocal export` writes, at their typical parameters.
    let names = [
        "jop",
        "hm",
        "barker",
        "barker-hm",
        "phi-hyperbolic",
        "phi-linear",
        "boyer-phi",
        "boyer-mu",
        "boyer-eta-s",
        "krieger-dougherty",
        "maron-pierce",
        "mu-eff-pg",
        "mu-eff-ps",
        "kim-kamrin",
    ];
    for name in names {
        let spec = rheocal_laws::find(name).unwrap();
        let law = AnyLaw::build(name, &spec.typical_values()).unwrap();
        let second: &[f64] = match spec.args.get(1) {
            None => &[],
            Some(&"Theta") => &[5e-324, 1e-300, 1e-3, 1.0, 1e300],
            Some(_) => &[0.0, 0.5, 1.0],
        };
        let firsts: Vec<f64> = if spec.args[0] == "phi" {
            vec![0.0, 5e-324, 0.3, 0.6399999999999999]
        } else {
            EDGES.to_vec()
        };
        for &a in &firsts {
            let points: Vec<Vec<f64>> = if second.is_empty() {
                vec![vec![a]]
            } else {
                second.iter().map(|&b| vec![a, b]).collect()
            };
            for x in points {
                let (v, fv) = flags_of(|| law.eval(std::hint::black_box(&x)));
                let (d, fd) = flags_of(|| law.deriv(std::hint::black_box(&x)));
                if !v.is_nan() {
                    assert_eq!((fv, fd), (0, 0), "{name} at {x:?}: flags (eval, deriv)");
                    assert!(v.is_finite(), "{name} at {x:?}: value {v}");
                    assert!(!d.is_nan(), "{name} at {x:?}: slope NaN");
                }
            }
        }
    }
}

#[test]
fn limits_at_zero_are_returned_exactly() {
    let jop = Jop::new(0.38, 0.64, 0.28).unwrap();
    assert_eq!(jop.eval(0.0), 0.38);
    assert_eq!(jop.inverse(0.64), f64::INFINITY);
    let barker = BarkerGray::new(jop, DEFAULT_ALPHA, None).unwrap();
    assert_eq!((barker.eval(0.0), barker.deriv(0.0)), (0.0, f64::INFINITY));
    assert_eq!(barker.inverse(0.0), 0.0);
    assert_eq!(barker.inverse(1e-200), 0.0);
    let boyer = BoyerMu::new(0.32, 0.7, 0.005, 0.585).unwrap();
    assert_eq!((boyer.eval(0.0), boyer.deriv(0.0)), (0.32, f64::INFINITY));
    // Just above the switch Iv = I0·MIN_POSITIVE the two contact forms agree.
    let iv = 0.005 * f64::MIN_POSITIVE;
    assert!((boyer.contact(iv) - 0.32).abs() < 1e-300);
    assert_eq!(BoyerPhi::new(0.585).unwrap().deriv(0.0), f64::NEG_INFINITY);
}

#[test]
fn subnormal_arguments_get_the_slope_at_the_floor() {
    let jop = Jop::new(0.38, 0.64, 0.28).unwrap();
    let barker = BarkerGray::new(jop, DEFAULT_ALPHA, None).unwrap();
    let floor = barker.deriv(SUBNORMAL_FLOOR);
    assert!(floor.is_finite() && floor > 1e300, "{floor}");
    assert_eq!(barker.deriv(5e-324), floor);
    // The value itself is still taken at the true I: smaller than at the floor.
    assert!(barker.eval(5e-324) < barker.eval(SUBNORMAL_FLOOR));
    let kk = KimKamrin::new(jop, 1.0, 1.5, 1.0 / 6.0).unwrap();
    assert_eq!(kk.deriv(5e-324, 0.01), kk.deriv(SUBNORMAL_FLOOR, 0.01));
}

#[test]
fn large_arguments_keep_their_asymptotes() {
    let jop = Jop::new(0.38, 0.64, 0.28).unwrap();
    assert_eq!(jop.eval(f64::MAX), 0.64);
    // (μ2 − μs) I0/I², below the smallest normal number here (the old (I0 + I)² overflowed).
    let d = jop.deriv(1e160);
    assert!(
        (d / ((0.64 - 0.38) * 0.28 * 1e-320) - 1.0).abs() < 1e-3,
        "{d}"
    );
    assert!(jop.deriv(f64::MAX) >= 0.0);
    let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
    assert!((hm.eval(1e300) / 5e298 - 1.0).abs() < 1e-15);
    assert!((hm.deriv(1e300) - 0.05).abs() < 1e-15);
    // The two forms meet at LARGE_ARG (to rounding).
    let above = LARGE_ARG * (1.0 + f64::EPSILON);
    assert!((hm.eval(above) / hm.eval(LARGE_ARG) - 1.0).abs() < 1e-14);
    assert!((hm.inverse(hm.eval(1e200)) / 1e200 - 1.0).abs() < 1e-14);
    let ph = PhiHyperbolic::new(0.583, 2.0).unwrap();
    assert!((ph.eval(f64::MAX) / (0.583 / 2.0 / f64::MAX) - 1.0).abs() < 1e-15);
    assert!((ph.eval(above) / ph.eval(LARGE_ARG) - 1.0).abs() < 1e-14);
    assert!(PhiLinear::new(0.6, 2.0).unwrap().eval(f64::MAX).is_nan());
    // Kim–Kamrin past I_direct_max: the log form, equal to μ (θc I^θn/Θ)^p.
    let kk = KimKamrin::new(jop, 1.0, 1.5, 1.0 / 6.0).unwrap();
    assert!((kk.eval(1e300, 1.0) / (0.64 * 1e75) - 1.0).abs() < 1e-12);
    let i = kk.i_direct_max() * 0.5;
    let direct = 0.64 * (i.powf(1.5)).powf(1.0 / 6.0);
    assert!((kk.eval(i, 1.0) / direct - 1.0).abs() < 1e-12);
}
