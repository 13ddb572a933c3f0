//! The binary collision time that sets Δt = run.timestep_fraction × t_c.
//!
//! Linear spring–dashpot: the exact damped half-period of the stiffest, lightest pair,
//! t_c = π/√(kn/m* − (γn/2m*)²) with m* = m_min/2 (one material; a mixture takes the shortest
//! over its pairs of species, each with its own kn and m*).
//!
//! Hertz–Mindlin: the Hertz contact duration depends on the impact velocity v,
//! t_c = 2.868 (m*²/(R* E*² v))^{1/5} (Johnson 1985 §11.4). We evaluate it for the lightest
//! pair (m* = m_min/2, R* = R_min/2) at the characteristic velocity of the flow,
//! v_c = max(γ̇ d, √(P/ρs), √(τw/ρs)) — the shear velocity across a grain, the velocity scale of
//! the confining pressure (only when a pressure is imposed) and that of the shear stress τw a
//! force-driven wall imposes (a fixed-gap cell has no other velocity scale). Contacts in a dense flow
//! carry forces of order P d², whose static overlap is smaller than the impact overlap at
//! √(P/ρs), so this t_c is on the safe (short) side. Without any velocity scale (γ̇ = 0 at
//! imposed volume) the Rayleigh time t_R = π R_min √(ρs/G)/(0.1631ν + 0.8766) is used.

use crate::sim::base::params::{CellKind, ElasticModel, SimParams, Target, WallDrive};
use crate::sim::contact::cohesion::MAX_SPECIES;
use crate::sim::contact::{ContactModel, NormalUnit};

/// Binary collision time t_c, s, of the stiffest, lightest pair among spheres of the given
/// radii and species (empty `species`: all of species 0): for each pair of species present
/// (a, b), the smallest sphere of each, m* and R* of the two (m_a/2 and R_a/2 for a like pair),
/// and that pair's normal unit; the shortest time wins.
pub fn collision_time(
    model: &ContactModel,
    params: &SimParams,
    radii: &[f64],
    species: &[u8],
) -> f64 {
    let mut r_min = [f64::INFINITY; MAX_SPECIES];
    for (k, r) in radii.iter().enumerate() {
        let s = species.get(k).map_or(0, |&s| s as usize % MAX_SPECIES);
        r_min[s] = r_min[s].min(*r);
    }
    let present: Vec<usize> = (0..MAX_SPECIES).filter(|&s| r_min[s].is_finite()).collect();
    let mass = |s: usize| {
        params.particles.species_density(s) * 4.0 / 3.0 * std::f64::consts::PI * r_min[s].powi(3)
    };
    let v = characteristic_velocity(params);
    let mut t_c = f64::INFINITY;
    for (x, &a) in present.iter().enumerate() {
        for &b in &present[x..] {
            let (m_eff, r_eff) = if a == b {
                (0.5 * mass(a), 0.5 * r_min[a])
            } else {
                let (ma, mb) = (mass(a), mass(b));
                let (ra, rb) = (r_min[a], r_min[b]);
                (ma * mb / (ma + mb), ra * rb / (ra + rb))
            };
            let t = match model.normal_unit(a as u8, b as u8) {
                NormalUnit::Linear(l) => l.collision_time(m_eff),
                NormalUnit::Hertz(h) if v > 0.0 => h.collision_time(m_eff, r_eff, v),
                NormalUnit::Hertz(_) => {
                    rayleigh_time(params, a, r_min[a]).min(rayleigh_time(params, b, r_min[b]))
                }
            };
            t_c = t_c.min(t);
        }
    }
    t_c
}

/// Smallest grain density of the scene (the species' and `particles.density`), kg/m³.
fn lightest_density(params: &SimParams) -> f64 {
    let p = &params.particles;
    (0..p.species.len()).fold(p.density, |m, k| m.min(p.species_density(k)))
}

/// v_c = max(γ̇ d, √(P/ρs), √(τw/ρs)), m/s (see the module doc; ρs the lightest species').
pub fn characteristic_velocity(params: &SimParams) -> f64 {
    let shear = params.control.shear_rate * params.particles.diameter;
    let rho = lightest_density(params);
    let confining = match params.control.target {
        Target::Pressure(p) => (p / rho).sqrt(),
        Target::SolidFraction(_) => 0.0,
    };
    let driving = match &params.cell.kind {
        CellKind::WallShear(wp) => match wp.drive {
            // τw = f / (√3/2 s²): the force on each particle of the triangular wall lattice.
            WallDrive::Force(f) => (f / (0.75f64.sqrt() * wp.wall_spacing.powi(2)) / rho).sqrt(),
            WallDrive::Velocity(_) => 0.0,
        },
        _ => 0.0,
    };
    shear.max(confining).max(driving)
}

/// Rayleigh wave time of the smallest sphere of species `s`, s.
fn rayleigh_time(params: &SimParams, s: usize, r_min: f64) -> f64 {
    let model = params
        .contact
        .species
        .as_ref()
        .and_then(|m| m.materials.get(s))
        .map_or(&params.contact.model, |m| &m.model);
    let (e, nu) = match model {
        ElasticModel::HertzMindlin {
            youngs_modulus,
            poisson_ratio,
        } => (*youngs_modulus, *poisson_ratio),
        ElasticModel::Linear { .. } => return f64::NAN,
    };
    let g = e / (2.0 * (1.0 + nu));
    let rho = params.particles.species_density(s);
    std::f64::consts::PI * r_min * (rho / g).sqrt() / (0.1631 * nu + 0.8766)
}
