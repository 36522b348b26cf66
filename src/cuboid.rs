//! Ray–box intersection: a solid axis-aligned box, with the face it is hit on.
//!
//! # Method
//!
//! The slab method of T. L. Kay and J. T. Kajiya, "Ray Tracing Complex Scenes", *SIGGRAPH*
//! 1986, as [`aabb`](crate::aabb) uses it, but exact where that test is conservative: the ray
//! is inside the box for the `t` where it is inside all three slabs
//! `min_i ≤ O_i + t·D_i ≤ max_i`. Per axis, the slab's near and far bound are picked by the
//! sign of `D_i` (A. Williams, S. Barrus, R. K. Morley and P. Shirley, "An Efficient and Robust
//! Ray–Box Intersection Algorithm", *Journal of Graphics Tools* 10(1), 2005), so that the
//! entry `t_in` is the largest near `t` and the exit `t_out` the smallest far `t`, each with
//! the face it lies on. An axis with `D_i = 0` has no `t`: the ray is inside that slab for
//! every `t` or for none, decided by comparing `O_i` with the bounds (no division).
//!
//! The box's surface is its six closed faces: a ray that meets the box (`t_in ≤ t_out`) hits
//! it at `t_in` on the entry face if that is in the interval (front face), else at `t_out` on
//! the exit face (back face: the origin is inside the box or the interval starts inside it),
//! as a sphere is hit at its near or far root. Edges and corners count (a ray touching an edge
//! has `t_in = t_out`); a flat box (`min_i = max_i`) is a rectangle; a box with `min_i > max_i`
//! on an axis is empty and never hit.
//!
//! Floats compute each slab's ends with the inverse direction and decide on those rounded
//! `t`. Fixed point decides exactly by cross-multiplication, as [`aabb`](crate::aabb) does:
//! `n_i/|D_i| ≤ f_j/|D_j|` as `n_i·|D_j| ≤ f_j·|D_i|`, with differences of coordinates
//! ([`Scalar::E1`], 32 bits) and their products ([`Scalar::E2`], 64 bits); the interval on the
//! quotient rounded to the step, division-free ([`Scalar::ratio_within2`]), and `closest_hit`
//! divides once for `t`.
//!
//! The hit point lies on its face: its coordinate on the face's axis is the face's own, the
//! other two are `O + tD`. The normal is the face's outward unit normal, exact.
//!
//! # Exit order
//!
//! 1. Fixed point: any input outside [`Scalar::DOMAIN`] or an invalid interval end: miss.
//! 2. An interval starting at `t ≥ 0` with the origin outside a slab and the direction not
//!    towards it: miss, before any division (most misses of random rays). Fixed point, which
//!    decides on `t` rounded to the step, first checks that the slab ends more than half a
//!    step before `t = 0` (two products).
//! 3. Floats, the common case: no direction component zero; three divisions (the inverse
//!    direction) and six products give the slab ends; if all six are finite and the entry
//!    and exit `t` are at least [`MIN_POSITIVE`](crate::Exact::MIN_POSITIVE) in magnitude
//!    (checked once, on the results: a `NaN`, an infinity, an overflow or an underflow
//!    anywhere shows there), the query is decided here: `t_in > t_out` or an empty box is a
//!    miss. Every other float query takes step 4.
//! 4. Per axis, floats: each slab end checked for the digits it kept, a slab the ray is
//!    parallel to by the origin's coordinate; fixed point: the cross-multiplied comparisons
//!    with the best entry and exit so far. The ray outside a slab it is parallel to, or
//!    `t_in > t_out`: miss.
//! 5. `t_in` in the interval: the entry face; else `t_out`: the exit face; else miss. Floats
//!    then reject a `t` or a point `O + tD` that is not finite. Fixed point's `any_hit`
//!    returns here, without a division; `closest_hit` divides once for `t`.
//!
//! There is no square root: the normal is an axis.
//!
//! # Error bound
//!
//! Measured by `tests/cuboid.rs` against [`reference::ray_cuboid`](crate::reference::ray_cuboid)
//! on 500,000 cases per type (uniform, grazing an edge or a corner, origins inside, flat boxes,
//! scaled by 10^±6 (f32) or 10^±60 (f64); 400,000 unscaled for the fixed-point types), in the
//! units of [`ErrorBound`](crate::ErrorBound):
//!
//! | type | band | t | normal |
//! |------|------|---|--------|
//! | f32 | 8ε | 2ε | 0 |
//! | f64 | 8ε | 2ε | 0 |
//! | Q16, Q24 | 10⁻⁶ steps | ½ step | 0 |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured are in the README's accuracy table,
//! which `.ci/accuracy-table` writes from that test's output. Each float slab end carries three
//! roundings (the difference, the inverse, the product), so a decision can go wrong only where
//! two ends lie within about `1.5ε` of each other relative to the scene: an edge or corner
//! grazed, a hit at an interval's end. The normal is exact outside that band. Fixed point's
//! decisions are exact; its `t` is the exact quotient rounded to the step.
//!
//! # Domain
//!
//! Floats: finite corners, origin and direction; for every axis with `D_i ≠ 0`, a finite
//! inverse `1/D_i` (`|D_i|` above about `2.9e-39` in `f32`, `5.6e-309` in `f64`), finite
//! differences `min_i − O_i` and `max_i − O_i`, and slab ends `(min_i − O_i)/D_i`,
//! `(max_i − O_i)/D_i` that are normal, zero from a zero difference, or beyond the largest
//! value (an overflow only moves a slab end where no `t` can reach); a finite hit `t` and
//! `O + tD`. Outside it the query is a miss, never a wrong or non-finite hit: `tests/extreme.rs`
//! checks 10⁶ `f32` cases across the whole exponent range and 10⁶ `f64` cases scaled across
//! it, with no wrong hit and no wrong miss inside the domain (by a factor of two from
//! `MIN_POSITIVE` and sixteen from `MAX`). Fixed point: corners, origin and direction within
//! [`Scalar::DOMAIN`], the interval's ends valid; none there either, over 10⁶ cases per type
//! across the whole bit range.

use crate::aabb::Aabb;
use crate::error::{InputError, vec_in_domain};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Arithmetic, Exact, Scalar};
use crate::shape::Shape;
use crate::vec3::{Axis, Vec3};
use core::ops::Mul;

/// A solid axis-aligned box, `min ≤ p ≤ max` on every axis, hit on its surface.
///
/// Unlike an [`Aabb`], whose test is a conservative cull for a bounding volume, a `Cuboid` is
/// a shape: its hits are exact in fixed point and right outside a narrow band in floats, with
/// the [`Face`] they are on.
///
/// ```
/// use isect::cuboid::{Cuboid, Face};
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// static CRATE: Cuboid<f32> = Cuboid::new(Vec3::new(-1.0, 0.0, -1.0), Vec3::new(1.0, 2.0, 1.0));
///
/// let ray = Ray::new(Vec3::new(0.0, 1.0, 5.0), Vec3::new(0.0, 0.0, -1.0));
/// let (hit, face) = CRATE.closest_hit_face(&ray, Interval::FORWARD).unwrap();
/// assert_eq!((hit.t, face), (4.0, Face::MaxZ));
/// assert_eq!(hit.normal, Vec3::new(0.0, 0.0, 1.0));
/// assert!(hit.front_face);
///
/// // From inside, the ray leaves through the far face, seen from behind.
/// let inside = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::new(1.0, 0.0, 0.0));
/// let exit = CRATE.closest_hit(&inside, Interval::FORWARD).unwrap();
/// assert_eq!((exit.t, exit.front_face), (1.0, false));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Cuboid<S> {
    /// The corner with the smallest coordinates.
    pub min: Vec3<S>,
    /// The corner with the largest coordinates.
    pub max: Vec3<S>,
}

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(shape Cuboid, "cuboid",
    f32: [8.0, 2.0, 0.0, 0.0], f64: [8.0, 2.0, 0.0, 0.0], Q16: [1e-6, 0.5, 0.0, 0.0], Q24: [1e-6, 0.5, 0.0, 0.0]);

/// One of a box's six faces: the side of an axis it bounds.
///
/// ```
/// use isect::Axis;
/// use isect::cuboid::Face;
///
/// let top = Face::new(Axis::Y, true);
/// assert_eq!((top, top.axis(), top.is_max(), top.index()), (Face::MaxY, Axis::Y, true, 3));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Face {
    /// `x = min.x`, facing `−x`.
    MinX,
    /// `x = max.x`, facing `+x`.
    MaxX,
    /// `y = min.y`, facing `−y`.
    MinY,
    /// `y = max.y`, facing `+y`.
    MaxY,
    /// `z = min.z`, facing `−z`.
    MinZ,
    /// `z = max.z`, facing `+z`.
    MaxZ,
}

impl Face {
    /// The six faces, in [`Face::index`] order.
    ///
    /// ```
    /// use isect::cuboid::Face;
    ///
    /// assert!(Face::ALL.iter().enumerate().all(|(i, f)| f.index() == i));
    /// ```
    pub const ALL: [Face; 6] = [
        Face::MinX,
        Face::MaxX,
        Face::MinY,
        Face::MaxY,
        Face::MinZ,
        Face::MaxZ,
    ];

    /// The face bounding `axis` from above (`max`) or below.
    ///
    /// ```
    /// use isect::Axis;
    /// use isect::cuboid::Face;
    ///
    /// assert_eq!(Face::new(Axis::Z, false), Face::MinZ);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(axis: Axis, max: bool) -> Self {
        match (axis, max) {
            (Axis::X, false) => Face::MinX,
            (Axis::X, true) => Face::MaxX,
            (Axis::Y, false) => Face::MinY,
            (Axis::Y, true) => Face::MaxY,
            (Axis::Z, false) => Face::MinZ,
            (Axis::Z, true) => Face::MaxZ,
        }
    }

    /// The axis the face is perpendicular to.
    ///
    /// ```
    /// use isect::Axis;
    /// use isect::cuboid::Face;
    ///
    /// assert_eq!(Face::MaxX.axis(), Axis::X);
    /// ```
    #[inline]
    #[must_use]
    pub const fn axis(self) -> Axis {
        match self {
            Face::MinX | Face::MaxX => Axis::X,
            Face::MinY | Face::MaxY => Axis::Y,
            Face::MinZ | Face::MaxZ => Axis::Z,
        }
    }

    /// Whether the face is on its axis's `max` side (its normal points along the axis).
    ///
    /// ```
    /// use isect::cuboid::Face;
    ///
    /// assert!(Face::MaxZ.is_max() && !Face::MinZ.is_max());
    /// ```
    #[inline]
    #[must_use]
    pub const fn is_max(self) -> bool {
        matches!(self, Face::MaxX | Face::MaxY | Face::MaxZ)
    }

    /// `0..6`: `2·axis + 1` on the `max` side, `2·axis` on the `min` side.
    ///
    /// ```
    /// use isect::cuboid::Face;
    ///
    /// assert_eq!((Face::MinX.index(), Face::MaxZ.index()), (0, 5));
    /// ```
    #[inline]
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The outward unit normal.
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::cuboid::Face;
    ///
    /// assert_eq!(Face::MinY.normal::<f32>(), Vec3::new(0.0, -1.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn normal<S: Arithmetic>(self) -> Vec3<S> {
        // Selects, not an indexed store: no branch on the face.
        let sign = if self.is_max() { S::ONE } else { -S::ONE };
        let on = |axis: Axis| if self.axis() == axis { sign } else { S::ZERO };
        Vec3::new(on(Axis::X), on(Axis::Y), on(Axis::Z))
    }
}

impl<S> Cuboid<S> {
    /// The box from corner `min` to corner `max` (empty, never hit, if `min` exceeds `max` on
    /// an axis).
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::cuboid::Cuboid;
    ///
    /// const TABLE: Cuboid<f32> = Cuboid::new(Vec3::new(-1.0, 0.7, -0.5), Vec3::new(1.0, 0.75, 0.5));
    /// assert_eq!(TABLE.max.y, 0.75);
    /// ```
    #[inline]
    pub const fn new(min: Vec3<S>, max: Vec3<S>) -> Self {
        Self { min, max }
    }
}

/// One axis of the float test: the `t` of the slab's near and far end (`∓∞` for a ray
/// parallel to it), whether they are in the domain (and a parallel ray inside the slab), and
/// whether the direction is negative (the near end on the `max` face).
struct Slab<S> {
    near: S,
    far: S,
    valid: bool,
    negative: bool,
}

impl<S: Scalar> Slab<S> {
    /// The slab of one axis, from `below = min − O`, `above = max − O` and `d`; `ordered` is
    /// `min ≤ max`.
    #[inline(always)]
    fn new(ordered: bool, below: S, above: S, d: S) -> Self {
        let inverse = S::ONE / d;
        let (t_below, t_above) = (below * inverse, above * inverse);
        // Plain comparisons (not `min`, whose `NaN` rule costs instructions): the ends are
        // numbers wherever they are used.
        let (near, far) = if t_above < t_below {
            (t_above, t_below)
        } else {
            (t_below, t_above)
        };
        // A slab end is trusted if it kept its digits: normal or infinite, or zero from a zero
        // difference. A `NaN` or infinite direction, or a subnormal one (whose inverse
        // overflows), is out.
        let kept = |t: S, num: S| (num == S::ZERO) | !(t.abs() < S::MIN_POSITIVE);
        let sloped =
            Exact::all_finite(inverse, d, S::ZERO) & kept(t_below, below) & kept(t_above, above);
        // A difference of floats is zero only between equal values, so its sign is exact.
        let parallel = d == S::ZERO;
        let inside = (below <= S::ZERO) & (S::ZERO <= above);
        let finite = Exact::all_finite(below, above, S::ZERO);
        Slab {
            near: if parallel { -S::INFINITY } else { near },
            far: if parallel { S::INFINITY } else { far },
            valid: ordered & finite & if parallel { inside } else { sloped },
            negative: d < S::ZERO,
        }
    }
}

/// A float query's entry and exit: the latest near slab end and the earliest far one, each
/// with its face (the first axis on ties).
struct Bounds<S> {
    t_in: S,
    entry: Face,
    t_out: S,
    exit: Face,
}

impl<S: Scalar> Bounds<S> {
    /// From each axis's near and far end and the sign of its direction: entering on the `max`
    /// face where the direction is negative, leaving on it where it is positive.
    #[inline(always)]
    fn of(axes: [(Axis, S, S, bool); 3]) -> Self {
        let [(axis, near, far, negative), rest @ ..] = axes;
        let mut bounds = Bounds {
            t_in: near,
            entry: Face::new(axis, negative),
            t_out: far,
            exit: Face::new(axis, !negative),
        };
        for (axis, near, far, negative) in rest {
            if near > bounds.t_in {
                (bounds.t_in, bounds.entry) = (near, Face::new(axis, negative));
            }
            if far < bounds.t_out {
                (bounds.t_out, bounds.exit) = (far, Face::new(axis, !negative));
            }
        }
        bounds
    }
}

/// The first crossing in the interval: its `t` (fixed point: as `num/den`, `den > 0`, not yet
/// divided), its face and whether it is the entry.
pub(crate) struct Crossing<S: Scalar> {
    pub(crate) t: S,
    pub(crate) num: S::E2,
    pub(crate) den: S::E2,
    pub(crate) face: Face,
    pub(crate) front_face: bool,
}

impl<S: Scalar> Cuboid<S> {
    /// The box, checked: finite corners within [`Scalar::DOMAIN`], `min ≤ max` on every axis.
    ///
    /// ```
    /// use isect::cuboid::Cuboid;
    /// use isect::{InputError, Vec3};
    ///
    /// assert!(Cuboid::try_new(Vec3::ZERO, Vec3::new(1.0f32, 1.0, 0.0)).is_ok()); // a rectangle
    /// let inverted = Cuboid::try_new(Vec3::new(1.0f32, 0.0, 0.0), Vec3::ZERO);
    /// assert_eq!(inverted, Err(InputError::Empty));
    /// ```
    pub fn try_new(min: Vec3<S>, max: Vec3<S>) -> Result<Self, InputError> {
        let (min, max) = (vec_in_domain(min)?, vec_in_domain(max)?);
        if Aabb::new(min, max).is_empty() {
            return Err(InputError::Empty);
        }
        Ok(Self::new(min, max))
    }

    /// The box of `center ± half_extents` (floats: rounded to nearest).
    ///
    /// ```
    /// use isect::Vec3;
    /// use isect::cuboid::Cuboid;
    ///
    /// let b = Cuboid::centered(Vec3::new(0.0f32, 1.0, 0.0), Vec3::new(0.5, 1.0, 2.0));
    /// assert_eq!(b, Cuboid::new(Vec3::new(-0.5, 0.0, -2.0), Vec3::new(0.5, 2.0, 2.0)));
    /// ```
    #[inline]
    pub fn centered(center: Vec3<S>, half_extents: Vec3<S>) -> Self {
        Self::new(center - half_extents, center + half_extents)
    }

    /// The closest hit, with the face it is on.
    ///
    /// ```
    /// use isect::cuboid::{Cuboid, Face};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let floor = Cuboid::new(Vec3::new(-5.0f32, -1.0, -5.0), Vec3::new(5.0, 0.0, 5.0));
    /// let down = Ray::new(Vec3::new(1.0, 3.0, 2.0), Vec3::new(0.0, -1.0, 0.0));
    /// let (hit, face) = floor.closest_hit_face(&down, Interval::FORWARD).unwrap();
    /// assert_eq!((hit.point, face), (Vec3::new(1.0, 0.0, 2.0), Face::MaxY));
    /// ```
    #[inline]
    #[must_use]
    pub fn closest_hit_face(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<(Hit<S>, Face)> {
        let crossing = self.crossing(ray, interval)?;
        let Crossing {
            face, front_face, ..
        } = crossing;
        let (t, point) = if S::EXACT_HITS {
            let t = S::ratio2(crossing.num, crossing.den);
            (t, self.on_face(ray.at_exact(t), face))
        } else {
            (crossing.t, self.on_face(ray.at(crossing.t), face))
        };
        // Floats checked `t` and `O + tD` in `crossing` (the face's coordinate, snapped, is
        // the box's); fixed point's point is within the box's domain plus half a step of `t`
        // times the direction, far inside the range.
        let hit = Hit {
            t,
            point,
            normal: face.normal(),
            front_face,
            barycentric: None,
        };
        let representable = !S::EXACT_HITS || (t.is_finite() && point.is_finite());
        representable.then_some((hit, face))
    }

    /// `point` with its coordinate on `face`'s axis set to the face's own (by selects, not by
    /// indexing: no branch on the axis).
    #[inline(always)]
    fn on_face(&self, point: Vec3<S>, face: Face) -> Vec3<S> {
        let (axis, max) = (face.axis(), face.is_max());
        let snap = |on: Axis, p: S, lo: S, hi: S| {
            let bound = if max { hi } else { lo };
            if axis == on { bound } else { p }
        };
        let (lo, hi) = (self.min, self.max);
        Vec3::new(
            snap(Axis::X, point.x, lo.x, hi.x),
            snap(Axis::Y, point.y, lo.y, hi.y),
            snap(Axis::Z, point.z, lo.z, hi.z),
        )
    }

    /// The first face crossed in the interval; floats have checked its `t` and `O + tD`.
    #[inline(always)]
    pub(crate) fn crossing(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Crossing<S>> {
        if S::EXACT_HITS {
            return self.exact_crossing(ray, interval);
        }
        if self.leaving(ray, interval) {
            return None;
        }
        let Bounds {
            t_in,
            entry,
            t_out,
            exit,
        } = match self.moderate(ray) {
            Some(decided) => decided?,
            None => self.careful(ray)?,
        };
        let (t, face, front_face) = if interval.contains(t_in) {
            (t_in, entry, true)
        } else if interval.contains(t_out) {
            (t_out, exit, false)
        } else {
            return None;
        };
        (t.is_finite() && ray.at(t).is_finite()).then_some(Crossing {
            t,
            num: S::E2::ZERO,
            den: S::E2::ZERO,
            face,
            front_face,
        })
    }

    /// Step 2 for floats, one test for the three axes: the origin outside a slab and the
    /// direction not towards it, on an interval from `t ≥ 0` (a `NaN` direction also ends
    /// here).
    #[inline(always)]
    fn leaving(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        let (o, d) = (ray.origin, ray.direction);
        let (below, above) = (self.min - o, self.max - o);
        let away = |below: S, above: S, d: S| {
            u8::from(((S::ZERO < below) & !(d > S::ZERO)) | ((above < S::ZERO) & !(d < S::ZERO)))
        };
        let leaving =
            away(below.x, above.x, d.x) | away(below.y, above.y, d.y) | away(below.z, above.z, d.z);
        (leaving != 0) & (interval.min >= S::ZERO)
    }

    /// Floats, the common case (step 3): no direction component zero, the six slab ends
    /// finite, `t_in` and `t_out` at least `MIN_POSITIVE` in magnitude. Checked on the results
    /// for the whole query, instead of per value as [`Cuboid::careful`] does: a `NaN` or
    /// infinite input, an overflowed difference or an overflowed inverse (a subnormal
    /// direction component) makes a slab end infinite or `NaN`, and a slab end that lost
    /// digits to underflow is below `MIN_POSITIVE`, so that it can decide the answer only as
    /// `t_in` or `t_out` (a normal end is within its rounding of the exact one, and no
    /// end below `MIN_POSITIVE` can pass it). `None` sends the query to the careful path;
    /// `Some(None)` is a miss.
    #[inline(always)]
    fn moderate(&self, ray: &Ray<S>) -> Option<Option<Bounds<S>>> {
        let (o, d) = (ray.origin, ray.direction);
        let (lo, hi) = (self.min, self.max);
        let lane = |lo: S, hi: S, o: S, d: S| {
            let inverse = S::ONE / d;
            let (t_below, t_above) = ((lo - o) * inverse, (hi - o) * inverse);
            let negative = d < S::ZERO;
            let (near, far) = if negative {
                (t_above, t_below)
            } else {
                (t_below, t_above)
            };
            (near, far, negative)
        };
        let (xn, xf, xneg) = lane(lo.x, hi.x, o.x, d.x);
        let (yn, yf, yneg) = lane(lo.y, hi.y, o.y, d.y);
        let (zn, zf, zneg) = lane(lo.z, hi.z, o.z, d.z);
        let sloped = (d.x != S::ZERO) & (d.y != S::ZERO) & (d.z != S::ZERO);
        let finite = Exact::all_finite(xn, yn, zn) & Exact::all_finite(xf, yf, zf);
        if !(sloped & finite) {
            return None;
        }
        let ordered = (lo.x <= hi.x) & (lo.y <= hi.y) & (lo.z <= hi.z);
        let bounds = Bounds::of([
            (Axis::X, xn, xf, xneg),
            (Axis::Y, yn, yf, yneg),
            (Axis::Z, zn, zf, zneg),
        ]);
        let kept = !(bounds.t_in.abs() < S::MIN_POSITIVE) & !(bounds.t_out.abs() < S::MIN_POSITIVE);
        if !kept {
            return None;
        }
        Some((ordered & (bounds.t_in <= bounds.t_out)).then_some(bounds))
    }

    /// Floats, every other query: each slab end checked ([`Slab`]), parallel slabs by the
    /// origin's coordinate. `None` is a miss.
    #[inline(never)]
    fn careful(&self, ray: &Ray<S>) -> Option<Bounds<S>> {
        let (o, d) = (ray.origin, ray.direction);
        let (lo, hi) = (self.min, self.max);
        let (below, above) = (lo - o, hi - o);
        let x = Slab::new(lo.x <= hi.x, below.x, above.x, d.x);
        let y = Slab::new(lo.y <= hi.y, below.y, above.y, d.y);
        let z = Slab::new(lo.z <= hi.z, below.z, above.z, d.z);
        let bounds = Bounds::of([
            (Axis::X, x.near, x.far, x.negative),
            (Axis::Y, y.near, y.far, y.negative),
            (Axis::Z, z.near, z.far, z.negative),
        ]);
        (x.valid & y.valid & z.valid & (bounds.t_in <= bounds.t_out)).then_some(bounds)
    }

    /// The fixed-point decision: slab ends as numerators over `|D_i|`, compared exactly.
    #[inline(always)]
    fn exact_crossing(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Crossing<S>> {
        let admitted =
            (self.min.outside_domain() | self.max.outside_domain() | ray.outside(interval)) == 0;
        if !admitted {
            return None;
        }
        // Step 2 decides on `t` as rounded, like the interval: a slab left less than half a
        // step before `t = 0` may still hold the reported `t = 0`.
        let (two, step) = (S::from_int(2).exact(), S::MIN_POSITIVE.exact());
        let behind = |gap: S::E1, speed: S::E1| gap * two > speed * step;
        let (o, d) = (ray.origin.exact(), ray.direction.exact());
        let (lo, hi) = (self.min.exact() - o, self.max.exact() - o);
        let [entry, exit] = exact_bounds([lo, hi, d], interval.min >= S::ZERO, behind)?;
        let one = S::ONE.exact();
        first_within([entry, exit], interval, |x| x * one)
    }
}

/// An end of an exact slab test: its numerator and positive speed `|D_i|` (its `t` is their
/// quotient), and its face.
type End<N> = (N, N, Face);

/// The exact slab test on `[min − O, max − O, D]`, in any degree `N` whose
/// products `P` are exact: the entry (the latest near end) and the exit (the earliest far
/// end), or `None` for a miss (the ray outside a slab it is parallel to, `t_in > t_out`, the
/// zero direction, or, if `ahead` (the interval starts at `t ≥ 0`), a slab the origin is
/// outside of and not moving towards, `behind(gap, speed)` past the rounding of `t = 0`).
/// Shared by [`Cuboid`] (degree one) and [`OrientedBox`](crate::oriented_box::OrientedBox)
/// (degree two, its local frame's values).
#[inline(always)]
pub(crate) fn exact_bounds<N, P>(
    [lo, hi, d]: [Vec3<N>; 3],
    ahead: bool,
    behind: impl Fn(N, N) -> bool,
) -> Option<[End<N>; 2]>
where
    N: Exact + Mul<N, Output = P>,
    P: Exact,
{
    let zero = N::ZERO;
    let mut entry: Option<End<N>> = None;
    let mut exit: Option<End<N>> = None;
    let mut inside = true;
    for axis in Axis::ALL {
        let (lo, hi, d) = (lo[axis], hi[axis], d[axis]);
        if ahead
            && ((lo > zero && !(d > zero) && behind(lo, -d))
                || (hi < zero && !(d < zero) && behind(-hi, d)))
        {
            return None;
        }
        if d == zero {
            inside &= lo <= zero && zero <= hi;
            continue;
        }
        let positive = d > zero;
        let (near, far, speed) = if positive {
            (lo, hi, d)
        } else {
            (-hi, -lo, -d)
        };
        // near/speed > n/s, and far/speed < f/s, cross-multiplied (both speeds positive).
        let later = |(n, s, _): End<N>| near * s > n * speed;
        let earlier = |(f, s, _): End<N>| far * s < f * speed;
        if entry.is_none_or(later) {
            entry = Some((near, speed, Face::new(axis, !positive)));
        }
        if exit.is_none_or(earlier) {
            exit = Some((far, speed, Face::new(axis, positive)));
        }
    }
    let (Some(entry), Some(exit)) = (entry, exit) else {
        return None; // the zero direction
    };
    let ((near, near_speed, _), (far, far_speed, _)) = (entry, exit);
    (inside && near * far_speed <= far * near_speed).then_some([entry, exit])
}

/// The first of an exact test's entry and exit whose `t = num/speed` lies in the interval.
#[inline(always)]
pub(crate) fn first_within<S: Scalar, N: Copy>(
    [entry, exit]: [End<N>; 2],
    interval: Interval<S>,
    lift: impl Fn(N) -> S::E2,
) -> Option<Crossing<S>> {
    for ((num, speed, face), front_face) in [(entry, true), (exit, false)] {
        let (num, den) = (lift(num), lift(speed));
        if S::ratio_within2(num, den, interval) {
            return Some(Crossing {
                t: S::ZERO,
                num,
                den,
                face,
                front_face,
            });
        }
    }
    None
}

impl<S: Scalar> Shape<S> for Cuboid<S> {
    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        self.closest_hit_face(ray, interval).map(|(hit, _)| hit)
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.crossing(ray, interval).is_some()
    }

    /// The box itself.
    #[inline]
    fn bounding_box(&self) -> Aabb<S> {
        Aabb::new(self.min, self.max)
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::testing::{NON_FINITE, poisoned, query, ray};

    /// The unit cube.
    const CUBE: Cuboid<f64> = Cuboid::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 1.0));

    fn face_of(r: &Ray<f64>, interval: Interval<f64>) -> Option<(f64, Face, bool)> {
        CUBE.closest_hit_face(r, interval)
            .map(|(h, f)| (h.t, f, h.front_face))
    }

    #[test]
    fn every_face_from_outside_and_inside() {
        let cases = [
            ([-1.0, 0.5, 0.5], [2.0, 0.0, 0.0], Face::MinX, Face::MaxX),
            ([2.0, 0.5, 0.5], [-2.0, 0.0, 0.0], Face::MaxX, Face::MinX),
            ([0.5, -1.0, 0.5], [0.0, 2.0, 0.0], Face::MinY, Face::MaxY),
            ([0.5, 2.0, 0.5], [0.0, -2.0, 0.0], Face::MaxY, Face::MinY),
            ([0.5, 0.5, -1.0], [0.0, 0.0, 2.0], Face::MinZ, Face::MaxZ),
            ([0.5, 0.5, 2.0], [0.0, 0.0, -2.0], Face::MaxZ, Face::MinZ),
        ];
        for (o, d, entry, exit) in cases {
            let r = ray(o, d);
            assert_eq!(face_of(&r, Interval::FORWARD), Some((0.5, entry, true)));
            let hit = query(&CUBE, &r, Interval::FORWARD).unwrap();
            assert_eq!(hit.normal, entry.normal());
            assert!(hit.normal.dot(r.direction) < 0.0);
            // From inside the box, and with the interval starting inside it: the exit.
            assert_eq!(
                face_of(&r, Interval::new(0.75, 9.0)),
                Some((1.0, exit, false))
            );
            let inside = ray([0.25, 0.5, 0.75], d);
            assert!(query(&CUBE, &inside, Interval::FORWARD).is_some_and(|h| !h.front_face));
        }
    }

    #[test]
    fn hit_points_lie_on_their_face() {
        let r = ray([-3.0, 0.1, 0.3], [3.1, 0.7, 0.1]);
        let (hit, face) = CUBE.closest_hit_face(&r, Interval::FORWARD).unwrap();
        assert_eq!(face, Face::MinX);
        assert_eq!(hit.point.x, 0.0);
        assert!((hit.point.y - (0.1 + hit.t * 0.7)).abs() < 1e-15);
    }

    #[test]
    fn edges_and_corners_count_and_just_past_them_misses() {
        // Along the edge x = 1, y = 0; through the corner (1, 1, 1); touching the edge
        // x = 0, z = 0 from outside at one point.
        for (o, d) in [
            ([1.0, 0.0, -1.0], [0.0, 0.0, 1.0]),
            ([2.0, 2.0, 2.0], [-1.0, -1.0, -1.0]),
            ([-1.0, 0.5, 1.0], [1.0, 0.0, -1.0]),
        ] {
            assert!(
                query(&CUBE, &ray(o, d), Interval::FORWARD).is_some(),
                "{o:?}"
            );
        }
        let past = ray([-1.0, 0.5, 1.0 - 1e-12], [1.0, 0.0, -1.0]);
        assert_eq!(query(&CUBE, &past, Interval::FORWARD), None);
        let beside = ray([1.0 + 1e-15, 0.5, -1.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&CUBE, &beside, Interval::FORWARD), None);
    }

    #[test]
    fn moving_away_and_interval_ends() {
        let away = ray([0.5, 0.5, 2.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&CUBE, &away, Interval::FORWARD), None);
        // Behind the origin, found on an interval reaching back; the exit if it starts inside.
        assert_eq!(
            face_of(&away, Interval::new(-5.0, 0.0)),
            Some((-2.0, Face::MinZ, true))
        );
        assert_eq!(
            face_of(&away, Interval::new(-1.5, 0.0)),
            Some((-1.0, Face::MaxZ, false))
        );
        let toward = ray([0.5, 0.5, 2.0], [0.0, 0.0, -1.0]);
        assert_eq!(
            face_of(&toward, Interval::new(1.0, 1.0)).map(|f| f.0),
            Some(1.0)
        );
        assert_eq!(query(&CUBE, &toward, Interval::new(0.0, 0.999)), None);
        assert_eq!(query(&CUBE, &toward, Interval::new(2.001, 9.0)), None);
        assert_eq!(query(&CUBE, &toward, Interval::new(2.0, 1.0)), None);
    }

    #[test]
    fn flat_empty_and_degenerate_boxes() {
        let sheet = Cuboid::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 0.0));
        let r = ray([0.5, 0.5, 1.0], [0.0, 0.0, -1.0]);
        let hit = query(&sheet, &r, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.normal.z, hit.front_face), (1.0, 1.0, true));
        let empty = Cuboid::new(Vec3::new(0.0, 0.0, 0.5), Vec3::new(1.0, 1.0, 0.0));
        assert_eq!(query(&empty, &r, Interval::FORWARD), None);
        // The zero direction meets no face, even from inside.
        assert_eq!(
            query(&CUBE, &ray([0.5; 3], [0.0; 3]), Interval::new(-1.0, 1.0)),
            None
        );
        // Parallel to a slab, inside it and outside it.
        let along = ray([0.5, 0.25, -1.0], [0.0, 0.0, 1.0]);
        assert_eq!(
            face_of(&along, Interval::FORWARD),
            Some((1.0, Face::MinZ, true))
        );
        let above = ray([0.5, 1.25, -1.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&CUBE, &above, Interval::FORWARD), None);
    }

    #[test]
    fn non_finite_fields_miss() {
        let good = ray([0.5, 0.5, 2.0], [0.0, 0.0, -1.0]);
        let wide = Interval::new(-f64::INFINITY, f64::INFINITY);
        assert!(query(&CUBE, &good, wide).is_some());
        for o in poisoned(good.origin) {
            assert_eq!(query(&CUBE, &Ray::new(o, good.direction), wide), None);
        }
        for d in poisoned(good.direction) {
            assert_eq!(query(&CUBE, &Ray::new(good.origin, d), wide), None);
        }
        for corner in poisoned(CUBE.min) {
            assert_eq!(query(&Cuboid::new(corner, CUBE.max), &good, wide), None);
        }
        for corner in poisoned(CUBE.max) {
            assert_eq!(query(&Cuboid::new(CUBE.min, corner), &good, wide), None);
        }
        for b in NON_FINITE {
            let from_b = query(&CUBE, &good, Interval::new(b, 10.0));
            assert_eq!(from_b.is_some(), b == f64::NEG_INFINITY);
        }
    }

    /// At the ends of the range: differences that overflow, inverses that overflow, slab
    /// ends that underflow are misses, never wrong hits; the same geometry scaled there
    /// exactly, where the domain holds, still hits.
    #[test]
    fn extreme_scales_miss_or_hit_right() {
        let max = f64::MAX;
        // max − (−max) overflows: outside the domain, a miss.
        let huge = Cuboid::new(Vec3::new(-max, -1.0, -1.0), Vec3::new(max, 1.0, 1.0));
        let r = ray([max, 0.0, 0.0], [-0.5, 0.0, 0.0]);
        assert_eq!(query(&huge, &r, Interval::FORWARD), None);
        // Half as wide, inside it: the entry at t = 0, the exit's t = 4·max overflows.
        let half = Cuboid::new(
            Vec3::new(-max / 2.0, -1.0, -1.0),
            Vec3::new(max / 2.0, 1.0, 1.0),
        );
        let r = ray([max / 2.0, 0.0, 0.0], [-0.5, 0.0, 0.0]);
        assert_eq!(query(&half, &r, Interval::FORWARD).map(|h| h.t), Some(0.0));
        assert_eq!(query(&half, &r, Interval::new(1.0, f64::INFINITY)), None);
        // A subnormal direction component: its inverse overflows, a miss.
        let tiny = f64::MIN_POSITIVE / 8.0;
        assert_eq!(
            query(
                &CUBE,
                &ray([0.5, 0.5, 2.0], [tiny, 0.0, -1.0]),
                Interval::FORWARD
            ),
            None
        );
        // The unit cube scaled by 2^±900, the direction by 2^∓100: t scales by 2^±1000.
        for k in [-900, 900] {
            let s = 2f64.powi(k);
            let cube = Cuboid::new(Vec3::ZERO, Vec3::new(s, s, s));
            let d = 2f64.powi(-k / 9);
            let r = ray([0.5 * s, 0.25 * s, 2.0 * s], [0.0, 0.0, -d]);
            let hit = query(&cube, &r, Interval::FORWARD).unwrap();
            assert_eq!(hit.t, s / d);
            assert_eq!(hit.point, Vec3::new(0.5 * s, 0.25 * s, s));
        }
    }

    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_is_exact_at_edges_and_interval_ends() {
        use crate::fixed_point::Q16;
        let q = |x: f64| Q16::from_f64(x).unwrap();
        let v = |x: f64, y: f64, z: f64| Vec3::new(q(x), q(y), q(z));
        let cube = Cuboid::new(v(0.0, 0.0, 0.0), v(1.0, 1.0, 1.0));
        let step = Q16::from_bits(1);
        // Enters at exactly t = 1 through z = 1.
        let r = Ray::new(v(0.5, 0.5, 3.0), v(0.0, 0.0, -2.0));
        let (hit, face) = cube
            .closest_hit_face(&r, Interval::new(q(0.0), q(1.0)))
            .unwrap();
        assert_eq!(
            (hit.t, face, hit.point),
            (q(1.0), Face::MaxZ, v(0.5, 0.5, 1.0))
        );
        assert!(!cube.any_hit(&r, Interval::new(q(0.0), q(1.0) - step)));
        // Touching the edge x = 1, y = 1 exactly, and one step beside it.
        let edge = Ray::new(v(2.0, 0.0, 0.5), v(-1.0, 1.0, 0.0));
        assert_eq!(
            cube.closest_hit(&edge, Interval::FORWARD).map(|h| h.t),
            Some(q(1.0))
        );
        let past = Ray::new(Vec3::new(q(2.0) + step, q(0.0), q(0.5)), v(-1.0, 1.0, 0.0));
        assert!(!cube.any_hit(&past, Interval::FORWARD));
        assert_eq!(cube.closest_hit(&past, Interval::FORWARD), None);
        // Outside the domain: a miss.
        let far = Cuboid::new(
            v(0.0, 0.0, 0.0),
            Vec3::new(Q16::DOMAIN + step, q(1.0), q(1.0)),
        );
        assert!(!far.any_hit(&r, Interval::FORWARD));
    }
}
