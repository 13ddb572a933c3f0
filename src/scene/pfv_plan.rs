//! `rheocal plan` of a flow scene: the packing's figures, Kozeny–Carman's permeability as the
//! a-priori estimate, the Darcy velocity and pore Reynolds number under the scene's pressure
//! drop (whether the linear, Stokes-flow throats of PFV apply), and the Darcy time scale.
//!
//! Darcy time: mass balance with Darcy's law in a packing of porosity ε, skeleton of
//! constrained modulus M (∞ for a fixed packing) and fluid of bulk modulus K_f,
//! (ε/K_f + 1/M) ∂p/∂t = ∇·(k/η ∇p), a diffusion with c = k/(η S), S = ε/K_f + 1/M
//! (Terzaghi's c_v = k M/η for an incompressible fluid). A pressure disturbance crosses the
//! drainage length L (the box along the flow axis) in t_D = L²/c = η S L²/k. Fixed grains and
//! an incompressible fluid give S = 0: the pressure field follows the boundaries at once.

//! For a moving scene (`[pfv]` in a wall cell, `moving_pfv_physics`): the pore pressure a
//! dilatancy rate ε̇_v drives in a layer of height H drained at its top and sealed at its base
//! is, by Darcy with a uniform source, p_f = η ε̇_v H²/(2k) at the base; per unit ε̇_v/γ̇ that
//! is Da/2 of P with the shear's Darcy number Da = η γ̇ H²/(k P).

use super::pfv::FlowScene;
use crate::sim::fluid::pfv::domain::Axis;
use serde::Serialize;

/// Ergun's inertial-to-viscous ratio 1.75 Re_p/150 above which the plan warns that the
/// linear (Darcy) throats underestimate the pressure drop (by about this fraction).
pub const INERTIA_WARNING: f64 = 0.01;

/// The solid fraction the moving-scene estimate takes for k (a sheared dense layer).
pub const SHEARED_SOLID_FRACTION_GUESS: f64 = 0.6;

/// The dilatancy rate ε̇_v/γ̇ of a start-up from a dense or loose packing (Δφ/φ ≈ 0.01–0.05 over
/// strains of 0.1–0.5, Pailha & Pouliquen 2009): the transient the estimate is for.
pub const START_UP_DILATANCY_RATE: f64 = 0.05;

/// Start-up pore pressures above this fraction of P make PFV matter in the plan's verdict.
pub const PORE_PRESSURE_MATTERS: f64 = 0.01;

/// The plan's line on the pore pressure of a moving PFV scene: viscosity `eta`, shear rate
/// `rate`, normal stress `pressure` (None at imposed φ), drainage length `height` (the wall
/// cell's gap) and mean diameter `d`, all SI.
pub fn moving_pfv_physics(
    eta: f64,
    rate: f64,
    pressure: Option<f64>,
    height: f64,
    d: f64,
) -> String {
    let phi = SHEARED_SOLID_FRACTION_GUESS;
    let eps = 1.0 - phi;
    let k = d * d * eps.powi(3) / (180.0 * phi * phi);
    let head = format!(
        "pore pressure (PFV): k ≈ {k:.3e} m² (Kozeny–Carman at φ ≈ {phi}), drained top, sealed base, drainage length H = {height:.3e} m"
    );
    let Some(p) = pressure else {
        return format!(
            "{head}; the Darcy number η γ̇ H²/(k P) follows from the measured P at this imposed φ"
        );
    };
    let da = eta * rate * height * height / (k * p);
    let start = 0.5 * da * START_UP_DILATANCY_RATE;
    let verdict = if start > PORE_PRESSURE_MATTERS {
        "PFV matters in start-ups and other transients (dilating layers suck, compacting ones pressurise)"
    } else {
        "PFV is marginal even in start-ups"
    };
    format!(
        "{head}; Darcy number Da = η γ̇ H²/(k P) = {da:.3e}: a dilatancy rate ε̇_v drives p_f ≈ (Da/2)(ε̇_v/γ̇) P at the base, {:.1e} P at a start-up's ε̇_v/γ̇ ≈ {START_UP_DILATANCY_RATE}; {verdict}; steady shear (ε̇_v ≈ 0) carries almost none",
        start
    )
}

/// The plan of a flow scene.
#[derive(Clone, Debug, Serialize)]
pub struct FlowPlan {
    pub grains: usize,
    pub solid_fraction: f64,
    /// Sauter mean diameter Σd³/Σd², m.
    pub sauter_diameter: f64,
    /// d² ε³ / (180 (1 − ε)²), m².
    pub k_kozeny_carman: f64,
    /// Box length along the flow axis, m (None without an axis).
    pub length: Option<f64>,
    pub pressure_drop: Option<f64>,
    /// U = k_KC Δp/(η L), m/s.
    pub darcy_velocity: Option<f64>,
    /// Ergun's Re_p = ρ_f U d/(η (1 − ε)).
    pub pore_reynolds: Option<f64>,
    /// 1.75 Re_p / 150: Ergun's inertial part of the pressure drop relative to the viscous one.
    pub inertia_ratio: Option<f64>,
    /// Storage S = ε/K_f (fixed grains), 1/Pa.
    pub storage: f64,
    /// t_D = η S L²/k_KC, s (0: the pressure is instantaneous).
    pub darcy_time_s: Option<f64>,
    pub verdict: String,
    pub warnings: Vec<String>,
}

/// The plan of flow scene `s` along its axis (`axis` overrides it).
pub fn flow_plan(s: &FlowScene, axis: Option<Axis>) -> FlowPlan {
    let solid: f64 =
        s.r.iter()
            .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
            .sum();
    let phi = solid / s.domain.volume();
    let eps = 1.0 - phi;
    let (s3, s2) =
        s.r.iter()
            .fold((0.0, 0.0), |(a, b), r| (a + r.powi(3), b + r * r));
    let d = 2.0 * s3 / s2;
    let k = d * d * eps.powi(3) / (180.0 * phi * phi);
    let storage = s.fluid_bulk_modulus.map(|kf| eps / kf).unwrap_or(0.0);
    let length = axis.or(s.axis).map(|a| s.domain.size()[a.index()]);
    let darcy_velocity = length
        .zip(s.pressure_drop)
        .map(|(l, dp)| k * dp / (s.viscosity * l));
    let pore_reynolds = darcy_velocity.map(|u| s.fluid_density * u * d / (s.viscosity * phi));
    let inertia_ratio = pore_reynolds.map(|re| 1.75 * re / 150.0);
    let darcy_time_s = length.map(|l| s.viscosity * storage * l * l / k);
    let mut warnings = Vec::new();
    if let Some(x) = inertia_ratio.filter(|x| *x > INERTIA_WARNING) {
        warnings.push(format!(
            "pore Reynolds number {:.3e}: inertia adds ~{:.1} % to the pressure drop (Ergun), which PFV's linear throats leave out",
            pore_reynolds.unwrap_or(0.0),
            100.0 * x
        ));
    }
    let verdict = match darcy_time_s {
        None => "no flow axis: set pfv.axis (or pass --axis to rheocal permeability) for the flux and time scale".into(),
        Some(t) if t == 0.0 => "fixed grains and an incompressible fluid: the pore pressure is a steady Darcy field at every instant; PFV gives the permeability and the drag on each grain".into(),
        Some(t) => format!("a pressure change crosses the packing in t_D = {t:.3e} s (fluid compressibility); PFV gives the permeability and the drag on each grain"),
    };
    FlowPlan {
        grains: s.x.len(),
        solid_fraction: phi,
        sauter_diameter: d,
        k_kozeny_carman: k,
        length,
        pressure_drop: s.pressure_drop,
        darcy_velocity,
        pore_reynolds,
        inertia_ratio,
        storage,
        darcy_time_s,
        verdict,
        warnings,
    }
}

#[cfg(test)]
mod moving_tests {
    use super::*;

    /// Water, γ̇ = 10/s, P = 100 Pa, a 1 cm layer of 1 mm grains: k_KC = d² 0.4³/(180 · 0.6²)
    /// = 9.877e-10 m², Da = η γ̇ H²/(k P) = 10.12, a start-up pore pressure of Da/2 · 0.05 =
    /// 0.25 P (matters); a gas (η = 1.8e-5 Pa·s) at the same rate gives 4.6e-3 P (marginal).
    #[test]
    fn the_darcy_number_of_a_sheared_layer_and_its_verdict() {
        let k: f64 = 1e-6 * 0.4f64.powi(3) / (180.0 * 0.36);
        let da = 1e-3 * 10.0 * 1e-4 / (k * 100.0);
        assert!((da - 10.12).abs() < 0.01, "{da}");
        let water = moving_pfv_physics(1e-3, 10.0, Some(100.0), 1e-2, 1e-3);
        assert!(water.contains(&format!("{da:.3e}")), "{water}");
        assert!(
            water.contains("2.5e-1 P") && water.contains("PFV matters"),
            "{water}"
        );
        let gas = moving_pfv_physics(1.8e-5, 10.0, Some(100.0), 1e-2, 1e-3);
        assert!(
            gas.contains("4.6e-3 P") && gas.contains("marginal"),
            "{gas}"
        );
        let at_phi = moving_pfv_physics(1e-3, 10.0, None, 1e-2, 1e-3);
        assert!(at_phi.contains("measured P"), "{at_phi}");
    }
}
