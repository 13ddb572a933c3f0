//! The pair table of a mixture as `rheocal plan` shows it: for every unordered pair of species
//! (the wall particles included), the sliding and rolling friction, the elastic constant of the
//! pair (kn of a linear pair, N/m, or E* of a Hertz pair, Pa), the density of each and whether
//! cohesion acts — the values the engine's pair table holds (`sim::contact::mixture`).

use crate::sim::contact::cohesion::PairTable;
use crate::sim::contact::mixture::{hertz_pair, linear_pair, pair_friction};
use crate::sim::{ElasticModel, SimParams, SpeciesMaterial};
use serde::Serialize;

/// Name of the wall particles' species in the table.
pub const WALL_SPECIES_NAME: &str = "wall";

/// One row of the pair table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PairRow {
    pub species: [String; 2],
    pub friction: f64,
    pub rolling_friction: f64,
    /// kn (linear), N/m, or E* (hertz-mindlin), Pa.
    pub stiffness: f64,
    pub cohesive: bool,
}

/// The pair table of a scene with `[[species]]` (`None` for a one-species scene).
pub fn pair_table(p: &SimParams, walled: bool) -> Option<Vec<PairRow>> {
    let sp = &p.particles.species;
    if sp.is_empty() {
        return None;
    }
    let c = &p.contact;
    let one = SpeciesMaterial {
        model: c.model.clone(),
        friction: c.friction,
        rolling_friction: c.rolling_friction,
    };
    let materials = match &c.species {
        Some(m) => m.materials.clone(),
        None => vec![one; sp.len() + 1],
    };
    let no_pairs = Vec::new();
    let pairs = c.species.as_ref().map_or(&no_pairs, |m| &m.pairs);
    let cohesive = c.cohesion.as_ref().map(|co| match &co.pairs {
        Some(list) => PairTable::from_pairs(list),
        None => PairTable::all(),
    });
    let n = sp.len() + usize::from(walled);
    let name = |k: usize| {
        sp.get(k)
            .map_or(WALL_SPECIES_NAME.to_string(), |s| s.name.clone())
    };
    let mut rows = Vec::new();
    for a in 0..n {
        for b in a..n {
            let (friction, rolling_friction) = pair_friction(&materials, pairs, a, b);
            let stiffness = match c.model {
                ElasticModel::Linear { .. } => linear_pair(&materials, a, b, c.restitution).kn,
                ElasticModel::HertzMindlin { .. } => {
                    hertz_pair(&materials, a, b, c.restitution).e_star
                }
            };
            rows.push(PairRow {
                species: [name(a), name(b)],
                friction,
                rolling_friction,
                stiffness,
                cohesive: cohesive.is_some_and(|t| t.on([a as u8, b as u8])),
            });
        }
    }
    Some(rows)
}
