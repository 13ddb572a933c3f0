//! The collision time and Δt of a scene from its parameters alone, for `rheocal plan`: the
//! grain radii the engine would draw (`sim::insert::draw_radii`, same seed, so the same
//! smallest grain) and one radius per kind of wall particle, fed to the engine's own
//! `sim::timestep::collision_time` and the couplings' `coupling::coupling_timestep`. No
//! particle is placed: the value is the engine's (`Simulation::collision_time`, `timestep`) without
//! inserting every particle. Also says what sets Δt when it is not the contact time.

use crate::sim::cell::LeesEdwardsCell;
use crate::sim::contact::ContactModel;
use crate::sim::coupling::coupling_timestep;
use crate::sim::fluid::couplings_for;
use crate::sim::insert::draw_radii;
use crate::sim::rng::Rng;
use crate::sim::timestep::collision_time;
use crate::sim::validate::validate;
use crate::sim::world::World;
use crate::sim::{CellKind, SimParams};
use serde::Serialize;

/// What holds Δt below `run.timestep_fraction` × t_c, and by how much.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepLimit {
    /// The term whose explicit stability bound sets Δt.
    pub by: String,
    /// `run.timestep_fraction` × t_c, s: the step the contacts alone would allow.
    pub contact_timestep: f64,
    /// contact_timestep / Δt (> 1).
    pub factor: f64,
}

/// The binary collision time, Δt, and what limits Δt when it is not the contact time.
#[derive(Clone, Debug, PartialEq)]
pub struct Timestep {
    pub collision_time: f64,
    pub timestep: f64,
    pub limit: Option<StepLimit>,
}

/// The radii and species the engine's world would hold, walls reduced to one particle of
/// each wall diameter (only the smallest radius per species enters the collision time).
fn radii(p: &SimParams) -> (Vec<f64>, Vec<u8>) {
    let (mut r, mut species) = draw_radii(&mut Rng::new(p.run.seed), p);
    if let CellKind::WallShear(wp) = &p.cell.kind {
        // The wall particles' species: past the grains' (`sim::walls::insert_between_walls`).
        let wall = p.particles.species.len() as u8;
        for d in std::iter::once(wp.wall_diameter).chain(wp.backing_diameter) {
            r.push(0.5 * d);
            species.push(wall);
        }
    }
    (r, species)
}

/// The collision time and Δt of `p`, equal to those of `Simulation::new(p)`.
pub fn timestep(p: &SimParams) -> Result<Timestep, String> {
    validate(p).map_err(|e| e.to_string())?;
    let (r, species) = radii(p);
    let model = ContactModel::new(&p.contact)?;
    let t_c = collision_time(&model, p, &r, &species);
    let contact_dt = p.run.timestep_fraction * t_c;
    // The couplings read only the radii (and the scene's parameters) for their bounds.
    let n = r.len();
    let cell = LeesEdwardsCell {
        l: [1.0; 3],
        offset: 0.0,
    };
    let w = World::new(cell, vec![[0.0; 3]; n], r, p.particles.density);
    let couplings = couplings_for(p, &w, 0.0)?;
    let bound = coupling_timestep(&couplings, &w).filter(|b| b.dt < contact_dt);
    let dt = bound.as_ref().map_or(contact_dt, |b| b.dt);
    let limit = bound.map(|b| StepLimit {
        by: b.by,
        contact_timestep: contact_dt,
        factor: contact_dt / dt,
    });
    Ok(Timestep {
        collision_time: t_c,
        timestep: dt,
        limit,
    })
}
