//! Exact fixed-point values by degree: the [`Scalar`](crate::Scalar) degree types of
//! [`Q16`](super::Q16) and [`Q24`](super::Q24).
//!
//! A value of degree `n` is a product of `n` fixed-point values with `F` fractional bits each,
//! so it has `n·F` fractional bits and is an integer in units of `2^(−n·F)`. Products add
//! degrees and never round; sums stay within a degree. The integers are as narrow as the
//! domain allows (the table in [`fixed_point`](super)): `i32`, `i64`, `i128` and `i128`, and
//! the products are built from 32 × 32 → 64-bit multiplications ([`integer`](super::integer)).
//!
//! No operation checks for overflow: each kernel checks its inputs against the domain once
//! ([`Scalar::in_domain`](crate::Scalar::in_domain)), and within it the bounds in the table hold.
//! A debug build still traps on overflow, so `tests/domain.rs` proves the bounds at the
//! domain's corners in both profiles.

use super::integer::{mul_32, mul_64, mul_64_32, mul_128_32};
use crate::scalar::Exact;
use core::fmt;
use core::ops::{Add, Mul, Neg, Sub};

macro_rules! degree {
    ($(#[$doc:meta])* $name:ident($int:ty), $degree:expr) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord)]
        pub struct $name<const F: u32>(pub(crate) $int);

        impl<const F: u32> $name<F> {
            /// The value whose integer in units of the last place is `bits`.
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($name), ";\n\n", "let x = ", stringify!($name), "::<16>::from_bits(3);\nassert_eq!(x.to_bits(), 3);\n", "```")]
            #[inline]
            pub const fn from_bits(bits: $int) -> Self {
                Self(bits)
            }

            /// The integer in units of the last place, `2^(−degree·F)`.
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($name), ";\n\n", "assert_eq!(", stringify!($name), "::<8>::from_bits(-5).to_bits(), -5);\n", "```")]
            #[inline]
            pub const fn to_bits(self) -> $int {
                self.0
            }

            /// The value, rounded to the nearest `f64`.
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($name), ";\n\n", "let one = ", stringify!($name), "::<8>::from_bits(1 << (8 * ", stringify!($degree), "));\nassert_eq!(one.to_f64(), 1.0);\n", "```")]
            #[inline]
            pub fn to_f64(self) -> f64 {
                let mut x = self.0 as f64;
                let mut k = 0;
                while k < $degree {
                    x /= (1u64 << F) as f64;
                    k += 1;
                }
                x
            }
        }

        impl<const F: u32> Add for $name<F> {
            type Output = Self;
            #[inline]
            fn add(self, rhs: Self) -> Self {
                Self(self.0 + rhs.0)
            }
        }

        impl<const F: u32> Sub for $name<F> {
            type Output = Self;
            #[inline]
            fn sub(self, rhs: Self) -> Self {
                Self(self.0 - rhs.0)
            }
        }

        impl<const F: u32> Neg for $name<F> {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                Self(-self.0)
            }
        }

        impl<const F: u32> Exact for $name<F> {
            const ZERO: Self = Self(0);
            const MIN_POSITIVE: Self = Self(1);
            type Sign = bool;

            #[inline]
            fn is_finite(self) -> bool {
                true
            }

            #[inline]
            fn sign(negative: bool) -> bool {
                negative
            }

            #[inline]
            fn flip(self, negative: bool) -> Self {
                self.negate_if(negative)
            }
        }

        impl<const F: u32> fmt::Debug for $name<F> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                fmt::Debug::fmt(&self.to_f64(), f)
            }
        }
    };
}

degree! {
    /// A fixed-point value of degree one (an input or a difference of inputs), `F` fractional
    /// bits in an `i32`.
    Linear(i32), 1
}

degree! {
    /// A product of two fixed-point values, `2F` fractional bits in an `i64`.
    Quadratic(i64), 2
}

degree! {
    /// A product of three fixed-point values, `3F` fractional bits in an `i128` (below 2⁹⁵
    /// over the domain).
    Cubic(i128), 3
}

degree! {
    /// A product of four fixed-point values, `4F` fractional bits in an `i128`.
    Quartic(i128), 4
}

impl<const F: u32> Mul for Linear<F> {
    type Output = Quadratic<F>;
    #[inline]
    fn mul(self, rhs: Self) -> Quadratic<F> {
        Quadratic(mul_32(self.0, rhs.0))
    }
}

impl<const F: u32> Mul<Linear<F>> for Quadratic<F> {
    type Output = Cubic<F>;
    #[inline]
    fn mul(self, rhs: Linear<F>) -> Cubic<F> {
        Cubic(mul_64_32(self.0, rhs.0))
    }
}

impl<const F: u32> Mul for Quadratic<F> {
    type Output = Quartic<F>;
    #[inline]
    fn mul(self, rhs: Self) -> Quartic<F> {
        Quartic(mul_64(self.0, rhs.0))
    }
}

impl<const F: u32> Mul<Linear<F>> for Cubic<F> {
    type Output = Quartic<F>;
    #[inline]
    fn mul(self, rhs: Linear<F>) -> Quartic<F> {
        Quartic(mul_128_32(self.0, rhs.0))
    }
}

impl<const F: u32> From<Linear<F>> for Quadratic<F> {
    #[inline]
    fn from(x: Linear<F>) -> Self {
        Self(i64::from(x.0) << F)
    }
}

impl<const F: u32> From<Quadratic<F>> for Cubic<F> {
    #[inline]
    fn from(x: Quadratic<F>) -> Self {
        Self(i128::from(x.0) << F)
    }
}

impl<const F: u32> From<Cubic<F>> for Quartic<F> {
    #[inline]
    fn from(x: Cubic<F>) -> Self {
        Self(x.0 << F)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_add_degrees_exactly() {
        let half = Linear::<16>(1 << 15);
        let three = Linear::<16>(3 << 16);
        let p = half * three;
        assert_eq!(p.to_f64(), 1.5);
        assert_eq!((p * half).to_f64(), 0.75);
        assert_eq!((p * p).to_f64(), 2.25);
        assert_eq!((p * half * three).to_f64(), 2.25);
        // One step times one step is 2⁻³² exactly, far below a Q16.16 step.
        let step = Linear::<16>(1);
        assert_eq!((step * step).to_bits(), 1);
    }

    #[test]
    fn lifting_keeps_the_value() {
        let x = Linear::<8>(-77);
        let q = Quadratic::from(x);
        let c = Cubic::from(q);
        let f = Quartic::from(c);
        assert_eq!(
            (q.to_f64(), c.to_f64(), f.to_f64()),
            (x.to_f64(), x.to_f64(), x.to_f64())
        );
        assert!(Quadratic::<8>::from(Linear(1)) > Quadratic::ZERO);
        assert_eq!(-Cubic::<16>(5) + Cubic(5), Cubic::ZERO);
    }
}
