//! The Gidaspow (1994) drag, Ergun below εf = 0.8 and Wen–Yu above, with its sharp switch
//! and the blended variant of Lathouwers & Bellan (2000) (MFIX `GIDASPOW_BLEND`).

use super::fluid::{fluid_law, in_domain, parts_law2, Fluid};
use super::stokes::cd_re;

/// Voidage at which Gidaspow switches from Ergun (εf ≤ 0.8) to Wen–Yu (εf > 0.8). The two
/// branches do not meet there: β jumps by a Re-dependent factor (1.43 for the sheet's air
/// case), which is why `GidaspowBlend` exists (sheet §9).
pub const GIDASPOW_SWITCH_VOIDAGE: f64 = 0.8;

/// Sharpness 150·1.75 of the arctangent blend φ_gs = atan(262.5(εf − 0.8))/π + 1/2 (MFIX).
pub const BLEND_SHARPNESS: f64 = 150.0 * 1.75;

/// Wen–Yu voidage exponent.
const WEN_YU_EXP: f64 = 2.65;

/// (β, ∂β/∂εf, ∂β/∂U) of the Ergun branch: β = 150 φ² ηf/(εf d²) + 1.75 φ ρf U/d (sheet §9).
#[inline]
fn ergun(f: &Fluid, eps: f64, u: f64) -> [f64; 3] {
    let phi = 1.0 - eps;
    let visc = 150.0 * f.eta_f / (f.d * f.d);
    let inert = 1.75 * f.rho_f / f.d;
    [
        visc * phi * phi / eps + inert * phi * u,
        -visc * (1.0 - eps * eps) / (eps * eps) - inert * u,
        inert * phi,
    ]
}

/// (β, ∂β/∂εf, ∂β/∂U) of the Wen–Yu branch, β = (3/4) C_D φ εf ρf U/d εf^−2.65 (sheet §9),
/// written as (3/4)(C_D Re) φ ηf/d² εf^−2.65 so that it stays finite at U = 0.
#[inline]
fn wen_yu(f: &Fluid, eps: f64, u: f64) -> [f64; 3] {
    let phi = 1.0 - eps;
    let re = f.reynolds(eps, u);
    let (g, g_re) = cd_re(re); // C_D Re and Re d(C_D Re)/dRe
    let k = 0.75 * f.eta_f / (f.d * f.d);
    let pw = eps.powf(-WEN_YU_EXP);
    let beta = k * g * phi * pw;
    let d_eps = k * (g_re / eps * phi * pw + g * (-pw - WEN_YU_EXP * phi * pw / eps));
    let d_u = if u > 0.0 {
        k * g_re / u * phi * pw
    } else if phi > 0.0 {
        f64::INFINITY
    } else {
        0.0
    };
    [beta, d_eps, d_u]
}

/// β(εf, U), Gidaspow with the sharp switch at εf = 0.8 (sheet §9; MFIX `drag_gs.f`
/// 'GIDASPOW'): Ergun for εf ≤ 0.8, Wen–Yu with Schiller–Naumann above.
///
/// * ηf, ρf, d > 0. Domain 0 < εf ≤ 1, U ≥ 0 (finite). Discontinuous at εf = 0.8.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gidaspow {
    fluid: Fluid,
}

impl Gidaspow {
    #[inline]
    fn parts(&self, eps: f64, u: f64) -> [f64; 3] {
        if !in_domain(eps, u) {
            [f64::NAN; 3]
        } else if eps <= GIDASPOW_SWITCH_VOIDAGE {
            ergun(&self.fluid, eps, u)
        } else {
            wen_yu(&self.fluid, eps, u)
        }
    }
}

/// β = (1 − φ_gs) β_Ergun + φ_gs β_WenYu, φ_gs = atan(262.5(εf − 0.8))/π + 1/2 (sheet §9;
/// Lathouwers & Bellan 2000; MFIX `GIDASPOW_BLEND`): continuous at εf = 0.8.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GidaspowBlend {
    fluid: Fluid,
}

impl GidaspowBlend {
    /// The blend weight φ_gs(εf) and its derivative.
    #[inline]
    pub fn weight(eps_f: f64) -> (f64, f64) {
        let x = BLEND_SHARPNESS * (eps_f - GIDASPOW_SWITCH_VOIDAGE);
        (
            x.atan() / std::f64::consts::PI + 0.5,
            BLEND_SHARPNESS / (std::f64::consts::PI * (1.0 + x * x)),
        )
    }
    #[inline]
    fn parts(&self, eps: f64, u: f64) -> [f64; 3] {
        if !in_domain(eps, u) {
            return [f64::NAN; 3];
        }
        let (e, w) = (ergun(&self.fluid, eps, u), wen_yu(&self.fluid, eps, u));
        let (s, ds) = Self::weight(eps);
        [
            (1.0 - s) * e[0] + s * w[0],
            ds * (w[0] - e[0]) + (1.0 - s) * e[1] + s * w[1],
            (1.0 - s) * e[2] + s * w[2],
        ]
    }
}

fluid_law!(Gidaspow, GidaspowBlend);
parts_law2!(Gidaspow, GidaspowBlend);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::law::Law2;
    use crate::testutil::{assert_central_difference, assert_rel};

    fn air() -> (Gidaspow, GidaspowBlend) {
        (
            Gidaspow::new(1.8e-5, 1.2, 1e-3).unwrap(),
            GidaspowBlend::new(1.8e-5, 1.2, 1e-3).unwrap(),
        )
    }

    #[test]
    fn derivatives_match_central_differences_on_each_branch() {
        let (g, b) = air();
        for &(eps, u) in &[
            (0.4, 1.0),
            (0.7, 0.1),
            (0.85, 1.0),
            (0.95, 5.0),
            (0.99, 0.01),
        ] {
            for law in [&g as &dyn Law2, &b] {
                assert_central_difference(|t| law.eval(t, u), law.deriv(eps, u), eps, 1e-6);
                assert_central_difference(|t| law.eval(eps, t), law.deriv_y(eps, u), u, 1e-6);
            }
        }
    }

    #[test]
    fn blend_is_continuous_and_tends_to_the_branches() {
        let (g, b) = air();
        let (lo, hi) = (b.eval(0.8 - 1e-12, 1.0), b.eval(0.8 + 1e-12, 1.0));
        assert_rel(lo, hi, 1e-9);
        // At the switch the blend is the mean of the two branches.
        assert_rel(
            b.eval(0.8, 1.0),
            0.5 * (555.0 + g.eval(0.8 + 1e-15, 1.0)),
            1e-9,
        );
        // Far from it, the blend is the active branch to within the arctangent tail ~1/(π x).
        assert_rel(b.eval(0.4, 1.0), g.eval(0.4, 1.0), 1e-2);
        assert_rel(b.eval(0.99, 1.0), g.eval(0.99, 1.0), 0.1);
    }

    #[test]
    fn no_slip_and_bad_inputs() {
        let (g, b) = air();
        assert!(g.eval(0.9, 0.0).is_finite() && g.eval(0.9, 0.0) > 0.0);
        assert_eq!(g.eval(1.0, 1.0), 0.0);
        for (e, u) in [
            (0.0, 1.0),
            (1.1, 1.0),
            (0.5, -1.0),
            (f64::NAN, 1.0),
            (0.5, f64::INFINITY),
        ] {
            assert!(g.eval(e, u).is_nan() && b.eval(e, u).is_nan() && g.deriv(e, u).is_nan());
        }
        assert_eq!(
            Gidaspow::new(1.8e-5, -1.2, 1e-3).unwrap_err().to_string(),
            "rho_f must be greater than 0 (got rho_f = -1.2)"
        );
    }
}
