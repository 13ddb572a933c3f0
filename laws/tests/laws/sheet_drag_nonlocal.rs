//! The drag, nonlocal and dimensional test vectors of the formula sheet (§9 drag, §8.1 NGF),
//! each reproduced to the digits the sheet prints, and the Gidaspow switch at εf = 0.8.

use crate::common;
use common::*;
use rheocal_laws::drag::*;
use rheocal_laws::nonlocal::{CooperativityLength, NgfFluidity};

#[test]
fn stokes_drag_and_settling() {
    let f = StokesDrag::new(1e-3, 1e-4).unwrap().eval(1e-3);
    assert_printed(f, "9.424778e-10", "Stokes F");
    // Glass in water, g = 9.81 m/s².
    assert_printed(
        stokes_settling_velocity(2500.0, 1000.0, 1e-3, 1e-4, 9.81),
        "8.175e-3",
        "settling",
    );
}

#[test]
fn gidaspow_air_table_and_its_switch() {
    // sheet §9: air (ηf 1.8e-5, ρf 1.2), d = 1 mm, U = 1 m/s; εf = 0.8 is on the Ergun branch.
    let g = Gidaspow::new(1.8e-5, 1.2, 1e-3).unwrap();
    let rows = [
        (0.4, "3690.000"),
        (0.6, "1560.000"),
        (0.8, "555.000"),
        (0.8000001, "386.7817"),
        (0.9, "149.85993"),
        (0.99, "12.203705"),
    ];
    for (eps, beta) in rows {
        assert_printed(g.eval(eps, 1.0), beta, "Gidaspow beta");
    }
    // The jump at the switch: ratio 1.4349 in air (sheet §9).
    let ratio = g.eval(GIDASPOW_SWITCH_VOIDAGE, 1.0) / g.eval(0.8 + 1e-12, 1.0);
    assert_printed(ratio, "1.4349", "jump ratio air");
    // Water, d = 0.1 mm, U = 1 mm/s: 753500 against 667504, ratio 1.1288.
    let w = Gidaspow::new(1e-3, 1000.0, 1e-4).unwrap();
    assert_printed(w.eval(0.8, 1e-3), "753500", "water Ergun side");
    assert_printed(w.eval(0.8 + 1e-12, 1e-3), "667504", "water Wen-Yu side");
    // The blended law has no jump.
    let b = GidaspowBlend::new(1.8e-5, 1.2, 1e-3).unwrap();
    assert_rel(
        b.eval(0.8 - 1e-12, 1.0),
        b.eval(0.8 + 1e-12, 1.0),
        1e-9,
        "blend continuity",
    );
}

#[test]
fn di_felice_air_table() {
    // sheet §9: εf, Re_p, C_D, χ, F (air, d = 1 mm, U = 1 m/s).
    let law = DiFelice::new(1.8e-5, 1.2, 1e-3).unwrap();
    let rows = [
        (
            0.4,
            "26.666667",
            "2.43209016",
            "3.05177877",
            "3.00445466e-6",
        ),
        (0.6, "40.0", "1.92917276", "3.05337648", "1.55704982e-6"),
        (
            0.8,
            "53.333333",
            "1.65705651",
            "3.06653284",
            "9.90686311e-7",
        ),
        (0.99, "66.0", "1.49044825", "3.08235232", "7.10039140e-7"),
    ];
    for (eps, re, cd, chi, f) in rows {
        let r = law.fluid().reynolds(eps, 1.0);
        assert_printed(r, re, "Re_p");
        assert_printed(DiFelice::cd(r), cd, "C_D");
        assert_printed(DiFelice::chi(r), chi, "chi");
        assert_printed(law.eval(eps, 1.0), f, "F");
    }
}

#[test]
fn beetstra_table() {
    let law = Beetstra::new();
    let rows = [
        (
            0.1,
            [
                "2.4326252614",
                "2.4981602959",
                "3.2180694126",
                "8.5537463009",
            ],
        ),
        (
            0.3,
            [
                "7.0157400676",
                "7.0560944401",
                "8.2793612827",
                "19.6882254802",
            ],
        ),
        (
            0.5,
            [
                "20.5153111992",
                "20.5386912950",
                "22.7739685900",
                "50.4134277847",
            ],
        ),
    ];
    for (phi, values) in rows {
        for (re, v) in [0.1, 1.0, 10.0, 100.0].into_iter().zip(values) {
            assert_printed(law.eval(phi, re), v, "Beetstra F");
        }
    }
}

#[test]
fn ngf_fluidity_and_cooperativity_length() {
    // sheet §8.1: μs 0.3819, b 0.9377, A 0.48, d 1 mm, ρs 2450, P 1000 Pa, μ 0.45.
    let g = NgfFluidity::new(0.3819, 0.9377, 1e-3, 2450.0).unwrap();
    assert_printed(g.eval(0.45, 1000.0), "103.1069", "g_loc");
    // The inverse inertial time sqrt(P/(ρs d²)) that scales g_loc.
    assert_printed(
        (1000.0f64 / 2450.0).sqrt() / 1e-3,
        "638.8766",
        "inertial rate",
    );
    let xi = CooperativityLength::new(0.3819, 0.48, 1e-3).unwrap();
    assert_printed(xi.eval(0.45), "1.839364e-3", "xi");
    // b = (μ2 − μs)/I0 of the Jop glass set (sheet §8.1: 0.93765).
    assert_printed((glass_mu_2() - glass_mu_s()) / GLASS_I0, "0.93765", "b");
}
