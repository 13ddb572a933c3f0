//! One lubricated pair as the engine will evaluate it: the objective relative velocity of the
//! two surfaces at the mid-gap point from the engine's state (peculiar velocities plus the
//! Lees–Edwards streaming difference γ̇ l_y e_x, sheet §1.6), the Maxwell normal element on the
//! fluid gap (`maxwell`) combined with the lubrication forces and torques (`lubrication`), and
//! the split of Σ f ⊗ l into its lubrication-normal and lubrication-shear parts (seed 000
//! eq. 13, sheet §2).

use super::lubrication::{Lubrication, LubricationPair, LubricationResponse};
use super::maxwell::MaxwellNormal;
use crate::sim::base::vec3::{add, axpy, cross, dot, norm2, scale, sub, V3};

/// Engine state of one pair (n from j to i, velocities peculiar, as in `forces.rs`).
#[derive(Clone, Copy, Debug)]
pub struct PairState {
    /// Minimum-image branch l = r_i − r_j, m.
    pub l: V3,
    pub r_i: f64,
    pub r_j: f64,
    /// Peculiar velocities v' = v − γ̇ y e_x, m/s.
    pub v_i: V3,
    pub v_j: V3,
    pub w_i: V3,
    pub w_j: V3,
    /// Imposed shear rate γ̇, 1/s (streaming velocity γ̇ y e_x).
    pub shear_rate: f64,
}

impl PairState {
    /// Geometry and objective kinematics (sheet §1.6): both surface velocities taken at the
    /// mid-gap point x_c, x_c − r_i = −(R_i + h/2) n, x_c − r_j = (R_j + h/2) n, so a rigid
    /// motion of the pair gives zero relative velocity; across a Lees–Edwards face the image
    /// velocity jump is the streaming difference γ̇ l_y e_x.
    #[inline]
    pub fn kinematics(&self) -> LubricationPair {
        let d = norm2(self.l).sqrt();
        let n = scale(self.l, 1.0 / d);
        let h = d - self.r_i - self.r_j;
        let mut v = sub(self.v_i, self.v_j);
        v[0] += self.shear_rate * self.l[1];
        let arm_i = self.r_i + 0.5 * h;
        let arm_j = self.r_j + 0.5 * h;
        let spin = axpy(scale(self.w_i, arm_i), arm_j, self.w_j);
        LubricationPair {
            n,
            r_i: self.r_i,
            r_j: self.r_j,
            h,
            v_rel: sub(v, cross(spin, n)),
            w_rel: sub(self.w_i, self.w_j),
        }
    }
}

/// Lubrication with the Maxwell normal element: the law a lubricated contact runs per pair.
#[derive(Clone, Copy, Debug)]
pub struct LubricatedNormal {
    pub lubrication: Lubrication,
    pub maxwell: MaxwellNormal,
}

impl LubricatedNormal {
    /// Advance one pair over Δt from its stored Maxwell force `f_prev` (along n on i): the
    /// viscosity is frozen at the fluid gap u = h + f_prev/k_n floored by the roughness
    /// (sheet §1.2), the force follows the exact exponential update of seed 000 eq. 11, and
    /// the tangential force and torques use the same gap. Returns the response and the force
    /// to store.
    #[inline]
    pub fn respond(&self, p: &LubricationPair, f_prev: f64, dt: f64) -> (LubricationResponse, f64) {
        let a = p.mean_radius();
        let u = self.lubrication.gap(self.maxwell.fluid_gap(p.h, f_prev), a);
        let nu = self.lubrication.normal_resistance(a, u);
        let f = self.maxwell.advance(f_prev, dot(p.v_rel, p.n), nu, dt);
        (self.lubrication.respond_at_gap(p, u, Some(f)), f)
    }
}

/// Σ f ⊗ l of the lubrication forces, split as seed 000 eq. 13 (compression positive, like
/// `forces::ContactSums::fl`): divide by the cell volume for the stress parts.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LubricationSums {
    pub normal_fl: [[f64; 3]; 3],
    pub shear_fl: [[f64; 3]; 3],
}

impl LubricationSums {
    /// Add one pair (force on i, branch l = r_i − r_j).
    #[inline]
    pub fn add_pair(&mut self, r: &LubricationResponse, l: V3) {
        for a in 0..3 {
            for b in 0..3 {
                self.normal_fl[a][b] += r.normal[a] * l[b];
                self.shear_fl[a][b] += r.shear[a] * l[b];
            }
        }
    }

    pub fn add(&mut self, o: &LubricationSums) {
        for a in 0..3 {
            for b in 0..3 {
                self.normal_fl[a][b] += o.normal_fl[a][b];
                self.shear_fl[a][b] += o.shear_fl[a][b];
            }
        }
    }
}

/// Total force on i of a response (j gets the opposite).
#[inline]
pub fn force_on_i(r: &LubricationResponse) -> V3 {
    add(r.normal, r.shear)
}

#[cfg(test)]
mod tests {
    use super::super::lubrication::TangentialLubrication;
    use super::*;
    use std::f64::consts::PI;

    const R: f64 = 1e-3;
    const ETA: f64 = 0.5;

    fn law() -> LubricatedNormal {
        LubricatedNormal {
            lubrication: Lubrication::new(
                ETA,
                TangentialLubrication::FrankelAcrivos,
                true,
                true,
                1e-3,
                0.5,
            )
            .unwrap(),
            maxwell: MaxwellNormal::new(1e4).unwrap(),
        }
    }

    fn state(l: V3, v_i: V3, w_i: V3, w_j: V3, shear_rate: f64) -> PairState {
        PairState {
            l,
            r_i: R,
            r_j: 1.5 * R,
            v_i,
            v_j: [0.0; 3],
            w_i,
            w_j,
            shear_rate,
        }
    }

    #[test]
    fn a_rigid_rotation_of_the_pair_has_no_relative_velocity() {
        // Pair rotating at ω about j's centre: v_i = ω × l, both spins ω; also tilted l.
        let w = [0.3, -1.1, 2.0];
        let l = [1.2 * R, 2.0 * R, -0.4 * R];
        let k = state(l, cross(w, l), w, w, 0.0).kinematics();
        assert!(norm2(k.v_rel).sqrt() < 1e-15 && k.w_rel == [0.0; 3]);
    }

    #[test]
    fn the_affine_shear_flow_gives_the_streaming_difference() {
        // Both particles follow the flow (zero peculiar velocity); i is above j by l_y. The
        // relative velocity is γ̇ l_y e_x less the spins' contribution (none here).
        let l = [0.0, 2.6 * R, 0.0];
        let k = state(l, [0.0; 3], [0.0; 3], [0.0; 3], 40.0).kinematics();
        assert!((k.v_rel[0] - 40.0 * 2.6 * R).abs() < 1e-15);
        assert!((k.h - 0.1 * R).abs() < 1e-15);
    }

    #[test]
    fn forces_and_torques_conserve_linear_and_angular_momentum() {
        let l = [1.0 * R, 2.2 * R, 0.5 * R];
        let s = state(
            l,
            [0.02, -0.03, 0.01],
            [3.0, 1.0, -2.0],
            [-1.0, 0.5, 4.0],
            25.0,
        );
        let (r, _) = law().respond(&s.kinematics(), -1e-7, 1e-6);
        // Total torque about the origin: r_i × F + r_j × (−F) + T_i + T_j = l × F + T_i + T_j.
        let total = add(cross(l, force_on_i(&r)), add(r.torque_i, r.torque_j));
        let scale_nm = norm2(r.torque_i).sqrt() + norm2(cross(l, force_on_i(&r))).sqrt();
        assert!(norm2(total).sqrt() < 1e-12 * scale_nm, "{total:?}");
        assert!(scale_nm > 0.0);
    }

    #[test]
    fn steady_approach_reaches_the_squeeze_force_at_the_fluid_gap() {
        // Constant approach at 1 mm/s with a step far beyond the Maxwell relaxation time
        // ν/k_n: the exact update lands on ν(u) vn at once (force repulsive along n).
        let l = [0.0, 2.5 * R + 0.02 * R, 0.0];
        let s = state(l, [0.0, -1e-3, 0.0], [0.0; 3], [0.0; 3], 0.0);
        let k = s.kinematics();
        let m = law();
        let (r, f) = m.respond(&k, 0.0, 1.0);
        let a = 1.25 * R;
        let expected = 1.5 * PI * ETA * a * a / (0.02 * R) * 1e-3;
        assert!((f / expected - 1.0).abs() < 1e-12 && (r.normal[1] - f).abs() < 1e-18);
        // Stored for the next step, the force opens the fluid gap by f/k_n.
        let (_, f2) = m.respond(&k, f, 1.0);
        let u = 0.02 * R + f / 1e4;
        assert!((f2 / (1.5 * PI * ETA * a * a / u * 1e-3) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn stress_sums_split_normal_and_shear_and_add_up() {
        let l = [0.5 * R, 2.5 * R, 0.0];
        let s = state(l, [0.01, -0.02, 0.0], [0.0; 3], [0.0; 3], 10.0);
        let (r, _) = law().respond(&s.kinematics(), 0.0, 1e-6);
        let mut sums = LubricationSums::default();
        sums.add_pair(&r, l);
        let f = force_on_i(&r);
        for a in 0..3 {
            for b in 0..3 {
                let total = sums.normal_fl[a][b] + sums.shear_fl[a][b];
                assert!((total - f[a] * l[b]).abs() <= 1e-15 * (f[a] * l[b]).abs().max(1e-30));
            }
        }
        // The shear part is tangential: its contraction with n vanishes.
        let n = s.kinematics().n;
        assert!(dot(r.shear, n).abs() < 1e-12 * norm2(r.shear).sqrt());
    }

    /// Explicit tangential lubrication on a pair held at the roughness gap, both spheres free
    /// to translate and spin (forward Euler on v and ω, objective velocity at the mid-gap
    /// point): the relative sliding decays just below `explicit_limits().tangential` and
    /// grows just above it.
    #[test]
    fn tangential_explicit_limit_separates_decay_from_growth() {
        let mut l = Lubrication::new(
            2.0,
            TangentialLubrication::FrankelAcrivos,
            true,
            true,
            1e-3,
            1.5,
        )
        .unwrap();
        l.rolling = false;
        l.twisting = false;
        let (r_i, r_j) = (R, 1.4 * R);
        let mass = |r: f64| 2500.0 * 4.0 / 3.0 * PI * r * r * r;
        let (m_i, m_j) = (mass(r_i), mass(r_j));
        let limit = l.explicit_limits(r_i, r_j, m_i, m_j).tangential;
        let h = l.roughness * 0.5 * (r_i + r_j);
        let slip_after = |dt: f64| {
            let mut s = PairState {
                l: [0.0, r_i + r_j + h, 0.0],
                r_i,
                r_j,
                v_i: [1e-3, 0.0, 0.0],
                v_j: [0.0; 3],
                w_i: [0.0; 3],
                w_j: [0.0; 3],
                shear_rate: 0.0,
            };
            for _ in 0..400 {
                let r = l.respond(&s.kinematics(), None);
                let f = axpy(r.normal, 1.0, r.shear);
                s.v_i = axpy(s.v_i, dt / m_i, f);
                s.v_j = axpy(s.v_j, -dt / m_j, f);
                s.w_i = axpy(s.w_i, dt / (0.4 * m_i * r_i * r_i), r.torque_i);
                s.w_j = axpy(s.w_j, dt / (0.4 * m_j * r_j * r_j), r.torque_j);
            }
            s.kinematics().v_rel[0].abs()
        };
        assert!(
            slip_after(0.95 * limit) < 1e-6,
            "{}",
            slip_after(0.95 * limit)
        );
        assert!(
            slip_after(1.05 * limit) > 1.0,
            "{}",
            slip_after(1.05 * limit)
        );
        let lim = l.explicit_limits(r_i, r_j, m_i, m_j);
        assert!(lim.normal < lim.tangential && lim.rolling == f64::INFINITY);
    }
}
