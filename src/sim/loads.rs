//! Per-particle contact loads (force and torque totals) of the last force evaluation, summed
//! in a fixed order so that they do not depend on the thread count: the force kernel adds the
//! pairs where a particle is the first member (pair order) and defers the reactions on the
//! second members, which `scatter` then adds in chunk order, then pair order.
//!
//! This replaces a gather over the pair slots (every listed pair read twice per step, once
//! through the transposed index): only touching pairs produce a reaction.

use super::vec3::*;
use rayon::prelude::*;

/// The reaction of one touching pair on its second member j, deferred to `scatter`.
#[derive(Clone, Copy, Debug)]
pub struct Reaction {
    pub j: u32,
    /// Force on j, N (−force on i).
    pub force: V3,
    /// Torque on j, N·m: R_j·lever − the rolling torque on i.
    pub torque: V3,
}

/// Force and torque totals per particle, and the scratch of the deferred reactions.
#[derive(Debug, Default)]
pub struct ParticleLoads {
    /// Total contact force on each particle, N.
    pub force: Vec<V3>,
    /// Total contact torque on each particle, N·m.
    pub torque: Vec<V3>,
    /// Reactions of each force chunk's pairs on their second members, in pair order.
    pub(super) reactions: Vec<Vec<Reaction>>,
}

impl ParticleLoads {
    /// Size the totals for `n` particles and the reaction lists for `chunks` force chunks.
    pub(super) fn prepare(&mut self, n: usize, chunks: usize) {
        self.force.resize(n, [0.0; 3]);
        self.torque.resize(n, [0.0; 3]);
        self.reactions.resize_with(chunks, Vec::new);
    }

    /// Add the deferred reactions to the totals. Parallel over blocks of target particles
    /// (each block walks every list and keeps its own targets), so each particle still
    /// receives its reactions in chunk order, then pair order, whatever the thread count.
    pub(super) fn scatter(&mut self) {
        let n = self.force.len();
        if n == 0 {
            return;
        }
        let block = n.div_ceil(rayon::current_num_threads().max(1));
        let reactions = &self.reactions;
        self.force
            .par_chunks_mut(block)
            .zip(self.torque.par_chunks_mut(block))
            .enumerate()
            .for_each(|(b, (force, torque))| {
                let lo = b * block;
                for list in reactions {
                    for r in list {
                        let k = (r.j as usize).wrapping_sub(lo);
                        if k < force.len() {
                            force[k] = add(force[k], r.force);
                            torque[k] = add(torque[k], r.torque);
                        }
                    }
                }
            });
    }

    /// Reorder the totals with the particles (new index k holds old particle `order[k]`).
    pub fn permute(&mut self, order: &[u32]) {
        if self.force.len() == order.len() {
            self.force = order.iter().map(|&o| self.force[o as usize]).collect();
            self.torque = order.iter().map(|&o| self.torque[o as usize]).collect();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scatter_adds_each_reaction_to_its_target_once() {
        let mut l = ParticleLoads::default();
        l.prepare(5, 2);
        l.force[3] = [1.0, 0.0, 0.0];
        l.reactions[0].push(Reaction {
            j: 3,
            force: [0.5, 2.0, 0.0],
            torque: [0.0, 0.0, 1.0],
        });
        l.reactions[1].push(Reaction {
            j: 4,
            force: [0.0, 0.0, -3.0],
            torque: [7.0, 0.0, 0.0],
        });
        l.reactions[1].push(Reaction {
            j: 3,
            force: [0.25, 0.0, 0.0],
            torque: [0.0, 0.0, 2.0],
        });
        l.scatter();
        assert_eq!(l.force[3], [1.75, 2.0, 0.0]);
        assert_eq!(l.torque[3], [0.0, 0.0, 3.0]);
        assert_eq!(l.force[4], [0.0, 0.0, -3.0]);
        assert_eq!(l.torque[4], [7.0, 0.0, 0.0]);
        assert_eq!(l.force[0], [0.0; 3]);
    }
}
