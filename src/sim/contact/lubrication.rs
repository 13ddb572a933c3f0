//! Lubrication between near neighbours of a dense viscous suspension (seed 000, Marzougui,
//! Chareyre & Chauchat; formulas checked in `research/yade-lubrication-pfv.md` §1): the normal
//! squeeze-film force, the tangential force (Frankel–Acrivos by default, Jeffrey–Onishi as an
//! option), the rolling ("pump") and twisting torques, the roughness floor on the gap and the
//! cut-off beyond which a pair has no lubrication. Pure functions of one pair's geometry and
//! relative motion; the engine decides which pairs it calls them for.
//!
//! Conventions are the engine's (`contact::PairKinematics`): n is the unit normal from j to i,
//! velocities are "i minus j", forces are on i (j gets the opposite), so approach is vn < 0.

use crate::sim::base::vec3::{axpy, cross, dot, scale, V3};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Rolling-torque prefactor of seed 000 eq. 5 as Chèvremont's Yade law has it (sheet §1.4:
/// Yade's FlowEngine uses 3/20 instead; the sheet flags the value as one to validate).
pub const ROLLING_PREFACTOR_SEED: f64 = 1.5;
/// Second rolling-torque coefficient of seed 000 eq. 5 (sheet §1.4), multiplies (h/a) ln(a/h).
pub(crate) const ROLLING_LINEAR_COEF: f64 = 63.0 / 500.0;

/// ln(a/h) as ln(1 + (a − h)/h): a − h is exact near h = a, where the logarithm vanishes, so
/// it keeps its relative accuracy there (ln of the rounded ratio a/h loses it: 4e-10 at
/// h = a(1 − 3e-4)).
#[inline]
pub fn ln_ratio(a: f64, h: f64) -> f64 {
    ((a - h) / h).ln_1p()
}
/// Default gap cut-off in mean radii when a scene gives none (issue 6: "a fraction of the
/// mean radius").
pub const DEFAULT_CUTOFF: f64 = 0.5;
/// Default roughness ε: the gap is floored at ε·a (issue 6 scene example).
pub const DEFAULT_ROUGHNESS: f64 = 0.01;

/// Which tangential lubrication force a run uses (seed 000 eq. 4 and fig. 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum TangentialLubrication {
    /// ν_t = (πη/2)[−2a + (2a+h) ln((2a+h)/h)] (Frankel & Acrivos 1967; positive at every h).
    FrankelAcrivos,
    /// ν_t = π η a ln(a/h) (Jeffrey & Onishi 1984 leading order; negative for h > a).
    JeffreyOnishi,
    /// No tangential lubrication.
    Off,
}

/// Parameters of the lubrication units, validated once.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Lubrication {
    /// Fluid viscosity η, Pa·s.
    pub viscosity: f64,
    pub tangential: TangentialLubrication,
    /// Whether the rolling and twisting torques act.
    pub rolling: bool,
    pub twisting: bool,
    /// ε: the gap used in every resistance is max(h, ε·a).
    pub roughness: f64,
    /// Pairs with a surface gap h ≥ cutoff·a get no lubrication.
    pub cutoff: f64,
    /// Prefactor of the ln(a/h) term of the rolling torque (see `ROLLING_PREFACTOR_SEED`).
    pub rolling_prefactor: f64,
}

/// Force and torques of lubrication on one pair (engine conventions: on i; j gets −force).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LubricationResponse {
    /// Normal part of the force on i, N (repulsive while approaching).
    pub normal: V3,
    /// Tangential part of the force on i, N.
    pub shear: V3,
    /// Torques on i and j about their centres, N·m (seed 000 eqs. 8–9).
    pub torque_i: V3,
    pub torque_j: V3,
}

/// One pair as the lubrication units see it.
#[derive(Clone, Copy, Debug)]
pub struct LubricationPair {
    /// Unit normal from j to i.
    pub n: V3,
    /// Radii of i and j, m.
    pub r_i: f64,
    pub r_j: f64,
    /// Geometric surface gap |r_ij| − R_i − R_j, m (negative when overlapping).
    pub h: f64,
    /// Objective relative velocity of i's surface with respect to j's at the mid-gap point
    /// (sheet §1.6, including the Lees–Edwards image velocity), m/s.
    pub v_rel: V3,
    /// ω_i − ω_j, 1/s.
    pub w_rel: V3,
}

impl LubricationPair {
    /// Mean radius a = (R_i + R_j)/2 (sheet §1, both Yade versions).
    #[inline]
    pub fn mean_radius(&self) -> f64 {
        0.5 * (self.r_i + self.r_j)
    }
}

impl Lubrication {
    /// Validate the physical inputs; the message names the scene key at fault.
    pub fn new(
        viscosity: f64,
        tangential: TangentialLubrication,
        rolling: bool,
        twisting: bool,
        roughness: f64,
        cutoff: f64,
    ) -> Result<Lubrication, String> {
        if !(viscosity.is_finite() && viscosity > 0.0) {
            return Err(format!(
                "fluid.viscosity must be a positive number of Pa s, got {viscosity}"
            ));
        }
        if !(roughness.is_finite() && roughness > 0.0 && roughness < 1.0) {
            return Err(format!(
                "lubrication.roughness must be in (0, 1) (a fraction of the mean radius), got {roughness}"
            ));
        }
        if !(cutoff.is_finite() && cutoff > roughness) {
            return Err(format!(
                "lubrication.cutoff must be larger than lubrication.roughness ({roughness}) in mean radii, got {cutoff}"
            ));
        }
        Ok(Lubrication {
            viscosity,
            tangential,
            rolling,
            twisting,
            roughness,
            cutoff,
            rolling_prefactor: ROLLING_PREFACTOR_SEED,
        })
    }

    /// Whether a pair at surface gap h (mean radius a) is lubricated: h < cutoff·a.
    #[inline]
    pub fn in_range(&self, h: f64, a: f64) -> bool {
        h < self.cutoff * a
    }

    /// Gap used in the resistances: max(h, ε a) (issue 6 roughness; below it solid contact
    /// takes over and the resistances stay at their saturated values).
    #[inline]
    pub fn gap(&self, h: f64, a: f64) -> f64 {
        h.max(self.roughness * a)
    }

    /// Normal resistance ν_n = (3/2) π η a²/h, kg/s (seed 000 eq. 3, sheet §1.2).
    #[inline]
    pub fn normal_resistance(&self, a: f64, gap: f64) -> f64 {
        1.5 * PI * self.viscosity * a * a / gap
    }

    /// Tangential resistance ν_t, kg/s (seed 000 eq. 4 / fig. 3, sheet §1.3).
    #[inline]
    pub fn tangential_resistance(&self, a: f64, gap: f64) -> f64 {
        match self.tangential {
            TangentialLubrication::FrankelAcrivos => {
                let d = 2.0 * a + gap;
                0.5 * PI * self.viscosity * (-2.0 * a + d * (d / gap).ln())
            }
            TangentialLubrication::JeffreyOnishi => PI * self.viscosity * a * ln_ratio(a, gap),
            TangentialLubrication::Off => 0.0,
        }
    }

    /// Rolling resistance c_r = π η a³ [p ln(a/h) + (63/500)(h/a) ln(a/h)], N·m·s (seed 000
    /// eq. 5, sheet §1.4); zero for h ≥ a, where the logarithm would make it anti-dissipative.
    #[inline]
    pub fn rolling_resistance(&self, a: f64, gap: f64) -> f64 {
        if !self.rolling || gap >= a {
            return 0.0;
        }
        let l = ln_ratio(a, gap);
        PI * self.viscosity
            * a.powi(3)
            * (self.rolling_prefactor * l + ROLLING_LINEAR_COEF * (gap / a) * l)
    }

    /// Twisting resistance c_t = π η a² h ln(a/h), N·m·s (seed 000 eq. 6 with the missing
    /// factor a restored, sheet §1.5); zero for h ≥ a.
    #[inline]
    pub fn twisting_resistance(&self, a: f64, gap: f64) -> f64 {
        if !self.twisting || gap >= a {
            return 0.0;
        }
        PI * self.viscosity * a * a * gap * ln_ratio(a, gap)
    }

    /// Full response of one pair with the normal force given explicitly, ν_n(h)·vn
    /// (`normal_force` = None) or from the Maxwell element (`Some(f)`, f = force along n on
    /// i). Forces and torques as seed 000 eqs. 7–9, torques with the dissipative sign (§1.4).
    #[inline]
    pub fn respond(&self, p: &LubricationPair, normal_force: Option<f64>) -> LubricationResponse {
        let a = p.mean_radius();
        self.respond_at_gap(p, self.gap(p.h, a), normal_force)
    }

    /// `respond` with the resistances taken at `gap` (the Maxwell element's fluid gap, already
    /// floored by `gap`); the torque levers still end at the geometric mid-gap point.
    #[inline]
    pub fn respond_at_gap(
        &self,
        p: &LubricationPair,
        gap: f64,
        normal_force: Option<f64>,
    ) -> LubricationResponse {
        let a = p.mean_radius();
        let vn = dot(p.v_rel, p.n);
        let fn_i = normal_force.unwrap_or_else(|| -self.normal_resistance(a, gap) * vn);
        let v_t = axpy(p.v_rel, -vn, p.n);
        let shear = scale(v_t, -self.tangential_resistance(a, gap));
        // Lever from each centre to the mid-gap point: −(R_i + h/2) n for i, +(R_j + h/2) n for
        // j, which carries −shear; both give −(R + h/2) n × shear, and with the geometric h the
        // two add up to −l × shear (angular momentum is conserved, overlapping or not).
        let n_x_f = cross(p.n, shear);
        let half = 0.5 * p.h;
        let w_n = dot(p.w_rel, p.n);
        let w_roll = axpy(p.w_rel, -w_n, p.n);
        let c_r = self.rolling_resistance(a, gap);
        let c_t = self.twisting_resistance(a, gap);
        let resist = axpy(scale(w_roll, c_r), c_t * w_n, p.n);
        LubricationResponse {
            normal: scale(p.n, fn_i),
            shear,
            torque_i: axpy(scale(n_x_f, -(p.r_i + half)), -1.0, resist),
            torque_j: axpy(scale(n_x_f, -(p.r_j + half)), 1.0, resist),
        }
    }
}

/// Forward-Euler stability bounds of the explicit lubrication dashpots of one pair at the
/// roughness gap ε·a, where each resistance is largest (sheet §1.7): Δt < 2 m/ν for a dashpot ν
/// acting on a relative motion of effective inertia m. The normal one is what the Maxwell
/// element (`maxwell`) removes; the tangential, rolling and twisting ones stay explicit and
/// bound Δt with lubrication on. Solid spheres, I = (2/5) m R².
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExplicitLimits {
    /// 2 m*/ν_n, s.
    pub normal: f64,
    /// 2 m_t/ν_t, 1/m_t = 1/m_i + 1/m_j + (R_i + h/2)²/I_i + (R_j + h/2)²/I_j, s.
    pub tangential: f64,
    /// 2 I*/c_r and 2 I*/c_t, I* = I_i I_j/(I_i + I_j), s (∞ when the torque is off).
    pub rolling: f64,
    pub twisting: f64,
}

/// Moment of inertia factor of a solid sphere, I = SPHERE_INERTIA m R².
const SPHERE_INERTIA: f64 = 0.4;

/// 2·inertia/resistance, ∞ for a resistance that is off (or non-positive).
fn dashpot_limit(inertia: f64, resistance: f64) -> f64 {
    if resistance > 0.0 {
        2.0 * inertia / resistance
    } else {
        f64::INFINITY
    }
}

impl Lubrication {
    /// `ExplicitLimits` of a pair of spheres of radii `r_i`, `r_j` and masses `m_i`, `m_j`.
    pub fn explicit_limits(&self, r_i: f64, r_j: f64, m_i: f64, m_j: f64) -> ExplicitLimits {
        let a = 0.5 * (r_i + r_j);
        let h = self.roughness * a;
        let (inertia_i, inertia_j) = (
            SPHERE_INERTIA * m_i * r_i * r_i,
            SPHERE_INERTIA * m_j * r_j * r_j,
        );
        let m_eff = m_i * m_j / (m_i + m_j);
        let inv_m_t = 1.0 / m_i
            + 1.0 / m_j
            + (r_i + 0.5 * h).powi(2) / inertia_i
            + (r_j + 0.5 * h).powi(2) / inertia_j;
        let inertia_eff = inertia_i * inertia_j / (inertia_i + inertia_j);
        ExplicitLimits {
            normal: dashpot_limit(m_eff, self.normal_resistance(a, h)),
            tangential: dashpot_limit(1.0 / inv_m_t, self.tangential_resistance(a, h)),
            rolling: dashpot_limit(inertia_eff, self.rolling_resistance(a, h)),
            twisting: dashpot_limit(inertia_eff, self.twisting_resistance(a, h)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ETA: f64 = 2.0;
    const A: f64 = 1e-3;
    /// Three gaps of the "each term at three gaps" (in mean radii).
    const GAPS: [f64; 3] = [0.01, 0.05, 0.2];

    fn law(t: TangentialLubrication) -> Lubrication {
        Lubrication::new(ETA, t, true, true, 1e-3, 1.5).unwrap()
    }

    fn pair(h: f64, v_rel: V3, w_rel: V3) -> LubricationPair {
        LubricationPair {
            n: [0.0, 1.0, 0.0],
            r_i: A,
            r_j: A,
            h,
            v_rel,
            w_rel,
        }
    }

    fn close(x: f64, y: f64, rel: f64) -> bool {
        (x - y).abs() <= rel * y.abs()
    }

    #[test]
    fn normal_force_is_three_halves_pi_eta_a2_over_h_and_repulsive() {
        let l = law(TangentialLubrication::FrankelAcrivos);
        for g in GAPS {
            let h = g * A;
            let vn = -0.3;
            let r = l.respond(&pair(h, [0.0, vn, 0.0], [0.0; 3]), None);
            let expected = 1.5 * PI * ETA * A * A / h * 0.3;
            assert!(
                close(r.normal[1], expected, 1e-12),
                "{} vs {expected}",
                r.normal[1]
            );
            assert_eq!(r.shear, [0.0; 3]);
        }
    }

    #[test]
    fn unequal_radii_use_the_arithmetic_mean_radius() {
        let l = law(TangentialLubrication::FrankelAcrivos);
        let mut p = pair(1e-5, [0.0, -1.0, 0.0], [0.0; 3]);
        p.r_i = 1e-3;
        p.r_j = 3e-3;
        let r = l.respond(&p, None);
        assert!(close(r.normal[1], 1.5 * PI * ETA * 4e-6 / 1e-5, 1e-12));
    }

    #[test]
    fn tangential_forces_follow_their_formulas_at_three_gaps() {
        let fa = law(TangentialLubrication::FrankelAcrivos);
        let jo = law(TangentialLubrication::JeffreyOnishi);
        for g in GAPS {
            let h = g * A;
            let p = pair(h, [0.2, 0.0, 0.0], [0.0; 3]);
            let fa_expected =
                PI * ETA / 2.0 * (-2.0 * A + (2.0 * A + h) * ((2.0 * A + h) / h).ln());
            let jo_expected = PI * ETA * A * (A / h).ln();
            assert!(close(
                -fa.respond(&p, None).shear[0],
                fa_expected * 0.2,
                1e-12
            ));
            assert!(close(
                -jo.respond(&p, None).shear[0],
                jo_expected * 0.2,
                1e-12
            ));
            // Both tend to π η a ln(a/h) as h → 0 (seed 000 fig. 3): within 25 % at h = 0.01 a.
            if g == GAPS[0] {
                assert!(
                    close(fa_expected, jo_expected, 0.25),
                    "{fa_expected} {jo_expected}"
                );
            }
        }
        let off = law(TangentialLubrication::Off);
        assert_eq!(
            off.respond(&pair(1e-5, [1.0, 0.0, 0.0], [0.0; 3]), None)
                .shear,
            [0.0; 3]
        );
    }

    #[test]
    fn rolling_and_twisting_torques_follow_their_formulas_at_three_gaps() {
        let l = law(TangentialLubrication::Off);
        for g in GAPS {
            let h = g * A;
            let ln = (1.0 / g).ln();
            let roll = PI * ETA * A.powi(3) * (1.5 * ln + 63.0 / 500.0 * g * ln);
            let twist = PI * ETA * A * A * h * ln;
            let r = l.respond(&pair(h, [0.0; 3], [0.0, 0.0, 5.0]), None);
            assert!(close(r.torque_i[2], -5.0 * roll, 1e-12));
            assert!(close(r.torque_j[2], 5.0 * roll, 1e-12));
            let r = l.respond(&pair(h, [0.0; 3], [0.0, 5.0, 0.0]), None);
            assert!(close(r.torque_i[1], -5.0 * twist, 1e-12));
            assert!(close(r.torque_j[1], 5.0 * twist, 1e-12));
        }
        // Beyond h = a both vanish rather than turn anti-dissipative.
        let r = law(TangentialLubrication::Off)
            .respond(&pair(1.2 * A, [0.0; 3], [1.0, 1.0, 1.0]), None);
        assert_eq!(r.torque_i, [0.0; 3]);
    }

    /// Seed 000 fig. 3: a sphere spinning next to a fixed neighbour. The shear torque on it
    /// is −(a + h/2) ν_t (a ω): Jeffrey–Onishi turns it negative (driving) for h > a,
    /// Frankel–Acrivos keeps it resisting at every gap.
    #[test]
    fn jeffrey_onishi_torque_turns_negative_at_large_gap_frankel_acrivos_does_not() {
        let omega = 10.0;
        for law_kind in [
            TangentialLubrication::FrankelAcrivos,
            TangentialLubrication::JeffreyOnishi,
        ] {
            let mut l = law(law_kind);
            l.rolling = false;
            l.twisting = false;
            let resisting: Vec<f64> = [0.1, 0.5, 1.5, 3.0]
                .iter()
                .map(|g| {
                    // i spins about z: its surface point at −a n moves at ω ẑ × (−a ŷ) = +a ω x̂.
                    let p = pair(g * A, [A * omega, 0.0, 0.0], [0.0, 0.0, omega]);
                    -l.respond(&p, None).torque_i[2]
                })
                .collect();
            match law_kind {
                TangentialLubrication::FrankelAcrivos => {
                    assert!(resisting.iter().all(|&t| t > 0.0), "{resisting:?}")
                }
                _ => {
                    assert!(resisting[0] > 0.0 && resisting[1] > 0.0, "{resisting:?}");
                    assert!(resisting[2] < 0.0 && resisting[3] < 0.0, "{resisting:?}");
                }
            }
        }
    }

    #[test]
    fn roughness_floors_the_gap_and_cutoff_bounds_the_range() {
        let l = law(TangentialLubrication::FrankelAcrivos);
        assert_eq!(l.gap(-1e-4, A), 1e-3 * A);
        assert_eq!(l.gap(1e-7 * A, A), 1e-3 * A);
        assert_eq!(l.gap(0.1 * A, A), 0.1 * A);
        assert!(l.in_range(1.4 * A, A) && !l.in_range(1.5 * A, A));
    }

    #[test]
    fn a_rigid_rotation_of_the_pair_gives_no_force() {
        // Objective relative velocity (sheet §1.6): both branch vectors end at the mid-gap point,
        // so a common spin has v_rel = 0 and w_rel = 0.
        let l = law(TangentialLubrication::FrankelAcrivos);
        let r = l.respond(&pair(0.05 * A, [0.0; 3], [0.0; 3]), None);
        assert_eq!(r, LubricationResponse::default());
    }

    #[test]
    fn bad_inputs_name_their_key() {
        let t = TangentialLubrication::FrankelAcrivos;
        assert!(Lubrication::new(0.0, t, true, true, 0.01, 0.5)
            .unwrap_err()
            .starts_with("fluid.viscosity"));
        assert!(Lubrication::new(1.0, t, true, true, 1.5, 2.0)
            .unwrap_err()
            .starts_with("lubrication.roughness"));
        assert!(Lubrication::new(1.0, t, true, true, 0.01, 0.005)
            .unwrap_err()
            .starts_with("lubrication.cutoff"));
    }
}
