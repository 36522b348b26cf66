//! Ray–sphere intersection.
//!
//! # Method
//!
//! Substituting `R(t) = O + tD` into `|X − C|² = r²` gives `a t² + 2b t + c = 0` with
//! `f = O − C`, `a = D·D`, `b = f·D` and `c = f·f − r²`. [The lecture](crate#the-lecture) this crate grew from writes
//! the quadratic with `a = 1` (it assumes `|D| = 1`) and its discriminant as
//! `4[(A−C)·D]² − 4(A−C)² + r²`, with the sign of `r²` and the factor 4 on it slipped; the
//! correct quarter-discriminant is `b² − ac`.
//!
//! `b² − ac` cancels badly when the sphere is small next to its distance. This kernel uses
//! Lagrange's identity, `b² − ac = a r² − |f × D|²`: the discriminant from the ray's
//! perpendicular distance to the centre, as Haines, Günther and Akenine-Möller recommend
//! ("Precision Improvements for Ray/Sphere Intersection", *Ray Tracing Gems*, 2019, ch. 7), here
//! in a form that needs no division. Fixed point, whose products are exact, forms `b² − ac`
//! itself, two products instead of four and a cross product. The roots come from
//! `q = −(b + sign(b)·√Δ)` as `c/q` and `q/a` (Press et al., *Numerical Recipes*, §5.6), which
//! never subtracts nearly equal values; when `b = 0` the sign is taken as positive, and
//! `q = 0` (a tangent ray starting on the sphere) gives the double root `t = 0`.
//!
//! # Exit order
//!
//! 0. Floats, the common case, in the careful path's order with its checks proven away:
//!    both roots behind the origin (step 2), or `Δ < 0` where `a` and `r²` are at least
//!    `2^((24 + MIN_EXP − 1)/2)` (step 3: nothing lost to underflow), is a miss with no
//!    square root and no division. A crossing with a positive radius, `a`, `r²` and
//!    `f·f + r²` [moderate](crate::Exact::moderate) and `Δ ≥ 128ε·a·(f·f + r²)`
//!    ([`Scalar::roots_apart`]: the rounded roots keep their order, which the sign of `b`
//!    gives, and `f + tD` is far from zero) is decided by one square root and one division
//!    per root tried, with the interval test on the rounded root and the point's finiteness.
//!    Every other query takes steps 1 to 7.
//! 1. Radius not positive (or `NaN`): miss.
//! 2. Origin outside (`c > 0`) moving away (`b > 0`) with `interval.min ≥ 0`: both roots are
//!    negative, miss. No square root, no division.
//! 3. `a·r²` below [`MIN_POSITIVE`](crate::Exact::MIN_POSITIVE) (zero or vanishing
//!    direction, underflow), `Δ < 0` (the ray passes the sphere), or `Δ` or `c` not finite
//!    (overflow, `NaN`): miss, unless (floats) a value it came from lost digits to underflow
//!    (step 5). No square root, no division.
//! 4. Fixed point only: which root, rounded to the step, lies in the interval, decided exactly
//!    without forming it ([`Scalar::roots_within`]: the signs of the quadratic and of its
//!    slope half a step outside the interval's ends). `any_hit` returns here, with no square
//!    root and no division.
//! 5. Floats only, rare: if `a`, `r²`, `a·r²`, `b` or `f·f` lost digits to underflow
//!    ([`Scalar::sphere_resolved`]), the query is solved again centred on the sphere and
//!    scaled by powers of two (exactly) to lengths and a direction of about one, its `t`
//!    scaled back.
//! 6. One square root and a division per root give the roots. The near root, if its rounded
//!    `t` is in the interval, is a front-face hit; otherwise the far root likewise is a
//!    back-face hit (the ray leaves the sphere, e.g. from an origin inside it); otherwise a
//!    miss. A float root that underflows to a subnormal or zero (with `c ≠ 0`) is a miss.
//! 7. `closest_hit` only: the normal, `P − C` normalised (a second square root).
//!
//! # Error bound
//!
//! Measured by `tests/sphere.rs` against [`reference::ray_sphere`](crate::reference::ray_sphere) on
//! 500,000 cases per type (uniform, far: 10 to 10⁴ radii, grazing: down to the type's precision
//! from the silhouette, origins on or inside the surface, scaled by 10^±6 (f32) or 10^±60
//! (f64); 400,000 unscaled for the fixed-point types), in the relative units of [`ErrorBound`](crate::ErrorBound);
//! ε is the type's machine epsilon, a step the fixed-point type's.
//!
//! | type | band | t | normal |
//! |------|------|---|--------|
//! | f32 | 16ε | 4ε | 2ε |
//! | f64 | 16ε | 4ε | 2ε |
//! | Q16, Q24 | 10⁻⁶ steps | 1 step (measured 0.5) | 2 steps (measured 0.9) |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured in `f32` and `f64` are in the README's
//! accuracy table, which `.ci/accuracy-table` writes from this test's output.
//!
//! Fixed point reports the exact root rounded to the nearest step (ties up) and decides hit or
//! miss exactly on that `t`, including intervals that end on or next to a root
//! (`fixed_point_decides_at_the_roots_exactly`, against an exact integer oracle), so a hit at
//! `T` is a hit on every interval containing `T`. Its band is the double-double oracle's own
//! precision (a ray starting on the surface gives it an entry root of about −10⁻³³) and, at
//! the interval's ends, half a step of `t` (a root that close outside an end is reported on
//! it; [`Outcome::end_gap`](crate::reference::Outcome::end_gap)).
//!
//! # Domain
//!
//! Floats: every query whose `f = O − C` and squared quantities (`a`, `r²`, `a·r²`, `b`, `f·f`,
//! `|f × D|²`) are finite, with `a·r²` normal, at any scale down to the subnormals (`a` or
//! `r²` may underflow: a query whose products lose digits is solved again at a safe scale,
//! step 5), and a root that is normal or zero, with a finite point. Outside it the query is a
//! miss, never a wrong or non-finite hit: `tests/extreme.rs` checks 10⁶ `f32` cases drawn
//! across the whole exponent range and 10⁶ `f64` cases scaled across it, with no wrong hit,
//! no wrong miss inside this domain (its predicate keeps a factor of two from `MIN_POSITIVE`
//! and sixteen from `MAX`), and a hit at `T` always a hit on `[T, T]` (floats decide on the
//! rounded `t` they report).
//!
//! Fixed point: centre, radius, origin and direction within
//! [`Scalar::DOMAIN`], the interval's ends valid; the same test
//! finds no wrong hit and no wrong miss inside it over 10⁶ cases per type across the whole
//! bit range.

use crate::aabb::Aabb;
use crate::error::{InputError, in_domain, vec_in_domain};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::shape::Shape;
use crate::vec3::Vec3;

/// A sphere given by its centre and radius.
///
/// A sphere whose radius is not positive (zero, negative, `NaN`) is never hit.
///
/// ```
/// use isect::{Interval, Ray, Shape, Sphere, Vec3};
///
/// static BALL: Sphere<f32> = Sphere::new(Vec3::new(0.0, 0.0, 0.0), 2.0);
///
/// // A direction of length 2: t is in units of it.
/// let ray = Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::new(2.0, 0.0, 0.0));
/// let hit = BALL.closest_hit(&ray, Interval::FORWARD).unwrap();
/// assert_eq!(hit.t, 4.0);
/// assert_eq!(hit.normal, Vec3::new(-1.0, 0.0, 0.0));
/// assert!(hit.front_face);
///
/// // From inside, the ray hits the far side from behind.
/// let inside = Ray::new(Vec3::ZERO, Vec3::new(0.0, 1.0, 0.0));
/// let exit = BALL.closest_hit(&inside, Interval::FORWARD).unwrap();
/// assert_eq!((exit.t, exit.front_face), (2.0, false));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Sphere<S> {
    /// Centre.
    pub center: Vec3<S>,
    /// Radius.
    pub radius: S,
}

impl<S> Sphere<S> {
    /// A sphere from its centre and radius.
    ///
    /// ```
    /// use isect::{Sphere, Vec3};
    ///
    /// const BALL: Sphere<f32> = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
    /// assert_eq!(BALL.radius, 1.0);
    /// ```
    #[inline]
    pub const fn new(center: Vec3<S>, radius: S) -> Self {
        Self { center, radius }
    }
}

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(shape Sphere, "sphere",
    f32: [16.0, 4.0, 2.0, 0.0], f64: [16.0, 4.0, 2.0, 0.0], Q16: [1e-6, 1.0, 2.0, 0.0], Q24: [1e-6, 1.0, 2.0, 0.0]);

/// A query's quadratic `a t² + 2b t + c` with `f = O − C` and `D`, its quarter discriminant
/// `disc ≥ 0`, and which of its roots lie in the interval where the type decides that exactly.
#[derive(Clone, Copy)]
struct Equation<S: Scalar> {
    f: Vec3<S::E1>,
    d: Vec3<S::E1>,
    a: S::E2,
    b: S::E2,
    c: S::E2,
    disc: S::E4,
    within: Option<[bool; 2]>,
    /// Floats: no digits lost to underflow ([`Scalar::sphere_resolved`]); if not, the query
    /// is solved again at a safe scale ([`Sphere::rescaled`]).
    resolved: bool,
}

/// The accepted root: everything `any_hit` needs, and what `closest_hit` builds on (and the
/// [cylinder](crate::cylinder)'s side, whose quadratic is this one without the axial parts).
pub(crate) struct Root<S: Scalar> {
    pub(crate) t: S,
    /// `t` kept finer ([`Scalar::fine_ratio2`]), as the point is formed from it.
    pub(crate) fine: S::E2,
    pub(crate) point: Vec3<S>,
    pub(crate) front_face: bool,
    /// `O − C + tD`, the unnormalised outward normal.
    pub(crate) radial: Vec3<S::E3>,
}

impl<S: Scalar> Root<S> {
    /// The hit at this root.
    #[inline(always)]
    fn hit(self) -> Option<Hit<S>> {
        Some(Hit {
            t: self.t,
            point: self.point,
            // Normalised, not divided by r: unit length even where rounding moved the point.
            normal: S::unit3(self.radial)?,
            front_face: self.front_face,
            barycentric: None,
        })
    }
}

impl<S: Scalar> Sphere<S> {
    /// The sphere, checked: finite values within [`Scalar::DOMAIN`] and a positive radius.
    ///
    /// ```
    /// use isect::{InputError, Sphere, Vec3};
    ///
    /// assert!(Sphere::try_new(Vec3::new(0.0f32, 0.0, -5.0), 1.0).is_ok());
    /// assert_eq!(Sphere::try_new(Vec3::ZERO, 0.0f32), Err(InputError::NonPositiveRadius));
    /// assert_eq!(Sphere::try_new(Vec3::ZERO, f32::NAN), Err(InputError::NotFinite));
    /// ```
    pub fn try_new(center: Vec3<S>, radius: S) -> Result<Self, InputError> {
        let radius = in_domain(radius)?;
        if !(radius > S::ZERO) {
            return Err(InputError::NonPositiveRadius);
        }
        Ok(Self::new(vec_in_domain(center)?, radius))
    }

    /// The query's quadratic, after the exits that need neither a square root nor a
    /// division (steps 1 to 4), for the roots `allowed` (`[entry, exit]`: the exit alone is
    /// decided whatever the entry); one without a discriminant that lost digits to underflow
    /// is left to [`Sphere::rescaled`] if `rescue` (it is not, there).
    #[inline(always)]
    fn equation(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        allowed: [bool; 2],
        rescue: bool,
    ) -> Option<Equation<S>> {
        let r = self.radius;
        let admitted =
            (self.center.outside_domain() | r.outside_domain() | ray.outside(interval)) == 0;
        if !(r > S::ZERO && admitted) {
            return None;
        }
        let zero = S::E2::ZERO;
        let f = ray.origin.exact() - self.center.exact();
        let d = ray.direction.exact();
        let r = r.exact();
        let r2: S::E2 = r * r;
        let b: S::E2 = f.dot(d);
        let c: S::E2 = f.length_squared() - r2;
        if c > zero
            && b > zero
            && interval.min >= S::ZERO
            && S::roots_behind(d.length_squared(), b, c)
        {
            return None;
        }
        let a: S::E2 = d.length_squared();
        let Some(disc) = S::sphere_discriminant(f, d, r2, a, b, c) else {
            // Floats: a discriminant or `a·r²` lost to underflow is decided again at a safe
            // scale (step 5).
            return (rescue && S::discriminant_lost(a, r2)).then_some(Equation {
                resolved: false,
                f,
                d,
                a,
                b,
                c,
                disc: S::E4::ZERO,
                within: None,
            });
        };
        let within = S::roots_within(a, b, c, interval, allowed == [false, true]);
        let resolved = S::sphere_resolved(f, d, [r2, a, b, c]);
        Some(Equation {
            resolved,
            f,
            d,
            a,
            b,
            c,
            disc,
            within,
        })
    }

    /// The accepted root of a query's quadratic (step 5), of those `allowed` (`[entry, exit]`).
    #[inline(always)]
    fn solve(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        eq: &Equation<S>,
        allowed: [bool; 2],
    ) -> Option<Root<S>> {
        let Equation {
            f,
            d,
            a,
            b,
            c,
            disc,
            within,
            ..
        } = *eq;
        let [entry_within, exit_within] = within.unwrap_or([true, true]);
        let (entry_within, exit_within) = (entry_within & allowed[0], exit_within & allowed[1]);
        let within = within.map(|_| [entry_within, exit_within]);
        let root = S::sqrt4(disc);
        let q = if b >= S::E2::ZERO {
            -(b + root)
        } else {
            root - b
        };
        // The smaller root first; the larger is divided for only if the smaller is rejected
        // (fixed point divides only for the root `within` names).
        // Its `t` and point are kept finer than the reported `t` (a long direction magnifies
        // its rounding), its normal comes from the exact quotient.
        let [near, far] = S::order_roots(b, c, q, a, disc, within);
        let origin = ray.origin.exact().lift::<S::E2>().lift::<S::E3>();
        let accept = |root: (S::E2, S::E2, S::E2), front_face: bool| {
            let (num, den) = (root.1, root.2);
            let (t, t_fine) = S::settle_root(root, interval, [a, b, c], !front_face);
            let point = (origin + d.scale(t_fine)).map(S::round3);
            // Finite, since `c` is: |f| and so |tD| are bounded.
            let radial = S::along(f, d, t_fine, num, den);
            let ok = interval.contains(t)
                && t.is_finite()
                && point.is_finite()
                && S::quotient_resolved(t, num == S::E2::ZERO);
            // A zero radial vector needs a sphere below the rounding of its own distance.
            (ok && radial.is_finite() && radial != Vec3::ZERO).then_some(Root {
                t,
                fine: t_fine,
                point,
                front_face,
                radial,
            })
        };
        if S::EXACT_HITS {
            // One `accept` for both roots, a loop over references: two copies of it would be
            // a third of the kernel's flash in fixed point (floats keep the faster pair).
            for (within, root, front_face) in
                [(entry_within, &near, true), (exit_within, &far, false)]
            {
                if within {
                    if let Some(accepted) = accept(*root, front_face) {
                        return Some(accepted);
                    }
                }
            }
            return None;
        }
        let entry = if entry_within {
            accept(near, true)
        } else {
            None
        };
        entry.or_else(|| {
            if exit_within {
                accept(far, false)
            } else {
                None
            }
        })
    }
}

impl<S: Scalar> Sphere<S> {
    /// Floats, the common case (step 0). A miss by step 2 or by `Δ < 0` is final here unless
    /// `a·r²` may have lost digits to underflow ([`Scalar::discriminant_lost`]); a crossing
    /// with `a`, `r²` and `f·f + r²` [moderate](Exact::moderate) and its roots
    /// [apart](Scalar::roots_apart) is decided here too, where every check of the careful
    /// path passes by itself but the point's and the root's underflow, and the order of the
    /// roots is known from the sign of `b`: one square root, and one division per root tried.
    /// `None` sends the query on to the careful path (always, in fixed point).
    #[inline(always)]
    fn moderate(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        allowed: [bool; 2],
    ) -> Option<Option<Root<S>>> {
        if S::EXACT_HITS {
            return None;
        }
        let zero = S::E2::ZERO;
        let f = ray.origin.exact() - self.center.exact();
        let d = ray.direction.exact();
        let r = self.radius.exact();
        let (a, r2, ff): (S::E2, S::E2, S::E2) = (d.length_squared(), r * r, f.length_squared());
        let b: S::E2 = f.dot(d);
        let c = ff - r2;
        if b > zero && c > zero && interval.min >= S::ZERO {
            return Some(None);
        }
        let disc: S::E4 = a * r2 - f.cross(d).length_squared();
        if disc < S::E4::ZERO {
            return (!S::discriminant_lost(a, r2)).then_some(None);
        }
        let reach = ff + r2;
        let sure = r > S::E1::ZERO && Exact::moderate(a, r2, reach);
        if !(sure && S::roots_apart(disc, a * reach)) {
            return None;
        }
        let root = S::sqrt4(disc);
        let approaching = b < zero;
        let q = if approaching { root - b } else { -(b + root) };
        let origin = ray.origin.exact().lift::<S::E2>().lift::<S::E3>();
        let accept = |(num, den): (S::E2, S::E2), front_face: bool| {
            let t_fine = S::fine_ratio2(num, den);
            let t = S::round2(t_fine);
            let point = (origin + d.scale(t_fine)).map(S::round3);
            let ok = interval.contains(t)
                && point.is_finite()
                && S::quotient_resolved(t, num == S::E2::ZERO);
            ok.then(|| Root {
                t,
                fine: t_fine,
                point,
                front_face,
                radial: S::along(f, d, t_fine, num, den),
            })
        };
        let (near, far) = if approaching {
            ((c, q), (q, a))
        } else {
            ((q, a), (c, q))
        };
        let entry = if allowed[0] { accept(near, true) } else { None };
        Some(entry.or_else(|| if allowed[1] { accept(far, false) } else { None }))
    }
}

impl<S: Scalar> Shape<S> for Sphere<S> {
    /// `center ± radius`, rounded outward.
    #[inline]
    fn bounding_box(&self) -> Aabb<S> {
        let r = Vec3::new(self.radius, self.radius, self.radius);
        Aabb::new(self.center - r, self.center + r).rounded_outward()
    }

    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        // Each path builds its own hit: merged, the roots would meet in memory.
        match self.moderate(ray, interval, [true, true]) {
            Some(decided) => decided.and_then(Root::hit),
            None => self
                .careful_root(ray, interval, [true, true])
                .and_then(Root::hit),
        }
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.has_root(ray, interval, [true, true])
    }
}

impl<S: Scalar> Sphere<S> {
    /// The first root in the interval of those `allowed` (`[entry, exit]`): the sphere's
    /// answer with both, the [cylinder](crate::cylinder)'s side with the one its caps leave.
    #[inline(always)]
    pub(crate) fn root(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        allowed: [bool; 2],
    ) -> Option<Root<S>> {
        match self.moderate(ray, interval, allowed) {
            Some(decided) => decided,
            None => self.careful_root(ray, interval, allowed),
        }
    }

    /// Whether [`Sphere::root`] finds one, without dividing where the type decides exactly.
    #[inline(always)]
    pub(crate) fn has_root(&self, ray: &Ray<S>, interval: Interval<S>, allowed: [bool; 2]) -> bool {
        match self.moderate(ray, interval, allowed) {
            Some(decided) => decided.is_some(),
            None => self.careful_any_hit(ray, interval, allowed),
        }
    }

    /// Steps 1 to 6 for every query (fixed point's only path), or for a float query the
    /// moderate path left.
    #[inline(always)]
    fn careful_root(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        allowed: [bool; 2],
    ) -> Option<Root<S>> {
        let equation = self.equation(ray, interval, allowed, true)?;
        if !equation.resolved {
            return self.rescaled(ray, interval, allowed);
        }
        self.solve(ray, interval, &equation, allowed)
    }

    /// `any_hit` by steps 1 to 6.
    #[inline(always)]
    fn careful_any_hit(&self, ray: &Ray<S>, interval: Interval<S>, allowed: [bool; 2]) -> bool {
        let Some(equation) = self.equation(ray, interval, allowed, true) else {
            return false;
        };
        match equation.within {
            // Decided exactly: `solve` accepts the root it names.
            Some([entry, exit]) => (entry & allowed[0]) | (exit & allowed[1]),
            None if !equation.resolved => self.rescaled(ray, interval, allowed).is_some(),
            None => self.solve(ray, interval, &equation, allowed).is_some(),
        }
    }

    /// The query again, centred on the sphere and scaled by powers of two (exactly) so that
    /// the largest of `|O − C|`'s components and `r`, and of `D`'s, are about one, where no
    /// product of the quadratic underflows; `t` scaled back and checked against the interval.
    /// Floats only (fixed point's quadratic is exact); rare: a sphere or direction near the
    /// bottom of the exponent range.
    #[cold]
    #[inline(never)]
    fn rescaled(&self, ray: &Ray<S>, interval: Interval<S>, allowed: [bool; 2]) -> Option<Root<S>> {
        let f = ray.origin - self.center;
        let lengths = S::unit_exponent(&[f.x, f.y, f.z, self.radius]);
        let d = ray.direction;
        let speed = S::unit_exponent(&[d.x, d.y, d.z]);
        let scale = |v: Vec3<S>, k: i32| v.map(|x| x.scale_pow2(k));
        let near = Sphere::new(Vec3::ZERO, self.radius.scale_pow2(lengths));
        let scaled = Ray::new(scale(f, lengths), scale(d, speed));
        // t' = t·2^(lengths − speed).
        let k = lengths - speed;
        let wide = Interval::new(interval.min.scale_pow2(k), interval.max.scale_pow2(k));
        // Trusted there: what is still small at this scale is zero or within the band.
        let equation = near.equation(&scaled, wide, allowed, false)?;
        let root = near.solve(&scaled, wide, &equation, allowed)?;
        let t = root.t.scale_pow2(-k);
        let point = ray.at_exact(t);
        let sure = S::quotient_resolved(t, root.t == S::ZERO);
        (sure && interval.contains(t) && t.is_finite() && point.is_finite()).then_some(Root {
            t,
            fine: S::E2::from(t.exact()),
            point,
            // The normal's direction does not depend on the scale.
            ..root
        })
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::testing::{NON_FINITE, poisoned, query, ray};

    const UNIT: Sphere<f64> = Sphere::new(Vec3::new(0.0, 0.0, 0.0), 1.0);

    /// The box holds the exact sphere (`c ± r`, compared in `f64`, whose rounding is far
    /// below the box's outward rounding) from subnormal to huge scales, on every axis.
    #[test]
    fn bounding_box_holds_the_exact_sphere_at_every_scale() {
        let mut seed = 1u64;
        let mut unit = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for k in (-149..=120).step_by(7) {
            for _ in 0..50 {
                let scale = 2f64.powi(k);
                let c = [0; 3].map(|_| ((unit() - 0.5) * 8.0 * scale) as f32);
                let r = ((unit() + 1e-3) * scale) as f32;
                if !(r > 0.0) {
                    continue;
                }
                let b = Sphere::new(Vec3::from(c), r).bounding_box();
                for (i, c) in c.iter().enumerate() {
                    let (lo, hi) = (
                        [b.min.x, b.min.y, b.min.z][i],
                        [b.max.x, b.max.y, b.max.z][i],
                    );
                    let (c, r) = (f64::from(*c), f64::from(r));
                    assert!(
                        f64::from(lo) <= c - r && c + r <= f64::from(hi),
                        "{k}: {b:?}"
                    );
                }
            }
        }
        // Near the top of the range the corners round out to infinity, never inward.
        let big = Sphere::new(Vec3::new(f32::MAX, 0.0, 0.0), f32::MAX).bounding_box();
        assert_eq!(big.max.x, f32::INFINITY);
    }

    /// The moderate path and the careful one give the same bits where both apply: a query
    /// scaled by 2^k (exactly) out of the moderate range and back reports `t·2^k`, its
    /// point scaled and the same normal, entering and from inside.
    #[test]
    fn moderate_and_careful_paths_agree_across_the_boundary() {
        let pow2 = |k: i32| 2f32.powi(k);
        for (origin, direction) in [
            ([0.0, 0.0, 0.0], [0.1, 0.05, -1.0]),
            ([0.2, -0.1, -5.3], [0.3, 0.7, -0.2]),
        ] {
            let at = |k: i32| {
                let sphere = Sphere::new(Vec3::new(0.0f32, 0.0, -5.0) * pow2(k), pow2(k));
                let ray = Ray::new(Vec3::from(origin) * pow2(k), Vec3::from(direction));
                sphere.closest_hit(&ray, Interval::FORWARD).unwrap()
            };
            let unscaled = at(0);
            // |f| and r at 2^±40 leave the moderate range (`r²` beyond 2^±60).
            for k in [-40, -31, -29, 29, 31, 40] {
                let hit = at(k);
                assert_eq!(hit.t, unscaled.t * pow2(k), "k = {k}");
                assert_eq!(hit.point, unscaled.point * pow2(k), "k = {k}");
                assert_eq!(
                    (hit.normal, hit.front_face),
                    (unscaled.normal, unscaled.front_face)
                );
            }
        }
    }

    fn t_and_face(s: &Sphere<f64>, r: &Ray<f64>, i: Interval<f64>) -> Option<(f64, bool)> {
        query(s, r, i).map(|h| (h.t, h.front_face))
    }

    #[test]
    fn head_on_hit_for_any_direction_length() {
        for len in [1e-100, 1e-3, 0.5, 1.0, 7.0, 1e100] {
            let r = ray([0.0, 0.0, -5.0], [0.0, 0.0, len]);
            let hit = query(&UNIT, &r, Interval::FORWARD).unwrap();
            assert!((hit.t * len - 4.0).abs() < 1e-14, "{len}: {}", hit.t);
            assert_eq!(hit.normal, Vec3::new(0.0, 0.0, -1.0));
            assert!(hit.front_face && hit.barycentric.is_none());
        }
    }

    #[test]
    fn tangent_rays_touch_and_near_misses_do_not() {
        let tangent = ray([1.0, 0.0, -5.0], [0.0, 0.0, 1.0]);
        assert_eq!(
            t_and_face(&UNIT, &tangent, Interval::FORWARD),
            Some((5.0, true))
        );
        let hit = query(&UNIT, &tangent, Interval::FORWARD).unwrap();
        assert_eq!(hit.normal, Vec3::new(1.0, 0.0, 0.0));
        let past = ray([1.0 + 1e-15, 0.0, -5.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&UNIT, &past, Interval::FORWARD), None);
        // Tangent at its own origin: b = 0 and Δ = 0, the q = 0 case.
        let grazing = ray([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        assert_eq!(
            t_and_face(&UNIT, &grazing, Interval::FORWARD),
            Some((0.0, true))
        );
    }

    #[test]
    fn origin_on_the_surface() {
        let inward = ray([0.0, 0.0, -1.0], [0.0, 0.0, 1.0]);
        assert_eq!(
            t_and_face(&UNIT, &inward, Interval::FORWARD),
            Some((0.0, true))
        );
        let beyond = Interval::new(1e-9, f64::INFINITY);
        assert_eq!(t_and_face(&UNIT, &inward, beyond), Some((2.0, false)));
        let outward = ray([0.0, 0.0, -1.0], [0.0, 0.0, -1.0]);
        assert_eq!(
            t_and_face(&UNIT, &outward, Interval::FORWARD),
            Some((0.0, false))
        );
        assert_eq!(query(&UNIT, &outward, beyond), None);
    }

    #[test]
    fn origin_inside_hits_the_far_side_from_behind() {
        let r = ray([0.0, 0.5, 0.0], [0.0, 2.0, 0.0]);
        let hit = query(&UNIT, &r, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, hit.front_face), (0.25, false));
        assert_eq!(hit.normal, Vec3::new(0.0, 1.0, 0.0));
    }

    #[test]
    fn roots_behind_the_origin_only_with_negative_t_min() {
        let away = ray([0.0, 0.0, 5.0], [0.0, 0.0, 1.0]);
        assert_eq!(query(&UNIT, &away, Interval::FORWARD), None);
        let back = Interval::new(-10.0, 0.0);
        assert_eq!(t_and_face(&UNIT, &away, back), Some((-6.0, true)));
        assert_eq!(
            t_and_face(&UNIT, &away, Interval::new(-5.0, 0.0)),
            Some((-4.0, false))
        );
    }

    #[test]
    fn interval_ends_are_inclusive() {
        let r = ray([0.0, 0.0, -5.0], [0.0, 0.0, 1.0]);
        assert_eq!(
            t_and_face(&UNIT, &r, Interval::new(4.0, 4.0)),
            Some((4.0, true))
        );
        assert_eq!(
            t_and_face(&UNIT, &r, Interval::new(6.0, 9.0)),
            Some((6.0, false))
        );
        assert_eq!(query(&UNIT, &r, Interval::new(0.0, 3.999)), None);
        assert_eq!(query(&UNIT, &r, Interval::new(4.001, 5.999)), None);
        assert_eq!(query(&UNIT, &r, Interval::new(6.001, 100.0)), None);
        assert_eq!(query(&UNIT, &r, Interval::new(9.0, 0.0)), None);
    }

    #[test]
    fn far_small_spheres_keep_their_precision() {
        // 1e4 radii away: the naive discriminant b² − ac loses every digit of r² in f32.
        let s = Sphere::new(Vec3::new(0.0f32, 0.0, 1e4), 1.0);
        for x in [0.0f32, 0.5, 0.9, 0.99] {
            let r = Ray::new(Vec3::new(x, 0.0, 0.0), Vec3::new(0.0, 0.0, 1.0));
            let hit = query(&s, &r, Interval::FORWARD).unwrap();
            let exact = 1e4 - (1.0 - f64::from(x) * f64::from(x)).sqrt();
            assert!((f64::from(hit.t) - exact).abs() < 2e-3, "{x}: {}", hit.t);
        }
        let r = Ray::new(Vec3::new(1.01f32, 0.0, 0.0), Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(query(&s, &r, Interval::FORWARD), None);
    }

    #[test]
    fn invalid_radius_or_direction_misses_and_a_short_one_hits() {
        let r = ray([0.0, 0.0, -5.0], [0.0, 0.0, 1.0]);
        for radius in [0.0, -1.0, -0.0] {
            assert_eq!(
                query(&Sphere::new(Vec3::ZERO, radius), &r, Interval::FORWARD),
                None
            );
        }
        let zero = ray([0.0, 0.0, -5.0], [0.0; 3]);
        assert_eq!(query(&UNIT, &zero, Interval::FORWARD), None);
        let inside_zero = ray([0.0; 3], [0.0; 3]);
        assert_eq!(query(&UNIT, &inside_zero, Interval::new(-1.0, 1.0)), None);
        // |D|²·r² below the smallest normal: solved again at a safe scale.
        let short = ray([0.0, 0.0, -5.0], [0.0, 0.0, 1e-160]);
        let hit = query(&UNIT, &short, Interval::FORWARD).unwrap();
        assert!((hit.t / 4e160 - 1.0).abs() < 1e-15, "{}", hit.t);
    }

    #[test]
    fn non_finite_fields_miss() {
        let good = ray([0.0, 0.0, -5.0], [0.0, 0.0, 1.0]);
        let all = Interval::FORWARD;
        for o in poisoned(good.origin) {
            assert_eq!(query(&UNIT, &Ray::new(o, good.direction), all), None);
        }
        for d in poisoned(good.direction) {
            assert_eq!(query(&UNIT, &Ray::new(good.origin, d), all), None);
        }
        for c in poisoned(Vec3::ZERO) {
            assert_eq!(query(&Sphere::new(c, 1.0), &good, all), None);
        }
        for b in NON_FINITE {
            assert_eq!(query(&Sphere::new(Vec3::ZERO, b), &good, all), None);
            let from_b = query(&UNIT, &good, Interval::new(b, 10.0));
            assert_eq!(from_b.is_some(), b == f64::NEG_INFINITY);
            let to_b = query(&UNIT, &good, Interval::new(0.0, b));
            assert_eq!(to_b.is_some(), b == f64::INFINITY);
        }
    }

    #[test]
    fn huge_coordinates_miss_rather_than_overflow() {
        let s = Sphere::new(Vec3::new(0.0f32, 0.0, 3e38), 1e38);
        let r = Ray::new(Vec3::new(0.0, 0.0, -3e38), Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(query(&s, &r, Interval::FORWARD), None);
        let big = Sphere::new(Vec3::ZERO, 1e20f32);
        let r = Ray::new(Vec3::new(0.0, 0.0, -2e20), Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(query(&big, &r, Interval::FORWARD), None);
    }

    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_misses_on_an_empty_interval() {
        use crate::fixed_point::Q16;
        let q = Q16::from_int;
        let ball = Sphere::new(Vec3::new(q(0), q(0), q(0)), q(2));
        let ray = Ray::new(Vec3::new(q(0), q(0), q(-5)), Vec3::new(q(0), q(0), q(1)));
        assert_eq!(
            ball.closest_hit(&ray, Interval::FORWARD).map(|h| h.t),
            Some(q(3))
        );
        for (min, max) in [(4, 2), (7, 3), (3, 2), (8, 6)] {
            let empty = Interval::new(q(min), q(max));
            assert_eq!(ball.closest_hit(&ray, empty), None);
            assert!(!ball.any_hit(&ray, empty));
        }
    }

    /// Q16 cases whose interval ends sit on, or a step beside, the rounded roots, against an
    /// exact integer oracle written the direct way (`t₁ ≥ p ⟺ −b − a·p ≥ √Δ`, squared, at the
    /// half steps `p` where the rounding of `t` changes); the reported `t` must be the root
    /// rounded to the nearest step.
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_decides_at_the_roots_exactly() {
        use crate::fixed_point::Q16;
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move |range: i32| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed % (2 * range as u64 + 1)) as i32 - range
        };
        let (mut checked, mut entries, mut exits, mut misses) = (0, 0, 0, 0);
        for _ in 0..20_000 {
            // Coordinates within ±64 units, directions within ±2: the oracle's squares fit.
            let v = |next: &mut dyn FnMut(i32) -> i32, range| {
                Vec3::new(next(range), next(range), next(range)).map(Q16::from_bits)
            };
            let centre = v(&mut next, 64 << 16);
            let radius = Q16::from_bits(next(16 << 16).abs().max(1));
            let mut origin = v(&mut next, 64 << 16);
            if next(1) == 0 {
                // On the surface: a root at exactly t = 0.
                origin = centre + Vec3::new(radius, Q16::ZERO, Q16::ZERO);
            }
            // Aimed within the radius of the centre, shortened to components within ±2.
            let aim = centre - origin + v(&mut next, radius.to_bits());
            let mut direction = aim;
            while [direction.x, direction.y, direction.z]
                .iter()
                .any(|x| x.to_bits().abs() > 2 << 16)
            {
                direction = direction.map(|x| Q16::from_bits(x.to_bits() >> 1));
            }
            if next(1) == 0 {
                // A short direction: roots up to about 2¹³ steps·2¹⁴, where the estimate of
                // the root errs most.
                let shift = next(7) + 7;
                direction = direction.map(|x| Q16::from_bits(x.to_bits() >> shift));
                if direction == Vec3::ZERO {
                    continue;
                }
            }
            let sphere = Sphere::new(centre, radius);
            let ray = Ray::new(origin, direction);
            let raw = |w: Vec3<Q16>| [w.x, w.y, w.z].map(|x| i128::from(x.to_bits()));
            let (f, d) = (raw(origin - centre), raw(direction));
            let dot = |p: [i128; 3], q: [i128; 3]| p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
            let r = i128::from(radius.to_bits());
            let (a, b, c) = (dot(d, d), dot(f, d), dot(f, f) - r * r);
            let disc = b * b - a * c;
            if a == 0 || disc < 0 {
                continue;
            }
            // A root against the half step p = h/2 (h an integer, in steps): t₁ ≥ p ⟺
            // X ≥ √Δ·2^(F+1) and t₂ ≥ p ⟺ X ≥ −√Δ·2^(F+1), X = −b·2^(F+1) − a·h.
            let square = disc << 34;
            let side = |h: i128| -(b << 17) - a * h;
            // x² against the square, without overflow (|x| ≥ 2⁶³ is far above it).
            let above = |x: i128| x.unsigned_abs() >= 1 << 63 || x * x >= square;
            let below = |x: i128| x.unsigned_abs() < 1 << 63 && x * x <= square;
            let entry_from = |h| side(h) >= 0 && above(side(h));
            let exit_from = |h| side(h) >= 0 || below(side(h));
            // The reported t is the root rounded to the nearest step, ties up: T ∈ [m, n] ⟺
            // m − ½ ≤ t < n + ½.
            let rounds_into =
                |from: &dyn Fn(i128) -> bool, m: i128, n: i128| from(2 * m - 1) && !from(2 * n + 1);
            let mut ends = [0i32; 4];
            for (k, interval) in [
                Interval::FORWARD,
                Interval::new(Q16::from_bits(-i32::MAX), Q16::from_bits(i32::MAX)),
            ]
            .iter()
            .enumerate()
            {
                ends[2 * k] = sphere
                    .closest_hit(&ray, *interval)
                    .map_or(0, |h| h.t.to_bits());
                let past = Interval::new(
                    Q16::from_bits(ends[2 * k].saturating_add(1)),
                    Q16::from_bits(i32::MAX),
                );
                ends[2 * k + 1] = sphere.closest_hit(&ray, past).map_or(0, |h| h.t.to_bits());
            }
            for t in ends {
                for (lo, hi) in [
                    (0, 0),
                    (-1, 1),
                    (1, 1),
                    (-1, -1),
                    (1, i32::MAX),
                    (i32::MIN, -1),
                ] {
                    let m = t.saturating_add(lo).max(-i32::MAX);
                    let n = if hi == i32::MAX {
                        i32::MAX
                    } else {
                        t.saturating_add(hi)
                    };
                    if m > n {
                        continue;
                    }
                    let interval = Interval::new(Q16::from_bits(m), Q16::from_bits(n));
                    let (m, n) = (i128::from(m), i128::from(n));
                    let entry = rounds_into(&entry_from, m, n);
                    let exit = rounds_into(&exit_from, m, n);
                    let hit = sphere.closest_hit(&ray, interval);
                    let face = hit.map(|h| h.front_face);
                    let want = if entry {
                        Some(true)
                    } else if exit {
                        Some(false)
                    } else {
                        None
                    };
                    assert_eq!(
                        face,
                        want,
                        "{:?} {} {:?} {:?} {:?} {}",
                        raw(centre),
                        radius.to_bits(),
                        raw(origin),
                        d,
                        interval.min.to_bits(),
                        interval.max.to_bits()
                    );
                    assert_eq!(sphere.any_hit(&ray, interval), want.is_some());
                    if let Some(h) = hit {
                        assert!(interval.contains(h.t));
                        let t = i128::from(h.t.to_bits());
                        let from: &dyn Fn(i128) -> bool = if h.front_face {
                            &entry_from
                        } else {
                            &exit_from
                        };
                        assert!(rounds_into(from, t, t), "t = {t} is not the root rounded");
                    }
                    checked += 1;
                    match want {
                        Some(true) => entries += 1,
                        Some(false) => exits += 1,
                        None => misses += 1,
                    }
                }
            }
        }
        // The test reaches all three outcomes, many times each.
        assert!(checked > 100_000 && entries > 10_000 && exits > 10_000 && misses > 10_000);
    }
}
