//! The unit Gaussian truncated at ±`UNIT_REACH` and renormalised, ψ = s φ on |u| < R
//! (φ the standard normal density, s = 1/(1 − 2Φ(−R))): its cumulative Ĉ(u) = ∫_{−R}^{u} ψ
//! and the antiderivative Ĝ(u) = ∫_{−R}^{u} Ĉ = u Ĉ(u) + s (φ(u) − φ(R)), read from a table of
//! cubic Hermite pieces: a profile snapshot evaluates C and G of its kernel at every bin edge
//! of every particle and contact, and one `exp` per evaluation was half the cost of a
//! wall-cell run. The nodes hold exact derivatives (Ĉ' = φ, Ĝ' = Ĉ), so the pieces join with
//! continuous value and slope, and the error of a piece is at most Δ⁴/384 · max|f''''|
//! (Δ = 1/`NODES_PER_SIGMA`): below 1e-10 for Ĉ (max|φ'''| = 0.55) and Ĝ (max|φ''| = 0.40).
//!
//! The node values of Ĉ come from Gauss–Legendre quadrature of φ over each interval (no erfc
//! fit), for u ≤ 0 from −`UNIT_REACH`, normalised so that Ĉ(0) = 1/2 exactly (which is the
//! renormalisation s), and mirrored (Ĉ(u) = 1 − Ĉ(−u)). Beyond ±`UNIT_REACH` Ĉ is 0 or 1 and
//! Ĝ is 0 or u, continuously.

use std::sync::OnceLock;

/// Half-width of the kernel's support, in standard deviations: the Gaussian is cut there and
/// renormalised. The mass cut, 2Φ(−5) = 5.7e-7, changes a bin average by at most that
/// fraction — far below any profile's error bar — and the support of 5σ instead of 7σ saves
/// two sevenths of the evaluations of a snapshot (with the default σ = 1 d, a grain's kernel
/// spans 10 d, most of a wall cell's gap).
pub const UNIT_REACH: f64 = 5.0;
/// Table nodes per standard deviation.
pub const NODES_PER_SIGMA: usize = 64;

/// (Ĉ, φ, Ĝ) at the nodes u_k = −UNIT_REACH + k/NODES_PER_SIGMA.
struct Table {
    nodes: Vec<[f64; 3]>,
    /// The renormalisation s = 1/(1 − 2Φ(−R)).
    scale: f64,
}

/// ψ(u) = s φ(u) for |u| < `UNIT_REACH`, else 0: the density whose cumulative the table holds.
pub fn unit_density(u: f64) -> f64 {
    if u.abs() >= UNIT_REACH {
        return 0.0;
    }
    phi(u) * table().scale
}

/// M̂(u) = ∫_{|u|}^{R} t ψ(t) dt = s (φ(u) − φ(R)) for |u| < `UNIT_REACH`, else 0.
pub fn unit_moment(u: f64) -> f64 {
    if u.abs() >= UNIT_REACH {
        return 0.0;
    }
    (phi(u) - phi(UNIT_REACH)) * table().scale
}

/// The standard normal density.
fn phi(u: f64) -> f64 {
    (-0.5 * u * u).exp() / (2.0 * std::f64::consts::PI).sqrt()
}

/// ∫_a^b φ by 8-point Gauss–Legendre (exact to rounding on an interval of 1/64 σ).
fn integral(a: f64, b: f64) -> f64 {
    const X: [f64; 4] = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    const W: [f64; 4] = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    h * X
        .iter()
        .zip(W)
        .map(|(x, w)| w * (phi(m - h * x) + phi(m + h * x)))
        .sum::<f64>()
}

fn table() -> &'static Table {
    static TABLE: OnceLock<Table> = OnceLock::new();
    TABLE.get_or_init(|| {
        let half = (UNIT_REACH as usize) * NODES_PER_SIGMA;
        let step = 1.0 / NODES_PER_SIGMA as f64;
        let u = |k: usize| -UNIT_REACH + k as f64 * step;
        // Ĉ at the nodes u ≤ 0, accumulated from −UNIT_REACH, then scaled to Ĉ(0) = 1/2.
        let mut c = vec![0.0; half + 1];
        for k in 1..=half {
            c[k] = c[k - 1] + integral(u(k - 1), u(k));
        }
        let scale = 0.5 / c[half];
        let mut nodes = vec![[0.0; 3]; 2 * half + 1];
        for k in 0..=half {
            let ck = c[k] * scale;
            let pk = phi(u(k)) * scale;
            // The moment term s (φ(u) − φ(R)): Ĝ(−R) = 0 and Ĝ(R) = R exactly.
            let mk = (phi(u(k)) - phi(UNIT_REACH)) * scale;
            nodes[k] = [ck, pk, u(k) * ck + mk];
            // The mirror node: Ĉ(−u) = 1 − Ĉ(u), ψ even, Ĝ(−u) = −u Ĉ(−u) + s (φ(u) − φ(R)).
            let (cm, um) = (1.0 - ck, -u(k));
            nodes[2 * half - k] = [cm, pk, um * cm + mk];
        }
        Table { nodes, scale }
    })
}

/// The cubic Hermite piece through (f0, slope d0) and (f1, slope d1) at t ∈ [0, 1] of an
/// interval of length h.
#[inline(always)]
fn hermite(f0: f64, d0: f64, f1: f64, d1: f64, t: f64, h: f64) -> f64 {
    let (t2, t3) = (t * t, t * t * t);
    (2.0 * t3 - 3.0 * t2 + 1.0) * f0
        + (t3 - 2.0 * t2 + t) * h * d0
        + (3.0 * t2 - 2.0 * t3) * f1
        + (t3 - t2) * h * d1
}

/// The node below u and the fraction of the interval past it (|u| < UNIT_REACH).
#[inline(always)]
fn locate(u: f64, nodes: usize) -> (usize, f64) {
    let x = (u + UNIT_REACH) * NODES_PER_SIGMA as f64;
    let k = (x as usize).min(nodes - 2);
    (k, x - k as f64)
}

/// Ĉ(u) = ∫_{−∞}^{u} φ.
#[inline]
pub fn unit_cumulative(u: f64) -> f64 {
    if u <= -UNIT_REACH {
        return 0.0;
    }
    if u >= UNIT_REACH {
        return 1.0;
    }
    let t = &table().nodes;
    let (k, f) = locate(u, t.len());
    let h = 1.0 / NODES_PER_SIGMA as f64;
    hermite(t[k][0], t[k][1], t[k + 1][0], t[k + 1][1], f, h)
}

/// Ĝ(u) = ∫_{−∞}^{u} Ĉ = u Ĉ(u) + φ(u).
#[inline]
pub fn unit_cumulative_integral(u: f64) -> f64 {
    if u <= -UNIT_REACH {
        return 0.0;
    }
    if u >= UNIT_REACH {
        return u;
    }
    let t = &table().nodes;
    let (k, f) = locate(u, t.len());
    let h = 1.0 / NODES_PER_SIGMA as f64;
    hermite(t[k][2], t[k][0], t[k + 1][2], t[k + 1][0], f, h)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Ĉ(u) by the Maclaurin series of erf (an independent method; |u| ≤ 3 keeps its
    /// cancellation below 1e-12).
    fn series_cumulative(u: f64) -> f64 {
        let x = u / 2f64.sqrt();
        let (mut term, mut sum) = (x, x);
        for n in 1..200 {
            term *= -x * x / n as f64;
            sum += term / (2 * n + 1) as f64;
        }
        0.5 + sum / std::f64::consts::PI.sqrt()
    }

    /// Φ(−5) = erfc(5/√2)/2 (Abramowitz & Stegun table 26.1; 2.866515718791939e-7).
    const NORMAL_TAIL_AT_5: f64 = 2.866_515_718_791_939e-7;

    #[test]
    fn the_table_matches_the_erf_series_of_the_cut_gaussian_to_1e_10() {
        assert_eq!(UNIT_REACH, 5.0, "NORMAL_TAIL_AT_5 is the tail at the reach");
        let s = 1.0 / (1.0 - 2.0 * NORMAL_TAIL_AT_5);
        assert!((table().scale - s).abs() < 1e-13, "s = {}", table().scale);
        for k in 0..6001 {
            let u = -3.0 + k as f64 * 1e-3 + 1.7e-5;
            // The cut, renormalised Gaussian: Ĉ = s (Φ(u) − Φ(−R)), Ĝ = u Ĉ + s (φ(u) − φ(R)).
            let b = s * (series_cumulative(u) - NORMAL_TAIL_AT_5);
            let a = unit_cumulative(u);
            assert!((a - b).abs() < 1e-10, "C({u}) = {a} vs {b}");
            let g = u * b + s * (phi(u) - phi(UNIT_REACH));
            let gt = unit_cumulative_integral(u);
            assert!((gt - g).abs() < 1e-10, "G({u}) = {gt} vs {g}");
            assert!((unit_moment(u) - s * (phi(u) - phi(UNIT_REACH))).abs() < 1e-15);
        }
        // Within 5.7e-7 of the uncut Gaussian: far below any profile's error bar.
        for k in 0..=600 {
            let u = -3.0 + k as f64 * 1e-2;
            assert!(
                (unit_cumulative(u) - series_cumulative(u)).abs() < 6e-7,
                "C({u})"
            );
        }
    }

    #[test]
    fn symmetric_monotone_and_continuous_at_the_reach() {
        let mut last = 0.0;
        let steps = (2.0 * UNIT_REACH * 1e4) as usize;
        for s in 0..=steps {
            let u = -UNIT_REACH + s as f64 * 1e-4;
            let c = unit_cumulative(u);
            assert!(c >= last - 1e-15, "Ĉ falls at {u}");
            assert!(
                (c + unit_cumulative(-u) - 1.0).abs() < 1e-14,
                "Ĉ({u}) + Ĉ(−u)"
            );
            last = c;
        }
        assert!(unit_cumulative(-UNIT_REACH + 1e-12) < 2e-12);
        assert!((unit_cumulative(UNIT_REACH - 1e-12) - 1.0).abs() < 2e-12);
        assert!(unit_cumulative_integral(-UNIT_REACH + 1e-12).abs() < 1e-11);
        let r = UNIT_REACH - 1e-12;
        assert!((unit_cumulative_integral(r) - r).abs() < 1e-11);
        assert_eq!(unit_cumulative(0.0), 0.5);
    }
}
