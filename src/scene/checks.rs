//! Range checks on scene values, each producing the one-line message the user sees:
//! `contact.restitution must be in (0, 1], got 1.3`.

use std::fmt;

/// An interval of allowed values, open or closed at each end (±∞ for no bound).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub lo: f64,
    pub lo_open: bool,
    pub hi: f64,
    pub hi_open: bool,
}

impl Range {
    /// (0, ∞)
    pub const POSITIVE: Range = Range {
        lo: 0.0,
        lo_open: true,
        hi: f64::INFINITY,
        hi_open: true,
    };
    /// [0, ∞)
    pub const NON_NEGATIVE: Range = Range {
        lo: 0.0,
        lo_open: false,
        hi: f64::INFINITY,
        hi_open: true,
    };

    pub const fn open_closed(lo: f64, hi: f64) -> Range {
        Range {
            lo,
            lo_open: true,
            hi,
            hi_open: false,
        }
    }
    pub const fn closed_open(lo: f64, hi: f64) -> Range {
        Range {
            lo,
            lo_open: false,
            hi,
            hi_open: true,
        }
    }
    pub const fn open(lo: f64, hi: f64) -> Range {
        Range {
            lo,
            lo_open: true,
            hi,
            hi_open: true,
        }
    }
    pub const fn closed(lo: f64, hi: f64) -> Range {
        Range {
            lo,
            lo_open: false,
            hi,
            hi_open: false,
        }
    }

    pub fn contains(&self, v: f64) -> bool {
        let above = if self.lo_open {
            v > self.lo
        } else {
            v >= self.lo
        };
        let below = if self.hi_open {
            v < self.hi
        } else {
            v <= self.hi
        };
        above && below
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.lo.is_finite(), self.hi.is_finite()) {
            (true, false) => write!(f, "{} {}", if self.lo_open { ">" } else { "≥" }, self.lo),
            (false, true) => write!(f, "{} {}", if self.hi_open { "<" } else { "≤" }, self.hi),
            _ => write!(
                f,
                "in {}{}, {}{}",
                if self.lo_open { "(" } else { "[" },
                self.lo,
                self.hi,
                if self.hi_open { ")" } else { "]" }
            ),
        }
    }
}

/// `value` if it is finite and inside `range`, else the message naming `key`.
pub fn check(key: &str, value: f64, range: Range) -> Result<f64, String> {
    if !value.is_finite() {
        return Err(format!("{key} must be a finite number, got {value}"));
    }
    if !range.contains(value) {
        return Err(format!("{key} must be {range}, got {value}"));
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_key_the_range_and_the_value() {
        assert_eq!(
            check("contact.restitution", 1.3, Range::open_closed(0.0, 1.0)).unwrap_err(),
            "contact.restitution must be in (0, 1], got 1.3"
        );
        assert_eq!(
            check("particles.density", -1.0, Range::POSITIVE).unwrap_err(),
            "particles.density must be > 0, got -1"
        );
        assert_eq!(check("contact.friction", 0.0, Range::NON_NEGATIVE), Ok(0.0));
        assert_eq!(
            check("x", f64::NAN, Range::NON_NEGATIVE).unwrap_err(),
            "x must be a finite number, got NaN"
        );
        assert_eq!(
            check("x", f64::INFINITY, Range::POSITIVE).unwrap_err(),
            "x must be a finite number, got inf"
        );
        assert!(check("x", 1.0, Range::open_closed(0.0, 1.0)).is_ok());
        assert!(check("x", 0.0, Range::open_closed(0.0, 1.0)).is_err());
        assert!(check("x", 0.0, Range::closed_open(0.0, 1.0)).is_ok());
        assert!(check("x", 1.0, Range::closed_open(0.0, 1.0)).is_err());
    }
}

/// Poisson ratio range the Hertz–Mindlin law accepts: (−1, 0.5), open at both ends. ν = 0.5
/// is an incompressible solid, the limit of the compressible elastic bodies the Hertz and
/// Mindlin contact solutions assume, and the engine refuses it (`sim::validate`); the scene
/// check refuses it first, so that the message names the file and the key.
pub const POISSON_RANGE: Range = Range::open(-1.0, 0.5);
