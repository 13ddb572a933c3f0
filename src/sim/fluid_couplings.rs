//! Registration of the couplings a scene asks for: one line per coupling. A dry scene gets
//! none (its step then runs exactly the dry code); a suspension gets its lubrication films
//! and/or the one-body Stokes drag, in this order (the order their loads are summed in).

use super::coupling::Coupling;
use super::lubrication_stage::{lubricated_normal, LubricationStage};
use super::params::SimParams;
use super::stokes_drag::StokesDragCoupling;
use super::world::World;

/// The couplings of `params` for world `w`, fresh (no history); `margin` is the listing
/// distance beyond a coupling's own reach (the contact list's Verlet skin), m.
pub fn couplings_for(
    params: &SimParams,
    w: &World,
    margin: f64,
) -> Result<Vec<Box<dyn Coupling>>, String> {
    let mut out: Vec<Box<dyn Coupling>> = Vec::new();
    let Some(s) = &params.suspension else {
        return Ok(out);
    };
    let density = params.particles.density;
    if let Some(lubrication) = s.lubrication {
        let r_max = w.radius.iter().cloned().fold(0.0, f64::max);
        let law = lubricated_normal(params, lubrication)?;
        out.push(Box::new(LubricationStage::new(
            law,
            s.normal_scheme,
            r_max,
            margin,
            density,
        )));
    }
    if let Some(drag) = s.drag {
        out.push(Box::new(StokesDragCoupling { drag, density }));
    }
    Ok(out)
}
