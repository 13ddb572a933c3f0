//! Normal + tangential (+ rolling) units composed into one `ContactLaw`, as LAMMPS GRANULAR
//! composes its sub-models.

use super::normal::NormalLaw;
use super::pair::{ContactLaw, ContactResponse, PairKinematics};
use super::rolling::RollingResistance;
use super::tangential::CoulombSpring;
use crate::sim::base::vec3::V3;

/// Normal + tangential (+ rolling when `ROLLING`) composed into one law.
#[derive(Clone, Copy, Debug)]
pub struct Composed<N: NormalLaw, const ROLLING: bool> {
    pub normal: N,
    pub tangential: CoulombSpring,
    pub rolling: RollingResistance,
}

impl<N: NormalLaw, const ROLLING: bool> ContactLaw for Composed<N, ROLLING> {
    const ROLLING: bool = ROLLING;
    #[inline(always)]
    fn respond(
        &self,
        k: &PairKinematics,
        dt: f64,
        hist_t: &mut V3,
        hist_r: &mut V3,
    ) -> ContactResponse {
        use crate::sim::base::vec3::*;
        let v_t = axpy(k.v_rel, -dot(k.v_rel, k.n), k.n);
        let nr = self.normal.respond(k.overlap, k.vn, k.m_eff, k.r_eff);
        let f_t = self
            .tangential
            .force(hist_t, k.n, v_t, dt, nr.kt, nr.inv_kt, nr.gamma_t, nr.force);
        let force = axpy(f_t, nr.force, k.n);
        let lever = scale(cross(k.n, f_t), -1.0);
        let rolling = if ROLLING {
            self.rolling
                .torque(hist_r, k.n, k.w_rel, dt, nr.stiffness, k.r_eff, nr.force)
        } else {
            [0.0; 3]
        };
        ContactResponse {
            force,
            lever,
            rolling,
            normal_stiffness: nr.stiffness,
            elastic_energy: nr.energy,
        }
    }
}
