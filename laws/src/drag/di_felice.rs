//! The Di Felice (1994, Int. J. Multiphase Flow 20, 153) drag force on one particle.

use super::fluid::{fluid_law, in_domain, parts_law2, Fluid};

/// Dallavalle's C_D = (a + b/√Re)²: a = 0.63 (the Newton-regime part) ...
const DALLAVALLE_A: f64 = 0.63;
/// ... and b = 4.8 (the viscous part; b² = 23.04 against Stokes' 24).
const DALLAVALLE_B: f64 = 4.8;
/// Di Felice's voidage-exponent base value χ∞ = 3.7.
const CHI_BASE: f64 = 3.7;
/// Amplitude 0.65 of the Gaussian dip of χ in log10 Re.
const CHI_DIP: f64 = 0.65;
/// Centre 1.5 of that dip, in log10 Re.
const CHI_CENTRE: f64 = 1.5;

/// F = ½ C_D ρf (π d²/4) εf² U² εf^−χ with C_D = (0.63 + 4.8/√Re)², Re = εf ρf d U/ηf and
/// χ = 3.7 − 0.65 exp(−(1.5 − log10 Re)²/2) (sheet §9; PhasicFlowPlus, CFDEM `DiFeliceDrag`).
///
/// * ηf, ρf, d > 0. Domain 0 < εf ≤ 1, U ≥ 0 (finite). Force in N along the slip.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiFelice {
    fluid: Fluid,
}

impl DiFelice {
    /// C_D(Re) = (0.63 + 4.8/√Re)² (Dallavalle).
    #[inline]
    pub fn cd(re: f64) -> f64 {
        let s = DALLAVALLE_A + DALLAVALLE_B / re.sqrt();
        s * s
    }
    /// χ(Re) = 3.7 − 0.65 exp(−(1.5 − log10 Re)²/2).
    #[inline]
    pub fn chi(re: f64) -> f64 {
        let x = CHI_CENTRE - re.log10();
        CHI_BASE - CHI_DIP * (-0.5 * x * x).exp()
    }

    /// (F, ∂F/∂εf, ∂F/∂U). With s = sqrt(U ηf/(ρf d)), C_D U² = q², q = 0.63 U + 4.8 s εf^−½,
    /// so F = K εf^(2−χ) q², K = ½ ρf π d²/4, which is finite at U = 0.
    #[inline]
    fn parts(&self, eps: f64, u: f64) -> [f64; 3] {
        if !in_domain(eps, u) {
            return [f64::NAN; 3];
        }
        let f = &self.fluid;
        let k = 0.5 * f.rho_f * std::f64::consts::PI * f.d * f.d / 4.0;
        let s = (u * f.eta_f / (f.rho_f * f.d)).sqrt();
        let q = DALLAVALLE_A * u + DALLAVALLE_B * s / eps.sqrt();
        let re = f.reynolds(eps, u);
        let chi = Self::chi(re);
        let pw = eps.powf(2.0 - chi);
        let force = k * pw * q * q;
        // dχ/d(log10 Re) = −0.65 exp(−x²/2)·x with x = 1.5 − log10 Re.
        let x = CHI_CENTRE - re.log10();
        let dchi_dlog = -CHI_DIP * (-0.5 * x * x).exp() * x;
        let ln10 = std::f64::consts::LN_10;
        let dchi_deps = dchi_dlog / (eps * ln10);
        let dq_deps = -0.5 * DALLAVALLE_B * s / (eps * eps.sqrt());
        let d_eps =
            k * pw * (((2.0 - chi) / eps - dchi_deps * eps.ln()) * q * q + 2.0 * q * dq_deps);
        let d_u = if u > 0.0 {
            let dchi_du = dchi_dlog / (u * ln10);
            let dq_du = DALLAVALLE_A + 0.5 * DALLAVALLE_B * s / (eps.sqrt() * u);
            k * pw * (-dchi_du * eps.ln() * q * q + 2.0 * q * dq_du)
        } else {
            // U → 0: χ → 3.7 and F → K εf^(1−3.7) 23.04 ηf U/(ρf d), linear in U.
            k * eps.powf(1.0 - CHI_BASE) * DALLAVALLE_B * DALLAVALLE_B * f.eta_f / (f.rho_f * f.d)
        };
        [force, d_eps, d_u]
    }
}

fluid_law!(DiFelice);
parts_law2!(DiFelice);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drag::stokes::StokesDrag;
    use crate::testutil::{assert_central_difference, assert_rel};

    #[test]
    fn derivatives_match_central_differences() {
        let law = DiFelice::new(1.8e-5, 1.2, 1e-3).unwrap();
        for &(eps, u) in &[
            (0.4, 1.0),
            (0.6, 0.05),
            (0.8, 3.0),
            (0.99, 1.0),
            (0.5, 1e-6),
        ] {
            assert_central_difference(|t| law.eval(t, u), law.deriv(eps, u), eps, 1e-6);
            assert_central_difference(|t| law.eval(eps, t), law.deriv_y(eps, u), u, 1e-6);
        }
    }

    #[test]
    fn creeping_limit_scales_like_stokes_drag() {
        // At Re → 0, C_D → 23.04/Re (0.63 term negligible), F → 0.96 Stokes εf^(1−χ).
        let law = DiFelice::new(1e-3, 1000.0, 1e-4).unwrap();
        let (eps, u) = (1.0, 1e-9);
        let stokes = StokesDrag::new(1e-3, 1e-4).unwrap().eval(u);
        assert_rel(law.eval(eps, u) / stokes, 23.04 / 24.0, 1e-3);
        assert_rel(law.deriv_y(eps, 0.0), law.eval(eps, u) / u, 1e-3);
        assert_eq!(law.eval(0.5, 0.0), 0.0);
    }

    #[test]
    fn bad_inputs_are_nan() {
        let law = DiFelice::new(1.8e-5, 1.2, 1e-3).unwrap();
        assert!(
            law.eval(0.0, 1.0).is_nan()
                && law.eval(0.5, -1.0).is_nan()
                && law.deriv(f64::NAN, 1.0).is_nan()
        );
        assert!(DiFelice::new(1.8e-5, 1.2, 0.0).is_err());
    }
}
