//! Friction with pore-fluid pressure: the effective friction of seed 001 (Breard et al.
//! 2022 eq. 23), μ_eff(I, Pg*) = μ(I)(1 − α Pg*) and μ_eff(I, Ps*) = μ(I) Ps*, and the
//! dilatancy-angle form τ = [μ(I) + tan ψ](σ − p_f) of Pailha & Pouliquen (2009).
//! μ(I) is the Jop law throughout.
//!
//! Pg* = Pg/(ρ g h) and Ps* = Ps/(ρ g h) are the pore and solid pressures over the
//! lithostatic one (seed 001 eq. 22). The two forms agree only when Ps* = 1 − α Pg*; the
//! seed's α ≈ 0.86 is [UNCONFIRMED] (sheet §7), so α defaults to 1 (Terzaghi).

use crate::check;
use crate::dilatancy::PhiHyperbolic;
use crate::error::LawError;
use crate::law::law2;
use crate::mu_i::Jop;

/// Default α of μ_eff(I, Pg*): 1, Terzaghi's effective stress (sheet §7 sanity note).
pub const DEFAULT_ALPHA_PG: f64 = 1.0;

/// μ_eff(I, Pg*) = μ(I)(1 − α Pg*) (seed 001 eq. 23; sheet §7 [UNCONFIRMED source]).
///
/// * μ(I) Jop parameters; `alpha` ≥ 0. Domain I ≥ 0, Pg* ≥ 0 (finite); Pg* > 1/α gives a
///   negative value (the bed is over-fluidised), returned as is.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MuEffPg {
    mu: Jop,
    alpha: f64,
}

impl MuEffPg {
    /// Checked constructor: a valid Jop law and α ≥ 0.
    pub fn new(mu: Jop, alpha: f64) -> Result<Self, LawError> {
        Ok(MuEffPg {
            mu,
            alpha: check::non_negative("alpha", alpha)?,
        })
    }
    /// The μ(I) law.
    pub fn mu(&self) -> &Jop {
        &self.mu
    }
    /// α.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }
    /// μ(I)(1 − α Pg*) (seed 001 eq. 23).
    #[inline]
    pub fn eval(&self, i: f64, pg_star: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&pg_star) {
            self.mu.eval(i) * (1.0 - self.alpha * pg_star)
        } else {
            f64::NAN
        }
    }
    /// ∂/∂I = μ'(I)(1 − α Pg*).
    #[inline]
    pub fn deriv(&self, i: f64, pg_star: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&pg_star) {
            self.mu.deriv(i) * (1.0 - self.alpha * pg_star)
        } else {
            f64::NAN
        }
    }
    /// I(μ_eff, Pg*) = I_jop(μ_eff/(1 − α Pg*)), for 1 − α Pg* > 0; NaN otherwise.
    #[inline]
    pub fn inverse(&self, mu_eff: f64, pg_star: f64) -> f64 {
        let factor = 1.0 - self.alpha * pg_star;
        if pg_star >= 0.0 && factor > 0.0 {
            self.mu.inverse(mu_eff / factor)
        } else {
            f64::NAN
        }
    }
    /// ∂/∂Pg* = −α μ(I).
    #[inline]
    pub fn deriv_y(&self, i: f64, pg_star: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&pg_star) {
            -self.alpha * self.mu.eval(i)
        } else {
            f64::NAN
        }
    }
}

/// μ_eff(I, Ps*) = μ(I) Ps* (seed 001 eq. 23). Domain I ≥ 0, Ps* ≥ 0 (finite).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MuEffPs {
    mu: Jop,
}

impl MuEffPs {
    /// Wraps a (checked) Jop law; nothing else to check.
    pub fn new(mu: Jop) -> Self {
        MuEffPs { mu }
    }
    /// The μ(I) law.
    pub fn mu(&self) -> &Jop {
        &self.mu
    }
    /// μ(I) Ps* (seed 001 eq. 23).
    #[inline]
    pub fn eval(&self, i: f64, ps_star: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&ps_star) {
            self.mu.eval(i) * ps_star
        } else {
            f64::NAN
        }
    }
    /// ∂/∂I = μ'(I) Ps*.
    #[inline]
    pub fn deriv(&self, i: f64, ps_star: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&ps_star) {
            self.mu.deriv(i) * ps_star
        } else {
            f64::NAN
        }
    }
    /// I(μ_eff, Ps*) = I_jop(μ_eff/Ps*), for Ps* > 0; NaN otherwise.
    #[inline]
    pub fn inverse(&self, mu_eff: f64, ps_star: f64) -> f64 {
        if ps_star > 0.0 && ps_star < f64::INFINITY {
            self.mu.inverse(mu_eff / ps_star)
        } else {
            f64::NAN
        }
    }
    /// ∂/∂Ps* = μ(I).
    #[inline]
    pub fn deriv_y(&self, i: f64, ps_star: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&ps_star) {
            self.mu.eval(i)
        } else {
            f64::NAN
        }
    }
}

/// μ_eff(I, φ) = μ(I) + tan ψ, tan ψ = K (φ − φeq(I)), φeq(I) = φc/(1 + aI); the shear
/// stress is τ = μ_eff (σ − p_f) (sheet §7; Pailha & Pouliquen 2009; seed 001 eq. 27;
/// SedFoam `MuIdila` uses a = 0.31).
///
/// * Jop parameters; `k` ≥ 0 (Pailha & Pouliquen's 4.09 is [MEMORY]); φeq as `PhiHyperbolic`.
/// * Domain I ≥ 0, 0 ≤ φ ≤ 1. With tan ψ < 0 (loose packing) μ_eff can reach zero or below
///   if the pore pressure is not coupled: returned as is, the host must couple p_f.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DilatancyAngle {
    mu: Jop,
    k: f64,
    phi_eq: PhiHyperbolic,
}

impl DilatancyAngle {
    /// Checked constructor: a valid Jop law, K ≥ 0, a valid φeq law.
    pub fn new(mu: Jop, k: f64, phi_eq: PhiHyperbolic) -> Result<Self, LawError> {
        Ok(DilatancyAngle {
            mu,
            k: check::non_negative("K", k)?,
            phi_eq,
        })
    }
    /// The μ(I) law.
    pub fn mu(&self) -> &Jop {
        &self.mu
    }
    /// K.
    pub fn k(&self) -> f64 {
        self.k
    }
    /// The equilibrium fraction law φeq(I).
    pub fn phi_eq(&self) -> &PhiHyperbolic {
        &self.phi_eq
    }
    /// tan ψ = K (φ − φeq(I)) (sheet §7).
    #[inline]
    pub fn tan_psi(&self, i: f64, phi: f64) -> f64 {
        if (0.0..=1.0).contains(&phi) {
            self.k * (phi - self.phi_eq.eval(i))
        } else {
            f64::NAN
        }
    }
    /// μ(I) + tan ψ (seed 001 eq. 27 divided by σ − p_f).
    #[inline]
    pub fn eval(&self, i: f64, phi: f64) -> f64 {
        self.mu.eval(i) + self.tan_psi(i, phi)
    }
    /// ∂/∂I = μ'(I) − K φeq'(I).
    #[inline]
    pub fn deriv(&self, i: f64, phi: f64) -> f64 {
        if (0.0..=1.0).contains(&phi) {
            self.mu.deriv(i) - self.k * self.phi_eq.deriv(i)
        } else {
            f64::NAN
        }
    }
    /// ∂/∂φ = K.
    #[inline]
    pub fn deriv_y(&self, i: f64, phi: f64) -> f64 {
        if i >= 0.0 && (0.0..=1.0).contains(&phi) {
            self.k
        } else {
            f64::NAN
        }
    }
    /// τ = [μ(I) + tan ψ](σ − p_f) (seed 001 eq. 27), σ the normal stress, p_f the pore pressure.
    #[inline]
    pub fn shear_stress(&self, i: f64, phi: f64, sigma: f64, p_f: f64) -> f64 {
        self.eval(i, phi) * (sigma - p_f)
    }
}

law2!(MuEffPg, MuEffPs, DilatancyAngle);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::law::Law2;
    use crate::testutil::{assert_central_difference, assert_rel};

    fn jop() -> Jop {
        Jop::new(0.355, 1.04, 0.289).unwrap()
    }

    #[test]
    fn the_two_forms_agree_when_ps_is_one_minus_alpha_pg() {
        let (pg, ps) = (MuEffPg::new(jop(), 0.86).unwrap(), MuEffPs::new(jop()));
        for &(i, p) in &[(1e-3, 0.2), (0.1, 0.5), (1.0, 0.9)] {
            assert_rel(pg.eval(i, p), ps.eval(i, 1.0 - 0.86 * p), 1e-15);
        }
        // No pore pressure: μ_eff = μ(I).
        assert_eq!(pg.eval(0.1, 0.0), jop().eval(0.1));
        // I from μ_eff at given pore or solid pressure.
        for &(i, p) in &[(1e-3, 0.2), (0.1, 0.5), (1.0, 0.9)] {
            assert_rel(pg.inverse(pg.eval(i, p), p), i, 1e-12);
            assert_rel(ps.inverse(ps.eval(i, p), p), i, 1e-12);
        }
        assert!(pg.inverse(0.3, 1.5).is_nan() && ps.inverse(0.3, 0.0).is_nan());
    }

    #[test]
    fn derivatives_match_central_differences() {
        let laws: [Box<dyn Law2>; 3] = [
            Box::new(MuEffPg::new(jop(), 0.86).unwrap()),
            Box::new(MuEffPs::new(jop())),
            Box::new(
                DilatancyAngle::new(jop(), 4.09, PhiHyperbolic::new(0.583, 0.31).unwrap()).unwrap(),
            ),
        ];
        for law in &laws {
            for &(x, y) in &[(1e-3, 0.3), (0.1, 0.55), (1.0, 0.5)] {
                assert_central_difference(|t| law.eval(t, y), law.deriv(x, y), x, 1e-7);
                assert_central_difference(|t| law.eval(x, t), law.deriv_y(x, y), y, 1e-7);
            }
        }
    }

    #[test]
    fn dilatancy_angle_vanishes_at_equilibrium_packing() {
        let phi_eq = PhiHyperbolic::new(0.583, 0.31).unwrap();
        let law = DilatancyAngle::new(jop(), 4.09, phi_eq).unwrap();
        let i = 0.05;
        assert_rel(law.eval(i, phi_eq.eval(i)), jop().eval(i), 1e-15);
        // Dense packing (φ > φeq) adds friction; τ scales with the effective stress.
        assert!(law.eval(i, 0.59) > jop().eval(i));
        assert_rel(
            law.shear_stress(i, 0.59, 1000.0, 400.0),
            600.0 * law.eval(i, 0.59),
            1e-15,
        );
    }

    #[test]
    fn domains_and_constructors() {
        let pg = MuEffPg::new(jop(), 0.86).unwrap();
        assert!(
            pg.eval(0.1, -0.1).is_nan()
                && pg.eval(-0.1, 0.1).is_nan()
                && pg.eval(0.1, f64::INFINITY).is_nan()
        );
        assert!(MuEffPs::new(jop()).eval(0.1, f64::NAN).is_nan());
        assert_eq!(
            MuEffPg::new(jop(), -1.0).unwrap_err().to_string(),
            "alpha must be at least 0 (got alpha = -1)"
        );
        let phi_eq = PhiHyperbolic::new(0.583, 0.31).unwrap();
        assert!(DilatancyAngle::new(jop(), -1.0, phi_eq).is_err());
        assert!(DilatancyAngle::new(jop(), 1.0, phi_eq)
            .unwrap()
            .eval(0.1, 1.5)
            .is_nan());
    }
}
