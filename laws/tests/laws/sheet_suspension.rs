//! The dilatancy and suspension test vectors of the formula sheet (§4 Φ(I), §5 Boyer,
//! §6 relative viscosities), each reproduced to the digits the sheet prints.

use crate::common;
use common::*;
use rheocal_laws::dilatancy::{BoyerPhi, PhiHyperbolic};
use rheocal_laws::suspension::*;

#[test]
fn hyperbolic_dilatancy_table() {
    // sheet §4: Φ = 0.583/(1 + I).
    let law = PhiHyperbolic::new(0.583, 1.0).unwrap();
    let rows = [
        (0.0, "0.583"),
        (1e-3, "0.5824175824"),
        (1e-2, "0.5772277228"),
        (0.1, "0.5300000000"),
        (0.3, "0.4484615385"),
        (0.5, "0.3886666667"),
    ];
    for (i, phi) in rows {
        assert_printed(law.eval(i), phi, "Phi(I)");
        assert_rel(law.inverse(law.eval(i)) + 1.0, i + 1.0, 1e-15, "I(Phi)");
    }
}

#[test]
fn boyer_mu_of_iv_table() {
    // sheet §5: Iv, μ, μ', φ, contact part, hydrodynamic part (μ1 0.32, μ2 0.7, I0 0.005, φm 0.585).
    let mu = BoyerMu::new(0.32, 0.7, 0.005, 0.585).unwrap();
    let phi = BoyerPhi::new(0.585).unwrap();
    let rows = [
        (
            1e-5,
            "0.3253933141",
            "307.938463",
            "0.5831558991",
            "0.3207584830",
            "0.0046348311",
        ),
        (
            1e-4,
            "0.3421759804",
            "147.173827",
            "0.5792079208",
            "0.3274509804",
            "0.0147250000",
        ),
        (
            1e-3,
            "0.4305816441",
            "76.9019332",
            "0.5670677434",
            "0.3833333333",
            "0.0472483108",
        ),
        (
            5e-3,
            "0.6184143667",
            "30.3414367",
            "0.5463660837",
            "0.5100000000",
            "0.1084143667",
        ),
        (
            1e-2,
            "0.7295833333",
            "16.7569444",
            "0.5318181818",
            "0.5733333333",
            "0.1562500000",
        ),
        (
            0.1,
            "1.2443878697",
            "3.48475114",
            "0.4444519521",
            "0.6819047619",
            "0.5624831078",
        ),
        (
            0.5,
            "2.2303812912",
            "2.04159392",
            "0.3426850660",
            "0.6962376238",
            "1.5341436675",
        ),
        (
            1.0,
            "3.1606094527",
            "1.73313114",
            "0.2925",
            "0.6981094527",
            "2.4625",
        ),
    ];
    for (iv, m, dm, p, c, h) in rows {
        assert_printed(mu.eval(iv), m, "mu(Iv)");
        assert_printed(mu.deriv(iv), dm, "mu'(Iv)");
        assert_printed(phi.eval(iv), p, "phi(Iv)");
        assert_printed(mu.contact(iv), c, "contact part");
        assert_printed(mu.hydro(iv), h, "hydrodynamic part");
        assert_rel(phi.inverse(phi.eval(iv)), iv, 1e-12, "Iv(phi)");
    }
}

#[test]
fn boyer_viscosities_table() {
    // sheet §5: φ, Iv(φ), η_s, η_n.
    let es = BoyerEtaS::new(0.32, 0.7, 0.005, 0.585).unwrap();
    let en = BoyerEtaN::new(0.585).unwrap();
    let phi = BoyerPhi::new(0.585).unwrap();
    let rows = [
        (0.10, "23.5225", "1.3313017002", "4.2512488043e-2"),
        (0.30, "0.9025", "3.3127771037", "1.1080332410"),
        (0.40, "0.21390625", "7.3940475576", "4.6749452155"),
        (0.50, "2.89e-2", "31.885045064", "34.602076125"),
        (0.55, "4.04958678e-3", "144.99341860", "246.93877551"),
        (0.58, "7.43162901e-5", "4551.4569361", "13456.0"),
    ];
    for (p, iv, s, n) in rows {
        assert_printed(phi.inverse(p), iv, "Iv(phi)");
        assert_printed(es.eval(p), s, "eta_s");
        assert_printed(en.eval(p), n, "eta_n");
    }
}

#[test]
fn relative_viscosity_table() {
    // sheet §6: Einstein, KD φm 0.64, KD φm 0.585, MP φm 0.64, Zarraga φm 0.62, MB η_s, MB η_n,
    // Boyer hydrodynamic part (φm 0.585). [η] = 2.5; Morris–Boulay φm 0.68, Ks 0.1, Kn 0.75.
    let rows = [
        (
            0.05,
            [
                "1.125",
                "1.13900266",
                "1.13958847",
                "1.17667337",
                "1.14482221",
                "1.13555052",
                "0.00472411",
                "1.13668224",
            ],
        ),
        (
            0.10,
            [
                "1.25",
                "1.31237498",
                "1.31543127",
                "1.40466392",
                "1.34134387",
                "1.29607610",
                "0.02229489",
                "1.30154639",
            ],
        ),
        (
            0.20,
            [
                "1.50",
                "1.82122531",
                "1.84386507",
                "2.11570248",
                "2.01454689",
                "1.72569444",
                "0.13020833",
                "1.75974026",
            ],
        ),
        (
            0.30,
            [
                "1.75",
                "2.75119701",
                "2.86256163",
                "3.54325260",
                "3.60454463",
                "2.40443213",
                "0.46745152",
                "2.53947368",
            ],
        ),
        (
            0.40,
            [
                "2.00",
                "4.80341347",
                "5.38550956",
                "7.11111111",
                "8.77823880",
                "3.63265306",
                "1.53061224",
                "4.16216216",
            ],
        ),
        (
            0.50,
            [
                "2.25",
                "11.37844989",
                "16.79539705",
                "20.89795918",
                "42.80621087",
                "6.49382716",
                "5.78703704",
                "9.60294118",
            ],
        ),
        (
            0.55,
            [
                "2.375",
                "23.07278097",
                "61.48454157",
                "50.56790123",
                "191.84211345",
                "9.98224852",
                "13.42455621",
                "23.98214286",
            ],
        ),
    ];
    let laws: [(&str, Box<dyn rheocal_laws::Law1>); 8] = [
        ("Einstein", Box::new(Einstein::new())),
        (
            "KD 0.64",
            Box::new(KriegerDougherty::new(0.64, 2.5).unwrap()),
        ),
        (
            "KD 0.585",
            Box::new(KriegerDougherty::new(0.585, 2.5).unwrap()),
        ),
        ("Maron-Pierce", Box::new(MaronPierce::new(0.64).unwrap())),
        ("Zarraga", Box::new(Zarraga::new(0.62).unwrap())),
        (
            "Morris-Boulay s",
            Box::new(MorrisBoulayS::new(0.68, 0.1).unwrap()),
        ),
        (
            "Morris-Boulay n",
            Box::new(MorrisBoulayN::new(0.68, 0.75).unwrap()),
        ),
        ("Boyer hydro", Box::new(BoyerHydro::new(0.585).unwrap())),
    ];
    for (phi, values) in rows {
        for ((name, law), v) in laws.iter().zip(values) {
            assert_printed(law.eval(phi), v, name);
        }
    }
}
