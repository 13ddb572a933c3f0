//! Registry entries of the suspension family: boyer-mu, boyer-eta-s, boyer-eta-n,
//! boyer-hydro, einstein, krieger-dougherty, maron-pierce, zarraga, morris-boulay-s,
//! morris-boulay-n, breard-eta-s.

use super::{optional_param, required, LawSpec, ParamSpec, Registered};
use crate::error::LawError;
use crate::suspension::*;

const INF: f64 = f64::INFINITY;
const MU_1: ParamSpec = required(
    "mu_1",
    "1",
    "contact friction at Iv -> 0 (>= 0)",
    0.0,
    INF,
    0.32,
);
const MU_2: ParamSpec = required(
    "mu_2",
    "1",
    "contact friction at Iv -> inf (> mu_1)",
    0.0,
    INF,
    0.7,
);
const I0: ParamSpec = required("I0", "1", "viscous-number scale (> 0)", 0.0, INF, 0.005);
const PHI_M: ParamSpec = required("phi_m", "1", "jamming fraction, in (0, 1]", 0.0, 1.0, 0.585);
const BOYER: &[ParamSpec] = &[MU_1, MU_2, I0, PHI_M];

impl Registered for BoyerMu {
    const SPEC: LawSpec = LawSpec {
        name: "boyer-mu",
        family: "suspension",
        summary: "mu = mu_1 + (mu_2 - mu_1)/(1 + I0/Iv) + Iv + 5/2 phi_m Iv^(1/2)  (Boyer, Guazzelli & Pouliquen 2011)",
        args: &["Iv"],
        output: "mu",
        example: &[0.01],
        params: BOYER,
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        BoyerMu::new(v[0], v[1], v[2], v[3])
    }
    fn values(&self) -> Vec<f64> {
        self.params().to_vec()
    }
}

impl Registered for BoyerEtaS {
    const SPEC: LawSpec = LawSpec {
        name: "boyer-eta-s",
        family: "suspension",
        summary: "eta_s = 1 + 5/2 phi/(1 - phi/phi_m) + mu_c(phi) (phi/(phi_m - phi))^2  (Boyer et al. 2011)",
        args: &["phi"],
        output: "eta_s",
        example: &[0.4],
        params: BOYER,
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        BoyerEtaS::new(v[0], v[1], v[2], v[3])
    }
    fn values(&self) -> Vec<f64> {
        self.params().to_vec()
    }
}

/// The one-parameter (φm) laws of the family share this shape.
macro_rules! phi_m_law {
    ($ty:ty, $name:literal, $summary:literal, $output:literal, $typical:expr) => {
        impl Registered for $ty {
            const SPEC: LawSpec = LawSpec {
                name: $name,
                family: "suspension",
                summary: $summary,
                args: &["phi"],
                output: $output,
                example: &[0.3],
                params: &[required(
                    "phi_m",
                    "1",
                    "maximum packing fraction, in (0, 1]",
                    0.0,
                    1.0,
                    $typical,
                )],
            };
            fn from_values(v: &[f64]) -> Result<Self, LawError> {
                <$ty>::new(v[0])
            }
            fn values(&self) -> Vec<f64> {
                vec![self.phi_m()]
            }
        }
    };
}

phi_m_law!(
    BoyerEtaN,
    "boyer-eta-n",
    "eta_n = (phi/(phi_m - phi))^2  (Boyer et al. 2011)",
    "eta_n",
    0.585
);
phi_m_law!(
    BoyerHydro,
    "boyer-hydro",
    "eta = 1 + 5/2 phi/(1 - phi/phi_m)  (Boyer et al. 2011 hydrodynamic part)",
    "eta_s",
    0.585
);
phi_m_law!(
    MaronPierce,
    "maron-pierce",
    "eta_r = (1 - phi/phi_m)^-2  (Maron & Pierce 1956)",
    "eta_s",
    0.64
);
phi_m_law!(
    Zarraga,
    "zarraga",
    "eta_r = exp(-2.34 phi)/(1 - phi/phi_m)^3  (Zarraga, Hill & Leighton 2000)",
    "eta_s",
    0.62
);

impl Registered for Einstein {
    const SPEC: LawSpec = LawSpec {
        name: "einstein",
        family: "suspension",
        summary: "eta_r = 1 + 5/2 phi  (Einstein 1906/1911; dilute limit)",
        args: &["phi"],
        output: "eta_s",
        example: &[0.05],
        params: &[],
    };
    fn from_values(_: &[f64]) -> Result<Self, LawError> {
        Ok(Einstein::new())
    }
    fn values(&self) -> Vec<f64> {
        Vec::new()
    }
}

/// The (φm, optional coefficient) laws of the family share this shape.
macro_rules! phi_m_k_law {
    ($ty:ty, $name:literal, $summary:literal, $output:literal, $phi_m:expr, $k:literal, $k_doc:literal, $k_default:expr) => {
        impl Registered for $ty {
            const SPEC: LawSpec = LawSpec {
                name: $name,
                family: "suspension",
                summary: $summary,
                args: &["phi"],
                output: $output,
                example: &[0.3],
                params: &[
                    required(
                        "phi_m",
                        "1",
                        "maximum packing fraction, in (0, 1]",
                        0.0,
                        1.0,
                        $phi_m,
                    ),
                    optional_param($k, "1", $k_doc, 0.0, INF, $k_default, $k_default),
                ],
            };
            fn from_values(v: &[f64]) -> Result<Self, LawError> {
                <$ty>::new(v[0], v[1])
            }
            fn values(&self) -> Vec<f64> {
                self.params().to_vec()
            }
        }
    };
}

phi_m_k_law!(
    KriegerDougherty,
    "krieger-dougherty",
    "eta_r = (1 - phi/phi_m)^(-intrinsic phi_m)  (Krieger & Dougherty 1959)",
    "eta_s",
    0.64,
    "intrinsic",
    "intrinsic viscosity [eta] (> 0; 5/2 for spheres)",
    crate::suspension::EINSTEIN_INTRINSIC
);
phi_m_k_law!(
    MorrisBoulayS,
    "morris-boulay-s",
    "eta_s = 1 + 5/2 phi/(1 - phi/phi_m) + K_s (phi/phi_m)^2 (1 - phi/phi_m)^-2  (Morris & Boulay 1999)",
    "eta_s",
    0.68,
    "K_s",
    "contact shear coefficient (>= 0)",
    0.1
);
phi_m_k_law!(
    MorrisBoulayN,
    "morris-boulay-n",
    "eta_n = K_n (phi/phi_m)^2 (1 - phi/phi_m)^-2  (Morris & Boulay 1999)",
    "eta_n",
    0.68,
    "K_n",
    "contact normal coefficient (>= 0)",
    0.75
);

impl Registered for BreardEtaS {
    const SPEC: LawSpec = LawSpec {
        name: "breard-eta-s",
        family: "suspension",
        summary: "eta_s = St mu_c(phi)/I(phi)^2 + 1 + 5/2 phi/(1 - phi/phi_m), I = (phi_m - phi)/(a phi)  (seed 001 eq. 34 made consistent; = eq. 34 at St = 1)",
        args: &["phi", "St"],
        output: "eta_s",
        example: &[0.4, 10.0],
        params: &[
            required("mu_1", "1", "static friction (>= 0)", 0.0, INF, 0.355),
            required("mu_2", "1", "limiting friction (> mu_1)", 0.0, INF, 1.04),
            required("I0", "1", "inertial-number scale (> 0)", 0.0, INF, 0.289),
            required("phi_m", "1", "maximum packing fraction, in (0, 1]", 0.0, 1.0, 0.583),
            required("a", "1", "dilatancy rate of phi = phi_m/(1 + a I) (> 0)", 0.0, INF, 1.0),
        ],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        BreardEtaS::new(v[0], v[1], v[2], v[3], v[4])
    }
    fn values(&self) -> Vec<f64> {
        self.params().to_vec()
    }
}
