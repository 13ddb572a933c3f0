//! Helpers of the sheet-vector tests: compare a value with a number as printed in the
//! formula sheet, to the digits printed (and never looser than 1e-12 relative when the
//! sheet prints more than 12 significant digits).

#![allow(dead_code)]

/// The parameters of Jop et al. 2005/2006 for glass beads (sheet §1).
pub fn glass_mu_s() -> f64 {
    20.9f64.to_radians().tan()
}
/// μ2 = tan 32.76° (sheet §1).
pub fn glass_mu_2() -> f64 {
    32.76f64.to_radians().tan()
}
/// I0 = 0.279 (sheet §1).
pub const GLASS_I0: f64 = 0.279;

/// Half a unit in the last printed place of `printed` ("0.3819565992", "2.453112e-4").
pub fn printed_tolerance(printed: &str) -> f64 {
    let (mantissa, exponent) = match printed.find(['e', 'E']) {
        Some(k) => (
            &printed[..k],
            printed[k + 1..].parse::<i32>().expect("exponent"),
        ),
        None => (printed, 0),
    };
    let decimals = mantissa
        .find('.')
        .map(|k| mantissa.len() - k - 1)
        .unwrap_or(0) as i32;
    0.5 * 10f64.powi(exponent - decimals)
}

/// Panics unless `got` equals the sheet value `printed` to the digits printed.
pub fn assert_printed(got: f64, printed: &str, what: &str) {
    let want: f64 = printed.parse().expect("sheet value");
    let tol = printed_tolerance(printed).max(1e-12 * want.abs()) * (1.0 + 1e-9);
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got:.15e}, sheet {printed} (tolerance {tol:e})"
    );
}

/// Panics unless |got − want| ≤ tol·|want|.
pub fn assert_rel(got: f64, want: f64, tol: f64, what: &str) {
    let err = (got - want).abs() / want.abs();
    assert!(
        err <= tol,
        "{what}: got {got:.15e}, want {want:.15e}, relative error {err:e}"
    );
}
