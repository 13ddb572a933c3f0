//! The step pipeline: only scratch buffers and bookkeeping, no physics parameters. A step is
//! a short list of timed stages — integrate (gather, kick, drift), cell (LE offset and stress
//! control), neighbours (rebuild when the skin is used up, re-sort now and then), forces
//! (contacts, then the couplings, then the body forces, all into the step's own load store).
//!
//! Only the contact pass depends on the contact law (`forces::ContactForces`, one object per
//! law); the step itself is compiled once. Couplings plug in through `coupling::Coupling`:
//! the step holds them as a list and calls their hooks, and never names one.

use crate::sim::base::error::SimError;
use crate::sim::base::vec3::*;
use crate::sim::control::barostat::{Barostat, PREP_GAS_FRACTION};
use crate::sim::control::wall_drive::{drive_top_wall, WallControl, WallSums};
use crate::sim::neighbour::PairList;
use crate::sim::state::world::World;
use crate::sim::step::body_force::BodyForce;
use crate::sim::step::coupling::{Coupling, CouplingStress, LoadsMut};
use crate::sim::step::forces::{ContactForces, ContactSums};
use crate::sim::step::integrate::{advance, kinetic_now, wall_affine_rate, KineticSums};
use crate::sim::step::loads::ParticleLoads;
use rayon::prelude::*;
use std::time::Instant;

/// Re-sort the particles by cell every this many list builds (memory locality).
pub const RESORT_EVERY_BUILDS: u64 = 20;
/// A contact overlapping more than this fraction of Ri + Rj means the run has blown up.
pub const BLOWUP_OVERLAP_RATIO: f64 = 0.2;
/// Particles per parallel task of the coupling-load passes (amortises rayon's task overhead).
const LOAD_MIN_LEN: usize = 256;

/// What moves the cell edges during a step.
#[derive(Clone, Copy, Debug)]
pub enum Control {
    /// Fixed edges (imposed volume).
    Fixed,
    /// σyy held by the cell height (shear at imposed pressure).
    NormalStress(Barostat),
    /// Mean pressure held by all three edges (preparation); below `PREP_GAS_FRACTION` of the
    /// target (a gas, no contact network yet) the edges shrink at the barostat's rate cap.
    Isotropic(Barostat),
    /// All three edges at a fixed true strain rate, 1/s (preparation at imposed volume).
    IsotropicRate(f64),
    /// Fixed edges; the top wall of a walled cell driven by the wall stage (`walls`).
    Walls(WallControl),
}

/// Wall-clock seconds spent in each stage.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StageTimes {
    pub integrate: f64,
    pub cell: f64,
    pub neighbours: f64,
    pub forces: f64,
    /// Of `forces`, the couplings' loads (`Coupling::add_loads`, their merge): what a
    /// coupling adds to a step, timed in the run itself.
    pub couplings: f64,
}

/// Per-particle force and torque of the couplings, summed in registration order before they
/// are added to the contact loads.
#[derive(Debug, Default)]
struct CouplingLoads {
    force: Vec<V3>,
    torque: Vec<V3>,
}

pub struct Pipeline {
    pub list: PairList,
    /// The step's load store: per-particle force and torque totals of the last evaluation
    /// (contacts, couplings, body forces), which the integrator reads.
    pub loads: ParticleLoads,
    /// Peculiar displacement of each particle since the last build, m.
    pub(crate) disp: Vec<V3>,
    contact_partial: Vec<ContactSums>,
    kinetic_partial: Vec<KineticSums>,
    /// Contact sums of the last force evaluation (time t after a step).
    pub contact: ContactSums,
    /// Kinetic sums at the time of the previous force evaluation (from the last integrate).
    pub kinetic: KineticSums,
    /// The list's reach 2 R_max + skin, m, once computed after a build (the radii change only
    /// through an invalidation, which rebuilds): the per-step skin check reads it instead of
    /// folding over every radius.
    pub(crate) reach: Option<f64>,
    /// Accumulated |γ̇| Δt and |ε̇| Δt since the last build (affine relative motion).
    pub(crate) strain_since: f64,
    pub(crate) dilation_since: f64,
    pub(crate) forces_valid: bool,
    /// Solid volume of the spheres (constant between invalidations), m³.
    pub(crate) solid_volume: f64,
    /// Sort the particles by cell at the next force evaluation after an invalidation.
    pub(crate) resort_requested: bool,
    /// Moving average of the controlled stiffness, Pa (see `barostat`).
    pub(crate) smoothed_stiffness: f64,
    /// Wall forces and motion since the last reset (walled cells only).
    pub wall_sums: WallSums,
    pub times: StageTimes,
    /// The couplings of the scene (none for dry grains: every pass then runs exactly the dry
    /// code).
    pub couplings: Vec<Box<dyn Coupling>>,
    coupling_loads: CouplingLoads,
    /// The couplings' stress parts and stiffness at the last evaluation.
    pub coupling_stress: CouplingStress,
    /// Gravity on the grains (none in the periodic cell).
    pub body: BodyForce,
}

impl Pipeline {
    pub fn new(skin: f64, rolling: bool) -> Pipeline {
        Pipeline {
            list: PairList::new(skin, rolling),
            loads: ParticleLoads::default(),
            disp: Vec::new(),
            contact_partial: Vec::new(),
            kinetic_partial: Vec::new(),
            contact: ContactSums::default(),
            kinetic: KineticSums::default(),
            reach: None,
            strain_since: 0.0,
            dilation_since: 0.0,
            forces_valid: false,
            smoothed_stiffness: 0.0,
            resort_requested: false,
            solid_volume: 0.0,
            wall_sums: WallSums::default(),
            times: StageTimes::default(),
            couplings: Vec::new(),
            coupling_loads: CouplingLoads::default(),
            coupling_stress: CouplingStress::default(),
            body: BodyForce::default(),
        }
    }

    /// Replace the couplings (fresh ones, or none while the grains are packed dry); their
    /// stress parts start from zero.
    pub fn set_couplings(&mut self, couplings: Vec<Box<dyn Coupling>>) {
        self.couplings = couplings;
        self.coupling_stress = CouplingStress::default();
    }

    /// The world was changed from outside: rebuild and recompute forces before the next step.
    pub fn invalidate(&mut self) {
        self.forces_valid = false;
        self.reach = None;
    }

    /// The world is in no particular order (fresh insertion, loaded packing): invalidate and
    /// sort it by cell before the next force evaluation, for memory locality.
    pub fn invalidate_and_resort(&mut self) {
        self.invalidate();
        self.resort_requested = true;
    }

    /// Make sure the load store holds the forces of the current positions.
    pub fn ensure_forces(
        &mut self,
        forces: &dyn ContactForces,
        w: &mut World,
        dt: f64,
    ) -> Result<(), SimError> {
        if !self.forces_valid {
            w.reset_predictions();
            self.solid_volume = w.solid_volume();
            if self.resort_requested {
                self.resort(w);
                self.resort_requested = false;
            }
            self.rebuild(w, false);
            self.forces(forces, w, dt, true)?;
            self.forces_valid = true;
        }
        Ok(())
    }

    /// Re-sort the particles by cell and rebuild the list now (history carried over).
    pub fn resort_now(
        &mut self,
        forces: &dyn ContactForces,
        w: &mut World,
        dt: f64,
    ) -> Result<(), SimError> {
        self.ensure_forces(forces, w, dt)?;
        self.resort(w);
        self.list.build(w);
        for c in self.couplings.iter_mut() {
            c.after_rebuild(w);
        }
        self.disp.clear();
        self.disp.resize(w.len(), [0.0; 3]);
        Ok(())
    }

    /// Sort the particles by cell: the couplings keep their histories by global ids first,
    /// the load store is renamed with the particles.
    fn resort(&mut self, w: &mut World) {
        for c in self.couplings.iter_mut() {
            c.before_resort(w);
        }
        if let Some(order) = self.list.resort(w) {
            self.loads.permute(&order);
        }
    }

    fn rebuild(&mut self, w: &mut World, allow_resort: bool) {
        if allow_resort && self.list.builds % RESORT_EVERY_BUILDS == 0 {
            self.resort(w);
        }
        self.list.build(w);
        for c in self.couplings.iter_mut() {
            c.after_rebuild(w);
        }
        self.reach = None;
        self.disp.clear();
        self.disp.resize(w.len(), [0.0; 3]);
        self.strain_since = 0.0;
        self.dilation_since = 0.0;
    }

    /// The forces stage: contacts into the load store, then the couplings' loads, then the
    /// body forces.
    fn forces(
        &mut self,
        forces: &dyn ContactForces,
        w: &World,
        dt: f64,
        full: bool,
    ) -> Result<(), SimError> {
        self.contact = forces.pair_forces(
            w,
            &mut self.list,
            &mut self.loads,
            &mut self.contact_partial,
            dt,
            full,
        );
        if !self.couplings.is_empty() {
            let t = Instant::now();
            self.coupling_forces(w, dt, full);
            self.times.couplings += t.elapsed().as_secs_f64();
            if let Some(why) = self.couplings.iter().find_map(|c| c.failure()) {
                return Err(SimError::BadParams(why));
            }
        }
        if self.body.acts() {
            self.body.add_loads(w, &mut self.loads.force);
        }
        if self.contact.max_overlap_ratio > BLOWUP_OVERLAP_RATIO {
            let p = self.contact.max_overlap_pair;
            let (i, j) = (self.list.i[p] as usize, self.list.j[p] as usize);
            return Err(SimError::BlowUp {
                step: w.steps,
                particle: w.id[i] as usize,
                what: format!(
                    "overlap {:.3} of the sum of radii with particle {} (> {BLOWUP_OVERLAP_RATIO}): the contact stiffness is too low for the stress, or run.timestep_fraction too large",
                    self.contact.max_overlap_ratio, w.id[j]
                ),
            });
        }
        Ok(())
    }

    /// Every coupling's loads, summed per particle in registration order, then added to the
    /// contact loads; their stress parts summed likewise. A lone coupling (each adds one value
    /// per particle) adds straight into the contact loads: f_c + (0 + f) is f_c + f, the same
    /// bits without the store's clearing and merging passes.
    fn coupling_forces(&mut self, w: &World, dt: f64, full: bool) {
        let n = w.len();
        if let [c] = self.couplings.as_mut_slice() {
            assert_eq!(self.loads.force.len(), n, "loads of another world");
            c.add_loads(
                w,
                dt,
                full,
                LoadsMut {
                    force: &mut self.loads.force,
                    torque: &mut self.loads.torque,
                },
            );
            self.coupling_stress = c.stress();
            return;
        }
        let cl = &mut self.coupling_loads;
        cl.force.clear();
        cl.force.resize(n, [0.0; 3]);
        cl.torque.clear();
        cl.torque.resize(n, [0.0; 3]);
        let mut stress = CouplingStress::default();
        for c in self.couplings.iter_mut() {
            c.add_loads(
                w,
                dt,
                full,
                LoadsMut {
                    force: &mut cl.force,
                    torque: &mut cl.torque,
                },
            );
            stress.add(&c.stress());
        }
        self.coupling_stress = stress;
        assert_eq!(self.loads.force.len(), n, "loads of another world");
        self.loads
            .force
            .par_iter_mut()
            .zip(self.loads.torque.par_iter_mut())
            .zip(cl.force.par_iter().zip(cl.torque.par_iter()))
            .with_min_len(LOAD_MIN_LEN)
            .for_each(|((fc, tc), (fl, tl))| {
                *fc = add(*fc, *fl);
                *tc = add(*tc, *tl);
            });
    }

    /// Advance the world by one step under `control`; `measure` = sum the full contact
    /// measurement (the step before a sample), else only what the controller needs.
    pub fn step(
        &mut self,
        forces: &dyn ContactForces,
        w: &mut World,
        dt: f64,
        control: &Control,
        measure: bool,
    ) -> Result<(), SimError> {
        self.ensure_forces(forces, w, dt)?;
        let t0 = Instant::now();
        if let Control::Walls(ctl) = control {
            let f = drive_top_wall(ctl, w, &self.loads.force, dt)?;
            let v = w.walls.map_or([0.0; 3], |m| m.top_velocity);
            self.wall_sums.add(f, v, dt);
        }
        let kin = advance(
            w,
            &self.loads,
            &mut self.disp,
            &mut self.kinetic_partial,
            dt,
        );
        self.kinetic = kin;
        if kin.bad != usize::MAX {
            return Err(SimError::BlowUp {
                step: w.steps,
                particle: w.id[kin.bad] as usize,
                what: "non-finite or runaway motion (more than half a radius in one step): run.timestep_fraction too large or an energy blow-up".into(),
            });
        }
        w.time += dt;
        w.steps += 1;
        let t1 = Instant::now();
        w.cell.advance_offset(w.shear_rate, dt);
        self.strain_since += w.shear_rate.abs() * dt;
        if let Some(m) = &w.walls {
            self.strain_since += norm2(wall_affine_rate(m)).sqrt() * dt;
        }
        let rates = self.control_rates(control, w, dt);
        if rates != [0.0; 3] {
            apply_strain(w, rates, dt);
            self.dilation_since += rates.iter().fold(0.0f64, |m, r| m.max(r.abs())) * dt;
        }
        let t2 = Instant::now();
        let reach = *self.reach.get_or_insert_with(|| self.list.reach(w));
        let moved = 2.0 * kin.max_disp2.sqrt() + (self.strain_since + self.dilation_since) * reach;
        let affine = self.strain_since + self.dilation_since;
        let max_disp = kin.max_disp2.sqrt();
        let coupling_moved = self
            .couplings
            .iter()
            .any(|c| c.needs_rebuild(w, max_disp, affine));
        if moved > self.list.skin || coupling_moved {
            self.rebuild(w, true);
        }
        let t3 = Instant::now();
        self.forces(forces, w, dt, measure)?;
        let t4 = Instant::now();
        self.times.integrate += (t1 - t0).as_secs_f64();
        self.times.cell += (t2 - t1).as_secs_f64();
        self.times.neighbours += (t3 - t2).as_secs_f64();
        self.times.forces += (t4 - t3).as_secs_f64();
        Ok(())
    }

    /// Total compression-positive stress (contact + couplings + kinetic) of the last
    /// measured time, Pa.
    pub fn stress(&self, w: &World) -> [[f64; 3]; 3] {
        let v = w.cell.volume();
        let fluid = self.coupling_stress.fl();
        let mut s = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                s[a][b] = (self.contact.fl[a][b] + fluid[a][b] + self.kinetic.mvv[a][b]) / v;
            }
        }
        s
    }

    /// The kinetic sums at the current full step (a sample on demand), from the load store.
    pub fn kinetic_now(&self, w: &World, dt: f64) -> KineticSums {
        kinetic_now(w, &self.loads, dt)
    }

    /// Stiffness sums (σyy, isotropic) of the contacts plus the couplings, N·m.
    fn stiffness_sums(&self) -> (f64, f64) {
        let c = &self.coupling_stress;
        (
            self.contact.stiffness_yy + c.stiffness_yy,
            self.contact.stiffness_iso + c.stiffness_iso,
        )
    }

    fn control_rates(&mut self, control: &Control, w: &World, dt: f64) -> V3 {
        let v = w.cell.volume();
        let phi = self.solid_volume / v;
        match *control {
            Control::Fixed => [0.0; 3],
            Control::NormalStress(b) => {
                let s = self.stress(w);
                let stiffness_yy = self.stiffness_sums().0;
                self.smoothed_stiffness = b.smooth(self.smoothed_stiffness, stiffness_yy / v, dt);
                let held = self.coupling_stress.held_stiffness_yy / v;
                [
                    0.0,
                    b.strain_rate(s[1][1], self.smoothed_stiffness + held, w.cell.l[1], phi),
                    0.0,
                ]
            }
            Control::Isotropic(b) => {
                let s = self.stress(w);
                let p = (s[0][0] + s[1][1] + s[2][2]) / 3.0;
                let stiffness_iso = self.stiffness_sums().1;
                self.smoothed_stiffness =
                    b.smooth(self.smoothed_stiffness, stiffness_iso / (3.0 * v), dt);
                let held = self.coupling_stress.held_stiffness_iso / (3.0 * v);
                let r = if p < PREP_GAS_FRACTION * b.target {
                    -b.rate_cap
                } else {
                    b.strain_rate(p, self.smoothed_stiffness + held, v.cbrt(), phi)
                };
                [r; 3]
            }
            Control::IsotropicRate(r) => [r; 3],
            Control::Walls(_) => [0.0; 3],
        }
    }
}

/// Deform the cell by the true strain rates over Δt, remapping positions affinely.
fn apply_strain(w: &mut World, rates: V3, dt: f64) {
    use rayon::prelude::*;
    let s = [
        (rates[0] * dt).exp(),
        (rates[1] * dt).exp(),
        (rates[2] * dt).exp(),
    ];
    for a in 0..3 {
        w.cell.l[a] *= s[a];
    }
    w.cell.offset *= s[0];
    w.pos
        .par_chunks_mut(crate::sim::step::integrate::PARTICLE_CHUNK)
        .for_each(|chunk| {
            for p in chunk {
                for a in 0..3 {
                    p[a] *= s[a];
                }
            }
        });
}
