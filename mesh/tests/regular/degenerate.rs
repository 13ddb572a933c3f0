//! Degenerate inputs: lattices (massively cospherical and coplanar), exact spheres, duplicates,
//! flat sets, swallowed spheres, huge virtual wall spheres — each a valid triangulation (same
//! validator) or the error it must be.

use crate::support::{hull_volume, validate, Rng};
use rheocal_mesh::{regular_triangulation, MeshError};

fn lattice(k: usize, h: f64) -> Vec<[f64; 3]> {
    let mut p = Vec::new();
    for i in 0..k {
        for j in 0..k {
            for l in 0..k {
                p.push([i as f64 * h, j as f64 * h, l as f64 * h]);
            }
        }
    }
    p
}

/// Triangulates, validates, and (up to 64 points: the brute-force hull is O(n⁴)) compares the
/// cells' volume with the hull's.
fn check(p: &[[f64; 3]], w: &[f64], what: &str) -> rheocal_mesh::Triangulation {
    let t = regular_triangulation(p, w).unwrap_or_else(|e| panic!("{what}: {e}"));
    let r = validate(p, w, &t).unwrap_or_else(|e| panic!("{what}: {e}"));
    if p.len() <= 64 {
        let v = hull_volume(p);
        assert!(
            (r.volume - v).abs() <= 1e-12 * v,
            "{what}: cells {} vs hull {v}",
            r.volume
        );
    } else {
        let v: f64 = (0..3)
            .map(|k| {
                let (lo, hi) = p
                    .iter()
                    .fold((f64::MAX, f64::MIN), |(l, h), q| (l.min(q[k]), h.max(q[k])));
                hi - lo
            })
            .product();
        // A lattice's hull is its bounding box.
        if what.starts_with("lattice") || what.starts_with("weighted lattice") {
            assert!(
                (r.volume - v).abs() <= 1e-12 * v,
                "{what}: cells {} vs box {v}",
                r.volume
            );
        }
    }
    t
}

#[test]
fn cubic_lattices_with_equal_weights() {
    for k in 2..=5 {
        let p = lattice(k, 1.0);
        for w0 in [0.0, 0.2] {
            let t = check(&p, &vec![w0; p.len()], &format!("lattice {k}³, w = {w0}"));
            assert!(t.hidden.is_empty(), "equal weights hide no lattice point");
            // Each unit cube is cut into cells of total volume 1 (checked by the hull volume);
            // at least 5 cells per cube (the minimum triangulation of a cube).
            assert!(t.tets.len() >= 5 * (k - 1).pow(3));
            // The hull is the box: each unit square of its surface split into two triangles.
            let r = validate(&p, &vec![w0; p.len()], &t).unwrap();
            assert_eq!(r.hull_faces, 12 * (k - 1).pow(2));
        }
    }
}

#[test]
fn lattice_with_two_discrete_weights_has_exact_weighted_ties() {
    // Weights from {0, 0.25} on a lattice: many exactly zero power tests with weights.
    let p = lattice(5, 1.0);
    let w: Vec<f64> = (0..p.len())
        .map(|i| if (i * 7) % 3 == 0 { 0.25 } else { 0.0 })
        .collect();
    check(&p, &w, "weighted lattice");
    // A lattice with one big weight in the middle hides its neighbours.
    let mut w = vec![0.0; p.len()];
    w[62] = 2.5; // (2,2,2): power 1 − 2.5 < 0 at the six face neighbours
    let t = check(&p, &w, "lattice with a heavy centre");
    assert_eq!(t.hidden.len(), 6);
    for nb in [37, 87, 57, 67, 61, 63] {
        assert!(
            t.hidden.contains(&nb),
            "face neighbour {nb} of the heavy point is hidden"
        );
    }
}

#[test]
fn exactly_cospherical_integer_points() {
    // All integer points with x² + y² + z² = 25 (30 of them), with and without the centre,
    // and scaled by 2^30 (exact) to check the large magnitudes of virtual wall spheres.
    let mut p = Vec::new();
    for x in -5i32..=5 {
        for y in -5i32..=5 {
            for z in -5i32..=5 {
                if x * x + y * y + z * z == 25 {
                    p.push([x as f64, y as f64, z as f64]);
                }
            }
        }
    }
    assert_eq!(p.len(), 30);
    check(&p, &vec![0.0; p.len()], "sphere");
    let big: Vec<[f64; 3]> = p.iter().map(|q| q.map(|c| c * 2f64.powi(30))).collect();
    check(&big, &vec![1e10; p.len()], "sphere × 2^30");
    let mut with_centre = p.clone();
    with_centre.push([0.0; 3]);
    check(
        &with_centre,
        &vec![1.0; with_centre.len()],
        "sphere + centre",
    );
}

#[test]
fn duplicated_points_keep_one_the_heaviest() {
    let mut rng = Rng(9);
    let mut p: Vec<[f64; 3]> = (0..40).map(|_| rng.point()).collect();
    let mut w: Vec<f64> = (0..40).map(|_| 0.001 * rng.f()).collect();
    for i in 0..15 {
        p.push(p[i]);
        w.push(if i % 2 == 0 { w[i] } else { w[i] * 2.0 });
    }
    p.push(p[0]);
    w.push(w[0]);
    let t = check(&p, &w, "duplicates");
    // Equal weights: the first copy stays; doubled weights: the heavier (later) copy stays.
    for i in 0..15 {
        let (kept, gone) = if i % 2 == 0 { (i, 40 + i) } else { (40 + i, i) };
        let kept_hidden = t.hidden.binary_search(&(kept as u32)).is_ok();
        if !kept_hidden {
            assert!(
                t.hidden.binary_search(&(gone as u32)).is_ok(),
                "copy {gone} hidden"
            );
        }
    }
    assert!(
        t.hidden.binary_search(&55).is_ok(),
        "the third copy of point 0 is hidden"
    );
}

#[test]
fn flat_and_tiny_inputs_are_errors() {
    let plane: Vec<[f64; 3]> = lattice(4, 1.0)
        .into_iter()
        .filter(|q| q[2] == 0.0)
        .collect();
    assert_eq!(
        regular_triangulation(&plane, &vec![0.0; plane.len()]),
        Err(MeshError::Flat)
    );
    // A tilted plane x + y + z = 3 of integer points.
    let tilted: Vec<[f64; 3]> = lattice(4, 1.0)
        .into_iter()
        .filter(|q| q[0] + q[1] + q[2] == 3.0)
        .collect();
    assert!(tilted.len() >= 4);
    assert_eq!(
        regular_triangulation(&tilted, &vec![0.0; tilted.len()]),
        Err(MeshError::Flat)
    );
    let line: Vec<[f64; 3]> = (0..10).map(|i| [i as f64, 2.0 * i as f64, 0.5]).collect();
    assert_eq!(
        regular_triangulation(&line, &[0.0; 10]),
        Err(MeshError::Flat)
    );
    assert_eq!(
        regular_triangulation(&[[1.0; 3]; 6], &[0.0; 6]),
        Err(MeshError::Flat)
    );
    assert_eq!(
        regular_triangulation(&[[0.0; 3]; 3], &[0.0; 3]),
        Err(MeshError::TooFewPoints { n: 3 })
    );
    let mut p = lattice(2, 1.0);
    p[5][1] = f64::NAN;
    assert_eq!(
        regular_triangulation(&p, &[0.0; 8]),
        Err(MeshError::NonFinite { index: 5 })
    );
    let mut w = [0.0; 8];
    w[2] = f64::INFINITY;
    let p = lattice(2, 1.0);
    assert_eq!(
        regular_triangulation(&p, &w),
        Err(MeshError::NonFinite { index: 2 })
    );
    assert_eq!(
        regular_triangulation(&p, &[0.0; 7]),
        Err(MeshError::WeightCount {
            centres: 8,
            weights: 7
        })
    );
    assert_eq!(
        MeshError::Flat.to_string(),
        "all points are coplanar: no tetrahedron (the packing is flat)"
    );
}

#[test]
fn a_sphere_swallowed_by_a_huge_neighbour_is_hidden() {
    let mut rng = Rng(3);
    let mut p: Vec<[f64; 3]> = (0..30)
        .map(|_| {
            [
                4.0 * rng.f() - 2.0,
                4.0 * rng.f() - 2.0,
                4.0 * rng.f() - 2.0,
            ]
        })
        .collect();
    let mut w: Vec<f64> = vec![0.01; 30];
    // A sphere of radius 1.5 at the origin and a small one inside it.
    p.push([0.0; 3]);
    w.push(2.25);
    p.push([0.3, 0.2, -0.1]);
    w.push(0.01);
    let t = check(&p, &w, "swallowed sphere");
    assert!(t.hidden.contains(&31));
    assert!(!t.hidden.contains(&30));
}

#[test]
fn grains_with_six_virtual_wall_spheres_of_radius_1e6() {
    // Yade's boundary spheres: a huge sphere behind each face of the box, tangent to it.
    let mut rng = Rng(11);
    let n = 300;
    let mut p: Vec<[f64; 3]> = (0..n).map(|_| rng.point()).collect();
    let mut w: Vec<f64> = (0..n)
        .map(|_| (0.05 * (0.9 + 0.2 * rng.f())).powi(2))
        .collect();
    let big = 1e6;
    for axis in 0..3 {
        for side in [-1.0, 1.0] {
            let mut c = [0.5; 3];
            c[axis] = 0.5 + side * (0.5 + big);
            p.push(c);
            w.push(big * big);
        }
    }
    let t = regular_triangulation(&p, &w).unwrap();
    validate(&p, &w, &t).unwrap();
    for v in n as u32..n as u32 + 6 {
        assert!(!t.hidden.contains(&v), "wall sphere {v} is a vertex");
    }
}
