//! The pore pressures' part of the mixture stress: the fluid's own −p V_f δ plus the
//! stresslet the pressures exert on the grains, −R ∫ p n ⊗ n dA over each grain's surface
//! (Batchelor 1970: σV = Σ f ⊗ l + Σ_i ∫_{S_i} (x − x_i) ⊗ t dA − ∫_{V_f} p δ dV for spheres;
//! the pressure's traction t = −p n). With one pressure per pore the grain's surface in pore j
//! is the spherical triangle cut by the tetrahedron's three faces at its vertex, so the part of
//! pore j, compression positive, is p_j S_j with
//! S_j = V_f,j δ + Σ_k R_k³ ∫_{Δ_k} n ⊗ n dΩ.
//! Its trace is 3 p_j V_tet,j (V_f + the sectors Ω R³/3): the isotropic part is the
//! tetrahedron-weighted mean pressure, not the fluid-weighted one — where the pressure is
//! uneven, the grains carry a mean stress even when the fluid's own mean is zero (the
//! small, solid-rich pores near contacts hold the largest pressures).
//!
//! ∫_Δ n ⊗ n dΩ on the unit sphere, Δ a spherical triangle: from Δ_S(n_a n_b) = 2δ_ab −
//! 6 n_a n_b and Green's identity on the sphere, ∫_Δ n⊗n dΩ = Ω δ/3 − (1/6) Σ_edges
//! (u ⊗ m + m ⊗ u), u the unit normal of the edge's great-circle plane pointing out of Δ
//! and m = ∫_edge n ds = (e₁ + e₂) tan(θ/2) for the arc from e₁ to e₂ of angle θ. Meshing
//! time only.

use super::geometry::solid_angle;
use crate::sim::base::vec3::{add, cross, dot, norm2, scale, sub, V3};

/// A symmetric tensor (xx, yy, zz, xy, xz, yz).
pub type Sym = [f64; 6];

/// ∫_Δ n ⊗ n dΩ over the spherical triangle of the unit vectors along `e` (its corners, in
/// any order; a degenerate triangle gives 0).
pub fn second_moment(e: [V3; 3]) -> Sym {
    let omega = solid_angle([0.0; 3], e[0], e[1], e[2]).abs();
    let mut t = [omega / 3.0, omega / 3.0, omega / 3.0, 0.0, 0.0, 0.0];
    for k in 0..3 {
        let (a, b, c) = (e[k], e[(k + 1) % 3], e[(k + 2) % 3]);
        let w = cross(a, b);
        let s = norm2(w).sqrt();
        if !(s > 0.0) {
            continue;
        }
        // Out of Δ: away from the third corner.
        let u = scale(w, if dot(w, c) > 0.0 { -1.0 / s } else { 1.0 / s });
        let theta = rheocal_mesh::atan::atan2(s, dot(a, b));
        let m = scale(add(a, b), (0.5 * theta).tan());
        let pairs = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
        for (q, (i, j)) in pairs.iter().enumerate() {
            t[q] -= (u[*i] * m[*j] + m[*i] * u[*j]) / 6.0;
        }
    }
    t
}

/// The unit vector from `from` to `to`.
fn unit(from: V3, to: V3) -> V3 {
    let d = sub(to, from);
    scale(d, 1.0 / norm2(d).sqrt())
}

/// S of one pore (module doc): the tetrahedron of centres `x`, radii `r`, fluid volume `vf`.
pub fn pore_stresslet(x: [V3; 4], r: [f64; 4], vf: f64) -> Sym {
    let mut s = [vf, vf, vf, 0.0, 0.0, 0.0];
    for k in 0..4 {
        let others: [V3; 3] = std::array::from_fn(|q| unit(x[k], x[(k + 1 + q) % 4]));
        let t = second_moment(others);
        let r3 = r[k] * r[k] * r[k];
        for q in 0..6 {
            s[q] += r3 * t[q];
        }
    }
    s
}

/// Σ_j p_j S_j as a full tensor, N·m (Pa·m³).
pub fn pressure_stress(s: &[Sym], p: &[f64]) -> [[f64; 3]; 3] {
    let mut t = [0.0; 6];
    for (sj, pj) in s.iter().zip(p) {
        for q in 0..6 {
            t[q] += pj * sj[q];
        }
    }
    [[t[0], t[3], t[4]], [t[3], t[1], t[5]], [t[4], t[5], t[2]]]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫ n⊗n dΩ over a triangle by brute force: points on a fine grid of the triangle's
    /// barycentric coordinates projected onto the sphere, weighted by the Jacobian.
    fn brute(e: [V3; 3], n: usize) -> Sym {
        let mut t = [0.0; 6];
        let h = 1.0 / n as f64;
        for i in 0..n {
            for j in 0..n - i {
                // Two sub-triangles per cell, sampled at their centroids.
                let cells: &[(f64, f64)] = if i + j + 1 < n {
                    &[(1.0 / 3.0, 1.0 / 3.0), (2.0 / 3.0, 2.0 / 3.0)]
                } else {
                    &[(1.0 / 3.0, 1.0 / 3.0)]
                };
                for &(a, b) in cells {
                    let (u, v) = ((i as f64 + a) * h, (j as f64 + b) * h);
                    let p = add(
                        add(scale(e[0], 1.0 - u - v), scale(e[1], u)),
                        scale(e[2], v),
                    );
                    let rr = norm2(p).sqrt();
                    // dΩ = |det(e1−e0, e2−e0, p)|/|p|³ du dv.
                    let jac =
                        dot(cross(sub(e[1], e[0]), sub(e[2], e[0])), p).abs() / (rr * rr * rr);
                    let w = jac * h * h / 2.0;
                    let nn = scale(p, 1.0 / rr);
                    let pairs = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];
                    for (q, (x, y)) in pairs.iter().enumerate() {
                        t[q] += w * nn[*x] * nn[*y];
                    }
                }
            }
        }
        t
    }

    fn normed(v: V3) -> V3 {
        scale(v, 1.0 / norm2(v).sqrt())
    }

    #[test]
    fn the_second_moment_of_a_spherical_triangle_matches_quadrature() {
        let e = [
            normed([1.0, 0.1, 0.2]),
            normed([0.2, 1.0, -0.3]),
            normed([0.3, 0.4, 1.0]),
        ];
        let exact = second_moment(e);
        let q = brute(e, 800);
        for k in 0..6 {
            assert!(
                (exact[k] - q[k]).abs() < 1e-5,
                "{k}: {} vs {}",
                exact[k],
                q[k]
            );
        }
        // The order of the corners does not matter.
        let f = second_moment([e[2], e[0], e[1]]);
        let g = second_moment([e[1], e[0], e[2]]);
        for k in 0..6 {
            assert!((f[k] - exact[k]).abs() < 1e-14 && (g[k] - exact[k]).abs() < 1e-14);
        }
    }

    #[test]
    fn the_eight_octants_tile_the_sphere_to_four_pi_thirds_delta() {
        // ∫ n⊗n over the whole sphere is 4π/3 δ; each octant alone is diagonal with
        // trace π/2 (its solid angle).
        let mut sum = [0.0; 6];
        for sx in [-1.0, 1.0] {
            for sy in [-1.0, 1.0] {
                for sz in [-1.0, 1.0] {
                    let t = second_moment([[sx, 0.0, 0.0], [0.0, sy, 0.0], [0.0, 0.0, sz]]);
                    assert!((t[0] + t[1] + t[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
                    for q in 0..6 {
                        sum[q] += t[q];
                    }
                }
            }
        }
        let third = 4.0 * std::f64::consts::PI / 3.0;
        for q in 0..3 {
            assert!((sum[q] - third).abs() < 1e-13, "{sum:?}");
            assert!(sum[q + 3].abs() < 1e-13, "{sum:?}");
        }
    }
}
