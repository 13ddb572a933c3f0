//! Robust geometric predicates: orientation and the power (weighted in-sphere) test, each a
//! floating-point evaluation with a semi-static error bound, an exact fallback in expansion
//! arithmetic when the bound cannot certify the sign, and a symbolic perturbation of the
//! weights that breaks exact ties (cospherical, cocircular points) consistently.
//!
//! Conventions (used throughout the crate):
//! * `orient3d(a, b, c, d)` = sign of det[b − a; c − a; d − a] = sign of 6 × the signed volume
//!   of the tetrahedron abcd (right-handed: positive when d is on the side of abc from which
//!   a, b, c turn counter-clockwise). Output tetrahedra have `orient3d > 0`.
//! * Lift of a weighted point: l = |p|² − w. The power test is the sign of the 5×5 determinant
//!   with rows [x, y, z, l, 1] (Edelsbrunner's lifting map): point e lies inside the power sphere
//!   (orthosphere) of the positively oriented tetrahedron abcd — power distance < 0, "in
//!   conflict" — when that determinant is negative.
//! * Symbolic perturbation: weight w_i is raised by ε^(2^i)-like infinitesimals, larger for a
//!   smaller input index. The determinant is linear in the lifts, so the perturbed sign is the
//!   sign of the first non-zero cofactor (an orientation of the other four points) in index
//!   order: a consistent regular triangulation of the perturbed weights, never a tie.
//!
//! Error bounds follow Higham's running-error analysis of a +,−,× circuit: the computed value
//! differs from the exact one by at most γ_k × (the same circuit on absolute values), γ_k ≈ kε
//! with k the error order of the circuit (sums add one, products add the orders plus one; the
//! first differences of exact inputs count one). Exact for any finite doubles as long as no
//! intermediate product overflows or underflows (see `expansion`).

use crate::expansion::Expansion;

/// Unit roundoff of f64, 2⁻⁵³.
const EPS: f64 = f64::EPSILON * 0.5;
/// Filter of `orient3d`: error order 8 (differences 1, 2×2 minors 4, × z 6, two sums 8), one
/// spare for the rounding of the bound itself.
const ORIENT3D_BOUND: f64 = 9.0 * EPS;
/// Filter of `orient2d`: error order 4 (differences 1, products 3, difference 4), one spare.
const ORIENT2D_BOUND: f64 = 5.0 * EPS;
/// Filter of the power test: error order 17 (2×2 minors 4, 3×3 minors 8, lifts 6, lift × minor
/// 15, two balanced sums 17), with spare for the rounding of the bound itself.
const POWER_BOUND: f64 = 19.0 * EPS;

/// A weighted point as the predicates see it: position, weight (r²), and the index that orders
/// the symbolic perturbation (smaller index ⇒ larger perturbed weight).
#[derive(Clone, Copy, Debug)]
pub struct WPoint {
    pub p: [f64; 3],
    pub w: f64,
    pub index: u32,
}

/// Shewchuk's orientation S(a,b,c,d) = det[a − d; b − d; c − d] = −orient3d: floating point
/// when the bound certifies it, exact otherwise.
#[inline]
fn shewchuk_orient3d(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3], d: &[f64; 3]) -> i32 {
    let (adx, ady, adz) = (a[0] - d[0], a[1] - d[1], a[2] - d[2]);
    let (bdx, bdy, bdz) = (b[0] - d[0], b[1] - d[1], b[2] - d[2]);
    let (cdx, cdy, cdz) = (c[0] - d[0], c[1] - d[1], c[2] - d[2]);
    let bdxcdy = bdx * cdy;
    let cdxbdy = cdx * bdy;
    let cdxady = cdx * ady;
    let adxcdy = adx * cdy;
    let adxbdy = adx * bdy;
    let bdxady = bdx * ady;
    let det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
    let perm = (bdxcdy.abs() + cdxbdy.abs()) * adz.abs()
        + (cdxady.abs() + adxcdy.abs()) * bdz.abs()
        + (adxbdy.abs() + bdxady.abs()) * cdz.abs();
    let bound = ORIENT3D_BOUND * perm;
    if det > bound {
        1
    } else if det < -bound {
        -1
    } else {
        shewchuk_orient3d_exact(a, b, c, d)
    }
}

/// The exact sign of det[a − d; b − d; c − d].
pub(crate) fn shewchuk_orient3d_exact(
    a: &[f64; 3],
    b: &[f64; 3],
    c: &[f64; 3],
    d: &[f64; 3],
) -> i32 {
    let r = |p: &[f64; 3]| {
        [
            Expansion::diff(p[0], d[0]),
            Expansion::diff(p[1], d[1]),
            Expansion::diff(p[2], d[2]),
        ]
    };
    det3_exact(&r(a), &r(b), &r(c)).sign()
}

/// det of three rows of exact numbers, expanded along the last column.
fn det3_exact(p: &[Expansion; 3], q: &[Expansion; 3], r: &[Expansion; 3]) -> Expansion {
    let m = |u: &[Expansion; 3], v: &[Expansion; 3]| u[0].mul(&v[1]).sub(&v[0].mul(&u[1]));
    p[2].mul(&m(q, r))
        .sub(&q[2].mul(&m(p, r)))
        .add(&r[2].mul(&m(p, q)))
}

/// Sign of 6 × the signed volume of abcd, det[b − a; c − a; d − a] (exact).
#[inline]
pub fn orient3d(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3], d: &[f64; 3]) -> i32 {
    -shewchuk_orient3d(a, b, c, d)
}

/// The exact sign of the 2-D orientation det[a − c; b − c] of the projections onto axes
/// (`u`, `v`): positive when a, b, c turn counter-clockwise in that plane.
pub fn orient2d(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3], u: usize, v: usize) -> i32 {
    let left = (a[u] - c[u]) * (b[v] - c[v]);
    let right = (a[v] - c[v]) * (b[u] - c[u]);
    let det = left - right;
    let bound = ORIENT2D_BOUND * (left.abs() + right.abs());
    if det > bound {
        return 1;
    }
    if det < -bound {
        return -1;
    }
    let l = Expansion::diff(a[u], c[u]).mul(&Expansion::diff(b[v], c[v]));
    let r = Expansion::diff(a[v], c[v]).mul(&Expansion::diff(b[u], c[u]));
    l.sub(&r).sign()
}

/// Sign of the unperturbed lifted determinant det4[[i − e, |i − e|² − w_i + w_e]] over the rows
/// i = a, b, c, d (equal to the 5×5 lifted determinant with rows [x, y, z, |x|² − w, 1]).
pub fn power_det_sign(q: &[WPoint; 4], e: &WPoint) -> i32 {
    let mut x = [0.0; 4];
    let mut y = [0.0; 4];
    let mut z = [0.0; 4];
    let mut l = [0.0; 4];
    let mut la = [0.0; 4];
    for i in 0..4 {
        x[i] = q[i].p[0] - e.p[0];
        y[i] = q[i].p[1] - e.p[1];
        z[i] = q[i].p[2] - e.p[2];
        let sq = x[i] * x[i] + y[i] * y[i] + z[i] * z[i];
        let dw = q[i].w - e.w;
        l[i] = sq - dw;
        la[i] = sq + dw.abs();
    }
    let xy = |i: usize, j: usize| x[i] * y[j] - x[j] * y[i];
    let xya = |i: usize, j: usize| (x[i] * y[j]).abs() + (x[j] * y[i]).abs();
    let (m01, m02, m03, m12, m13, m23) =
        (xy(0, 1), xy(0, 2), xy(0, 3), xy(1, 2), xy(1, 3), xy(2, 3));
    let (a01, a02, a03, a12, a13, a23) = (
        xya(0, 1),
        xya(0, 2),
        xya(0, 3),
        xya(1, 2),
        xya(1, 3),
        xya(2, 3),
    );
    let za: [f64; 4] = [z[0].abs(), z[1].abs(), z[2].abs(), z[3].abs()];
    let c0 = z[1] * m23 - z[2] * m13 + z[3] * m12;
    let c1 = z[0] * m23 - z[2] * m03 + z[3] * m02;
    let c2 = z[0] * m13 - z[1] * m03 + z[3] * m01;
    let c3 = z[0] * m12 - z[1] * m02 + z[2] * m01;
    let p0 = za[1] * a23 + za[2] * a13 + za[3] * a12;
    let p1 = za[0] * a23 + za[2] * a03 + za[3] * a02;
    let p2 = za[0] * a13 + za[1] * a03 + za[3] * a01;
    let p3 = za[0] * a12 + za[1] * a02 + za[2] * a01;
    let det = (l[1] * c1 - l[0] * c0) + (l[3] * c3 - l[2] * c2);
    let perm = (la[1] * p1 + la[0] * p0) + (la[3] * p3 + la[2] * p2);
    let bound = POWER_BOUND * perm;
    if det > bound {
        1
    } else if det < -bound {
        -1
    } else {
        power_det_exact(q, e).sign()
    }
}

/// The exact lifted determinant (see `power_det_sign`).
pub(crate) fn power_det_exact(q: &[WPoint; 4], e: &WPoint) -> Expansion {
    let rows: Vec<[Expansion; 4]> = q
        .iter()
        .map(|v| {
            let x = Expansion::diff(v.p[0], e.p[0]);
            let y = Expansion::diff(v.p[1], e.p[1]);
            let z = Expansion::diff(v.p[2], e.p[2]);
            let l = x
                .mul(&x)
                .add(&y.mul(&y))
                .add(&z.mul(&z))
                .sub(&Expansion::diff(v.w, e.w));
            [x, y, z, l]
        })
        .collect();
    // Expansion along the lift column: Σ_i (−1)^(i+3) l_i det3(other rows' x, y, z).
    let mut acc = Expansion::default();
    for i in 0..4 {
        let o: Vec<&[Expansion; 4]> = (0..4).filter(|&k| k != i).map(|k| &rows[k]).collect();
        let xyz = |r: &[Expansion; 4]| [r[0].clone(), r[1].clone(), r[2].clone()];
        let minor = det3_exact(&xyz(o[0]), &xyz(o[1]), &xyz(o[2]));
        let term = rows[i][3].mul(&minor);
        acc = if (i + 3) % 2 == 0 {
            acc.add(&term)
        } else {
            acc.sub(&term)
        };
    }
    acc
}

/// Is `e` in conflict with (strictly inside the power sphere of) the tetrahedron abcd, which
/// must be positively oriented (`orient3d > 0`)? Never a tie: exact zeros are broken by the
/// symbolic perturbation of the weights. Returns +1 (conflict) or −1 (no conflict).
pub fn power_side(q: &[WPoint; 4], e: &WPoint) -> i32 {
    let mut s = power_det_sign(q, e);
    if s == 0 {
        s = perturbed_power_sign(q, e);
    }
    // S(abcd) = −orient3d < 0 for a positive tetrahedron: conflict ⟺ det · S > 0 ⟺ det < 0.
    -s
}

/// The sign of the perturbed 5×5 lifted determinant when the plain one is exactly zero:
/// lifts l_i → l_i − ε_i, so det(ε) = det − Σ_i ε_i C_i with C_i = (−1)^(i+3) S(others)
/// (0-based row i, S the 4×4 [x, y, z, 1] determinant = Shewchuk's orientation). The first
/// non-zero cofactor in perturbation order decides: sign = (−1)^i S(others_i).
fn perturbed_power_sign(q: &[WPoint; 4], e: &WPoint) -> i32 {
    let rows = [q[0], q[1], q[2], q[3], *e];
    let mut order = [0usize, 1, 2, 3, 4];
    order.sort_by_key(|&i| rows[i].index);
    for &i in &order {
        let o: Vec<&[f64; 3]> = (0..5).filter(|&k| k != i).map(|k| &rows[k].p).collect();
        let s = shewchuk_orient3d(o[0], o[1], o[2], o[3]);
        if s != 0 {
            return if i % 2 == 0 { s } else { -s };
        }
    }
    // Unreachable for a non-degenerate tetrahedron abcd (the cofactor of e is its orientation).
    0
}

/// The power test of `p` against the power circle of the triangle abc when p is exactly
/// coplanar with abc (the hull face of an infinite cell seen edge-on). Exact, perturbed like
/// `power_side`; +1 if p is inside the power circle (conflict), −1 otherwise. abc must not be
/// collinear.
pub fn coplanar_power_side(t: &[WPoint; 3], p: &WPoint) -> i32 {
    let (u, v) = projection_axes(&t[0].p, &t[1].p, &t[2].p);
    let o_abc = orient2d(&t[0].p, &t[1].p, &t[2].p, u, v);
    // Rows (u_i − u_p, v_i − v_p, |i − p|² − w_i + w_p): the 4×4 [u, v, l, 1] determinant with
    // the 3-D lift; the linear part of the translated lift drops out because all four points lie
    // in one plane through p.
    let rows: Vec<[Expansion; 3]> = t
        .iter()
        .map(|q| {
            let d: Vec<Expansion> = (0..3).map(|k| Expansion::diff(q.p[k], p.p[k])).collect();
            let l = d[0]
                .mul(&d[0])
                .add(&d[1].mul(&d[1]))
                .add(&d[2].mul(&d[2]))
                .sub(&Expansion::diff(q.w, p.w));
            [d[u].clone(), d[v].clone(), l]
        })
        .collect();
    let mut s = det3_exact(&rows[0], &rows[1], &rows[2]).sign();
    if s == 0 {
        // det(ε) = det − Σ ε_i (−1)^(i+2) O2(others): first non-zero gives (−1)^(i+1) O2.
        let pts = [t[0], t[1], t[2], *p];
        let mut order = [0usize, 1, 2, 3];
        order.sort_by_key(|&i| pts[i].index);
        for &i in &order {
            let o: Vec<&[f64; 3]> = (0..4).filter(|&k| k != i).map(|k| &pts[k].p).collect();
            let s2 = orient2d(o[0], o[1], o[2], u, v);
            if s2 != 0 {
                s = if i % 2 == 1 { s2 } else { -s2 };
                break;
            }
        }
    }
    // Inside the power circle ⟺ det · O2(abc) > 0.
    s * o_abc
}

/// Two coordinate axes on which the triangle abc projects to a non-degenerate triangle: drop the
/// axis of the largest normal component (checked exactly; the others are tried if it fails).
fn projection_axes(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3]) -> (usize, usize) {
    let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        (e1[1] * e2[2] - e1[2] * e2[1]).abs(),
        (e1[2] * e2[0] - e1[0] * e2[2]).abs(),
        (e1[0] * e2[1] - e1[1] * e2[0]).abs(),
    ];
    let mut drops = [0usize, 1, 2];
    drops.sort_by(|&i, &j| n[j].total_cmp(&n[i]));
    for &k in &drops {
        let (u, v) = ((k + 1) % 3, (k + 2) % 3);
        if orient2d(a, b, c, u, v) != 0 {
            return (u, v);
        }
    }
    (0, 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wp(p: [f64; 3], w: f64, index: u32) -> WPoint {
        WPoint { p, w, index }
    }

    #[test]
    fn orientation_convention_is_right_handed() {
        let o = [0.0; 3];
        assert_eq!(
            orient3d(&o, &[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0], &[0.0, 0.0, 1.0]),
            1
        );
        assert_eq!(
            orient3d(&o, &[0.0, 1.0, 0.0], &[1.0, 0.0, 0.0], &[0.0, 0.0, 1.0]),
            -1
        );
        assert_eq!(
            orient3d(&o, &[1.0, 0.0, 0.0], &[2.0, 0.0, 0.0], &[0.0, 0.0, 1.0]),
            0
        );
    }

    #[test]
    fn power_side_sees_centre_inside_and_far_point_outside() {
        let t = [
            wp([0.0, 0.0, 0.0], 0.0, 0),
            wp([1.0, 0.0, 0.0], 0.0, 1),
            wp([0.0, 1.0, 0.0], 0.0, 2),
            wp([0.0, 0.0, 1.0], 0.0, 3),
        ];
        assert_eq!(power_side(&t, &wp([0.25, 0.25, 0.25], 0.0, 4)), 1);
        assert_eq!(power_side(&t, &wp([3.0, 3.0, 3.0], 0.0, 4)), -1);
        // A heavy point far away still conflicts: power distance |e − c|² − R² − w_e < 0.
        assert_eq!(power_side(&t, &wp([3.0, 3.0, 3.0], 100.0, 4)), 1);
        // Heavy tetrahedron vertices enlarge the orthosphere.
        let mut heavy = t;
        heavy[0].w = 30.0;
        assert_eq!(power_side(&heavy, &wp([3.0, 3.0, 3.0], 0.0, 4)), 1);
    }

    #[test]
    fn cube_corner_is_exactly_cospherical_and_the_perturbation_decides_consistently() {
        // The 8th corner of the unit cube lies on the circumsphere of any 4 others.
        let t = [
            wp([0.0, 0.0, 0.0], 0.0, 0),
            wp([1.0, 0.0, 0.0], 0.0, 1),
            wp([0.0, 1.0, 0.0], 0.0, 2),
            wp([0.0, 0.0, 1.0], 0.0, 3),
        ];
        let e = wp([1.0, 1.0, 1.0], 0.0, 7);
        assert_eq!(power_det_sign(&t, &e), 0);
        // e has the largest index, so the smallest perturbation; the cofactor of row 0 (index 0,
        // the largest weight increase) decides: raising w_0 pushes the sphere through b, c, d
        // off the origin, so its far cap swells over e: conflict.
        assert_eq!(power_side(&t, &e), 1);
        // The same with b = (1, 0, 0) weighing most: e and b lie on the same side of the face
        // acd (the plane x = 0), so the sphere shrinks away from e: no conflict.
        let mut tb = t;
        tb[0].index = 5;
        tb[1].index = 0;
        assert_eq!(power_side(&tb, &e), -1);
        // With e given the smallest index, its own weight increase decides: conflict.
        assert_eq!(power_side(&t, &wp([1.0, 1.0, 1.0], 0.0, 0)), 1);
    }

    #[test]
    fn perturbed_sign_is_the_limit_of_small_real_weight_increases() {
        // Replace the infinitesimals by real, rapidly decreasing weight increases and compare.
        let base = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 1.0, 1.0],
        ];
        for perm in 0..120usize {
            // A permutation of the indices 0..5 (the perturbation order).
            let mut idx = [0u32, 1, 2, 3, 4];
            let mut k = perm;
            for i in (1..5).rev() {
                idx.swap(i, k % (i + 1));
                k /= i + 1;
            }
            let pts: Vec<WPoint> = (0..5).map(|i| wp(base[i], 0.0, idx[i])).collect();
            let sym = power_side(&[pts[0], pts[1], pts[2], pts[3]], &pts[4]);
            let real: Vec<WPoint> = pts
                .iter()
                .map(|q| wp(q.p, 1e-3f64.powi(q.index as i32 + 1), q.index))
                .collect();
            let num = power_side(&[real[0], real[1], real[2], real[3]], &real[4]);
            assert_eq!(sym, num, "perturbation order {idx:?}");
        }
    }

    #[test]
    fn coplanar_test_matches_the_3d_test_against_a_tetrahedron_on_that_face() {
        // p coplanar with abc (z = 0): its 2-D power-circle test equals the 3-D power test
        // against abcd for any apex d, perturbation included.
        let a = wp([0.0, 0.0, 0.0], 0.0, 0);
        let b = wp([2.0, 0.0, 0.0], 0.1, 1);
        let c = wp([0.0, 2.0, 0.0], 0.0, 2);
        let d = wp([0.3, 0.4, 1.5], 0.2, 3);
        for (px, py, w, idx) in [
            (1.0, 1.0, 0.0, 4),
            (3.0, 3.0, 0.0, 4),
            (2.0, 2.0, 0.1, 4), // cocircular with abc: b (w=0.1) and p on the power circle
            (2.0, 2.0, 0.1, 0),
            (1.5, -1.0, 0.0, 4),
        ] {
            let p = wp([px, py, 0.0], w, idx);
            let mut q = [a, b, c, d];
            if orient3d(&q[0].p, &q[1].p, &q[2].p, &q[3].p) < 0 {
                q.swap(0, 1);
            }
            let three = power_side(&q, &p);
            let two = coplanar_power_side(&[a, b, c], &p);
            assert_eq!(two, three, "p = ({px}, {py}), w = {w}, index {idx}");
        }
    }
}
