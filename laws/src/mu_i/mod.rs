//! μ(I) friction laws of dense granular flow: the classical Jop/GDR MiDi law, the
//! Holyoake–McElwaine law that keeps growing at large I, and the Barker–Gray partial
//! regularisation whose low-I branch keeps the equations well-posed.
//!
//! All take the inertial number I = γ̇ d / sqrt(P/ρs) ≥ 0 and return μ = τ/P; every law
//! returns NaN for negative or NaN I.

mod barker;
mod holyoake;
pub(crate) mod jop;

pub use barker::{
    BarkerGray, BarkerGrayClassical, BarkerGrayHm, UpperBranch, DEFAULT_ALPHA, I1_SEARCH_MIN,
    OPENFOAM_I1_ABS_TOL,
};
pub use holyoake::HolyoakeMcElwaine;
pub use jop::Jop;
