//! The Barker & Gray (2017) partially regularised μ(I) law: a low-I branch
//! μ = sqrt(α/ln(A/I)) that is well-posed, joined continuously at I1^N to an upper branch
//! (classical Jop, or Holyoake–McElwaine as in seed 001 eqs. 19–21).

use super::holyoake::HolyoakeMcElwaine;
use super::jop::Jop;
use crate::check;
use crate::edges::{LARGE_ARG, SUBNORMAL_FLOOR};
use crate::error::LawError;
use crate::law::Law1;
use crate::well_posedness;

/// Default α of the low-I branch: 1.9 (OpenFOAM-muI tutorial, laws sheet §3.2). The branch
/// is well-posed for μ → 0 only if α < 2.
pub const DEFAULT_ALPHA: f64 = 1.9;

/// Lower end of the bracket in which I1^N is searched (OpenFOAM-muI uses the same 1e-9).
pub const I1_SEARCH_MIN: f64 = 1e-9;

/// What the Barker–Gray law needs from its upper (I > I1^N) branch.
pub trait UpperBranch: Law1 + Copy {
    /// Static friction μs of the branch.
    fn mu_s(&self) -> f64;
    /// The friction μd (μ2 for the Jop law) that sets the mid-angle bracket point.
    fn mu_d(&self) -> f64;
    /// I(μ) of the branch.
    fn inverse(&self, mu: f64) -> f64;
}

impl UpperBranch for Jop {
    fn mu_s(&self) -> f64 {
        Jop::mu_s(self)
    }
    fn mu_d(&self) -> f64 {
        self.mu_2()
    }
    fn inverse(&self, mu: f64) -> f64 {
        Jop::inverse(self, mu)
    }
}

impl UpperBranch for HolyoakeMcElwaine {
    fn mu_s(&self) -> f64 {
        HolyoakeMcElwaine::mu_s(self)
    }
    fn mu_d(&self) -> f64 {
        HolyoakeMcElwaine::mu_d(self)
    }
    fn inverse(&self, mu: f64) -> f64 {
        HolyoakeMcElwaine::inverse(self, mu)
    }
}

/// μ(I) = sqrt(α/ln(A/I)) for I ≤ I1^N, the upper branch for I > I1^N, with
/// A = I1^N exp(α/μ_upper(I1^N)²) so that μ is continuous (sheet §3.2; Barker & Gray 2017
/// eqs. 6.3–6.4; seed 001 eqs. 20–21).
///
/// * `alpha` > 0 (default 1.9); `i1` > 0, by default the lower root of the Barker criterion
///   C(I) = 0 of the upper branch (`BarkerGray::i1_from_criterion`).
/// * μ → 0 as I → 0 (no finite yield friction); μ' jumps at I1^N (a kink).
/// * Domain I ≥ 0; NaN otherwise.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarkerGray<U> {
    upper: U,
    alpha: f64,
    i1: f64,
    ln_a: f64,
}

/// The Barker–Gray law with the classical (Jop) upper branch: CLI name `barker`.
pub type BarkerGrayClassical = BarkerGray<Jop>;
/// The Barker–Gray law with the Holyoake–McElwaine upper branch: CLI name `barker-hm`.
pub type BarkerGrayHm = BarkerGray<HolyoakeMcElwaine>;

impl<U: UpperBranch> BarkerGray<U> {
    /// Checked constructor: α > 0; `i1 = None` derives I1^N from the well-posedness criterion.
    pub fn new(upper: U, alpha: f64, i1: Option<f64>) -> Result<Self, LawError> {
        let alpha = check::positive("alpha", alpha)?;
        let i1 = match i1 {
            Some(v) => check::positive("I1", v)?,
            None => Self::i1_from_criterion(&upper)?,
        };
        let mu1 = upper.eval(i1);
        let ln_a = i1.ln() + alpha / (mu1 * mu1);
        check::finite("A", ln_a.exp())?;
        Ok(BarkerGray {
            upper,
            alpha,
            i1,
            ln_a,
        })
    }

    /// I1^N: the lower root of C(I) = 0 for the upper branch (consistent convention: C of the
    /// full branch), bracketed like OpenFOAM-muI on [1e-9, I_mid] with
    /// μ(I_mid) = tan((atan μs + atan μd)/2) (sheet §3.2).
    pub fn i1_from_criterion(upper: &U) -> Result<f64, LawError> {
        let mid_angle = 0.5 * (upper.mu_s().atan() + upper.mu_d().atan());
        let i_mid = upper.inverse(mid_angle.tan());
        well_posedness::onset_of_well_posedness(upper, I1_SEARCH_MIN, i_mid).ok_or_else(|| {
            LawError::Underivable {
                param: "I1",
                reason: format!(
                    "the upper branch has no ill-to-well-posed transition of the Barker criterion in [{I1_SEARCH_MIN}, {i_mid}]"
                ),
            }
        })
    }

    /// The upper branch.
    pub fn upper(&self) -> &U {
        &self.upper
    }
    /// α of the low-I branch.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }
    /// The junction I1^N.
    pub fn i1(&self) -> f64 {
        self.i1
    }
    /// A = I1^N exp(α/μ(I1^N)²).
    pub fn a(&self) -> f64 {
        self.ln_a.exp()
    }

    /// μ(I): sqrt(α/ln(A/I)) for 0 < I ≤ I1^N, its limit 0 at I = 0 (without the ln 0
    /// that would raise division by zero), else the upper branch (sheet §3.2).
    #[inline]
    pub fn eval(&self, i: f64) -> f64 {
        if i == 0.0 {
            0.0
        } else if i > 0.0 && i <= self.i1 {
            (self.alpha / (self.ln_a - i.ln())).sqrt()
        } else {
            self.upper.eval(i)
        }
    }

    /// μ'(I): μ³/(2αI) on the low branch (sheet §3.2, derived; +∞ at I = 0), else the upper
    /// branch's derivative. At I1^N this is the left (low-branch) slope. A subnormal I gets
    /// the slope at `SUBNORMAL_FLOOR` (finite; the exact one can overflow there).
    #[inline]
    pub fn deriv(&self, i: f64) -> f64 {
        if i > 0.0 && i < SUBNORMAL_FLOOR {
            self.deriv(SUBNORMAL_FLOOR)
        } else if i > 0.0 && i <= self.i1 {
            let mu = self.eval(i);
            mu * mu * mu / (2.0 * self.alpha * i)
        } else if i == 0.0 {
            f64::INFINITY
        } else {
            self.upper.deriv(i)
        }
    }

    /// I(μ): A exp(−α/μ²) for 0 ≤ μ ≤ μ(I1^N), else the upper branch's inverse. Below
    /// μ = 1/`LARGE_ARG` it is 0 (exp(−α/μ²) underflows long before; returning 0 avoids the
    /// division by μ² = 0).
    #[inline]
    pub fn inverse(&self, mu: f64) -> f64 {
        let mu1 = self.upper.eval(self.i1);
        if (0.0..1.0 / LARGE_ARG).contains(&mu) {
            0.0
        } else if mu >= 0.0 && mu <= mu1 {
            (self.ln_a - self.alpha / (mu * mu)).exp()
        } else {
            self.upper.inverse(mu)
        }
    }
}

/// Absolute tolerance on I at which OpenFOAM-muI (`muIreg`, `utils/calc_IN1.py`) stops its
/// bisection for I1^N; it returns the last midpoint, so its I1^N is off by up to this much.
pub const OPENFOAM_I1_ABS_TOL: f64 = 1e-9;

impl BarkerGray<HolyoakeMcElwaine> {
    /// I1^N in the OpenFOAM-muI convention (sheet §3.2 caveat 1), for matching that code: the
    /// criterion uses the μ∞ = 0 (Jop) form of the branch (A is then built with μ∞ by `new`),
    /// and the root comes from its arithmetic bisection on [1e-9, I_mid] stopped at an
    /// absolute width of `OPENFOAM_I1_ABS_TOL`, returning the last midpoint.
    pub fn i1_openfoam(upper: &HolyoakeMcElwaine) -> Result<f64, LawError> {
        let jop = Jop::new(upper.mu_s(), upper.mu_d(), upper.i0())?;
        let mid_angle = 0.5 * (jop.mu_s().atan() + jop.mu_2().atan());
        let (mut lo, mut hi) = (I1_SEARCH_MIN, jop.inverse(mid_angle.tan()));
        if !(hi > lo)
            || well_posedness::is_well_posed(&jop, lo)
            || !well_posedness::is_well_posed(&jop, hi)
        {
            return Err(LawError::Underivable {
                param: "I1",
                reason: format!("no ill-to-well-posed transition of the Jop form in [{lo}, {hi}]"),
            });
        }
        let mut mid = 0.5 * (lo + hi);
        while hi - lo > OPENFOAM_I1_ABS_TOL {
            mid = 0.5 * (lo + hi);
            if well_posedness::is_well_posed(&jop, mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Ok(mid)
    }
}

impl<U: UpperBranch> Law1 for BarkerGray<U> {
    #[inline]
    fn eval(&self, x: f64) -> f64 {
        BarkerGray::eval(self, x)
    }
    #[inline]
    fn deriv(&self, x: f64) -> f64 {
        BarkerGray::deriv(self, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::{assert_central_difference, assert_rel};

    fn set_a() -> BarkerGrayHm {
        let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
        BarkerGray::new(hm, DEFAULT_ALPHA, None).unwrap()
    }

    #[test]
    fn continuous_at_i1_with_a_kink() {
        let law = set_a();
        let i1 = law.i1();
        let left = law.eval(i1);
        let right = law.eval(i1 * (1.0 + 1e-15));
        assert_rel(left, law.upper().eval(i1), 1e-15);
        assert_rel(left, right, 1e-14);
        // Slopes on both sides (sheet §3.2: 2.938149 left, 2.791947 right).
        assert_rel(law.deriv(i1), 2.938149, 5e-7);
        assert_rel(law.upper().deriv(i1), 2.791947, 5e-7);
    }

    #[test]
    fn derivative_matches_central_difference_on_both_branches() {
        let law = set_a();
        for &i in &[1e-8, 1e-6, 1e-4, 1e-3, 2e-3, 1e-2, 0.1, 0.5, 2.0] {
            assert_central_difference(|x| law.eval(x), law.deriv(i), i, 1e-6);
        }
    }

    #[test]
    fn low_branch_has_nu_equal_mu_squared_over_two_alpha() {
        let law = set_a();
        for &i in &[1e-8, 1e-5, 1e-3] {
            let mu = law.eval(i);
            assert_rel(
                i * law.deriv(i) / mu,
                mu * mu / (2.0 * DEFAULT_ALPHA),
                1e-13,
            );
        }
    }

    #[test]
    fn inverse_round_trips_on_both_branches() {
        let law = set_a();
        for &i in &[1e-10, 1e-6, 1e-3, 3.9e-3, 1e-2, 0.5, 5.0] {
            assert_rel(law.inverse(law.eval(i)), i, 1e-11);
        }
    }

    #[test]
    fn limits_and_domain() {
        let law = set_a();
        assert_eq!(law.eval(0.0), 0.0);
        assert_eq!(law.deriv(0.0), f64::INFINITY);
        assert!(law.eval(-1.0).is_nan() && law.deriv(-1.0).is_nan() && law.eval(f64::NAN).is_nan());
    }

    #[test]
    fn no_i1_when_the_upper_branch_is_never_well_posed() {
        // μ ≥ 2: C = 5ν² − 8ν + 4 (μ = 2) has no real root, so C > 0 for every ν.
        let upper = Jop::new(2.0, 2.5, 0.3).unwrap();
        let e = BarkerGray::new(upper, DEFAULT_ALPHA, None).unwrap_err();
        assert!(
            matches!(e, LawError::Underivable { param: "I1", .. }),
            "{e}"
        );
        assert!(
            e.to_string()
                .starts_with("I1 could not be derived: the upper branch has no"),
            "{e}"
        );
        // Given explicitly, I1 is accepted: the user owns that choice.
        assert!(BarkerGray::new(upper, DEFAULT_ALPHA, Some(0.01)).is_ok());
    }

    #[test]
    fn constructor_rejects_bad_alpha_and_i1() {
        let hm = HolyoakeMcElwaine::new(0.342, 0.557, 0.05, 0.069).unwrap();
        assert_eq!(
            BarkerGray::new(hm, -1.0, None).unwrap_err().to_string(),
            "alpha must be greater than 0 (got alpha = -1)"
        );
        assert!(matches!(
            BarkerGray::new(hm, 1.9, Some(0.0)),
            Err(LawError::TooSmall { param: "I1", .. })
        ));
        assert!(matches!(
            BarkerGray::new(hm, 1.9, Some(f64::NAN)),
            Err(LawError::NotFinite { param: "I1", .. })
        ));
    }
}
