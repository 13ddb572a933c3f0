//! What a PFV coupling follows between two meshes, shared by the wall cell's (`coupling`) and
//! the periodic cell's (`periodic_coupling`): the grains' current positions unwrapped onto
//! the mesh-time ones and their velocities, and a compressible fluid's pressures carried from
//! an old mesh to a new one through the grains.

use crate::sim::base::params::PfvParams;
use crate::sim::base::vec3::{norm2, sub, V3};
use crate::sim::state::world::World;

/// The grains of one mesh, for the carry-over: each grain's global id (`ids[g]`), each pore's
/// four mesh vertices (grains below `n_grains`, the rest walls) and fluid volume.
pub struct PoreGrains<'a> {
    pub ids: &'a [u32],
    pub vertices: &'a [[u32; 4]],
    pub n_grains: usize,
}

/// `local_of[id]` ← the local index of every global id of `w` (grown as needed).
pub fn index_ids(w: &World, local_of: &mut Vec<u32>) {
    let n_ids = w.id.iter().max().map_or(0, |m| *m as usize + 1);
    if local_of.len() < n_ids {
        local_of.resize(n_ids, 0);
    }
    for (l, id) in w.id.iter().enumerate() {
        local_of[*id as usize] = l as u32;
    }
}

/// For each mesh grain g (global id `ids[g]`, mesh-time position `x0[g]`): its position now,
/// unwrapped onto `x0[g]` by the minimum image, into `x[g]`, and its velocity into `v[g]`;
/// returns the largest displacement since the mesh, m.
pub fn unwrap_onto(
    w: &World,
    ids: &[u32],
    x0: &[V3],
    local_of: &[u32],
    x: &mut [V3],
    v: &mut [V3],
) -> f64 {
    let mut max2: f64 = 0.0;
    for (g, id) in ids.iter().enumerate() {
        let l = local_of[*id as usize] as usize;
        let d = w.cell.min_image(sub(w.pos[l], x0[g]));
        max2 = max2.max(norm2(d));
        x[g] = [x0[g][0] + d[0], x0[g][1] + d[1], x0[g][2] + d[2]];
        v[g] = w.vel[l];
    }
    max2.sqrt()
}

/// The pressures `p` of the old mesh's pores (fluid volumes `volume`) on the new mesh's: each
/// new pore gets the mean over its grains of their fluid-volume-weighted old pressures (0 for
/// a pore whose grains had no old pore).
pub fn carry_pressures(old: &PoreGrains, volume: &[f64], p: &[f64], new: &PoreGrains) -> Vec<f64> {
    let n_ids = old
        .ids
        .iter()
        .chain(new.ids)
        .max()
        .map_or(0, |m| *m as usize + 1);
    let (mut pv, mut vv) = (vec![0.0; n_ids], vec![0.0; n_ids]);
    for (i, tet) in old.vertices.iter().enumerate() {
        let vol = volume[i].max(0.0);
        for &g in tet.iter().filter(|&&g| (g as usize) < old.n_grains) {
            let id = old.ids[g as usize] as usize;
            pv[id] += p[i] * vol;
            vv[id] += vol;
        }
    }
    new.vertices
        .iter()
        .map(|tet| {
            let (mut s, mut k) = (0.0, 0.0);
            for &g in tet.iter().filter(|&&g| (g as usize) < new.n_grains) {
                let id = new.ids[g as usize] as usize;
                if vv[id] > 0.0 {
                    s += pv[id] / vv[id];
                    k += 1.0;
                }
            }
            if k > 0.0 {
                s / k
            } else {
                0.0
            }
        })
        .collect()
}

/// A coupling that keeps a pore mesh between remeshes (`update_mesh`).
pub trait Remeshing {
    /// Whether a mesh exists for steps of `dt` (the storage depends on Δt).
    fn has_mesh_for(&self, dt: f64) -> bool;
    /// Build a new mesh of the world's current state.
    fn remesh(&mut self, w: &World, dt: f64) -> Result<(), String>;
    /// Follow the grains onto the mesh; the largest displacement of a mesh vertex, m.
    fn gather(&mut self, w: &World) -> f64;
    /// |∫ Σ dV_i/dt dt| / V since the mesh.
    fn volumetric_strain(&self, w: &World) -> f64;
    /// `[pfv]`'s parameters (the remesh thresholds).
    fn params(&self) -> &PfvParams;
}

/// Mesh on the first step (or a new Δt), follow the grains, and remesh when the largest
/// displacement or the volumetric strain since the mesh passes its threshold; the message of
/// a mesh that could not be built.
pub fn update_mesh<R: Remeshing>(c: &mut R, w: &World, dt: f64) -> Result<(), String> {
    if !c.has_mesh_for(dt) {
        // A packing the triangulation refuses was refused at validation; a failure here
        // stops the step with its reason, neither a panic nor a step without the fluid.
        c.remesh(w, dt)
            .map_err(|e| format!("pfv: no pore mesh at t = {:e} s: {e}", w.time))?;
    }
    let moved = c.gather(w);
    let p = c.params();
    if moved > p.remesh_displacement || c.volumetric_strain(w) > p.remesh_volumetric_strain {
        c.remesh(w, dt).map_err(|e| {
            format!(
                "pfv: the pore mesh could not be rebuilt at t = {:e} s: {e}",
                w.time
            )
        })?;
        c.gather(w);
    }
    Ok(())
}

/// A coupling's mesh as a checkpoint stores it: its own header values, then each grain's
/// global id, radius and mesh-time position, then the pore pressures.
pub struct SavedMesh {
    pub head: Vec<f64>,
    pub ids: Vec<u32>,
    pub r: Vec<f64>,
    pub x0: Vec<V3>,
    pub p: Vec<f64>,
}

/// The bytes of a mesh: [n, n_pores, head…, (id, r, x, y, z) per grain, p per pore] as
/// little-endian f64.
pub fn save_mesh(head: &[f64], ids: &[u32], r: &[f64], x0: &[V3], p: &[f64]) -> Vec<u8> {
    let mut out = Vec::with_capacity(8 * (2 + head.len() + 5 * ids.len() + p.len()));
    let mut put = |x: f64| out.extend_from_slice(&x.to_le_bytes());
    put(ids.len() as f64);
    put(p.len() as f64);
    head.iter().for_each(|h| put(*h));
    for g in 0..ids.len() {
        put(ids[g] as f64);
        put(r[g]);
        x0[g].iter().for_each(|c| put(*c));
    }
    p.iter().for_each(|p| put(*p));
    out
}

/// The mesh in `bytes` (`save_mesh`) with a header of `head_len` values; `what` names the
/// coupling in the error.
pub fn load_mesh(bytes: &[u8], head_len: usize, what: &str) -> Result<SavedMesh, String> {
    let bad = || format!("pfv checkpoint of {} bytes is not {what}", bytes.len());
    if bytes.len() % 8 != 0 || bytes.len() < 8 * (2 + head_len) {
        return Err(bad());
    }
    let vals: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect();
    let (n, np) = (vals[0] as usize, vals[1] as usize);
    let start = 2 + head_len;
    if vals.len() != start + 5 * n + np {
        return Err(bad());
    }
    let body = &vals[start..start + 5 * n];
    Ok(SavedMesh {
        head: vals[2..start].to_vec(),
        ids: body.chunks_exact(5).map(|c| c[0] as u32).collect(),
        r: body.chunks_exact(5).map(|c| c[1]).collect(),
        x0: body.chunks_exact(5).map(|c| [c[2], c[3], c[4]]).collect(),
        p: vals[start + 5 * n..].to_vec(),
    })
}
