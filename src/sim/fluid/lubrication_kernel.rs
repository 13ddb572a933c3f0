//! The kernel of the lubrication films (issue 22), shaped like the dry contact pass
//! (`step::forces`): row chunks, each walking its rows' listed pairs testing distances only,
//! without a branch on the cut-off (`film_chunk`); each pair inside the cut-off waits in a
//! batch of `FILM_LANES` where the lubricated law runs lane by lane
//! (`contact::lubricated_lanes`), which also adds the batch's stress and stiffness sums to
//! per-lane totals (all of Σ f ⊗ l on a measured step, its diagonal otherwise); the batch's
//! Maxwell forces along n are then stored in the list's `normal` (the per-pair state:
//! checkpoints and re-sorts carry it; the walk moves each listed pair's force into its lane and
//! zeroes the slot, so that a pair outside the cut-off is left without history and one kept
//! has its slot rewritten, with no flag to read or keep per pair: zero force is no history)
//! and its loads added in pair order to the row totals the chunk owns: the force and torque
//! on i, and those on j too when j is one of those rows, else a deferred reaction (scattered
//! by `loads::ParticleLoads::scatter_onto` after every chunk). The stage runs the chunks in
//! two phases (`step::paired_chunks`), so a chunk owns its own rows and the next chunk's,
//! which hold nearly every j (all but 2–4 % of the films, those across the periodic wrap);
//! each row's sum runs in the same order on any number of threads, the lanes' sums are added
//! in lane order at the chunk's end and the chunks' in chunk order: the same bits on any
//! number of threads.

use crate::sim::base::lanes::get3;
use crate::sim::base::vec3::*;
use crate::sim::contact::lubricated_lanes::{
    respond_film_lanes, FilmConstants, FilmLanes, FilmResponseLanes, FilmSumLanes, FILM_LANES,
};
use crate::sim::contact::lubricated_pair::{LubricatedNormal, LubricationSums};
use crate::sim::neighbour::PairsMut;
use crate::sim::state::world::World;
use crate::sim::step::loads::Reaction;
use crate::sim::step::row_chunks::RowLoads;

/// What the kernel keeps of a pair while it waits in a batch: its local pair index, local
/// row and second member, each checked by the walk (so that the batch indexes with them
/// unchecked); its branch vector, second radius and Maxwell force are already in the batch's
/// lanes.
#[derive(Clone, Copy, Default)]
struct FilmMeta {
    q: u32,
    row: u32,
    j: u32,
}

/// A batch of pairs waiting for the law: its lanes, their results and what the kernel keeps
/// of each (the count of lanes kept so far is a local of the walk, in a register).
#[derive(Default)]
struct Batch {
    lanes: FilmLanes,
    resp: FilmResponseLanes,
    meta: [FilmMeta; FILM_LANES],
}

/// What a batch gathers for its kept lanes: the radii and the motion.
struct Motion<'a> {
    radius: &'a [f64],
    vel: &'a [V3],
    omega: &'a [V3],
    /// The chunk's first row (particle index of local row 0).
    first: usize,
}

/// A chunk's outputs: the pairs' Maxwell forces, its rows' loads and reactions (written into
/// the list's spare capacity, one slot per pair of the chunk at most), and its sums per lane.
struct FilmOut<'a> {
    /// The pairs' Maxwell forces along n (the list's `normal`).
    normal: &'a mut [f64],
    row_force: &'a mut [V3],
    row_torque: &'a mut [V3],
    spare: &'a mut [std::mem::MaybeUninit<Reaction>],
    n_reactions: usize,
    groups: u64,
    group_shift: u32,
    sums: FilmSumLanes,
}

impl FilmOut<'_> {
    /// Gather the motion of the first `filled` lanes of the batch (their geometry and Maxwell
    /// forces are staged), run the law and store the results in lane order (= pair order).
    #[inline(always)]
    fn drain<const MAXWELL: bool, const FULL: bool>(
        &mut self,
        c: &FilmConstants,
        batch: &mut Batch,
        filled: usize,
        motion: &Motion<'_>,
        shear_rate: f64,
    ) {
        let Batch { lanes, resp, meta } = batch;
        let Motion {
            radius,
            vel,
            omega,
            first,
        } = *motion;
        for (k, m) in meta.iter().enumerate().take(filled) {
            let (i, j) = (first + m.row as usize, m.j as usize);
            // SAFETY: the walk checked i, j < n_particles before it kept the lane.
            unsafe {
                lanes.set_motion(
                    k,
                    *radius.get_unchecked(i),
                    sub(*vel.get_unchecked(i), *vel.get_unchecked(j)),
                    *omega.get_unchecked(i),
                    *omega.get_unchecked(j),
                );
            }
        }
        if filled < FILM_LANES {
            lanes.pad(filled);
        }
        respond_film_lanes::<MAXWELL, FULL>(c, lanes, filled, shear_rate, resp, &mut self.sums);
        let n_rows = self.row_force.len();
        for (k, m) in meta.iter().enumerate().take(filled) {
            let (q, row) = (m.q as usize, m.row as usize);
            let (f, torque_i, torque_j) = (
                get3(&resp.force, k),
                get3(&resp.torque_i, k),
                get3(&resp.torque_j, k),
            );
            // SAFETY: the walk checked q < m and row < n_rows before it kept the lane.
            unsafe {
                *self.normal.get_unchecked_mut(q) = resp.normal[k];
                let rf = self.row_force.get_unchecked_mut(row);
                *rf = add(*rf, f);
                let rt = self.row_torque.get_unchecked_mut(row);
                *rt = add(*rt, torque_i);
            }
            let j = m.j;
            // j among the rows the chunk owns (nearly always): its total takes the reaction now
            // (−f: the same bits as adding −f), instead of a 56-byte store and its scatter.
            let local = (j as usize).wrapping_sub(first);
            if local < n_rows {
                self.row_force[local] = sub(self.row_force[local], f);
                self.row_torque[local] = add(self.row_torque[local], torque_j);
            } else {
                self.spare[self.n_reactions].write(Reaction {
                    j,
                    force: scale(f, -1.0),
                    torque: torque_j,
                });
                self.n_reactions += 1;
                self.groups |= 1 << (j >> self.group_shift);
            }
        }
    }
}

/// One row chunk of the film list (`MAXWELL`: the visco-elastic normal element, else the
/// explicit dashpot; `FULL`: all of Σ f ⊗ l, else its diagonal): forces into the pair slots,
/// loads added to the row totals of `out` (which hold the particles' other loads, or zero)
/// — both members' when both are its rows — and the other reactions into its list, the
/// chunk's sums returned.
///
/// The walk does not branch on the cut-off: whether a pair is inside it is as good as random
/// to the branch predictor, and the mispredictions cost more than the walk itself. Every
/// pair's geometry and Maxwell force are staged in the next free lane (its slot zeroed), and
/// the lane is kept (`filled` advanced) only if the pair is inside; the motion is gathered for
/// the kept lanes when the batch is full.
pub(crate) fn film_chunk<const MAXWELL: bool, const FULL: bool>(
    law: &LubricatedNormal,
    w: &World,
    rows: &[u32],
    pairs: PairsMut,
    out: RowLoads,
    dt: f64,
) -> LubricationTotals {
    let images = w.cell.images();
    let n_particles = w.len();
    let (pos, radius) = (&w.pos[..], &w.radius[..]);
    assert!(
        pos.len() == n_particles
            && radius.len() == n_particles
            && w.vel.len() == n_particles
            && w.omega.len() == n_particles,
        "per-particle arrays of one world"
    );
    // h < cutoff·a with a = (R_i + R_j)/2 ⇔ |l| < (R_i + R_j)(1 + cutoff/2).
    let reach_factor = 1.0 + 0.5 * law.lubrication.cutoff;
    let c = FilmConstants::of(law, dt);
    let list = &mut out.reactions.items;
    list.clear();
    list.reserve(pairs.len());
    let PairsMut { j: js, normal, .. } = pairs;
    let m = js.len();
    assert_eq!(normal.len(), m, "a Maxwell force per listed pair");
    assert!(m <= u32::MAX as usize, "local pair indices fit in u32");
    let base = rows[out.first] as usize;
    let first = out.first;
    let n_rows = out.rows;
    assert!(
        n_rows <= out.force.len() && out.torque.len() == out.force.len(),
        "totals for the chunk's own rows"
    );
    let motion = Motion {
        radius,
        vel: &w.vel,
        omega: &w.omega,
        first,
    };
    let mut o = FilmOut {
        normal,
        row_force: out.force,
        row_torque: out.torque,
        spare: list.spare_capacity_mut(),
        n_reactions: 0,
        groups: 0,
        group_shift: out.group_shift,
        sums: FilmSumLanes::default(),
    };
    let mut batch = Batch::default();
    let mut filled = 0usize;
    let shear_rate = w.shear_rate;
    for row in 0..n_rows {
        let i = first + row;
        assert!(i < n_particles);
        let (start, end) = (rows[i] as usize - base, rows[i + 1] as usize - base);
        // One check per row: every local index of the row is below m (no per-pair check).
        assert!(start <= end && end <= m);
        let (pos_i, ri) = (pos[i], radius[i]);
        for q in start..end {
            let j = js[q] as usize;
            assert!(j < n_particles);
            // SAFETY: j < n_particles, the common length of the per-particle arrays (asserted
            // above; one compare per pair against the indexed loads).
            let l = images.apply(sub(pos_i, unsafe { *pos.get_unchecked(j) }));
            let r2 = norm2(l);
            // SAFETY: as above.
            let rj = unsafe { *radius.get_unchecked(j) };
            let reach = (ri + rj) * reach_factor;
            let inside = r2 < reach * reach;
            let k = filled;
            // The stored force goes into the lane and its slot is zeroed: a pair kept has its
            // slot rewritten by the batch, one outside the cut-off has no history.
            let f_prev = o.normal[q];
            o.normal[q] = 0.0;
            batch.lanes.set_geometry(k, l, r2, rj, f_prev);
            batch.meta[k] = FilmMeta {
                q: q as u32,
                row: row as u32,
                j: j as u32,
            };
            filled += inside as usize;
            if filled == FILM_LANES {
                o.drain::<MAXWELL, FULL>(&c, &mut batch, filled, &motion, shear_rate);
                filled = 0;
            }
        }
    }
    if filled > 0 {
        o.drain::<MAXWELL, FULL>(&c, &mut batch, filled, &motion, shear_rate);
    }
    let n_reactions = o.n_reactions;
    let (groups, lane_sums) = (o.groups, o.sums);
    // SAFETY: the first n_reactions slots of the spare capacity were written above.
    unsafe { list.set_len(n_reactions) };
    out.reactions.groups = groups;
    let mut sums = LubricationTotals::default();
    let (yy, iso, count) = lane_sums.reduce(&mut sums.split);
    sums.stiffness_yy = yy;
    sums.stiffness_iso = iso;
    sums.pairs = count;
    sums
}

/// Lubrication sums of one chunk of pairs (and, reduced, of the whole list).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LubricationTotals {
    /// Σ f ⊗ l of the normal and the shear lubrication forces, N·m (compression positive).
    pub split: LubricationSums,
    /// Σ k_step n_y² l_y² and Σ k_step |l|² with k_step = ∂f/∂δ over one step of the normal
    /// element, N·m: what the barostat adds to the contact stiffness, so that its loop gain
    /// stays below one step when the film stress answers a dilation (see `step_stiffness`).
    pub stiffness_yy: f64,
    pub stiffness_iso: f64,
    /// Pairs inside the cut-off.
    pub pairs: f64,
}

impl LubricationTotals {
    pub fn add(&mut self, o: &LubricationTotals) {
        self.split.add(&o.split);
        self.stiffness_yy += o.stiffness_yy;
        self.stiffness_iso += o.stiffness_iso;
        self.pairs += o.pairs;
    }

    /// Σ f ⊗ l of all lubrication forces (normal + shear), N·m.
    pub fn fl(&self) -> [[f64; 3]; 3] {
        let mut s = self.split.normal_fl;
        for a in 0..3 {
            for b in 0..3 {
                s[a][b] += self.split.shear_fl[a][b];
            }
        }
        s
    }
}
