//! The engine's own check of its plain parameters: whatever it cannot run with is refused
//! here with a message naming the scene key (the scene parser refuses most of it earlier,
//! with the file's name). Imports only `params` and `error`.

use crate::sim::base::error::SimError;
use crate::sim::base::params::{ElasticModel, SimParams, Target};

/// Largest accepted run.timestep_fraction (Δt / t_c).
pub const MAX_TIMESTEP_FRACTION: f64 = 0.2;

fn bad(msg: String) -> Result<(), SimError> {
    Err(SimError::BadParams(msg))
}

/// Refuse parameters the engine cannot run with, naming the scene key.
pub fn validate(p: &SimParams) -> Result<(), SimError> {
    let pos = |x: f64| x > 0.0 && x.is_finite();
    if p.particles.count < 2 {
        return bad(format!(
            "particles.count = {} (need at least 2)",
            p.particles.count
        ));
    }
    if !pos(p.particles.diameter) {
        return bad(format!(
            "particles.diameter = {} (must be positive)",
            p.particles.diameter
        ));
    }
    if !(0.0..1.0).contains(&p.particles.polydispersity) {
        return bad(format!(
            "particles.polydispersity = {} (must be in [0, 1))",
            p.particles.polydispersity
        ));
    }
    if !pos(p.particles.density) {
        return bad(format!(
            "particles.density = {} (must be positive)",
            p.particles.density
        ));
    }
    let c = &p.contact;
    if !(c.restitution > 0.0 && c.restitution <= 1.0) {
        return bad(format!(
            "contact.restitution = {} (must be in (0, 1])",
            c.restitution
        ));
    }
    if !(c.friction >= 0.0 && c.friction.is_finite()) {
        return bad(format!("contact.friction = {} (must be ≥ 0)", c.friction));
    }
    if !(c.rolling_friction >= 0.0 && c.rolling_friction.is_finite()) {
        return bad(format!(
            "contact.rolling_friction = {} (must be ≥ 0)",
            c.rolling_friction
        ));
    }
    match c.model {
        ElasticModel::Linear {
            kn,
            tangential_ratio,
            tangential_damping_ratio,
        } => {
            if !pos(kn) {
                return bad(format!(
                    "contact.normal_stiffness = {kn} (must be positive)"
                ));
            }
            if !(tangential_ratio >= 0.0 && tangential_ratio.is_finite()) {
                return bad(format!(
                    "contact.tangential_ratio = {tangential_ratio} (must be ≥ 0)"
                ));
            }
            if !(tangential_damping_ratio >= 0.0 && tangential_damping_ratio.is_finite()) {
                return bad(format!(
                    "contact.tangential_damping_ratio = {tangential_damping_ratio} (must be ≥ 0)"
                ));
            }
        }
        ElasticModel::HertzMindlin {
            youngs_modulus,
            poisson_ratio,
        } => {
            if !pos(youngs_modulus) {
                return bad(format!(
                    "contact.youngs_modulus = {youngs_modulus} (must be positive)"
                ));
            }
            if !(poisson_ratio > -1.0 && poisson_ratio < 0.5) {
                return bad(format!(
                    "contact.poisson_ratio = {poisson_ratio} (must be in (-1, 0.5))"
                ));
            }
        }
    }
    if p.cell.aspect.iter().any(|&a| !pos(a)) {
        return bad(format!(
            "cell.aspect = {:?} (must be positive)",
            p.cell.aspect
        ));
    }
    let ctl = &p.control;
    if !(ctl.shear_rate >= 0.0 && ctl.shear_rate.is_finite()) {
        return bad(format!(
            "control.shear_rate = {} (must be ≥ 0)",
            ctl.shear_rate
        ));
    }
    match ctl.target {
        Target::Pressure(x) if !pos(x) => {
            return bad(format!("control.pressure = {x} (must be positive)"))
        }
        Target::SolidFraction(x) if !(x > 0.0 && x < 0.74) => {
            return bad(format!(
                "control.solid_fraction = {x} (must be in (0, 0.74))"
            ))
        }
        _ => {}
    }
    if !pos(ctl.pressure_gain) {
        return bad(format!(
            "control.pressure_gain = {} (must be positive)",
            ctl.pressure_gain
        ));
    }
    let f = p.run.timestep_fraction;
    if !(f > 0.0 && f <= MAX_TIMESTEP_FRACTION) {
        return bad(format!(
            "run.timestep_fraction = {f}: must be in (0, {MAX_TIMESTEP_FRACTION}] (Δt / binary collision time; above 0.1 is already inaccurate)"
        ));
    }
    Ok(())
}
