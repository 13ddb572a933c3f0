//! Cohesion composed onto a dry contact law: `Cohesive<L, C>` adds the normal force of a
//! cohesion unit `C` (SJKR, `cohesion_sjkr`; JKR, `cohesion_jkr`) to the dry law `L` for the
//! pairs of species its `PairTable` switches on, and keeps a JKR bond alive past contact.
//!
//! A dry scene never builds a `Cohesive` law, so its kernel holds no cohesion code
//! (`ContactLaw::COHESIVE` is false and the bond test compiles away).
//!
//! A bond is the pair's force slot being nonzero after the previous step (the neighbour list
//! carries it across rebuilds and re-sorts like the tangential history): a pair that first
//! touches snaps in at δ = 0, and a bonded pair keeps interacting while δ > −`bond_reach`.
//! Past contact (δ ≤ 0) only the cohesive normal force acts: no elastic, damping, friction or
//! rolling part, and their histories are reset. The Coulomb cap of a touching cohesive pair
//! stays μ·max(F_dry, 0) on the dry normal force (LAMMPS adds 2 F_po for JKR; not done here).

use super::cohesion_jkr::Jkr;
use super::cohesion_sjkr::Sjkr;
use super::pair::{ContactLaw, ContactResponse, PairKinematics};
use crate::sim::base::params::{CohesionParams, ElasticModel};
use crate::sim::base::vec3::*;

/// Species a pair table can index (a bit mask per row).
pub const MAX_SPECIES: usize = 8;

/// Which pairs of species are cohesive: bit b of `rows[a]` set ⇔ a–b cohesive (symmetric).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PairTable {
    rows: [u8; MAX_SPECIES],
}

impl PairTable {
    /// Every pair cohesive.
    pub fn all() -> PairTable {
        PairTable {
            rows: [u8::MAX; MAX_SPECIES],
        }
    }
    /// Only the listed pairs (indices below `MAX_SPECIES`, checked by `validate`).
    pub fn from_pairs(pairs: &[[u8; 2]]) -> PairTable {
        let mut rows = [0u8; MAX_SPECIES];
        for &[a, b] in pairs {
            rows[a as usize % MAX_SPECIES] |= 1 << (b as usize % MAX_SPECIES);
            rows[b as usize % MAX_SPECIES] |= 1 << (a as usize % MAX_SPECIES);
        }
        PairTable { rows }
    }
    #[inline(always)]
    pub fn on(&self, s: [u8; 2]) -> bool {
        (self.rows[s[0] as usize % MAX_SPECIES] >> (s[1] as usize % MAX_SPECIES)) & 1 == 1
    }
}

/// A cohesion unit: the normal force it adds, and how far past contact a bond survives.
pub trait CohesionLaw: Copy + Send + Sync + std::fmt::Debug {
    /// Normal force (repulsive positive, so ≤ 0 for attraction) added to the dry law's, N.
    fn normal_force(&self, k: &PairKinematics) -> f64;
    /// Separation beyond first contact at which a bond breaks, m (0: no bond past contact).
    fn bond_reach(&self, r_eff: f64) -> f64;
}

impl CohesionLaw for Sjkr {
    /// SJKR, F = −k·A while overlapping (laws.md §11).
    #[inline(always)]
    fn normal_force(&self, k: &PairKinematics) -> f64 {
        let [ri, rj] = k.radii;
        Sjkr::normal_force(self, ri + rj - k.overlap, ri, rj)
    }
    fn bond_reach(&self, _r_eff: f64) -> f64 {
        0.0
    }
}

impl CohesionLaw for Jkr {
    /// JKR on top of a Hertz normal unit of the same E*: F_JKR(δ) − (4/3) E* √R* δ^{3/2}
    /// (Johnson et al. 1971; laws.md §11), so that the elastic normal force becomes JKR's.
    #[inline(always)]
    fn normal_force(&self, k: &PairKinematics) -> f64 {
        let d = k.overlap;
        let hertz = if d > 0.0 {
            4.0 / 3.0 * self.e_star * (k.r_eff * d).sqrt() * d
        } else {
            0.0
        };
        Jkr::normal_force(self, d, k.r_eff) - hertz
    }
    #[inline(always)]
    fn bond_reach(&self, r_eff: f64) -> f64 {
        self.pull_off_distance(r_eff)
    }
}

/// A dry law with cohesion between the pairs of species `pairs` switches on.
#[derive(Clone, Copy, Debug)]
pub struct Cohesive<L: ContactLaw, C: CohesionLaw> {
    pub dry: L,
    pub cohesion: C,
    pub pairs: PairTable,
}

impl<L: ContactLaw, C: CohesionLaw> ContactLaw for Cohesive<L, C> {
    const ROLLING: bool = L::ROLLING;
    const COHESIVE: bool = true;
    const SPECIES: bool = L::SPECIES;
    #[inline(always)]
    fn bond_reach(&self, species: [u8; 2], r_eff: f64) -> f64 {
        if self.pairs.on(species) {
            self.cohesion.bond_reach(r_eff)
        } else {
            0.0
        }
    }
    #[inline(always)]
    fn respond(
        &self,
        k: &PairKinematics,
        dt: f64,
        hist_t: &mut V3,
        hist_r: &mut V3,
    ) -> ContactResponse {
        let on = self.pairs.on(k.species);
        if k.overlap <= 0.0 {
            // A bond past contact (the kernel lists it only within reach): cohesion alone.
            *hist_t = [0.0; 3];
            *hist_r = [0.0; 3];
            if !on {
                return ContactResponse::default();
            }
            return ContactResponse {
                force: scale(k.n, self.cohesion.normal_force(k)),
                ..ContactResponse::default()
            };
        }
        let mut r = self.dry.respond(k, dt, hist_t, hist_r);
        if on {
            r.force = axpy(r.force, self.cohesion.normal_force(k), k.n);
        }
        r
    }
}

/// Why a cohesion setting cannot run, naming the scene key; `None` when it can.
pub fn check(c: &CohesionParams, model: &ElasticModel) -> Option<String> {
    match c.model {
        crate::sim::base::params::CohesionModel::Sjkr { energy_density } => {
            if !(energy_density >= 0.0 && energy_density.is_finite()) {
                return Some(format!(
                    "cohesion.energy_density = {energy_density} (must be ≥ 0 and finite)"
                ));
            }
        }
        crate::sim::base::params::CohesionModel::Jkr { work_of_adhesion } => {
            if !(work_of_adhesion >= 0.0 && work_of_adhesion.is_finite()) {
                return Some(format!(
                    "cohesion.surface_energy = {work_of_adhesion} (must be ≥ 0 and finite)"
                ));
            }
            if let ElasticModel::Linear { .. } = model {
                return Some(
                    "cohesion.model = \"jkr\" needs contact.model = \"hertz-mindlin\" (JKR is built on the Hertz E*); use \"sjkr\" with a linear contact".into(),
                );
            }
        }
    }
    if let Some(p) = &c.pairs {
        if let Some(bad) = p.iter().flatten().find(|&&s| s as usize >= MAX_SPECIES) {
            return Some(format!(
                "cohesion pair table names species {bad}, at most {MAX_SPECIES} species are supported"
            ));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn pair_table_is_symmetric_and_selective() {
        let t = PairTable::from_pairs(&[[0, 1]]);
        assert!(t.on([0, 1]) && t.on([1, 0]));
        assert!(!t.on([0, 0]) && !t.on([1, 1]));
        assert!(PairTable::all().on([3, 5]));
    }
}
