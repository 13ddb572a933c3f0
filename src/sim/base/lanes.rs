//! The lane-by-lane layout of the pair kernels' batches (`LANES` pairs at once, structure of
//! arrays: the compiler turns a loop over the lanes into vector instructions) and the two
//! transcendental functions the lubrication batch needs, written without branches or calls so
//! that a lane loop calling them still vectorises: `ln` (the resistances' logarithms) and
//! `exp_m1_nonpositive` (the Maxwell relaxation 1 − e^{−k_n Δt/ν}). Both are within an ulp or
//! two of the standard library's (tests below); libm's own are calls the vectoriser cannot
//! inline, and took a fifth of a lubricated step (issue 22).

use super::vec3::V3;

/// Pairs per batch.
pub const LANES: usize = 8;

/// Lane-major storage of one f64 per lane.
pub type L1 = [f64; LANES];
/// Lane-major storage of a vector per lane (component, lane).
pub type L3 = [[f64; LANES]; 3];

/// Lane k of a lane-major vector.
#[inline(always)]
pub fn get3<const N: usize>(a: &[[f64; N]; 3], k: usize) -> V3 {
    [a[0][k], a[1][k], a[2][k]]
}

/// Put `v` into lane k of a lane-major vector.
#[inline(always)]
pub fn set3<const N: usize>(a: &mut [[f64; N]; 3], k: usize, v: V3) {
    a[0][k] = v[0];
    a[1][k] = v[1];
    a[2][k] = v[2];
}

/// ln 2 split for the exact reduction k·ln 2 (high part with trailing zero bits).
const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
/// Minimax coefficients of ln on [√2/2, √2] (fdlibm `e_log.c`, as in musl): in s = f/(2 + f),
/// ln(1 + f) = 2s + s·R(s²), |error| < 2^−58.45.
const LG: [f64; 7] = [
    6.666_666_666_666_735_130e-1,
    3.999_999_999_940_941_908e-1,
    2.857_142_874_366_239_149e-1,
    2.222_219_843_214_978_396e-1,
    1.818_357_216_161_805_012e-1,
    1.531_383_769_920_937_332e-1,
    1.479_819_860_511_658_591e-1,
];

/// Natural logarithm of a positive, normal, finite x (fdlibm's algorithm, branch-free): x =
/// 2^k (1 + f) with 1 + f in [√2/2, √2), ln x = k ln 2 + ln(1 + f). Zero, subnormal, negative,
/// infinite or NaN arguments give meaningless values: the callers' ratios a/u are bounded by
/// the roughness floor (u ≥ ε a) and the cut-off.
#[inline(always)]
pub fn ln(x: f64) -> f64 {
    let ix = x.to_bits();
    // Shift the high word so that the mantissa range [√2/2, √2) maps to one exponent.
    let hx = ((ix >> 32) as u32).wrapping_add(0x3ff0_0000 - 0x3fe6_a09e);
    let k = (hx >> 20) as i32 - 0x3ff;
    let hx = (hx & 0x000f_ffff) + 0x3fe6_a09e;
    let f = f64::from_bits(((hx as u64) << 32) | (ix & 0xffff_ffff)) - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG[1] + w * (LG[3] + w * LG[5]));
    let t2 = z * (LG[0] + w * (LG[2] + w * (LG[4] + w * LG[6])));
    let dk = k as f64;
    s * (hfsq + t1 + t2) + dk * LN2_LO - hfsq + f + dk * LN2_HI
}

/// Below this argument e^x − 1 is −1 to double precision (e^−64 ≈ 1.6e−28 ≪ 2^−53), and the
/// reduction's 2^k stays a normal number: `exp_m1_nonpositive` clamps its argument here.
pub const EXP_M1_FLOOR: f64 = -64.0;
/// 2^52 + 1023: k + this holds the biased exponent k + 1023 in its low mantissa bits.
const EXP_BIAS_MAGIC: f64 = 4_503_599_627_371_519.0;
/// 1/ln 2.
const INV_LN2: f64 = std::f64::consts::LOG2_E;
/// 1/n! for n = 2..=13: the Taylor series of (e^r − 1 − r)/r² on |r| ≤ ln2/2 to 1.2e−17
/// relative (the first omitted term r^13/14!).
const INV_FACT: [f64; 12] = [
    1.0 / 2.0,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5040.0,
    1.0 / 40320.0,
    1.0 / 362880.0,
    1.0 / 3628800.0,
    1.0 / 39916800.0,
    1.0 / 479001600.0,
    1.0 / 6227020800.0,
];

/// e^x − 1 for x ≤ 0 (the Maxwell relaxation −(1 − e^{−k_n Δt/ν})), exact to rounding as
/// x → 0 like `f64::exp_m1`, branch-free: x = k ln 2 + r with |r| ≤ ln 2/2, e^x − 1 =
/// 2^k (e^r − 1) + (2^k − 1), e^r − 1 = r + r²·P(r). Arguments below `EXP_M1_FLOOR` give −1;
/// positive ones are outside its domain (the relaxation's exponent is −k_n Δt/ν < 0).
#[inline(always)]
pub fn exp_m1_nonpositive(x: f64) -> f64 {
    let x = x.max(EXP_M1_FLOOR);
    let k = (x * INV_LN2).round_ties_even();
    let r = (x - k * LN2_HI) - k * LN2_LO;
    // q = Σ_{n<12} INV_FACT[n] rⁿ by Estrin's scheme: four dependent multiply-adds instead of
    // Horner's eleven (the relaxation sits on the lubrication law's longest chain).
    let c = &INV_FACT;
    let (r2, pair) = (r * r, |n: usize| c[n + 1].mul_add(r, c[n]));
    let (r4, p01, p23, p45, p67, p89, p1011) = (
        r2 * r2,
        pair(0),
        pair(2),
        pair(4),
        pair(6),
        pair(8),
        pair(10),
    );
    let (q03, q47, q811) = (
        p23.mul_add(r2, p01),
        p67.mul_add(r2, p45),
        p1011.mul_add(r2, p89),
    );
    let q = q811.mul_add(r4 * r4, q47.mul_add(r4, q03));
    let p = r2.mul_add(q, r);
    // 2^k from the bits of k + 2^52 + 1023 (whose low bits are k + 1023 ∈ [930, 1023]):
    // the same bits as ((k as i64 + 1023) << 52), without a float-to-integer conversion
    // (Rust's saturating one does not vectorise).
    let two_k = f64::from_bits((k + EXP_BIAS_MAGIC).to_bits() << 52);
    two_k.mul_add(p, two_k - 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place between two finite doubles of the same sign.
    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn ln_is_within_one_ulp_of_the_standard_library_over_the_normal_range() {
        let mut x = f64::MIN_POSITIVE;
        let mut worst = 0;
        while x < 1e300 {
            worst = worst.max(ulps(ln(x), x.ln()));
            x *= 1.000_123_4;
        }
        // The arguments the lubrication batch sees: a/u in (1, 1/ε], (2a + u)/u in (2, 2/ε + 1].
        for x in [1.0, 1.0 + f64::EPSILON, 2.0, 2.5, 3.0, 100.0, 201.0, 1e4] {
            worst = worst.max(ulps(ln(x), x.ln()));
        }
        assert!(worst <= 1, "worst {worst} ulp");
        assert_eq!(ln(1.0), 0.0);
        assert!((ln(std::f64::consts::E) - 1.0).abs() <= f64::EPSILON);
    }

    #[test]
    fn exp_m1_is_within_two_ulp_of_the_standard_library_for_nonpositive_arguments() {
        let mut worst = 0;
        // Tiny (relative accuracy where 1 − e^{−x} ≈ x matters: the stiff Maxwell limit) …
        let mut x = -1e-300;
        while x > -1e-2 {
            worst = worst.max(ulps(exp_m1_nonpositive(x), x.exp_m1()));
            x *= 1.000_37;
        }
        // … through the reduction's steps to the floor.
        let mut x = -1e-2;
        while x > -70.0 {
            worst = worst.max(ulps(exp_m1_nonpositive(x), x.exp_m1()));
            x -= 1.3e-4;
        }
        assert!(worst <= 2, "worst {worst} ulp");
        assert_eq!(exp_m1_nonpositive(0.0), 0.0);
        assert_eq!(exp_m1_nonpositive(-5e-324), (-5e-324f64).exp_m1());
    }

    #[test]
    fn exp_m1_floor_gives_minus_one_below_it() {
        assert_eq!(EXP_M1_FLOOR.exp_m1(), -1.0);
        assert_eq!(exp_m1_nonpositive(EXP_M1_FLOOR), -1.0);
        assert_eq!(exp_m1_nonpositive(-1e6), -1.0);
        assert_eq!(exp_m1_nonpositive(f64::NEG_INFINITY), -1.0);
    }
}
