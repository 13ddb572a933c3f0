//! The flow to expect in a wall cell driven by a force, before running it (`rheocal plan`):
//! the imposed wall shear stress, its ratio to the normal stress, and the inertial number and
//! shear rate a μ(I) rheology gives at that ratio. An estimate: the μ(I) is a published one,
//! not the scene's grains', and the flow is assumed uniform across the gap.

use crate::sim::params::{WallDrive, WallLoad, WallShearParams};
use rheocal_laws::mu_i::Jop;
use serde::Serialize;

/// μ(I) of the estimate: Jop, Forterre & Pouliquen 2006 for glass beads, μs = tan 20.9°,
/// μ2 = tan 32.76°, I0 = 0.279 (laws.md §1). Frictional DEM spheres (μp ≈ 0.5) sit near it
/// (GDR MiDi 2004); the scene's own grains may differ by ~10 % in μ, hence a factor ~2 in I.
pub const ESTIMATE_MU_I: [f64; 3] = [0.38186287, 0.64346838, 0.279];
/// How the estimate is labelled in the plan.
pub const ESTIMATE_BASIS: &str =
    "estimate from τ/P and the glass-bead μ(I) of Jop et al. 2006 (μs 0.382, μ2 0.643, I0 0.279), uniform shear across the gap";

/// The expected flow of a force-driven wall cell.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WallForceEstimate {
    /// Imposed force per top-wall particle, N.
    pub wall_force: f64,
    /// τ = N f / A: the force on the N top-wall particles over the wall area A, Pa.
    pub wall_shear_stress: f64,
    /// τ/P with P the imposed normal stress on the top wall.
    pub stress_ratio: f64,
    /// I with μ(I) = τ/P: 0 below μs (the cell creeps or stops), None at or above μ2 (no
    /// steady μ(I) flow: the wall keeps accelerating).
    pub inertial_number: Option<f64>,
    /// γ̇ = I √(P/ρs)/d, 1/s.
    pub shear_rate: Option<f64>,
    /// γ̇ × gap, m/s.
    pub wall_velocity: Option<f64>,
    /// What the numbers rest on (`ESTIMATE_BASIS`).
    pub basis: &'static str,
}

/// The estimate for a wall cell of mean grain diameter `d` and density `rho`; `None` unless
/// the top wall is driven by a force and held by a pressure (at a fixed gap P is measured).
pub fn estimate(wp: &WallShearParams, d: f64, rho: f64) -> Option<WallForceEstimate> {
    let (WallDrive::Force(f), WallLoad::Pressure(pressure)) = (wp.drive, wp.load) else {
        return None;
    };
    let (nx, nz) = crate::sim::walls::lattice_counts(wp);
    let area = nx as f64 * wp.wall_spacing * nz as f64 * 0.5 * 3f64.sqrt() * wp.wall_spacing;
    let tau = f * (nx * nz) as f64 / area;
    let ratio = tau / pressure;
    let [mu_s, mu_2, i0] = ESTIMATE_MU_I;
    let law = Jop::new(mu_s, mu_2, i0).expect("constant μ(I) parameters are valid");
    let inertial_number = if ratio < mu_s {
        Some(0.0)
    } else if ratio >= mu_2 {
        None
    } else {
        Some(law.inverse(ratio))
    };
    let shear_rate = inertial_number.map(|i| i * (pressure / rho).sqrt() / d);
    Some(WallForceEstimate {
        wall_force: f,
        wall_shear_stress: tau,
        stress_ratio: ratio,
        inertial_number,
        shear_rate,
        wall_velocity: shear_rate.map(|g| g * wp.gap),
        basis: ESTIMATE_BASIS,
    })
}
