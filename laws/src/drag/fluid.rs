//! What the drag laws share: `Fluid` (ηf, ρf, d and the particle Reynolds number), the
//! common voidage domain, and the macros that add the checked constructor and the `Law2`
//! impl to each law.

use crate::check;
use crate::error::LawError;

/// The fluid and grain of a drag law: ηf (Pa s), ρf (kg/m³), d (m), all > 0.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fluid {
    /// Fluid dynamic viscosity ηf (Pa s).
    pub eta_f: f64,
    /// Fluid density ρf (kg/m³).
    pub rho_f: f64,
    /// Grain diameter d (m).
    pub d: f64,
}

impl Fluid {
    /// Checked constructor: ηf, ρf, d finite and > 0.
    pub fn new(eta_f: f64, rho_f: f64, d: f64) -> Result<Self, LawError> {
        Ok(Fluid {
            eta_f: check::positive("eta_f", eta_f)?,
            rho_f: check::positive("rho_f", rho_f)?,
            d: check::positive("d", d)?,
        })
    }
    /// Re_p = εf ρf d U/ηf (sheet §9).
    #[inline]
    pub fn reynolds(&self, eps_f: f64, u: f64) -> f64 {
        eps_f * self.rho_f * self.d * u / self.eta_f
    }
}

/// Adds the checked constructor `new(eta_f, rho_f, d)` and `fluid()` to drag laws that hold
/// a `Fluid` in a field `fluid`.
macro_rules! fluid_law {
    ($($t:ident),*) => {$(
        impl $t {
            /// Checked constructor: ηf, ρf, d > 0.
            pub fn new(eta_f: f64, rho_f: f64, d: f64) -> Result<Self, crate::error::LawError> {
                Ok($t { fluid: crate::drag::fluid::Fluid::new(eta_f, rho_f, d)? })
            }
            /// The fluid and grain.
            pub fn fluid(&self) -> &crate::drag::fluid::Fluid {
                &self.fluid
            }
        }
    )*};
}

/// Adds `eval`, `deriv` (∂/∂ first argument), `deriv_y` (∂/∂ second) and the `Law2` impl to
/// drag laws whose private `parts(x, y)` returns [value, ∂x, ∂y] (NaN outside the domain).
macro_rules! parts_law2 {
    ($($t:ident),*) => {$(
        impl $t {
            /// The law's value (see the type's doc for the formula and domain).
            #[inline]
            pub fn eval(&self, x: f64, y: f64) -> f64 {
                self.parts(x, y)[0]
            }
            /// The analytic ∂/∂(first argument).
            #[inline]
            pub fn deriv(&self, x: f64, y: f64) -> f64 {
                self.parts(x, y)[1]
            }
            /// The analytic ∂/∂(second argument).
            #[inline]
            pub fn deriv_y(&self, x: f64, y: f64) -> f64 {
                self.parts(x, y)[2]
            }
        }
        crate::law::law2!($t);
    )*};
}
pub(crate) use {fluid_law, parts_law2};

/// True on the common domain 0 < εf ≤ 1, 0 ≤ U < ∞ of the voidage-based laws.
#[inline]
pub(crate) fn in_domain(eps_f: f64, u: f64) -> bool {
    eps_f > 0.0 && eps_f <= 1.0 && (0.0..f64::INFINITY).contains(&u)
}
