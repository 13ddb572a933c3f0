//! PFV as a coupling of the step in the periodic Lees–Edwards cell (seed 000's periodic
//! solver; Chareyre et al. 2012): the pore network of the grains and their images
//! (`periodic_network`), no boundary, no imposed mean gradient.
//!
//! Drained at the mean: the cell is a point of a suspension whose fluid pressure is imposed
//! from outside (as in the pressure-imposed rheometry behind μ(Iv), φ(Iv), where the
//! barostat's P is the particle pressure): the cell's net volume rate Σ_i dV_i/dt is exchanged
//! with the surroundings in proportion to each pore's tetrahedron volume, and the fluid-volume
//! mean pore pressure p̄ is the surroundings' (0). (The drainage of a point of the continuum is
//! smooth at the cell's scale: a uniform dilation ε̇ of the mixture opens each pore by
//! ε̇ V_tet and is fed that, so the barostat's affine motion makes no pore pressure; weighted
//! by fluid volume, the solid-rich pores were underfed and the fluid-rich ones over-fed.)
//! What acts on the grains is the pressure field of the local, non-affine volume changes. Why not one pinned pore as the drain (a point sink per
//! cell): its mean pressure answers the barostat's ε̇ instantly, p̄ ≈ C ε̇ with C ~ η L²/k,
//! and the explicit barostat then sees a stress that flips sign with its own rate each step —
//! tried on `shear_suspension_pfv.toml` (η = 1 Pa·s, 300 grains), L_y alternated between two
//! values every step with P = ±1e6 Pa against 100 Pa imposed. The incompressible solve pins one
//! pore (`periodic_flow::pinned`) and then shifts p to p̄ = 0; with `fluid_bulk_modulus` every
//! pore has the storage V_f/(K_f Δt) and no pore is pinned. Each step:
//! 1. the volume rate of every pore's tetrahedron (`volume_rate::tet_volume_rate`, as the wall
//!    cell's coupling) from the lab velocities of its vertices: a grain's image at I moves with
//!    the grain's peculiar velocity plus the streaming γ̇ y_I e_x at the image's own height (the
//!    Lees–Edwards jump γ̇ L_y I_y between images) plus the barostat's affine ε̇ ⊙ x_I (its rate
//!    taken from the cell's change over the last step: `apply_strain` remaps positions, not
//!    velocities). The streaming part is divergence-free and adds nothing; the affine dilation
//!    adds tr(ε̇) V_tet;
//! 2. the pressures from Σ_j K_ij (p_i − p_j) = −(dV_i/dt − V_t,i Σ_j dV_j/dt / Σ_j V_t,j)
//!    (eq. 9 with the exchange; `solve`), shifted to p̄ = 0;
//! 3. the fluid force on each grain, Σ p_i × its cached share vectors (§2.4) onto the grain ids;
//! 4. the pore pressures' part of the mixture stress, Σ_j p_j S_j (`stresslet`): the fluid's
//!    own p̄ V_f δ (zero here) plus the stresslet of the pressures on the grains, whose trace
//!    is 3 Σ_j p_j V_tet,j — with p̄ = 0 the grains still carry the uneven pressures' mean
//!    stress; it is `P_fluid`/`tau_fluid` in summary.json and the barostat counts it (the
//!    imposed P is the particle pressure beside the surroundings' fluid pressure, as in
//!    pressure-imposed rheometry). The lubrication stage carries the films' part.
//!
//! Sealed (`[pfv] drainage = "none"`, with `fluid_bulk_modulus`): no exchange and no shift —
//! the cell is a point of an undrained layer, its volume change compresses or stretches its
//! own fluid (each pore's storage V_f/(K_f Δt), summed: p̄ V_f/K_f = −∫ Σ dV/dt), so a
//! dilating packing sucks (p̄ < 0) and a contracting one pressurises (p̄ > 0), and the
//! barostat's P is the total normal stress, the fluid's p̄ in it. The fluid's stiffness
//! K_f V/V_f against the barostat's strain goes into its gain as a held (unsmoothed)
//! stiffness. A new mesh carries the pressures over through the grains (`carry_pressures`),
//! which keeps p̄ — the fluid's stored volume — only approximately.
//!
//! Stability: the fluid forces follow the step's velocities explicitly, a damping F = −C v,
//! stable for λ Δt < 2 with λ its largest rate. Δt is set before the packing exists, so the
//! coupling's `explicit_rate` is an a-priori estimate (`DAMPING_OVER_DRAG` × the Kozeny–Carman
//! drag rate of the lightest grain at `DENSE_FRACTION`); each mesh then measures λ
//! (`Mesh::damping_rate`, power iterations) and a step Δt > 2·`COUPLING_DT_SAFETY`/λ stops
//! the run with that reason (a failure of the coupling, not a blow-up steps later).
//!
//! Remeshing as in the wall cell (`coupling`): the cumulative volumetric strain
//! |∫ Σ dV_i/dt dt|/V or the largest displacement since the mesh past `[pfv]`'s thresholds —
//! here the displacement of any mesh vertex, the images included: a grain's (by the minimum
//! image) plus the largest move of an image relative to it, the Lees–Edwards offset's change
//! (taken across its wrap at Lx) and the cell's change of size. Conductances and force vectors
//! are the mesh's (frozen) between meshes, floored as in the wall cell
//! (`coupling::floor_conductances`); a compressible fluid's pressures are carried over through
//! the grains. Checkpoints store the mesh-time state; `restore` rebuilds the same mesh.

use super::coupling::floor_conductances;
use super::explicit_limit::{largest_damping_rate, start_vector};
use super::geometry::Corner;
use super::network::Network;
use super::periodic_flow::{grain_forces, pinned};
use super::periodic_network::{build_periodic, Image, Lattice, PeriodicNetwork, NO_WALLS};
use super::solve::PressureSolver;
use super::stresslet::{pore_stresslet, pressure_stress, Sym};
use super::tracking::{
    carry_pressures, index_ids, load_mesh, save_mesh, unwrap_onto, update_mesh, PoreGrains,
    Remeshing,
};
use super::volume_rate::tet_volume_rate;
use crate::sim::base::params::PfvParams;
use crate::sim::base::vec3::{add, cross, dot, norm2, sub, V3};
use crate::sim::state::world::World;
use crate::sim::step::coupling::{
    lightest_sphere, Coupling, CouplingStress, LoadsMut, COUPLING_DT_SAFETY,
};

/// One periodic mesh and its solver.
struct Mesh {
    /// Global id, position and radius of each grain at mesh time.
    ids: Vec<u32>,
    x0: Vec<V3>,
    r: Vec<f64>,
    pn: PeriodicNetwork,
    /// The network the solver reads (one pore pinned when incompressible).
    solve_net: Network,
    solver: PressureSolver,
    /// ∫ Σ_i dV_i/dt dt since the mesh, m³.
    volume_change: f64,
    /// Σ_i V_f,i (each ≥ 0), m³.
    fluid_total: f64,
    /// Each pore's tetrahedron volume at the last step, m³ (the exchange's weights).
    tet_volume: Vec<f64>,
    /// Each pore's S_j: p_j S_j is its part of the mixture stress (`stresslet`), m³.
    stresslet: Vec<Sym>,
    /// No exchange with the surroundings (`PfvParams::sealed`).
    sealed: bool,
    /// The fluid forces' largest damping rate λ, 1/s (`damping_rate`).
    damping: f64,
}

/// The solid fraction of the a-priori damping estimate: random close packing, the densest a
/// sheared suspension reaches.
pub const DENSE_FRACTION: f64 = 0.64;
/// The fluid forces' largest damping rate over the Kozeny–Carman drag rate of the lightest
/// grain, 180 η φ/(ρ_s d² (1 − φ)): the local modes of the network damp faster than the mean
/// drag. Measured 4.0 by `Mesh::damping_rate` on `shear_suspension_pfv.toml` after its
/// preparation (λ = 6.19e5 1/s at φ = 0.578 against 1.54e5 1/s; 6.48e5 1/s 20 steps into the
/// shear); 5 at `DENSE_FRACTION` covers that packing's rate by 1.5 (test
/// `the_a_priori_damping_bound_covers_the_measured_rate`). Without it the scene blew up ~130
/// steps into the shear at the lubrication's Δt, 1.28 × the measured bound 2·0.8/λ.
pub const DAMPING_OVER_DRAG: f64 = 5.0;

/// Power iterations for the damping rate λ: the dominant eigenvalue of a damping operator
/// separates from the next by a few per cent on a packing, so 30 iterations give λ to a few
/// per cent from below, which `COUPLING_DT_SAFETY` covers.
pub const DAMPING_ITERATIONS: usize = 30;

impl Mesh {
    /// The pore pressures `p` and the grain forces `force` for grains at `x` (unwrapped onto
    /// the mesh) with peculiar velocities `v` on lattice `lat`, under the streaming shear rate
    /// and the barostat's strain rates `rates` (steps 1–3 of the module doc); `dvdt` the pores'
    /// volume rates less their share of the exchange. Returns Σ_i dV_i/dt, m³/s.
    #[allow(clippy::too_many_arguments)]
    fn respond(
        &mut self,
        lat: &Lattice,
        x: &[V3],
        v: &[V3],
        rates: (f64, V3),
        dvdt: &mut [f64],
        p: &mut [f64],
        force: &mut [V3],
    ) -> f64 {
        let (mut total, mut volume) = (0.0, 0.0);
        for (i, tet) in self.pn.net.vertices.iter().enumerate() {
            let images: &[Image; 4] = &self.pn.vertex_image[i];
            let pos: [V3; 4] = std::array::from_fn(|k| {
                let (g, s) = (tet[k] as usize, lat.shift(images[k]));
                [x[g][0] + s[0], x[g][1] + s[1], x[g][2] + s[2]]
            });
            let corners = std::array::from_fn(|k| Corner::Grain {
                x: pos[k],
                r: self.r[tet[k] as usize],
            });
            let vel = std::array::from_fn(|k| {
                image_velocity(v[tet[k] as usize], pos[k], rates.0, rates.1)
            });
            let rate = tet_volume_rate(corners, vel, &NO_WALLS);
            let v_tet = tet_volume(pos);
            dvdt[i] = rate;
            self.tet_volume[i] = v_tet;
            total += rate;
            volume += v_tet;
        }
        if self.sealed {
            // Sealed: the fluid's own compression takes the volume change (the storage).
            self.solver.solve(&self.solve_net, 0.0, 0.0, Some(dvdt), p);
        } else {
            // Drained at the mean: the cell's net volume change is exchanged with the
            // surroundings in proportion to each pore's tetrahedron volume (a uniform mixture
            // dilation ε̇ then leaves every pore without source), and p̄ = 0.
            let mean_rate = total / volume;
            for (d, vt) in dvdt.iter_mut().zip(&self.tet_volume) {
                *d -= vt * mean_rate;
            }
            self.solver.solve(&self.solve_net, 0.0, 0.0, Some(dvdt), p);
            let mean = self.fluid_mean(p);
            p.iter_mut().for_each(|p| *p -= mean);
        }
        grain_forces(&self.pn, lat, [0.0; 3], p, force);
        total
    }

    /// The largest damping rate λ (1/s) of the fluid forces, F = −C v: the dominant
    /// eigenvalue of M⁻¹C by `DAMPING_ITERATIONS` power iterations from a fixed start
    /// (`explicit_limit`, shared with the wall cell's coupling; `inv_mass` per grain, 1/kg).
    /// The forces follow the step's velocities explicitly, so the step is stable for λ Δt < 2.
    fn damping_rate(&mut self, inv_mass: &[f64]) -> f64 {
        let n = self.ids.len();
        let np = self.pn.pores();
        let (mut dvdt, mut p, mut f) = (vec![0.0; np], vec![0.0; np], vec![[0.0; 3]; n]);
        let mut v: Vec<V3> = (0..n).map(start_vector).collect();
        let lat = self.pn.lattice;
        let x = self.x0.clone();
        largest_damping_rate(
            &inv_mass[..n],
            &mut v,
            &mut f,
            DAMPING_ITERATIONS,
            |v, f| {
                p.iter_mut().for_each(|p| *p = 0.0);
                self.respond(&lat, &x, v, (0.0, [0.0; 3]), &mut dvdt, &mut p, f);
            },
        )
    }

    /// The fluid-volume mean of pore values `p`.
    fn fluid_mean(&self, p: &[f64]) -> f64 {
        let pv: f64 = p
            .iter()
            .zip(&self.pn.net.fluid_volume)
            .map(|(p, v)| p * v.max(0.0))
            .sum();
        pv / self.fluid_total
    }
}

/// The volume of the tetrahedron with vertices `p`, m³.
fn tet_volume(p: [V3; 4]) -> f64 {
    let (a, b, c) = (sub(p[1], p[0]), sub(p[2], p[0]), sub(p[3], p[0]));
    (dot(a, cross(b, c)) / 6.0).abs()
}

/// The PFV coupling of the periodic cell.
pub struct PeriodicPfvCoupling {
    params: PfvParams,
    /// ρ_s of the grains, kg/m³ (the a-priori time-step bound).
    density: f64,
    mesh: Option<Mesh>,
    dt: f64,
    local_of: Vec<u32>,
    /// Current (unwrapped onto the mesh) positions and peculiar velocities of the grains.
    x: Vec<V3>,
    v: Vec<V3>,
    dvdt: Vec<f64>,
    p: Vec<f64>,
    force: Vec<V3>,
    /// The lattice now, its offset continued across the wrap from the mesh's.
    lattice: Lattice,
    /// The cell's edges at the last step (for the barostat's rate).
    last_l: V3,
    stress: CouplingStress,
    pub meshes: u64,
    failure: Option<String>,
}

impl PeriodicPfvCoupling {
    pub fn new(params: PfvParams, density: f64) -> PeriodicPfvCoupling {
        PeriodicPfvCoupling {
            params,
            density,
            mesh: None,
            dt: 0.0,
            local_of: Vec::new(),
            x: Vec::new(),
            v: Vec::new(),
            dvdt: Vec::new(),
            p: Vec::new(),
            force: Vec::new(),
            lattice: Lattice::default(),
            last_l: [0.0; 3],
            stress: CouplingStress::default(),
            meshes: 0,
            failure: None,
        }
    }

    /// The mesh of `ids`, `x0`, `r` on `lattice` for steps of `dt`.
    fn mesh_of(
        &self,
        ids: Vec<u32>,
        x0: Vec<V3>,
        r: Vec<f64>,
        lattice: Lattice,
        dt: f64,
    ) -> Result<Mesh, String> {
        let mut pn = build_periodic(&x0, &r, lattice, self.params.viscosity)?;
        floor_conductances(&mut pn.net);
        let stresslet = pn
            .net
            .vertices
            .iter()
            .zip(&pn.vertex_image)
            .zip(&pn.net.fluid_volume)
            .map(|((tet, images), vf)| {
                let x = std::array::from_fn(|k| add(x0[tet[k] as usize], lattice.shift(images[k])));
                let rr = std::array::from_fn(|k| r[tet[k] as usize]);
                pore_stresslet(x, rr, *vf)
            })
            .collect();
        let storage: Option<Vec<f64>> = self.params.fluid_bulk_modulus.map(|kf| {
            pn.net
                .fluid_volume
                .iter()
                .map(|v| v.max(0.0) / (kf * dt))
                .collect()
        });
        let solve_net = match storage {
            Some(_) => pn.net.clone(),
            None => pinned(&pn.net),
        };
        let solver = PressureSolver::with_storage(&solve_net, storage.as_deref())
            .map_err(|e| format!("pfv: {e}"))?;
        let fluid_total: f64 = pn.net.fluid_volume.iter().map(|v| v.max(0.0)).sum();
        if !(fluid_total > 0.0) {
            return Err("pfv: the periodic cell has no pore space".into());
        }
        Ok(Mesh {
            damping: 0.0,
            fluid_total,
            tet_volume: vec![0.0; pn.pores()],
            stresslet,
            sealed: self.params.sealed,
            ids,
            x0,
            r,
            pn,
            solve_net,
            solver,
            volume_change: 0.0,
        })
    }

    fn lattice_of(w: &World) -> Lattice {
        Lattice {
            l: w.cell.l,
            offset: w.cell.offset,
        }
    }

    /// A new mesh of the grains' current positions.
    fn remesh(&mut self, w: &World, dt: f64) -> Result<(), String> {
        let x = w.pos.clone();
        let r = w.radius.clone();
        let ids = w.id.clone();
        let mut mesh = self.mesh_of(ids, x, r, Self::lattice_of(w), dt)?;
        mesh.damping = mesh.damping_rate(&w.inv_mass);
        let bound = 2.0 * COUPLING_DT_SAFETY / mesh.damping;
        if dt > bound {
            return Err(format!(
                "the explicit pore-pressure forces damp the grains at a rate of {:.3e} 1/s, \
                 stable for Δt ≤ {bound:.3e} s, above the a-priori estimate the step \
                 of {dt:.3e} s was set by (DAMPING_OVER_DRAG = {DAMPING_OVER_DRAG})",
                mesh.damping
            ));
        }
        let carried = self.carry_pressures(&mesh);
        self.install(mesh, dt, carried);
        self.last_l = w.cell.l;
        self.meshes += 1;
        Ok(())
    }

    fn install(&mut self, mesh: Mesh, dt: f64, p: Option<Vec<f64>>) {
        let n = mesh.ids.len();
        self.dt = dt;
        self.x = mesh.x0.clone();
        self.v = vec![[0.0; 3]; n];
        self.dvdt = vec![0.0; mesh.pn.pores()];
        self.force = vec![[0.0; 3]; n];
        self.p = p.unwrap_or_else(|| vec![0.0; mesh.pn.pores()]);
        self.lattice = mesh.pn.lattice;
        self.mesh = Some(mesh);
    }

    /// The old mesh's pressures on the new one through the grains (compressible only).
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

    /// Grain positions unwrapped onto the mesh, their velocities and the current lattice; the
    /// largest displacement of a mesh vertex since the mesh, m.
    fn gather(&mut self, w: &World) -> f64 {
        let Some(m) = self.mesh.as_ref() else {
            return 0.0;
        };
        index_ids(w, &mut self.local_of);
        let moved = unwrap_onto(w, &m.ids, &m.x0, &self.local_of, &mut self.x, &mut self.v);
        // The offset continued from the mesh's across its wrap at Lx.
        let old = m.pn.lattice;
        let lx = w.cell.l[0];
        let mut dd = w.cell.offset - old.offset;
        dd -= (dd / lx).round() * lx;
        self.lattice = Lattice {
            l: w.cell.l,
            offset: old.offset + dd,
        };
        // An image next to the cell (|I_a| ≤ 1) moves relative to its grain by the change
        // of its shift.
        let mut image2: f64 = 0.0;
        for i in -1..=1 {
            for j in -1..=1 {
                for k in -1..=1 {
                    let s = sub(self.lattice.shift([i, j, k]), old.shift([i, j, k]));
                    image2 = image2.max(norm2(s));
                }
            }
        }
        moved + image2.sqrt()
    }

    /// The pore pressures of the last step, Pa; each pore's fluid volume at mesh time, m³.
    pub fn pressures(&self) -> &[f64] {
        &self.p
    }
    pub fn pore_volumes(&self) -> &[f64] {
        self.mesh.as_ref().map_or(&[], |m| &m.pn.net.fluid_volume)
    }
    /// The fluid-volume mean pore pressure of the last step, Pa (zero but for round-off).
    pub fn mean_pressure(&self) -> f64 {
        self.mesh.as_ref().map_or(0.0, |m| m.fluid_mean(&self.p))
    }
    /// The volume rate of each pore at the last step less its share of the exchange with the
    /// surroundings (what the solve balances; Σ = 0), m³/s.
    pub fn volume_rates(&self) -> &[f64] {
        &self.dvdt
    }
    /// Pores of the current mesh.
    pub fn pores(&self) -> usize {
        self.mesh.as_ref().map_or(0, |m| m.pn.pores())
    }
    /// The fluid forces' largest damping rate measured on the current mesh, 1/s.
    pub fn damping_rate(&self) -> f64 {
        self.mesh.as_ref().map_or(0.0, |m| m.damping)
    }
    /// The ghost layer of the current mesh, in largest grain diameters.
    pub fn ghost_layer_diameters(&self) -> f64 {
        self.mesh
            .as_ref()
            .map_or(0.0, |m| m.pn.ghost_layer_diameters)
    }
}

/// The lab velocity of the image `i` at `x` of a grain with peculiar velocity `v`: plus the
/// streaming γ̇ y and the barostat's affine ε̇ ⊙ x.
#[inline(always)]
fn image_velocity(v: V3, x: V3, shear_rate: f64, strain_rate: V3) -> V3 {
    [
        v[0] + shear_rate * x[1] + strain_rate[0] * x[0],
        v[1] + strain_rate[1] * x[1],
        v[2] + strain_rate[2] * x[2],
    ]
}

impl Remeshing for PeriodicPfvCoupling {
    fn has_mesh_for(&self, dt: f64) -> bool {
        self.mesh.is_some() && self.dt == dt
    }
    fn remesh(&mut self, w: &World, dt: f64) -> Result<(), String> {
        PeriodicPfvCoupling::remesh(self, w, dt)
    }
    fn gather(&mut self, w: &World) -> f64 {
        PeriodicPfvCoupling::gather(self, w)
    }
    fn volumetric_strain(&self, w: &World) -> f64 {
        self.mesh
            .as_ref()
            .map_or(0.0, |m| (m.volume_change / w.cell.volume()).abs())
    }
    fn params(&self) -> &PfvParams {
        &self.params
    }
}

impl Coupling for PeriodicPfvCoupling {
    fn name(&self) -> &'static str {
        "pfv"
    }

    fn explicit_rate(&self, w: &World) -> f64 {
        // The lightest grain's Kozeny–Carman drag rate at DENSE_FRACTION, times the network's
        // excess; known before any mesh (Δt is set once, before the packing is made).
        let (r, _) = lightest_sphere(w, self.density);
        let phi = DENSE_FRACTION;
        let d = 2.0 * r;
        DAMPING_OVER_DRAG * 180.0 * self.params.viscosity * phi
            / (self.density * d * d * (1.0 - phi))
    }

    fn explicit_terms(&self) -> &'static str {
        "pore-pressure forces (PFV, the Kozeny–Carman drag rate of the lightest grain at random close packing)"
    }

    fn failure(&self) -> Option<String> {
        self.failure.clone()
    }

    fn add_loads(&mut self, w: &World, dt: f64, _measure: bool, loads: LoadsMut<'_>) {
        if let Err(e) = update_mesh(self, w, dt) {
            self.failure = Some(e);
            return;
        }
        let strain_rate: V3 = std::array::from_fn(|a| {
            if self.last_l[a] > 0.0 && dt > 0.0 {
                (w.cell.l[a] / self.last_l[a]).ln() / dt
            } else {
                0.0
            }
        });
        self.last_l = w.cell.l;
        let Some(m) = self.mesh.as_mut() else {
            return;
        };
        let total = m.respond(
            &self.lattice,
            &self.x,
            &self.v,
            (w.shear_rate, strain_rate),
            &mut self.dvdt,
            &mut self.p,
            &mut self.force,
        );
        m.volume_change += total * dt;
        for (g, id) in m.ids.iter().enumerate() {
            let l = self.local_of[*id as usize] as usize;
            let f = &mut loads.force[l];
            let a = self.force[g];
            *f = [f[0] + a[0], f[1] + a[1], f[2] + a[2]];
        }
        // The pore pressures' part: the fluid's own (p̄ = 0) and their stresslet on the grains.
        // Sealed, the fluid stiffens the cell against the barostat's strain: dp̄ = K_f dV/V_f,
        // so ∂σyy/∂εyy = K_f V/V_f and the mean pressure's ∂p/∂ε = 3 K_f V/V_f (in the sums'
        // units, N·m: × V, and × 3V for the isotropic one, as Σ k n_y² l_y² and Σ k |l|²).
        let (held_stiffness_yy, held_stiffness_iso) =
            match (m.sealed, self.params.fluid_bulk_modulus) {
                (true, Some(kf)) => {
                    let v = w.cell.volume();
                    let k = kf * v / m.fluid_total;
                    (k * v, 9.0 * k * v)
                }
                _ => (0.0, 0.0),
            };
        self.stress = CouplingStress {
            fluid: pressure_stress(&m.stresslet, &self.p),
            held_stiffness_yy,
            held_stiffness_iso,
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
        let lat = m.pn.lattice;
        let mut head = vec![self.dt, m.volume_change];
        head.extend(lat.l);
        head.push(lat.offset);
        head.extend(self.last_l);
        save_mesh(&head, &m.ids, &m.r, &m.x0, &self.p)
    }

    fn restore(&mut self, bytes: &[u8], _local: &[u32], _inv_mass: &[f64]) -> Result<(), String> {
        if bytes.is_empty() {
            self.mesh = None;
            return Ok(());
        }
        let s = load_mesh(bytes, 9, "a periodic PFV mesh")?;
        let (dt, h) = (s.head[0], &s.head);
        let lattice = Lattice {
            l: [h[2], h[3], h[4]],
            offset: h[5],
        };
        let np = s.p.len();
        let mut mesh = self.mesh_of(s.ids, s.x0, s.r, lattice, dt)?;
        if mesh.pn.pores() != np {
            return Err("pfv checkpoint: the rebuilt mesh has another pore count".into());
        }
        mesh.volume_change = h[1];
        self.install(mesh, dt, Some(s.p));
        self.last_l = [h[6], h[7], h[8]];
        Ok(())
    }

    fn as_any(&self) -> Option<&dyn std::any::Any> {
        Some(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::state::box_packing::periodic_packing;
    use crate::sim::state::cell::LeesEdwardsCell;

    const L: f64 = 0.006;

    fn params(bulk: Option<f64>) -> PfvParams {
        PfvParams {
            viscosity: 0.01,
            fluid_bulk_modulus: bulk,
            remesh_volumetric_strain: 0.05,
            remesh_displacement: 1.0e-4,
            sealed: false,
        }
    }

    /// 200 grains of ~1 mm, φ ≈ 0.5, in a periodic cell of 6 mm at offset `offset`.
    fn world(offset: f64) -> World {
        let (x, r) = periodic_packing(200, 0.5, 0.2, [L; 3], 5);
        let cell = LeesEdwardsCell { l: [L; 3], offset };
        World::new(cell, x, r, 2500.0)
    }

    /// One evaluation of the coupling on `w`; the forces it adds.
    fn loads(c: &mut PeriodicPfvCoupling, w: &World) -> Vec<V3> {
        let mut f = vec![[0.0; 3]; w.len()];
        let mut t = vec![[0.0; 3]; w.len()];
        c.add_loads(
            w,
            1.0e-6,
            true,
            LoadsMut {
                force: &mut f,
                torque: &mut t,
            },
        );
        assert_eq!(c.failure(), None);
        f
    }

    fn max_abs(v: &[f64]) -> f64 {
        v.iter().map(|x| x.abs()).fold(0.0, f64::max)
    }

    #[test]
    fn affine_shear_changes_no_pore_volume_and_makes_no_force() {
        // The streaming γ̇ y e_x of every vertex, images at their own heights (the
        // Lees–Edwards jump γ̇ L_y between images), is divergence-free: every tetrahedron
        // keeps its volume, no pressure, no force.
        let mut w = world(0.37 * L);
        w.shear_rate = 10.0;
        let mut c = PeriodicPfvCoupling::new(params(None), 2500.0);
        let f = loads(&mut c, &w);
        let scale = 10.0 * L * L * L / c.pores() as f64; // γ̇ × a pore's volume
        assert!(
            max_abs(c.volume_rates()) < 1e-9 * scale,
            "{:e}",
            max_abs(c.volume_rates())
        );
        let fmax = f.iter().map(|f| norm2(*f).sqrt()).fold(0.0, f64::max);
        let ref_force = 0.01 * 10.0 * 1e-3; // η γ̇ d², N
        assert!(fmax < 1e-6 * ref_force, "{fmax:e}");
    }

    #[test]
    fn random_motion_gives_no_net_force_and_no_mean_pressure() {
        // The fluid exerts no net force on the grains of a periodic cell without a mean
        // gradient (each pore's faces close), and its mean pressure is the surroundings'.
        let mut w = world(0.61 * L);
        for (i, v) in w.vel.iter_mut().enumerate() {
            *v = std::array::from_fn(|a| 1e-3 * (((3 * i + a) as f64) * 1.618).sin());
        }
        for bulk in [None, Some(1.0e5)] {
            let mut c = PeriodicPfvCoupling::new(params(bulk), 2500.0);
            let f = loads(&mut c, &w);
            let total: V3 = std::array::from_fn(|a| f.iter().map(|f| f[a]).sum::<f64>());
            let size: f64 = f.iter().map(|f| norm2(*f).sqrt()).sum();
            assert!(size > 0.0);
            assert!(norm2(total).sqrt() < 1e-10 * size, "{total:?} of {size:e}");
            let pmax = max_abs(c.pressures());
            assert!(c.mean_pressure().abs() < 1e-12 * pmax);
            // The stress part is Σ p_j S_j, its trace 3 Σ p_j V_tet,j.
            let m = c.mesh.as_ref().unwrap();
            let fl = c.stress().fluid;
            let iso: f64 = c
                .pressures()
                .iter()
                .zip(&m.pn.tet_volume)
                .map(|(p, v)| p * v)
                .sum();
            let scale: f64 = c
                .pressures()
                .iter()
                .zip(&m.pn.tet_volume)
                .map(|(p, v)| p.abs() * v)
                .sum();
            assert!(((fl[0][0] + fl[1][1] + fl[2][2]) / 3.0 - iso).abs() < 1e-12 * scale);
            assert_eq!(fl[0][1], fl[1][0]);
        }
    }

    #[test]
    fn the_fluid_forces_dissipate_what_the_pore_network_dissipates() {
        // Power balance: the work rate of the fluid forces on the grains, Σ_k F_k·v_k, is the
        // network's dissipation −Σ_throats K (Δp)² = Σ_i p_i dV_i/dt (A p = −dV/dt). The two
        // would be equal if each facet's force went to its three vertices in equal thirds
        // (∂V_tet/∂x_k); Chareyre's split by solid surface and cross-section moves a few per
        // cent of it between them (measured 0.934–0.965 at φ = 0.45–0.58), and the forces
        // never feed the grains energy.
        for (phi, seed) in [(0.45, 9u64), (0.5, 5), (0.58, 7)] {
            let (x, r) = periodic_packing(200, phi, 0.2, [L; 3], seed);
            let mut w = World::new(
                LeesEdwardsCell {
                    l: [L; 3],
                    offset: 0.23 * L,
                },
                x,
                r,
                2500.0,
            );
            for (i, v) in w.vel.iter_mut().enumerate() {
                *v = std::array::from_fn(|a| 1e-3 * (((3 * i + a) as f64) * 1.618).sin());
            }
            let mut c = PeriodicPfvCoupling::new(params(None), 2500.0);
            let f = loads(&mut c, &w);
            let power: f64 = f.iter().zip(&w.vel).map(|(f, v)| dot(*f, *v)).sum();
            let network: f64 = c
                .pressures()
                .iter()
                .zip(c.volume_rates())
                .map(|(p, q)| p * q)
                .sum();
            assert!(network < 0.0 && power < 0.0, "{power:e}, {network:e}");
            let ratio = power / network;
            eprintln!("φ = {phi}: Σ F·v / Σ p dV/dt = {ratio:.4}");
            assert!((0.9..1.05).contains(&ratio), "φ = {phi}: {ratio}");
        }
    }

    #[test]
    fn a_uniform_pressure_stresses_the_mixture_isotropically_by_p_v() {
        // Σ_j S_j = V δ: the fluid's volume plus every grain's closed surface
        // (Σ over its caps of R³ ∫ n⊗n dΩ = (4π/3) R³ δ) — the pores tile the cell.
        for offset in [0.0, 0.37 * L] {
            let w = world(offset);
            let mut c = PeriodicPfvCoupling::new(params(None), 2500.0);
            loads(&mut c, &w);
            let m = c.mesh.as_ref().unwrap();
            let ones = vec![1.0; m.stresslet.len()];
            let t = pressure_stress(&m.stresslet, &ones);
            let v = w.cell.volume();
            for a in 0..3 {
                for b in 0..3 {
                    let want = if a == b { v } else { 0.0 };
                    assert!(
                        (t[a][b] - want).abs() < 1e-12 * v,
                        "{a}{b}: {:e} vs {want:e}",
                        t[a][b]
                    );
                }
            }
        }
    }

    #[test]
    fn a_dilating_cell_exchanges_its_volume_change_and_keeps_p_mean_zero() {
        // The barostat's affine ε̇_yy (from the cell's change since the last step) adds
        // ε̇ V_tet to each pore: Σ dV/dt = ε̇ V.
        let mut w = world(0.0);
        let mut c = PeriodicPfvCoupling::new(params(None), 2500.0);
        loads(&mut c, &w);
        let (dt, rate): (f64, f64) = (1.0e-6, 0.5);
        let s = (rate * dt).exp();
        w.cell.l[1] *= s;
        w.pos.iter_mut().for_each(|p| p[1] *= s);
        let f = loads(&mut c, &w);
        let sum: f64 = c.volume_rates().iter().sum::<f64>();
        // volume_rates holds the rates after the exchange (Σ = 0); the mesh's record of the
        // change is the exchanged volume.
        assert!(sum.abs() < 1e-9 * rate * w.cell.volume(), "{sum:e}");
        let exchanged = c.mesh.as_ref().unwrap().volume_change;
        let expected = rate * w.cell.volume() * dt;
        assert!(
            (exchanged - expected).abs() < 1e-6 * expected,
            "{exchanged:e} vs {expected:e}"
        );
        // An affine dilation of the mixture opens every tetrahedron by ε̇ V_tet, exactly what
        // the exchange brings it: no pressure, no force. (Weighted by fluid volume, as before,
        // the solid-rich pores were short of fluid and the fluid-rich ones over-fed: pressures
        // of order η ε̇ d²/k that resist the barostat's own motion.)
        let fmax = f.iter().map(|f| norm2(*f).sqrt()).fold(0.0, f64::max);
        let ref_force = 0.01 * rate * 1e-3; // η ε̇ d², N
        assert!(fmax < 1e-6 * ref_force, "{fmax:e}");
    }

    #[test]
    fn a_sealed_cell_stores_its_volume_change_in_the_fluid() {
        // Backward Euler on the storage, summed over the pores (the throat fluxes cancel):
        // Σ V_f,i (p_i − p_i⁻)/(K_f Δt) = −Σ dV_i/dt, so from rest one step of an affine
        // dilation at ε̇ gives p̄ = −K_f Δt ε̇ V / V_f (each pore opens by ε̇ V_tet but
        // stores by V_f: the throats even it out only in part), and the barostat sees the
        // fluid's stiffness.
        let kf = 1.0e6;
        let mut w = world(0.0);
        let mut c = PeriodicPfvCoupling::new(
            PfvParams {
                sealed: true,
                ..params(Some(kf))
            },
            2500.0,
        );
        loads(&mut c, &w);
        assert!(
            max_abs(c.pressures()) < 1e-12,
            "at rest: {:e}",
            max_abs(c.pressures())
        );
        let (dt, rate): (f64, f64) = (1.0e-6, 0.5);
        let s = (rate * dt).exp();
        w.cell.l[1] *= s;
        w.pos.iter_mut().for_each(|p| p[1] *= s);
        loads(&mut c, &w);
        let m = c.mesh.as_ref().unwrap();
        let v = w.cell.volume();
        let expected = -kf * dt * rate * v / m.fluid_total;
        let mean = c.mean_pressure();
        assert!(
            (mean / expected - 1.0).abs() < 1e-6,
            "{mean:e} vs {expected:e}"
        );
        assert!(
            c.pressures().iter().all(|p| *p < 0.0),
            "a dilation sucks in every pore"
        );
        let held = c.stress().held_stiffness_yy / v;
        assert!((held / (kf * v / m.fluid_total) - 1.0).abs() < 1e-12);
        // Drained at the mean, the same dilation leaves no pressure at all.
        let mut w = world(0.0);
        let mut d = PeriodicPfvCoupling::new(params(Some(kf)), 2500.0);
        loads(&mut d, &w);
        w.cell.l[1] *= s;
        w.pos.iter_mut().for_each(|p| p[1] *= s);
        loads(&mut d, &w);
        assert!(max_abs(d.pressures()) < 1e-9 * expected.abs());
        assert_eq!(d.stress().held_stiffness_yy, 0.0);
    }

    #[test]
    fn a_checkpoint_restores_the_same_mesh_and_pressures() {
        let mut w = world(0.2 * L);
        for (i, v) in w.vel.iter_mut().enumerate() {
            *v = std::array::from_fn(|a| 1e-3 * (((5 * i + a) as f64) * 0.7).cos());
        }
        let mut a = PeriodicPfvCoupling::new(params(Some(1.0e5)), 2500.0);
        loads(&mut a, &w);
        let bytes = a.save(&w);
        let mut b = PeriodicPfvCoupling::new(params(Some(1.0e5)), 2500.0);
        b.restore(&bytes, &[], &[]).unwrap();
        assert_eq!(a.pressures(), b.pressures());
        let (fa, fb) = (loads(&mut a, &w), loads(&mut b, &w));
        assert_eq!(fa, fb);
    }
}
