//! Integration tests of the wall-driven shear cell: rough walls and their backing, packing
//! between walls, wall shear of one species and of mixtures with a lubricant, and the
//! number-ratio curve of seed 002 fig. 4.4. One module per former test file.

#[path = "../support/common.rs"]
mod common;

mod fig44_number_ratio;
mod wall_backing;
mod wall_energy_bound;
mod wall_fixed_gap_lubricant;
mod wall_packing;
mod wall_pair_list;
mod wall_profile_interval;
mod wall_shear;
mod wall_shear_lubricant;
mod wall_shear_mixture;
