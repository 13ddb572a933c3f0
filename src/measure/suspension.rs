//! The dimensionless numbers of a sheared suspension from its steady rheology (Boyer,
//! Guazzelli & Pouliquen 2011; issue 6): the viscous number Iv = η_f γ̇/P, the normalised
//! shear and normal viscosities η_s = τ/(η_f γ̇) and η_n = P/(η_f γ̇), and the Stokes number
//! St = ρs γ̇ d²/η_f. γ̇ is imposed (no error), so each error bar follows from that of P or τ.

use super::rheology::{Estimate, Rheology};
use super::Grains;

/// Iv, η_s, η_n (each with its standard error) and St of one run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SuspensionNumbers {
    pub viscous_number: Estimate,
    pub eta_s: Estimate,
    pub eta_n: Estimate,
    pub stokes_number: f64,
}

/// The numbers of `r` for a fluid of viscosity `viscosity` (Pa·s) and grains `g`.
pub fn suspension_numbers(r: &Rheology, g: Grains, viscosity: f64) -> SuspensionNumbers {
    let stress_scale = viscosity * r.shear_rate;
    let p = r.pressure;
    // Iv = η_f γ̇ / P (Boyer et al. 2011); δIv = Iv δP/P to first order.
    let iv = stress_scale / p.value;
    SuspensionNumbers {
        viscous_number: Estimate {
            value: iv,
            err: iv * p.err / p.value.abs(),
        },
        eta_s: Estimate {
            value: r.shear_stress.value / stress_scale,
            err: r.shear_stress.err / stress_scale,
        },
        eta_n: Estimate {
            value: p.value / stress_scale,
            err: p.err / stress_scale,
        },
        // St = ρs γ̇ d²/η_f (= I²/Iv)
        stokes_number: g.density * r.shear_rate * g.diameter * g.diameter / viscosity,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::analyse;
    use crate::sim::Sample;

    #[test]
    fn numbers_follow_their_definitions_and_st_is_i_squared_over_iv() {
        // A steady sample series: P = 200 Pa, τ = 80 Pa, γ̇ = 4/s, η_f = 0.5 Pa·s.
        let samples: Vec<Sample> = (0..400)
            .map(|k| {
                let wiggle = if k % 2 == 0 { 1.0 } else { -1.0 };
                let p = 200.0 + wiggle;
                Sample {
                    strain: k as f64 * 0.01,
                    stress_contact: [[p, -80.0, 0.0], [-80.0, p, 0.0], [0.0, 0.0, p]],
                    solid_fraction: 0.55,
                    shear_rate: 4.0,
                    ..Default::default()
                }
            })
            .collect();
        let g = Grains {
            diameter: 1e-3,
            density: 2500.0,
        };
        let r = analyse(&samples, g, Some(0.0)).unwrap();
        let n = suspension_numbers(&r, g, 0.5);
        assert!((n.viscous_number.value - 0.01).abs() < 1e-12);
        assert!((n.eta_s.value - 40.0).abs() < 1e-9);
        assert!((n.eta_n.value - 100.0).abs() < 1e-9);
        // η_s/η_n = μ, η_n = 1/Iv (laws.md §5)
        assert!((n.eta_s.value / n.eta_n.value - r.mu.value).abs() < 1e-12);
        assert!((n.eta_n.value * n.viscous_number.value - 1.0).abs() < 1e-12);
        let i = r.inertial_number.value;
        assert!((n.stokes_number / (i * i / n.viscous_number.value) - 1.0).abs() < 1e-9);
    }
}
