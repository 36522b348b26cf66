//! Ray–disc intersection: a flat round patch, two-sided.
//!
//! # Method
//!
//! The disc is the part of the plane through its centre `C` with normal `n` within its radius
//! `r`: `n·(X − C) = 0` and `|X − C| ≤ r`. The ray meets the plane at
//! `t = n·(C − O) / (n·D)`, the [plane's](crate::plane) solution with `−(n·O + d)` formed as
//! `n·(C − O)` (more accurate where the disc is far from the coordinate origin), solved by the
//! plane's own steps; then the hit point `P` is inside the rim if `|P − C|² ≤ r²`, with
//! `P − C` formed as `f + tD`, `f = O − C`, never from the rounded point. Floats compare the
//! squares as they are where `r` and `|f + tD|` lie in the moderate range
//! ([`Exact::moderate`]); elsewhere `f`, `r`, `D` and `t` are first
//! scaled by powers of two (exactly) to magnitudes about one ([`Scalar::within3`]), so that
//! nothing overflows or rounds in the subnormals at any scale.
//!
//! Fixed point decides the plane part exactly (the interval on `t` rounded to the step, as
//! the plane) and the rim on the exact crossing, before dividing: `|f·den + D·num| ≤ r·den`
//! for `t = num/den`, in 128 bits ([`Scalar::within3`]: the squares of values shifted to 62
//! bits, so exact but where both sides agree to 2⁻⁶⁰ of their size).
//!
//! # Exit order
//!
//! 1. The plane's: a ray parallel to the plane (`n·D = 0`), a crossing behind the origin or
//!    outside the interval (division-free), a point that overflows: miss.
//! 2. The rim, `|P − C|² > r²`: miss. No square root. Fixed point tests it on the exact
//!    crossing before the plane's division, so its `any_hit` never divides; floats test it
//!    after.
//! 3. `closest_hit` only: the unit normal (a square root).
//!
//! # Error bound
//!
//! Measured by `tests/disc.rs` against [`reference::ray_disc`](crate::reference::ray_disc) on
//! 400,000 cases per type (uniform, grazing the plane, aimed at the rim, scaled by 10^±6 (f32)
//! or 10^±60 (f64); 300,000 unscaled for the fixed-point types), in the units of
//! [`ErrorBound`](crate::ErrorBound):
//!
//! | type | band | t | normal |
//! |------|------|---|--------|
//! | f32 | 16ε | 2ε | 2ε |
//! | f64 | 16ε | 2ε | 2ε |
//! | Q16, Q24 | 10⁻⁶ steps | 1 step | 2 steps |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured in `f32` and `f64` are in the README's
//! accuracy table, which `.ci/accuracy-table` writes from that test's output.
//!
//! # Domain
//!
//! Floats: the plane's domain with the centre in place of the offset (`n·D` normal and
//! finite, `C − O` and `n·(C − O)` finite and formed without a product lost to underflow, a
//! `t` normal or zero, a finite point), a finite positive radius, and `P − C` finite. Outside
//! it the query is a miss, never a wrong or non-finite hit: `tests/extreme.rs` checks 10⁶
//! `f32` cases across the whole exponent range and 10⁶ `f64` cases scaled across it. Fixed
//! point: centre, radius, origin and direction within [`Scalar::DOMAIN`], the normal's
//! components and the interval's ends valid.

use crate::aabb::Aabb;
use crate::error::{InputError, in_domain, nonzero_in_domain, vec_in_domain};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::plane::{self, Flat};
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::shape::Shape;
use crate::vec3::Vec3;

/// A disc: the points of the plane through `center` with normal `normal` within `radius` of
/// the centre. Both sides are hit; the front is the side the normal points to.
///
/// ```
/// use isect::disc::Disc;
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// // A round table top at y = 1, facing up.
/// static TOP: Disc<f32> = Disc::new(Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 1.0, 0.0), 0.5);
///
/// let down = Ray::new(Vec3::new(0.3, 3.0, 0.0), Vec3::new(0.0, -1.0, 0.0));
/// let hit = TOP.closest_hit(&down, Interval::FORWARD).unwrap();
/// assert_eq!((hit.t, hit.point), (2.0, Vec3::new(0.3, 1.0, 0.0)));
/// assert!(hit.front_face);
///
/// // Beside the rim: a miss.
/// let beside = Ray::new(Vec3::new(0.6, 3.0, 0.0), Vec3::new(0.0, -1.0, 0.0));
/// assert!(!TOP.any_hit(&beside, Interval::FORWARD));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Disc<S> {
    /// Centre.
    pub center: Vec3<S>,
    /// Normal, any non-zero length: the side it points to is the front.
    pub normal: Vec3<S>,
    /// Radius; a disc whose radius is not positive is never hit.
    pub radius: S,
}

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(shape Disc, "disc",
    f32: [16.0, 2.0, 2.0, 0.0], f64: [16.0, 2.0, 2.0, 0.0], Q16: [1e-6, 1.0, 2.0, 0.0], Q24: [1e-6, 1.0, 2.0, 0.0]);

impl<S> Disc<S> {
    /// The disc of `center`, `normal` and `radius`.
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::disc::Disc;
    ///
    /// const COIN: Disc<f32> = Disc::new(Vec3::new(0.0, 0.0, -2.0), Vec3::new(0.0, 0.0, 1.0), 0.25);
    /// assert_eq!(COIN.radius, 0.25);
    /// ```
    #[inline]
    pub const fn new(center: Vec3<S>, normal: Vec3<S>, radius: S) -> Self {
        Self {
            center,
            normal,
            radius,
        }
    }
}

impl<S: Scalar> Disc<S> {
    /// The disc, checked: finite values within [`Scalar::DOMAIN`], a non-zero normal and a
    /// positive radius.
    ///
    /// ```
    /// use isect::disc::Disc;
    /// use isect::{InputError, Vec3};
    ///
    /// let up = Vec3::new(0.0f32, 1.0, 0.0);
    /// assert!(Disc::try_new(Vec3::ZERO, up, 1.0).is_ok());
    /// assert_eq!(Disc::try_new(Vec3::ZERO, Vec3::ZERO, 1.0f32), Err(InputError::Zero));
    /// assert_eq!(Disc::try_new(Vec3::ZERO, up, 0.0), Err(InputError::NonPositiveRadius));
    /// ```
    pub fn try_new(center: Vec3<S>, normal: Vec3<S>, radius: S) -> Result<Self, InputError> {
        let radius = in_domain(radius)?;
        if !(radius > S::ZERO) {
            return Err(InputError::NonPositiveRadius);
        }
        Ok(Self::new(
            vec_in_domain(center)?,
            nonzero_in_domain(normal)?,
            radius,
        ))
    }

    /// The plane's `(t, point, front_face)` inside the rim (steps 1 and 2).
    #[inline(always)]
    fn solve(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<(S, Vec3<S>, bool)> {
        let admitted = (self.center.outside_domain() | self.radius.outside_domain()) == 0;
        if !(admitted && self.radius > S::ZERO && self.radius.is_finite()) {
            return None;
        }
        // `P − C = f + t·D`, formed from the origin's offset to the centre, not from the
        // rounded point.
        if S::EXACT_HITS {
            // The rim on the exact crossing, `|f·den + D·num| ≤ r·den`, before the division;
            // `f` only once the crossing has checked the ray against the domain.
            let crossing = plane::crossing(self, ray, interval)?;
            let (num, den, _) = crossing;
            let f = ray.origin.exact() - self.center.exact();
            let d = ray.direction.exact();
            let w = S::along(f, d, S::E2::ZERO, num, den);
            return S::within3(w, den * self.radius.exact())
                .then(|| plane::at(crossing, ray, interval))?;
        }
        let found = plane::solve(self, ray, interval)?;
        let (d, t, r) = (ray.direction, found.0, self.radius);
        let f = ray.origin - self.center;
        let w = f + d * t;
        // The common case: `r` and every component of `w` within the moderate range
        // `[2^−M, 2^M)`, so that their squares neither overflow nor (for the components that
        // matter beside `r²`) underflow: compared as they are.
        let largest = w.max_abs();
        let largest = if r > largest { r } else { largest };
        let inside = if Exact::moderate(largest, r, r) {
            w.length_squared() <= r * r
        } else {
            Self::within_scaled(f, d, t, r)
        };
        inside.then_some(found)
    }

    /// Floats, the rim at any scale: `f`, `r` to a largest magnitude about one and `D`
    /// likewise, `t` by the rest, all by powers of two, before `f + tD` is formed (tiny values
    /// would round it in the subnormals, whatever [`Scalar::within3`] scales afterwards).
    #[inline(never)]
    fn within_scaled(f: Vec3<S>, d: Vec3<S>, t: S, r: S) -> bool {
        let k = S::unit_exponent(&[f.x, f.y, f.z, r]);
        let a = S::unit_exponent(&[d.x, d.y, d.z]);
        let scaled = |v: Vec3<S>, by: i32| v.map(|x| x.scale_pow2(by));
        let w = scaled(f, k) + scaled(d, a) * t.scale_pow2(k - a);
        let w = w.map(|x| S::E3::from(S::E2::from(x.exact())));
        S::within3(w, S::E3::from(S::E2::from(r.scale_pow2(k).exact())))
    }
}

impl<S: Scalar> Flat<S> for Disc<S> {
    #[inline(always)]
    fn normal(&self) -> Vec3<S> {
        self.normal
    }

    #[inline(always)]
    fn numerator(&self, o: Vec3<S>) -> S::E2 {
        self.normal.exact().dot(self.center.exact() - o.exact())
    }

    #[inline(always)]
    fn numerator_resolved(&self, o: Vec3<S>, num: S::E2) -> bool {
        Exact::all_finite(
            self.center.x - o.x,
            self.center.y - o.y,
            self.center.z - o.z,
        ) && S::dot_resolved(self.normal.exact(), self.center.exact() - o.exact(), num)
    }

    #[inline(always)]
    fn outside(&self) -> u32 {
        let n = self.normal;
        n.x.outside_range() | n.y.outside_range() | n.z.outside_range()
    }
}

impl<S: Scalar> Shape<S> for Disc<S> {
    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        let (t, point, front_face) = self.solve(ray, interval)?;
        Some(Hit {
            t,
            point,
            // A finite normal with |n·D| > 0 is non-zero, so this always succeeds.
            normal: S::unit2(self.normal.exact().lift())?,
            front_face,
            barycentric: None,
        })
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.solve(ray, interval).is_some()
    }

    /// `C ± r` on every axis, rounded outward (a box around the whole sphere of the rim).
    #[inline]
    fn bounding_box(&self) -> Aabb<S> {
        let r = Vec3::new(self.radius, self.radius, self.radius);
        Aabb::new(self.center - r, self.center + r).rounded_outward()
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::testing::{NON_FINITE, poisoned, query, ray};

    /// The disc of radius 2 at z = 1, with a deliberately non-unit normal.
    const DISC: Disc<f64> = Disc::new(Vec3::new(0.0, 0.0, 1.0), Vec3::new(0.0, 0.0, 3.0), 2.0);

    #[test]
    fn both_sides_inside_and_beside_the_rim() {
        let down = query(
            &DISC,
            &ray([1.0, 1.0, 5.0], [0.0, 0.0, -2.0]),
            Interval::FORWARD,
        );
        let down = down.unwrap();
        assert_eq!((down.t, down.front_face), (2.0, true));
        assert_eq!(down.normal, Vec3::new(0.0, 0.0, 1.0));
        let up = query(
            &DISC,
            &ray([1.0, 1.0, -1.0], [0.0, 0.0, 1.0]),
            Interval::FORWARD,
        );
        assert_eq!(up.map(|h| (h.t, h.front_face)), Some((2.0, false)));
        // On the rim (|P − C| = 2 exactly) and just beyond it.
        let rim = ray([2.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert!(query(&DISC, &rim, Interval::FORWARD).is_some());
        let beyond = ray([2.0 + 1e-15, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(query(&DISC, &beyond, Interval::FORWARD), None);
    }

    #[test]
    fn parallel_rays_bad_radii_and_intervals_miss() {
        let level = ray([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]);
        assert_eq!(query(&DISC, &level, Interval::FORWARD), None);
        for r in [0.0, -1.0, f64::NAN] {
            let d = Disc { radius: r, ..DISC };
            assert_eq!(
                query(
                    &d,
                    &ray([0.0, 0.0, 5.0], [0.0, 0.0, -1.0]),
                    Interval::FORWARD
                ),
                None
            );
        }
        let r = ray([0.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(query(&DISC, &r, Interval::new(0.0, 3.999)), None);
        assert_eq!(
            query(&DISC, &r, Interval::new(4.0, 4.0)).map(|h| h.t),
            Some(4.0)
        );
        let away = ray([0.0, 0.0, 5.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&DISC, &away, Interval::FORWARD), None);
    }

    #[test]
    fn non_finite_fields_miss() {
        let good = ray([0.5, 0.5, 5.0], [0.0, 0.0, -1.0]);
        let wide = Interval::new(-f64::INFINITY, f64::INFINITY);
        assert!(query(&DISC, &good, wide).is_some());
        for o in poisoned(good.origin) {
            assert_eq!(query(&DISC, &Ray::new(o, good.direction), wide), None);
        }
        for d in poisoned(good.direction) {
            assert_eq!(query(&DISC, &Ray::new(good.origin, d), wide), None);
        }
        for c in poisoned(DISC.center) {
            assert_eq!(query(&Disc { center: c, ..DISC }, &good, wide), None);
        }
        for n in poisoned(DISC.normal) {
            assert_eq!(query(&Disc { normal: n, ..DISC }, &good, wide), None);
        }
        for r in NON_FINITE {
            assert_eq!(query(&Disc { radius: r, ..DISC }, &good, wide), None);
        }
    }

    /// The rim test at the ends of the range: a disc of radius `2^k` scaled by `2^k`, hit
    /// just inside and missed just outside its rim, at scales where `|P − C|²` itself would
    /// underflow (`2^-2000`) or overflow (`2^2040`).
    #[test]
    fn the_rim_holds_at_every_scale() {
        for k in [-1000, -500, 0, 500, 1000, 1020] {
            let s = 2f64.powi(k);
            let disc = Disc::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0), s);
            let inside = ray([0.75 * s, 0.5 * s, s], [0.0, 0.0, -1.0]);
            assert!(
                query(&disc, &inside, Interval::FORWARD).is_some(),
                "k = {k}"
            );
            let outside = ray([0.75 * s, 0.75 * s, s], [0.0, 0.0, -1.0]);
            assert_eq!(query(&disc, &outside, Interval::FORWARD), None, "k = {k}");
        }
    }

    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_decides_on_its_rounded_point() {
        use crate::fixed_point::Q16;
        let q = Q16::from_int;
        let v = |x, y, z| Vec3::new(q(x), q(y), q(z));
        let disc = Disc::new(v(0, 0, 0), v(0, 0, 1), q(2));
        let r = Ray::new(v(2, 0, 3), v(0, 0, -1));
        let hit = disc.closest_hit(&r, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.point), (q(3), v(2, 0, 0)));
        assert!(disc.any_hit(&r, Interval::FORWARD));
        let step = Q16::from_bits(1);
        let beyond = Ray::new(Vec3::new(q(2) + step, q(0), q(3)), v(0, 0, -1));
        assert!(!disc.any_hit(&beyond, Interval::FORWARD));
        assert_eq!(disc.closest_hit(&beyond, Interval::FORWARD), None);
        let far = Disc::new(v(0, 0, 0), v(0, 0, 1), Q16::DOMAIN + step);
        assert!(!far.any_hit(&r, Interval::FORWARD));
    }
}
