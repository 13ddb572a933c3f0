//! The arctangent of the pore geometry's angles (facet angles, solid angles, spherical
//! triangles): `atan2` to within about one ulp of the C library's, without its special-case
//! dispatch — the conductance stage takes about seven per facet, and the library's cost a
//! sixth of meshing + conductances (perf, N = 1900).
//!
//! Cephes `atan` (S. L. Moshier): the ratio reduced to [0, 1] by swapping the legs, to
//! [−0.2, 0.66] by atan t = π/4 + atan((t − 1)/(t + 1)) above 0.66, then atan u =
//! u + u z P(z)/Q(z), z = u², a (4, 5) rational minimax form; π/2 and π/4 carry their
//! rounding error (`MOREBITS`). One division forms u directly from the legs: for
//! mx/2 ≤ mn ≤ mx, mn − mx is exact (Sterbenz).

const P: [f64; 5] = [
    -8.750_608_600_031_904e-1,
    -1.615_753_718_733_365e1,
    -7.500_855_792_314_705e1,
    -1.228_866_684_490_136_2e2,
    -6.485_021_904_942_025e1,
];
const Q: [f64; 5] = [
    2.485_846_490_142_306_3e1,
    1.650_270_098_316_988_6e2,
    4.328_810_604_912_903e2,
    4.853_903_996_359_137e2,
    1.945_506_571_482_614e2,
];
/// π/2 − fl(π/2).
const MOREBITS: f64 = 6.123_233_995_736_766e-17;

/// The angle of the point (x, y) in (−π, π], as `f64::atan2` (the same signed zeros and
/// ±π on the negative x axis), within 1.1 ε relative of it for finite arguments.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    let (mn, mx) = if swap { (ax, ay) } else { (ay, ax) };
    let big = mn > 0.66 * mx;
    let (num, den) = if big { (mn - mx, mn + mx) } else { (mn, mx) };
    let u = if den == 0.0 { 0.0 } else { num / den };
    let z = u * u;
    let p = (((P[0] * z + P[1]) * z + P[2]) * z + P[3]) * z + P[4];
    let q = ((((z + Q[0]) * z + Q[1]) * z + Q[2]) * z + Q[3]) * z + Q[4];
    let (base, extra) = if big {
        (FRAC_PI_4, 0.5 * MOREBITS)
    } else {
        (0.0, 0.0)
    };
    let mut r = base + (u * (z * p / q) + extra + u);
    if swap {
        r = (FRAC_PI_2 - r) + MOREBITS;
    }
    // x < 0, and −0 with y = ±0 (the library's ±π there; ±π/2 for −0 with y ≠ 0).
    if x < 0.0 || (x.is_sign_negative() && ay == 0.0) {
        r = (PI - r) + 2.0 * MOREBITS;
    }
    r.copysign(y)
}

#[cfg(test)]
mod tests {
    use super::atan2;

    #[test]
    fn agrees_with_the_library_to_an_ulp_over_sixty_decades() {
        let mut s = 0x1234_5678_9abc_def1u64;
        let mut f = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut worst = 0.0f64;
        for _ in 0..2_000_000 {
            let y = (2.0 * f() - 1.0) * (60.0 * f() - 30.0).exp2();
            let x = (2.0 * f() - 1.0) * (60.0 * f() - 30.0).exp2();
            let (a, b) = (atan2(y, x), y.atan2(x));
            worst = worst.max((a - b).abs() / (f64::EPSILON * b.abs()));
        }
        assert!(worst <= 1.25, "{worst}");
        // Equal legs, the reduction's edges, the axes.
        for (y, x) in [
            (1.0, 1.0),
            (0.66, 1.0),
            (0.660_000_1, 1.0),
            (1.0, 0.66),
            (3.0, -3.0),
        ] {
            let (a, b) = (atan2(y, x), f64::atan2(y, x));
            assert!(
                (a - b).abs() <= 1.25 * f64::EPSILON * b.abs(),
                "{y} {x}: {a} {b}"
            );
        }
    }

    #[test]
    fn signed_zeros_and_axes_are_the_library_s() {
        for (y, x) in [
            (0.0, 0.0),
            (-0.0, 0.0),
            (0.0, -0.0),
            (-0.0, -0.0),
            (0.0, -2.0),
            (-0.0, -2.0),
            (0.0, 2.0),
            (2.0, 0.0),
            (-2.0, 0.0),
            (2.0, -0.0),
            (1e-300, -1.0),
        ] {
            let (a, b) = (atan2(y, x), f64::atan2(y, x));
            assert_eq!(a.to_bits(), b.to_bits(), "atan2({y:e}, {x:e}): {a} {b}");
        }
    }
}
