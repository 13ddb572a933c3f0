//! Exact floating-point expansion arithmetic (Shewchuk 1997, "Adaptive precision floating-point
//! arithmetic and fast robust geometric predicates"): a real number is held as a sum of
//! non-overlapping doubles in increasing order of magnitude, and sums and products are exact.
//!
//! Used only by the exact fallback of the predicates (the rare ambiguous case), so the code
//! favours clarity (vectors, O(mn) sums) over speed. Exact as long as no intermediate product
//! overflows or underflows — for the predicates here that is |coordinates| below ~1e50 and
//! non-zero coordinate differences above ~1e-50 (any realistic length scale).

/// `a + b = x + y` exactly, `x = fl(a + b)` (Knuth's two-sum).
#[inline]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let bv = x - a;
    let av = x - bv;
    (x, (a - av) + (b - bv))
}

/// `a − b = x + y` exactly.
#[inline]
pub fn two_diff(a: f64, b: f64) -> (f64, f64) {
    two_sum(a, -b)
}

/// `a · b = x + y` exactly (the fused multiply–add gives the rounding error exactly).
#[inline]
pub fn two_product(a: f64, b: f64) -> (f64, f64) {
    let x = a * b;
    (x, a.mul_add(b, -x))
}

/// An exact real number: non-overlapping components, increasing magnitude, zeros removed.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Expansion(pub Vec<f64>);

impl Expansion {
    /// The exact value of one double.
    pub fn from(a: f64) -> Self {
        if a == 0.0 {
            Expansion(Vec::new())
        } else {
            Expansion(vec![a])
        }
    }

    /// `a − b`, exactly.
    pub fn diff(a: f64, b: f64) -> Self {
        let (x, y) = two_diff(a, b);
        Self::from_pair(x, y)
    }

    /// `a · b`, exactly.
    pub fn product(a: f64, b: f64) -> Self {
        let (x, y) = two_product(a, b);
        Self::from_pair(x, y)
    }

    fn from_pair(x: f64, y: f64) -> Self {
        let mut v = Vec::with_capacity(2);
        if y != 0.0 {
            v.push(y);
        }
        if x != 0.0 {
            v.push(x);
        }
        Expansion(v)
    }

    /// `self + b` for one double (Shewchuk's GROW-EXPANSION with zero elimination).
    fn grow(&self, b: f64) -> Self {
        let mut out = self.0.clone();
        out.push(0.0);
        let n = grow_in_place(&mut out, self.0.len(), b);
        out.truncate(n);
        Expansion(out)
    }

    /// `self + other`, exactly (EXPANSION-SUM: grow by each component).
    pub fn add(&self, other: &Self) -> Self {
        let (big, small) = if self.0.len() >= other.0.len() {
            (self, other)
        } else {
            (other, self)
        };
        let mut acc = big.clone();
        for &c in &small.0 {
            acc = acc.grow(c);
        }
        acc
    }

    /// `−self`.
    pub fn neg(&self) -> Self {
        Expansion(self.0.iter().map(|c| -c).collect())
    }

    /// `self − other`, exactly.
    pub fn sub(&self, other: &Self) -> Self {
        self.add(&other.neg())
    }

    /// `self · b` for one double (SCALE-EXPANSION with zero elimination).
    fn scale(&self, b: f64) -> Self {
        let mut out = vec![0.0; 2 * self.0.len()];
        let n = scale_into(&self.0, b, &mut out);
        out.truncate(n);
        Expansion(out)
    }

    /// `self · other`, exactly (sum of the scalings by each component).
    pub fn mul(&self, other: &Self) -> Self {
        let mut acc = Expansion::default();
        for &c in &other.0 {
            acc = acc.add(&self.scale(c));
        }
        acc
    }

    /// The sign of the exact value: that of the most significant (last) component.
    pub fn sign(&self) -> i32 {
        match self.0.last() {
            None => 0,
            Some(&c) if c > 0.0 => 1,
            Some(_) => -1,
        }
    }

    /// The nearest double to the value (approximately; for diagnostics).
    pub fn approx(&self) -> f64 {
        self.0.iter().sum()
    }
}

/// In-place `acc[..n] + b` (GROW-EXPANSION with zero elimination); returns the new length.
/// `acc` must have room for n + 1 components. In place is safe: component i is read before
/// any write at an index ≤ i.
#[inline]
pub fn grow_in_place(acc: &mut [f64], n: usize, b: f64) -> usize {
    let mut q = b;
    let mut h = 0;
    for i in 0..n {
        let (x, y) = two_sum(q, acc[i]);
        if y != 0.0 {
            acc[h] = y;
            h += 1;
        }
        q = x;
    }
    if q != 0.0 {
        acc[h] = q;
        h += 1;
    }
    h
}

/// `acc[..n] + e`, in place; returns the new length (room for n + e.len() components needed).
#[inline]
pub fn add_in_place(acc: &mut [f64], mut n: usize, e: &[f64]) -> usize {
    for &c in e {
        n = grow_in_place(acc, n, c);
    }
    n
}

/// `e · b` into `h` (SCALE-EXPANSION with zero elimination); returns the length (≤ 2 e.len()).
#[inline]
pub fn scale_into(e: &[f64], b: f64, h: &mut [f64]) -> usize {
    let mut n = 0;
    let Some((&first, rest)) = e.split_first() else {
        return 0;
    };
    let (mut q, low) = two_product(first, b);
    if low != 0.0 {
        h[n] = low;
        n += 1;
    }
    for &c in rest {
        let (p1, p0) = two_product(c, b);
        let (s, lo) = two_sum(q, p0);
        if lo != 0.0 {
            h[n] = lo;
            n += 1;
        }
        let (hi, lo2) = two_sum(p1, s);
        if lo2 != 0.0 {
            h[n] = lo2;
            n += 1;
        }
        q = hi;
    }
    if q != 0.0 {
        h[n] = q;
        n += 1;
    }
    n
}

/// `acc[..n] + sign · e · f`, in place, with `tmp` (≥ 2 e.len()) as scratch; returns the new
/// length (room for n + 2 e.len() f.len() components needed).
#[inline]
pub fn add_product_in_place(
    acc: &mut [f64],
    mut n: usize,
    e: &[f64],
    f: &[f64],
    sign: f64,
    tmp: &mut [f64],
) -> usize {
    for &c in f {
        let m = scale_into(e, sign * c, tmp);
        n = add_in_place(acc, n, &tmp[..m]);
    }
    n
}

/// `add_product_in_place` when the result surely fits in `acc` and the scratch in `tmp`;
/// None otherwise (the caller then takes a path without fixed capacity).
#[inline]
pub fn try_add_product(
    acc: &mut [f64],
    n: usize,
    e: &[f64],
    f: &[f64],
    sign: f64,
    tmp: &mut [f64],
) -> Option<usize> {
    if n + 2 * e.len() * f.len() > acc.len() || 2 * e.len() > tmp.len() {
        return None;
    }
    Some(add_product_in_place(acc, n, e, f, sign, tmp))
}

/// The exact `a·d − b·c` of four doubles into `h` (at most 4 components); returns the length.
#[inline]
pub fn two_by_two_into(a: f64, d: f64, b: f64, c: f64, h: &mut [f64; 4]) -> usize {
    let (x, y) = two_product(a, d);
    let mut n = 0;
    if y != 0.0 {
        h[n] = y;
        n += 1;
    }
    if x != 0.0 {
        h[n] = x;
        n += 1;
    }
    let (x, y) = two_product(-b, c);
    n = grow_in_place(h, n, y);
    grow_in_place(h, n, x)
}

/// The sign of an expansion held in `h[..n]`: that of its most significant component.
#[inline]
pub fn sign_of(h: &[f64]) -> i32 {
    match h.last() {
        None => 0,
        Some(&c) if c > 0.0 => 1,
        Some(_) => -1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_sum_and_product_are_exact() {
        let (x, y) = two_sum(1.0, 1e-30);
        assert_eq!((x, y), (1.0, 1e-30));
        let a = 1.0 + f64::EPSILON;
        let (x, y) = two_product(a, a);
        // (1 + ε)² = 1 + 2ε + ε²: the low part is exactly ε².
        assert_eq!(x, 1.0 + 2.0 * f64::EPSILON);
        assert_eq!(y, f64::EPSILON * f64::EPSILON);
    }

    #[test]
    fn cancellation_is_exact() {
        // (1e16 + 1) − 1e16 − 1 = 0 exactly, although 1e16 + 1 is not a double.
        let a = Expansion::from(1e16).add(&Expansion::from(1.0));
        assert_eq!(
            a.sub(&Expansion::from(1e16))
                .sub(&Expansion::from(1.0))
                .sign(),
            0
        );
        // (1 + ε)(1 − ε) − 1 = −ε² < 0 exactly.
        let p = Expansion::product(1.0 + f64::EPSILON, 1.0 - f64::EPSILON);
        let r = p.sub(&Expansion::from(1.0));
        assert_eq!(r.sign(), -1);
        assert_eq!(r.approx(), -f64::EPSILON * f64::EPSILON);
    }

    #[test]
    fn stack_routines_agree_with_the_vector_ones() {
        // (2^60 + 3)(2^-40 − 7) + 5·(1 + ε) − (a·d − b·c) with awkward magnitudes.
        let e = Expansion::from((1u64 << 60) as f64).add(&Expansion::from(3.0));
        let f = Expansion::from(2f64.powi(-40)).add(&Expansion::from(-7.0));
        let g = Expansion::product(5.0, 1.0 + f64::EPSILON);
        let (a, b, c, d) = (1e17 + 1.0, 3e-5, 1.0 / 3.0, -2.5e10);
        let want = e
            .mul(&f)
            .add(&g)
            .sub(&Expansion::product(a, d).sub(&Expansion::product(b, c)));
        let mut acc = [0.0; 64];
        let mut tmp = [0.0; 16];
        let mut n = add_product_in_place(&mut acc, 0, &e.0, &f.0, 1.0, &mut tmp);
        n = add_in_place(&mut acc, n, &g.0);
        let mut m4 = [0.0; 4];
        let k = two_by_two_into(a, d, b, c, &mut m4);
        for &x in &m4[..k] {
            n = grow_in_place(&mut acc, n, -x);
        }
        let got = Expansion(acc[..n].to_vec());
        assert_eq!(got.sub(&want).sign(), 0);
        assert_eq!(sign_of(&acc[..n]), want.sign());
    }

    #[test]
    fn product_of_expansions_matches_integer_arithmetic() {
        // Integers up to 2^60 as two-component expansions; their product checked in i128.
        let a: i128 = (1 << 60) + 12345;
        let b: i128 = -(1 << 58) - 777;
        let ea = Expansion::from((1u64 << 60) as f64).add(&Expansion::from(12345.0));
        let eb = Expansion::from(-((1u64 << 58) as f64)).add(&Expansion::from(-777.0));
        let p = ea.mul(&eb);
        let exact = a * b;
        let back: i128 = p.0.iter().map(|&c| c as i128).sum();
        assert_eq!(back, exact);
        assert_eq!(p.sign(), -1);
    }
}
