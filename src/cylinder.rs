//! Ray–cylinder intersection: a solid capped cylinder whose axis is along x, y or z.
//!
//! # Method
//!
//! The cylinder of centre `C`, axis `k`, half-height `h` and radius `r` is the solid where the
//! ray is both inside the infinite cylinder `|f' + tD'| ≤ r` and inside the caps' slab
//! `−h ≤ f_k + t·D_k ≤ h`, with `f = O − C` and `'` dropping the axial component: the
//! intersection of a quadratic interval `[t₁, t₂]` (the side) and a linear one `[s₁, s₂]` (the
//! caps), as the slab method intersects three linear ones (T. L. Kay and J. T. Kajiya, "Ray
//! Tracing Complex Scenes", *SIGGRAPH* 1986). The side's quadratic is the sphere's with the
//! axial components dropped, and it is solved by the [sphere](crate::sphere)'s own steps
//! (Lagrange's discriminant `a r² − |f' × D'|²` of Haines, Günther and Akenine-Möller,
//! *Ray Tracing Gems*, 2019, ch. 7, and the roots of *Numerical Recipes* §5.6), not by a copy.
//!
//! The entry `max(t₁, s₁)` and exit `min(t₂, s₂)` are never compared as numbers. Which of them
//! is the cap is decided on the cap's own crossing: `s` is the entry (exit) if the ray crosses
//! the cap's plane inside its rim, `|f' + sD'| ≤ r`, the disc's test; a cap crossed outside
//! the rim lies before the side's interval if the ray is moving inwards there
//! (`D'·(f' + sD') < 0`, the sign of the quadratic's slope) and after it otherwise. So the
//! ray meets the solid if a cap is crossed inside its rim, or if both are crossed outside it,
//! the near one moving in and the far one moving out (then `[t₁, t₂]` lies between them).
//! Fixed point forms the crossing exactly without dividing, `f'·den + D'·num` for
//! `s = num/den` (`den = |D_k|`), as the [disc](crate::disc) does, and compares its square with
//! `(r·den)²` exactly in 128 bits; floats divide for `s`.
//!
//! The surface is the closed side and caps: the entry in the interval is a front-face hit, else
//! the exit a back-face hit (from an origin inside), as for the sphere and the box. The side's
//! normal is `f' + tD'` normalised; a cap's is the axis, exact, and a cap hit's coordinate on
//! the axis is the cap's own. A cylinder of height zero is a disc.
//!
//! # Exit order
//!
//! 1. Radius not positive, half-height negative (or `NaN`), fixed point: any input outside
//!    [`Scalar::DOMAIN`]: miss.
//! 2. Floats: unless the largest of `|f|`, `h`, `r` and the largest direction component are
//!    in the moderate range (their fourth powers [moderate](crate::Exact::moderate)), the
//!    query is solved again with both scaled by powers of two (exactly) to about one, `t`
//!    scaled back: products of up to four such values neither overflow nor lose more than
//!    their own rounding to underflow.
//! 3. The caps' slab left before `t = 0` on an interval from `t ≥ 0` (fixed point: by more
//!    than half a step, since it decides on `t` rounded), or a ray parallel to the caps outside
//!    their slab: miss. No square root, no division.
//! 4. A ray along the axis (`|D'|²` below [`MIN_POSITIVE`](crate::Exact::MIN_POSITIVE); in
//!    floats, once step 2 has run, `|D'|` below `2⁻⁴⁸·|D|`): entering and leaving through the
//!    caps if it crosses both inside their rims, else a miss. Otherwise a negative
//!    discriminant (the ray passes the side; floats: where `|D'|²r²` kept its digits, the
//!    rest is the side's careful path's): miss, with no square root and no division.
//! 5. Each cap's crossing against its rim and, outside it, the slope's sign: which part the
//!    entry and exit are on, or a miss. Floats divide once per cap here; fixed point does not.
//! 6. The entry in the interval, else the exit: a cap's `t` (fixed point: decided exactly on
//!    the quotient rounded to the step, [`Scalar::ratio_within2`]), or the side's root by the
//!    sphere's steps, with only the root this part is allowed. Fixed point's `any_hit` returns
//!    here without a division or square root; `closest_hit` divides once.
//! 7. `closest_hit` only: the normal (the side's needs a square root).
//!
//! # Error bound
//!
//! Measured by `tests/cylinder.rs` against
//! [`reference::ray_cylinder`](crate::reference::ray_cylinder) on 500,000 cases per type
//! (uniform, aimed at the rim, the silhouette or a cap's plane and moved off it down to the
//! type's precision, origins inside or on the surface, rays along or across the axis and flat
//! cylinders, scaled by 10^±6 (f32) or 10^±60 (f64); 400,000 unscaled for the fixed-point
//! types), in the units of [`ErrorBound`](crate::ErrorBound) (ε the type's machine epsilon, a
//! step the fixed-point type's; the normal's error weighed by `r / (r + 1)` in fixed point, as
//! the sphere's):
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
//! slab's ends by sign, the rim on the exact crossing's exact square, the slope's sign, the
//! side's roots as the sphere does and a cap's `t` on its quotient rounded to the step.
//!
//! # Domain
//!
//! Floats: finite centre, half-height, radius, origin and direction, with `f = O − C` and the
//! caps' planes `C_k ± h` finite, at any scale down to the subnormals (step 2), and a hit `t`
//! that is normal or zero with a finite point. Outside it the query is a miss, never a wrong or non-finite hit:
//! `tests/extreme.rs` checks 10⁶ `f32` cases across the whole exponent range and 10⁶ `f64`
//! cases scaled across it, with no wrong hit and no wrong miss inside the domain. Fixed point:
//! centre, half-height, radius, origin and direction within [`Scalar::DOMAIN`], the interval's
//! ends valid; none there either, over 10⁶ cases per type across the whole bit range.

use crate::aabb::Aabb;
use crate::cuboid::Face;
use crate::error::{InputError, in_domain, vec_in_domain};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::shape::Shape;
use crate::sphere::{Root, Sphere};
use crate::vec3::{Axis, Vec3};

/// A solid cylinder with flat caps, its axis along x, y or z: the points within `radius` of
/// the axis through `center` and within `half_height` of `center` along it.
///
/// A radius that is not positive, or a negative half-height, is never hit; a half-height of
/// zero is a disc.
///
/// ```
/// use isect::cylinder::Cylinder;
/// use isect::{Axis, Interval, Ray, Shape, Vec3};
///
/// // A post of radius 0.5 standing on the floor, 2 units tall.
/// static POST: Cylinder<f32> = Cylinder::new(Vec3::new(0.0, 1.0, 0.0), Axis::Y, 1.0, 0.5);
///
/// let ray = Ray::new(Vec3::new(-5.0, 1.5, 0.0), Vec3::new(1.0, 0.0, 0.0));
/// let side = POST.closest_hit(&ray, Interval::FORWARD).unwrap();
/// assert_eq!((side.t, side.normal), (4.5, Vec3::new(-1.0, 0.0, 0.0)));
///
/// // From above, onto the top cap.
/// let down = Ray::new(Vec3::new(0.25, 5.0, 0.0), Vec3::new(0.0, -2.0, 0.0));
/// let top = POST.closest_hit(&down, Interval::FORWARD).unwrap();
/// assert_eq!((top.t, top.point, top.normal), (1.5, Vec3::new(0.25, 2.0, 0.0), Vec3::new(0.0, 1.0, 0.0)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Cylinder<S> {
    /// The centre: the middle of the axis between the caps.
    pub center: Vec3<S>,
    /// The axis the cylinder stands along.
    pub axis: Axis,
    /// Half the distance between the caps.
    pub half_height: S,
    /// Radius.
    pub radius: S,
}

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(shape Cylinder, "cylinder",
    f32: [16.0, 4.0, 2.0, 0.0], f64: [16.0, 4.0, 2.0, 0.0], Q16: [1e-6, 1.0, 2.0, 0.0], Q24: [1e-6, 1.0, 2.0, 0.0]);

impl<S> Cylinder<S> {
    /// The cylinder of `center`, `axis`, `half_height` and `radius`.
    ///
    /// ```
    /// use isect::cylinder::Cylinder;
    /// use isect::{Axis, Vec3};
    ///
    /// const PIPE: Cylinder<f32> = Cylinder::new(Vec3::new(0.0, 2.0, 0.0), Axis::X, 10.0, 0.1);
    /// assert_eq!(PIPE.axis, Axis::X);
    /// ```
    #[inline]
    pub const fn new(center: Vec3<S>, axis: Axis, half_height: S, radius: S) -> Self {
        Self {
            center,
            axis,
            half_height,
            radius,
        }
    }
}

/// A cap's crossing of the ray, at `t = num/den` (`den > 0`), on the top cap (on the axis's
/// positive side) or the bottom one.
#[derive(Clone, Copy, PartialEq)]
pub(crate) struct Cap<S: Scalar> {
    pub(crate) num: S::E1,
    pub(crate) den: S::E1,
    pub(crate) top: bool,
}

/// Where a cap's crossing lies against the side's interval `[t₁, t₂]`: inside it (the crossing
/// is inside the rim), before it or after it.
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Rim {
    Inside,
    Before,
    After,
}

/// Where a ray parallel to the caps runs: below the bottom cap's plane, between the caps' planes
/// or above the top one.
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Level {
    Below,
    Within,
    Above,
}

/// How the ray passes the caps and the side, which decides the part it enters and leaves on:
/// this cylinder's, and the [capsule](crate::capsule)'s, whose balls sit on the caps.
#[derive(Clone, Copy)]
pub(crate) enum Passage<S: Scalar> {
    /// Parallel to the caps.
    Level(Level),
    /// Across the caps' planes: the near one (crossed first) and the far one, each with where
    /// it lies against the side's interval (both inside for a ray along the axis).
    Across {
        near: (Cap<S>, Rim),
        far: (Cap<S>, Rim),
    },
}

/// Where the ray enters or leaves the solid (this cylinder, or the [cone](crate::cone), whose
/// side is its quadric's).
#[derive(Clone, Copy)]
pub(crate) enum Part<S: Scalar> {
    /// A cap.
    Cap(Cap<S>),
    /// The side: a root of its quadratic.
    Side,
}

impl<S: Scalar> Part<S> {
    /// The parts a passage enters and leaves the cylinder on, or `None` for a miss.
    #[inline(always)]
    pub(crate) fn of(passage: Passage<S>) -> Option<(Self, Self)> {
        use Rim::{After, Before, Inside};
        match passage {
            Passage::Level(level) => (level == Level::Within).then_some((Part::Side, Part::Side)),
            Passage::Across {
                near: (near, near_rim),
                far: (far, far_rim),
            } => match (near_rim, far_rim) {
                (Inside, Inside) => Some((Part::Cap(near), Part::Cap(far))),
                (Inside, _) => Some((Part::Cap(near), Part::Side)),
                (_, Inside) => Some((Part::Side, Part::Cap(far))),
                // Between the caps' crossings, outside both rims: `[t₁, t₂]` lies between them.
                (Before, After) => Some((Part::Side, Part::Side)),
                _ => None,
            },
        }
    }
}

/// The crossing reported: a cap's (as [`Part::Cap`]) or the side's root.
enum Crossing<S: Scalar> {
    Cap {
        num: S::E1,
        den: S::E1,
        t: S,
        top: bool,
        front_face: bool,
    },
    Side(Root<S>),
}

impl<S: Scalar> Crossing<S> {
    /// Floats: the crossing's `t`.
    #[inline(always)]
    fn t(&self) -> S {
        match self {
            Crossing::Cap { t, .. } => *t,
            Crossing::Side(root) => root.t,
        }
    }

    /// Floats: the crossing with its `t` replaced.
    #[inline(always)]
    fn with_t(self, t: S) -> Self {
        match self {
            Crossing::Cap {
                num,
                den,
                top,
                front_face,
                ..
            } => Crossing::Cap {
                num,
                den,
                t,
                top,
                front_face,
            },
            Crossing::Side(root) => Crossing::Side(Root {
                t,
                fine: S::E2::from(t.exact()),
                ..root
            }),
        }
    }
}

/// `v` without its component on `axis` (by selects: no branch on the axis).
#[inline(always)]
pub(crate) fn flat<T: Exact>(v: Vec3<T>, axis: Axis) -> Vec3<T> {
    let keep = |on: Axis, x: T| if on == axis { T::ZERO } else { x };
    Vec3::new(keep(Axis::X, v.x), keep(Axis::Y, v.y), keep(Axis::Z, v.z))
}

impl<S: Scalar> Cylinder<S> {
    /// The cylinder, checked: finite values within [`Scalar::DOMAIN`], a positive radius and a
    /// half-height of at least zero.
    ///
    /// ```
    /// use isect::cylinder::Cylinder;
    /// use isect::{Axis, InputError, Vec3};
    ///
    /// assert!(Cylinder::try_new(Vec3::ZERO, Axis::Z, 0.0f32, 1.0).is_ok()); // a disc
    /// assert_eq!(Cylinder::try_new(Vec3::ZERO, Axis::Z, 1.0f32, 0.0), Err(InputError::NonPositiveRadius));
    /// assert_eq!(Cylinder::try_new(Vec3::ZERO, Axis::Z, -1.0f32, 1.0), Err(InputError::Empty));
    /// ```
    pub fn try_new(
        center: Vec3<S>,
        axis: Axis,
        half_height: S,
        radius: S,
    ) -> Result<Self, InputError> {
        let (radius, half_height) = (in_domain(radius)?, in_domain(half_height)?);
        if !(radius > S::ZERO) {
            return Err(InputError::NonPositiveRadius);
        }
        if !(half_height >= S::ZERO) {
            return Err(InputError::Empty);
        }
        Ok(Self::new(vec_in_domain(center)?, axis, half_height, radius))
    }

    /// The side as a sphere, and the ray it is solved on: both without their axial parts.
    #[inline(always)]
    pub(crate) fn side(&self, ray: &Ray<S>) -> (Sphere<S>, Ray<S>) {
        let axis = self.axis;
        (
            Sphere::new(flat(self.center, axis), self.radius),
            Ray::new(flat(ray.origin, axis), flat(ray.direction, axis)),
        )
    }

    /// Steps 3 to 5: how the ray passes the caps and the side, or `None` for a miss; `reach`
    /// is how far beyond the caps' planes the solid extends (zero; the capsule's radius).
    /// Out of line: the rescaled path shares it (inlined twice, floats' flash grows by a
    /// tenth; `first`, inlined, keeps the common case a third shorter).
    #[inline(never)]
    pub(crate) fn passage(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        reach: S::E1,
    ) -> Option<Passage<S>> {
        let zero = S::E1::ZERO;
        let axis = self.axis;
        let f = ray.origin.exact() - self.center.exact();
        let d = ray.direction.exact();
        let (h, r) = (self.half_height.exact(), self.radius.exact());
        let (fk, dk) = (f[axis], d[axis]);
        if dk == zero {
            let level = if fk > h {
                Level::Above
            } else if fk < -h {
                Level::Below
            } else {
                Level::Within
            };
            let extent = h + reach;
            return (-extent <= fk && fk <= extent).then_some(Passage::Level(level));
        }
        // Along the direction of travel: the near cap is the top if moving down the axis.
        let down = dk < zero;
        let (z, den) = if down { (-fk, -dk) } else { (fk, dk) };
        let (near, far) = (-h - z, h - z);
        let (two, step) = (S::from_int(2).exact(), S::MIN_POSITIVE.exact());
        let beyond = far + reach;
        if interval.min >= S::ZERO && beyond < zero && -beyond * two > den * step {
            return None;
        }
        let (fp, dp) = (flat(f, axis), flat(d, axis));
        // `|f' + sD'| ≤ r` on the crossing `s = num/den`, with the sign of the slope
        // `D'·(f' + sD')` there. Fixed point multiplies it out, `|f'·den + D'·num|² ≤ (r·den)²`:
        // exact (the squares below 2¹²⁶), no division. Floats divide: multiplied out, a tiny
        // `den` would take every term into the subnormals; step 2 keeps `|f|`, `h`, `r` and `D`
        // within `2^±15`, so the squares lose to underflow only what lies below `MIN_POSITIVE`,
        // far under the rounding of any that decides, and overflow only far outside the rim.
        let (rim, unit): (S::E2, S::E1) = if S::EXACT_HITS {
            (r * den, den)
        } else {
            (S::E2::from(r), S::ONE.exact())
        };
        // The crossing, whether it is inside the rim, and the slope's sign there.
        let cap = |num: S::E1, top: bool| {
            let cap = Cap { num, den, top };
            let along = if S::EXACT_HITS {
                num
            } else {
                let t = S::ratio2(S::E2::from(num), S::E2::from(den));
                if !t.is_finite() {
                    // A crossing beyond the range (never in an interval), outside the rim,
                    // before the side (`num < 0`) or after it.
                    return (cap, false, S::E3::from(S::E2::from(num)));
                }
                t.exact()
            };
            let w: Vec3<S::E2> = fp.scale(unit) + dp.scale(along);
            let slope: S::E3 = w.dot(dp);
            (cap, w.length_squared() <= rim * rim, slope)
        };
        let r2: S::E2 = r * r;
        let a: S::E2 = dp.length_squared();
        if !(a >= S::E2::MIN_POSITIVE) {
            // Along the axis (floats: `|D'|` below `2⁻⁴⁸·|D|` once step 2 has run): through
            // both caps inside their rims (so, the side being convex, inside it between them),
            // or never.
            let ((entry, entry_inside, _), (exit, exit_inside, _)) =
                (cap(near, down), cap(far, !down));
            return (entry_inside && exit_inside).then_some(Passage::Across {
                near: (entry, Rim::Inside),
                far: (exit, Rim::Inside),
            });
        }
        // A negative discriminant is a miss before any division (floats: where `a·r²` kept
        // its digits; where it underflowed, the side's roots are the sphere's careful path's).
        if a * r2 >= S::E4::MIN_POSITIVE {
            let c: S::E2 = fp.length_squared() - r2;
            S::sphere_discriminant(fp, dp, r2, a, fp.dot(dp), c)?;
        }
        let (entry, entry_inside, entry_slope) = cap(near, down);
        let (exit, exit_inside, exit_slope) = cap(far, !down);
        let zero3 = S::E3::ZERO;
        // Outside the rim, a crossing moving inwards lies before the side's interval, one
        // moving outwards after it (a zero slope: the ray's nearest approach to the axis,
        // outside the rim, so the side is never entered; either answer leads to a miss).
        let near_rim = if entry_inside {
            Rim::Inside
        } else if entry_slope < zero3 {
            Rim::Before
        } else {
            Rim::After
        };
        let far_rim = if exit_inside {
            Rim::Inside
        } else if exit_slope > zero3 {
            Rim::After
        } else {
            Rim::Before
        };
        Some(Passage::Across {
            near: (entry, near_rim),
            far: (exit, far_rim),
        })
    }

    /// Step 1: whether the query may hit at all.
    #[inline(always)]
    pub(crate) fn admitted(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        let (h, r) = (self.half_height, self.radius);
        let inside = (self.center.outside_domain()
            | h.outside_domain()
            | r.outside_domain()
            | ray.outside(interval))
            == 0;
        inside && r > S::ZERO && h >= S::ZERO
    }

    /// Floats: whether step 2 leaves the query as it is.
    #[inline(always)]
    pub(crate) fn moderate(&self, ray: &Ray<S>) -> bool {
        if S::EXACT_HITS {
            return true;
        }
        let f = ray.origin - self.center;
        let (h, r) = (self.half_height, self.radius);
        let mut length = f.max_abs();
        for x in [h, r] {
            length = if x > length { x } else { length };
        }
        let speed = ray.direction.max_abs();
        let (l2, s2) = (length * length, speed * speed);
        Exact::moderate(l2 * l2, s2 * s2, l2 * s2)
    }

    /// The first crossing in the interval (steps 1 to 6).
    #[inline(always)]
    fn crossing(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Crossing<S>> {
        if !self.admitted(ray, interval) {
            return None;
        }
        if !self.moderate(ray) {
            return self.rescaled(ray, interval);
        }
        let (entry, exit) = Part::of(self.passage(ray, interval, S::E1::ZERO)?)?;
        self.first(ray, interval, entry, exit)
    }

    /// Step 6 for `closest_hit`: the entry if it is in the interval, else the exit.
    #[inline(always)]
    fn first(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        entry: Part<S>,
        exit: Part<S>,
    ) -> Option<Crossing<S>> {
        let side = |allowed: [bool; 2]| self.side_root(ray, interval, allowed).map(Crossing::Side);
        let cap = |part: Part<S>, front_face: bool| match part {
            Part::Cap(Cap { num, den, top }) => {
                let t = self.cap_within(ray, interval, part)?;
                Some(Crossing::Cap {
                    num,
                    den,
                    t,
                    top,
                    front_face,
                })
            }
            Part::Side => None,
        };
        match (entry, exit) {
            (Part::Side, Part::Side) => side([true, true]),
            (Part::Side, exit) => side([true, false]).or_else(|| cap(exit, false)),
            (entry, Part::Side) => cap(entry, true).or_else(|| side([false, true])),
            (entry, exit) => cap(entry, true).or_else(|| cap(exit, false)),
        }
    }

    /// The side's root of those `allowed` (`[entry, exit]`) in the interval, by the sphere's
    /// steps.
    #[inline(always)]
    fn side_root(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        allowed: [bool; 2],
    ) -> Option<Root<S>> {
        let (sphere, across) = self.side(ray);
        sphere
            .root(&across, interval, allowed)
            // Floats: the point's axial coordinate too (the sphere checked the others).
            .filter(|root| S::EXACT_HITS || ray.at(root.t).is_finite())
    }

    /// [`Cylinder::side_root`] for `any_hit`, without the division and square root where the
    /// type decides the roots exactly.
    #[inline(always)]
    fn side_has_root(&self, ray: &Ray<S>, interval: Interval<S>, allowed: [bool; 2]) -> bool {
        let (sphere, across) = self.side(ray);
        sphere.has_root(&across, interval, allowed)
    }

    /// Step 6 for fixed point's `any_hit`: [`Cylinder::first`] without its division and
    /// square root (the sphere's roots and the caps' quotients are decided exactly).
    #[inline(always)]
    fn any_exact(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        if !self.admitted(ray, interval) {
            return false;
        }
        let Some((entry, exit)) = self.passage(ray, interval, S::E1::ZERO).and_then(Part::of)
        else {
            return false;
        };
        let side = |allowed: [bool; 2]| self.side_has_root(ray, interval, allowed);
        let cap = |part: Part<S>| self.cap_within(ray, interval, part).is_some();
        match (entry, exit) {
            (Part::Side, Part::Side) => side([true, true]),
            (Part::Side, exit) => side([true, false]) || cap(exit),
            (entry, Part::Side) => cap(entry) || side([false, true]),
            (entry, exit) => cap(entry) || cap(exit),
        }
    }

    /// Whether a cap's crossing is in the interval: fixed point exactly on the quotient
    /// rounded to the step, without dividing (`Some(0)`: `closest_hit` divides); floats on the
    /// rounded quotient, normal or zero, with a finite point and cap plane (`Some(t)`).
    #[inline(always)]
    fn cap_within(&self, ray: &Ray<S>, interval: Interval<S>, part: Part<S>) -> Option<S> {
        let Part::Cap(Cap { num, den, top }) = part else {
            return None;
        };
        let (num2, den2) = (S::E2::from(num), S::E2::from(den));
        if S::EXACT_HITS {
            return S::ratio_within2(num2, den2, interval).then_some(S::ZERO);
        }
        let t = S::ratio2(num2, den2);
        let ok = interval.contains(t)
            && S::quotient_resolved(t, num == S::E1::ZERO)
            && ray.at(t).is_finite()
            && self.plane(top).is_finite();
        ok.then_some(t)
    }

    /// The axial coordinate of the top cap or the bottom one.
    #[inline(always)]
    fn plane(&self, top: bool) -> S {
        let (c, h) = (self.center[self.axis], self.half_height);
        if top { c + h } else { c - h }
    }

    /// Floats outside the moderate range (step 2): the query centred on the cylinder and
    /// scaled by powers of two (exactly) so that the largest of `|f|`'s components, `h` and
    /// `r`, and of `D`'s, are about one: the cylinder, the ray and the interval there, and `k`
    /// with `t' = t·2^k`. `None` for a query with a non-finite value or a zero direction.
    #[inline(always)]
    pub(crate) fn scaled(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<(Self, Ray<S>, Interval<S>, i32)> {
        let f = ray.origin - self.center;
        let (d, h, r) = (ray.direction, self.half_height, self.radius);
        let finite = Exact::all_finite(f.x, f.y, f.z)
            && Exact::all_finite(d.x, d.y, d.z)
            && Exact::all_finite(h, r, S::ZERO);
        if !finite || d == Vec3::ZERO {
            return None;
        }
        let lengths = S::unit_exponent(&[f.x, f.y, f.z, h, r]);
        let speed = S::unit_exponent(&[d.x, d.y, d.z]);
        let scale = |v: Vec3<S>, k: i32| v.map(|x| x.scale_pow2(k));
        let near = Cylinder::new(
            Vec3::ZERO,
            self.axis,
            h.scale_pow2(lengths),
            r.scale_pow2(lengths),
        );
        let scaled = Ray::new(scale(f, lengths), scale(d, speed));
        let k = lengths - speed;
        let wide = Interval::new(interval.min.scale_pow2(k), interval.max.scale_pow2(k));
        Some((near, scaled, wide, k))
    }

    /// Step 2's query solved ([`Cylinder::scaled`]), `t` scaled back and checked against the
    /// interval.
    #[cold]
    #[inline(never)]
    fn rescaled(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Crossing<S>> {
        let (near, scaled, wide, k) = self.scaled(ray, interval)?;
        let (entry, exit) = Part::of(near.passage(&scaled, wide, S::E1::ZERO)?)?;
        let found = near.first(&scaled, wide, entry, exit)?;
        let scaled_t = found.t();
        let crossing = found.with_t(scaled_t.scale_pow2(-k));
        let t = crossing.t();
        let sure = S::quotient_resolved(t, scaled_t == S::ZERO);
        let on_cap = match crossing {
            Crossing::Cap { top, .. } => self.plane(top).is_finite(),
            Crossing::Side(_) => true,
        };
        (sure && on_cap && interval.contains(t) && t.is_finite() && ray.at(t).is_finite())
            .then_some(crossing)
    }
}

impl<S: Scalar> Shape<S> for Cylinder<S> {
    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        match self.crossing(ray, interval)? {
            Crossing::Cap {
                num,
                den,
                t,
                top,
                front_face,
            } => {
                let t = if S::EXACT_HITS {
                    S::ratio2(S::E2::from(num), S::E2::from(den))
                } else {
                    t
                };
                let mut point = ray.at_exact(t);
                point[self.axis] = self.plane(top);
                Some(Hit {
                    t,
                    point,
                    normal: Face::new(self.axis, top).normal(),
                    front_face,
                    barycentric: None,
                })
            }
            Crossing::Side(root) => Some(Hit {
                t: root.t,
                // From the finer `t`, as the sphere's (a long direction magnifies the step).
                point: if S::EXACT_HITS {
                    let origin = ray.origin.exact().lift::<S::E2>().lift::<S::E3>();
                    (origin + ray.direction.exact().scale(root.fine)).map(S::round3)
                } else {
                    ray.at(root.t)
                },
                normal: S::unit3(root.radial)?,
                front_face: root.front_face,
                barycentric: None,
            }),
        }
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        if S::EXACT_HITS {
            self.any_exact(ray, interval)
        } else {
            self.crossing(ray, interval).is_some()
        }
    }

    /// `center ± radius` across the axis and `center ± half_height` along it, rounded
    /// outward.
    #[inline]
    fn bounding_box(&self) -> Aabb<S> {
        let (r, h) = (self.radius, self.half_height);
        let mut extent = Vec3::new(r, r, r);
        extent[self.axis] = h;
        Aabb::new(self.center - extent, self.center + extent).rounded_outward()
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::testing::{self, axial_shape_rejects_bad_input, query, ray, t_normal_face};

    /// Radius 1, from z = −1 to z = 1.
    const CAN: Cylinder<f64> = Cylinder::new(Vec3::new(0.0, 0.0, 0.0), Axis::Z, 1.0, 1.0);

    /// The same can along each axis: the side and both caps, from outside and from inside.
    #[test]
    fn side_and_caps_on_every_axis_from_outside_and_inside() {
        for (k, axis) in Axis::ALL.into_iter().enumerate() {
            let can = Cylinder::new(Vec3::ZERO, axis, 1.0, 1.0);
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
                t_normal_face(&can, &down, Interval::FORWARD),
                Some((2.0, along(1.0), true))
            );
            let hit = query(&can, &down, Interval::FORWARD).unwrap();
            assert_eq!(hit.point, Vec3::from(along(1.0)));
            let up = ray(along(-5.0), along(1.0));
            assert_eq!(
                t_normal_face(&can, &up, Interval::FORWARD),
                Some((4.0, along(-1.0), true))
            );
            let side = ray(across(-3.0), across(1.0));
            assert_eq!(
                t_normal_face(&can, &side, Interval::FORWARD),
                Some((2.0, across(-1.0), true))
            );
            // From inside: the exit, from behind.
            let inside = ray([0.0; 3], across(0.5));
            assert_eq!(
                t_normal_face(&can, &inside, Interval::FORWARD),
                Some((2.0, across(1.0), false))
            );
            let inside_up = ray([0.0; 3], along(0.25));
            assert_eq!(
                t_normal_face(&can, &inside_up, Interval::FORWARD),
                Some((4.0, along(1.0), false))
            );
        }
    }

    #[test]
    fn rim_and_silhouette_are_on_the_surface() {
        // Down the side's surface: the top cap's rim.
        let rim = ray([1.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(
            t_normal_face(&CAN, &rim, Interval::FORWARD),
            Some((4.0, [0.0, 0.0, 1.0], true))
        );
        let past = ray([1.0 + 1e-15, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(query(&CAN, &past, Interval::FORWARD), None);
        // Tangent to the side.
        let tangent = ray([1.0, -5.0, 0.5], [0.0, 1.0, 0.0]);
        assert_eq!(
            t_normal_face(&CAN, &tangent, Interval::FORWARD),
            Some((5.0, [1.0, 0.0, 0.0], true))
        );
        let beside = ray([1.0 + 1e-15, -5.0, 0.5], [0.0, 1.0, 0.0]);
        assert_eq!(query(&CAN, &beside, Interval::FORWARD), None);
        // Through the rim's corner, diagonally: enters the side at its top edge.
        let corner = ray([-2.0, 0.0, 2.0], [1.0, 0.0, -1.0]);
        let hit = query(&CAN, &corner, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.point), (1.0, Vec3::new(-1.0, 0.0, 1.0)));
        // Just above the corner: the top cap; just below: the side.
        let above = ray([-2.0, 0.0, 2.0 + 1e-9], [1.0, 0.0, -1.0]);
        assert_eq!(
            query(&CAN, &above, Interval::FORWARD).unwrap().normal,
            Vec3::new(0.0, 0.0, 1.0)
        );
        let below = ray([-2.0, 0.0, 2.0 - 1e-9], [1.0, 0.0, -1.0]);
        assert_eq!(
            query(&CAN, &below, Interval::FORWARD).unwrap().normal,
            Vec3::new(-1.0, 0.0, 0.0)
        );
        // Over the top, above the rim on both sides: a miss.
        let over = ray([-2.0, 0.0, 1.0 + 1e-9], [1.0, 0.0, 0.0]);
        assert_eq!(query(&CAN, &over, Interval::FORWARD), None);
    }

    #[test]
    fn parallel_rays_and_flat_cylinders() {
        // Along the axis, inside the rim or outside it.
        let inside = ray([0.5, 0.5, -4.0], [0.0, 0.0, 3.0]);
        assert_eq!(
            t_normal_face(&CAN, &inside, Interval::FORWARD),
            Some((1.0, [0.0, 0.0, -1.0], true))
        );
        let outside = ray([0.8, 0.8, -4.0], [0.0, 0.0, 3.0]);
        assert_eq!(query(&CAN, &outside, Interval::FORWARD), None);
        // Parallel to the caps, within their slab, on its boundary, or beyond it.
        let level = ray([-4.0, 0.0, 1.0], [1.0, 0.0, 0.0]);
        assert_eq!(
            t_normal_face(&CAN, &level, Interval::FORWARD),
            Some((3.0, [-1.0, 0.0, 0.0], true))
        );
        let high = ray([-4.0, 0.0, 1.0 + 1e-15], [1.0, 0.0, 0.0]);
        assert_eq!(query(&CAN, &high, Interval::FORWARD), None);
        // Height zero: a disc, hit from either side.
        let coin = Cylinder::new(Vec3::ZERO, Axis::Z, 0.0, 1.0);
        for dz in [-1.0, 1.0] {
            let r = ray([0.25, 0.0, -2.0 * dz], [0.0, 0.0, dz]);
            let hit = query(&coin, &r, Interval::FORWARD).unwrap();
            assert_eq!((hit.t, hit.point.z, hit.front_face), (2.0, 0.0, true));
        }
    }

    #[test]
    fn interval_ends_are_inclusive_and_roots_behind_need_a_negative_start() {
        let r = ray([0.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(
            t_normal_face(&CAN, &r, Interval::new(4.0, 4.0)).map(|x| x.0),
            Some(4.0)
        );
        assert_eq!(
            t_normal_face(&CAN, &r, Interval::new(6.0, 9.0)),
            Some((6.0, [0.0, 0.0, -1.0], false))
        );
        assert_eq!(query(&CAN, &r, Interval::new(0.0, 3.999)), None);
        assert_eq!(query(&CAN, &r, Interval::new(4.001, 5.999)), None);
        assert_eq!(query(&CAN, &r, Interval::new(9.0, 0.0)), None);
        let away = ray([0.0, 0.0, 5.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&CAN, &away, Interval::FORWARD), None);
        assert_eq!(
            t_normal_face(&CAN, &away, Interval::new(-10.0, 0.0)).map(|x| x.0),
            Some(-6.0)
        );
        let side_away = ray([3.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
        assert_eq!(query(&CAN, &side_away, Interval::FORWARD), None);
    }

    #[test]
    fn invalid_shapes_and_non_finite_fields_miss() {
        axial_shape_rejects_bad_input(|c, h, r| Cylinder::new(c, Axis::Z, h, r));
    }

    /// A query scaled by `2^k` (exactly) out of the moderate range reports `t·2^k`, its point
    /// scaled and the same normal: the rescaled path gives the moderate path's bits.
    #[test]
    fn scaled_queries_give_the_same_bits() {
        let rays = [
            ([0.2f32, -0.1, 5.3], [0.05f32, 0.1, -1.0]),
            ([-3.0, 0.3, 0.2], [1.0, 0.01, 0.02]),
            ([0.1, 0.2, 0.3], [0.3, -0.7, 0.2]),
        ];
        testing::scaled_queries_give_the_same_bits(
            |h, r| Cylinder::new(Vec3::new(0.0f32, 0.0, 0.0), Axis::Z, h, r),
            &rays,
        );
    }

    #[test]
    fn far_thin_cylinders_and_huge_coordinates_miss_rather_than_overflow() {
        // A rod far along its own axis, a ray nearly parallel to its caps passing its
        // (infinite) side: the side's quadratic has roots, but not within the caps' slab.
        let rod = Cylinder::new(Vec3::new(-0.243f32, 9.3e35, 0.0), Axis::Y, 2.4e8, 1.2e8);
        let r = Ray::new(
            Vec3::new(0.0, -1.17e31, 0.232),
            Vec3::new(-1.4e-3, -1.4e-45, 1e-19),
        );
        assert_eq!(query(&rod, &r, Interval::new(-0.01, f32::INFINITY)), None);
        // A needle (its r² underflows once scaled) far along its axis, and a ray from near the
        // axis line moving away from it: far from the needle at its slab, a miss.
        let needle = Cylinder::new(Vec3::new(1.6e6f32, 0.0, 0.0), Axis::X, 1.4e-37, 6.9e-38);
        let r = Ray::new(Vec3::ZERO, Vec3::new(6.1e-30, -7.8e-30, -3.2e-30));
        assert_eq!(query(&needle, &r, Interval::FORWARD), None);
        // A ray down the axis of a far post, barely tilted: `|D'|²r²` underflows once scaled,
        // and it is still a hit on the near cap.
        let post = Cylinder::new(Vec3::new(0.0f32, 0.0, -1.76e21), Axis::Z, 8.06e16, 4.03e16);
        let r = Ray::new(Vec3::ZERO, Vec3::new(1.8e-4, 0.0, -4.56e11));
        let hit = query(&post, &r, Interval::FORWARD).unwrap();
        assert_eq!(
            (hit.normal, hit.front_face),
            (Vec3::new(0.0, 0.0, 1.0), true)
        );
        let huge = Cylinder::new(Vec3::new(0.0f32, 0.0, 3e38), Axis::Z, 1e38, 1e38);
        let r = Ray::new(Vec3::new(0.0, 0.0, -3e38), Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(query(&huge, &r, Interval::FORWARD), None);
        // A cap whose plane is beyond the range is never hit.
        let tall = Cylinder::new(Vec3::new(0.0f32, 0.0, 3e38), Axis::Z, 1e38, 1.0);
        let r = Ray::new(Vec3::new(0.0, 0.0, 3e38), Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(query(&tall, &r, Interval::FORWARD), None);
    }

    #[test]
    fn bounding_box_holds_the_cylinder() {
        let c = Cylinder::new(Vec3::new(1.0f32, 2.0, 3.0), Axis::Y, 4.0, 0.5);
        let b = c.bounding_box();
        assert!(b.min.x <= 0.5 && b.max.x >= 1.5 && b.min.y <= -2.0 && b.max.y >= 6.0);
        assert!(b.min.z <= 2.5 && b.max.z >= 3.5 && b.max.y < 6.01);
    }

    /// Q16 rays down the side's surface, onto the rim exactly or a step outside it, and a ray
    /// through the rim's corner: decided exactly.
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_decides_the_rim_exactly() {
        use crate::fixed_point::Q16;
        let q = Q16::from_int;
        let step = Q16::from_bits(1);
        let can = Cylinder::new(Vec3::new(q(0), q(0), q(0)), Axis::Z, q(1), q(1));
        let down = |x: Q16| Ray::new(Vec3::new(x, q(0), q(5)), Vec3::new(q(0), q(0), -q(1)));
        let hit = can.closest_hit(&down(q(1)), Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.normal), (q(4), Vec3::new(q(0), q(0), q(1))));
        assert!(!can.any_hit(&down(q(1) + step), Interval::FORWARD));
        assert!(
            can.closest_hit(&down(q(1) + step), Interval::FORWARD)
                .is_none()
        );
        let corner = Ray::new(Vec3::new(-q(2), q(0), q(2)), Vec3::new(q(1), q(0), -q(1)));
        let hit = can.closest_hit(&corner, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.point), (q(1), Vec3::new(-q(1), q(0), q(1))));
        assert!(can.any_hit(&corner, Interval::new(q(1), q(1))));
        // It leaves through the bottom rim's corner, (1, 0, −1), at t = 3.
        let exit = can.closest_hit(&corner, Interval::new(q(2), q(5))).unwrap();
        assert_eq!((exit.t, exit.front_face), (q(3), false));
        assert!(!can.any_hit(&corner, Interval::new(q(3) + step, q(5))));
    }
}
