//! The law registry: one `LawSpec` per law (CLI name, family, formula, argument and output
//! names, parameter domains and defaults), and `AnyLaw`, a `Copy` enum that builds any law
//! from its name and a flat parameter vector and evaluates it on a slice of arguments.
//! This is what generic fitting, the CLI and the C ABI code against.

mod specs_dilatancy;
mod specs_drag_numbers;
mod specs_mu_i;
mod specs_pore_nonlocal;
mod specs_suspension;

use crate::dilatancy::{BoyerPhi, PhiHyperbolic, PhiLinear};
use crate::drag::{Beetstra, DiFelice, Gidaspow, GidaspowBlend, StokesDrag};
use crate::error::LawError;
use crate::law::{Law1, Law2};
use crate::mu_i::{BarkerGrayClassical, BarkerGrayHm, HolyoakeMcElwaine, Jop};
use crate::nonlocal::{CooperativityLength, KimKamrin, NgfFluidity};
use crate::numbers::{CohesionNumber, InertialNumber, StokesNumber, ThetaNumber, ViscousNumber};
use crate::pore_pressure::{DilatancyAngle, MuEffPg, MuEffPs};
use crate::suspension::*;

/// One parameter of a law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpec {
    /// Name as used by the CLI and in parameter files, e.g. "mu_s".
    pub name: &'static str,
    /// SI unit, "1" for dimensionless.
    pub unit: &'static str,
    /// One line: what it is.
    pub doc: &'static str,
    /// Lower end of the domain the checked constructor accepts (−∞ for none). Whether the end
    /// itself is accepted is said in `doc`; cross-parameter rules (μ2 > μs) are checked too.
    pub lower: f64,
    /// Upper end of that domain (+∞ for none).
    pub upper: f64,
    /// `Some(v)`: optional, fixed at v unless a fit frees it; `Some(NAN)`: derived when not
    /// given (e.g. barker I1); `None`: required.
    pub default: Option<f64>,
    /// A typical (published where one exists) value: a start for fits and for examples.
    pub typical: f64,
}

/// One law of the registry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LawSpec {
    /// CLI name, kebab-case, e.g. "jop".
    pub name: &'static str,
    /// "mu_i", "dilatancy", "suspension", "pore_pressure", "nonlocal", "drag", "numbers".
    pub family: &'static str,
    /// Formula and reference in one line.
    pub summary: &'static str,
    /// Argument names in order (= record column names: "I", "Iv", "phi", "pg_star", ...).
    pub args: &'static [&'static str],
    /// Name of the value (record column name): "mu", "phi", "eta_s", ...
    pub output: &'static str,
    /// An argument vector inside the domain (for examples, help texts and tests).
    pub example: &'static [f64],
    /// Parameters in the order `AnyLaw::build` takes them.
    pub params: &'static [ParamSpec],
}

impl LawSpec {
    /// The parameter called `name`, if any.
    pub fn param(&self, name: &str) -> Option<&'static ParamSpec> {
        self.params.iter().find(|p| p.name == name)
    }
    /// The typical parameter vector (defaults where given, `typical` otherwise).
    pub fn typical_values(&self) -> Vec<f64> {
        self.params.iter().map(|p| p.typical).collect()
    }
}

/// A law that the registry can build from a flat parameter vector (crate-internal: the
/// public entry is `AnyLaw::build`, which checks the vector length first).
pub(crate) trait Registered: Sized {
    /// Its registry entry.
    const SPEC: LawSpec;
    /// Build from values in `SPEC.params` order, defaults already filled in (NaN marks an
    /// optional parameter to derive).
    fn from_values(v: &[f64]) -> Result<Self, LawError>;
    /// The resolved parameter values, `SPEC.params` order.
    fn values(&self) -> Vec<f64>;
}

/// `eval_at` for a one-argument law.
#[inline]
pub(crate) fn at1<L: Law1>(law: &L, x: &[f64]) -> f64 {
    match x {
        [a] => law.eval(*a),
        _ => f64::NAN,
    }
}
/// `deriv_at` for a one-argument law.
#[inline]
pub(crate) fn dat1<L: Law1>(law: &L, x: &[f64]) -> f64 {
    match x {
        [a] => law.deriv(*a),
        _ => f64::NAN,
    }
}
/// `eval_at` for a two-argument law.
#[inline]
pub(crate) fn at2<L: Law2>(law: &L, x: &[f64]) -> f64 {
    match x {
        [a, b] => law.eval(*a, *b),
        _ => f64::NAN,
    }
}
/// `deriv_at` (∂/∂ first argument) for a two-argument law.
#[inline]
pub(crate) fn dat2<L: Law2>(law: &L, x: &[f64]) -> f64 {
    match x {
        [a, b] => law.deriv(*a, *b),
        _ => f64::NAN,
    }
}

/// Room for a law name and its NUL in `C_NAMES` (names are checked to fit by a test).
pub(crate) const C_NAME_LEN: usize = 32;

/// `name` as a NUL-terminated byte array (truncated to `C_NAME_LEN − 1` bytes).
const fn nul_terminated(name: &str) -> [u8; C_NAME_LEN] {
    let bytes = name.as_bytes();
    let mut out = [0u8; C_NAME_LEN];
    let mut k = 0;
    while k < bytes.len() && k < C_NAME_LEN - 1 {
        out[k] = bytes[k];
        k += 1;
    }
    out
}

/// The optional parameter `v`, or `None` when it is NaN (= derive it).
pub(crate) fn optional(v: f64) -> Option<f64> {
    if v.is_nan() {
        None
    } else {
        Some(v)
    }
}

macro_rules! registry {
    ($($variant:ident => $ty:ty, $at:ident, $dat:ident;)*) => {
        /// Any registered law, by value. Build it with `AnyLaw::build(name, values)`.
        ///
        /// `repr(u32)`: the variant tag is a leading u32 with values 0.. in registry order and
        /// every payload is plain f64 fields, so the C ABI can check a handle's tag before use.
        #[repr(u32)]
        #[derive(Clone, Copy, Debug)]
        pub enum AnyLaw { $($variant($ty)),* }

        static LAWS: &[LawSpec] = &[$(<$ty as Registered>::SPEC),*];

        /// The law names NUL-terminated, in registry order, for the C ABI.
        #[allow(dead_code)] // read by the `capi` feature only
        pub(crate) static C_NAMES: &[[u8; C_NAME_LEN]] = &[$(nul_terminated(<$ty as Registered>::SPEC.name)),*];

        impl AnyLaw {
            fn build_resolved(name: &str, v: &[f64]) -> Option<Result<AnyLaw, LawError>> {
                $(if name == <$ty as Registered>::SPEC.name {
                    return Some(<$ty as Registered>::from_values(v).map(AnyLaw::$variant));
                })*
                None
            }
            /// The law's registry entry.
            pub fn spec(&self) -> &'static LawSpec {
                match self { $(AnyLaw::$variant(_) => &<$ty as Registered>::SPEC),* }
            }
            /// The resolved parameter values (derived ones filled in), in spec order.
            pub fn params(&self) -> Vec<f64> {
                match self { $(AnyLaw::$variant(l) => l.values()),* }
            }
            /// The value at `x` (`x.len() == spec().args.len()`); NaN outside the domain or on
            /// wrong arity, never a panic.
            #[inline]
            pub fn eval(&self, x: &[f64]) -> f64 {
                match self { $(AnyLaw::$variant(l) => $at(l, x)),* }
            }
            /// ∂/∂(first argument) at `x`; NaN outside the domain or on wrong arity.
            #[inline]
            pub fn deriv(&self, x: &[f64]) -> f64 {
                match self { $(AnyLaw::$variant(l) => $dat(l, x)),* }
            }
        }
    };
}

// Variant => law type, evaluation and derivative adaptors (by arity).
registry! {
    Jop => Jop, at1, dat1;
    Hm => HolyoakeMcElwaine, at1, dat1;
    Barker => BarkerGrayClassical, at1, dat1;
    BarkerHm => BarkerGrayHm, at1, dat1;
    PhiHyperbolic => PhiHyperbolic, at1, dat1;
    PhiLinear => PhiLinear, at1, dat1;
    BoyerPhi => BoyerPhi, at1, dat1;
    BoyerMu => BoyerMu, at1, dat1;
    BoyerEtaS => BoyerEtaS, at1, dat1;
    BoyerEtaN => BoyerEtaN, at1, dat1;
    BoyerHydro => BoyerHydro, at1, dat1;
    Einstein => Einstein, at1, dat1;
    KriegerDougherty => KriegerDougherty, at1, dat1;
    MaronPierce => MaronPierce, at1, dat1;
    Zarraga => Zarraga, at1, dat1;
    MorrisBoulayS => MorrisBoulayS, at1, dat1;
    MorrisBoulayN => MorrisBoulayN, at1, dat1;
    BreardEtaS => BreardEtaS, at2, dat2;
    MuEffPg => MuEffPg, at2, dat2;
    MuEffPs => MuEffPs, at2, dat2;
    MuDilatancy => DilatancyAngle, at2, dat2;
    KimKamrin => KimKamrin, at2, dat2;
    NgfGLoc => NgfFluidity, at2, dat2;
    NgfXi => CooperativityLength, at1, dat1;
    StokesDrag => StokesDrag, at1, dat1;
    Gidaspow => Gidaspow, at2, dat2;
    GidaspowBlend => GidaspowBlend, at2, dat2;
    DiFelice => DiFelice, at2, dat2;
    Beetstra => Beetstra, at2, dat2;
    InertialNumber => InertialNumber, at2, dat2;
    ViscousNumber => ViscousNumber, at2, dat2;
    Theta => ThetaNumber, at2, dat2;
    StokesNumber => StokesNumber, at1, dat1;
    CohesionNumber => CohesionNumber, at2, dat2;
}

/// Every registered law.
pub fn laws() -> &'static [LawSpec] {
    LAWS
}

/// The law called `name` (CLI name), if registered.
pub fn find(name: &str) -> Option<&'static LawSpec> {
    LAWS.iter().find(|s| s.name == name)
}

impl AnyLaw {
    /// Build the law `name` from `values` in `spec.params` order. Missing trailing values and
    /// NaN values take the parameter's default; NaN for a "derived" parameter (default
    /// `Some(NAN)`) lets the law derive it; NaN or a missing value for a required parameter
    /// is a `MissingParam` error.
    pub fn build(name: &str, values: &[f64]) -> Result<AnyLaw, LawError> {
        let spec = find(name).ok_or_else(|| LawError::UnknownLaw {
            name: name.to_string(),
        })?;
        if values.len() > spec.params.len() {
            return Err(LawError::WrongParamCount {
                law: spec.name,
                expected: spec.params.len(),
                got: values.len(),
            });
        }
        let mut resolved = Vec::with_capacity(spec.params.len());
        for (k, p) in spec.params.iter().enumerate() {
            let v = values.get(k).copied().unwrap_or(f64::NAN);
            resolved.push(match (v.is_nan(), p.default) {
                (false, _) => v,
                (true, Some(d)) => d,
                (true, None) => {
                    return Err(LawError::MissingParam {
                        law: spec.name,
                        param: p.name,
                    })
                }
            });
        }
        match AnyLaw::build_resolved(name, &resolved) {
            Some(r) => r,
            None => Err(LawError::UnknownLaw {
                name: name.to_string(),
            }),
        }
    }

    /// `out[k] = eval(points[k])` for argument vectors packed row-major in `x`
    /// (`x.len() = n · args`); stops at the shorter of the two.
    pub fn eval_slice(&self, x: &[f64], out: &mut [f64]) {
        self.map_points(x, out, AnyLaw::eval);
    }

    /// `out[k] = deriv(points[k])`, packed like `eval_slice`.
    pub fn deriv_slice(&self, x: &[f64], out: &mut [f64]) {
        self.map_points(x, out, AnyLaw::deriv);
    }

    fn map_points(&self, x: &[f64], out: &mut [f64], f: fn(&AnyLaw, &[f64]) -> f64) {
        let n = self.spec().args.len().max(1);
        for (o, p) in out.iter_mut().zip(x.chunks_exact(n)) {
            *o = f(self, p);
        }
    }
}

/// A required parameter's spec (const helper for the spec tables).
pub(crate) const fn required(
    name: &'static str,
    unit: &'static str,
    doc: &'static str,
    lower: f64,
    upper: f64,
    typical: f64,
) -> ParamSpec {
    let mut p = optional_param(name, unit, doc, lower, upper, f64::NAN, typical);
    p.default = None;
    p
}

/// An optional parameter's spec: `default` NaN means "derived when not given".
pub(crate) const fn optional_param(
    name: &'static str,
    unit: &'static str,
    doc: &'static str,
    lower: f64,
    upper: f64,
    default: f64,
    typical: f64,
) -> ParamSpec {
    ParamSpec {
        name,
        unit,
        doc,
        lower,
        upper,
        default: Some(default),
        typical,
    }
}
