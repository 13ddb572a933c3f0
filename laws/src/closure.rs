//! The stress closure a continuum solver needs from a μ(I) law: the effective viscosity
//! η = μ(I) P/|γ̇| (Jop et al. 2006), the shear stress τ = η|γ̇|, and their derivatives in γ̇
//! and P, with the regularisation floors named and reported instead of hidden (sedFoam's
//! `Dsmall` and `PaMin`, OpenFOAM-muI's `pMin`/`nuMax`, Basilisk's `etamax`).

use crate::check;
use crate::error::LawError;
use crate::law::Law1;

/// Default pressure floor (Pa): P is replaced by max(P, floor) when building I and η. It
/// only keeps I finite in stress-free cells; hosts with noisy free surfaces raise it (sedFoam
/// hard-codes 0.5 Pa).
pub const DEFAULT_PRESSURE_FLOOR: f64 = 1e-6;
/// Default shear-rate floor (s⁻¹): |γ̇| is regularised as sqrt(γ̇² + floor²), sedFoam's
/// `Dsmall` default, so that η stays finite (≤ μ P/floor) in unsheared regions.
pub const DEFAULT_SHEAR_RATE_FLOOR: f64 = 1e-6;
/// Default viscosity cap (Pa s): none. The shear-rate floor already bounds η; hosts with
/// explicit viscous steps set a cap (Basilisk examples use 1e4).
pub const DEFAULT_VISCOSITY_CAP: f64 = f64::INFINITY;

/// Set in `Closure::flags` when P was below the pressure floor.
pub const FLAG_PRESSURE_FLOORED: u32 = 1;
/// Set when |γ̇| was below the shear-rate floor (the regularisation dominates).
pub const FLAG_SHEAR_RATE_FLOORED: u32 = 2;
/// Set when η hit the viscosity cap (then both η derivatives are 0).
pub const FLAG_VISCOSITY_CAPPED: u32 = 4;

/// The regularisation of the closure: all three guards, with their defaults above.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Regularisation {
    /// Pressure floor (Pa), ≥ 0.
    pub pressure_floor: f64,
    /// Shear-rate floor (s⁻¹), ≥ 0; |γ̇| → sqrt(γ̇² + floor²).
    pub shear_rate_floor: f64,
    /// Viscosity cap (Pa s), > 0 (∞ for none).
    pub viscosity_cap: f64,
}

impl Default for Regularisation {
    fn default() -> Self {
        Regularisation {
            pressure_floor: DEFAULT_PRESSURE_FLOOR,
            shear_rate_floor: DEFAULT_SHEAR_RATE_FLOOR,
            viscosity_cap: DEFAULT_VISCOSITY_CAP,
        }
    }
}

impl Regularisation {
    /// Checked constructor: floors finite and ≥ 0, cap > 0 (may be +∞).
    pub fn new(
        pressure_floor: f64,
        shear_rate_floor: f64,
        viscosity_cap: f64,
    ) -> Result<Self, LawError> {
        let pressure_floor = check::non_negative("pressure_floor", pressure_floor)?;
        let shear_rate_floor = check::non_negative("shear_rate_floor", shear_rate_floor)?;
        if viscosity_cap.is_nan() {
            return Err(LawError::NotFinite {
                param: "viscosity_cap",
                value: viscosity_cap,
            });
        }
        let viscosity_cap = check::at_least("viscosity_cap", viscosity_cap, 0.0, true)?;
        Ok(Regularisation {
            pressure_floor,
            shear_rate_floor,
            viscosity_cap,
        })
    }
}

/// Everything the closure returns at one point.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closure {
    /// Effective viscosity η (Pa s).
    pub eta: f64,
    /// Shear stress τ = η |γ̇| (Pa).
    pub tau: f64,
    /// Friction μ(I) used.
    pub mu: f64,
    /// Inertial number I built from the regularised γ̇ and P.
    pub i: f64,
    /// ∂η/∂|γ̇|.
    pub d_eta_d_shear_rate: f64,
    /// ∂η/∂P.
    pub d_eta_d_pressure: f64,
    /// ∂τ/∂|γ̇|.
    pub d_tau_d_shear_rate: f64,
    /// ∂τ/∂P.
    pub d_tau_d_pressure: f64,
    /// `FLAG_*` bits: which guards acted.
    pub flags: u32,
}

const NAN_CLOSURE: Closure = Closure {
    eta: f64::NAN,
    tau: f64::NAN,
    mu: f64::NAN,
    i: f64::NAN,
    d_eta_d_shear_rate: f64::NAN,
    d_eta_d_pressure: f64::NAN,
    d_tau_d_shear_rate: f64::NAN,
    d_tau_d_pressure: f64::NAN,
    flags: 0,
};

/// η = μ(I) P/|γ̇| with I = |γ̇| d/sqrt(P/ρs) (Jop et al. 2006; sheet §1), regularised:
/// P → max(P, pressure_floor), |γ̇| → sqrt(γ̇² + shear_rate_floor²), η → min(η, cap).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViscosityClosure<L> {
    law: L,
    d: f64,
    rho_s: f64,
    reg: Regularisation,
}

impl<L: Law1> ViscosityClosure<L> {
    /// Checked constructor: grain diameter d > 0 (m), grain density ρs > 0 (kg/m³).
    pub fn new(law: L, d: f64, rho_s: f64, reg: Regularisation) -> Result<Self, LawError> {
        Ok(ViscosityClosure {
            law,
            d: check::positive("d", d)?,
            rho_s: check::positive("rho_s", rho_s)?,
            reg,
        })
    }
    /// The μ(I) law.
    pub fn law(&self) -> &L {
        &self.law
    }
    /// The regularisation.
    pub fn regularisation(&self) -> &Regularisation {
        &self.reg
    }

    /// η only (the fast path): μ(I) P_r/γ̇_r, capped. NaN for NaN or negative |γ̇|, NaN P.
    #[inline]
    pub fn viscosity(&self, shear_rate: f64, p: f64) -> f64 {
        if !(shear_rate >= 0.0) || p.is_nan() {
            return f64::NAN;
        }
        let pr = p.max(self.reg.pressure_floor);
        let gr = shear_rate.hypot(self.reg.shear_rate_floor);
        let i = gr * self.d / (pr / self.rho_s).sqrt();
        (self.law.eval(i) * pr / gr).min(self.reg.viscosity_cap)
    }

    /// The full closure at (|γ̇|, P): η, τ, μ, I, derivatives, and which guards acted.
    #[inline]
    pub fn eval(&self, shear_rate: f64, p: f64) -> Closure {
        if !(0.0..f64::INFINITY).contains(&shear_rate) || !(p < f64::INFINITY) {
            return NAN_CLOSURE;
        }
        let mut flags = 0;
        let floored = !(p >= self.reg.pressure_floor);
        let pr = if floored {
            flags |= FLAG_PRESSURE_FLOORED;
            self.reg.pressure_floor
        } else {
            p
        };
        if shear_rate < self.reg.shear_rate_floor {
            flags |= FLAG_SHEAR_RATE_FLOORED;
        }
        let gr = shear_rate.hypot(self.reg.shear_rate_floor);
        let i = gr * self.d / (pr / self.rho_s).sqrt();
        let (mu, dmu) = (self.law.eval(i), self.law.deriv(i));
        let mut eta = mu * pr / gr;
        // ∂η/∂γ̇_r = P(μ' I − μ)/γ̇_r² (I ∝ γ̇_r), and ∂γ̇_r/∂γ̇ = γ̇/γ̇_r.
        let mut d_eta_g = pr * (dmu * i - mu) / (gr * gr) * (shear_rate / gr);
        // ∂η/∂P = (μ − μ' I/2)/γ̇_r (I ∝ P^−½), zero where the floor holds P.
        let mut d_eta_p = if floored {
            0.0
        } else {
            (mu - 0.5 * dmu * i) / gr
        };
        if eta > self.reg.viscosity_cap {
            flags |= FLAG_VISCOSITY_CAPPED;
            eta = self.reg.viscosity_cap;
            d_eta_g = 0.0;
            d_eta_p = 0.0;
        }
        Closure {
            eta,
            tau: eta * shear_rate,
            mu,
            i,
            d_eta_d_shear_rate: d_eta_g,
            d_eta_d_pressure: d_eta_p,
            d_tau_d_shear_rate: eta + shear_rate * d_eta_g,
            d_tau_d_pressure: shear_rate * d_eta_p,
            flags,
        }
    }

    /// The full stress σij = −P δij + η γ̇ij from the velocity gradient `grad_u[i][j]` = ∂u_j/∂x_i,
    /// with γ̇ij = ∂iuj + ∂jui and |γ̇| = sqrt(½ γ̇ij γ̇ij) (Jop et al. 2006 tensor form; sheet
    /// notation). Incompressible form: the trace of γ̇ is not removed. Also returns the
    /// closure at (|γ̇|, P) with its flags.
    #[inline]
    pub fn stress(&self, grad_u: &[[f64; 3]; 3], p: f64) -> ([[f64; 3]; 3], Closure) {
        let mut rate = [[0.0; 3]; 3];
        let mut sum_sq = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                rate[i][j] = grad_u[i][j] + grad_u[j][i];
                sum_sq += rate[i][j] * rate[i][j];
            }
        }
        let c = self.eval((0.5 * sum_sq).sqrt(), p);
        let mut sigma = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                sigma[i][j] = c.eta * rate[i][j] - if i == j { p } else { 0.0 };
            }
        }
        (sigma, c)
    }

    /// `out[k] = viscosity(shear_rate[k], p[k])` up to the shortest length.
    pub fn viscosity_slice(&self, shear_rate: &[f64], p: &[f64], out: &mut [f64]) {
        for ((o, &g), &pk) in out.iter_mut().zip(shear_rate).zip(p) {
            *o = self.viscosity(g, pk);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mu_i::Jop;
    use crate::testutil::{assert_central_difference, assert_rel};

    fn glass(reg: Regularisation) -> ViscosityClosure<Jop> {
        let jop = Jop::new(
            20.9f64.to_radians().tan(),
            32.76f64.to_radians().tan(),
            0.279,
        )
        .unwrap();
        ViscosityClosure::new(jop, 0.5e-3, 2450.0, reg).unwrap()
    }

    #[test]
    fn sheet_dimensional_check() {
        // sheet §1: P = 1000 Pa, d = 0.5 mm, ρs = 2450, γ̇ = 10 s⁻¹ → η = 38.9000941801 Pa s.
        let none = Regularisation::new(0.0, 0.0, f64::INFINITY).unwrap();
        let c = glass(none).eval(10.0, 1000.0);
        assert!((c.i - 7.8262379212e-3).abs() < 5e-14);
        assert!((c.eta - 38.9000941801).abs() < 5e-11);
        assert_rel(c.tau, c.mu * 1000.0, 1e-15);
        assert_eq!(c.flags, 0);
        // The default floors change it by less than 1e-14 relative there.
        assert_rel(
            glass(Regularisation::default()).viscosity(10.0, 1000.0),
            c.eta,
            1e-14,
        );
    }

    #[test]
    fn stress_tensor_of_simple_shear_is_mu_p() {
        // u_x = γ̇ y: ∂u_x/∂y = grad_u[1][0] = γ̇, so |γ̇| = γ̇ and σxy = μ(I) P.
        let cl = glass(Regularisation::default());
        let mut grad = [[0.0; 3]; 3];
        grad[1][0] = 10.0;
        let (sigma, c) = cl.stress(&grad, 1000.0);
        assert_rel(c.i, cl.eval(10.0, 1000.0).i, 1e-15);
        assert_rel(sigma[0][1], c.mu * 1000.0, 1e-14);
        assert_eq!(sigma[0][1], sigma[1][0]);
        assert_eq!(
            (sigma[0][0], sigma[1][1], sigma[2][2]),
            (-1000.0, -1000.0, -1000.0)
        );
        assert_eq!(sigma[0][2], 0.0);
        // Pure shear at 45°: the same |γ̇| from ∂u_x/∂x = −∂u_y/∂y = γ̇/2 gives the same η.
        let mut pure = [[0.0; 3]; 3];
        pure[0][0] = 5.0;
        pure[1][1] = -5.0;
        assert_rel(cl.stress(&pure, 1000.0).1.eta, c.eta, 1e-14);
    }

    #[test]
    fn derivatives_match_central_differences() {
        let cl = glass(Regularisation::default());
        for &(g, p) in &[(10.0, 1000.0), (0.1, 50.0), (300.0, 10.0)] {
            let c = cl.eval(g, p);
            assert_central_difference(|x| cl.eval(x, p).eta, c.d_eta_d_shear_rate, g, 1e-7);
            assert_central_difference(|x| cl.eval(g, x).eta, c.d_eta_d_pressure, p, 1e-7);
            assert_central_difference(|x| cl.eval(x, p).tau, c.d_tau_d_shear_rate, g, 1e-7);
            assert_central_difference(|x| cl.eval(g, x).tau, c.d_tau_d_pressure, p, 1e-7);
            assert_rel(cl.viscosity(g, p), c.eta, 1e-15);
        }
    }

    #[test]
    fn guards_act_and_are_reported() {
        let reg = Regularisation::new(1.0, 1e-3, 1e3).unwrap();
        let cl = glass(reg);
        // At rest: η is bounded by μ P/floor and capped; τ → 0.
        let c = cl.eval(0.0, 1000.0);
        assert_eq!(c.flags, FLAG_SHEAR_RATE_FLOORED | FLAG_VISCOSITY_CAPPED);
        assert_eq!((c.eta, c.tau, c.d_eta_d_pressure), (1e3, 0.0, 0.0));
        // Tension is floored at 1 Pa and its pressure derivative is zero.
        let c = cl.eval(10.0, -5.0);
        assert_eq!(c.flags, FLAG_PRESSURE_FLOORED);
        assert_rel(c.eta, cl.eval(10.0, 1.0).eta, 1e-15);
        assert_eq!(c.d_eta_d_pressure, 0.0);
        // The plain Jop law in the no-floor limit: η → ∞ as γ̇ → 0.
        let bare = glass(Regularisation::new(0.0, 0.0, f64::INFINITY).unwrap());
        assert_eq!(bare.viscosity(0.0, 1000.0), f64::INFINITY);
    }

    #[test]
    fn bad_inputs_and_parameters() {
        let cl = glass(Regularisation::default());
        assert!(
            cl.eval(-1.0, 10.0).eta.is_nan()
                && cl.eval(f64::NAN, 10.0).eta.is_nan()
                && cl.eval(1.0, f64::NAN).eta.is_nan()
        );
        assert!(cl.viscosity(-1.0, 10.0).is_nan());
        assert_eq!(
            Regularisation::new(-1.0, 0.0, 1.0).unwrap_err().to_string(),
            "pressure_floor must be at least 0 (got pressure_floor = -1)"
        );
        assert!(
            Regularisation::new(0.0, 0.0, 0.0).is_err()
                && Regularisation::new(0.0, 0.0, f64::NAN).is_err()
        );
        let jop = Jop::new(0.38, 0.64, 0.28).unwrap();
        assert!(ViscosityClosure::new(jop, 0.0, 2450.0, Regularisation::default()).is_err());
    }
}
