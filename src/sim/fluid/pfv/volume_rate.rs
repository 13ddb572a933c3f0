//! The exact time derivative of a pore's fluid volume V_f = V(tet ∩ box) − Σ_k Ω_k r_k³/3
//! (`network::fluid_volume`) from the velocities of its four vertices — the source term
//! −dV_i/dt of the pressure solve (Chareyre et al. 2012, eq. 9; Catalano et al. 2014).
//!
//! Derivation (Reynolds transport: dV/dt = ∫_∂V v_n dA over the moving boundary):
//! - a face of the tetrahedron moves with the linear interpolation u(x) of its vertices'
//!   velocities, so its part inside the box contributes A_clip n_out · u(centroid); the wall
//!   faces of a clipped pore are at rest (the walls do not move between two meshes);
//! - the sector Ω_k r_k³/3 of grain k is the ball ∩ the tetrahedron's cone at k. Its spherical
//!   patch moves with the grain, v_k · ∫ r̂ dA, and ∫ r̂ dA = −Σ_f ½ r² θ_f n_f over the three
//!   plane pieces (a closed surface has ∫ n dA = 0); each plane piece, a circular sector of
//!   angle θ_f (the face angle at k) and radius r_k, moves with u at its centroid, which lies
//!   on the bisector at 4 r sin(θ/2)/(3θ) from k. Hence
//!   d(Ω_k r_k³/3)/dt = Σ_{f ∋ k} ½ r_k² θ_f n_f · [α_b (v_b − v_k) + α_c (v_c − v_k)],
//!   α_j = 2 r_k tan(θ_f/2) / (3 θ_f |x_j − x_k|).
//!
//! Exact for any positions (overlapping spheres included: it is the derivative of the same
//! function). Runs every step: no allocation (the clipped faces live on the stack).

use super::clip::crossing;
use super::geometry::{angle_at, Corner};
use crate::sim::base::vec3::{add, cross, dot, norm2, scale, sub, V3};

/// Vertices a triangle can have after clipping by the six walls (3 + one per cut).
const MAX_POLY: usize = 9;

/// The part of the polygon `p[..n]` with n·x ≤ d, into `out`; returns its vertex count.
fn clip_into(p: &[V3], nrm: V3, d: f64, out: &mut [V3; MAX_POLY]) -> usize {
    let mut m = 0;
    for i in 0..p.len() {
        let (a, b) = (p[i], p[(i + 1) % p.len()]);
        let (fa, fb) = (dot(nrm, a) - d, dot(nrm, b) - d);
        if fa <= 0.0 && m < MAX_POLY {
            out[m] = a;
            m += 1;
        }
        if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) && m < MAX_POLY {
            out[m] = crossing(a, fa, b, fb);
            m += 1;
        }
    }
    m
}

/// Area and centroid of the convex polygon `p` (fan from its vertex mean).
fn area_centroid(p: &[V3]) -> (f64, V3) {
    if p.len() < 3 {
        return (0.0, [0.0; 3]);
    }
    let c = scale(
        p.iter().fold([0.0; 3], |s, q| add(s, *q)),
        1.0 / p.len() as f64,
    );
    let (mut a, mut m) = (0.0, [0.0; 3]);
    for i in 0..p.len() {
        let j = (i + 1) % p.len();
        let t = 0.5 * norm2(cross(sub(p[i], c), sub(p[j], c))).sqrt();
        a += t;
        let g = scale(add(add(p[i], p[j]), c), 1.0 / 3.0);
        m = add(m, scale(g, t));
    }
    if a > 0.0 {
        (a, scale(m, 1.0 / a))
    } else {
        (0.0, c)
    }
}

/// u at point `q` of the plane of triangle `x` whose vertices move with `v` (barycentric).
fn interpolate(x: [V3; 3], v: [V3; 3], q: V3) -> V3 {
    let n = cross(sub(x[1], x[0]), sub(x[2], x[0]));
    let nn = norm2(n);
    let la = dot(cross(sub(x[1], q), sub(x[2], q)), n) / nn;
    let lb = dot(cross(sub(x[2], q), sub(x[0], q)), n) / nn;
    let lc = 1.0 - la - lb;
    add(add(scale(v[0], la), scale(v[1], lb)), scale(v[2], lc))
}

/// d/dt of the fluid volume of the pore with corners `c` moving with `v` (walls: v = 0) in
/// the box `planes`, m³/s (see the module doc): the tetrahedron's rate minus its sectors'.
pub fn fluid_volume_rate(c: [Corner; 4], v: [V3; 4], planes: &[(V3, f64); 6]) -> f64 {
    volume_rates(c, v, planes, true)
}

/// d/dt of the volume of the tetrahedron (clipped to the box) alone, m³/s — the fluid
/// volume's rate without the sectors' part, which only moves solid volume between the pores
/// around a grain (its sum over them is 0: Σ Ω_k = 4π) and is ill-conditioned on a nearly
/// flat face (the face plane of three nearly collinear centres turns at Δv/height). This is
/// the source term of the coupling, as in Yade (`volumeCell`).
pub fn tet_volume_rate(c: [Corner; 4], v: [V3; 4], planes: &[(V3, f64); 6]) -> f64 {
    volume_rates(c, v, planes, false)
}

fn volume_rates(c: [Corner; 4], v: [V3; 4], planes: &[(V3, f64); 6], sectors: bool) -> f64 {
    let x = c.map(|c| c.x());
    let clipped = c.iter().any(|c| matches!(c, Corner::Wall { .. }));
    let mut rate = 0.0;
    for f in 0..4 {
        let idx = [(f + 1) % 4, (f + 2) % 4, (f + 3) % 4];
        let fx = idx.map(|i| x[i]);
        let fv = idx.map(|i| v[i]);
        let area_vec = scale(cross(sub(fx[1], fx[0]), sub(fx[2], fx[0])), 0.5);
        // Outward: away from the vertex opposite the face.
        let out = if dot(area_vec, sub(x[f], fx[0])) > 0.0 {
            -1.0
        } else {
            1.0
        };
        let area_abs = norm2(area_vec).sqrt();
        if area_abs == 0.0 {
            continue;
        }
        let n_out = scale(area_vec, out / area_abs);
        // The tetrahedron's part: the face (clipped to the box) moving with u.
        if clipped {
            let mut a = [[0.0; 3]; MAX_POLY];
            let mut b = [[0.0; 3]; MAX_POLY];
            a[..3].copy_from_slice(&fx);
            let mut m = 3;
            for (nw, dw) in planes {
                m = clip_into(&a[..m], *nw, *dw, &mut b);
                a = b;
                if m < 3 {
                    break;
                }
            }
            if m >= 3 {
                let (ac, cen) = area_centroid(&a[..m]);
                rate += ac * dot(n_out, interpolate(fx, fv, cen));
            }
        } else {
            let mean = scale(add(add(fv[0], fv[1]), fv[2]), 1.0 / 3.0);
            rate += area_abs * dot(n_out, mean);
        }
        // The grain sectors at this face's three vertices.
        for k in (0..3).filter(|_| sectors) {
            let Corner::Grain { r, .. } = c[idx[k]] else {
                continue;
            };
            let (b, cc) = ((k + 1) % 3, (k + 2) % 3);
            let theta = angle_at(fx[k], fx[b], fx[cc]);
            if theta <= 0.0 {
                continue;
            }
            let coef = 2.0 * r * (0.5 * theta).tan() / (3.0 * theta);
            let eb = norm2(sub(fx[b], fx[k])).sqrt();
            let ec = norm2(sub(fx[cc], fx[k])).sqrt();
            let du = add(
                scale(sub(fv[b], fv[k]), coef / eb),
                scale(sub(fv[cc], fv[k]), coef / ec),
            );
            rate -= 0.5 * r * r * theta * dot(n_out, du);
        }
    }
    rate
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::base::rng::Rng;
    use crate::sim::fluid::pfv::domain::BoxDomain;
    use crate::sim::fluid::pfv::network::fluid_volume;

    fn moved(c: [Corner; 4], v: [V3; 4], h: f64) -> [Corner; 4] {
        std::array::from_fn(|k| match c[k] {
            Corner::Grain { x, r } => Corner::Grain {
                x: add(x, scale(v[k], h)),
                r,
            },
            w => w,
        })
    }

    /// The rate and a Richardson-extrapolated central difference of `fluid_volume` (steps
    /// 1e-4 and 5e-5 s at unit speeds: error O(h⁴) even for the nearly flat tetrahedra of
    /// the random draws, whose plain difference at 1e-4 is off by 4e-5; the round-off of the
    /// clipped volumes, whose far wall vertex sits 1e4 box edges out, ~1e-7).
    fn check(c: [Corner; 4], v: [V3; 4], planes: &[(V3, f64); 6]) -> (f64, f64) {
        let d = |h: f64| {
            (fluid_volume(moved(c, v, h), planes) - fluid_volume(moved(c, v, -h), planes))
                / (2.0 * h)
        };
        let fd = (4.0 * d(5e-5) - d(1e-4)) / 3.0;
        (fluid_volume_rate(c, v, planes), fd)
    }

    #[test]
    fn the_rate_is_the_derivative_of_the_fluid_volume() {
        let domain = BoxDomain {
            lo: [0.0; 3],
            hi: [4.0; 3],
        };
        let planes = domain.planes();
        let walls = domain.boundary_spheres();
        let mut rng = Rng::new(7);
        let mut u = |s: f64| s * (2.0 * rng.uniform() - 1.0);
        for trial in 0..200 {
            // Four grains near the box centre (radii up to overlaps), or three and a wall.
            let mut c: [Corner; 4] = std::array::from_fn(|_| Corner::Grain {
                x: [2.0 + u(0.8), 2.0 + u(0.8), 2.0 + u(0.8)],
                r: 0.2 + 0.5 * u(1.0).abs(),
            });
            if trial % 2 == 1 {
                let w = trial % 12 / 2;
                c[3] = Corner::Wall { x: walls[w].0, w };
                // Pull the grains near that wall so the clip acts.
                let (a, at, _) = domain.wall(w);
                for k in 0..3 {
                    if let Corner::Grain { x, .. } = &mut c[k] {
                        x[a] = at + 0.5 * (x[a] - at) * 0.5;
                    }
                }
            }
            let v: [V3; 4] = std::array::from_fn(|k| match c[k] {
                Corner::Grain { .. } => [u(1.0), u(1.0), u(1.0)],
                Corner::Wall { .. } => [0.0; 3],
            });
            let (rate, fd) = check(c, v, &planes);
            assert!(
                (rate - fd).abs() < 1e-5 * (1.0 + fd.abs()),
                "trial {trial}: rate {rate} vs finite difference {fd}"
            );
        }
    }

    #[test]
    fn a_rigid_translation_changes_no_interior_volume() {
        let planes = BoxDomain {
            lo: [-10.0; 3],
            hi: [10.0; 3],
        }
        .planes();
        let g = |x: V3, r: f64| Corner::Grain { x, r };
        let c = [
            g([0.0, 0.0, 0.0], 0.5),
            g([1.0, 0.1, 0.0], 0.4),
            g([0.2, 1.1, 0.1], 0.45),
            g([0.3, 0.2, 0.9], 0.5),
        ];
        let rate = fluid_volume_rate(c, [[0.3, -0.2, 0.7]; 4], &planes);
        assert!(rate.abs() < 1e-14, "{rate}");
        assert!(tet_volume_rate(c, [[0.3, -0.2, 0.7]; 4], &planes).abs() < 1e-14);
        // A uniform expansion v = ε̇ x grows the tetrahedron at 3ε̇ V_tet and the sectors not
        // at all (the angles are unchanged), so dV_f/dt = 3ε̇ V_tet.
        let x = c.map(|c| c.x());
        let v = x.map(|x| scale(x, 0.01));
        let vt = dot(sub(x[1], x[0]), cross(sub(x[2], x[0]), sub(x[3], x[0]))).abs() / 6.0;
        let rate = fluid_volume_rate(c, v, &planes);
        assert!((rate - 0.03 * vt).abs() < 1e-15, "{rate} vs {}", 0.03 * vt);
        assert!((tet_volume_rate(c, v, &planes) - 0.03 * vt).abs() < 1e-15);
    }

    /// The sectors' part moves solid between the pores around a grain: over the tetrahedra of
    /// a closed fan around grain 0 (an octahedron cut into eight from a point inside), the
    /// fluid-volume rates and the tetrahedron rates add up to the same total.
    #[test]
    fn the_sector_rates_cancel_around_a_grain() {
        let planes = BoxDomain {
            lo: [-10.0; 3],
            hi: [10.0; 3],
        }
        .planes();
        let g = |x: V3, r: f64| Corner::Grain { x, r };
        let o = [0.05, -0.03, 0.02];
        let ring = [
            [1.0, 0.1, 0.0],
            [0.0, 1.1, 0.1],
            [-1.0, 0.0, -0.1],
            [0.1, -1.0, 0.0],
        ];
        let (top, bottom) = ([0.0, 0.1, 1.2], [0.1, 0.0, -0.9]);
        let mut rng = Rng::new(3);
        let mut vel = || [0, 1, 2].map(|_| 2.0 * rng.uniform() - 1.0);
        let (vo, vr, vt, vb) = (vel(), [vel(), vel(), vel(), vel()], vel(), vel());
        // Only grain 0 has a radius: its fan is closed (Σ Ω = 4π), so its sectors' rates
        // cancel over the eight tetrahedra.
        let (mut fluid0, mut tet0) = (0.0, 0.0);
        for k in 0..4 {
            let l = (k + 1) % 4;
            for (apex, va) in [(top, vt), (bottom, vb)] {
                let c = [g(o, 0.45), g(ring[k], 0.0), g(ring[l], 0.0), g(apex, 0.0)];
                let v = [vo, vr[k], vr[l], va];
                fluid0 += fluid_volume_rate(c, v, &planes);
                tet0 += tet_volume_rate(c, v, &planes);
            }
        }
        assert!(
            (fluid0 - tet0).abs() < 1e-13 * tet0.abs().max(1.0),
            "{fluid0} vs {tet0}"
        );
    }
}
