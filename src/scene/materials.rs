//! The contact materials of a mixture: each `[[species]]` entry's optional `friction`,
//! `rolling_friction`, `normal_stiffness` (linear) or `youngs_modulus`/`poisson_ratio`
//! (hertz-mindlin), and each `[[pair]]` entry's optional `friction`/`rolling_friction`,
//! resolved against the `[contact]` defaults into the engine's `SpeciesContacts` (the wall
//! particles' species, last, keeps the `[contact]` material). `None` when no species or pair
//! sets any of them: the single-material law then runs, with no pair-table lookup.

use super::checks::POISSON_RANGE;
use super::checks::{check, Range};
use super::species::{pair_indices, PairConfig, SpeciesConfig};
use crate::sim::{
    CohesionModel, ContactParams, ElasticModel, PairFriction, SpeciesContacts, SpeciesMaterial,
};

/// Whether an entry sets any material key.
fn sets_material(s: &SpeciesConfig) -> bool {
    s.friction.is_some()
        || s.rolling_friction.is_some()
        || s.normal_stiffness.is_some()
        || s.youngs_modulus.is_some()
        || s.poisson_ratio.is_some()
}

/// One species' material: its keys over the `[contact]` ones.
fn material(s: &SpeciesConfig, c: &ContactParams) -> Result<SpeciesMaterial, String> {
    let key = |f: &str| format!("species.{f} (\"{}\")", s.name);
    let foreign =
        |k: &str, model: &str| format!("{} belongs to contact.model = \"{model}\"", key(k));
    let model = match c.model {
        ElasticModel::Linear {
            kn,
            tangential_ratio,
            tangential_damping_ratio,
        } => {
            if s.youngs_modulus.is_some() {
                return Err(foreign("youngs_modulus", "hertz-mindlin"));
            }
            if s.poisson_ratio.is_some() {
                return Err(foreign("poisson_ratio", "hertz-mindlin"));
            }
            ElasticModel::Linear {
                kn: check(
                    &key("normal_stiffness"),
                    s.normal_stiffness.unwrap_or(kn),
                    Range::POSITIVE,
                )?,
                tangential_ratio,
                tangential_damping_ratio,
            }
        }
        ElasticModel::HertzMindlin {
            youngs_modulus,
            poisson_ratio,
        } => {
            if s.normal_stiffness.is_some() {
                return Err(foreign("normal_stiffness", "linear"));
            }
            ElasticModel::HertzMindlin {
                youngs_modulus: check(
                    &key("youngs_modulus"),
                    s.youngs_modulus.unwrap_or(youngs_modulus),
                    Range::POSITIVE,
                )?,
                poisson_ratio: check(
                    &key("poisson_ratio"),
                    s.poisson_ratio.unwrap_or(poisson_ratio),
                    POISSON_RANGE,
                )?,
            }
        }
    };
    if let (Some(CohesionModel::Jkr { .. }), true) =
        (c.cohesion.as_ref().map(|co| co.model), model != c.model)
    {
        let k = if s.youngs_modulus.is_some() {
            "youngs_modulus"
        } else {
            "poisson_ratio"
        };
        return Err(format!(
            "{}: cohesion.model = \"jkr\" takes one E and ν for every species (the JKR unit has one E*); use \"sjkr\"",
            key(k)
        ));
    }
    Ok(SpeciesMaterial {
        model,
        friction: check(
            &key("friction"),
            s.friction.unwrap_or(c.friction),
            Range::NON_NEGATIVE,
        )?,
        rolling_friction: check(
            &key("rolling_friction"),
            s.rolling_friction.unwrap_or(c.rolling_friction),
            Range::NON_NEGATIVE,
        )?,
    })
}

/// The materials of `species` and the friction entries of `pairs` (see the module doc).
pub fn resolve(
    species: Option<&[SpeciesConfig]>,
    pairs: Option<&[PairConfig]>,
    contact: &ContactParams,
) -> Result<Option<SpeciesContacts>, String> {
    let Some(sp) = species else {
        return Ok(None);
    };
    let ps = pairs.unwrap_or(&[]);
    let indices = pair_indices(sp, ps)?;
    let mut friction = Vec::new();
    for (p, ab) in ps.iter().zip(indices) {
        let name = format!("[\"{}\", \"{}\"]", p.species[0], p.species[1]);
        let value = |k: &str, v: Option<f64>| {
            v.map(|x| check(&format!("pair.{k} ({name})"), x, Range::NON_NEGATIVE))
                .transpose()
        };
        let (mu, mu_r) = (
            value("friction", p.friction)?,
            value("rolling_friction", p.rolling_friction)?,
        );
        if mu.is_some() || mu_r.is_some() {
            friction.push(PairFriction {
                species: ab,
                friction: mu,
                rolling_friction: mu_r,
            });
        }
    }
    if !sp.iter().any(sets_material) && friction.is_empty() {
        return Ok(None);
    }
    let mut materials = sp
        .iter()
        .map(|s| material(s, contact))
        .collect::<Result<Vec<_>, _>>()?;
    // The wall particles' species (`sim::walls`): the [contact] material.
    materials.push(SpeciesMaterial {
        model: contact.model.clone(),
        friction: contact.friction,
        rolling_friction: contact.rolling_friction,
    });
    Ok(Some(SpeciesContacts {
        materials,
        pairs: friction,
    }))
}
