//! The predicates on near-degenerate inputs, where plain floating point gets the sign wrong:
//! the filtered-exact predicates agree with an independent integer (i128) evaluation.

use rheocal_mesh::predicates::{orient3d, power_side, WPoint};

const U: f64 = 1.0 / (1u64 << 53) as f64;

/// The naive floating-point det[b − a; c − a; d − a].
fn naive_orient(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> f64 {
    let s = |p: [f64; 3]| [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
    let (u, v, w) = (s(b), s(c), s(d));
    u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
        + u[2] * (v[0] * w[1] - v[1] * w[0])
}

#[test]
fn orientation_of_nearly_collinear_points_is_exact() {
    // a = (0.5 + i·2⁻⁵³, 0.5 + j·2⁻⁵³, 0) nearly on the line through b = (12, 12, 0) and
    // c = (24, 24, 0); d has z = 1, so orient3d(a,b,c,d) = orient2d_xy(a,b,c), which is an
    // integer in units of 2⁻⁵³·2⁻⁵³ computed exactly in i128.
    let (b, c, d) = ([12.0, 12.0, 0.0], [24.0, 24.0, 0.0], [0.37, 0.71, 1.0]);
    let scale = (1u64 << 53) as f64;
    let mut naive_wrong = 0;
    for i in 0..64 {
        for j in 0..64 {
            let a = [0.5 + i as f64 * U, 0.5 + j as f64 * U, 0.0];
            let q = |x: f64| (x * scale) as i128;
            let (ax, ay, bx, by, cx, cy) = (q(a[0]), q(a[1]), q(b[0]), q(b[1]), q(c[0]), q(c[1]));
            let exact = ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)).signum() as i32;
            assert_eq!(orient3d(&a, &b, &c, &d), exact, "i={i} j={j}");
            if naive_orient(a, b, c, d).signum() as i32 != exact
                || exact == 0 && naive_orient(a, b, c, d) != 0.0
            {
                naive_wrong += 1;
            }
        }
    }
    assert!(
        naive_wrong > 100,
        "plain f64 must be fooled here ({naive_wrong} wrong)"
    );
}

/// The naive floating-point lifted determinant (translated to e), unweighted part only plus
/// the weights, in the same form as the filter.
fn naive_power(q: &[WPoint; 4], e: &WPoint) -> f64 {
    let r: Vec<[f64; 4]> = q
        .iter()
        .map(|v| {
            let d = [v.p[0] - e.p[0], v.p[1] - e.p[1], v.p[2] - e.p[2]];
            [
                d[0],
                d[1],
                d[2],
                d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - v.w + e.w,
            ]
        })
        .collect();
    let det3 = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0])
    };
    let xyz = |i: usize| [r[i][0], r[i][1], r[i][2]];
    -r[0][3] * det3(xyz(1), xyz(2), xyz(3)) + r[1][3] * det3(xyz(0), xyz(2), xyz(3))
        - r[2][3] * det3(xyz(0), xyz(1), xyz(3))
        + r[3][3] * det3(xyz(0), xyz(1), xyz(2))
}

#[test]
fn power_test_near_a_sphere_is_exact_at_any_scale() {
    // a..d on the unit sphere, every weight W: the orthosphere is centred at 0 and e conflicts
    // iff |e|² < 1, exactly. e = (x0 + i·2⁻⁵³, y0 + j·2⁻⁵³, 0) near the
    // unit circle; |e|² − 1 is an integer in units of 2⁻¹⁰⁶ computed in i128. The same at
    // scale 2⁴⁰ (weights × 2⁸⁰), the magnitude of virtual wall spheres.
    for (scale_exp, weight) in [(0, 0.0), (0, 0.25), (40, 0.25)] {
        let s = 2f64.powi(scale_exp);
        let wq = weight * s * s;
        let pt = |p: [f64; 3], index: u32| WPoint {
            p: p.map(|c| c * s),
            w: wq,
            index,
        };
        let q = [
            pt([1.0, 0.0, 0.0], 0),
            pt([0.0, 1.0, 0.0], 1),
            pt([0.0, 0.0, 1.0], 2),
            pt([-1.0, 0.0, 0.0], 3),
        ];
        let mut q = q;
        if orient3d(&q[0].p, &q[1].p, &q[2].p, &q[3].p) < 0 {
            q.swap(0, 1);
        }
        let (x0, y0) = (0.6, 0.8);
        let mut naive_wrong = 0;
        for i in -32i64..32 {
            for j in -32i64..32 {
                let e = pt([x0 + i as f64 * U, y0 + j as f64 * U, 0.0], 9);
                // All weights equal W: the orthosphere is centred at 0 with R² = s²(1 − W), so
                // the power of e is s²|e|² − W s² − R² = s²(|e|² − 1).
                let m = |x: f64| (x * (1u64 << 53) as f64) as i128;
                let ex = m(x0 + i as f64 * U);
                let ey = m(y0 + j as f64 * U);
                let excess = ex * ex + ey * ey - (1i128 << 106);
                let exact = if excess < 0 { 1 } else { -1 }; // zero: ties perturbed
                if excess != 0 {
                    assert_eq!(power_side(&q, &e), exact, "scale 2^{scale_exp} i={i} j={j}");
                    let naive = naive_power(&q, &e);
                    if (naive < 0.0) != (exact > 0) || naive == 0.0 {
                        naive_wrong += 1;
                    }
                }
            }
        }
        assert!(
            naive_wrong > 20,
            "plain f64 fooled at scale 2^{scale_exp}: {naive_wrong}"
        );
    }
}
