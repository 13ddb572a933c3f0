//! The cell kinds' side of a run: the periodic Lees–Edwards cell's shear drive
//! (`periodic`), the wall cell's preparation and shear drive (`wall_shear`) and its
//! fluctuation measure (`wall_fluctuations`); next the gravity bed.
//!
//! May import: every room below and `engine`.

pub mod bed;
pub mod periodic;
pub mod wall_fluctuations;
pub mod wall_shear;
