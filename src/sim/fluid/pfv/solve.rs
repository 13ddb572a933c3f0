//! The pore-pressure solve: mass balance Σ_j K_ij (p_i − p_j) = −dV_i/dt in every free pore
//! (Chareyre et al. 2012, eq. 9), imposed-pressure pores moved to the right-hand side — an
//! SPD graph Laplacian, factorised with faer's sparse Cholesky (nested-dissection ordering of the pore centres,
//! AMD without them). The symbolic
//! factorisation is kept for the mesh's life; `refactor` redoes only the numeric one, on the
//! stored factor, when the conductances change; `solve` is two triangular solves in place,
//! plus, on the first solve of each factor and every `RECHECK_SOLVES`-th after it, one
//! residual sweep over the throats, refining only when the backward error is above round-off.
//!
//! Free pores in a cluster joined to no imposed-pressure pore (cut off by closed throats) have
//! no defined pressure in an incompressible fluid; they are left out of the system and given
//! p = 0 (counted in `isolated`).
//!
//! A compressible fluid (bulk modulus K_f) adds the storage term V_f,i/K_f · dp_i/dt to each
//! free pore's balance, backward Euler (Yade's `fluidBulkModulus`): C_i = V_f,i/(K_f Δt) on the
//! diagonal and C_i p_i(t − Δt) on the right-hand side (`with_storage`, then `solve` reads the
//! previous pressures from `p`). Every free pore then has a pressure, isolated or not.

use super::network::{Network, PoreKind, NO_PORE};
use super::ordering::nested_dissection;
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LltRef, SymbolicCholesky,
    SymmetricOrdering,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// At most this many steps of iterative refinement after the direct solve. The residual is
/// taken throat by throat from pressure differences: the conductances of one packing span many
/// decades (a throat between two nearly coincident power centres has a huge K), and a residual
/// formed as A p would lose the digits it is meant to measure.
pub const MAX_REFINEMENT_STEPS: usize = 2;

/// A solve is converged when its componentwise backward error (Oettli–Prager),
/// max_i |r_i| / (|b_i| + C_i |p_i| + Σ_j K_ij (|p_i| + |p_j|)), is under this: the computed
/// pressures then solve a system within a few hundred ulps of the given one in every
/// coefficient. Sparse Cholesky is backward stable, so a solve nearly always meets it
/// straight from the factor (measured: ≈ 4 ulps on 10⁴-pore packings) and pays one residual
/// sweep over the throats, not a second pair of triangular solves.
pub const BACKWARD_ERROR_TOLERANCE: f64 = 1.0e-13;

/// A factor whose first solve meets `BACKWARD_ERROR_TOLERANCE` straight from the factor is
/// trusted for the next `RECHECK_SOLVES` − 1 solves, and every `RECHECK_SOLVES`-th is checked
/// again. The computed Cholesky factor solves (A + ΔA) x = b with |ΔA| ≤ γ_n |L||Lᵀ| for every
/// b, so its backward error is the factor's property, not the right-hand side's; the check
/// (one residual sweep over the throats) cost about an eighth of a later solve (0.82 → 0.71 ms
/// at N = 1900). A factor whose check needs refinement is checked, and refined, at every
/// solve.
pub const RECHECK_SOLVES: u32 = 64;

/// No matrix slot (a throat end at an imposed or isolated pore).
const NO_SLOT: u32 = u32::MAX;

/// A factorised pressure system of one network. The lower triangle of the Laplacian is kept
/// in CSC form with, per throat, the slots its conductance adds to, so a refactorisation only
/// refills the values; the factor, its workspace and the right-hand side are allocated once
/// per mesh, and the factorisation and the solves run on one thread (`Par::Seq`).
pub struct PressureSolver {
    /// Unknown of each pore (NO_PORE: imposed or isolated).
    unknown: Vec<u32>,
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    values: Vec<f64>,
    /// Per throat: the slots of K in `values` (diagonal at a, diagonal at b, off-diagonal).
    slots: Vec<[u32; 3]>,
    symbolic: SymbolicCholesky<usize>,
    factor: Vec<f64>,
    mem: MemBuffer,
    /// Free pores without a path to an imposed pressure.
    pub isolated: usize,
    rhs: Vec<f64>,
    /// Scratch: each unknown's |b| + |A| |p| in the residual, m³/s.
    through: Vec<f64>,
    /// Storage C_u = V_f/(K_f Δt) of each unknown, m³/Pa (empty: incompressible).
    storage: Vec<f64>,
    /// The previous pressures of the unknowns (compressible only), Pa.
    prev: Vec<f64>,
    /// The throats from an unknown to an imposed pressure (their K moves to the right-hand
    /// side).
    boundary: Vec<u32>,
    /// The current factor's first solve met the tolerance unrefined; solves since the last
    /// check (see `RECHECK_SOLVES`).
    verified: bool,
    since_check: u32,
}

fn find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let g = parent[parent[i as usize] as usize];
        parent[i as usize] = g;
        i = g;
    }
    i
}

/// The unknowns of `net`: a number for each free pore joined by open throats to an imposed
/// pressure, NO_PORE for the others; and the count of isolated free pores.
fn number_unknowns(net: &Network, storage: Option<&[f64]>) -> (Vec<u32>, usize, usize) {
    let np = net.pores();
    // Clusters of pores joined by open throats; a cluster is solved if it holds an imposed
    // pressure.
    let mut parent: Vec<u32> = (0..np as u32).collect();
    for t in &net.throats {
        let (a, b) = (find(&mut parent, t.a), find(&mut parent, t.b));
        if a != b {
            parent[a.max(b) as usize] = a.min(b);
        }
    }
    let mut anchored = vec![false; np];
    for i in 0..np {
        // A compressible pore's storage anchors its own pressure (a pore of no fluid volume
        // has none).
        if net.kind[i] != PoreKind::Free || storage.is_some_and(|c| c[i] > 0.0) {
            let root = find(&mut parent, i as u32);
            anchored[root as usize] = true;
        }
    }
    let mut unknown = vec![NO_PORE; np];
    let (mut n, mut isolated) = (0usize, 0usize);
    for i in 0..np {
        if net.kind[i] != PoreKind::Free {
            continue;
        }
        if anchored[find(&mut parent, i as u32) as usize] {
            unknown[i] = n as u32;
            n += 1;
        } else {
            isolated += 1;
        }
    }
    (unknown, n, isolated)
}

/// The pattern of the lower triangle over the unknowns (CSC, rows sorted in each column) and
/// each throat's slots in it. Two tetrahedra share at most one facet, so no pair of unknowns
/// has two throats.
fn pattern(net: &Network, unknown: &[u32], n: usize) -> (Vec<usize>, Vec<usize>, Vec<[u32; 3]>) {
    let mut count = vec![1usize; n]; // the diagonal
    for t in &net.throats {
        let (ua, ub) = (unknown[t.a as usize], unknown[t.b as usize]);
        if ua != NO_PORE && ub != NO_PORE {
            count[ua.min(ub) as usize] += 1;
        }
    }
    let mut col_ptr = Vec::with_capacity(n + 1);
    col_ptr.push(0);
    for c in &count {
        col_ptr.push(col_ptr.last().copied().unwrap_or(0) + c);
    }
    let nnz = col_ptr[n];
    let mut row_idx = vec![0usize; nnz];
    let mut fill: Vec<usize> = col_ptr[..n].to_vec();
    for (j, f) in fill.iter_mut().enumerate() {
        row_idx[*f] = j;
        *f += 1;
    }
    let mut slots = Vec::with_capacity(net.throats.len());
    for t in &net.throats {
        let (ua, ub) = (unknown[t.a as usize], unknown[t.b as usize]);
        let diag = |u: u32| {
            if u == NO_PORE {
                NO_SLOT
            } else {
                col_ptr[u as usize] as u32
            }
        };
        let mut s = [diag(ua), diag(ub), NO_SLOT];
        if ua != NO_PORE && ub != NO_PORE {
            let (lo, hi) = (ua.min(ub) as usize, ua.max(ub) as usize);
            row_idx[fill[lo]] = hi;
            s[2] = fill[lo] as u32;
            fill[lo] += 1;
        }
        slots.push(s);
    }
    // Sort each column's off-diagonal rows (the diagonal stays first), carrying the slots.
    let mut order: Vec<u32> = vec![NO_SLOT; nnz];
    for (t, s) in slots.iter().enumerate() {
        if s[2] != NO_SLOT {
            order[s[2] as usize] = t as u32;
        }
    }
    let mut buf: Vec<(usize, u32)> = Vec::new();
    for j in 0..n {
        let (a, b) = (col_ptr[j] + 1, col_ptr[j + 1]);
        buf.clear();
        buf.extend((a..b).map(|k| (row_idx[k], order[k])));
        buf.sort_unstable_by_key(|e| e.0);
        for (k, (r, t)) in (a..b).zip(buf.iter()) {
            row_idx[k] = *r;
            slots[*t as usize][2] = k as u32;
        }
    }
    (col_ptr, row_idx, slots)
}

/// The symmetric adjacency (CSR) of the lower-triangle pattern, the diagonal left out.
fn adjacency(col_ptr: &[usize], row_idx: &[usize]) -> (Vec<usize>, Vec<u32>) {
    let n = col_ptr.len() - 1;
    let mut deg = vec![0usize; n];
    for j in 0..n {
        for &i in &row_idx[col_ptr[j] + 1..col_ptr[j + 1]] {
            deg[i] += 1;
            deg[j] += 1;
        }
    }
    let mut start = Vec::with_capacity(n + 1);
    start.push(0);
    for d in &deg {
        start.push(start.last().copied().unwrap_or(0) + d);
    }
    let mut fill = start[..n].to_vec();
    let mut adj = vec![0u32; start[n]];
    for j in 0..n {
        for &i in &row_idx[col_ptr[j] + 1..col_ptr[j + 1]] {
            adj[fill[i]] = j as u32;
            fill[i] += 1;
            adj[fill[j]] = i as u32;
            fill[j] += 1;
        }
    }
    (start, adj)
}

impl PressureSolver {
    /// Number the unknowns, factorise symbolically and numerically (incompressible fluid).
    pub fn new(net: &Network) -> Result<PressureSolver, String> {
        PressureSolver::with_storage(net, None)
    }

    /// As `new`, with the storage C_i = V_f,i/(K_f Δt) of each pore (m³/Pa; None:
    /// incompressible).
    pub fn with_storage(net: &Network, storage: Option<&[f64]>) -> Result<PressureSolver, String> {
        let (unknown, n, isolated) = number_unknowns(net, storage);
        if n == 0 {
            return Err("the pore network has no free pore joined to the imposed pressures".into());
        }
        let (col_ptr, row_idx, slots) = pattern(net, &unknown, n);
        let a = SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx);
        // Nested dissection of the pores' positions when the network has them, else AMD.
        let fwd = (net.centre.len() == net.pores()).then(|| {
            let mut pos = vec![[0.0; 3]; n];
            for (i, u) in unknown.iter().enumerate() {
                if *u != NO_PORE {
                    pos[*u as usize] = net.centre[i];
                }
            }
            let (start, adj) = adjacency(&col_ptr, &row_idx);
            nested_dissection(&pos, &start, &adj)
        });
        let inv = fwd.as_ref().map(|f| {
            let mut inv = vec![0usize; n];
            f.iter().enumerate().for_each(|(k, &i)| inv[i] = k);
            inv
        });
        let ordering = match (&fwd, &inv) {
            (Some(f), Some(i)) => SymmetricOrdering::Custom(PermRef::new_checked(f, i, n)),
            _ => SymmetricOrdering::Amd,
        };
        let symbolic = factorize_symbolic_cholesky(
            a,
            Side::Lower,
            ordering,
            CholeskySymbolicParams::default(),
        )
        .map_err(|e| format!("symbolic Cholesky failed: {e:?}"))?;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
        ]);
        let factor = vec![0.0; symbolic.len_val()];
        let boundary = net
            .throats
            .iter()
            .enumerate()
            .filter(|(_, t)| {
                (unknown[t.a as usize] == NO_PORE) != (unknown[t.b as usize] == NO_PORE)
            })
            .map(|(i, _)| i as u32)
            .collect();
        let mut s = PressureSolver {
            boundary,
            verified: false,
            since_check: 0,
            values: vec![0.0; row_idx.len()],
            unknown,
            n,
            col_ptr,
            row_idx,
            slots,
            symbolic,
            factor,
            mem: MemBuffer::new(req),
            isolated,
            rhs: vec![0.0; n],
            through: vec![0.0; n],
            storage: Vec::new(),
            prev: Vec::new(),
        };
        if let Some(c) = storage {
            s.storage = vec![0.0; n];
            s.prev = vec![0.0; n];
            for (i, u) in s.unknown.iter().enumerate() {
                if *u != NO_PORE {
                    s.storage[*u as usize] = c[i];
                }
            }
        }
        s.refactor(net)?;
        Ok(s)
    }

    /// Unknowns in the system.
    pub fn unknowns(&self) -> usize {
        self.n
    }

    /// Values stored in the Cholesky factor (its fill: what a solve reads twice).
    pub fn factor_len(&self) -> usize {
        self.factor.len()
    }

    /// New conductances on the same mesh (same throats, same pattern): the values refilled
    /// in place and the numeric factorisation redone on the stored factor.
    pub fn refactor(&mut self, net: &Network) -> Result<(), String> {
        self.values.iter_mut().for_each(|v| *v = 0.0);
        for (t, s) in net.throats.iter().zip(&self.slots) {
            if s[0] != NO_SLOT {
                self.values[s[0] as usize] += t.k;
            }
            if s[1] != NO_SLOT {
                self.values[s[1] as usize] += t.k;
            }
            if s[2] != NO_SLOT {
                self.values[s[2] as usize] = -t.k;
            }
        }
        for (u, c) in self.storage.iter().enumerate() {
            self.values[self.col_ptr[u]] += c;
        }
        let a = SparseColMatRef::new(
            SymbolicSparseColMatRef::new_checked(
                self.n,
                self.n,
                &self.col_ptr,
                None,
                &self.row_idx,
            ),
            &self.values,
        );
        self.symbolic
            .factorize_numeric_llt(
                &mut self.factor,
                a,
                Side::Lower,
                Default::default(),
                Par::Seq,
                MemStack::new(&mut self.mem),
                Default::default(),
            )
            .map_err(|e| format!("Cholesky failed (matrix not positive definite): {e:?}"))?;
        self.verified = false;
        Ok(())
    }

    /// `rhs` ← A⁻¹ `rhs`, in place.
    fn back_substitute(&mut self) {
        LltRef::new(&self.symbolic, &self.factor).solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(&mut self.rhs, self.n, 1),
            Par::Seq,
            MemStack::new(&mut self.mem),
        );
    }

    /// `rhs` ← −dV_i/dt of each unknown pore (zero for a fixed packing), plus C_i p_i(t − Δt)
    /// of a compressible fluid.
    fn start_rhs(&mut self, dvdt: Option<&[f64]>) {
        self.rhs.iter_mut().for_each(|b| *b = 0.0);
        for ((b, c), p) in self.rhs.iter_mut().zip(&self.storage).zip(&self.prev) {
            *b = c * p;
        }
        if let Some(dv) = dvdt {
            for (i, u) in self.unknown.iter().enumerate() {
                if *u != NO_PORE {
                    self.rhs[*u as usize] -= dv[i];
                }
            }
        }
    }

    /// Pore pressures `p` (Pa, one per pore) for inlet/outlet pressures and volume rates
    /// `dvdt` (m³/s per pore; None: a fixed packing). A compressible system reads the
    /// previous step's pressures from `p`.
    pub fn solve(
        &mut self,
        net: &Network,
        p_in: f64,
        p_out: f64,
        dvdt: Option<&[f64]>,
        p: &mut [f64],
    ) {
        let imposed = |i: usize| match net.kind[i] {
            PoreKind::Inlet => p_in,
            PoreKind::Outlet => p_out,
            PoreKind::Free => 0.0,
        };
        if !self.storage.is_empty() {
            for (i, u) in self.unknown.iter().enumerate() {
                if *u != NO_PORE {
                    self.prev[*u as usize] = p[i];
                }
            }
        }
        self.start_rhs(dvdt);
        for &b in &self.boundary {
            let t = &net.throats[b as usize];
            let (ua, ub) = (self.unknown[t.a as usize], self.unknown[t.b as usize]);
            if ua != NO_PORE {
                self.rhs[ua as usize] += t.k * imposed(t.b as usize);
            } else {
                self.rhs[ub as usize] += t.k * imposed(t.a as usize);
            }
        }
        self.back_substitute();
        for (i, u) in self.unknown.iter().enumerate() {
            p[i] = if *u != NO_PORE {
                self.rhs[*u as usize]
            } else {
                imposed(i)
            };
        }
        self.since_check += 1;
        if self.verified && self.since_check < RECHECK_SOLVES {
            return;
        }
        self.since_check = 0;
        // Refine until the backward error is at round-off (usually no step is needed).
        for step in 0..=MAX_REFINEMENT_STEPS {
            let omega = self.residual(net, dvdt, p);
            if step == 0 {
                self.verified = omega <= BACKWARD_ERROR_TOLERANCE;
            }
            if omega <= BACKWARD_ERROR_TOLERANCE || step == MAX_REFINEMENT_STEPS {
                break;
            }
            self.back_substitute();
            for (i, u) in self.unknown.iter().enumerate() {
                if *u != NO_PORE {
                    p[i] += self.rhs[*u as usize];
                }
            }
        }
    }

    /// `rhs` ← the residual of each unknown's balance, b_i − C_i p_i − Σ_j K_ij (p_i − p_j)
    /// with b_i = −dV_i/dt + C_i p_i⁻, throat by throat; returns the componentwise backward
    /// error of `p` (see `BACKWARD_ERROR_TOLERANCE`).
    fn residual(&mut self, net: &Network, dvdt: Option<&[f64]>, p: &[f64]) -> f64 {
        self.start_rhs(dvdt);
        let through = &mut self.through;
        through.iter_mut().for_each(|t| *t = 0.0);
        for (i, u) in self.unknown.iter().enumerate() {
            if *u == NO_PORE {
                continue;
            }
            let u = *u as usize;
            through[u] = self.rhs[u].abs();
            if !self.storage.is_empty() {
                let c = self.storage[u];
                through[u] += c * p[i].abs();
                self.rhs[u] -= c * p[i];
            }
        }
        for t in &net.throats {
            let (pa, pb) = (p[t.a as usize], p[t.b as usize]);
            let q = t.k * (pa - pb);
            let size = t.k * (pa.abs() + pb.abs());
            let (ua, ub) = (self.unknown[t.a as usize], self.unknown[t.b as usize]);
            if ua != NO_PORE {
                self.rhs[ua as usize] -= q;
                through[ua as usize] += size;
            }
            if ub != NO_PORE {
                self.rhs[ub as usize] += q;
                through[ub as usize] += size;
            }
        }
        // An unknown with no throughput at all (p = 0 and no source) has r = 0 exactly.
        self.rhs
            .iter()
            .zip(through.iter())
            .fold(0.0f64, |m, (r, t)| {
                if *t > 0.0 {
                    m.max(r.abs() / t)
                } else {
                    m.max(r.abs())
                }
            })
    }
}

/// Volume flux into the network through the inlet pores and out through the outlet pores,
/// m³/s: Σ K (p_inlet − p_j) over throats leaving an inlet pore, Σ K (p_j − p_outlet) over
/// throats entering an outlet pore.
pub fn fluxes(net: &Network, p: &[f64]) -> (f64, f64) {
    let (mut q_in, mut q_out) = (0.0, 0.0);
    for t in &net.throats {
        let (ka, kb) = (net.kind[t.a as usize], net.kind[t.b as usize]);
        let q_ab = t.k * (p[t.a as usize] - p[t.b as usize]);
        if ka == PoreKind::Inlet && kb != PoreKind::Inlet {
            q_in += q_ab;
        }
        if kb == PoreKind::Inlet && ka != PoreKind::Inlet {
            q_in -= q_ab;
        }
        if kb == PoreKind::Outlet && ka != PoreKind::Outlet {
            q_out += q_ab;
        }
        if ka == PoreKind::Outlet && kb != PoreKind::Outlet {
            q_out -= q_ab;
        }
    }
    (q_in, q_out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::fluid::pfv::network::Throat;

    /// A network of pores `kind` joined by `throats` (no geometry: the solve needs none).
    fn network(kind: Vec<PoreKind>, throats: Vec<Throat>) -> Network {
        Network {
            fluid_volume: vec![1.0; kind.len()],
            kind,
            throats,
            ..Network::default()
        }
    }

    /// The componentwise backward error of `p`, computed here independently of the solver:
    /// max_i |b_i − Σ_j K_ij (p_i − p_j)| / (|b_i| + Σ_j K_ij (|p_i| + |p_j|)) over free pores.
    fn backward_error(net: &Network, dv: &[f64], p: &[f64]) -> f64 {
        let n = net.kind.len();
        let (mut r, mut size) = (vec![0.0; n], vec![0.0; n]);
        for i in 0..n {
            r[i] = -dv[i];
            size[i] = dv[i].abs();
        }
        for t in &net.throats {
            let (a, b) = (t.a as usize, t.b as usize);
            let q = t.k * (p[a] - p[b]);
            r[a] -= q;
            r[b] += q;
            size[a] += t.k * (p[a].abs() + p[b].abs());
            size[b] += t.k * (p[a].abs() + p[b].abs());
        }
        (0..n)
            .filter(|&i| net.kind[i] == PoreKind::Free)
            .map(|i| r[i].abs() / size[i])
            .fold(0.0, f64::max)
    }

    /// A 12 × 12 × 12 lattice of pores, inlet and outlet faces along x, with conductances
    /// log-uniform over twelve decades and random volume sources: the solve's pressures have a
    /// backward error at round-off (so the refinement's stopping test is met for the right
    /// reason), and the fluid balance closes: inflow + Σ sources = outflow.
    #[test]
    fn pressures_on_conductances_over_twelve_decades_are_backward_stable() {
        let m = 12u32;
        let id = |x: u32, y: u32, z: u32| x + m * (y + m * z);
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut kind = vec![PoreKind::Free; (m * m * m) as usize];
        let mut throats = Vec::new();
        for z in 0..m {
            for y in 0..m {
                for x in 0..m {
                    if x == 0 {
                        kind[id(x, y, z) as usize] = PoreKind::Inlet;
                    } else if x == m - 1 {
                        kind[id(x, y, z) as usize] = PoreKind::Outlet;
                    }
                    for (dx, dy, dz) in [(1, 0, 0), (0, 1, 0), (0, 0, 1)] {
                        let (u, v, w) = (x + dx, y + dy, z + dz);
                        if u < m && v < m && w < m {
                            let k = 10f64.powf(-18.0 + 12.0 * uniform());
                            throats.push(Throat {
                                a: id(x, y, z),
                                b: id(u, v, w),
                                k,
                            });
                        }
                    }
                }
            }
        }
        let mut dv: Vec<f64> = (0..kind.len()).map(|_| 1e-12 * (uniform() - 0.5)).collect();
        for (i, k) in kind.iter().enumerate() {
            if *k != PoreKind::Free {
                dv[i] = 0.0;
            }
        }
        let net = network(kind, throats);
        let mut s = PressureSolver::new(&net).unwrap();
        let mut p = vec![0.0; net.kind.len()];
        s.solve(&net, 1000.0, 0.0, Some(&dv), &mut p);
        let omega = backward_error(&net, &dv, &p);
        assert!(
            omega <= BACKWARD_ERROR_TOLERANCE,
            "backward error {omega:e}"
        );
        let (qi, qo) = fluxes(&net, &p);
        let sources: f64 = dv.iter().map(|d| -d).sum();
        let scale = qi.abs().max(qo.abs()).max(1e-30);
        assert!(
            ((qi + sources) - qo).abs() < 1e-9 * scale,
            "in {qi:e} + sources {sources:e} vs out {qo:e}"
        );
        // The factor met the tolerance unrefined, so the next solves skip the check: each of
        // them, with new sources spanning six decades and new inlet pressures, still meets it.
        assert!(s.verified);
        for k in 0..2 * RECHECK_SOLVES {
            let amplitude = 10f64.powi(k as i32 % 7 - 15);
            for (d, kind) in dv.iter_mut().zip(&net.kind) {
                *d = if *kind == PoreKind::Free {
                    amplitude * (uniform() - 0.5)
                } else {
                    0.0
                };
            }
            let p_in = 1000.0 * uniform();
            s.solve(&net, p_in, 0.0, Some(&dv), &mut p);
            let omega = backward_error(&net, &dv, &p);
            assert!(
                omega <= BACKWARD_ERROR_TOLERANCE,
                "solve {k}: backward error {omega:e}"
            );
        }
    }

    /// A chain inlet – 3 free pores – outlet with conductances 1, 2, 4, 8: series resistances,
    /// Q = Δp / Σ 1/K, and the pressures fall by Q/K across each throat.
    #[test]
    fn a_chain_of_pores_is_a_series_of_resistances() {
        let kind = vec![
            PoreKind::Inlet,
            PoreKind::Free,
            PoreKind::Free,
            PoreKind::Free,
            PoreKind::Outlet,
        ];
        let ks = [1.0, 2.0, 4.0, 8.0];
        let throats: Vec<Throat> = (0..4)
            .map(|i| Throat {
                a: i,
                b: i + 1,
                k: ks[i as usize],
            })
            .collect();
        let net = network(kind, throats);
        let mut s = PressureSolver::new(&net).unwrap();
        let mut p = vec![0.0; 5];
        s.solve(&net, 15.0, 0.0, None, &mut p);
        let q = 15.0 / (1.0 + 0.5 + 0.25 + 0.125);
        let (qi, qo) = fluxes(&net, &p);
        assert!(
            (qi - q).abs() < 1e-12 && (qo - q).abs() < 1e-12,
            "{qi} {qo} {q}"
        );
        assert!((p[1] - (15.0 - q)).abs() < 1e-12);
        // A volume source of 1 m³/s in the middle pore splits by the two sides' conductances.
        let mut dv = vec![0.0; 5];
        dv[2] = -1.0; // the pore shrinks: fluid leaves it
        s.solve(&net, 0.0, 0.0, Some(&dv), &mut p);
        let (qi, qo) = fluxes(&net, &p);
        assert!((qo - qi - 1.0).abs() < 1e-12, "{qi} {qo}");
        // Doubling K (refactor, same pattern) halves nothing but the pressures of the source
        // problem.
        let mut net2 = net.clone();
        net2.throats.iter_mut().for_each(|t| t.k *= 2.0);
        s.refactor(&net2).unwrap();
        let mut p2 = vec![0.0; 5];
        s.solve(&net2, 0.0, 0.0, Some(&dv), &mut p2);
        assert!((p2[2] - 0.5 * p[2]).abs() < 1e-12);
    }

    /// One free pore of storage C between an outlet at p = 0 through conductance K, initially
    /// at p0: backward Euler gives p_n = p0 (C/(C + K))^n, i.e. p0 (1 + KΔt/C)^(−n) —
    /// the implicit discretisation of dp/dt = −(K/C') p with C' = CΔt = V/K_f.
    #[test]
    fn a_compressible_pore_drains_by_backward_euler() {
        let net = network(
            vec![PoreKind::Free, PoreKind::Outlet],
            vec![Throat { a: 0, b: 1, k: 2.0 }],
        );
        let c = 6.0;
        let mut s = PressureSolver::with_storage(&net, Some(&[c, 0.0])).unwrap();
        let mut p = vec![1.0, 0.0];
        for n in 1..=5 {
            s.solve(&net, 0.0, 0.0, None, &mut p);
            let exact = (c / (c + 2.0)).powi(n);
            assert!(
                (p[0] - exact).abs() < 1e-14,
                "step {n}: {} vs {exact}",
                p[0]
            );
        }
        // A cut-off pore is no longer isolated: its storage holds its pressure.
        let net = network(vec![PoreKind::Free, PoreKind::Outlet], vec![]);
        let mut s = PressureSolver::with_storage(&net, Some(&[c, 0.0])).unwrap();
        assert_eq!((s.unknowns(), s.isolated), (1, 0));
        let mut p = vec![3.0, 0.0];
        // A pore shrinking at 1 m³/s with no outlet: C (p − p⁻) = 1.
        s.solve(&net, 0.0, 0.0, Some(&[-1.0, 0.0]), &mut p);
        assert!((p[0] - (3.0 + 1.0 / c)).abs() < 1e-14, "{}", p[0]);
    }

    #[test]
    fn a_cut_off_cluster_is_isolated_not_singular() {
        let kind = vec![
            PoreKind::Inlet,
            PoreKind::Free,
            PoreKind::Outlet,
            PoreKind::Free,
            PoreKind::Free,
        ];
        let throats = vec![
            Throat { a: 0, b: 1, k: 1.0 },
            Throat { a: 1, b: 2, k: 1.0 },
            Throat { a: 3, b: 4, k: 1.0 },
        ];
        let net = network(kind, throats);
        let mut s = PressureSolver::new(&net).unwrap();
        assert_eq!((s.unknowns(), s.isolated), (1, 2));
        let mut p = vec![9.0; 5];
        s.solve(&net, 2.0, 0.0, None, &mut p);
        assert!((p[1] - 1.0).abs() < 1e-14);
        assert_eq!((p[3], p[4]), (0.0, 0.0));
    }
}
