//! Axis-aligned bounding boxes and the ray–box slab test.
//!
//! # Method
//!
//! The slab method of T. L. Kay and J. T. Kajiya, "Ray Tracing Complex Scenes", *SIGGRAPH*
//! 1986: the ray is inside the box for the `t` where it is inside all three slabs
//! `min_i ≤ O_i + t·D_i ≤ max_i`, an interval per axis whose intersection with the query's is
//! the answer. Floats compute each slab's ends with the ray's inverse direction, the near bound
//! picked by the direction's sign as in A. Williams, S. Barrus, R. K. Morley and P. Shirley, "An
//! Efficient and Robust Ray–Box Intersection Algorithm", *Journal of Graphics Tools* 10(1),
//! 2005, so that a zero component (an infinite inverse) needs no branch. Then, following
//! T. Ize, "Robust BVH Ray Traversal", *JCGT* 2(2), 2013, they widen the intersection by more
//! than its rounding ([`Scalar::widened`]). Fixed point compares the slab ends exactly, by
//! cross-multiplication: `n_i/|D_i| ≤ f_j/|D_j|` as `n_i·|D_j| ≤ f_j·|D_i|`, in products of
//! degree two ([`Scalar::E2`]), with no division.
//!
//! # Exit order
//!
//! None: the three axes and the interval are combined without a branch, and the answer is one
//! comparison.
//!
//! # Guarantee and domain
//!
//! Floats are *conservative*: whenever the exact ray segment over the interval meets the
//! closed box, [`Aabb::hits`] is `true`, for every bit pattern. That covers zero and
//! subnormal direction components, a ray lying in a face's plane, boxes and rays at any scale,
//! infinite boxes, and differences and products that overflow (an overflow only moves a slab
//! end outward). A `NaN` in the ray or box imposes nothing, so the test is `true`. It may also
//! say `true` for a ray that misses the box by less than about `8ε` of the distances along the
//! ray (the widening), or that is nearly parallel to a slab whose inverse direction overflows
//! (such a slab is not tested).
//!
//! Fixed point is *exact* when the ray, the interval and the box are within the domain
//! ([`Scalar::DOMAIN`]), and `true` otherwise.
//!
//! # Error bound
//!
//! Measured by `tests/aabb.rs` against
//! [`reference::ray_box`](crate::reference::ray_box) (exact decisions, on dyadic
//! rationals) on boxes and rays from `2^-140` to `2^120` in `f32`, `2^-1000` to `2^1000` in
//! `f64`, and the fixed-point domains. That test's output gives the figures:
//! - floats: no exact hit is missed;
//! - fixed point: no answer differs from the exact one.

use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::vec3::Vec3;

/// An axis-aligned box, `min ≤ p ≤ max` on every axis (closed).
///
/// ```
/// use isect::aabb::{Aabb, SlabRay};
/// use isect::{Interval, Ray, Vec3};
///
/// let unit = Aabb::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 1.0, 1.0));
/// let ray = SlabRay::new(&Ray::new(Vec3::new(0.5, 0.5, 5.0), Vec3::new(0.0, 0.0, -1.0)));
/// assert!(unit.hits(&ray, Interval::FORWARD));
/// assert!(!unit.hits(&ray, Interval::new(0.0, 3.9)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Aabb<S> {
    /// The corner with the smallest coordinates.
    pub min: Vec3<S>,
    /// The corner with the largest coordinates.
    pub max: Vec3<S>,
}

impl<S: Scalar> Aabb<S> {
    /// The box from corner `min` to corner `max` (empty if `min` exceeds `max` on an axis).
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::aabb::Aabb;
    ///
    /// const ROOM: Aabb<f32> = Aabb::new(Vec3::new(-2.0, 0.0, -3.0), Vec3::new(2.0, 2.5, 3.0));
    /// assert!(ROOM.contains(Vec3::new(0.0, 1.0, 0.0)));
    /// ```
    #[inline]
    pub const fn new(min: Vec3<S>, max: Vec3<S>) -> Self {
        Self { min, max }
    }

    /// The empty box, which [`Aabb::include`] and [`Aabb::union`] grow from: `min` at the
    /// largest value, `max` at its negation.
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::aabb::Aabb;
    ///
    /// let empty = Aabb::<f32>::empty();
    /// assert!(empty.is_empty() && !empty.contains(Vec3::ZERO));
    /// assert_eq!(empty.include(Vec3::ZERO), Aabb::new(Vec3::ZERO, Vec3::ZERO));
    /// ```
    #[inline]
    #[must_use]
    pub fn empty() -> Self {
        let (far, near) = (S::INFINITY, -S::INFINITY);
        Self::new(Vec3::new(far, far, far), Vec3::new(near, near, near))
    }

    /// All of space: `min` at the negated largest value, `max` at the largest.
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::aabb::Aabb;
    ///
    /// assert!(Aabb::<f32>::everything().contains(Vec3::new(1e38, -1e38, 0.0)));
    /// ```
    #[inline]
    #[must_use]
    pub fn everything() -> Self {
        Self::empty().into_inverted()
    }

    /// `min` and `max` swapped.
    #[inline]
    fn into_inverted(self) -> Self {
        Self::new(self.max, self.min)
    }

    /// This box with each axis's ends moved outward by more than one rounding
    /// ([`Scalar::widened`]; fixed point: unchanged): for a box whose corners were computed.
    #[inline]
    pub(crate) fn rounded_outward(self) -> Self {
        let (ax, bx) = S::widened(self.min.x, self.max.x);
        let (ay, by) = S::widened(self.min.y, self.max.y);
        let (az, bz) = S::widened(self.min.z, self.max.z);
        Self::new(Vec3::new(ax, ay, az), Vec3::new(bx, by, bz))
    }

    /// The smallest box holding every point of `points` ([`Aabb::empty`] for none).
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::aabb::Aabb;
    ///
    /// let b = Aabb::from_points(&[Vec3::new(1.0f32, -2.0, 0.0), Vec3::new(-1.0, 3.0, 0.5)]);
    /// assert_eq!(b, Aabb::new(Vec3::new(-1.0, -2.0, 0.0), Vec3::new(1.0, 3.0, 0.5)));
    /// ```
    pub fn from_points(points: &[Vec3<S>]) -> Self {
        points.iter().fold(Self::empty(), |b, &p| b.include(p))
    }

    /// This box grown to hold `point`. A `NaN` coordinate leaves its axis as it was.
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::aabb::Aabb;
    ///
    /// let b = Aabb::new(Vec3::ZERO, Vec3::ZERO).include(Vec3::new(1.0f32, -1.0, 0.0));
    /// assert_eq!(b.min, Vec3::new(0.0, -1.0, 0.0));
    /// assert_eq!(b.max, Vec3::new(1.0, 0.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn include(self, point: Vec3<S>) -> Self {
        self.union(Self::new(point, point))
    }

    /// The smallest box holding both boxes.
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::aabb::Aabb;
    ///
    /// let a = Aabb::new(Vec3::ZERO, Vec3::new(1.0f32, 1.0, 1.0));
    /// let b = Aabb::new(Vec3::new(2.0, -1.0, 0.5), Vec3::new(3.0, 0.0, 0.5));
    /// assert_eq!(a.union(b), Aabb::new(Vec3::new(0.0, -1.0, 0.0), Vec3::new(3.0, 1.0, 1.0)));
    /// ```
    #[inline]
    #[must_use]
    pub fn union(self, other: Self) -> Self {
        let lower = |a: S, b: S| if b < a { b } else { a };
        let upper = |a: S, b: S| if b > a { b } else { a };
        Self {
            min: Vec3::new(
                lower(self.min.x, other.min.x),
                lower(self.min.y, other.min.y),
                lower(self.min.z, other.min.z),
            ),
            max: Vec3::new(
                upper(self.max.x, other.max.x),
                upper(self.max.y, other.max.y),
                upper(self.max.z, other.max.z),
            ),
        }
    }

    /// `true` if no point is inside: `min` above `max` on some axis, or a `NaN` bound.
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::aabb::Aabb;
    ///
    /// assert!(Aabb::new(Vec3::new(1.0f32, 0.0, 0.0), Vec3::ZERO).is_empty());
    /// assert!(!Aabb::new(Vec3::ZERO, Vec3::<f32>::ZERO).is_empty());
    /// ```
    #[inline]
    pub fn is_empty(&self) -> bool {
        !(self.min.x <= self.max.x && self.min.y <= self.max.y && self.min.z <= self.max.z)
    }

    /// The largest magnitude of a coordinate in the box (zero for an empty box): the length
    /// scale [`Hit::spawn`](crate::Hit::spawn) asks for.
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::aabb::Aabb;
    ///
    /// let b = Aabb::new(Vec3::new(-3.0f32, 0.0, 1.0), Vec3::new(2.0, 5.0, 2.0));
    /// assert_eq!(b.reach(), 5.0);
    /// assert_eq!(Aabb::<f32>::empty().reach(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn reach(&self) -> S {
        if self.is_empty() {
            return S::ZERO;
        }
        let (a, b) = (self.min.max_abs(), self.max.max_abs());
        if b > a { b } else { a }
    }

    /// Whether `point` is inside the closed box.
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::aabb::Aabb;
    ///
    /// let b = Aabb::new(Vec3::ZERO, Vec3::new(1.0f32, 1.0, 1.0));
    /// assert!(b.contains(Vec3::new(1.0, 0.0, 0.5)));
    /// assert!(!b.contains(Vec3::new(1.0, 0.0, 1.5)));
    /// ```
    #[inline]
    #[must_use]
    pub fn contains(&self, point: Vec3<S>) -> bool {
        let inside = |lo: S, x: S, hi: S| lo <= x && x <= hi;
        inside(self.min.x, point.x, self.max.x)
            && inside(self.min.y, point.y, self.max.y)
            && inside(self.min.z, point.z, self.max.z)
    }

    /// Whether `ray` may meet the box for a `t` in `interval`: conservative for floats, exact
    /// for fixed point (module docs, *Guarantee and domain*).
    ///
    /// ```
    /// use isect::aabb::{Aabb, SlabRay};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let b = Aabb::new(Vec3::new(-1.0f32, -1.0, -1.0), Vec3::new(1.0, 1.0, 1.0));
    /// // Along the top face's plane: the closed box is met.
    /// let along = SlabRay::new(&Ray::new(Vec3::new(-5.0, 1.0, 0.0), Vec3::new(1.0, 0.0, 0.0)));
    /// assert!(b.hits(&along, Interval::FORWARD));
    /// // Parallel to it, just above: missed.
    /// let above = SlabRay::new(&Ray::new(Vec3::new(-5.0, 1.5, 0.0), Vec3::new(1.0, 0.0, 0.0)));
    /// assert!(!b.hits(&above, Interval::FORWARD));
    /// ```
    #[inline]
    #[must_use]
    pub fn hits(&self, ray: &SlabRay<S>, interval: Interval<S>) -> bool {
        self.entry(ray, interval).is_some()
    }

    /// [`Aabb::hits`], with where the ray may enter the box: for floats the widened entry `t`
    /// clamped to `interval.min` (at most the exact entry, so a hit beyond a nearer one found
    /// already is beyond it too); for fixed point `interval.min` itself.
    ///
    /// ```
    /// use isect::aabb::{Aabb, SlabRay};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let b = Aabb::new(Vec3::new(2.0f32, -1.0, -1.0), Vec3::new(3.0, 1.0, 1.0));
    /// let ray = SlabRay::new(&Ray::new(Vec3::ZERO, Vec3::new(1.0, 0.0, 0.0)));
    /// let entry = b.entry(&ray, Interval::FORWARD).unwrap();
    /// assert!(entry <= 2.0 && entry > 1.999);
    /// assert_eq!(b.entry(&ray, Interval::new(0.0, 1.0)), None);
    /// ```
    #[inline]
    #[must_use]
    pub fn entry(&self, ray: &SlabRay<S>, interval: Interval<S>) -> Option<S> {
        if S::EXACT_HITS {
            self.hits_exactly(ray, interval).then_some(interval.min)
        } else {
            self.entry_widened(ray, interval)
        }
    }

    /// The float test: slab ends by the inverse direction, `NaN` ignored, then widened.
    #[inline(always)]
    fn entry_widened(&self, ray: &SlabRay<S>, interval: Interval<S>) -> Option<S> {
        // `a` replaced by `b` only where `b` is a number beyond it: `NaN` imposes nothing.
        let later = |a: S, b: S| if b > a { b } else { a };
        let earlier = |a: S, b: S| if b < a { b } else { a };
        let (on, of, inv) = (ray.near_origin, ray.far_origin, ray.inverse);
        let slab = |lo: S, hi: S, on: S, of: S, inv: S| {
            // The near bound is the lower one when the direction is positive (Williams et al.).
            let (near, far) = if inv < S::ZERO { (hi, lo) } else { (lo, hi) };
            ((near - on) * inv, (far - of) * inv)
        };
        let (nx, fx) = slab(self.min.x, self.max.x, on.x, of.x, inv.x);
        let (ny, fy) = slab(self.min.y, self.max.y, on.y, of.y, inv.y);
        let (nz, fz) = slab(self.min.z, self.max.z, on.z, of.z, inv.z);
        let near = later(later(nx, ny), nz);
        let far = earlier(earlier(fx, fy), fz);
        let (near, far) = S::widened(near, far);
        let enter = later(interval.min, near);
        (enter <= earlier(interval.max, far)).then_some(enter)
    }

    /// The fixed-point test: every lower bound of `t` (each slab's entry, `t_min`) at most every
    /// upper bound (each slab's exit, `t_max`), compared exactly in products of degree two.
    #[inline(always)]
    fn hits_exactly(&self, ray: &SlabRay<S>, interval: Interval<S>) -> bool {
        let admitted = self.min.in_domain() & self.max.in_domain() & ray.admitted(interval);
        if !admitted {
            return true;
        }
        let zero = S::E1::ZERO;
        let (o, d) = (ray.origin.exact(), ray.direction.exact());
        let (lo, hi) = (self.min.exact() - o, self.max.exact() - o);
        // Per axis: entry and exit numerators over |D_i|, both folded by D_i's sign.
        let axis = |lo: S::E1, hi: S::E1, d: S::E1| {
            if d < zero {
                (-hi, -lo, -d)
            } else {
                (lo, hi, d)
            }
        };
        let axes = [
            axis(lo.x, hi.x, d.x),
            axis(lo.y, hi.y, d.y),
            axis(lo.z, hi.z, d.z),
        ];
        let one = S::ONE.exact();
        let (t_min, t_max) = (interval.min.exact(), interval.max.exact());
        let mut inside = t_min <= t_max;
        for &(near, far, speed) in &axes {
            if speed == zero {
                // Parallel: inside the slab for every `t`, or for none.
                inside &= near <= zero && zero <= far;
                continue;
            }
            // near/speed ≤ t_max and t_min ≤ far/speed.
            inside &= near * one <= t_max * speed && t_min * speed <= far * one;
            for &(other_near, _, other_speed) in &axes {
                if other_speed != zero {
                    // other_near/other_speed ≤ far/speed.
                    inside &= other_near * speed <= far * other_speed;
                }
            }
        }
        inside
    }
}

/// A ray prepared for many slab tests: its origin, direction and (floats) inverse direction.
///
/// ```
/// use isect::aabb::{Aabb, SlabRay};
/// use isect::{Interval, Ray, Vec3};
///
/// let ray = SlabRay::new(&Ray::new(Vec3::ZERO, Vec3::new(1.0f32, 1.0, 0.0)));
/// let boxes = [
///     Aabb::new(Vec3::new(2.0, 2.0, -1.0), Vec3::new(3.0, 3.0, 1.0)),
///     Aabb::new(Vec3::new(2.0, -3.0, -1.0), Vec3::new(3.0, -2.0, 1.0)),
/// ];
/// let met: Vec<bool> = boxes.iter().map(|b| b.hits(&ray, Interval::FORWARD)).collect();
/// assert_eq!(met, [true, false]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SlabRay<S> {
    origin: Vec3<S>,
    direction: Vec3<S>,
    /// Floats: the origin moved by the padding towards each axis's near bound, and away from
    /// its far bound (both the origin itself when not padded).
    near_origin: Vec3<S>,
    far_origin: Vec3<S>,
    /// Floats: `1/D_i`, infinite for a zero component, `NaN` (the slab not tested) where a
    /// non-zero component's inverse overflows. Fixed point: unused (zero).
    inverse: Vec3<S>,
}

impl<S: Scalar> SlabRay<S> {
    /// Prepares `ray` (one division per axis in floats, none in fixed point).
    ///
    /// ```
    /// use isect::aabb::SlabRay;
    /// use isect::{Ray, Vec3};
    ///
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0f32, 0.0, -2.0));
    /// assert_eq!(SlabRay::new(&ray).ray(), ray);
    /// ```
    #[inline]
    pub fn new(ray: &Ray<S>) -> Self {
        Self::padded(ray, S::ZERO)
    }

    /// `ray` prepared for boxes grown by `pad` on every side (floats; fixed point, whose
    /// tests are exact, ignores it): for boxes whose contents a kernel may report slightly
    /// outside them. The padding is folded into two origins, so it costs nothing per box;
    /// their rounding takes up to `ε/2` of `|O| + pad` from it.
    ///
    /// ```
    /// use isect::aabb::{Aabb, SlabRay};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let b = Aabb::new(Vec3::ZERO, Vec3::new(1.0f32, 1.0, 1.0));
    /// let past = Ray::new(Vec3::new(1.01, -1.0, 0.5), Vec3::new(0.0, 1.0, 0.0));
    /// assert!(!b.hits(&SlabRay::new(&past), Interval::FORWARD));
    /// assert!(b.hits(&SlabRay::padded(&past, 0.02), Interval::FORWARD));
    /// ```
    #[inline]
    pub fn padded(ray: &Ray<S>, pad: S) -> Self {
        let inverse = if S::EXACT_HITS {
            Vec3::ZERO
        } else {
            let invert = |d: S| {
                let inv = S::ONE / d;
                // A non-zero component too small to invert would give infinite slab ends
                // where the exact ones are finite: that slab is not tested.
                if d != S::ZERO && !Exact::is_finite(inv) {
                    S::ZERO * S::INFINITY // NaN
                } else {
                    inv
                }
            };
            ray.direction.map(invert)
        };
        let (mut near_origin, mut far_origin) = (ray.origin, ray.origin);
        if !S::EXACT_HITS {
            // Towards the near bound: `+pad` where the near bound is `min` (a direction of
            // positive sign), `−pad` where it is `max`.
            let toward = |o: S, inv: S, by: S| if inv < S::ZERO { o - by } else { o + by };
            let o = ray.origin;
            near_origin = Vec3::new(
                toward(o.x, inverse.x, pad),
                toward(o.y, inverse.y, pad),
                toward(o.z, inverse.z, pad),
            );
            far_origin = Vec3::new(
                toward(o.x, inverse.x, -pad),
                toward(o.y, inverse.y, -pad),
                toward(o.z, inverse.z, -pad),
            );
        }
        Self {
            origin: ray.origin,
            direction: ray.direction,
            near_origin,
            far_origin,
            inverse,
        }
    }

    /// The ray it was prepared from.
    ///
    /// ```
    /// use isect::aabb::SlabRay;
    /// use isect::{Ray, Vec3};
    ///
    /// let ray = Ray::new(Vec3::new(1.0f32, 2.0, 3.0), Vec3::new(0.0, 1.0, 0.0));
    /// assert_eq!(SlabRay::new(&ray).ray().origin, Vec3::new(1.0, 2.0, 3.0));
    /// ```
    #[inline]
    pub fn ray(&self) -> Ray<S> {
        Ray::new(self.origin, self.direction)
    }

    /// [`Ray::admitted`], for the fixed-point test.
    #[inline]
    fn admitted(&self, interval: Interval<S>) -> bool {
        self.ray().admitted(interval)
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;

    fn unit() -> Aabb<f64> {
        Aabb::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 1.0))
    }

    fn ray(o: [f64; 3], d: [f64; 3]) -> SlabRay<f64> {
        SlabRay::new(&Ray::new(o.into(), d.into()))
    }

    #[test]
    fn faces_edges_and_corners_are_met() {
        let b = unit();
        // Along an edge, through a corner, and touching a face from outside at t = 1.
        assert!(b.hits(&ray([-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]), Interval::FORWARD));
        assert!(b.hits(&ray([2.0, 2.0, 2.0], [-1.0, -1.0, -1.0]), Interval::FORWARD));
        assert!(b.hits(
            &ray([0.5, 0.5, 2.0], [0.0, 0.0, -1.0]),
            Interval::new(0.0, 1.0)
        ));
        assert!(!b.hits(
            &ray([0.5, 0.5, 2.0], [0.0, 0.0, -1.0]),
            Interval::new(0.0, 0.9)
        ));
        // Behind the origin, and an interval that starts past the exit.
        assert!(!b.hits(&ray([0.5, 0.5, 2.0], [0.0, 0.0, 1.0]), Interval::FORWARD));
        assert!(!b.hits(
            &ray([0.5, 0.5, 2.0], [0.0, 0.0, -1.0]),
            Interval::new(3.5, 9.0)
        ));
        // From inside, in any direction; never on an empty interval.
        assert!(b.hits(&ray([0.5, 0.5, 0.5], [0.3, -0.2, 0.1]), Interval::FORWARD));
        assert!(!b.hits(
            &ray([0.5, 0.5, 0.5], [0.3, -0.2, 0.1]),
            Interval::new(2.0, 1.0)
        ));
    }

    #[test]
    fn zero_and_tiny_direction_components_are_safe() {
        let b = unit();
        // Zero components, origin on a face's plane (0 · ∞ = NaN in the float test).
        assert!(b.hits(&ray([0.0, 0.5, -1.0], [0.0, 0.0, 1.0]), Interval::FORWARD));
        assert!(b.hits(&ray([1.0, 1.0, -1.0], [0.0, -0.0, 1.0]), Interval::FORWARD));
        assert!(!b.hits(&ray([1.5, 0.5, -1.0], [0.0, 0.0, 1.0]), Interval::FORWARD));
        // A subnormal component whose inverse overflows: the exact entry is at t = 0.5.
        let tiny = f64::MIN_POSITIVE / 1024.0;
        let r = ray([0.5, -tiny / 2.0, 0.5], [0.0, tiny, 0.0]);
        assert!(b.hits(&r, Interval::new(0.0, 1.0)));
        // The zero direction: a point test.
        assert!(b.hits(&ray([0.5, 0.5, 0.5], [0.0; 3]), Interval::FORWARD));
        assert!(!b.hits(&ray([1.5, 0.5, 0.5], [0.0; 3]), Interval::FORWARD));
    }

    #[test]
    fn nan_and_overflow_never_cull() {
        let b = unit();
        assert!(b.hits(
            &ray([f64::NAN, 0.5, 0.5], [1.0, 0.0, 0.0]),
            Interval::FORWARD
        ));
        let huge = Aabb::new(
            Vec3::new(-f64::MAX, -f64::MAX, -f64::MAX),
            Vec3::new(f64::MAX, f64::MAX, f64::MAX),
        );
        assert!(huge.hits(
            &ray([f64::MAX, 0.0, 0.0], [-1.0, 0.0, 0.0]),
            Interval::FORWARD
        ));
        let sky = Aabb::new(
            Vec3::new(f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY),
            Vec3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY),
        );
        assert!(sky.hits(&ray([0.0; 3], [0.0, 1.0, 0.0]), Interval::FORWARD));
    }

    #[test]
    fn boxes_grow_from_empty() {
        let b = Aabb::from_points(&[Vec3::new(1.0, 2.0, 3.0), Vec3::new(-1.0, 5.0, 0.0)]);
        assert_eq!(
            b,
            Aabb::new(Vec3::new(-1.0, 2.0, 0.0), Vec3::new(1.0, 5.0, 3.0))
        );
        assert!(Aabb::<f64>::empty().is_empty());
        assert_eq!(Aabb::empty().union(b), b);
        assert!(!Aabb::<f64>::empty().hits(&ray([0.0; 3], [1.0, 1.0, 1.0]), Interval::FORWARD));
    }

    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_is_exact_at_the_faces() {
        use crate::fixed_point::Q16;
        let q = |x: f64| Q16::from_f64(x).unwrap();
        let v = |x: f64, y: f64, z: f64| Vec3::new(q(x), q(y), q(z));
        let b = Aabb::new(v(0.0, 0.0, 0.0), v(1.0, 1.0, 1.0));
        let r = SlabRay::new(&Ray::new(v(0.5, 0.5, 3.0), v(0.0, 0.0, -2.0)));
        // Entry at exactly t = 1.
        assert!(b.hits(&r, Interval::new(q(0.0), q(1.0))));
        assert!(!b.hits(&r, Interval::new(q(0.0), Q16::from_bits(65535))));
        let edge = SlabRay::new(&Ray::new(v(1.0, -1.0, 0.5), v(0.0, 1.0, 0.0)));
        assert!(b.hits(&edge, Interval::FORWARD));
        assert!(!b.hits(&edge, Interval::new(q(3.0), q(2.5))));
        let past = SlabRay::new(&Ray::new(
            v(1.0, -1.0, 0.5),
            Vec3::new(Q16::from_bits(1), q(1.0), q(0.0)),
        ));
        assert!(!b.hits(&past, Interval::FORWARD));
    }
}
