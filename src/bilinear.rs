//! Ray–bilinear patch intersection: four corners, not necessarily coplanar (f32 and f64).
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
//! # Error bound
//!
//! Measured by `tests/bilinear.rs` against
//! [`reference::ray_bilinear`](crate::reference::ray_bilinear) (Ramsey, Potter and Hansen's
//! algebraic elimination in double-double, a different method) on 700,000 cases per type:
//! uniform, planar (parallelograms, planar quads, twists down to the type's precision),
//! strongly twisted patches with rays near their silhouette or from the surface, slivers and
//! collapsed edges, rays aimed at the edges and corners and moved off them down to the type's
//! precision, rays along the rulings, and uniform cases scaled by `10^±6` (f32) or `10^±60`
//! (f64). In the units of [`ErrorBound`](crate::ErrorBound) (`ε` the type's machine epsilon):
//!
//! | type | band | t | normal |
//! |------|------|---|--------|
//! | f32 | 16ε | 4ε | 6ε |
//! | f64 | 16ε | 16ε | 16ε |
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
//! # Fixed point
//!
//! Not provided: `f` is of degree three and its discriminant of degree six, and deciding `v`
//! and `t` exactly on an irrational root takes far more than 128 bits, while the type's step
//! in `u` (2⁻¹⁶ in Q16, 2⁻⁸ in Q24) would put a hit point many steps off a patch of a few
//! units. Fixed-point scenes take quads as two [triangles](crate::Triangle).

use crate::aabb::Aabb;
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Arithmetic, Scalar};
use crate::shape::Shape;
use crate::vec3::Vec3;

/// The largest `|k|` of a power-of-two scale left undone: within `2^±16`, the coefficients,
/// the discriminant and `|n|²` neither overflow nor underflow in `f32`.
const MODERATE: i32 = 16;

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
// units of ε.
crate::bound::measured!(@one BilinearPatch<f32>, f32, "bilinear", f32::EPSILON as f64, [16.0, 4.0, 6.0, 0.0]);
crate::bound::measured!(@one BilinearPatch<f64>, f64, "bilinear", f64::EPSILON, [16.0, 16.0, 16.0, 0.0]);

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

/// A root that passed every test: `t`, `(u, v)` and the unnormalised normal.
struct Root<S> {
    t: S,
    uv: [S; 2],
    normal: Vec3<S>,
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

    fn all(&self) -> [Vec3<S>; 6] {
        [self.q00, self.q10, self.e10, self.e11, self.e00, self.w]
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

    fn scaled(self, k: i32) -> Self {
        let s = |v: Vec3<S>| v.map(|x| x.scale_pow2(k));
        Self {
            q00: s(self.q00),
            q10: s(self.q10),
            e10: s(self.e10),
            e11: s(self.e11),
            e00: s(self.e00),
            w: s(self.w),
        }
    }
}

/// The ray against the ruling at `u` (in `[0, 1]`): `pb`, `|n|²`, `t`'s and `v`'s numerators
/// (`n = D × pb`), where `|n|²` and `t`'s numerator are normal (or that zero), `v` in
/// `[0, 1]` and the ray's distance from the ruling, `|pa·n|/|n|`, within `tolerance` of
/// `|pa| + |pb|`.
struct Ruling<S> {
    u: S,
    pb: Vec3<S>,
    det: S,
    tn: S,
    vn: S,
}

fn ruling<S: Scalar>(x: &Differences<S>, d: Vec3<S>, u: S, tolerance: S) -> Option<Ruling<S>> {
    let zero = S::ZERO;
    if !(zero <= u && u <= S::ONE) {
        return None;
    }
    let pa = x.q00 + x.e10 * u;
    let pb = x.e00 + (x.e11 - x.e00) * u;
    let n = d.cross::<S>(pb);
    let det: S = n.length_squared();
    let m = n.cross::<S>(pa);
    let (tn, vn): (S, S) = (m.dot(pb), m.dot(d));
    // Underflow comes only of a ruling that short against the lengths: the band's boundary.
    let resolved = det.is_positive_normal() && (tn == zero || tn.abs().is_positive_normal());
    // The distance from the differences themselves: a root of coefficients that cancelled to
    // nothing (from exponents far apart) whose ruling the ray does not meet is not a hit.
    let gap: S = pa.dot(n);
    let reach = tolerance * (pa.max_abs() + pb.max_abs());
    let meets = gap * gap <= reach * reach * det;
    (resolved && zero <= vn && vn <= det && meets).then_some(Ruling { u, pb, det, tn, vn })
}

/// One Newton step on `f(u) = pa·(D × pb)` from `u`, formed from the differences (`u` again
/// where the step is not finite).
fn newton<S: Scalar>(x: &Differences<S>, d: Vec3<S>, u: S) -> S {
    let twist = x.e11 - x.e00;
    let (pa, pb) = (x.q00 + x.e10 * u, x.e00 + twist * u);
    let across = d.cross::<S>(pb);
    let slope: S = x.e10.dot::<S, S>(across) + pa.dot(d.cross::<S>(twist));
    let step = pa.dot::<S, S>(across) / slope;
    if step.is_finite() { u - step } else { u }
}

/// The power of two that brings the vectors' largest component to about one.
fn exponent<S: Scalar>(vectors: &[Vec3<S>]) -> i32 {
    let mut big = S::ZERO;
    for v in vectors {
        big = big.max(v.max_abs());
    }
    S::unit_exponent(&[big])
}

impl<S: Scalar> BilinearPatch<S> {
    /// Reshetov's steps: the nearest root in the interval with `(u, v)` in `[0, 1]²` (with
    /// `any`, the first one found).
    fn solve(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        any: bool,
        tolerance: [S; 2],
    ) -> Option<Root<S>> {
        let corners = [self.p00, self.p10, self.p01, self.p11];
        let (origin, mut d) = (ray.origin, ray.direction);
        let finite = corners.iter().all(|c| c.is_finite()) && origin.is_finite();
        if !(finite && d.is_finite() && d.max_abs() > S::ZERO) {
            return None;
        }
        // Rescaling: `t` of the scaled query times 2^(kd − k) is the query's.
        let mut k = 0;
        let mut x = Differences::of(corners, origin);
        if !x.all().iter().all(|v| v.is_finite()) {
            // A difference of finite values overflowed: halve the scene first.
            k = exponent(&[corners[0], corners[1], corners[2], corners[3], origin]);
            let at = |p: Vec3<S>| p.map(|c| c.scale_pow2(k));
            x = Differences::of(corners.map(at), at(origin));
        }
        let kx = exponent(&x.all());
        if kx.abs() > MODERATE {
            x = x.scaled(kx);
            k += kx;
        }
        let mut kd = exponent(&[d]);
        if kd.abs() > MODERATE {
            d = d.map(|c| c.scale_pow2(kd));
        } else {
            kd = 0;
        }
        // The rulings the ray is intersected with are those of the family that runs less
        // parallel to it, by the sum of each family's two sides: a ray along a ruling meets
        // its line nowhere definite (and a sliver's short rulings would cost its aspect ratio).
        let along_v = d.cross::<S>(x.e00 + x.e11).length_squared::<S>();
        let along_u = d.cross::<S>(x.e10 - x.w).length_squared::<S>();
        if !(along_u > along_v) {
            return self.roots(&x, d, (ray, interval), any, (kd - k, tolerance));
        }
        let root = self.roots(
            &x.transposed(),
            d,
            (ray, interval),
            any,
            (kd - k, tolerance),
        )?;
        let [u, v] = root.uv;
        Some(Root {
            uv: [v, u],
            normal: -root.normal,
            ..root
        })
    }

    /// Steps 3 to 5 on the (scaled) differences; `t` is scaled by `2^kt` before the interval
    /// test, and its point on the (unscaled) ray must be finite.
    fn roots(
        &self,
        x: &Differences<S>,
        d: Vec3<S>,
        (ray, interval): (&Ray<S>, Interval<S>),
        any: bool,
        (kt, [tolerance, epsilon]): (i32, [S; 2]),
    ) -> Option<Root<S>> {
        let (zero, one) = (S::ZERO, S::ONE);
        let qn: Vec3<S> = x.e10.cross(x.w);
        let a: S = x.q00.cross::<S>(d).dot(x.e00);
        let c: S = qn.dot(d);
        let b: S = x.q10.cross::<S>(d).dot(x.e11) - a - c;
        // Step 3: a root in [0, 1] where f changes sign over it, or both roots are inside,
        // where f keeps a's sign at both ends: the parabola opens away from a's side and its
        // vertex −b/2c lies within (with a real root).
        let end = a + b + c;
        let disc = b * b - S::from_int(4) * a * c;
        let same_sign = (a > zero && end > zero) || (a < zero && end < zero);
        let straddles = !same_sign;
        let (bs, cs) = if a > zero { (-b, c) } else { (b, -c) };
        let dips = cs > zero && bs > zero && bs < cs + cs;
        if !(disc >= zero && (straddles || dips)) {
            return None;
        }
        let roots = if c == zero {
            [(b != zero).then(|| -a / b), None]
        } else {
            let root = Arithmetic::sqrt(disc);
            let q = -(b + if b < zero { -root } else { root }) / S::from_int(2);
            [Some(q / c), (q != zero).then(|| a / q)]
        };
        // How uncertain a root of the coefficients is, δu = ε·T/|f'(u)|: T bounds the terms the
        // coefficients are formed from, so their rounding.
        let terms = d.max_abs()
            * (x.q00.max_abs() * x.e00.max_abs()
                + x.q10.max_abs() * x.e11.max_abs()
                + x.e10.max_abs() * x.w.max_abs());
        let mut best: Option<Root<S>> = None;
        for u in roots.into_iter().flatten() {
            if !(zero <= u && u <= one) {
                continue;
            }
            let Some(Ruling { u, pb, det, tn, vn }) = ruling(x, d, u, tolerance).or_else(|| {
                // The ray missed the ruling at u by more than its rounding. If that is
                // within the root's uncertainty (a near-double root, or a ray at a small
                // angle to the rulings), two Newton steps on f itself, from the
                // differences, settle it; a root they move by more than its uncertainty
                // (of coefficients that cancelled to nothing) is not one.
                let uncertainty = epsilon * terms / ((c + c) * u + b).abs();
                if !(uncertainty <= S::from_int(1) / S::from_int(64)) {
                    return None;
                }
                let refined = newton(x, d, newton(x, d, u));
                let moved = (refined - u).abs() <= S::from_int(4) * uncertainty;
                if moved {
                    ruling(x, d, refined, tolerance)
                } else {
                    None
                }
            }) else {
                continue;
            };
            let scaled = tn / det;
            let t = if kt == 0 {
                scaled
            } else {
                scaled.scale_pow2(kt)
            };
            // A `t` that underflowed or overflowed is not the root's: outside the domain.
            let representable = scaled == zero || t.abs().is_positive_normal();
            let nearer = best.as_ref().is_none_or(|r| t < r.t);
            if !(representable && interval.contains(t) && nearer && ray.at(t).is_finite()) {
                continue;
            }
            let v = (vn / det).min(one);
            // ∂P/∂u = lerp(p10 − p00, p11 − p01, v), ∂P/∂v = pb.
            let pu = x.e10 * (one - v) - x.w * v;
            let normal = pu.cross::<S>(pb);
            if !(normal.is_finite() && normal.max_abs() > zero) {
                continue;
            }
            best = Some(Root {
                t,
                uv: [u, v],
                normal,
            });
            if any {
                break;
            }
        }
        best
    }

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

/// The float kernels: `closest_hit_uv` and [`Shape`].
macro_rules! float_patch {
    ($($t:ty),*) => {$(
        impl BilinearPatch<$t> {
            /// How far a root's ruling may pass from the ray, relative to the lengths it is
            /// formed from (`64ε`), and the rounding of one operation (`ε`).
            const TOLERANCE: [$t; 2] = [64.0 * <$t>::EPSILON, <$t>::EPSILON];

            /// The first hit in the interval with its `(u, v)`.
            ///
            /// ```
            /// use isect::bilinear::BilinearPatch;
            /// use isect::{Interval, Ray, Vec3};
            ///
            /// let saddle = BilinearPatch::new(
            ///     Vec3::new(0.0f64, 0.0, 0.0),
            ///     Vec3::new(1.0, 0.0, 1.0),
            ///     Vec3::new(0.0, 1.0, 1.0),
            ///     Vec3::new(1.0, 1.0, 0.0),
            /// );
            /// // Down through the middle, where z = 1/2.
            /// let ray = Ray::new(Vec3::new(0.5, 0.5, 3.0), Vec3::new(0.0, 0.0, -1.0));
            /// let (hit, uv) = saddle.closest_hit_uv(&ray, Interval::FORWARD).unwrap();
            /// assert_eq!((hit.t, uv), (2.5, [0.5, 0.5]));
            /// ```
            #[must_use]
            pub fn closest_hit_uv(
                &self,
                ray: &Ray<$t>,
                interval: Interval<$t>,
            ) -> Option<(Hit<$t>, [$t; 2])> {
                let root = self.solve(ray, interval, false, Self::TOLERANCE)?;
                let normal = root.normal.try_normalize()?;
                let hit = Hit {
                    t: root.t,
                    point: ray.at(root.t),
                    normal,
                    front_face: normal.dot::<$t, $t>(ray.direction) < 0.0,
                    barycentric: None,
                };
                Some((hit, root.uv))
            }
        }

        impl Shape<$t> for BilinearPatch<$t> {
            #[inline]
            fn closest_hit(&self, ray: &Ray<$t>, interval: Interval<$t>) -> Option<Hit<$t>> {
                self.closest_hit_uv(ray, interval).map(|(hit, _)| hit)
            }

            #[inline]
            fn any_hit(&self, ray: &Ray<$t>, interval: Interval<$t>) -> bool {
                self.solve(ray, interval, true, Self::TOLERANCE).is_some()
            }

            /// The corners' box, rounded outward: the patch lies in their convex hull.
            #[inline]
            fn bounding_box(&self) -> Aabb<$t> {
                self.corner_box()
            }
        }
    )*};
}

float_patch!(f32, f64);

#[cfg(test)]
mod tests {
    use super::*;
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

    #[test]
    fn bounding_box_holds_the_corners() {
        let b = SADDLE.bounding_box();
        assert!(b.min.max_abs() <= 1e-300 && b.max.x >= 1.0 && b.max.z >= 1.0);
    }
}
