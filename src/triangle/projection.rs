//! [The lecture](crate#the-lecture)'s first method: meet the plane, project to 2D, test the point there.
//!
//! # Method
//!
//! D. Badouel, "An Efficient Ray-Polygon Intersection", in *Graphics Gems*, ed. A. Glassner,
//! 1990, pp. 390–393. The ray meets the triangle's plane at `t = n·s / −n·D` with
//! `n = e1 × e2`, `e1 = v1 − v0`, `e2 = v2 − v0`, `s = O − v0`. The point `P − v0 = s + tD`
//! and both edges are projected onto the coordinate plane that drops the dominant axis of `n`
//! (the projection that shrinks the triangle least), where the 2×2 system
//! `P − v0 = α·e1 + β·e2` is solved and `α, β ≥ 0`, `α + β ≤ 1` tested, as a rasteriser does.
//! In the cyclic order `(i, j, k)` the 2D determinant `e1_i e2_j − e1_j e2_i` is `n_k` itself.
//!
//! The interval test compares `n·s` with `det·t_min` and `det·t_max`, so a ray that meets the
//! plane outside the interval pays no division. The point needs `t`, so a ray that meets the
//! plane inside the interval pays one division before its edge tests, and a hit a second one
//! for the weights: the price of projecting a point rather than comparing numerators.
//!
//! # Exit order
//!
//! 1. `det = −n·D`: back face under [`Culling::Back`](super::Culling::Back), or `|det|` below
//!    `MIN_POSITIVE` or not finite (parallel ray, degenerate triangle, `NaN`): miss.
//! 2. `t` outside `[det·t_min, det·t_max]`: miss. Division-free.
//! 3. One division for `t` (floats; fixed point tests the exact numerator and does not
//!    divide); the projected `α` outside `[0, |n_k|]`: miss.
//! 4. `β < 0` or `α + β > |n_k|`: miss.
//! 5. Shared acceptance; one more division for the weights.
//!
//! # Error bound
//!
//! Measured by `tests/triangle.rs` on the same 700,000 cases per type as the other tests, in
//! the relative units of [`ErrorBound`](crate::ErrorBound):
//!
//! | type | band | t | normal | weights |
//! |------|------|---|--------|---------|
//! | f32 | 16ε | 4ε | 2ε | 4ε |
//! | f64 | 16ε | 4ε | 2ε | 4ε |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured in `f32` and `f64` are in the README's
//! accuracy table, which `.ci/accuracy-table` writes from this test's output.
//!
//! # Fixed point
//!
//! Exactly, the projected weight `α` of the crossing point is `|n_k|` times the barycentric
//! weight `(D × e2)·s / det`, and `β` likewise: the 2D test of the exact point is Cramer's
//! test of the exact numerators. Fixed point tests those numerators (degree three, exact)
//! against `det` ([`Scalar::projected_weights`]) instead of rounding `t` and projecting a
//! rounded point, so its decisions are exact and it costs what Cramer's test costs: one
//! reciprocal of `det` for `t` and both weights.
//!
//! # Domain
//!
//! The one the module [`triangle`](super) states for the numerator tests (*Domain*). In fixed
//! point: vertices, origin and direction within [`Scalar::DOMAIN`].

use super::common::Triangle;
use super::common::{Candidate, Crossing, Solve, accept, cross_plane, edges, sure_by};
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
#[cfg(feature = "libm")]
use crate::{scalar::Arithmetic, vec3::Vec3};

/// Badouel's projection test (1990): plane hit, then a 2D point-in-triangle test.
///
/// ```
/// use isect::triangle::Triangle;
/// use isect::{Interval, Ray, Vec3};
///
/// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// use isect::triangle::Projection;
///
/// let hit = tri.closest_hit_with::<Projection>(&down, Interval::FORWARD).unwrap();
/// assert_eq!(hit.t, 1.0);
/// assert!(!tri.any_hit_with::<Projection>(&down, Interval::new(0.0, 0.5)));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Projection;

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(test Projection, "projection",
    f32: [16.0, 4.0, 2.0, 4.0], f64: [16.0, 4.0, 2.0, 4.0], Q16: [1.0, 1.0, 2.0, 2.0], Q24: [1.0, 1.0, 2.0, 2.0]);

impl Solve for Projection {
    #[inline(always)]
    fn solve<S: Scalar>(
        tri: &Triangle<S>,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<Candidate<S>> {
        let zero = S::E3::ZERO;
        let (v0, e1, e2) = edges(tri, ray, interval)?;
        let n = e1.cross(e2);
        let Crossing {
            s,
            d,
            det,
            sign,
            t,
            front_face,
        } = cross_plane(n, v0, tri.culling, ray, interval)?;
        // The first edge test (`0 ≤ α ≤ m`) is inside, before `β` is formed.
        let ([alpha, beta], m) = S::projected_weights(s, d, [e1, e2], n, [t, det], sign)?;
        if !(beta >= zero && alpha + beta <= m) {
            return None;
        }
        if S::EXACT_HITS {
            // Fixed point's projected weights are Cramer's numerators over `det` (`m = det`):
            // decided, the division waits for the full hit.
            return accept(ray, interval, front_face, t, det, [alpha, beta], n);
        }
        sure_by(
            ray,
            interval,
            front_face,
            S::projected_hit(t, det, m),
            S::value_resolved(t) & S::value_resolved(det),
            t == zero,
            S::value_resolved(alpha) & S::value_resolved(beta),
            ([alpha, beta], n),
        )
    }
}

#[cfg(feature = "libm")]
/// The float form of [`Scalar::projected_weights`]: the 2D weights of the crossing point
/// `p − v0` in the coordinate plane that drops `n`'s dominant axis `k`, signed by `n_k`, and
/// `|n_k|`; `None` if `α` is outside `[0, |n_k|]`, or for a normal so tiny that `|n_k|` is
/// subnormal while `det` is not (which keeps `1/|n_k|` finite).
#[inline]
pub(crate) fn project<T: Arithmetic>(
    p: Vec3<T>,
    [e1, e2]: [Vec3<T>; 2],
    n: Vec3<T>,
) -> Option<([T; 2], T)> {
    let k = n.dominant_axis();
    let (i, j) = (k.next(), k.next().next());
    let m = n[k];
    let (m, m_sign) = if m < T::ZERO {
        (-m, -T::ONE)
    } else {
        (m, T::ONE)
    };
    if !(m >= T::MIN_POSITIVE) {
        return None;
    }
    let alpha = (p[i] * e2[j] - p[j] * e2[i]) * m_sign;
    if !(alpha >= T::ZERO && alpha <= m) {
        return None;
    }
    let beta = (e1[i] * p[j] - e1[j] * p[i]) * m_sign;
    Some(([alpha, beta], m))
}
