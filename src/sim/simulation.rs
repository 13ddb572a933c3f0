//! The public face of the engine: build a world from `SimParams`, prepare a packing,
//! shear it, and receive `Sample`s. Preparation lives in `prepare`, the step in `pipeline`.

use super::blowup::EnergyGuard;
use super::body_force::BodyForce;
use super::contact::ContactModel;
use super::coupling::coupling_timestep;
use super::fluid_couplings::couplings_for;
use super::forces::{ContactForces, LawForces};
use super::packing::Packing;
use super::params::{CellKind, SimParams};
use super::pipeline::{Control, Pipeline, StageTimes};
use super::prepare::{insert_random, validate};
use super::timestep::collision_time;
use super::vec3::V3;
use super::walls::WallLayout;
use super::world::World;
use crate::with_contact_law;
use std::path::Path;
use std::time::Instant;

/// Largest accepted run.timestep_fraction (Δt / t_c).
pub const MAX_TIMESTEP_FRACTION: f64 = 0.2;
/// Verlet skin as a fraction of the mean diameter.
pub const SKIN_FRACTION: f64 = 0.15;
/// During shear at imposed pressure, |ε̇_yy| ≤ this × √(P/ρs)/d (the inertial rate).
pub const SHEAR_DILATION_CAP: f64 = 0.1;

/// An instantaneous measurement of the whole cell. Stresses are compression-positive:
/// σyy = P > 0 under load, and in shear with v_x = γ̇ y, σxy < 0, so μ = −σxy/σyy.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sample {
    /// Accumulated shear strain of the shear phase.
    pub strain: f64,
    /// Time since the start of the shear phase, s.
    pub time: f64,
    /// Contact (Love–Weber) part of the stress tensor, Pa, row-major [[xx,xy,xz],[yx,yy,yz],[zx,zy,zz]].
    pub stress_contact: [[f64; 3]; 3],
    /// Kinetic part from velocity fluctuations about the streaming profile, Pa.
    pub stress_kinetic: [[f64; 3]; 3],
    /// Lubrication parts (seed 000 eq. 13): from the normal and from the tangential
    /// lubrication forces, Pa (zero for dry grains).
    pub stress_lub_normal: [[f64; 3]; 3],
    pub stress_lub_shear: [[f64; 3]; 3],
    /// Fluid-pressure part (pore-pressure couplings; zero without one), Pa.
    #[serde(default)]
    pub stress_fluid: [[f64; 3]; 3],
    /// Solid volume fraction φ.
    pub solid_fraction: f64,
    /// Mean number of contacts per particle (touching pairs ×2 / N).
    pub coordination: f64,
    /// Coordination of the force-bearing backbone, rattlers (fewer than 2 contacts, removed
    /// recursively) excluded: Z* = 2 C*/N* (see `rattlers`).
    pub coordination_nonrattler: f64,
    /// Fraction of the particles that are rattlers.
    pub rattler_fraction: f64,
    /// Granular temperature T = ⟨|δv|²⟩/3 (unweighted mean over particles), m²/s².
    pub granular_temperature: f64,
    /// Imposed shear rate at this sample, 1/s.
    pub shear_rate: f64,
    /// Cell edge lengths, m.
    pub cell: [f64; 3],
    /// Mean overlap / mean diameter over the contacts (δ/(Ri+Rj) averaged).
    pub mean_overlap: f64,
    /// Total kinetic energy (translational fluctuating part + rotational), J.
    pub kinetic_energy: f64,
    /// Elastic energy stored in the normal springs, J.
    pub elastic_energy: f64,
    /// Walled cells: mean contact force of the grains on the bottom and the top wall over the
    /// interval since the previous sample, N (zero in periodic cells).
    pub wall_force: [V3; 2],
    /// Walled cells: mean x velocity of the top wall over that interval, m/s.
    pub wall_velocity: f64,
    /// Walled cells: the gap between the inner wall surfaces, m.
    pub gap: f64,
}

impl Sample {
    /// Total compression-positive stress (contact + lubrication + fluid + kinetic), Pa.
    pub fn stress(&self) -> [[f64; 3]; 3] {
        let mut s = self.stress_contact;
        for a in 0..3 {
            for b in 0..3 {
                s[a][b] += self.stress_kinetic[a][b]
                    + self.stress_lub_normal[a][b]
                    + self.stress_lub_shear[a][b]
                    + self.stress_fluid[a][b];
            }
        }
        s
    }
    /// μ = −σxy/σyy of the total stress (the shear-plane definition).
    pub fn friction(&self) -> f64 {
        let s = self.stress();
        -0.5 * (s[0][1] + s[1][0]) / s[1][1]
    }
}

/// What preparation did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PrepReport {
    pub steps: u64,
    pub wall_s: f64,
    pub solid_fraction: f64,
    /// Mean pressure tr σ/3 at the end, Pa.
    pub pressure: f64,
}

/// What a shear phase did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ShearReport {
    pub steps: u64,
    pub wall_s: f64,
}

/// A run that cannot go on.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// Parameters the engine cannot run with (a message naming the parameter).
    BadParams(String),
    /// NaN/inf or an energy blow-up: the step, the particle and the likely cause.
    BlowUp {
        step: u64,
        particle: usize,
        what: String,
    },
    Io(String),
}

impl std::fmt::Display for SimError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimError::BadParams(m) => write!(f, "{m}"),
            SimError::BlowUp {
                step,
                particle,
                what,
            } => {
                write!(
                    f,
                    "simulation blew up at step {step}, particle {particle}: {what}"
                )
            }
            SimError::Io(m) => write!(f, "{m}"),
        }
    }
}

impl std::error::Error for SimError {}

/// Run `$body` inside the thread pool with the contact pass, the pipeline, the world and Δt
/// borrowed.
macro_rules! in_pool {
    ($sim:expr, |$pipe:ident, $world:ident, $forces:ident, $dt:ident| $body:expr) => {{
        let Simulation {
            pool,
            pipe: $pipe,
            world: $world,
            forces,
            dt,
            ..
        } = $sim;
        let $dt = *dt;
        let $forces: &dyn ContactForces = &**forces;
        pool.install(|| $body)
    }};
}

/// One DEM world and the scratch space to advance it.
pub struct Simulation {
    pub(super) params: SimParams,
    pub(super) world: World,
    pub(super) pipe: Pipeline,
    pub(super) model: ContactModel,
    /// The contact pass of `model` (the law matched once, here, never in the pair loop).
    forces: Box<dyn ContactForces>,
    pool: rayon::ThreadPool,
    pub(super) dt: f64,
    pub(super) t_c: f64,
    pub(super) shear_time: f64,
    pub(super) shear_strain: f64,
    /// The walls of a wall-shear cell (`walls`); `None` for the periodic cell.
    pub(super) walls: Option<WallLayout>,
    /// Steps taken in the shear phase so far (a resumed run continues the count).
    pub(super) shear_steps: u64,
    /// A wall-shear cell's shear-phase state (set when its shear starts; checkpointed).
    pub(super) wall_run: Option<super::wall_shear::WallRun>,
    /// The energy bound checked after every step of the shear phase (see `blowup`).
    guard: Option<EnergyGuard>,
}

/// What a shear phase reports besides its end, for every cell kind: the state between the
/// steps of a sample interval (walled cells take several per sample for their profiles), each
/// sample with the simulation at that moment, and a checkpoint now and then.
pub trait ShearObserver {
    /// The state between two steps of a sample interval (`ShearPlan::snapshots` per sample,
    /// the last at the sample); by default nothing.
    fn snapshot(&mut self, _w: &World, _list: &super::neighbour::PairList) {}
    /// A sample of the cell, and the simulation right after it (outputs that keep their own
    /// cadence, e.g. particle snapshots, read it).
    fn sample(&mut self, s: &Sample, sim: &Simulation) -> Result<(), SimError>;
    /// The simulation at a checkpoint (right after a sample).
    fn checkpoint(&mut self, _sim: &Simulation) -> Result<(), SimError> {
        Ok(())
    }
}

/// A plain sample callback as an observer without checkpoints.
struct SampleFn<'a>(&'a mut dyn FnMut(&Sample));

impl ShearObserver for SampleFn<'_> {
    fn sample(&mut self, s: &Sample, _sim: &Simulation) -> Result<(), SimError> {
        (self.0)(s);
        Ok(())
    }
}

/// How long a shear phase lasts and how often it reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShearPlan {
    /// Shear strain of the whole shear phase, counted from its start (a simulation restored
    /// from a checkpoint goes on where it stopped).
    pub strain: f64,
    /// Strain between samples.
    pub sample_strain: f64,
    /// Strain between checkpoints (∞ for none; none at the very end).
    pub checkpoint_strain: f64,
    /// Observer snapshots per sample interval, evenly spaced, the last at the sample.
    pub snapshots: u64,
}

/// The cell kind's side of the one shear loop (`Simulation::shear`): how long the next
/// sample interval is, what drives the cell, what a sample is, and when a checkpoint is due.
/// Intervals follow from the saved shear-phase state alone, so an interrupted and resumed
/// run samples and checkpoints on the same steps.
pub(super) trait ShearDrive {
    /// Steps of the next sample interval; 0 when the phase is over.
    fn next_interval(&mut self, sim: &Simulation) -> u64;
    /// What moves the cell during the interval.
    fn control(&self) -> Control;
    /// Called before the interval's first step.
    fn begin_interval(&mut self, _sim: &mut Simulation) {}
    /// The interval of `steps` is over: advance the shear-phase clocks, take the sample.
    fn end_interval(&mut self, sim: &mut Simulation, steps: u64) -> Result<Sample, SimError>;
    /// Whether a checkpoint is due after the interval that began at strain `before`.
    fn checkpoint_due(&self, sim: &Simulation, before: f64) -> bool;
    /// The energy bound of this phase.
    fn energy_guard(&self, sim: &Simulation) -> EnergyGuard;
}

impl Simulation {
    /// Build the world: draw diameters and insert particles at low φ (deterministic in the seed).
    pub fn new(params: &SimParams) -> Result<Simulation, SimError> {
        validate(params)?;
        if let CellKind::WallShear(wp) = &params.cell.kind {
            let (world, layout) = super::walls::insert_between_walls(params, wp)?;
            let mut sim = Simulation::with_world(params, world)?;
            sim.walls = Some(layout);
            return Ok(sim);
        }
        let world = insert_random(params)?;
        Simulation::with_world(params, world)
    }

    /// A simulation of a given world (tests, restarts). Δt follows from its radii.
    pub fn with_world(params: &SimParams, world: World) -> Result<Simulation, SimError> {
        validate(params)?;
        let model = ContactModel::new(&params.contact).map_err(SimError::BadParams)?;
        let forces: Box<dyn ContactForces> =
            with_contact_law!(model, law => Box::new(LawForces(law)));
        let pool = build_pool(params.run.threads)?;
        let mut pipe = Pipeline::new(
            SKIN_FRACTION * params.particles.diameter,
            params.contact.any_rolling(),
        );
        pipe.body = BodyForce {
            gravity: params.gravity(),
        };
        let mut sim = Simulation {
            params: params.clone(),
            pipe,
            world,
            model,
            forces,
            pool,
            dt: 0.0,
            t_c: 0.0,
            shear_time: 0.0,
            shear_strain: 0.0,
            walls: None,
            shear_steps: 0,
            wall_run: None,
            guard: None,
        };
        sim.reset_couplings()?;
        sim.derive_timestep();
        Ok(sim)
    }

    /// Δt = run.timestep_fraction × t_c, or less if the couplings need it: Δt ≤
    /// `COUPLING_DT_SAFETY` · 2/Σ (explicit damping rates) and each coupling's own bound
    /// (see `coupling`).
    fn derive_timestep(&mut self) {
        self.t_c = collision_time(
            &self.model,
            &self.params,
            &self.world.radius,
            &self.world.species,
        );
        self.dt = self.params.run.timestep_fraction * self.t_c;
        if let Some(bound) = coupling_timestep(&self.pipe.couplings, &self.world) {
            self.dt = self.dt.min(bound.dt);
        }
    }

    /// Fresh couplings for the current world (`fluid_couplings`). Dry grains have none and
    /// keep their pipeline as it is (no extra force evaluation: a dry run is the same as
    /// without fluid code, step for step).
    fn reset_couplings(&mut self) -> Result<(), SimError> {
        if self.params.suspension.is_none() {
            return Ok(());
        }
        let margin = self.pipe.list.skin;
        let couplings =
            couplings_for(&self.params, &self.world, margin).map_err(SimError::BadParams)?;
        self.pipe.set_couplings(couplings);
        self.pipe.invalidate();
        Ok(())
    }

    /// Whether lubrication acts (the scene has `[lubrication]` and the grains are not being
    /// packed).
    pub fn lubricated(&self) -> bool {
        self.pipe
            .couplings
            .iter()
            .any(|c| c.name() == "lubrication")
    }

    /// The names of the couplings acting now (none for dry grains and during preparation).
    pub fn coupling_names(&self) -> Vec<&'static str> {
        self.pipe.couplings.iter().map(|c| c.name()).collect()
    }

    /// Particle-steps per second of `steps` shear steps at the scene's rate (benchmarks;
    /// the wall-clock time of this call only).
    pub fn shear_speed(&mut self, steps: u64) -> Result<f64, SimError> {
        let strain = steps as f64 * self.dt * self.params.control.shear_rate;
        let t = Instant::now();
        self.run_shear(strain, strain, &mut |_| {})?;
        Ok(self.particle_count() as f64 * steps as f64 / t.elapsed().as_secs_f64())
    }

    /// Pairs inside the lubrication cut-off at the last force evaluation (0 for dry grains).
    pub fn lubrication_pair_count(&self) -> usize {
        self.pipe.couplings.iter().map(|c| c.pairs()).sum()
    }

    /// Number of particles.
    pub fn particle_count(&self) -> usize {
        self.world.len()
    }
    /// The time step Δt, s.
    pub fn timestep(&self) -> f64 {
        self.dt
    }
    /// The binary collision time of the stiffest, lightest pair, s.
    pub fn collision_time(&self) -> f64 {
        self.t_c
    }
    /// Override Δt (tests of the integrator); refused above 0.2 t_c.
    pub fn set_timestep(&mut self, dt: f64) -> Result<(), SimError> {
        if !(dt > 0.0 && dt <= MAX_TIMESTEP_FRACTION * self.t_c) {
            return Err(SimError::BadParams(format!(
                "timestep {dt:e} s is outside (0, {MAX_TIMESTEP_FRACTION} t_c = {:e} s]",
                MAX_TIMESTEP_FRACTION * self.t_c
            )));
        }
        self.dt = dt;
        Ok(())
    }
    /// Use `threads` worker threads from now on (0 = all cores).
    pub fn set_threads(&mut self, threads: usize) -> Result<(), SimError> {
        self.pool = build_pool(threads)?;
        Ok(())
    }
    /// The world state (read-only).
    pub fn world(&self) -> &World {
        &self.world
    }
    /// The world state for modification; forces are recomputed before the next step (that
    /// evaluation also advances the tangential springs by one step's slip, like any other).
    pub fn world_mut(&mut self) -> &mut World {
        self.pipe.invalidate();
        &mut self.world
    }
    /// The pair list (read-only: pairs, histories, forces of the last evaluation).
    pub fn pair_list(&self) -> &super::neighbour::PairList {
        &self.pipe.list
    }
    /// The step's load store: per-particle force and torque totals of the last evaluation
    /// (contacts, couplings, body forces).
    pub fn loads(&self) -> &super::loads::ParticleLoads {
        &self.pipe.loads
    }
    /// Whether the pair list holds the forces of the current state (not after a change from
    /// outside, e.g. a loaded packing, until the next step or sample).
    pub fn forces_current(&self) -> bool {
        self.pipe.forces_valid
    }
    /// Wall-clock seconds spent per stage so far.
    pub fn stage_times(&self) -> StageTimes {
        self.pipe.times
    }
    /// Number of pair-list builds so far.
    pub fn list_builds(&self) -> u64 {
        self.pipe.list.builds
    }

    /// Advance `steps` steps under `control` inside the thread pool.
    pub(super) fn advance(&mut self, steps: u64, control: Control) -> Result<(), SimError> {
        let guard = self.guard;
        in_pool!(self, |pipe, world, forces, dt| {
            // The last step sums the full measurement: a sample may follow.
            for k in 0..steps {
                pipe.step(forces, world, dt, &control, k + 1 == steps)?;
                if let Some(g) = &guard {
                    g.check(&pipe.kinetic, world)?;
                }
            }
            Ok(())
        })
    }

    /// Re-sort the particles in cell order and rebuild the pair list now (tests of the
    /// history carry-over; the pipeline also does it every `RESORT_EVERY_BUILDS` builds).
    pub fn resort_now(&mut self) -> Result<(), SimError> {
        in_pool!(self, |pipe, world, forces, dt| pipe
            .resort_now(forces, world, dt))
    }

    /// Advance `steps` steps at fixed cell edges and the current shear rate (tests, tools).
    pub fn run_steps(&mut self, steps: u64) -> Result<(), SimError> {
        self.advance(steps, Control::Fixed)
    }

    /// Isotropic compression to the target pressure or solid fraction. The grains are packed
    /// dry (a suspension's lubrication would only slow the compression of the initial gas);
    /// lubrication acts again from the first step after.
    pub fn prepare(&mut self) -> Result<PrepReport, SimError> {
        if self.walls.is_some() {
            return super::wall_shear::prepare_walls(self);
        }
        self.pipe.set_couplings(Vec::new());
        let report = super::prepare::prepare(self);
        self.reset_couplings()?;
        report
    }

    /// Save the prepared packing: the grains' positions and diameters of a periodic cell, the
    /// whole prepared state of a wall cell (`wall_packing`).
    pub fn save_packing(&self, path: &Path) -> Result<(), SimError> {
        if self.walls.is_some() {
            return super::wall_packing::save(self, path);
        }
        Packing::of(&self.world).save(path)
    }
    /// Replace the world by a saved packing: a periodic one at rest, Δt re-derived from its
    /// diameters; a wall cell's prepared state as it was saved (`wall_packing`).
    pub fn load_packing(&mut self, path: &Path) -> Result<(), SimError> {
        if self.walls.is_some() {
            return super::wall_packing::load(self, path);
        }
        let mut w = Packing::load(path)?.to_world(self.params.particles.density);
        if super::prepare::has_species_densities(&self.params) {
            let p = &self.params.particles;
            w.set_species_densities(|s| p.species_density(s));
        }
        for k in 0..w.len() {
            let mut p = w.pos[k];
            w.cell.wrap(&mut p);
            w.pos[k] = p;
        }
        self.world = w;
        self.pipe.invalidate_and_resort();
        self.reset_couplings()?;
        self.derive_timestep();
        Ok(())
    }

    /// The measurement of the current state (forces are computed first if the world changed).
    pub fn sample_now(&mut self) -> Result<Sample, SimError> {
        in_pool!(self, |pipe, world, forces, dt| pipe
            .ensure_forces(forces, world, dt))?;
        let kin = self
            .pool
            .install(|| self.pipe.kinetic_now(&self.world, self.dt));
        let w = &self.world;
        let c = &self.pipe.contact;
        let v = w.cell.volume();
        let n = w.len() as f64;
        let list = &self.pipe.list;
        let touching: Vec<(u32, u32)> = (0..list.len())
            .filter(|&p| list.touching[p])
            .map(|p| (list.i[p], list.j[p]))
            .collect();
        let backbone = super::rattlers::backbone(w.len(), &touching);
        let mut sample = Sample {
            strain: self.shear_strain,
            time: self.shear_time,
            solid_fraction: w.solid_fraction(),
            coordination: 2.0 * c.contacts / n,
            coordination_nonrattler: backbone.coordination,
            rattler_fraction: backbone.rattler_fraction,
            granular_temperature: kin.v2 / (3.0 * n),
            shear_rate: w.shear_rate,
            cell: w.cell.l,
            mean_overlap: if c.contacts > 0.0 {
                c.overlap_ratio / c.contacts
            } else {
                0.0
            },
            kinetic_energy: kin.trans_energy() + kin.rot_energy,
            elastic_energy: c.elastic_energy,
            ..Default::default()
        };
        let parts = &self.pipe.coupling_stress;
        for a in 0..3 {
            for b in 0..3 {
                sample.stress_contact[a][b] = c.fl[a][b] / v;
                sample.stress_kinetic[a][b] = kin.mvv[a][b] / v;
                sample.stress_lub_normal[a][b] = parts.lub_normal[a][b] / v;
                sample.stress_lub_shear[a][b] = parts.lub_shear[a][b] / v;
                sample.stress_fluid[a][b] = parts.fluid[a][b] / v;
            }
        }
        Ok(sample)
    }

    /// Steps taken in the shear phase so far.
    pub fn shear_steps(&self) -> u64 {
        self.shear_steps
    }

    /// Shear for `strain` more, calling `on_sample` every `sample_strain`.
    pub fn run_shear(
        &mut self,
        strain: f64,
        sample_strain: f64,
        on_sample: &mut dyn FnMut(&Sample),
    ) -> Result<ShearReport, SimError> {
        let total = if self.walls.is_some() {
            // The wall cell's strain is measured (the top wall's displacement over the gap).
            self.shear_strain + strain
        } else {
            // Whole steps at the imposed rate from where the shear phase is now.
            let step_strain = self.params.control.shear_rate * self.dt;
            ((strain / step_strain).round() + self.shear_steps as f64) * step_strain
        };
        let plan = ShearPlan {
            strain: total,
            sample_strain,
            checkpoint_strain: f64::INFINITY,
            snapshots: 1,
        };
        self.shear(&plan, &mut SampleFn(on_sample))
    }

    /// Shear until the shear phase has lasted `strain` in all (counted from its start, so a
    /// simulation restored from a checkpoint goes on where it stopped), with a sample every
    /// `sample_strain` and a checkpoint every `checkpoint_strain` (rounded to whole samples;
    /// none at the very end). Samples and checkpoints fall on the same steps whether or not
    /// the run was interrupted, so a resumed run is bit-identical to an uninterrupted one.
    pub fn continue_shear(
        &mut self,
        strain: f64,
        sample_strain: f64,
        checkpoint_strain: f64,
        observer: &mut dyn ShearObserver,
    ) -> Result<ShearReport, SimError> {
        let plan = ShearPlan {
            strain,
            sample_strain,
            checkpoint_strain,
            snapshots: 1,
        };
        self.shear(&plan, observer)
    }

    /// The one shear loop of every cell kind: sample intervals as the cell's drive plans them
    /// (`periodic_shear`, `wall_shear`), observer snapshots within each, a sample after each,
    /// a checkpoint when due, and the energy bound (`blowup`) checked after every step.
    pub fn shear(
        &mut self,
        plan: &ShearPlan,
        observer: &mut dyn ShearObserver,
    ) -> Result<ShearReport, SimError> {
        if !(plan.strain >= 0.0 && plan.sample_strain > 0.0) {
            return Err(SimError::BadParams(format!(
                "run.strain must be ≥ 0 and run.sample_strain > 0 (got {}, {})",
                plan.strain, plan.sample_strain
            )));
        }
        let mut drive: Box<dyn ShearDrive> = if self.walls.is_some() {
            Box::new(super::wall_shear::WallShearDrive::new(self, plan)?)
        } else {
            Box::new(super::periodic_shear::PeriodicDrive::new(self, plan)?)
        };
        let start = Instant::now();
        let first = self.shear_steps;
        self.guard = Some(drive.energy_guard(self));
        let result = self.shear_loop(drive.as_mut(), plan.snapshots, observer);
        self.guard = None;
        result?;
        Ok(ShearReport {
            steps: self.shear_steps.saturating_sub(first),
            wall_s: start.elapsed().as_secs_f64(),
        })
    }

    fn shear_loop(
        &mut self,
        drive: &mut dyn ShearDrive,
        snapshots: u64,
        observer: &mut dyn ShearObserver,
    ) -> Result<(), SimError> {
        loop {
            let steps = drive.next_interval(self);
            if steps == 0 {
                return Ok(());
            }
            let before = self.shear_strain;
            let parts = snapshots.clamp(1, steps);
            drive.begin_interval(self);
            for k in 0..parts {
                self.advance(steps * (k + 1) / parts - steps * k / parts, drive.control())?;
                observer.snapshot(&self.world, &self.pipe.list);
            }
            let s = drive.end_interval(self, steps)?;
            observer.sample(&s, self)?;
            if drive.checkpoint_due(self, before) {
                observer.checkpoint(self)?;
            }
        }
    }
}

fn build_pool(threads: usize) -> Result<rayon::ThreadPool, SimError> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| {
            SimError::BadParams(format!(
                "run.threads = {threads}: cannot start the thread pool: {e}"
            ))
        })
}
