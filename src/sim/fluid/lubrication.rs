//! The lubrication stage of a suspension step (issue 6): a second half pair list (a
//! `PairList` whose reach is the lubrication cut-off plus the Verlet skin, so it also holds
//! the non-touching near neighbours; thinned after each build to the pairs that can enter
//! the cut-off before the next, `keeps`), the per-pair Maxwell history of the normal force
//! (seed 000 eqs. 10–11, `contact::maxwell`), and the kernel that evaluates the normal and
//! tangential lubrication forces and the rolling/twisting torques of every pair with surface
//! gap h < cutoff·a (`lubrication_kernel`, the law lane by lane `contact::lubricated_lanes`),
//! in parallel with the contact list.
//!
//! It is a `Coupling` of the step (`coupling`): the step calls it after each contact-list
//! build and before each re-sort, and asks it for its loads, stress parts and time-step
//! bounds; its state goes into checkpoints through `save`/`restore`.
//!
//! The kernel sums the per-particle loads as the dry contact pass does (row totals on i,
//! deferred reactions on j, `step::loads`), except that its chunks run in two phases
//! (`step::paired_chunks`, rows per chunk from the list's index offsets at each build): a j
//! among the rows of the chunk or of the next one takes its reaction at once, straight onto
//! the step's coupling loads (no store of its own to clear and add). The list is a
//! `PairList` keeping a scalar history per pair (`normal`: the Maxwell force f along n, on i,
//! positive apart; a scalar because the element acts along the line of centres, so it does
//! not flip when i and j swap), zero where the pair was outside the cut-off at the last
//! evaluation (zero force is no history: the kernel keeps no `touching` flags, which are set
//! from the forces where a record or a rebuild reads them); the loads need no per-pair output
//! (`xi`, `force`, `lever` and `roll` stay zero). The history is carried across rebuilds and
//! re-sorts keyed by the global particle ids (a sorted merge), so this stage never touches the
//! contact list's own carry-over.
//!
//! Stress parts (seed 000 eq. 13, sheet §2): Σ f ⊗ l of the normal and of the shear
//! lubrication forces, reduced per fixed chunk of rows (deterministic whatever the threads).

use super::lubrication_kernel::film_chunk;
pub use super::lubrication_kernel::LubricationTotals;
use crate::sim::base::params::{ElasticModel, NormalLubricationScheme, SimParams};
use crate::sim::base::vec3::*;
use crate::sim::contact::lubricated_pair::LubricatedNormal;
use crate::sim::contact::lubrication::Lubrication;
use crate::sim::contact::maxwell::MaxwellNormal;
use crate::sim::neighbour::saved::{state_codec, SavedPairs};
use crate::sim::neighbour::PairList;
use crate::sim::state::world::World;
use crate::sim::step::coupling::{
    lightest_sphere, Coupling, CouplingStress, LoadsMut, COUPLING_DT_SAFETY,
};
use crate::sim::step::loads::ParticleLoads;
use crate::sim::step::paired_chunks::{rows_for_offsets, run_paired_chunks};
use bincode::Options;
use rayon::prelude::*;

/// A lubricated pair carried across a rebuild, by global ids (lo < hi): the Maxwell force
/// along n, the same whichever member is i.
#[derive(Clone, Copy, Debug)]
struct CarriedFilm {
    key: u64,
    normal: f64,
}

#[inline(always)]
fn id_key(a: u32, b: u32) -> u64 {
    let (lo, hi) = if a < b { (a, b) } else { (b, a) };
    ((lo as u64) << 32) | hi as u64
}

/// The lubrication list, its history and its last sums.
pub struct LubricationStage {
    pub list: PairList,
    pub law: LubricatedNormal,
    pub scheme: NormalLubricationScheme,
    /// Listing distance beyond the cut-off (the contact list's Verlet skin), m.
    pub margin: f64,
    partial: Vec<LubricationTotals>,
    /// The kernel's reactions, and the per-particle lubrication loads of the last `forces`
    /// evaluation (empty after the step's `add_loads`, which adds them onto the step's).
    loads: ParticleLoads,
    carried: Vec<CarriedFilm>,
    /// `carried` holds the history of the current pairs (saved before a re-sort).
    saved: bool,
    /// Sums of the last evaluation.
    pub totals: LubricationTotals,
    /// Grain density ρs, kg/m³ (the mass of the lightest sphere in the time-step bound).
    pub density: f64,
    /// The list's reach 2 R_max + its skin, m, once computed after a build (the radii change
    /// only through an invalidation, which rebuilds): the per-step margin check reads it.
    reach: Option<f64>,
    /// Rows per chunk of the kernel, once computed for the current list (`paired_chunks`).
    chunk_rows: Option<usize>,
}

/// The stage between two steps, as a checkpoint stores it (see `sim::checkpoint`): the
/// film list by global ids, each pair's Maxwell force along n (in the list's order) and the
/// last sums.
#[derive(serde::Serialize, serde::Deserialize)]
struct SavedStage {
    pairs: SavedPairs,
    normal: Vec<f64>,
    totals: LubricationTotals,
}

impl LubricationStage {
    /// A stage for radii up to `r_max` and grains of density `density`, listing pairs with
    /// h < cutoff·a + `margin`.
    pub fn new(
        law: LubricatedNormal,
        scheme: NormalLubricationScheme,
        r_max: f64,
        margin: f64,
        density: f64,
    ) -> LubricationStage {
        LubricationStage {
            list: PairList::new(law.lubrication.cutoff * r_max + margin, true)
                .keeping_normal_history(),
            law,
            scheme,
            margin,
            partial: Vec::new(),
            loads: ParticleLoads::default(),
            carried: Vec::new(),
            saved: false,
            totals: LubricationTotals::default(),
            density,
            reach: None,
            chunk_rows: None,
        }
    }

    /// Keep the Maxwell forces of the current pairs by global ids (call before the world is
    /// re-sorted or the list rebuilt).
    pub fn save_history(&mut self, w: &World) {
        if self.saved {
            return;
        }
        self.saved = true;
        self.carried.clear();
        let list = &self.list;
        for p in 0..list.len() {
            if list.normal[p] == 0.0 {
                continue;
            }
            self.carried.push(CarriedFilm {
                key: id_key(w.id[list.i[p] as usize], w.id[list.j[p] as usize]),
                normal: list.normal[p],
            });
        }
        self.carried.sort_unstable_by_key(|c| c.key);
    }

    /// Rebuild the list for the current positions (only the pairs that can enter the
    /// cut-off before the next build, `keeps`) and restore the saved Maxwell forces.
    pub fn build(&mut self, w: &World) {
        self.save_history(w);
        // The history is carried here by global ids: the list's own carry-over (its touching
        // pairs by local indices, stale after a re-sort of the world) must find nothing.
        self.list.touching.fill(false);
        self.list.build(w);
        let keep_factor = 1.0 + 0.5 * self.law.lubrication.cutoff;
        let (pos, radius, images, margin) = (&w.pos, &w.radius, w.cell.images(), self.margin);
        self.list.retain(w.len(), |_, i, j| {
            let l = images.apply(sub(pos[i], pos[j]));
            keeps(norm2(l), (radius[i] + radius[j]) * keep_factor, margin)
        });
        self.reach = Some(self.list.reach(w));
        self.chunk_rows = None;
        if !self.carried.is_empty() {
            let list = &mut self.list;
            for p in 0..list.len() {
                let key = id_key(w.id[list.i[p] as usize], w.id[list.j[p] as usize]);
                if let Ok(k) = self.carried.binary_search_by_key(&key, |c| c.key) {
                    list.normal[p] = self.carried[k].normal;
                    list.touching[p] = true;
                }
            }
        }
        self.carried.clear();
        self.saved = false;
    }

    /// Evaluate every listed pair: the Maxwell forces into `normal`, the loads into the stage's
    /// own store (read by `add_pair_loads`), the sums into `totals` (all of them).
    pub fn forces(&mut self, w: &World, dt: f64) {
        let n = w.len();
        let (mut force, mut torque) = (
            std::mem::take(&mut self.loads.force),
            std::mem::take(&mut self.loads.torque),
        );
        for v in [&mut force, &mut torque] {
            v.clear();
            v.resize(n, [0.0; 3]);
        }
        let own = LoadsMut {
            force: &mut force,
            torque: &mut torque,
        };
        self.add_forces(w, dt, true, own);
        (self.loads.force, self.loads.torque) = (force, torque);
    }

    /// Evaluate every listed pair: the Maxwell forces into `normal`, each particle's lubrication
    /// force and torque added to `loads` (in a fixed order: its chunk's pairs in pair order,
    /// then the other chunks' reactions in chunk order), the sums into `totals` — all of Σ f ⊗ l only if `full` (a
    /// measured step), else only its diagonal (what the stress controllers read) and the
    /// stiffnesses, as the contact pass.
    pub fn add_forces(&mut self, w: &World, dt: f64, full: bool, loads: LoadsMut<'_>) {
        use NormalLubricationScheme::{Explicit, Maxwell};
        match (self.scheme, full) {
            (Maxwell, true) => self.add_forces_with::<true, true>(w, dt, loads),
            (Maxwell, false) => self.add_forces_with::<true, false>(w, dt, loads),
            (Explicit, true) => self.add_forces_with::<false, true>(w, dt, loads),
            (Explicit, false) => self.add_forces_with::<false, false>(w, dt, loads),
        }
    }

    fn add_forces_with<const MAXWELL: bool, const FULL: bool>(
        &mut self,
        w: &World,
        dt: f64,
        loads: LoadsMut<'_>,
    ) {
        let n = w.len();
        assert_eq!(loads.force.len(), n, "loads of this world");
        let rows_per_chunk = *self
            .chunk_rows
            .get_or_insert_with(|| rows_for_offsets(&self.list.i, &self.list.j, n));
        let chunks = n.div_ceil(rows_per_chunk);
        self.partial.resize(chunks, LubricationTotals::default());
        self.loads.prepare_reactions(n, chunks);
        let law = &self.law;
        let (pairs, rows) = self.list.pairs_mut();
        assert_eq!(rows.len(), n + 1, "a film list of this world");
        let (force, torque) = (loads.force, loads.torque);
        let reactions = (&mut self.loads.reactions[..], self.loads.group_shift);
        run_paired_chunks(
            rows,
            pairs,
            &mut *force,
            &mut *torque,
            reactions,
            &mut self.partial,
            rows_per_chunk,
            &|pairs, out| film_chunk::<MAXWELL, FULL>(law, w, rows, pairs, out, dt),
        );
        self.loads.scatter_onto(force, torque);
        let mut total = LubricationTotals::default();
        for p in &self.partial {
            total.add(p);
        }
        self.totals = total;
    }

    /// Rows per chunk of the kernel for the current list (`paired_chunks`), and the films of
    /// the last evaluation whose reaction on j was deferred (j beyond the rows its chunk owns).
    pub fn chunking(&self) -> (Option<usize>, usize) {
        let deferred = self.loads.reactions.iter().map(|r| r.items.len()).sum();
        (self.chunk_rows, deferred)
    }

    /// Add each particle's lubrication force and torque of the last `forces` evaluation to
    /// `loads`.
    pub fn add_pair_loads(&self, w: &World, loads: LoadsMut<'_>) {
        assert!(
            loads.force.len() == w.len() && self.loads.force.len() == w.len(),
            "lubrication loads of this world"
        );
        loads
            .force
            .par_iter_mut()
            .zip(loads.torque.par_iter_mut())
            .zip(
                self.loads
                    .force
                    .par_iter()
                    .zip(self.loads.torque.par_iter()),
            )
            .with_min_len(LOAD_MIN_LEN)
            .for_each(|((f, t), (fl, tl))| {
                *f = add(*f, *fl);
                *t = add(*t, *tl);
            });
    }
}

impl Coupling for LubricationStage {
    fn name(&self) -> &'static str {
        "lubrication"
    }

    /// The network bound of the lightest sphere's explicit terms (sheet §1.7 per pair,
    /// `LUBRICATED_NEIGHBOURS_AT_FLOOR` pairs at the floor: the damping matrix is Σ_p P_p,
    /// ‖·‖ ≤ Z max‖P_p‖). The normal dashpot ν(h)·vn counts only under the explicit update
    /// (rate 2/(2m*/ν(εa)), sheet §1.7); the Maxwell update integrates it exactly.
    fn explicit_rate(&self, w: &World) -> f64 {
        let (r, m) = lightest_sphere(w, self.density);
        let lim = self.law.lubrication.explicit_limits(r, r, m, m);
        // Each limit is 2/rate; the rates of the explicit terms of one pair add up.
        let mut pair_rate = 2.0 / lim.tangential + 2.0 / lim.rolling + 2.0 / lim.twisting;
        if self.scheme == NormalLubricationScheme::Explicit {
            pair_rate += 2.0 / lim.normal;
        }
        LUBRICATED_NEIGHBOURS_AT_FLOOR * pair_rate
    }

    fn explicit_terms(&self) -> &'static str {
        match self.scheme {
            NormalLubricationScheme::Explicit => {
                "lubrication resistances (normal, tangential, rolling, twisting) of the lightest pair"
            }
            NormalLubricationScheme::Maxwell => {
                "lubrication resistances (tangential, rolling, twisting) of the lightest pair"
            }
        }
    }

    fn timestep_limit_reason(&self) -> &'static str {
        "the Maxwell spring of the lubricated normal law (2 √(m*/k_n))"
    }

    /// The Maxwell spring's own explicit bound 2√(m*/k_n) for the lightest pair.
    fn timestep_limit(&self, w: &World) -> f64 {
        let (_, m) = lightest_sphere(w, self.density);
        COUPLING_DT_SAFETY * self.law.maxwell.spring_dt_limit(0.5 * m)
    }

    fn before_resort(&mut self, w: &World) {
        self.save_history(w);
    }

    fn after_rebuild(&mut self, w: &World) {
        self.build(w);
    }

    /// A pair may have crossed the margin.
    fn needs_rebuild(&self, w: &World, max_disp: f64, affine: f64) -> bool {
        let reach = self.reach.unwrap_or_else(|| self.list.reach(w));
        2.0 * max_disp + affine * reach > self.margin
    }

    fn add_loads(&mut self, w: &World, dt: f64, measure: bool, loads: LoadsMut<'_>) {
        self.add_forces(w, dt, measure, loads);
    }

    fn stress(&self) -> CouplingStress {
        CouplingStress {
            lub_normal: self.totals.split.normal_fl,
            lub_shear: self.totals.split.shear_fl,
            stiffness_yy: self.totals.stiffness_yy,
            stiffness_iso: self.totals.stiffness_iso,
            ..Default::default()
        }
    }

    fn pairs(&self) -> usize {
        self.totals.pairs as usize
    }

    /// Every slot of the film list by global ids, its build count, the pairs' Maxwell forces
    /// and the sums of its last evaluation (the barostat reads them at the next step).
    fn save(&self, w: &World) -> Vec<u8> {
        let mut pairs = SavedPairs::of(&self.list, w);
        // The kernel keeps no flags: a pair has a history where its force is nonzero.
        for (slot, f) in pairs.slots.iter_mut().zip(&self.list.normal) {
            slot.touching = *f != 0.0;
        }
        let saved = SavedStage {
            pairs,
            normal: self.list.normal.clone(),
            totals: self.totals,
        };
        // Plain numbers into memory: bincode fails only on maps and size limits, neither here.
        state_codec()
            .serialize(&saved)
            .expect("the lubrication films encode")
    }

    fn restore(&mut self, bytes: &[u8], local: &[u32], inv_mass: &[f64]) -> Result<(), String> {
        let saved: SavedStage = state_codec()
            .deserialize(bytes)
            .map_err(|e| format!("lubrication films do not decode: {e}"))?;
        if saved.normal.len() != saved.pairs.slots.len() {
            return Err(format!(
                "lubrication films: {} Maxwell forces for {} pairs",
                saved.normal.len(),
                saved.pairs.slots.len()
            ));
        }
        saved
            .pairs
            .install(&mut self.list, local, inv_mass)
            .map_err(|m| format!("lubrication list: {m}"))?;
        self.list.normal = saved.normal;
        // A pair has a history exactly where its force is nonzero (what `save_history`
        // carries too), whichever flags the record holds.
        for (inside, f) in self.list.touching.iter_mut().zip(&self.list.normal) {
            *inside = *f != 0.0;
        }
        self.totals = saved.totals;
        self.reach = None;
        self.chunk_rows = None;
        Ok(())
    }
}

/// Whether a pair at |l|² = `r2` stays listed: it can enter its cut-off |l| < `cut` before
/// the list's next build only if |l| < cut + margin, since the build follows as soon as 2 ×
/// the largest displacement + the affine motion over the list's reach exceeds the margin
/// (`needs_rebuild`). About half of the pairs the cell search lists (within 2 R_max·(1 +
/// cutoff/2) + margin of each other) lie beyond the cut-off; these are the farthest of them.
#[inline(always)]
fn keeps(r2: f64, cut: f64, margin: f64) -> bool {
    let reach = cut + margin;
    r2 < reach * reach
}

/// Particles per parallel task of the load passes (amortises rayon's task overhead).
const LOAD_MIN_LEN: usize = 256;

/// Pairs of one particle that may sit at the roughness gap at once, where the explicit
/// resistances (tangential force, rolling and twisting torques) are largest. Every pair adds
/// a positive damping block on its two particles, so the largest damping rate of the network
/// is at most this many times the largest rate of one pair (x·Σ P_p x ≤ Z max‖P_p‖ |x|²),
/// and forward Euler needs Δt < 2/(Z r_pair). The resistances fall off like ln(a/h), so only
/// pairs near the floor count fully; 4 is the smallest value with which every run held at
/// ε = 0.01 with all terms on (300 spheres, Iv = 0.1, examples/scenes/shear_suspension.toml:
/// blew up at Δt = 8.8e-6 s, Z = 2; ran at 4.7e-6 s; this bound gives 3.4e-6 s).
pub const LUBRICATED_NEIGHBOURS_AT_FLOOR: f64 = 4.0;

/// Spring stiffness k_n of the Maxwell element, N/m: the contact's kn for linear springs;
/// E·a (a the mean radius) for Hertz–Mindlin, which equals Yade's sphere–sphere kn (sheet §1.2).
pub fn maxwell_stiffness(params: &SimParams) -> f64 {
    match params.contact.model {
        ElasticModel::Linear { kn, .. } => kn,
        ElasticModel::HertzMindlin { youngs_modulus, .. } => {
            youngs_modulus * 0.5 * params.particles.diameter
        }
    }
}

/// The lubricated normal law of `lubrication` between the scene's grains.
pub fn lubricated_normal(
    params: &SimParams,
    lubrication: Lubrication,
) -> Result<LubricatedNormal, String> {
    Ok(LubricatedNormal {
        lubrication,
        maxwell: MaxwellNormal::new(maxwell_stiffness(params))?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::contact::lubrication::TangentialLubrication;
    use crate::sim::state::cell::LeesEdwardsCell;

    /// Films of a 1 Pa s fluid (Frankel–Acrivos, both torques, ε = 0.01, cut-off 0.5 a)
    /// with a Maxwell spring of 100 N/m.
    fn film_law() -> LubricatedNormal {
        LubricatedNormal {
            lubrication: Lubrication::new(
                1.0,
                TangentialLubrication::FrankelAcrivos,
                true,
                true,
                0.01,
                0.5,
            )
            .unwrap(),
            maxwell: MaxwellNormal::new(100.0).unwrap(),
        }
    }

    /// A re-sort that reverses the particles' order swaps every pair's members (i < j in
    /// local indices); the Maxwell force along n must come back on the same pair (by global
    /// ids) with the same value — the scalar does not flip, since n flips with the members —
    /// and with the pair marked as having a history.
    #[test]
    fn the_maxwell_forces_survive_a_resort_that_swaps_every_pair() {
        let r = 5e-4;
        let cell = LeesEdwardsCell {
            l: [20.0 * r; 3],
            offset: 0.0,
        };
        // A row of five spheres, gaps 0.1 r: each touches the films of its two neighbours.
        let pos: Vec<V3> = (0..5)
            .map(|k| [r * (2.0 + 2.1 * k as f64), 5.0 * r, 5.0 * r])
            .collect();
        let mut w = World::new(cell, pos, vec![r; 5], 2500.0);
        let law = film_law();
        let mut stage =
            LubricationStage::new(law, NormalLubricationScheme::Maxwell, r, 0.15 * r, 2500.0);
        stage.build(&w);
        assert_eq!(stage.list.len(), 4, "the four neighbouring films");
        let by_ids = |stage: &LubricationStage, w: &World| -> Vec<(u64, f64, bool)> {
            let mut v: Vec<(u64, f64, bool)> = (0..stage.list.len())
                .map(|p| {
                    let (i, j) = (stage.list.i[p] as usize, stage.list.j[p] as usize);
                    (
                        id_key(w.id[i], w.id[j]),
                        stage.list.normal[p],
                        stage.list.touching[p],
                    )
                })
                .collect();
            v.sort_by_key(|e| e.0);
            v
        };
        for p in 0..4 {
            stage.list.normal[p] = 1e-6 * (p as f64 + 1.0) * if p % 2 == 0 { 1.0 } else { -1.0 };
            stage.list.touching[p] = true;
        }
        let before = by_ids(&stage, &w);
        stage.before_resort(&w);
        let reversed: Vec<u32> = (0..5).rev().collect();
        w.permute(&reversed);
        stage.after_rebuild(&w);
        assert_eq!(by_ids(&stage, &w), before);
        // And the members did swap: the pair of global ids (0, 1) now has i = 1's local index.
        let p01 = (0..4)
            .find(|&p| {
                id_key(
                    w.id[stage.list.i[p] as usize],
                    w.id[stage.list.j[p] as usize],
                ) == id_key(0, 1)
            })
            .unwrap();
        assert_eq!(w.id[stage.list.i[p01] as usize], 1);
    }

    /// A film that leaves the cut-off while still listed forgets its Maxwell force: its slot
    /// is zero and it loads neither sphere; when it comes back inside, its first force is that
    /// of a film without history (the same bits as a fresh stage's), not a continuation of the
    /// force it had.
    #[test]
    fn a_film_that_leaves_the_cut_off_and_comes_back_starts_without_history() {
        let (r, dt) = (5e-4, 1e-5);
        let cell = LeesEdwardsCell {
            l: [20.0 * r; 3],
            offset: 0.0,
        };
        // Gap h in units of r (the cut-off is h < 0.5 a = 0.5 r; the list keeps h < 0.65 r).
        let pair = |h: f64| {
            let pos = vec![
                [5.0 * r, 5.0 * r, 5.0 * r],
                [(7.0 + h) * r, 5.0 * r, 5.0 * r],
            ];
            let mut w = World::new(cell, pos, vec![r; 2], 2500.0);
            w.vel[1] = [-1e-3, 0.0, 0.0];
            w
        };
        let stage_at = |w: &World| {
            let mut s = LubricationStage::new(
                film_law(),
                NormalLubricationScheme::Maxwell,
                r,
                0.15 * r,
                2500.0,
            );
            s.build(w);
            s
        };
        let mut w = pair(0.2);
        let mut stage = stage_at(&w);
        assert_eq!(stage.list.len(), 1);
        for _ in 0..20 {
            stage.forces(&w, dt);
        }
        let loaded = stage.list.normal[0];
        assert!(
            loaded > 0.0,
            "an approaching film pushes the spheres apart (positive along n): {loaded}"
        );
        // Outside the cut-off, still listed (no rebuild).
        w.pos[1][0] = (7.0 + 0.6) * r;
        stage.forces(&w, dt);
        assert_eq!(stage.list.len(), 1);
        assert_eq!(stage.list.normal[0], 0.0);
        assert_eq!(stage.totals.pairs, 0.0);
        assert_eq!(stage.loads.force, vec![[0.0; 3]; 2]);
        // Back inside: the force of a fresh film.
        w.pos[1][0] = (7.0 + 0.2) * r;
        stage.forces(&w, dt);
        let mut fresh = stage_at(&w);
        fresh.forces(&w, dt);
        assert_eq!(stage.totals.pairs, 1.0);
        assert_eq!(stage.list.normal[0], fresh.list.normal[0]);
        assert_ne!(stage.list.normal[0], loaded);
        assert_eq!(stage.loads.force, fresh.loads.force);
    }
}
