//! Nonlocal rheology, pointwise pieces only (the host solves the field equation):
//! the Kim & Kamrin (2020) temperature-scaled friction μ(I, Θ), and the Henann & Kamrin
//! (2013) nonlocal granular fluidity (NGF) model's local fluidity g_loc(μ, P) and
//! cooperativity length ξ(μ), for the host's ∇²g = (g − g_loc)/ξ².

use crate::check;
use crate::edges::{LARGE_ARG, SUBNORMAL_FLOOR};
use crate::error::LawError;
use crate::law::{law1, law2};
use crate::mu_i::Jop;

/// Default exponent p of μ(I, Θ) = μ_loc(I)(Θ_loc(I)/Θ)^p: 1/6, as seed 001 eq. 41 writes
/// it. [UNCONFIRMED] (sheet §8.2): a third-party Basilisk code citing Kim & Kamrin uses 1/8,
/// so fit p (or fix it knowingly) rather than trust either value.
pub const DEFAULT_KIM_KAMRIN_P: f64 = 1.0 / 6.0;

/// μ(I, Θ) = μ_loc(I) (Θ_loc(I)/Θ)^p with μ_loc the Jop law and Θ_loc(I) = θc I^θn (sheet §8.2;
/// Kim & Kamrin 2020 PRL 125, 088002; seed 001 eq. 41). Θ = ρs T/P.
///
/// * Jop parameters; `theta_c` > 0 and `theta_n` > 0 of the fitted power law Θ_loc (Basilisk
///   sandbox: θn = 3/2); `p` > 0 (default 1/6, see `DEFAULT_KIM_KAMRIN_P`).
/// * Domain I > 0, Θ > 0 (finite); NaN otherwise.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KimKamrin {
    mu_loc: Jop,
    theta_c: f64,
    theta_n: f64,
    p: f64,
    /// Derived: the I up to which θc I^θn and I^θn stay below `LARGE_ARG`.
    i_direct_max: f64,
    /// Derived: ln θc.
    ln_theta_c: f64,
}

impl KimKamrin {
    /// Checked constructor: a valid Jop law, θc > 0, θn > 0, p > 0.
    pub fn new(mu_loc: Jop, theta_c: f64, theta_n: f64, p: f64) -> Result<Self, LawError> {
        let theta_c = check::positive("theta_c", theta_c)?;
        let theta_n = check::positive("theta_n", theta_n)?;
        Ok(KimKamrin {
            mu_loc,
            theta_c,
            theta_n,
            p: check::positive("p", p)?,
            i_direct_max: Self::direct_max(theta_c, theta_n),
            ln_theta_c: theta_c.ln(),
        })
    }
    /// The local μ(I) law.
    pub fn mu_loc(&self) -> &Jop {
        &self.mu_loc
    }
    /// [θc, θn, p].
    pub fn params(&self) -> [f64; 3] {
        [self.theta_c, self.theta_n, self.p]
    }
    /// Θ_loc(I) = θc I^θn, the temperature of steady simple shear at I.
    #[inline]
    pub fn theta_loc(&self, i: f64) -> f64 {
        self.theta_c * i.powf(self.theta_n)
    }
    /// The I up to which Θ_loc(I) = θc I^θn is formed directly: there both I^θn and θc I^θn
    /// stay below `LARGE_ARG` (+∞ when every finite I qualifies).
    pub fn direct_max(theta_c: f64, theta_n: f64) -> f64 {
        (LARGE_ARG / theta_c.max(1.0)).powf(1.0 / theta_n)
    }
    /// The I up to which Θ_loc(I)/Θ is formed directly (see `scale`).
    pub fn i_direct_max(&self) -> f64 {
        self.i_direct_max
    }
    #[inline]
    fn in_domain(i: f64, theta: f64) -> bool {
        i > 0.0 && i < f64::INFINITY && theta > 0.0 && theta < f64::INFINITY
    }
    /// (Θ_loc(I)/Θ)^p: directly while I ≤ `i_direct_max` and Θ ≥ 1/`LARGE_ARG` (the ratio
    /// then stays below 1e300), else as exp(p (ln θc + θn ln I − ln Θ)), which cannot
    /// overflow before the power itself does (very large I, Θ near 0).
    #[inline]
    pub fn scale(&self, i: f64, theta: f64) -> f64 {
        if i <= self.i_direct_max && theta >= 1.0 / LARGE_ARG {
            (self.theta_loc(i) / theta).powf(self.p)
        } else {
            (self.p * (self.ln_theta_c + self.theta_n * i.ln() - theta.ln())).exp()
        }
    }
    /// μ_loc(I)(Θ_loc(I)/Θ)^p (sheet §8.2).
    #[inline]
    pub fn eval(&self, i: f64, theta: f64) -> f64 {
        if Self::in_domain(i, theta) {
            self.mu_loc.eval(i) * self.scale(i, theta)
        } else {
            f64::NAN
        }
    }
    /// ∂μ/∂I = (Θ_loc/Θ)^p [μ_loc'(I) + μ_loc(I) θn p / I] (derived); a subnormal I gets the
    /// slope at `SUBNORMAL_FLOOR` (finite; the exact one can overflow there).
    #[inline]
    pub fn deriv(&self, i: f64, theta: f64) -> f64 {
        if !Self::in_domain(i, theta) {
            f64::NAN
        } else if i < SUBNORMAL_FLOOR {
            self.deriv(SUBNORMAL_FLOOR, theta)
        } else {
            let scale = self.scale(i, theta);
            scale * (self.mu_loc.deriv(i) + self.mu_loc.eval(i) * self.theta_n * self.p / i)
        }
    }
    /// I(μ, Θ): μ is increasing in I at fixed Θ, so invert numerically; NaN where no I > 0
    /// gives μ.
    pub fn inverse(&self, mu: f64, theta: f64) -> f64 {
        if !(theta > 0.0 && theta < f64::INFINITY && mu > 0.0) {
            return f64::NAN;
        }
        crate::solve::invert_increasing(|i| self.eval(i, theta), mu, f64::MIN_POSITIVE, 1.0)
    }
    /// ∂μ/∂Θ = −p μ/Θ (derived).
    #[inline]
    pub fn deriv_y(&self, i: f64, theta: f64) -> f64 {
        -self.p * self.eval(i, theta) / theta
    }
}

/// g_loc(μ, P) = sqrt(P/(ρs d²)) (μ − μs)/(b μ) for μ > μs, 0 otherwise: the local granular
/// fluidity g = γ̇/μ of the NGF model (sheet §8.1; Henann & Kamrin 2013 PNAS 110, 6730).
///
/// * `mu_s` ≥ 0, `b` > 0 (= (μ2 − μs)/I0, the small-I slope of μ(I)), `d` > 0 (m),
///   `rho_s` > 0 (kg/m³). 3D glass beads: μs = 0.3819, b = 0.9377, ρs = 2450.
/// * Domain μ ≥ 0, P ≥ 0 (finite), in s⁻¹. Not smooth at μ = μs.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NgfFluidity {
    mu_s: f64,
    b: f64,
    d: f64,
    rho_s: f64,
}

impl NgfFluidity {
    /// Checked constructor: μs ≥ 0, b > 0, d > 0, ρs > 0.
    pub fn new(mu_s: f64, b: f64, d: f64, rho_s: f64) -> Result<Self, LawError> {
        Ok(NgfFluidity {
            mu_s: check::non_negative("mu_s", mu_s)?,
            b: check::positive("b", b)?,
            d: check::positive("d", d)?,
            rho_s: check::positive("rho_s", rho_s)?,
        })
    }
    /// [μs, b, d, ρs].
    pub fn params(&self) -> [f64; 4] {
        [self.mu_s, self.b, self.d, self.rho_s]
    }
    #[inline]
    fn in_domain(mu: f64, p: f64) -> bool {
        (0.0..f64::INFINITY).contains(&mu) && (0.0..f64::INFINITY).contains(&p)
    }
    /// sqrt(P/(ρs d²)), the inverse inertial time (s⁻¹).
    #[inline]
    fn rate(&self, p: f64) -> f64 {
        (p / self.rho_s).sqrt() / self.d
    }
    /// g_loc(μ, P) (sheet §8.1).
    #[inline]
    pub fn eval(&self, mu: f64, p: f64) -> f64 {
        if !Self::in_domain(mu, p) {
            f64::NAN
        } else if mu > self.mu_s {
            self.rate(p) * (mu - self.mu_s) / (self.b * mu)
        } else {
            0.0
        }
    }
    /// ∂g_loc/∂μ = sqrt(P/(ρs d²)) μs/(b μ²) for μ > μs, 0 below (derived).
    #[inline]
    pub fn deriv(&self, mu: f64, p: f64) -> f64 {
        if !Self::in_domain(mu, p) {
            f64::NAN
        } else if mu > self.mu_s {
            self.rate(p) * self.mu_s / (self.b * mu * mu)
        } else {
            0.0
        }
    }
    /// ∂g_loc/∂P = g_loc/(2P) (derived; +∞ at P = 0 above μs).
    #[inline]
    pub fn deriv_y(&self, mu: f64, p: f64) -> f64 {
        let g = self.eval(mu, p);
        if g == 0.0 {
            0.0
        } else {
            g / (2.0 * p)
        }
    }
}

/// ξ(μ) = A d / sqrt(|μ − μs|), the NGF cooperativity length in m (sheet §8.1; Henann &
/// Kamrin 2013; glass beads A = 0.48). Diverges (+∞) at μ = μs. Domain μ ≥ 0 (finite).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CooperativityLength {
    mu_s: f64,
    a: f64,
    d: f64,
}

impl CooperativityLength {
    /// Checked constructor: μs ≥ 0, A > 0, d > 0.
    pub fn new(mu_s: f64, a: f64, d: f64) -> Result<Self, LawError> {
        Ok(CooperativityLength {
            mu_s: check::non_negative("mu_s", mu_s)?,
            a: check::positive("A", a)?,
            d: check::positive("d", d)?,
        })
    }
    /// [μs, A, d].
    pub fn params(&self) -> [f64; 3] {
        [self.mu_s, self.a, self.d]
    }
    /// A d / sqrt(|μ − μs|) (sheet §8.1).
    #[inline]
    pub fn eval(&self, mu: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&mu) {
            self.a * self.d / (mu - self.mu_s).abs().sqrt()
        } else {
            f64::NAN
        }
    }
    /// dξ/dμ = −½ A d sign(μ − μs) |μ − μs|^(−3/2) (derived; NaN at μ = μs).
    #[inline]
    pub fn deriv(&self, mu: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&mu) && mu != self.mu_s {
            let x = mu - self.mu_s;
            -0.5 * self.a * self.d * x.signum() / (x.abs() * x.abs().sqrt())
        } else {
            f64::NAN
        }
    }
}

law1!(CooperativityLength);
law2!(KimKamrin, NgfFluidity);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::{assert_central_difference, assert_rel};

    fn kk() -> KimKamrin {
        KimKamrin::new(
            Jop::new(0.38, 0.64, 0.28).unwrap(),
            2.0,
            1.5,
            DEFAULT_KIM_KAMRIN_P,
        )
        .unwrap()
    }

    #[test]
    fn kim_kamrin_reduces_to_mu_loc_at_the_local_temperature() {
        let law = kk();
        for &i in &[1e-4, 1e-2, 0.3] {
            assert_rel(law.eval(i, law.theta_loc(i)), law.mu_loc().eval(i), 1e-15);
            // Hotter than local: weaker (μ < μ_loc), the nonlocal creep of seed 001 Fig. 11.
            assert!(law.eval(i, 10.0 * law.theta_loc(i)) < law.mu_loc().eval(i));
            assert_rel(law.inverse(law.eval(i, 0.02), 0.02), i, 1e-12);
            // μ Θ^p depends on I only (Kim & Kamrin's collapse).
            assert_rel(
                law.eval(i, 0.1) * 0.1f64.powf(law.params()[2]),
                law.eval(i, 3.0) * 3.0f64.powf(law.params()[2]),
                1e-14,
            );
        }
    }

    #[test]
    fn derivatives_match_central_differences() {
        let law = kk();
        let g = NgfFluidity::new(0.3819, 0.9377, 1e-3, 2450.0).unwrap();
        let xi = CooperativityLength::new(0.3819, 0.48, 1e-3).unwrap();
        for &(x, y) in &[(1e-3, 1e-4), (0.05, 0.01), (0.5, 2.0)] {
            assert_central_difference(|t| law.eval(t, y), law.deriv(x, y), x, 1e-7);
            assert_central_difference(|t| law.eval(x, t), law.deriv_y(x, y), y, 1e-7);
        }
        for &mu in &[0.2, 0.39, 0.45, 0.8] {
            assert_central_difference(|t| xi.eval(t), xi.deriv(mu), mu, 1e-6);
            if mu > 0.3819 {
                assert_central_difference(|t| g.eval(t, 1000.0), g.deriv(mu, 1000.0), mu, 1e-7);
                assert_central_difference(|t| g.eval(mu, t), g.deriv_y(mu, 1000.0), 1000.0, 1e-7);
            }
        }
    }

    #[test]
    fn fluidity_reproduces_mu_of_i_at_small_i() {
        // g_loc μ = γ̇ and I = γ̇ d sqrt(ρs/P) give μ = μs + b I + O(I²) (sheet §8.1).
        let g = NgfFluidity::new(0.3819, 0.9377, 1e-3, 2450.0).unwrap();
        let (p, mu) = (1000.0, 0.3819 + 1e-6);
        let i = g.eval(mu, p) * mu * 1e-3 * (2450.0f64 / p).sqrt();
        assert_rel((mu - 0.3819) / i, 0.9377, 1e-5);
        assert_eq!(g.eval(0.3, p), 0.0);
        assert_eq!(g.deriv(0.3, p), 0.0);
    }

    #[test]
    fn domains_and_constructors() {
        assert!(
            kk().eval(0.0, 1.0).is_nan()
                && kk().eval(0.1, 0.0).is_nan()
                && kk().deriv(0.1, f64::NAN).is_nan()
        );
        let xi = CooperativityLength::new(0.3819, 0.48, 1e-3).unwrap();
        assert_eq!(xi.eval(0.3819), f64::INFINITY);
        assert!(xi.deriv(0.3819).is_nan() && xi.eval(-0.1).is_nan());
        let g = NgfFluidity::new(0.3819, 0.9377, 1e-3, 2450.0).unwrap();
        assert!(g.eval(0.45, -1.0).is_nan() && g.eval(f64::NAN, 1.0).is_nan());
        assert_eq!(
            KimKamrin::new(Jop::new(0.38, 0.64, 0.28).unwrap(), 2.0, 1.5, 0.0)
                .unwrap_err()
                .to_string(),
            "p must be greater than 0 (got p = 0)"
        );
        assert!(
            NgfFluidity::new(0.38, 0.0, 1e-3, 2450.0).is_err()
                && CooperativityLength::new(0.38, 0.48, -1.0).is_err()
        );
    }
}
