//! The engine's plain data and the types every part may use: vectors (`vec3`), the random
//! generator (`rng`), `SimError` (`error`), what the engine reports (`sample`), the
//! validated parameters (`params`) with their own checks (`validate`) and fingerprints
//! (`identity`), and the lane layout and lane-friendly ln/exp_m1 of the pair batches (`lanes`).
//!
//! May import: nothing of the engine but `base` itself (and `contact::lubrication` and
//! `fluid::stokes_drag` for the parameter types of the fluid).

pub mod bed_params;
pub mod error;
pub mod identity;
pub mod lanes;
pub mod params;
pub mod rng;
pub mod sample;
pub mod validate;
pub mod vec3;
