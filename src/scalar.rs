//! The numeric types the kernels run on.
//!
//! Every kernel is written once, generic over [`Scalar`], and runs in `f32`, `f64` and (feature
//! `fixed`) the fixed-point types of [`fixed_point`](crate::fixed_point).
//!
//! # Design: products typed by their degree
//!
//! A kernel takes its inputs in the scalar type `S` (vertices, centres, rays), converts them
//! once to [`Scalar::E1`] and forms the few differences it needs there (`v1 − v0`,
//! `origin − center`). Every product then has the type of its degree: a product of two values
//! is an [`Scalar::E2`] (a cross product, `b = f·D`), of three an [`Scalar::E3`] (a triangle's
//! determinant and numerators), of four an [`Scalar::E4`] (the sphere's discriminant, a
//! numerator compared with `det·t_max`). Sums and comparisons stay within one degree, and
//! `From` lifts a value to the next degree, so a comparison of `t·det` with a numerator is
//! written as it reads. The kernel comes back to `S` only for the values it reports, through a
//! quotient ([`Scalar::ratio2`], [`Scalar::ratio3_by`]) or a unit vector ([`Scalar::unit2`]).
//!
//! For `f32` and `f64` every degree is the type itself and every conversion the identity, so
//! the generated code is exactly the plain float code. For the fixed-point types each degree
//! is the narrowest integer that holds its products exactly over the domain (Q16.16: `i32`,
//! `i64`, `i128`, `i128`), so hit/miss decisions are exact and cost 32- and 64-bit integer
//! multiplications, not 128-bit ones.
//!
//! Three triangle tests divide before they decide in their float form (a shear, a projected
//! point, prepared edge normals), which no bounded integer degree holds exactly. Their first
//! steps are primitives here ([`Scalar::edge_functions`], [`Scalar::projected_weights`],
//! [`Scalar::prepared_weights`]): the published float step for floats, its exact equivalent of
//! bounded degree for fixed point.

use crate::interval::Interval;
use crate::vec3::{Axis, Vec3};
use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// Additive-group and order operations: what every degree of a [`Scalar`]'s products offers.
///
/// ```
/// use isect::Exact;
///
/// fn clamp_below<T: Exact>(x: T, limit: T) -> T {
///     if x > limit { limit } else { x }
/// }
/// assert_eq!(clamp_below(3.0f32, 2.0), 2.0);
/// assert!(Exact::is_finite(1e30f32));
/// ```
pub trait Exact:
    Copy + PartialOrd + Debug + Add<Output = Self> + Sub<Output = Self> + Neg<Output = Self>
{
    /// Additive identity.
    const ZERO: Self;
    /// The smallest positive value at full precision: the smallest normal value for floats, one
    /// unit in the last place for fixed point. A product below it has lost its precision, so the
    /// kernels treat such a determinant or squared length as zero.
    const MIN_POSITIVE: Self;

    /// `false` for `NaN` and the infinities; always `true` for types without them.
    ///
    /// ```
    /// use isect::Exact;
    ///
    /// assert!(Exact::is_finite(1e30f32));
    /// assert!(!Exact::is_finite(f64::NAN));
    /// ```
    fn is_finite(self) -> bool;

    /// `true` if all three are finite. Floats test `(a − a) + (b − b) + (c − c) = 0`, which is
    /// `NaN` as soon as one is not finite: one branch instead of three.
    ///
    /// ```
    /// use isect::Exact;
    ///
    /// assert!(f32::all_finite(1.0, -2.0, f32::MAX));
    /// assert!(!f32::all_finite(1.0, f32::INFINITY, 0.0));
    /// ```
    #[inline]
    fn all_finite(a: Self, b: Self, c: Self) -> bool {
        a.is_finite() && b.is_finite() && c.is_finite()
    }

    /// Whether `self` is at least [`Exact::MIN_POSITIVE`] and finite: for floats a positive
    /// normal number, tested by one unsigned compare of the bits.
    ///
    /// ```
    /// use isect::Exact;
    ///
    /// assert!(1e-30f32.is_positive_normal() && f32::MAX.is_positive_normal());
    /// assert!(!1e-40f32.is_positive_normal() && !(-1.0f32).is_positive_normal());
    /// assert!(!f32::INFINITY.is_positive_normal() && !f32::NAN.is_positive_normal());
    /// ```
    #[inline]
    fn is_positive_normal(self) -> bool {
        self >= Self::MIN_POSITIVE && self.is_finite()
    }

    /// Whether `|a|`, `|b|` and `|c|` lie in the fast paths' range `[2^−M, 2^M)` (`M` = 60 for
    /// `f32`, 480 for `f64`): where a product or quotient of two such values, or of a few of
    /// their products, is normal and finite, and a sum of such products has lost nothing to
    /// underflow that its own rounding does not cover. The float kernels decide a query whose
    /// few key values are moderate on a short path, and send the rest to their careful path.
    /// `NaN`, zero and the infinities are not moderate; in fixed point nothing is (its exact
    /// path is its only one).
    ///
    /// ```
    /// use isect::Exact;
    ///
    /// assert!(f32::moderate(-3.0, 1e-17, 1e17));
    /// assert!(!f32::moderate(1.0, 0.0, 1.0) && !f32::moderate(1.0, 1.0, 1e19));
    /// assert!(!f64::moderate(1.0, f64::NAN, 1.0) && f64::moderate(1e70, 1e-70, 1.0));
    /// // Two values: name one twice.
    /// assert!(f32::moderate(2.0, 0.5, 0.5));
    /// ```
    #[inline]
    fn moderate(a: Self, b: Self, c: Self) -> bool {
        let _ = (a, b, c);
        false
    }

    /// A sign to fold into several values: `±1` for floats, which multiply by it (one
    /// instruction each, sharing one select), a flag for the integers, which negate.
    type Sign: Copy;

    /// The sign that [`Exact::flip`] applies: negative if `negative`.
    ///
    /// ```
    /// use isect::Exact;
    ///
    /// assert_eq!(f32::sign(true), -1.0);
    /// ```
    fn sign(negative: bool) -> Self::Sign;

    /// `self` times `sign`.
    ///
    /// ```
    /// use isect::Exact;
    ///
    /// let minus = f32::sign(true);
    /// assert_eq!((2.5f32.flip(minus), 2.5f32.flip(f32::sign(false))), (-2.5, 2.5));
    /// ```
    #[must_use]
    fn flip(self, sign: Self::Sign) -> Self;

    /// `-self` if `negate`, else `self`.
    ///
    /// ```
    /// use isect::Exact;
    ///
    /// assert_eq!(2.5f32.negate_if(true), -2.5);
    /// assert_eq!(2.5f32.negate_if(false), 2.5);
    /// ```
    #[inline]
    #[must_use]
    fn negate_if(self, negate: bool) -> Self {
        if negate { -self } else { self }
    }
}

/// Ring-and-order operations of a value type: a [`Scalar`].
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
pub trait Arithmetic: Exact + Mul<Output = Self> + Div<Output = Self> {
    /// Multiplicative identity.
    const ONE: Self;
    /// The largest value: `+∞` for floats, the largest representable value otherwise.
    const INFINITY: Self;

    /// Square root; `NaN` (or an unspecified value for types without `NaN`) for negative input.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert_eq!(Arithmetic::sqrt(6.25f64), 2.5);
    /// assert!(Arithmetic::sqrt(-1.0f32).is_nan());
    /// ```
    #[must_use]
    fn sqrt(self) -> Self;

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

    /// The value nearest `x` (ties to even). Fixed point gives its invalid value for `NaN`,
    /// infinities and values out of range (where the inherent `Q16::from_f64` returns `None`).
    ///
    /// ```
    /// # #[cfg(feature = "fixed")] {
    /// use isect::Arithmetic;
    /// use isect::fixed_point::Q16;
    ///
    /// assert_eq!(<f32 as Arithmetic>::from_f64(0.1), 0.1f32);
    /// assert_eq!(<Q16 as Arithmetic>::from_f64(0.5), Q16::from_bits(1 << 15));
    /// assert!(!<Q16 as Arithmetic>::from_f64(1e9).is_valid());
    /// # }
    /// ```
    fn from_f64(x: f64) -> Self;

    /// The value as an `f64`: exact for `f32`, `f64` and fixed point; `NaN` for fixed point's
    /// invalid value.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert_eq!(Arithmetic::to_f64(0.25f32), 0.25);
    /// ```
    fn to_f64(self) -> f64;

    /// The integer `n`, for counts and small constants: exact for floats up to their
    /// integer precision (2²⁴ for `f32`); fixed point's invalid value out of its range.
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert_eq!(<f64 as Arithmetic>::from_int(-3), -3.0);
    /// ```
    fn from_int(n: i32) -> Self;

    /// `self · k / n` for `|k| ≤ n`, the same value whenever asked and non-decreasing in `k`:
    /// a point of a grid of `n` steps over `[−self, self]`, for any `n` (fixed point computes
    /// it in integers, where `from_int(k)` would leave its range).
    ///
    /// ```
    /// use isect::Arithmetic;
    ///
    /// assert_eq!(<f64 as Arithmetic>::fraction_of(10.0, 3, 4), 7.5);
    /// ```
    #[must_use]
    fn fraction_of(self, k: i32, n: u32) -> Self;

    /// `[a/d, b/d, c/d]`. Floats multiply by the reciprocal (one division); fixed point divides
    /// each, since a reciprocal of a large denominator would keep few significant bits.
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
    #[must_use]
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
    #[must_use]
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
    #[must_use]
    fn max(self, other: Self) -> Self {
        if other > self || self != self {
            other
        } else {
            self
        }
    }
}

/// A numeric type the kernels accept: the type of points, directions and results.
///
/// See the [module documentation](self) for its degree types.
///
/// ```
/// use isect::{Arithmetic, Scalar};
///
/// // For floats every degree is the type itself.
/// let x: f32 = 1.5f32.exact();
/// assert_eq!(f32::ratio2(x * x, 1.0), 2.25);
/// assert_eq!(<f32 as Arithmetic>::sqrt(2.25), 1.5);
/// ```
///
/// Scalars are plain values, `Send` and `Sync`, so that shapes and scenes over any of them can
/// be `static`s and be shared.
pub trait Scalar: Arithmetic + Send + Sync {
    /// Values of degree one: inputs and their differences.
    type E1: Exact + Mul<Self::E1, Output = Self::E2>;
    /// Products of two values.
    type E2: Exact
        + From<Self::E1>
        + Mul<Self::E1, Output = Self::E3>
        + Mul<Self::E2, Output = Self::E4>;
    /// Products of three values.
    type E3: Exact + From<Self::E2> + Mul<Self::E1, Output = Self::E4>;
    /// Products of four values.
    type E4: Exact + From<Self::E3>;

    /// The largest magnitude of a coordinate, direction component or radius for which no
    /// kernel's intermediate can overflow: the largest finite value for floats, whose
    /// overflow becomes an infinity that the kernels reject; a derived bound for fixed point.
    /// The shapes' and rays' `try_new` constructors check it, and the fixed-point kernels
    /// check it once per query.
    const DOMAIN: Self;

    /// Whether a triangle test's exact numerator tests decide a hit on their own: fixed point,
    /// whose numerators are exact and whose hit point, inside a triangle within the domain, is
    /// always representable, so that `any_hit` needs no division. Floats decide on the rounded
    /// quotient and point (`false`).
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert!(!f32::EXACT_HITS);
    /// ```
    const EXACT_HITS: bool;

    /// The value as a degree-one [`Scalar::E1`], exactly.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(0.1f32.exact(), 0.1f32);
    /// ```
    fn exact(self) -> Self::E1;

    /// Zero if the exact kernels may take `self` as a coordinate, direction component or
    /// radius: within [`Scalar::DOMAIN`] (fixed point: within `[−DOMAIN − step, DOMAIN]`, a
    /// power-of-two range). Always zero for floats, whose kernels reject overflow by its
    /// infinities instead, so the check costs them nothing. A kernel ORs it over its inputs
    /// and branches once.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f32::MAX.outside_domain(), 0);
    /// ```
    fn outside_domain(self) -> u32;

    /// Zero if the exact kernels may take `self` as an end of an interval: any value but a
    /// fixed-point `INVALID`. Always zero for floats, whose `NaN` fails every comparison.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f32::INFINITY.outside_range(), 0);
    /// ```
    fn outside_range(self) -> u32;

    /// Whether `self` is within the domain of the exact kernels ([`Scalar::outside_domain`]).
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert!(f32::MAX.in_domain());
    /// ```
    #[inline]
    fn in_domain(self) -> bool {
        self.outside_domain() == 0
    }

    /// Whether `self` may be an end of an interval ([`Scalar::outside_range`]).
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert!(f32::INFINITY.in_range());
    /// ```
    #[inline]
    fn in_range(self) -> bool {
        self.outside_range() == 0
    }

    /// The reciprocal of a positive divisor of degree three, for several quotients by it: the
    /// float `1/den`, or an integer reciprocal.
    type Inverse: Copy;

    /// The reciprocal of `den > 0`, for [`Scalar::ratio3_by`] and [`Scalar::weight_by`].
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f32::inverse3(4.0), 0.25);
    /// ```
    fn inverse3(den: Self::E3) -> Self::Inverse;

    /// `num / den` given `den`'s [`Scalar::inverse3`]: floats multiply by it (one rounding
    /// more than a division); fixed point is correctly rounded, and not finite if it does not
    /// fit.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f32::ratio3_by(3.0, 4.0, f32::inverse3(4.0)), 0.75);
    /// ```
    fn ratio3_by(num: Self::E3, den: Self::E3, inverse: Self::Inverse) -> Self;

    /// `num / den` for `0 ≤ num ≤ den`, given `den`'s [`Scalar::inverse3`], within one unit
    /// in the last place: a barycentric weight.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f32::weight_by(1.0, f32::inverse3(4.0)), 0.25);
    /// ```
    fn weight_by(num: Self::E3, inverse: Self::Inverse) -> Self;

    /// `num / den` in this type, rounded to nearest; not finite (`NaN`, `INVALID`) if it does
    /// not fit or `den` is not positive for fixed point.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f32::ratio2(1.0, 4.0), 0.25);
    /// ```
    fn ratio2(num: Self::E2, den: Self::E2) -> Self;

    /// `a · b` for a vector of degree two and one of degree one: the triangle tests'
    /// determinants and numerators. Floats form the plain dot product; fixed point sums its
    /// partial products in 64 bits before it widens once.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// assert_eq!(f32::dot21(Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0)), 32.0);
    /// ```
    fn dot21(a: Vec3<Self::E2>, b: Vec3<Self::E1>) -> Self::E3;

    /// Whether the point `O + t·d` at `t = num / den` (`den` positive) is sure to be
    /// representable for every origin `O` within [`Scalar::DOMAIN`], decided without a
    /// division; `false` when unsure. Always `false` for floats, whose kernels form the point
    /// and check it; fixed point compares bit lengths, so that an `any_hit` need not divide.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// assert!(!f32::lands_in_range2(1.0, 2.0, Vec3::new(1.0, 0.0, 0.0)));
    /// ```
    fn lands_in_range2(num: Self::E2, den: Self::E2, d: Vec3<Self::E1>) -> bool;

    /// Whether `interval.min ≤ num / den ≤ interval.max` for a positive `den`, without a
    /// division: `num` against `den·min` and `den·max`, exact for fixed point.
    ///
    /// ```
    /// use isect::{Interval, Scalar};
    ///
    /// assert!(f32::ratio_within2(3.0, 2.0, Interval::new(0.0, 1.5)));
    /// assert!(!f32::ratio_within2(3.0, 2.0, Interval::new(0.0, 1.4)));
    /// ```
    fn ratio_within2(num: Self::E2, den: Self::E2, interval: Interval<Self>) -> bool;

    /// [`Scalar::ratio_within2`] for values of degree three.
    ///
    /// ```
    /// use isect::{Interval, Scalar};
    ///
    /// assert!(f64::ratio_within3(-1.0, 4.0, Interval::new(-0.25, 0.0)));
    /// ```
    fn ratio_within3(num: Self::E3, den: Self::E3, interval: Interval<Self>) -> bool;

    /// `num / den` kept to the precision of [`Scalar::E2`] (for fixed point, twice the
    /// fractional bits of `Self`), for a point or normal that a long direction would magnify
    /// the rounding of `t` in; not finite if it does not fit.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f32::fine_ratio2(1.0, 8.0), 0.125);
    /// ```
    fn fine_ratio2(num: Self::E2, den: Self::E2) -> Self::E2;

    /// The roots `c/q` and `q/a` of a quadratic `a t² + 2b t + c` whose quarter discriminant
    /// is `disc` and `q = −(b + sign(b)·√disc)`, as `(quotient, num, den)`, the smaller first;
    /// a quotient is from [`Scalar::fine_ratio2`]. Fixed point recomputes a small discriminant's
    /// root at a finer scale for the quotients, whose `√disc` would otherwise keep few bits.
    /// Floats compare both rounded quotients (rounded, they can come out in either order; on a
    /// tie the sign of `q` decides); fixed point orders them by the sign of `q`, which is exact
    /// (`q/a − c/q = (q² − ac)/(aq)`), and leaves the quotients to [`Scalar::settle_root`], so
    /// that it divides only for the root it accepts (a small discriminant's root is recomputed
    /// at a finer scale for the root that `within`, from [`Scalar::roots_within`], names). A
    /// zero `q` gives the double root `q/a` twice.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// // t² − 3t + 2 = 0 as a t² + 2b t + c: a = 1, b = −1.5, c = 2, q = √(b² − ac) − b = 2.
    /// let [near, far] = f32::order_roots(-1.5, 2.0, 2.0, 1.0, 0.25, None);
    /// assert_eq!((near, far), ((1.0, 2.0, 2.0), (2.0, 2.0, 1.0)));
    /// ```
    #[allow(clippy::type_complexity)]
    fn order_roots(
        b: Self::E2,
        c: Self::E2,
        q: Self::E2,
        a: Self::E2,
        disc: Self::E4,
        within: Option<[bool; 2]>,
    ) -> [(Self::E2, Self::E2, Self::E2); 2];

    /// The sphere's quarter discriminant `b² − ac` for `f = O − C`, `a = D·D`, `b = f·D`,
    /// `c = f·f − r²`, or `None` where the ray passes the sphere (negative), the direction
    /// vanishes (`a·r²` below [`Exact::MIN_POSITIVE`]) or a value is not finite. Floats form it
    /// by Lagrange's identity, `a r² − |f × D|²`, which does not cancel; fixed point, whose
    /// products are exact, forms `b² − ac` itself (two products instead of four and a cross
    /// product).
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// // From 3 units before a unit sphere, straight at it: b = −3, c = 8, b² − ac = 1.
    /// let (f, d) = (Vec3::new(-3.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0));
    /// assert_eq!(f32::sphere_discriminant(f, d, 1.0, 1.0, -3.0, 8.0), Some(1.0));
    /// ```
    fn sphere_discriminant(
        f: Vec3<Self::E1>,
        d: Vec3<Self::E1>,
        r2: Self::E2,
        a: Self::E2,
        b: Self::E2,
        c: Self::E2,
    ) -> Option<Self::E4>;

    /// Whether a [cone](crate::cone)'s quarter discriminant is not negative: `|x|² ≥ z²`,
    /// `x` and `z` of degree three (its discriminant is `height²·(|x|² − z²)`, of degree
    /// eight). Floats scale `x` and `z` by a power of two to about one first, so that their
    /// squares neither underflow nor overflow; fixed point decides exactly, in 64-bit words
    /// unless the squares' leading 62 bits leave it open.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// assert!(f32::cone_covers(Vec3::new(3.0, 4.0, 0.0), 5.0));
    /// assert!(!f32::cone_covers(Vec3::new(3e-30, 4e-30, 0.0), 5.000001e-30));
    /// ```
    fn cone_covers(x: Vec3<Self::E3>, z: Self::E3) -> bool;

    /// A root of a [cone](crate::cone)'s quadratic `a t² + 2b t + c` (`quadratic = [a, b, c]`,
    /// any sign of `a`), its quarter discriminant `height²·(|x|² − z²)` (clamped at zero): the
    /// entry, where `a t + b = −√disc`, or with `exit` the exit (`+√disc`), from whichever of
    /// `q/a` and `c/q`, `q = −(b + sign(b)·√disc)`, does not cancel. Floats round it once per
    /// step; fixed point rounds it to the nearest step from a square root of 31 significant
    /// bits, and reports it with the quotient it came from, `[num, den]` (`den > 0`; floats:
    /// `[t, 1]`), for [`Scalar::cone_normal`]. `None` where it is not finite (not
    /// representable).
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// // t² − 3t + 2 (roots 1 and 2): b = −1.5, disc = 0.25 = 1²·(0.5² − 0²).
    /// let x = Vec3::new(0.5f32, 0.0, 0.0);
    /// let t = |quadratic, exit| f32::cone_root(x, 0.0, 1.0, quadratic, exit).map(|r| r.0);
    /// assert_eq!((t([1.0, -1.5, 2.0], false), t([1.0, -1.5, 2.0], true)), (Some(1.0), Some(2.0)));
    /// // −t² + 3t − 2: the same roots, the exit now the smaller one.
    /// assert_eq!(t([-1.0, 1.5, -2.0], true), Some(1.0));
    /// ```
    #[allow(clippy::type_complexity)]
    fn cone_root(
        x: Vec3<Self::E3>,
        z: Self::E3,
        height: Self::E1,
        quadratic: [Self::E4; 3],
        exit: bool,
    ) -> Option<(Self, [Self::E4; 2])>;

    /// The unit normal of a [cone](crate::cone)'s side (apex at `h` along `axis`, base radius
    /// `r` at `−h`) where the ray from `f = O − C` along `d` meets it at `t = num/den`, from
    /// [`Scalar::cone_root`]: the quadric's gradient `(H²·(f' + t·d'), r²·a)`, `a` the depth
    /// below the apex, normalised. Fixed point forms it exactly from the quotient (cut to 62
    /// bits), not from the hit point rounded to the step, which near the apex or along a long
    /// direction leaves no digit of the normal; `None` at the apex itself.
    ///
    /// ```
    /// use isect::{Axis, Scalar, Vec3};
    ///
    /// // Apex at z = 1, base radius 1 at z = −1, from x = −3 along x: t = 2.5, at ρ = 0.5.
    /// let (f, d) = (Vec3::new(-3.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0));
    /// let n = f32::cone_normal(f, d, Axis::Z, (1.0, 1.0), [2.5, 1.0]).unwrap();
    /// assert!((n - Vec3::new(-2.0, 0.0, 1.0) * (1.0 / 5f32.sqrt())).max_abs() < 1e-6);
    /// ```
    fn cone_normal(
        f: Vec3<Self::E1>,
        d: Vec3<Self::E1>,
        axis: Axis,
        half_height_radius: (Self::E1, Self::E1),
        root: [Self::E4; 2],
    ) -> Option<Vec3<Self>>;

    /// Which roots of `a t² + 2b t + c` (`a > 0`, real roots) lie in `interval`, decided
    /// without forming them: `[entry, exit]`, the exit only where the entry is not (`false`
    /// where it is), or with `exit_only` the exit alone, whatever the entry (as the
    /// [capsule](crate::capsule) asks of a ball it leaves through). Fixed point decides exactly, on the `t` it reports (the exact root rounded
    /// to the nearest step, ties up: [`Scalar::settle_root`]), by the signs of the quadratic
    /// and of its slope half a step outside the interval's ends (a root `t₁ ≤ t₂` is at or
    /// after `p` by `g(p)` and `a·p + b`), so that an `any_hit` needs neither the square root
    /// nor a division; floats return `None` and test each rounded root instead.
    ///
    /// ```
    /// # #[cfg(feature = "fixed")] {
    /// use isect::fixed_point::{Quadratic, Q16};
    /// use isect::{Interval, Scalar};
    ///
    /// assert_eq!(f32::roots_within(1.0, -1.5, 2.0, Interval::new(0.0, 1.5), false), None);
    /// // t² − 3t + 2 = 0 (roots 1 and 2), with 2F = 32 fractional bits.
    /// let q = |x: i64| Quadratic::<16>::from_bits(x << 32);
    /// let (a, b, c) = (q(1), Quadratic::from_bits(-3 << 31), q(2));
    /// let within = |m, n| Q16::roots_within(a, b, c, Interval::new(Q16::from_int(m), Q16::from_int(n)), false);
    /// assert_eq!(within(0, 1), Some([true, false])); // the entry, 1, on the closed end
    /// assert_eq!(within(3, 4), Some([false, false]));
    /// assert_eq!(within(2, 4), Some([false, true]));
    /// // Both in [0, 4]: the entry, or with `exit_only` the exit.
    /// assert_eq!(within(0, 4), Some([true, false]));
    /// let exit = Q16::roots_within(a, b, c, Interval::new(Q16::from_int(0), Q16::from_int(4)), true);
    /// assert_eq!(exit, Some([false, true]));
    /// // Half a step beyond an end rounds onto it.
    /// let step = Q16::from_bits(1);
    /// let near = |m: Q16, n: Q16| Q16::roots_within(a, b, c, Interval::new(m, n), false);
    /// assert_eq!(near(Q16::from_int(0), Q16::from_int(1) - step), Some([false, false]));
    /// # }
    /// ```
    fn roots_within(
        a: Self::E2,
        b: Self::E2,
        c: Self::E2,
        interval: Interval<Self>,
        exit_only: bool,
    ) -> Option<[bool; 2]>;

    /// Whether both roots of `a t² + 2b t + c` come before `t = 0` as this type reports `t`,
    /// for a ray from outside (`c > 0`) moving away (`b > 0`): floats, always; fixed point,
    /// where the later root is also below −½ step, which would round to 0.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert!(f32::roots_behind(1.0, 3.0, 8.0));
    /// ```
    fn roots_behind(a: Self::E2, b: Self::E2, c: Self::E2) -> bool;

    /// A root from [`Scalar::order_roots`] as `(t, fine)`: `t` rounded to this type and its
    /// quotient kept finer, for the hit point (divided for now if it was left). Fixed point
    /// reports the exact root of `a t² + 2b t + c` (`quadratic = [a, b, c]`; the larger root
    /// if `exit`) rounded to the nearest step, ties up, on which [`Scalar::roots_within`]
    /// decided the interval, and clamps `fine` into `interval`; floats leave the interval to
    /// the caller's test of the rounded value.
    ///
    /// ```
    /// use isect::{Interval, Scalar};
    ///
    /// assert_eq!(f32::settle_root((2.0, 2.0, 1.0), Interval::FORWARD, [1.0, -1.5, 2.0], true), (2.0, 2.0));
    /// ```
    fn settle_root(
        root: (Self::E2, Self::E2, Self::E2),
        interval: Interval<Self>,
        quadratic: [Self::E2; 3],
        exit: bool,
    ) -> (Self, Self::E2);

    /// `x` rounded to this type, for a value kept in [`Scalar::E2`]'s precision.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f32::round2(0.5), 0.5);
    /// ```
    fn round2(x: Self::E2) -> Self;

    /// `x` rounded to this type, for a value kept in [`Scalar::E3`]'s precision.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f64::round3(-0.5), -0.5);
    /// ```
    fn round3(x: Self::E3) -> Self;

    /// A positive multiple of `f + d·(num/den)`, of which `t` is the quotient from
    /// [`Scalar::fine_ratio2`]: the direction from a centre to a point on a ray. Floats return
    /// `f + d·t`; fixed point returns `f·den + d·num`, exact.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// let v = f32::along(Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0), 1.5, 3.0, 2.0);
    /// assert_eq!(v, Vec3::new(1.0, 1.5, 0.0));
    /// ```
    fn along(
        f: Vec3<Self::E1>,
        d: Vec3<Self::E1>,
        t: Self::E2,
        num: Self::E2,
        den: Self::E2,
    ) -> Vec3<Self::E3>;

    /// `√x`, a value of degree two from one of degree four; `NaN` for negative floats, an
    /// unspecified value for negative fixed point (the kernels never ask).
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f32::sqrt4(6.25), 2.5);
    /// ```
    fn sqrt4(x: Self::E4) -> Self::E2;

    /// The unit vector along `v`, or `None` for a zero or non-finite vector. Fixed point: each
    /// component within one step of the exact unit vector's, so its length is within `√3`
    /// steps of one, for every non-zero input (an inverse square root and a product, no
    /// division; `unit_vectors_are_within_a_step` checks 2·10⁵ inputs of every magnitude).
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// assert_eq!(f32::unit2(Vec3::new(0.0, 3.0, 4.0)), Some(Vec3::new(0.0, 0.6, 0.8)));
    /// ```
    fn unit2(v: Vec3<Self::E2>) -> Option<Vec3<Self>>;

    /// [`Scalar::unit2`] for a vector of degree three.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// assert_eq!(f64::unit3(Vec3::new(0.0, -2.0, 0.0)), Some(Vec3::new(0.0, -1.0, 0.0)));
    /// ```
    fn unit3(v: Vec3<Self::E3>) -> Option<Vec3<Self>>;

    /// Whether `|v| ≤ r` for a vector and a length `r ≥ 0` of degree three, without a square
    /// root: the disc's rim. Floats compare the squares with both sides scaled by one power
    /// of two to a largest magnitude in `[1, 2)`, so that neither overflows or underflows at
    /// any scale (an infinite `v` is outside); fixed point compares the squares of all four
    /// values shifted to 62 bits, in 128, so the answer is exact but where `|v|` and `r` agree
    /// to 2⁻⁶⁰ of their size.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// assert!(f32::within3(Vec3::new(3e-30, 4e-30, 0.0), 5e-30));
    /// assert!(!f32::within3(Vec3::new(3e30, 4.01e30, 0.0), 5e30));
    /// ```
    fn within3(v: Vec3<Self::E3>, r: Self::E3) -> bool;

    /// `a × b` with each component's sign exact: the plain product for fixed point (exact
    /// already), [`Arithmetic::difference_of_products`] per component for floats. The
    /// watertight test's fallback for a sliver whose rounded cross product is zero.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// let (a, b) = (Vec3::new(1.0f32 + f32::EPSILON, 1.0, 0.0), Vec3::new(1.0, 1.0 - f32::EPSILON, 0.0));
    /// assert_eq!(a.cross(b).z, 0.0);
    /// assert!(f32::cross_resolved(a, b).z < 0.0);
    /// ```
    fn cross_resolved(a: Vec3<Self::E1>, b: Vec3<Self::E1>) -> Vec3<Self::E2>;

    /// The per-ray part of the [watertight test](crate::triangle::watertight): Woop et al.'s
    /// [`Shear`](crate::triangle::watertight::Shear) for floats, nothing for fixed point, whose
    /// edge functions are exact triple products.
    type Shear: Copy + Debug + PartialEq;

    /// The shear of a ray direction; `None` if the direction is zero or not finite.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// assert!(f32::shear(Vec3::new(0.0, 0.0, 1.0)).is_some());
    /// assert!(f32::shear(Vec3::ZERO).is_none());
    /// ```
    fn shear(direction: Vec3<Self>) -> Option<Self::Shear>;

    /// A vertex relative to the ray's origin in the watertight test's frame: sheared so that
    /// the ray runs along `+z` for floats, as it is for fixed point.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// let shear = f64::shear(Vec3::new(0.0, 0.0, 2.0)).unwrap();
    /// assert_eq!(f64::sheared(&shear, Vec3::new(1.0, 2.0, 4.0)), Vec3::new(1.0, 2.0, 2.0));
    /// ```
    fn sheared(shear: &Self::Shear, vertex: Vec3<Self::E1>) -> Vec3<Self::E1>;

    /// The ray's direction `d` in the frame of [`Scalar::sheared`]: `+z` for floats, `d` itself
    /// for fixed point. The watertight test's tie rule moves the origin across it.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// let d = Vec3::new(0.0, 3.0, -2.0);
    /// assert_eq!(f32::sheared_direction(&f32::shear(d).unwrap(), d), Vec3::new(0.0, 0.0, 1.0));
    /// ```
    fn sheared_direction(shear: &Self::Shear, d: Vec3<Self::E1>) -> Vec3<Self::E1>;

    /// The watertight test's edge functions `[U, V, W]` of the [`Scalar::sheared`] vertices,
    /// for a ray with direction `d`: twice the signed areas of the sheared triangle for
    /// floats, `D·(C × B)`, `D·(A × C)`, `D·(B × A)` exactly for fixed point (the same values
    /// times `|D[kz]|`).
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// let d = Vec3::new(0.0, 0.0, 1.0);
    /// let [a, b, c] = [Vec3::new(0.0, 0.0, 1.0), Vec3::new(1.0, 0.0, 1.0), Vec3::new(0.0, 1.0, 1.0)];
    /// let shear = f64::shear(d).unwrap();
    /// assert_eq!(f64::edge_functions(&shear, d, [a, b, c]), [-1.0, 0.0, 0.0]);
    /// ```
    fn edge_functions(
        shear: &Self::Shear,
        d: Vec3<Self::E1>,
        vertices: [Vec3<Self::E1>; 3],
    ) -> [Self::E3; 3];

    /// `t·(U + V + W)` for the [`Scalar::edge_functions`] `[U, V, W]`: `U·Az + V·Bz + W·Cz` of
    /// the sheared vertices for floats, `n·(O − v0)` for fixed point.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// let d = Vec3::new(0.0, 0.0, 1.0);
    /// let shear = f64::shear(d).unwrap();
    /// let vertices = [Vec3::new(0.0, 0.0, 2.0), Vec3::new(1.0, 0.0, 2.0), Vec3::new(0.0, 1.0, 2.0)]
    ///     .map(|p| f64::sheared(&shear, p));
    /// let edges = f64::edge_functions(&shear, d, vertices);
    /// assert_eq!(f64::sheared_depth(&shear, vertices, edges) / edges.iter().sum::<f64>(), 2.0);
    /// ```
    fn sheared_depth(
        shear: &Self::Shear,
        vertices: [Vec3<Self::E1>; 3],
        edge_functions: [Self::E3; 3],
    ) -> Self::E3;

    /// The [projection test](crate::triangle::projection)'s 2D weights `[α, β]` of the point
    /// where the ray `s + t·d` (`s = O − v0`) crosses the plane of the edges `[e1, e2]` with
    /// normal `n`, at `t = t/det` (`plane = [t, det]`, `det` positive and `sign` its sign
    /// before folding), and the bound `m` they are tested against (`α, β ≥ 0`, `α + β ≤ m`):
    /// for floats the point's projected edge functions and `|n_k|`; for fixed point the same
    /// values times `det / |n_k|`, which are the exact edge numerators over `det`. `None` if
    /// `α` lies outside `[0, m]` (the first edge test, made here so that such a miss never
    /// forms `β`), or for a projection without precision.
    ///
    /// ```
    /// use isect::{Exact, Scalar, Vec3};
    ///
    /// let (e1, e2) = (Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let (s, d) = (Vec3::new(0.25, 0.5, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// let n = e1.cross(e2);
    /// let plane = [1.0, 1.0];
    /// let weights = f32::projected_weights(s, d, [e1, e2], n, plane, f32::sign(false));
    /// assert_eq!(weights, Some(([0.25, 0.5], 1.0)));
    /// ```
    fn projected_weights(
        s: Vec3<Self::E1>,
        d: Vec3<Self::E1>,
        edges: [Vec3<Self::E1>; 2],
        n: Vec3<Self::E2>,
        plane: [Self::E3; 2],
        sign: <Self::E3 as Exact>::Sign,
    ) -> Option<([Self::E3; 2], Self::E3)>;

    /// The projection test's hit: `t/det` and the inverse of the bound `m` of its
    /// [`Scalar::projected_weights`], which scales them to barycentric weights.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// let (t, inverse) = f32::projected_hit(3.0, 2.0, 4.0);
    /// assert_eq!((t, f32::weight_by(1.0, inverse)), (1.5, 0.25));
    /// ```
    fn projected_hit(t: Self::E3, det: Self::E3, bound: Self::E3) -> (Self, Self::Inverse);

    /// [Cramer's](crate::triangle::cramer) weight numerators over `det`,
    /// `α = (D × e2)·s` and `β = (s × e1)·D` with `sign` folded in, the first tested first:
    /// `None` unless `0 ≤ α ≤ det`. Floats form each as published; fixed point, whose products
    /// are exact, forms both from one cross product, `w = s × D`: `α = e2·w`, `β = −e1·w`.
    ///
    /// ```
    /// use isect::{Exact, Scalar, Vec3};
    ///
    /// let (e1, e2) = (Vec3::new(1.0f32, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let (s, d) = (Vec3::new(0.25, 0.5, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// // det = −(e1 × e2)·D = 1: the weights are 0.25 and 0.5.
    /// let weights = f32::cramer_weights([e1, e2], s, d, 1.0, f32::sign(false));
    /// assert_eq!(weights, Some([0.25, 0.5]));
    /// ```
    fn cramer_weights(
        edges: [Vec3<Self::E1>; 2],
        s: Vec3<Self::E1>,
        d: Vec3<Self::E1>,
        det: Self::E3,
        sign: <Self::E3 as Exact>::Sign,
    ) -> Option<[Self::E3; 2]>;

    /// [`Scalar::cramer_weights`] without the test: both numerators, for the batches'
    /// branch-free pass.
    ///
    /// ```
    /// use isect::{Exact, Scalar, Vec3};
    ///
    /// let (e1, e2) = (Vec3::new(1.0f32, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let (s, d) = (Vec3::new(2.0, 0.5, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// assert_eq!(f32::cramer_numerators([e1, e2], s, d, f32::sign(false)), [2.0, 0.5]);
    /// ```
    fn cramer_numerators(
        edges: [Vec3<Self::E1>; 2],
        s: Vec3<Self::E1>,
        d: Vec3<Self::E1>,
        sign: <Self::E3 as Exact>::Sign,
    ) -> [Self::E3; 2];

    /// The two weights' numerators over `det` in the [prepared test](crate::triangle::prepared),
    /// the first tested first: `None` unless `0 ≤ α ≤ det`. Floats form
    /// `det·(edge·s) + t·(edge·d)` of each stored scaled edge normal, and are `None` too where
    /// those lost digits to underflow (each `edge·s`, `edge·d` [`Scalar::dot_resolved`], its
    /// products with `det` and `t` zero or normal: a tiny direction makes `edge·d` subnormal
    /// while `t·(edge·d)` is not), or where the weight of `v0`, `det − α − β`, is within its
    /// rounding bound of zero, that bound exceeds the band (a `sliver`, whose `v0` is far from
    /// the opposite edge, seen from far away: the rounding of the other two weights, magnified
    /// by `v0`'s height), and the same weight formed again in twice the type's precision from
    /// the stored edge normals cannot tell either. `plane` is `(det, t·det, sign)`.
    /// Fixed point, which stores the edges themselves, forms the exact numerators
    /// `(d × edge)·s = edge·(s × d)`, with `sign` folded in, from one cross product shared by
    /// both.
    ///
    /// ```
    /// use isect::{Exact, Scalar, Vec3};
    ///
    /// let edge_normals = [Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// let (s, d) = (Vec3::new(0.25, 0.5, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// let weights = f64::prepared_weights(edge_normals, s, d, (1.0, 1.0, f64::sign(false)), false);
    /// assert_eq!(weights, Some([0.25, 0.5]));
    /// ```
    fn prepared_weights(
        edges: [Vec3<Self::E1>; 2],
        s: Vec3<Self::E1>,
        d: Vec3<Self::E1>,
        plane: (Self::E3, Self::E3, <Self::E3 as Exact>::Sign),
        sliver: bool,
    ) -> Option<[Self::E3; 2]>;

    /// The triangle `v0, v1, v2` prepared in this type: what the generic
    /// [`PreparedTriangle::new`](crate::triangle::PreparedTriangle::new) calls, each type's
    /// `const fn` `PreparedTriangle::const_new`.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// let tri = f32::prepare_triangle(Vec3::ZERO, Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// assert_eq!(tri.v0(), Vec3::ZERO);
    /// ```
    fn prepare_triangle(
        v0: Vec3<Self>,
        v1: Vec3<Self>,
        v2: Vec3<Self>,
    ) -> crate::triangle::PreparedTriangle<Self>;

    /// Whether `value`, a dot product `a · b` (plus terms of full precision) as the kernels
    /// form it, carries only relative rounding errors, so that its sign and its ratios are
    /// right up to the kernel's band. Floats: `|value|` at least `2²⁴·MIN_POSITIVE` (below it,
    /// a product that fell under `MIN_POSITIVE` could have lost all its digits, about
    /// `2⁻²³·MIN_POSITIVE` each), or else no product of two non-zero factors below
    /// `MIN_POSITIVE`. Fixed point: always, its products are exact.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// let tiny = Vec3::new(1e-23f32, 0.0, 0.0);
    /// // 1e-46 is below f32's smallest subnormal: the product is 0, all of it lost.
    /// assert!(!f32::dot_resolved(tiny, tiny, tiny.dot(tiny)));
    /// assert!(f32::dot_resolved(tiny, Vec3::new(1.0, 5.0, 0.0), 1e-23));
    /// // An exact zero from zero factors is resolved.
    /// assert!(f32::dot_resolved(tiny, Vec3::new(0.0, 1.0, 0.0), 0.0));
    /// ```
    fn dot_resolved(a: Vec3<Self::E1>, b: Vec3<Self::E1>, value: Self::E2) -> bool;

    /// [`Scalar::dot_resolved`] for [`Scalar::dot21`]'s product of a degree-two and a
    /// degree-one vector.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// let n = Vec3::new(0.0f32, 0.0, 1.0);
    /// assert!(f32::dot21_resolved(n, Vec3::new(1.0, 2.0, 0.0), 0.0));
    /// assert!(!f32::dot21_resolved(n, Vec3::new(0.0, 0.0, 1e-40), 1e-40));
    /// ```
    fn dot21_resolved(a: Vec3<Self::E2>, b: Vec3<Self::E1>, value: Self::E3) -> bool;

    /// Whether the sphere's quadratic (`[r², a, b, c]`: `a = D·D`, `b = f·D`, `c = f·f − r²`,
    /// `f = O − C`) lost no digits to underflow: floats: `a`, `r²` and `a·r²` at least
    /// `2²⁴·MIN_POSITIVE`, `b` and `f·f` [`Scalar::dot_resolved`]. Where not, the sphere
    /// solves the query again at a scale where nothing underflows. Fixed point: always.
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// let f = Vec3::new(0.0f32, 3.0, 0.0);
    /// let quadratic = |d: Vec3<f32>| [1.0, d.dot(d), f.dot(d), f.dot(f) - 1.0];
    /// let d = Vec3::new(0.0, -1.0, 0.0);
    /// assert!(f32::sphere_resolved(f, d, quadratic(d)));
    /// let slow = d * 1e-23; // D·D underflows
    /// assert!(!f32::sphere_resolved(f, slow, quadratic(slow)));
    /// ```
    fn sphere_resolved(f: Vec3<Self::E1>, d: Vec3<Self::E1>, quadratic: [Self::E2; 4]) -> bool;

    /// Whether the sphere's discriminant test could have failed only because `a = D·D`, `r²` or
    /// `a·r²` lost digits to underflow (floats: one of them below `2²⁴·MIN_POSITIVE`, as in
    /// [`Scalar::sphere_resolved`]), so that the query must be solved again at a safe scale
    /// rather than missed; fixed point: never.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert!(f32::discriminant_lost(1e24, 1e-48));
    /// assert!(!f32::discriminant_lost(1.0, 1.0));
    /// assert!(!f32::discriminant_lost(1e-20, 1e-5)); // 1e-25, above 2²⁴·MIN_POSITIVE
    /// assert!(f32::discriminant_lost(1e-16, 1e-15)); // 1e-31, below it
    /// assert!(f64::discriminant_lost(1e-160, 1e-160));
    /// ```
    fn discriminant_lost(a: Self::E2, r2: Self::E2) -> bool;

    /// Floats: whether a sphere's quarter discriminant `disc` is at least `128ε·scale`, with
    /// `scale = a·(f·f + r²)` bounding every product it was formed from: then its roots are
    /// apart by more than their rounding (so they come out in order), and the radial vector
    /// `f + tD` at either is far from zero. The sphere's moderate path needs it; fixed point
    /// never takes that path (`false`).
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert!(f32::roots_apart(1e-3, 1.0) && !f32::roots_apart(1e-6, 1.0));
    /// ```
    #[inline]
    fn roots_apart(disc: Self::E4, scale: Self::E4) -> bool {
        let _ = (disc, scale);
        false
    }

    /// Whether a quotient `t` kept its sign and digits: floats: `|t|` at least `MIN_POSITIVE`,
    /// or zero from a zero numerator (a quotient that underflowed to a subnormal or to `±0`
    /// has lost them, and `−0` would pass an interval that starts at zero). Fixed point:
    /// always, its kernels decide on exact numerators.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert!(f32::quotient_resolved(1e-30, false));
    /// assert!(!f32::quotient_resolved(-0.0, false));
    /// assert!(f32::quotient_resolved(0.0, true));
    /// assert!(!f32::quotient_resolved(1e-40, false));
    /// ```
    fn quotient_resolved(t: Self, zero_numerator: bool) -> bool;

    /// Whether a decisive value of a triangle test (determinant, `t` or weight numerator, of
    /// degree three) is large enough that no product that fell below `MIN_POSITIVE` can have
    /// changed it beyond its band: floats: `|v|` at least `2²⁴·MIN_POSITIVE`. Smaller ones,
    /// exact zeros included, are recomputed at a scale where no product underflows. Fixed
    /// point: always, its products are exact.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert!(f32::value_resolved(1e-20));
    /// assert!(!f32::value_resolved(0.0));
    /// ```
    fn value_resolved(v: Self::E3) -> bool;

    /// `self · 2^k`, exact while the result is normal: floats multiply by two powers of two
    /// (each representable, where `2^k` itself may not be); fixed point returns `self` (its
    /// kernels never rescale).
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(1e-30f32.scale_pow2(100), 1e-30 * 2f32.powi(100));
    /// assert_eq!(f32::MIN_POSITIVE.scale_pow2(200), 2f32.powi(74));
    /// ```
    #[must_use]
    fn scale_pow2(self, k: i32) -> Self;

    /// A slab test's computed entry and exit `t`, moved outward by more than their rounding
    /// (three roundings each: the inverse direction, the difference, the product) so that the
    /// exact entry and exit lie between them: floats scale each away from zero by `8ε` of its
    /// type and add `MIN_POSITIVE` to cover a product that underflowed; infinities and `NaN`
    /// stay. Fixed point, whose slab test is exact, returns them unchanged.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// let (near, far) = f32::widened(1.0, 2.0);
    /// assert!(near < 1.0 && far > 2.0 && far - 2.0 < 1e-5);
    /// assert_eq!(f32::widened(f32::NEG_INFINITY, 0.0), (f32::NEG_INFINITY, f32::MIN_POSITIVE));
    /// ```
    #[inline]
    fn widened(near: Self, far: Self) -> (Self, Self) {
        (near, far)
    }

    /// How far [`Hit::spawn`](crate::Hit::spawn) moves a secondary ray's origin off the
    /// surface, for a query of length scale `scale` (largest coordinate magnitudes of the
    /// scene, the incoming ray's origin and `t·D`) and an incoming direction whose largest
    /// component is `direction`. Floats: `K·ε·scale + K·MIN_POSITIVE`, `K` = 128 for `f32` and
    /// 2,048 for `f64`, over twice `√3·(t + band)` of the largest bounds of their kernels (40ε
    /// and 512ε, band 16ε): the reported point is within `√3·t·scale` of the surface, and the
    /// spawned ray starts more than its kernels' band from it. Fixed point: `2·(⌈|D|⌉ + 2)`
    /// steps, over the point's rounding (`t` to half a step, times `|D|`, and the point's own
    /// half step) and the offset's.
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert!(f32::spawn_offset(1.0, 1.0) > 100.0 * f32::EPSILON);
    /// assert!(f32::spawn_offset(1.0, 1.0) < 1e-4);
    /// ```
    fn spawn_offset(scale: Self, direction: Self) -> Self;

    /// The `k` that brings the largest magnitude in `values` into `[1, 2)` by
    /// [`Scalar::scale_pow2`] (0 for zeros, infinities and `NaN`; fixed point: 0).
    ///
    /// ```
    /// use isect::Scalar;
    ///
    /// assert_eq!(f32::unit_exponent(&[3e-20, -0.5, 0.0]), 1);
    /// assert_eq!(f32::unit_exponent(&[1e-40]), 133);
    /// ```
    fn unit_exponent(values: &[Self]) -> i32;

    /// `a · b` rounded once: the plain dot product for floats, the exact one rounded to
    /// nearest for fixed point (`INVALID` if it is out of range).
    ///
    /// ```
    /// use isect::{Scalar, Vec3};
    ///
    /// assert_eq!(f32::dot_rounded(Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0)), 32.0);
    /// ```
    fn dot_rounded(a: Vec3<Self>, b: Vec3<Self>) -> Self;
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
    ($t:ty, $bits:ty, $sqrt:path, $difference_of_products:path) => {
        impl Exact for $t {
            const ZERO: Self = 0.0;
            const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;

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
            fn is_positive_normal(self) -> bool {
                // Negative values and NaN wrap to above the span.
                const LOW: $bits = <$t>::MIN_POSITIVE.to_bits();
                const SPAN: $bits = <$t>::INFINITY.to_bits() - LOW;
                self.to_bits().wrapping_sub(LOW) < SPAN
            }

            #[inline]
            fn moderate(a: Self, b: Self, c: Self) -> bool {
                // On the magnitudes' bits, one unsigned compare each: below the range wraps
                // to above it, and NaN's bits are above the infinity's.
                const SHIFT: u32 = <$t>::MANTISSA_DIGITS - 1;
                const M: $bits = <$t>::MAX_EXP as $bits * 15 / 32;
                const LOW: $bits = (<$t>::MAX_EXP as $bits - 1 - M) << SHIFT;
                const SPAN: $bits = (2 * M) << SHIFT;
                let within = |x: Self| (x.to_bits() << 1 >> 1).wrapping_sub(LOW) < SPAN;
                within(a) & within(b) & within(c)
            }

            type Sign = Self;

            #[inline]
            fn sign(negative: bool) -> Self {
                if negative { -1.0 } else { 1.0 }
            }

            /// A multiplication by ±1: exact, and one instruction.
            #[inline]
            fn flip(self, sign: Self) -> Self {
                self * sign
            }
        }

        impl Arithmetic for $t {
            const ONE: Self = 1.0;
            const INFINITY: Self = <$t>::INFINITY;

            #[inline]
            fn sqrt(self) -> Self {
                $sqrt(self)
            }

            #[inline]
            fn difference_of_products(a: Self, b: Self, c: Self, d: Self) -> Self {
                $difference_of_products(a, b, c, d)
            }

            #[inline]
            fn from_f64(x: f64) -> Self {
                x as $t
            }

            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }

            #[inline]
            fn from_int(n: i32) -> Self {
                n as $t
            }

            #[inline]
            fn fraction_of(self, k: i32, n: u32) -> Self {
                self * (k as $t / n as $t)
            }
        }

        impl Scalar for $t {
            type E1 = $t;
            type E2 = $t;
            type E3 = $t;
            type E4 = $t;
            const DOMAIN: Self = <$t>::MAX;
            const EXACT_HITS: bool = false;

            #[inline]
            fn exact(self) -> Self {
                self
            }

            #[inline]
            fn outside_domain(self) -> u32 {
                0
            }

            #[inline]
            fn outside_range(self) -> u32 {
                0
            }

            type Inverse = Self;

            #[inline]
            fn inverse3(den: Self) -> Self {
                1.0 / den
            }

            #[inline]
            fn ratio3_by(num: Self, _: Self, inverse: Self) -> Self {
                num * inverse
            }

            #[inline]
            fn weight_by(num: Self, inverse: Self) -> Self {
                num * inverse
            }

            #[inline]
            fn ratio2(num: Self, den: Self) -> Self {
                num / den
            }

            #[inline]
            fn along(f: Vec3<Self>, d: Vec3<Self>, t: Self, _: Self, _: Self) -> Vec3<Self> {
                f + d.scale(t)
            }

            #[inline]
            fn fine_ratio2(num: Self, den: Self) -> Self {
                num / den
            }

            #[inline]
            fn dot21(a: Vec3<Self>, b: Vec3<Self>) -> Self {
                a.dot(b)
            }

            #[inline]
            fn lands_in_range2(_: Self, _: Self, _: Vec3<Self>) -> bool {
                false
            }

            /// Whether `num / den` may round into the interval: the interval widened by four
            /// units of its ends' last place (more than the products' rounding and the
            /// quotient's), so that a quotient that rounds to an end always passes. The
            /// kernels then decide on the rounded quotient itself (`Interval::contains`), the
            /// value they report: a hit at `t` is a hit on every interval containing `t`. (A
            /// quotient that underflows is a miss, `Scalar::quotient_resolved`.)
            #[inline]
            fn ratio_within2(num: Self, den: Self, interval: Interval<Self>) -> bool {
                let slack = 4.0 * <$t>::EPSILON;
                let (min, max) = (interval.min, interval.max);
                num >= den * (min - min.abs() * slack) && num <= den * (max + max.abs() * slack)
            }

            /// [`Scalar::ratio_within2`]; values too small to be sure of also pass: the
            /// triangle tests solve them again at a safe scale, whatever the interval.
            #[inline]
            fn ratio_within3(num: Self, den: Self, interval: Interval<Self>) -> bool {
                Self::ratio_within2(num, den, interval)
                    || !(Self::value_resolved(num) && Self::value_resolved(den))
            }

            #[inline(always)]
            fn order_roots(
                _: Self,
                c: Self,
                q: Self,
                a: Self,
                _: Self,
                _: Option<[bool; 2]>,
            ) -> [(Self, Self, Self); 2] {
                let root_q = (q / a, q, a);
                let root_c = if q == 0.0 { root_q } else { (c / q, c, q) };
                // On a tie the sign of `q` says which is the entry (`t_c ≤ t_q` when `q ≥ 0`).
                let c_first = root_c.0 < root_q.0 || (root_c.0 == root_q.0 && q >= 0.0);
                if c_first {
                    [root_c, root_q]
                } else {
                    [root_q, root_c]
                }
            }

            #[inline]
            fn sphere_discriminant(
                f: Vec3<Self>,
                d: Vec3<Self>,
                r2: Self,
                a: Self,
                _: Self,
                c: Self,
            ) -> Option<Self> {
                let ar2 = a * r2;
                if !(ar2 >= Self::MIN_POSITIVE) {
                    return None;
                }
                let disc = ar2 - f.cross(d).length_squared();
                let ok = disc >= 0.0 && Exact::is_finite(disc) && Exact::is_finite(c);
                ok.then_some(disc)
            }

            #[inline]
            fn cone_covers(x: Vec3<Self>, z: Self) -> bool {
                let k = Self::unit_exponent(&[x.x, x.y, x.z, z]);
                let (x, z) = (x.map(|v| v.scale_pow2(k)), z.scale_pow2(k));
                x.length_squared() >= z * z
            }

            #[inline]
            fn cone_root(
                x: Vec3<Self>,
                z: Self,
                height: Self,
                [a, b, c]: [Self; 3],
                exit: bool,
            ) -> Option<(Self, [Self; 2])> {
                let k = Self::unit_exponent(&[x.x, x.y, x.z, z]);
                let (x, z) = (x.map(|v| v.scale_pow2(k)), z.scale_pow2(k));
                let disc = x.length_squared() - z * z;
                let disc = if disc > 0.0 { disc } else { 0.0 };
                let root = height * Arithmetic::sqrt(disc).scale_pow2(-k);
                let q = if b >= 0.0 { -(b + root) } else { root - b };
                if q == 0.0 {
                    return (a != 0.0).then_some((0.0, [0.0, 1.0]));
                }
                let t = if (b >= 0.0) != exit { q / a } else { c / q };
                Exact::is_finite(t).then_some((t, [t, 1.0]))
            }

            #[inline]
            fn cone_normal(
                f: Vec3<Self>,
                d: Vec3<Self>,
                axis: Axis,
                (h, r): (Self, Self),
                [t, _]: [Self; 2],
            ) -> Option<Vec3<Self>> {
                let height = h + h;
                let mut gradient = (f + d * t) * (height * height);
                gradient[axis] = r * r * (h - (f[axis] + d[axis] * t));
                gradient.try_normalize()
            }

            #[inline]
            fn roots_within(
                _: Self,
                _: Self,
                _: Self,
                _: Interval<Self>,
                _: bool,
            ) -> Option<[bool; 2]> {
                None
            }

            #[inline]
            fn roots_behind(_: Self, b: Self, c: Self) -> bool {
                c > 0.0 && b > 0.0
            }

            #[inline]
            fn settle_root(
                (t, _, _): (Self, Self, Self),
                _: Interval<Self>,
                _: [Self; 3],
                _: bool,
            ) -> (Self, Self) {
                (t, t)
            }

            #[inline]
            fn round2(x: Self) -> Self {
                x
            }

            #[inline]
            fn round3(x: Self) -> Self {
                x
            }

            #[inline]
            fn sqrt4(x: Self) -> Self {
                $sqrt(x)
            }

            #[inline]
            fn unit2(v: Vec3<Self>) -> Option<Vec3<Self>> {
                v.try_normalize()
            }

            #[inline]
            fn within3(v: Vec3<Self>, r: Self) -> bool {
                let k = Self::unit_exponent(&[v.x, v.y, v.z, r]);
                let (v, r) = (v.map(|x| x.scale_pow2(k)), r.scale_pow2(k));
                Exact::all_finite(v.x, v.y, v.z) && v.length_squared() <= r * r
            }

            #[inline]
            fn unit3(v: Vec3<Self>) -> Option<Vec3<Self>> {
                v.try_normalize()
            }

            #[inline]
            fn cross_resolved(a: Vec3<Self>, b: Vec3<Self>) -> Vec3<Self> {
                Vec3::new(
                    Self::difference_of_products(a.y, b.z, a.z, b.y),
                    Self::difference_of_products(a.z, b.x, a.x, b.z),
                    Self::difference_of_products(a.x, b.y, a.y, b.x),
                )
            }

            type Shear = crate::triangle::watertight::Shear<Self>;

            #[inline]
            fn shear(direction: Vec3<Self>) -> Option<Self::Shear> {
                Self::Shear::new(direction)
            }

            #[inline]
            fn sheared(shear: &Self::Shear, vertex: Vec3<Self>) -> Vec3<Self> {
                shear.vertex(vertex)
            }

            #[inline]
            fn sheared_direction(_: &Self::Shear, _: Vec3<Self>) -> Vec3<Self> {
                Vec3::new(0.0, 0.0, 1.0)
            }

            #[inline]
            fn edge_functions(
                _: &Self::Shear,
                _: Vec3<Self>,
                vertices: [Vec3<Self>; 3],
            ) -> [Self; 3] {
                Self::Shear::edge_functions(vertices)
            }

            #[inline]
            fn sheared_depth(
                _: &Self::Shear,
                vertices: [Vec3<Self>; 3],
                edge_functions: [Self; 3],
            ) -> Self {
                Self::Shear::depth(vertices, edge_functions)
            }

            #[inline(always)]
            fn projected_weights(
                s: Vec3<Self>,
                d: Vec3<Self>,
                edges: [Vec3<Self>; 2],
                n: Vec3<Self>,
                [t, det]: [Self; 2],
                _: Self,
            ) -> Option<([Self; 2], Self)> {
                crate::triangle::projection::project(s + d * (t / det), edges, n)
            }

            #[inline]
            fn projected_hit(t: Self, det: Self, bound: Self) -> (Self, Self) {
                (t / det, 1.0 / bound)
            }

            #[inline(always)]
            fn cramer_numerators(
                [e1, e2]: [Vec3<Self>; 2],
                s: Vec3<Self>,
                d: Vec3<Self>,
                sign: Self,
            ) -> [Self; 2] {
                [d.cross(e2).dot(s).flip(sign), s.cross(e1).dot(d).flip(sign)]
            }

            #[inline(always)]
            fn cramer_weights(
                [e1, e2]: [Vec3<Self>; 2],
                s: Vec3<Self>,
                d: Vec3<Self>,
                det: Self,
                sign: Self,
            ) -> Option<[Self; 2]> {
                let alpha = d.cross(e2).dot(s).flip(sign);
                if !(alpha >= 0.0 && alpha <= det) {
                    return None;
                }
                Some([alpha, s.cross(e1).dot(d).flip(sign)])
            }

            fn prepare_triangle(
                v0: Vec3<Self>,
                v1: Vec3<Self>,
                v2: Vec3<Self>,
            ) -> crate::triangle::PreparedTriangle<Self> {
                crate::triangle::PreparedTriangle::<$t>::const_new(v0, v1, v2)
            }

            #[inline]
            fn prepared_weights(
                edges: [Vec3<Self>; 2],
                s: Vec3<Self>,
                d: Vec3<Self>,
                (det, t, _): (Self, Self, Self),
                sliver: bool,
            ) -> Option<[Self; 2]> {
                let [a, b] = edges;
                let (a_s, a_d) = (a.dot(s), a.dot(d));
                let alpha = det * a_s + t * a_d;
                if !(alpha >= 0.0 && alpha <= det) {
                    return None;
                }
                let (b_s, b_d) = (b.dot(s), b.dot(d));
                let beta = det * b_s + t * b_d;
                let w0 = det - alpha - beta;
                if !(beta >= 0.0 && w0 >= 0.0) {
                    // A miss, which the caller's own test finds.
                    return Some([alpha, beta]);
                }
                // A hit: sure if no digit was lost to underflow (the dots large enough and
                // `det`, `t` at least 2^-p, so that their products are normal; else in detail)...
                const RESOLVED: $t = (<$t>::MIN_POSITIVE as f64 * (1u64 << 24) as f64) as $t;
                let factor = 1.0 / (1u64 << <$t>::MANTISSA_DIGITS) as $t;
                let small = |x: Self, limit: Self| x.abs() < limit;
                let unsure = small(a_s, RESOLVED)
                    | small(a_d, RESOLVED)
                    | small(b_s, RESOLVED)
                    | small(b_d, RESOLVED)
                    | small(det, factor)
                    | small(t, factor);
                if unsure && !prepared_resolved(edges, s, d, det, t, [a_s, a_d, b_s, b_d]) {
                    return None;
                }
                // ... and, on a sliver, if the weight of v0 is beyond its rounding bound: from
                // above first, cheap (every product is at most |e|₁ times the largest
                // component).
                if !sliver {
                    return Some([alpha, beta]);
                }
                let l1 = |v: Vec3<Self>| v.x.abs() + v.y.abs() + v.z.abs();
                let rough = (l1(a) + l1(b)) * (det.abs() * s.max_abs() + t.abs() * d.max_abs());
                if w0 > 4.0 * <$t>::EPSILON * rough {
                    return Some([alpha, beta]);
                }
                // Dekker's split: 2^⌈p/2⌉ + 1.
                let split = ((1u64 << <$t>::MANTISSA_DIGITS.div_ceil(2)) + 1) as $t;
                let constants = (<$t>::EPSILON, split);
                prepared_v0_weight_decided(edges, s, d, det, t, w0, constants)
                    .then_some([alpha, beta])
            }

            #[inline]
            fn dot_resolved(a: Vec3<Self>, b: Vec3<Self>, value: Self) -> bool {
                const RESOLVED: f64 = <$t>::MIN_POSITIVE as f64 * (1u64 << 24) as f64;
                /// The rare case, out of line (inlined, it keeps the products apart and
                /// costs every query its fused multiply-adds): a tiny value is right only if
                /// no product underflowed.
                /// (Components, not vectors: in registers, nothing is stored for it.)
                #[cold]
                #[inline(never)]
                fn no_product_lost(ax: $t, ay: $t, az: $t, bx: $t, by: $t, bz: $t) -> bool {
                    let lost =
                        |x: $t, y: $t| x != 0.0 && y != 0.0 && (x * y).abs() < <$t>::MIN_POSITIVE;
                    !(lost(ax, bx) || lost(ay, by) || lost(az, bz))
                }
                value.abs() >= RESOLVED as $t || no_product_lost(a.x, a.y, a.z, b.x, b.y, b.z)
            }

            #[inline]
            fn value_resolved(v: Self) -> bool {
                const RESOLVED: f64 = <$t>::MIN_POSITIVE as f64 * (1u64 << 24) as f64;
                v.abs() >= RESOLVED as $t
            }

            #[inline]
            fn spawn_offset(scale: Self, _: Self) -> Self {
                const K: $t = if <$t>::MANTISSA_DIGITS > 24 {
                    2048.0
                } else {
                    128.0
                };
                scale * (K * <$t>::EPSILON) + K * <$t>::MIN_POSITIVE
            }

            #[inline]
            fn widened(near: Self, far: Self) -> (Self, Self) {
                // 1 ± 8ε (representable): more than the three roundings (a relative γ₃ each)
                // and the rounding of this product, which only moves it further out.
                const OUT: $t = 1.0 + 8.0 * <$t>::EPSILON;
                const IN: $t = 1.0 - 8.0 * <$t>::EPSILON;
                let near = near * if near > 0.0 { IN } else { OUT } - <$t>::MIN_POSITIVE;
                let far = far * if far > 0.0 { OUT } else { IN } + <$t>::MIN_POSITIVE;
                (near, far)
            }

            fn scale_pow2(self, k: i32) -> Self {
                // 2^a · 2^b with |a|, |b| ≤ half the exponent range: each a normal power.
                let pow2 = |e: i32| -> Self {
                    let bias = <$t>::MAX_EXP - 1;
                    let e = e.clamp(<$t>::MIN_EXP - 1, bias);
                    <$t>::from_bits(((e + bias) as $bits) << (<$t>::MANTISSA_DIGITS - 1))
                };
                let a = k / 2;
                self * pow2(a) * pow2(k - a)
            }

            fn unit_exponent(values: &[Self]) -> i32 {
                let largest = values.iter().fold(0.0, |m: Self, x| m.max(x.abs()));
                if !(largest > 0.0 && largest.is_finite()) {
                    return 0;
                }
                // Below MIN_POSITIVE, the bits' exponent field is zero: scale up first.
                let (x, extra) = if largest < <$t>::MIN_POSITIVE {
                    (
                        largest.scale_pow2(<$t>::MANTISSA_DIGITS as i32),
                        <$t>::MANTISSA_DIGITS as i32,
                    )
                } else {
                    (largest, 0)
                };
                let field = (x.to_bits() >> (<$t>::MANTISSA_DIGITS - 1)) as i32;
                (<$t>::MAX_EXP - 1) - field + extra
            }

            #[inline]
            fn discriminant_lost(a: Self, r2: Self) -> bool {
                // Both at least √(2²⁴·MIN_POSITIVE) = 2^((24 + MIN_EXP − 1)/2), the common
                // case: so is their product.
                const EXPONENT: i32 = (24 + <$t>::MIN_EXP - 1) / 2 + <$t>::MAX_EXP - 1;
                const HALF: $t =
                    <$t>::from_bits((EXPONENT as $bits) << (<$t>::MANTISSA_DIGITS - 1));
                if a >= HALF && r2 >= HALF {
                    return false;
                }
                !(Self::value_resolved(a) & Self::value_resolved(r2) & Self::value_resolved(a * r2))
            }

            #[inline]
            fn roots_apart(disc: Self, scale: Self) -> bool {
                disc >= scale * (128.0 * <$t>::EPSILON)
            }

            #[inline]
            fn sphere_resolved(f: Vec3<Self>, d: Vec3<Self>, [r2, a, b, c]: [Self; 4]) -> bool {
                // f·f is c + r², near enough for a threshold.
                Self::value_resolved(a) & Self::value_resolved(r2) & Self::value_resolved(a * r2)
                    && Self::dot_resolved(f, d, b)
                    && Self::dot_resolved(f, f, c + r2)
            }

            #[inline]
            fn dot21_resolved(a: Vec3<Self>, b: Vec3<Self>, value: Self) -> bool {
                Self::dot_resolved(a, b, value)
            }

            #[inline]
            fn quotient_resolved(t: Self, zero_numerator: bool) -> bool {
                t.abs() >= Self::MIN_POSITIVE || (t == 0.0 && zero_numerator)
            }

            #[inline]
            fn dot_rounded(a: Vec3<Self>, b: Vec3<Self>) -> Self {
                a.dot(b)
            }
        }
    };
}

/// Whether no digit of a prepared triangle's weight numerators was lost to underflow: its
/// `dots` (`a·s`, `a·d`, `b·s`, `b·d`) [`Scalar::dot_resolved`], and their products with `det`
/// and `t` zero or normal. Cold: a tiny value somewhere.
#[cfg(feature = "libm")]
#[cold]
#[inline(never)]
fn prepared_resolved<T: Scalar<E1 = T, E2 = T, E3 = T>>(
    [a, b]: [Vec3<T>; 2],
    s: Vec3<T>,
    d: Vec3<T>,
    det: T,
    t: T,
    [a_s, a_d, b_s, b_d]: [T; 4],
) -> bool {
    let kept = |x: T| x == T::ZERO || x.abs() >= T::MIN_POSITIVE;
    T::dot_resolved(a, s, a_s)
        && T::dot_resolved(a, d, a_d)
        && T::dot_resolved(b, s, b_s)
        && T::dot_resolved(b, d, b_d)
        && kept(det * a_s)
        && kept(t * a_d)
        && kept(det * b_s)
        && kept(t * b_d)
}

/// Whether a prepared triangle's weight of `v0`, `w0 = det − α − β`, within the rough bound of
/// its rounding, is decided: its rounding bound `4ε·Σ(|det|·Σ|eᵢsᵢ| + |t|·Σ|eᵢdᵢ|)` (over both
/// edge normals `e`: their storage and the sums) within the smallest band, `16ε·|s|·|a + b|`
/// in weights (the band is relative to a length of at least `|s|`; `v0`'s height is
/// `1/|a + b|`), or else the weight formed again in twice the type's precision positive beyond
/// the storage alone. In the type itself (no wider type's code in the firmware); a bound that
/// overflows decides nothing, a miss. Cold: a weight that close to zero, or a sliver seen from
/// far away.
#[cfg(feature = "libm")]
#[cold]
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn prepared_v0_weight_decided<T: Arithmetic>(
    [a, b]: [Vec3<T>; 2],
    s: Vec3<T>,
    d: Vec3<T>,
    det: T,
    t: T,
    w0: T,
    (epsilon, split): (T, T),
) -> bool {
    let l1 = |e: Vec3<T>, v: Vec3<T>| (e.x * v.x).abs() + (e.y * v.y).abs() + (e.z * v.z).abs();
    let terms = det.abs() * (l1(a, s) + l1(b, s)) + t.abs() * (l1(a, d) + l1(b, d));
    let four = T::from_f64(4.0);
    let bound = four * epsilon * terms;
    let band = four * four * epsilon * det.abs() * s.max_abs() * (a + b).max_abs();
    w0 > bound || bound <= band || v0_weight_positive([a, b], s, d, t / det, (epsilon, split))
}

/// The weight of `v0` of a prepared triangle, `1 − a·p − b·p` at `p = s + t·d` (`t` the
/// quotient), formed again from the stored edge normals `a`, `b` in twice the type's precision
/// (Dekker's exact products by splitting at `split = 2^⌈p/2⌉ + 1`, and exact sums): whether it
/// is positive beyond their storage's rounding, half a unit in the last place (`ε/2`) of each
/// component of `a` and `b`, against which the sums' own rounding is negligible.
#[cfg(feature = "libm")]
fn v0_weight_positive<T: Arithmetic>(
    [a, b]: [Vec3<T>; 2],
    s: Vec3<T>,
    d: Vec3<T>,
    t: T,
    (epsilon, split): (T, T),
) -> bool {
    // (sum, error) and (product, error), exactly (Knuth; Dekker).
    let two_sum = |x: T, y: T| {
        let sum = x + y;
        let z = sum - x;
        (sum, (x - (sum - z)) + (y - z))
    };
    let halves = |x: T| {
        let c = split * x;
        let high = c - (c - x);
        (high, x - high)
    };
    let two_product = |x: T, y: T| {
        let product = x * y;
        let ((xh, xl), (yh, yl)) = (halves(x), halves(y));
        (
            product,
            xl * yl - (((product - xh * yh) - xl * yh) - xh * yl),
        )
    };
    // p = s + t·d as (high, low) per component.
    let component = |s: T, d: T| {
        let (td, td_error) = two_product(t, d);
        let (high, error) = two_sum(s, td);
        (high, error + td_error)
    };
    let p = [
        component(s.x, d.x),
        component(s.y, d.y),
        component(s.z, d.z),
    ];
    // 1 − a·p − b·p, accumulated in twice the type's precision.
    let (mut high, mut low) = (T::ONE, T::ZERO);
    let mut magnitude = T::ZERO;
    for e in [a, b] {
        for (e, &(p_high, p_low)) in [e.x, e.y, e.z].into_iter().zip(&p) {
            let (product, error) = two_product(-e, p_high);
            let (sum, sum_error) = two_sum(high, product);
            high = sum;
            low = low + sum_error + error - e * p_low;
            magnitude = magnitude + (e * p_high).abs();
        }
    }
    high + low > T::from_f64(0.6) * epsilon * magnitude
}

#[cfg(feature = "libm")]
impl_float!(f32, u32, crate::sqrt::sqrt_f32, difference_of_products_f32);
#[cfg(feature = "libm")]
impl_float!(f64, u64, libm::sqrt, difference_of_products_f64);

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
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
