//! `rheocal-laws`: dependency-free constitutive laws of dense granular flow and
//! suspensions, for embedding in continuum solvers (Rust, and C/C++/Fortran through the
//! `capi` feature).
//!
//! Every law is a small `Copy` struct of named parameters with a checked constructor
//! `new() -> Result<_, LawError>`, an `#[inline]` `eval`, its analytic derivative `deriv`,
//! an `inverse` where the law is monotone, and batch forms (`eval_slice`, `deriv_slice`)
//! through the `Law1` / `Law2` traits. Outside its domain a law returns NaN; nothing panics.
//! Formulas follow the checked formula sheet (`shared/research/laws.md`), cited by section.
//!
//! # Use
//!
//! ```
//! use rheocal_laws::closure::{Regularisation, ViscosityClosure};
//! use rheocal_laws::mu_i::{BarkerGray, Jop};
//! use rheocal_laws::{well_posedness, AnyLaw, Law1};
//!
//! // Glass beads (Jop et al. 2006): μ(I), its slope and its inverse.
//! let law = Jop::new(20.9f64.to_radians().tan(), 32.76f64.to_radians().tan(), 0.279)?;
//! assert!((law.eval(0.1) - 0.4508880699).abs() < 1e-10);
//! assert!((law.inverse(law.eval(0.1)) - 0.1).abs() < 1e-15);
//! let mut mu = [0.0; 3];
//! law.eval_slice(&[1e-3, 1e-2, 1e-1], &mut mu);
//!
//! // Where it is ill-posed, and the Barker–Gray law that fixes the low-I end.
//! let ranges = well_posedness::ill_posed_ranges(&law, 1e-9, 10.0);
//! assert!((ranges[0].1 - 1.935009e-2).abs() < 1e-8);
//! let regularised = BarkerGray::new(law, 1.9, None)?; // I1 from the criterion
//! assert!(well_posedness::is_well_posed(&regularised, 1e-6));
//!
//! // The viscosity a continuum solver needs, with its floors named.
//! let closure = ViscosityClosure::new(law, 0.5e-3, 2450.0, Regularisation::default())?;
//! let c = closure.eval(10.0, 1000.0); // |γ̇| = 10 1/s, P = 1000 Pa
//! assert!((c.eta - 38.9000941801).abs() < 1e-8);
//!
//! // Any law by name, as the CLI and the fits see them.
//! let drag = AnyLaw::build("gidaspow", &[1.8e-5, 1.2, 1e-3])?;
//! assert!((drag.eval(&[0.4, 1.0]) - 3690.0).abs() < 1e-9);
//! # Ok::<(), rheocal_laws::LawError>(())
//! ```
//!
//! From C: build with `cargo build --release -p rheocal-laws --features capi`, include
//! `laws/include/rheocal_laws.h` and link `target/release/librheocal_laws.a -lm -lpthread -ldl`
//! (see `capi`).
//!
//! # Laws by CLI name (see `registry::laws()` for parameters, units and domains)
//!
//! | family | name | law | arguments → output |
//! |---|---|---|---|
//! | mu_i | `jop` | Jop / GDR MiDi μ(I) | I → mu |
//! | mu_i | `hm` | Holyoake–McElwaine μ(I) | I → mu |
//! | mu_i | `barker` | Barker–Gray regularised, classical upper branch | I → mu |
//! | mu_i | `barker-hm` | Barker–Gray regularised, HM upper branch | I → mu |
//! | dilatancy | `phi-hyperbolic` | Φ = Φmax/(1 + aI) | I → phi |
//! | dilatancy | `phi-linear` | Φ = Φmax − bI | I → phi |
//! | dilatancy | `boyer-phi` | φ = φm/(1 + Iv^½) | Iv → phi |
//! | suspension | `boyer-mu` | Boyer et al. 2011 μ(Iv) | Iv → mu |
//! | suspension | `boyer-eta-s` | Boyer η_s(φ) = τ/(ηf γ̇) | phi → eta_s |
//! | suspension | `boyer-eta-n` | Boyer η_n(φ) = P/(ηf γ̇) | phi → eta_n |
//! | suspension | `boyer-hydro` | 1 + (5/2)φ/(1 − φ/φm) | phi → eta_s |
//! | suspension | `einstein` | 1 + (5/2)φ | phi → eta_s |
//! | suspension | `krieger-dougherty` | (1 − φ/φm)^(−[η]φm) | phi → eta_s |
//! | suspension | `maron-pierce` | (1 − φ/φm)^−2 | phi → eta_s |
//! | suspension | `zarraga` | exp(−2.34φ)(1 − φ/φm)^−3 | phi → eta_s |
//! | suspension | `morris-boulay-s` | Morris–Boulay shear viscosity | phi → eta_s |
//! | suspension | `morris-boulay-n` | Morris–Boulay normal viscosity | phi → eta_n |
//! | suspension | `breard-eta-s` | seed 001 eq. 34, made dimensionally consistent | phi, St → eta_s |
//! | pore_pressure | `mu-eff-pg` | μ(I)(1 − α Pg*) | I, pg_star → mu |
//! | pore_pressure | `mu-eff-ps` | μ(I) Ps* | I, ps_star → mu |
//! | pore_pressure | `mu-dilatancy` | μ(I) + K(φ − φeq(I)) (dilatancy angle) | I, phi → mu |
//! | nonlocal | `kim-kamrin` | μ_loc(I)(Θ_loc(I)/Θ)^p | I, Theta → mu |
//! | nonlocal | `ngf-g-loc` | NGF local fluidity | mu, P → g_loc |
//! | nonlocal | `ngf-xi` | NGF cooperativity length | mu → xi |
//! | drag | `stokes-drag` | 3π ηf d U | U → F |
//! | drag | `gidaspow` | Ergun / Wen–Yu, sharp switch at εf = 0.8 | eps_f, U → beta |
//! | drag | `gidaspow-blend` | Ergun / Wen–Yu, arctangent blend | eps_f, U → beta |
//! | drag | `di-felice` | Di Felice 1994 force | eps_f, U → F |
//! | drag | `beetstra` | Beetstra et al. 2007 normalised drag | phi, Re → F |
//! | numbers | `inertial-number` | γ̇ d/sqrt(P/ρs) | gamma_dot, P → I |
//! | numbers | `viscous-number` | ηf γ̇/P | gamma_dot, P → Iv |
//! | numbers | `theta` | ρs T/P | T, P → Theta |
//! | numbers | `stokes-number` | ρs d² γ̇/ηf | gamma_dot → St |
//! | numbers | `cohesion-number` | F_c/(P d²) | F_c, P → Bo |
//!
//! Also: `well_posedness` (the Barker et al. 2015 criterion C(I) and the ill-posed ranges of
//! any μ(I) law), `closure` (η = μ(I)P/|γ̇| with named pressure floor, shear-rate floor and
//! viscosity cap, and its derivatives), and `numbers` (plain functions, including the
//! granular Bond number).
//!
//! Not implemented, on purpose: the Carrara, Burgisser & Bergantz (2019) lubrication
//! criterion. Only its ingredients are confirmed (the Stokes number, a Froude number and a
//! new Sommerfeld number, plus the crystal content; sheet §10); its two log10 conditions and
//! constants could not be read, and a guessed criterion would give confident wrong answers.
//! The Stokes number it uses is `numbers::stokes_number`.

// Guards that must also reject NaN are written `!(x >= y)` on purpose.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[cfg(feature = "capi")]
pub mod capi;
mod check;
pub mod closure;
pub mod dilatancy;
pub mod drag;
pub mod edges;
mod error;
mod law;
pub mod mu_i;
pub mod nonlocal;
pub mod numbers;
pub mod pore_pressure;
pub mod registry;
mod solve;
pub mod suspension;
#[cfg(test)]
mod testutil;
pub mod well_posedness;

pub use error::LawError;
pub use law::{Law1, Law2};
pub use registry::{find, laws, AnyLaw, LawSpec, ParamSpec};
