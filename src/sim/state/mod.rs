//! The serialisable state of a run: the world (`world`: positions, velocities, radii,
//! kinds), the Lees–Edwards cell (`cell`), saved packings (`packing`), the random insertion
//! that builds a world (`insert`; `wall_lattice` for the wall cell, with its `WallLayout`),
//! and the contact network's backbone (`rattlers`).
//!
//! May import: `base`.

pub mod bed_world;
pub mod box_packing;
pub mod cell;
pub mod insert;
pub mod packing;
pub mod rattlers;
pub mod wall_lattice;
pub mod world;
