//! Flow on the periodic pore network (`periodic_network`) under an imposed mean pressure
//! gradient G: the pressure is p = p̃ + G·x with p̃ periodic, so the ghost of pore b at image I
//! has p_b + G·(I·a). A throat (a, b, I) then carries Q = K (p_a − p_b − G·s), s = I·a, and
//! the mass balance Σ_j K_ij (p_i − p_j) = −dV_i/dt (Chareyre et al. 2012, eq. 9) gets the
//! known source ∓K G·s at its two ends — folded into the per-pore volume rate the solver
//! reads. The constant of p is fixed by one pinned pore at p = 0 (drained), or by the storage
//! of a compressible fluid. The fluid force on grain g from pore i through its vertex at image
//! I is (p_i − G·s_I) × the share vector: the pore seen from the grain's own image is the
//! ghost of i shifted by −s_I.
//!
//! Darcy: the mean flux q = (1/V) Σ_throats Q (c_b + s − c_a) — the flux through a plane
//! x_a = const averaged over the plane's position, equal to the flux through any one plane
//! when the flow is divergence-free — and k = −η q·G/|G|² along G (Darcy: q = −(k/η) G).

use super::network::{Network, PoreKind};
use super::periodic_network::{build_periodic, Lattice, PeriodicNetwork};
use super::solve::PressureSolver;
use crate::sim::base::vec3::{dot, sub, V3};

/// The pore pinned at p = 0 in an incompressible periodic solve (any one fixes the constant).
pub const PINNED_PORE: usize = 0;

/// `net` with pore `PINNED_PORE` drained at p = 0 (the solver's outlet pressure).
pub fn pinned(net: &Network) -> Network {
    let mut n = net.clone();
    if let Some(k) = n.kind.get_mut(PINNED_PORE) {
        *k = PoreKind::Outlet;
    }
    n
}

/// The solver's per-pore volume rate: `dvdt` (m³/s, None: a fixed packing) less the sources
/// of the mean gradient `g` (Pa/m) on `lattice`, into `out`.
pub fn gradient_source(
    pn: &PeriodicNetwork,
    lattice: &Lattice,
    g: V3,
    dvdt: Option<&[f64]>,
    out: &mut [f64],
) {
    match dvdt {
        Some(d) => out.copy_from_slice(d),
        None => out.iter_mut().for_each(|o| *o = 0.0),
    }
    if g == [0.0; 3] {
        return;
    }
    for (t, i) in pn.net.throats.iter().zip(&pn.throat_image) {
        let q = t.k * dot(g, lattice.shift(*i));
        out[t.a as usize] -= q;
        out[t.b as usize] += q;
    }
}

/// The flux a → b of each throat, m³/s.
pub fn throat_flux(pn: &PeriodicNetwork, lattice: &Lattice, g: V3, p: &[f64], q: &mut Vec<f64>) {
    q.clear();
    q.extend(
        pn.net
            .throats
            .iter()
            .zip(&pn.throat_image)
            .map(|(t, i)| t.k * (p[t.a as usize] - p[t.b as usize] - dot(g, lattice.shift(*i)))),
    );
}

/// The mean (superficial) flux of the fluid, m/s.
pub fn mean_flux(pn: &PeriodicNetwork, lattice: &Lattice, g: V3, p: &[f64]) -> V3 {
    let mut q = Vec::new();
    throat_flux(pn, lattice, g, p, &mut q);
    let mut s = [0.0; 3];
    for ((t, i), q) in pn.net.throats.iter().zip(&pn.throat_image).zip(&q) {
        let c = &pn.net.centre;
        let sh = lattice.shift(*i);
        let d = sub(
            [
                c[t.b as usize][0] + sh[0],
                c[t.b as usize][1] + sh[1],
                c[t.b as usize][2] + sh[2],
            ],
            c[t.a as usize],
        );
        for a in 0..3 {
            s[a] += q * d[a];
        }
    }
    let v = lattice.volume();
    s.map(|x| x / v)
}

/// Fluid force on each grain (N, overwritten) from the pore pressures `p` under the mean
/// gradient `g`.
pub fn grain_forces(pn: &PeriodicNetwork, lattice: &Lattice, g: V3, p: &[f64], f: &mut [V3]) {
    f.iter_mut().for_each(|f| *f = [0.0; 3]);
    let net = &pn.net;
    for (i, pi) in p.iter().enumerate() {
        let (s, e) = (net.share_start[i] as usize, net.share_start[i + 1] as usize);
        for j in s..e {
            let pe = pi - dot(g, lattice.shift(pn.share_image[j]));
            let sv = net.share_vec[j];
            let fv = &mut f[net.share_vertex[j] as usize];
            *fv = [fv[0] + pe * sv[0], fv[1] + pe * sv[1], fv[2] + pe * sv[2]];
        }
    }
}

/// A fixed periodic packing under a mean gradient.
#[derive(Clone, Debug)]
pub struct PeriodicPermeability {
    pub net: PeriodicNetwork,
    pub pressure: Vec<f64>,
    /// Mean flux, m/s.
    pub flux: V3,
    /// k along G, m²: −η q·G/|G|².
    pub k: f64,
    pub grain_force: Vec<V3>,
}

/// The steady flow through grains `x`, `r` (fixed) on `lattice` under the mean gradient `g`.
pub fn periodic_permeability(
    x: &[V3],
    r: &[f64],
    lattice: Lattice,
    viscosity: f64,
    g: V3,
) -> Result<PeriodicPermeability, String> {
    let pn = build_periodic(x, r, lattice, viscosity)?;
    let net = pinned(&pn.net);
    let mut solver = PressureSolver::new(&net)?;
    let mut src = vec![0.0; pn.pores()];
    gradient_source(&pn, &lattice, g, None, &mut src);
    let mut p = vec![0.0; pn.pores()];
    solver.solve(&net, 0.0, 0.0, Some(&src), &mut p);
    let flux = mean_flux(&pn, &lattice, g, &p);
    let g2 = dot(g, g);
    let k = if g2 > 0.0 {
        // q = −(k/η) G.
        -viscosity * dot(flux, g) / g2
    } else {
        0.0
    };
    let mut grain_force = vec![[0.0; 3]; x.len()];
    grain_forces(&pn, &lattice, g, &p, &mut grain_force);
    Ok(PeriodicPermeability {
        net: pn,
        pressure: p,
        flux,
        k,
        grain_force,
    })
}
