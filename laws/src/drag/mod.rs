//! Fluid–particle drag laws for DEM–CFD (sheet §9): Stokes, Schiller–Naumann, Gidaspow
//! (Ergun / Wen–Yu, sharp switch and blended), Di Felice, Beetstra–van der Hoef–Kuipers.
//!
//! Conventions (sheet §9): εf = 1 − φ is the voidage, U = |u_f − u_s| ≥ 0 the slip speed,
//! Re_p = εf ρf d U/ηf; β is the momentum-exchange coefficient per unit mixture volume
//! (kg m⁻³ s⁻¹), F a force on one particle (N).

mod beetstra;
mod di_felice;
mod fluid;
mod gidaspow;
mod stokes;

pub use beetstra::Beetstra;
pub use di_felice::DiFelice;
pub use fluid::Fluid;
pub use gidaspow::{Gidaspow, GidaspowBlend, BLEND_SHARPNESS, GIDASPOW_SWITCH_VOIDAGE};
pub use stokes::{
    schiller_naumann_cd, stokes_settling_velocity, StokesDrag, SCHILLER_NAUMANN_RE_MAX,
};
