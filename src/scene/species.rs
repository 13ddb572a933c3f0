//! Mixtures of species: `[[species]]` entries (name, diameter, polydispersity, number
//! fraction, density; their contact materials in `scene::materials`), the `[[pair]]` table
//! (which pairs of species are cohesive — seed 002: cohesion only between large–large pairs,
//! or only large–small — and their friction), and `[mixture]` (number ratio n = N₂/N₁ and
//! size ratio s = d₂/d₁ of a two-species mixture, the sweep keys of seed 002 figs. 4.4 and
//! 4.7), resolved into the engine's `SpeciesParams` and cohesive pairs.
//!
//! ```toml
//! [[species]]
//! name = "large"
//! diameter = 1.0e-3
//! polydispersity = 0.1
//! [[species]]
//! name = "lubricant"
//! friction = 0.05        # optional, like density, rolling_friction, normal_stiffness,
//!                        # youngs_modulus, poisson_ratio (default: [particles]/[contact])
//! [mixture]
//! number_ratio = 2.0     # N_lubricant / N_large
//! size_ratio = 0.2       # d_lubricant / d_large
//! [[pair]]
//! species = ["large", "large"]
//! cohesion = true        # optional; friction, rolling_friction optional too
//! ```

use super::checks::{check, Range};
use crate::sim::contact::cohesion::MAX_SPECIES;
use crate::sim::SpeciesParams;
use serde::{Deserialize, Serialize};

/// `[[species]]` as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeciesConfig {
    pub name: String,
    /// Mean diameter, m (the second species may take it from `mixture.size_ratio`).
    pub diameter: Option<f64>,
    #[serde(default)]
    pub polydispersity: f64,
    /// Fraction of `particles.count` (or from `mixture.number_ratio`).
    pub number_fraction: Option<f64>,
    /// Grain density, kg/m³ (default `particles.density`).
    pub density: Option<f64>,
    /// Sliding and rolling friction of like pairs (default the `[contact]` values).
    pub friction: Option<f64>,
    pub rolling_friction: Option<f64>,
    /// kn of a like pair, N/m (linear; default `contact.normal_stiffness` or κ P d).
    pub normal_stiffness: Option<f64>,
    /// E, Pa, and ν (hertz-mindlin; default the `[contact]` values).
    pub youngs_modulus: Option<f64>,
    pub poisson_ratio: Option<f64>,
}

/// `[[pair]]` as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PairConfig {
    pub species: [String; 2],
    /// Whether `[cohesion]` acts between these two species (when no entry sets it, between
    /// all; when some do, between those set true only).
    pub cohesion: Option<bool>,
    /// Sliding and rolling friction of this pair (default: mixed from the two species).
    pub friction: Option<f64>,
    pub rolling_friction: Option<f64>,
}

/// `[mixture]` as written.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MixtureConfig {
    /// n = N₂/N₁.
    pub number_ratio: Option<f64>,
    /// s = d₂/d₁.
    pub size_ratio: Option<f64>,
}

/// The species of a scene: (species, cohesive pairs) — empty species for a one-species scene,
/// `None` pairs when no `[[pair]]` entry sets cohesion (then `[cohesion]` acts between all).
pub type ResolvedSpecies = (Vec<SpeciesParams>, Option<Vec<[u8; 2]>>);

/// Resolve `[[species]]`, `[mixture]` and `[[pair]]` for `count` grains.
pub fn resolve(
    species: Option<&[SpeciesConfig]>,
    mixture: Option<&MixtureConfig>,
    pairs: Option<&[PairConfig]>,
    count: usize,
    has_cohesion: bool,
) -> Result<ResolvedSpecies, String> {
    let Some(sp) = species else {
        if mixture.is_some() {
            return Err("[mixture] needs two [[species]] entries".into());
        }
        if pairs.is_some() {
            return Err("[[pair]] needs [[species]] entries to name".into());
        }
        return Ok((Vec::new(), None));
    };
    // Wall particles take the index past the grains' (`sim::walls`): one index is kept free.
    if sp.is_empty() || sp.len() >= MAX_SPECIES {
        return Err(format!(
            "[[species]]: give 1 to {} species, got {}",
            MAX_SPECIES - 1,
            sp.len()
        ));
    }
    for (i, s) in sp.iter().enumerate() {
        if sp[..i].iter().any(|o| o.name == s.name) {
            return Err(format!("species.name = \"{}\" is given twice", s.name));
        }
    }
    let mut diameters: Vec<Option<f64>> = sp.iter().map(|s| s.diameter).collect();
    let mut fractions: Vec<Option<f64>> = sp.iter().map(|s| s.number_fraction).collect();
    if let Some(m) = mixture {
        if sp.len() != 2 {
            return Err(format!(
                "[mixture] applies to two species, the scene has {}",
                sp.len()
            ));
        }
        if let Some(n) = m.number_ratio {
            let n = check("mixture.number_ratio", n, Range::NON_NEGATIVE)?;
            if fractions.iter().any(Option::is_some) {
                return Err(
                    "give either mixture.number_ratio or species.number_fraction, not both".into(),
                );
            }
            fractions = vec![Some(1.0 / (1.0 + n)), Some(n / (1.0 + n))];
        }
        if let Some(s) = m.size_ratio {
            let s = check("mixture.size_ratio", s, Range::POSITIVE)?;
            if diameters[1].is_some() {
                return Err(format!(
                    "give either mixture.size_ratio or the diameter of species \"{}\", not both",
                    sp[1].name
                ));
            }
            let d1 = diameters[0].ok_or(format!(
                "species \"{}\" needs a diameter for mixture.size_ratio",
                sp[0].name
            ))?;
            diameters[1] = Some(s * d1);
        }
    }
    if sp.len() == 1 && fractions[0].is_none() {
        fractions[0] = Some(1.0);
    }
    let mut out = Vec::with_capacity(sp.len());
    let mut placed = 0usize;
    let total: f64 = fractions.iter().map(|f| f.unwrap_or(f64::NAN)).sum();
    if !(total - 1.0).abs().le(&FRACTION_SUM_TOLERANCE) {
        return Err(format!(
            "species.number_fraction must be given for every species and sum to 1 (got {total})"
        ));
    }
    for (k, s) in sp.iter().enumerate() {
        let key = |f: &str| format!("species.{f} (\"{}\")", s.name);
        let d = check(
            &key("diameter"),
            diameters[k].ok_or(format!("species \"{}\" needs a diameter", s.name))?,
            Range::POSITIVE,
        )?;
        let w = check(
            &key("polydispersity"),
            s.polydispersity,
            Range::closed_open(0.0, 1.0),
        )?;
        let f = check(
            &key("number_fraction"),
            fractions[k].unwrap_or(f64::NAN),
            Range::closed(0.0, 1.0),
        )?;
        // The last species takes the rounding remainder, so the counts sum to `count`.
        let n = if k + 1 == sp.len() {
            count - placed
        } else {
            ((f * count as f64).round() as usize).min(count - placed)
        };
        placed += n;
        let density = s
            .density
            .map(|rho| check(&key("density"), rho, Range::POSITIVE))
            .transpose()?;
        out.push(SpeciesParams {
            name: s.name.clone(),
            diameter: d,
            polydispersity: w,
            count: n,
            density,
        });
    }
    let cohesive = match pairs {
        None => None,
        Some(ps) => {
            let indexed = pair_indices(sp, ps)?;
            if !has_cohesion && ps.iter().any(|p| p.cohesion == Some(true)) {
                return Err(
                    "pair.cohesion = true needs a [cohesion] section (the model and its strength)"
                        .into(),
                );
            }
            if ps.iter().all(|p| p.cohesion.is_none()) {
                None
            } else {
                Some(
                    ps.iter()
                        .zip(indexed)
                        .filter(|(p, _)| p.cohesion == Some(true))
                        .map(|(_, ab)| ab)
                        .collect(),
                )
            }
        }
    };
    Ok((out, cohesive))
}

/// The species indices of each `[[pair]]` entry, refusing unknown names and a pair given twice.
pub fn pair_indices(sp: &[SpeciesConfig], ps: &[PairConfig]) -> Result<Vec<[u8; 2]>, String> {
    let index = |name: &str| {
        sp.iter().position(|s| s.name == name).ok_or_else(|| {
            let known: Vec<&str> = sp.iter().map(|s| s.name.as_str()).collect();
            format!(
                "pair.species: unknown species \"{name}\" (known: {})",
                known.join(", ")
            )
        })
    };
    let mut out: Vec<[u8; 2]> = Vec::with_capacity(ps.len());
    for p in ps {
        let ab = [index(&p.species[0])? as u8, index(&p.species[1])? as u8];
        if out.iter().any(|o| *o == ab || *o == [ab[1], ab[0]]) {
            return Err(format!(
                "pair.species = [\"{}\", \"{}\"] is given twice",
                p.species[0], p.species[1]
            ));
        }
        out.push(ab);
    }
    Ok(out)
}

/// Number fractions must sum to 1 within this (they are written with a few digits).
pub const FRACTION_SUM_TOLERANCE: f64 = 1e-6;
