//! Well-posedness of μ(I) laws against the formula sheet §3: the criterion table for the
//! Jop glass set, its ill-posed ranges, those of the other three parameter sets, and the
//! Barker–Gray regularised law being well-posed for 0 < I ≤ 10 (seed 001, after eq. 21).

use crate::common;
use common::*;
use rheocal_laws::mu_i::{BarkerGray, HolyoakeMcElwaine, Jop, DEFAULT_ALPHA};
use rheocal_laws::well_posedness::{criterion, criterion_of, ill_posed_ranges, is_well_posed};

fn glass() -> Jop {
    Jop::new(glass_mu_s(), glass_mu_2(), GLASS_I0).unwrap()
}

#[test]
fn criterion_table_of_the_jop_glass_set() {
    let rows = [
        (1e-4, "1.448741e-1"),
        (1e-3, "1.364731e-1"),
        (1e-2, "6.199673e-2"),
        (0.1, "-2.189441e-1"),
        (0.279, "-2.148209e-1"),
        (0.5, "-1.195896e-1"),
        (1.0, "3.700736e-2"),
        (2.0, "1.814613e-1"),
    ];
    let law = glass();
    for (i, c) in rows {
        assert_printed(criterion_of(&law, i), c, "C(I)");
    }
}

#[test]
fn jop_glass_set_is_ill_posed_at_low_and_high_i() {
    let law = glass();
    let r = ill_posed_ranges(&law, 1e-9, 1e3);
    assert_eq!(r.len(), 2, "{r:?}");
    assert_eq!(r[0].0, 1e-9);
    assert_printed(r[0].1, "1.935009e-2", "I1^N");
    assert_printed(r[1].0, "0.8522658", "I2^N");
    assert_eq!(r[1].1, 1e3);
    assert!(!is_well_posed(&law, 1.9e-2) && is_well_posed(&law, 1.95e-2));
    assert!(is_well_posed(&law, 0.85) && !is_well_posed(&law, 0.86));
}

#[test]
fn ill_posed_ranges_of_the_other_sheet_sets() {
    let cases = [
        (
            HolyoakeMcElwaine::new(glass_mu_s(), glass_mu_2(), 0.05, GLASS_I0).unwrap(),
            "1.916858e-2",
            "14.91146",
        ),
        (
            HolyoakeMcElwaine::new(0.342, 0.557, 0.0, 0.069).unwrap(),
            "3.971783e-3",
            "0.2801658",
        ),
        (
            HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap(),
            "3.962813e-3",
            "16.99187",
        ),
    ];
    for (law, lo, hi) in cases {
        let r = ill_posed_ranges(&law, 1e-9, 1e3);
        assert_eq!(r.len(), 2, "{r:?}");
        assert_printed(r[0].1, lo, "I1^N");
        assert_printed(r[1].0, hi, "I2^N");
    }
}

#[test]
fn small_i_limit_of_the_criterion() {
    // sheet §3.1: C ≈ μ² − 4ν for small I.
    let law = glass();
    let i = 1e-7;
    let (mu, dmu) = (law.eval(i), law.deriv(i));
    let nu = i * dmu / mu;
    assert_rel(criterion(mu, dmu, i), mu * mu - 4.0 * nu, 1e-5, "small-I C");
}

#[test]
fn barker_gray_is_well_posed_from_zero_to_ten() {
    // Seed 001 after eq. 21 (Barker & Gray 2017): well-posed for I = 0 to ~10, α = 1.9.
    for hm in [
        HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap(),
        HolyoakeMcElwaine::new(glass_mu_s(), glass_mu_2(), 0.05, GLASS_I0).unwrap(),
    ] {
        let law = BarkerGray::new(hm, DEFAULT_ALPHA, None).unwrap();
        assert!(ill_posed_ranges(&law, 1e-300, 10.0).is_empty());
        // Both sides of the kink at I1, where the left derivative is the low branch's.
        assert!(is_well_posed(&law, law.i1()));
        assert!(criterion(law.eval(law.i1()), hm.deriv(law.i1()), law.i1()) <= 1e-12);
        // And it is ill-posed again above I2^N (sheet §3.2 note 5).
        assert!(!is_well_posed(&law, 20.0));
    }
}

#[test]
fn alpha_above_two_breaks_the_low_branch() {
    // sheet §3.2 note 2: as μ → 0 the low branch is well-posed iff α < 2.
    let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
    let law = BarkerGray::new(hm, 2.5, None).unwrap();
    assert!(!is_well_posed(&law, 1e-200));
}

#[test]
fn small_i_estimate_of_the_lower_root() {
    // sheet §3.1: I1^N ≈ I0 μs³/(4(μ2 − μs)) ≈ 1.5e-2 for the Jop glass set.
    let estimate = GLASS_I0 * glass_mu_s().powi(3) / (4.0 * (glass_mu_2() - glass_mu_s()));
    assert_printed(estimate, "1.5e-2", "small-I estimate");
}

#[test]
fn kink_slopes_of_the_regularised_law() {
    // sheet §3.2 note 3 (set A): left slope 2.938149, right slope 2.791947 at I1^N.
    let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
    let law = BarkerGray::new(hm, DEFAULT_ALPHA, None).unwrap();
    assert_printed(law.deriv(law.i1()), "2.938149", "left slope");
    assert_printed(hm.deriv(law.i1()), "2.791947", "right slope");
}

#[test]
fn low_branch_needs_alpha_between_about_0_07_and_2() {
    // sheet §3.2 note 2: the low branch is well-posed for all μ in (0, μ(I1^N)] only for
    // roughly 0.06–0.08 < α < 2 (computed there for μ(I1^N) = 0.354 and 0.399).
    let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
    let low_branch_ok = |alpha: f64| {
        let law = BarkerGray::new(hm, alpha, None).unwrap();
        ill_posed_ranges(&law, 1e-300, law.i1() * (1.0 - 1e-12)).is_empty()
    };
    assert!(low_branch_ok(0.09) && low_branch_ok(1.0) && low_branch_ok(1.99));
    assert!(!low_branch_ok(0.05) && !low_branch_ok(2.01));
}
