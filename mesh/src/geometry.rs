//! Pure geometry of the pore network: the power centre (orthocentre) of a weighted
//! tetrahedron, solid angles, volumes, areas and angles. Floating point, no predicates: these
//! are measurements on the cells the exact triangulation produced.

type P = [f64; 3];

#[inline]
fn sub(a: P, b: P) -> P {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
fn dot(a: P, b: P) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
fn cross(a: P, b: P) -> P {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline]
fn norm(a: P) -> f64 {
    dot(a, a).sqrt()
}

/// The power centre of four weighted points (weights = r²): the point x with equal power
/// |x − p_i|² − w_i to all four — the orthocentre of the cell, the vertex of the power diagram
/// dual to the tetrahedron (the pore centre of PFV). Solved relative to `a` by Cramer's rule:
/// 2 (p_i − a)·(x − a) = |p_i − a|² − w_i + w_a, i = b, c, d. Non-finite for a flat tetrahedron.
#[allow(clippy::too_many_arguments)] // the brief's API: four (point, weight) pairs
pub fn power_centre(a: P, wa: f64, b: P, wb: f64, c: P, wc: f64, d: P, wd: f64) -> P {
    let (ba, ca, da) = (sub(b, a), sub(c, a), sub(d, a));
    let rb = dot(ba, ba) - wb + wa;
    let rc = dot(ca, ca) - wc + wa;
    let rd = dot(da, da) - wd + wa;
    let (cd, db, bc) = (cross(ca, da), cross(da, ba), cross(ba, ca));
    let den = 2.0 * dot(ba, cd);
    let mut x = a;
    for k in 0..3 {
        x[k] += (rb * cd[k] + rc * db[k] + rd * bc[k]) / den;
    }
    x
}

/// The power of point x with respect to the weighted point (c, w): |x − c|² − w.
#[inline]
pub fn power_distance(x: P, c: P, w: f64) -> f64 {
    let d = sub(x, c);
    dot(d, d) - w
}

/// The solid angle (steradians, in [0, 2π]) of the triangle abc seen from `apex`, by the
/// formula of Van Oosterom & Strackee (1983):
/// tan(Ω/2) = |R₁·(R₂×R₃)| / (r₁r₂r₃ + (R₁·R₂) r₃ + (R₁·R₃) r₂ + (R₂·R₃) r₁), R_i = p_i − apex.
pub fn solid_angle(apex: P, a: P, b: P, c: P) -> f64 {
    let (r1, r2, r3) = (sub(a, apex), sub(b, apex), sub(c, apex));
    let (l1, l2, l3) = (norm(r1), norm(r2), norm(r3));
    let num = dot(r1, cross(r2, r3)).abs();
    let den = l1 * l2 * l3 + dot(r1, r2) * l3 + dot(r1, r3) * l2 + dot(r2, r3) * l1;
    2.0 * crate::atan::atan2(num, den)
}

/// The signed volume of the tetrahedron abcd: (b − a)·((c − a)×(d − a))/6, positive for the
/// cells of a `Triangulation`.
#[inline]
pub fn tet_volume(a: P, b: P, c: P, d: P) -> f64 {
    dot(sub(b, a), cross(sub(c, a), sub(d, a))) / 6.0
}

/// The area vector ½ (b − a)×(c − a) of the triangle abc (normal by the right-hand rule).
#[inline]
pub fn triangle_area_vector(a: P, b: P, c: P) -> P {
    let n = cross(sub(b, a), sub(c, a));
    [0.5 * n[0], 0.5 * n[1], 0.5 * n[2]]
}

/// The area of the triangle abc.
#[inline]
pub fn triangle_area(a: P, b: P, c: P) -> f64 {
    norm(triangle_area_vector(a, b, c))
}

/// The interior angle (radians) of the triangle at vertex `at`, between the edges to b and c.
#[inline]
pub fn triangle_angle(at: P, b: P, c: P) -> f64 {
    let (u, v) = (sub(b, at), sub(c, at));
    crate::atan::atan2(norm(cross(u, v)), dot(u, v))
}

/// Yade's virtual boundary spheres for the box [lo, hi] (Chareyre et al. 2012): one sphere of
/// radius `radius` behind each face, tangent to it from outside, centred on the face's normal
/// through the box centre; order −x, +x, −y, +y, −z, +z. Returns (centre, weight = radius²).
/// A radius of 1e3–1e6 box sizes makes the walls' facets nearly planar.
pub fn boundary_spheres(lo: P, hi: P, radius: f64) -> [(P, f64); 6] {
    let mid = [
        0.5 * (lo[0] + hi[0]),
        0.5 * (lo[1] + hi[1]),
        0.5 * (lo[2] + hi[2]),
    ];
    std::array::from_fn(|i| {
        let (axis, upper) = (i / 2, i % 2 == 1);
        let mut c = mid;
        c[axis] = if upper {
            hi[axis] + radius
        } else {
            lo[axis] - radius
        };
        (c, radius * radius)
    })
}

/// The face of a tetrahedron opposite vertex slot k, as slots ordered so that the face normal
/// (right-hand rule) points out of the cell: `FACE[k]`.
pub const FACE: [[usize; 3]; 4] = [[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]];

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn power_centre_has_equal_power_to_the_four_spheres() {
        let (a, b, c, d) = (
            [0.1, 0.0, 0.2],
            [1.0, 0.1, 0.0],
            [0.2, 1.1, 0.1],
            [0.0, 0.3, 0.9],
        );
        let (wa, wb, wc, wd) = (0.04, 0.09, 0.01, 0.16);
        let x = power_centre(a, wa, b, wb, c, wc, d, wd);
        let pa = power_distance(x, a, wa);
        for (p, w) in [(b, wb), (c, wc), (d, wd)] {
            assert!((power_distance(x, p, w) - pa).abs() < 1e-14);
        }
        // Equal weights: the circumcentre of the regular corner tetrahedron is (½, ½, ½).
        let o = power_centre(
            [0.0; 3],
            0.3,
            [1.0, 0.0, 0.0],
            0.3,
            [0.0, 1.0, 0.0],
            0.3,
            [0.0, 0.0, 1.0],
            0.3,
        );
        for c in o {
            assert!((c - 0.5).abs() < 1e-15);
        }
    }

    #[test]
    fn solid_angles_of_an_octant_and_of_a_tetrahedron_sum_right() {
        // The triangle (1,0,0),(0,1,0),(0,0,1) seen from the origin spans one octant: 4π/8.
        let o = [0.0; 3];
        let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        assert!((solid_angle(o, x, y, z) - PI / 2.0).abs() < 1e-14);
        // From an interior point the four faces of a tetrahedron cover the whole sphere.
        let p = [0.2, 0.25, 0.3];
        let s = solid_angle(p, x, y, z)
            + solid_angle(p, o, y, z)
            + solid_angle(p, o, x, z)
            + solid_angle(p, o, x, y);
        assert!((s - 4.0 * PI).abs() < 1e-13);
        // A regular tetrahedron's vertex solid angle: arccos(23/27).
        let (a, b, c, d) = (
            [1.0, 1.0, 1.0],
            [1.0, -1.0, -1.0],
            [-1.0, 1.0, -1.0],
            [-1.0, -1.0, 1.0],
        );
        assert!((solid_angle(a, b, c, d) - (23.0f64 / 27.0).acos()).abs() < 1e-14);
    }

    #[test]
    fn boundary_spheres_touch_the_box_faces() {
        let (lo, hi) = ([0.0, -1.0, 2.0], [1.0, 3.0, 2.5]);
        let s = boundary_spheres(lo, hi, 1e3);
        for (i, (c, w)) in s.iter().enumerate() {
            let axis = i / 2;
            let face = if i % 2 == 1 { hi[axis] } else { lo[axis] };
            // Tangent: the distance from the centre to the face plane is the radius.
            assert!(((c[axis] - face).abs() - w.sqrt()).abs() < 1e-12);
            assert_eq!((c[axis] > face), i % 2 == 1);
        }
    }

    #[test]
    fn volume_area_angle_and_outward_faces() {
        let (a, b, c, d) = ([0.0; 3], [2.0, 0.0, 0.0], [0.0, 3.0, 0.0], [0.0, 0.0, 4.0]);
        assert!((tet_volume(a, b, c, d) - 4.0).abs() < 1e-15);
        assert!((triangle_area(a, b, c) - 3.0).abs() < 1e-15);
        assert!((triangle_angle(a, b, c) - PI / 2.0).abs() < 1e-15);
        let v = [a, b, c, d];
        let centroid = [0.5, 0.75, 1.0];
        for (k, f) in FACE.iter().enumerate() {
            let n = triangle_area_vector(v[f[0]], v[f[1]], v[f[2]]);
            let out = sub(v[f[0]], centroid);
            assert!(dot(n, out) > 0.0, "face opposite {k} points inwards");
        }
    }
}
