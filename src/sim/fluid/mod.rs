//! The fluid couplings of the step — each a `coupling::Coupling` — and their registration:
//! one line per coupling in `couplings_for`. A dry scene gets none (its step then runs
//! exactly the dry code); a suspension gets its lubrication films and/or the one-body Stokes
//! drag, in this order (the order their loads are summed in).
//!
//! What lives here: `lubrication` (the film list, Maxwell history and kernel of seed 000),
//! `stokes_drag` (the one-body drag relative to the affine flow), the 1-D fluid column of a
//! bed (`column_voidage` the kernel, `column_solve` the fluid, `column_drag` the coupling;
//! registered first when a bed has `[fluid]`); `pfv` (the pore network, its solve and the PFV
//! coupling — of the wall cell, or the periodic one's in the Lees–Edwards cell — registered
//! last). May import: the engine's lower parts (`vec3`,
//! `params`, `world`, `cell`, `neighbour`, `contact`, `integrate::gather`, `coupling`,
//! `saved_pairs`); never the step's pipeline, the cell kinds or the run.

pub mod column_drag;
pub mod column_solve;
pub mod column_voidage;
pub mod lubrication;
pub mod lubrication_kernel;
pub mod pfv;
pub mod stokes_drag;

use crate::sim::base::params::SimParams;
use crate::sim::state::world::World;
use crate::sim::step::coupling::Coupling;
use column_drag::ColumnCoupling;
use lubrication::{lubricated_normal, LubricationStage};
use stokes_drag::StokesDragCoupling;

/// The couplings of `params` for world `w`, fresh (no history); `margin` is the listing
/// distance beyond a coupling's own reach (the contact list's Verlet skin), m.
pub fn couplings_for(
    params: &SimParams,
    w: &World,
    margin: f64,
) -> Result<Vec<Box<dyn Coupling>>, String> {
    let mut out: Vec<Box<dyn Coupling>> = Vec::new();
    if let crate::sim::base::params::CellKind::Bed(bed) = &params.cell.kind {
        if let Some(column) = bed.column {
            // The column starts at the top of the base, where the inflow enters.
            let (d, rho) = (params.particles.diameter, params.particles.density);
            let c = ColumnCoupling::new(column, w, bed.base_diameter, d, rho, bed.gravity)?;
            out.push(Box::new(c));
        }
    }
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
    if let Some(pfv) = s.pfv {
        if matches!(
            params.cell.kind,
            crate::sim::base::params::CellKind::PeriodicShear
        ) {
            out.push(Box::new(pfv::periodic_coupling::PeriodicPfvCoupling::new(
                pfv, density,
            )));
        } else {
            out.push(Box::new(pfv::coupling::PfvCoupling::new(pfv)));
        }
    }
    Ok(out)
}
