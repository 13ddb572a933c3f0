//! Three-vector helpers on plain `[f64; 3]` (the engine's storage type): small, `#[inline]`,
//! so the contact kernel reads as the formulas it implements.

pub type V3 = [f64; 3];

#[inline(always)]
pub fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
#[inline(always)]
pub fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline(always)]
pub fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
#[inline(always)]
pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline(always)]
pub fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
#[inline(always)]
pub fn norm2(a: V3) -> f64 {
    dot(a, a)
}
/// `a + s·b`.
#[inline(always)]
pub fn axpy(a: V3, s: f64, b: V3) -> V3 {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}

/// Project `v` onto the plane normal to the unit vector `n`, keeping its length (the
/// rotation of a contact history into the current tangent plane; zero stays zero).
#[inline(always)]
pub fn rotate_into_plane(v: V3, n: V3) -> V3 {
    let vn = dot(v, n);
    if vn == 0.0 {
        return v;
    }
    let rotated = axpy(v, -vn, n);
    let after = norm2(rotated);
    if after > 0.0 {
        scale(rotated, (norm2(v) / after).sqrt())
    } else {
        [0.0; 3]
    }
}
