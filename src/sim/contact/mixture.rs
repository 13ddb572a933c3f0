//! The contact law of a mixture of materials: `Mixture<N, ROLLING>` holds one composed dry law
//! per ordered pair of species, precomputed once from the species' materials and the pair
//! table, and each contact looks its pair up by `species[i] · MAX_SPECIES + species[j]`.
//! A scene whose pairs all share one material never builds it (the single `Composed` law runs,
//! with no lookup).
//!
//! Mixing of unlike species a, b (a pair-table entry overrides the friction coefficients):
//! - linear spring–dashpot: the springs in series, kn = 2 k_a k_b/(k_a + k_b) (each species'
//!   `normal_stiffness` is the kn of a like pair), kt and γt by the scene's ratios, γn from the
//!   restitution with the contact's own m*;
//! - Hertz–Mindlin: 1/E* = (1 − ν_a²)/E_a + (1 − ν_b²)/E_b and
//!   1/G* = 2(2 − ν_a)(1 + ν_a)/E_a + 2(2 − ν_b)(1 + ν_b)/E_b (seed 002 eqs. 2.15–2.16,
//!   LIGGGHTS `hertz`), Tsuji damping from the restitution;
//! - friction and rolling friction: the geometric mean √(μ_a μ_b) (LAMMPS GRANULAR `mix_geom`).
//! A like pair takes its species' values unmixed, through the same constructors as the
//! single-material law, so equal materials give that law's constants bit for bit.

use super::cohesion::MAX_SPECIES;
use super::composed::Composed;
use super::normal::{HertzMindlin, LinearSpringDashpot, NormalLaw};
use super::pair::{ContactLaw, ContactResponse, PairKinematics};
use super::rolling::RollingResistance;
use super::tangential::CoulombSpring;
use crate::sim::base::params::{ElasticModel, PairFriction, SpeciesMaterial};
use crate::sim::base::vec3::V3;

/// Entries of a pair table: every ordered pair of `MAX_SPECIES` species.
pub const PAIR_SLOTS: usize = MAX_SPECIES * MAX_SPECIES;

/// Index of the ordered pair (a, b) in a pair table (masked: always in bounds).
#[inline(always)]
pub fn pair_index(s: [u8; 2]) -> usize {
    (s[0] as usize % MAX_SPECIES) * MAX_SPECIES + s[1] as usize % MAX_SPECIES
}

/// One dry law per pair of species.
#[derive(Clone, Copy, Debug)]
pub struct Mixture<N: NormalLaw, const ROLLING: bool> {
    pub table: [Composed<N, ROLLING>; PAIR_SLOTS],
    /// Species in the table (indices ≥ this repeat the last species' laws).
    pub species: usize,
}

impl<N: NormalLaw, const ROLLING: bool> Mixture<N, ROLLING> {
    /// The law of the pair (a, b).
    #[inline(always)]
    pub fn pair(&self, a: u8, b: u8) -> &Composed<N, ROLLING> {
        &self.table[pair_index([a, b])]
    }
}

impl<N: NormalLaw, const ROLLING: bool> ContactLaw for Mixture<N, ROLLING> {
    const ROLLING: bool = ROLLING;
    const SPECIES: bool = true;
    #[inline(always)]
    fn respond(
        &self,
        k: &PairKinematics,
        dt: f64,
        hist_t: &mut V3,
        hist_r: &mut V3,
    ) -> ContactResponse {
        self.table[pair_index(k.species)].respond(k, dt, hist_t, hist_r)
    }
}

/// Two like values stay as they are, unlike ones mix by `f`.
fn mixed(a: f64, b: f64, f: impl Fn(f64, f64) -> f64) -> f64 {
    if a == b {
        a
    } else {
        f(a, b)
    }
}

/// Geometric mean (friction and rolling friction of unlike species).
fn geometric(a: f64, b: f64) -> f64 {
    (a * b).sqrt()
}

/// (friction, rolling friction) of the pair (a, b): the pair table's, else mixed.
pub fn pair_friction(
    m: &[SpeciesMaterial],
    pairs: &[PairFriction],
    a: usize,
    b: usize,
) -> (f64, f64) {
    let entry = pairs.iter().find(|p| {
        let [x, y] = p.species.map(usize::from);
        (x, y) == (a, b) || (x, y) == (b, a)
    });
    let mu = entry
        .and_then(|p| p.friction)
        .unwrap_or_else(|| mixed(m[a].friction, m[b].friction, geometric));
    let mu_r = entry
        .and_then(|p| p.rolling_friction)
        .unwrap_or_else(|| mixed(m[a].rolling_friction, m[b].rolling_friction, geometric));
    (mu, mu_r)
}

/// The normal unit of the pair (a, b) of linear species.
pub fn linear_pair(
    m: &[SpeciesMaterial],
    a: usize,
    b: usize,
    restitution: f64,
) -> LinearSpringDashpot {
    let lin = |k: usize| match m[k].model {
        ElasticModel::Linear {
            kn,
            tangential_ratio,
            tangential_damping_ratio,
        } => (kn, tangential_ratio, tangential_damping_ratio),
        ElasticModel::HertzMindlin { .. } => (f64::NAN, f64::NAN, f64::NAN),
    };
    let (ka, ratio, damping) = lin(a);
    let (kb, _, _) = lin(b);
    // Two springs of a like pair's stiffness k_a, k_b in series: each grain's half is 2k.
    let kn = mixed(ka, kb, |x, y| 2.0 * x * y / (x + y));
    LinearSpringDashpot::new(kn, ratio, damping, restitution)
}

/// The normal unit of the pair (a, b) of Hertz–Mindlin species.
pub fn hertz_pair(m: &[SpeciesMaterial], a: usize, b: usize, restitution: f64) -> HertzMindlin {
    let hertz = |k: usize| match m[k].model {
        ElasticModel::HertzMindlin {
            youngs_modulus,
            poisson_ratio,
        } => (youngs_modulus, poisson_ratio),
        ElasticModel::Linear { .. } => (f64::NAN, f64::NAN),
    };
    let (ea, na) = hertz(a);
    let (eb, nb) = hertz(b);
    if (ea, na) == (eb, nb) {
        return HertzMindlin::new(ea, na, restitution);
    }
    // Seed 002 eqs. 2.15–2.16 (LIGGGHTS `hertz` mixing of E and ν).
    let e_star = 1.0 / ((1.0 - na * na) / ea + (1.0 - nb * nb) / eb);
    let g_star = 1.0 / (2.0 * (2.0 - na) * (1.0 + na) / ea + 2.0 * (2.0 - nb) * (1.0 + nb) / eb);
    HertzMindlin::from_effective(e_star, g_star, restitution)
}

/// The table of a mixture of `m.len()` species (`1 ≤ len ≤ MAX_SPECIES`), each pair's normal
/// unit from `normal(a, b)`.
pub fn build<N: NormalLaw, const ROLLING: bool>(
    m: &[SpeciesMaterial],
    pairs: &[PairFriction],
    normal: impl Fn(usize, usize) -> N,
) -> Mixture<N, ROLLING> {
    let n = m.len().clamp(1, MAX_SPECIES);
    let law = |a: usize, b: usize| {
        let (friction, rolling) = pair_friction(m, pairs, a, b);
        Composed {
            normal: normal(a, b),
            tangential: CoulombSpring { friction },
            rolling: RollingResistance { friction: rolling },
        }
    };
    let table =
        std::array::from_fn(|k| law((k / MAX_SPECIES).min(n - 1), (k % MAX_SPECIES).min(n - 1)));
    Mixture { table, species: n }
}

#[cfg(test)]
mod tests {
    use super::*;
    fn hertz(e: f64, nu: f64, mu: f64) -> SpeciesMaterial {
        SpeciesMaterial {
            model: ElasticModel::HertzMindlin {
                youngs_modulus: e,
                poisson_ratio: nu,
            },
            friction: mu,
            rolling_friction: 0.0,
        }
    }
    #[test]
    fn unlike_hertz_species_mix_e_star_and_g_star_in_series() {
        let m = [hertz(5e7, 0.24, 0.5), hertz(2e8, 0.3, 0.05)];
        let h = hertz_pair(&m, 0, 1, 0.88);
        let es = 1.0 / ((1.0 - 0.24f64.powi(2)) / 5e7 + (1.0 - 0.09) / 2e8);
        assert!((h.e_star / es - 1.0).abs() < 1e-15);
        // Equal species: the single-material constants exactly.
        let like = hertz_pair(&m, 0, 0, 0.88);
        let single = HertzMindlin::new(5e7, 0.24, 0.88);
        assert_eq!(like.e_star.to_bits(), single.e_star.to_bits());
        assert_eq!(like.g_star.to_bits(), single.g_star.to_bits());
        // The general formula agrees with the like-pair one for equal species.
        let g = 1.0 / (2.0 * 2.0 * (2.0 - 0.24) * 1.24 / 5e7);
        assert!((like.g_star / g - 1.0).abs() < 1e-14);
    }
    #[test]
    fn friction_is_the_geometric_mean_unless_the_pair_table_sets_it() {
        let m = [hertz(5e7, 0.24, 0.5), hertz(5e7, 0.24, 0.05)];
        let t: Mixture<HertzMindlin, false> = build(&m, &[], |a, b| hertz_pair(&m, a, b, 0.9));
        assert_eq!(t.pair(0, 0).tangential.friction, 0.5);
        assert_eq!(t.pair(1, 1).tangential.friction, 0.05);
        assert!((t.pair(0, 1).tangential.friction - 0.025f64.sqrt()).abs() < 1e-15);
        let set = [PairFriction {
            species: [1, 0],
            friction: Some(0.3),
            rolling_friction: None,
        }];
        let t: Mixture<HertzMindlin, false> = build(&m, &set, |a, b| hertz_pair(&m, a, b, 0.9));
        assert_eq!(t.pair(0, 1).tangential.friction, 0.3);
        assert_eq!(t.pair(1, 0).tangential.friction, 0.3);
        // Species past the table repeat the last one's laws (never out of bounds).
        assert_eq!(t.pair(7, 7).tangential.friction, 0.05);
    }
    #[test]
    fn linear_springs_of_unlike_species_combine_in_series() {
        let lin = |kn| SpeciesMaterial {
            model: ElasticModel::Linear {
                kn,
                tangential_ratio: 0.5,
                tangential_damping_ratio: 0.5,
            },
            friction: 0.5,
            rolling_friction: 0.0,
        };
        let m = [lin(1e4), lin(3e4)];
        assert_eq!(linear_pair(&m, 0, 1, 0.5).kn, 1.5e4);
        assert_eq!(linear_pair(&m, 1, 1, 0.5).kn, 3e4);
        assert_eq!(linear_pair(&m, 0, 1, 0.5).kt, 0.75e4);
    }
}
