//! Registry entries of the μ(I) family: jop, hm, barker, barker-hm.

use super::{optional, optional_param, required, LawSpec, ParamSpec, Registered};
use crate::error::LawError;
use crate::mu_i::{BarkerGray, BarkerGrayClassical, BarkerGrayHm, HolyoakeMcElwaine, Jop};

const INF: f64 = f64::INFINITY;

const MU_S: ParamSpec = required(
    "mu_s",
    "1",
    "static friction, mu at I -> 0 (>= 0)",
    0.0,
    INF,
    0.38186287,
);
const I0: ParamSpec = required("I0", "1", "inertial-number scale (> 0)", 0.0, INF, 0.279);
const MU_INF: ParamSpec = required("mu_inf", "1", "large-I slope of mu (>= 0)", 0.0, INF, 0.05);
const ALPHA: ParamSpec = optional_param(
    "alpha",
    "1",
    "low-I branch constant (> 0; well-posed as mu -> 0 only below 2)",
    0.0,
    INF,
    crate::mu_i::DEFAULT_ALPHA,
    crate::mu_i::DEFAULT_ALPHA,
);
const I1: ParamSpec = optional_param(
    "I1",
    "1",
    "junction of the two branches (> 0); derived from the Barker criterion when not given",
    0.0,
    INF,
    f64::NAN,
    f64::NAN,
);

impl Registered for Jop {
    const SPEC: LawSpec = LawSpec {
        name: "jop",
        family: "mu_i",
        summary:
            "mu = mu_s + (mu_2 - mu_s)/(1 + I0/I)  (GDR MiDi 2004; Jop, Forterre & Pouliquen 2006)",
        args: &["I"],
        output: "mu",
        example: &[0.1],
        params: &[
            MU_S,
            required(
                "mu_2",
                "1",
                "limiting friction at I -> inf (> mu_s)",
                0.0,
                INF,
                0.64346838,
            ),
            I0,
        ],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        Jop::new(v[0], v[1], v[2])
    }
    fn values(&self) -> Vec<f64> {
        vec![self.mu_s(), self.mu_2(), self.i0()]
    }
}

const MU_D: ParamSpec = required(
    "mu_d",
    "1",
    "intermediate friction (> mu_s)",
    0.0,
    INF,
    0.64346838,
);

impl Registered for HolyoakeMcElwaine {
    const SPEC: LawSpec = LawSpec {
        name: "hm",
        family: "mu_i",
        summary: "mu = (mu_s I0 + mu_d I + mu_inf I^2)/(I0 + I)  (Holyoake & McElwaine 2012; Barker & Gray 2017 eq. 6.3)",
        args: &["I"],
        output: "mu",
        example: &[0.1],
        params: &[MU_S, MU_D, MU_INF, I0],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        HolyoakeMcElwaine::new(v[0], v[1], v[2], v[3])
    }
    fn values(&self) -> Vec<f64> {
        vec![self.mu_s(), self.mu_d(), self.mu_inf(), self.i0()]
    }
}

impl Registered for BarkerGrayClassical {
    const SPEC: LawSpec = LawSpec {
        name: "barker",
        family: "mu_i",
        summary: "mu = sqrt(alpha/ln(A/I)) for I <= I1, Jop law above, A from continuity  (Barker & Gray 2017 eqs. 6.3-6.4)",
        args: &["I"],
        output: "mu",
        example: &[0.01],
        params: &[MU_S, required("mu_2", "1", "limiting friction at I -> inf (> mu_s)", 0.0, INF, 0.64346838), I0, ALPHA, I1],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        BarkerGray::new(Jop::new(v[0], v[1], v[2])?, v[3], optional(v[4]))
    }
    fn values(&self) -> Vec<f64> {
        let u = self.upper();
        vec![u.mu_s(), u.mu_2(), u.i0(), self.alpha(), self.i1()]
    }
}

impl Registered for BarkerGrayHm {
    const SPEC: LawSpec = LawSpec {
        name: "barker-hm",
        family: "mu_i",
        summary: "mu = sqrt(alpha/ln(A/I)) for I <= I1, Holyoake-McElwaine law above  (Barker & Gray 2017; seed 001 eqs. 19-21)",
        args: &["I"],
        output: "mu",
        example: &[1e-3],
        params: &[MU_S, MU_D, MU_INF, I0, ALPHA, I1],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        BarkerGray::new(
            HolyoakeMcElwaine::new(v[0], v[1], v[2], v[3])?,
            v[4],
            optional(v[5]),
        )
    }
    fn values(&self) -> Vec<f64> {
        let u = self.upper();
        vec![
            u.mu_s(),
            u.mu_d(),
            u.mu_inf(),
            u.i0(),
            self.alpha(),
            self.i1(),
        ]
    }
}
