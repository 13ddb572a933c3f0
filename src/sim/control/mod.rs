//! What moves the cell's boundaries: the stress controller (`barostat`) and the wall cell's
//! top wall as a rigid body (`wall_drive`, with the wall run's own state).
//!
//! May import: `base`, `state`.

pub mod barostat;
pub mod wall_drive;
