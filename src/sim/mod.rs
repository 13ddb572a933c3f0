//! The DEM micro-simulator: world state, neighbour search, contact laws, integration,
//! boundaries and measurement. `SimParams` (plain numbers) in, `Sample`s out.
//!
//! Layout (rapier-like): `world` (the serialisable state), `pipeline` (scratch buffers and
//! the step stages), `params` (plain parameters), `contact` (the composed laws), `neighbour`
//! (linked cells + Verlet list + history), `forces` (pair kernel), `loads` (per-particle totals), `integrate` (velocity
//! Verlet), `cell` (Lees–Edwards geometry), `barostat` (stress control), `timestep`,
//! `prepare` (insertion + compression), `packing` (save/load), `rattlers` (backbone coordination), `simulation` (the API),
//! `stokes_drag` (the optional one-body drag of a suspension),
//! `walls` (the wall-driven shear cell's geometry and wall drive), `wall_shear` (its
//! preparation and shear run).

pub mod barostat;
pub mod blowup;
pub mod body_force;
pub mod cell;
pub mod cell_grid;
pub mod checkpoint;
pub mod contact;
pub mod coupling;
pub mod error;
pub mod fluid;
pub mod forces;
pub mod identity;
pub mod insert;
pub mod integrate;
pub mod loads;
/// The lubrication films' old path (`fluid::lubrication`).
pub use fluid::lubrication as lubrication_stage;
pub mod neighbour;
pub mod neighbour_levels;
pub mod packing;
pub mod pair_batch;
pub mod params;
pub mod periodic_shear;
pub mod pipeline;
pub mod prepare;
pub mod prepare_limits;
pub mod presets;
pub mod rattlers;
pub mod rng;
pub mod sample;
pub mod saved_pairs;
pub mod shear_drive;
pub mod shear_loop;
pub mod simulation;
/// The Stokes drag's old path (`fluid::stokes_drag`).
pub use fluid::stokes_drag;
pub mod timestep;
pub mod validate;
pub mod vec3;
pub mod wall_fluctuations;
pub mod wall_packing;
pub mod wall_shear;
pub mod walls;
pub mod world;

pub use error::SimError;
pub use params::*;
pub use sample::{PrepReport, Sample, ShearReport};
pub use shear_drive::{ShearObserver, ShearPlan};
pub use simulation::Simulation;
