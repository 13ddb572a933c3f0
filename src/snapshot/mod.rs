//! Particle snapshots for ParaView: every `output.snapshot_strain` of shear, one VTU file of
//! the particles (`particles_NNNNN.vtu`: position, radius, diameter, lab and peculiar
//! velocity, angular velocity, species, kind — grain or wall — id, and the contact force
//! magnitude Σ|F| of each particle) and one of the cell box (`cell_NNNNN.vtu`), both listed
//! with their shear strain in `particles.pvd` and `cell.pvd`.
//!
//! Output only: nothing here runs in the step. The force magnitudes are summed from the
//! pair list when a snapshot is written (`contact_force`), the files are plain ASCII XML
//! written by hand (`vtu`, `pvd`), each through a temporary file and a rename, and the
//! numbering is kept by `series`, which also picks a resumed run's series up where its
//! checkpoint left it.

pub mod contact_force;
pub mod pvd;
pub mod series;
pub mod vtu;

pub use contact_force::contact_force_magnitudes;
pub use pvd::{CELL_PVD, PARTICLES_PVD};
pub use series::SnapshotSeries;
pub use vtu::SnapshotTime;

/// Folder of the snapshots inside a run's output folder.
pub const SNAPSHOT_DIR: &str = "snapshots";
