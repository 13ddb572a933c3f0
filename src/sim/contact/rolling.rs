//! Rolling resistance: the elastic–plastic spring of Ai, Chen, Rotter & Ooi (2011, Powder
//! Technol. 206, 269), "type C" without its viscous part. The rolling torque is incremental,
//! M ← M − kr Δθr with Δθr = (ω_i − ω_j)_⊥ Δt (the part of the relative rotation normal to n),
//! kr = 2.25 kn μr² R*² (their eq. 20, after Iwashita & Oda 1998), and |M| ≤ μr R* Fn (eq. 21).
//! M is rotated into the current tangent plane each step and reset on separation.

use crate::sim::base::vec3::*;

#[derive(Clone, Copy, Debug)]
pub struct RollingResistance {
    /// Rolling friction coefficient μr (dimensionless).
    pub friction: f64,
}

impl RollingResistance {
    /// Rolling torque on i (j receives −M); `kn` the normal stiffness at this overlap.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn torque(
        &self,
        m: &mut V3,
        n: V3,
        w_rel: V3,
        dt: f64,
        kn: f64,
        r_eff: f64,
        fn_: f64,
    ) -> V3 {
        // Rotate the history into the current tangent plane, keeping its magnitude.
        *m = rotate_into_plane(*m, n);
        let w_roll = axpy(w_rel, -dot(w_rel, n), n);
        let kr = 2.25 * kn * (self.friction * r_eff).powi(2);
        *m = axpy(*m, -kr * dt, w_roll);
        let cap = self.friction * r_eff * fn_.max(0.0);
        let m2 = norm2(*m);
        if m2 > cap * cap {
            *m = if m2 > 0.0 {
                scale(*m, cap / m2.sqrt())
            } else {
                *m
            };
        }
        *m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn rolling_torque_is_elastic_then_capped_at_mu_r_r_fn() {
        let r = RollingResistance { friction: 0.1 };
        let mut m = [0.0; 3];
        let n = [0.0, 0.0, 1.0];
        // One small rotation: elastic, −kr Δθ.
        let t = r.torque(&mut m, n, [1e-6, 0.0, 5.0], 1.0, 100.0, 0.5, 1.0);
        let kr = 2.25 * 100.0 * 0.05f64.powi(2);
        assert!((t[0] + kr * 1e-6).abs() < 1e-18 && t[2] == 0.0);
        // A large one: capped at μr R* Fn = 0.05.
        let t = r.torque(&mut m, n, [1.0, 0.0, 0.0], 1.0, 100.0, 0.5, 1.0);
        assert!((t[0] + 0.05).abs() < 1e-15);
    }
}
