//! What a closest-hit query reports.

use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::vec3::Vec3;

/// Where a ray meets a surface.
///
/// Every field of a returned `Hit` is finite: a query whose result would not be (an overflow,
/// a degenerate shape) reports no hit instead.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Hit<T> {
    /// Ray parameter of the hit, inside the query's interval.
    pub t: T,
    /// The hit point, `ray.at(t)` (computed from `t` before its last rounding).
    pub point: Vec3<T>,
    /// Unit geometric normal on the outside (sphere), the side the plane's coefficients point to
    /// (plane), or the counter-clockwise side (triangle). Never flipped towards the ray.
    pub normal: Vec3<T>,
    /// `true` if the ray arrives from the side `normal` points to (`normal · direction < 0`);
    /// `false` for a hit from behind, such as a ray leaving a sphere it started inside.
    pub front_face: bool,
    /// For triangles, the weights `[w0, w1, w2]` of the vertices `v0, v1, v2` at the hit point:
    /// each in `[0, 1]`, summing to one up to rounding. `None` for other shapes.
    pub barycentric: Option<[T; 3]>,
}

impl<S: Scalar> Hit<S> {
    /// A secondary ray from this hit along `direction`, and the interval to query it on, that
    /// does not hit the surface it leaves at the spawn point: the origin moved off the surface
    /// along the normal, to the side `direction` points to, by [`Scalar::spawn_offset`]. The
    /// method of Wächter and Binder ("A Fast and Robust Method for Avoiding Self-Intersection",
    /// *Ray Tracing Gems*, 2019, ch. 6) with the offset from the kernels' measured bounds
    /// instead of constants found by trial: no absolute epsilon, at every scale.
    ///
    /// `incoming` is the ray that found the hit, and `reach` the largest coordinate magnitude of
    /// the shapes queried (a mesh's bounding box's, [`Aabb::reach`](crate::aabb::Aabb::reach);
    /// for a plane, its distance from the coordinate origin); both set the length scale the
    /// hit point's error is relative to. For the plane, sphere and triangle kernels, meshes and
    /// the BVH, with triangles that are not slivers: the triangle kernels' `t` bound is
    /// relative to their edges times the triangle's condition `κ` (one over the sine of the
    /// angle at `v0`), which the offset covers while `κ·(|e1| + |e2|)` stays within `reach`.
    /// An implicit surface's hit carries the error of its root finding instead, and a
    /// parametric surface's its tolerance: offset such a hit by more than that yourself.
    /// `tests/spawn.rs` spawns 10⁶ rays per type from meshes and spheres at scales across the
    /// type's range, none of which re-hits its primitive. The surface is the hit's face: on
    /// an edge (a box's, a cylinder's rim), whose other face has another normal, the moved
    /// origin may stay within rounding of that face (the test leaves a cylinder's rim out).
    /// Floats query the spawned ray on `[0, ∞)`, fixed point on
    /// `[one step, ∞)`, since its interval test takes a `t` that rounds to zero from below.
    ///
    /// ```
    /// use isect::{Interval, Ray, Shape, Sphere, Vec3};
    ///
    /// let ball = Sphere::new(Vec3::new(0.0f32, 0.0, -5.0), 1.0);
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.05, 0.1, -1.0));
    /// let hit = ball.closest_hit(&ray, Interval::FORWARD).unwrap();
    /// // Reflected: leaves the sphere, hits nothing of it.
    /// let d = ray.direction;
    /// let reflected = d - hit.normal * (2.0 * d.dot(hit.normal));
    /// let (bounce, interval) = hit.spawn(&ray, 6.0, reflected);
    /// assert!(!ball.any_hit(&bounce, interval));
    /// // Into the sphere: the next hit is on its far side.
    /// let (inside, interval) = hit.spawn(&ray, 6.0, d);
    /// assert!(ball.closest_hit(&inside, interval).unwrap().t > 0.5);
    /// ```
    #[inline]
    #[must_use]
    pub fn spawn(&self, incoming: &Ray<S>, reach: S, direction: Vec3<S>) -> (Ray<S>, Interval<S>) {
        let d = incoming.direction.max_abs();
        let scale = reach.abs() + incoming.origin.max_abs() + self.t.abs() * d;
        let offset = S::spawn_offset(scale, d);
        let away = if direction.dot(self.normal) < S::ZERO {
            -offset
        } else {
            offset
        };
        let interval = if S::EXACT_HITS {
            Interval::new(S::MIN_POSITIVE, S::INFINITY)
        } else {
            Interval::FORWARD
        };
        (
            Ray::new(self.point + self.normal * away, direction),
            interval,
        )
    }
}
