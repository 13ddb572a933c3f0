//! The scene hash: a short, stable fingerprint of the resolved parameters, written into
//! every output and used by `rheocal sweep` to skip scenes already run.
//!
//! It is SHA-256 over the canonical JSON of `SimParams` and the measurement choice
//! (`measure.friction`, which changes the reported `mu`) (serde_json writes struct fields
//! in declaration order and floats in shortest round-trip form, so equal parameters give
//! equal bytes), truncated to 16 hex digits (64 bits: collisions are negligible for any
//! sweep a person runs). Two fields are left out because they cannot change the answers:
//! `run.threads` (reductions are deterministic whatever the thread count) and
//! `run.save_packing` (an output). `run.load_packing` enters by the SHA-256 of the file's
//! content, not its path, so the same packing gives the same hash from any folder.

use crate::measure::FrictionDefinition;
use crate::sim::identity::{fingerprint, hex, run_identity};
use crate::sim::SimParams;
use sha2::{Digest, Sha256};

/// The scene hash of `params` measured with `friction` (see the module doc).
pub fn scene_hash(params: &SimParams, friction: FrictionDefinition) -> Result<String, String> {
    let mut canonical = run_identity(params);
    if let Some(path) = &canonical.run.load_packing {
        let bytes = std::fs::read(path)
            .map_err(|e| format!("run.load_packing: cannot read {}: {e}", path.display()))?;
        canonical.run.load_packing = Some(hex(&Sha256::digest(&bytes)).into());
    }
    fingerprint(&(&canonical, friction)).map_err(|e| format!("the scene: {e}"))
}

#[cfg(test)]
mod tests {
    #[test]
    fn sha256_of_abc_matches_fips_180_2() {
        // FIPS 180-2 appendix B.1 test vector.
        let d = crate::sim::identity::hex(&<sha2::Sha256 as sha2::Digest>::digest(b"abc"));
        assert_eq!(
            d,
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
