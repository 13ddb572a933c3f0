//! Dimensionless numbers of granular and suspension flow (DESIGN conventions): the inertial
//! number I, the viscous number Iv, the Stokes number St, the dimensionless granular
//! temperature Θ, and cohesion (Bond) numbers. Plain functions of SI inputs; NaN when an
//! input is outside its physical range (negative pressure, diameter, ...).

/// I = γ̇ d / sqrt(P/ρs) (sheet notation; GDR MiDi 2004). NaN unless γ̇ ≥ 0, d > 0, P ≥ 0,
/// ρs > 0 (P = 0 gives +∞ for γ̇ > 0).
#[inline]
pub fn inertial_number(gamma_dot: f64, d: f64, p: f64, rho_s: f64) -> f64 {
    if gamma_dot >= 0.0 && d > 0.0 && p >= 0.0 && rho_s > 0.0 {
        gamma_dot * d / (p / rho_s).sqrt()
    } else {
        f64::NAN
    }
}

/// Iv = ηf γ̇ / P (sheet notation; Boyer et al. 2011). NaN unless ηf > 0, γ̇ ≥ 0, P ≥ 0.
#[inline]
pub fn viscous_number(eta_f: f64, gamma_dot: f64, p: f64) -> f64 {
    if eta_f > 0.0 && gamma_dot >= 0.0 && p >= 0.0 {
        eta_f * gamma_dot / p
    } else {
        f64::NAN
    }
}

/// St = ρs d² γ̇ / ηf = I²/Iv (sheet notation). NaN unless ρs > 0, d > 0, γ̇ ≥ 0, ηf > 0.
#[inline]
pub fn stokes_number(rho_s: f64, d: f64, gamma_dot: f64, eta_f: f64) -> f64 {
    if rho_s > 0.0 && d > 0.0 && gamma_dot >= 0.0 && eta_f > 0.0 {
        rho_s * d * d * gamma_dot / eta_f
    } else {
        f64::NAN
    }
}

/// Θ = ρs T / P with T the granular temperature in m²/s² (DESIGN; seed 001 eq. 40).
/// NaN unless ρs > 0, T ≥ 0, P ≥ 0.
#[inline]
pub fn granular_temperature_number(rho_s: f64, t: f64, p: f64) -> f64 {
    if rho_s > 0.0 && t >= 0.0 && p >= 0.0 {
        rho_s * t / p
    } else {
        f64::NAN
    }
}

/// Pressure-based cohesion (Bond) number Bo = F_c/(P d²) of dense 3D flows (sheet §11).
/// NaN unless F_c ≥ 0, P ≥ 0, d > 0.
#[inline]
pub fn cohesion_number(f_c: f64, p: f64, d: f64) -> f64 {
    if f_c >= 0.0 && p >= 0.0 && d > 0.0 {
        f_c / (p * d * d)
    } else {
        f64::NAN
    }
}

/// Granular Bond number Bo_g = F_c/(m g), the cohesive force over the grain's weight, for a
/// sphere m = ρs π d³/6 (sheet §11). NaN unless F_c ≥ 0, ρs > 0, d > 0, g > 0.
#[inline]
pub fn granular_bond_number(f_c: f64, rho_s: f64, d: f64, g: f64) -> f64 {
    if f_c >= 0.0 && rho_s > 0.0 && d > 0.0 && g > 0.0 {
        f_c / (rho_s * std::f64::consts::PI * d * d * d / 6.0 * g)
    } else {
        f64::NAN
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testutil::assert_rel;

    #[test]
    fn stokes_number_is_i_squared_over_iv() {
        let (g, d, p, rho, eta) = (10.0, 0.5e-3, 1000.0, 2450.0, 1e-3);
        let i = inertial_number(g, d, p, rho);
        let iv = viscous_number(eta, g, p);
        assert_rel(stokes_number(rho, d, g, eta), i * i / iv, 1e-14);
    }

    #[test]
    fn bond_numbers_and_theta() {
        // F_c = m g gives Bo_g = 1; F_c = P d² gives Bo = 1.
        let m_g = 2500.0 * std::f64::consts::PI * 1e-9 / 6.0 * 9.81;
        assert_rel(granular_bond_number(m_g, 2500.0, 1e-3, 9.81), 1.0, 1e-14);
        assert_rel(cohesion_number(1000.0 * 1e-6, 1000.0, 1e-3), 1.0, 1e-14);
        assert_rel(
            granular_temperature_number(2500.0, 0.25, 1000.0),
            0.625,
            1e-15,
        );
    }

    #[test]
    fn bad_inputs_give_nan() {
        assert!(inertial_number(-1.0, 1e-3, 1e3, 2500.0).is_nan());
        assert!(inertial_number(1.0, 1e-3, -1.0, 2500.0).is_nan());
        assert!(viscous_number(f64::NAN, 1.0, 1.0).is_nan());
        assert!(stokes_number(2500.0, 0.0, 1.0, 1e-3).is_nan());
        assert!(cohesion_number(1.0, 1.0, -1.0).is_nan());
        assert!(granular_temperature_number(2500.0, -1.0, 1.0).is_nan());
        assert_eq!(inertial_number(1.0, 1e-3, 0.0, 2500.0), f64::INFINITY);
    }
}

/// I(γ̇, P) for a given grain, as a registry law (`inertial-number`): d > 0 (m), ρs > 0.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InertialNumber {
    d: f64,
    rho_s: f64,
}

impl InertialNumber {
    /// Checked constructor: d > 0, ρs > 0.
    pub fn new(d: f64, rho_s: f64) -> Result<Self, crate::error::LawError> {
        Ok(InertialNumber {
            d: crate::check::positive("d", d)?,
            rho_s: crate::check::positive("rho_s", rho_s)?,
        })
    }
    /// [d, ρs].
    pub fn params(&self) -> [f64; 2] {
        [self.d, self.rho_s]
    }
    /// I = γ̇ d/sqrt(P/ρs).
    #[inline]
    pub fn eval(&self, gamma_dot: f64, p: f64) -> f64 {
        inertial_number(gamma_dot, self.d, p, self.rho_s)
    }
    /// ∂I/∂γ̇ = I/γ̇ = d sqrt(ρs/P).
    #[inline]
    pub fn deriv(&self, gamma_dot: f64, p: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&gamma_dot) {
            inertial_number(1.0, self.d, p, self.rho_s)
        } else {
            f64::NAN
        }
    }
    /// ∂I/∂P = −I/(2P).
    #[inline]
    pub fn deriv_y(&self, gamma_dot: f64, p: f64) -> f64 {
        -0.5 * self.eval(gamma_dot, p) / p
    }
}

/// Iv(γ̇, P) for a given fluid, as a registry law (`viscous-number`): ηf > 0 (Pa s).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViscousNumber {
    eta_f: f64,
}

impl ViscousNumber {
    /// Checked constructor: ηf > 0.
    pub fn new(eta_f: f64) -> Result<Self, crate::error::LawError> {
        Ok(ViscousNumber {
            eta_f: crate::check::positive("eta_f", eta_f)?,
        })
    }
    /// ηf.
    pub fn eta_f(&self) -> f64 {
        self.eta_f
    }
    /// Iv = ηf γ̇/P.
    #[inline]
    pub fn eval(&self, gamma_dot: f64, p: f64) -> f64 {
        viscous_number(self.eta_f, gamma_dot, p)
    }
    /// ∂Iv/∂γ̇ = ηf/P.
    #[inline]
    pub fn deriv(&self, gamma_dot: f64, p: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&gamma_dot) {
            viscous_number(self.eta_f, 1.0, p)
        } else {
            f64::NAN
        }
    }
    /// ∂Iv/∂P = −Iv/P.
    #[inline]
    pub fn deriv_y(&self, gamma_dot: f64, p: f64) -> f64 {
        -self.eval(gamma_dot, p) / p
    }
}

/// Θ(T, P) = ρs T/P as a registry law (`theta`): ρs > 0 (kg/m³), T in m²/s².
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThetaNumber {
    rho_s: f64,
}

impl ThetaNumber {
    /// Checked constructor: ρs > 0.
    pub fn new(rho_s: f64) -> Result<Self, crate::error::LawError> {
        Ok(ThetaNumber {
            rho_s: crate::check::positive("rho_s", rho_s)?,
        })
    }
    /// ρs.
    pub fn rho_s(&self) -> f64 {
        self.rho_s
    }
    /// Θ = ρs T/P.
    #[inline]
    pub fn eval(&self, t: f64, p: f64) -> f64 {
        granular_temperature_number(self.rho_s, t, p)
    }
    /// ∂Θ/∂T = ρs/P.
    #[inline]
    pub fn deriv(&self, t: f64, p: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&t) {
            granular_temperature_number(self.rho_s, 1.0, p)
        } else {
            f64::NAN
        }
    }
    /// ∂Θ/∂P = −Θ/P.
    #[inline]
    pub fn deriv_y(&self, t: f64, p: f64) -> f64 {
        -self.eval(t, p) / p
    }
}

/// St(γ̇) = ρs d² γ̇/ηf as a registry law (`stokes-number`): ρs, d, ηf > 0.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StokesNumber {
    rho_s: f64,
    d: f64,
    eta_f: f64,
}

impl StokesNumber {
    /// Checked constructor: ρs, d, ηf > 0.
    pub fn new(rho_s: f64, d: f64, eta_f: f64) -> Result<Self, crate::error::LawError> {
        use crate::check::positive;
        Ok(StokesNumber {
            rho_s: positive("rho_s", rho_s)?,
            d: positive("d", d)?,
            eta_f: positive("eta_f", eta_f)?,
        })
    }
    /// [ρs, d, ηf].
    pub fn params(&self) -> [f64; 3] {
        [self.rho_s, self.d, self.eta_f]
    }
    /// St = ρs d² γ̇/ηf.
    #[inline]
    pub fn eval(&self, gamma_dot: f64) -> f64 {
        stokes_number(self.rho_s, self.d, gamma_dot, self.eta_f)
    }
    /// dSt/dγ̇ = ρs d²/ηf.
    #[inline]
    pub fn deriv(&self, gamma_dot: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&gamma_dot) {
            stokes_number(self.rho_s, self.d, 1.0, self.eta_f)
        } else {
            f64::NAN
        }
    }
}

/// Bo(F_c, P) = F_c/(P d²) as a registry law (`cohesion-number`): d > 0 (m).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CohesionNumber {
    d: f64,
}

impl CohesionNumber {
    /// Checked constructor: d > 0.
    pub fn new(d: f64) -> Result<Self, crate::error::LawError> {
        Ok(CohesionNumber {
            d: crate::check::positive("d", d)?,
        })
    }
    /// d.
    pub fn d(&self) -> f64 {
        self.d
    }
    /// Bo = F_c/(P d²).
    #[inline]
    pub fn eval(&self, f_c: f64, p: f64) -> f64 {
        cohesion_number(f_c, p, self.d)
    }
    /// ∂Bo/∂F_c = 1/(P d²).
    #[inline]
    pub fn deriv(&self, f_c: f64, p: f64) -> f64 {
        if (0.0..f64::INFINITY).contains(&f_c) {
            cohesion_number(1.0, p, self.d)
        } else {
            f64::NAN
        }
    }
    /// ∂Bo/∂P = −Bo/P.
    #[inline]
    pub fn deriv_y(&self, f_c: f64, p: f64) -> f64 {
        -self.eval(f_c, p) / p
    }
}

crate::law::law1!(StokesNumber);
crate::law::law2!(InertialNumber, ViscousNumber, ThetaNumber, CohesionNumber);
