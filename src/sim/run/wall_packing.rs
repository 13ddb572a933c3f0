//! Prepared packings of the wall-shear cell (`run.save_packing` / `run.load_packing` with
//! `cell.kind = "wall-shear"`): the whole state at the end of preparation — grains, glued
//! wall particles, the top wall's position and velocity (hence the gap), the pair list with
//! its histories — written in the checkpoint format (`checkpoint`, with no samples), so a run
//! from the file shears exactly as the run that prepared it does.
//!
//! The file is stamped with the preparation hash of its scene: SHA-256 of the resolved
//! parameters with everything that acts only after preparation left out (the wall drive and
//! the shear rate it implies, run.strain, steady_strain, sample_strain, threads, the packing
//! paths). A packing of another preparation (other grains, walls, load, gap, seed, Δt) is
//! refused with one line; one scene's packing serves every drive of the same cell.

use crate::sim::base::error::SimError;
use crate::sim::base::identity::{fingerprint, preparation_identity};
use crate::sim::base::params::SimParams;
use crate::sim::engine::simulation::Simulation;
use crate::sim::run::checkpoint::{Checkpoint, RunClock};
use crate::sim::state::packing::Packing;
use std::path::Path;

/// The preparation hash of `params` (`identity::preparation_identity`).
pub fn preparation_hash(params: &SimParams) -> String {
    // Serialising plain parameters cannot fail (no maps with non-string keys).
    fingerprint(&preparation_identity(params)).unwrap_or_default()
}

/// Write the prepared state of a wall cell to `path` (temporary file, then rename).
pub fn save(sim: &Simulation, path: &Path) -> Result<(), SimError> {
    let file = Checkpoint {
        scene_hash: preparation_hash(&sim.params),
        state: sim.state(),
        samples: Vec::new(),
        clock: RunClock::default(),
        observer: (),
    };
    let bytes = file.encode()?;
    crate::files::write_atomic(path, &bytes).map_err(|e| SimError::Io(format!("packing: {e}")))
}

/// Replace the state of a fresh wall cell by the packing at `path`; a file that is no wall
/// packing, or one of another preparation, is refused naming `run.load_packing`.
pub fn load(sim: &mut Simulation, path: &Path) -> Result<(), SimError> {
    let bad = |m: String| SimError::BadParams(format!("run.load_packing: {} {m}", path.display()));
    let bytes = std::fs::read(path).map_err(|e| bad(format!("cannot be read: {e}")))?;
    let file = Checkpoint::<()>::decode(&bytes)
        .map_err(|e| bad(format!("is not a wall-shear packing ({e})")))?;
    if !file.samples.is_empty() {
        return Err(bad(
            "is a checkpoint of a run, not a prepared packing".into()
        ));
    }
    if file.state.world().walls.is_none() {
        return Err(bad("holds no walls (not a wall-shear packing)".into()));
    }
    let own = preparation_hash(&sim.params);
    if file.scene_hash != own {
        return Err(bad(format!(
            "is a packing of another scene (preparation {}, this scene's {own})",
            file.scene_hash
        )));
    }
    sim.restore(file.state)
        .map_err(|m| bad(format!("does not fit this scene: {m}")))
}

impl Simulation {
    /// Save the prepared packing: the grains' positions and diameters of a periodic cell, the
    /// whole prepared state of a wall cell (`wall_packing`).
    pub fn save_packing(&self, path: &Path) -> Result<(), SimError> {
        if self.walls.is_some() {
            return save(self, path);
        }
        Packing::of(&self.world).save(path)
    }
    /// Replace the world by a saved packing: a periodic one at rest, Δt re-derived from its
    /// diameters; a wall cell's prepared state as it was saved (`wall_packing`).
    pub fn load_packing(&mut self, path: &Path) -> Result<(), SimError> {
        if self.walls.is_some() {
            return load(self, path);
        }
        let mut w = Packing::load(path)?.to_world(self.params.particles.density);
        if crate::sim::state::insert::has_species_densities(&self.params) {
            let p = &self.params.particles;
            w.set_species_densities(|s| p.species_density(s));
        }
        for k in 0..w.len() {
            let mut p = w.pos[k];
            w.cell.wrap(&mut p);
            w.pos[k] = p;
        }
        self.world = w;
        self.pipe.invalidate_and_resort();
        self.reset_couplings()?;
        self.derive_timestep();
        Ok(())
    }
}
