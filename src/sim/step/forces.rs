//! The pair kernel: for every listed pair, the contact force and torques from the contact
//! law into the pair's slot, and the contact sums the measurement and the barostat need
//! (Love–Weber stress, contacts, overlaps, stiffness), reduced per fixed-size chunk of rows
//! so that the totals do not depend on the thread count; and the per-particle force and
//! torque totals (`loads`) that the integrator reads.
//!
//! A chunk walks its pairs testing distances only; each touching pair waits in a batch
//! (`pair_batch`) where the law runs on `LANES` contacts at once (one at a time for the laws
//! that look up per-species tables), and the batch's results are then stored and summed in
//! pair order, exactly as one pair at a time would.

use crate::sim::base::vec3::*;
use crate::sim::contact::ContactLaw;
use crate::sim::neighbour::{PairList, PairsMut};
use crate::sim::state::world::World;
use crate::sim::step::loads::{ParticleLoads, Reaction};
use crate::sim::step::pair_batch::{
    get3, lanes_of, respond_lanes, KinematicsLanes, PairInput, ResponseLanes, LANES,
};
use crate::sim::step::row_chunks::{run_chunks, ChunkTargets, RowLoads};

/// Particles per force chunk (`row_chunks`): a chunk computes the pairs of a contiguous range
/// of rows, owns the loads of its rows' first members and defers the reactions (see `loads`).
pub use crate::sim::step::row_chunks::ROW_CHUNK;

/// Contact sums over one chunk of pairs (and, once reduced, over the whole list).
#[derive(Clone, Copy, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct ContactSums {
    /// Σ f ⊗ l over touching pairs (f on i, l = r_i − r_j), N·m: compression positive.
    pub fl: [[f64; 3]; 3],
    /// Touching pairs, and those with a nonzero force.
    pub contacts: f64,
    /// Σ δ/(Ri + Rj) over touching pairs.
    pub overlap_ratio: f64,
    /// Σ kn n_y² l_y² (∂(Σ f_y l_y)/∂ε_yy at affine strain), N·m.
    pub stiffness_yy: f64,
    /// Σ kn |l|² (3 × ∂(Σ f·l /3)/∂ε at isotropic affine strain), N·m.
    pub stiffness_iso: f64,
    /// Elastic energy stored in the normal springs, J.
    pub elastic_energy: f64,
    /// Largest δ/(Ri + Rj) and the pair holding it.
    pub max_overlap_ratio: f64,
    pub max_overlap_pair: usize,
}

impl ContactSums {
    pub fn add(&mut self, o: &ContactSums) {
        for a in 0..3 {
            for b in 0..3 {
                self.fl[a][b] += o.fl[a][b];
            }
        }
        self.contacts += o.contacts;
        self.overlap_ratio += o.overlap_ratio;
        self.stiffness_yy += o.stiffness_yy;
        self.stiffness_iso += o.stiffness_iso;
        self.elastic_energy += o.elastic_energy;
        if o.max_overlap_ratio > self.max_overlap_ratio {
            self.max_overlap_ratio = o.max_overlap_ratio;
            self.max_overlap_pair = o.max_overlap_pair;
        }
    }
}

/// The contact pass of the step behind one object: the only part of the step compiled once
/// per contact law (`LawForces<L>` for each `L`); the rest of the step is compiled once.
pub trait ContactForces: Send + Sync {
    /// `pair_forces` with this law.
    fn pair_forces(
        &self,
        w: &World,
        list: &mut PairList,
        loads: &mut ParticleLoads,
        partial: &mut Vec<ContactSums>,
        dt: f64,
        full: bool,
    ) -> ContactSums;
}

/// A contact law as the step's contact pass.
pub struct LawForces<L: ContactLaw>(pub L);

impl<L: ContactLaw> ContactForces for LawForces<L> {
    fn pair_forces(
        &self,
        w: &World,
        list: &mut PairList,
        loads: &mut ParticleLoads,
        partial: &mut Vec<ContactSums>,
        dt: f64,
        full: bool,
    ) -> ContactSums {
        pair_forces(&self.0, w, list, loads, partial, dt, full)
    }
}

/// Compute every pair's force, the per-particle contact loads (into `loads`) and the contact
/// sums (reduced in chunk order into `total`). With `full` false only what the stress
/// controller and the blow-up check need is summed (the diagonal of Σ f ⊗ l, contacts,
/// stiffnesses, largest overlap); with `full` also the off-diagonal stress, the elastic
/// energy and the overlaps (for a sample).
pub fn pair_forces<L: ContactLaw>(
    law: &L,
    w: &World,
    list: &mut PairList,
    loads: &mut ParticleLoads,
    partial: &mut Vec<ContactSums>,
    dt: f64,
    full: bool,
) -> ContactSums {
    if full {
        pair_forces_with::<L, true>(law, w, list, loads, partial, dt)
    } else {
        pair_forces_with::<L, false>(law, w, list, loads, partial, dt)
    }
}

fn pair_forces_with<L: ContactLaw, const FULL: bool>(
    law: &L,
    w: &World,
    list: &mut PairList,
    loads: &mut ParticleLoads,
    partial: &mut Vec<ContactSums>,
    dt: f64,
) -> ContactSums {
    let n = w.len();
    let chunks = n.div_ceil(ROW_CHUNK);
    partial.resize(chunks, ContactSums::default());
    let (pairs, rows) = list.pairs_mut();
    assert!(rows.len() == n + 1 && (!L::ROLLING || pairs.roll.len() == pairs.len()));
    loads.prepare(n, chunks);
    let targets = ChunkTargets::all(pairs, loads, partial);
    run_chunks(rows, targets, &|pairs, out| {
        chunk::<L, FULL>(law, w, rows, pairs, out, dt)
    });
    loads.scatter();
    let mut total = ContactSums::default();
    for p in partial.iter() {
        total.add(p);
    }
    total
}

/// What the kernel keeps of a touching pair while it waits in a batch (the lane's geometry
/// for the contact sums, and where its outputs go).
#[derive(Clone, Copy, Default)]
struct LaneMeta {
    /// Local pair index and local row.
    q: usize,
    row: usize,
    j: u32,
    l: V3,
    r2: f64,
    rs: f64,
    ri: f64,
    rj: f64,
}

/// A chunk's outputs: the pair slots, its rows' loads and reactions, and its contact sums.
struct ChunkOut<'a> {
    touching: &'a mut [bool],
    xi: &'a mut [V3],
    force: &'a mut [V3],
    lever: &'a mut [V3],
    roll: &'a mut [V3],
    row_force: &'a mut [V3],
    row_torque: &'a mut [V3],
    spare: &'a mut [std::mem::MaybeUninit<Reaction>],
    n_reactions: usize,
    /// Groups of the reactions' targets, and the shift that gives a particle's group.
    groups: u64,
    group_shift: u32,
    sums: ContactSums,
    /// Global index of the chunk's first pair.
    base: usize,
    shear: f64,
}

impl ChunkOut<'_> {
    /// Run the law on the first `filled` lanes of a batch and store their results, in lane
    /// order (= pair order, so every sum is added in the same order as pair by pair).
    #[inline(always)]
    fn drain<L: ContactLaw, const FULL: bool>(
        &mut self,
        law: &L,
        dt: f64,
        kin: &mut KinematicsLanes,
        resp: &mut ResponseLanes,
        meta: &[LaneMeta; LANES],
        filled: usize,
    ) {
        if filled < lanes_of::<L>() {
            kin.pad(filled);
        }
        respond_lanes(law, kin, self.shear, dt, resp);
        for (k, m) in meta.iter().enumerate().take(filled) {
            let q = m.q;
            let (f, lever) = (get3(&resp.force, k), get3(&resp.lever, k));
            let m_roll = if L::ROLLING {
                get3(&resp.roll, k)
            } else {
                [0.0; 3]
            };
            self.xi[q] = get3(&resp.xi, k);
            if L::ROLLING {
                self.roll[q] = m_roll;
            }
            self.force[q] = f;
            self.lever[q] = lever;
            self.touching[q] = true;
            // Torques: R_i·lever + M on i, R_j·lever − M on j (M the rolling torque on i).
            self.row_force[m.row] = add(self.row_force[m.row], f);
            self.row_torque[m.row] = add(self.row_torque[m.row], axpy(m_roll, m.ri, lever));
            self.spare[self.n_reactions].write(Reaction {
                j: m.j,
                force: scale(f, -1.0),
                torque: sub(scale(lever, m.rj), m_roll),
            });
            self.n_reactions += 1;
            self.groups |= 1 << (m.j >> self.group_shift);
            let (l, sums) = (m.l, &mut self.sums);
            let (n_y, overlap) = (resp.n_y[k], resp.overlap[k]);
            if FULL {
                for a in 0..3 {
                    for b in 0..3 {
                        sums.fl[a][b] += f[a] * l[b];
                    }
                }
                sums.elastic_energy += resp.elastic_energy[k];
                sums.overlap_ratio += overlap / m.rs;
            } else {
                sums.fl[0][0] += f[0] * l[0];
                sums.fl[1][1] += f[1] * l[1];
                sums.fl[2][2] += f[2] * l[2];
            }
            let kn = resp.normal_stiffness[k];
            sums.stiffness_yy += kn * n_y * n_y * l[1] * l[1];
            sums.stiffness_iso += kn * m.r2;
            // The largest δ/(Ri + Rj): divide only when a new maximum is possible.
            if overlap > sums.max_overlap_ratio * m.rs {
                let ratio = overlap / m.rs;
                if ratio > sums.max_overlap_ratio {
                    sums.max_overlap_ratio = ratio;
                    sums.max_overlap_pair = self.base + q;
                }
            }
        }
    }
}

#[inline(always)]
fn chunk<L: ContactLaw, const FULL: bool>(
    law: &L,
    w: &World,
    rows: &[u32],
    pairs: PairsMut,
    out: RowLoads,
    dt: f64,
) -> ContactSums {
    let shear = w.shear_rate;
    let images = w.cell.images();
    let n_particles = w.len();
    let (pos, radius, vel, vel_pred, omega) = (
        &w.pos[..],
        &w.radius[..],
        &w.vel[..],
        &w.vel_pred[..],
        &w.omega[..],
    );
    assert!(
        radius.len() == n_particles
            && vel.len() == n_particles
            && vel_pred.len() == n_particles
            && omega.len() == n_particles
            && w.species.len() == n_particles
    );
    let species_of = &w.species[..];
    // The reactions are written into the list's spare capacity (one slot per pair of the
    // chunk at most, so the loop needs no growth check); it only grows after a list build.
    let list = &mut out.reactions.items;
    list.clear();
    list.reserve(pairs.len());
    let PairsMut {
        j: js,
        m_eff,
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
            && m_eff.len() == m
            && xi.len() == m
            && force.len() == m
            && lever.len() == m
            && (!L::ROLLING || roll.len() == m)
    );
    // The chunk's pairs are those of its rows: pair p of the list is local index p − base.
    let base = rows[out.first] as usize;
    let first = out.first;
    let n_rows = out.force.len();
    let mut o = ChunkOut {
        touching,
        xi,
        force,
        lever,
        roll,
        row_force: out.force,
        row_torque: out.torque,
        spare: list.spare_capacity_mut(),
        n_reactions: 0,
        groups: 0,
        group_shift: out.group_shift,
        sums: ContactSums::default(),
        base,
        shear,
    };
    let mut kin_lanes = KinematicsLanes::default();
    let mut resp_lanes = ResponseLanes::default();
    let mut meta = [LaneMeta::default(); LANES];
    let mut filled = 0usize;
    for row in 0..n_rows {
        let i = first + row;
        assert!(i < n_particles);
        let (start, end) = (rows[i] as usize - base, rows[i + 1] as usize - base);
        // One check per row: every local index of the row is below m (no per-pair check).
        assert!(start <= end && end <= m);
        o.row_force[row] = [0.0; 3];
        o.row_torque[row] = [0.0; 3];
        // What the row's pairs share about particle i.
        let (pos_i, ri, vel_i, vel_pred_i, wi) = (pos[i], radius[i], vel[i], vel_pred[i], omega[i]);
        for q in start..end {
            let j = js[q] as usize;
            assert!(j < n_particles);
            // SAFETY: j < n_particles, the common length of every per-particle array
            // (asserted above; one compare per pair against six indexed loads).
            let at = |v: &[V3], k: usize| unsafe { *v.get_unchecked(k) };
            let at1 = |v: &[f64], k: usize| unsafe { *v.get_unchecked(k) };
            let l = images.apply(sub(pos_i, at(pos, j)));
            let r2 = norm2(l);
            let rj = at1(radius, j);
            let rs = ri + rj;
            // Species only matter to a cohesive law or a mixture (a single-material dry
            // kernel never reads them).
            let species = if L::COHESIVE || L::SPECIES {
                // SAFETY: i, j < n_particles = species_of.len() (asserted above).
                unsafe { [*species_of.get_unchecked(i), *species_of.get_unchecked(j)] }
            } else {
                [0, 0]
            };
            // A cohesive bond (the pair interacted at the last step) survives separation up
            // to the law's reach; a dry law compiles this test away.
            let bonded = L::COHESIVE && o.touching[q] && {
                let reach = rs + law.bond_reach(species, ri * rj / rs);
                r2 < reach * reach
            };
            if r2 >= rs * rs && !bonded {
                // Not touching: clear the slot (once — most listed pairs stay apart for many
                // steps).
                if o.touching[q] {
                    o.xi[q] = [0.0; 3];
                    o.force[q] = [0.0; 3];
                    o.lever[q] = [0.0; 3];
                    if L::ROLLING {
                        o.roll[q] = [0.0; 3];
                    }
                    o.touching[q] = false;
                }
                continue;
            }
            let input = PairInput {
                l,
                r2,
                ri,
                rj,
                dv: sub(vel_i, at(vel, j)),
                dv_pred: sub(vel_pred_i, at(vel_pred, j)),
                wi,
                wj: at(omega, j),
                m_eff: m_eff[q],
                species,
                xi: o.xi[q],
                roll: if L::ROLLING { o.roll[q] } else { [0.0; 3] },
            };
            kin_lanes.set(filled, &input);
            meta[filled] = LaneMeta {
                q,
                row,
                j: j as u32,
                l,
                r2,
                rs,
                ri,
                rj,
            };
            filled += 1;
            if filled == lanes_of::<L>() {
                o.drain::<L, FULL>(law, dt, &mut kin_lanes, &mut resp_lanes, &meta, filled);
                filled = 0;
            }
        }
    }
    if filled > 0 {
        o.drain::<L, FULL>(law, dt, &mut kin_lanes, &mut resp_lanes, &meta, filled);
    }
    let (n_reactions, groups, mut sums) = (o.n_reactions, o.groups, o.sums);
    // SAFETY: slots 0..n_reactions of the spare capacity were written above.
    unsafe { list.set_len(n_reactions) };
    out.reactions.groups = groups;
    // One reaction per touching pair: their count is the number of contacts (exact in f64).
    sums.contacts = n_reactions as f64;
    sums
}
