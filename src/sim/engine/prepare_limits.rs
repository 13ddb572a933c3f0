//! The named tolerances, caps and cadences of the preparation protocols (`prepare` for the
//! periodic cell, `wall_shear` for the wall cell). Constants only.

/// Free-compression cap during pressure preparation, in units of √(P/ρs)/d.
pub const PREP_RATE_CAP: f64 = 0.02;
/// Relative pressure tolerance that ends pressure preparation.
pub const PREP_PRESSURE_TOL: f64 = 0.01;
/// Kinetic energy per particle, in units of (stress) × d³, that counts as relaxed.
pub const PREP_KE_TOL: f64 = 1e-5;
/// Give up converging a pressure preparation after this many inertial times d√(ρs/P).
pub const PREP_MAX_INERTIAL_TIMES: f64 = 200.0;
/// Compression rate of a solid-fraction preparation, per collision time.
pub const PREP_VOLUME_RATE: f64 = 1e-3;
/// Longest relaxation at fixed volume, in collision times.
pub const PREP_RELAX_COLLISION_TIMES: f64 = 2000.0;
/// Steps between two convergence checks.
pub const PREP_CHECK_STEPS: u64 = 200;
