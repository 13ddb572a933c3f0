//! PFV as a coupling of the step (Chareyre et al. 2012; Catalano et al. 2014): the pore
//! network of the regular triangulation of the grains and of their periodic images in x and
//! z within a ghost layer (`periodic_network::build_slab`; the wall cell is plain periodic in
//! x and z — offset 0, no streaming: its walls drive the shear), closed in y by two walls
//! (`slab_walls`) at the lowest grain bottom and the highest grain top: the bottom a no-flux
//! wall, the top a drained face at p = 0 — the porous piston of an oedometer. The glued wall
//! particles are left out of the network (the top wall loads the grains through its
//! contacts; the fluid at the drained face carries no excess pressure). Grains streaming
//! through the x faces stream through the pore mesh too: no face along the flow presses on
//! them (with no-flux x and z faces, a box mesh, the top half read −27 Pa at the upstream face
//! and +13 Pa at the downstream one at P = 100 Pa: `tests/fluid/pfv_wall_bias.rs`).
//! Each step:
//! 1. the volume rate dV_i/dt of every pore from the particle velocities at the current
//!    positions on the mesh's topology — an image at I sits at x_g + I·L and moves with its
//!    grain: the rate of its tetrahedron (clipped to the slab;
//!    `volume_rate::tet_volume_rate`). The exact fluid-volume rate (`fluid_volume_rate`)
//!    differs by the grain sectors' part, which sums to zero around every grain (it moves
//!    solid between neighbouring pores) but is ill-conditioned on nearly flat faces: on a
//!    settled packing it gave pressures of 1e18 Pa in the first step (a face of three nearly
//!    collinear centres turns at Δv/height, sweeping sphere volume across a nearly closed
//!    throat). Yade's `volumeCell` uses the tetrahedron's rate for the same reason;
//! 2. the pressures from Σ_j K_ij (p_i − p_j) = −dV_i/dt (eq. 9), plus the storage
//!    V_f,i/(K_f Δt) (p_i − p_i⁻) of a compressible fluid (`solve`);
//! 3. the fluid force on each grain, Σ_i p_i × its cached share vectors (§2.4; `network`;
//!    an image's shares are its grain's), into the coupling loads (the two walls' shares are
//!    kept for diagnostics: the bottom is at rest, the drained top at p = 0 takes only the
//!    viscous share);
//! 4. the pore-pressure part of the stress, p̄ V δ_ab (p̄ the fluid-volume mean, V the wall
//!    cell's layer between the wall centre planes).
//!
//! Between two meshes the topology is kept; as in Yade, the conductances and the force
//! vectors are those of the mesh (frozen), only the volume rates follow the motion. A new mesh
//! is built when the cumulative volumetric strain |∫ Σ_i dV_i/dt dt| / V_layer or the largest
//! particle displacement since the last mesh passes `[pfv]`'s thresholds (an image moves with
//! its grain: the cell's edges are fixed); a compressible
//! fluid's pressures are carried over through the particles (each new pore gets the mean of
//! its grains' fluid-volume-weighted old pressures). Meshing allocates; the steps between do
//! not.
//!
//! Checkpoints store the mesh-time positions, radii, the slab (as a box: x, z the cell) and the
//! pressures; `restore`
//! rebuilds the same mesh from them (the triangulation is deterministic), so a restart
//! continues as the uninterrupted run does.
//!
//! The pressure is implicit, but the fluid forces follow the velocities of the step (as in
//! Yade): linearised, a damping F = −C v on all grains at once, stable for Δt ≤ 2/λ_max(M⁻¹C).
//! Each new mesh finds λ_max by power iteration on this coupling's own map v ↦ F(v)
//! (`explicit_limit`), and a Δt over `COUPLING_DT_SAFETY` × 2/λ stops the step with a one-line
//! error naming the factor by which `run.timestep_fraction` must fall (`Coupling::failure`;
//! `probe_timestep` runs past it, for stability maps). Measured
//! (`tests/fluid/pfv_explicit_limit.rs`, η = 1 Pa·s): 0.8 × 2/λ runs as the contact Δt does,
//! 0.9 × does not (the contact springs share the step). An implicit coupling, (A + B (Δt/M) Bᵀ) p factorised once per mesh, would
//! remove it.

use super::domain::BoxDomain;
use super::explicit_limit::{
    largest_damping_rate, start_vector, FIRST_ITERATIONS, WARM_ITERATIONS,
};
use super::geometry::Corner;
use super::network::Network;
use super::periodic_network::{build_slab, PeriodicNetwork};
use super::slab_walls::SlabWalls;
use super::solve::PressureSolver;
use super::tracking::{
    carry_pressures, index_ids, load_mesh, save_mesh, unwrap_onto, update_mesh, PoreGrains,
    Remeshing,
};
use super::volume_rate::tet_volume_rate;
use crate::sim::base::params::PfvParams;
use crate::sim::base::vec3::V3;
use crate::sim::state::world::World;
use crate::sim::step::coupling::{Coupling, CouplingStress, LoadsMut, COUPLING_DT_SAFETY};

/// Floor on an open throat's conductance as a fraction of the median of the mesh's open
/// throats (like Yade's `clampKValues`, but relative to the network's own median, so
/// dimensionless: the same packing in mm or in m gets the same floor). Between moving grains
/// in contact a throat can be open by a sliver (an overlap, round-off in the fluid area) and
/// be the only path out of a cluster of pores; the cluster's volume rate through it gave
/// pressures of 1e18 Pa on the first step of a settled packing. The fluid force is explicit
/// in the velocities (a damping of rate c/m per grain, stable for c Δt/m < 2), and such
/// pores make c/m thousands of times the bulk's Darcy drag: with 1e-4 (Yade's bound) the
/// consolidation scene of `tests/fluid/pfv_consolidation.rs` blew up within 20 steps at
/// η = 0.01–0.3 Pa·s, with 1e-2 it runs at η = 0.03 at the contact Δt. Fixed packings
/// (`rheocal permeability`) use no floor.
pub const CONDUCTANCE_FLOOR: f64 = 1.0e-2;

/// Raise every open throat of `net` to `CONDUCTANCE_FLOOR` × the median open conductance.
pub fn floor_conductances(net: &mut Network) {
    let mut open: Vec<f64> = net
        .throats
        .iter()
        .map(|t| t.k)
        .filter(|k| *k > 0.0)
        .collect();
    if open.is_empty() {
        return;
    }
    let mid = open.len() / 2;
    let median = *open.select_nth_unstable_by(mid, f64::total_cmp).1;
    let floor = CONDUCTANCE_FLOOR * median;
    for t in net.throats.iter_mut().filter(|t| t.k > 0.0) {
        t.k = t.k.max(floor);
    }
}

/// One mesh and its solver.
struct Mesh {
    /// Global id, position and radius of each grain at mesh time.
    ids: Vec<u32>,
    x0: Vec<V3>,
    r: Vec<f64>,
    /// The slab as a box: x, z the cell, y between the walls.
    domain: BoxDomain,
    /// The geometric vertex of each wall (`SlabWalls::far_points`; walls 2, 3 only).
    walls: [V3; 6],
    planes: [(V3, f64); 6],
    /// The network (`pn.net`: the solver's, the top pores drained) and its images.
    pn: PeriodicNetwork,
    solver: PressureSolver,
    /// ∫ Σ_i dV_i/dt dt since the mesh, m³.
    volume_change: f64,
}

/// One evaluation of the fluid on mesh `m` with the vertices at `x` moving at `v`: the pores'
/// volume rates into `dvdt`, the pressures into `p` (a compressible fluid reads the previous
/// ones from it), the fluid force on each grain into `force` and on each wall into
/// `wall_force`. Returns Σ_i dV_i/dt, m³/s.
fn fluid_forces(
    m: &mut Mesh,
    x: &[V3],
    v: &[V3],
    dvdt: &mut [f64],
    p: &mut [f64],
    force: &mut [V3],
    wall_force: &mut [V3; 6],
) -> f64 {
    let ng = m.pn.net.n_grains;
    let lat = m.pn.lattice;
    let mut total = 0.0;
    for (i, (tet, image)) in m.pn.net.vertices.iter().zip(&m.pn.vertex_image).enumerate() {
        let corner = |s: usize| {
            let k = tet[s] as usize;
            if k < ng {
                let d = lat.shift(image[s]);
                Corner::Grain {
                    x: [x[k][0] + d[0], x[k][1] + d[1], x[k][2] + d[2]],
                    r: m.r[k],
                }
            } else {
                Corner::Wall {
                    x: m.walls[k - ng],
                    w: k - ng,
                }
            }
        };
        // An image moves with its grain (no streaming between images in the wall cell).
        let vel = |k: u32| {
            if (k as usize) < ng {
                v[k as usize]
            } else {
                [0.0; 3]
            }
        };
        let rate = tet_volume_rate(std::array::from_fn(corner), tet.map(vel), &m.planes);
        dvdt[i] = rate;
        total += rate;
    }
    m.solver.solve(&m.pn.net, 0.0, 0.0, Some(dvdt), p);
    m.pn.net.forces(p, force, wall_force);
    total
}

/// The PFV coupling of a wall cell.
pub struct PfvCoupling {
    params: PfvParams,
    mesh: Option<Mesh>,
    /// Δt the storage of the current mesh was built for, s.
    dt: f64,
    /// Local index of each global id (refilled each step).
    local_of: Vec<u32>,
    /// Current positions (unwrapped onto the mesh) and velocities of the mesh vertices.
    x: Vec<V3>,
    v: Vec<V3>,
    dvdt: Vec<f64>,
    /// Pore pressures, Pa.
    p: Vec<f64>,
    force: Vec<V3>,
    wall_force: [V3; 6],
    stress: CouplingStress,
    /// Meshes built so far.
    pub meshes: u64,
    /// The largest damping rate of the explicit coupling on the current mesh, 1/s, and its
    /// eigenvector (M-normalised): the warm start of the next mesh's estimate.
    damping_rate: f64,
    mode: Vec<V3>,
    /// Δt is probed past the bounds (`Coupling::probe_timesteps`): run over the limit.
    probing: bool,
    /// Why the last step could not act (a mesh that could not be built): the step stops with
    /// it (`Coupling::failure`) rather than running on without the fluid's forces.
    failure: Option<String>,
}

impl PfvCoupling {
    pub fn new(params: PfvParams) -> PfvCoupling {
        PfvCoupling {
            params,
            mesh: None,
            dt: 0.0,
            local_of: Vec::new(),
            x: Vec::new(),
            v: Vec::new(),
            dvdt: Vec::new(),
            p: Vec::new(),
            force: Vec::new(),
            wall_force: [[0.0; 3]; 6],
            stress: CouplingStress::default(),
            meshes: 0,
            damping_rate: 0.0,
            mode: Vec::new(),
            probing: false,
            failure: None,
        }
    }

    /// The slab of grains `x`, `r` in world `w` as a box: the cell's x and z extent, y from the
    /// lowest grain bottom to the highest grain top.
    fn box_of(w: &World, x: &[V3], r: &[f64]) -> BoxDomain {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for (p, r) in x.iter().zip(r) {
            lo = lo.min(p[1] - r);
            hi = hi.max(p[1] + r);
        }
        BoxDomain {
            lo: [0.0, lo, 0.0],
            hi: [w.cell.l[0], hi, w.cell.l[2]],
        }
    }

    /// Build a mesh of `ids`, `x0`, `r` in `domain` for steps of `dt`.
    fn mesh_of(
        &self,
        ids: Vec<u32>,
        x0: Vec<V3>,
        r: Vec<f64>,
        domain: BoxDomain,
        dt: f64,
    ) -> Result<Mesh, String> {
        let walls = SlabWalls {
            lo: domain.lo[1],
            hi: domain.hi[1],
        };
        let l = domain.size();
        let mut pn = build_slab(&x0, &r, l, walls, self.params.viscosity)?;
        floor_conductances(&mut pn.net);
        let storage: Option<Vec<f64>> = self.params.fluid_bulk_modulus.map(|kf| {
            pn.net
                .fluid_volume
                .iter()
                .map(|v| v.max(0.0) / (kf * dt))
                .collect()
        });
        let solver = PressureSolver::with_storage(&pn.net, storage.as_deref())
            .map_err(|e| format!("pfv: {e}"))?;
        let mut vertex = [[0.0; 3]; 6];
        let [bottom, top] = walls.far_points(l);
        vertex[super::slab_walls::BOTTOM] = bottom;
        vertex[super::slab_walls::TOP] = top;
        Ok(Mesh {
            ids,
            x0,
            r,
            walls: vertex,
            planes: walls.planes(),
            domain,
            pn,
            solver,
            volume_change: 0.0,
        })
    }

    /// A new mesh of the grains' current positions; a compressible fluid's pressures carried
    /// over.
    fn remesh(&mut self, w: &World, dt: f64) -> Result<(), String> {
        let grains: Vec<usize> = (0..w.len()).filter(|&i| w.is_grain(i)).collect();
        let n = grains.len();
        let x: Vec<V3> = grains.iter().map(|&i| w.pos[i]).collect();
        let r: Vec<f64> = grains.iter().map(|&i| w.radius[i]).collect();
        let ids = grains.iter().map(|&i| w.id[i]).collect();
        let domain = Self::box_of(w, &x, &r);
        let mesh = self.mesh_of(ids, x, r, domain, dt)?;
        let carried = self.carry_pressures(&mesh);
        self.dt = dt;
        self.x = mesh.x0.clone();
        self.v = vec![[0.0; 3]; n];
        self.dvdt = vec![0.0; mesh.pn.net.pores()];
        self.force = vec![[0.0; 3]; n];
        self.p = carried.unwrap_or_else(|| vec![0.0; mesh.pn.net.pores()]);
        self.mesh = Some(mesh);
        self.meshes += 1;
        Ok(())
    }

    /// The old mesh's pressures on the new one, through the particles (compressible only).
    fn carry_pressures(&self, new: &Mesh) -> Option<Vec<f64>> {
        let old = self.mesh.as_ref()?;
        self.params.fluid_bulk_modulus?;
        Some(carry_pressures(
            &PoreGrains {
                ids: &old.ids,
                vertices: &old.pn.net.vertices,
                n_grains: old.pn.net.n_grains,
            },
            &old.pn.net.fluid_volume,
            &self.p,
            &PoreGrains {
                ids: &new.ids,
                vertices: &new.pn.net.vertices,
                n_grains: new.pn.net.n_grains,
            },
        ))
    }

    /// λ_max of the explicit coupling on the current mesh (`explicit_limit`), from a fixed
    /// start (`warm` false) or the last mesh's eigenvector; Err when Δt is over 2/λ_max.
    /// Called once per mesh, after `gather`: about `FIRST_ITERATIONS` (first mesh) or
    /// `WARM_ITERATIONS` evaluations of the fluid, against the thousands of steps a mesh lives.
    fn check_explicit_limit(&mut self, w: &World, dt: f64, warm: bool) -> Result<(), String> {
        let Some(m) = self.mesh.as_mut() else {
            return Ok(());
        };
        let n = m.ids.len();
        let local = &self.local_of;
        let inv: Vec<f64> = m
            .ids
            .iter()
            .map(|id| w.inv_mass[local[*id as usize] as usize])
            .collect();
        // A cold start also after a restart (the eigenvector is not checkpointed) or when
        // the grain count changed: then the full count of iterations.
        let cold = !warm || self.mode.len() != n;
        if cold {
            self.mode = (0..n).map(start_vector).collect();
        }
        let mut f = vec![[0.0; 3]; n];
        let mut dvdt = vec![0.0; m.pn.net.pores()];
        let mut p = vec![0.0; m.pn.net.pores()];
        let mut wf = [[0.0; 3]; 6];
        let x = &self.x;
        let iterations = if cold {
            FIRST_ITERATIONS
        } else {
            WARM_ITERATIONS
        };
        let rate = largest_damping_rate(&inv, &mut self.mode, &mut f, iterations, |v, f| {
            p.iter_mut().for_each(|q| *q = 0.0);
            fluid_forces(m, x, v, &mut dvdt, &mut p, f, &mut wf);
        });
        self.damping_rate = rate;
        // The contact springs share the step: measured on the consolidation packing at
        // η = 1 Pa·s (`tests/fluid/pfv_explicit_limit.rs`), 0.8 × 2/λ runs as the contact Δt
        // does and 0.9 × does not, so Δt is held to `COUPLING_DT_SAFETY` × 2/λ.
        let limit = COUPLING_DT_SAFETY * 2.0 / rate;
        if dt > limit && !self.probing {
            return Err(format!(
                "pfv: Δt = {dt:.3e} s is over the explicit fluid coupling's stability limit {COUPLING_DT_SAFETY} × 2/λ = {limit:.3e} s at t = {:.3e} s (λ = {rate:.3e} 1/s, the largest damping rate of the pore pressures on the grains): lower run.timestep_fraction by a factor of at least {:.2}",
                w.time,
                dt / limit
            ));
        }
        Ok(())
    }

    /// The largest damping rate λ of the explicit coupling on the current mesh, 1/s (0 before
    /// the first step): Δt must stay under `COUPLING_DT_SAFETY` × 2/λ.
    pub fn damping_rate(&self) -> f64 {
        self.damping_rate
    }

    /// Positions unwrapped onto the mesh and velocities of the mesh vertices; the largest
    /// displacement since the mesh, m.
    fn gather(&mut self, w: &World) -> f64 {
        let Some(m) = self.mesh.as_ref() else {
            return 0.0;
        };
        index_ids(w, &mut self.local_of);
        unwrap_onto(w, &m.ids, &m.x0, &self.local_of, &mut self.x, &mut self.v)
    }

    /// The pore pressures of the last step, Pa (one per pore), and each pore's fluid volume
    /// and centre at mesh time.
    pub fn pressures(&self) -> &[f64] {
        &self.p
    }
    pub fn pore_volumes(&self) -> &[f64] {
        self.mesh.as_ref().map_or(&[], |m| &m.pn.net.fluid_volume)
    }
    pub fn pore_centres(&self) -> &[V3] {
        self.mesh.as_ref().map_or(&[], |m| &m.pn.net.centre)
    }
    /// The box of the current mesh.
    pub fn domain(&self) -> Option<BoxDomain> {
        self.mesh.as_ref().map(|m| m.domain)
    }
    /// The fluid force on each wall of the box at the last step, N.
    pub fn wall_forces(&self) -> [V3; 6] {
        self.wall_force
    }
}

impl Remeshing for PfvCoupling {
    fn has_mesh_for(&self, dt: f64) -> bool {
        self.mesh.is_some() && self.dt == dt
    }
    fn remesh(&mut self, w: &World, dt: f64) -> Result<(), String> {
        PfvCoupling::remesh(self, w, dt)
    }
    fn gather(&mut self, w: &World) -> f64 {
        PfvCoupling::gather(self, w)
    }
    fn volumetric_strain(&self, _w: &World) -> f64 {
        self.mesh
            .as_ref()
            .map_or(0.0, |m| (m.volume_change / m.domain.volume()).abs())
    }
    fn params(&self) -> &PfvParams {
        &self.params
    }
}

impl Coupling for PfvCoupling {
    fn name(&self) -> &'static str {
        "pfv"
    }

    fn failure(&self) -> Option<String> {
        self.failure.clone()
    }

    fn probe_timesteps(&mut self) {
        self.probing = true;
    }

    fn add_loads(&mut self, w: &World, dt: f64, _measure: bool, loads: LoadsMut<'_>) {
        let cold = self.mesh.is_none() || self.dt != dt;
        let before = self.meshes;
        if let Err(e) = update_mesh(self, w, dt) {
            self.failure = Some(e);
            return;
        }
        if self.meshes != before {
            if let Err(e) = self.check_explicit_limit(w, dt, !cold) {
                self.failure = Some(e);
                return;
            }
        }
        let Some(m) = self.mesh.as_mut() else {
            return;
        };
        m.volume_change += fluid_forces(
            m,
            &self.x,
            &self.v,
            &mut self.dvdt,
            &mut self.p,
            &mut self.force,
            &mut self.wall_force,
        ) * dt;
        for (g, id) in m.ids.iter().enumerate() {
            let l = self.local_of[*id as usize] as usize;
            let f = &mut loads.force[l];
            let a = self.force[g];
            *f = [f[0] + a[0], f[1] + a[1], f[2] + a[2]];
        }
        // The pore-pressure part: p̄ over the fluid volume, on the box.
        let (mut pv, mut vv) = (0.0, 0.0);
        for (p, v) in self.p.iter().zip(&m.pn.net.fluid_volume) {
            if *v > 0.0 {
                pv += p * v;
                vv += v;
            }
        }
        let mean = if vv > 0.0 { pv / vv } else { 0.0 };
        // On the wall cell's layer between the wall centre planes (the volume its sample
        // divides every part by), else on the box.
        let volume = w.walls.map_or(m.domain.volume(), |wm| {
            w.cell.l[0] * w.cell.l[2] * (wm.top_y - wm.bottom_y)
        });
        let mut fluid = [[0.0; 3]; 3];
        for (a, row) in fluid.iter_mut().enumerate() {
            row[a] = mean * volume;
        }
        self.stress = CouplingStress {
            fluid,
            ..CouplingStress::default()
        };
    }

    fn stress(&self) -> CouplingStress {
        self.stress
    }

    fn save(&self, _w: &World) -> Vec<u8> {
        let Some(m) = self.mesh.as_ref() else {
            return Vec::new();
        };
        let mut head = vec![self.dt, m.volume_change];
        for a in 0..3 {
            head.extend([m.domain.lo[a], m.domain.hi[a]]);
        }
        save_mesh(&head, &m.ids, &m.r, &m.x0, &self.p)
    }

    fn restore(&mut self, bytes: &[u8], _local: &[u32], _inv_mass: &[f64]) -> Result<(), String> {
        if bytes.is_empty() {
            self.mesh = None; // saved before the first step: meshed at the next one
            return Ok(());
        }
        let s = load_mesh(bytes, 8, "a PFV mesh")?;
        let (dt, h) = (s.head[0], &s.head);
        let domain = BoxDomain {
            lo: [h[2], h[4], h[6]],
            hi: [h[3], h[5], h[7]],
        };
        let (n, np) = (s.ids.len(), s.p.len());
        let mut mesh = self.mesh_of(s.ids, s.x0, s.r, domain, dt)?;
        if mesh.pn.net.pores() != np {
            return Err("pfv checkpoint: the rebuilt mesh has another pore count".into());
        }
        mesh.volume_change = h[1];
        self.dt = dt;
        self.x = mesh.x0.clone();
        self.v = vec![[0.0; 3]; n];
        self.dvdt = vec![0.0; np];
        self.force = vec![[0.0; 3]; n];
        self.p = s.p;
        self.mesh = Some(mesh);
        Ok(())
    }

    fn as_any(&self) -> Option<&dyn std::any::Any> {
        Some(self)
    }
}
