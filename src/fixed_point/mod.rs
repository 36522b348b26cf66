//! Fixed-point scalars for targets without an FPU: exact hit/miss decisions on 32- and 64-bit
//! integer arithmetic.
//!
//! [`Q16`] (Q16.16: range ±32768, step 2⁻¹⁶ ≈ 1.5e-5) serves firmware scenes of a few hundred
//! units at sub-millimetre precision (if the unit is a metre); [`Q24`] (Q24.8: range ±8.4e6,
//! step 2⁻⁸ ≈ 0.004) serves large worlds, kilometres across at millimetre-to-centimetre
//! steps. Both store one `i32`, and one integer design serves both: only the number of
//! fractional bits `F` (16 or 8) differs.
//!
//! # Exact decisions, by degree
//!
//! A kernel converts its inputs once to [`Linear`] values (the `i32` itself) and types every
//! product by its degree ([`Scalar`]'s `E1`…`E4`): a product of two is a [`Quadratic`]
//! (`i64`, `2F` fractional bits), of three a [`Cubic`] (`i128` below 2⁹⁵, `3F`), of four a
//! [`Quartic`] (`i128`, `4F`). No product rounds, so every sign a decision tests (an edge
//! numerator, a determinant, a discriminant, a numerator against `det·t_max`) is exact, and the
//! triangle tests that decide on such signs are watertight by construction (`tests/leaks.rs`).
//! The products are built from 32 × 32 → 64-bit multiplications (four 16-bit `MULS` on a
//! Cortex-M0), sums of partial products stay in 64 bits where the bounds allow (the dot
//! product of a quadratic and a linear vector), and 128-bit arithmetic is used only for values
//! of degree three and four.
//!
//! Only the reported values round: `t` and the barycentric weights are quotients, correctly
//! rounded (`t`) or within `0.5 + 3·10⁻⁴` steps (the weights), by multiplication with one
//! Newton–Raphson reciprocal of the determinant ([`Reciprocal`]); unit normals come from a
//! Newton–Raphson inverse square root; no kernel divides or takes a square root bit by bit.
//! The sphere's root is an integer square root of the exact discriminant.
//!
//! Every decision is made before anything rounds: a triangle test's exact numerator tests are
//! the whole decision (a crossing inside a triangle within the domain is always
//! representable, [`Scalar::EXACT_HITS`]), and the sphere finds which root lies in the
//! interval from the signs of its quadratic and slope at the interval's ends
//! ([`Scalar::roots_within`]). So `any_hit` never divides (the plane's only where it cannot
//! prove its point in range) and the sphere's takes no square root; `closest_hit` then divides
//! once (the sphere clamps its rounded root into the interval it was found in).
//!
//! The three triangle tests whose float algorithms divide before they decide (a per-ray
//! shear, a projected point, prepared edge normals) decide on the same exact edge numerators
//! in fixed point: the watertight test on triple products `D·(C × B)` of the vertices relative
//! to the origin (its sheared edge functions times `|D[kz]|`), the projection test on the
//! numerators its projected weights are proportional to, and a fixed-point
//! [`PreparedTriangle`](crate::triangle::PreparedTriangle) stores the exact normal and edges.
//! Each test's module says how; all five are leak-free (`tests/leaks.rs`).
//!
//! # Domain, checked once
//!
//! Coordinates, direction components and radii must lie within [`Scalar::DOMAIN`] (one step
//! below 2¹³ units for `Q16`, 2²⁰ for `Q24`); plane normals and offsets and interval ends may
//! be any value but `INVALID`. Each query checks its inputs once, as one OR of per-value masks
//! (about two instructions a value), and misses if one is outside; the `try_new` constructors
//! reject such values with an [`InputError`](crate::InputError) up front. With every input
//! below `M = 2^(13+16) = 2^(20+8) = 2²⁹` in units of the last place, the largest intermediates
//! (in units of their own last place) are:
//!
//! | value | degree | bound | type |
//! |-------|--------|-------|------|
//! | a difference (`v1 − v0`, `O − C`) | 1 | 2³⁰ | `i32` |
//! | a cross product component, `b = f·D`, `c = f·f − r²`, `a = D·D` | 2 | 3.25·2⁶⁰ < 2⁶² | `i64` |
//! | a determinant or edge numerator (`e2·(s × e1)`, …) | 3 | 3·2⁹¹ < 2⁹³ | `i128` |
//! | a numerator against `det·t_max` (`t_max < 2³¹`) | 4 | 2¹²⁴ | `i128` |
//! | the sphere's `b²`, `a·c` and their difference | 4 | 20·2¹¹⁸ < 2¹²³ | `i128` |
//! | the sphere's `g(t) = a t² + 2b t + c` at an interval end (`t` below 2³¹ in magnitude), and `4g` half a step beside it | 4 | 2¹²³, 2¹²⁵ | `i128` |
//! | the plane's `n·O` with any normal | 2 | 3·2⁶⁰ | `i64` |
//!
//! so nothing overflows within the domain, and nothing wraps: the integer arithmetic of the
//! kernels is unchecked, which a debug build would trap, and `tests/domain.rs` runs every kernel
//! at the corners of both domains in debug and release builds against the oracle.
//!
//! `t` is quantised to the step, so directions of about unit length give the most precise hits:
//! a long direction multiplies `t`'s rounding in the hit point (the sphere keeps its root to
//! `2F` fractional bits for its point and normal, the other kernels round `t` once).
//!
//! # Overflow in user arithmetic
//!
//! The operators on `Q16` and `Q24` themselves are checked: one that overflows (or divides by
//! zero, or takes the square root of a negative number) returns the type's `INVALID` value,
//! which, like a float's `NaN`, propagates through all arithmetic, compares false with
//! everything and is not [`is_finite`](crate::Exact::is_finite). A query on an `INVALID` input
//! misses.
//!
//! # Conversions
//!
//! `from_f32` and `from_f64` (on the scalars and on [`Vec3`]) round to nearest (ties to even)
//! and return `None` for `NaN`, infinities and values out of range; `to_f64` is exact and
//! `to_f32` rounds to nearest.

mod exact;
pub(crate) mod integer;
mod prepared;

pub use integer::Reciprocal;

pub use exact::{Cubic, Linear, Quadratic, Quartic};

use crate::interval::Interval;
use crate::scalar::{Arithmetic, Exact, Scalar};
use crate::vec3::{Axis, Vec3};
use core::cmp::Ordering;
use core::fmt;
use core::ops::{Add, Div, Mul, Neg, Sub};
use fixed::types::{I16F16, I24F8};

macro_rules! poisoned_ops {
    ($t:ident, $inner:ty) => {
        impl $t {
            /// The poisoned value: the result of every overflowing or undefined operation.
            pub const INVALID: Self = Self(<$inner>::MIN);

            /// `false` for [`Self::INVALID`].
            ///
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($t), " as Q;\n\n", "assert!(!Q::INVALID.is_valid());\nassert!(Q::default().is_valid());\n", "```")]
            #[inline]
            pub const fn is_valid(self) -> bool {
                self.0.to_bits() != <$inner>::MIN.to_bits()
            }

            #[inline]
            fn lift(value: Option<$inner>) -> Self {
                match value {
                    Some(v) if v != <$inner>::MIN => Self(v),
                    _ => Self::INVALID,
                }
            }

            #[inline]
            fn both(self, rhs: Self, op: impl FnOnce($inner, $inner) -> Option<$inner>) -> Self {
                if self.is_valid() && rhs.is_valid() {
                    Self::lift(op(self.0, rhs.0))
                } else {
                    Self::INVALID
                }
            }
        }

        impl Add for $t {
            type Output = Self;
            #[inline]
            fn add(self, rhs: Self) -> Self {
                self.both(rhs, <$inner>::checked_add)
            }
        }

        impl Sub for $t {
            type Output = Self;
            #[inline]
            fn sub(self, rhs: Self) -> Self {
                self.both(rhs, <$inner>::checked_sub)
            }
        }

        impl Neg for $t {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                // MIN is INVALID, so every valid value has a valid negation.
                if self.is_valid() { Self(-self.0) } else { self }
            }
        }

        impl PartialEq for $t {
            #[inline]
            fn eq(&self, other: &Self) -> bool {
                self.is_valid() && other.is_valid() && self.0 == other.0
            }
        }

        impl PartialOrd for $t {
            #[inline]
            fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
                (self.is_valid() && other.is_valid()).then(|| self.0.cmp(&other.0))
            }
        }

        /// `INVALID` is the one value that is not finite.
        impl Exact for $t {
            const ZERO: Self = Self(<$inner>::ZERO);
            const MIN_POSITIVE: Self = Self(<$inner>::DELTA);
            type Sign = bool;

            #[inline]
            fn is_finite(self) -> bool {
                self.is_valid()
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

        impl fmt::Debug for $t {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                if self.is_valid() {
                    fmt::Display::fmt(&self.0, f)
                } else {
                    f.write_str("invalid")
                }
            }
        }
    };
}

macro_rules! fixed_scalar {
    (
        $(#[$doc:meta])*
        $narrow:ident($n:ty),
        literal: $literal:ident,
        frac: $frac:expr,
        domain_bits: $domain_bits:expr,
    ) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Default)]
        pub struct $narrow($n);

        poisoned_ops!($narrow, $n);

        impl $narrow {
            /// The value whose two's-complement representation is `bits`.
            ///
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($narrow), " as Q;\n\n", "let three = Q::from_int(3);\nassert_eq!(Q::from_bits(three.to_bits()), three);\nassert_eq!(Q::from_bits(i32::MIN).is_valid(), false);\n", "```")]
            #[inline]
            pub const fn from_bits(bits: i32) -> Self {
                Self(<$n>::from_bits(bits))
            }

            /// The integer `n`, usable in a `const` (a `static` scene); [`Self::INVALID`] if
            /// `n` is out of range.
            ///
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($narrow), " as Q;\n\n", "const TWO: Q = Q::from_int(2);\nassert_eq!(TWO.to_f64(), 2.0);\nassert!(!Q::from_int(i32::MAX).is_valid());\n", "```")]
            #[inline]
            pub const fn from_int(n: i32) -> Self {
                match n.checked_mul(1 << <$n>::FRAC_NBITS) {
                    Some(bits) if bits != i32::MIN => Self::from_bits(bits),
                    _ => Self::INVALID,
                }
            }

            /// The two's-complement representation.
            ///
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($narrow), " as Q;\n\n", "let step = Q::from_bits(1);\nassert_eq!(step.to_bits(), 1);\nassert_eq!(Q::from_int(-1).to_bits() < 0, true);\n", "```")]
            #[inline]
            pub const fn to_bits(self) -> i32 {
                self.0.to_bits()
            }

            /// The nearest value (ties to even); `None` if `x` is not finite or out of range.
            /// A `const fn`, so decimals can be written in a `static`: see the
            #[doc = concat!("[`", stringify!($literal), "!`](crate::", stringify!($literal), ") macro.")]
            ///
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($narrow), " as Q;\n\n", "assert_eq!(Q::from_f64(0.5).unwrap().to_f64(), 0.5);\nassert_eq!(Q::from_f64(f64::NAN), None);\nassert_eq!(Q::from_f64(1e12), None);\nconst HALF: Option<Q> = Q::from_f64(0.5);\nassert_eq!(HALF, Q::from_f64(0.5));\n", "```")]
            #[inline]
            pub const fn from_f64(x: f64) -> Option<Self> {
                // Scaling by a power of two is exact (or overflows to infinity, out of range).
                let scaled = x * (1u64 << $frac) as f64;
                // Also false for NaN; the bound keeps the cast below exact.
                if !(scaled.abs() < 2147483648.0) {
                    return None;
                }
                let whole = scaled as i64; // towards zero, exact
                let rest = scaled - whole as f64; // exact: both within 2³¹ of each other
                let away = if rest < 0.0 { -1 } else { 1 };
                let rest = rest.abs();
                let bits = if rest > 0.5 || (rest == 0.5 && whole % 2 != 0) {
                    whole + away
                } else {
                    whole
                };
                if bits > i32::MAX as i64 || bits <= i32::MIN as i64 {
                    return None;
                }
                Some(Self::from_bits(bits as i32))
            }

            /// The nearest value (ties to even); `None` if `x` is not finite or out of range.
            /// A `const fn`, as [`Self::from_f64`].
            ///
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($narrow), " as Q;\n\n", "assert_eq!(Q::from_f32(-2.25).unwrap().to_f32(), -2.25);\nassert_eq!(Q::from_f32(f32::INFINITY), None);\n", "```")]
            #[inline]
            pub const fn from_f32(x: f32) -> Option<Self> {
                Self::from_f64(x as f64)
            }

            /// The exact value; `NaN` for [`Self::INVALID`].
            ///
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($narrow), " as Q;\n\n", "assert_eq!(Q::from_int(7).to_f64(), 7.0);\nassert!(Q::INVALID.to_f64().is_nan());\n", "```")]
            #[inline]
            pub fn to_f64(self) -> f64 {
                if self.is_valid() { self.0.to_num() } else { f64::NAN }
            }

            /// The nearest `f32`; `NaN` for [`Self::INVALID`].
            ///
            #[doc = concat!("```\nuse isect::fixed_point::", stringify!($narrow), " as Q;\n\n", "assert_eq!(Q::from_int(-7).to_f32(), -7.0);\nassert!(Q::INVALID.to_f32().is_nan());\n", "```")]
            #[inline]
            pub fn to_f32(self) -> f32 {
                if self.is_valid() { self.0.to_num() } else { f32::NAN }
            }
        }

        impl Vec3<$narrow> {
            /// Each component rounded to nearest (ties to even); `None` if one is not finite or
            /// out of range.
            pub fn from_f32(v: Vec3<f32>) -> Option<Self> {
                Some(Self::new($narrow::from_f32(v.x)?, $narrow::from_f32(v.y)?, $narrow::from_f32(v.z)?))
            }

            /// Each component rounded to nearest (ties to even); `None` if one is not finite or
            /// out of range.
            pub fn from_f64(v: Vec3<f64>) -> Option<Self> {
                Some(Self::new($narrow::from_f64(v.x)?, $narrow::from_f64(v.y)?, $narrow::from_f64(v.z)?))
            }

            /// Each component rounded to the nearest `f32`.
            pub fn to_f32(self) -> Vec3<f32> {
                Vec3::new(self.x.to_f32(), self.y.to_f32(), self.z.to_f32())
            }

            /// Each component exactly.
            pub fn to_f64(self) -> Vec3<f64> {
                Vec3::new(self.x.to_f64(), self.y.to_f64(), self.z.to_f64())
            }
        }

        /// Any bit pattern, [`Self::INVALID`] included.
        #[cfg(feature = "arbitrary")]
        impl<'a> arbitrary::Arbitrary<'a> for $narrow {
            fn arbitrary(u: &mut arbitrary::Unstructured<'a>) -> arbitrary::Result<Self> {
                Ok(Self::from_bits(i32::arbitrary(u)?))
            }
        }

        /// The nearest `f32`, or `invalid`.
        #[cfg(feature = "defmt")]
        impl defmt::Format for $narrow {
            fn format(&self, f: defmt::Formatter<'_>) {
                if self.is_valid() {
                    defmt::write!(f, "{=f32}", self.to_f32())
                } else {
                    defmt::write!(f, "invalid")
                }
            }
        }

        impl From<$narrow> for f64 {
            #[inline]
            fn from(x: $narrow) -> f64 {
                x.to_f64()
            }
        }

        /// The same bits: `fixed`'s value is this type's, except its `MIN`, which is
        /// [`Self::INVALID`] here.
        ///
        #[doc = concat!("```\nuse isect::fixed_point::", stringify!($narrow), " as Q;\nuse fixed::types::", stringify!($n), ";\n\n", "let q = Q::from(", stringify!($n), "::from_num(1.5));\nassert_eq!(q.to_f64(), 1.5);\nassert_eq!(", stringify!($n), "::from(q), 1.5);\nassert!(!Q::from(", stringify!($n), "::MIN).is_valid());\n", "```")]
        impl From<$n> for $narrow {
            #[inline]
            fn from(x: $n) -> Self {
                Self(x)
            }
        }

        /// The same bits; `INVALID` becomes `fixed`'s `MIN`.
        impl From<$narrow> for $n {
            #[inline]
            fn from(x: $narrow) -> Self {
                x.0
            }
        }

        /// The exact decimal value (as `fixed` writes it), or `invalid`.
        ///
        #[doc = concat!("```\nuse isect::fixed_point::", stringify!($narrow), " as Q;\n\n", "assert_eq!(Q::from_f64(-2.25).unwrap().to_string(), \"-2.25\");\nassert_eq!(Q::INVALID.to_string(), \"invalid\");\n", "```")]
        impl fmt::Display for $narrow {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                fmt::Debug::fmt(self, f)
            }
        }

        crate::vec3::scalar_times_vector!($narrow);

        impl Mul for $narrow {
            type Output = Self;
            /// Exact, then rounded to nearest (ties up); [`Self::INVALID`] if out of range.
            #[inline]
            fn mul(self, rhs: Self) -> Self {
                if !(self.is_valid() && rhs.is_valid()) {
                    return Self::INVALID;
                }
                let product = integer::mul_32(self.to_bits(), rhs.to_bits());
                let rounded = (product + (1 << ($frac - 1))) >> $frac;
                match i32::try_from(rounded) {
                    Ok(bits) => Self::from_bits(bits),
                    Err(_) => Self::INVALID,
                }
            }
        }

        impl Div for $narrow {
            type Output = Self;
            /// Rounded to nearest (ties away from zero); [`Self::INVALID`] if out of range or
            /// for a zero divisor.
            #[inline]
            fn div(self, rhs: Self) -> Self {
                if !(self.is_valid() && rhs.is_valid()) {
                    return Self::INVALID;
                }
                Self::ratio_of(i128::from(self.to_bits()), i128::from(rhs.to_bits()))
            }
        }

        impl Arithmetic for $narrow {
            const ONE: Self = Self(<$n>::ONE);
            const INFINITY: Self = Self(<$n>::MAX);

            #[inline]
            fn from_f64(x: f64) -> Self {
                Self::from_f64(x).unwrap_or(Self::INVALID)
            }

            #[inline]
            fn to_f64(self) -> f64 {
                Self::to_f64(self)
            }

            #[inline]
            fn from_int(n: i32) -> Self {
                Self::from_int(n)
            }

            #[inline]
            fn fraction_of(self, k: i32, n: u32) -> Self {
                if !self.is_valid() || n == 0 {
                    return Self::INVALID;
                }
                // floor(raw·k / n) in 64 bits: |raw·k| < 2⁶³, and |k| ≤ n keeps it in range.
                let k = k.clamp(-(n.min(i32::MAX as u32) as i32), n.min(i32::MAX as u32) as i32);
                let bits = (i64::from(self.to_bits()) * i64::from(k)).div_euclid(i64::from(n));
                Self::from_bits(bits as i32)
            }

            /// Rounded to nearest; [`Self::INVALID`] for a negative or invalid value.
            #[inline]
            fn sqrt(self) -> Self {
                if !(self.is_valid() && self.to_bits() >= 0) {
                    return Self::INVALID;
                }
                // √(b·2^(−F)) = √(b·2^F)·2^(−F); (r + ½)² = r² + r + ¼ rounds up above r² + r.
                let x = (self.to_bits() as u64) << $frac;
                let r = integer::isqrt_64(x);
                let up = x - u64::from(r) * u64::from(r) > u64::from(r);
                Self::from_bits((r + u32::from(up)) as i32)
            }

            /// Exact, then rounded once.
            #[inline]
            fn difference_of_products(a: Self, b: Self, c: Self, d: Self) -> Self {
                if !(a.is_valid() && b.is_valid() && c.is_valid() && d.is_valid()) {
                    return Self::INVALID;
                }
                let product = |x: Self, y: Self| i128::from(integer::mul_32(x.to_bits(), y.to_bits()));
                Self::round_bits(product(a, b) - product(c, d), $frac)
            }
        }

        impl $narrow {
            /// `n / d` (raw integers of one degree) rounded to this type: the one division.
            #[inline]
            fn ratio_of(n: i128, d: i128) -> Self {
                let (n, d) = if d < 0 { (-n, -d) } else { (n, d) };
                if d <= 0 {
                    return Self::INVALID;
                }
                Self::ratio_bits(integer::div_round_by(n, d, $frac, Reciprocal::new(d as u128)))
            }

            #[inline]
            fn ratio_bits(bits: Option<i32>) -> Self {
                match bits {
                    Some(bits) => Self::from_bits(bits),
                    None => Self::INVALID,
                }
            }

            /// `x · 2^(−shift)` rounded to nearest (ties up), [`Self::INVALID`] if out of range.
            #[inline]
            fn round_bits(x: i128, shift: u32) -> Self {
                match i32::try_from((x + (1 << (shift - 1))) >> shift) {
                    Ok(bits) if bits != i32::MIN => Self::from_bits(bits),
                    _ => Self::INVALID,
                }
            }
        }

        impl Scalar for $narrow {
            type E1 = Linear<$frac>;
            type E2 = Quadratic<$frac>;
            type E3 = Cubic<$frac>;
            type E4 = Quartic<$frac>;
            const DOMAIN: Self = Self(<$n>::from_bits((1 << ($domain_bits + $frac)) - 1));
            const EXACT_HITS: bool = true;

            #[inline]
            fn exact(self) -> Linear<$frac> {
                Linear(self.to_bits())
            }

            #[inline]
            fn outside_domain(self) -> u32 {
                // bits ∈ [−H, H) as one addition and a mask: H = DOMAIN + one step, a power of
                // two; INVALID (i32::MIN) is far outside.
                const H: u32 = 1 << ($domain_bits + $frac);
                (self.to_bits() as u32).wrapping_add(H) >> ($domain_bits + $frac + 1)
            }

            #[inline]
            fn outside_range(self) -> u32 {
                u32::from(!self.is_valid())
            }

            #[inline]
            fn ratio2(num: Quadratic<$frac>, den: Quadratic<$frac>) -> Self {
                Self::ratio_of(i128::from(num.0), i128::from(den.0))
            }

            type Inverse = Reciprocal;

            #[inline]
            fn inverse3(den: Cubic<$frac>) -> Reciprocal {
                Reciprocal::new(den.0.max(1) as u128)
            }

            #[inline]
            fn ratio3_by(num: Cubic<$frac>, den: Cubic<$frac>, inverse: Reciprocal) -> Self {
                Self::ratio_bits(integer::div_round_by(num.0, den.0, $frac, inverse))
            }

            #[inline]
            fn weight_by(num: Cubic<$frac>, inverse: Reciprocal) -> Self {
                Self::from_bits(integer::ratio_by(num.0, $frac, inverse))
            }

            /// With `2F` fractional bits; a quotient of `2^(31 − F)` or more in magnitude
            /// saturates to `i64::MIN` or `i64::MAX`, and a non-positive `den` gives
            /// `i64::MIN`, both of which [`round2`](Self::round2) makes [`Self::INVALID`].
            #[inline]
            fn fine_ratio2(num: Quadratic<$frac>, den: Quadratic<$frac>) -> Quadratic<$frac> {
                let (n, d) = (i128::from(num.0), i128::from(den.0));
                let (n, d) = if d < 0 { (-n, -d) } else { (n, d) };
                if d <= 0 {
                    return Quadratic(i64::MIN);
                }
                let inverse = Reciprocal::new(d as u128);
                let saturated = if n < 0 { i64::MIN } else { i64::MAX };
                Quadratic(integer::div_round_fine_by(n, d, $frac, inverse).unwrap_or(saturated))
            }

            #[inline]
            fn along(
                f: Vec3<Linear<$frac>>,
                d: Vec3<Linear<$frac>>,
                _: Quadratic<$frac>,
                num: Quadratic<$frac>,
                den: Quadratic<$frac>,
            ) -> Vec3<Cubic<$frac>> {
                let (num, den) = if den < Quadratic(0) { (-num, -den) } else { (num, den) };
                f.scale(den) + d.scale(num)
            }

            #[inline]
            fn order_roots(
                b: Quadratic<$frac>,
                c: Quadratic<$frac>,
                q: Quadratic<$frac>,
                a: Quadratic<$frac>,
                disc: Quartic<$frac>,
                within: Option<[bool; 2]>,
            ) -> [(Quadratic<$frac>, Quadratic<$frac>, Quadratic<$frac>); 2] {
                let zero = Quadratic(0);
                let ((n, d), (m, e)) = if q == zero {
                    ((q, a), (q, a))
                } else if q > zero {
                    ((c, q), (q, a))
                } else {
                    ((q, a), (c, q))
                };
                // A quotient left as `i64::MAX` is divided by `settle_root`, for the one root
                // that is accepted.
                let later = Quadratic(i64::MAX);
                if disc.0 >= 1 << 60 {
                    // √disc keeps 31 bits: the quotients of its own numerators.
                    return [(later, n, d), (later, m, e)];
                }
                // A small discriminant: q·2^k from √(disc·4^k) with 31 bits, and the wanted
                // root's quotient from it (scaled numerator and denominator, same ratio).
                let [first, second] = within.unwrap_or([true, true]);
                let (q_k, k) = integer::scaled_root(b.0, disc.0);
                let (c_k, a_k) = (i128::from(c.0) << k, i128::from(a.0) << k);
                let fine = |num: i128, den: i128| {
                    let (num, den) = if den < 0 { (-num, -den) } else { (num, den) };
                    let inverse = Reciprocal::new(den.max(1) as u128);
                    let saturated = if num < 0 { i64::MIN } else { i64::MAX - 1 };
                    Quadratic(integer::div_round_fine_by(num, den, $frac, inverse).unwrap_or(saturated))
                };
                // The entry is c/q for q > 0 and q/a otherwise (both q/a for q = 0).
                let by_c = |want: bool| if !want { later } else if q == zero { fine(q_k, a_k) } else { fine(c_k, q_k) };
                let by_a = |want: bool| if want { fine(q_k, a_k) } else { later };
                if q > zero {
                    [(by_c(first), n, d), (by_a(second), m, e)]
                } else {
                    [(by_a(first), n, d), (by_c(second), m, e)]
                }
            }

            #[inline(always)]
            fn sphere_discriminant(
                _: Vec3<Linear<$frac>>,
                _: Vec3<Linear<$frac>>,
                _: Quadratic<$frac>,
                a: Quadratic<$frac>,
                b: Quadratic<$frac>,
                c: Quadratic<$frac>,
            ) -> Option<Quartic<$frac>> {
                // r > 0 is checked: a·r² > 0 ⟺ a > 0. Exact, |b²|, |ac| < 2¹²⁴.
                let disc = b * b - a * c;
                (a > Quadratic(0) && disc >= Quartic(0)).then_some(disc)
            }

            #[inline]
            fn cone_covers(x: Vec3<Cubic<$frac>>, z: Cubic<$frac>) -> bool {
                integer::squares_cover([x.x.0, x.y.0, x.z.0], z.0)
            }

            #[inline]
            fn cone_root(
                x: Vec3<Cubic<$frac>>,
                z: Cubic<$frac>,
                height: Linear<$frac>,
                [a, b, c]: [Quartic<$frac>; 3],
                exit: bool,
            ) -> Option<(Self, [Quartic<$frac>; 2])> {
                let (t, num, den) = integer::cone_root([x.x.0, x.y.0, x.z.0], z.0, height.0, [a.0, b.0, c.0], exit, $frac)?;
                Some((Self::from_bits(t), [Quartic(num), Quartic(den)]))
            }

            #[inline]
            fn cone_normal(
                f: Vec3<Linear<$frac>>,
                d: Vec3<Linear<$frac>>,
                axis: Axis,
                (h, r): (Linear<$frac>, Linear<$frac>),
                [num, den]: [Quartic<$frac>; 2],
            ) -> Option<Vec3<Self>> {
                let [x, y, z] = integer::cone_normal([f.x.0, f.y.0, f.z.0], [d.x.0, d.y.0, d.z.0], axis as usize, (h.0, r.0), (num.0, den.0), $frac)?;
                Some(Vec3::new(Self::from_bits(x), Self::from_bits(y), Self::from_bits(z)))
            }

            #[inline]
            fn roots_within(
                a: Quadratic<$frac>,
                b: Quadratic<$frac>,
                c: Quadratic<$frac>,
                interval: Interval<Self>,
                exit_only: bool,
            ) -> Option<[bool; 2]> {
                // On the reported t, the exact root rounded to the nearest step (ties up,
                // `settle_root`): T ≥ m ⟺ t ≥ m − ½ and T ≤ n ⟺ t < n + ½, each the side of
                // a half step that `root_after` tells from g and its slope there, which
                // `half_step` has from m and n (g formed only where a slope leaves it open).
                let (min, max) = (interval.min.to_bits(), interval.max.to_bits());
                let slope = |m: i32| integer::slope_at(a.0, b.0, m, $frac);
                let value = |s: i128, m: i32| integer::quadratic_at(s, b.0, c.0, m, $frac);
                // The tests at m and n themselves (t ≥ m, t ≤ n) are sure ones; the half
                // steps only where they fail.
                let (g_min, slope_min) = if min == 0 {
                    (i128::from(c.0), i128::from(b.0))
                } else {
                    let s = slope(min);
                    (value(s, min), s)
                };
                let (mut entry_from_min, mut exit_from_min) =
                    (g_min >= 0 && slope_min <= 0, g_min <= 0 || slope_min <= 0);
                if !(entry_from_min && exit_from_min) {
                    // At min − ½: s ≤ 0, g ≥ 0, g ≤ 0.
                    if min == 0 {
                        let (falling, above, below) = integer::signs_below_zero(a.0, b.0, c.0, $frac);
                        entry_from_min |= falling && above;
                        exit_from_min |= falling || below;
                    } else {
                        let after = |exit| integer::root_after_half(a.0, b.0, c.0, min, -1, exit, $frac);
                        entry_from_min = entry_from_min || after(false);
                        exit_from_min = exit_from_min || after(true);
                    }
                }
                let slope_max = slope(max);
                let before_max = |exit: bool| {
                    let g = value(slope_max, max);
                    let sure = if exit { slope_max >= 0 && g >= 0 } else { g <= 0 };
                    sure || !integer::root_after_half(a.0, b.0, c.0, max, 1, exit, $frac)
                };
                if !exit_only && entry_from_min && (slope_max >= 0 || before_max(false)) {
                    return Some([true, false]);
                }
                Some([false, exit_from_min && before_max(true)])
            }

            #[inline]
            fn roots_behind(a: Quadratic<$frac>, b: Quadratic<$frac>, c: Quadratic<$frac>) -> bool {
                // Both roots before −½ step, which would round to 0: g positive there and
                // rising.
                let (falling, _, below) = integer::signs_below_zero(a.0, b.0, c.0, $frac);
                !falling && !below
            }

            #[inline]
            fn settle_root(
                (t, num, den): (Quadratic<$frac>, Quadratic<$frac>, Quadratic<$frac>),
                interval: Interval<Self>,
                [a, b, c]: [Quadratic<$frac>; 3],
                exit: bool,
            ) -> (Self, Quadratic<$frac>) {
                let estimate = if t == Quadratic(i64::MAX) { Self::fine_ratio2(num, den) } else { t };
                // The exact root is within half a step of the interval (`roots_within`):
                // clamping only moves towards it. max/min rather than `clamp`, which would
                // panic on an empty interval.
                let (min, max) = (interval.min.to_bits(), interval.max.to_bits());
                let fine = estimate.0.max(i64::from(min) << $frac).min(i64::from(max) << $frac);
                // The reported t is the exact root rounded to the nearest step, ties up, which
                // `roots_within` decided the interval on. The estimate errs by at most
                // |t|·2⁻²⁹ + 4 of its units (√Δ keeps 30 bits, so q/a and c/q keep them too,
                // and the quotient is within two units): where it is farther than that from
                // a tie, it rounds as the root does.
                let estimate = estimate.0;
                let half = 1i64 << ($frac - 1);
                let position = estimate.wrapping_add(half) & ((1 << $frac) - 1);
                let error = (estimate.unsigned_abs() >> 29) as i64 + 4;
                if position > error && position < (1 << $frac) - error {
                    let t = Self::round2(Quadratic(estimate)).to_bits();
                    if t >= min && t <= max {
                        return (Self::from_bits(t), Quadratic(fine));
                    }
                }
                // Otherwise the rounded estimate, moved a step at a time while the root is not
                // within half a step of it (it is within two steps; it stays in the interval).
                let mut t = Self::round2(Quadratic(fine)).to_bits();
                for _ in 0..4 {
                    let after = |half| integer::root_after_half(a.0, b.0, c.0, t, half, exit, $frac);
                    if t > min && !after(-1) {
                        t -= 1;
                    } else if t < max && after(1) {
                        t += 1;
                    } else {
                        break;
                    }
                }
                (Self::from_bits(t), Quadratic(fine))
            }

            #[inline(always)]
            fn dot21(a: Vec3<Quadratic<$frac>>, b: Vec3<Linear<$frac>>) -> Cubic<$frac> {
                Cubic(integer::dot_64_32([a.x.0, a.y.0, a.z.0], [b.x.0, b.y.0, b.z.0]))
            }

            #[inline]
            fn lands_in_range2(
                num: Quadratic<$frac>,
                den: Quadratic<$frac>,
                d: Vec3<Linear<$frac>>,
            ) -> bool {
                // |t·d| below the domain, in units of the last place: with |O| below it too,
                // the point stays within twice the domain, half the type's range, whatever
                // the rounding of `t`.
                integer::ratio_times_below(num.0, den.0, [d.x.0, d.y.0, d.z.0], $domain_bits + $frac)
            }

            #[inline]
            fn ratio_within2(
                num: Quadratic<$frac>,
                den: Quadratic<$frac>,
                interval: Interval<Self>,
            ) -> bool {
                let (min, max) = (interval.min.to_bits(), interval.max.to_bits());
                // Behind an interval that starts at or after zero, by a unit or more (not
                // within the half step that rounds to 0): the common miss, inline, in 64 bits.
                if num.0 < 0 && min >= 0 && (min > 0 || num.0 <= -den.0) {
                    return false;
                }
                integer::ratio_within_64(num.0, den.0, min, max, $frac)
            }

            #[inline]
            fn ratio_within3(num: Cubic<$frac>, den: Cubic<$frac>, interval: Interval<Self>) -> bool {
                let (min, max) = (interval.min.to_bits(), interval.max.to_bits());
                integer::ratio_within(num.0, den.0, min, max, $frac)
            }

            #[inline]
            fn round2(x: Quadratic<$frac>) -> Self {
                // In 64 bits (saturating: `i64::MAX` stands for a quotient that overflowed).
                match i32::try_from(x.0.saturating_add(1 << ($frac - 1)) >> $frac) {
                    Ok(bits) if bits != i32::MIN => Self::from_bits(bits),
                    _ => Self::INVALID,
                }
            }

            #[inline]
            fn round3(x: Cubic<$frac>) -> Self {
                Self::round_bits(x.0, 2 * $frac)
            }

            #[inline]
            fn sqrt4(x: Quartic<$frac>) -> Quadratic<$frac> {
                // √(x·2^(−4F)) = √x·2^(−2F): the integer root is the quadratic's bits.
                let (root, shift) = integer::isqrt_128(x.0.max(0) as u128);
                Quadratic(i64::from(root) << shift)
            }

            #[inline]
            fn unit2(v: Vec3<Quadratic<$frac>>) -> Option<Vec3<Self>> {
                let [x, y, z] = integer::unit_64([v.x.0, v.y.0, v.z.0], $frac)?;
                Some(Vec3::new(Self::from_bits(x), Self::from_bits(y), Self::from_bits(z)))
            }

            #[inline]
            fn within3(v: Vec3<Cubic<$frac>>, r: Cubic<$frac>) -> bool {
                integer::within([v.x.0, v.y.0, v.z.0], r.0)
            }

            #[inline]
            fn unit3(v: Vec3<Cubic<$frac>>) -> Option<Vec3<Self>> {
                let [x, y, z] = integer::unit([v.x.0, v.y.0, v.z.0], $frac)?;
                Some(Vec3::new(Self::from_bits(x), Self::from_bits(y), Self::from_bits(z)))
            }

            #[inline]
            fn discriminant_lost(_: Quadratic<$frac>, _: Quadratic<$frac>) -> bool {
                false
            }

            #[inline]
            fn dot_resolved(_: Vec3<Linear<$frac>>, _: Vec3<Linear<$frac>>, _: Quadratic<$frac>) -> bool {
                true
            }

            #[inline]
            fn quotient_resolved(_: Self, _: bool) -> bool {
                true
            }

            #[inline]
            fn dot21_resolved(_: Vec3<Quadratic<$frac>>, _: Vec3<Linear<$frac>>, _: Cubic<$frac>) -> bool {
                true
            }

            #[inline]
            fn sphere_resolved(
                _: Vec3<Linear<$frac>>,
                _: Vec3<Linear<$frac>>,
                _: [Quadratic<$frac>; 4],
            ) -> bool {
                true
            }

            #[inline]
            fn value_resolved(_: Cubic<$frac>) -> bool {
                true
            }

            #[inline]
            fn scale_pow2(self, _: i32) -> Self {
                self
            }

            #[inline]
            fn unit_exponent(_: &[Self]) -> i32 {
                0
            }

            #[inline]
            fn dot_rounded(a: Vec3<Self>, b: Vec3<Self>) -> Self {
                if !(a.is_finite() && b.is_finite()) {
                    return Self::INVALID;
                }
                let product = |x: Self, y: Self| i128::from(integer::mul_32(x.to_bits(), y.to_bits()));
                Self::round_bits(product(a.x, b.x) + product(a.y, b.y) + product(a.z, b.z), $frac)
            }

            #[inline]
            fn spawn_offset(_: Self, direction: Self) -> Self {
                let whole = (direction.to_bits().max(0) >> $frac) + 1;
                Self::from_bits(2 * (whole.min(1 << 20) + 2))
            }

            #[inline]
            fn cross_resolved(
                a: Vec3<Linear<$frac>>,
                b: Vec3<Linear<$frac>>,
            ) -> Vec3<Quadratic<$frac>> {
                a.cross(b)
            }

            type Shear = ();

            #[inline]
            fn shear(direction: Vec3<Self>) -> Option<()> {
                (direction.is_finite() && direction != Vec3::ZERO).then_some(())
            }

            #[inline]
            fn sheared(_: &(), vertex: Vec3<Linear<$frac>>) -> Vec3<Linear<$frac>> {
                vertex
            }

            #[inline]
            fn sheared_direction(_: &(), d: Vec3<Linear<$frac>>) -> Vec3<Linear<$frac>> {
                d
            }

            #[inline]
            fn edge_functions(
                _: &(),
                d: Vec3<Linear<$frac>>,
                vertices: [Vec3<Linear<$frac>>; 3],
            ) -> [Cubic<$frac>; 3] {
                crate::triangle::watertight::triple_products::<Self>(d, vertices)
            }

            #[inline]
            fn sheared_depth(
                _: &(),
                vertices: [Vec3<Linear<$frac>>; 3],
                _: [Cubic<$frac>; 3],
            ) -> Cubic<$frac> {
                crate::triangle::watertight::triple_depth::<Self>(vertices)
            }

            #[inline]
            fn projected_weights(
                s: Vec3<Linear<$frac>>,
                d: Vec3<Linear<$frac>>,
                [e1, e2]: [Vec3<Linear<$frac>>; 2],
                _: Vec3<Quadratic<$frac>>,
                [_, det]: [Cubic<$frac>; 2],
                sign: bool,
            ) -> Option<([Cubic<$frac>; 2], Cubic<$frac>)> {
                Some((Self::cramer_weights([e1, e2], s, d, det, sign)?, det))
            }

            #[inline]
            fn projected_hit(t: Cubic<$frac>, det: Cubic<$frac>, _: Cubic<$frac>) -> (Self, Reciprocal) {
                let inverse = Self::inverse3(det);
                (Self::ratio3_by(t, det, inverse), inverse)
            }

            #[inline(always)]
            fn cramer_numerators(
                [e1, e2]: [Vec3<Linear<$frac>>; 2],
                s: Vec3<Linear<$frac>>,
                d: Vec3<Linear<$frac>>,
                sign: bool,
            ) -> [Cubic<$frac>; 2] {
                let w = s.cross(d);
                [Self::dot21(w, e2).flip(sign), Self::dot21(w, -e1).flip(sign)]
            }

            #[inline(always)]
            fn cramer_weights(
                [e1, e2]: [Vec3<Linear<$frac>>; 2],
                s: Vec3<Linear<$frac>>,
                d: Vec3<Linear<$frac>>,
                det: Cubic<$frac>,
                sign: bool,
            ) -> Option<[Cubic<$frac>; 2]> {
                // (D × e2)·s = e2·(s × D) and (s × e1)·D = −e1·(s × D).
                Self::prepared_weights([e2, -e1], s, d, (det, Cubic(0), sign), false)
            }

            fn prepare_triangle(
                v0: Vec3<Self>,
                v1: Vec3<Self>,
                v2: Vec3<Self>,
            ) -> crate::triangle::PreparedTriangle<Self> {
                crate::triangle::PreparedTriangle::<$narrow>::const_new(v0, v1, v2)
            }

            #[inline(always)]
            fn prepared_weights(
                [alpha, beta]: [Vec3<Linear<$frac>>; 2],
                s: Vec3<Linear<$frac>>,
                d: Vec3<Linear<$frac>>,
                (det, _, sign): (Cubic<$frac>, Cubic<$frac>, bool),
                _: bool,
            ) -> Option<[Cubic<$frac>; 2]> {
                // (d × edge)·s = edge·(s × d): one cross product for both.
                let w = s.cross(d);
                let alpha = Self::dot21(w, alpha).flip(sign);
                if !(alpha >= Cubic(0) && alpha <= det) {
                    return None;
                }
                Some([alpha, Self::dot21(w, beta).flip(sign)])
            }
        }
    };
}

fixed_scalar! {
    /// Q16.16 fixed point: 16 integer and 16 fractional bits in an `i32`.
    ///
    /// Domain ([`Scalar::DOMAIN`]): coordinates, direction components and radii of magnitude up
    /// to 8192.
    ///
    /// ```
    /// use isect::fixed_point::Q16;
    /// use isect::{Interval, Ray, Shape, Sphere, Vec3};
    ///
    /// let q = |x: f64| Q16::from_f64(x).unwrap();
    /// let ball = Sphere::new(Vec3::new(q(0.0), q(0.0), q(-5.0)), q(1.0));
    /// let ray = Ray::new(Vec3::splat(q(0.0)), Vec3::new(q(0.0), q(0.0), q(-0.5)));
    /// let hit = ball.closest_hit(&ray, Interval::FORWARD).unwrap();
    /// assert_eq!(hit.t.to_f64(), 8.0);
    ///
    /// // Overflow poisons instead of wrapping, and a poisoned query misses.
    /// let big = q(30000.0);
    /// assert!(!(big + big).is_valid());
    /// ```
    Q16(I16F16),
    literal: q16,
    frac: 16,
    domain_bits: 13,
}

fixed_scalar! {
    /// Q24.8 fixed point: 24 integer and 8 fractional bits in an `i32`.
    ///
    /// Domain ([`Scalar::DOMAIN`]): coordinates, direction components and radii of magnitude up
    /// to 2²⁰ = 1,048,576.
    ///
    /// ```
    /// use isect::fixed_point::Q24;
    /// use isect::{Interval, Plane, Ray, Shape, Vec3};
    ///
    /// // A floor 100 km below a ray that falls at 1 unit per unit of t.
    /// let q = Q24::from_int;
    /// let floor = Plane::new(Vec3::new(q(0), q(1), q(0)), q(100_000));
    /// let ray = Ray::new(Vec3::new(q(0), q(0), q(0)), Vec3::new(q(0), q(-1), q(0)));
    /// assert_eq!(floor.closest_hit(&ray, Interval::FORWARD).unwrap().t.to_f64(), 100_000.0);
    /// ```
    Q24(I24F8),
    literal: q24,
    frac: 8,
    domain_bits: 20,
}

/// A [`Q16`] constant written as a decimal, rounded to nearest (ties to even) at compile time:
/// usable in a `static`, and a value out of range is a compile error, never a run-time panic.
///
/// ```
/// use isect::{Sphere, Vec3, q16};
/// use isect::fixed_point::Q16;
///
/// static BALL: Sphere<Q16> = Sphere::new(Vec3::new(q16!(0.5), q16!(-1.25), q16!(-3.0)), q16!(0.75));
/// assert_eq!(BALL.radius.to_f64(), 0.75);
/// assert_eq!(q16!(0.1).to_bits(), 6554); // 0.1 · 2¹⁶ = 6553.6
/// ```
#[macro_export]
macro_rules! q16 {
    ($x:expr) => {
        const {
            match $crate::fixed_point::Q16::from_f64($x) {
                Some(q) => q,
                None => panic!("outside Q16.16's range"),
            }
        }
    };
}

/// A [`Q24`] constant written as a decimal, as [`q16!`](crate::q16).
///
/// ```
/// use isect::q24;
///
/// assert_eq!(q24!(-2.5).to_f64(), -2.5);
/// assert_eq!(q24!(0.001).to_bits(), 0); // below half a step of 1/256
/// ```
#[macro_export]
macro_rules! q24 {
    ($x:expr) => {
        const {
            match $crate::fixed_point::Q24::from_f64($x) {
                Some(q) => q,
                None => panic!("outside Q24.8's range"),
            }
        }
    };
}

/// Tests that need no float arithmetic, so that a build without `libm` runs them too.
#[cfg(test)]
mod conversion_tests {
    use super::*;

    /// The `const` conversion against `fixed`'s own rounding: ties, halves of a step, the
    /// range's ends and bit patterns of every exponent.
    #[test]
    fn the_const_conversion_rounds_as_fixed_does() {
        let mut values = std::vec![
            0.0,
            -0.0,
            0.5,
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
            1e-300
        ];
        for bits in [
            -2i64,
            -1,
            0,
            1,
            2,
            i32::MAX as i64,
            i32::MIN as i64,
            i32::MIN as i64 + 1,
        ] {
            for quarter in -3..=3 {
                values.push((bits as f64 + quarter as f64 / 4.0) / 65536.0);
                values.push((bits as f64 + quarter as f64 / 4.0) / 256.0);
            }
        }
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..200_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            values.push(f64::from_bits(state));
            values.push((state as i64 >> 20) as f64 / 131072.0);
        }
        for x in values {
            let fixed16 = I16F16::checked_from_num(x).filter(|v| *v != I16F16::MIN);
            assert_eq!(Q16::from_f64(x).map(|q| q.0), fixed16, "{x:e}");
            let fixed24 = I24F8::checked_from_num(x).filter(|v| *v != I24F8::MIN);
            assert_eq!(Q24::from_f64(x).map(|q| q.0), fixed24, "{x:e}");
        }
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;

    fn q(x: f64) -> Q16 {
        Q16::from_f64(x).unwrap()
    }

    #[test]
    fn overflow_poisons_every_operation() {
        let big = q(30000.0);
        let bad = big + big;
        assert!(!bad.is_valid() && !bad.is_finite());
        assert!(!(bad - q(1.0)).is_valid());
        assert!(!(bad * q(0.0)).is_valid());
        assert!(!(q(1.0) / q(0.0)).is_valid());
        assert!(!(-bad).is_valid());
        assert!(!(big * big).is_valid());
        assert!(!q(-1.0).sqrt().is_valid());
        assert_eq!(bad.partial_cmp(&q(0.0)), None);
        assert!(bad != bad);
        assert!(!(bad < q(1.0)) && !(bad >= q(1.0)));
    }

    #[test]
    fn operations_round_to_nearest_and_check_the_range() {
        let third = Q16::ONE / Q16::from_f64(3.0).unwrap();
        assert_eq!(third, Q16::from_bits(21845)); // 0.333328 (65536/3 = 21845.33)
        let two = Q16::from_int(2);
        assert_eq!(two / Q16::from_f64(3.0).unwrap(), Q16::from_bits(43691)); // rounds up
        assert!(!(Q16::from_f64(20000.0).unwrap() * two).is_valid());
        assert_eq!(Q16::from_f64(1e9), None);
        assert_eq!(Q16::from_f64(f64::NAN), None);
        assert_eq!(Q16::from_f64(-32768.0), None); // the INVALID bit pattern is not a value
        assert_eq!(q(1.5).to_f64(), 1.5);
        assert_eq!(Q24::from_f64(0.004).unwrap().to_f64(), 1.0 / 256.0);
        assert_eq!(Q16::from_int(-3).to_f64(), -3.0);
        assert!(!Q16::from_int(32768).is_valid() && !Q16::from_int(-32768).is_valid());
        assert_eq!(Q24::from_int(1 << 22).to_f64(), 4194304.0);
    }

    #[test]
    fn vector_conversions_round_once() {
        let v = Vec3::new(0.1f32, -2.5, 1e-6);
        let q = Vec3::<Q16>::from_f32(v).unwrap();
        assert_eq!(q.to_f64(), Vec3::new(6554.0 / 65536.0, -2.5, 0.0));
        assert_eq!(Vec3::<Q16>::from_f64(Vec3::new(0.0, 1e6, 0.0)), None);
        assert_eq!(
            Vec3::<Q24>::from_f64(Vec3::new(1.5, 0.0, 0.0))
                .unwrap()
                .to_f32()
                .x,
            1.5
        );
    }

    #[test]
    fn sqrt_and_difference_of_products() {
        assert_eq!(q(2.25).sqrt(), q(1.5));
        assert_eq!(
            Q16::difference_of_products(q(3.0), q(5.0), q(5.0), q(3.0)),
            q(0.0)
        );
        assert_eq!(q(2.0).sqrt(), Q16::from_bits(92682)); // √2·65536 = 92681.9
        assert_eq!(Q16::from_bits(1).sqrt(), Q16::from_bits(256));
        assert_eq!(Q16::from_bits(0x7fff_ffff).sqrt(), Q16::from_bits(11863283)); // 181.02
        assert_eq!(Q24::from_int(1 << 20).sqrt(), Q24::from_int(1 << 10));
        // One rounding: 1.5·1.5 − 0.5·0.5 = 2 exactly, and (1 + ε)² − 1 = 2ε + ε² → 2ε.
        assert_eq!(
            Q16::difference_of_products(q(1.5), q(1.5), q(0.5), q(0.5)),
            q(2.0)
        );
        let eps = Q16::MIN_POSITIVE;
        let one = q(1.0);
        assert_eq!(
            Q16::difference_of_products(one + eps, one + eps, one, one),
            eps + eps
        );
        assert!(!Q16::difference_of_products(q(30000.0), q(2.0), one, one).is_valid());
    }
}
