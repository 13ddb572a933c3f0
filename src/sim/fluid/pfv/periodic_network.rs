//! The pore network of the periodic (Lees–Edwards) cell: the regular triangulation (weights
//! r²) of the grains and of their periodic images within a ghost layer around the cell, with
//! no boundary sphere; the pores are the cell's own tetrahedra, each periodic class of
//! tetrahedra counted once, and each throat across a periodic face carries the lattice shift
//! of its far pore (Chareyre et al. 2012 in a periodic box, as Yade's `PeriFlowEngine`).
//!
//! The lattice of images: a₁ = (Lx, 0, 0), a₂ = (δ, Ly, 0) (the cell above is offset by the
//! Lees–Edwards δ), a₃ = (0, 0, Lz); a vertex of the mesh is a grain and an integer image
//! triple I, at x_g + I·a. The box [0, L) is a fundamental domain of this lattice.
//!
//! Which tetrahedron of a periodic class is the real pore: the one whose least vertex (grain
//! id, then image triple) is at image 0 — an exact, integer rule. (The rule "power centre in
//! the cell" is the same partition up to where a class straddles a face, but decided on a
//! rounded coordinate: a centre on the face, computed in two frames, can fall inside in both
//! and count a pore twice.) A ghost tetrahedron is identified with its real twin by the
//! canonical key: its vertices (grain, I − I_ref) sorted, I_ref its least vertex's image.
//!
//! The ghost layer of thickness h (images with positions in [−h, L + h)) is thick enough when
//! every real pore and each of its four neighbours is a cell of the infinite periodic
//! triangulation: a point y of weight w ≤ r_max² outside the layer cannot penetrate the power
//! sphere (centre c, power ρ²) of a cell when dist(c, outside)² ≥ ρ² + r_max². This is checked
//! for every such cell; h starts at one largest diameter and grows by 3/2 until it holds
//! (`GHOST_LAYER_START`, `GHOST_LAYER_GROWTH`).
//!
//! Fluid volumes (tetrahedron − Σ sectors Ω r³/3, no clipping), facet geometry and
//! conductances K = A_f R_h²/(2 η L) as in the box network (`geometry`); the force shares go
//! onto the grain ids, with the image of the vertex kept so a mean pressure gradient can be
//! added (`periodic_flow`). Built once per mesh.

use super::geometry::{facet_geometry, Corner};
use super::network::{fluid_volume, Network, PoreKind, Throat};
use crate::sim::base::vec3::{dot, norm2, scale, sub, V3};
use std::collections::HashMap;

/// The first ghost layer, in largest grain diameters: a tetrahedron of a packing spans about
/// one diameter, its power sphere less, so most packings pass the check at once.
pub const GHOST_LAYER_START: f64 = 1.0;
/// Growth of the ghost layer after a failed check.
pub const GHOST_LAYER_GROWTH: f64 = 1.5;
/// Largest ghost layer tried, in cell edges (the smallest one): beyond, the cell is too small
/// for its grains (a pore would neighbour its own image).
pub const GHOST_LAYER_MAX_EDGES: f64 = 1.0;

/// An image triple (multiples of a₁, a₂, a₃).
pub type Image = [i32; 3];

/// The periodic lattice of a Lees–Edwards cell: edges `l` and offset δ of the cell above.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Lattice {
    pub l: V3,
    pub offset: f64,
}

impl Lattice {
    /// I·a: the displacement of image `i`, m.
    #[inline(always)]
    pub fn shift(&self, i: Image) -> V3 {
        let [a, b, c] = i.map(f64::from);
        [
            a * self.l[0] + b * self.offset,
            b * self.l[1],
            c * self.l[2],
        ]
    }
    pub fn volume(&self) -> f64 {
        self.l[0] * self.l[1] * self.l[2]
    }
}

/// Walls at infinity: nothing is clipped (`facet_geometry` and `fluid_volume` take the box's
/// planes; these contain every point).
pub const NO_WALLS: [(V3, f64); 6] = [([1.0, 0.0, 0.0], f64::INFINITY); 6];

/// The pore network of a periodic cell.
#[derive(Clone, Debug, Default)]
pub struct PeriodicNetwork {
    /// The network the solver reads: kind (every pore Free; `periodic_flow` pins one), fluid
    /// volumes, centres, throats (a < b), and the force shares on the grain ids.
    pub net: Network,
    /// Per throat: the image of b's ghost next to a — p there is p_b + G·(shift of it).
    pub throat_image: Vec<Image>,
    /// Per force-share entry: the image of the vertex it pushes (relative to its pore).
    pub share_image: Vec<Image>,
    /// Per pore: the image of each vertex of `net.vertices`.
    pub vertex_image: Vec<[Image; 4]>,
    /// Per pore: the pore across each face (opposite vertex slot k) and its image.
    pub neighbour: Vec<[(u32, Image); 4]>,
    /// Volume of each pore's tetrahedron, m³.
    pub tet_volume: Vec<f64>,
    /// The lattice at mesh time.
    pub lattice: Lattice,
    /// The ghost layer the mesh needed, m, and its size in largest grain diameters.
    pub ghost_layer: f64,
    pub ghost_layer_diameters: f64,
    /// Vertices in the triangulation (grains and images) and grains hidden by it.
    pub mesh_vertices: usize,
    pub hidden: usize,
}

/// The least vertex (grain, image) of a tetrahedron.
fn least(v: &[(u32, Image); 4]) -> (u32, Image) {
    *v.iter().min().expect("four vertices")
}

/// The canonical key of a tetrahedron: its vertices relative to its least vertex's image,
/// sorted; and that image.
fn key_of(v: &[(u32, Image); 4]) -> ([(u32, Image); 4], Image) {
    let (_, r) = least(v);
    let mut k = v.map(|(g, i)| (g, [i[0] - r[0], i[1] - r[1], i[2] - r[2]]));
    k.sort_unstable();
    (k, r)
}

/// Build the network of grains `x` (in the cell [0, L)), radii `r`, on `lattice`.
pub fn build_periodic(
    x: &[V3],
    r: &[f64],
    lattice: Lattice,
    viscosity: f64,
) -> Result<PeriodicNetwork, String> {
    let rmax = r.iter().cloned().fold(0.0, f64::max);
    if x.len() < 4 || !(rmax > 0.0) {
        return Err("pfv: a periodic pore mesh needs at least 4 grains of positive radius".into());
    }
    let lmin = lattice.l[0].min(lattice.l[1]).min(lattice.l[2]);
    let mut h = GHOST_LAYER_START * 2.0 * rmax;
    loop {
        match try_build(x, r, lattice, viscosity, h)? {
            Some(mut pn) => {
                pn.ghost_layer = h;
                pn.ghost_layer_diameters = h / (2.0 * rmax);
                return Ok(pn);
            }
            None if h < GHOST_LAYER_MAX_EDGES * lmin => {
                h = (h * GHOST_LAYER_GROWTH).min(GHOST_LAYER_MAX_EDGES * lmin);
            }
            None => {
                return Err(format!(
                    "pfv: the periodic pore mesh is not periodic with a ghost layer of one cell \
                     edge ({lmin:e} m): the cell is too small for its grains, or the packing \
                     is degenerate (a lattice)"
                ))
            }
        }
    }
}

/// The mesh vertices within `h` of the cell: (grain, image) and position.
fn images_within(x: &[V3], lattice: &Lattice, h: f64) -> (Vec<(u32, Image)>, Vec<V3>) {
    let l = lattice.l;
    let m = [0, 1, 2].map(|a| (h / l[a]).ceil() as i32 + 1);
    let mut verts = Vec::new();
    let mut pos = Vec::new();
    // Image 0 first: vertex g is grain g.
    for (g, p) in x.iter().enumerate() {
        verts.push((g as u32, [0, 0, 0]));
        pos.push(*p);
    }
    let inside = |q: V3| (0..3).all(|a| q[a] >= -h && q[a] < l[a] + h);
    for j in -m[1]..=m[1] {
        // |j δ| < |j| Lx: a wider range of i covers the offset.
        let mi = m[0] + j.abs();
        for i in -mi..=mi {
            for k in -m[2]..=m[2] {
                if (i, j, k) == (0, 0, 0) {
                    continue;
                }
                let s = lattice.shift([i, j, k]);
                for (g, p) in x.iter().enumerate() {
                    let q = [p[0] + s[0], p[1] + s[1], p[2] + s[2]];
                    if inside(q) {
                        verts.push((g as u32, [i, j, k]));
                        pos.push(q);
                    }
                }
            }
        }
    }
    (verts, pos)
}

/// One attempt with ghost layer `h`: None if the layer is too thin.
fn try_build(
    x: &[V3],
    r: &[f64],
    lattice: Lattice,
    viscosity: f64,
    h: f64,
) -> Result<Option<PeriodicNetwork>, String> {
    let (verts, pos) = images_within(x, &lattice, h);
    let weights: Vec<f64> = verts.iter().map(|(g, _)| r[*g as usize].powi(2)).collect();
    let tri = rheocal_mesh::regular_triangulation(&pos, &weights)
        .map_err(|e| format!("pfv: periodic triangulation failed: {e:?}"))?;
    let tv = |t: usize| tri.tets[t].map(|v| verts[v as usize]);
    // Real pores and their keys.
    let mut pore_of_key: HashMap<[(u32, Image); 4], u32> = HashMap::new();
    let mut real: Vec<usize> = Vec::new();
    for t in 0..tri.tets.len() {
        let v = tv(t);
        if least(&v).1 == [0, 0, 0] {
            pore_of_key.insert(key_of(&v).0, real.len() as u32);
            real.push(t);
        }
    }
    let centre = |t: usize| {
        let [a, b, c, d] = tri.tets[t].map(|v| v as usize);
        rheocal_mesh::power_centre(
            pos[a], weights[a], pos[b], weights[b], pos[c], weights[c], pos[d], weights[d],
        )
    };
    // The layer check on every real pore and its neighbours.
    let w_max = r.iter().map(|r| r * r).fold(0.0, f64::max);
    let l = lattice.l;
    let fits = |t: usize| {
        let c = centre(t);
        let v0 = tri.tets[t][0] as usize;
        let rho2 = (norm2(sub(c, pos[v0])) - weights[v0]).max(0.0);
        let depth = (0..3)
            .map(|a| (c[a] + h).min(l[a] + h - c[a]))
            .fold(f64::INFINITY, f64::min);
        depth > 0.0 && depth * depth >= rho2 + w_max
    };
    let mut neighbour = Vec::with_capacity(real.len());
    for &t in &real {
        if !fits(t) {
            return Ok(None);
        }
        let mut nb = [(0u32, [0; 3]); 4];
        for (f, slot) in nb.iter_mut().enumerate() {
            let u = tri.neighbours[t][f];
            if u == rheocal_mesh::NONE || !fits(u as usize) {
                return Ok(None);
            }
            let (k, i) = key_of(&tv(u as usize));
            let Some(&b) = pore_of_key.get(&k) else {
                return Ok(None);
            };
            *slot = (b, i);
        }
        neighbour.push(nb);
    }
    let mut pn = PeriodicNetwork {
        lattice,
        mesh_vertices: verts.len(),
        hidden: tri
            .hidden
            .iter()
            .filter(|&&v| verts[v as usize].1 == [0, 0, 0])
            .count(),
        ..PeriodicNetwork::default()
    };
    let net = &mut pn.net;
    net.n_grains = x.len();
    net.share_start.push(0);
    let corner = |v: u32| Corner::Grain {
        x: pos[v as usize],
        r: r[verts[v as usize].0 as usize],
    };
    for (a, &t) in real.iter().enumerate() {
        let tet = tri.tets[t];
        let c_t = centre(t);
        net.kind.push(PoreKind::Free);
        net.vertices.push(tet.map(|v| verts[v as usize].0));
        pn.vertex_image.push(tet.map(|v| verts[v as usize].1));
        net.fluid_volume
            .push(fluid_volume(tet.map(corner), &NO_WALLS));
        let p4 = tet.map(|v| pos[v as usize]);
        pn.tet_volume
            .push(rheocal_mesh::tet_volume(p4[0], p4[1], p4[2], p4[3]));
        net.centre.push(c_t);
        // Every face of the pore: its shares onto the pore's own vertices (each physical
        // facet is met once from each side, so each side's pressure is counted once), and
        // the throat from its lower-numbered side.
        let mut acc = [[0.0; 3]; 4];
        for f in 0..4 {
            let u = tri.neighbours[t][f] as usize;
            let slots = [(f + 1) % 4, (f + 2) % 4, (f + 3) % 4];
            let fv = slots.map(|s| tet[s]);
            let g = facet_geometry(fv.map(corner), c_t, Some(centre(u)), &NO_WALLS);
            net.facets += 1;
            let away = sub(pos[tet[f] as usize], pos[fv[0] as usize]);
            let m = if dot(g.normal, away) > 0.0 {
                scale(g.normal, -1.0)
            } else {
                g.normal
            };
            for k in 0..3 {
                let s = scale(m, g.vertex_share[k]);
                let e = &mut acc[slots[k]];
                *e = [e[0] + s[0], e[1] + s[1], e[2] + s[2]];
            }
            let (b, image) = neighbour[a][f];
            let a = a as u32;
            if b == a {
                return Err(
                    "pfv: a pore neighbours its own periodic image: the cell is too small \
                     for its grains"
                        .into(),
                );
            }
            if a < b {
                let k = g.conductance(viscosity);
                if k > 0.0 {
                    net.throats.push(Throat { a, b, k });
                    pn.throat_image.push(image);
                }
            }
        }
        for (s, v) in acc.iter().enumerate() {
            if *v != [0.0; 3] {
                net.share_vertex.push(verts[tet[s] as usize].0);
                net.share_vec.push(*v);
                pn.share_image.push(verts[tet[s] as usize].1);
            }
        }
        net.share_start.push(net.share_vertex.len() as u32);
    }
    pn.neighbour = neighbour;
    // Two pores joined through two faces (a cell a few pores wide) would give the solver's
    // pattern a pair twice.
    let mut pairs: Vec<(u32, u32)> = net.throats.iter().map(|t| (t.a, t.b)).collect();
    pairs.sort_unstable();
    if pairs.windows(2).any(|w| w[0] == w[1]) {
        return Err(
            "pfv: two pores meet through two faces (across the periodic cell): the cell is \
             too small for its grains"
                .into(),
        );
    }
    Ok(Some(pn))
}

impl PeriodicNetwork {
    pub fn pores(&self) -> usize {
        self.net.pores()
    }
}
