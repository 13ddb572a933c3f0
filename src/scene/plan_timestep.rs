//! The collision time and Δt of a scene from its parameters alone, for `rheocal plan`: the
//! grain radii the engine would draw (`sim::prepare::draw_radii`, same seed, so the same
//! smallest grain) and one radius per kind of wall particle, fed to the engine's own
//! `sim::timestep::collision_time` and `lubrication_stage::timestep_limit`. No particle is
//! placed: the value is the engine's (`Simulation::collision_time`, `timestep`) without
//! inserting every particle. Also says what sets Δt when it is not the contact time.

use crate::sim::contact::ContactModel;
use crate::sim::lubrication_stage::{lubricated_normal, timestep_limit, LUBRICATION_DT_SAFETY};
use crate::sim::prepare::{draw_radii, validate};
use crate::sim::rng::Rng;
use crate::sim::timestep::collision_time;
use crate::sim::{CellKind, SimParams};
use serde::Serialize;

/// What holds Δt below `run.timestep_fraction` × t_c, and by how much.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepLimit {
    /// The term whose explicit stability bound sets Δt.
    pub by: &'static str,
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
    let fluid_dt = timestep_limit(p, &r).map_err(|e| e.to_string())?;
    let dt = contact_dt.min(fluid_dt);
    let limit = match &p.suspension {
        Some(s) if fluid_dt < contact_dt => {
            let mut dry = p.clone();
            if let Some(s) = &mut dry.suspension {
                s.drag = None;
            }
            let without_drag = timestep_limit(&dry, &r).map_err(|e| e.to_string())?;
            // The Maxwell spring's own bound, as `timestep_limit` takes it (lightest grain).
            let r_min = r.iter().cloned().fold(f64::INFINITY, f64::min);
            let m = p.particles.density * 4.0 / 3.0 * std::f64::consts::PI * r_min.powi(3);
            let spring = LUBRICATION_DT_SAFETY
                * lubricated_normal(p, s)
                    .map_err(|e| e.to_string())?
                    .maxwell
                    .spring_dt_limit(0.5 * m);
            let by = if fluid_dt == spring {
                "the Maxwell spring of the lubricated normal law (2 √(m*/k_n))"
            } else if without_drag > fluid_dt {
                "the explicit lubrication resistances (tangential, rolling, twisting) of the lightest pair with the Stokes drag"
            } else {
                "the explicit lubrication resistances (tangential, rolling, twisting) of the lightest pair"
            };
            Some(StepLimit {
                by,
                contact_timestep: contact_dt,
                factor: contact_dt / dt,
            })
        }
        _ => None,
    };
    Ok(Timestep {
        collision_time: t_c,
        timestep: dt,
        limit,
    })
}
