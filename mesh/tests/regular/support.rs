//! Test support: a seeded generator, the independent validator of a regular triangulation
//! (orientation, adjacency, hull, empty power spheres, redundancy of the hidden points, volume),
//! a brute-force regular triangulation and a brute-force convex-hull volume.

use rheocal_mesh::predicates::{orient2d, orient3d, power_det_sign, power_side, WPoint};
use rheocal_mesh::{tet_volume, Triangulation, NONE};
use std::collections::{HashMap, HashSet};

/// SplitMix64: a small deterministic generator.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn f(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn point(&mut self) -> [f64; 3] {
        [self.f(), self.f(), self.f()]
    }
}

fn wp(p: &[[f64; 3]], w: &[f64], i: u32) -> WPoint {
    WPoint {
        p: p[i as usize],
        w: w[i as usize],
        index: i,
    }
}

fn face(t: &[u32; 4], k: usize) -> [u32; 3] {
    let mut f = [0u32; 3];
    let mut m = 0;
    for (s, &v) in t.iter().enumerate() {
        if s != k {
            f[m] = v;
            m += 1;
        }
    }
    f.sort_unstable();
    f
}

/// What the validator measured, for further assertions.
pub struct Report {
    /// Σ of the cells' volumes.
    pub volume: f64,
    /// Number of hull faces (cell faces without a neighbour).
    pub hull_faces: usize,
}

/// Checks every property of a regular triangulation of (p, w); Err names the first violation.
pub fn validate(p: &[[f64; 3]], w: &[f64], t: &Triangulation) -> Result<Report, String> {
    let n = p.len();
    if t.tets.len() != t.neighbours.len() {
        return Err("tets and neighbours differ in length".into());
    }
    let hidden: HashSet<u32> = t.hidden.iter().copied().collect();
    if hidden.len() != t.hidden.len() {
        return Err("a hidden vertex is listed twice".into());
    }
    let mut used = vec![false; n];
    let mut faces: HashMap<[u32; 3], Vec<(usize, usize)>> = HashMap::new();
    let mut volume = 0.0;
    let mut hull_faces = 0;
    for (ti, tet) in t.tets.iter().enumerate() {
        for &v in tet {
            if v as usize >= n {
                return Err(format!("cell {ti} has vertex {v} out of range"));
            }
            if hidden.contains(&v) {
                return Err(format!("cell {ti} uses hidden vertex {v}"));
            }
            used[v as usize] = true;
        }
        let q = tet.map(|v| p[v as usize]);
        if orient3d(&q[0], &q[1], &q[2], &q[3]) <= 0 {
            return Err(format!("cell {ti} {tet:?} is not positively oriented"));
        }
        volume += tet_volume(q[0], q[1], q[2], q[3]);
        for k in 0..4 {
            faces.entry(face(tet, k)).or_default().push((ti, k));
            let nb = t.neighbours[ti][k];
            if nb == NONE {
                hull_faces += 1;
                // A hull face: every input point on the inner side of its plane.
                for (qi, x) in p.iter().enumerate() {
                    let mut r = q;
                    r[k] = *x;
                    if orient3d(&r[0], &r[1], &r[2], &r[3]) < 0 {
                        return Err(format!(
                            "hull face {k} of cell {ti} has point {qi} beyond it"
                        ));
                    }
                }
                continue;
            }
            let nb = nb as usize;
            if nb >= t.tets.len() {
                return Err(format!("cell {ti} neighbour {nb} out of range"));
            }
            let Some(m) = t.neighbours[nb].iter().position(|&x| x as usize == ti) else {
                return Err(format!("cells {ti} and {nb} are not mutual neighbours"));
            };
            if face(&t.tets[nb], m) != face(tet, k) {
                return Err(format!("cells {ti} and {nb} do not share the face"));
            }
        }
    }
    for (f, owners) in &faces {
        if owners.len() > 2 {
            return Err(format!("face {f:?} belongs to {} cells", owners.len()));
        }
    }
    for i in 0..n {
        if used[i] == hidden.contains(&(i as u32)) {
            return Err(format!(
                "vertex {i} is {} and {}",
                if used[i] { "used" } else { "unused" },
                if hidden.contains(&(i as u32)) {
                    "hidden"
                } else {
                    "not hidden"
                }
            ));
        }
    }
    // Empty power spheres: no vertex (perturbed or not) inside any cell's orthosphere.
    for (ti, tet) in t.tets.iter().enumerate() {
        let q = tet.map(|v| wp(p, w, v));
        for v in 0..n as u32 {
            if hidden.contains(&v) || tet.contains(&v) {
                continue;
            }
            let e = wp(p, w, v);
            if power_det_sign(&q, &e) < 0 {
                return Err(format!("vertex {v} inside the power sphere of cell {ti}"));
            }
            if power_side(&q, &e) > 0 {
                return Err(format!("vertex {v} conflicts (perturbed) with cell {ti}"));
            }
        }
    }
    // Hidden points: inside the hull, and not in conflict with a cell containing them.
    for &h in &t.hidden {
        let x = p[h as usize];
        let e = wp(p, w, h);
        let mut found = false;
        for tet in &t.tets {
            let q = tet.map(|v| p[v as usize]);
            let inside = (0..4).all(|k| {
                let mut r = q;
                r[k] = x;
                orient3d(&r[0], &r[1], &r[2], &r[3]) >= 0
            });
            if inside {
                found = true;
                let qw = tet.map(|v| wp(p, w, v));
                if power_det_sign(&qw, &e) < 0 || power_side(&qw, &e) > 0 {
                    return Err(format!("hidden point {h} is not redundant"));
                }
            }
        }
        if !found {
            return Err(format!("hidden point {h} lies in no cell"));
        }
    }
    Ok(Report { volume, hull_faces })
}

/// The regular triangulation by brute force, for points in general position: every
/// positively oriented 4-subset whose power sphere has all other points strictly outside.
/// None if some 5 points are exactly co-spherical in the power sense (not general position).
pub fn brute_force(p: &[[f64; 3]], w: &[f64]) -> Option<Vec<[u32; 4]>> {
    let n = p.len() as u32;
    let mut out = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            for c in b + 1..n {
                for d in c + 1..n {
                    let mut t = [a, b, c, d];
                    let q = t.map(|v| p[v as usize]);
                    match orient3d(&q[0], &q[1], &q[2], &q[3]) {
                        0 => continue,
                        s if s < 0 => t.swap(0, 1),
                        _ => {}
                    }
                    let qw = t.map(|v| wp(p, w, v));
                    let mut empty = true;
                    for e in 0..n {
                        if t.contains(&e) {
                            continue;
                        }
                        match power_det_sign(&qw, &wp(p, w, e)) {
                            0 => return None,
                            s if s < 0 => {
                                empty = false;
                                break;
                            }
                            _ => {}
                        }
                    }
                    if empty {
                        let mut s = t;
                        s.sort_unstable();
                        out.push(s);
                    }
                }
            }
        }
    }
    out.sort_unstable();
    Some(out)
}

/// The volume of the convex hull of the (distinct) points by brute force: every supporting
/// plane through three points, its coplanar points' 2-D hull, and the cone to an interior point.
pub fn hull_volume(p: &[[f64; 3]]) -> f64 {
    let mut pts: Vec<[f64; 3]> = p.to_vec();
    pts.sort_by(|a, b| a.partial_cmp(b).unwrap());
    pts.dedup();
    let n = pts.len();
    let o = {
        let mut s = [0.0; 3];
        for q in &pts {
            for k in 0..3 {
                s[k] += q[k] / n as f64;
            }
        }
        s
    };
    let mut planes: HashSet<Vec<usize>> = HashSet::new();
    let mut vol = 0.0;
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let (a, b, c) = (&pts[i], &pts[j], &pts[k]);
                let collinear = (0..3).all(|u| orient2d(a, b, c, u, (u + 1) % 3) == 0);
                if collinear {
                    continue;
                }
                let (mut pos, mut neg) = (false, false);
                let mut on = Vec::new();
                for (m, q) in pts.iter().enumerate() {
                    match orient3d(a, b, c, q) {
                        0 => on.push(m),
                        s if s > 0 => pos = true,
                        _ => neg = true,
                    }
                }
                if pos && neg || !planes.insert(on.clone()) {
                    continue;
                }
                // 2-D hull of the coplanar points (monotone chain in a non-degenerate projection).
                let (u, v) = (0..3)
                    .map(|d| ((d + 1) % 3, (d + 2) % 3))
                    .find(|&(u, v)| orient2d(a, b, c, u, v) != 0)
                    .unwrap();
                let mut q: Vec<[f64; 3]> = on.iter().map(|&m| pts[m]).collect();
                q.sort_by(|x, y| (x[u], x[v]).partial_cmp(&(y[u], y[v])).unwrap());
                let mut hull: Vec<[f64; 3]> = Vec::new();
                for pass in 0..2 {
                    let start = hull.len();
                    let iter: Vec<[f64; 3]> = if pass == 0 {
                        q.clone()
                    } else {
                        q.iter().rev().copied().collect()
                    };
                    for x in iter {
                        while hull.len() >= start + 2
                            && orient2d(&hull[hull.len() - 2], &hull[hull.len() - 1], &x, u, v) <= 0
                        {
                            hull.pop();
                        }
                        hull.push(x);
                    }
                    hull.pop();
                }
                let mut area = [0.0; 3];
                for m in 0..hull.len() {
                    let (x, y) = (hull[m], hull[(m + 1) % hull.len()]);
                    area[0] += x[1] * y[2] - x[2] * y[1];
                    area[1] += x[2] * y[0] - x[0] * y[2];
                    area[2] += x[0] * y[1] - x[1] * y[0];
                }
                let h: f64 = (0..3).map(|d| 0.5 * area[d] * (hull[0][d] - o[d])).sum();
                vol += h.abs() / 3.0;
            }
        }
    }
    vol
}

/// The triangulation's cells as sorted quadruples, sorted.
pub fn cell_set(t: &Triangulation) -> Vec<[u32; 4]> {
    let mut s: Vec<[u32; 4]> = t
        .tets
        .iter()
        .map(|c| {
            let mut c = *c;
            c.sort_unstable();
            c
        })
        .collect();
    s.sort_unstable();
    s
}
