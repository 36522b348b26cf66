//! Ray–capsule intersection: the points within a radius of a segment along x, y or z.
//!
//! # Method
//!
//! The capsule of centre `C`, axis `k`, half-length `h` and radius `r` is the union of the
//! [cylinder](crate::cylinder) of the same centre, axis, half-height and radius and the two
//! balls of radius `r` centred on its caps, `C ± h·e_k`. It is convex, so the ray's line
//! meets it over one interval, entered where the first of the three parts is entered and left
//! where the last is left. I. Quílez ("Intersectors", iquilezles.org, capsule) takes the
//! infinite cylinder's entry and, where it lies beyond a cap, that cap's ball instead; here
//! which part is decided on the caps by the cylinder's own passage, with no `t` of one part
//! compared with another's:
//!
//! - A cap crossed inside its rim is inside the ball on it, so the ray enters (leaves) the
//!   capsule on that ball: its entry (exit) is before (after) the cap's crossing, where the
//!   ball is the capsule's only part.
//! - Crossed outside the rim, a near cap before the side's interval and a far cap after it
//!   leave the side's whole interval between them: the side is entered and left, the
//!   cylinder's answer.
//! - Both caps' crossings outside the rim on one side of the side's interval: the ray meets
//!   the infinite cylinder only beyond one cap, where the capsule is that cap's ball, and the
//!   ball decides (a ray parallel to the caps beyond their slab likewise).
//!
//! Each part's root is found by its own kernel: the side's by the cylinder's steps (the
//! [sphere](crate::sphere)'s quadratic without its axial parts), a ball's by the sphere's.
//! A ball's exit is asked for alone ([`Scalar::roots_within`]'s `exit_only`): inside the
//! capsule, the ball's entry may be in the interval too.
//!
//! The surface is closed: the entry in the interval is a front-face hit, else the exit a
//! back-face hit (from an origin inside), as for the sphere and the cylinder. The normal is
//! the point's offset from the segment, `f' + tD'` on the side or `P − (C ± h·e_k)` on a ball,
//! normalised. A capsule of half-length zero is a ball.
//!
//! # Exit order
//!
//! 1. Radius not positive, half-length negative (or `NaN`), fixed point: any input or segment
//!    end `C ± h·e_k` outside [`Scalar::DOMAIN`]: miss.
//! 2. Floats: the cylinder's step 2 (the query rescaled by powers of two where its fourth
//!    powers would leave the moderate range).
//! 3. The caps' slab widened by `r` left before `t = 0` on an interval from `t ≥ 0`, or a ray
//!    parallel to the caps outside it: miss. No square root, no division.
//! 4. A ray along the axis outside the rim, or a negative discriminant of the side (the ray
//!    passes the infinite cylinder): miss, with no square root and no division.
//! 5. Each cap's crossing against its rim and the slope's sign (the cylinder's step 5): the
//!    parts the ray enters and leaves on. Floats divide once per cap here; fixed point does
//!    not.
//! 6. The entry in the interval, else the exit: the side's root by the cylinder's steps, or a
//!    ball's by the sphere's, only the root this part is allowed. Fixed point's `any_hit`
//!    returns here without a division or square root.
//! 7. `closest_hit` only: the normal (a square root).
//!
//! # Error bound
//!
//! Measured by `tests/capsule.rs` against
//! [`reference::ray_capsule`](crate::reference::ray_capsule) on 500,000 cases per type
//! (uniform, aimed at the silhouette, the rim circles or the poles and moved off them down to
//! the type's precision, origins inside or on the surface, rays along or across the axis and
//! short capsules, scaled by 10^±6 (f32) or 10^±60 (f64); 400,000 unscaled for the
//! fixed-point types), in the units of [`ErrorBound`](crate::ErrorBound) (the normal's error
//! weighed by `r / (r + 1)` in fixed point, as the sphere's):
//!
//! | type | band | t | normal |
//! |------|------|---|--------|
//! | f32 | 16ε | 4ε | 2ε |
//! | f64 | 16ε | 4ε | 2ε |
//! | Q16, Q24 | 10⁻⁶ steps | 1 step | 2 steps |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured are in the README's accuracy table,
//! which `.ci/accuracy-table` writes from that test's output. Fixed point decides exactly: the
//! parts by the cylinder's exact rim and slope tests, each root as the sphere does on its `t`
//! rounded to the step.
//!
//! # Domain
//!
//! Floats: finite centre, half-length, radius, origin and direction, with `f = O − C` and
//! `f_k ± h` finite, at any scale down to the subnormals, and a hit `t` that is
//! normal or zero with a finite point. Outside it the query is a miss, never a wrong or
//! non-finite hit: `tests/extreme.rs` checks 10⁶ `f32` cases across the whole exponent range
//! and 10⁶ `f64` cases scaled across it, with no wrong hit and no wrong miss inside the
//! domain. Fixed point: centre, half-length, radius, origin, direction and the segment's ends
//! within [`Scalar::DOMAIN`], the interval's ends valid; none there either, over 10⁶ cases per
//! type across the whole bit range.

use crate::aabb::Aabb;
use crate::cylinder::{Cylinder, Level, Passage, Rim};
use crate::error::{InputError, in_domain, vec_in_domain};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::shape::Shape;
use crate::sphere::{Root, Sphere};
use crate::vec3::{Axis, Vec3};

/// A capsule, its axis along x, y or z: the points within `radius` of the segment through
/// `center` that reaches `half_length` either way along the axis.
///
/// A radius that is not positive, or a negative half-length, is never hit; a half-length of
/// zero is a ball.
///
/// ```
/// use isect::capsule::Capsule;
/// use isect::{Axis, Interval, Ray, Shape, Vec3};
///
/// // A pill lying along x: a segment from x = −1 to x = 1, radius 0.5.
/// static PILL: Capsule<f32> = Capsule::new(Vec3::new(0.0, 0.0, 0.0), Axis::X, 1.0, 0.5);
///
/// let down = Ray::new(Vec3::new(0.0, 5.0, 0.0), Vec3::new(0.0, -1.0, 0.0));
/// let side = PILL.closest_hit(&down, Interval::FORWARD).unwrap();
/// assert_eq!((side.t, side.normal), (4.5, Vec3::new(0.0, 1.0, 0.0)));
///
/// // Along the axis, onto the rounded end.
/// let end_on = Ray::new(Vec3::new(5.0, 0.0, 0.0), Vec3::new(-2.0, 0.0, 0.0));
/// let end = PILL.closest_hit(&end_on, Interval::FORWARD).unwrap();
/// assert_eq!((end.t, end.point, end.normal), (1.75, Vec3::new(1.5, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Capsule<S> {
    /// The centre: the middle of the segment.
    pub center: Vec3<S>,
    /// The axis the segment lies along.
    pub axis: Axis,
    /// Half the segment's length.
    pub half_length: S,
    /// Radius.
    pub radius: S,
}

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(shape Capsule, "capsule",
    f32: [16.0, 4.0, 2.0, 0.0], f64: [16.0, 4.0, 2.0, 0.0], Q16: [1e-6, 1.0, 2.0, 0.0], Q24: [1e-6, 1.0, 2.0, 0.0]);

impl<S> Capsule<S> {
    /// The capsule of `center`, `axis`, `half_length` and `radius`.
    ///
    /// ```
    /// use isect::capsule::Capsule;
    /// use isect::{Axis, Vec3};
    ///
    /// const ARM: Capsule<f32> = Capsule::new(Vec3::new(0.0, 1.0, 0.0), Axis::Y, 0.4, 0.1);
    /// assert_eq!(ARM.half_length, 0.4);
    /// ```
    #[inline]
    pub const fn new(center: Vec3<S>, axis: Axis, half_length: S, radius: S) -> Self {
        Self {
            center,
            axis,
            half_length,
            radius,
        }
    }
}

/// Where the ray enters or leaves the capsule.
#[derive(Clone, Copy, PartialEq)]
enum Part {
    /// The side: a root of the cylinder's quadratic.
    Side,
    /// The ball on the top cap (on the axis's positive side) or on the bottom one.
    Ball { top: bool },
}

impl Part {
    /// The parts a passage enters and leaves the capsule on (a ball met only beyond one cap
    /// may still be missed: its own roots decide).
    #[inline(always)]
    fn of<S: Scalar>(passage: Passage<S>) -> (Self, Self) {
        use Rim::{After, Before, Inside};
        let ball = |top: bool| Part::Ball { top };
        match passage {
            Passage::Level(Level::Within) => (Part::Side, Part::Side),
            Passage::Level(level) => (ball(level == Level::Above), ball(level == Level::Above)),
            Passage::Across {
                near: (near, near_rim),
                far: (far, far_rim),
            } => match (near_rim, far_rim) {
                (Inside, Inside) => (ball(near.top), ball(far.top)),
                (Inside, _) => (ball(near.top), Part::Side),
                (_, Inside) => (Part::Side, ball(far.top)),
                (Before, After) => (Part::Side, Part::Side),
                // The infinite cylinder is met only beyond the far cap, or the near one.
                (Before, Before) => (ball(far.top), ball(far.top)),
                (After, _) => (ball(near.top), ball(near.top)),
            },
        }
    }
}

impl<S: Scalar> Capsule<S> {
    /// The capsule, checked: finite values within [`Scalar::DOMAIN`] (the segment's ends too),
    /// a positive radius and a half-length of at least zero.
    ///
    /// ```
    /// use isect::capsule::Capsule;
    /// use isect::{Axis, InputError, Vec3};
    ///
    /// assert!(Capsule::try_new(Vec3::ZERO, Axis::Z, 0.0f32, 1.0).is_ok()); // a ball
    /// assert_eq!(Capsule::try_new(Vec3::ZERO, Axis::Z, 1.0f32, 0.0), Err(InputError::NonPositiveRadius));
    /// assert_eq!(Capsule::try_new(Vec3::ZERO, Axis::Z, -1.0f32, 1.0), Err(InputError::Empty));
    /// ```
    pub fn try_new(
        center: Vec3<S>,
        axis: Axis,
        half_length: S,
        radius: S,
    ) -> Result<Self, InputError> {
        let (radius, half_length) = (in_domain(radius)?, in_domain(half_length)?);
        if !(radius > S::ZERO) {
            return Err(InputError::NonPositiveRadius);
        }
        if !(half_length >= S::ZERO) {
            return Err(InputError::Empty);
        }
        let capsule = Self::new(vec_in_domain(center)?, axis, half_length, radius);
        vec_in_domain(capsule.end(true))?;
        vec_in_domain(capsule.end(false))?;
        Ok(capsule)
    }

    /// The cylinder between the balls.
    #[inline(always)]
    fn body(&self) -> Cylinder<S> {
        Cylinder::new(self.center, self.axis, self.half_length, self.radius)
    }

    /// The segment's end on the top cap or the bottom one: a ball's centre.
    #[inline(always)]
    fn end(&self, top: bool) -> Vec3<S> {
        let mut end = self.center;
        let (c, h) = (end[self.axis], self.half_length);
        end[self.axis] = if top { c + h } else { c - h };
        end
    }

    /// Step 1: whether the query may hit at all (fixed point: with the segment's ends, the
    /// balls' centres, in the domain).
    #[inline(always)]
    fn admitted(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        let ends = if S::EXACT_HITS {
            self.end(true).outside_domain() | self.end(false).outside_domain()
        } else {
            0
        };
        ends == 0 && self.body().admitted(ray, interval)
    }

    /// Steps 3 to 5: the parts the ray enters and leaves on, or `None` for a miss.
    #[inline(always)]
    fn parts(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<(Part, Part)> {
        let passage = self.body().passage(ray, interval, self.radius.exact())?;
        Some(Part::of(passage))
    }

    /// The ball on the top cap or the bottom one, and the ray it is solved on. Floats solve
    /// it centred on the capsule, as the side: the ball's centre `C_k ± h` rounded would move
    /// it by `ε·|C|`, which the capsule's size need not dwarf; fixed point, whose `O − C` may
    /// leave the domain, where it is.
    #[inline(always)]
    fn ball(&self, top: bool, ray: &Ray<S>) -> (Sphere<S>, Ray<S>) {
        if S::EXACT_HITS {
            return (Sphere::new(self.end(top), self.radius), *ray);
        }
        let mut end = Vec3::ZERO;
        end[self.axis] = if top {
            self.half_length
        } else {
            -self.half_length
        };
        let centred = Ray::new(ray.origin - self.center, ray.direction);
        (Sphere::new(end, self.radius), centred)
    }

    /// The sphere whose roots are a part's, and the ray they are solved on: the side's
    /// ([`Cylinder::side`]) or a ball's.
    #[inline(always)]
    fn solver(&self, part: Part, ray: &Ray<S>) -> (Sphere<S>, Ray<S>) {
        match part {
            Part::Side => self.body().side(ray),
            Part::Ball { top } => self.ball(top, ray),
        }
    }

    /// A part's root of those `allowed` (`[entry, exit]`), in the interval, with a finite
    /// point (floats). A ball's exit is asked for alone: its entry may be in the interval and
    /// inside the capsule. Out of line: one copy of the sphere's steps serves every part (each
    /// inlined, the capsule's flash doubles).
    #[inline(never)]
    fn root(
        &self,
        part: Part,
        ray: &Ray<S>,
        interval: Interval<S>,
        allowed: [bool; 2],
    ) -> Option<Root<S>> {
        let (sphere, across) = self.solver(part, ray);
        sphere
            .root(&across, interval, allowed)
            .filter(|root| S::EXACT_HITS || ray.at(root.t).is_finite())
    }

    /// [`Capsule::root`] for `any_hit`, without the division and square root where the type
    /// decides the roots exactly.
    #[inline(never)]
    fn has_root(
        &self,
        part: Part,
        ray: &Ray<S>,
        interval: Interval<S>,
        allowed: [bool; 2],
    ) -> bool {
        let (sphere, across) = self.solver(part, ray);
        sphere.has_root(&across, interval, allowed)
    }

    /// Step 6: the entry if it is in the interval, else the exit.
    #[inline(always)]
    fn first(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        (entry, exit): (Part, Part),
    ) -> Option<Root<S>> {
        if entry == exit {
            return self.root(entry, ray, interval, [true, true]);
        }
        self.root(entry, ray, interval, [true, false])
            .or_else(|| self.root(exit, ray, interval, [false, true]))
    }

    /// The first root in the interval (steps 1 to 6).
    #[inline(always)]
    fn crossing(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Root<S>> {
        if !self.admitted(ray, interval) {
            return None;
        }
        if !self.body().moderate(ray) {
            return self.rescaled(ray, interval);
        }
        let parts = self.parts(ray, interval)?;
        self.first(ray, interval, parts)
    }

    /// Floats outside the moderate range (step 2): the query solved where the cylinder's
    /// [`Cylinder::scaled`] puts it, `t` scaled back and checked against the interval.
    #[cold]
    #[inline(never)]
    fn rescaled(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Root<S>> {
        let (body, scaled, wide, k) = self.body().scaled(ray, interval)?;
        let near = Capsule::new(body.center, body.axis, body.half_height, body.radius);
        let parts = near.parts(&scaled, wide)?;
        let root = near.first(&scaled, wide, parts)?;
        let t = root.t.scale_pow2(-k);
        let sure = S::quotient_resolved(t, root.t == S::ZERO);
        (sure && interval.contains(t) && t.is_finite() && ray.at(t).is_finite()).then(|| Root {
            t,
            fine: S::E2::from(t.exact()),
            ..root
        })
    }
}

impl<S: Scalar> Shape<S> for Capsule<S> {
    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        let root = self.crossing(ray, interval)?;
        Some(Hit {
            t: root.t,
            // From the finer `t`, as the sphere's (a long direction magnifies the step); the
            // side's root was solved on the ray without its axial part.
            point: if S::EXACT_HITS {
                let origin = ray.origin.exact().lift::<S::E2>().lift::<S::E3>();
                (origin + ray.direction.exact().scale(root.fine)).map(S::round3)
            } else {
                ray.at(root.t)
            },
            normal: S::unit3(root.radial)?,
            front_face: root.front_face,
            barycentric: None,
        })
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        if !S::EXACT_HITS {
            return self.crossing(ray, interval).is_some();
        }
        if !self.admitted(ray, interval) {
            return false;
        }
        let Some((entry, exit)) = self.parts(ray, interval) else {
            return false;
        };
        if entry == exit {
            return self.has_root(entry, ray, interval, [true, true]);
        }
        self.has_root(entry, ray, interval, [true, false])
            || self.has_root(exit, ray, interval, [false, true])
    }

    /// The balls' boxes and the cylinder's between them, rounded outward.
    #[inline]
    fn bounding_box(&self) -> Aabb<S> {
        let ball = |top: bool| Sphere::new(self.end(top), self.radius).bounding_box();
        ball(true)
            .union(ball(false))
            .union(self.body().bounding_box())
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::testing::{self, axial_shape_rejects_bad_input, query, ray, t_normal_face};

    /// Radius 1, its segment from z = −1 to z = 1.
    const PILL: Capsule<f64> = Capsule::new(Vec3::new(0.0, 0.0, 0.0), Axis::Z, 1.0, 1.0);

    /// The same capsule along each axis: the side and both poles, from outside and inside.
    #[test]
    fn side_and_ends_on_every_axis_from_outside_and_inside() {
        for (k, axis) in Axis::ALL.into_iter().enumerate() {
            let pill = Capsule::new(Vec3::ZERO, axis, 1.0, 1.0);
            let along = |v: f64| {
                let mut a = [0.0; 3];
                a[k] = v;
                a
            };
            let across = |v: f64| {
                let mut a = [0.0; 3];
                a[(k + 1) % 3] = v;
                a
            };
            let down = ray(along(5.0), along(-2.0));
            assert_eq!(
                t_normal_face(&pill, &down, Interval::FORWARD),
                Some((1.5, along(1.0), true))
            );
            let hit = query(&pill, &down, Interval::FORWARD).unwrap();
            assert_eq!(hit.point, Vec3::from(along(2.0)));
            let up = ray(along(-5.0), along(1.0));
            assert_eq!(
                t_normal_face(&pill, &up, Interval::FORWARD),
                Some((3.0, along(-1.0), true))
            );
            let side = ray(across(-3.0), across(1.0));
            assert_eq!(
                t_normal_face(&pill, &side, Interval::FORWARD),
                Some((2.0, across(-1.0), true))
            );
            // From inside: the exit, from behind.
            let inside = ray([0.0; 3], across(0.5));
            assert_eq!(
                t_normal_face(&pill, &inside, Interval::FORWARD),
                Some((2.0, across(1.0), false))
            );
            let inside_up = ray([0.0; 3], along(0.25));
            assert_eq!(
                t_normal_face(&pill, &inside_up, Interval::FORWARD),
                Some((8.0, along(1.0), false))
            );
        }
    }

    #[test]
    fn rims_poles_and_silhouettes() {
        // Past the rim, level with it: tangent to the side where it meets the top ball.
        let level = ray([-5.0, 1.0, 1.0], [1.0, 0.0, 0.0]);
        assert_eq!(
            t_normal_face(&PILL, &level, Interval::FORWARD),
            Some((5.0, [0.0, 1.0, 0.0], true))
        );
        // Above the rim's plane, across the ball: its normal is the ball's.
        let high = ray([-5.0, 0.0, 1.6], [1.0, 0.0, 0.0]);
        let hit = query(&PILL, &high, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.point.z), (5.0 - 0.8, 1.6));
        assert!((hit.normal.x + 0.8).abs() < 1e-15 && (hit.normal.z - 0.6).abs() < 1e-15);
        // Over the pole, tangent to it, and just above.
        let pole = ray([-5.0, 0.0, 2.0], [1.0, 0.0, 0.0]);
        assert_eq!(
            t_normal_face(&PILL, &pole, Interval::FORWARD),
            Some((5.0, [0.0, 0.0, 1.0], true))
        );
        let over = ray([-5.0, 0.0, 2.0 + 1e-15], [1.0, 0.0, 0.0]);
        assert_eq!(query(&PILL, &over, Interval::FORWARD), None);
        // Down the side's surface onto the top ball: tangent all along, touching at the rim.
        let rim = ray([1.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        let hit = query(&PILL, &rim, Interval::FORWARD).unwrap();
        assert_eq!(
            (hit.normal, hit.front_face),
            (Vec3::new(1.0, 0.0, 0.0), true)
        );
        assert!((hit.t - 4.0).abs() < 1e-7, "{hit:?}");
        let beside = ray([1.0 + 1e-15, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(query(&PILL, &beside, Interval::FORWARD), None);
        // Diagonally onto the rim, where the side meets the ball (whose roots are 1 and 2):
        // one normal.
        let corner = ray([-2.0, 0.0, 2.0], [1.0, 0.0, -1.0]);
        assert_eq!(
            t_normal_face(&PILL, &corner, Interval::FORWARD),
            Some((1.0, [-1.0, 0.0, 0.0], true))
        );
        // Just above it, the ball.
        let above = ray([-2.0, 0.0, 2.0 + 1e-6], [1.0, 0.0, -1.0]);
        let hit = query(&PILL, &above, Interval::FORWARD).unwrap();
        assert!(hit.point.z > 1.0 && hit.normal.z > 0.0, "{hit:?}");
        // Beside the balls, crossing both caps' planes outside their rims: past the side.
        let past = ray([1.5, 0.0, -5.0], [0.0, 0.1, 1.0]);
        assert_eq!(query(&PILL, &past, Interval::FORWARD), None);
    }

    #[test]
    fn rays_beyond_the_caps_meet_only_the_ball() {
        // Crossing both caps' planes outside the rims, meeting the infinite cylinder above
        // the top cap only: through the top ball.
        let r = ray([-3.0, 0.0, 1.5], [1.0, 0.0, 0.01]);
        let hit = query(&PILL, &r, Interval::FORWARD).unwrap();
        assert!(hit.point.z > 1.0 && hit.front_face, "{hit:?}");
        let b = Sphere::new(Vec3::new(0.0, 0.0, 1.0), 1.0);
        assert_eq!(query(&b, &r, Interval::FORWARD), Some(hit));
        // Above the top's plane, within the infinite cylinder's reach but past the ball.
        let r = ray([-3.0, 0.0, 1.9], [1.0, 0.0, 0.0]);
        let over = ray([-3.0, 0.9, 1.9], [1.0, 0.0, 0.0]);
        assert!(query(&PILL, &r, Interval::FORWARD).is_some());
        assert_eq!(query(&PILL, &over, Interval::FORWARD), None);
    }

    #[test]
    fn the_exit_through_a_ball_whose_entry_is_inside_the_capsule() {
        // In through the side at t = 1, out through the top ball, whose entry (t ≈ 1.09) lies
        // inside the capsule: on [1.05, 10] the exit, t = (7 + √7)/4.
        let r = ray([-2.0, 0.0, -0.5], [1.0, 0.0, 1.0]);
        let exit = query(&PILL, &r, Interval::new(1.05, 10.0)).unwrap();
        assert!(
            (exit.t - (7.0 + 7f64.sqrt()) / 4.0).abs() < 1e-15,
            "{exit:?}"
        );
        assert!(!exit.front_face);
        assert_eq!(query(&PILL, &r, Interval::FORWARD).unwrap().t, 1.0);
    }

    #[test]
    fn interval_ends_are_inclusive_and_roots_behind_need_a_negative_start() {
        let r = ray([0.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(
            t_normal_face(&PILL, &r, Interval::new(3.0, 3.0)).map(|x| x.0),
            Some(3.0)
        );
        assert_eq!(
            t_normal_face(&PILL, &r, Interval::new(6.0, 9.0)),
            Some((7.0, [0.0, 0.0, -1.0], false))
        );
        assert_eq!(query(&PILL, &r, Interval::new(0.0, 2.999)), None);
        assert_eq!(query(&PILL, &r, Interval::new(3.001, 6.999)), None);
        assert_eq!(query(&PILL, &r, Interval::new(9.0, 0.0)), None);
        let away = ray([0.0, 0.0, 5.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&PILL, &away, Interval::FORWARD), None);
        assert_eq!(
            t_normal_face(&PILL, &away, Interval::new(-10.0, 0.0)).map(|x| x.0),
            Some(-7.0)
        );
        let side_away = ray([3.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
        assert_eq!(query(&PILL, &side_away, Interval::FORWARD), None);
    }

    #[test]
    fn invalid_shapes_and_non_finite_fields_miss() {
        axial_shape_rejects_bad_input(|c, h, r| Capsule::new(c, Axis::Z, h, r));
        // A segment whose far end is beyond the range: floats solve it centred on the capsule
        // (fixed point leaves a segment end outside its domain out).
        let long = Capsule::new(Vec3::new(0.0f32, 0.0, 3e38), Axis::Z, 2e38, 1e37);
        let r = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0));
        let hit = query(&long, &r, Interval::FORWARD).unwrap();
        assert!((hit.t / 0.9e38 - 1.0).abs() < 1e-6 && hit.normal == Vec3::new(0.0, 0.0, -1.0));
    }

    /// A query scaled by `2^k` (exactly) out of the moderate range reports `t·2^k`, its point
    /// scaled and the same normal: the rescaled path gives the moderate path's bits.
    #[test]
    fn scaled_queries_give_the_same_bits() {
        let rays = [
            ([0.2f32, -0.1, 5.3], [0.05f32, 0.1, -1.0]),
            ([-3.0, 0.3, 0.2], [1.0, 0.01, 0.02]),
            ([-3.0, 0.3, 1.2], [1.0, 0.01, 0.02]),
            ([0.1, 0.2, 0.3], [0.3, -0.7, 0.2]),
        ];
        testing::scaled_queries_give_the_same_bits(
            |h, r| Capsule::new(Vec3::new(0.0f32, 0.0, 0.0), Axis::Z, h, r),
            &rays,
        );
    }

    #[test]
    fn a_capsule_of_length_zero_is_its_ball() {
        let pill = Capsule::new(Vec3::new(1.0, 2.0, 3.0), Axis::Y, 0.0, 0.5);
        let ball = Sphere::new(Vec3::new(1.0, 2.0, 3.0), 0.5);
        for (o, d) in [
            ([-4.0, 2.1, 3.2], [1.0, 0.0, 0.0]),
            ([1.0, -4.0, 3.0], [0.0, 1.0, 0.0]),
            ([1.1, 2.0, 3.0], [0.3, -0.2, 0.1]),
        ] {
            let r = ray(o, d);
            let (a, b) = (
                query(&pill, &r, Interval::FORWARD),
                query(&ball, &r, Interval::FORWARD),
            );
            assert_eq!(
                a.map(|h| (h.t, h.front_face)),
                b.map(|h| (h.t, h.front_face))
            );
        }
    }

    #[test]
    fn bounding_box_holds_the_capsule() {
        let c = Capsule::new(Vec3::new(1.0f32, 2.0, 3.0), Axis::Y, 4.0, 0.5);
        let b = c.bounding_box();
        assert!(b.min.x <= 0.5 && b.max.x >= 1.5 && b.min.y <= -2.5 && b.max.y >= 6.5);
        assert!(b.min.z <= 2.5 && b.max.z >= 3.5 && b.max.y < 6.51);
    }

    /// Q16: the poles and the rim exactly, a step outside them a miss, and the exit through a
    /// ball whose entry lies in the interval.
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_decides_exactly() {
        use crate::fixed_point::Q16;
        let q = Q16::from_int;
        let step = Q16::from_bits(1);
        let pill = Capsule::new(Vec3::new(q(0), q(0), q(0)), Axis::Z, q(1), q(1));
        let level = |z: Q16| Ray::new(Vec3::new(-q(5), q(0), z), Vec3::new(q(1), q(0), q(0)));
        let hit = pill.closest_hit(&level(q(2)), Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.normal), (q(5), Vec3::new(q(0), q(0), q(1))));
        assert!(pill.any_hit(&level(q(2)), Interval::FORWARD));
        assert!(!pill.any_hit(&level(q(2) + step), Interval::FORWARD));
        assert!(
            pill.closest_hit(&level(q(2) + step), Interval::FORWARD)
                .is_none()
        );
        let down = |x: Q16| Ray::new(Vec3::new(x, q(0), q(5)), Vec3::new(q(0), q(0), -q(1)));
        assert!(pill.any_hit(&down(q(1)), Interval::FORWARD));
        assert!(!pill.any_hit(&down(q(1) + step), Interval::FORWARD));
        let r = Ray::new(
            Vec3::new(-q(2), q(0), -Q16::from_bits(1 << 15)),
            Vec3::new(q(1), q(0), q(1)),
        );
        let interval = Interval::new(Q16::from_bits(0x1_0ccc), q(10)); // 1.05
        let exit = pill.closest_hit(&r, interval).unwrap();
        assert!(
            (exit.t.to_f64() - (7.0 + 7f64.sqrt()) / 4.0).abs() < 2e-5,
            "{exit:?}"
        );
        assert!(!exit.front_face && pill.any_hit(&r, interval));
        assert_eq!(pill.closest_hit(&r, Interval::FORWARD).unwrap().t, q(1));
    }

    /// Found by the fuzzer (Q24): from inside, both balls' entries behind the interval's start
    /// or in it, a direction component at the domain's negative end (whose negation is outside
    /// it): the exit through the far ball.
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_exit_through_a_ball_from_inside() {
        use crate::fixed_point::Q24;
        let q = |x: f64| Q24::from_f64(x).unwrap();
        let pill = Capsule::new(
            Vec3::new(q(-0.004), q(-55808.812), q(0.996)),
            Axis::X,
            q(1536.0),
            q(65535.0),
        );
        let r = Ray::new(
            Vec3::new(q(0.0), q(0.0), q(0.0)),
            Vec3::new(q(-1048576.0), q(0.0), q(-524544.0)),
        );
        let interval = Interval::new(q(-0.004), q(249.99));
        let exit = pill.closest_hit(&r, interval).unwrap();
        assert_eq!((exit.t, exit.front_face), (q(0.03), false));
        assert!(pill.any_hit(&r, interval));
    }
}
