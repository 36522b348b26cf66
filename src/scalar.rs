//! The numeric types the kernels run on.
//!
//! Every kernel is written once, generic over [`Scalar`], and runs in `f32`, `f64` and (feature
//! `fixed`) the fixed-point types of [`fixed_point`](crate::fixed_point).
//!
//! # Design: a narrow type for data, a wide type for decisions
//!
//! A kernel takes its inputs in the *narrow* type `S` (vertices, centres, rays), forms the few
//! differences it needs there (`v1 - v0`, `origin - center`), then converts them to
//! [`Scalar::Wide`] and does every product, sum and comparison that decides hit or miss in the
//! wide type. It comes back to `S` ([`Scalar::narrow`]) only for the values it reports: `t`, the
//! point, the normal, the barycentric weights.
//!
//! For `f32` and `f64`, `Wide` is the type itself: `widen` and `narrow` are the identity and the
//! generated code is exactly the plain float code. The split exists for types whose products do
//! not fit in the type: a Q16.16 value times another is a Q32.32 value, a triple product (a
//! triangle determinant) needs 96 bits, and the sphere's discriminant multiplies four values.
//! Such a type sets `Wide` to a format whose fractional bits hold a product of four narrow
//! values exactly (for Q16.16, a Q64.64 in an `i128`), so that its hit/miss decisions are exact
//! and its range limits come from the narrow inputs alone, which a constructor can check. Division, the one operation that is neither exact nor cheap, happens
//! in the wide type once, on a hit, and narrows its result.
//!
//! The alternative, a trait of fused kernel primitives (`dot3`, `cross`, ...), was rejected: it
//! would put the algorithms' arithmetic into every numeric type instead of into one file per
//! algorithm.

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// Ring-and-order operations shared by the narrow and the wide type of a [`Scalar`].
///
/// `f32` and `f64` implement it when the `libm` feature (on by default) provides their square
/// roots.
///
/// ```
/// use isect::Arithmetic;
///
/// fn lerp<T: Arithmetic>(a: T, b: T, t: T) -> T {
///     a + (b - a) * t
/// }
/// assert_eq!(lerp(2.0f32, 4.0, 0.25), 2.5);
/// ```
pub trait Arithmetic:
    Copy
    + PartialOrd
    + Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// Additive identity.
    const ZERO: Self;
    /// Multiplicative identity.
    const ONE: Self;
    /// The largest value: `+∞` for floats, the largest representable value otherwise.
    const INFINITY: Self;
    /// The smallest positive value at full precision: the smallest normal value for floats, one
    /// unit in the last place for fixed point. A product below it has lost its precision, so the
    /// kernels treat such a determinant or squared length as zero.
    const MIN_POSITIVE: Self;

    /// Square root; `NaN` (or an unspecified value for types without `NaN`) for negative input.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert_eq!(Arithmetic::sqrt(6.25f64), 2.5);
    /// assert!(Arithmetic::sqrt(-1.0f32).is_nan());
    /// ```
    fn sqrt(self) -> Self;

    /// `false` for `NaN` and the infinities; always `true` for types without them.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert!(Arithmetic::is_finite(1e30f32));
    /// assert!(!Arithmetic::is_finite(f64::NAN));
    /// ```
    fn is_finite(self) -> bool;

    /// `true` if all three are finite. Floats test `(a − a) + (b − b) + (c − c) = 0`, which is
    /// `NaN` as soon as one is not finite: one branch instead of three.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert!(f32::all_finite(1.0, -2.0, f32::MAX));
    /// assert!(!f32::all_finite(1.0, f32::INFINITY, 0.0));
    /// ```
    #[inline]
    fn all_finite(a: Self, b: Self, c: Self) -> bool {
        a.is_finite() && b.is_finite() && c.is_finite()
    }

    /// `a·b − c·d` with about one rounding instead of three, so that its sign is the sign of
    /// the exact value unless it underflows: the tie-breaker of the watertight triangle test.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// // (1 + ε)(1 − ε) − 1 = −ε², which the plain expression rounds to zero.
    /// let (a, b) = (1.0 + f32::EPSILON, 1.0 - f32::EPSILON);
    /// assert_eq!(a * b - 1.0, 0.0);
    /// assert!(f32::difference_of_products(a, b, 1.0, 1.0) < 0.0);
    /// ```
    fn difference_of_products(a: Self, b: Self, c: Self, d: Self) -> Self;

    /// `[a/d, b/d, c/d]`: the one place a kernel divides, on a hit. Floats multiply by the
    /// reciprocal (one division); fixed point divides each, since a reciprocal of a large
    /// denominator would keep few significant bits.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert_eq!(f32::quotients([1.0, 2.0, 3.0], 4.0), [0.25, 0.5, 0.75]);
    /// ```
    #[inline]
    fn quotients(numerators: [Self; 3], denominator: Self) -> [Self; 3] {
        let inverse = Self::ONE / denominator;
        // Spelled out: `map` stays a loop through the stack at `opt-level = "s"`.
        let [a, b, c] = numerators;
        [a * inverse, b * inverse, c * inverse]
    }

    /// Absolute value. `NaN` stays `NaN`.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert_eq!(Arithmetic::abs(-3.5f32), 3.5);
    /// ```
    #[inline]
    fn abs(self) -> Self {
        if self < Self::ZERO { -self } else { self }
    }

    /// The smaller of two values; if either is `NaN`, the other one.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert_eq!(Arithmetic::min(2.0f64, -1.0), -1.0);
    /// assert_eq!(Arithmetic::min(f32::NAN, 1.0), 1.0);
    /// ```
    #[inline]
    #[allow(clippy::eq_op)] // `self != self` is the generic NaN test
    fn min(self, other: Self) -> Self {
        if other < self || self != self {
            other
        } else {
            self
        }
    }

    /// The larger of two values; if either is `NaN`, the other one.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert_eq!(Arithmetic::max(2.0f64, -1.0), 2.0);
    /// assert_eq!(Arithmetic::max(1.0, f32::NAN), 1.0);
    /// ```
    #[inline]
    #[allow(clippy::eq_op)] // `self != self` is the generic NaN test
    fn max(self, other: Self) -> Self {
        if other > self || self != self {
            other
        } else {
            self
        }
    }
}

/// A numeric type the kernels accept: the narrow type of points, directions and results.
///
/// See the [module documentation](self) for why it carries a second, wide type.
///
/// ```
/// use isect::{Arithmetic, Scalar};
///
/// // For floats the wide type is the type itself.
/// let w: f32 = 1.5f32.widen();
/// assert_eq!(f32::narrow(w * w), 2.25);
/// assert_eq!(<f32 as Arithmetic>::sqrt(2.25), 1.5);
/// ```
pub trait Scalar: Arithmetic {
    /// The type in which products, their sums and hit/miss comparisons are computed.
    type Wide: Arithmetic;

    /// The largest magnitude of a coordinate, direction component or radius for which no
    /// kernel's intermediate can overflow: the largest finite value for floats, whose
    /// overflow becomes an infinity that the kernels reject; a derived bound for fixed point.
    /// The shapes' and rays' `try_new` constructors check it.
    const DOMAIN: Self;

    /// Converts exactly to the wide type.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(0.1f32.widen(), 0.1f32);
    /// ```
    fn widen(self) -> Self::Wide;

    /// Converts back from the wide type, rounding to nearest.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f64::narrow(0.5), 0.5);
    /// ```
    fn narrow(wide: Self::Wide) -> Self;
}

/// `f32` products are exact in `f64`: one rounding for the difference, one back to `f32`.
#[cfg(feature = "libm")]
fn difference_of_products_f32(a: f32, b: f32, c: f32, d: f32) -> f32 {
    (f64::from(a) * f64::from(b) - f64::from(c) * f64::from(d)) as f32
}

/// Kahan's algorithm with fused multiply-adds: within two units in the last place of the exact
/// value (Jeannerod, Louvet and Muller, "Further analysis of Kahan's algorithm for the accurate
/// computation of 2×2 determinants", *Mathematics of Computation*, 2013).
#[cfg(feature = "libm")]
fn difference_of_products_f64(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let cd = c * d;
    let error = libm::fma(-c, d, cd);
    libm::fma(a, b, -cd) + error
}

#[cfg(feature = "libm")]
macro_rules! impl_float {
    ($t:ty, $sqrt:path, $difference_of_products:path) => {
        impl Arithmetic for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const INFINITY: Self = <$t>::INFINITY;
            const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;

            #[inline]
            fn sqrt(self) -> Self {
                $sqrt(self)
            }

            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }

            #[inline]
            #[allow(clippy::eq_op)] // `x − x` is zero exactly when `x` is finite
            fn all_finite(a: Self, b: Self, c: Self) -> bool {
                (a - a) + (b - b) + (c - c) == 0.0
            }

            #[inline]
            fn difference_of_products(a: Self, b: Self, c: Self, d: Self) -> Self {
                $difference_of_products(a, b, c, d)
            }
        }

        impl Scalar for $t {
            type Wide = $t;
            const DOMAIN: Self = <$t>::MAX;

            #[inline]
            fn widen(self) -> Self {
                self
            }

            #[inline]
            fn narrow(wide: Self) -> Self {
                wide
            }
        }
    };
}

#[cfg(feature = "libm")]
impl_float!(f32, crate::sqrt::sqrt_f32, difference_of_products_f32);
#[cfg(feature = "libm")]
impl_float!(f64, libm::sqrt, difference_of_products_f64);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_max_prefer_the_number_over_nan() {
        assert_eq!(Arithmetic::min(f32::NAN, 1.0), 1.0);
        assert_eq!(Arithmetic::min(1.0, f32::NAN), 1.0);
        assert_eq!(Arithmetic::max(f32::NAN, -1.0), -1.0);
        assert_eq!(Arithmetic::max(-1.0, f32::NAN), -1.0);
        assert_eq!(Arithmetic::min(-2.0f64, 3.0), -2.0);
        assert_eq!(Arithmetic::max(-2.0f64, 3.0), 3.0);
    }

    #[test]
    fn abs_keeps_nan_and_clears_sign() {
        assert!(Arithmetic::abs(f32::NAN).is_nan());
        assert_eq!(Arithmetic::abs(-0.5f32), 0.5);
        assert_eq!(Arithmetic::abs(f64::NEG_INFINITY), f64::INFINITY);
    }

    #[test]
    fn difference_of_products_keeps_the_sign_the_plain_form_loses() {
        // a·b and c·d differ by less than their rounding: the plain form says zero.
        let (a, b) = (1.0 + f32::EPSILON, 1.0 - f32::EPSILON);
        assert_eq!(a * b - 1.0, 0.0);
        assert!(f32::difference_of_products(a, b, 1.0, 1.0) < 0.0);
        let (a, b) = (1.0 + f64::EPSILON, 1.0 - f64::EPSILON);
        assert_eq!(a * b - 1.0, 0.0);
        let exact = -f64::EPSILON * f64::EPSILON;
        assert_eq!(f64::difference_of_products(a, b, 1.0, 1.0), exact);
        assert_eq!(f64::difference_of_products(3.0, 5.0, 5.0, 3.0), 0.0);
    }

    #[test]
    fn all_finite_rejects_any_nan_or_infinity() {
        assert!(f32::all_finite(f32::MAX, -f32::MAX, 0.0));
        assert!(f64::all_finite(f64::MIN_POSITIVE, -0.0, 1e300));
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
            assert!(!f32::all_finite(bad, 1.0, 1.0));
            assert!(!f32::all_finite(1.0, bad, 1.0));
            assert!(!f32::all_finite(1.0, 1.0, bad));
        }
        assert!(!f64::all_finite(f64::INFINITY, f64::NEG_INFINITY, 0.0));
    }

    #[test]
    fn sqrt_is_correctly_rounded() {
        assert_eq!(<f32 as Arithmetic>::sqrt(2.0), core::f32::consts::SQRT_2);
        assert_eq!(<f64 as Arithmetic>::sqrt(2.0), core::f64::consts::SQRT_2);
        assert!(<f32 as Arithmetic>::sqrt(-1.0).is_nan());
    }
}
