//! Relative-viscosity laws η_r(φ) = η/ηf of suspensions: Einstein, Krieger–Dougherty,
//! Maron–Pierce, Zarraga–Hill–Leighton, Morris–Boulay (shear and normal).

use super::jamming::{below_jamming, on_ratio};
use crate::check;
use crate::error::LawError;
use crate::law::law1;
use crate::solve::invert_increasing;

/// Einstein's intrinsic viscosity of rigid spheres, [η] = 5/2 (sheet §6).
pub const EINSTEIN_INTRINSIC: f64 = 2.5;

/// Zarraga, Hill & Leighton (2000) exponential coefficient, η_r ∝ exp(−2.34 φ) (sheet §6).
pub const ZARRAGA_EXP: f64 = 2.34;

/// η_r = 1 + (5/2) φ (sheet §6; Einstein 1906/1911). Dilute limit, φ ≲ 0.05; domain 0 ≤ φ ≤ 1.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Einstein;

impl Einstein {
    /// Einstein's law has no parameter.
    pub fn new() -> Self {
        Einstein
    }
    /// 1 + (5/2)φ (sheet §6).
    #[inline]
    pub fn eval(&self, phi: f64) -> f64 {
        if (0.0..=1.0).contains(&phi) {
            1.0 + EINSTEIN_INTRINSIC * phi
        } else {
            f64::NAN
        }
    }
    /// 5/2.
    #[inline]
    pub fn deriv(&self, phi: f64) -> f64 {
        if (0.0..=1.0).contains(&phi) {
            EINSTEIN_INTRINSIC
        } else {
            f64::NAN
        }
    }
    /// φ = (η_r − 1)/(5/2) for 1 ≤ η_r ≤ 3.5.
    #[inline]
    pub fn inverse(&self, eta: f64) -> f64 {
        let phi = (eta - 1.0) / EINSTEIN_INTRINSIC;
        if (0.0..=1.0).contains(&phi) {
            phi
        } else {
            f64::NAN
        }
    }
}

/// η_r = (1 − φ/φm)^(−[η] φm) (sheet §6; Krieger & Dougherty 1959). `phi_m` in (0, 1],
/// `intrinsic` [η] > 0 (default 2.5). Domain 0 ≤ φ < φm.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KriegerDougherty {
    phi_m: f64,
    intrinsic: f64,
}

impl KriegerDougherty {
    /// Checked constructor: 0 < φm ≤ 1, [η] > 0.
    pub fn new(phi_m: f64, intrinsic: f64) -> Result<Self, LawError> {
        Ok(KriegerDougherty {
            phi_m: check::fraction("phi_m", phi_m)?,
            intrinsic: check::positive("intrinsic", intrinsic)?,
        })
    }
    /// [φm, [η]].
    pub fn params(&self) -> [f64; 2] {
        [self.phi_m, self.intrinsic]
    }
    /// (1 − φ/φm)^(−[η]φm) (sheet §6).
    #[inline]
    pub fn eval(&self, phi: f64) -> f64 {
        if below_jamming(phi, self.phi_m) {
            (1.0 - phi / self.phi_m).powf(-self.intrinsic * self.phi_m)
        } else {
            f64::NAN
        }
    }
    /// [η] (1 − φ/φm)^(−[η]φm − 1) (derived).
    #[inline]
    pub fn deriv(&self, phi: f64) -> f64 {
        if below_jamming(phi, self.phi_m) {
            self.intrinsic * (1.0 - phi / self.phi_m).powf(-self.intrinsic * self.phi_m - 1.0)
        } else {
            f64::NAN
        }
    }
    /// φ = φm (1 − η_r^(−1/([η]φm))) for η_r ≥ 1 (derived).
    #[inline]
    pub fn inverse(&self, eta: f64) -> f64 {
        if eta >= 1.0 {
            self.phi_m * (1.0 - eta.powf(-1.0 / (self.intrinsic * self.phi_m)))
        } else {
            f64::NAN
        }
    }
}

/// η_r = (1 − φ/φm)^−2 (sheet §6; Maron & Pierce 1956; Mueller et al. 2011). Domain 0 ≤ φ < φm.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaronPierce {
    phi_m: f64,
}

impl MaronPierce {
    /// (1 − φ/φm)^−2 (sheet §6).
    #[inline]
    pub fn eval(&self, phi: f64) -> f64 {
        if below_jamming(phi, self.phi_m) {
            let g = 1.0 - phi / self.phi_m;
            1.0 / (g * g)
        } else {
            f64::NAN
        }
    }
    /// (2/φm)(1 − φ/φm)^−3 (derived).
    #[inline]
    pub fn deriv(&self, phi: f64) -> f64 {
        if below_jamming(phi, self.phi_m) {
            let g = 1.0 - phi / self.phi_m;
            2.0 / (self.phi_m * g * g * g)
        } else {
            f64::NAN
        }
    }
    /// φ = φm (1 − η_r^−½) for η_r ≥ 1 (derived).
    #[inline]
    pub fn inverse(&self, eta: f64) -> f64 {
        if eta >= 1.0 {
            self.phi_m * (1.0 - 1.0 / eta.sqrt())
        } else {
            f64::NAN
        }
    }
}

/// η_r = exp(−2.34 φ)/(1 − φ/φm)³ (sheet §6 [MEMORY]; Zarraga, Hill & Leighton 2000 J. Rheol.
/// 44, 185; published φm = 0.62). Domain 0 ≤ φ < φm.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Zarraga {
    phi_m: f64,
}

impl Zarraga {
    /// exp(−2.34φ)/(1 − φ/φm)³ (sheet §6).
    #[inline]
    pub fn eval(&self, phi: f64) -> f64 {
        if below_jamming(phi, self.phi_m) {
            let g = 1.0 - phi / self.phi_m;
            (-ZARRAGA_EXP * phi).exp() / (g * g * g)
        } else {
            f64::NAN
        }
    }
    /// η_r (−2.34 + 3/(φm − φ)) (derived; > 0 for φm ≤ 1, so the law is increasing).
    #[inline]
    pub fn deriv(&self, phi: f64) -> f64 {
        self.eval(phi) * (3.0 / (self.phi_m - phi) - ZARRAGA_EXP)
    }
    /// φ(η_r) for η_r ≥ 1 (numerical inversion).
    pub fn inverse(&self, eta: f64) -> f64 {
        invert_increasing(|phi| self.eval(phi).min(f64::MAX), eta, 0.0, self.phi_m)
    }
}

/// Checks shared by the Morris–Boulay laws: 0 < φm ≤ 1 and the coefficient ≥ 0.
fn morris_boulay(phi_m: f64, k_name: &'static str, k: f64) -> Result<(f64, f64), LawError> {
    Ok((
        check::fraction("phi_m", phi_m)?,
        check::non_negative(k_name, k)?,
    ))
}

/// η_s = 1 + (5/2)φ/(1 − φ/φm) + Ks (φ/φm)²(1 − φ/φm)^−2 (sheet §6 [MEMORY]; Morris & Boulay
/// 1999 J. Rheol. 43, 1213; Ks = 0.1, φm = 0.68). Domain 0 ≤ φ < φm.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MorrisBoulayS {
    phi_m: f64,
    k_s: f64,
}

impl MorrisBoulayS {
    /// Checked constructor: 0 < φm ≤ 1, Ks ≥ 0.
    pub fn new(phi_m: f64, k_s: f64) -> Result<Self, LawError> {
        let (phi_m, k_s) = morris_boulay(phi_m, "K_s", k_s)?;
        Ok(MorrisBoulayS { phi_m, k_s })
    }
    /// [φm, Ks].
    pub fn params(&self) -> [f64; 2] {
        [self.phi_m, self.k_s]
    }
    /// Morris–Boulay shear viscosity (sheet §6). With r = φ/(φm − φ): 1 + (5/2)φm r + Ks r².
    #[inline]
    pub fn eval(&self, phi: f64) -> f64 {
        on_ratio(phi, self.phi_m, |r, _| {
            1.0 + 2.5 * self.phi_m * r + self.k_s * r * r
        })
    }
    /// ((5/2)φm + 2 Ks r) r' (derived).
    #[inline]
    pub fn deriv(&self, phi: f64) -> f64 {
        on_ratio(phi, self.phi_m, |r, dr| {
            (2.5 * self.phi_m + 2.0 * self.k_s * r) * dr
        })
    }
    /// φ(η_s) for η_s ≥ 1 (numerical inversion).
    pub fn inverse(&self, eta: f64) -> f64 {
        invert_increasing(|phi| self.eval(phi).min(f64::MAX), eta, 0.0, self.phi_m)
    }
}

/// η_n = Kn (φ/φm)²(1 − φ/φm)^−2 = Kn r² (sheet §6 [MEMORY]; Morris & Boulay 1999; Kn = 0.75,
/// φm = 0.68). Domain 0 ≤ φ < φm.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MorrisBoulayN {
    phi_m: f64,
    k_n: f64,
}

impl MorrisBoulayN {
    /// Checked constructor: 0 < φm ≤ 1, Kn ≥ 0.
    pub fn new(phi_m: f64, k_n: f64) -> Result<Self, LawError> {
        let (phi_m, k_n) = morris_boulay(phi_m, "K_n", k_n)?;
        Ok(MorrisBoulayN { phi_m, k_n })
    }
    /// [φm, Kn].
    pub fn params(&self) -> [f64; 2] {
        [self.phi_m, self.k_n]
    }
    /// Kn r² with r = φ/(φm − φ) (sheet §6).
    #[inline]
    pub fn eval(&self, phi: f64) -> f64 {
        on_ratio(phi, self.phi_m, |r, _| self.k_n * r * r)
    }
    /// 2 Kn r r' (derived).
    #[inline]
    pub fn deriv(&self, phi: f64) -> f64 {
        on_ratio(phi, self.phi_m, |r, dr| 2.0 * self.k_n * r * dr)
    }
    /// φ = φm s/(1 + s), s = sqrt(η_n/Kn), for η_n ≥ 0 and Kn > 0 (derived).
    #[inline]
    pub fn inverse(&self, eta: f64) -> f64 {
        if eta >= 0.0 && self.k_n > 0.0 {
            let s = (eta / self.k_n).sqrt();
            self.phi_m * s / (1.0 + s)
        } else {
            f64::NAN
        }
    }
}

law1!(
    Einstein,
    KriegerDougherty,
    MaronPierce,
    Zarraga,
    MorrisBoulayS,
    MorrisBoulayN
);
crate::check::phi_m_ctor!(MaronPierce, Zarraga);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::law::Law1;
    use crate::testutil::{assert_central_difference, assert_rel};

    fn all() -> Vec<Box<dyn Law1>> {
        vec![
            Box::new(Einstein::new()),
            Box::new(KriegerDougherty::new(0.64, 2.5).unwrap()),
            Box::new(MaronPierce::new(0.64).unwrap()),
            Box::new(Zarraga::new(0.62).unwrap()),
            Box::new(MorrisBoulayS::new(0.68, 0.1).unwrap()),
            Box::new(MorrisBoulayN::new(0.68, 0.75).unwrap()),
        ]
    }

    #[test]
    fn derivatives_match_central_differences() {
        for law in all() {
            for &phi in &[0.05, 0.2, 0.4, 0.55] {
                assert_central_difference(|x| law.eval(x), law.deriv(phi), phi, 1e-7);
            }
        }
    }

    #[test]
    fn dilute_limits() {
        // η_r = 1 + k φ + O(φ²): Einstein's k = 5/2 for Einstein, KD ([η] = 5/2), Morris–Boulay;
        // 2/φm for Maron–Pierce and 3/φm − 2.34 for Zarraga, which are concentrated-regime fits.
        let slopes = [2.5, 2.5, 2.0 / 0.64, 3.0 / 0.62 - ZARRAGA_EXP, 2.5];
        let phi = 1e-6;
        for (law, k) in all().iter().zip(slopes) {
            assert!(
                (law.eval(phi) - 1.0 - k * phi).abs() < 10.0 * phi * phi,
                "{} vs slope {k}",
                law.eval(phi)
            );
            assert_rel(law.deriv(0.0), k, 1e-12);
        }
        // The normal viscosity starts at zero, quadratically.
        assert_eq!(MorrisBoulayN::new(0.68, 0.75).unwrap().eval(0.0), 0.0);
        // KD with [η] φm = 2 is Maron–Pierce.
        let kd = KriegerDougherty::new(0.64, 2.0 / 0.64).unwrap();
        assert_rel(
            kd.eval(0.3),
            MaronPierce::new(0.64).unwrap().eval(0.3),
            1e-14,
        );
    }

    #[test]
    fn inverses_round_trip() {
        let kd = KriegerDougherty::new(0.64, 2.5).unwrap();
        let mp = MaronPierce::new(0.64).unwrap();
        let z = Zarraga::new(0.62).unwrap();
        let ms = MorrisBoulayS::new(0.68, 0.1).unwrap();
        let mn = MorrisBoulayN::new(0.68, 0.75).unwrap();
        for &phi in &[0.05, 0.3, 0.55] {
            assert_rel(
                Einstein::new().inverse(Einstein::new().eval(phi)),
                phi,
                1e-14,
            );
            assert_rel(kd.inverse(kd.eval(phi)), phi, 1e-13);
            assert_rel(mp.inverse(mp.eval(phi)), phi, 1e-13);
            assert_rel(z.inverse(z.eval(phi)), phi, 1e-12);
            assert_rel(ms.inverse(ms.eval(phi)), phi, 1e-12);
            assert_rel(mn.inverse(mn.eval(phi)), phi, 1e-13);
        }
    }

    #[test]
    fn domains_and_constructors() {
        for (k, law) in all().iter().enumerate() {
            for &phi in &[-0.1, 1.5, 0.7, f64::NAN, f64::INFINITY] {
                // Einstein's law is defined up to φ = 1; the others stop at φm < 0.7.
                if k > 0 || phi != 0.7 {
                    assert!(law.eval(phi).is_nan(), "{phi}");
                }
            }
        }
        assert_eq!(
            KriegerDougherty::new(0.64, 0.0).unwrap_err().to_string(),
            "intrinsic must be greater than 0 (got intrinsic = 0)"
        );
        assert!(MorrisBoulayS::new(0.68, -0.1).is_err() && Zarraga::new(0.0).is_err());
    }
}
