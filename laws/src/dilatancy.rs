//! Dilatancy laws: the solid fraction of steady dense flow as a function of the inertial
//! number (Φ(I), hyperbolic and linear) or of the viscous number (Boyer φ(Iv)).

use crate::check;
use crate::edges::LARGE_ARG;
use crate::error::LawError;
use crate::law::law1;

/// Φ(I) = Φmax/(1 + a I) (laws sheet §4; seed 001 eq. 18; SedFoam `MuIdila`, a = 0.31).
///
/// * `phi_max` in (0, 1], `a` > 0. Domain I ≥ 0 (I = ∞ gives 0); NaN otherwise.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhiHyperbolic {
    phi_max: f64,
    a: f64,
}

impl PhiHyperbolic {
    /// Checked constructor: 0 < Φmax ≤ 1, a > 0.
    pub fn new(phi_max: f64, a: f64) -> Result<Self, LawError> {
        Ok(PhiHyperbolic {
            phi_max: check::fraction("phi_max", phi_max)?,
            a: check::positive("a", a)?,
        })
    }
    /// Φmax.
    pub fn phi_max(&self) -> f64 {
        self.phi_max
    }
    /// a.
    pub fn a(&self) -> f64 {
        self.a
    }
    /// Φ(I) = Φmax/(1 + aI) (sheet §4); above `LARGE_ARG`, where aI could overflow, the
    /// same value as (Φmax/a)/(I + 1/a).
    #[inline]
    pub fn eval(&self, i: f64) -> f64 {
        if (0.0..=LARGE_ARG).contains(&i) {
            self.phi_max / (1.0 + self.a * i)
        } else if i > LARGE_ARG {
            self.phi_max / self.a / (i + 1.0 / self.a)
        } else {
            f64::NAN
        }
    }
    /// dΦ/dI = −a Φmax/(1 + aI)² (sheet §4, derived); above `LARGE_ARG` the same value as
    /// −(Φmax/a)/(I + 1/a)², divided twice.
    #[inline]
    pub fn deriv(&self, i: f64) -> f64 {
        if (0.0..=LARGE_ARG).contains(&i) {
            let s = 1.0 + self.a * i;
            -self.a * self.phi_max / (s * s)
        } else if i > LARGE_ARG {
            let s = i + 1.0 / self.a;
            -(self.phi_max / self.a / s / s)
        } else {
            f64::NAN
        }
    }
    /// I(Φ) = (Φmax/Φ − 1)/a for 0 < Φ ≤ Φmax (sheet §4, derived); NaN otherwise. A
    /// subnormal Φ gives +∞ without the division that would overflow (the exact I is above
    /// 1e307/a there).
    #[inline]
    pub fn inverse(&self, phi: f64) -> f64 {
        if phi > 0.0 && phi < f64::MIN_POSITIVE {
            f64::INFINITY
        } else if phi > 0.0 && phi <= self.phi_max {
            (self.phi_max / phi - 1.0) / self.a
        } else {
            f64::NAN
        }
    }
}

/// Φ(I) = Φmax − b I (laws sheet §4; GDR MiDi 2004, b = Φmax − Φmin).
///
/// * `phi_max` in (0, 1], `b` > 0. Domain 0 ≤ I ≤ Φmax/b (where Φ reaches 0); NaN otherwise.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhiLinear {
    phi_max: f64,
    b: f64,
}

impl PhiLinear {
    /// Checked constructor: 0 < Φmax ≤ 1, b > 0.
    pub fn new(phi_max: f64, b: f64) -> Result<Self, LawError> {
        Ok(PhiLinear {
            phi_max: check::fraction("phi_max", phi_max)?,
            b: check::positive("b", b)?,
        })
    }
    /// Φmax.
    pub fn phi_max(&self) -> f64 {
        self.phi_max
    }
    /// b.
    pub fn b(&self) -> f64 {
        self.b
    }
    /// Past this many times the end Φmax/b of the domain, I is outside it without forming
    /// b I (which could overflow for b > 1 and I near `f64::MAX`).
    const CAP: f64 = 2.0;

    /// True on the domain 0 ≤ I, Φmax − bI ≥ 0.
    #[inline]
    fn in_domain(&self, i: f64) -> bool {
        i >= 0.0 && i <= Self::CAP * self.phi_max / self.b && self.phi_max - self.b * i >= 0.0
    }

    /// Φ(I) = Φmax − bI (sheet §4).
    #[inline]
    pub fn eval(&self, i: f64) -> f64 {
        if self.in_domain(i) {
            self.phi_max - self.b * i
        } else {
            f64::NAN
        }
    }
    /// dΦ/dI = −b.
    #[inline]
    pub fn deriv(&self, i: f64) -> f64 {
        if self.in_domain(i) {
            -self.b
        } else {
            f64::NAN
        }
    }
    /// I(Φ) = (Φmax − Φ)/b for 0 ≤ Φ ≤ Φmax; NaN otherwise.
    #[inline]
    pub fn inverse(&self, phi: f64) -> f64 {
        if phi >= 0.0 && phi <= self.phi_max {
            (self.phi_max - phi) / self.b
        } else {
            f64::NAN
        }
    }
}

/// φ(Iv) = φm/(1 + Iv^½) (laws sheet §4–5; Boyer, Guazzelli & Pouliquen 2011 PRL 107, 188301).
///
/// * `phi_m` in (0, 1] (published 0.585). Domain Iv ≥ 0; NaN otherwise.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoyerPhi {
    phi_m: f64,
}

impl BoyerPhi {
    /// φ(Iv) = φm/(1 + sqrt(Iv)) (sheet §5).
    #[inline]
    pub fn eval(&self, iv: f64) -> f64 {
        if iv >= 0.0 {
            self.phi_m / (1.0 + iv.sqrt())
        } else {
            f64::NAN
        }
    }
    /// dφ/dIv = −φm/(2 sqrt(Iv) (1 + sqrt(Iv))²) (derived); its limit −∞ at Iv = 0 is
    /// returned as such (no division by 0); above `LARGE_ARG` divided factor by factor.
    #[inline]
    pub fn deriv(&self, iv: f64) -> f64 {
        if iv == 0.0 {
            f64::NEG_INFINITY
        } else if iv > 0.0 && iv <= LARGE_ARG {
            let r = iv.sqrt();
            let s = 1.0 + r;
            -self.phi_m / (2.0 * r * s * s)
        } else if iv > LARGE_ARG {
            let r = iv.sqrt();
            let s = 1.0 + r;
            -self.phi_m / (2.0 * r) / s / s
        } else {
            f64::NAN
        }
    }
    /// Iv(φ) = (φm/φ − 1)² for 0 < φ ≤ φm (sheet §4, derived); NaN otherwise. +∞ once
    /// φm/φ − 1 passes `SQUARE_MAX` (its square would overflow).
    #[inline]
    pub fn inverse(&self, phi: f64) -> f64 {
        /// Largest value whose square is safely below `f64::MAX`.
        const SQUARE_MAX: f64 = 1.3e154;
        if phi > 0.0 && phi < f64::MIN_POSITIVE {
            f64::INFINITY
        } else if phi > 0.0 && phi <= self.phi_m {
            let r = self.phi_m / phi - 1.0;
            if r > SQUARE_MAX {
                f64::INFINITY
            } else {
                r * r
            }
        } else {
            f64::NAN
        }
    }
}

law1!(PhiHyperbolic, PhiLinear, BoyerPhi);
crate::check::phi_m_ctor!(BoyerPhi);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::{assert_central_difference, assert_rel};

    #[test]
    fn derivatives_match_central_differences() {
        let h = PhiHyperbolic::new(0.583, 1.0).unwrap();
        let l = PhiLinear::new(0.6, 0.1).unwrap();
        let b = BoyerPhi::new(0.585).unwrap();
        for &x in &[1e-3, 1e-2, 0.1, 0.3, 0.5, 2.0] {
            assert_central_difference(|i| h.eval(i), h.deriv(x), x, 1e-7);
            assert_central_difference(|i| l.eval(i), l.deriv(x), x, 1e-7);
            assert_central_difference(|i| b.eval(i), b.deriv(x), x, 1e-7);
        }
    }

    #[test]
    fn inverses_round_trip() {
        let h = PhiHyperbolic::new(0.583, 1.0).unwrap();
        let l = PhiLinear::new(0.6, 0.1).unwrap();
        let b = BoyerPhi::new(0.585).unwrap();
        for &x in &[1e-3, 1e-2, 0.1, 0.3, 0.5, 2.0] {
            assert_rel(h.inverse(h.eval(x)), x, 1e-12);
            assert_rel(l.inverse(l.eval(x)), x, 1e-12);
            assert_rel(b.inverse(b.eval(x)), x, 1e-12);
        }
    }

    #[test]
    fn hyperbolic_and_linear_agree_to_first_order() {
        // ΔΦ = a Φmax (sheet §4 notes).
        let h = PhiHyperbolic::new(0.583, 0.31).unwrap();
        let l = PhiLinear::new(0.583, 0.31 * 0.583).unwrap();
        let i = 1e-5;
        assert!((h.eval(i) - l.eval(i)).abs() < 1e-10 * 0.583);
    }

    #[test]
    fn domains_and_constructors() {
        let l = PhiLinear::new(0.5, 0.125).unwrap();
        assert!(l.eval(4.1).is_nan() && l.eval(-1.0).is_nan());
        assert_eq!(l.eval(4.0), 0.0);
        assert!(PhiHyperbolic::new(0.583, 1.0)
            .unwrap()
            .eval(f64::NAN)
            .is_nan());
        assert_eq!(BoyerPhi::new(0.585).unwrap().deriv(0.0), f64::NEG_INFINITY);
        assert_eq!(
            PhiHyperbolic::new(1.2, 1.0).unwrap_err().to_string(),
            "phi_max must be at most 1 (got phi_max = 1.2)"
        );
        assert!(PhiLinear::new(0.6, 0.0).is_err() && BoyerPhi::new(-0.1).is_err());
    }
}
