//! Indexed quad meshes over borrowed, `static`-able slices: each quad a
//! [bilinear patch](crate::bilinear).

use crate::aabb::Aabb;
use crate::bilinear::BilinearPatch;
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::shape::Shape;
use crate::vec3::Vec3;
use core::fmt;

/// A quad mesh's index that names no vertex: the mesh is refused when it is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub struct QuadIndexOutOfRange {
    /// The first quad with a bad index.
    pub quad: usize,
}

impl fmt::Display for QuadIndexOutOfRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "quad {} has an index past the last vertex", self.quad)
    }
}

impl core::error::Error for QuadIndexOutOfRange {}

/// Quads given as a vertex slice and a slice of four indices each, both borrowed. A quad
/// `[a, b, c, d]` runs around its border (counter-clockwise seen from its front) and is the
/// [`BilinearPatch`] of corners `p00 = a`, `p10 = b`, `p11 = c`, `p01 = d`: `u` runs from `a`
/// to `b`, `v` from `a` to `d`. Its four corners need not be coplanar.
///
/// Each quad is tested on its own: unlike a triangle [`Mesh`](crate::scene::Mesh) on the
/// watertight test, a ray aimed exactly at an edge two quads share may find neither (each
/// patch solves its own quadratic, so the shared edge is not one computation; in fixed point,
/// whose decisions in `u` are exact, far more rarely); `tests/bilinear.rs` counts how often.
/// In fixed point, two quads crossed within one step of `t` are a tie (the earlier quad).
///
/// ```
/// use isect::scene::QuadMesh;
/// use isect::{Interval, Ray, Vec3};
///
/// // Two unit squares side by side at z = 0, the right one raised at its far edge.
/// static VERTICES: [Vec3<f32>; 6] = [
///     Vec3::new(0.0, 0.0, 0.0),
///     Vec3::new(1.0, 0.0, 0.0),
///     Vec3::new(2.0, 0.0, 0.0),
///     Vec3::new(0.0, 1.0, 0.0),
///     Vec3::new(1.0, 1.0, 0.0),
///     Vec3::new(2.0, 1.0, 1.0),
/// ];
/// static FLOOR: QuadMesh<'static, f32> = match QuadMesh::try_new(&VERTICES, &[[0, 1, 4, 3], [1, 2, 5, 4]]) {
///     Ok(mesh) => mesh,
///     Err(_) => panic!("bad index"), // a compile-time error in a static
/// };
///
/// let ray = Ray::new(Vec3::new(1.5, 0.5, 2.0), Vec3::new(0.0, 0.0, -1.0));
/// let (hit, quad, [u, v]) = FLOOR.closest_hit_indexed(&ray, Interval::FORWARD).unwrap();
/// assert_eq!((quad, u, v), (1, 0.5, 0.5));
/// assert_eq!(hit.t, 2.0 - 0.25); // z = u·v at the raised corner's quad
/// ```
#[derive(Clone, Copy, Debug)]
pub struct QuadMesh<'a, S> {
    vertices: &'a [Vec3<S>],
    quads: &'a [[u16; 4]],
}

impl<'a, S> QuadMesh<'a, S> {
    /// A quad mesh over `u16` indices, unchecked: a quad with an index past the last vertex is
    /// not part of the mesh (no query meets it). [`QuadMesh::try_new`] refuses such a mesh
    /// instead.
    ///
    /// ```
    /// use isect::scene::QuadMesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// let mesh = QuadMesh::new(&v, &[[0, 1, 2, 3], [0, 1, 2, 4]]);
    /// assert!(mesh.patch(0).is_some() && mesh.patch(1).is_none());
    /// ```
    #[must_use]
    pub const fn new(vertices: &'a [Vec3<S>], quads: &'a [[u16; 4]]) -> Self {
        Self { vertices, quads }
    }

    /// A quad mesh over `u16` indices; `Err` names the first quad with an index past the last
    /// vertex. A `const fn`: in a `static`, a bad index is a compile error.
    ///
    /// ```
    /// use isect::scene::QuadMesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// assert!(QuadMesh::try_new(&v, &[[0, 1, 2, 3]]).is_ok());
    /// assert_eq!(QuadMesh::try_new(&v, &[[0, 1, 2, 3], [0, 1, 2, 4]]).unwrap_err().quad, 1);
    /// ```
    pub const fn try_new(
        vertices: &'a [Vec3<S>],
        quads: &'a [[u16; 4]],
    ) -> Result<Self, QuadIndexOutOfRange> {
        let mut quad = 0;
        while quad < quads.len() {
            let [a, b, c, d] = quads[quad];
            let n = vertices.len();
            if a as usize >= n || b as usize >= n || c as usize >= n || d as usize >= n {
                return Err(QuadIndexOutOfRange { quad });
            }
            quad += 1;
        }
        Ok(Self::new(vertices, quads))
    }

    /// The number of quads.
    ///
    /// ```
    /// use isect::scene::QuadMesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f64, 0.0, 0.0); 4];
    /// assert_eq!(QuadMesh::new(&v, &[[0, 1, 2, 3]]).len(), 1);
    /// assert!(QuadMesh::new(&v, &[]).is_empty());
    /// ```
    #[must_use]
    pub const fn len(&self) -> usize {
        self.quads.len()
    }

    /// `true` if the mesh has no quads.
    #[must_use]
    pub const fn is_empty(&self) -> bool {
        self.quads.is_empty()
    }
}

impl<S: Scalar> QuadMesh<'_, S> {
    /// Quad `i` as a patch, or `None` past the last quad or for a quad with an index past the
    /// last vertex.
    ///
    /// ```
    /// use isect::scene::QuadMesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// let patch = QuadMesh::new(&v, &[[0, 1, 2, 3]]).patch(0).unwrap();
    /// assert_eq!((patch.p10, patch.p11, patch.p01), (v[1], v[2], v[3]));
    /// ```
    #[must_use]
    pub fn patch(&self, i: usize) -> Option<BilinearPatch<S>> {
        let corner = |k: u16| self.vertices.get(usize::from(k)).copied();
        let [a, b, c, d] = *self.quads.get(i)?;
        Some(BilinearPatch::new(
            corner(a)?,
            corner(b)?,
            corner(d)?,
            corner(c)?,
        ))
    }

    fn patches(&self) -> impl Iterator<Item = BilinearPatch<S>> + '_ {
        (0..self.quads.len()).filter_map(|i| self.patch(i))
    }
}

/// The meshes of every scalar type: `closest_hit_indexed` and [`Shape`].
macro_rules! quads {
    ($($t:ty),*) => {$(
        impl QuadMesh<'_, $t> {
            /// The closest hit in `interval`, the index of the quad it is on and its `(u, v)`
            /// there. Each quad crossed narrows the interval; on equal `t`, the earlier quad.
            ///
            /// ```
            /// use isect::scene::QuadMesh;
            /// use isect::{Interval, Ray, Vec3};
            ///
            /// let v = [Vec3::new(0.0f64, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
            /// let mesh = QuadMesh::new(&v, &[[0, 1, 2, 3]]);
            /// let ray = Ray::new(Vec3::new(0.25, 0.75, 1.0), Vec3::new(0.0, 0.0, -1.0));
            /// let (hit, quad, uv) = mesh.closest_hit_indexed(&ray, Interval::FORWARD).unwrap();
            /// assert_eq!((hit.t, quad, uv), (1.0, 0, [0.25, 0.75]));
            /// ```
            #[must_use]
            pub fn closest_hit_indexed(
                &self,
                ray: &Ray<$t>,
                interval: Interval<$t>,
            ) -> Option<(Hit<$t>, usize, [$t; 2])> {
                let mut best: Option<(Hit<$t>, usize, [$t; 2])> = None;
                let mut within = interval;
                for (i, patch) in self.patches().enumerate() {
                    if let Some((hit, uv)) = patch.closest_hit_uv(ray, within) {
                        if best.as_ref().is_none_or(|(b, ..)| hit.t < b.t) {
                            within = Interval::new(within.min, hit.t);
                            best = Some((hit, i, uv));
                        }
                    }
                }
                best
            }
        }

        impl Shape<$t> for QuadMesh<'_, $t> {
            /// The union of its quads' boxes (vertices no quad uses are left out).
            fn bounding_box(&self) -> Aabb<$t> {
                self.patches().fold(Aabb::empty(), |b, p| b.union(p.bounding_box()))
            }

            #[inline]
            fn closest_hit(&self, ray: &Ray<$t>, interval: Interval<$t>) -> Option<Hit<$t>> {
                self.closest_hit_indexed(ray, interval).map(|(hit, ..)| hit)
            }

            #[inline]
            fn any_hit(&self, ray: &Ray<$t>, interval: Interval<$t>) -> bool {
                self.patches().any(|p| p.any_hit(ray, interval))
            }
        }
    )*};
}

#[cfg(feature = "libm")]
quads!(f32, f64);
#[cfg(feature = "fixed")]
quads!(crate::fixed_point::Q16, crate::fixed_point::Q24);

#[cfg(all(test, feature = "libm"))]
mod tests {
    use super::*;
    use crate::testing::{query, ray};

    /// A 2×2 grid over [0, 2]² whose middle vertex is raised: four patches.
    const GRID: [Vec3<f64>; 9] = {
        let mut v = [Vec3::new(0.0, 0.0, 0.0); 9];
        let mut i = 0;
        while i < 9 {
            let z = if i == 4 { 1.0 } else { 0.0 };
            v[i] = Vec3::new((i % 3) as f64, (i / 3) as f64, z);
            i += 1;
        }
        v
    };
    const QUADS: [[u16; 4]; 4] = [[0, 1, 4, 3], [1, 2, 5, 4], [3, 4, 7, 6], [4, 5, 8, 7]];

    #[test]
    fn the_nearest_quad_and_its_parameters() {
        let mesh = QuadMesh::try_new(&GRID, &QUADS).unwrap();
        // Down onto the top-right quad at (1.5, 1.5): z = (1 − u)(1 − v) with u = v = 1/2.
        let down = ray([1.5, 1.5, 3.0], [0.0, 0.0, -1.0]);
        let (hit, quad, uv) = mesh.closest_hit_indexed(&down, Interval::FORWARD).unwrap();
        assert_eq!((quad, uv), (3, [0.5, 0.5]));
        assert!((hit.t - 2.75).abs() < 1e-15);
        assert!(query(&mesh, &down, Interval::FORWARD).is_some());
        // Level, across the bottom quads at height 1/4: z = x/2 rises through the first at
        // x = 1/2, z = (2 − x)/2 falls through the second at x = 3/2; the nearer.
        let along = ray([-1.0, 0.5, 0.25], [1.0, 0.0, 0.0]);
        let (hit, quad, _) = mesh.closest_hit_indexed(&along, Interval::FORWARD).unwrap();
        assert!((hit.t - 1.5).abs() < 1e-12 && quad == 0, "{hit:?} {quad}");
        let later = mesh
            .closest_hit_indexed(&along, Interval::new(2.0, 9.0))
            .unwrap();
        assert!((later.0.t - 2.5).abs() < 1e-12 && later.1 == 1, "{later:?}");
        // Beside the mesh, and past its interval.
        assert_eq!(
            query(
                &mesh,
                &ray([3.0, 1.0, 3.0], [0.0, 0.0, -1.0]),
                Interval::FORWARD
            ),
            None
        );
        assert_eq!(query(&mesh, &down, Interval::new(0.0, 2.5)), None);
    }

    #[test]
    fn bad_indices_and_empty_meshes() {
        assert_eq!(
            QuadMesh::try_new(&GRID, &[[0, 1, 4, 9]]).unwrap_err().quad,
            0
        );
        let unchecked = QuadMesh::new(&GRID, &[[0, 1, 4, 9], [0, 1, 4, 3]]);
        assert!(unchecked.patch(0).is_none() && unchecked.patch(1).is_some());
        let down = ray([0.5, 0.5, 3.0], [0.0, 0.0, -1.0]);
        assert!(query(&unchecked, &down, Interval::FORWARD).is_some());
        let empty = QuadMesh::new(&GRID, &[]);
        assert!(empty.is_empty() && query(&empty, &down, Interval::FORWARD).is_none());
        assert_eq!(empty.bounding_box(), Aabb::empty());
        let b = QuadMesh::new(&GRID, &QUADS).bounding_box();
        assert!(b.max.x >= 2.0 && b.max.z >= 1.0 && b.min.x <= 0.0);
    }
}
