//! Tangential unit: a linear spring with history ξ (the accumulated tangential displacement)
//! and a dashpot, capped by Coulomb: Ft = −kt ξ − γt vt, |Ft| ≤ μ max(Fn, 0). On slip the spring
//! is truncated to the value consistent with the capped force (LAMMPS GRANULAR
//! `linear_history`); each step ξ is first rotated into the current tangent plane, keeping
//! its length. The kernel resets ξ to zero when the pair separates.

use crate::sim::base::vec3::*;

/// Coulomb-capped tangential spring–dashpot.
#[derive(Clone, Copy, Debug)]
pub struct CoulombSpring {
    /// Sliding friction coefficient μ.
    pub friction: f64,
}

impl CoulombSpring {
    /// Tangential force on i; `v_t` is the tangential relative velocity of the contact point,
    /// `inv_kt` = 1/kt.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn force(
        &self,
        xi: &mut V3,
        n: V3,
        v_t: V3,
        dt: f64,
        kt: f64,
        inv_kt: f64,
        gamma_t: f64,
        fn_: f64,
    ) -> V3 {
        if self.friction == 0.0 {
            *xi = [0.0; 3];
            return [0.0; 3];
        }
        // Rotate the history into the current tangent plane, keeping its magnitude.
        *xi = rotate_into_plane(*xi, n);
        *xi = axpy(*xi, dt, v_t);
        let mut f = axpy(scale(*xi, -kt), -gamma_t, v_t);
        let cap = self.friction * fn_.max(0.0);
        let f2 = norm2(f);
        if f2 > cap * cap {
            f = if f2 > 0.0 {
                scale(f, cap / f2.sqrt())
            } else {
                f
            };
            // Truncate the spring: −kt ξ − γt vt = f (capped).
            *xi = if kt > 0.0 {
                scale(axpy(f, gamma_t, v_t), -inv_kt)
            } else {
                [0.0; 3]
            };
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn sliding_force_equals_mu_fn_against_the_slip() {
        let t = CoulombSpring { friction: 0.5 };
        let mut xi = [0.0; 3];
        let f = t.force(
            &mut xi,
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 0.0],
            1.0,
            10.0,
            0.1,
            0.0,
            2.0,
        );
        assert!((f[0] + 1.0).abs() < 1e-14 && f[1] == 0.0);
        // The truncated spring reproduces the capped force on its own.
        assert!((-10.0 * xi[0] - f[0]).abs() < 1e-14);
    }
    #[test]
    fn history_is_rotated_into_the_tangent_plane_keeping_its_length() {
        let t = CoulombSpring { friction: 1e9 };
        let mut xi = [1.0, 0.0, 0.0];
        let n = [0.6, 0.0, 0.8];
        t.force(&mut xi, n, [0.0; 3], 1.0, 1.0, 1.0, 0.0, 1.0);
        assert!(dot(xi, n).abs() < 1e-15);
        assert!((norm2(xi) - 1.0).abs() < 1e-14);
    }
}
