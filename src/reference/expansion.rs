//! Exact arithmetic on floating-point expansions: a value held as an unevaluated sum of `f64`
//! components that do not overlap, so that sums, differences and products of `f64` inputs are
//! exact and signs are decided without rounding.
//!
//! The method is J. R. Shewchuk's, "Adaptive Precision Floating-Point Arithmetic and Fast
//! Robust Geometric Predicates", *Discrete & Computational Geometry* 18, 1997: error-free
//! `TwoSum` and `TwoProduct` (here by a fused multiply-add), GROW-EXPANSION to add one
//! component, and COMPRESS to keep expansions short. It is exact while no product underflows
//! or overflows `f64` (for the oracle's determinants of degree three, inputs between about
//! `1e-100` and `1e100` in magnitude; every `f32`).
//!
//! The oracle needs it where double-double is not enough: a triangle's edge cross product
//! `e1 × e2` can cancel in more than 106 bits when one coordinate mixes `1e-6` and `1e-43`
//! (an `f32` triangle near the origin), and its sign then decides the ray's side.

use super::dd::Dd;
use core::ops::{Add, Mul, Neg, Sub};
use std::vec;
use std::vec::Vec;

/// An exact value: components of increasing magnitude, none overlapping, no zeros.
#[derive(Clone, Debug, Default)]
pub struct Expansion(Vec<f64>);

fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

impl From<f64> for Expansion {
    fn from(x: f64) -> Expansion {
        Expansion(if x == 0.0 { Vec::new() } else { vec![x] })
    }
}

impl Expansion {
    /// This plus one component (GROW-EXPANSION), zeros dropped.
    fn grow(&mut self, b: f64) {
        let mut q = b;
        let mut out = Vec::with_capacity(self.0.len() + 1);
        for &e in &self.0 {
            let (sum, error) = two_sum(q, e);
            if error != 0.0 {
                out.push(error);
            }
            q = sum;
        }
        if q != 0.0 {
            out.push(q);
        }
        self.0 = out;
    }

    /// COMPRESS: the same value in as few components as it takes.
    fn compress(&mut self) {
        let e = &self.0;
        if e.len() < 2 || !self.is_finite() {
            return;
        }
        // Top down: each partial sum absorbs what it can of the next smaller component.
        let mut g = Vec::with_capacity(e.len());
        let mut q = e[e.len() - 1];
        for &x in e.iter().rev().skip(1) {
            let (sum, error) = two_sum(q, x);
            if error != 0.0 {
                g.push(sum);
                q = error;
            } else {
                q = sum;
            }
        }
        g.push(q);
        // Bottom up: the smallest grown by the others, in increasing order.
        let smallest = g.pop().unwrap_or(0.0);
        g.reverse();
        self.0 = g;
        self.grow(smallest);
    }

    /// `-1`, `0` or `1`: the sign of its largest component, which is the sign of the sum.
    pub fn signum(&self) -> i32 {
        match self.0.last() {
            Some(&x) if x > 0.0 => 1,
            Some(&x) if x < 0.0 => -1,
            _ => 0,
        }
    }

    /// Whether every component is finite (an intermediate that overflowed is not).
    pub fn is_finite(&self) -> bool {
        self.0.iter().all(|x| x.is_finite())
    }

    /// The value to double-double precision: summed from the smallest component up.
    pub fn to_dd(&self) -> Dd {
        self.0.iter().fold(Dd::ZERO, |acc, &x| acc + Dd::from(x))
    }
}

impl Add for &Expansion {
    type Output = Expansion;
    fn add(self, b: &Expansion) -> Expansion {
        let mut sum = self.clone();
        for &x in &b.0 {
            sum.grow(x);
        }
        sum.compress();
        sum
    }
}

impl Neg for &Expansion {
    type Output = Expansion;
    fn neg(self) -> Expansion {
        Expansion(self.0.iter().map(|x| -x).collect())
    }
}

impl Sub for &Expansion {
    type Output = Expansion;
    fn sub(self, b: &Expansion) -> Expansion {
        self + &-b
    }
}

impl Mul for &Expansion {
    type Output = Expansion;
    fn mul(self, b: &Expansion) -> Expansion {
        let mut product = Expansion::default();
        for &x in &self.0 {
            for &y in &b.0 {
                let p = x * y;
                product.grow(x.mul_add(y, -p));
                product.grow(p);
            }
        }
        product.compress();
        product
    }
}

/// A point or vector with exact coordinates.
pub type Exact3 = [Expansion; 3];

/// Exact coordinates of `f64` ones.
pub fn exact3(a: [f64; 3]) -> Exact3 {
    a.map(Expansion::from)
}

/// `a − b`, exactly.
pub fn sub3(a: &Exact3, b: &Exact3) -> Exact3 {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

/// `a · b`, exactly.
pub fn dot3(a: &Exact3, b: &Exact3) -> Expansion {
    &(&(&a[0] * &b[0]) + &(&a[1] * &b[1])) + &(&a[2] * &b[2])
}

/// `a × b`, exactly.
pub fn cross3(a: &Exact3, b: &Exact3) -> Exact3 {
    [
        &(&a[1] * &b[2]) - &(&a[2] * &b[1]),
        &(&a[2] * &b[0]) - &(&a[0] * &b[2]),
        &(&a[0] * &b[1]) - &(&a[1] * &b[0]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signs_survive_cancellation_beyond_double_double() {
        // (1 + 2^-60)(1 + 2^-60) − 1 − 2^-59 = 2^-120: 120 bits below the terms.
        let a = &Expansion::from(1.0) + &Expansion::from(2f64.powi(-60));
        let rest = &(&(&a * &a) - &Expansion::from(1.0)) - &Expansion::from(2f64.powi(-59));
        assert_eq!(rest.signum(), 1);
        assert_eq!(rest.to_dd().to_f64(), 2f64.powi(-120));
        assert_eq!((&rest - &rest).signum(), 0);
    }

    #[test]
    fn a_cross_product_of_mixed_scales_is_exact() {
        // Two edges that differ only by 2^-140 in one coordinate of size one.
        let tiny = Expansion::from(2f64.powi(-140));
        let e1 = [
            Expansion::from(0.0),
            &Expansion::from(1.0) + &tiny,
            Expansion::from(1.0),
        ];
        let e2 = exact3([0.0, 1.0, 1.0]);
        let n = cross3(&e1, &e2);
        assert_eq!(n[0].to_dd().to_f64(), 2f64.powi(-140));
        assert_eq!(dot3(&n, &e2).signum(), 0);
        assert!(!(&Expansion::from(f64::MAX) * &Expansion::from(2.0)).is_finite());
    }
}
