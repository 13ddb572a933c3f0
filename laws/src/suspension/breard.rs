//! The unified granular–suspension shear viscosity of seed 001 (Breard et al. 2022,
//! eqs. 31–35), written in one consistent (viscous) normalisation.
//!
//! The seed's eq. 34a, η_s = μc/I² + 1 + (5/2)φ(1 − φ/φm)^−1, adds μc/I² = τ/(ρs d² γ̇²)
//! (an inertial normalisation) to 1 + (5/2)φ/(1 − φ/φm) = τ_h/(ηf γ̇) (a viscous one); the
//! sum is only dimensionally consistent if ρs d² γ̇ = ηf, i.e. at Stokes number 1 (sheet §6,
//! note on the seed's Breard form). With P = ρs d² γ̇²/I² the contact stress in the viscous
//! normalisation is τc/(ηf γ̇) = μc P/(ηf γ̇) = St μc/I², St = ρs d² γ̇/ηf, so the consistent
//! law is η_s(φ, St) = St μc(φ)/I(φ)² + 1 + (5/2)φ/(1 − φ/φm), which is the seed's 34a/34b
//! at St = 1. I(φ) = (φm − φ)/(aφ) inverts the dilatancy law Φ(I) = φm/(1 + aI) (eq. 33)
//! and μc(φ) = μ1 + (μ2 − μ1)/(1 + I0/I(φ)) (eq. 35).

use super::jamming::{below_jamming, jamming_ratio};
use crate::check;
use crate::error::LawError;
use crate::law::law2;

/// η_s(φ, St) = St μc(φ) a² (φ/(φm − φ))² + 1 + (5/2)φm φ/(φm − φ) (seed 001 eq. 34b made
/// consistent, see module doc): τ/(ηf γ̇).
///
/// * `mu_1` ≥ 0, `mu_2` > `mu_1`, `i0` > 0, `phi_m` in (0, 1], `a` > 0 (seed: φm = 0.583, a ≈ 1).
/// * Domain 0 ≤ φ < φm, St ≥ 0 (finite); NaN otherwise.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BreardEtaS {
    mu_1: f64,
    mu_2: f64,
    i0: f64,
    phi_m: f64,
    a: f64,
}

impl BreardEtaS {
    /// Checked constructor: 0 ≤ μ1 < μ2, I0 > 0, 0 < φm ≤ 1, a > 0.
    pub fn new(mu_1: f64, mu_2: f64, i0: f64, phi_m: f64, a: f64) -> Result<Self, LawError> {
        let mu_1 = check::non_negative("mu_1", mu_1)?;
        let mu_2 = check::greater("mu_2", mu_2, "mu_1", mu_1)?;
        let i0 = check::positive("I0", i0)?;
        Ok(BreardEtaS {
            mu_1,
            mu_2,
            i0,
            phi_m: check::fraction("phi_m", phi_m)?,
            a: check::positive("a", a)?,
        })
    }
    /// [μ1, μ2, I0, φm, a].
    pub fn params(&self) -> [f64; 5] {
        [self.mu_1, self.mu_2, self.i0, self.phi_m, self.a]
    }

    /// (contact term per unit St, its φ-derivative): μc a² r² and d/dφ of it.
    #[inline]
    fn contact(&self, phi: f64) -> (f64, f64) {
        let (r, dr) = jamming_ratio(phi, self.phi_m);
        let ar = self.a * r; // = 1/I(φ)
        let q = 1.0 + self.i0 * ar;
        let dmu = self.mu_2 - self.mu_1;
        let mu_c = self.mu_1 + dmu / q;
        let dmu_c = -dmu * self.i0 * self.a * dr / (q * q);
        (
            mu_c * ar * ar,
            self.a * self.a * (dmu_c * r * r + 2.0 * mu_c * r * dr),
        )
    }

    /// η_s(φ, St) (module doc; seed 001 eqs. 33–35).
    #[inline]
    pub fn eval(&self, phi: f64, st: f64) -> f64 {
        if below_jamming(phi, self.phi_m) && (0.0..f64::INFINITY).contains(&st) {
            let (r, _) = jamming_ratio(phi, self.phi_m);
            st * self.contact(phi).0 + 1.0 + 2.5 * self.phi_m * r
        } else {
            f64::NAN
        }
    }
    /// ∂η_s/∂φ (derived).
    #[inline]
    pub fn deriv(&self, phi: f64, st: f64) -> f64 {
        if below_jamming(phi, self.phi_m) && (0.0..f64::INFINITY).contains(&st) {
            let (_, dr) = jamming_ratio(phi, self.phi_m);
            st * self.contact(phi).1 + 2.5 * self.phi_m * dr
        } else {
            f64::NAN
        }
    }
    /// ∂η_s/∂St = μc(φ)/I(φ)².
    #[inline]
    pub fn deriv_y(&self, phi: f64, st: f64) -> f64 {
        if below_jamming(phi, self.phi_m) && (0.0..f64::INFINITY).contains(&st) {
            self.contact(phi).0
        } else {
            f64::NAN
        }
    }
}

law2!(BreardEtaS);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dilatancy::PhiHyperbolic;
    use crate::mu_i::Jop;
    use crate::suspension::boyer::BoyerHydro;
    use crate::testutil::{assert_central_difference, assert_rel};

    fn seed() -> BreardEtaS {
        // seed 001: μ1 = 0.355, μ2 = 1.04, I0 = 0.289 (Fig. 4c), φm = 0.583, a = 1.
        BreardEtaS::new(0.355, 1.04, 0.289, 0.583, 1.0).unwrap()
    }

    #[test]
    fn at_stokes_one_it_is_the_seed_eq_34a() {
        // η_s = μc/I² + hydro, with I from the dilatancy law and μc the Jop law of I.
        let law = seed();
        let (dil, mu, hydro) = (
            PhiHyperbolic::new(0.583, 1.0).unwrap(),
            Jop::new(0.355, 1.04, 0.289).unwrap(),
            BoyerHydro::new(0.583).unwrap(),
        );
        for &phi in &[0.1, 0.3, 0.5, 0.58] {
            let i = dil.inverse(phi);
            assert_rel(
                law.eval(phi, 1.0),
                mu.eval(i) / (i * i) + hydro.eval(phi),
                1e-13,
            );
        }
    }

    #[test]
    fn contact_part_scales_with_stokes_number() {
        let law = seed();
        let phi = 0.4;
        let h = BoyerHydro::new(0.583).unwrap().eval(phi);
        assert_rel(
            law.eval(phi, 10.0) - h,
            10.0 * (law.eval(phi, 1.0) - h),
            1e-13,
        );
        assert_eq!(law.eval(phi, 0.0), h);
        assert_rel(law.deriv_y(phi, 3.0), law.eval(phi, 1.0) - h, 1e-13);
    }

    #[test]
    fn derivative_matches_central_difference() {
        let law = seed();
        for &phi in &[0.05, 0.2, 0.4, 0.55] {
            for &st in &[0.1, 1.0, 100.0] {
                assert_central_difference(|x| law.eval(x, st), law.deriv(phi, st), phi, 1e-7);
            }
        }
    }

    #[test]
    fn domain_and_constructor() {
        let law = seed();
        assert!(
            law.eval(0.6, 1.0).is_nan()
                && law.eval(0.3, -1.0).is_nan()
                && law.eval(f64::NAN, 1.0).is_nan()
        );
        assert!(BreardEtaS::new(0.355, 1.04, 0.289, 0.583, 0.0).is_err());
    }
}
