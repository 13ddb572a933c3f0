//! The `Simulation`: a world, its pipeline, its couplings and its thread pool, with the
//! core API (build, step, sample); the interfaces of the one shear loop (`shear_drive`) and
//! the preparation limits (`prepare_limits`) the cell kinds share.
//!
//! May import: every room below: `base`, `state`, `neighbour`, `contact`, `control`,
//! `step`, `fluid`.

pub mod prepare_limits;
pub mod shear_drive;
pub mod simulation;
