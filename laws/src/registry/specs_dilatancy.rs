//! Registry entries of the dilatancy family: phi-hyperbolic, phi-linear, boyer-phi.

use super::{required, LawSpec, Registered};
use crate::dilatancy::{BoyerPhi, PhiHyperbolic, PhiLinear};
use crate::error::LawError;

const INF: f64 = f64::INFINITY;

impl Registered for PhiHyperbolic {
    const SPEC: LawSpec = LawSpec {
        name: "phi-hyperbolic",
        family: "dilatancy",
        summary: "phi = phi_max/(1 + a I)  (seed 001 eq. 18; SedFoam MuIdila)",
        args: &["I"],
        output: "phi",
        example: &[0.1],
        params: &[
            required(
                "phi_max",
                "1",
                "solid fraction at I = 0, in (0, 1]",
                0.0,
                1.0,
                0.583,
            ),
            required("a", "1", "dilatancy rate (> 0)", 0.0, INF, 1.0),
        ],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        PhiHyperbolic::new(v[0], v[1])
    }
    fn values(&self) -> Vec<f64> {
        vec![self.phi_max(), self.a()]
    }
}

impl Registered for PhiLinear {
    const SPEC: LawSpec = LawSpec {
        name: "phi-linear",
        family: "dilatancy",
        summary: "phi = phi_max - b I for 0 <= I <= phi_max/b  (GDR MiDi 2004)",
        args: &["I"],
        output: "phi",
        example: &[0.1],
        params: &[
            required(
                "phi_max",
                "1",
                "solid fraction at I = 0, in (0, 1]",
                0.0,
                1.0,
                0.6,
            ),
            required(
                "b",
                "1",
                "dilatancy slope, phi_max - phi_min (> 0)",
                0.0,
                INF,
                0.1,
            ),
        ],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        PhiLinear::new(v[0], v[1])
    }
    fn values(&self) -> Vec<f64> {
        vec![self.phi_max(), self.b()]
    }
}

impl Registered for BoyerPhi {
    const SPEC: LawSpec = LawSpec {
        name: "boyer-phi",
        family: "dilatancy",
        summary: "phi = phi_m/(1 + Iv^(1/2))  (Boyer, Guazzelli & Pouliquen 2011)",
        args: &["Iv"],
        output: "phi",
        example: &[0.01],
        params: &[required(
            "phi_m",
            "1",
            "jamming fraction, in (0, 1]",
            0.0,
            1.0,
            0.585,
        )],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        BoyerPhi::new(v[0])
    }
    fn values(&self) -> Vec<f64> {
        vec![self.phi_m()]
    }
}
