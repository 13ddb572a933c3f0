//! The engine's plain data and the types every part may use: vectors (`vec3`), the random
//! generator (`rng`), `SimError` (`error`), what the engine reports (`sample`), the
//! validated parameters (`params`) with their own checks (`validate`) and fingerprints
//! (`identity`).
//!
//! May import: nothing of the engine but `base` itself (and `contact::lubrication` and
//! `fluid::stokes_drag` for the parameter types of the fluid).

pub mod bed_params;
pub mod error;
pub mod identity;
pub mod params;
pub mod rng;
pub mod sample;
pub mod validate;
pub mod vec3;
