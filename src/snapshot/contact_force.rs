//! The contact force magnitude of each particle, Σ_c |F_c| over its touching contacts (the
//! whole pair force: normal, tangential and cohesive parts), summed from the pair list of the
//! last force evaluation when a snapshot is written. Not the net force |Σ_c F_c|, which the
//! kernel's per-particle loads hold: a grain squeezed by balanced contacts has a large Σ|F|
//! and a small net force.

use crate::sim::neighbour::PairList;
use crate::sim::vec3::norm2;

/// Σ_c |F_c| of each of the `n` particles over the touching pairs of `list`, into `out`
/// (resized to `n`). Each contact adds its magnitude to both members, so the particle sum is
/// twice the contact sum.
pub fn contact_force_magnitudes(list: &PairList, n: usize, out: &mut Vec<f64>) {
    out.clear();
    out.resize(n, 0.0);
    for p in (0..list.len()).filter(|&p| list.touching[p]) {
        let f = norm2(list.force[p]).sqrt();
        out[list.i[p] as usize] += f;
        out[list.j[p] as usize] += f;
    }
}
