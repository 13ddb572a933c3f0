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

use crate::predicates::{coplanar_power_side, orient2d, orient3d, power_side, WPoint};
use crate::spatial_sort::hilbert_order;
use crate::{MeshError, Triangulation, NONE};

/// Marks a free cell slot (its first vertex).
const DEAD: u32 = u32::MAX - 1;

/// The state of one construction: cells (finite and infinite), their neighbours, scratch
/// buffers reused across insertions.
struct Builder<'a> {
    pts: &'a [[f64; 3]],
    w: &'a [f64],
    /// Index of the infinite vertex (= the number of input points).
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
    links: Vec<(u32, u32, u32, usize)>,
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
    }
    if n >= (u32::MAX - 2) as usize {
        return Err(MeshError::TooManyPoints { n });
    }
    let (mut order, mut hidden) = unique_points(centres, weights);
    hilbert_order(centres, &mut order);
    let first = initial_simplex(centres, &order).ok_or(MeshError::Flat)?;
    let mut b = Builder::new(centres, weights);
    b.hidden.append(&mut hidden);
    b.start(first);
    for &v in &order {
        if !first.contains(&v) {
            b.insert(v);
        }
    }
    Ok(b.finish())
}

/// Removes exact duplicates: of points at the same position, the largest weight is kept (on a
/// tie, the smallest index — the one the symbolic perturbation weighs most); the others are
/// redundant. Returns (kept indices, hidden indices).
fn unique_points(p: &[[f64; 3]], w: &[f64]) -> (Vec<u32>, Vec<u32>) {
    let mut ids: Vec<u32> = (0..p.len() as u32).collect();
    // Finite inputs: partial_cmp is total and treats −0.0 = 0.0.
    let key = |i: u32| p[i as usize];
    ids.sort_unstable_by(|&a, &b| {
        key(a)
            .partial_cmp(&key(b))
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(w[b as usize].total_cmp(&w[a as usize]))
            .then(a.cmp(&b))
    });
    let mut kept = Vec::with_capacity(ids.len());
    let mut hidden = Vec::new();
    for (j, &i) in ids.iter().enumerate() {
        if j > 0 && key(ids[j - 1]) == key(i) {
            hidden.push(i);
        } else {
            kept.push(i);
        }
    }
    (kept, hidden)
}

/// Four affinely independent points, the first ones found in insertion order; None if all the
/// points are coplanar.
fn initial_simplex(p: &[[f64; 3]], order: &[u32]) -> Option<[u32; 4]> {
    let pt = |i: u32| &p[i as usize];
    let a = *order.first()?;
    let b = *order.get(1)?;
    let c = *order.iter().find(|&&c| {
        orient2d(pt(a), pt(b), pt(c), 0, 1) != 0
            || orient2d(pt(a), pt(b), pt(c), 1, 2) != 0
            || orient2d(pt(a), pt(b), pt(c), 2, 0) != 0
    })?;
    let d = *order
        .iter()
        .find(|&&d| orient3d(pt(a), pt(b), pt(c), pt(d)) != 0)?;
    if orient3d(pt(a), pt(b), pt(c), pt(d)) > 0 {
        Some([a, b, c, d])
    } else {
        Some([b, a, c, d])
    }
}

impl<'a> Builder<'a> {
    fn new(pts: &'a [[f64; 3]], w: &'a [f64]) -> Self {
        let n = pts.len();
        Builder {
            pts,
            w,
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
            links: Vec::new(),
        }
    }

    fn wp(&self, v: u32) -> WPoint {
        WPoint {
            p: self.pts[v as usize],
            w: self.w[v as usize],
            index: v,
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
        self.links.clear();
        for &t in &outer {
            self.push_links(t, self.inf);
        }
        self.join_links();
        self.last = t0;
    }

    /// Records the three faces of cell t that contain `apex`, keyed by their other edge.
    fn push_links(&mut self, t: u32, apex: u32) {
        let v = self.tets[t as usize];
        let k = v.iter().position(|&x| x == apex).unwrap_or(0);
        for j in 0..4 {
            if j == k {
                continue;
            }
            let mut e = [0u32; 2];
            let mut m = 0;
            for (s, &x) in v.iter().enumerate() {
                if s != j && s != k {
                    e[m] = x;
                    m += 1;
                }
            }
            self.links.push((e[0].min(e[1]), e[0].max(e[1]), t, j));
        }
    }

    /// Pairs the recorded faces with equal edges (each cavity-boundary edge has exactly two).
    fn join_links(&mut self) {
        self.links.sort_unstable();
        for pair in self.links.chunks_exact(2) {
            let (a0, a1, ta, ja) = pair[0];
            let (b0, b1, tb, jb) = pair[1];
            debug_assert!(
                a0 == b0 && a1 == b1,
                "cavity boundary is not a closed surface"
            );
            self.nbr[ta as usize][ja] = tb;
            self.nbr[tb as usize][jb] = ta;
        }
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
                let f: Vec<WPoint> = v
                    .iter()
                    .filter(|&&x| x != self.inf)
                    .map(|&x| self.wp(x))
                    .collect();
                coplanar_power_side(&[f[0], f[1], f[2]], &self.wp(p)) > 0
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

    fn insert(&mut self, p: u32) {
        let t = self.locate(p);
        if !self.conflict(t, p) {
            self.hidden.push(p);
            self.last = t;
            return;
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
        self.links.clear();
        let mut first_finite = NONE;
        let mut first_new = NONE;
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
            if first_new == NONE {
                first_new = nt;
            }
            self.nbr[nt as usize][k] = nb;
            if let Some(m) = self.nbr[nb as usize].iter().position(|&x| x == c) {
                self.nbr[nb as usize][m] = nt;
            }
            if first_finite == NONE && !v.contains(&self.inf) {
                first_finite = nt;
            }
            self.push_links(nt, p);
        }
        self.join_links();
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
            first_new
        };
    }

    /// The finite cells, renumbered, with infinite neighbours as `NONE`.
    fn finish(mut self) -> Triangulation {
        let mut id = vec![NONE; self.tets.len()];
        let mut tets = Vec::new();
        for (t, v) in self.tets.iter().enumerate() {
            if v[0] != DEAD && !v.contains(&self.inf) {
                id[t] = tets.len() as u32;
                tets.push(*v);
            }
        }
        let mut neighbours = Vec::with_capacity(tets.len());
        for (t, nb) in self.nbr.iter().enumerate() {
            if id[t] != NONE {
                neighbours.push(nb.map(|x| if x == NONE { NONE } else { id[x as usize] }));
            }
        }
        self.hidden.sort_unstable();
        Triangulation {
            tets,
            neighbours,
            hidden: self.hidden,
        }
    }
}
