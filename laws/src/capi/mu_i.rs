//! The C ABI of the μ(I) laws: `rheocal_{jop,hm,barker,barker_hm}_*` init, value,
//! derivative, batch, viscosity-closure and stress functions, and the regularisation.

use super::raw::{batch1, store, value_or_nan};
use super::status::{code, RHEOCAL_ERR_DOMAIN, RHEOCAL_ERR_NULL, RHEOCAL_OK};
use crate::closure::{Closure, Regularisation, ViscosityClosure};
use crate::law::Law1;
use crate::mu_i::{BarkerGray, BarkerGrayClassical, BarkerGrayHm, HolyoakeMcElwaine, Jop};
use std::ffi::c_int;

/// Builds the closure of `law` and runs `f` on it (which writes its outputs and returns η):
/// NULL, PARAM (bad d or ρs), DOMAIN (η is NaN) or OK.
///
/// # Safety
/// `law` and `reg` are NULL or point to valid structs.
unsafe fn with_closure<L: Law1 + Copy>(
    law: *const L,
    d: f64,
    rho_s: f64,
    reg: *const Regularisation,
    f: impl FnOnce(&ViscosityClosure<L>) -> f64,
) -> c_int {
    let (Some(l), Some(r)) = (law.as_ref(), reg.as_ref()) else {
        return RHEOCAL_ERR_NULL;
    };
    match ViscosityClosure::new(*l, d, rho_s, *r) {
        Ok(c) => {
            if f(&c).is_nan() {
                RHEOCAL_ERR_DOMAIN
            } else {
                RHEOCAL_OK
            }
        }
        Err(e) => code(&e),
    }
}

/// Defines init / value / derivative / batch / closure functions for one μ(I) law type.
macro_rules! mu_i_abi {
    ($ty:ty, $mu:ident, $dmu:ident, $batch:ident, $closure:ident, $stress:ident) => {
        /// μ(I), or NaN (NULL law, I outside the domain).
        ///
        /// # Safety
        /// `law` is NULL or points to a struct filled by the matching `_init`.
        #[no_mangle]
        pub unsafe extern "C" fn $mu(law: *const $ty, i: f64) -> f64 {
            value_or_nan(law, |l| l.eval(i))
        }
        /// dμ/dI, or NaN.
        ///
        /// # Safety
        /// As for the value function.
        #[no_mangle]
        pub unsafe extern "C" fn $dmu(law: *const $ty, i: f64) -> f64 {
            value_or_nan(law, |l| l.deriv(i))
        }
        /// μ and (if `dmu` is not NULL) dμ/dI at `n` points.
        ///
        /// # Safety
        /// `i`, `mu` point to `n` doubles, `dmu` is NULL or points to `n` doubles.
        #[no_mangle]
        pub unsafe extern "C" fn $batch(
            law: *const $ty,
            i: *const f64,
            n: usize,
            mu: *mut f64,
            dmu: *mut f64,
        ) -> c_int {
            match law.as_ref() {
                Some(l) => batch1(l, i, n, mu, dmu),
                None => RHEOCAL_ERR_NULL,
            }
        }
        /// The viscosity closure η = μ(I)P/|γ̇| with derivatives at (|γ̇|, P).
        ///
        /// # Safety
        /// `law`, `reg` point to valid structs, `out` is valid for writes.
        #[no_mangle]
        pub unsafe extern "C" fn $closure(
            law: *const $ty,
            d: f64,
            rho_s: f64,
            reg: *const Regularisation,
            shear_rate: f64,
            p: f64,
            out: *mut Closure,
        ) -> c_int {
            if out.is_null() {
                return RHEOCAL_ERR_NULL;
            }
            with_closure(law, d, rho_s, reg, |c| {
                let res = c.eval(shear_rate, p);
                out.write(res);
                res.eta
            })
        }
        /// The stress σij = −P δij + η γ̇ij (row-major 3×3 `sigma`) from the row-major velocity
        /// gradient `grad_u[3 i + j]` = ∂u_j/∂x_i, and the closure at (|γ̇|, P) if `out` is not NULL.
        ///
        /// # Safety
        /// `law`, `reg` point to valid structs, `grad_u` and `sigma` to 9 doubles, `out` is NULL or
        /// valid for writes.
        #[no_mangle]
        pub unsafe extern "C" fn $stress(
            law: *const $ty,
            d: f64,
            rho_s: f64,
            reg: *const Regularisation,
            grad_u: *const f64,
            p: f64,
            sigma: *mut f64,
            out: *mut Closure,
        ) -> c_int {
            if grad_u.is_null() || sigma.is_null() {
                return RHEOCAL_ERR_NULL;
            }
            let g = std::slice::from_raw_parts(grad_u, 9);
            let grad = [[g[0], g[1], g[2]], [g[3], g[4], g[5]], [g[6], g[7], g[8]]];
            with_closure(law, d, rho_s, reg, |c| {
                let (s, res) = c.stress(&grad, p);
                let out_sigma = std::slice::from_raw_parts_mut(sigma, 9);
                for (k, row) in s.iter().enumerate() {
                    out_sigma[3 * k..3 * k + 3].copy_from_slice(row);
                }
                if !out.is_null() {
                    out.write(res);
                }
                res.eta
            })
        }
    };
}

mu_i_abi!(
    Jop,
    rheocal_jop_mu,
    rheocal_jop_dmu,
    rheocal_jop_batch,
    rheocal_jop_closure,
    rheocal_jop_stress
);
mu_i_abi!(
    HolyoakeMcElwaine,
    rheocal_hm_mu,
    rheocal_hm_dmu,
    rheocal_hm_batch,
    rheocal_hm_closure,
    rheocal_hm_stress
);
mu_i_abi!(
    BarkerGrayClassical,
    rheocal_barker_mu,
    rheocal_barker_dmu,
    rheocal_barker_batch,
    rheocal_barker_closure,
    rheocal_barker_stress
);
mu_i_abi!(
    BarkerGrayHm,
    rheocal_barker_hm_mu,
    rheocal_barker_hm_dmu,
    rheocal_barker_hm_batch,
    rheocal_barker_hm_closure,
    rheocal_barker_hm_stress
);

/// The NaN-means-derive convention of `i1`.
fn derived(i1: f64) -> Option<f64> {
    if i1.is_nan() {
        None
    } else {
        Some(i1)
    }
}

/// Checks Jop parameters and fills `out`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[no_mangle]
pub unsafe extern "C" fn rheocal_jop_init(mu_s: f64, mu_2: f64, i0: f64, out: *mut Jop) -> c_int {
    store(Jop::new(mu_s, mu_2, i0), out)
}

/// Checks Holyoake–McElwaine parameters and fills `out`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[no_mangle]
pub unsafe extern "C" fn rheocal_hm_init(
    mu_s: f64,
    mu_d: f64,
    mu_inf: f64,
    i0: f64,
    out: *mut HolyoakeMcElwaine,
) -> c_int {
    store(HolyoakeMcElwaine::new(mu_s, mu_d, mu_inf, i0), out)
}

/// Barker–Gray with the Jop upper branch; `i1` NaN derives I1 from the criterion.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[no_mangle]
pub unsafe extern "C" fn rheocal_barker_init(
    mu_s: f64,
    mu_2: f64,
    i0: f64,
    alpha: f64,
    i1: f64,
    out: *mut BarkerGrayClassical,
) -> c_int {
    store(
        Jop::new(mu_s, mu_2, i0).and_then(|u| BarkerGray::new(u, alpha, derived(i1))),
        out,
    )
}

/// Barker–Gray with the Holyoake–McElwaine upper branch; `i1` NaN derives I1.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[no_mangle]
pub unsafe extern "C" fn rheocal_barker_hm_init(
    mu_s: f64,
    mu_d: f64,
    mu_inf: f64,
    i0: f64,
    alpha: f64,
    i1: f64,
    out: *mut BarkerGrayHm,
) -> c_int {
    store(
        HolyoakeMcElwaine::new(mu_s, mu_d, mu_inf, i0)
            .and_then(|u| BarkerGray::new(u, alpha, derived(i1))),
        out,
    )
}

/// The I1^N (junction) of a Barker–Gray law, or NaN for NULL.
///
/// # Safety
/// `law` is NULL or filled by `rheocal_barker_init`.
#[no_mangle]
pub unsafe extern "C" fn rheocal_barker_i1(law: *const BarkerGrayClassical) -> f64 {
    value_or_nan(law, |l| l.i1())
}

/// The I1^N of a Barker–Gray HM law, or NaN for NULL.
///
/// # Safety
/// `law` is NULL or filled by `rheocal_barker_hm_init`.
#[no_mangle]
pub unsafe extern "C" fn rheocal_barker_hm_i1(law: *const BarkerGrayHm) -> f64 {
    value_or_nan(law, |l| l.i1())
}

/// Fills `out` with the default regularisation (floors 1e-6 Pa and 1e-6 1/s, no cap).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[no_mangle]
pub unsafe extern "C" fn rheocal_regularisation_default(out: *mut Regularisation) -> c_int {
    store(Ok(Regularisation::default()), out)
}

/// Checks a regularisation (floors ≥ 0, cap > 0) and fills `out`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[no_mangle]
pub unsafe extern "C" fn rheocal_regularisation_init(
    pressure_floor: f64,
    shear_rate_floor: f64,
    viscosity_cap: f64,
    out: *mut Regularisation,
) -> c_int {
    store(
        Regularisation::new(pressure_floor, shear_rate_floor, viscosity_cap),
        out,
    )
}
