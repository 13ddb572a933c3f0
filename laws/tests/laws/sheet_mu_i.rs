//! The μ(I) test vectors of the formula sheet (§1 Jop, §2 Holyoake–McElwaine, §3.2
//! Barker–Gray), each reproduced to the digits the sheet prints.

use crate::common;
use common::*;
use rheocal_laws::mu_i::{BarkerGray, HolyoakeMcElwaine, Jop, DEFAULT_ALPHA};

fn glass() -> Jop {
    Jop::new(glass_mu_s(), glass_mu_2(), GLASS_I0).unwrap()
}

#[test]
fn jop_glass_beads_table() {
    // sheet §1: I, μ, μ', ν
    let rows = [
        (1e-4, "0.3819565992", "0.9369823920", "2.453112e-4"),
        (1e-3, "0.3827971728", "0.9309686144", "2.432015e-3"),
        (1e-2, "0.3909149614", "0.8738872782", "2.235492e-2"),
        (0.1, "0.4508880699", "0.5081274801", "0.1126948159"),
        (0.279, "0.5126656261", "0.2344135461", "0.1275712200"),
        (0.5, "0.5497739826", "0.1202752276", "0.1093860672"),
        (1.0, "0.5864019741", "0.0446179912", "0.0760877234"),
        (2.0, "0.6114420841", "0.0140527866", "0.0459660432"),
    ];
    let law = glass();
    for (i, mu, dmu, nu) in rows {
        assert_printed(law.eval(i), mu, "mu");
        assert_printed(law.deriv(i), dmu, "mu'");
        assert_printed(i * law.deriv(i) / law.eval(i), nu, "nu");
        // Conditioning bound: a rounding of μ by 2 ulp moves I by 2ε μ/μ'.
        let back = law.inverse(law.eval(i));
        assert!(
            (back - i).abs() <= 2.0 * f64::EPSILON * law.eval(i) / law.deriv(i),
            "inverse at I = {i}: {back}"
        );
    }
    assert_rel(
        law.eval(0.279),
        0.5 * (glass_mu_s() + glass_mu_2()),
        1e-15,
        "mu(I0)",
    );
}

#[test]
fn jop_dimensional_check() {
    // sheet §1: P = 1000 Pa, d = 0.5 mm, ρs = 2450, γ̇ = 10 s⁻¹.
    let i = rheocal_laws::numbers::inertial_number(10.0, 0.5e-3, 1000.0, 2450.0);
    assert_printed(i, "7.8262379212e-3", "I");
    let mu = glass().eval(i);
    assert_printed(mu, "0.3890009418", "mu");
    assert_printed(mu * 1000.0 / 10.0, "38.9000941801", "eta");
}

#[test]
fn holyoake_mcelwaine_set_a_and_b() {
    let a = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
    let rows_a = [
        (1e-4, "0.3423111505", "3.1070745223"),
        (1e-3, "0.3450721429", "3.0289693878"),
        (1e-2, "0.3692784810", "2.3888799872"),
        (0.1, "0.4721775148", "0.56107979412"),
        (0.5, "0.5528963093", "0.095085572382"),
        (1.0, "0.5898952292", "0.062773405813"),
        (2.0, "0.6464949251", "0.053409896044"),
        (10.0, "1.0521003079", "0.050143975780"),
    ];
    for (i, mu, dmu) in rows_a {
        assert_printed(a.eval(i), mu, "set A mu");
        assert_printed(a.deriv(i), dmu, "set A mu'");
        let back = a.inverse(a.eval(i));
        assert!(
            (back - i).abs() <= 2.0 * f64::EPSILON * a.eval(i) / a.deriv(i),
            "set A inverse at I = {i}: {back}"
        );
    }
    let b = HolyoakeMcElwaine::new(glass_mu_s(), glass_mu_2(), 0.05, GLASS_I0).unwrap();
    let rows_b = [
        (1e-4, "0.3819566010", "0.93701821507"),
        (1e-3, "0.3827973514", "0.93132511946"),
        (1e-2, "0.3909322625", "0.87728762067"),
        (0.1, "0.4522073311", "0.53103180405"),
        (0.5, "0.5658201957", "0.16386160356"),
        (1.0, "0.6254950155", "0.092238756313"),
        (2.0, "0.6991998726", "0.063303427919"),
        (10.0, "1.1227963409", "0.050653958937"),
    ];
    for (i, mu, dmu) in rows_b {
        assert_printed(b.eval(i), mu, "set B mu");
        assert_printed(b.deriv(i), dmu, "set B mu'");
    }
}

#[test]
fn barker_gray_set_a() {
    let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
    let law = BarkerGray::new(hm, DEFAULT_ALPHA, None).unwrap();
    // sheet §3.2 caveat 1, consistent convention: I1 = 3.9628130173e-3, A = 1.5640679066e4.
    assert_printed(law.i1(), "3.9628130173e-3", "I1");
    assert_printed(law.a(), "1.5640679066e4", "A");
    let rows = [
        (1e-8, "0.2601305200", "4.632232e5"),
        (1e-6, "0.2845058474", "6.060242e3"),
        (1e-4, "0.3173322439", "84.09284"),
        (1e-3, "0.3386694514", "10.22220"),
        (1e-2, "0.3692784810", "2.388880"),
        (0.1, "0.4721775148", "0.5610798"),
        (0.5, "0.5528963093", "0.09508557"),
        (2.0, "0.6464949251", "0.05340990"),
    ];
    for (i, mu, dmu) in rows {
        assert_printed(law.eval(i), mu, "barker-hm set A mu");
        assert_printed(law.deriv(i), dmu, "barker-hm set A mu'");
    }
    assert_printed(law.eval(law.i1()), "0.3536880087", "mu(I1)");
}

#[test]
fn barker_gray_set_b() {
    let hm = HolyoakeMcElwaine::new(glass_mu_s(), glass_mu_2(), 0.05, GLASS_I0).unwrap();
    let law = BarkerGray::new(hm, DEFAULT_ALPHA, None).unwrap();
    assert_printed(law.i1(), "1.916858e-2", "I1");
    assert_printed(law.a(), "2.967676e3", "A");
    let rows = [
        (1e-8, "0.2681893351"),
        (1e-6, "0.2951471294"),
        (1e-4, "0.3323061823"),
        (1e-3, "0.3570555009"),
        (1e-2, "0.3883107241"),
        (0.1, "0.4522073311"),
        (0.5, "0.5658201957"),
        (2.0, "0.6991998726"),
    ];
    for (i, mu) in rows {
        assert_printed(law.eval(i), mu, "barker-hm set B mu");
    }
    assert_printed(law.eval(law.i1()), "0.3987425053", "mu(I1)");
}

#[test]
fn barker_gray_openfoam_convention() {
    // sheet §3.2 caveat 1: OpenFOAM-muI finds I1 with the μ∞ = 0 form, builds A with μ∞.
    let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
    let i1 = BarkerGray::i1_openfoam(&hm).unwrap();
    assert_printed(i1, "3.9717827583e-3", "OpenFOAM I1");
    // ... which is the exact root of the Jop form (3.971783e-3, sheet §3.1) to 1e-9 absolute.
    let jop = Jop::new(0.342, 0.557, 0.069).unwrap();
    let exact = BarkerGray::i1_from_criterion(&jop).unwrap();
    assert_printed(exact, "3.971783e-3", "Jop-form root");
    assert!((exact - i1).abs() <= rheocal_laws::mu_i::OPENFOAM_I1_ABS_TOL);
    let law = BarkerGray::new(hm, DEFAULT_ALPHA, Some(i1)).unwrap();
    assert_printed(law.a(), "1.5642408412e4", "OpenFOAM A");
}

#[test]
fn barker_classical_upper_branch_uses_the_jop_roots() {
    // With the Jop upper branch, I1 is the lower Jop root of the glass set (sheet §3.1 table).
    let law = BarkerGray::new(glass(), DEFAULT_ALPHA, None).unwrap();
    assert_printed(law.i1(), "1.935009e-2", "I1");
    assert_printed(law.eval(law.i1()), "0.3988298", "mu(I1)");
    assert_rel(
        law.eval(law.i1()),
        law.eval(law.i1() * (1.0 + 1e-15)),
        1e-14,
        "continuity",
    );
}
