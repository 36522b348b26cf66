//! The queries every shape answers.

use crate::aabb::Aabb;
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;

/// A surface a ray can hit.
///
/// The two queries agree exactly: `any_hit(r, i) == closest_hit(r, i).is_some()` for every
/// input, including invalid ones, which both report as a miss. Neither panics or allocates.
///
/// ```
/// use isect::{Interval, Ray, Shape, Sphere, Vec3};
///
/// let sphere = Sphere::new(Vec3::new(0.0f32, 0.0, -5.0), 1.0);
/// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
/// let hit = sphere.closest_hit(&ray, Interval::FORWARD).unwrap();
/// assert_eq!(hit.t, 4.0);
/// assert!(sphere.any_hit(&ray, Interval::new(0.0, 4.0)));
/// assert!(!sphere.any_hit(&ray, Interval::new(0.0, 3.9)));
/// ```
pub trait Shape<S: Scalar> {
    /// The hit with the smallest `t` in `interval`, with its point and normal.
    #[must_use]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>>;

    /// Whether any hit lies in `interval`: the occlusion test for shadow rays. It skips the
    /// normal (a square root and a division) and the barycentric weights; like `closest_hit`,
    /// it pays for no division or square root on a path that the kernel can reject without.
    #[must_use]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool;

    /// A box holding the exact shape (floats round its corners outward), for culling and
    /// acceleration structures: a ray segment that misses it misses the exact shape. The
    /// default, for unbounded shapes (planes, implicit surfaces) and shapes that keep no
    /// vertices ([`PreparedTriangle`](crate::triangle::PreparedTriangle)), is all of space.
    ///
    /// ```
    /// use isect::aabb::Aabb;
    /// use isect::{Plane, Shape, Sphere, Vec3};
    ///
    /// let ball = Sphere::new(Vec3::new(1.0f32, 2.0, 3.0), 0.5);
    /// assert!(ball.bounding_box().contains(Vec3::new(1.5, 2.0, 3.0)));
    /// let floor = Plane::new(Vec3::new(0.0f32, 1.0, 0.0), 0.0);
    /// assert_eq!(floor.bounding_box(), Aabb::everything());
    /// ```
    #[must_use]
    fn bounding_box(&self) -> Aabb<S> {
        Aabb::everything()
    }
}
