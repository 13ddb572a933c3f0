//! The jamming ratio r = φ/(φm − φ) every φm-singular suspension law is built on, and the
//! common domain 0 ≤ φ < φm.

/// r = φ/(φm − φ) and dr/dφ = φm/(φm − φ)², the ratio every φm-singular law is built on.
#[inline]
pub(crate) fn jamming_ratio(phi: f64, phi_m: f64) -> (f64, f64) {
    let gap = phi_m - phi;
    (phi / gap, phi_m / (gap * gap))
}

/// f(r, dr/dφ) on the domain 0 ≤ φ < φm, NaN outside it.
#[inline]
pub(crate) fn on_ratio(phi: f64, phi_m: f64, f: impl Fn(f64, f64) -> f64) -> f64 {
    if below_jamming(phi, phi_m) {
        let (r, dr) = jamming_ratio(phi, phi_m);
        f(r, dr)
    } else {
        f64::NAN
    }
}

/// True on the common domain 0 ≤ φ < φm of the viscosity laws.
#[inline]
pub(crate) fn below_jamming(phi: f64, phi_m: f64) -> bool {
    phi >= 0.0 && phi < phi_m
}
