//! Incremental construction of the regular triangulation (Bowyer–Watson on the lifted points):
//! points are inserted in Hilbert order; each is located by a visibility walk from the last
//! inserted cell; the cells whose power sphere it violates (the conflict region, a topological
//! ball) are removed and their boundary faces are coned to the new point. A point in conflict
//! with no cell is redundant (hidden); vertices interior to a conflict region become hidden.
//!
//! The convex hull is closed by an infinite vertex (as CGAL): every hull face carries an
//! infinite cell, oriented so that replacing the infinite vertex by a point beyond the face gives
//! a positive orientation. A point beyond a hull face conflicts with its infinite cell; a point
//! exactly in the plane of a hull face is decided by the power circle of the face, with the
//! same symbolic perturbation as the 3-D test, so both sides of the face always agree.

use crate::output::{MeshError, Triangulation, NONE};
use crate::predicates::{coplanar_power_side, orient2d, orient3d, power_side, WPoint};
use crate::spatial_sort::hilbert_keys;

/// Largest |coordinate| accepted: the exact predicates multiply up to five coordinate
/// differences (degree 5 with the lift), which must not overflow a double (~1e308); 1e60 leaves
/// room for the expansions' products. Any physical length in SI units is far below.
pub const MAX_COORDINATE: f64 = 1e60;
/// Largest |weight| accepted (weights are squared lengths).
pub const MAX_WEIGHT: f64 = 1e120;

/// Marks a free cell slot (its first vertex).
const DEAD: u32 = u32::MAX - 1;

/// The state of one construction: cells (finite and infinite), their neighbours, scratch
/// buffers reused across insertions.
struct Builder<'a> {
    /// The distinct points, renumbered in insertion (Hilbert) order so that the cells of one
    /// neighbourhood touch nearby memory; `orig` maps back to the input indices (which order
    /// the symbolic perturbation).
    pts: &'a [[f64; 3]],
    w: &'a [f64],
    orig: &'a [u32],
    /// Index of the infinite vertex (= the number of distinct points).
    inf: u32,
    tets: Vec<[u32; 4]>,
    nbr: Vec<[u32; 4]>,
    /// Per cell: 2·stamp if in the current conflict region, 2·stamp+1 if tested and not.
    mark: Vec<u32>,
    free: Vec<u32>,
    stamp: u32,
    /// Per vertex: the stamp of the insertion that last saw it on the cavity boundary.
    vmark: Vec<u32>,
    hidden: Vec<u32>,
    last: u32,
    rng: u64,
    stack: Vec<u32>,
    cavity: Vec<u32>,
    boundary: Vec<(u32, usize, u32)>,
    /// The new cells of the current insertion, with the boundary face each was built on.
    created: Vec<(u32, u32, usize)>,
}

/// Builds the regular triangulation; see `crate::regular_triangulation`.
pub fn build(centres: &[[f64; 3]], weights: &[f64]) -> Result<Triangulation, MeshError> {
    let n = centres.len();
    if weights.len() != n {
        return Err(MeshError::WeightCount {
            centres: n,
            weights: weights.len(),
        });
    }
    if n < 4 {
        return Err(MeshError::TooFewPoints { n });
    }
    for i in 0..n {
        if !(centres[i].iter().all(|c| c.is_finite()) && weights[i].is_finite()) {
            return Err(MeshError::NonFinite { index: i });
        }
        if centres[i].iter().any(|c| c.abs() > MAX_COORDINATE) || weights[i].abs() > MAX_WEIGHT {
            return Err(MeshError::OutOfRange { index: i });
        }
    }
    if n >= (u32::MAX - 2) as usize {
        return Err(MeshError::TooManyPoints { n });
    }
    let keyed = hilbert_keys(centres);
    let (orig, duplicates) = unique_points(centres, weights, &keyed);
    let pts: Vec<[f64; 3]> = orig.iter().map(|&i| centres[i as usize]).collect();
    let w: Vec<f64> = orig.iter().map(|&i| weights[i as usize]).collect();
    let first = initial_simplex(&pts).ok_or(MeshError::Flat)?;
    let mut b = Builder::new(&pts, &w, &orig);
    b.start(first);
    for v in 0..pts.len() as u32 {
        if !first.contains(&v) {
            b.insert(v)?;
        }
    }
    Ok(b.finish(duplicates))
}

/// Removes exact duplicates from the Hilbert-sorted points (equal points have equal keys, so
/// only runs of equal keys are compared): of points at the same position, the largest weight is
/// kept (on a tie, the smallest index — the one the symbolic perturbation weighs most); the
/// others are redundant. Returns (kept indices in Hilbert order, hidden indices).
fn unique_points(p: &[[f64; 3]], w: &[f64], keyed: &[(u64, u32)]) -> (Vec<u32>, Vec<u32>) {
    let mut kept = Vec::with_capacity(keyed.len());
    let mut hidden = Vec::new();
    let mut run = Vec::new();
    let mut i = 0;
    while i < keyed.len() {
        let mut j = i + 1;
        while j < keyed.len() && keyed[j].0 == keyed[i].0 {
            j += 1;
        }
        if j == i + 1 {
            kept.push(keyed[i].1);
        } else {
            // Finite inputs: `==` treats −0.0 and 0.0 as one position.
            run.clear();
            run.extend(keyed[i..j].iter().map(|k| k.1));
            run.sort_unstable_by(|&a, &b| {
                p[a as usize]
                    .partial_cmp(&p[b as usize])
                    .unwrap_or(std::cmp::Ordering::Equal)
                    .then(w[b as usize].total_cmp(&w[a as usize]))
                    .then(a.cmp(&b))
            });
            for (m, &v) in run.iter().enumerate() {
                if m > 0 && p[run[m - 1] as usize] == p[v as usize] {
                    hidden.push(v);
                } else {
                    kept.push(v);
                }
            }
        }
        i = j;
    }
    (kept, hidden)
}

/// Four affinely independent points of the distinct points `p`, the first ones found in
/// insertion order; None if all the points are coplanar.
fn initial_simplex(p: &[[f64; 3]]) -> Option<[u32; 4]> {
    let pt = |i: u32| &p[i as usize];
    let n = p.len() as u32;
    if n < 4 {
        return None;
    }
    let (a, b) = (0, 1);
    let c = (2..n).find(|&c| {
        orient2d(pt(a), pt(b), pt(c), 0, 1) != 0
            || orient2d(pt(a), pt(b), pt(c), 1, 2) != 0
            || orient2d(pt(a), pt(b), pt(c), 2, 0) != 0
    })?;
    let d = (2..n).find(|&d| orient3d(pt(a), pt(b), pt(c), pt(d)) != 0)?;
    if orient3d(pt(a), pt(b), pt(c), pt(d)) > 0 {
        Some([a, b, c, d])
    } else {
        Some([b, a, c, d])
    }
}

impl<'a> Builder<'a> {
    fn new(pts: &'a [[f64; 3]], w: &'a [f64], orig: &'a [u32]) -> Self {
        let n = pts.len();
        Builder {
            pts,
            w,
            orig,
            inf: n as u32,
            tets: Vec::with_capacity(7 * n + 16),
            nbr: Vec::with_capacity(7 * n + 16),
            mark: Vec::with_capacity(7 * n + 16),
            free: Vec::new(),
            stamp: 0,
            vmark: vec![0; n + 1],
            hidden: Vec::new(),
            last: 0,
            rng: 0x9E37_79B9_7F4A_7C15,
            stack: Vec::new(),
            cavity: Vec::new(),
            boundary: Vec::new(),
            created: Vec::new(),
        }
    }

    fn wp(&self, v: u32) -> WPoint {
        WPoint {
            p: self.pts[v as usize],
            w: self.w[v as usize],
            index: self.orig[v as usize],
        }
    }

    fn alloc(&mut self, v: [u32; 4]) -> u32 {
        if let Some(t) = self.free.pop() {
            self.tets[t as usize] = v;
            self.nbr[t as usize] = [NONE; 4];
            self.mark[t as usize] = 0;
            t
        } else {
            self.tets.push(v);
            self.nbr.push([NONE; 4]);
            self.mark.push(0);
            (self.tets.len() - 1) as u32
        }
    }

    /// One positive finite cell and the four infinite cells on its faces.
    fn start(&mut self, v: [u32; 4]) {
        let t0 = self.alloc(v);
        let mut outer = [0u32; 4];
        for (k, slot) in outer.iter_mut().enumerate() {
            let mut iv = v;
            iv[k] = self.inf;
            // The apex now lies beyond the face: swap two finite vertices to stay positive.
            iv.swap((k + 1) % 4, (k + 2) % 4);
            let t = self.alloc(iv);
            self.nbr[t as usize][k] = t0;
            self.nbr[t0 as usize][k] = t;
            *slot = t;
        }
        // The infinite cells meet pairwise in faces through the infinite vertex.
        for (i, &a) in outer.iter().enumerate() {
            for &b in &outer[i + 1..] {
                self.link_if_shared(a, b);
            }
        }
        self.last = t0;
    }

    /// Makes cells a and b neighbours if they share a face.
    fn link_if_shared(&mut self, a: u32, b: u32) {
        let (va, vb) = (self.tets[a as usize], self.tets[b as usize]);
        let ia = (0..4).filter(|&i| !vb.contains(&va[i])).collect::<Vec<_>>();
        let ib = (0..4).filter(|&i| !va.contains(&vb[i])).collect::<Vec<_>>();
        if let ([i], [j]) = (ia.as_slice(), ib.as_slice()) {
            self.nbr[a as usize][*i] = b;
            self.nbr[b as usize][*j] = a;
        }
    }

    /// The neighbour of new cell `nt` (built on the boundary face opposite slot k of cavity
    /// cell c) across its face opposite slot j, which holds p and the edge e0e1 of the other two
    /// slots: turn around e0e1 through the cavity, starting across c's face opposite j, until a
    /// boundary face; the cell built on it is the neighbour (boundary faces of cavity cells point
    /// to the cells built on them, `mark` tells those from cavity cells). Returns the cell and
    /// the slot of its face shared with `nt`.
    fn across_edge(&self, c: u32, k: usize, j: usize, in_c: u32) -> Option<(u32, usize)> {
        let v = self.tets[c as usize];
        let (e0, e1) = {
            let mut e = [0u32; 2];
            let mut m = 0;
            for (s, &x) in v.iter().enumerate() {
                if s != j && s != k {
                    e[m] = x;
                    m += 1;
                }
            }
            (e[0], e[1])
        };
        let mut cur = c;
        let mut opp = j;
        // At most one step per cavity cell: more means the cavity is not a ball, which exact
        // predicates exclude; the cap turns that into an error instead of an endless loop.
        for _ in 0..=self.cavity.len() {
            // x: the third vertex of the face crossed (besides e0, e1). The cell built on
            // (cur, opp) keeps cur's slots, so its face through p, e0, e1 is opposite x; in a
            // cavity cell, the next face around the edge is the one opposite x.
            let cv = self.tets[cur as usize];
            let xs = (0..4)
                .find(|&s| s != opp && cv[s] != e0 && cv[s] != e1)
                .unwrap_or(0);
            let nxt = self.nbr[cur as usize][opp];
            if self.mark[nxt as usize] != in_c {
                return Some((nxt, xs));
            }
            let x = cv[xs];
            opp = self.tets[nxt as usize]
                .iter()
                .position(|&y| y == x)
                .unwrap_or(0);
            cur = nxt;
        }
        None
    }

    fn is_infinite(&self, t: u32) -> Option<usize> {
        self.tets[t as usize].iter().position(|&x| x == self.inf)
    }

    /// Orientation of cell t with its vertex in slot k replaced by point p.
    fn orient_with(&self, t: u32, k: usize, p: u32) -> i32 {
        let v = self.tets[t as usize];
        let q = |s: usize| {
            if s == k {
                &self.pts[p as usize]
            } else {
                &self.pts[v[s] as usize]
            }
        };
        orient3d(q(0), q(1), q(2), q(3))
    }

    /// Is point p in conflict with cell t (strictly inside its power sphere, perturbed)?
    fn conflict(&self, t: u32, p: u32) -> bool {
        let v = self.tets[t as usize];
        match self.is_infinite(t) {
            Some(i) => {
                let o = self.orient_with(t, i, p);
                if o != 0 {
                    return o > 0;
                }
                let f = [(i + 1) % 4, (i + 2) % 4, (i + 3) % 4].map(|s| self.wp(v[s]));
                coplanar_power_side(&f, &self.wp(p)) > 0
            }
            None => {
                let q = [self.wp(v[0]), self.wp(v[1]), self.wp(v[2]), self.wp(v[3])];
                power_side(&q, &self.wp(p)) > 0
            }
        }
    }

    fn next_random(&mut self) -> usize {
        self.rng ^= self.rng << 13;
        self.rng ^= self.rng >> 7;
        self.rng ^= self.rng << 17;
        (self.rng >> 32) as usize
    }

    /// A cell containing p (closed), or an infinite cell whose hull face p lies strictly beyond:
    /// the stochastic visibility walk from the last inserted cell (Devillers, Pion, Teillaud
    /// 2002), with a linear scan as the guard against a (theoretically impossible) cycle.
    fn locate(&mut self, p: u32) -> u32 {
        let mut t = self.last;
        if self.tets[t as usize][0] == DEAD {
            t = (0..self.tets.len() as u32)
                .find(|&t| self.tets[t as usize][0] != DEAD)
                .unwrap_or(0);
        }
        let mut prev = NONE;
        let max_steps = 4 * self.tets.len() + 64;
        'walk: for _ in 0..max_steps {
            if let Some(i) = self.is_infinite(t) {
                if self.orient_with(t, i, p) > 0 {
                    return t;
                }
                prev = t;
                t = self.nbr[t as usize][i];
                continue;
            }
            let start = self.next_random();
            for j in 0..4 {
                let k = (start + j) % 4;
                let nb = self.nbr[t as usize][k];
                if nb == prev {
                    continue;
                }
                if self.orient_with(t, k, p) < 0 {
                    prev = t;
                    t = nb;
                    continue 'walk;
                }
            }
            return t;
        }
        self.locate_by_scan(p)
    }

    /// Linear-scan location (the guard of `locate`).
    fn locate_by_scan(&self, p: u32) -> u32 {
        let mut fallback = self.last;
        for t in 0..self.tets.len() as u32 {
            if self.tets[t as usize][0] == DEAD {
                continue;
            }
            match self.is_infinite(t) {
                Some(i) => {
                    if self.orient_with(t, i, p) > 0 {
                        return t;
                    }
                }
                None => {
                    if (0..4).all(|k| self.orient_with(t, k, p) >= 0) {
                        return t;
                    }
                    fallback = t;
                }
            }
        }
        fallback
    }

    fn insert(&mut self, p: u32) -> Result<(), MeshError> {
        let t = self.locate(p);
        if !self.conflict(t, p) {
            self.hidden.push(p);
            self.last = t;
            return Ok(());
        }
        self.stamp += 1;
        let in_c = 2 * self.stamp;
        let out_c = in_c + 1;
        self.mark[t as usize] = in_c;
        self.stack.clear();
        self.cavity.clear();
        self.boundary.clear();
        self.stack.push(t);
        self.cavity.push(t);
        while let Some(c) = self.stack.pop() {
            for k in 0..4 {
                let nb = self.nbr[c as usize][k];
                let m = self.mark[nb as usize];
                if m == in_c {
                    continue;
                }
                if m != out_c {
                    if self.conflict(nb, p) {
                        self.mark[nb as usize] = in_c;
                        self.stack.push(nb);
                        self.cavity.push(nb);
                        continue;
                    }
                    self.mark[nb as usize] = out_c;
                }
                self.boundary.push((c, k, nb));
            }
        }
        // Cone every boundary face to p; the new cell keeps the orientation of the removed one.
        let mut first_finite = NONE;
        self.created.clear();
        for bi in 0..self.boundary.len() {
            let (c, k, nb) = self.boundary[bi];
            let old = self.tets[c as usize];
            for (s, &x) in old.iter().enumerate() {
                if s != k {
                    self.vmark[x as usize] = self.stamp;
                }
            }
            let mut v = old;
            v[k] = p;
            let nt = self.alloc(v);
            self.nbr[nt as usize][k] = nb;
            if let Some(m) = self.nbr[nb as usize].iter().position(|&x| x == c) {
                self.nbr[nb as usize][m] = nt;
            }
            if first_finite == NONE && !v.contains(&self.inf) {
                first_finite = nt;
            }
            self.created.push((nt, c, k));
        }
        // The boundary faces of the (dead) cavity cells now name the cells built on them.
        for &(nt, c, k) in &self.created {
            self.nbr[c as usize][k] = nt;
        }
        for ci in 0..self.created.len() {
            let (nt, c, k) = self.created[ci];
            for j in 0..4 {
                if j != k && self.nbr[nt as usize][j] == NONE {
                    let (other, slot) = self
                        .across_edge(c, k, j, in_c)
                        .ok_or(MeshError::Inconsistent)?;
                    self.nbr[nt as usize][j] = other;
                    self.nbr[other as usize][slot] = nt;
                }
            }
        }
        // Vertices of the removed cells that are not on the boundary are now redundant.
        for ci in 0..self.cavity.len() {
            let c = self.cavity[ci];
            for s in 0..4 {
                let x = self.tets[c as usize][s];
                if x != self.inf && self.vmark[x as usize] != self.stamp {
                    self.vmark[x as usize] = self.stamp;
                    self.hidden.push(x);
                }
            }
            self.tets[c as usize][0] = DEAD;
            self.free.push(c);
        }
        // A cavity always yields a finite cell (its boundary has faces off the hull); the walk
        // also starts correctly from an infinite one.
        self.last = if first_finite != NONE {
            first_finite
        } else {
            self.created[0].0
        };
        Ok(())
    }

    /// The finite cells, renumbered, with input vertex indices and infinite neighbours as
    /// `NONE`; the hidden points (with the removed `duplicates`) as input indices.
    fn finish(self, duplicates: Vec<u32>) -> Triangulation {
        let mut id = vec![NONE; self.tets.len()];
        let mut tets = Vec::new();
        for (t, v) in self.tets.iter().enumerate() {
            if v[0] != DEAD && !v.contains(&self.inf) {
                id[t] = tets.len() as u32;
                tets.push(v.map(|x| self.orig[x as usize]));
            }
        }
        let mut neighbours = Vec::with_capacity(tets.len());
        for (t, nb) in self.nbr.iter().enumerate() {
            if id[t] != NONE {
                neighbours.push(nb.map(|x| if x == NONE { NONE } else { id[x as usize] }));
            }
        }
        let mut hidden: Vec<u32> = self.hidden.iter().map(|&x| self.orig[x as usize]).collect();
        hidden.extend(duplicates);
        hidden.sort_unstable();
        Triangulation {
            tets,
            neighbours,
            hidden,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Does the cell t contain point p (closed), or lie beyond p's hull face if infinite?
    fn holds(b: &Builder, t: u32, p: u32) -> bool {
        match b.is_infinite(t) {
            Some(i) => b.orient_with(t, i, p) > 0,
            None => (0..4).all(|k| b.orient_with(t, k, p) >= 0),
        }
    }

    #[test]
    fn the_walk_and_its_scan_guard_locate_every_query() {
        // The walk's step limit guards against a cycle (impossible in a regular triangulation
        // with exact predicates); the scan it falls back to must locate as well as the walk.
        let mut s = 3u64;
        let mut f = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let n = 300;
        let mut pts: Vec<[f64; 3]> = (0..n).map(|_| [f(), f(), f()]).collect();
        let mut w: Vec<f64> = (0..n).map(|_| 0.001 * f()).collect();
        // Queries inside and outside the hull, appended as extra (not inserted) points.
        for _ in 0..200 {
            pts.push([3.0 * f() - 1.0, 3.0 * f() - 1.0, 3.0 * f() - 1.0]);
            w.push(0.0);
        }
        let orig: Vec<u32> = (0..pts.len() as u32).collect();
        // Insert the first n only.
        let mut b = Builder::new(&pts, &w, &orig);
        let first = initial_simplex(&pts[..n]).unwrap();
        b.start(first);
        for v in 0..n as u32 {
            if !first.contains(&v) {
                b.insert(v).unwrap();
            }
        }
        for q in n as u32..pts.len() as u32 {
            let t = b.locate(q);
            assert!(holds(&b, t, q), "walk: query {q}");
            let t = b.locate_by_scan(q);
            assert!(holds(&b, t, q), "scan: query {q}");
        }
    }

    #[test]
    fn error_messages_are_one_line() {
        for e in [
            MeshError::TooFewPoints { n: 2 },
            MeshError::Flat,
            MeshError::NonFinite { index: 7 },
            MeshError::WeightCount {
                centres: 5,
                weights: 4,
            },
            MeshError::TooManyPoints { n: 5_000_000_000 },
            MeshError::OutOfRange { index: 3 },
            MeshError::Inconsistent,
        ] {
            let m = e.to_string();
            assert!(!m.contains('\n') && !m.is_empty(), "{m}");
        }
        assert_eq!(
            MeshError::NonFinite { index: 7 }.to_string(),
            "point 7 has a non-finite coordinate or weight"
        );
    }
}
