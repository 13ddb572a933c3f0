//! The Holyoake & McElwaine (2012) μ(I) law, which grows like μ∞ I at large I.

use crate::check;
use crate::edges::LARGE_ARG;
use crate::error::LawError;
use crate::law::law1;

/// μ(I) = (μs I0 + μd I + μ∞ I²)/(I0 + I) (laws sheet §2; Holyoake & McElwaine 2012 JFM
/// 710, 35; Barker & Gray 2017 eq. 6.3; seed 001 eq. 19).
///
/// * `mu_s` ≥ 0, `mu_d` > `mu_s`, `mu_inf` ≥ 0 (dimensionless), `i0` > 0.
/// * μ∞ = 0 gives the Jop law with μ2 = μd. For μ∞ > 0 the law is unbounded.
/// * Domain: finite I ≥ 0; NaN otherwise.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HolyoakeMcElwaine {
    mu_s: f64,
    mu_d: f64,
    mu_inf: f64,
    i0: f64,
}

impl HolyoakeMcElwaine {
    /// Checked constructor: 0 ≤ μs < μd, μ∞ ≥ 0, I0 > 0, all finite.
    pub fn new(mu_s: f64, mu_d: f64, mu_inf: f64, i0: f64) -> Result<Self, LawError> {
        let mu_s = check::non_negative("mu_s", mu_s)?;
        let mu_d = check::greater("mu_d", mu_d, "mu_s", mu_s)?;
        let mu_inf = check::non_negative("mu_inf", mu_inf)?;
        let i0 = check::positive("I0", i0)?;
        Ok(HolyoakeMcElwaine {
            mu_s,
            mu_d,
            mu_inf,
            i0,
        })
    }

    /// The static friction μs.
    pub fn mu_s(&self) -> f64 {
        self.mu_s
    }
    /// The intermediate friction μd.
    pub fn mu_d(&self) -> f64 {
        self.mu_d
    }
    /// The large-I slope μ∞.
    pub fn mu_inf(&self) -> f64 {
        self.mu_inf
    }
    /// The inertial-number scale I0.
    pub fn i0(&self) -> f64 {
        self.i0
    }

    /// μ(I) = (μs I0 + μd I + μ∞ I²)/(I0 + I) (sheet §2); above `LARGE_ARG`, where μ∞ I²
    /// could overflow, the same value as μ∞ I + (μs I0 + (μd − μ∞ I0) I)/(I0 + I).
    #[inline]
    pub fn eval(&self, i: f64) -> f64 {
        if (0.0..=LARGE_ARG).contains(&i) {
            (self.mu_s * self.i0 + i * (self.mu_d + self.mu_inf * i)) / (self.i0 + i)
        } else if i > LARGE_ARG && i < f64::INFINITY {
            self.mu_inf * i
                + (self.mu_s * self.i0 + (self.mu_d - self.mu_inf * self.i0) * i) / (self.i0 + i)
        } else {
            f64::NAN
        }
    }

    /// μ'(I) = [(μd − μs) I0 + 2 μ∞ I0 I + μ∞ I²]/(I0 + I)² (sheet §2, simplified); above
    /// `LARGE_ARG` the same value as μ∞ + ((μd − μs) I0 − μ∞ I0²)/(I0 + I)², divided twice.
    #[inline]
    pub fn deriv(&self, i: f64) -> f64 {
        let s = self.i0 + i;
        if (0.0..=LARGE_ARG).contains(&i) {
            ((self.mu_d - self.mu_s) * self.i0 + self.mu_inf * i * (2.0 * self.i0 + i)) / (s * s)
        } else if i > LARGE_ARG && i < f64::INFINITY {
            self.mu_inf
                + ((self.mu_d - self.mu_s) * self.i0 - self.mu_inf * self.i0 * self.i0) / s / s
        } else {
            f64::NAN
        }
    }

    /// I(μ) for μ ≥ μs (sheet §2): the positive root of μ∞ I² + (μd − μ) I + (μs − μ) I0 = 0;
    /// for μ∞ = 0 the Jop inverse (μ < μd). NaN where no I ≥ 0 gives μ.
    #[inline]
    pub fn inverse(&self, mu: f64) -> f64 {
        if !(mu >= self.mu_s) || !mu.is_finite() {
            return f64::NAN;
        }
        if self.mu_inf == 0.0 {
            return if mu <= self.mu_d {
                self.i0 * (mu - self.mu_s) / (self.mu_d - mu)
            } else {
                f64::NAN
            };
        }
        let b = mu - self.mu_d;
        let c4 = 4.0 * self.mu_inf * self.i0 * (mu - self.mu_s);
        // Above LARGE_ARG, b² would overflow: factor |b| out of the root.
        let root = if b.abs() > LARGE_ARG {
            b.abs() * (1.0 + c4 / b / b).sqrt()
        } else {
            (b * b + c4).sqrt()
        };
        // The two algebraic forms of the positive root; pick the one free of cancellation.
        if b >= 0.0 {
            (b + root) / (2.0 * self.mu_inf)
        } else {
            c4 / (2.0 * self.mu_inf * (root - b))
        }
    }
}

law1!(HolyoakeMcElwaine);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mu_i::jop::Jop;
    use crate::testutil::{assert_central_difference, assert_rel};

    fn set_a() -> HolyoakeMcElwaine {
        HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap()
    }

    #[test]
    fn reduces_to_jop_when_mu_inf_is_zero() {
        let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.0, 0.069).unwrap();
        let jop = Jop::new(0.342, 0.557, 0.069).unwrap();
        for &i in &[0.0, 1e-4, 0.01, 0.3, 2.0, 50.0] {
            assert_rel(hm.eval(i), jop.eval(i), 1e-14);
            assert_rel(hm.deriv(i), jop.deriv(i), 1e-13);
            assert_rel(hm.inverse(jop.eval(i)), i.max(0.0), 1e-12);
        }
    }

    #[test]
    fn derivative_matches_central_difference() {
        let law = set_a();
        for &i in &[1e-4, 1e-3, 1e-2, 0.1, 0.5, 1.0, 2.0, 10.0] {
            assert_central_difference(|x| law.eval(x), law.deriv(i), i, 1e-7);
        }
    }

    #[test]
    fn inverse_round_trips_and_large_i_grows_like_mu_inf() {
        let law = set_a();
        for &i in &[0.0, 1e-4, 1e-3, 1e-2, 0.1, 0.5, 1.0, 2.0, 10.0, 1e4] {
            let back = law.inverse(law.eval(i));
            assert!(
                (back - i).abs() <= 1e-12 * i.max(1e-3),
                "I = {i}, back = {back}"
            );
        }
        assert_rel(law.eval(1e8) / 1e8, 0.05, 1e-6);
        assert!(law.inverse(0.3).is_nan());
    }

    #[test]
    fn constructor_and_domain() {
        assert_eq!(
            HolyoakeMcElwaine::new(0.342, 0.3, 0.05, 0.069)
                .unwrap_err()
                .to_string(),
            "mu_d must be greater than mu_s (got mu_d = 0.3, mu_s = 0.342)"
        );
        assert!(HolyoakeMcElwaine::new(0.342, 0.557, -0.05, 0.069).is_err());
        let law = set_a();
        for &i in &[-1.0, f64::NAN, f64::INFINITY] {
            assert!(law.eval(i).is_nan() && law.deriv(i).is_nan());
        }
    }
}
