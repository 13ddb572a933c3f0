//! Packing geometry that both scene validators need (`validate` for periodic cells,
//! `wall_shear` for the wall cell): the random close packing fraction and the expected solid
//! volume of the grains. Kept apart so that neither validator imports the other for it.

use crate::sim::ParticleParams;

/// The densest random sphere packing (random close packing, φ ≈ 0.64): the smallest cell a
/// pressure-controlled run can reach, used for the cell-size check, and the φ above which an
/// imposed solid fraction draws a warning (a sheared random packing cannot get there).
pub const PHI_RANDOM_CLOSE: f64 = 0.64;

/// ⟨d³⟩/d³ of diameters uniform in d·(1 ± p): ((1+p)⁴ − (1−p)⁴)/(8p) = 1 + p².
pub fn mean_cube_factor(polydispersity: f64) -> f64 {
    1.0 + polydispersity * polydispersity
}

/// Expected solid volume of the grains (one species or the mixture), m³.
pub fn expected_solid_volume(p: &ParticleParams) -> f64 {
    let one = |n: usize, d: f64, w: f64| {
        n as f64 * std::f64::consts::PI / 6.0 * d.powi(3) * mean_cube_factor(w)
    };
    if p.species.is_empty() {
        one(p.count, p.diameter, p.polydispersity)
    } else {
        p.species
            .iter()
            .map(|s| one(s.count, s.diameter, s.polydispersity))
            .sum()
    }
}
