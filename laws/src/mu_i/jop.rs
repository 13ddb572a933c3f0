//! The classical μ(I) law of GDR MiDi (2004) and Jop, Forterre & Pouliquen (2005, 2006).

use crate::check;
use crate::edges::LARGE_ARG;
use crate::error::LawError;
use crate::law::law1;

/// μ(I) = μs + (μ2 − μs)/(1 + I0/I) (laws sheet §1; Jop et al. 2006 Nature 441, 727).
///
/// * `mu_s`: static friction (μ at I → 0), `mu_2`: limiting friction (μ at I → ∞), both
///   dimensionless with 0 ≤ μs < μ2; `i0`: the inertial number at which μ is halfway, > 0.
/// * Domain I ≥ 0 (I = +∞ gives μ2); NaN otherwise. Valid physically for dense flow,
///   I ≲ 0.3–0.5; ill-posed at low and high I (see `well_posedness`).
/// * Glass beads (Jop et al. 2005): μs = tan 20.9°, μ2 = tan 32.76°, I0 = 0.279.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jop {
    mu_s: f64,
    mu_2: f64,
    i0: f64,
}

impl Jop {
    /// Checked constructor: 0 ≤ μs, μ2 > μs, I0 > 0, all finite.
    pub fn new(mu_s: f64, mu_2: f64, i0: f64) -> Result<Self, LawError> {
        let mu_s = check::non_negative("mu_s", mu_s)?;
        let mu_2 = check::greater("mu_2", mu_2, "mu_s", mu_s)?;
        let i0 = check::positive("I0", i0)?;
        Ok(Jop { mu_s, mu_2, i0 })
    }

    /// The static friction μs.
    pub fn mu_s(&self) -> f64 {
        self.mu_s
    }
    /// The limiting friction μ2.
    pub fn mu_2(&self) -> f64 {
        self.mu_2
    }
    /// The inertial-number scale I0.
    pub fn i0(&self) -> f64 {
        self.i0
    }

    /// μ(I) = μs + (μ2 − μs) I/(I0 + I) (sheet §1): one division on the finite path
    /// (none at I = 0); above `LARGE_ARG` the ratio I/(I0 + I) is formed first so the product
    /// cannot overflow; the I → ∞ limit μ2 is returned for I = +∞.
    #[inline]
    pub fn eval(&self, i: f64) -> f64 {
        if (0.0..=LARGE_ARG).contains(&i) {
            self.mu_s + (self.mu_2 - self.mu_s) * i / (self.i0 + i)
        } else if i > LARGE_ARG && i < f64::INFINITY {
            self.mu_s + (self.mu_2 - self.mu_s) * (i / (self.i0 + i))
        } else if i == f64::INFINITY {
            self.mu_2
        } else {
            f64::NAN
        }
    }

    /// μ'(I) = (μ2 − μs) I0/(I0 + I)² (sheet §1, derived); above `LARGE_ARG` divided by
    /// I0 + I twice instead of by its square (which would overflow); 0 at I = +∞.
    #[inline]
    pub fn deriv(&self, i: f64) -> f64 {
        let s = self.i0 + i;
        if (0.0..=LARGE_ARG).contains(&i) {
            (self.mu_2 - self.mu_s) * self.i0 / (s * s)
        } else if i > LARGE_ARG {
            (self.mu_2 - self.mu_s) * self.i0 / s / s
        } else {
            f64::NAN
        }
    }

    /// I(μ) = I0 (μ − μs)/(μ2 − μ) for μs ≤ μ ≤ μ2 (sheet §1; μ2 gives +∞); NaN otherwise.
    #[inline]
    pub fn inverse(&self, mu: f64) -> f64 {
        if mu == self.mu_2 {
            // The limit, without the division by μ2 − μ = 0.
            f64::INFINITY
        } else if mu >= self.mu_s && mu < self.mu_2 {
            self.i0 * (mu - self.mu_s) / (self.mu_2 - mu)
        } else {
            f64::NAN
        }
    }
}

law1!(Jop);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::{assert_central_difference, assert_rel};

    fn glass() -> Jop {
        Jop::new(
            20.9f64.to_radians().tan(),
            32.76f64.to_radians().tan(),
            0.279,
        )
        .unwrap()
    }

    #[test]
    fn limits_are_mu_s_and_mu_2() {
        let law = glass();
        assert_eq!(law.eval(0.0), law.mu_s());
        assert_eq!(law.eval(f64::INFINITY), law.mu_2());
        assert_rel(law.eval(1e12), law.mu_2(), 1e-11);
        assert_rel(law.eval(1e-12), law.mu_s(), 1e-11);
    }

    #[test]
    fn derivative_matches_central_difference() {
        let law = glass();
        for &i in &[1e-4, 1e-3, 1e-2, 0.1, 0.279, 0.5, 1.0, 2.0, 10.0] {
            assert_central_difference(|x| law.eval(x), law.deriv(i), i, 1e-7);
        }
    }

    #[test]
    fn inverse_round_trips() {
        let law = glass();
        for &i in &[1e-4, 1e-3, 1e-2, 0.1, 0.279, 0.5, 1.0, 2.0] {
            // Conditioning bound: a rounding of μ by 2 ulp moves I by 2ε μ/μ'.
            let bound = 2.0 * f64::EPSILON * law.eval(i) / law.deriv(i);
            assert!((law.inverse(law.eval(i)) - i).abs() <= bound, "I = {i}");
        }
        assert!(law.inverse(0.1).is_nan());
        assert!(law.inverse(0.7).is_nan());
        assert_eq!(law.inverse(law.mu_2()), f64::INFINITY);
    }

    #[test]
    fn outside_domain_is_nan() {
        let law = glass();
        for &i in &[-1e-9, -1.0, f64::NAN, f64::NEG_INFINITY] {
            assert!(law.eval(i).is_nan() && law.deriv(i).is_nan());
        }
    }

    #[test]
    fn constructor_rejects_bad_parameters() {
        let e = Jop::new(0.4, 0.3, 0.3).unwrap_err();
        assert_eq!(
            e.to_string(),
            "mu_2 must be greater than mu_s (got mu_2 = 0.3, mu_s = 0.4)"
        );
        assert_eq!(
            Jop::new(0.4, 0.6, 0.0).unwrap_err().to_string(),
            "I0 must be greater than 0 (got I0 = 0)"
        );
        assert!(matches!(
            Jop::new(f64::NAN, 0.6, 0.3),
            Err(LawError::NotFinite { param: "mu_s", .. })
        ));
        assert!(matches!(
            Jop::new(-0.1, 0.6, 0.3),
            Err(LawError::TooSmall { param: "mu_s", .. })
        ));
        assert!(matches!(
            Jop::new(0.3, f64::INFINITY, 0.3),
            Err(LawError::NotFinite { param: "mu_2", .. })
        ));
    }
}
