//! PFV: the pore-scale finite-volume coupling of Chareyre et al. (2012) — pores are the
//! tetrahedra of the regular (weighted Delaunay, weights r²) triangulation of the grains
//! (`rheocal-mesh`), throats their facets with conductance K = A_f R_h²/(2 η L), a sparse SPD
//! pressure solve, and the fluid force on each grain from the pore pressures.
//!
//! Files: `domain` (the box, its walls and the six boundary spheres), `clip` (polyhedra cut by
//! the walls), `geometry` (one throat: fluid area, hydraulic radius, length, force shares),
//! `network` (pores, throats, imposed-pressure pores, cached force vectors), `ordering` (nested
//! dissection of the pore graph), `solve` (faer sparse Cholesky, optional fluid storage;
//! fluxes), `permeability` (a fixed packing's steady Darcy flow, timed), `volume_rate` (the
//! exact rate of a pore's fluid volume from the particle velocities), `coupling` (PFV as a
//! coupling of the step in the wall cell: moving grains, a mesh periodic in x and z closed by
//! `slab_walls` — a no-flux bottom, a drained top — remeshing),
//! `explicit_limit` (the largest damping rate of the explicit coupling, by power iteration);
//! `periodic_network` (the Lees–Edwards cell's network: grains and their images in a checked
//! ghost layer, twins by canonical key, throats with image shifts; and `build_slab`, the same
//! periodic in x and z only, with the wall cell's two walls), `periodic_flow` (a mean
//! pressure gradient as per-pore sources, one pinned pore, Darcy flux, forces) and
//! `periodic_coupling` (PFV as a coupling of the step in the periodic shear cell), `tracking`
//! (what both couplings follow between meshes: unwrapped positions, carried pressures).
//! Unlike Yade, no conductance is clamped against a dimensional estimate: every guard is
//! dimensionless, so the same packing in mm or m gives the same permeability.
//! May import: `base::vec3`, `base::params`, `state::world`, `step::coupling`, `rheocal_mesh`,
//! `faer`.

pub mod clip;
pub mod coupling;
pub mod domain;
pub mod explicit_limit;
pub mod geometry;
pub mod network;
pub mod ordering;
pub mod periodic_coupling;
pub mod periodic_flow;
pub mod periodic_network;
pub mod permeability;
pub mod slab_walls;
pub mod solve;
pub mod stresslet;
pub mod tracking;
pub mod volume_rate;
