//! The Boyer, Guazzelli & Pouliquen (2011, PRL 107, 188301) suspension rheology: the
//! friction μ(Iv) and the relative viscosities η_s(φ), η_n(φ) and its hydrodynamic part.

use super::jamming::{below_jamming, jamming_ratio, on_ratio};
use crate::check;
use crate::edges::LARGE_ARG;
use crate::error::LawError;
use crate::law::law1;
use crate::solve::invert_increasing;

/// Checks shared by the Boyer laws: 0 ≤ μ1 < μ2, I0 > 0, 0 < φm ≤ 1.
fn checked(mu_1: f64, mu_2: f64, i0: f64, phi_m: f64) -> Result<[f64; 4], LawError> {
    let mu_1 = check::non_negative("mu_1", mu_1)?;
    let mu_2 = check::greater("mu_2", mu_2, "mu_1", mu_1)?;
    Ok([
        mu_1,
        mu_2,
        check::positive("I0", i0)?,
        check::fraction("phi_m", phi_m)?,
    ])
}

/// μ(Iv) = μ1 + (μ2 − μ1)/(1 + I0/Iv) + Iv + (5/2) φm Iv^½ (sheet §5; Boyer et al. 2011).
///
/// * Published (PMMA/PS in oil): μ1 = 0.32, μ2 = 0.7, I0 = 0.005, φm = 0.585.
/// * Domain Iv ≥ 0 (finite); NaN otherwise. Valid for viscous suspensions, St ≲ 1.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoyerMu {
    mu_1: f64,
    mu_2: f64,
    i0: f64,
    phi_m: f64,
}

impl BoyerMu {
    /// Checked constructor: 0 ≤ μ1 < μ2, I0 > 0, 0 < φm ≤ 1.
    pub fn new(mu_1: f64, mu_2: f64, i0: f64, phi_m: f64) -> Result<Self, LawError> {
        let [mu_1, mu_2, i0, phi_m] = checked(mu_1, mu_2, i0, phi_m)?;
        Ok(BoyerMu {
            mu_1,
            mu_2,
            i0,
            phi_m,
        })
    }
    /// [μ1, μ2, I0, φm].
    pub fn params(&self) -> [f64; 4] {
        [self.mu_1, self.mu_2, self.i0, self.phi_m]
    }
    /// Contact part μc(Iv) = μ1 + (μ2 − μ1)/(1 + I0/Iv) (sheet §5). Below
    /// Iv = I0 · `f64::MIN_POSITIVE` (Iv = 0 included), where I0/Iv would divide by zero or
    /// overflow, the same value as μ1 + (μ2 − μ1) Iv/(I0 + Iv) (μ1 at Iv = 0).
    #[inline]
    pub fn contact(&self, iv: f64) -> f64 {
        if iv >= self.i0 * f64::MIN_POSITIVE {
            self.mu_1 + (self.mu_2 - self.mu_1) / (1.0 + self.i0 / iv)
        } else {
            self.mu_1 + (self.mu_2 - self.mu_1) * iv / (self.i0 + iv)
        }
    }
    /// Hydrodynamic part Iv + (5/2) φm Iv^½ (sheet §5).
    #[inline]
    pub fn hydro(&self, iv: f64) -> f64 {
        iv + 2.5 * self.phi_m * iv.sqrt()
    }
    /// μ(Iv) = contact + hydrodynamic part (sheet §5).
    #[inline]
    pub fn eval(&self, iv: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&iv) {
            self.contact(iv) + self.hydro(iv)
        } else {
            f64::NAN
        }
    }
    /// μ'(Iv) = (μ2 − μ1) I0/(Iv + I0)² + 1 + (5/4) φm Iv^−½ (sheet §5); its limit +∞ at
    /// Iv = 0 is returned as such (no division by 0); above `LARGE_ARG` the first term is
    /// divided by Iv + I0 twice instead of by its square.
    #[inline]
    pub fn deriv(&self, iv: f64) -> f64 {
        let s = iv + self.i0;
        if iv == 0.0 {
            f64::INFINITY
        } else if iv > 0.0 && iv <= LARGE_ARG {
            (self.mu_2 - self.mu_1) * self.i0 / (s * s) + 1.0 + 1.25 * self.phi_m / iv.sqrt()
        } else if iv > LARGE_ARG && iv < f64::INFINITY {
            (self.mu_2 - self.mu_1) * self.i0 / s / s + 1.0 + 1.25 * self.phi_m / iv.sqrt()
        } else {
            f64::NAN
        }
    }
    /// Iv(μ) for μ ≥ μ1 (μ is increasing; numerical inversion to ~4 ulp). NaN below μ1.
    pub fn inverse(&self, mu: f64) -> f64 {
        invert_increasing(|iv| self.eval(iv), mu, 0.0, self.i0)
    }
}

/// η_s(φ) = 1 + (5/2)φ/(1 − φ/φm) + μc(φ)(φ/(φm − φ))², μc(φ) = μ1 + (μ2 − μ1)/(1 + I0 φ²/(φm − φ)²)
/// (sheet §5, derived from μ(Iv) and φ(Iv) of Boyer et al. 2011): τ/(ηf γ̇).
///
/// * Same parameters as `BoyerMu`. Domain 0 ≤ φ < φm.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoyerEtaS {
    mu: BoyerMu,
}

impl BoyerEtaS {
    /// Checked constructor: as `BoyerMu::new`.
    pub fn new(mu_1: f64, mu_2: f64, i0: f64, phi_m: f64) -> Result<Self, LawError> {
        Ok(BoyerEtaS {
            mu: BoyerMu::new(mu_1, mu_2, i0, phi_m)?,
        })
    }
    /// [μ1, μ2, I0, φm].
    pub fn params(&self) -> [f64; 4] {
        self.mu.params()
    }
    /// η_s(φ) (sheet §5).
    #[inline]
    pub fn eval(&self, phi: f64) -> f64 {
        let m = &self.mu;
        if !below_jamming(phi, m.phi_m) {
            return f64::NAN;
        }
        let (r, _) = jamming_ratio(phi, m.phi_m);
        let mu_c = m.mu_1 + (m.mu_2 - m.mu_1) / (1.0 + m.i0 * r * r);
        1.0 + 2.5 * m.phi_m * r + mu_c * r * r
    }
    /// dη_s/dφ (derived): (5/2)φm r' + μc' r² + 2 μc r r', with r = φ/(φm − φ).
    #[inline]
    pub fn deriv(&self, phi: f64) -> f64 {
        let m = &self.mu;
        if !below_jamming(phi, m.phi_m) {
            return f64::NAN;
        }
        let (r, dr) = jamming_ratio(phi, m.phi_m);
        let q = 1.0 + m.i0 * r * r;
        let mu_c = m.mu_1 + (m.mu_2 - m.mu_1) / q;
        let dmu_c = -(m.mu_2 - m.mu_1) * m.i0 * 2.0 * r * dr / (q * q);
        2.5 * m.phi_m * dr + dmu_c * r * r + 2.0 * mu_c * r * dr
    }
    /// φ(η_s) for η_s ≥ 1 (increasing; numerical inversion). NaN below 1.
    pub fn inverse(&self, eta_s: f64) -> f64 {
        invert_increasing(
            |phi| self.eval(phi).min(f64::MAX),
            eta_s,
            0.0,
            self.mu.phi_m,
        )
    }
}

/// η_n(φ) = (φ/(φm − φ))² = 1/Iv(φ) (sheet §5): P/(ηf γ̇). Domain 0 ≤ φ < φm.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoyerEtaN {
    phi_m: f64,
}

impl BoyerEtaN {
    /// η_n(φ) = (φ/(φm − φ))² (sheet §5).
    #[inline]
    pub fn eval(&self, phi: f64) -> f64 {
        on_ratio(phi, self.phi_m, |r, _| r * r)
    }
    /// dη_n/dφ = 2 φ φm/(φm − φ)³ (derived).
    #[inline]
    pub fn deriv(&self, phi: f64) -> f64 {
        on_ratio(phi, self.phi_m, |r, dr| 2.0 * r * dr)
    }
    /// φ(η_n) = φm sqrt(η_n)/(1 + sqrt(η_n)) for η_n ≥ 0 (derived).
    #[inline]
    pub fn inverse(&self, eta_n: f64) -> f64 {
        if eta_n >= 0.0 {
            let r = eta_n.sqrt();
            self.phi_m * r / (1.0 + r)
        } else {
            f64::NAN
        }
    }
}

/// The hydrodynamic part of Boyer's η_s: 1 + (5/2)φ/(1 − φ/φm) (sheet §6; SedFoam
/// `BoyerEtAlViscosity`). Domain 0 ≤ φ < φm.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoyerHydro {
    phi_m: f64,
}

impl BoyerHydro {
    /// 1 + (5/2)φ/(1 − φ/φm) (sheet §6).
    #[inline]
    pub fn eval(&self, phi: f64) -> f64 {
        if below_jamming(phi, self.phi_m) {
            1.0 + 2.5 * self.phi_m * jamming_ratio(phi, self.phi_m).0
        } else {
            f64::NAN
        }
    }
    /// (5/2) φm²/(φm − φ)² (derived).
    #[inline]
    pub fn deriv(&self, phi: f64) -> f64 {
        if below_jamming(phi, self.phi_m) {
            2.5 * self.phi_m * jamming_ratio(phi, self.phi_m).1
        } else {
            f64::NAN
        }
    }
    /// φ(η) = φm (η − 1)/((η − 1) + (5/2)φm) for η ≥ 1 (derived).
    #[inline]
    pub fn inverse(&self, eta: f64) -> f64 {
        if eta >= 1.0 {
            let r = (eta - 1.0) / (2.5 * self.phi_m);
            self.phi_m * r / (1.0 + r)
        } else {
            f64::NAN
        }
    }
}

law1!(BoyerMu, BoyerEtaS, BoyerEtaN, BoyerHydro);
crate::check::phi_m_ctor!(BoyerEtaN, BoyerHydro);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dilatancy::BoyerPhi;
    use crate::testutil::{assert_central_difference, assert_rel};

    const PUBLISHED: (f64, f64, f64, f64) = (0.32, 0.7, 0.005, 0.585);

    #[test]
    fn eta_s_and_eta_n_are_mu_over_iv_and_one_over_iv() {
        // sheet §5: η_s = μ/Iv, η_n = 1/Iv along φ = φ(Iv).
        let (a, b, c, d) = PUBLISHED;
        let (mu, es, en, phi) = (
            BoyerMu::new(a, b, c, d).unwrap(),
            BoyerEtaS::new(a, b, c, d).unwrap(),
            BoyerEtaN::new(d).unwrap(),
            BoyerPhi::new(d).unwrap(),
        );
        for &iv in &[1e-5, 1e-3, 0.1, 1.0, 20.0] {
            let p = phi.eval(iv);
            assert_rel(es.eval(p), mu.eval(iv) / iv, 1e-12);
            assert_rel(en.eval(p), 1.0 / iv, 1e-12);
        }
    }

    #[test]
    fn derivatives_match_central_differences() {
        let (a, b, c, d) = PUBLISHED;
        let mu = BoyerMu::new(a, b, c, d).unwrap();
        for &iv in &[1e-5, 1e-3, 5e-3, 0.1, 1.0] {
            assert_central_difference(|x| mu.eval(x), mu.deriv(iv), iv, 1e-7);
        }
        let (es, en, h) = (
            BoyerEtaS::new(a, b, c, d).unwrap(),
            BoyerEtaN::new(d).unwrap(),
            BoyerHydro::new(d).unwrap(),
        );
        for &phi in &[0.05, 0.2, 0.4, 0.55, 0.575] {
            assert_central_difference(|x| es.eval(x), es.deriv(phi), phi, 1e-6);
            assert_central_difference(|x| en.eval(x), en.deriv(phi), phi, 1e-6);
            assert_central_difference(|x| h.eval(x), h.deriv(phi), phi, 1e-6);
        }
    }

    #[test]
    fn inverses_round_trip() {
        let (a, b, c, d) = PUBLISHED;
        let mu = BoyerMu::new(a, b, c, d).unwrap();
        let (es, en, h) = (
            BoyerEtaS::new(a, b, c, d).unwrap(),
            BoyerEtaN::new(d).unwrap(),
            BoyerHydro::new(d).unwrap(),
        );
        for &iv in &[1e-5, 1e-2, 1.0, 30.0] {
            assert_rel(mu.inverse(mu.eval(iv)), iv, 1e-12);
        }
        for &phi in &[0.05, 0.3, 0.5, 0.58] {
            assert_rel(es.inverse(es.eval(phi)), phi, 1e-12);
            assert_rel(en.inverse(en.eval(phi)), phi, 1e-13);
            assert_rel(h.inverse(h.eval(phi)), phi, 1e-13);
        }
        assert!(mu.inverse(0.1).is_nan() && es.inverse(0.5).is_nan());
    }

    #[test]
    fn domains_and_constructors() {
        let (a, b, c, d) = PUBLISHED;
        let es = BoyerEtaS::new(a, b, c, d).unwrap();
        assert!(es.eval(0.585).is_nan() && es.eval(-0.01).is_nan() && es.eval(f64::NAN).is_nan());
        assert_eq!(es.eval(0.0), 1.0);
        assert_eq!(
            BoyerMu::new(0.7, 0.32, 0.005, 0.585)
                .unwrap_err()
                .to_string(),
            "mu_2 must be greater than mu_1 (got mu_2 = 0.32, mu_1 = 0.7)"
        );
        assert!(BoyerEtaN::new(0.0).is_err() && BoyerHydro::new(1.5).is_err());
    }
}
