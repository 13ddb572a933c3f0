//! Well-posedness of the incompressible μ(I) equations (Barker, Schaeffer, Bohorquez & Gray
//! 2015; Barker & Gray 2017 eq. 3.9): the criterion C(I), and the ranges of I where a law
//! is ill-posed.

use crate::law::Law1;

/// Grid density used by `ill_posed_ranges` to find sign changes of C(I) before bisecting
/// them; a well- or ill-posed window narrower than ~1/64 of a decade can be missed.
pub const SCAN_POINTS_PER_DECADE: f64 = 64.0;

/// Bisection stops when the bracket's relative width is below this (≈ 4 ulp).
pub const ROOT_REL_TOL: f64 = 1e-15;

/// Bisection iteration cap (a bracket of 30 decades needs < 100 geometric halvings).
pub const ROOT_MAX_ITER: usize = 200;

/// C(I) = 4ν² − 4ν + μ²(1 − ν/2)² with ν = I μ'/μ (sheet §3.1, Barker & Gray 2017 eq. 3.9).
/// The equations are well-posed iff C < 0. NaN if μ, μ' or I is NaN.
#[inline]
pub fn criterion(mu: f64, dmu: f64, i: f64) -> f64 {
    let nu = i * dmu / mu;
    let h = 1.0 - 0.5 * nu;
    4.0 * nu * nu - 4.0 * nu + mu * mu * h * h
}

/// C(I) of a law (sheet §3.1).
#[inline]
pub fn criterion_of<L: Law1 + ?Sized>(law: &L, i: f64) -> f64 {
    criterion(law.eval(i), law.deriv(i), i)
}

/// True iff C(I) < 0 (well-posed at I).
#[inline]
pub fn is_well_posed<L: Law1 + ?Sized>(law: &L, i: f64) -> bool {
    criterion_of(law, i) < 0.0
}

/// The ranges [a, b] of I inside [i_min, i_max] (0 < i_min < i_max < ∞) where the law is
/// ill-posed (C ≥ 0), in increasing order. The ends are sign changes of C located by
/// bisection to `ROOT_REL_TOL`, or i_min / i_max themselves. Empty for a bad interval.
pub fn ill_posed_ranges<L: Law1 + ?Sized>(law: &L, i_min: f64, i_max: f64) -> Vec<(f64, f64)> {
    let mut ranges = Vec::new();
    if !(i_min > 0.0 && i_max > i_min && i_max.is_finite()) {
        return ranges;
    }
    let decades = (i_max / i_min).log10();
    let steps = (decades * SCAN_POINTS_PER_DECADE).ceil().max(1.0) as usize;
    let ill = |i: f64| !is_well_posed(law, i);
    let mut prev_i = i_min;
    let mut prev_ill = ill(i_min);
    let mut start = if prev_ill { Some(i_min) } else { None };
    for k in 1..=steps {
        let i = if k == steps {
            i_max
        } else {
            i_min * 10f64.powf(decades * k as f64 / steps as f64)
        };
        let now_ill = ill(i);
        if now_ill != prev_ill {
            let edge = bisect(&ill, prev_i, i, prev_ill);
            match start.take() {
                Some(a) => ranges.push((a, edge)),
                None => start = Some(edge),
            }
        }
        prev_i = i;
        prev_ill = now_ill;
    }
    if let Some(a) = start {
        ranges.push((a, i_max));
    }
    ranges
}

/// The lowest I in (lo, hi) at which the law passes from ill-posed to well-posed, i.e. the
/// lower root I1^N of C(I) = 0 when C(lo) ≥ 0 > C(hi). None if that is not the case.
pub fn onset_of_well_posedness<L: Law1 + ?Sized>(law: &L, lo: f64, hi: f64) -> Option<f64> {
    let ill = |i: f64| !is_well_posed(law, i);
    if lo > 0.0 && hi > lo && ill(lo) && !ill(hi) {
        Some(bisect(&ill, lo, hi, true))
    } else {
        None
    }
}

/// Geometric bisection of a change of `pred` between lo (where pred = `at_lo`) and hi.
fn bisect(pred: &impl Fn(f64) -> bool, mut lo: f64, mut hi: f64, at_lo: bool) -> f64 {
    for _ in 0..ROOT_MAX_ITER {
        if hi - lo <= ROOT_REL_TOL * hi {
            break;
        }
        let mid = (lo * hi).sqrt().clamp(lo, hi);
        let mid = if mid <= lo || mid >= hi {
            0.5 * (lo + hi)
        } else {
            mid
        };
        if pred(mid) == at_lo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coulomb_friction_is_always_ill_posed() {
        // ν = 0 gives C = μ² > 0 (Barker et al. 2015 abstract; sheet §3.1).
        crate::testutil::assert_rel(criterion(0.4, 0.0, 0.1), 0.16, 1e-15);
    }

    #[test]
    fn criterion_is_negative_at_the_mid_point_of_a_standard_law() {
        // ν = 0.1275712200 and μ = 0.5126656261 at I = I0 for the Jop glass set (sheet §1).
        let c = criterion(0.5126656261, 0.2344135461, 0.279);
        assert!((c - (-2.148209e-1)).abs() < 5e-7, "C = {c}");
    }

    #[test]
    fn bad_intervals_give_no_ranges() {
        let law = crate::mu_i::jop::Jop::new(0.38, 0.64, 0.28).unwrap();
        assert!(ill_posed_ranges(&law, 0.0, 1.0).is_empty());
        assert!(ill_posed_ranges(&law, 1.0, 0.5).is_empty());
        assert!(ill_posed_ranges(&law, 1e-3, f64::INFINITY).is_empty());
        assert!(onset_of_well_posedness(&law, 0.1, 0.2).is_none());
    }
}
