//! `LawError`: the typed error of every checked constructor and of the registry.
//! Each message is one line that names the parameter, the rule and the value given.

mod display;

/// Why a law could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum LawError {
    /// A parameter was NaN or infinite.
    NotFinite { param: &'static str, value: f64 },
    /// A parameter was below its lower bound (`strict`: the bound itself is rejected too).
    TooSmall {
        param: &'static str,
        value: f64,
        min: f64,
        strict: bool,
    },
    /// A parameter was above its upper bound (`strict`: the bound itself is rejected too).
    TooLarge {
        param: &'static str,
        value: f64,
        max: f64,
        strict: bool,
    },
    /// A parameter must exceed another one (e.g. mu_2 > mu_s).
    NotGreater {
        param: &'static str,
        value: f64,
        other: &'static str,
        other_value: f64,
    },
    /// The registry does not know this law name.
    UnknownLaw { name: String },
    /// The registry was given the wrong number of parameter values.
    WrongParamCount {
        law: &'static str,
        expected: usize,
        got: usize,
    },
    /// A required parameter was not given (NaN where no default exists).
    MissingParam {
        law: &'static str,
        param: &'static str,
    },
    /// A derived quantity could not be found (e.g. no well-posed range to place I1 in).
    Underivable { param: &'static str, reason: String },
}

impl std::error::Error for LawError {}
