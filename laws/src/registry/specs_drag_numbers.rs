//! Registry entries of the drag family (stokes-drag, gidaspow, gidaspow-blend, di-felice,
//! beetstra) and the numbers family (inertial-number, viscous-number, theta,
//! stokes-number, cohesion-number).

use super::{required, LawSpec, ParamSpec, Registered};
use crate::drag::{Beetstra, DiFelice, Gidaspow, GidaspowBlend, StokesDrag};
use crate::error::LawError;
use crate::numbers::{CohesionNumber, InertialNumber, StokesNumber, ThetaNumber, ViscousNumber};

const INF: f64 = f64::INFINITY;
const ETA_F: ParamSpec = required(
    "eta_f",
    "Pa s",
    "fluid dynamic viscosity (> 0)",
    0.0,
    INF,
    1.8e-5,
);
const RHO_F: ParamSpec = required("rho_f", "kg/m^3", "fluid density (> 0)", 0.0, INF, 1.2);
const D: ParamSpec = required("d", "m", "grain diameter (> 0)", 0.0, INF, 1e-3);
const RHO_S: ParamSpec = required("rho_s", "kg/m^3", "grain density (> 0)", 0.0, INF, 2500.0);
const FLUID: &[ParamSpec] = &[ETA_F, RHO_F, D];

impl Registered for StokesDrag {
    const SPEC: LawSpec = LawSpec {
        name: "stokes-drag",
        family: "drag",
        summary: "F = 3 pi eta_f d U  (Stokes; single sphere, Re << 1)",
        args: &["U"],
        output: "F",
        example: &[1e-3],
        params: &[ETA_F, D],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        StokesDrag::new(v[0], v[1])
    }
    fn values(&self) -> Vec<f64> {
        self.params().to_vec()
    }
}

/// The drag laws built on (ηf, ρf, d) share this shape.
macro_rules! fluid_law {
    ($ty:ty, $name:literal, $summary:literal, $output:literal) => {
        impl Registered for $ty {
            const SPEC: LawSpec = LawSpec {
                name: $name,
                family: "drag",
                summary: $summary,
                args: &["eps_f", "U"],
                output: $output,
                example: &[0.6, 0.5],
                params: FLUID,
            };
            fn from_values(v: &[f64]) -> Result<Self, LawError> {
                <$ty>::new(v[0], v[1], v[2])
            }
            fn values(&self) -> Vec<f64> {
                let f = self.fluid();
                vec![f.eta_f, f.rho_f, f.d]
            }
        }
    };
}

fluid_law!(
    Gidaspow,
    "gidaspow",
    "beta = Ergun for eps_f <= 0.8, Wen-Yu (Schiller-Naumann) above; jumps at 0.8  (Gidaspow 1994; MFIX)",
    "beta"
);
fluid_law!(
    GidaspowBlend,
    "gidaspow-blend",
    "beta = (1 - w) Ergun + w Wen-Yu, w = atan(262.5 (eps_f - 0.8))/pi + 1/2  (Lathouwers & Bellan 2000; MFIX)",
    "beta"
);
fluid_law!(
    DiFelice,
    "di-felice",
    "F = 1/2 C_D rho_f pi d^2/4 eps_f^(2 - chi) U^2, C_D = (0.63 + 4.8/Re^(1/2))^2  (Di Felice 1994)",
    "F"
);

impl Registered for Beetstra {
    const SPEC: LawSpec = LawSpec {
        name: "beetstra",
        family: "drag",
        summary: "F(phi, Re) normalised drag of monodisperse arrays  (Beetstra, van der Hoef & Kuipers 2007)",
        args: &["phi", "Re"],
        output: "F",
        example: &[0.3, 10.0],
        params: &[],
    };
    fn from_values(_: &[f64]) -> Result<Self, LawError> {
        Ok(Beetstra::new())
    }
    fn values(&self) -> Vec<f64> {
        Vec::new()
    }
}

impl Registered for InertialNumber {
    const SPEC: LawSpec = LawSpec {
        name: "inertial-number",
        family: "numbers",
        summary: "I = gamma_dot d/sqrt(P/rho_s)  (GDR MiDi 2004)",
        args: &["gamma_dot", "P"],
        output: "I",
        example: &[10.0, 1000.0],
        params: &[D, RHO_S],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        InertialNumber::new(v[0], v[1])
    }
    fn values(&self) -> Vec<f64> {
        self.params().to_vec()
    }
}

impl Registered for ViscousNumber {
    const SPEC: LawSpec = LawSpec {
        name: "viscous-number",
        family: "numbers",
        summary: "Iv = eta_f gamma_dot/P  (Boyer et al. 2011)",
        args: &["gamma_dot", "P"],
        output: "Iv",
        example: &[10.0, 1000.0],
        params: &[ETA_F],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        ViscousNumber::new(v[0])
    }
    fn values(&self) -> Vec<f64> {
        vec![self.eta_f()]
    }
}

impl Registered for ThetaNumber {
    const SPEC: LawSpec = LawSpec {
        name: "theta",
        family: "numbers",
        summary: "Theta = rho_s T/P, T the granular temperature in m^2/s^2  (seed 001 eq. 40)",
        args: &["T", "P"],
        output: "Theta",
        example: &[0.01, 1000.0],
        params: &[RHO_S],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        ThetaNumber::new(v[0])
    }
    fn values(&self) -> Vec<f64> {
        vec![self.rho_s()]
    }
}

impl Registered for StokesNumber {
    const SPEC: LawSpec = LawSpec {
        name: "stokes-number",
        family: "numbers",
        summary: "St = rho_s d^2 gamma_dot/eta_f = I^2/Iv",
        args: &["gamma_dot"],
        output: "St",
        example: &[10.0],
        params: &[RHO_S, D, ETA_F],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        StokesNumber::new(v[0], v[1], v[2])
    }
    fn values(&self) -> Vec<f64> {
        self.params().to_vec()
    }
}

impl Registered for CohesionNumber {
    const SPEC: LawSpec = LawSpec {
        name: "cohesion-number",
        family: "numbers",
        summary: "Bo = F_c/(P d^2), pressure-based Bond (cohesion) number of dense flow",
        args: &["F_c", "P"],
        output: "Bo",
        example: &[1e-3, 1000.0],
        params: &[D],
    };
    fn from_values(v: &[f64]) -> Result<Self, LawError> {
        CohesionNumber::new(v[0])
    }
    fn values(&self) -> Vec<f64> {
        vec![self.d()]
    }
}
