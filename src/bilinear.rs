//! Ray–bilinear patch intersection: four corners, not necessarily coplanar.
//!
//! # Method
//!
//! A. Reshetov, "Cool Patches: A Geometric Approach to Ray/Bilinear Patch Intersections", in
//! E. Haines and T. Akenine-Möller (eds.), *Ray Tracing Gems* (2019), ch. 8. The patch
//! `P(u, v) = lerp(lerp(p00, p10, u), lerp(p01, p11, u), v)` over `[0, 1]²` is, for each `u`,
//! the segment from `pa(u) = lerp(p00, p10, u)` along `pb(u) = lerp(p01 − p00, p11 − p10, u)`.
//! The ray meets that segment's line where the two are coplanar, `f(u) = c u² + b u + a = 0`,
//! whose coefficients are triple products of the corners relative to the origin. For a root
//! `u` in `[0, 1]`, `n = D × pb` gives `t = (n × pa)·pb / |n|²` and `v = (n × pa)·D / |n|²`.
//! The roots are formed as `q/c` and `a/q`, `q = −(b + sign(b)·√disc)/2`, whichever does not
//! cancel (*Numerical Recipes* §5.6); a parallelogram (`c = 0`) has the one root `−a/b`.
//!
//! Of the patch's two families of rulings (segments of constant `u`, or of constant `v`), the
//! ray is intersected with the one less parallel to it, judged by the sums of each family's
//! two sides: along a ruling, the ray meets the ruling's line nowhere definite (this took the
//! worst f64 `t` error from 57ε to 8ε), and a sliver's short rulings would cost its aspect
//! ratio. A root is then confirmed on the differences themselves: the ray's distance from the
//! ruling at `u`, `|pa·n|/|n|`, within 64ε of `|pa| + |pb|`. The coefficients are triple
//! products whose terms may cancel to nothing (corners of exponents far apart), and a root
//! of what is left does not lie on the patch. A root that fails by no more than its own
//! uncertainty, `δu = ε·T/|f'(u)|` (`T` the terms' size) up to `1/64` (a near-double root,
//! or a ray at a small angle to the rulings), is refined by two Newton steps on `f` formed
//! from the differences and confirmed again, if they moved it by at most `4δu`; the fuzz
//! target found the case (a wrong miss at a margin of `2·10⁻³`).
//!
//! Reshetov's steps assume moderate inputs: the coefficients are of degree three and the
//! discriminant of degree six in lengths, so that in `f32` they overflow from lengths of about
//! `10⁶` and underflow below `10⁻⁶`. Out of that range the kernel first rescales by powers of
//! two, which is exact: the corners and origin where a difference of them overflows, then the
//! differences (the corners relative to the origin and the sides) to about one, and the
//! direction to about one; `t` is scaled back once.
//!
//! Fixed point forms the coefficients exactly (values of degree three, below 2⁹⁴ in units of
//! their last place) and decides on them exactly: the discriminant's sign as the
//! [cone](crate::cone)'s, `b² − 4ac = b² + (a − c)² − (a + c)²` a difference of squares of
//! degree three ([`Scalar::cone_covers`]), and which root lies in `[0, 1]` from the signs of
//! `g = sign(c)·f` and `g'` at both ends (the smaller root is at or after `0` where
//! `g(0) ≥ 0` and `g'(0) ≤ 0`, the larger where `g(0) ≤ 0` or `g'(0) ≤ 0`, and likewise
//! before `1`), so that no root is formed to be rejected. A root is the cone's quotient (as
//! [`Scalar::cone_root`] forms it, on `[2c, b, 2a]`: a square root of the exact discriminant
//! to 61 bits) carried to 60 fractional bits by a division on 58-bit cuts, not rounded to the
//! step: a step in `u` is 2⁻¹⁶ (Q16) or 2⁻⁸ (Q24) of the patch, which would put a hit on a
//! patch of a few units many steps off it. `pa` and `pb` are formed exactly at that `u` and cut to 61 bits (a move of at most
//! 2⁻³⁰ steps), their cross products to 62; `v` is decided on those before dividing, and `t`,
//! rounded to the nearest step, on the interval, as the cone's. Two roots whose `t` round to
//! the same step are ordered on the quotients they were rounded from.
//!
//! The normal is `∂P/∂u × ∂P/∂v` normalised: a patch whose corners `p00, p10, p11, p01` run
//! counter-clockwise seen from above faces up; `front_face` is `normal · D < 0`. A root where
//! that cross product vanishes (a degenerate patch's collapsed edge) is not a hit. `(u, v)`
//! is reported by [`BilinearPatch::closest_hit_uv`], as a triangle reports its weights.
//!
//! # Exit order
//!
//! 1. A corner, the origin or the direction not finite, or a zero direction: miss.
//! 2. The rescaling, only where a value leaves the moderate range (`2^±16` for the
//!    differences and the direction), and the choice of rulings (two cross products).
//! 3. No root of `f` in `[0, 1]`, decided from the signs of `f(0) = a`, `f(1) = a + b + c`,
//!    the vertex's position and the discriminant: miss, before any square root or division.
//! 4. Each root (one square root, then a division per root) outside `[0, 1]`: skipped.
//! 5. `v` outside `[0, 1]` (compared before dividing), `|n|²` or `t`'s numerator not normal,
//!    the ray's distance from the ruling beyond its rounding (then, within the root's
//!    uncertainty, the Newton refinement: a division for `δu`, two more per step), `t`
//!    outside the interval or not representable, its point not finite, a zero normal:
//!    skipped. `any_hit` stops at the first root that passes, `closest_hit` keeps the nearer
//!    and normalises its normal.
//!
//! Fixed point:
//!
//! 1. A corner, the origin or the direction outside [`Scalar::DOMAIN`], a zero direction or
//!    an `INVALID` interval end: miss (one OR of per-value masks).
//! 2. The choice of rulings, on the two cross products cut to 30 bits.
//! 3. Step 3 on the exact coefficients, the discriminant's sign in 64-bit words unless their
//!    62-bit cuts leave it open (then 256 bits): miss, with no square root and no division.
//! 4. Each root outside `[0, 1]`, decided exactly on the signs at the ends: skipped, before
//!    it is formed.
//! 5. The root (a 256-bit discriminant, its square root, a division), then the floats'
//!    step 5 without their rounding checks: `v` outside `[0, 1]` (before dividing), `t`
//!    outside the interval (rounded, after the third division), a zero normal: skipped.
//!
//! # Error bound
//!
//! Measured by `tests/bilinear.rs` against
//! [`reference::ray_bilinear`](crate::reference::ray_bilinear) (Ramsey, Potter and Hansen's
//! algebraic elimination in double-double, a different method) on 700,000 cases per type:
//! uniform, planar (parallelograms, planar quads, twists down to the type's precision),
//! strongly twisted patches with rays near their silhouette or from the surface, slivers and
//! collapsed edges, rays aimed at the edges and corners and moved off them down to the type's
//! precision, rays along the rulings, and uniform cases scaled by `10^±6` (f32) or `10^±60`
//! (f64); the fixed-point types on the unscaled 600,000 and on 100,000 at the corners of their
//! domains (`tests/domain.rs`). In the units of [`ErrorBound`](crate::ErrorBound) (`ε` the
//! type's machine epsilon, a step the fixed-point type's):
//!
//! | type | band | t | normal |
//! |------|------|---|--------|
//! | f32 | 16ε | 4ε | 6ε |
//! | f64 | 16ε | 16ε | 16ε |
//! | Q16, Q24 | 10⁻⁶ steps | 1 step | 2 steps |
//!
//! Fixed point decides exactly whether a root exists and whether it lies in `[0, 1]`; `v` is
//! decided on the root to 60 bits, which moves its ruling by no more than 2⁻²⁷ steps (the
//! band of 10⁻⁶ steps holds that a hundredfold; the tests found no disagreement in it), and
//! the interval on `t` rounded to the nearest step, as it is reported.
//!
//! The measured figures are in the README's accuracy table. The band holds the cases the
//! oracle finds near a boundary: a root near an edge of the patch (its distance along the
//! surface times the cosine of incidence and the sine of the patch's angle there), the ray
//! near tangency (grazing a silhouette, or along a ruling in the surface), two roots near each
//! other and a root near an end of the interval.
//!
//! # Domain
//!
//! Any finite input, at any scale: a root is found where its `t` is normal (or zero) and its
//! point finite (a `t` that would underflow or overflow, or a point beyond the type's range, is
//! a miss). `tests/bilinear.rs` checks it on cases whose lengths and direction take any
//! exponent of the type, subnormals included (no wrong hit, no wrong miss in the domain), and
//! with components of any exponent mixed in, where the oracle's 106 bits no longer resolve
//! every case: there no hit lies off the patch, and the wrong misses are counted.
//!
//! Fixed point: corners, origin and direction within [`Scalar::DOMAIN`], the interval's ends
//! valid. There nothing overflows (differences below 2³⁰ in units of the last place, the
//! twist below 2³¹, the coefficients below 2⁹⁴, `pa` and `pb` at the root below 2⁹¹, their
//! products cut before they are multiplied), which `tests/domain.rs` checks at the corners of
//! both domains in debug and release builds.

use crate::aabb::Aabb;
use crate::scalar::Scalar;
use crate::vec3::Vec3;

/// [`Shape`](crate::Shape) for the patch in type `$t`: `closest_hit` from `closest_hit_uv`,
/// `any_hit` the kernel's `$any` (`self`, ray and interval), the box its corners'.
macro_rules! patch_shape {
    ($t:ty, |$patch:ident, $ray:ident, $interval:ident| $any:expr) => {
        impl Shape<$t> for BilinearPatch<$t> {
            #[inline]
            fn closest_hit(&self, ray: &Ray<$t>, interval: Interval<$t>) -> Option<Hit<$t>> {
                self.closest_hit_uv(ray, interval).map(|(hit, _)| hit)
            }

            #[inline]
            fn any_hit(&self, $ray: &Ray<$t>, $interval: Interval<$t>) -> bool {
                let $patch = self;
                $any
            }

            /// The corners' box, rounded outward: the patch lies in their convex hull.
            #[inline]
            fn bounding_box(&self) -> Aabb<$t> {
                self.corner_box()
            }
        }
    };
}

#[cfg(feature = "fixed")]
mod fixed;
#[cfg(feature = "libm")]
mod float;

/// A bilinear patch: four corners, not necessarily coplanar.
///
/// ```
/// use isect::bilinear::BilinearPatch;
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// // The unit square in z = 0, facing +z.
/// let square = BilinearPatch::new(
///     Vec3::new(0.0f64, 0.0, 0.0),
///     Vec3::new(1.0, 0.0, 0.0),
///     Vec3::new(0.0, 1.0, 0.0),
///     Vec3::new(1.0, 1.0, 0.0),
/// );
/// let ray = Ray::new(Vec3::new(0.25, 0.5, 2.0), Vec3::new(0.0, 0.0, -1.0));
/// let (hit, [u, v]) = square.closest_hit_uv(&ray, Interval::FORWARD).unwrap();
/// assert_eq!((hit.t, u, v, hit.normal.z), (2.0, 0.25, 0.5, 1.0));
/// assert!(square.any_hit(&ray, Interval::FORWARD));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct BilinearPatch<S> {
    /// The corner at `(u, v) = (0, 0)`.
    pub p00: Vec3<S>,
    /// The corner at `(1, 0)`.
    pub p10: Vec3<S>,
    /// The corner at `(0, 1)`.
    pub p01: Vec3<S>,
    /// The corner at `(1, 1)`.
    pub p11: Vec3<S>,
}

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(shape BilinearPatch, "bilinear",
    f32: [16.0, 4.0, 6.0, 0.0], f64: [16.0, 16.0, 16.0, 0.0], Q16: [1e-6, 1.0, 2.0, 0.0], Q24: [1e-6, 1.0, 2.0, 0.0]);

impl<S> BilinearPatch<S> {
    /// The patch of the corners at `(u, v) = (0, 0)`, `(1, 0)`, `(0, 1)` and `(1, 1)`.
    ///
    /// ```
    /// use isect::bilinear::BilinearPatch;
    /// use isect::Vec3;
    ///
    /// const SADDLE: BilinearPatch<f32> = BilinearPatch::new(
    ///     Vec3::new(0.0, 0.0, 0.0),
    ///     Vec3::new(1.0, 0.0, 1.0),
    ///     Vec3::new(0.0, 1.0, 1.0),
    ///     Vec3::new(1.0, 1.0, 0.0),
    /// );
    /// assert_eq!(SADDLE.p11.z, 0.0);
    /// ```
    #[inline]
    pub const fn new(p00: Vec3<S>, p10: Vec3<S>, p01: Vec3<S>, p11: Vec3<S>) -> Self {
        Self { p00, p10, p01, p11 }
    }
}

/// The differences Reshetov's steps work on: the corners `p00`, `p10` relative to the origin,
/// the sides `p10 − p00`, `p11 − p10`, `p01 − p00` and `p01 − p11`.
#[derive(Clone, Copy)]
struct Differences<S> {
    q00: Vec3<S>,
    q10: Vec3<S>,
    e10: Vec3<S>,
    e11: Vec3<S>,
    e00: Vec3<S>,
    w: Vec3<S>,
}

impl<S: Scalar> Differences<S> {
    fn of(corners: [Vec3<S>; 4], origin: Vec3<S>) -> Self {
        let [p00, p10, p01, p11] = corners;
        Self {
            q00: p00 - origin,
            q10: p10 - origin,
            e10: p10 - p00,
            e11: p11 - p10,
            e00: p01 - p00,
            w: p01 - p11,
        }
    }

    /// The differences of the patch with `u` and `v` swapped (`p10` and `p01` exchanged).
    fn transposed(self) -> Self {
        Self {
            q00: self.q00,
            q10: self.q00 + self.e00,
            e10: self.e00,
            e11: -self.w,
            e00: self.e10,
            w: -self.e11,
        }
    }
}

impl<S: Scalar> BilinearPatch<S> {
    /// The corners' box, rounded outward: the patch lies in their convex hull.
    fn corner_box(&self) -> Aabb<S> {
        let corners = [self.p10, self.p01, self.p11];
        let (mut lo, mut hi) = (self.p00, self.p00);
        for c in corners {
            lo = Vec3::new(lo.x.min(c.x), lo.y.min(c.y), lo.z.min(c.z));
            hi = Vec3::new(hi.x.max(c.x), hi.y.max(c.y), hi.z.max(c.z));
        }
        Aabb::new(lo, hi).rounded_outward()
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::interval::Interval;
    use crate::ray::Ray;
    use crate::shape::Shape;
    use crate::testing::{query, ray};

    fn ray_in<S: Scalar>(o: [f64; 3], d: [f64; 3]) -> Ray<S> {
        let v = |a: [f64; 3]| Vec3::new(a[0], a[1], a[2]).map(S::from_f64);
        Ray::new(v(o), v(d))
    }

    /// The saddle `z = x + y − 2xy` over the unit square.
    const SADDLE: BilinearPatch<f64> = BilinearPatch::new(
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(1.0, 0.0, 1.0),
        Vec3::new(0.0, 1.0, 1.0),
        Vec3::new(1.0, 1.0, 0.0),
    );

    fn square<S: Scalar>(z: S) -> BilinearPatch<S> {
        let (o, l) = (S::ZERO, S::ONE);
        BilinearPatch::new(
            Vec3::new(o, o, z),
            Vec3::new(l, o, z),
            Vec3::new(o, l, z),
            Vec3::new(l, l, z),
        )
    }

    #[test]
    fn saddle_from_above_and_below() {
        let down = ray([0.25, 0.75, 4.0], [0.0, 0.0, -2.0]);
        let (hit, [u, v]) = SADDLE.closest_hit_uv(&down, Interval::FORWARD).unwrap();
        let z = 0.25 + 0.75 - 2.0 * 0.25 * 0.75;
        assert_eq!((u, v), (0.25, 0.75));
        assert!((hit.t - (4.0 - z) / 2.0).abs() < 1e-15);
        assert!(query(&SADDLE, &down, Interval::FORWARD).is_some());
        // The normal (∂P/∂u × ∂P/∂v) is (−∂z/∂x, −∂z/∂y, 1) normalised: it faces up.
        let n = Vec3::new(-(1.0 - 2.0 * 0.75), -(1.0 - 2.0 * 0.25), 1.0);
        assert!((hit.normal - n * (1.0 / n.length())).max_abs() < 1e-15);
        assert!(hit.front_face);
        let up = ray([0.25, 0.75, -4.0], [0.0, 0.0, 1.0]);
        let hit = query(&SADDLE, &up, Interval::FORWARD).unwrap();
        assert!(!hit.front_face);
    }

    #[test]
    fn two_roots_the_nearer_first_and_the_farther_in_a_later_interval() {
        // Along the diagonal v = u at height 1/2: z = 2u − 2u² = 1/2 at u = 1/2 only (a
        // tangent); at height 0.32 twice, u = 0.2 and 0.8.
        let along = ray([-1.0, -1.0, 0.32], [1.0, 1.0, 0.0]);
        let first = query(&SADDLE, &along, Interval::FORWARD).unwrap();
        assert!((first.t - 1.2).abs() < 1e-12, "{first:?}");
        let later = query(&SADDLE, &along, Interval::new(1.5, 10.0)).unwrap();
        assert!((later.t - 1.8).abs() < 1e-12, "{later:?}");
        assert_eq!(query(&SADDLE, &along, Interval::new(1.9, 10.0)), None);
    }

    #[test]
    fn planar_squares_edges_and_parallel_rays() {
        for z in [0.0f32, 3.0, -1e-3] {
            let s = square(z);
            let zf = f64::from(z);
            let inside = ray_in([0.5, 0.5, zf + 1.0], [0.0, 0.0, -1.0]);
            let hit = query(&s, &inside, Interval::FORWARD).unwrap();
            assert_eq!((hit.t, hit.normal), (1.0, Vec3::new(0.0, 0.0, 1.0)));
            // On an edge and a corner (closed), beyond them (miss).
            for (x, y, hits) in [(1.0, 0.5, true), (0.0, 0.0, true), (1.0001, 0.5, false)] {
                let r = ray_in([x, y, zf + 1.0], [0.0, 0.0, -1.0]);
                assert_eq!(query(&s, &r, Interval::FORWARD).is_some(), hits, "{x} {y}");
            }
            // In the patch's plane: no root is a hit.
            let level = ray_in([-1.0, 0.5, zf], [1.0, 0.0, 0.0]);
            assert_eq!(query(&s, &level, Interval::FORWARD), None);
        }
    }

    #[test]
    fn degenerate_patches_and_bad_input_miss() {
        let p = Vec3::new(0.0, 0.0, 0.0);
        let point = BilinearPatch::new(p, p, p, p);
        let down = ray([0.0, 0.0, 1.0], [0.0, 0.0, -1.0]);
        assert_eq!(query(&point, &down, Interval::FORWARD), None);
        // A triangle (p11 = p10): its collapsed edge has no normal, its inside does.
        let tri = BilinearPatch::new(
            p,
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
        );
        let r = ray([0.25, 0.25, 1.0], [0.0, 0.0, -1.0]);
        assert!(query(&tri, &r, Interval::FORWARD).is_some());
        let s = square(0.0f64);
        for (o, d) in [
            ([f64::NAN, 0.5, 1.0], [0.0, 0.0, -1.0]),
            ([0.5, 0.5, 1.0], [0.0, 0.0, 0.0]),
            ([0.5, 0.5, 1.0], [0.0, f64::INFINITY, -1.0]),
        ] {
            assert_eq!(query(&s, &ray(o, d), Interval::FORWARD), None);
        }
        let nan = Interval::new(f64::NAN, 1.0);
        assert_eq!(
            query(&s, &ray([0.5, 0.5, 1.0], [0.0, 0.0, -1.0]), nan),
            None
        );
        let bad = BilinearPatch {
            p11: Vec3::new(1.0, f64::NAN, 0.0),
            ..s
        };
        assert_eq!(query(&bad, &down, Interval::FORWARD), None);
    }

    #[test]
    fn extreme_scales_are_rescaled() {
        for scale in [1e-37f32, 1e-30, 1e-12, 1e12, 1e30, 3e37] {
            let s = BilinearPatch::new(
                SADDLE.p00.map(|x| x as f32 * scale),
                SADDLE.p10.map(|x| x as f32 * scale),
                SADDLE.p01.map(|x| x as f32 * scale),
                SADDLE.p11.map(|x| x as f32 * scale),
            );
            let down = Ray::new(
                Vec3::new(0.25, 0.75, 4.0) * scale,
                Vec3::new(0.0, 0.0, -2.0f32),
            );
            let (hit, [u, v]) = s.closest_hit_uv(&down, Interval::FORWARD).unwrap();
            let within = 1e-6;
            let t = (4.0 - 0.625) / 2.0 * scale;
            assert!((hit.t - t).abs() <= within * t, "{scale}: {hit:?}");
            assert!(
                (u - 0.25).abs() < within && (v - 0.75).abs() < within,
                "{scale}"
            );
            assert!(query(&s, &down, Interval::FORWARD).is_some());
        }
        // Corners near f32::MAX whose differences overflow.
        let big = f32::MAX / 2.0;
        let s = BilinearPatch::new(
            Vec3::new(-big, -big, 0.0),
            Vec3::new(big, -big, 0.0),
            Vec3::new(-big, big, 0.0),
            Vec3::new(big, big, 0.0),
        );
        let r = ray_in([0.0, 0.0, 1.0], [0.0, 0.0, -1.0]);
        let (hit, [u, v]) = s.closest_hit_uv(&r, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, u, v), (1.0, 0.5, 0.5));
        // A subnormal patch: hit where `t` is normal, a miss (outside the domain) where the
        // root's `t` would be subnormal too.
        let tiny = 1e-40f32;
        let square = BilinearPatch::new(
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(tiny, 0.0, 0.0),
            Vec3::new(0.0, tiny, 0.0),
            Vec3::new(tiny, tiny, 0.0),
        );
        let at = |height: f32, speed: f32| {
            let ray = Ray::new(
                Vec3::new(0.5, 0.5, height) * tiny,
                Vec3::new(0.0, 0.0, -speed),
            );
            square.closest_hit_uv(&ray, Interval::FORWARD)
        };
        // The origin's height, subnormal, keeps 17 bits or so.
        let (hit, [u, v]) = at(2.0, 1e-30).unwrap();
        assert!(
            (hit.t - 2e-10).abs() < 1e-4 * 2e-10 && (u, v) == (0.5, 0.5),
            "{hit:?}"
        );
        assert_eq!(at(2.0, 1.0), None);
    }

    /// Q16: the saddle's point, `(u, v)` and normal; a square's edges, on them (a hit) and a
    /// step outside (a miss), across both families; bad input.
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_saddle_edges_and_domain() {
        use crate::fixed_point::Q16;
        let q = |x: f64| Q16::from_f64(x).unwrap();
        let patch = |p: BilinearPatch<f64>| {
            let v = |c: Vec3<f64>| c.map(q);
            BilinearPatch::new(v(p.p00), v(p.p10), v(p.p01), v(p.p11))
        };
        let saddle = patch(SADDLE);
        let down = Ray::new(
            Vec3::new(q(0.25), q(0.75), q(4.0)),
            Vec3::new(q(0.0), q(0.0), q(-2.0)),
        );
        let (hit, uv) = saddle.closest_hit_uv(&down, Interval::FORWARD).unwrap();
        assert_eq!((hit.t, uv), (q((4.0 - 0.625) / 2.0), [q(0.25), q(0.75)]));
        assert_eq!(hit.point, Vec3::new(q(0.25), q(0.75), q(0.625)));
        let n = Vec3::new(0.5, -0.5, 1.0) * (1.0 / 1.5f64.sqrt());
        assert!(
            (hit.normal.map(Q16::to_f64) - n).max_abs() < 2e-5,
            "{hit:?}"
        );
        assert!(hit.front_face && saddle.any_hit(&down, Interval::FORWARD));
        let up = Ray::new(
            Vec3::new(q(0.25), q(0.75), q(-4.0)),
            Vec3::new(q(0.0), q(0.0), q(1.0)),
        );
        assert!(
            !saddle
                .closest_hit(&up, Interval::FORWARD)
                .unwrap()
                .front_face
        );
        // Two roots along the diagonal at height 0.32: u = 0.2 (t = 1.2) and 0.8 (t = 1.8).
        let along = Ray::new(
            Vec3::new(q(-1.0), q(-1.0), q(0.32)),
            Vec3::new(q(1.0), q(1.0), q(0.0)),
        );
        let first = saddle.closest_hit(&along, Interval::FORWARD).unwrap();
        assert!((first.t.to_f64() - 1.2).abs() < 2e-5, "{first:?}");
        let later = Interval::new(q(1.5), q(10.0));
        let second = saddle.closest_hit(&along, later).unwrap();
        assert!((second.t.to_f64() - 1.8).abs() < 2e-5, "{second:?}");
        // A square's edges and corners, exactly on them and a step outside.
        let square = patch(square(0.0));
        let step = 1.0 / 65536.0;
        for (x, y, hits) in [
            (1.0, 0.5, true),
            (0.0, 0.0, true),
            (1.0, 1.0, true),
            (0.5, 1.0, true),
            (1.0 + step, 0.5, false),
            (0.5, -step, false),
            (-step, 0.3, false),
            (0.7, 1.0 + step, false),
        ] {
            for d in [[0.0, 0.0, -1.0], [0.25, -0.5, -1.0], [-3.0, 0.0, -1.0]] {
                let from = Vec3::new(x - d[0], y - d[1], 1.0);
                let r = Ray::new(from.map(q), Vec3::new(d[0], d[1], d[2]).map(q));
                let hit = square.closest_hit(&r, Interval::FORWARD);
                assert_eq!(hit.is_some(), hits, "{x} {y} {d:?}");
                assert_eq!(square.any_hit(&r, Interval::FORWARD), hits);
                if let Some(hit) = hit {
                    assert_eq!((hit.t, hit.point), (q(1.0), Vec3::new(q(x), q(y), q(0.0))));
                }
            }
        }
        // Outside the domain, a zero direction, an invalid interval: misses.
        let far = BilinearPatch {
            p11: Vec3::new(q(9000.0), q(1.0), q(0.0)),
            ..square
        };
        let mid = Ray::new(
            Vec3::new(q(0.5), q(0.5), q(1.0)),
            Vec3::new(q(0.0), q(0.0), q(-1.0)),
        );
        assert!(
            far.closest_hit(&mid, Interval::FORWARD).is_none()
                && !far.any_hit(&mid, Interval::FORWARD)
        );
        let still = Ray::new(mid.origin, Vec3::new(q(0.0), q(0.0), q(0.0)));
        assert!(square.closest_hit(&still, Interval::FORWARD).is_none());
        let invalid = Interval::new(Q16::INVALID, q(2.0));
        assert!(!square.any_hit(&mid, invalid));
    }

    #[test]
    fn bounding_box_holds_the_corners() {
        let b = SADDLE.bounding_box();
        assert!(b.min.max_abs() <= 1e-300 && b.max.x >= 1.0 && b.max.z >= 1.0);
    }
}
