//! Body forces: a uniform acceleration g (gravity) on every grain, added to the step's loads
//! as m_i g after the contacts and the couplings, for any cell kind (the glued particles of a
//! wall move rigidly and take none). A cell without gravity runs no body-force pass.

use crate::sim::base::vec3::{add, scale, V3};
use crate::sim::state::world::World;
use crate::sim::step::integrate::PARTICLE_CHUNK;
use rayon::prelude::*;

/// The body force of a cell: its gravity vector g, m/s².
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyForce {
    pub gravity: V3,
}

impl BodyForce {
    /// Whether there is anything to add.
    pub fn acts(&self) -> bool {
        self.gravity != [0.0; 3]
    }

    /// Add m_i g to the force on every grain i.
    pub fn add_loads(&self, w: &World, force: &mut [V3]) {
        let g = self.gravity;
        force
            .par_chunks_mut(PARTICLE_CHUNK)
            .enumerate()
            .for_each(|(c, chunk)| {
                for (k, f) in chunk.iter_mut().enumerate() {
                    let i = c * PARTICLE_CHUNK + k;
                    if w.is_grain(i) {
                        *f = add(*f, scale(g, 1.0 / w.inv_mass[i]));
                    }
                }
            });
    }
}
