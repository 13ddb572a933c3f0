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
        let mut out = Vec::with_capacity(self.0.len() + 1);
        let mut q = b;
        for &e in &self.0 {
            let (x, y) = two_sum(q, e);
            if y != 0.0 {
                out.push(y);
            }
            q = x;
        }
        if q != 0.0 {
            out.push(q);
        }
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
        let mut out = Vec::with_capacity(2 * self.0.len());
        let mut it = self.0.iter();
        let Some(&first) = it.next() else {
            return Expansion(out);
        };
        let (mut q, low) = two_product(first, b);
        if low != 0.0 {
            out.push(low);
        }
        for &e in it {
            let (p1, p0) = two_product(e, b);
            let (s, lo) = two_sum(q, p0);
            if lo != 0.0 {
                out.push(lo);
            }
            let (hi, lo2) = two_sum(p1, s);
            if lo2 != 0.0 {
                out.push(lo2);
            }
            q = hi;
        }
        if q != 0.0 {
            out.push(q);
        }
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
