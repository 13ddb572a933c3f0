//! A pair list in its checkpoint form: every slot with its pair named by global particle
//! ids, the rolling histories and the build count (`SavedPairs`), and the way back into a
//! `PairList` of the current local order. The contact list and every coupling that keeps a
//! list of its own (the lubrication films) save and restore themselves through this one
//! record, so the checkpoint's core never learns what a coupling keeps.

use crate::sim::neighbour::{PairList, PairSlot, RollSlot};
use crate::sim::state::world::World;
use serde::{Deserialize, Serialize};

/// A pair list between two steps, by global ids (see the module doc).
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct SavedPairs {
    /// Pair slots with `i`, `j` holding global particle ids.
    pub slots: Vec<PairSlot>,
    pub roll: Vec<RollSlot>,
    pub builds: u64,
}

impl SavedPairs {
    /// The slots of `list` with their pairs named by the global ids of `w`.
    pub fn of(list: &PairList, w: &World) -> SavedPairs {
        let slots = (0..list.len())
            .map(|p| {
                let s = list.slot(p);
                PairSlot {
                    i: w.id[s.i as usize],
                    j: w.id[s.j as usize],
                    ..s
                }
            })
            .collect();
        let roll = list
            .roll
            .iter()
            .map(|&torque| RollSlot { torque })
            .collect();
        SavedPairs {
            slots,
            roll,
            builds: list.builds,
        }
    }

    /// Fill `list` with these slots (pairs mapped from global ids through `local`, the local
    /// index of each id) and rebuild its row and column indexes; the saved pairs must be in
    /// the engine's order. One-line errors for a record that does not fit.
    pub fn install(
        self,
        list: &mut PairList,
        local: &[u32],
        inv_mass: &[f64],
    ) -> Result<(), String> {
        let SavedPairs {
            mut slots,
            roll,
            builds,
        } = self;
        let n = local.len();
        for p in slots.iter_mut() {
            let (i, j) = (local.get(p.i as usize), local.get(p.j as usize));
            match (i, j) {
                (Some(&i), Some(&j)) => (p.i, p.j) = (i, j),
                _ => return Err(format!("pair ({}, {}) names a missing particle", p.i, p.j)),
            }
        }
        let sorted = slots
            .windows(2)
            .all(|q| (q[0].i, q[0].j) < (q[1].i, q[1].j));
        if !sorted || slots.iter().any(|p| p.i >= p.j) {
            return Err("the pair list is not in the engine's (i < j, sorted) order".into());
        }
        if roll.len() != if list.rolling { slots.len() } else { 0 } {
            return Err("rolling histories do not match the pairs".into());
        }
        if inv_mass.len() != n {
            return Err("masses of another particle count".into());
        }
        list.restore_pairs(inv_mass, &slots, &roll);
        list.builds = builds;
        Ok(())
    }
}

/// The byte layout of every saved state: bincode with fixed-width little-endian integers
/// (f64 bit for bit), the checkpoint file's own payload layout.
pub fn state_codec() -> impl bincode::Options {
    use bincode::Options;
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
}
