//! What a closest-hit query reports.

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
