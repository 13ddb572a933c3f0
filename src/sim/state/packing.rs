//! A prepared packing on disk (JSON): cell edges, LE offset, positions and diameters in
//! global-id order — enough to restart shear from a prepared state.

use crate::sim::base::error::SimError;
use crate::sim::base::vec3::V3;
use crate::sim::state::cell::LeesEdwardsCell;
use crate::sim::state::world::World;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The file format version written in every packing.
pub const PACKING_FORMAT: u32 = 1;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Packing {
    pub format: u32,
    pub cell: V3,
    pub offset: f64,
    pub positions: Vec<V3>,
    pub diameters: Vec<f64>,
    /// Species index of each particle (absent: all of species 0, as one-species packings).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub species: Vec<u8>,
}

impl Packing {
    /// The packing of a world, in global-id order.
    pub fn of(w: &World) -> Packing {
        let n = w.len();
        let mut positions = vec![[0.0; 3]; n];
        let mut diameters = vec![0.0; n];
        let mixed = w.species.iter().any(|&s| s != 0);
        let mut species = vec![0; if mixed { n } else { 0 }];
        for k in 0..n {
            positions[w.id[k] as usize] = w.pos[k];
            diameters[w.id[k] as usize] = 2.0 * w.radius[k];
            if mixed {
                species[w.id[k] as usize] = w.species[k];
            }
        }
        Packing {
            format: PACKING_FORMAT,
            cell: w.cell.l,
            offset: w.cell.offset,
            positions,
            diameters,
            species,
        }
    }

    /// A world at rest holding this packing, its grains of density `density`.
    pub fn to_world(&self, density: f64) -> World {
        let cell = LeesEdwardsCell {
            l: self.cell,
            offset: self.offset,
        };
        let mut w = World::new(
            cell,
            self.positions.clone(),
            self.diameters.iter().map(|d| 0.5 * d).collect(),
            density,
        );
        if !self.species.is_empty() {
            w.species.clone_from(&self.species);
        }
        w
    }

    pub fn save(&self, path: &Path) -> Result<(), SimError> {
        let text = serde_json::to_string(self)
            .map_err(|e| SimError::Io(format!("cannot encode the packing: {e}")))?;
        std::fs::write(path, text)
            .map_err(|e| SimError::Io(format!("cannot write packing {}: {e}", path.display())))
    }

    pub fn load(path: &Path) -> Result<Packing, SimError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| SimError::Io(format!("cannot read packing {}: {e}", path.display())))?;
        let p: Packing = serde_json::from_str(&text)
            .map_err(|e| SimError::Io(format!("packing {} is not valid: {e}", path.display())))?;
        if p.format != PACKING_FORMAT {
            return Err(SimError::Io(format!(
                "packing {}: format {} (expected {PACKING_FORMAT})",
                path.display(),
                p.format
            )));
        }
        if !p.species.is_empty() && p.species.len() != p.positions.len() {
            return Err(SimError::Io(format!(
                "packing {}: {} species for {} positions",
                path.display(),
                p.species.len(),
                p.positions.len()
            )));
        }
        if p.positions.len() != p.diameters.len() || p.positions.len() < 2 {
            return Err(SimError::Io(format!(
                "packing {}: {} positions for {} diameters",
                path.display(),
                p.positions.len(),
                p.diameters.len()
            )));
        }
        let bad = p.cell.iter().any(|&l| !(l > 0.0 && l.is_finite()))
            || p.diameters.iter().any(|&d| !(d > 0.0 && d.is_finite()))
            || p.positions.iter().flatten().any(|x| !x.is_finite());
        if bad {
            return Err(SimError::Io(format!(
                "packing {}: non-positive or non-finite cell, diameter or position",
                path.display()
            )));
        }
        Ok(p)
    }
}
