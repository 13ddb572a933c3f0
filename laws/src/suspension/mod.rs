//! Dense-suspension rheology: Boyer, Guazzelli & Pouliquen (2011) μ(Iv), η_s(φ), η_n(φ);
//! the relative-viscosity laws of Einstein, Krieger–Dougherty, Maron–Pierce, Zarraga and
//! Morris–Boulay; and the unified granular–suspension viscosity of seed 001 eq. 34.
//!
//! Viscosities are relative (η/ηf) and take the solid fraction φ; their domain is
//! 0 ≤ φ < φm (NaN elsewhere). All diverge at φm: hosts clamp φ/φm below 1 (SedFoam 0.99).

mod boyer;
mod breard;
mod jamming;
mod viscosity;

pub use boyer::{BoyerEtaN, BoyerEtaS, BoyerHydro, BoyerMu};
pub use breard::BreardEtaS;
pub use viscosity::{
    Einstein, KriegerDougherty, MaronPierce, MorrisBoulayN, MorrisBoulayS, Zarraga,
    EINSTEIN_INTRINSIC, ZARRAGA_EXP,
};
