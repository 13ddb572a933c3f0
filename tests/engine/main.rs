//! Integration tests of the DEM engine: contacts and collisions, cohesion, mixtures,
//! integration and conservation, Lees–Edwards images, insertion, checkpoints, coarse-grained
//! profiles, the inclined plane and the dry μ(I) rheology. One module per former test file.

#[path = "../support/common.rs"]
mod common;
#[path = "../support/dem_support.rs"]
mod dem_support;

mod cg_profile;
mod cohesion_pair;
mod cohesion_scene;
mod dem_checkpoint;
mod dem_collision;
mod dem_conservation;
mod dem_engine;
mod dem_insertion;
mod dem_kinetic_stress;
mod dem_lees_edwards;
mod dem_mu_i_curve;
mod dem_rheology;
mod inclined_plane;
mod mixture_contact;
mod stability_limits;
