//! The two evaluation traits every law implements: `Law1` (one argument, e.g. μ(I)) and
//! `Law2` (two arguments, e.g. μ_eff(I, Pg*)), with their batch (slice) entry points.
//! Slices of unequal length are processed up to the shortest one; nothing panics.

/// A law of one variable: value, analytic derivative, and batch forms.
pub trait Law1 {
    /// The law's value at `x` (NaN outside the domain).
    fn eval(&self, x: f64) -> f64;
    /// The analytic derivative d/dx at `x` (NaN outside the domain).
    fn deriv(&self, x: f64) -> f64;
    /// `out[k] = eval(x[k])` for every k up to the shorter length.
    #[inline]
    fn eval_slice(&self, x: &[f64], out: &mut [f64]) {
        for (o, &xk) in out.iter_mut().zip(x) {
            *o = self.eval(xk);
        }
    }
    /// `out[k] = deriv(x[k])` for every k up to the shorter length.
    #[inline]
    fn deriv_slice(&self, x: &[f64], out: &mut [f64]) {
        for (o, &xk) in out.iter_mut().zip(x) {
            *o = self.deriv(xk);
        }
    }
}

/// A law of two variables (x, y), e.g. μ_eff(I, Pg*) or β(εf, U).
pub trait Law2 {
    /// The law's value at (x, y) (NaN outside the domain).
    fn eval(&self, x: f64, y: f64) -> f64;
    /// The analytic partial derivative ∂/∂x at (x, y).
    fn deriv(&self, x: f64, y: f64) -> f64;
    /// The analytic partial derivative ∂/∂y at (x, y).
    fn deriv_y(&self, x: f64, y: f64) -> f64;
    /// `out[k] = eval(x[k], y[k])` up to the shortest length.
    #[inline]
    fn eval_slice(&self, x: &[f64], y: &[f64], out: &mut [f64]) {
        for ((o, &xk), &yk) in out.iter_mut().zip(x).zip(y) {
            *o = self.eval(xk, yk);
        }
    }
    /// `out[k] = deriv(x[k], y[k])` up to the shortest length.
    #[inline]
    fn deriv_slice(&self, x: &[f64], y: &[f64], out: &mut [f64]) {
        for ((o, &xk), &yk) in out.iter_mut().zip(x).zip(y) {
            *o = self.deriv(xk, yk);
        }
    }
}

/// Implements `Law1` by forwarding to the inherent `eval`/`deriv` of each type.
macro_rules! law1 {
    ($($t:ty),* $(,)?) => {$(
        impl $crate::law::Law1 for $t {
            #[inline]
            fn eval(&self, x: f64) -> f64 { <$t>::eval(self, x) }
            #[inline]
            fn deriv(&self, x: f64) -> f64 { <$t>::deriv(self, x) }
        }
    )*};
}

/// Implements `Law2` by forwarding to the inherent `eval`/`deriv`/`deriv_y` of each type.
macro_rules! law2 {
    ($($t:ty),* $(,)?) => {$(
        impl $crate::law::Law2 for $t {
            #[inline]
            fn eval(&self, x: f64, y: f64) -> f64 { <$t>::eval(self, x, y) }
            #[inline]
            fn deriv(&self, x: f64, y: f64) -> f64 { <$t>::deriv(self, x, y) }
            #[inline]
            fn deriv_y(&self, x: f64, y: f64) -> f64 { <$t>::deriv_y(self, x, y) }
        }
    )*};
}
pub(crate) use {law1, law2};
