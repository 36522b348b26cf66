//! Ray–plane intersection.
//!
//! # Method
//!
//! The plane is [the lecture](crate#the-lecture)'s implicit form `n·X + d = 0`, `n = (a, b, c)`. Substituting
//! `R(t) = O + tD` gives `t = −(n·O + d) / (n·D)`. The normal need not be unit length: the
//! quotient does not depend on its scale.
//!
//! A ray parallel to the plane (`n·D = 0`) never meets it, even if it lies in it: that is a
//! miss, decided before any division. So is `|n·D|` below
//! [`MIN_POSITIVE`](crate::Exact::MIN_POSITIVE), where the quotient would have lost its
//! precision.
//!
//! The [disc](crate::disc) runs on the same steps, with its own numerator `n·(C − O)`.
//!
//! # Exit order
//!
//! 0. Floats, the common case: where `n·D` and `n·O + d` are both
//!    [moderate](crate::Exact::moderate) (within `2^±60` for `f32`, `2^±480` for `f64`),
//!    every check of steps 1 to 5 but the point's passes by itself, so the query is decided
//!    by one division, the interval test on the rounded `t` and the point's finiteness (the
//!    same answer the careful path gives there). Every other query takes steps 1 to 6.
//! 1. `|n·D|` below `MIN_POSITIVE` (parallel, zero direction, zero normal, `NaN`) or not
//!    finite (overflow, or `n` or `D` not finite): miss.
//! 2. With `s = sign(n·D)`: `s·num < |n·D|·t_min` or `s·num > |n·D|·t_max`, `num = −(n·O + d)`:
//!    the hit is outside the interval, miss. Division-free. Fixed point decides exactly on the
//!    quotient rounded to the nearest step, the `t` it reports (so a hit at `T` is a hit on
//!    `[T, T]`; its band at the interval's ends is half a step of `t`), then tests the normal
//!    and offset for its invalid value (computing with it is safe: any normal's products fit),
//!    so a miss does not pay for that test.
//! 3. Fixed point, `any_hit` only: if the bit lengths of `num`, `|n·D|` and `D` prove the point
//!    in range ([`Scalar::lands_in_range2`]), a hit, without
//!    a division (`t` rounded stays in the interval, whose ends are representable).
//! 4. Floats: a dot product that lost digits to underflow (`|value|` below `2²⁴·MIN_POSITIVE`
//!    with a product of non-zero factors below `MIN_POSITIVE`, [`Scalar::dot_resolved`]): miss.
//! 5. One division gives `t`; `t` rounded outside the interval (floats decide on the rounded
//!    `t`: the division-free test of step 2 is widened by four units in the last place, so
//!    a hit at `T` is a hit on `[T, T]`), a float `t` that underflows, or a point `O + tD`
//!    that overflows: miss.
//! 6. `closest_hit` only: the unit normal (a square root).
//!
//! `front_face` is `n·D < 0`: the ray comes from the side `n` points to.
//!
//! # Error bound
//!
//! Measured by `tests/plane.rs` against [`reference::ray_plane`](crate::reference::ray_plane) on 500,000
//! cases per type (uniform, grazing: down to the type's precision from parallel, origins on the
//! plane, far: 10 to 10⁴ units out, scaled), in the relative units of [`ErrorBound`](crate::ErrorBound):
//!
//! | type | band | t | normal |
//! |------|------|---|--------|
//! | f32 | 16ε | 2ε | 2ε |
//! | f64 | 16ε | 2ε | 2ε |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured in `f32` and `f64` are in the README's
//! accuracy table, which `.ci/accuracy-table` writes from this test's output.
//!
//! # Domain
//!
//! Floats: `n·D` normal and finite (each of its products finite), `n·O`, `d` and `n·O + d`
//! finite, `n·D` and `n·O + d` formed without a product lost to underflow (or of a magnitude
//! where such a loss is below their rounding, step 4), a `t` that is normal or zero, and a
//! finite `t·D` and point `O + tD`. Outside it the query is a miss, never a wrong hit:
//! `tests/extreme.rs` (10⁶ `f32` cases across the whole exponent range, 10⁶ `f64` cases scaled
//! across it) finds no wrong hit and no wrong miss inside it (its predicate keeps a factor of
//! two from `MIN_POSITIVE` and sixteen from `MAX`). Fixed point: origin and direction within
//! [`Scalar::DOMAIN`], normal, offset and interval valid; none there either, over 10⁶ cases
//! per type across the whole bit range.

use crate::error::{InputError, in_domain, nonzero_in_domain};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::shape::Shape;
use crate::vec3::Vec3;

/// The plane `normal · X + offset = 0`, i.e. `ax + by + cz + d = 0`.
///
/// ```
/// use isect::{Interval, Plane, Ray, Shape, Vec3};
///
/// // The floor y = -1, seen from above: 0x + 1y + 0z + 1 = 0.
/// static FLOOR: Plane<f32> = Plane::new(Vec3::new(0.0, 1.0, 0.0), 1.0);
///
/// let ray = Ray::new(Vec3::new(0.0, 2.0, 0.0), Vec3::new(0.0, -0.5, 0.5));
/// let hit = FLOOR.closest_hit(&ray, Interval::FORWARD).unwrap();
/// assert_eq!(hit.t, 6.0);
/// assert_eq!(hit.point, Vec3::new(0.0, -1.0, 3.0));
/// assert!(hit.front_face);
///
/// // Parallel rays miss, with no division by zero.
/// let level = Ray::new(Vec3::ZERO, Vec3::new(1.0, 0.0, 0.0));
/// assert!(!FLOOR.any_hit(&level, Interval::FORWARD));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Plane<S> {
    /// `(a, b, c)`: the side it points to is the front. Any non-zero length.
    pub normal: Vec3<S>,
    /// `d`.
    pub offset: S,
}

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(shape Plane, "plane",
    f32: [16.0, 2.0, 2.0, 0.0], f64: [16.0, 2.0, 2.0, 0.0], Q16: [2.0, 1.0, 2.0, 0.0], Q24: [2.0, 1.0, 2.0, 0.0]);

impl<S> Plane<S> {
    /// The plane `normal · X + offset = 0`.
    ///
    /// ```
    /// use isect::{Plane, Vec3};
    ///
    /// // y = 2, facing up: 0·x + 1·y + 0·z − 2 = 0.
    /// const SHELF: Plane<f32> = Plane::new(Vec3::new(0.0, 1.0, 0.0), -2.0);
    /// assert_eq!(SHELF.offset, -2.0);
    /// ```
    #[inline]
    pub const fn new(normal: Vec3<S>, offset: S) -> Self {
        Self { normal, offset }
    }
}

impl<S: Scalar> Plane<S> {
    /// The plane `normal · X + offset = 0`, checked: finite values within
    /// [`Scalar::DOMAIN`] and a non-zero normal.
    ///
    /// ```
    /// use isect::{InputError, Plane, Vec3};
    ///
    /// assert_eq!(Plane::try_new(Vec3::ZERO, 1.0f32), Err(InputError::Zero));
    /// assert!(Plane::try_new(Vec3::new(0.0f32, 0.0, 2.0), 1.0).is_ok());
    /// ```
    pub fn try_new(normal: Vec3<S>, offset: S) -> Result<Self, InputError> {
        Ok(Self::new(nonzero_in_domain(normal)?, in_domain(offset)?))
    }

    /// The plane through `point` whose front side `normal` points to.
    ///
    /// ```
    /// use isect::{Plane, Vec3};
    ///
    /// let p = Plane::from_point_normal(Vec3::new(0.0f32, 0.0, 5.0), Vec3::new(0.0, 0.0, -2.0));
    /// assert_eq!(p, Plane::new(Vec3::new(0.0, 0.0, -2.0), 10.0));
    /// ```
    #[inline]
    pub fn from_point_normal(point: Vec3<S>, normal: Vec3<S>) -> Self {
        Self::new(normal, -S::dot_rounded(normal, point))
    }
}

/// What the plane and the other flat shapes (the [disc](crate::disc)) share: a normal, and the
/// numerator `−(n·O + d)` of `t = num / (n·D)`, formed each shape's own way. The query's steps
/// are written once, below, for any of them.
pub(crate) trait Flat<S: Scalar> {
    /// The normal, any non-zero length.
    fn normal(&self) -> Vec3<S>;
    /// `−(n·O + d)` for the ray's origin `o`, exactly in fixed point.
    fn numerator(&self, o: Vec3<S>) -> S::E2;
    /// Floats: whether [`Flat::numerator`]'s value `num` kept its digits
    /// ([`Scalar::dot_resolved`]); fixed point: always.
    fn numerator_resolved(&self, o: Vec3<S>, num: S::E2) -> bool;
    /// Fixed point: zero if the shape's values are in its domain (tested once a crossing is
    /// found, since any values' products fit).
    fn outside(&self) -> u32;
}

impl<S: Scalar> Flat<S> for Plane<S> {
    #[inline(always)]
    fn normal(&self) -> Vec3<S> {
        self.normal
    }

    #[inline(always)]
    fn numerator(&self, o: Vec3<S>) -> S::E2 {
        -(self.normal.exact().dot(o.exact()) + self.offset.exact().into())
    }

    #[inline(always)]
    fn numerator_resolved(&self, o: Vec3<S>, num: S::E2) -> bool {
        S::dot_resolved(self.normal.exact(), o.exact(), num)
    }

    #[inline(always)]
    fn outside(&self) -> u32 {
        let normal = self.normal;
        normal.x.outside_range()
            | normal.y.outside_range()
            | normal.z.outside_range()
            | self.offset.outside_range()
    }
}

/// `(t·den, den, front_face)` of a crossing inside the interval, with `den` positive.
/// Division-free.
#[inline(always)]
pub(crate) fn crossing<S: Scalar>(
    flat: &impl Flat<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Option<(S::E2, S::E2, bool)> {
    if !ray.admitted(interval) {
        return None;
    }
    // Any normal and offset: their products with in-domain values fit (see the domain),
    // even fixed point's invalid value, so its test waits for a crossing (misses skip it).
    // A normal or direction that is not finite makes `denom` not finite (∞·0 is `NaN`),
    // which the test on `den` rejects.
    let n = flat.normal().exact();
    let denom: S::E2 = n.dot(ray.direction.exact());
    let num = flat.numerator(ray.origin);
    let front_face = denom < S::E2::ZERO;
    let (num, den) = (num.negate_if(front_face), denom.negate_if(front_face));
    if !den.is_positive_normal() {
        return None;
    }
    if !S::ratio_within2(num, den, interval) {
        return None;
    }
    // Both dot products within their band (floats: no digits lost to underflow).
    let resolved =
        S::dot_resolved(n, ray.direction.exact(), den) && flat.numerator_resolved(ray.origin, num);
    (flat.outside() == 0 && resolved).then_some((num, den, front_face))
}

/// The hit's `(t, point, front_face)`, if any: [`moderate`] or [`careful`].
#[inline(always)]
pub(crate) fn solve<S: Scalar>(
    flat: &impl Flat<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Option<(S, Vec3<S>, bool)> {
    match moderate(flat, ray, interval) {
        Some(decided) => decided,
        None => careful(flat, ray, interval),
    }
}

/// Steps 1 to 5 for every query (fixed point's only path), or for a float query the
/// moderate path left.
#[inline(always)]
fn careful<S: Scalar>(
    flat: &impl Flat<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Option<(S, Vec3<S>, bool)> {
    let crossing = crossing(flat, ray, interval)?;
    at(crossing, ray, interval)
}

/// Floats, the common case (step 0): `n·D` and `n·O + d` both
/// [moderate](Exact::moderate), where every check of the careful path passes by itself
/// but the point's. Decided here with one division; `None` sends the query on to the
/// careful path (always, in fixed point).
#[inline(always)]
fn moderate<S: Scalar>(
    flat: &impl Flat<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Option<Option<(S, Vec3<S>, bool)>> {
    if S::EXACT_HITS {
        // Fixed point: its products are formed only inside the domain (step 1).
        return None;
    }
    let n = flat.normal().exact();
    let denom: S::E2 = n.dot(ray.direction.exact());
    let num = flat.numerator(ray.origin);
    if !Exact::moderate(denom, num, num) {
        return None;
    }
    // Behind the origin, `t < 0 ≤ t_min`, is decided before dividing: a soft-float
    // division costs more than the whole query otherwise.
    // (Both moderate: their product is normal, with the sign of `t`.)
    if num * denom < S::E4::ZERO && interval.min >= S::ZERO {
        return Some(None);
    }
    let t = S::ratio2(num, denom);
    let point = ray.at_exact(t);
    let hit = interval.contains(t) && point.is_finite();
    Some(hit.then_some((t, point, denom < S::E2::ZERO)))
}

/// The hit of a [`crossing`]: its one division.
#[inline(always)]
pub(crate) fn at<S: Scalar>(
    (num, den, front_face): (S::E2, S::E2, bool),
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Option<(S, Vec3<S>, bool)> {
    let t = S::ratio2(num, den);
    let point = ray.at_exact(t);
    let resolved = S::quotient_resolved(t, num == S::E2::ZERO);
    (interval.contains(t) && t.is_finite() && point.is_finite() && resolved)
        .then_some((t, point, front_face))
}

impl<S: Scalar> Plane<S> {
    /// The [`Hit`] of `(t, point, front_face)`.
    #[inline(always)]
    fn hit_at(&self, (t, point, front_face): (S, Vec3<S>, bool)) -> Option<Hit<S>> {
        Some(Hit {
            t,
            point,
            // A finite normal with |n·D| > 0 is non-zero, so this always succeeds.
            normal: S::unit2(self.normal.exact().lift())?,
            front_face,
            barycentric: None,
        })
    }
}

impl<S: Scalar> Shape<S> for Plane<S> {
    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        solve(self, ray, interval).and_then(|found| self.hit_at(found))
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        match moderate(self, ray, interval) {
            Some(decided) => decided.is_some(),
            None => careful_any_hit(self, ray, interval),
        }
    }
}

/// `any_hit` by steps 1 to 5.
#[inline(always)]
fn careful_any_hit<S: Scalar>(flat: &impl Flat<S>, ray: &Ray<S>, interval: Interval<S>) -> bool {
    // `t` rounded stays in the interval (its ends are representable), so only the point
    // can fail; where it surely fits, `closest_hit` hits without this dividing.
    let Some(crossing) = crossing(flat, ray, interval) else {
        return false;
    };
    let (num, den, _) = crossing;
    S::lands_in_range2(num, den, ray.direction.exact()) || at(crossing, ray, interval).is_some()
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::testing::{NON_FINITE, poisoned, query, ray};

    /// z = 2, facing +z, with a deliberately non-unit normal.
    const PLANE: Plane<f64> = Plane::new(Vec3::new(0.0, 0.0, 4.0), -8.0);

    /// The moderate path and the careful one give the same bits where both apply: a plane
    /// and origin scaled by 2^k (exactly) out of the moderate range report `t·2^k`; a ray
    /// pointing away misses on both.
    #[test]
    fn moderate_and_careful_paths_agree_across_the_boundary() {
        let pow2 = |k: i32| 2f32.powi(k);
        let at = |k: i32, direction: [f32; 3]| {
            let plane = Plane::new(Vec3::new(0.3f32, 1.0, -0.2), -2.0 * pow2(k));
            let ray = Ray::new(Vec3::new(0.5, -1.0, 0.25) * pow2(k), Vec3::from(direction));
            plane.closest_hit(&ray, Interval::FORWARD)
        };
        let unscaled = at(0, [0.1, 0.9, 0.3]).unwrap();
        // n·O + d at 2^±62 and beyond is outside the moderate range.
        for k in [-70, -61, -59, 59, 61, 70] {
            let hit = at(k, [0.1, 0.9, 0.3]).unwrap();
            assert_eq!(hit.t, unscaled.t * pow2(k), "k = {k}");
            assert_eq!(hit.point, unscaled.point * pow2(k), "k = {k}");
            assert_eq!(hit.normal, unscaled.normal);
            assert_eq!(at(k, [0.1, -0.9, 0.3]), None, "k = {k}");
        }
    }

    #[test]
    fn hits_from_both_sides_with_a_unit_normal() {
        let down = query(
            &PLANE,
            &ray([1.0, 1.0, 5.0], [0.0, 0.0, -3.0]),
            Interval::FORWARD,
        )
        .unwrap();
        assert_eq!((down.t, down.front_face), (1.0, true));
        assert_eq!(down.point, Vec3::new(1.0, 1.0, 2.0));
        assert_eq!(down.normal, Vec3::new(0.0, 0.0, 1.0));
        let up = query(
            &PLANE,
            &ray([0.0, 0.0, 0.0], [0.0, 1.0, 0.5]),
            Interval::FORWARD,
        )
        .unwrap();
        assert_eq!((up.t, up.front_face), (4.0, false));
        assert_eq!(up.normal, Vec3::new(0.0, 0.0, 1.0));
    }

    #[test]
    fn parallel_rays_miss_even_in_the_plane() {
        for o in [[0.0, 0.0, 2.0], [0.0, 0.0, 0.0]] {
            assert_eq!(
                query(&PLANE, &ray(o, [1.0, 1.0, 0.0]), Interval::FORWARD),
                None
            );
        }
        let zero_normal = Plane::new(Vec3::ZERO, 1.0);
        assert_eq!(
            query(
                &zero_normal,
                &ray([0.0; 3], [0.0, 0.0, 1.0]),
                Interval::FORWARD
            ),
            None
        );
        let zero_dir = ray([0.0; 3], [0.0; 3]);
        assert_eq!(query(&PLANE, &zero_dir, Interval::new(-1.0, 1.0)), None);
    }

    #[test]
    fn origin_on_the_plane_and_interval_ends() {
        let on = ray([0.0, 0.0, 2.0], [0.0, 0.0, -1.0]);
        assert_eq!(
            query(&PLANE, &on, Interval::FORWARD).map(|h| h.t),
            Some(0.0)
        );
        assert_eq!(query(&PLANE, &on, Interval::new(1e-9, 1.0)), None);
        let r = ray([0.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(
            query(&PLANE, &r, Interval::new(3.0, 3.0)).map(|h| h.t),
            Some(3.0)
        );
        assert_eq!(query(&PLANE, &r, Interval::new(0.0, 2.999)), None);
        assert_eq!(query(&PLANE, &r, Interval::new(3.001, 9.0)), None);
        let behind = ray([0.0, 0.0, 5.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&PLANE, &behind, Interval::FORWARD), None);
        assert_eq!(
            query(&PLANE, &behind, Interval::new(-5.0, 0.0)).map(|h| h.t),
            Some(-3.0)
        );
    }

    #[test]
    fn far_hits_whose_point_overflows_miss() {
        let floor = Plane::new(Vec3::new(0.0f32, 1.0, 0.0), 0.0);
        // Meets the plane at t = 1e30, where t·D overflows f32.
        let r = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::new(1e10, -1e-30, 0.0));
        assert_eq!(query(&floor, &r, Interval::FORWARD), None);
        // t itself overflows.
        let r = Ray::new(Vec3::new(0.0, 1e30, 0.0), Vec3::new(1.0, -1e-30, 0.0));
        assert_eq!(query(&floor, &r, Interval::FORWARD), None);
    }

    /// The fixed-point `any_hit` shortcut answers only where `closest_hit` hits: a far hit whose
    /// point leaves Q16's range misses in both, a near one hits in both, and so does one just
    /// inside the range, where the bit lengths cannot decide and `any_hit` divides.
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_any_hit_agrees_where_the_point_leaves_the_range() {
        use crate::fixed_point::Q16;
        let q = Q16::from_int;
        let floor = Plane::new(Vec3::new(q(0), q(1), q(0)), q(0));
        let step = Q16::from_bits(1);
        for (x, y, expected) in [
            (q(8000), step, false), // t = 65536: outside the interval's range
            (q(8000), Q16::from_bits(1 << 10), false), // t = 64, point x = 512,000: overflows
            (q(100), Q16::from_bits(1 << 10), true), // t = 64, x = 6,400
            (q(500), Q16::from_bits(1 << 10), true), // x = 32,000: in range, but unsure
            (q(1), q(1), true),
        ] {
            let r = Ray::new(Vec3::new(q(0), q(1), q(0)), Vec3::new(x, -y, q(0)));
            let hit = floor.closest_hit(&r, Interval::FORWARD);
            assert_eq!(hit.is_some(), expected, "{x:?} {y:?}");
            assert_eq!(
                floor.any_hit(&r, Interval::FORWARD),
                expected,
                "{x:?} {y:?}"
            );
        }
    }

    #[test]
    fn overflowing_denominators_miss() {
        // n·D = 1e400 overflows: without the check, t = num/∞ = 0 would be a false hit.
        let p = Plane::new(Vec3::new(1e200, 0.0, 0.0), -1e200);
        let r = ray([3.0, 0.0, 0.0], [-1e200, 0.0, 0.0]);
        assert_eq!(query(&p, &r, Interval::new(-1.0, 1.0)), None);
    }

    #[test]
    fn from_point_normal_matches_the_implicit_form() {
        let p = Plane::from_point_normal(Vec3::new(3.0, -1.0, 2.0), Vec3::new(0.0, 0.0, 4.0));
        assert_eq!(p, PLANE);
    }

    #[test]
    fn non_finite_fields_miss() {
        let good = ray([1.0, 1.0, 5.0], [0.0, 0.0, -1.0]);
        let wide = Interval::new(-f64::INFINITY, f64::INFINITY);
        for o in poisoned(good.origin) {
            assert_eq!(query(&PLANE, &Ray::new(o, good.direction), wide), None);
        }
        for d in poisoned(good.direction) {
            assert_eq!(query(&PLANE, &Ray::new(good.origin, d), wide), None);
        }
        for n in poisoned(PLANE.normal) {
            assert_eq!(query(&Plane::new(n, -8.0), &good, wide), None);
        }
        for b in NON_FINITE {
            assert_eq!(query(&Plane::new(PLANE.normal, b), &good, wide), None);
            let from_b = query(&PLANE, &good, Interval::new(b, 10.0));
            assert_eq!(from_b.is_some(), b == f64::NEG_INFINITY);
            let to_b = query(&PLANE, &good, Interval::new(0.0, b));
            assert_eq!(to_b.is_some(), b == f64::INFINITY);
        }
    }

    /// Fixed point tests an invalid normal or offset only once a crossing is found: it must
    /// still never hit.
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_invalid_normal_or_offset_never_hits() {
        use crate::fixed_point::Q16;
        let q = Q16::from_int;
        let ray = Ray::new(Vec3::new(q(0), q(5), q(0)), Vec3::new(q(0), q(-1), q(0)));
        let good = Plane::new(Vec3::new(q(0), q(1), q(0)), q(0));
        assert_eq!(
            good.closest_hit(&ray, Interval::FORWARD).map(|h| h.t),
            Some(q(5))
        );
        let bad = Q16::INVALID;
        for plane in [
            Plane::new(Vec3::new(bad, q(1), q(0)), q(0)),
            Plane::new(Vec3::new(q(0), bad, q(0)), q(0)),
            Plane::new(Vec3::new(q(0), q(1), bad), q(0)),
            Plane::new(Vec3::new(q(0), q(1), q(0)), bad),
        ] {
            assert_eq!(
                plane.closest_hit(&ray, Interval::FORWARD),
                None,
                "{plane:?}"
            );
            assert!(!plane.any_hit(&ray, Interval::FORWARD), "{plane:?}");
        }
    }
}
