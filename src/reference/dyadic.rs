//! Exact dyadic rationals `±m·2^e` with an arbitrary-precision integer `m`: every finite
//! `f64` is one, and sums, differences and products of them stay exact over the whole exponent
//! range, subnormals included, where [floating-point expansions](super::expansion) lose digits
//! to underflow (a product of `2^-1000` and `2^-100`).
//!
//! Schoolbook arithmetic on 32-bit limbs (D. E. Knuth, *The Art of Computer Programming*,
//! vol. 2, §4.3.1): the oracle compares a few products of degree two per query, so speed does
//! not matter.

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
}
