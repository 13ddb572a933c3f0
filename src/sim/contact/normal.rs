//! Normal contact units. Each gives the normal force at an overlap and approach velocity,
//! and the tangential stiffness and damping the tangential unit uses at that overlap.
//! Neither clamps the force at zero near the end of a contact: the exact restitution
//! relations below assume the full dashpot force until the overlap closes (as LAMMPS `hooke`).

use super::pair::EffectiveMass;

/// What a normal unit returns for one contact.
#[derive(Clone, Copy, Debug)]
pub struct NormalResponse {
    /// Normal force on i along n (repulsive positive), N.
    pub force: f64,
    /// Normal stiffness dFn_el/dδ, N/m.
    pub stiffness: f64,
    /// Tangential stiffness kt, N/m, and tangential damping γt, kg/s.
    pub kt: f64,
    pub gamma_t: f64,
    /// 1/kt, 1/m·N (for the truncation of the tangential spring on slip; a constant of the
    /// linear unit, so the kernel divides once per run rather than once per slip).
    pub inv_kt: f64,
    /// Elastic energy of the normal spring, J.
    pub energy: f64,
}

pub trait NormalLaw: Copy + Send + Sync {
    /// `vn` = (v_i − v_j)·n, negative while approaching.
    fn respond(&self, overlap: f64, vn: f64, m_eff: EffectiveMass, r_eff: f64) -> NormalResponse;
}

/// Damping ratio ζ from the restitution of a linear spring–dashpot:
/// e = exp(−πζ/√(1−ζ²)) ⇒ ζ = −ln e/√(π² + ln² e).
pub fn damping_ratio(restitution: f64) -> f64 {
    let l = restitution.ln();
    -l / (std::f64::consts::PI.powi(2) + l * l).sqrt()
}

/// Linear spring–dashpot: Fn = kn δ − γn vn with γn = 2ζ√(m* kn) (ζ from the restitution
/// exactly), kt = ratio·kn, γt = damping_ratio·γn (LAMMPS GRANULAR `hooke` + `linear_history`).
#[derive(Clone, Copy, Debug)]
pub struct LinearSpringDashpot {
    pub kn: f64,
    pub kt: f64,
    /// 1/kt (see `NormalResponse::inv_kt`).
    pub inv_kt: f64,
    /// 2ζ√kn, so that γn = gamma_coef·√m*.
    pub gamma_coef: f64,
    pub tangential_damping_ratio: f64,
}

impl LinearSpringDashpot {
    pub fn new(
        kn: f64,
        tangential_ratio: f64,
        tangential_damping_ratio: f64,
        restitution: f64,
    ) -> Self {
        let kt = tangential_ratio * kn;
        LinearSpringDashpot {
            kn,
            kt,
            inv_kt: 1.0 / kt,
            gamma_coef: 2.0 * damping_ratio(restitution) * kn.sqrt(),
            tangential_damping_ratio,
        }
    }
    /// Binary collision time of a pair of effective mass m*: t_c = π/√(kn/m* − (γn/2m*)²).
    pub fn collision_time(&self, m_eff: f64) -> f64 {
        let g = self.gamma_coef * m_eff.sqrt();
        std::f64::consts::PI / (self.kn / m_eff - (g / (2.0 * m_eff)).powi(2)).sqrt()
    }
}

impl NormalLaw for LinearSpringDashpot {
    #[inline(always)]
    fn respond(&self, overlap: f64, vn: f64, m_eff: EffectiveMass, _r_eff: f64) -> NormalResponse {
        let gamma_n = self.gamma_coef * m_eff.sqrt_m;
        NormalResponse {
            force: self.kn * overlap - gamma_n * vn,
            stiffness: self.kn,
            kt: self.kt,
            gamma_t: self.tangential_damping_ratio * gamma_n,
            inv_kt: self.inv_kt,
            energy: 0.5 * self.kn * overlap * overlap,
        }
    }
}

/// Hertz–Mindlin with Tsuji damping (Tsuji et al. 1992; LIGGGHTS `hertz` + `tangential_history`):
/// Sn = 2E*√(R*δ), Fn = (2/3)Sn δ − γn vn, γn = −2√(5/6) β √(Sn m*), β = ln e/√(ln² e + π²);
/// St = 8G*√(R*δ) = kt, γt = −2√(5/6) β √(St m*). Identical materials: E* = E/(2(1−ν²)),
/// G* = G/(2(2−ν)) with G = E/(2(1+ν)).
#[derive(Clone, Copy, Debug)]
pub struct HertzMindlin {
    pub e_star: f64,
    pub g_star: f64,
    /// −2√(5/6)·β ≥ 0.
    pub damp_coef: f64,
    /// √(St/Sn) = √(4G*/E*): γt = γn·√(St/Sn), one square root per contact fewer.
    pub tangential_damping_factor: f64,
}

impl HertzMindlin {
    pub fn new(youngs_modulus: f64, poisson_ratio: f64, restitution: f64) -> Self {
        let nu = poisson_ratio;
        let g = youngs_modulus / (2.0 * (1.0 + nu));
        let e_star = youngs_modulus / (2.0 * (1.0 - nu * nu));
        let g_star = g / (2.0 * (2.0 - nu));
        HertzMindlin::from_effective(e_star, g_star, restitution)
    }
    /// From the effective moduli E*, G* of a pair (unlike materials: `contact::mixture`).
    pub fn from_effective(e_star: f64, g_star: f64, restitution: f64) -> Self {
        let l = restitution.ln();
        let beta = l / (l * l + std::f64::consts::PI.powi(2)).sqrt();
        HertzMindlin {
            e_star,
            g_star,
            damp_coef: -2.0 * (5.0f64 / 6.0).sqrt() * beta,
            tangential_damping_factor: (4.0 * g_star / e_star).sqrt(),
        }
    }
    /// Elastic Hertz collision time at impact velocity v (Johnson 1985, §11.4):
    /// t = 2.868 (m*²/(R* E*² v))^{1/5}.
    pub fn collision_time(&self, m_eff: f64, r_eff: f64, v: f64) -> f64 {
        2.868 * (m_eff * m_eff / (r_eff * self.e_star * self.e_star * v)).powf(0.2)
    }
}

impl NormalLaw for HertzMindlin {
    #[inline(always)]
    fn respond(&self, overlap: f64, vn: f64, m_eff: EffectiveMass, r_eff: f64) -> NormalResponse {
        let root = (r_eff * overlap).sqrt();
        let sn = 2.0 * self.e_star * root;
        let st = 8.0 * self.g_star * root;
        let gamma_n = self.damp_coef * (sn * m_eff.m).sqrt();
        // γt = −2√(5/6) β √(St m*) = γn √(St/Sn), St/Sn = 4G*/E* at every overlap.
        let gamma_t = gamma_n * self.tangential_damping_factor;
        // Elastic energy ∫ Fn dδ = (8/15) E* √R* δ^{5/2} = (4/15) Sn δ².
        NormalResponse {
            force: (2.0 / 3.0) * sn * overlap - gamma_n * vn,
            stiffness: sn,
            kt: st,
            gamma_t,
            inv_kt: 1.0 / st,
            energy: (4.0 / 15.0) * sn * overlap * overlap,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn damping_ratio_inverts_the_restitution_relation() {
        for e in [0.1, 0.5, 0.9, 1.0] {
            let z: f64 = damping_ratio(e);
            let back = (-std::f64::consts::PI * z / (1.0 - z * z).sqrt()).exp();
            assert!((back - e).abs() < 1e-14, "e {e} back {back}");
        }
    }
    #[test]
    fn hertz_tangential_damping_is_tsuji_from_the_tangential_stiffness() {
        // γt = −2√(5/6) β √(St m*) with St = 8 G* √(R* δ) (Tsuji et al. 1992).
        let h = HertzMindlin::new(5e7, 0.24, 0.5);
        let (r, d, m): (f64, f64, f64) = (2.5e-4, 1e-6, 1.3e-6);
        let st = 8.0 * h.g_star * (r * d).sqrt();
        let expect = h.damp_coef * (st * m).sqrt();
        let got = h.respond(d, 0.0, EffectiveMass::new(m), r).gamma_t;
        assert!((got / expect - 1.0).abs() < 1e-14, "{got} vs {expect}");
    }
    #[test]
    fn hertz_force_is_four_thirds_e_star_sqrt_r_delta_three_halves() {
        let h = HertzMindlin::new(5e7, 0.24, 1.0);
        let (r, d) = (2.5e-4, 1e-6);
        let f = h.respond(d, 0.0, EffectiveMass::new(1.0), r).force;
        let expect = 4.0 / 3.0 * h.e_star * r.sqrt() * d.powf(1.5);
        assert!((f / expect - 1.0).abs() < 1e-12);
    }
}
