//! The kernel of the lubrication films (issue 22), shaped like the dry contact pass
//! (`step::forces`): fixed row chunks (`step::row_chunks`), each walking its rows' listed
//! pairs testing distances only; each pair inside the cut-off waits in a batch of `LANES`
//! where the lubricated law runs lane by lane (`contact::lubricated_lanes`); the batch's
//! results are then stored in the pair slots (the Maxwell force, force, lever and rolling
//! torque, which checkpoints and re-sorts carry) and added in pair order to the chunk's row
//! totals (the force and torque on i), its deferred reactions (on j, scattered by
//! `loads::ParticleLoads::scatter`) and its sums. Every sum runs in pair order within a chunk
//! and in chunk order across chunks: the same bits on any number of threads.

use crate::sim::base::lanes::{get3, LANES};
use crate::sim::base::vec3::*;
use crate::sim::contact::lubricated_lanes::{
    respond_film_lanes, FilmInput, FilmLanes, FilmResponseLanes,
};
use crate::sim::contact::lubricated_pair::{LubricatedNormal, LubricationSums};
use crate::sim::neighbour::PairsMut;
use crate::sim::state::world::World;
use crate::sim::step::loads::Reaction;
use crate::sim::step::row_chunks::RowLoads;

/// What the kernel keeps of a pair while it waits in a batch.
#[derive(Clone, Copy, Default)]
struct FilmMeta {
    /// Local pair index and local row.
    q: usize,
    row: usize,
    j: u32,
    l: V3,
    r2: f64,
}

/// A chunk's outputs: the pair slots, its rows' loads and reactions, and its sums.
struct FilmOut<'a> {
    xi: &'a mut [V3],
    force: &'a mut [V3],
    lever: &'a mut [V3],
    roll: &'a mut [V3],
    row_force: &'a mut [V3],
    row_torque: &'a mut [V3],
    reactions: &'a mut Vec<Reaction>,
    groups: u64,
    group_shift: u32,
    sums: LubricationTotals,
}

impl FilmOut<'_> {
    /// Run the law on a batch whose first `filled` lanes are pairs and store their results in
    /// lane order (= pair order).
    #[inline(always)]
    fn drain<const MAXWELL: bool>(
        &mut self,
        law: &LubricatedNormal,
        batch: (&mut FilmLanes, &mut FilmResponseLanes),
        meta: &[FilmMeta; LANES],
        filled: usize,
        shear_rate: f64,
        dt: f64,
    ) {
        let (lanes, resp) = batch;
        if filled < LANES {
            lanes.pad(filled);
        }
        respond_film_lanes::<MAXWELL>(law, lanes, shear_rate, dt, resp);
        for (k, m) in meta.iter().enumerate().take(filled) {
            let (q, l) = (m.q, m.l);
            let (normal, shear) = (get3(&resp.normal, k), get3(&resp.shear, k));
            let f = add(normal, shear);
            self.xi[q] = normal;
            self.force[q] = f;
            self.lever[q] = get3(&resp.lever, k);
            self.roll[q] = get3(&resp.roll, k);
            self.row_force[m.row] = add(self.row_force[m.row], f);
            self.row_torque[m.row] = add(self.row_torque[m.row], get3(&resp.torque_i, k));
            self.reactions.push(Reaction {
                j: m.j,
                force: scale(f, -1.0),
                torque: get3(&resp.torque_j, k),
            });
            self.groups |= 1 << (m.j >> self.group_shift);
            let s = &mut self.sums;
            for a in 0..3 {
                for b in 0..3 {
                    s.split.normal_fl[a][b] += normal[a] * l[b];
                    s.split.shear_fl[a][b] += shear[a] * l[b];
                }
            }
            let (k_step, n_y) = (resp.k_step[k], resp.n_y[k]);
            s.stiffness_yy += k_step * n_y * n_y * l[1] * l[1];
            s.stiffness_iso += k_step * m.r2;
            s.pairs += 1.0;
        }
    }
}

/// One row chunk of the film list (`MAXWELL`: the visco-elastic normal element, else the
/// explicit dashpot): forces into the pair slots and `out`, the chunk's sums returned.
pub(crate) fn film_chunk<const MAXWELL: bool>(
    law: &LubricatedNormal,
    w: &World,
    rows: &[u32],
    pairs: PairsMut,
    out: RowLoads,
    dt: f64,
) -> LubricationTotals {
    let images = w.cell.images();
    let n_particles = w.len();
    let (pos, radius, vel, omega) = (&w.pos[..], &w.radius[..], &w.vel[..], &w.omega[..]);
    assert!(
        pos.len() == n_particles && vel.len() == n_particles && omega.len() == n_particles,
        "per-particle arrays of one world"
    );
    // h < cutoff·a with a = (R_i + R_j)/2 ⇔ |l| < (R_i + R_j)(1 + cutoff/2).
    let reach_factor = 1.0 + 0.5 * law.lubrication.cutoff;
    out.reactions.items.clear();
    out.reactions.items.reserve(pairs.len());
    let PairsMut {
        j: js,
        touching,
        xi,
        force,
        lever,
        roll,
        ..
    } = pairs;
    let m = js.len();
    assert!(
        touching.len() == m
            && xi.len() == m
            && force.len() == m
            && lever.len() == m
            && roll.len() == m,
        "the lubrication list keeps the torques"
    );
    let base = rows[out.first] as usize;
    let first = out.first;
    let n_rows = out.force.len();
    let mut o = FilmOut {
        xi,
        force,
        lever,
        roll,
        row_force: out.force,
        row_torque: out.torque,
        reactions: &mut out.reactions.items,
        groups: 0,
        group_shift: out.group_shift,
        sums: LubricationTotals::default(),
    };
    let mut lanes = FilmLanes::default();
    let mut resp = FilmResponseLanes::default();
    let mut meta = [FilmMeta::default(); LANES];
    let mut filled = 0usize;
    let shear_rate = w.shear_rate;
    for row in 0..n_rows {
        let i = first + row;
        assert!(i < n_particles);
        let (start, end) = (rows[i] as usize - base, rows[i + 1] as usize - base);
        assert!(start <= end && end <= m);
        o.row_force[row] = [0.0; 3];
        o.row_torque[row] = [0.0; 3];
        let (pos_i, ri, vel_i, wi) = (pos[i], radius[i], vel[i], omega[i]);
        for q in start..end {
            let j = js[q] as usize;
            let l = images.apply(sub(pos_i, pos[j]));
            let r2 = norm2(l);
            let rj = radius[j];
            let reach = (ri + rj) * reach_factor;
            if r2 >= reach * reach {
                // Outside the cut-off: clear the slot once.
                if o.xi[q] != [0.0; 3] || o.force[q] != [0.0; 3] {
                    o.xi[q] = [0.0; 3];
                    o.force[q] = [0.0; 3];
                    o.lever[q] = [0.0; 3];
                    o.roll[q] = [0.0; 3];
                    touching[q] = false;
                }
                continue;
            }
            lanes.set(
                filled,
                &FilmInput {
                    l,
                    r2,
                    ri,
                    rj,
                    dv: sub(vel_i, vel[j]),
                    wi,
                    wj: omega[j],
                    xi: o.xi[q],
                },
            );
            meta[filled] = FilmMeta {
                q,
                row,
                j: j as u32,
                l,
                r2,
            };
            filled += 1;
            if filled == LANES {
                o.drain::<MAXWELL>(law, (&mut lanes, &mut resp), &meta, filled, shear_rate, dt);
                filled = 0;
            }
        }
    }
    if filled > 0 {
        o.drain::<MAXWELL>(law, (&mut lanes, &mut resp), &meta, filled, shear_rate, dt);
    }
    let (groups, sums) = (o.groups, o.sums);
    out.reactions.groups = groups;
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
