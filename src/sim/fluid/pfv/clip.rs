//! Convex polyhedra clipped by the box walls: how a boundary pore or throat region, whose
//! corner is a virtual boundary sphere far outside the box, is cut down to the fluid side of
//! the wall planes. Each clip keeps the part with n·x ≤ d and adds the cut as a new face
//! tagged with its wall, so the wall's wetted area in the region is the area of its faces.
//! Runs at meshing time only (it allocates).

use crate::sim::base::vec3::{add, cross, dot, norm2, scale, sub, V3};
use rheocal_mesh::atan::atan2;

/// A convex polygon's area (fan from its vertex mean; exact for convex planar polygons).
pub fn polygon_area(p: &[V3]) -> f64 {
    if p.len() < 3 {
        return 0.0;
    }
    let c = scale(
        p.iter().fold([0.0; 3], |s, q| add(s, *q)),
        1.0 / p.len() as f64,
    );
    let mut a = 0.0;
    for i in 0..p.len() {
        let j = (i + 1) % p.len();
        a += norm2(cross(sub(p[i], c), sub(p[j], c))).sqrt();
    }
    0.5 * a
}

/// The part of convex polygon `p` with n·x ≤ d (Sutherland–Hodgman), and the points where its
/// edges cross the plane (appended to `cut`).
pub fn clip_polygon(p: &[V3], n: V3, d: f64, cut: &mut Vec<V3>) -> Vec<V3> {
    let mut out = Vec::with_capacity(p.len() + 2);
    for i in 0..p.len() {
        let (a, b) = (p[i], p[(i + 1) % p.len()]);
        let (fa, fb) = (dot(n, a) - d, dot(n, b) - d);
        if fa <= 0.0 {
            out.push(a);
        }
        if (fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0) {
            let x = crossing(a, fa, b, fb);
            out.push(x);
            cut.push(x);
        } else if fa == 0.0 {
            cut.push(a);
        }
    }
    out
}

/// Where the edge a–b crosses the plane, given the signed distances `fa`, `fb` (opposite
/// signs): interpolated from the endpoint inside (f < 0). The other may be a boundary sphere's
/// centre ~1e9 edges away (`slab_walls`); from it, x = a + (b − a) t with t ≈ 1 would cancel
/// two lengths of that size and keep only ~1e-7 of an edge. From the inside the step is short
/// and exact to rounding; both pores of a face get the same point.
#[inline]
pub fn crossing(a: V3, fa: f64, b: V3, fb: f64) -> V3 {
    if fa < 0.0 {
        add(a, scale(sub(b, a), fa / (fa - fb)))
    } else {
        add(b, scale(sub(a, b), fb / (fb - fa)))
    }
}

/// Points lying on the plane with normal `n`, ordered around their mean (a convex polygon).
fn order_on_plane(mut pts: Vec<V3>, n: V3) -> Vec<V3> {
    if pts.len() < 3 {
        return Vec::new();
    }
    let c = scale(
        pts.iter().fold([0.0; 3], |s, q| add(s, *q)),
        1.0 / pts.len() as f64,
    );
    // An in-plane basis (u, v) from the axis least aligned with n.
    let k = (0..3)
        .min_by(|&i, &j| n[i].abs().total_cmp(&n[j].abs()))
        .unwrap_or(0);
    let mut e = [0.0; 3];
    e[k] = 1.0;
    let u = cross(n, e);
    let v = cross(n, u);
    // Each point's angle once, not twice per comparison.
    let mut keyed: Vec<(f64, V3)> = pts
        .iter()
        .map(|q| {
            let d = sub(*q, c);
            (atan2(dot(d, v), dot(d, u)), *q)
        })
        .collect();
    keyed.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts.clear();
    pts.extend(keyed.iter().map(|k| k.1));
    pts
}

/// A convex polyhedron as its faces, each tagged with the wall that cut it (None: original).
#[derive(Clone, Debug, Default)]
pub struct Polyhedron {
    pub faces: Vec<(Vec<V3>, Option<usize>)>,
}

impl Polyhedron {
    /// The tetrahedron a, b, c, d.
    pub fn tet(a: V3, b: V3, c: V3, d: V3) -> Polyhedron {
        let f = |x: V3, y: V3, z: V3| (vec![x, y, z], None);
        Polyhedron {
            faces: vec![f(b, c, d), f(a, d, c), f(a, b, d), f(a, c, b)],
        }
    }

    /// Keep n·x ≤ d; the cut becomes a face tagged `wall`.
    pub fn clip(&mut self, n: V3, d: f64, wall: usize) {
        // Wholly and strictly inside: nothing to cut (a vertex on the plane goes the long way,
        // which may tag a face lying on the wall).
        if self
            .faces
            .iter()
            .all(|(f, _)| f.iter().all(|q| dot(n, *q) < d))
        {
            return;
        }
        let mut cut = Vec::new();
        let mut faces = Vec::with_capacity(self.faces.len() + 1);
        for (f, tag) in &self.faces {
            let g = clip_polygon(f, n, d, &mut cut);
            if g.len() >= 3 {
                faces.push((g, *tag));
            }
        }
        let cap = order_on_plane(cut, n);
        if cap.len() >= 3 {
            faces.push((cap, Some(wall)));
        }
        self.faces = faces;
    }

    /// Clip by every half-space of `planes` (the box's six, in wall order).
    pub fn clip_all(&mut self, planes: &[(V3, f64); 6]) {
        for (w, (n, d)) in planes.iter().enumerate() {
            self.clip(*n, *d, w);
        }
    }

    /// Volume (fans from the vertex mean; exact for a convex polyhedron).
    pub fn volume(&self) -> f64 {
        let (mut c, mut m) = ([0.0; 3], 0.0);
        for (f, _) in &self.faces {
            for q in f {
                c = add(c, *q);
                m += 1.0;
            }
        }
        if m == 0.0 {
            return 0.0;
        }
        let c = scale(c, 1.0 / m);
        let mut v = 0.0;
        for (f, _) in &self.faces {
            for i in 1..f.len().saturating_sub(1) {
                let (a, b, d) = (sub(f[0], c), sub(f[i], c), sub(f[i + 1], c));
                v += dot(a, cross(b, d)).abs();
            }
        }
        v / 6.0
    }

    /// The area of the faces cut by wall `w`.
    pub fn wall_area(&self, w: usize) -> f64 {
        self.faces
            .iter()
            .filter(|(_, t)| *t == Some(w))
            .map(|(f, _)| polygon_area(f))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box() -> [(V3, f64); 6] {
        crate::sim::fluid::pfv::domain::BoxDomain {
            lo: [0.0; 3],
            hi: [1.0; 3],
        }
        .planes()
    }

    #[test]
    fn a_tet_inside_the_box_keeps_its_volume() {
        let t = Polyhedron::tet([0.1; 3], [0.9, 0.1, 0.1], [0.1, 0.9, 0.1], [0.1, 0.1, 0.9]);
        let mut c = t.clone();
        c.clip_all(&unit_box());
        let exact = 0.8f64.powi(3) / 6.0;
        assert!((t.volume() - exact).abs() < 1e-15);
        assert!((c.volume() - exact).abs() < 1e-15);
        assert_eq!(c.wall_area(0), 0.0);
    }

    #[test]
    fn a_tet_through_a_wall_loses_the_part_beyond_it() {
        // Corner tet (0,0,0),(2,0,0),(0,2,0),(0,0,2) cut at x ≤ 1: the frustum volume is
        // 8/6 − 1/6 (the small corner tet beyond x = 1), the cut a right triangle of legs 1.
        let mut t = Polyhedron::tet([0.0; 3], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]);
        t.clip([1.0, 0.0, 0.0], 1.0, 1);
        assert!((t.volume() - 7.0 / 6.0).abs() < 1e-14, "{}", t.volume());
        assert!((t.wall_area(1) - 0.5).abs() < 1e-14);
        let mut cut = Vec::new();
        let tri = clip_polygon(
            &[[0.0; 3], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]],
            [1.0, 0.0, 0.0],
            1.0,
            &mut cut,
        );
        assert!((polygon_area(&tri) - 1.5).abs() < 1e-14);
        assert_eq!(cut.len(), 2);
    }
}
