//! Verlet pair list built from linked cells, Lees–Edwards-aware, with the per-contact history
//! carried across rebuilds and re-sorts.
//!
//! The list is a half list in CSR form: pairs (i, j), i < j, sorted by i then j (`row_start`
//! indexes the rows). A transposed index (`col_start`, `col_pair`) lists, for each particle,
//! the pairs where it is the second member, in ascending pair order; the force gather walks
//! both in a fixed order, so results do not depend on the thread count.
//!
//! The per-pair data are structure-of-arrays (`j`, `touching`, `xi`, `force`, `lever`, `roll`,
//! and `i` for the passes that walk pairs rather than rows): the force kernel streams only the
//! second members and the touching flags for the many listed pairs that do not touch, and
//! reads the history only of those that do.
//!
//! History (tangential spring, rolling torque; a scalar along n, `normal`, for a list that
//! keeps one: the lubrication films) is stored per pair. On a rebuild the old touching pairs
//! are compacted into a sorted list and merged into the new (sorted) list — a linear merge,
//! no hashing. On a re-sort the old pairs are first renamed to the new indices (i < j
//! restored by swapping, which flips the sign of the vector history, not of the scalar) and
//! sorted.
//!
//! Lives here: the pair list and its linked-cell search (this file), the hierarchical
//! grids for wide size ratios and walls (`levels`), the linked-cell grid (`grid`), the
//! thinning of a built list (`retain`) and the list in its checkpoint form (`saved`). May
//! import: `base`, `state`, `contact` (the effective mass of a pair).

pub mod grid;
pub mod levels;
#[cfg(test)]
mod levels_tests;
mod retain;
pub mod saved;

use crate::sim::base::vec3::*;
use crate::sim::contact::EffectiveMass;
use crate::sim::neighbour::grid::{listed, wall_particle, Grid};
use crate::sim::state::cell::wrap_coord;
use crate::sim::state::world::World;
use levels::LevelGrids;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// One pair as a record: its members, tangential history and last force output. The list
/// keeps these fields in separate arrays (`PairList::i`, `j`, `xi`, ...); the record is what a
/// checkpoint writes (`PairList::slot`, `PairList::restore_pairs`).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct PairSlot {
    pub i: u32,
    pub j: u32,
    /// Tangential spring ξ (displacement of i relative to j at the contact), m.
    pub xi: V3,
    /// Force on i this step, N (j gets −force).
    pub force: V3,
    /// Torque lever: torque_i = R_i·lever, torque_j = R_j·lever.
    pub lever: V3,
    /// The pair touched at the last force evaluation (its slot holds nonzero data).
    pub touching: bool,
}

/// Rolling history of one pair as a record (the checkpoint's layout of `PairList::roll`).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct RollSlot {
    /// Rolling torque on i (its own history), N·m; j gets −torque.
    pub torque: V3,
}

/// A touching pair carried across a rebuild: its history and its last force output (so that
/// a re-sort outside a step leaves the forces in place).
#[derive(Clone, Copy, Debug)]
struct Carried {
    i: u32,
    j: u32,
    xi: V3,
    roll: V3,
    force: V3,
    lever: V3,
    normal: f64,
}

/// Particles per chunk in the parallel candidate search (amortises rayon task overhead).
const SEARCH_MIN_LEN: usize = 64;
/// Initial per-particle capacity of the candidate buffer (grows on overflow).
const INITIAL_ROW_CAPACITY: usize = 32;

#[derive(Debug, Default)]
pub struct PairList {
    /// Verlet skin, m: pairs closer than Ri + Rj + skin are listed.
    pub skin: f64,
    pub rolling: bool,
    /// First member i of each pair (the kernel walks rows, `row_start`, and never reads it).
    pub i: Vec<u32>,
    /// Second member j > i of each pair.
    pub j: Vec<u32>,
    /// Effective mass m* = 1/(1/m_i + 1/m_j) of each pair, kg, with its square root: fixed
    /// while the pair is listed (masses change only through an invalidation, which rebuilds),
    /// so the kernel reads it instead of the second member's mass.
    pub m_eff: Vec<EffectiveMass>,
    /// The pair touched at the last force evaluation (its history and output are nonzero).
    /// The film list's kernel does not keep these flags: its history is `normal`, zero where
    /// none (the stage sets the flags from it where a record reads them).
    pub touching: Vec<bool>,
    /// Tangential spring ξ (displacement of i relative to j at the contact), m.
    pub xi: Vec<V3>,
    /// Force on i at the last evaluation, N (j gets −force).
    pub force: Vec<V3>,
    /// Torque lever: torque_i = R_i·lever, torque_j = R_j·lever.
    pub lever: Vec<V3>,
    /// Rolling torque on i (its own history), N·m; j gets −roll. Kept only when `rolling`
    /// (empty otherwise).
    pub roll: Vec<V3>,
    /// A scalar history per pair, for a list that keeps one (`keeping_normal_history`: the
    /// lubrication films' Maxwell force along n); empty otherwise. A scalar along n does not
    /// flip when i and j swap.
    pub normal: Vec<f64>,
    /// Whether the list keeps `normal`.
    pub keeps_normal: bool,
    pub row_start: Vec<u32>,
    pub col_start: Vec<u32>,
    pub col_pair: Vec<u32>,
    /// Rebuilds so far.
    pub builds: u64,
    cand: Vec<u32>,
    cand_len: Vec<u32>,
    cap: usize,
    cell_of: Vec<u32>,
    cell_start: Vec<u32>,
    cell_items: Vec<u32>,
    carried: Vec<Carried>,
    /// `carried` already holds the renamed history of a re-sort.
    renamed: bool,
    /// Hierarchical cells for wide size ratios and walls (`neighbour_levels`).
    pub(crate) levels: LevelGrids,
}

/// Mutable views of the per-pair arrays over one range of pairs (what a kernel task owns);
/// `roll` is empty when the list keeps no rolling history, `normal` when it keeps no scalar
/// history.
pub struct PairsMut<'a> {
    pub i: &'a [u32],
    pub j: &'a [u32],
    pub m_eff: &'a [EffectiveMass],
    pub touching: &'a mut [bool],
    pub xi: &'a mut [V3],
    pub force: &'a mut [V3],
    pub lever: &'a mut [V3],
    pub roll: &'a mut [V3],
    pub normal: &'a mut [f64],
}

/// The first `mid` items of a per-pair array that may be empty (kept only by some lists), and
/// the rest.
fn split_kept<T>(v: &mut [T], mid: usize) -> (&mut [T], &mut [T]) {
    if v.is_empty() {
        (v, &mut [][..])
    } else {
        v.split_at_mut(mid)
    }
}

impl<'a> PairsMut<'a> {
    /// Number of pairs in the range.
    pub fn len(&self) -> usize {
        self.j.len()
    }
    pub fn is_empty(&self) -> bool {
        self.j.is_empty()
    }
    /// The same views, borrowed for a shorter while (a pass that runs in phases).
    pub fn reborrow(&mut self) -> PairsMut<'_> {
        PairsMut {
            i: self.i,
            j: self.j,
            m_eff: self.m_eff,
            touching: &mut *self.touching,
            xi: &mut *self.xi,
            force: &mut *self.force,
            lever: &mut *self.lever,
            roll: &mut *self.roll,
            normal: &mut *self.normal,
        }
    }

    /// The first `mid` pairs and the rest.
    pub fn split_at(self, mid: usize) -> (PairsMut<'a>, PairsMut<'a>) {
        let (i0, i1) = self.i.split_at(mid);
        let (j0, j1) = self.j.split_at(mid);
        let (m0, m1) = self.m_eff.split_at(mid);
        let (t0, t1) = self.touching.split_at_mut(mid);
        let (x0, x1) = self.xi.split_at_mut(mid);
        let (f0, f1) = self.force.split_at_mut(mid);
        let (l0, l1) = self.lever.split_at_mut(mid);
        let (r0, r1) = split_kept(self.roll, mid);
        let (n0, n1) = split_kept(self.normal, mid);
        (
            PairsMut {
                i: i0,
                j: j0,
                m_eff: m0,
                touching: t0,
                xi: x0,
                force: f0,
                lever: l0,
                roll: r0,
                normal: n0,
            },
            PairsMut {
                i: i1,
                j: j1,
                m_eff: m1,
                touching: t1,
                xi: x1,
                force: f1,
                lever: l1,
                roll: r1,
                normal: n1,
            },
        )
    }

    /// Run `f` on consecutive ranges of `len` pairs (the last one shorter), each with its
    /// own slot of `out` (one per range), in parallel by halving the run between two rayon
    /// tasks: no per-call allocation, and each range's work is the same whichever thread
    /// takes it.
    pub fn par_ranges<T: Send>(
        self,
        len: usize,
        out: &mut [T],
        f: &(impl Fn(PairsMut<'_>, &mut T) + Sync),
    ) {
        match out.len() {
            0 => {}
            1 => f(self, &mut out[0]),
            count => {
                let half = count / 2;
                let mid = (half * len).min(self.len());
                let (a, b) = self.split_at(mid);
                let (out_a, out_b) = out.split_at_mut(half);
                rayon::join(
                    || a.par_ranges(len, out_a, f),
                    || b.par_ranges(len, out_b, f),
                );
            }
        }
    }
}

impl PairList {
    pub fn new(skin: f64, rolling: bool) -> PairList {
        PairList {
            skin,
            rolling,
            cap: INITIAL_ROW_CAPACITY,
            ..Default::default()
        }
    }

    /// The same list keeping a scalar history per pair (`normal`).
    pub fn keeping_normal_history(self) -> PairList {
        PairList {
            keeps_normal: true,
            ..self
        }
    }

    /// Largest listing distance 2 R_max + skin, m.
    pub fn reach(&self, w: &World) -> f64 {
        2.0 * w.radius.iter().cloned().fold(0.0, f64::max) + self.skin
    }

    /// Re-sort the particles of `w` in cell order (for memory locality), renaming the history.
    /// Call `build` right after.
    pub fn resort(&mut self, w: &mut World) -> Option<Vec<u32>> {
        let n = w.len();
        let order: Vec<u32> = match Grid::new(&w.cell, self.reach(w)) {
            Some(grid) => {
                self.bin(w, &grid);
                self.cell_items.clone()
            }
            None if levels::grains_span_levels(w) => {
                self.levels.bin(w, self.skin);
                self.levels.fine_order(w)
            }
            None => return None,
        };
        let mut rank = vec![0u32; n];
        for (new, &old) in order.iter().enumerate() {
            rank[old as usize] = new as u32;
        }
        w.permute(&order);
        self.collect_carried(Some(&rank));
        self.renamed = true;
        Some(order)
    }

    /// Rebuild the list for the current positions, keeping the history of touching pairs.
    pub fn build(&mut self, w: &World) {
        if !self.renamed {
            self.collect_carried(None);
        }
        self.renamed = false;
        let n = w.len();
        if levels::applies(w) {
            self.build_levels(w);
        } else {
            self.build_cells(w);
        }
        self.fill_effective_masses(&w.inv_mass);
        self.clear_history();
        self.merge_carried();
        self.transpose(n);
        self.builds += 1;
    }

    /// The rows from the hierarchical cells (`neighbour_levels`), in chunks of particles.
    fn build_levels(&mut self, w: &World) {
        let n = w.len();
        self.levels.bin(w, self.skin);
        let (levels, skin) = (&self.levels, self.skin);
        let chunks: Vec<(Vec<u32>, Vec<u32>)> = (0..n.div_ceil(SEARCH_MIN_LEN))
            .into_par_iter()
            .map(|c| {
                let mut js = Vec::new();
                let mut ends = Vec::with_capacity(SEARCH_MIN_LEN);
                for i in c * SEARCH_MIN_LEN..((c + 1) * SEARCH_MIN_LEN).min(n) {
                    let start = js.len();
                    levels.search(w, i, skin, &mut js);
                    js[start..].sort_unstable();
                    ends.push(js.len() as u32);
                }
                (js, ends)
            })
            .collect();
        self.row_start.clear();
        self.row_start.push(0);
        self.i.clear();
        self.j.clear();
        let mut i = 0u32;
        for (js, ends) in &chunks {
            let base = self.j.len() as u32;
            self.j.extend_from_slice(js);
            for &e in ends {
                self.i.resize((base + e) as usize, i);
                self.row_start.push(base + e);
                i += 1;
            }
        }
    }

    /// The rows from the single linked-cell grid of edge 2 R_max + skin.
    fn build_cells(&mut self, w: &World) {
        let n = w.len();
        let reach = self.reach(w);
        let grid = Grid::new(&w.cell, reach);
        if let Some(g) = &grid {
            self.bin(w, g);
        }
        loop {
            self.cand.resize(n * self.cap, 0);
            self.cand_len.resize(n, 0);
            let cap = self.cap;
            let skin = self.skin;
            let (cell_start, cell_items) = (&self.cell_start, &self.cell_items);
            self.cand
                .par_chunks_mut(cap)
                .zip(self.cand_len.par_iter_mut())
                .enumerate()
                .with_min_len(SEARCH_MIN_LEN)
                .for_each(|(i, (row, len))| {
                    *len = match &grid {
                        Some(g) => search_cells(w, g, cell_start, cell_items, i, skin, row),
                        None => search_all(w, i, skin, row),
                    };
                    let k = (*len as usize).min(cap);
                    row[..k].sort_unstable();
                });
            let longest = self.cand_len.iter().cloned().max().unwrap_or(0) as usize;
            if longest <= cap {
                break;
            }
            self.cap = longest.next_power_of_two();
        }
        // CSR rows and the pairs.
        self.row_start.clear();
        self.row_start.push(0);
        self.i.clear();
        self.j.clear();
        for i in 0..n {
            let len = self.cand_len[i] as usize;
            let row = &self.cand[i * self.cap..i * self.cap + len];
            self.j.extend_from_slice(row);
            self.i.resize(self.j.len(), i as u32);
            self.row_start.push(self.j.len() as u32);
        }
    }

    /// Counting sort of the particles into cells: `cell_items[cell_start[c]..cell_start[c+1]]`.
    fn bin(&mut self, w: &World, g: &Grid) {
        let nc = g.n[0] * g.n[1] * g.n[2];
        self.cell_of.clear();
        self.cell_of.extend(w.pos.iter().map(|&p| g.of(p) as u32));
        self.cell_start.clear();
        self.cell_start.resize(nc + 1, 0);
        for &c in &self.cell_of {
            self.cell_start[c as usize + 1] += 1;
        }
        for c in 0..nc {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.cell_items.resize(w.len(), 0);
        let mut fill: Vec<u32> = self.cell_start[..nc].to_vec();
        for (i, &c) in self.cell_of.iter().enumerate() {
            self.cell_items[fill[c as usize] as usize] = i as u32;
            fill[c as usize] += 1;
        }
    }

    /// The effective mass of every pair from the particles' inverse masses.
    fn fill_effective_masses(&mut self, inv_mass: &[f64]) {
        self.m_eff.clear();
        self.m_eff
            .extend(self.i.iter().zip(&self.j).map(|(&i, &j)| {
                EffectiveMass::new(1.0 / (inv_mass[i as usize] + inv_mass[j as usize]))
            }));
    }

    /// Zeroed history and outputs for the current pairs (none touching).
    fn clear_history(&mut self) {
        let m = self.j.len();
        for v in [&mut self.xi, &mut self.force, &mut self.lever] {
            v.clear();
            v.resize(m, [0.0; 3]);
        }
        self.touching.clear();
        self.touching.resize(m, false);
        self.roll.clear();
        if self.rolling {
            self.roll.resize(m, [0.0; 3]);
        }
        self.normal.clear();
        if self.keeps_normal {
            self.normal.resize(m, 0.0);
        }
    }

    /// Compact the touching pairs (nonzero history or force), renamed by `rank` (old → new
    /// index) if given. Swapping i and j flips the normal: the force, the tangential history
    /// and the rolling torque change sign, the lever (−n × Ft) does not.
    fn collect_carried(&mut self, rank: Option<&[u32]>) {
        self.carried.clear();
        for p in 0..self.j.len() {
            if !self.touching[p] {
                continue;
            }
            let mut c = Carried {
                i: self.i[p],
                j: self.j[p],
                xi: self.xi[p],
                roll: if self.rolling { self.roll[p] } else { [0.0; 3] },
                force: self.force[p],
                lever: self.lever[p],
                normal: if self.keeps_normal {
                    self.normal[p]
                } else {
                    0.0
                },
            };
            if let Some(r) = rank {
                c.i = r[c.i as usize];
                c.j = r[c.j as usize];
                if c.i > c.j {
                    std::mem::swap(&mut c.i, &mut c.j);
                    c.xi = scale(c.xi, -1.0);
                    c.roll = scale(c.roll, -1.0);
                    c.force = scale(c.force, -1.0);
                }
            }
            self.carried.push(c);
        }
        if rank.is_some() {
            self.carried
                .sort_unstable_by_key(|c| ((c.i as u64) << 32) | c.j as u64);
        }
    }

    /// Linear merge of the (sorted) carried history into the (sorted, cleared) new pairs.
    fn merge_carried(&mut self) {
        let key = |i: u32, j: u32| ((i as u64) << 32) | j as u64;
        let mut c = 0;
        for p in 0..self.j.len() {
            let k = key(self.i[p], self.j[p]);
            while c < self.carried.len() && key(self.carried[c].i, self.carried[c].j) < k {
                c += 1;
            }
            if c < self.carried.len() && key(self.carried[c].i, self.carried[c].j) == k {
                let h = &self.carried[c];
                self.xi[p] = h.xi;
                self.force[p] = h.force;
                self.lever[p] = h.lever;
                self.touching[p] = true;
                if self.rolling {
                    self.roll[p] = h.roll;
                }
                if self.keeps_normal {
                    self.normal[p] = h.normal;
                }
                c += 1;
            }
        }
        self.carried.clear();
    }

    /// Mutable views of every pair's arrays, and the row starts.
    pub fn pairs_mut(&mut self) -> (PairsMut<'_>, &[u32]) {
        let pairs = PairsMut {
            i: &self.i,
            j: &self.j,
            m_eff: &self.m_eff,
            touching: &mut self.touching,
            xi: &mut self.xi,
            force: &mut self.force,
            lever: &mut self.lever,
            roll: &mut self.roll,
            normal: &mut self.normal,
        };
        (pairs, &self.row_start)
    }

    /// Pair `p` as a record.
    pub fn slot(&self, p: usize) -> PairSlot {
        PairSlot {
            i: self.i[p],
            j: self.j[p],
            xi: self.xi[p],
            force: self.force[p],
            lever: self.lever[p],
            touching: self.touching[p],
        }
    }

    /// Replace the pairs by `slots` (sorted by i then j, i < j, members below `n`) and their
    /// rolling histories (one per slot when `rolling`, else none), rebuilding the row and
    /// column indices and the effective masses (from the `n` inverse masses; a checkpoint
    /// load).
    pub(crate) fn restore_pairs(
        &mut self,
        inv_mass: &[f64],
        slots: &[PairSlot],
        roll: &[RollSlot],
    ) {
        let n = inv_mass.len();
        self.i = slots.iter().map(|s| s.i).collect();
        self.j = slots.iter().map(|s| s.j).collect();
        self.fill_effective_masses(inv_mass);
        self.touching = slots.iter().map(|s| s.touching).collect();
        self.xi = slots.iter().map(|s| s.xi).collect();
        self.force = slots.iter().map(|s| s.force).collect();
        self.lever = slots.iter().map(|s| s.lever).collect();
        self.roll = roll.iter().map(|r| r.torque).collect();
        // A scalar history is not in the slots: its owner restores it (zero until then).
        self.normal.clear();
        if self.keeps_normal {
            self.normal.resize(slots.len(), 0.0);
        }
        self.row_start.clear();
        self.row_start.resize(n + 1, 0);
        for &i in &self.i {
            self.row_start[i as usize + 1] += 1;
        }
        for k in 0..n {
            self.row_start[k + 1] += self.row_start[k];
        }
        self.transpose(n);
    }

    /// Fill the transposed index from the pairs (after a build or a checkpoint load).
    fn transpose(&mut self, n: usize) {
        self.col_start.clear();
        self.col_start.resize(n + 1, 0);
        for &j in &self.j {
            self.col_start[j as usize + 1] += 1;
        }
        for i in 0..n {
            self.col_start[i + 1] += self.col_start[i];
        }
        self.col_pair.resize(self.j.len(), 0);
        let mut fill: Vec<u32> = self.col_start[..n].to_vec();
        for (p, &j) in self.j.iter().enumerate() {
            self.col_pair[fill[j as usize] as usize] = p as u32;
            fill[j as usize] += 1;
        }
    }

    /// Number of pairs currently listed.
    pub fn len(&self) -> usize {
        self.j.len()
    }
    pub fn is_empty(&self) -> bool {
        self.j.is_empty()
    }
}

#[inline(always)]
fn push(row: &mut [u32], len: &mut u32, j: usize) {
    if (*len as usize) < row.len() {
        row[*len as usize] = j as u32;
    }
    *len += 1;
}

/// Candidates j > i of particle i from the 27 surrounding cells; across a y face the row of
/// cells is the sheared image, so its x column is taken around x_i ∓ δ.
fn search_cells(
    w: &World,
    g: &Grid,
    cell_start: &[u32],
    cell_items: &[u32],
    i: usize,
    skin: f64,
    row: &mut [u32],
) -> u32 {
    let p = w.pos[i];
    let c = [g.coord(p[0], 0), g.coord(p[1], 1), g.coord(p[2], 2)];
    let mut len = 0u32;
    let wall_i = wall_particle(w, i);
    for dz in [g.n[2] - 1, 0, 1] {
        let cz = (c[2] + dz) % g.n[2];
        for dy in [-1i64, 0, 1] {
            let cy_raw = c[1] as i64 + dy;
            let (cy, cx_center) = if cy_raw >= g.n[1] as i64 {
                (0, g.coord(wrap_coord(p[0] - w.cell.offset, w.cell.l[0]), 0))
            } else if cy_raw < 0 {
                (
                    g.n[1] - 1,
                    g.coord(wrap_coord(p[0] + w.cell.offset, w.cell.l[0]), 0),
                )
            } else {
                (cy_raw as usize, c[0])
            };
            for dx in [g.n[0] - 1, 0, 1] {
                let cx = (cx_center + dx) % g.n[0];
                let cell = g.index([cx, cy, cz]);
                for &j in &cell_items[cell_start[cell] as usize..cell_start[cell + 1] as usize] {
                    let j = j as usize;
                    if j > i && !(wall_i && !w.is_grain(j)) && listed(w, i, j, skin) {
                        push(row, &mut len, j);
                    }
                }
            }
        }
    }
    len
}

/// All-pairs search for systems too small for a 3×3×3 grid.
fn search_all(w: &World, i: usize, skin: f64, row: &mut [u32]) -> u32 {
    let mut len = 0u32;
    let wall_i = wall_particle(w, i);
    for j in i + 1..w.len() {
        if !(wall_i && !w.is_grain(j)) && listed(w, i, j, skin) {
            push(row, &mut len, j);
        }
    }
    len
}
