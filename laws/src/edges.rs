//! The guards that keep the laws free of floating-point exceptions at the edges of their
//! domains — I = 0, Iv = 0, φ = 0, subnormal and very large arguments — so that a host
//! running with division-by-zero, invalid and overflow traps enabled (C's
//! `feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW)`, `gfortran
//! -ffpe-trap=invalid,zero,overflow`) never stops inside a law. Limits that are infinite
//! (μ'(0) of Barker–Gray, dφ/dIv at Iv = 0) are returned as the constant ±∞, without the
//! division that would raise the flag. The exported modules use the same guards, so they
//! agree with this crate to the last bit on both sides of each.

/// Above this argument the laws switch to division-first forms: the products of the
/// ordinary path ((I0 + I)², μ∞ I², (μ2 − μs) I, a I) could overflow beyond it, while
/// 1e150² = 1e300 still leaves a factor 1e8 below `f64::MAX` for the parameters that
/// multiply it. Up to it, every law computes exactly as it always did.
pub const LARGE_ARG: f64 = 1e150;

/// Derivatives with a 1/I factor (Barker–Gray's low branch, Kim–Kamrin) are evaluated at
/// this I when given a subnormal one (0 < I < it): there 1/I alone is within a factor 4 of
/// `f64::MAX` and the slope can overflow. The value of the law is still computed at the
/// true I; only its slope is held at the one of I = 2.2e-308, finite.
pub const SUBNORMAL_FLOOR: f64 = f64::MIN_POSITIVE;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn large_arg_squared_leaves_room_below_max() {
        assert!(LARGE_ARG * LARGE_ARG * 1e8 < f64::MAX);
        // 1/I at the floor is 2^1022: a factor 4 below f64::MAX, room for the slope.
        assert_eq!(1.0 / SUBNORMAL_FLOOR, 2f64.powi(1022));
    }
}
