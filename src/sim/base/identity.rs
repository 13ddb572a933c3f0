//! The fingerprints of resolved parameters: one hash (SHA-256 over serde_json's canonical
//! JSON — struct fields in declaration order, floats in shortest round-trip form — truncated
//! to 16 hex digits) and the fields each fingerprint leaves out, in one place.
//!
//! - `run_identity`: what cannot change a run's answers is left out — `run.threads`
//!   (reductions are deterministic whatever the thread count) and `run.save_packing` (an
//!   output). The scene hash (`scene::hash`) adds the measurement choice and replaces
//!   `run.load_packing` by the file's content hash.
//! - `preparation_identity`: the run identity with everything that acts only after
//!   preparation also left out (the wall drive and the shear rate, run.strain,
//!   steady_strain, sample_strain, the packing paths): one scene's prepared packing serves
//!   every drive of the same cell (`wall_packing`).

use crate::sim::base::params::{CellKind, SimParams, WallDrive};
use serde::Serialize;
use sha2::{Digest, Sha256};

/// Hex digits kept of the SHA-256 (64 bits: collisions are negligible for any sweep a person
/// runs).
pub const HASH_HEX_DIGITS: usize = 16;

/// Lower-case hex of `bytes`.
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// The truncated SHA-256 of `value`'s JSON.
pub fn fingerprint<T: Serialize>(value: &T) -> Result<String, String> {
    let json = serde_json::to_string(value).map_err(|e| format!("cannot serialise: {e}"))?;
    Ok(hex(&Sha256::digest(json.as_bytes()))[..HASH_HEX_DIGITS].to_string())
}

/// `params` without what cannot change a run's answers.
pub fn run_identity(params: &SimParams) -> SimParams {
    let mut p = params.clone();
    p.run.threads = 0;
    p.run.save_packing = None;
    p
}

/// `params` without what acts only after preparation.
pub fn preparation_identity(params: &SimParams) -> SimParams {
    let mut p = run_identity(params);
    p.run.strain = 0.0;
    p.run.steady_strain = None;
    p.run.sample_strain = 0.0;
    p.run.load_packing = None;
    p.control.shear_rate = 0.0;
    if let CellKind::WallShear(wp) = &mut p.cell.kind {
        wp.drive = WallDrive::Velocity(0.0);
    }
    p
}
