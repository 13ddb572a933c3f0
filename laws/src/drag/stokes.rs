//! Single-sphere drag: Stokes' law, the Stokes settling velocity, and the Schiller–Naumann
//! drag coefficient the Wen–Yu correlation uses.

use crate::check;
use crate::error::LawError;
use crate::law::law1;

/// Reynolds number above which Schiller–Naumann's C_D is the Newton-regime constant 0.44.
pub const SCHILLER_NAUMANN_RE_MAX: f64 = 1000.0;
/// Newton-regime drag coefficient of a sphere (Schiller–Naumann, Re ≥ 1000).
const NEWTON_CD: f64 = 0.44;

/// C_D = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above (sheet §9; MFIX `drag_gs.f`).
/// NaN for Re < 0; +∞ at Re = 0.
#[inline]
pub fn schiller_naumann_cd(re: f64) -> f64 {
    let (g, _) = cd_re(re);
    g / re
}

/// (C_D Re, Re dC_DRe/dRe): the product form stays finite at Re = 0 (no slip).
#[inline]
pub(crate) fn cd_re(re: f64) -> (f64, f64) {
    if !(re >= 0.0) {
        (f64::NAN, f64::NAN)
    } else if re < SCHILLER_NAUMANN_RE_MAX {
        let p = re.powf(0.687);
        (24.0 + 3.6 * p, 3.6 * 0.687 * p)
    } else {
        (NEWTON_CD * re, NEWTON_CD * re)
    }
}

/// F = 3π ηf d U (sheet §9 [MEMORY, textbook]; C_D = 24/Re). Domain U ≥ 0 (finite).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StokesDrag {
    eta_f: f64,
    d: f64,
}

impl StokesDrag {
    /// Checked constructor: ηf > 0, d > 0.
    pub fn new(eta_f: f64, d: f64) -> Result<Self, LawError> {
        Ok(StokesDrag {
            eta_f: check::positive("eta_f", eta_f)?,
            d: check::positive("d", d)?,
        })
    }
    /// [ηf, d].
    pub fn params(&self) -> [f64; 2] {
        [self.eta_f, self.d]
    }
    /// 3π ηf d U (sheet §9).
    #[inline]
    pub fn eval(&self, u: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&u) {
            3.0 * std::f64::consts::PI * self.eta_f * self.d * u
        } else {
            f64::NAN
        }
    }
    /// 3π ηf d.
    #[inline]
    pub fn deriv(&self, u: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&u) {
            3.0 * std::f64::consts::PI * self.eta_f * self.d
        } else {
            f64::NAN
        }
    }
    /// U(F) = F/(3π ηf d) for F ≥ 0.
    #[inline]
    pub fn inverse(&self, f: f64) -> f64 {
        if f >= 0.0 {
            f / (3.0 * std::f64::consts::PI * self.eta_f * self.d)
        } else {
            f64::NAN
        }
    }
}

/// v = (ρs − ρf) g d²/(18 ηf), the Stokes settling speed (sheet §9). NaN unless ηf, d, g > 0.
#[inline]
pub fn stokes_settling_velocity(rho_s: f64, rho_f: f64, eta_f: f64, d: f64, g: f64) -> f64 {
    if eta_f > 0.0 && d > 0.0 && g > 0.0 {
        (rho_s - rho_f) * g * d * d / (18.0 * eta_f)
    } else {
        f64::NAN
    }
}

law1!(StokesDrag);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::assert_rel;

    #[test]
    fn schiller_naumann_tends_to_stokes_and_newton() {
        assert_rel(schiller_naumann_cd(1e-6), 24.0 / 1e-6, 1e-4);
        assert_eq!(schiller_naumann_cd(2000.0), 0.44);
        assert_eq!(schiller_naumann_cd(0.0), f64::INFINITY);
        assert!(schiller_naumann_cd(-1.0).is_nan());
        // The drag force C_D Re is continuous to 3 % at the Re = 1000 switch.
        let below = cd_re(999.999).0;
        assert!((below / (0.44 * 1000.0) - 1.0).abs() < 0.03, "{below}");
    }

    #[test]
    fn stokes_drag_inverse_and_domain() {
        let s = StokesDrag::new(1e-3, 1e-4).unwrap();
        assert_rel(s.inverse(s.eval(2e-3)), 2e-3, 1e-15);
        assert!(s.eval(-1.0).is_nan() && s.deriv(f64::NAN).is_nan());
        assert!(StokesDrag::new(0.0, 1e-4).is_err());
    }
}
