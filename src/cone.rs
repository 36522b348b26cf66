//! Ray–cone intersection: a solid capped cone whose axis is along x, y or z.
//!
//! # Method
//!
//! The cone of centre `C`, axis `k`, half-height `h` and radius `r` has its apex at
//! `C + h·e_k` and its base, a disc of radius `r`, at `C − h·e_k` (parry3d's `Cone`). With
//! `f = O − C`, `'` dropping the axial component, `H = 2h` and `a(t) = h − f_k − t·D_k` the
//! depth below the apex, the solid is where `H·|f' + tD'| ≤ r·a(t)` and `0 ≤ a(t) ≤ H`: the
//! double cone `Q(t) = H²|f' + tD'|² − r²a(t)² ≤ 0` within the slab between the apex's plane
//! and the base's, which keeps only the lower nappe. `Q(t) = A t² + 2B t + C` (of degree four
//! in the inputs) is E. Haines's ray–quadric form ("Essential Ray Tracing Algorithms", in
//! A. Glassner (ed.), *An Introduction to Ray Tracing*, 1989, §2.5); its discriminant,
//! expanded as the sphere's is by Lagrange's identity (Haines, Günther and Akenine-Möller,
//! *Ray Tracing Gems*, 2019, ch. 7), is
//!
//! `B² − AC = H²·(r²·|y·D' − e·f'|² − H²·(f' × D')_k²)`, with `y = h − f_k`, `e = −D_k`,
//!
//! a difference of two squares of values of degree three that does not cancel until the ray
//! grazes the cone.
//!
//! As for the [cylinder](crate::cylinder), whose steps this follows, the quadric's interval and
//! the slab's are never compared as numbers: the slab's ends are decided on their own
//! crossings. The base's crossing is inside the rim (the disc's test), the apex's only
//! through the apex itself; a crossing outside is before the quadric's interval if `Q` falls
//! there (the ray moves in) and after it otherwise. Unlike the cylinder's, the quadric's
//! leading coefficient `A` takes either sign (a ray steeper than the cone's side meets both
//! nappes), so the roots are labelled by the slope, not by order: the entry is where
//! `A t + B = −√disc`, the exit where `A t + B = +√disc`, each formed as `q/A` or `C/q`,
//! `q = −(B + sign(B)·√disc)`, whichever does not cancel (*Numerical Recipes* §5.6).
//!
//! Floats solve the quadratic from the ray's point nearest the centre, `t₀ = −f·D/|D|²`,
//! rather than from the origin: from a far origin `A`, `B` and `C` are large terms that cancel
//! (most where the ray runs near a side line through the apex, a hundredfold in the tests),
//! while moving the origin rounds only as `f` itself does. Fixed point forms them exactly.
//!
//! The surface is the closed side and base: the entry in the interval is a front-face hit,
//! else the exit a back-face hit (from an origin inside). The side's normal is the quadric's
//! gradient `(H²·(P − C)', r²·a)` normalised, fixed point's from the root's quotient, not from
//! the point rounded to the step (which near the apex or along a long direction would leave
//! no digit of it: [`Scalar::cone_normal`]); the base's is `−e_k` exactly, with the hit's
//! axial coordinate the base's own. At the apex (the only point a ray can enter there) the
//! normal is `+e_k`. A cone of height zero is never hit (it is a [disc](crate::disc)).
//!
//! # Exit order
//!
//! 1. Radius or half-height not positive (or `NaN`), fixed point: any input outside
//!    [`Scalar::DOMAIN`]: miss.
//! 2. Floats: the cylinder's step 2 (the query rescaled by powers of two where its fourth
//!    powers would leave the moderate range).
//! 3. The slab left before `t = 0` on an interval from `t ≥ 0`, or a ray parallel to the base
//!    outside the slab: miss. No square root, no division.
//! 4. Each end's crossing against its rim and, outside it, `Q`'s slope there: which part the
//!    entry and exit are on, or a miss. Floats divide once per end here; fixed point does not.
//! 5. Where both are on the side, a negative discriminant (the sign of `|x|² − z²`, exact in
//!    fixed point: [`Scalar::cone_covers`]): miss, with no square root and no division.
//! 6. The entry in the interval, else the exit: the base's `t` (fixed point: decided exactly
//!    on the quotient rounded to the step, [`Scalar::ratio_within2`]), or the side's root
//!    ([`Scalar::cone_root`]: a square root and a division, in fixed point on 256-bit words
//!    for the discriminant) checked against the interval. Unlike the cylinder's, fixed
//!    point's `any_hit` takes that square root and division too.
//! 7. `closest_hit` only: the normal (the side's needs an inverse square root).
//!
//! # Error bound
//!
//! Measured by `tests/cone.rs` against [`reference::ray_cone`](crate::reference::ray_cone) on
//! 600,000 cases per float type (uniform, aimed at the rim, the silhouette, the apex or the
//! base's plane and moved off it down to the type's precision, origins inside or on the
//! surface, rays along or across the axis or along a side line, small cones and short
//! directions, and uniform cases scaled by 10^±6 (f32) or 10^±60 (f64)); 500,000 unscaled
//! for the fixed-point types, and 100,000 at the corners of their domains
//! (`tests/domain.rs`), in the units of [`ErrorBound`](crate::ErrorBound) (ε the type's
//! machine epsilon, a step the fixed-point type's; the normal's error weighed in fixed point
//! by `k/(k + 1)`, `k` the local radius times the cosine of incidence,
//! [`Measures::Curved`](crate::reference::check::Measures::Curved)):
//!
//! | type | band | t | normal |
//! |------|------|---|--------|
//! | f32 | 16ε | 12ε | 6ε |
//! | f64 | 16ε | 8ε | 4ε |
//! | Q16, Q24 | 10⁻⁶ steps | 1 step | 2 steps |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured are in the README's accuracy table,
//! which `.ci/accuracy-table` writes from that test's output. Fixed point decides exactly
//! which parts the ray meets: the rims, the slopes and the discriminant's sign (of degree
//! six: the crate's only test past 128 bits, in 256-bit words only where the 62-bit cuts of
//! [`Scalar::cone_covers`] leave it open). The side's root is the exact one within
//! `0.5 + 2⁻³¹` steps (the square root of the exact discriminant to 61 bits, a division on
//! 93), and the interval is decided on that rounded value, as the reported `t`.
//!
//! # Domain
//!
//! Floats: finite centre, half-height, radius, origin and direction, with `f = O − C` and the
//! base's and apex's planes `C_k ± h` finite, at any scale down to the subnormals (step 2),
//! and a hit `t` that is normal or zero with a finite point. Outside it the query is a miss,
//! never a wrong or non-finite hit: `tests/extreme.rs` checks 10⁶ `f32` cases across the
//! whole exponent range and 10⁶ `f64` cases scaled across it, with no wrong hit and no wrong
//! miss inside the domain. Fixed point: centre, half-height, radius, origin and direction
//! within [`Scalar::DOMAIN`], the interval's ends valid; none there either, over 10⁶ cases per
//! type across the whole bit range.

use crate::aabb::Aabb;
use crate::cuboid::Face;
use crate::cylinder::{Cap, Cylinder, Level, Part, Passage, Rim, flat};
use crate::error::InputError;
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::shape::Shape;
use crate::vec3::{Axis, Vec3};

/// A solid cone with a flat base, its axis along x, y or z: apex at `center + half_height`
/// along the axis, base of `radius` at `center − half_height`, as parry3d's `Cone`.
///
/// A radius or half-height that is not positive is never hit.
///
/// ```
/// use isect::cone::Cone;
/// use isect::{Axis, Interval, Ray, Shape, Vec3};
///
/// // A traffic cone on the floor: base radius 0.5 at y = 0, apex at y = 2.
/// static MARKER: Cone<f32> = Cone::new(Vec3::new(0.0, 1.0, 0.0), Axis::Y, 1.0, 0.5);
///
/// // Level with the middle, where the radius is 0.25.
/// let ray = Ray::new(Vec3::new(-5.0, 1.0, 0.0), Vec3::new(1.0, 0.0, 0.0));
/// let side = MARKER.closest_hit(&ray, Interval::FORWARD).unwrap();
/// assert_eq!(side.t, 4.75);
/// assert!(side.normal.x < 0.0 && side.normal.y > 0.0); // out and up
///
/// // From below, onto the base.
/// let up = Ray::new(Vec3::new(0.25, -3.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// let base = MARKER.closest_hit(&up, Interval::FORWARD).unwrap();
/// assert_eq!((base.t, base.normal), (3.0, Vec3::new(0.0, -1.0, 0.0)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Cone<S> {
    /// The centre: the middle of the axis between the base and the apex.
    pub center: Vec3<S>,
    /// The axis the cone stands along, apex on its positive side.
    pub axis: Axis,
    /// Half the distance from the base to the apex.
    pub half_height: S,
    /// The base's radius.
    pub radius: S,
}

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(shape Cone, "cone",
    f32: [16.0, 12.0, 6.0, 0.0], f64: [16.0, 8.0, 4.0, 0.0], Q16: [1e-6, 1.0, 2.0, 0.0], Q24: [1e-6, 1.0, 2.0, 0.0]);

impl<S> Cone<S> {
    /// The cone of `center`, `axis`, `half_height` and `radius`.
    ///
    /// ```
    /// use isect::cone::Cone;
    /// use isect::{Axis, Vec3};
    ///
    /// const SPIKE: Cone<f32> = Cone::new(Vec3::new(0.0, 0.0, 1.0), Axis::Z, 1.0, 0.1);
    /// assert_eq!(SPIKE.axis, Axis::Z);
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

/// Where the ray enters or leaves the cone, found in the frame of the query that found it
/// (step 2 may have scaled it): the base's crossing `num/den` or the apex, or the side at `t`
/// with what [`Scalar::cone_normal`] takes there: the offset `from` which the side was solved
/// (floats moved it along the ray), the direction, the root's quotient from it and the cone
/// of that frame.
enum Crossing<S: Scalar> {
    End {
        num: S::E1,
        den: S::E1,
        t: S,
        apex: bool,
        front_face: bool,
    },
    Side {
        t: S,
        from: Vec3<S::E1>,
        along: Vec3<S::E1>,
        root: [S::E4; 2],
        frame: Cone<S>,
        front_face: bool,
    },
}

impl<S: Scalar> Crossing<S> {
    /// Floats: the crossing's `t`.
    #[inline(always)]
    fn t(&self) -> S {
        match self {
            Crossing::End { t, .. } | Crossing::Side { t, .. } => *t,
        }
    }

    /// Floats: the crossing with its `t` replaced.
    #[inline(always)]
    fn with_t(mut self, new: S) -> Self {
        match &mut self {
            Crossing::End { t, .. } | Crossing::Side { t, .. } => *t = new,
        }
        self
    }
}

/// The side's quadratic `A t² + 2B t + C` (`coefficients`) and its discriminant's parts,
/// `B² − AC = H²·(|x|² − z²)`, `height = H`.
struct Quadric<S: Scalar> {
    /// The offset from the centre the ray is solved from (floats: moved along the ray).
    from: Vec3<S::E1>,
    coefficients: [S::E4; 3],
    x: Vec3<S::E3>,
    z: S::E3,
    height: S::E1,
}

impl<S: Scalar> Cone<S> {
    /// The cone, checked: finite values within [`Scalar::DOMAIN`], a positive radius and a
    /// positive half-height.
    ///
    /// ```
    /// use isect::cone::Cone;
    /// use isect::{Axis, InputError, Vec3};
    ///
    /// assert!(Cone::try_new(Vec3::ZERO, Axis::Z, 1.0f32, 1.0).is_ok());
    /// assert_eq!(Cone::try_new(Vec3::ZERO, Axis::Z, 1.0f32, 0.0), Err(InputError::NonPositiveRadius));
    /// assert_eq!(Cone::try_new(Vec3::ZERO, Axis::Z, 0.0f32, 1.0), Err(InputError::Empty));
    /// ```
    pub fn try_new(
        center: Vec3<S>,
        axis: Axis,
        half_height: S,
        radius: S,
    ) -> Result<Self, InputError> {
        let cylinder = Cylinder::try_new(center, axis, half_height, radius)?;
        if !(half_height > S::ZERO) {
            return Err(InputError::Empty);
        }
        Ok(Self::new(cylinder.center, axis, half_height, radius))
    }

    /// The cylinder of the same centre, axis, half-height and radius: the cone's bounding
    /// solid, whose admission, scaling and box the cone shares.
    #[inline(always)]
    fn hull(&self) -> Cylinder<S> {
        Cylinder::new(self.center, self.axis, self.half_height, self.radius)
    }

    /// Steps 3 and 4: how the ray passes the slab's ends and the side, or `None` for a miss.
    /// The near and far [`Cap`]s are the slab's ends along the ray, `top` the apex's.
    #[inline(never)]
    fn passage(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Passage<S>> {
        let zero = S::E1::ZERO;
        let axis = self.axis;
        let f = ray.origin.exact() - self.center.exact();
        let d = ray.direction.exact();
        let (h, r) = (self.half_height.exact(), self.radius.exact());
        let (fk, dk) = (f[axis], d[axis]);
        if dk == zero {
            return (-h <= fk && fk <= h).then_some(Passage::Level(Level::Within));
        }
        let down = dk < zero;
        let (z, den) = if down { (-fk, -dk) } else { (fk, dk) };
        let (near, far) = (-h - z, h - z);
        let (two, step) = (S::from_int(2).exact(), S::MIN_POSITIVE.exact());
        if interval.min >= S::ZERO && far < zero && -far * two > den * step {
            return None;
        }
        let (fp, dp) = (flat(f, axis), flat(d, axis));
        let (height, r2) = (h + h, r * r);
        // At a crossing `s = num/den` the flat offset `f' + sD'` is `w/den`,
        // `w = f'·den + D'·num`: fixed point multiplies it out (exact, no division), floats
        // divide for `s` (multiplied out, a tiny `den` would take every term into the
        // subnormals).
        let (rim, unit): (S::E2, S::E1) = if S::EXACT_HITS {
            (r * den, den)
        } else {
            (S::E2::from(r), S::ONE.exact())
        };
        let e = -dk;
        // The crossing, whether it is inside its rim, and the sign of `Q`'s slope there
        // (`den·Q'/2`, up to a positive factor): at the base `H·(D'·w) − r²·e·den`, at the
        // apex `D'·w`.
        let end = |num: S::E1, apex: bool| {
            let cap = Cap {
                num,
                den,
                top: apex,
            };
            let along = if S::EXACT_HITS {
                num
            } else {
                let t = S::ratio2(S::E2::from(num), S::E2::from(den));
                if !t.is_finite() {
                    // Beyond the range (never in an interval): outside the rim, before the
                    // side (`num < 0`) or after it.
                    return (cap, false, S::E4::from(S::E3::from(S::E2::from(num))));
                }
                t.exact()
            };
            let w: Vec3<S::E2> = fp.scale(unit) + dp.scale(along);
            let radial: S::E3 = w.dot(dp);
            if apex {
                let inside = w == Vec3::splat(S::E2::ZERO);
                (cap, inside, S::E4::from(radial))
            } else {
                let inside = w.length_squared::<S::E4>() <= rim * rim;
                (cap, inside, radial * height - r2 * e * unit)
            }
        };
        let (entry, entry_inside, entry_slope) = end(near, down);
        let (exit, exit_inside, exit_slope) = end(far, !down);
        let zero4 = S::E4::ZERO;
        let near_rim = if entry_inside {
            Rim::Inside
        } else if entry_slope < zero4 {
            Rim::Before
        } else {
            Rim::After
        };
        let far_rim = if exit_inside {
            Rim::Inside
        } else if exit_slope > zero4 {
            Rim::After
        } else {
            Rim::Before
        };
        Some(Passage::Across {
            near: (entry, near_rim),
            far: (exit, far_rim),
        })
    }

    /// The side's [`Quadric`] for the ray moved to `t = shift` (floats; fixed point's is not
    /// moved), in the query's frame.
    #[inline(always)]
    fn quadric(&self, ray: &Ray<S>, shift: S) -> Quadric<S> {
        let axis = self.axis;
        let f = if S::EXACT_HITS {
            ray.origin.exact() - self.center.exact()
        } else {
            (ray.origin - self.center + ray.direction * shift).exact()
        };
        let d = ray.direction.exact();
        let (h, r) = (self.half_height.exact(), self.radius.exact());
        let (fp, dp) = (flat(f, axis), flat(d, axis));
        let (y, e) = (h - f[axis], -d[axis]);
        let height = h + h;
        let (h2, r2): (S::E2, S::E2) = (height * height, r * r);
        let a = h2 * dp.length_squared::<S::E2>() - r2 * (e * e);
        let b = h2 * fp.dot::<S::E1, S::E2>(dp) - r2 * (y * e);
        let c = h2 * fp.length_squared::<S::E2>() - r2 * (y * y);
        let u: Vec3<S::E2> = dp.scale(y) - fp.scale(e);
        let x = u.map(|v| v * r);
        let z = fp.cross::<S::E2>(dp)[axis] * height;
        Quadric {
            from: f,
            coefficients: [a, b, c],
            x,
            z,
            height,
        }
    }

    /// The first crossing in the interval (steps 1 to 6).
    #[inline(always)]
    fn crossing(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Crossing<S>> {
        let hull = self.hull();
        if !hull.admitted(ray, interval) || !(self.half_height > S::ZERO) {
            return None;
        }
        if !hull.moderate(ray) {
            return self.rescaled(ray, interval);
        }
        self.first(ray, interval)
    }

    /// Steps 3 to 6 in the query's frame. Out of line: `closest_hit`, `any_hit` and the
    /// rescaled path share it (in a scene, both queries are linked).
    #[inline(never)]
    fn first(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Crossing<S>> {
        let passage = self.passage(ray, interval)?;
        let both_sides = matches!(
            passage,
            Passage::Level(_)
                | Passage::Across {
                    near: (_, Rim::Before),
                    far: (_, Rim::After)
                }
        );
        let (entry, exit) = Part::of(passage)?;
        // Floats solve the side from the ray's point nearest the centre, `t₀ = −f·D/|D|²`: from
        // a far origin, `A`, `B` and `C` are large terms that cancel (most where the ray runs
        // near a side line through the apex), while the rounding of the moved origin is
        // that of `f` itself. Fixed point's are exact.
        let shift = if S::EXACT_HITS {
            S::ZERO
        } else {
            let f = ray.origin - self.center;
            -f.dot::<S, S>(ray.direction) / ray.direction.length_squared::<S>()
        };
        let quadric = self.quadric(ray, shift);
        if both_sides && !S::cone_covers(quadric.x, quadric.z) {
            return None;
        }
        let side = |exit: bool| self.side_root(ray, interval, &quadric, shift, exit);
        let end = |part: Part<S>, front_face: bool| {
            let Part::Cap(Cap { num, den, top }) = part else {
                return None;
            };
            let t = self.end_within(ray, interval, num, den, top)?;
            Some(Crossing::End {
                num,
                den,
                t,
                apex: top,
                front_face,
            })
        };
        match (entry, exit) {
            (Part::Side, Part::Side) => side(false).or_else(|| side(true)),
            (Part::Side, exit) => side(false).or_else(|| end(exit, false)),
            (entry, Part::Side) => end(entry, true).or_else(|| side(true)),
            (entry, exit) => end(entry, true).or_else(|| end(exit, false)),
        }
    }

    /// The side's entry (or `exit`) root if it is in the interval, with what its normal takes.
    /// Out of line: [`Cone::first`] asks for it from four places.
    #[inline(never)]
    fn side_root(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        quadric: &Quadric<S>,
        shift: S,
        exit: bool,
    ) -> Option<Crossing<S>> {
        let quadratic = quadric.coefficients;
        let (from_shift, root) =
            S::cone_root(quadric.x, quadric.z, quadric.height, quadratic, exit)?;
        let t = if S::EXACT_HITS {
            from_shift
        } else {
            shift + from_shift
        };
        // The quotient kept its digits; the sum with the shift is normal or zero.
        let resolved = S::EXACT_HITS
            || (S::quotient_resolved(from_shift, quadratic[2] == S::E4::ZERO)
                && S::quotient_resolved(t, true));
        let finite = S::EXACT_HITS || ray.at(t).is_finite();
        if !(resolved && finite && interval.contains(t)) {
            return None;
        }
        Some(Crossing::Side {
            t,
            from: quadric.from,
            along: ray.direction.exact(),
            root,
            frame: *self,
            front_face: !exit,
        })
    }

    /// Whether an end's crossing `num/den` is in the interval: fixed point exactly on the
    /// quotient rounded to the step, without dividing (`Some(0)`: `closest_hit` divides);
    /// floats on the rounded quotient, normal or zero, with a finite point and plane.
    #[inline(always)]
    fn end_within(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        num: S::E1,
        den: S::E1,
        apex: bool,
    ) -> Option<S> {
        let (num2, den2) = (S::E2::from(num), S::E2::from(den));
        if S::EXACT_HITS {
            return S::ratio_within2(num2, den2, interval).then_some(S::ZERO);
        }
        let t = S::ratio2(num2, den2);
        let ok = interval.contains(t)
            && S::quotient_resolved(t, num == S::E1::ZERO)
            && ray.at(t).is_finite()
            && self.plane(apex).is_finite();
        ok.then_some(t)
    }

    /// The axial coordinate of the apex or the base.
    #[inline(always)]
    fn plane(&self, apex: bool) -> S {
        let (c, h) = (self.center[self.axis], self.half_height);
        if apex { c + h } else { c - h }
    }

    /// Step 2's query solved in the frame [`Cylinder::scaled`] puts it, `t` scaled back and
    /// checked against the interval.
    #[cold]
    #[inline(never)]
    fn rescaled(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Crossing<S>> {
        let (near, scaled, wide, k) = self.hull().scaled(ray, interval)?;
        let near = Cone::new(near.center, near.axis, near.half_height, near.radius);
        let found = near.first(&scaled, wide)?;
        let scaled_t = found.t();
        let crossing = found.with_t(scaled_t.scale_pow2(-k));
        let t = crossing.t();
        let sure = S::quotient_resolved(t, scaled_t == S::ZERO);
        let on_end = match crossing {
            Crossing::End { apex, .. } => self.plane(apex).is_finite(),
            Crossing::Side { .. } => true,
        };
        (sure && on_end && interval.contains(t) && t.is_finite() && ray.at(t).is_finite())
            .then_some(crossing)
    }
}

impl<S: Scalar> Shape<S> for Cone<S> {
    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        match self.crossing(ray, interval)? {
            Crossing::End {
                num,
                den,
                t,
                apex,
                front_face,
            } => {
                let t = if S::EXACT_HITS {
                    S::ratio2(S::E2::from(num), S::E2::from(den))
                } else {
                    t
                };
                let mut point = ray.at_exact(t);
                point[self.axis] = self.plane(apex);
                Some(Hit {
                    t,
                    point,
                    normal: Face::new(self.axis, apex).normal(),
                    front_face,
                    barycentric: None,
                })
            }
            Crossing::Side {
                t,
                from,
                along,
                root,
                frame,
                front_face,
            } => Some(Hit {
                t,
                point: ray.at_exact(t),
                // `None` only at the apex itself: the apex's.
                normal: {
                    let shape = (frame.half_height.exact(), frame.radius.exact());
                    S::cone_normal(from, along, self.axis, shape, root)
                        .unwrap_or(Face::new(self.axis, true).normal())
                },
                front_face,
                barycentric: None,
            }),
        }
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.crossing(ray, interval).is_some()
    }

    /// The [cylinder](crate::cylinder)'s box: `center ± radius` across the axis and
    /// `center ± half_height` along it, rounded outward.
    #[inline]
    fn bounding_box(&self) -> Aabb<S> {
        self.hull().bounding_box()
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::testing::{self, axial_shape_rejects_bad_input, query, ray, t_normal_face};

    /// Apex at z = 1, base of radius 1 at z = −1: the radius at height `z` is `(1 − z)/2`.
    const PEAK: Cone<f64> = Cone::new(Vec3::new(0.0, 0.0, 0.0), Axis::Z, 1.0, 1.0);

    /// `(across·a + along·b)/|…|` as an array, for the side's normals.
    fn tilted(k: usize, a: f64, b: f64) -> Vec3<f64> {
        let mut n = [0.0; 3];
        n[(k + 1) % 3] = a;
        n[k] = b;
        Vec3::from(n) * (1.0 / (a * a + b * b).sqrt())
    }

    fn close(a: Vec3<f64>, b: Vec3<f64>) -> bool {
        (a - b).max_abs() < 1e-15
    }

    /// The same cone along each axis: the apex, the base and the side, from outside and from
    /// inside.
    #[test]
    fn apex_base_and_side_on_every_axis_from_outside_and_inside() {
        for (k, axis) in Axis::ALL.into_iter().enumerate() {
            let cone = Cone::new(Vec3::ZERO, axis, 1.0, 1.0);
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
            let at = |o: [f64; 3], d: [f64; 3]| query(&cone, &ray(o, d), Interval::FORWARD);
            // Down the axis onto the apex, up it onto the base.
            let apex = at(along(5.0), along(-2.0)).unwrap();
            assert_eq!(
                (apex.t, apex.normal, apex.front_face),
                (2.0, Vec3::from(along(1.0)), true)
            );
            assert_eq!(apex.point, Vec3::from(along(1.0)));
            let base = at(along(-5.0), along(1.0)).unwrap();
            assert_eq!(
                (base.t, base.normal, base.front_face),
                (4.0, Vec3::from(along(-1.0)), true)
            );
            // Level with the centre, where the radius is 0.5: the gradient (H²·ρ, r²·a) is
            // (−2, 1) there.
            let side = at(across(-3.0), across(1.0)).unwrap();
            assert_eq!((side.t, side.front_face), (2.5, true));
            assert!(
                close(side.normal, tilted(k, -2.0, 1.0)),
                "{:?}",
                side.normal
            );
            // From inside, a quarter below the centre (radius 0.75): the exit, from behind.
            let mut o = along(-0.5);
            o[(k + 1) % 3] = 0.0;
            let exit = at(o, across(0.5)).unwrap();
            assert_eq!((exit.t, exit.front_face), (1.5, false));
            assert!(close(exit.normal, tilted(k, 2.0, 1.0)), "{:?}", exit.normal);
            // Up the axis from inside: out through the apex.
            let up = at([0.0; 3], along(0.25)).unwrap();
            assert_eq!(
                (up.t, up.normal, up.front_face),
                (4.0, Vec3::from(along(1.0)), false)
            );
        }
    }

    #[test]
    fn rim_apex_and_the_upper_nappe() {
        // Down the side's extension: it touches the solid at the rim only.
        let rim = ray([1.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        let hit = query(&PEAK, &rim, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.point), (6.0, Vec3::new(1.0, 0.0, -1.0)));
        let past = ray([1.0 + 1e-15, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(query(&PEAK, &past, Interval::FORWARD), None);
        // Along a side line from above the apex: the upper nappe is no part of the solid, so
        // the ray meets it at the apex and runs down its surface to the rim.
        let line = ray([-1.0, 0.0, 5.0], [0.5, 0.0, -2.0]);
        let hit = query(&PEAK, &line, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.point.z), (2.0, 1.0));
        // Beside the apex, on the upper nappe's side: a miss, though the double cone is hit.
        let beside = ray([-1.0, 0.0, 4.0], [1.0, 0.0, 0.0]);
        assert_eq!(query(&PEAK, &beside, Interval::FORWARD), None);
        // Level with the base plane, within the rim: entered at the rim circle.
        let level = ray([-3.0, 0.0, -1.0], [1.0, 0.0, 0.0]);
        assert_eq!(query(&PEAK, &level, Interval::FORWARD).unwrap().t, 2.0);
        let below = ray([-3.0, 0.0, -1.0 - 1e-15], [1.0, 0.0, 0.0]);
        assert_eq!(query(&PEAK, &below, Interval::FORWARD), None);
        // Steeper than the side, from below the base, beside the axis: in through the base,
        // out through the side.
        let steep = ray([0.5, 0.0, -3.0], [0.0, 0.0, 1.0]);
        let hit = query(&PEAK, &steep, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.normal), (2.0, Vec3::new(0.0, 0.0, -1.0)));
        let out = query(&PEAK, &steep, Interval::new(2.5, 9.0)).unwrap();
        assert_eq!((out.t, out.front_face), (3.0, false));
    }

    #[test]
    fn interval_ends_are_inclusive_and_roots_behind_need_a_negative_start() {
        let r = ray([0.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(
            t_normal_face(&PEAK, &r, Interval::new(4.0, 4.0)),
            Some((4.0, [0.0, 0.0, 1.0], true))
        );
        assert_eq!(
            t_normal_face(&PEAK, &r, Interval::new(5.0, 9.0)),
            Some((6.0, [0.0, 0.0, -1.0], false))
        );
        assert_eq!(query(&PEAK, &r, Interval::new(0.0, 3.999)), None);
        assert_eq!(query(&PEAK, &r, Interval::new(4.001, 5.999)), None);
        assert_eq!(query(&PEAK, &r, Interval::new(9.0, 0.0)), None);
        let away = ray([0.0, 0.0, 5.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&PEAK, &away, Interval::FORWARD), None);
        // Behind, the line enters through the base at t = −6.
        assert_eq!(
            t_normal_face(&PEAK, &away, Interval::new(-10.0, 0.0)),
            Some((-6.0, [0.0, 0.0, -1.0], true))
        );
    }

    #[test]
    fn invalid_shapes_and_non_finite_fields_miss() {
        axial_shape_rejects_bad_input(|c, h, r| Cone::new(c, Axis::Z, h, r));
        // Height zero: never hit (a disc is a `Disc`).
        let flat = Cone::new(Vec3::ZERO, Axis::Z, 0.0, 1.0);
        let r = ray([0.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
        assert_eq!(query(&flat, &r, Interval::FORWARD), None);
    }

    /// A query scaled by `2^k` (exactly) out of the moderate range reports `t·2^k`, its point
    /// scaled and the same normal: the rescaled path gives the moderate path's bits.
    #[test]
    fn scaled_queries_give_the_same_bits() {
        let rays = [
            ([0.2f32, -0.1, 5.3], [0.05f32, 0.1, -1.0]),
            ([-3.0, 0.3, -0.2], [1.0, 0.01, 0.02]),
            ([0.1, 0.2, -0.3], [0.3, -0.7, 0.2]),
            ([0.1, 0.2, -4.0], [0.0, 0.0, 1.0]),
        ];
        testing::scaled_queries_give_the_same_bits(
            |h, r| Cone::new(Vec3::new(0.0f32, 0.0, 0.0), Axis::Z, h, r),
            &rays,
        );
    }

    #[test]
    fn far_cones_and_huge_coordinates_miss_rather_than_overflow() {
        let huge = Cone::new(Vec3::new(0.0f32, 0.0, 3e38), Axis::Z, 1e38, 1e38);
        let r = Ray::new(Vec3::new(0.0, 0.0, -3e38), Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(query(&huge, &r, Interval::FORWARD), None);
        // An apex whose plane is beyond the range is never hit; the base below it is.
        let tall = Cone::new(Vec3::new(0.0f32, 0.0, 3e38), Axis::Z, 1e38, 1.0);
        let up = Ray::new(Vec3::new(0.0, 0.0, 3.4e38), Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(query(&tall, &up, Interval::FORWARD), None);
        let down = Ray::new(Vec3::new(0.0, 0.0, 3.4e38), Vec3::new(0.0, 0.0, -1.0));
        let exit = query(&tall, &down, Interval::FORWARD).unwrap();
        assert_eq!((exit.point.z, exit.front_face), (3e38f32 - 1e38, false));
        // A far ray along a side line, whose quadratic's terms all cancel: still the hit the
        // nearby one has, moved.
        let cone = Cone::new(Vec3::new(0.0f32, 0.0, 0.0), Axis::Z, 1.0, 1.0);
        let near = Ray::new(Vec3::new(-1.0, 0.0, 1.0), Vec3::new(0.5, 0.0, -1.0));
        let far = Ray::new(
            Vec3::new(-1.0 - 5e3, 0.0, 1.0 + 1e4),
            Vec3::new(0.5, 0.0, -1.0),
        );
        let (a, b) = (
            query(&cone, &near, Interval::FORWARD).unwrap(),
            query(&cone, &far, Interval::FORWARD).unwrap(),
        );
        assert!((a.point - b.point).max_abs() < 2e-3, "{a:?} {b:?}");
    }

    #[test]
    fn bounding_box_holds_the_cone() {
        let c = Cone::new(Vec3::new(1.0f32, 2.0, 3.0), Axis::Y, 4.0, 0.5);
        let b = c.bounding_box();
        assert!(b.min.x <= 0.5 && b.max.x >= 1.5 && b.min.y <= -2.0 && b.max.y >= 6.0);
        assert!(b.min.z <= 2.5 && b.max.z >= 3.5 && b.max.y < 6.01);
    }

    /// Q16 rays onto the rim exactly or a step outside it, through the apex or a step beside
    /// it: decided exactly.
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_decides_the_rim_and_the_apex_exactly() {
        use crate::fixed_point::Q16;
        let q = Q16::from_int;
        let step = Q16::from_bits(1);
        let peak = Cone::new(Vec3::new(q(0), q(0), q(0)), Axis::Z, q(1), q(1));
        let down = |x: Q16| Ray::new(Vec3::new(x, q(0), q(5)), Vec3::new(q(0), q(0), -q(1)));
        let hit = peak.closest_hit(&down(q(1)), Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.point), (q(6), Vec3::new(q(1), q(0), -q(1))));
        assert!(!peak.any_hit(&down(q(1) + step), Interval::FORWARD));
        assert!(
            peak.closest_hit(&down(q(1) + step), Interval::FORWARD)
                .is_none()
        );
        // Straight down onto the apex, and a step beside it: the side just below the apex.
        let apex = peak.closest_hit(&down(q(0)), Interval::FORWARD).unwrap();
        assert_eq!((apex.t, apex.normal), (q(4), Vec3::new(q(0), q(0), q(1))));
        let beside = peak.closest_hit(&down(step), Interval::FORWARD).unwrap();
        assert!(beside.t > q(4) && beside.normal.x > q(0));
        // Level with the base's plane, from outside: entered on the rim circle.
        let level = Ray::new(Vec3::new(-q(3), q(0), -q(1)), Vec3::new(q(1), q(0), q(0)));
        assert_eq!(peak.closest_hit(&level, Interval::FORWARD).unwrap().t, q(2));
        let below = Ray::new(
            Vec3::new(-q(3), q(0), -q(1) - step),
            Vec3::new(q(1), q(0), q(0)),
        );
        assert!(!peak.any_hit(&below, Interval::FORWARD));
    }
}
