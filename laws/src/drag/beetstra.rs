//! The Beetstra, van der Hoef & Kuipers (2007) drag correlation from lattice-Boltzmann
//! simulations of monodisperse sphere arrays.

/// F(φ, Re) = 10φ/εf² + εf²(1 + 1.5√φ) + 0.413 Re/(24 εf²) · [1/εf + 3φεf + 8.4 Re^−0.343]
/// / [1 + 10^(3φ) Re^−(1+4φ)/2], εf = 1 − φ, Re = εf ρf d U/ηf (sheet §9; Beetstra et al.
/// 2007 AIChE J. 53, 489; OpenFOAM `Beetstra.C`, MFIX 'BVK'). Dimensionless: the drag is
/// 3π ηf d εf U F per particle, β = 18 ηf εf² φ F/d².
///
/// * No parameter. Domain 0 ≤ φ < 1, Re ≥ 0 (finite); NaN otherwise.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Beetstra;

impl Beetstra {
    /// Beetstra's law has no parameter.
    pub fn new() -> Self {
        Beetstra
    }

    /// β = 18 ηf εf² φ F(φ, Re)/d² (sheet §9, MFIX form), kg m⁻³ s⁻¹.
    #[inline]
    pub fn beta(&self, phi: f64, re: f64, eta_f: f64, d: f64) -> f64 {
        let eps = 1.0 - phi;
        18.0 * eta_f * eps * eps * phi * self.eval(phi, re) / (d * d)
    }

    /// (F, ∂F/∂φ, ∂F/∂Re).
    #[inline]
    fn parts(&self, phi: f64, re: f64) -> [f64; 3] {
        if !((0.0..1.0).contains(&phi) && (0.0..f64::INFINITY).contains(&re)) {
            return [f64::NAN; 3];
        }
        let eps = 1.0 - phi;
        let sq = phi.sqrt();
        let t1 = 10.0 * phi / (eps * eps);
        let dt1 = 10.0 / (eps * eps) + 20.0 * phi / (eps * eps * eps);
        let t2 = eps * eps * (1.0 + 1.5 * sq);
        let dt2 = -2.0 * eps * (1.0 + 1.5 * sq) + eps * eps * 0.75 / sq;
        if re == 0.0 {
            // No slip: the inertial term and its derivatives vanish.
            return [t1 + t2, dt1 + dt2, 0.0];
        }
        let c = 0.413 / 24.0;
        let rp = re.powf(-0.343);
        let n = 1.0 / eps + 3.0 * phi * eps + 8.4 * rp;
        let dn_phi = 1.0 / (eps * eps) + 3.0 * (eps - phi);
        let dn_re = -0.343 * 8.4 * rp / re;
        let e = 10f64.powf(3.0 * phi) * re.powf(-0.5 * (1.0 + 4.0 * phi)); // D − 1
        let dd = 1.0 + e;
        let dd_phi = e * (3.0 * std::f64::consts::LN_10 - 2.0 * re.ln());
        let dd_re = -e * 0.5 * (1.0 + 4.0 * phi) / re;
        let t3 = c * re / (eps * eps) * n / dd;
        let dt3_phi = c
            * re
            * (2.0 / (eps * eps * eps) * n / dd
                + (dn_phi * dd - n * dd_phi) / (eps * eps * dd * dd));
        let dt3_re = c / (eps * eps) * (n / dd + re * (dn_re * dd - n * dd_re) / (dd * dd));
        [t1 + t2 + t3, dt1 + dt2 + dt3_phi, dt3_re]
    }
}

super::fluid::parts_law2!(Beetstra);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::assert_central_difference;

    #[test]
    fn derivatives_match_central_differences() {
        let law = Beetstra::new();
        for &(phi, re) in &[
            (0.1, 0.1),
            (0.3, 1.0),
            (0.5, 10.0),
            (0.2, 100.0),
            (0.6, 500.0),
        ] {
            assert_central_difference(|t| law.eval(t, re), law.deriv(phi, re), phi, 1e-6);
            assert_central_difference(|t| law.eval(phi, t), law.deriv_y(phi, re), re, 1e-6);
        }
    }

    #[test]
    fn isolated_sphere_at_zero_re_is_stokes() {
        // φ → 0, Re → 0: F → 1, i.e. the Stokes drag 3π ηf d U.
        assert_eq!(Beetstra::new().eval(0.0, 0.0), 1.0);
        assert!(
            Beetstra::new().eval(1.0, 1.0).is_nan() && Beetstra::new().eval(0.3, -1.0).is_nan()
        );
    }
}
