//! The stability limit of the explicit PFV coupling. The pore pressures are implicit in the
//! volume rates, but the fluid forces they give follow the grains' velocities of the step
//! (as in Yade): linearised, F = −C v with C = Bᵀ A⁻¹ B (B the volume rates of the grain
//! velocities, A the conductance Laplacian), a damping matrix on all the grains at once. An
//! explicit step of m dv/dt = −C v is stable while Δt ≤ 2/λ_max(M⁻¹ C). λ_max is found by
//! power iteration on the coupling's own map v ↦ F(v) (the same volume rates, solve and
//! force shares the step uses), in the mass inner product, where M⁻¹ C is symmetric and
//! positive semi-definite: its Rayleigh quotients rise monotonically to λ_max.

use crate::sim::base::vec3::{dot, V3};

/// Power iterations on a new mesh from a fixed start vector.
pub const FIRST_ITERATIONS: usize = 40;
/// Power iterations on a later mesh, started from the last mesh's eigenvector.
pub const WARM_ITERATIONS: usize = 8;

/// The largest damping rate λ of the map `apply` (v ↦ the forces F(v), which must be linear
/// and dissipative, F·v ≤ 0) for particles of inverse masses `inv_mass`, 1/s. `v` is the start
/// vector and returns the estimate's eigenvector (M-normalised); `f` is scratch of the same
/// length. Returns 0 when F vanishes on the start vector's iterates.
pub fn largest_damping_rate(
    inv_mass: &[f64],
    v: &mut [V3],
    f: &mut [V3],
    iterations: usize,
    mut apply: impl FnMut(&[V3], &mut [V3]),
) -> f64 {
    let m_norm = |v: &[V3]| -> f64 {
        v.iter()
            .zip(inv_mass)
            .map(|(v, w)| if *w > 0.0 { dot(*v, *v) / w } else { 0.0 })
            .sum::<f64>()
            .sqrt()
    };
    let mut lambda: f64 = 0.0;
    let n0 = m_norm(v);
    if !(n0 > 0.0) {
        return 0.0;
    }
    v.iter_mut().for_each(|x| *x = x.map(|c| c / n0));
    for _ in 0..iterations {
        apply(v, f);
        // Rayleigh quotient in the M inner product: −v·F / (v·M v), with v·M v = 1.
        let q: f64 = -v
            .iter()
            .zip(f.iter())
            .map(|(a, b)| dot(*a, *b))
            .sum::<f64>();
        lambda = lambda.max(q);
        // v ← −M⁻¹ F(v), normalised.
        for ((x, g), w) in v.iter_mut().zip(f.iter()).zip(inv_mass) {
            *x = g.map(|c| -c * w);
        }
        let n = m_norm(v);
        if !(n > 0.0) {
            return lambda;
        }
        v.iter_mut().for_each(|x| *x = x.map(|c| c / n));
    }
    lambda
}

/// A deterministic start vector for particle `i`: spread over directions and particles so
/// that it has a part along every mode (a fixed pattern, the same on every run).
pub fn start_vector(i: usize) -> V3 {
    let h = |k: u64| {
        let mut z = (i as u64)
            .wrapping_mul(0x9e37_79b9_7f4a_7c15)
            .wrapping_add(k);
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    [h(1), h(2), h(3)]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two particles joined by a dashpot c along x, plus a dashpot c₀ from the first to the
    /// ground: M⁻¹C = [[(c + c₀)/m₁, −c/m₁], [−c/m₂, c/m₂]], whose eigenvalues are known in
    /// closed form; y and z carry no damping.
    #[test]
    fn finds_the_largest_rate_of_a_two_particle_dashpot() {
        let (m1, m2, c, c0) = (2.0, 0.5, 3.0, 1.0);
        let inv = [1.0 / m1, 1.0 / m2];
        let apply = |v: &[V3], f: &mut [V3]| {
            let dv = v[0][0] - v[1][0];
            f[0] = [-c * dv - c0 * v[0][0], 0.0, 0.0];
            f[1] = [c * dv, 0.0, 0.0];
        };
        let (a, b, d) = ((c + c0) / m1, -c / m1, c / m2);
        let e = -c / m2;
        // λ of [[a, b], [e, d]].
        let tr = a + d;
        let det = a * d - b * e;
        let exact = 0.5 * (tr + (tr * tr - 4.0 * det).sqrt());
        let mut v = vec![start_vector(0), start_vector(1)];
        let mut f = vec![[0.0; 3]; 2];
        let lambda = largest_damping_rate(&inv, &mut v, &mut f, 60, apply);
        assert!(
            (lambda - exact).abs() < 1e-10 * exact,
            "{lambda} vs {exact}"
        );
        // The eigenvector: v₂/v₁ = (λ − a)/b of the first row, along x only.
        assert!((v[1][0] / v[0][0] - (lambda - a) / b).abs() < 1e-6);
        assert!(v[0][1].abs() < 1e-12 && v[1][2].abs() < 1e-12);
    }

    /// No damping at all: the rate is 0, not NaN.
    #[test]
    fn no_damping_has_rate_zero() {
        let inv = [1.0; 3];
        let mut v: Vec<V3> = (0..3).map(start_vector).collect();
        let mut f = vec![[0.0; 3]; 3];
        let lambda = largest_damping_rate(&inv, &mut v, &mut f, 10, |_, f| {
            f.iter_mut().for_each(|x| *x = [0.0; 3])
        });
        assert_eq!(lambda, 0.0);
    }
}
