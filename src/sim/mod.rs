//! The DEM micro-simulator: `SimParams` (plain numbers) in, `Sample`s out. Rooms by job, each
//! importing only the rooms before it in this list (`docs/ARCHITECTURE.md` has the map):
//!
//! - `base`: vectors, rng, errors, samples, parameters and their checks and fingerprints;
//! - `state`: the world, the cell, packings, insertion, the wall lattice;
//! - `contact`: the composed contact laws (normal, tangential, rolling, cohesion, mixtures);
//! - `neighbour`: the pair list and its linked cells, the level grids;
//! - `control`: the barostat and the wall drive;
//! - `step`: the pipeline of one step, the contact pass, loads, integration, time step,
//!   blow-up guard, and the `coupling::Coupling` plug;
//! - `fluid`: the couplings (lubrication films, Stokes drag; next PFV and the fluid column);
//! - `engine`: the `Simulation` and the interfaces of the shear loop;
//! - `cells`: the cell kinds' drives and protocols (periodic, walls; next the bed);
//! - `run`: the shear loop, preparation, checkpoints, packings, presets.
//!
//! The old flat paths (`sim::world`, `sim::pipeline`, …) stay as re-exports for code outside
//! the engine; inside it, files name the room.

pub mod base;
pub mod cells;
pub mod contact;
pub mod control;
pub mod engine;
pub mod fluid;
pub mod neighbour;
pub mod run;
pub mod state;
pub mod step;

pub use base::{error, identity, params, rng, sample, validate, vec3};
pub use cells::{periodic as periodic_shear, wall_fluctuations, wall_shear};
pub use control::{barostat, wall_drive};
pub use engine::{prepare_limits, shear_drive, simulation};
pub use fluid::{lubrication as lubrication_stage, stokes_drag};
pub use neighbour::{grid as cell_grid, levels as neighbour_levels, saved as saved_pairs};
pub use run::{checkpoint, prepare, presets, shear_loop, wall_packing};
pub use state::{cell, insert, packing, rattlers, wall_lattice, world};
pub use step::{
    blowup, body_force, coupling, forces, integrate, loads, pair_batch, pipeline, timestep,
};

/// The wall cell's geometry and drive under their old path.
pub mod walls {
    pub use super::control::wall_drive::*;
    pub use super::state::wall_lattice::*;
}

pub use base::error::SimError;
pub use base::params::*;
pub use base::sample::{PrepReport, Sample, ShearReport};
pub use engine::shear_drive::{ShearObserver, ShearPlan};
pub use engine::simulation::Simulation;
