//! The fixed row chunks of a pair kernel and the outputs each owns (the contact pass of
//! `forces`; the lubrication films run theirs in two phases, `paired_chunks`, and share the
//! `RowLoads` view): a chunk computes the pairs of `ROW_CHUNK` consecutive rows (the pairs
//! whose first member is one of its particles, a contiguous range of a list sorted by i), owns
//! those particles' load totals, defers the reactions on the second members to its own list
//! (`loads`) and returns its sums. The run is halved between two rayon tasks down to single
//! chunks: no per-step allocation, and each chunk's work and outputs are the same whichever
//! thread takes it.

use crate::sim::base::vec3::V3;
use crate::sim::neighbour::PairsMut;
use crate::sim::step::loads::{ParticleLoads, ReactionList};

/// Particles per chunk. Fixed: the summation order must not depend on the threads.
pub const ROW_CHUNK: usize = 256;

/// A run of consecutive chunks and the outputs they own: the pairs of their rows, their rows'
/// loads, reaction lists and sums.
pub struct ChunkTargets<'a, S> {
    first_chunk: usize,
    pairs: PairsMut<'a>,
    force: &'a mut [V3],
    torque: &'a mut [V3],
    reactions: &'a mut [ReactionList],
    partial: &'a mut [S],
    group_shift: u32,
}

/// Where one chunk's rows put their loads: the totals of rows `first..first + force.len()`
/// (its own and any others it may add to) and the reactions on the other second members.
pub struct RowLoads<'a> {
    pub first: usize,
    /// The chunk's own rows (`first..first + rows`); the totals may reach further
    /// (`paired_chunks`: the next chunk's rows too).
    pub rows: usize,
    pub force: &'a mut [V3],
    pub torque: &'a mut [V3],
    pub reactions: &'a mut ReactionList,
    /// Target group of particle j: `j >> group_shift` (see `loads`).
    pub group_shift: u32,
}

impl<'a, S> ChunkTargets<'a, S> {
    /// Every chunk of a list: its pairs, the load store (`prepare`d for the list's particles
    /// and `partial.len()` chunks) and one sum per chunk.
    pub fn all(
        pairs: PairsMut<'a>,
        loads: &'a mut ParticleLoads,
        partial: &'a mut [S],
    ) -> ChunkTargets<'a, S> {
        let ParticleLoads {
            force,
            torque,
            reactions,
            group_shift,
        } = loads;
        let reactions = (&mut reactions[..], *group_shift);
        ChunkTargets::onto(pairs, force, torque, reactions, partial)
    }

    /// Every chunk of a list whose rows' loads go to the totals `force`, `torque` (one per
    /// particle) and whose reactions go to `reactions` (one list per chunk, with the target
    /// groups' shift).
    pub fn onto(
        pairs: PairsMut<'a>,
        force: &'a mut [V3],
        torque: &'a mut [V3],
        reactions: (&'a mut [ReactionList], u32),
        partial: &'a mut [S],
    ) -> ChunkTargets<'a, S> {
        let (reactions, group_shift) = reactions;
        assert_eq!(
            reactions.len(),
            partial.len(),
            "one reaction list per chunk"
        );
        assert_eq!(force.len(), torque.len(), "a torque per force");
        ChunkTargets {
            first_chunk: 0,
            pairs,
            force,
            torque,
            reactions,
            partial,
            group_shift,
        }
    }

    /// The first `half` chunks and the rest.
    fn split(self, half: usize, rows: &[u32]) -> (ChunkTargets<'a, S>, ChunkTargets<'a, S>) {
        let (first_row, mid_row) = (
            self.first_chunk * ROW_CHUNK,
            (self.first_chunk + half) * ROW_CHUNK,
        );
        let (pairs_a, pairs_b) = self
            .pairs
            .split_at((rows[mid_row] - rows[first_row]) as usize);
        let (force_a, force_b) = self.force.split_at_mut(half * ROW_CHUNK);
        let (torque_a, torque_b) = self.torque.split_at_mut(half * ROW_CHUNK);
        let (reactions_a, reactions_b) = self.reactions.split_at_mut(half);
        let (partial_a, partial_b) = self.partial.split_at_mut(half);
        let a = ChunkTargets {
            first_chunk: self.first_chunk,
            pairs: pairs_a,
            force: force_a,
            torque: torque_a,
            reactions: reactions_a,
            partial: partial_a,
            group_shift: self.group_shift,
        };
        let b = ChunkTargets {
            first_chunk: self.first_chunk + half,
            pairs: pairs_b,
            force: force_b,
            torque: torque_b,
            reactions: reactions_b,
            partial: partial_b,
            group_shift: self.group_shift,
        };
        (a, b)
    }
}

/// Run `kernel` on every chunk of `t` (`rows` the list's row starts), each chunk's sum into
/// its slot of the partial sums.
#[inline(always)]
pub fn run_chunks<S: Send>(
    rows: &[u32],
    t: ChunkTargets<'_, S>,
    kernel: &(impl Fn(PairsMut<'_>, RowLoads<'_>) -> S + Sync),
) {
    let count = t.partial.len();
    if count == 0 {
        return;
    }
    if count == 1 {
        let out_rows = RowLoads {
            first: t.first_chunk * ROW_CHUNK,
            rows: t.force.len(),
            force: t.force,
            torque: t.torque,
            reactions: &mut t.reactions[0],
            group_shift: t.group_shift,
        };
        t.partial[0] = kernel(t.pairs, out_rows);
        return;
    }
    let (a, b) = t.split(count / 2, rows);
    rayon::join(
        || run_chunks(rows, a, kernel),
        || run_chunks(rows, b, kernel),
    );
}
