//! Exact dyadic rationals `±m·2^e` with an arbitrary-precision integer `m`: every finite
//! `f64` is one, and sums, differences and products of them stay exact over the whole exponent
//! range, subnormals included, where floating-point expansions (Shewchuk 1997) lose digits
//! to underflow (a product of `2^-1000` and `2^-100`).
//!
//! Schoolbook arithmetic on 32-bit limbs (D. E. Knuth, *The Art of Computer Programming*,
//! vol. 2, §4.3.1): the oracle compares a few products of degree two per query, so speed does
//! not matter.

use super::dd::Dd;
use core::cmp::Ordering;
use core::ops::{Add, Mul, Neg, Sub};
use std::vec;
use std::vec::Vec;

/// `±magnitude·2^exponent`; the magnitude's limbs least significant first, no trailing zeros
/// (zero has none).
#[derive(Clone, Debug)]
pub struct Dyadic {
    negative: bool,
    magnitude: Vec<u32>,
    exponent: i32,
}

impl Dyadic {
    /// `x` exactly; `None` for infinities and `NaN`.
    pub fn from_f64(x: f64) -> Option<Dyadic> {
        if !x.is_finite() {
            return None;
        }
        let bits = x.to_bits();
        let biased = ((bits >> 52) & 0x7ff) as i32;
        let fraction = bits & ((1 << 52) - 1);
        // Subnormals have no implicit bit and the exponent of the smallest normal.
        let (mantissa, exponent) = if biased == 0 {
            (fraction, -1074)
        } else {
            (fraction | (1 << 52), biased - 1075)
        };
        let magnitude = trimmed(vec![mantissa as u32, (mantissa >> 32) as u32]);
        Some(Dyadic {
            negative: x < 0.0,
            magnitude,
            exponent,
        })
    }

    /// `-1`, `0` or `1`.
    pub fn signum(&self) -> i32 {
        match (self.magnitude.is_empty(), self.negative) {
            (true, _) => 0,
            (false, true) => -1,
            (false, false) => 1,
        }
    }

    /// The value to double-double precision, or `None` beyond `f64`'s range.
    pub fn to_dd(&self) -> Option<Dd> {
        let hi = self.approximate();
        let rest = self - &Dyadic::from_f64(hi)?;
        Some(Dd::from(hi) + Dd::from(rest.approximate()))
    }

    /// The value to within about two units of `f64`'s last place (infinite beyond its range):
    /// its top 96 bits, rounded once, then scaled.
    fn approximate(&self) -> f64 {
        let len = self.magnitude.len();
        let take = len.min(3);
        let top = self.magnitude.get(len - take..).unwrap_or(&[]);
        let m = top
            .iter()
            .rev()
            .fold(0u128, |m, &limb| (m << 32) | u128::from(limb));
        let shift = 32 * (len - take) as i32 + self.exponent;
        // 2^shift as two factors, each a normal power (shift spans about ±2,200).
        let half = shift / 2;
        let value = m as f64 * 2f64.powi(half) * 2f64.powi(shift - half);
        if self.negative { -value } else { value }
    }

    /// The magnitude shifted left by `bits`.
    fn shifted(&self, bits: u32) -> Vec<u32> {
        let (limbs, rest) = ((bits / 32) as usize, bits % 32);
        let mut out = vec![0; limbs];
        let mut carry = 0u32;
        for &x in &self.magnitude {
            let wide = ((x as u64) << rest) | carry as u64;
            out.push(wide as u32);
            carry = (wide >> 32) as u32;
        }
        out.push(carry);
        trimmed(out)
    }
}

fn trimmed(mut limbs: Vec<u32>) -> Vec<u32> {
    while limbs.last() == Some(&0) {
        limbs.pop();
    }
    limbs
}

fn compare(a: &[u32], b: &[u32]) -> Ordering {
    a.len()
        .cmp(&b.len())
        .then_with(|| a.iter().rev().cmp(b.iter().rev()))
}

fn add_magnitudes(a: &[u32], b: &[u32]) -> Vec<u32> {
    let mut out = Vec::with_capacity(a.len().max(b.len()) + 1);
    let mut carry = 0u64;
    for i in 0..a.len().max(b.len()) {
        let sum = *a.get(i).unwrap_or(&0) as u64 + *b.get(i).unwrap_or(&0) as u64 + carry;
        out.push(sum as u32);
        carry = sum >> 32;
    }
    out.push(carry as u32);
    trimmed(out)
}

/// `a − b` for `a ≥ b`.
fn sub_magnitudes(a: &[u32], b: &[u32]) -> Vec<u32> {
    let mut out = Vec::with_capacity(a.len());
    let mut borrow = 0i64;
    for (i, &x) in a.iter().enumerate() {
        let mut diff = x as i64 - *b.get(i).unwrap_or(&0) as i64 - borrow;
        borrow = (diff < 0) as i64;
        diff += borrow << 32;
        out.push(diff as u32);
    }
    trimmed(out)
}

impl Add for &Dyadic {
    type Output = Dyadic;
    fn add(self, other: &Dyadic) -> Dyadic {
        // Align both to the smaller exponent.
        let exponent = self.exponent.min(other.exponent);
        let a = self.shifted((self.exponent - exponent) as u32);
        let b = other.shifted((other.exponent - exponent) as u32);
        let (negative, magnitude) = if self.negative == other.negative {
            (self.negative, add_magnitudes(&a, &b))
        } else {
            match compare(&a, &b) {
                Ordering::Less => (other.negative, sub_magnitudes(&b, &a)),
                _ => (self.negative, sub_magnitudes(&a, &b)),
            }
        };
        Dyadic {
            negative,
            magnitude,
            exponent,
        }
    }
}

impl Neg for &Dyadic {
    type Output = Dyadic;
    fn neg(self) -> Dyadic {
        Dyadic {
            negative: !self.negative,
            ..self.clone()
        }
    }
}

impl Sub for &Dyadic {
    type Output = Dyadic;
    fn sub(self, other: &Dyadic) -> Dyadic {
        self + &-other
    }
}

impl Mul for &Dyadic {
    type Output = Dyadic;
    fn mul(self, other: &Dyadic) -> Dyadic {
        let (a, b) = (&self.magnitude, &other.magnitude);
        let mut out = vec![0u32; a.len() + b.len() + 1];
        for (i, &x) in a.iter().enumerate() {
            let mut carry = 0u64;
            for (j, &y) in b.iter().enumerate() {
                let wide = x as u64 * y as u64 + out[i + j] as u64 + carry;
                out[i + j] = wide as u32;
                carry = wide >> 32;
            }
            out[i + b.len()] = carry as u32;
        }
        Dyadic {
            negative: self.negative != other.negative,
            magnitude: trimmed(out),
            exponent: self.exponent + other.exponent,
        }
    }
}

/// A point or vector with exact coordinates.
pub type Dyadic3 = [Dyadic; 3];

/// Exact coordinates of `f64` ones; `None` if one is not finite.
pub fn exact3(a: [f64; 3]) -> Option<Dyadic3> {
    Some([
        Dyadic::from_f64(a[0])?,
        Dyadic::from_f64(a[1])?,
        Dyadic::from_f64(a[2])?,
    ])
}

/// `a − b`, exactly.
pub fn sub3(a: &Dyadic3, b: &Dyadic3) -> Dyadic3 {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

/// `a · b`, exactly.
pub fn dot3(a: &Dyadic3, b: &Dyadic3) -> Dyadic {
    &(&(&a[0] * &b[0]) + &(&a[1] * &b[1])) + &(&a[2] * &b[2])
}

/// `a × b`, exactly.
pub fn cross3(a: &Dyadic3, b: &Dyadic3) -> Dyadic3 {
    [
        &(&a[1] * &b[2]) - &(&a[2] * &b[1]),
        &(&a[2] * &b[0]) - &(&a[0] * &b[2]),
        &(&a[0] * &b[1]) - &(&a[1] * &b[0]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d(x: f64) -> Dyadic {
        Dyadic::from_f64(x).unwrap()
    }

    #[test]
    fn products_below_the_subnormals_keep_their_sign() {
        // 2^-1074 · 2^-1074 is far below f64's range; the difference of two such is not zero.
        let tiny = d(f64::from_bits(1));
        let a = &tiny * &tiny;
        let b = &(&tiny * &d(3.0)) * &tiny;
        assert_eq!((&b - &a).signum(), 1);
        assert_eq!((&a - &a).signum(), 0);
        assert_eq!((&a - &b).signum(), -1);
    }

    #[test]
    fn sums_across_the_whole_range_are_exact() {
        // (2^1000 + 2^-1000) − 2^1000 − 2^-1000 = 0, and without the last term positive.
        let (big, small) = (d(2f64.powi(1000)), d(2f64.powi(-1000)));
        let sum = &(&big + &small) - &big;
        assert_eq!(sum.signum(), 1);
        assert_eq!((&sum - &small).signum(), 0);
        assert_eq!((&d(-1.5) + &d(1.5)).signum(), 0);
        assert_eq!(d(-0.0).signum(), 0);
        assert!(Dyadic::from_f64(f64::NAN).is_none());
    }

    #[test]
    fn values_come_back_to_double_double_precision() {
        // 1 + 2^-80: beyond f64, within double-double.
        let x = &d(1.0) + &d(2f64.powi(-80));
        let back = x.to_dd().unwrap() - Dd::from(1.0);
        assert_eq!(back.to_f64(), 2f64.powi(-80));
        // A product below f64's range, and one above it.
        let tiny = d(f64::from_bits(1));
        assert_eq!((&tiny * &d(0.5)).to_dd().unwrap().to_f64(), 0.0);
        assert!((&d(f64::MAX) * &d(4.0)).to_dd().is_none());
        assert_eq!(d(-3.5).to_dd().unwrap().to_f64(), -3.5);
    }

    #[test]
    fn a_cross_product_of_mixed_scales_is_exact() {
        // Two edges that differ only by 2^-140 in one coordinate of size one.
        let e1 = [d(0.0), &d(1.0) + &d(2f64.powi(-140)), d(1.0)];
        let e2 = exact3([0.0, 1.0, 1.0]).unwrap();
        let n = cross3(&e1, &e2);
        assert_eq!(n[0].to_dd().unwrap().to_f64(), 2f64.powi(-140));
        assert_eq!(dot3(&n, &e2).signum(), 0);
        assert_eq!(sub3(&e1, &e1).map(|x| x.signum()), [0; 3]);
    }
}
