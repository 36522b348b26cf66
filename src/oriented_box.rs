//! Ray–oriented-box intersection: a solid box turned by a rotation, with the face it is hit on.
//!
//! # Method
//!
//! The box of centre `C`, orthonormal axes `a_0, a_1, a_2` and half extents `h` is the set
//! `|a_i · (p − C)| ≤ h_i` on every axis: three slabs, each with its own direction. The ray
//! `O + tD` in the box's frame is `o + t·d` with `o_i = a_i · (O − C)` and `d_i = a_i · D`,
//! and since the map is linear its `t` is the world's: the box's hit is the
//! [axis-aligned box](crate::cuboid)'s on `[−h, h]` in that frame (Kay and Kajiya's slab
//! method with the Williams–Barrus–Morley–Shirley sign choice), as Embree and parry3d cast
//! a ray on a transformed shape. Whatever the axes, the shape is exactly the one the kernel
//! tests (the parallelepiped those slabs bound); [`OrientedBox::try_new`] checks that they are
//! orthonormal, so that it is a box and its normals are unit.
//!
//! Floats form `o` and `d` (18 products, rounded) and take the box kernel's steps on them.
//! Fixed point keeps `o_i` and `d_i` exact ([`Scalar::E2`], 64 bits) and decides as the box
//! kernel does, by cross-multiplication, one degree up: `n_i·d_j ≤ n_j·d_i` on products of
//! degree four ([`Scalar::E4`], 128 bits, at most five comparisons a query). A crossing's `t`
//! is its exact quotient rounded to the step, like the box's.
//!
//! The surface is the six closed faces: the entry in the interval is a front-face hit, else
//! the exit is a back-face hit (an origin inside), edges and corners included. The normal is
//! the face's axis `±a_i` as stored (unit if the axes are), the point `O + tD`.
//!
//! # Exit order
//!
//! 1. Fixed point: any input outside [`Scalar::DOMAIN`] or an invalid interval end: miss.
//!    Floats: `O − C` or `D` non-zero with every component below `2⁸` times
//!    [`MIN_POSITIVE`](crate::Exact::MIN_POSITIVE), or an axis with every component below
//!    `1/16` (where a product's underflow could outweigh the rounding): miss, before any
//!    division. The local ray is formed (18 products) in the same step.
//! 2. An interval from `t ≥ 0` and the local origin outside a slab with the local direction
//!    not towards it: miss, before any division (fixed point: by more than the rounding of
//!    `t = 0`).
//! 3. Floats: the box kernel's steps 3 to 5 on the local ray (three divisions). Fixed point:
//!    the exact entry and exit by cross-multiplication, then the interval against each
//!    crossing, without a division.
//! 4. `t` of the face in the interval (the entry, else the exit); floats reject a `t` or a
//!    point `O + tD` that is not finite. Fixed point's `any_hit` returns here unless the point
//!    might be out of range (then it divides to know); `closest_hit` divides once for `t`.
//!
//! There is no square root: the normal is an axis.
//!
//! # Error bound
//!
//! Measured by `tests/oriented_box.rs` against
//! [`reference::ray_oriented_box`](crate::reference::ray_oriented_box) on 500,000 cases per
//! type (random rotations; uniform, grazing an edge or a corner, origins inside, flat boxes,
//! scaled by 10^±6 (f32) or 10^±60 (f64); 400,000 unscaled for the fixed-point types), in the
//! units of [`ErrorBound`](crate::ErrorBound):
//!
//! | type | band | t | normal |
//! |------|------|---|--------|
//! | f32 | 16ε | 4ε | 2ε |
//! | f64 | 16ε | 4ε | 2ε |
//! | Q16, Q24 | 10⁻⁶ steps | ½ step | 2 steps |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured are in the README's accuracy table,
//! which `.ci/accuracy-table` writes from that test's output. A float local value carries the
//! rounding of a difference and a three-term dot product (a few `ε` of `|O − C|` or `|D|`),
//! which the box kernel's own roundings add to: a decision can go wrong only where two slab
//! ends lie within that of each other relative to the scene. The normal is the stored axis,
//! whose distance from unit length is its own rounding. Fixed point's decisions are exact;
//! its `t` is the exact quotient rounded to the step, its normal the axis rounded to the step.
//!
//! # Domain
//!
//! Floats: finite centre, axes, half extents, origin and direction; `O − C` and `D` each zero
//! or with a component of at least `2⁸·MIN_POSITIVE` (about `3.0e-36` in `f32`, `5.7e-306` in
//! `f64`), each axis with a component of at least `1/16` (a unit axis has one of at least
//! `1/√3`), the local origin and direction finite, and then the [box's](crate::cuboid) domain
//! for the local ray on `[−h, h]`; a finite `O + tD`. Outside it the query is a miss, never a wrong or
//! non-finite hit: `tests/extreme.rs` checks 10⁶ `f32` cases across the whole exponent range
//! and 10⁶ `f64` cases scaled across it, with no wrong hit and no wrong miss inside the domain.
//! Fixed point: centre, axes, half extents, origin and direction within [`Scalar::DOMAIN`], the
//! interval's ends valid (a point out of the type's range is a miss); none there either, over
//! 10⁶ cases per type across the whole bit range.

use crate::aabb::Aabb;
use crate::cuboid::{Crossing, Cuboid, Face, exact_bounds, first_within};
use crate::error::{InputError, vec_in_domain};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::shape::Shape;
use crate::vec3::{Axis, Vec3};

/// A solid box of centre `center` and half extents `half_extents` along orthonormal `axes`,
/// hit on its surface, with the [`Face`] it is hit on (`MinX` is the face on `−axes[0]`).
///
/// ```
/// use isect::cuboid::Face;
/// use isect::oriented_box::OrientedBox;
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// // A crate turned 90° about y: its local x is the world's −z.
/// let axes = [Vec3::new(0.0, 0.0, -1.0), Vec3::new(0.0, 1.0, 0.0), Vec3::new(1.0, 0.0, 0.0)];
/// let crate_ = OrientedBox::new(Vec3::new(0.0f32, 0.0, 0.0), axes, Vec3::new(2.0, 1.0, 1.0));
/// let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::new(0.0, 0.0, -1.0));
/// let (hit, face) = crate_.closest_hit_face(&ray, Interval::FORWARD).unwrap();
/// assert_eq!((hit.t, face, hit.normal), (3.0, Face::MinX, Vec3::new(0.0, 0.0, 1.0)));
/// assert!(crate_.any_hit(&ray, Interval::FORWARD));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct OrientedBox<S> {
    /// The centre.
    pub center: Vec3<S>,
    /// The box's own x, y and z axes in world coordinates: the rows of its rotation.
    pub axes: [Vec3<S>; 3],
    /// Half the box's size along each of its axes.
    pub half_extents: Vec3<S>,
}

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(shape OrientedBox, "oriented_box",
    f32: [16.0, 4.0, 2.0, 0.0], f64: [16.0, 4.0, 2.0, 0.0], Q16: [1e-6, 0.5, 2.0, 0.0], Q24: [1e-6, 0.5, 2.0, 0.0]);

impl<S> OrientedBox<S> {
    /// The box of `center` and `half_extents` along `axes` (unchecked: see
    /// [`OrientedBox::try_new`]).
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::oriented_box::OrientedBox;
    ///
    /// const AXES: [Vec3<f32>; 3] = [Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 0.0, 1.0)];
    /// const PLINTH: OrientedBox<f32> = OrientedBox::new(Vec3::new(0.0, 0.5, 0.0), AXES, Vec3::new(1.0, 0.5, 1.0));
    /// assert_eq!(PLINTH.half_extents.y, 0.5);
    /// ```
    #[inline]
    pub const fn new(center: Vec3<S>, axes: [Vec3<S>; 3], half_extents: Vec3<S>) -> Self {
        Self {
            center,
            axes,
            half_extents,
        }
    }
}

impl<S: Scalar> OrientedBox<S> {
    /// The box, checked: every value finite and within [`Scalar::DOMAIN`], half extents not
    /// negative ([`InputError::Empty`]), the axes orthonormal to within `2⁻¹⁰` plus eight of
    /// the type's steps in each dot product ([`InputError::NotOrthonormal`]), and the box's
    /// bounding box within the domain.
    ///
    /// ```
    /// use isect::oriented_box::OrientedBox;
    /// use isect::{InputError, Vec3};
    ///
    /// let s = core::f32::consts::FRAC_1_SQRT_2;
    /// let turned = [Vec3::new(s, 0.0, -s), Vec3::new(0.0, 1.0, 0.0), Vec3::new(s, 0.0, s)];
    /// assert!(OrientedBox::try_new(Vec3::ZERO, turned, Vec3::new(1.0, 1.0, 1.0)).is_ok());
    /// let sheared = [Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.5, 1.0, 0.0), Vec3::new(0.0, 0.0, 1.0)];
    /// let bad = OrientedBox::try_new(Vec3::ZERO, sheared, Vec3::new(1.0f32, 1.0, 1.0));
    /// assert_eq!(bad, Err(InputError::NotOrthonormal));
    /// ```
    pub fn try_new(
        center: Vec3<S>,
        axes: [Vec3<S>; 3],
        half_extents: Vec3<S>,
    ) -> Result<Self, InputError> {
        let center = vec_in_domain(center)?;
        let half_extents = vec_in_domain(half_extents)?;
        for axis in axes {
            vec_in_domain(axis)?;
        }
        let h = half_extents;
        if !(h.x >= S::ZERO && h.y >= S::ZERO && h.z >= S::ZERO) {
            return Err(InputError::Empty);
        }
        let tolerance = S::from_f64(1.0 / 1024.0) + S::from_int(8) * S::MIN_POSITIVE;
        for (i, a) in axes.iter().enumerate() {
            for (j, b) in axes.iter().enumerate() {
                let expected = if i == j { S::ONE } else { S::ZERO };
                let dot: S = a.dot(*b);
                if !((dot - expected).abs() <= tolerance) {
                    return Err(InputError::NotOrthonormal);
                }
            }
        }
        let shape = Self::new(center, axes, half_extents);
        let bounds = shape.bounding_box();
        vec_in_domain(bounds.min)?;
        vec_in_domain(bounds.max)?;
        Ok(shape)
    }

    /// The closest hit, with the face it is on.
    ///
    /// ```
    /// use isect::cuboid::Face;
    /// use isect::oriented_box::OrientedBox;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let s = core::f32::consts::FRAC_1_SQRT_2;
    /// // A unit cube turned 45° about z, its corner pointing along +x.
    /// let axes = [Vec3::new(s, s, 0.0), Vec3::new(-s, s, 0.0), Vec3::new(0.0, 0.0, 1.0)];
    /// let diamond = OrientedBox::new(Vec3::ZERO, axes, Vec3::new(0.5, 0.5, 0.5));
    /// let ray = Ray::new(Vec3::new(3.0, 0.1, 0.0), Vec3::new(-1.0, 0.0, 0.0));
    /// let (hit, face) = diamond.closest_hit_face(&ray, Interval::FORWARD).unwrap();
    /// assert_eq!(face, Face::MaxX); // the face on +axes[0], below the corner
    /// assert!((hit.t - (3.0 - (s - 0.1))).abs() < 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn closest_hit_face(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<(Hit<S>, Face)> {
        let crossing = self.crossing(ray, interval)?;
        let hit = self.hit(ray, &crossing)?;
        Some((hit, crossing.face))
    }

    /// The hit of a crossing: fixed point divides for `t` here and misses a point out of the
    /// type's range; floats checked theirs in [`OrientedBox::crossing`].
    #[inline(always)]
    fn hit(&self, ray: &Ray<S>, crossing: &Crossing<S>) -> Option<Hit<S>> {
        let Crossing {
            face, front_face, ..
        } = *crossing;
        let t = if S::EXACT_HITS {
            S::ratio2(crossing.num, crossing.den)
        } else {
            crossing.t
        };
        let point = if S::EXACT_HITS {
            ray.at_exact(t)
        } else {
            ray.at(t)
        };
        let axis = self.axes[face.axis() as usize];
        let hit = Hit {
            t,
            point,
            normal: if face.is_max() { axis } else { -axis },
            front_face,
            barycentric: None,
        };
        (t.is_finite() && point.is_finite()).then_some(hit)
    }

    /// The first face crossed in the interval (floats: with a finite `t` and `O + tD`).
    #[inline(always)]
    fn crossing(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Crossing<S>> {
        if S::EXACT_HITS {
            return self.exact_crossing(ray, interval);
        }
        let local = self.local_ray(ray)?;
        let h = self.half_extents;
        let crossing = Cuboid::new(-h, h).crossing(&local, interval)?;
        ray.at(crossing.t).is_finite().then_some(crossing)
    }

    /// Floats (step 1): the ray in the box's frame, `None` where a product's underflow could
    /// matter against the query's length scale: `O − C` and `D` each zero or with a component
    /// of at least `2⁸·MIN_POSITIVE`, and each axis with one of at least `1/16`. Then every
    /// local value is within its three-term dot product's rounding (a few `ε` of
    /// `|a_i|·|O − C|` or `|a_i|·|D|`) plus three half units of the least subnormal, below
    /// `ε/8` of those. A local value that overflowed is not finite, which the box's steps
    /// reject.
    #[inline(always)]
    fn local_ray(&self, ray: &Ray<S>) -> Option<Ray<S>> {
        let f = ray.origin - self.center;
        let d = ray.direction;
        let [x, y, z] = self.axes;
        let local = Ray::new(
            Vec3::new(x.dot(f), y.dot(f), z.dot(f)),
            Vec3::new(x.dot(d), y.dot(d), z.dot(d)),
        );
        // One compare a component (a `NaN` is not large), no branch between them.
        let large = |v: Vec3<S>, floor: S| {
            let at_least = |c: S| u8::from(c.abs() >= floor);
            (at_least(v.x) | at_least(v.y) | at_least(v.z)) != 0
        };
        let zero = |v: Vec3<S>| (v.x == S::ZERO) & (v.y == S::ZERO) & (v.z == S::ZERO);
        let scale = S::MIN_POSITIVE * S::from_int(1 << 8);
        let unit = S::ONE / S::from_int(16);
        let resolved = (zero(f) | large(f, scale))
            & (zero(d) | large(d, scale))
            & large(x, unit)
            & large(y, unit)
            & large(z, unit);
        resolved.then_some(local)
    }

    /// Fixed point: the local frame's values exact in degree two, the slabs decided by the box
    /// kernel's exact test on them.
    #[inline(always)]
    fn exact_crossing(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Crossing<S>> {
        let [x, y, z] = self.axes;
        let outside = self.center.outside_domain()
            | self.half_extents.outside_domain()
            | x.outside_domain()
            | y.outside_domain()
            | z.outside_domain()
            | ray.outside(interval);
        if outside != 0 {
            return None;
        }
        let f = ray.origin.exact() - self.center.exact();
        let d = ray.direction.exact();
        let one = S::ONE.exact();
        let h = self.half_extents.exact();
        let local = |axis: Vec3<S>| -> (S::E2, S::E2) {
            let a = axis.exact();
            (a.dot(f), a.dot(d))
        };
        let ((ox, dx), (oy, dy), (oz, dz)) = (local(x), local(y), local(z));
        let (o, d) = (Vec3::new(ox, oy, oz), Vec3::new(dx, dy, dz));
        let half = Vec3::new(h.x * one, h.y * one, h.z * one);
        let slabs = [-half - o, half - o, d];
        // As the box's step 2: past `t = 0` by more than its rounding, `2·gap > speed·step`.
        let (two, step) = (S::from_int(2).exact(), S::MIN_POSITIVE.exact());
        let behind = |gap: S::E2, speed: S::E2| gap * two > speed * step;
        let ends = exact_bounds(slabs, interval.min >= S::ZERO, behind)?;
        let crossing = first_within(ends, interval, |x| x)?;
        let sure = S::lands_in_range2(crossing.num, crossing.den, ray.direction.exact());
        (sure || self.hit(ray, &crossing).is_some()).then_some(crossing)
    }
}

impl<S: Scalar> Shape<S> for OrientedBox<S> {
    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        self.closest_hit_face(ray, interval).map(|(hit, _)| hit)
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.crossing(ray, interval).is_some()
    }

    /// The box's extent on each world axis, `Σ_i h_i·|a_ij|`, rounded outward.
    #[inline]
    fn bounding_box(&self) -> Aabb<S> {
        let h = self.half_extents;
        let [x, y, z] = self.axes;
        let reach = |axis: Axis| {
            let sum = h.x * x[axis].abs() + h.y * y[axis].abs() + h.z * z[axis].abs();
            // Floats: over the sum's roundings; fixed point: over its three half steps.
            S::widened(S::ZERO, sum).1 + S::MIN_POSITIVE + S::MIN_POSITIVE
        };
        let extent = Vec3::new(reach(Axis::X), reach(Axis::Y), reach(Axis::Z));
        Aabb::new(self.center - extent, self.center + extent).rounded_outward()
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::testing::{NON_FINITE, poisoned, query, ray};

    const S: f64 = core::f64::consts::FRAC_1_SQRT_2;

    /// The unit cube about the origin turned 45° about z: a corner's edge along z at x = ±√½.
    const DIAMOND: OrientedBox<f64> = OrientedBox::new(
        Vec3::new(0.0, 0.0, 0.0),
        [
            Vec3::new(S, S, 0.0),
            Vec3::new(-S, S, 0.0),
            Vec3::new(0.0, 0.0, 1.0),
        ],
        Vec3::new(0.5, 0.5, 0.5),
    );

    const IDENTITY: [Vec3<f64>; 3] = [
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(0.0, 0.0, 1.0),
    ];

    /// Unturned, the box gives the axis-aligned box's answers, faces and normals.
    #[test]
    fn unturned_it_is_the_axis_aligned_box() {
        let (min, max) = (Vec3::new(-1.0, 0.0, -2.0), Vec3::new(1.0, 3.0, 2.0));
        let aligned = Cuboid::new(min, max);
        let turned = OrientedBox::new((min + max) * 0.5, IDENTITY, (max - min) * 0.5);
        let rays = [
            ray([-3.0, 1.0, 0.5], [1.0, 0.1, 0.0]),
            ray([0.5, 5.0, 0.5], [0.0, -2.0, 0.1]),
            ray([0.0, 1.0, 0.0], [0.3, 0.2, 1.0]),
            ray([0.0, 1.0, 9.0], [0.0, 0.0, 1.0]),
        ];
        for r in rays {
            let a = aligned.closest_hit_face(&r, Interval::FORWARD);
            let b = turned.closest_hit_face(&r, Interval::FORWARD);
            assert_eq!(
                a.map(|(h, f)| (h.t, h.normal, f)),
                b.map(|(h, f)| (h.t, h.normal, f))
            );
        }
    }

    #[test]
    fn every_face_of_a_turned_box_from_outside_and_inside() {
        for (face, axis) in Face::ALL.into_iter().map(|f| (f, f.axis() as usize)) {
            let sign = if face.is_max() { 1.0 } else { -1.0 };
            let out = DIAMOND.axes[axis] * sign;
            // From two units out along the face's normal, towards the centre: t = 1.5.
            let r = Ray::new(out * 2.0, -out);
            let (hit, got) = DIAMOND.closest_hit_face(&r, Interval::FORWARD).unwrap();
            assert_eq!(got, face);
            assert!((hit.t - 1.5).abs() < 1e-15 && hit.front_face);
            assert_eq!(hit.normal, out);
            // From the centre outwards: the same face, seen from inside.
            let inside = Ray::new(Vec3::ZERO, out);
            let exit = query(&DIAMOND, &inside, Interval::FORWARD).unwrap();
            assert!((exit.t - 0.5).abs() < 1e-15 && !exit.front_face);
        }
    }

    #[test]
    fn edges_count_and_just_past_them_misses() {
        // The edge at x = √½ (the corner of faces MaxX and MinY), met head on along −x.
        let edge = ray([2.0, 0.0, 0.0], [-1.0, 0.0, 0.0]);
        let hit = query(&DIAMOND, &edge, Interval::FORWARD).unwrap();
        assert!((hit.t - (2.0 - S)).abs() < 1e-15);
        // Beside the corner, passing it by 10⁻⁹ in y: a miss; 10⁻⁹ inside it: a hit.
        let corner = S;
        let past = ray([corner + 1e-9, -1.0, 0.0], [0.0, 1.0, 0.0]);
        assert_eq!(query(&DIAMOND, &past, Interval::FORWARD), None);
        let touching = ray([corner - 1e-9, -1.0, 0.0], [0.0, 1.0, 0.0]);
        assert!(query(&DIAMOND, &touching, Interval::FORWARD).is_some());
        // Over the top face z = 0.5, just above and just on it.
        let above = ray([-2.0, 0.0, 0.5 + 1e-12], [1.0, 0.0, 0.0]);
        assert_eq!(query(&DIAMOND, &above, Interval::FORWARD), None);
        let along = ray([-2.0, 0.0, 0.5], [1.0, 0.0, 0.0]);
        assert!(query(&DIAMOND, &along, Interval::FORWARD).is_some());
    }

    #[test]
    fn interval_ends_flat_and_empty_boxes() {
        let toward = ray([0.0, 0.0, 3.0], [0.0, 0.0, -1.0]);
        assert_eq!(
            query(&DIAMOND, &toward, Interval::new(2.5, 2.5)).map(|h| h.t),
            Some(2.5)
        );
        assert_eq!(query(&DIAMOND, &toward, Interval::new(0.0, 2.49)), None);
        assert_eq!(query(&DIAMOND, &toward, Interval::new(3.51, 9.0)), None);
        // Behind the origin on an interval reaching back.
        let away = ray([0.0, 0.0, 3.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&DIAMOND, &away, Interval::FORWARD), None);
        assert_eq!(
            query(&DIAMOND, &away, Interval::new(-9.0, 0.0)).map(|h| h.t),
            Some(-3.5)
        );
        // A turned sheet (zero thickness on its z) is hit; a negative extent is empty.
        let sheet = OrientedBox::new(Vec3::ZERO, DIAMOND.axes, Vec3::new(0.5, 0.5, 0.0));
        assert_eq!(
            query(&sheet, &toward, Interval::FORWARD).map(|h| h.t),
            Some(3.0)
        );
        let empty = OrientedBox::new(Vec3::ZERO, DIAMOND.axes, Vec3::new(0.5, -0.5, 0.5));
        assert_eq!(query(&empty, &toward, Interval::FORWARD), None);
        // The zero direction meets no face, even from inside.
        let still = ray([0.0; 3], [0.0; 3]);
        assert_eq!(query(&DIAMOND, &still, Interval::new(-1.0, 1.0)), None);
    }

    #[test]
    fn non_finite_fields_miss() {
        let good = ray([0.0, 0.0, 3.0], [0.0, 0.0, -1.0]);
        let wide = Interval::new(-f64::INFINITY, f64::INFINITY);
        assert!(query(&DIAMOND, &good, wide).is_some());
        for o in poisoned(good.origin) {
            assert_eq!(query(&DIAMOND, &Ray::new(o, good.direction), wide), None);
        }
        for d in poisoned(good.direction) {
            assert_eq!(query(&DIAMOND, &Ray::new(good.origin, d), wide), None);
        }
        for c in poisoned(DIAMOND.center) {
            assert_eq!(
                query(
                    &OrientedBox {
                        center: c,
                        ..DIAMOND
                    },
                    &good,
                    wide
                ),
                None
            );
        }
        for h in poisoned(DIAMOND.half_extents) {
            let b = OrientedBox {
                half_extents: h,
                ..DIAMOND
            };
            assert_eq!(query(&b, &good, wide), None);
        }
        for i in 0..3 {
            for a in poisoned(DIAMOND.axes[i]) {
                let mut axes = DIAMOND.axes;
                axes[i] = a;
                assert_eq!(query(&OrientedBox { axes, ..DIAMOND }, &good, wide), None);
            }
        }
        for b in NON_FINITE {
            let from_b = query(&DIAMOND, &good, Interval::new(b, 10.0));
            assert_eq!(from_b.is_some(), b == f64::NEG_INFINITY);
        }
    }

    /// Offsets and directions too small against the least subnormal are outside the domain, a
    /// miss; just inside it, and with a subnormal direction component whose products
    /// underflow, the turned box still hits right.
    #[test]
    fn extreme_scales_miss_or_hit_right() {
        let tiny = 2f64.powi(-1010);
        let b = OrientedBox::new(Vec3::ZERO, DIAMOND.axes, Vec3::new(tiny, tiny, tiny));
        let down = Vec3::new(0.0, 0.0, -2f64.powi(-30));
        let r = Ray::new(Vec3::new(0.0, 0.0, 3.0 * tiny), down);
        let hit = query(&b, &r, Interval::FORWARD).unwrap();
        assert_eq!(hit.t, 2.0 * tiny * 2f64.powi(30));
        // A subnormal direction component makes a local one subnormal: its inverse overflows,
        // outside the box's domain, a miss.
        let sub = f64::MIN_POSITIVE / 8.0;
        let tilted = Ray::new(r.origin, Vec3::new(sub, 0.0, down.z));
        assert_eq!(query(&b, &tilted, Interval::FORWARD), None);
        // Axes with subnormal components: their products with a small direction component
        // underflow, lost in the rounding of the others; the unit cube is still hit right.
        let axes = [
            Vec3::new(1.0, sub, 0.0),
            Vec3::new(-sub, 1.0, 0.0),
            Vec3::new(0.0, 0.0, 1.0),
        ];
        let cube = OrientedBox::new(Vec3::ZERO, axes, Vec3::new(0.5, 0.5, 0.5));
        let r = Ray::new(Vec3::new(-3.0, 0.25, 0.1), Vec3::new(1.0, 1e-10, 0.0));
        assert_eq!(query(&cube, &r, Interval::FORWARD).map(|h| h.t), Some(2.5));
        // Scaled down to 2^−1016, the offset from the centre is below 2⁸·MIN_POSITIVE: a miss.
        let small = 2f64.powi(-1016);
        let b = OrientedBox::new(Vec3::ZERO, DIAMOND.axes, Vec3::new(small, small, small));
        let r = Ray::new(Vec3::new(0.0, 0.0, 3.0 * small), down);
        assert_eq!(query(&b, &r, Interval::FORWARD), None);
        // The diamond scaled by 2^±900, the direction by 2^∓100.
        for k in [-900, 900] {
            let s = 2f64.powi(k);
            let big = OrientedBox::new(
                Vec3::ZERO,
                DIAMOND.axes,
                Vec3::new(0.5 * s, 0.5 * s, 0.5 * s),
            );
            let d = 2f64.powi(-k / 9);
            let r = ray([0.0, 0.0, 2.0 * s], [0.0, 0.0, -d]);
            let hit = query(&big, &r, Interval::FORWARD).unwrap();
            assert_eq!(hit.t, 1.5 * s / d);
        }
        // Local values that overflow: a miss.
        let max = f64::MAX;
        let r = ray([max, max, 0.0], [-1.0, 0.0, 0.0]);
        assert_eq!(query(&DIAMOND, &r, Interval::FORWARD), None);
    }

    #[test]
    fn try_new_checks_domain_extents_and_axes() {
        assert!(OrientedBox::try_new(Vec3::ZERO, DIAMOND.axes, DIAMOND.half_extents).is_ok());
        let nan = Vec3::new(f64::NAN, 0.0, 0.0);
        assert_eq!(
            OrientedBox::try_new(nan, IDENTITY, Vec3::new(1.0, 1.0, 1.0)),
            Err(InputError::NotFinite)
        );
        assert_eq!(
            OrientedBox::try_new(Vec3::ZERO, IDENTITY, Vec3::new(1.0, -1.0, 1.0)),
            Err(InputError::Empty)
        );
        let long = [IDENTITY[0] * 1.01, IDENTITY[1], IDENTITY[2]];
        assert_eq!(
            OrientedBox::try_new(Vec3::ZERO, long, Vec3::new(1.0, 1.0, 1.0)),
            Err(InputError::NotOrthonormal)
        );
        let twice = [IDENTITY[0], IDENTITY[0], IDENTITY[2]];
        assert_eq!(
            OrientedBox::try_new(Vec3::ZERO, twice, Vec3::new(1.0, 1.0, 1.0)),
            Err(InputError::NotOrthonormal)
        );
    }

    #[test]
    fn bounding_box_holds_the_turned_box() {
        let b = DIAMOND.bounding_box();
        let reach = 2.0 * 0.5 * S; // a half diagonal in the xy plane
        assert!(b.max.x >= reach && b.min.x <= -reach && b.max.x < reach + 1e-12);
        assert!(b.max.z >= 0.5 && b.min.z <= -0.5);
    }

    /// Q16: a turned box's edge exactly, a step beside it a miss, t to the step.
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_decides_exactly() {
        use crate::fixed_point::Q16;
        let q = |x: f64| Q16::from_f64(x).unwrap();
        let v = |x: f64, y: f64, z: f64| Vec3::new(q(x), q(y), q(z));
        let step = Q16::from_bits(1);
        // Turned by the 3-4-5 rotation about z: exact in Q16? 0.6 and 0.8 are not; the
        // rounded axes define the box exactly all the same.
        let axes = [v(0.6, 0.8, 0.0), v(-0.8, 0.6, 0.0), v(0.0, 0.0, 1.0)];
        let b = OrientedBox::new(v(0.0, 0.0, 0.0), axes, v(1.0, 1.0, 1.0));
        // Down onto the top face z = 1 at t = 1, exactly, and its interval end.
        let down = Ray::new(v(0.1, 0.2, 3.0), v(0.0, 0.0, -2.0));
        let (hit, face) = b
            .closest_hit_face(&down, Interval::new(q(0.0), q(1.0)))
            .unwrap();
        assert_eq!(
            (hit.t, face, hit.normal),
            (q(1.0), Face::MaxZ, v(0.0, 0.0, 1.0))
        );
        assert!(!b.any_hit(&down, Interval::new(q(0.0), q(1.0) - step)));
        // Along the top face's plane: on it a hit, a step above it a miss.
        let along = Ray::new(v(-3.0, 0.0, 1.0), v(1.0, 0.0, 0.0));
        assert!(b.any_hit(&along, Interval::FORWARD));
        let over = Ray::new(Vec3::new(q(-3.0), q(0.0), q(1.0) + step), v(1.0, 0.0, 0.0));
        assert!(!b.any_hit(&over, Interval::FORWARD));
        assert_eq!(b.closest_hit(&over, Interval::FORWARD), None);
        // Outside the domain: a miss.
        let mut far = b;
        far.half_extents.x = Q16::DOMAIN + step;
        assert!(!far.any_hit(&down, Interval::FORWARD));
        // The exact-arithmetic reference: x·a0 = 1 where the face MaxX is; from outside along
        // −a0 the hit is at t = 4 − 1 = 3 to the step.
        let a0 = axes[0];
        let r = Ray::new(a0 * q(4.0), -a0);
        let hit = b.closest_hit(&r, Interval::FORWARD).unwrap();
        assert!((hit.t.to_f64() - 3.0).abs() <= 2e-4, "{}", hit.t.to_f64());
    }
}
