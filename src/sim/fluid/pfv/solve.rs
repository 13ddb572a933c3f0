//! The pore-pressure solve: mass balance Σ_j K_ij (p_i − p_j) = −dV_i/dt in every free pore
//! (Chareyre et al. 2012, eq. 9), imposed-pressure pores moved to the right-hand side — an
//! SPD graph Laplacian, factorised with faer's sparse Cholesky (AMD ordering). The symbolic
//! factorisation is kept for the mesh's life; `refactor` redoes only the numeric one when the
//! conductances change, `solve` is two triangular solves.
//!
//! Free pores in a cluster joined to no imposed-pressure pore (cut off by closed throats) have
//! no defined pressure in an incompressible fluid; they are left out of the system and given
//! p = 0 (counted in `isolated`).

use super::network::{Network, PoreKind, NO_PORE};
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::{SparseColMat, Triplet};
use faer::{MatMut, Side};

/// Steps of iterative refinement after the direct solve, the residual taken throat by throat
/// from pressure differences: the conductances of one packing span many decades (a throat
/// between two nearly coincident power centres has a huge K), so the direct solve alone loses
/// digits that the refinement recovers (tested by the unit-invariance test: the same packing
/// in mm and in m gives the same k to 1e-10).
pub const REFINEMENT_STEPS: usize = 1;

/// A factorised pressure system of one network.
pub struct PressureSolver {
    /// Unknown of each pore (NO_PORE: imposed or isolated).
    unknown: Vec<u32>,
    n: usize,
    symbolic: SymbolicLlt<usize>,
    llt: Llt<usize, f64>,
    /// Free pores without a path to an imposed pressure.
    pub isolated: usize,
    rhs: Vec<f64>,
}

fn find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let g = parent[parent[i as usize] as usize];
        parent[i as usize] = g;
        i = g;
    }
    i
}

impl PressureSolver {
    /// Number the unknowns, factorise symbolically and numerically.
    pub fn new(net: &Network) -> Result<PressureSolver, String> {
        let np = net.pores();
        // Clusters of pores joined by open throats; a cluster is solved if it holds an
        // imposed pressure.
        let mut parent: Vec<u32> = (0..np as u32).collect();
        for t in &net.throats {
            let (a, b) = (find(&mut parent, t.a), find(&mut parent, t.b));
            if a != b {
                parent[a.max(b) as usize] = a.min(b);
            }
        }
        let mut anchored = vec![false; np];
        for i in 0..np {
            if net.kind[i] != PoreKind::Free {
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
        if n == 0 {
            return Err("the pore network has no free pore joined to the imposed pressures".into());
        }
        let a = matrix(net, &unknown, n)?;
        let symbolic = SymbolicLlt::try_new(a.symbolic(), Side::Lower)
            .map_err(|e| format!("symbolic Cholesky failed: {e:?}"))?;
        let llt = Llt::try_new_with_symbolic(symbolic.clone(), a.as_ref(), Side::Lower)
            .map_err(|e| format!("Cholesky failed (matrix not positive definite): {e:?}"))?;
        Ok(PressureSolver {
            unknown,
            n,
            symbolic,
            llt,
            isolated,
            rhs: vec![0.0; n],
        })
    }

    /// Unknowns in the system.
    pub fn unknowns(&self) -> usize {
        self.n
    }

    /// New conductances on the same mesh (same throats, same pattern): numeric factorisation
    /// only.
    pub fn refactor(&mut self, net: &Network) -> Result<(), String> {
        let a = matrix(net, &self.unknown, self.n)?;
        self.llt = Llt::try_new_with_symbolic(self.symbolic.clone(), a.as_ref(), Side::Lower)
            .map_err(|e| format!("Cholesky failed (matrix not positive definite): {e:?}"))?;
        Ok(())
    }

    /// Pore pressures `p` (Pa, one per pore) for inlet/outlet pressures and volume rates
    /// `dvdt` (m³/s per pore; None: a fixed packing).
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
        self.rhs.iter_mut().for_each(|b| *b = 0.0);
        if let Some(dv) = dvdt {
            for (i, u) in self.unknown.iter().enumerate() {
                if *u != NO_PORE {
                    self.rhs[*u as usize] -= dv[i];
                }
            }
        }
        for t in &net.throats {
            let (ua, ub) = (self.unknown[t.a as usize], self.unknown[t.b as usize]);
            if ua != NO_PORE && ub == NO_PORE {
                self.rhs[ua as usize] += t.k * imposed(t.b as usize);
            } else if ub != NO_PORE && ua == NO_PORE {
                self.rhs[ub as usize] += t.k * imposed(t.a as usize);
            }
        }
        self.llt.solve_in_place(MatMut::from_column_major_slice_mut(
            &mut self.rhs,
            self.n,
            1,
        ));
        for (i, u) in self.unknown.iter().enumerate() {
            p[i] = if *u != NO_PORE {
                self.rhs[*u as usize]
            } else {
                imposed(i)
            };
        }
        for _ in 0..REFINEMENT_STEPS {
            // Residual of the balance, −dV_i/dt − Σ_j K_ij (p_i − p_j), throat by throat.
            self.rhs.iter_mut().for_each(|b| *b = 0.0);
            if let Some(dv) = dvdt {
                for (i, u) in self.unknown.iter().enumerate() {
                    if *u != NO_PORE {
                        self.rhs[*u as usize] -= dv[i];
                    }
                }
            }
            for t in &net.throats {
                let q = t.k * (p[t.a as usize] - p[t.b as usize]);
                let (ua, ub) = (self.unknown[t.a as usize], self.unknown[t.b as usize]);
                if ua != NO_PORE {
                    self.rhs[ua as usize] -= q;
                }
                if ub != NO_PORE {
                    self.rhs[ub as usize] += q;
                }
            }
            self.llt.solve_in_place(MatMut::from_column_major_slice_mut(
                &mut self.rhs,
                self.n,
                1,
            ));
            for (i, u) in self.unknown.iter().enumerate() {
                if *u != NO_PORE {
                    p[i] += self.rhs[*u as usize];
                }
            }
        }
    }
}

/// The lower triangle of the Laplacian over the unknowns.
fn matrix(net: &Network, unknown: &[u32], n: usize) -> Result<SparseColMat<usize, f64>, String> {
    let mut trip = Vec::with_capacity(n + 2 * net.throats.len());
    for t in &net.throats {
        let (ua, ub) = (unknown[t.a as usize], unknown[t.b as usize]);
        if ua != NO_PORE {
            trip.push(Triplet::new(ua as usize, ua as usize, t.k));
        }
        if ub != NO_PORE {
            trip.push(Triplet::new(ub as usize, ub as usize, t.k));
        }
        if ua != NO_PORE && ub != NO_PORE {
            let (lo, hi) = (ua.min(ub) as usize, ua.max(ub) as usize);
            trip.push(Triplet::new(hi, lo, -t.k));
        }
    }
    SparseColMat::try_new_from_triplets(n, n, &trip).map_err(|e| format!("sparse matrix: {e:?}"))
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
