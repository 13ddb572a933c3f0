//! Integration tests of the interstitial fluid: lubrication between two spheres, Stokes drag,
//! the PFV pore network of a fixed packing, and the suspension rheology (η_s(φ), Φ(Iv), μ(Iv) fits). One module per former test file.

#[path = "../support/common.rs"]
mod common;

mod bed_at_rest;
mod bed_fluidization;
mod column_fixed_bed;
mod lubrication_film_list;
mod lubrication_film_loads;
mod lubrication_methods;
mod lubrication_squeeze;
mod pfv;
mod pfv_consolidation;
mod pfv_explicit_limit;
mod pfv_periodic;
mod pfv_periodic_shear;
mod pfv_periodic_startup;
mod pfv_slab;
mod pfv_wall_bias;
mod stokes_drag;
mod suspension_boyer_fit;
mod suspension_dilatancy;
mod suspension_rheology;
mod suspension_viscosity;
