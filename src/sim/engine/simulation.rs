//! The public face of the engine: build a world from `SimParams`, prepare a packing,
//! shear it, and receive `Sample`s. Preparation lives in `prepare`, the step in `pipeline`.

pub use crate::sim::base::error::SimError;
use crate::sim::base::params::{CellKind, SimParams};
pub use crate::sim::base::sample::{PrepReport, Sample, ShearReport};
use crate::sim::base::validate::validate;
use crate::sim::contact::ContactModel;
use crate::sim::control::wall_drive::WallRun;
use crate::sim::fluid::couplings_for;
use crate::sim::state::insert::insert_random;
use crate::sim::state::wall_lattice::WallLayout;
use crate::sim::state::world::World;
use crate::sim::step::blowup::EnergyGuard;
use crate::sim::step::body_force::BodyForce;
use crate::sim::step::coupling::coupling_timestep;
use crate::sim::step::forces::{ContactForces, LawForces};
use crate::sim::step::pipeline::{Control, Pipeline, StageTimes};
use crate::sim::step::timestep::collision_time;
use crate::with_contact_law;
use std::time::Instant;

pub use crate::sim::base::validate::MAX_TIMESTEP_FRACTION;
/// Verlet skin as a fraction of the mean diameter.
pub const SKIN_FRACTION: f64 = 0.15;
/// During shear at imposed pressure, |ε̇_yy| ≤ this × √(P/ρs)/d (the inertial rate).
pub const SHEAR_DILATION_CAP: f64 = 0.1;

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
    pub(crate) params: SimParams,
    pub(crate) world: World,
    pub(crate) pipe: Pipeline,
    pub(crate) model: ContactModel,
    /// The contact pass of `model` (the law matched once, here, never in the pair loop).
    forces: Box<dyn ContactForces>,
    pool: rayon::ThreadPool,
    pub(crate) dt: f64,
    pub(crate) t_c: f64,
    pub(crate) shear_time: f64,
    pub(crate) shear_strain: f64,
    /// The walls of a wall-shear cell (`walls`); `None` for the periodic cell.
    pub(crate) walls: Option<WallLayout>,
    /// Steps taken in the shear phase so far (a resumed run continues the count).
    pub(crate) shear_steps: u64,
    /// A wall-shear cell's shear-phase state (set when its shear starts; checkpointed).
    pub(crate) wall_run: Option<WallRun>,
    /// The energy bound checked after every step of the shear phase (see `blowup`).
    pub(crate) guard: Option<EnergyGuard>,
}

impl Simulation {
    /// Build the world: draw diameters and insert particles at low φ (deterministic in the seed).
    pub fn new(params: &SimParams) -> Result<Simulation, SimError> {
        validate(params)?;
        if let CellKind::WallShear(wp) = &params.cell.kind {
            let (world, layout) =
                crate::sim::state::wall_lattice::insert_between_walls(params, wp)?;
            let mut sim = Simulation::with_world(params, world)?;
            sim.walls = Some(layout);
            return Ok(sim);
        }
        if let CellKind::Bed(bp) = &params.cell.kind {
            let (world, _) = crate::sim::state::bed_world::insert_bed(params, bp)?;
            return Simulation::with_world(params, world);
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
    pub(crate) fn derive_timestep(&mut self) {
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
    pub(crate) fn reset_couplings(&mut self) -> Result<(), SimError> {
        if self.params.suspension.is_none() && self.params.fluid_column().is_none() {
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

    /// The coupling named `name` acting now, if any (a test or a record reading its state
    /// through `Coupling::as_any`).
    pub fn coupling(&self, name: &str) -> Option<&dyn crate::sim::step::coupling::Coupling> {
        self.pipe
            .couplings
            .iter()
            .find(|c| c.name() == name)
            .map(|c| &**c)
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
    /// Use Δt = `dt` without the `MAX_TIMESTEP_FRACTION` cap and the couplings' bounds: for
    /// stability maps, which look for the Δt where an integration scheme fails
    /// (`measure::stability`); any other caller wants `set_timestep`. Refuses only a Δt
    /// that is not a positive finite number.
    pub fn probe_timestep(&mut self, dt: f64) -> Result<(), SimError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(SimError::BadParams(format!(
                "probe timestep {dt:e} s must be a positive number"
            )));
        }
        self.pipe
            .couplings
            .iter_mut()
            .for_each(|c| c.probe_timesteps());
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
    pub fn pair_list(&self) -> &crate::sim::neighbour::PairList {
        &self.pipe.list
    }
    /// The step's load store: per-particle force and torque totals of the last evaluation
    /// (contacts, couplings, body forces).
    pub fn loads(&self) -> &crate::sim::step::loads::ParticleLoads {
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
    pub(crate) fn advance(&mut self, steps: u64, control: Control) -> Result<(), SimError> {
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
        let backbone = crate::sim::state::rattlers::backbone(w.len(), &touching);
        let mut sample = Sample {
            strain: self.shear_strain,
            time: self.shear_time,
            solid_fraction: w.solid_fraction(),
            bulk_solid_fraction: w.solid_fraction(),
            coordination: 2.0 * c.contacts / n,
            coordination_nonrattler: backbone.coordination,
            rattler_fraction: backbone.rattler_fraction,
            granular_temperature: kin.v2 / (3.0 * n),
            shear_rate: w.shear_rate,
            nominal_shear_rate: w.shear_rate,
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
