//! What moves the cell's boundaries: the stress controller (`barostat`) and the wall cell's
//! top wall as a rigid body (`wall_drive`, with the wall layout and the wall run's own
//! state).
//!
//! May import: `base`, `state`, `step::loads`.

pub mod barostat;
pub mod wall_drive;
