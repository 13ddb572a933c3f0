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
//!
//! Periodic in x and z only (`build_slab`, the wall cell's network): no images along y; the
//! two walls (`slab_walls`) close it as in the box network, a boundary sphere each, vertex id
//! n_grains + wall, image 0 whatever the frame (a wall is invariant under the x, z shifts, so
//! it keeps image 0 in the canonical key). Every tetrahedron has two grains at least, and the
//! least vertex is a grain (grain ids come first). Wall pores are clipped to the slab, centred
//! on their wall (`geometry::wall_pore_centre`); the pores touching the top wall are drained
//! (`PoreKind::Outlet`); the ghost layer is checked along x and z only.

use super::clip::Polyhedron;
use super::geometry::{facet_geometry, out_of_pore, wall_pore_centre, Corner};
use super::network::{fluid_volume, Network, PoreKind, Throat};
use super::slab_walls::{SlabWalls, TOP};
use crate::sim::base::vec3::{norm2, scale, sub, V3};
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
    /// The y walls of a network periodic in x and z only (`build_slab`); None: fully periodic.
    pub walls: Option<SlabWalls>,
}

/// The least vertex (grain, image) of a tetrahedron.
fn least(v: &[(u32, Image); 4]) -> (u32, Image) {
    *v.iter().min().expect("four vertices")
}

/// The canonical key of a tetrahedron: its vertices relative to its least vertex's image,
/// sorted (a wall, id `n` and up, keeps image 0); and that image.
fn key_of(v: &[(u32, Image); 4], n: usize) -> ([(u32, Image); 4], Image) {
    let (_, r) = least(v);
    let mut k = v.map(|(g, i)| {
        if g as usize >= n {
            (g, i)
        } else {
            (g, [i[0] - r[0], i[1] - r[1], i[2] - r[2]])
        }
    });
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
    build_network(x, r, lattice, None, viscosity)
}

/// Build the network of grains `x` (x, z in the cell [0, L), y between the walls), radii `r`,
/// periodic in x and z with edges `l` (no offset) and closed in y by `walls`.
pub fn build_slab(
    x: &[V3],
    r: &[f64],
    l: V3,
    walls: SlabWalls,
    viscosity: f64,
) -> Result<PeriodicNetwork, String> {
    let lattice = Lattice {
        l: [l[0], walls.hi - walls.lo, l[2]],
        offset: 0.0,
    };
    build_network(x, r, lattice, Some(walls), viscosity)
}

fn build_network(
    x: &[V3],
    r: &[f64],
    lattice: Lattice,
    walls: Option<SlabWalls>,
    viscosity: f64,
) -> Result<PeriodicNetwork, String> {
    let rmax = r.iter().cloned().fold(0.0, f64::max);
    if x.len() < 4 || !(rmax > 0.0) {
        return Err("pfv: a periodic pore mesh needs at least 4 grains of positive radius".into());
    }
    let lmin = match walls {
        None => lattice.l[0].min(lattice.l[1]).min(lattice.l[2]),
        Some(_) => lattice.l[0].min(lattice.l[2]),
    };
    let mut h = GHOST_LAYER_START * 2.0 * rmax;
    loop {
        match try_build(x, r, lattice, walls.as_ref(), viscosity, h)? {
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

/// The mesh vertices within `h` of the cell along its periodic axes: (grain, image) and
/// position; `walled` (y closed by walls): no images along y.
fn images_within(
    x: &[V3],
    lattice: &Lattice,
    h: f64,
    walled: bool,
) -> (Vec<(u32, Image)>, Vec<V3>) {
    let l = lattice.l;
    let mut m = [0, 1, 2].map(|a| (h / l[a]).ceil() as i32 + 1);
    if walled {
        m[1] = 0;
    }
    let mut verts = Vec::new();
    let mut pos = Vec::new();
    // Image 0 first: vertex g is grain g.
    for (g, p) in x.iter().enumerate() {
        verts.push((g as u32, [0, 0, 0]));
        pos.push(*p);
    }
    let inside = |q: V3| (0..3).all(|a| (walled && a == 1) || (q[a] >= -h && q[a] < l[a] + h));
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
    walls: Option<&SlabWalls>,
    viscosity: f64,
    h: f64,
) -> Result<Option<PeriodicNetwork>, String> {
    let n = x.len();
    let (mut verts, mut pos) = images_within(x, &lattice, h, walls.is_some());
    let mut weights: Vec<f64> = verts.iter().map(|(g, _)| r[*g as usize].powi(2)).collect();
    // The walls' boundary spheres, vertex ids n + wall at image 0; their half-spaces, and
    // their vertices in the pores' geometry (`SlabWalls::far_points`).
    let planes = walls.map_or(NO_WALLS, |w| w.planes());
    let far = walls.map_or([[0.0; 3]; 2], |w| w.far_points(lattice.l));
    if let Some(w) = walls {
        for (k, (c, wt)) in w.boundary_spheres(lattice.l).into_iter().enumerate() {
            verts.push(((n + [super::slab_walls::BOTTOM, TOP][k]) as u32, [0, 0, 0]));
            pos.push(c);
            weights.push(wt);
        }
    }
    let is_wall = |v: u32| verts[v as usize].0 as usize >= n;
    let corner = |v: u32| {
        let (g, _) = verts[v as usize];
        if g as usize >= n {
            let w = g as usize - n;
            Corner::Wall {
                x: far[(w == TOP) as usize],
                w,
            }
        } else {
            Corner::Grain {
                x: pos[v as usize],
                r: r[g as usize],
            }
        }
    };
    let tri = rheocal_mesh::regular_triangulation(&pos, &weights)
        .map_err(|e| format!("pfv: periodic triangulation failed: {e:?}"))?;
    let tv = |t: usize| tri.tets[t].map(|v| verts[v as usize]);
    // Real pores and their keys.
    let mut pore_of_key: HashMap<[(u32, Image); 4], u32> = HashMap::new();
    let mut real: Vec<usize> = Vec::new();
    for t in 0..tri.tets.len() {
        let v = tv(t);
        if least(&v).1 == [0, 0, 0] {
            pore_of_key.insert(key_of(&v, n).0, real.len() as u32);
            real.push(t);
        }
    }
    // The pore centre: the power centre, or its limit on the wall for a wall pore.
    let centre = |t: usize| {
        let tet = tri.tets[t];
        if tet.iter().any(|&v| is_wall(v)) {
            if let Some(c) = wall_pore_centre(tet.map(corner), &planes) {
                return c;
            }
        }
        let [a, b, c, d] = tet.map(|v| v as usize);
        rheocal_mesh::power_centre(
            pos[a], weights[a], pos[b], weights[b], pos[c], weights[c], pos[d], weights[d],
        )
    };
    // The layer check on every real pore and its neighbours, along the periodic axes.
    let w_max = r.iter().map(|r| r * r).fold(0.0, f64::max);
    let l = lattice.l;
    let periodic = |a: &usize| walls.is_none() || *a != 1;
    let fits = |t: usize| {
        let c = centre(t);
        let Some(&v0) = tri.tets[t].iter().find(|&&v| !is_wall(v)) else {
            return false;
        };
        let v0 = v0 as usize;
        let rho2 = (norm2(sub(c, pos[v0])) - weights[v0]).max(0.0);
        let depth = (0..3)
            .filter(periodic)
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
            let (k, i) = key_of(&tv(u as usize), n);
            let Some(&b) = pore_of_key.get(&k) else {
                return Ok(None);
            };
            *slot = (b, i);
        }
        neighbour.push(nb);
    }
    let mut pn = PeriodicNetwork {
        lattice,
        walls: walls.copied(),
        mesh_vertices: verts.len(),
        hidden: tri
            .hidden
            .iter()
            .filter(|&&v| !is_wall(v) && verts[v as usize].1 == [0, 0, 0])
            .count(),
        ..PeriodicNetwork::default()
    };
    let net = &mut pn.net;
    net.n_grains = n;
    net.share_start.push(0);
    for (a, &t) in real.iter().enumerate() {
        let tet = tri.tets[t];
        let c_t = centre(t);
        let walled = tet.iter().any(|&v| is_wall(v));
        let drained = tet.iter().any(|&v| verts[v as usize].0 as usize == n + TOP);
        net.kind.push(if drained {
            PoreKind::Outlet
        } else {
            PoreKind::Free
        });
        net.vertices.push(tet.map(|v| verts[v as usize].0));
        pn.vertex_image.push(tet.map(|v| verts[v as usize].1));
        net.fluid_volume
            .push(fluid_volume(tet.map(corner), &planes));
        let p4 = tet.map(|v| corner(v).x());
        pn.tet_volume.push(if walled {
            // The tetrahedron's part inside the slab.
            let mut poly = Polyhedron::tet(p4[0], p4[1], p4[2], p4[3]);
            poly.clip_all(&planes);
            poly.volume()
        } else {
            rheocal_mesh::tet_volume(p4[0], p4[1], p4[2], p4[3])
        });
        net.centre.push(c_t);
        // Every face of the pore: its shares onto the pore's own vertices (each physical
        // facet is met once from each side, so each side's pressure is counted once) and onto
        // the walls that cut the facet's region (slots 4 + wall), and the throat from its
        // lower-numbered side.
        let mut acc = [[0.0; 3]; SLOTS];
        for f in 0..4 {
            let u = tri.neighbours[t][f] as usize;
            let slots = [(f + 1) % 4, (f + 2) % 4, (f + 3) % 4];
            let fv = slots.map(|s| tet[s]);
            let g = facet_geometry(fv.map(corner), c_t, Some(centre(u)), &planes);
            net.facets += 1;
            let away = sub(corner(tet[f]).x(), corner(fv[0]).x());
            let m = out_of_pore(g.normal, away);
            for k in 0..3 {
                add_to(&mut acc[slots[k]], scale(m, g.vertex_share[k]));
            }
            for (w, s) in g.wall_share.iter().enumerate() {
                if *s != 0.0 {
                    let slot = (0..4)
                        .find(|&s| verts[tet[s] as usize].0 as usize == n + w)
                        .unwrap_or(4 + w);
                    add_to(&mut acc[slot], scale(m, *s));
                }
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
                let (id, image) = if s < 4 {
                    verts[tet[s] as usize]
                } else {
                    ((n + s - 4) as u32, [0, 0, 0])
                };
                net.share_vertex.push(id);
                net.share_vec.push(*v);
                pn.share_image.push(image);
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

/// Force-share slots of a pore: its four vertices, then the six walls.
const SLOTS: usize = 10;

fn add_to(a: &mut V3, b: V3) {
    *a = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

impl PeriodicNetwork {
    pub fn pores(&self) -> usize {
        self.net.pores()
    }
}
