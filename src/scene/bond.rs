//! The Bond (cohesion) number of a scene, Bo = F_c/(P d²) (laws.md §11: the pressure-based
//! cohesion number of dense rheology in 3D): the largest cohesive force of a contact between
//! two mean spheres over the typical contact force P d² of the confinement.
//!
//! F_c is, for JKR, the pull-off force 1.5 π Γ R* with R* = d/4; for SJKR, k·A at the overlap
//! δ_P where the dry contact carries P d² (linear: δ_P = P d²/kn; Hertz: (4/3) E* √(d/4) δ_P^{3/2}
//! = P d²), A = π(Rδ − δ²/4) the equal-sphere intersection area (laws.md §11: "F_c,max ≈ k A(δ_max)").

use crate::sim::contact::cohesion_sjkr::Sjkr;
use crate::sim::contact::Jkr;
use crate::sim::{CohesionModel, ElasticModel, SimParams};

/// Largest cohesive force of a mean-sphere contact under the confining pressure `p`, N.
pub fn cohesive_force(params: &SimParams, pressure: f64) -> Option<f64> {
    let c = params.contact.cohesion.as_ref()?;
    let d = params.particles.diameter;
    Some(match c.model {
        CohesionModel::Jkr { work_of_adhesion } => Jkr {
            work_of_adhesion,
            e_star: f64::NAN, // the pull-off force does not involve E*
        }
        .pull_off_force(0.25 * d),
        CohesionModel::Sjkr { energy_density } => {
            let load = pressure * d * d;
            let overlap = match params.contact.model {
                ElasticModel::Linear { kn, .. } => load / kn,
                ElasticModel::HertzMindlin {
                    youngs_modulus,
                    poisson_ratio,
                } => {
                    let e_star = youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
                    (load / (4.0 / 3.0 * e_star * (0.25 * d).sqrt())).powf(2.0 / 3.0)
                }
            };
            Sjkr { energy_density }.force_at_overlap(d, overlap)
        }
    })
}

/// Bo = F_c/(P d²); `None` for a dry scene.
pub fn bond_number(params: &SimParams, pressure: f64) -> Option<f64> {
    let d = params.particles.diameter;
    cohesive_force(params, pressure).map(|f| f / (pressure * d * d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::*;

    fn params(model: ElasticModel, cohesion: CohesionModel) -> SimParams {
        SimParams {
            particles: ParticleParams {
                count: 10,
                diameter: 1e-3,
                polydispersity: 0.0,
                density: 2500.0,
                species: Vec::new(),
            },
            contact: ContactParams {
                model,
                restitution: 0.5,
                friction: 0.5,
                rolling_friction: 0.0,
                cohesion: Some(CohesionParams {
                    model: cohesion,
                    pairs: None,
                }),
                species: None,
            },
            cell: CellParams {
                kind: CellKind::PeriodicShear,
                aspect: [1.0; 3],
            },
            control: ControlParams {
                shear_rate: 1.0,
                target: Target::Pressure(100.0),
                pressure_gain: 0.5,
            },
            run: RunParams {
                strain: 1.0,
                steady_strain: None,
                timestep_fraction: 0.05,
                seed: 1,
                threads: 1,
                sample_strain: 0.01,
                load_packing: None,
                save_packing: None,
            },
            suspension: None,
        }
    }

    #[test]
    fn jkr_bond_number_is_the_pull_off_force_over_p_d2() {
        let p = params(
            ElasticModel::HertzMindlin {
                youngs_modulus: 1e7,
                poisson_ratio: 0.3,
            },
            CohesionModel::Jkr {
                work_of_adhesion: 0.1,
            },
        );
        // 1.5 π · 0.1 · 2.5e-4 / (100 · 1e-6) = 1.1780972
        let bo = bond_number(&p, 100.0).unwrap();
        assert!((bo - 1.178_097_245_096_172).abs() < 1e-12, "{bo}");
    }
    #[test]
    fn sjkr_bond_number_uses_the_area_at_the_confining_overlap() {
        let p = params(
            ElasticModel::Linear {
                kn: 1e3,
                tangential_ratio: 0.5,
                tangential_damping_ratio: 0.5,
            },
            CohesionModel::Sjkr {
                energy_density: 3e5,
            },
        );
        // δ = P d²/kn = 1e-7 m; A = π(5e-4·1e-7 − 2.5e-15) ; Bo = 3e5 A/(1e-4).
        let a = std::f64::consts::PI * (5e-4 * 1e-7 - 0.25 * 1e-14);
        let bo = bond_number(&p, 100.0).unwrap();
        assert!((bo / (3e5 * a / 1e-4) - 1.0).abs() < 1e-12, "{bo}");
    }
}
