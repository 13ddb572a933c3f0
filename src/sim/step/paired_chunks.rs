//! Row chunks run in two phases, each chunk owning its own rows' load totals and the next
//! chunk's (the lubrication films, issue 22): the even chunks run side by side, then the odd
//! ones. A pair's second member j lies after its first (half lists), and with the particles in
//! cell order within about one layer of cells: when a chunk spans at least that many rows
//! (`rows_for_offsets`), nearly every j is one of the two chunks' rows, and its reaction is
//! added to its total at once instead of being stored, scattered and mispredicted (about half
//! of the films left their chunk of 256 rows, and the branch deciding it was a coin toss).
//! The rest, the pairs across the periodic wrap or farther ahead, are deferred to the chunk's
//! reaction list as in `row_chunks`.
//!
//! Determinism: a row's total receives, in this order, the reactions of the chunk before it
//! (first phase if that chunk is even, else the second), its own chunk's pairs in pair order,
//! then the deferred reactions in chunk order (`loads`): the same order whatever the threads.

use crate::sim::base::vec3::V3;
use crate::sim::neighbour::PairsMut;
use crate::sim::step::loads::ReactionList;
use crate::sim::step::row_chunks::{RowLoads, ROW_CHUNK};

/// Fewest rows per chunk.
const MIN_ROWS: usize = ROW_CHUNK;
/// Share of the pairs (save those across the wrap) whose second member must lie within one
/// chunk of rows after the first.
const NEAR_SHARE: f64 = 0.98;

/// Rows per chunk for a half list with second members `j` after the first members `i` (one
/// entry per pair): at least `NEAR_SHARE` of the pairs within half the rows of each other
/// have j − i below it, and the chunk count
/// is a multiple of four when there are rows enough, so that each phase has an even number of
/// chunks for two threads.
/// Depends on the list only, not on the threads.
pub fn rows_for_offsets(i: &[u32], j: &[u32], n: usize) -> usize {
    assert_eq!(i.len(), j.len(), "a second member per first");
    if n == 0 {
        return MIN_ROWS;
    }
    // Offsets in blocks of 64 rows, counted up to the share.
    const BLOCK: usize = 64;
    // Offsets past half the rows are the pairs across the periodic wrap of the slowest cell
    // axis (the first member in the first layers, the second in the last): no chunk size
    // brings them near, and they are left out of the share.
    let mut count = vec![0usize; n.div_ceil(2 * BLOCK) + 1];
    let mut near_pairs = 0usize;
    for (&a, &b) in i.iter().zip(j) {
        let off = (b as usize).saturating_sub(a as usize);
        if 2 * off < n {
            count[off / BLOCK] += 1;
            near_pairs += 1;
        }
    }
    let need = (NEAR_SHARE * near_pairs as f64).ceil() as usize;
    let (mut seen, mut blocks) = (0, 0);
    while blocks < count.len() && seen < need {
        seen += count[blocks];
        blocks += 1;
    }
    let near = (blocks * BLOCK).max(MIN_ROWS);
    // 4k chunks of at least `near` rows (fewer when the list has fewer than 4·near rows).
    let k = (n / (4 * near)).max(1);
    n.div_ceil(4 * k).max(near)
}

/// Every chunk of `rows_per_chunk` rows of a list (`rows` its row starts, `pairs` all its
/// pairs), in two phases: chunk c's kernel gets its own pairs and the totals of rows
/// `c·R .. (c + 2)·R` (`RowLoads::rows` = its own rows, the first R), its reaction list and
/// sum slot (`reactions.len() == partial.len()` = the chunk count).
#[allow(clippy::too_many_arguments)]
pub fn run_paired_chunks<S: Send>(
    rows: &[u32],
    mut pairs: PairsMut<'_>,
    force: &mut [V3],
    torque: &mut [V3],
    reactions: (&mut [ReactionList], u32),
    partial: &mut [S],
    rows_per_chunk: usize,
    kernel: &(impl Fn(PairsMut<'_>, RowLoads<'_>) -> S + Sync),
) {
    let (reactions, group_shift) = reactions;
    let n = force.len();
    let chunks = partial.len();
    assert!(rows_per_chunk > 0 && n.div_ceil(rows_per_chunk) == chunks);
    assert!(reactions.len() == chunks && torque.len() == n && rows.len() == n + 1);
    assert_eq!(
        pairs.len(),
        (rows[n] - rows[0]) as usize,
        "the list's pairs"
    );
    for parity in 0..2 {
        if parity >= chunks {
            break;
        }
        // The span from the phase's first chunk to the end.
        let start_row = parity * rows_per_chunk;
        let skip = (rows[start_row] - rows[0]) as usize;
        let (_, span_pairs) = pairs.reborrow().split_at(skip);
        let span = Span {
            rows_per_chunk,
            first_chunk: parity,
            end_chunk: chunks,
            pairs: span_pairs,
            force: &mut force[start_row..],
            torque: &mut torque[start_row..],
            reactions: &mut reactions[parity..],
            partial: &mut partial[parity..],
            group_shift,
        };
        span.run(rows, kernel);
    }
}

/// Chunks `first_chunk..end_chunk` of one phase (every other one runs, from the first), with
/// the pairs from the first chunk's first row on and the totals from its first row to the end
/// of the span.
struct Span<'a, S> {
    rows_per_chunk: usize,
    first_chunk: usize,
    end_chunk: usize,
    pairs: PairsMut<'a>,
    force: &'a mut [V3],
    torque: &'a mut [V3],
    reactions: &'a mut [ReactionList],
    partial: &'a mut [S],
    group_shift: u32,
}

impl<S: Send> Span<'_, S> {
    fn run(self, rows: &[u32], kernel: &(impl Fn(PairsMut<'_>, RowLoads<'_>) -> S + Sync)) {
        let r = self.rows_per_chunk;
        let running = (self.end_chunk - self.first_chunk).div_ceil(2);
        if running <= 1 {
            // One chunk: its own pairs, its rows and the next chunk's.
            let first_row = self.first_chunk * r;
            let own_end = ((self.first_chunk + 1) * r).min(first_row + self.force.len());
            let own = (rows[own_end] - rows[first_row]) as usize;
            let (mine, _) = self.pairs.split_at(own);
            let reach = (2 * r).min(self.force.len());
            let out = RowLoads {
                first: first_row,
                rows: own_end - first_row,
                force: &mut self.force[..reach],
                torque: &mut self.torque[..reach],
                reactions: &mut self.reactions[0],
                group_shift: self.group_shift,
            };
            self.partial[0] = kernel(mine, out);
            return;
        }
        // Halve at a chunk of this phase: the left half's last chunk reaches only its own
        // next chunk, the right half's first row.
        let half = 2 * (running / 2);
        let mid_chunk = self.first_chunk + half;
        let (mid_row, first_row) = (mid_chunk * r, self.first_chunk * r);
        let (pairs_a, pairs_b) = self
            .pairs
            .split_at((rows[mid_row] - rows[first_row]) as usize);
        let (force_a, force_b) = self.force.split_at_mut(mid_row - first_row);
        let (torque_a, torque_b) = self.torque.split_at_mut(mid_row - first_row);
        let (reactions_a, reactions_b) = self.reactions.split_at_mut(half);
        let (partial_a, partial_b) = self.partial.split_at_mut(half);
        let a = Span {
            rows_per_chunk: r,
            first_chunk: self.first_chunk,
            end_chunk: mid_chunk,
            pairs: pairs_a,
            force: force_a,
            torque: torque_a,
            reactions: reactions_a,
            partial: partial_a,
            group_shift: self.group_shift,
        };
        let b = Span {
            rows_per_chunk: r,
            first_chunk: mid_chunk,
            end_chunk: self.end_chunk,
            pairs: pairs_b,
            force: force_b,
            torque: torque_b,
            reactions: reactions_b,
            partial: partial_b,
            group_shift: self.group_shift,
        };
        rayon::join(|| a.run(rows, kernel), || b.run(rows, kernel));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::base::rng::Rng;
    use crate::sim::base::vec3::{add, sub};
    use crate::sim::contact::EffectiveMass;
    use crate::sim::step::loads::{ParticleLoads, Reaction};

    /// A half list of `n` rows sorted by i: pairs (i, j > i) mostly within `near` rows, some
    /// across the whole list (the wrap), each with a load vector.
    fn half_list(n: usize, near: usize, seed: u64) -> (Vec<u32>, Vec<u32>, Vec<u32>, Vec<V3>) {
        let mut rng = Rng::new(seed);
        let (mut rows, mut i, mut j, mut load) = (vec![0u32], Vec::new(), Vec::new(), Vec::new());
        for a in 0..n {
            for _ in 0..(rng.uniform() * 7.0) as usize {
                let far = rng.uniform() < 0.05;
                let off = 1 + (rng.uniform() * if far { n as f64 } else { near as f64 }) as usize;
                if a + off < n {
                    i.push(a as u32);
                    j.push((a + off) as u32);
                    load.push([rng.uniform() - 0.5, rng.uniform(), -rng.uniform()]);
                }
            }
            rows.push(i.len() as u32);
        }
        (rows, i, j, load)
    }

    /// The totals of every row, each pair adding its load to i and its opposite to j (at
    /// once when j is a row the chunk owns, else deferred), on `threads` threads.
    fn totals(
        rows: &[u32],
        i: &[u32],
        j: &[u32],
        load: &[V3],
        r: usize,
        threads: usize,
    ) -> Vec<V3> {
        let n = rows.len() - 1;
        let m = i.len();
        let (mut touching, mut xi, mut force, mut lever) = (
            vec![false; m],
            vec![[0.0; 3]; m],
            vec![[0.0; 3]; m],
            vec![[0.0; 3]; m],
        );
        let m_eff = vec![EffectiveMass::default(); m];
        let pairs = PairsMut {
            i,
            j,
            m_eff: &m_eff,
            touching: &mut touching,
            xi: &mut xi,
            force: &mut force,
            lever: &mut lever,
            roll: &mut [],
            normal: &mut [],
        };
        let chunks = n.div_ceil(r);
        let mut store = ParticleLoads::default();
        store.prepare_reactions(n, chunks);
        let (mut f, mut t) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
        let mut partial = vec![0usize; chunks];
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let reactions = (&mut store.reactions[..], store.group_shift);
            run_paired_chunks(
                rows,
                pairs,
                &mut f,
                &mut t,
                reactions,
                &mut partial,
                r,
                &|p, out| {
                    let base = rows[out.first] as usize;
                    out.reactions.items.clear();
                    for row in 0..out.rows {
                        let a = out.first + row;
                        for q in rows[a] as usize - base..rows[a + 1] as usize - base {
                            let (b, l) = (p.j[q] as usize, load[q + base]);
                            out.force[row] = add(out.force[row], l);
                            match b.checked_sub(out.first).filter(|&k| k < out.force.len()) {
                                Some(k) => out.force[k] = sub(out.force[k], l),
                                None => {
                                    out.reactions.items.push(Reaction {
                                        j: b as u32,
                                        force: sub([0.0; 3], l),
                                        torque: [0.0; 3],
                                    });
                                    out.reactions.groups |= 1 << (b >> out.group_shift);
                                }
                            }
                        }
                    }
                    out.rows
                },
            );
        });
        assert_eq!(partial.iter().sum::<usize>(), n, "every row in one chunk");
        store.scatter_onto(&mut f, &mut t);
        f
    }

    /// Every row's total is the sum of its pairs' loads on it (to rounding), whatever the
    /// chunk size, and the same bits on one, two or three threads.
    #[test]
    fn every_row_gets_each_of_its_loads_once_and_the_same_bits_on_any_threads() {
        let n = 3000;
        let (rows, i, j, load) = half_list(n, 200, 5);
        let mut serial = vec![[0.0; 3]; n];
        for q in 0..i.len() {
            let (a, b) = (i[q] as usize, j[q] as usize);
            serial[a] = add(serial[a], load[q]);
            serial[b] = sub(serial[b], load[q]);
        }
        for r in [rows_for_offsets(&i, &j, n), 100, 700, n] {
            let one = totals(&rows, &i, &j, &load, r, 1);
            for (got, want) in one.iter().zip(&serial) {
                for c in 0..3 {
                    assert!((got[c] - want[c]).abs() < 1e-12, "rows per chunk {r}");
                }
            }
            for threads in [2, 3] {
                let other = totals(&rows, &i, &j, &load, r, threads);
                assert!(
                    one.iter()
                        .zip(&other)
                        .all(|(a, b)| (0..3).all(|c| a[c].to_bits() == b[c].to_bits())),
                    "rows per chunk {r}, {threads} threads"
                );
            }
        }
    }

    /// 4k chunks of at least the rows that hold 98 % of the offsets (and never fewer than the
    /// minimum), whatever the list.
    #[test]
    fn the_chunks_hold_most_offsets_and_come_in_fours() {
        // 10 000 rows, offsets 0..600 uniformly, and 1 % far ones (the periodic wrap), which
        // would set the chunk at 98 % of all pairs.
        let n = 10_000;
        let (mut i, mut j) = (Vec::new(), Vec::new());
        for a in 0..n - 700 {
            for k in 0..6 {
                i.push(a as u32);
                j.push((a + 100 * k + (a % 97)) as u32);
            }
            if a % 100 == 0 {
                i.push(a as u32);
                j.push((n - 1) as u32);
            }
        }
        let r = rows_for_offsets(&i, &j, n);
        let chunks = n.div_ceil(r);
        assert_eq!(chunks % 4, 0, "{chunks} chunks of {r}");
        let unwrapped = i.iter().zip(&j).filter(|(a, b)| 2 * (**b - **a) < n as u32);
        let (all, near) = unwrapped.fold((0, 0), |(all, near), (a, b)| {
            (all + 1, near + (*b - *a < r as u32) as usize)
        });
        assert!(near as f64 >= NEAR_SHARE * all as f64, "{near} of {all}");
        assert!(all < i.len(), "the wrapped pairs are left out");
        // A small list gets chunks of the minimum rows; an empty one too.
        assert_eq!(rows_for_offsets(&[0, 1], &[1, 2], 3), MIN_ROWS);
        assert_eq!(rows_for_offsets(&[], &[], 0), MIN_ROWS);
    }
}
