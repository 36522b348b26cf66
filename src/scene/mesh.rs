//! Indexed triangle meshes over borrowed, `static`-able slices.

use crate::aabb::Aabb;
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::shape::Shape;
use crate::triangle::{Culling, Triangle, WatertightRay};
use crate::vec3::Vec3;
use core::fmt;

/// A mesh's index that names no vertex: the mesh is refused when it is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IndexOutOfRange {
    /// The first triangle with a bad index.
    pub triangle: usize,
}

impl fmt::Display for IndexOutOfRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "triangle {} has an index past the last vertex",
            self.triangle
        )
    }
}

impl core::error::Error for IndexOutOfRange {}

/// Triangles given as a vertex slice and an index slice, both borrowed, so both can live in
/// flash.
///
/// A mesh is queried with the [watertight test](crate::triangle::Watertight), one
/// [`WatertightRay`] per query: rays aimed at shared edges and vertices cannot slip between
/// its triangles, and exactly one of the triangles that share an edge or a vertex takes a ray
/// through it (see the leak test). Triangles wind counter-clockwise seen from their front.
///
/// ```
/// use isect::scene::Mesh;
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// static VERTICES: [Vec3<f32>; 4] = [
///     Vec3::new(0.0, 0.0, 0.0),
///     Vec3::new(1.0, 0.0, 0.0),
///     Vec3::new(1.0, 1.0, 0.0),
///     Vec3::new(0.0, 1.0, 0.0),
/// ];
/// static QUAD: Mesh<'static, f32> = match Mesh::new(&VERTICES, &[[0, 1, 2], [0, 2, 3]]) {
///     Ok(mesh) => mesh,
///     Err(_) => panic!("bad index"), // a compile-time error in a static
/// };
///
/// // Aimed exactly at the shared diagonal: one triangle takes it.
/// let ray = Ray::new(Vec3::new(0.5, 0.5, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// let (hit, triangle) = QUAD.closest_hit_indexed(&ray, Interval::FORWARD).unwrap();
/// assert_eq!((hit.t, triangle), (1.0, 1));
/// assert!(Mesh::new(&VERTICES, &[[0, 1, 4]]).is_err());
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Mesh<'a, S> {
    vertices: &'a [Vec3<S>],
    indices: &'a [[u16; 3]],
    culling: Culling,
}

impl<'a, S> Mesh<'a, S> {
    /// A mesh hit from both sides; `Err` names the first triangle with an index past the last
    /// vertex. Indices are `u16`: up to 65,536 vertices.
    pub const fn new(
        vertices: &'a [Vec3<S>],
        indices: &'a [[u16; 3]],
    ) -> Result<Self, IndexOutOfRange> {
        let mut triangle = 0;
        while triangle < indices.len() {
            let [a, b, c] = indices[triangle];
            let n = vertices.len();
            if a as usize >= n || b as usize >= n || c as usize >= n {
                return Err(IndexOutOfRange { triangle });
            }
            triangle += 1;
        }
        Ok(Self {
            vertices,
            indices,
            culling: Culling::Off,
        })
    }

    /// The same mesh with another culling mode.
    pub const fn with_culling(self, culling: Culling) -> Self {
        Self { culling, ..self }
    }

    /// The number of triangles.
    pub const fn len(&self) -> usize {
        self.indices.len()
    }

    /// `true` if the mesh has no triangles.
    pub const fn is_empty(&self) -> bool {
        self.indices.is_empty()
    }
}

impl<S: Scalar> Mesh<'_, S> {
    /// Triangle `i`, or `None` past the last.
    #[inline]
    pub fn triangle(&self, i: usize) -> Option<Triangle<S>> {
        let [a, b, c] = *self.indices.get(i)?;
        let v = |k: u16| self.vertices.get(usize::from(k)).copied();
        Some(Triangle::new(v(a)?, v(b)?, v(c)?).with_culling(self.culling))
    }

    fn triangles(&self) -> impl Iterator<Item = Triangle<S>> + '_ {
        (0..self.len()).filter_map(|i| self.triangle(i))
    }

    /// The closest hit in `interval` and the index of the triangle it is on. Each triangle
    /// crossed narrows the interval, and only the closest builds its full hit (weights and
    /// unit normal); on equal `t`, the earlier triangle.
    pub fn closest_hit_indexed(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<(Hit<S>, usize)> {
        WatertightRay::new(ray)?.closest_of(self.triangles().enumerate(), interval)
    }
}

impl<S: Scalar> Shape<S> for Mesh<'_, S> {
    /// The union of its triangles' boxes (vertices no triangle uses are left out).
    fn bounding_box(&self) -> Aabb<S> {
        self.triangles()
            .fold(Aabb::empty(), |b, t| b.union(t.bounding_box()))
    }

    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        self.closest_hit_indexed(ray, interval).map(|(hit, _)| hit)
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        WatertightRay::new(ray).is_some_and(|p| self.triangles().any(|t| p.any_hit(&t, interval)))
    }
}
