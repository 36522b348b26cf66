//! Reshetov's steps in floating point, with the crate's confirmation and rescaling: see the
//! [module](super) documentation.

use super::{BilinearPatch, Differences};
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

/// A root that passed every test: `t`, `(u, v)` and the unnormalised normal.
struct Root<S> {
    t: S,
    uv: [S; 2],
    normal: Vec3<S>,
}

impl<S: Scalar> Differences<S> {
    fn all(&self) -> [Vec3<S>; 6] {
        [self.q00, self.q10, self.e10, self.e11, self.e00, self.w]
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

        patch_shape!($t, |patch, ray, interval| {
            patch.solve(ray, interval, true, Self::TOLERANCE).is_some()
        });
    )*};
}

float_patch!(f32, f64);
