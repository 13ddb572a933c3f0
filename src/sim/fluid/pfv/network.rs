//! The pore network of a regular triangulation of the grains and the six boundary spheres:
//! pores = tetrahedra with at least one grain, throats = their shared facets with a conductance
//! (`geometry`), the imposed-pressure pores (those touching the inlet or outlet wall's
//! boundary sphere; Chareyre et al. 2012), the fluid volume of each pore (tetrahedron ∩ box
//! − Σ_k Ω_k r_k³/3), and the cached force vectors: pore i pushes vertex k with
//! p_i · Σ_{facets f of i at k} share_k(f) m_f (m_f the unit normal out of i).
//! Built once per mesh; the step then reads only these arrays.

use super::clip::Polyhedron;
use super::domain::{Axis, BoxDomain};
use super::geometry::{facet_geometry, out_of_pore, solid_angle, tet_volume, Corner};
use crate::sim::base::vec3::{scale, sub, V3};

/// No pore / no neighbour.
pub const NO_PORE: u32 = u32::MAX;

/// The mesh a network is built from (vertex ids: grains 0..n, then the six walls).
pub struct MeshView<'a> {
    pub tets: &'a [[u32; 4]],
    pub neighbours: &'a [[u32; 4]],
    /// Power centre of each tetrahedron.
    pub centres: &'a [V3],
}

/// Which pressure a pore has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoreKind {
    Free,
    Inlet,
    Outlet,
}

/// A throat between pores `a` < `b` with conductance `k`, m³/(Pa·s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Throat {
    pub a: u32,
    pub b: u32,
    pub k: f64,
}

/// The pore network of one mesh.
#[derive(Clone, Debug, Default)]
pub struct Network {
    pub n_grains: usize,
    pub kind: Vec<PoreKind>,
    /// Fluid volume of each pore, m³.
    pub fluid_volume: Vec<f64>,
    /// Centre of each pore (power centre, or its limit on the walls), m: the positions the
    /// solver's fill-reducing ordering dissects (empty: the solver orders by AMD).
    pub centre: Vec<V3>,
    pub throats: Vec<Throat>,
    /// Force cache in CSR form: pore i's entries are `share_start[i]..share_start[i+1]`, each
    /// a vertex (grain id, or n_grains + wall) and the vector that, times p_i, is its force.
    pub share_start: Vec<u32>,
    pub share_vertex: Vec<u32>,
    pub share_vec: Vec<V3>,
    /// Facets processed (throats, closed throats and hull facets).
    pub facets: usize,
    /// The mesh vertices of each pore's tetrahedron (grain ids, then n_grains + wall).
    pub vertices: Vec<[u32; 4]>,
}

/// Why a network cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub enum NetworkError {
    /// A pore touches both the inlet and the outlet wall.
    TooThin,
}

/// What each of the six walls (`BoxDomain::wall` order) is for the fluid: `None` a no-flux
/// wall, `Some(kind)` a face at an imposed pressure (the pores touching it get `kind`).
pub type Faces = [Option<PoreKind>; 6];

/// The faces of a flow along `axis`: the inlet at its lower face, the outlet at its upper
/// one, the other four walls no-flux.
pub fn flow_faces(axis: Axis) -> Faces {
    let mut f = [None; 6];
    f[BoxDomain::wall_of(axis, 0)] = Some(PoreKind::Inlet);
    f[BoxDomain::wall_of(axis, 1)] = Some(PoreKind::Outlet);
    f
}

/// Build the network of `mesh` over grains `x`, `r` in `domain` with flow along `axis`.
pub fn build(
    mesh: &MeshView,
    x: &[V3],
    r: &[f64],
    domain: &BoxDomain,
    axis: Axis,
    viscosity: f64,
) -> Result<Network, NetworkError> {
    build_with_faces(mesh, x, r, domain, &flow_faces(axis), viscosity)
}

/// Build the network of `mesh` over grains `x`, `r` in `domain` with the boundary
/// conditions `faces`.
pub fn build_with_faces(
    mesh: &MeshView,
    x: &[V3],
    r: &[f64],
    domain: &BoxDomain,
    faces: &Faces,
    viscosity: f64,
) -> Result<Network, NetworkError> {
    let n = x.len();
    let planes = domain.planes();
    let walls = domain.boundary_spheres();
    let corner = |v: u32| -> Corner {
        let v = v as usize;
        if v < n {
            Corner::Grain { x: x[v], r: r[v] }
        } else {
            Corner::Wall {
                x: walls[v - n].0,
                w: v - n,
            }
        }
    };
    // Pores: tetrahedra with a grain.
    let mut pore_of = vec![NO_PORE; mesh.tets.len()];
    let mut net = Network {
        n_grains: n,
        ..Network::default()
    };
    for (t, tet) in mesh.tets.iter().enumerate() {
        if tet.iter().all(|&v| v as usize >= n) {
            continue;
        }
        pore_of[t] = net.kind.len() as u32;
        let mut kind = PoreKind::Free;
        for &v in tet.iter().filter(|&&v| v as usize >= n) {
            if let Some(k) = faces[v as usize - n] {
                if kind != PoreKind::Free && kind != k {
                    return Err(NetworkError::TooThin);
                }
                kind = k;
            }
        }
        net.kind.push(kind);
        net.vertices.push(*tet);
        net.fluid_volume
            .push(fluid_volume(tet.map(corner), &planes));
        net.centre.push(mesh.centres[t]);
    }
    // Facets: each once, from its pore side (the lower pore when both are pores). Each pore
    // sums its shares per vertex in `acc`: slots 0..4 its tetrahedron's vertices, 4..10 the
    // six walls (a wall that is one of its vertices uses the vertex slot).
    let np = net.kind.len();
    let mut acc: Vec<[V3; SLOTS]> = vec![[[0.0; 3]; SLOTS]; np];
    let mut tet_of: Vec<u32> = vec![0; np];
    for (t, tet) in mesh.tets.iter().enumerate() {
        let pi = pore_of[t];
        if pi == NO_PORE {
            continue;
        }
        tet_of[pi as usize] = t as u32;
        for f in 0..4 {
            let u = mesh.neighbours[t][f];
            let pj = if u == NO_PORE {
                NO_PORE
            } else {
                pore_of[u as usize]
            };
            if pj != NO_PORE && pj < pi {
                continue; // done from the other side
            }
            let fv = [tet[(f + 1) % 4], tet[(f + 2) % 4], tet[(f + 3) % 4]];
            let centre_j = (u != NO_PORE).then(|| mesh.centres[u as usize]);
            let g = facet_geometry(fv.map(corner), mesh.centres[t], centre_j, &planes);
            net.facets += 1;
            // m: out of t, i.e. away from t's vertex opposite the facet.
            let away = sub(corner(tet[f]).x(), corner(fv[0]).x());
            let m = out_of_pore(g.normal, away);
            let mut push = |pore: u32, tet: &[u32; 4], sign: f64| {
                let a = &mut acc[pore as usize];
                for k in 0..3 {
                    add_to(
                        &mut a[slot_of(tet, fv[k], n)],
                        scale(m, sign * g.vertex_share[k]),
                    );
                }
                for (w, s) in g.wall_share.iter().enumerate() {
                    if *s != 0.0 {
                        add_to(&mut a[slot_of(tet, (n + w) as u32, n)], scale(m, sign * s));
                    }
                }
            };
            push(pi, tet, 1.0);
            if pj != NO_PORE {
                push(pj, &mesh.tets[u as usize], -1.0);
                let k = g.conductance(viscosity);
                if k > 0.0 {
                    net.throats.push(Throat { a: pi, b: pj, k });
                }
            }
        }
    }
    // Each pore's non-zero shares in vertex order (CSR).
    net.share_start.reserve(np + 1);
    net.share_start.push(0);
    let mut list: Vec<(u32, V3)> = Vec::with_capacity(SLOTS);
    for (i, a) in acc.iter().enumerate() {
        let tet = &mesh.tets[tet_of[i] as usize];
        list.clear();
        for (k, v) in a.iter().enumerate() {
            if *v != [0.0; 3] {
                let id = if k < 4 { tet[k] } else { (n + k - 4) as u32 };
                list.push((id, *v));
            }
        }
        list.sort_unstable_by_key(|e| e.0);
        for (v, s) in &list {
            net.share_vertex.push(*v);
            net.share_vec.push(*s);
        }
        net.share_start.push(net.share_vertex.len() as u32);
    }
    Ok(net)
}

/// Force-share slots of a pore: its four vertices, then the six walls.
const SLOTS: usize = 10;

/// The slot of vertex `v` in the pore of tetrahedron `tet` (grains `n` and up are walls).
fn slot_of(tet: &[u32; 4], v: u32, n: usize) -> usize {
    match tet.iter().position(|&t| t == v) {
        Some(k) => k,
        None => 4 + (v as usize - n),
    }
}

fn add_to(a: &mut V3, b: V3) {
    *a = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

/// Fluid volume of a tetrahedron: its part inside the box minus the grain sectors Ω_k r_k³/3.
pub fn fluid_volume(c: [Corner; 4], planes: &[(V3, f64); 6]) -> f64 {
    let x = c.map(|c| c.x());
    // A tetrahedron of grains only is not clipped: its volume directly, no polyhedron built.
    let mut v = if c.iter().any(|c| matches!(c, Corner::Wall { .. })) {
        let mut poly = Polyhedron::tet(x[0], x[1], x[2], x[3]);
        poly.clip_all(planes);
        poly.volume()
    } else {
        tet_volume(x[0], x[1], x[2], x[3]).abs()
    };
    for k in 0..4 {
        if let Corner::Grain { r, .. } = c[k] {
            let om = solid_angle(x[k], x[(k + 1) % 4], x[(k + 2) % 4], x[(k + 3) % 4]);
            v -= om * r * r * r / 3.0;
        }
    }
    v
}

impl Network {
    pub fn pores(&self) -> usize {
        self.kind.len()
    }
    /// Forces on the vertices from the pore pressures `p`: grains into `grain` (N, length
    /// n_grains, overwritten), walls into `wall` (N, six).
    pub fn forces(&self, p: &[f64], grain: &mut [V3], wall: &mut [V3; 6]) {
        grain.iter_mut().for_each(|f| *f = [0.0; 3]);
        *wall = [[0.0; 3]; 6];
        for (i, pi) in p.iter().enumerate() {
            let (s, e) = (
                self.share_start[i] as usize,
                self.share_start[i + 1] as usize,
            );
            for j in s..e {
                let v = self.share_vertex[j] as usize;
                let f = if v < self.n_grains {
                    &mut grain[v]
                } else {
                    &mut wall[v - self.n_grains]
                };
                let sv = self.share_vec[j];
                *f = [f[0] + pi * sv[0], f[1] + pi * sv[1], f[2] + pi * sv[2]];
            }
        }
    }
}
