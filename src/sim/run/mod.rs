//! A whole run over a `Simulation`: the one shear loop (`shear_loop`), preparation for
//! every cell kind (`prepare`), checkpoints (`checkpoint`), saved packings of both cell
//! kinds (`wall_packing`) and parameter presets (`presets`).
//!
//! May import: everything in the engine.

pub mod bed_loop;
pub mod checkpoint;
pub mod prepare;
pub mod presets;
pub mod saturate;
pub mod shear_loop;
pub mod wall_packing;
