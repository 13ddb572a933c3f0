//! One-dimensional coarse-graining kernels (Weinhart et al. 2012, Granular Matter 14, 289;
//! Babic 1997): a normalised ψ(y) of width w, its cumulative C(y) = ∫_{−∞}^{y} ψ and the
//! partial first moment M(y) = ∫_{|y|}^{∞} t ψ(t) dt, so that the antiderivative of C is
//! G(y) = y C(y) + M(y). Bin averages of point and segment (branch-vector) contributions are
//! differences of C and G, which is why a profile integrates to the particle totals exactly.
//!
//! - Gaussian: ψ = s exp(−y²/2w²)/(√(2π) w) (w the standard deviation), cut at 5 w and
//!   renormalised (s − 1 = 5.7e-7). C and G are read from a table of the unit kernel
//!   (`gaussian_table`: cubic Hermite pieces, no `exp` per evaluation — a profile snapshot
//!   evaluates them at every bin edge of every particle and pair).
//! - Lucy (1-D): ψ = (5/4c)(1 − 6u² + 8u³ − 3u⁴), u = |y|/c < 1, cutoff c = w (the MercuryDPM
//!   convention: the width is the cutoff; the standard deviation is 0.309 c).

use super::gaussian_table::{
    unit_cumulative, unit_cumulative_integral, unit_density, unit_moment, UNIT_REACH,
};
use serde::{Deserialize, Serialize};

/// Half-width of a Gaussian's support in standard deviations: the kernel is cut there and
/// renormalised (`gaussian_table::UNIT_REACH`), so C reaches 0 and 1 continuously, and the
/// profile conserves the totals exactly whatever the reach (C differences telescope).
pub const GAUSSIAN_REACH_SIGMAS: f64 = UNIT_REACH;

/// A coarse-graining kernel and its width, m.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Kernel {
    Gaussian { width: f64 },
    Lucy { width: f64 },
}

impl Kernel {
    /// Distance beyond which ψ vanishes, m.
    pub fn reach(&self) -> f64 {
        match *self {
            Kernel::Gaussian { width } => GAUSSIAN_REACH_SIGMAS * width,
            Kernel::Lucy { width } => width,
        }
    }
    /// ψ(y), 1/m.
    #[inline]
    pub fn density(&self, y: f64) -> f64 {
        match *self {
            Kernel::Gaussian { width } => unit_density(y / width) / width,
            Kernel::Lucy { width } => {
                let u = y.abs() / width;
                if u >= 1.0 {
                    0.0
                } else {
                    1.25 / width * (1.0 - 6.0 * u * u + 8.0 * u * u * u - 3.0 * u.powi(4))
                }
            }
        }
    }
    /// C(y) = ∫_{−∞}^{y} ψ, exactly 0 and 1 beyond the reach.
    #[inline]
    pub fn cumulative(&self, y: f64) -> f64 {
        if y <= -self.reach() {
            return 0.0;
        }
        if y >= self.reach() {
            return 1.0;
        }
        match *self {
            Kernel::Gaussian { width } => unit_cumulative(y / width),
            Kernel::Lucy { width } => {
                let u = y.abs() / width;
                let half = 1.25 * (u - 2.0 * u.powi(3) + 2.0 * u.powi(4) - 0.6 * u.powi(5));
                0.5 + y.signum() * half
            }
        }
    }
    /// M(y) = ∫_{|y|}^{∞} t ψ(t) dt, m.
    #[inline]
    fn moment(&self, y: f64) -> f64 {
        if y.abs() >= self.reach() {
            return 0.0;
        }
        match *self {
            Kernel::Gaussian { width } => width * unit_moment(y / width),
            Kernel::Lucy { width } => {
                let q = |s: f64| 0.5 * s * s - 1.5 * s.powi(4) + 1.6 * s.powi(5) - 0.5 * s.powi(6);
                1.25 * width * (q(1.0) - q(y.abs() / width))
            }
        }
    }
    /// G(y) = ∫_{−∞}^{y} C = y C(y) + M(y), m (exactly 0 below and y above the reach).
    #[inline]
    pub fn cumulative_integral(&self, y: f64) -> f64 {
        if y <= -self.reach() {
            return 0.0;
        }
        if y >= self.reach() {
            return y;
        }
        match *self {
            // G(y) = w Ĝ(y/w) for the unit Gaussian's Ĝ.
            Kernel::Gaussian { width } => width * unit_cumulative_integral(y / width),
            Kernel::Lucy { .. } => y * self.cumulative(y) + self.moment(y),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    fn kernels() -> [Kernel; 2] {
        [Kernel::Gaussian { width: 0.7 }, Kernel::Lucy { width: 1.3 }]
    }
    #[test]
    fn cumulative_and_its_integral_match_quadrature_of_the_density() {
        for k in kernels() {
            let n = 200_000;
            let (a, b) = (-k.reach(), k.reach());
            let h = (b - a) / n as f64;
            let (mut c, mut g) = (0.0, 0.0);
            for s in 0..n {
                let y = a + (s as f64 + 0.5) * h;
                let c_mid = c + 0.5 * h * k.density(y);
                c += h * k.density(y);
                g += h * c_mid;
                let y1 = a + (s + 1) as f64 * h;
                if s % 20_000 == 19_999 {
                    assert!(
                        (k.cumulative(y1) - c).abs() < 3e-7,
                        "{k:?} C({y1}) {} vs {c}",
                        k.cumulative(y1)
                    );
                    assert!(
                        (k.cumulative_integral(y1) - g).abs() < 3e-7,
                        "{k:?} G({y1})"
                    );
                }
            }
            assert!((c - 1.0).abs() < 1e-9, "{k:?} mass {c}");
        }
    }
    #[test]
    fn lucy_standard_deviation_is_0_309_of_its_cutoff() {
        let k = Kernel::Lucy { width: 1.0 };
        let n = 100_000;
        let var: f64 = (0..n)
            .map(|s| {
                let y = -1.0 + 2.0 * (s as f64 + 0.5) / n as f64;
                y * y * k.density(y) * 2.0 / n as f64
            })
            .sum();
        // 2·(5/4)·(−3/7 + 4/3 − 6/5 + 1/3) = 2/21.
        assert!((var - 2.0 / 21.0).abs() < 1e-8, "{var}");
    }
}
