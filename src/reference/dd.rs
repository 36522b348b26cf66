//! Double-double arithmetic: an unevaluated sum `hi + lo` of two `f64`, about 106 bits.
//!
//! The algorithms are the classic error-free transformations (Dekker 1971, Knuth's TwoSum) in
//! the form of Hida, Li and Bailey's QD library ("Algorithms for Quad-Double Precision Floating
//! Point Arithmetic", 2001): accurate addition, multiplication via a fused multiply-add, and
//! division and square root refined by Newton steps. Relative error about `2^-104` per
//! operation while no intermediate overflows or underflows.

use core::cmp::Ordering;
use core::ops::{Add, Div, Mul, Neg, Sub};

#[derive(Clone, Copy, Debug)]
pub struct Dd {
    hi: f64,
    lo: f64,
}

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd {
        hi: s,
        lo: b - (s - a),
    }
}

impl Dd {
    pub const ZERO: Dd = Dd { hi: 0.0, lo: 0.0 };
    pub const ONE: Dd = Dd { hi: 1.0, lo: 0.0 };

    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    pub fn abs(self) -> Dd {
        if self.hi < 0.0 { -self } else { self }
    }

    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd::ZERO;
        }
        // One Newton step from the f64 root doubles its 53 bits.
        let x = Dd::from(self.hi.sqrt());
        x + (self - x * x) / (x + x)
    }

    pub fn is_zero(self) -> bool {
        self.hi == 0.0
    }
}

impl From<f64> for Dd {
    fn from(hi: f64) -> Dd {
        Dd { hi, lo: 0.0 }
    }
}

impl Add for Dd {
    type Output = Dd;
    fn add(self, b: Dd) -> Dd {
        let (s1, s2) = two_sum(self.hi, b.hi);
        let (t1, t2) = two_sum(self.lo, b.lo);
        let r = quick_two_sum(s1, s2 + t1);
        quick_two_sum(r.hi, r.lo + t2)
    }
}

impl Neg for Dd {
    type Output = Dd;
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sub for Dd {
    type Output = Dd;
    fn sub(self, b: Dd) -> Dd {
        self + -b
    }
}

impl Mul for Dd {
    type Output = Dd;
    fn mul(self, b: Dd) -> Dd {
        let p = self.hi * b.hi;
        let e = self.hi.mul_add(b.hi, -p);
        quick_two_sum(p, e + (self.hi * b.lo + self.lo * b.hi))
    }
}

impl Div for Dd {
    type Output = Dd;
    fn div(self, b: Dd) -> Dd {
        let q1 = self.hi / b.hi;
        let r = self - b * Dd::from(q1);
        let q2 = r.hi / b.hi;
        let r = r - b * Dd::from(q2);
        let q3 = r.hi / b.hi;
        let q = quick_two_sum(q1, q2);
        q + Dd::from(q3)
    }
}

impl PartialEq for Dd {
    fn eq(&self, b: &Dd) -> bool {
        (*self - *b).hi == 0.0
    }
}

impl PartialOrd for Dd {
    fn partial_cmp(&self, b: &Dd) -> Option<Ordering> {
        (*self - *b).hi.partial_cmp(&0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_and_sums_are_exact_where_f64_is_not() {
        let a = Dd::from(1.0 + f64::EPSILON);
        let sq = a * a; // 1 + 2ε + ε², not representable in f64
        assert_eq!(sq.hi, 1.0 + 2.0 * f64::EPSILON);
        assert_eq!(sq.lo, f64::EPSILON * f64::EPSILON);
        let back = sq - Dd::from(1.0) - Dd::from(2.0 * f64::EPSILON);
        assert_eq!(back.to_f64(), f64::EPSILON * f64::EPSILON);
    }

    #[test]
    fn division_and_sqrt_invert_multiplication() {
        let three = Dd::from(3.0);
        let third = Dd::ONE / three;
        let err = (third * three - Dd::ONE).to_f64().abs();
        assert!(err < 1e-31, "{err}");
        let two = Dd::from(2.0);
        let root = two.sqrt();
        let err = (root * root - two).to_f64().abs();
        assert!(err < 1e-31, "{err}");
        assert!(Dd::from(-1.0).sqrt().is_zero());
    }
}
