//! Registry entries of the pore-pressure family (mu-eff-pg, mu-eff-ps, mu-dilatancy) and
//! the nonlocal family (kim-kamrin, ngf-g-loc, ngf-xi).

use super::{optional_param, required, LawSpec, ParamSpec, Registered};
use crate::dilatancy::PhiHyperbolic;
use crate::error::LawError;
use crate::mu_i::Jop;
use crate::nonlocal::{CooperativityLength, KimKamrin, NgfFluidity, DEFAULT_KIM_KAMRIN_P};
use crate::pore_pressure::{DilatancyAngle, MuEffPg, MuEffPs, DEFAULT_ALPHA_PG};

const INF: f64 = f64::INFINITY;
const MU_S: ParamSpec = required(
    "mu_s",
    "1",
    "static friction of mu(I) (>= 0)",
    0.0,
    INF,
    0.355,
);
const MU_2: ParamSpec = required(
    "mu_2",
    "1",
    "limiting friction of mu(I) (> mu_s)",
    0.0,
    INF,
    1.04,
);
const I0: ParamSpec = required(
    "I0",
    "1",
    "inertial-number scale of mu(I) (> 0)",
    0.0,
    INF,
    0.289,
);

fn jop(v: &[f64]) -> Result<Jop, LawError> {
    Jop::new(v[0], v[1], v[2])
}
fn jop_values(j: &Jop) -> [f64; 3] {
    [j.mu_s(), j.mu_2(), j.i0()]
}

impl Registered for MuEffPg {
    const SPEC: LawSpec = LawSpec {
        name: "mu-eff-pg",
        family: "pore_pressure",
        summary: "mu_eff = mu(I) (1 - alpha Pg*), mu(I) of jop form  (seed 001 eq. 23, Breard et al. 2022)",
        args: &["I", "pg_star"],
        output: "mu",
        example: &[0.1, 0.3],
        params: &[
            MU_S,
            MU_2,
            I0,
            optional_param(
                "alpha",
                "1",
                "share of pore pressure carried (>= 0; 1 = Terzaghi, seed 0.86 unconfirmed)",
                0.0,
                INF,
                DEFAULT_ALPHA_PG,
                0.86,
            ),
        ],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        MuEffPg::new(jop(v)?, v[3])
    }
    fn values(&self) -> Vec<f64> {
        let [a, b, c] = jop_values(self.mu());
        vec![a, b, c, self.alpha()]
    }
}

impl Registered for MuEffPs {
    const SPEC: LawSpec = LawSpec {
        name: "mu-eff-ps",
        family: "pore_pressure",
        summary: "mu_eff = mu(I) Ps*, mu(I) of jop form  (seed 001 eq. 23, Breard et al. 2022)",
        args: &["I", "ps_star"],
        output: "mu",
        example: &[0.1, 0.7],
        params: &[MU_S, MU_2, I0],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        Ok(MuEffPs::new(jop(v)?))
    }
    fn values(&self) -> Vec<f64> {
        jop_values(self.mu()).to_vec()
    }
}

impl Registered for DilatancyAngle {
    const SPEC: LawSpec = LawSpec {
        name: "mu-dilatancy",
        family: "pore_pressure",
        summary: "mu_eff = mu(I) + K (phi - phi_c/(1 + a I)); tau = mu_eff (sigma - p_f)  (Pailha & Pouliquen 2009; seed 001 eq. 27)",
        args: &["I", "phi"],
        output: "mu",
        example: &[0.1, 0.57],
        params: &[
            MU_S,
            MU_2,
            I0,
            required("K", "1", "dilatancy-angle coefficient, tan psi = K (phi - phi_eq) (>= 0)", 0.0, INF, 4.09),
            required("phi_c", "1", "equilibrium fraction at I = 0, in (0, 1]", 0.0, 1.0, 0.583),
            required("a", "1", "rate of phi_eq = phi_c/(1 + a I) (> 0; SedFoam 0.31)", 0.0, INF, 0.31),
        ],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        let phi_eq = PhiHyperbolic::new(v[4], v[5]).map_err(|e| rename(e, "phi_max", "phi_c"))?;
        DilatancyAngle::new(jop(v)?, v[3], phi_eq)
    }
    fn values(&self) -> Vec<f64> {
        let [a, b, c] = jop_values(self.mu());
        vec![
            a,
            b,
            c,
            self.k(),
            self.phi_eq().phi_max(),
            self.phi_eq().a(),
        ]
    }
}

/// Give an error the registry's name of a parameter that a wrapped law names differently.
fn rename(e: LawError, from: &'static str, to: &'static str) -> LawError {
    match e {
        LawError::NotFinite { param, value } if param == from => {
            LawError::NotFinite { param: to, value }
        }
        LawError::TooSmall {
            param,
            value,
            min,
            strict,
        } if param == from => LawError::TooSmall {
            param: to,
            value,
            min,
            strict,
        },
        LawError::TooLarge {
            param,
            value,
            max,
            strict,
        } if param == from => LawError::TooLarge {
            param: to,
            value,
            max,
            strict,
        },
        other => other,
    }
}

impl Registered for KimKamrin {
    const SPEC: LawSpec = LawSpec {
        name: "kim-kamrin",
        family: "nonlocal",
        summary: "mu = mu_loc(I) (Theta_loc(I)/Theta)^p, mu_loc of jop form, Theta_loc = theta_c I^theta_n  (Kim & Kamrin 2020; seed 001 eq. 41)",
        args: &["I", "Theta"],
        output: "mu",
        example: &[0.1, 0.01],
        params: &[
            MU_S,
            MU_2,
            I0,
            required("theta_c", "1", "prefactor of Theta_loc(I) = theta_c I^theta_n (> 0)", 0.0, INF, 1.0),
            required("theta_n", "1", "exponent of Theta_loc(I) (> 0; a Basilisk code uses 3/2)", 0.0, INF, 1.5),
            optional_param(
                "p",
                "1",
                "temperature exponent (> 0; seed 1/6, a Basilisk code 1/8: unconfirmed)",
                0.0,
                INF,
                DEFAULT_KIM_KAMRIN_P,
                DEFAULT_KIM_KAMRIN_P,
            ),
        ],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        KimKamrin::new(jop(v)?, v[3], v[4], v[5])
    }
    fn values(&self) -> Vec<f64> {
        let [a, b, c] = jop_values(self.mu_loc());
        let [d, e, f] = self.params();
        vec![a, b, c, d, e, f]
    }
}

impl Registered for NgfFluidity {
    const SPEC: LawSpec = LawSpec {
        name: "ngf-g-loc",
        family: "nonlocal",
        summary: "g_loc = sqrt(P/(rho_s d^2)) (mu - mu_s)/(b mu) for mu > mu_s, else 0  (Henann & Kamrin 2013)",
        args: &["mu", "P"],
        output: "g_loc",
        example: &[0.45, 1000.0],
        params: &[
            required("mu_s", "1", "static friction (>= 0)", 0.0, INF, 0.3819),
            required("b", "1", "small-I slope of mu(I), (mu_2 - mu_s)/I0 (> 0)", 0.0, INF, 0.9377),
            required("d", "m", "grain diameter (> 0)", 0.0, INF, 1e-3),
            required("rho_s", "kg/m^3", "grain density (> 0)", 0.0, INF, 2450.0),
        ],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        NgfFluidity::new(v[0], v[1], v[2], v[3])
    }
    fn values(&self) -> Vec<f64> {
        self.params().to_vec()
    }
}

impl Registered for CooperativityLength {
    const SPEC: LawSpec = LawSpec {
        name: "ngf-xi",
        family: "nonlocal",
        summary: "xi = A d/sqrt(|mu - mu_s|), cooperativity length  (Henann & Kamrin 2013)",
        args: &["mu"],
        output: "xi",
        example: &[0.45],
        params: &[
            required("mu_s", "1", "static friction (>= 0)", 0.0, INF, 0.3819),
            required("A", "1", "nonlocal amplitude (> 0)", 0.0, INF, 0.48),
            required("d", "m", "grain diameter (> 0)", 0.0, INF, 1e-3),
        ],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        CooperativityLength::new(v[0], v[1], v[2])
    }
    fn values(&self) -> Vec<f64> {
        self.params().to_vec()
    }
}
