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
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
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
/// flash or stay in a loader's buffers. Indices are `u16` (up to 65,536 vertices, half the
/// flash) or `u32`.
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
/// static QUAD: Mesh<'static, f32> = match Mesh::try_new(&VERTICES, &[[0, 1, 2], [0, 2, 3]]) {
///     Ok(mesh) => mesh,
///     Err(_) => panic!("bad index"), // a compile-time error in a static
/// };
///
/// // Aimed exactly at the shared diagonal: one triangle takes it.
/// let ray = Ray::new(Vec3::new(0.5, 0.5, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// let (hit, triangle) = QUAD.closest_hit_indexed(&ray, Interval::FORWARD).unwrap();
/// assert_eq!((hit.t, triangle), (1.0, 1));
/// assert!(Mesh::try_new(&VERTICES, &[[0, 1, 4]]).is_err());
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Mesh<'a, S> {
    vertices: &'a [Vec3<S>],
    indices: Indices<'a>,
    culling: Culling,
}

/// A mesh's index slice, in either width.
#[derive(Clone, Copy, Debug)]
enum Indices<'a> {
    Narrow(&'a [[u16; 3]]),
    Wide(&'a [[u32; 3]]),
}

impl Indices<'_> {
    #[inline]
    const fn len(&self) -> usize {
        match self {
            Indices::Narrow(i) => i.len(),
            Indices::Wide(i) => i.len(),
        }
    }

    /// Triangle `i`'s three vertex indices.
    #[inline]
    fn get(&self, i: usize) -> Option<[usize; 3]> {
        match self {
            Indices::Narrow(t) => t.get(i).map(|t| t.map(usize::from)),
            Indices::Wide(t) => t.get(i).map(|t| t.map(|k| k as usize)),
        }
    }
}

/// The first triangle of `indices` with an index of `vertices` or more.
macro_rules! first_out_of_range {
    ($indices:expr, $vertices:expr) => {{
        let (indices, n) = ($indices, $vertices);
        let mut triangle = 0;
        let mut bad = None;
        while triangle < indices.len() {
            let [a, b, c] = indices[triangle];
            if a as usize >= n || b as usize >= n || c as usize >= n {
                bad = Some(IndexOutOfRange { triangle });
                break;
            }
            triangle += 1;
        }
        bad
    }};
}

impl<'a, S> Mesh<'a, S> {
    /// A mesh hit from both sides, over `u16` indices, unchecked: a triangle with an index
    /// past the last vertex is not part of the mesh (no query meets it).
    /// [`Mesh::try_new`] refuses such a mesh instead.
    ///
    /// ```
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// let mesh = Mesh::new(&v, &[[0, 1, 2], [0, 1, 3]]);
    /// assert!(mesh.triangle(0).is_some() && mesh.triangle(1).is_none());
    /// ```
    pub const fn new(vertices: &'a [Vec3<S>], indices: &'a [[u16; 3]]) -> Self {
        Self {
            vertices,
            indices: Indices::Narrow(indices),
            culling: Culling::Off,
        }
    }

    /// [`Mesh::new`] over `u32` indices, as loaders give them.
    ///
    /// ```
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// assert_eq!(Mesh::new_u32(&v, &[[0, 1, 2]]).len(), 1);
    /// ```
    #[must_use]
    pub const fn new_u32(vertices: &'a [Vec3<S>], indices: &'a [[u32; 3]]) -> Self {
        Self {
            vertices,
            indices: Indices::Wide(indices),
            culling: Culling::Off,
        }
    }

    /// A mesh hit from both sides, over `u16` indices; `Err` names the first triangle with an
    /// index past the last vertex. A `const fn`: in a `static`, a bad index is a compile error.
    ///
    /// ```
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// assert!(Mesh::try_new(&v, &[[0, 1, 2]]).is_ok());
    /// assert_eq!(Mesh::try_new(&v, &[[0, 1, 2], [0, 1, 3]]).unwrap_err().triangle, 1);
    /// ```
    pub const fn try_new(
        vertices: &'a [Vec3<S>],
        indices: &'a [[u16; 3]],
    ) -> Result<Self, IndexOutOfRange> {
        match first_out_of_range!(indices, vertices.len()) {
            Some(bad) => Err(bad),
            None => Ok(Self::new(vertices, indices)),
        }
    }

    /// [`Mesh::try_new`] over `u32` indices.
    ///
    /// ```
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// assert!(Mesh::try_new_u32(&v, &[[0, 1, 2]]).is_ok());
    /// assert!(Mesh::try_new_u32(&v, &[[0, 1, u32::MAX]]).is_err());
    /// ```
    pub const fn try_new_u32(
        vertices: &'a [Vec3<S>],
        indices: &'a [[u32; 3]],
    ) -> Result<Self, IndexOutOfRange> {
        match first_out_of_range!(indices, vertices.len()) {
            Some(bad) => Err(bad),
            None => Ok(Self::new_u32(vertices, indices)),
        }
    }

    /// The vertices, as given.
    ///
    /// ```
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// assert_eq!(Mesh::new(&v, &[[0, 1, 2]]).vertices(), v);
    /// ```
    #[must_use]
    pub const fn vertices(&self) -> &'a [Vec3<S>] {
        self.vertices
    }

    /// The same mesh with another culling mode.
    #[must_use]
    pub const fn with_culling(self, culling: Culling) -> Self {
        Self { culling, ..self }
    }

    /// The number of triangles.
    #[must_use]
    pub const fn len(&self) -> usize {
        self.indices.len()
    }

    /// `true` if the mesh has no triangles.
    #[must_use]
    pub const fn is_empty(&self) -> bool {
        self.indices.len() == 0
    }
}

/// The mesh's size and culling, not its contents.
#[cfg(feature = "defmt")]
impl<S> defmt::Format for Mesh<'_, S> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(
            f,
            "Mesh {{ vertices: {}, triangles: {}, culling: {} }}",
            self.vertices.len(),
            self.indices.len(),
            self.culling
        )
    }
}

impl<S: Scalar> Mesh<'_, S> {
    /// Triangle `i`, or `None` past the last.
    #[inline]
    #[must_use]
    pub fn triangle(&self, i: usize) -> Option<Triangle<S>> {
        let [a, b, c] = self.indices.get(i)?;
        let v = |k: usize| self.vertices.get(k).copied();
        Some(Triangle::new(v(a)?, v(b)?, v(c)?).with_culling(self.culling))
    }

    fn triangles(&self) -> impl Iterator<Item = Triangle<S>> + '_ {
        (0..self.len()).filter_map(|i| self.triangle(i))
    }

    /// Every hit in `interval` with the index of its triangle, in index order. A ray through
    /// an edge or a vertex the triangles share is reported once, by one triangle (the
    /// watertight test's tie rule); one that only touches the surface there, by an even number.
    ///
    /// ```
    /// use isect::scene::Mesh;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// // Two parallel squares, one triangle each side of the diagonal.
    /// let v = [-1.0, 1.0].map(|z| [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(x, y)| Vec3::new(x, y, z)));
    /// let vertices = [v[0], v[1]].concat();
    /// let mesh = Mesh::try_new(&vertices, &[[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]]).unwrap();
    /// // Down through both diagonals: one triangle of each square.
    /// let ray = Ray::new(Vec3::new(0.5f32, 0.5, 2.0), Vec3::new(0.0, 0.0, -1.0));
    /// let mut t = Vec::new();
    /// mesh.for_each_hit(&ray, Interval::FORWARD, |hit, _| t.push(hit.t));
    /// t.sort_by(f32::total_cmp);
    /// assert_eq!(t, [1.0, 3.0]);
    /// assert_eq!(mesh.hit_count(&ray, Interval::FORWARD), 2);
    /// ```
    pub fn for_each_hit(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        mut visit: impl FnMut(Hit<S>, usize),
    ) {
        let Some(prepared) = WatertightRay::prepare(ray) else {
            return;
        };
        for (i, tri) in self.triangles().enumerate() {
            if let Some(hit) = prepared.closest_hit(&tri, interval) {
                visit(hit, i);
            }
        }
    }

    /// The nearest `N` hits in `interval` with their triangles' indices, sorted by `t` (on
    /// equal `t`, by index), into `hits` (cleared first). Returns how many hits there were in
    /// all: more than `N` says that the farthest were left out, which a query from the last
    /// one's `t` on finds.
    ///
    /// ```
    /// use isect::scene::Mesh;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// // Three parallel triangles.
    /// let v = [3.0, 1.0, 2.0].map(|z| [(0.0f32, 0.0), (1.0, 0.0), (0.0, 1.0)].map(|(x, y)| Vec3::new(x, y, -z)));
    /// let vertices = v.concat();
    /// let mesh = Mesh::try_new(&vertices, &[[0, 1, 2], [3, 4, 5], [6, 7, 8]]).unwrap();
    /// let ray = Ray::new(Vec3::new(0.25, 0.25, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let mut hits = heapless::Vec::<_, 2>::new();
    /// assert_eq!(mesh.all_hits(&ray, Interval::FORWARD, &mut hits), 3);
    /// let found: Vec<_> = hits.iter().map(|(hit, i)| (hit.t, *i)).collect();
    /// assert_eq!(found, [(1.0, 1), (2.0, 2)]);
    /// ```
    #[cfg(feature = "heapless")]
    pub fn all_hits<const N: usize>(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        hits: &mut heapless::Vec<(Hit<S>, usize), N>,
    ) -> usize {
        nearest_hits(hits, |visit| self.for_each_hit(ray, interval, visit))
    }

    /// The number of hits in `interval`, counted as [`Mesh::for_each_hit`] reports them,
    /// without building them (no division).
    ///
    /// ```
    /// use isect::scene::Mesh;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// // A square of four triangles around its centre.
    /// let v = [(0.0f32, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.5, 0.5)].map(|(x, y)| Vec3::new(x, y, 0.0));
    /// let square = Mesh::try_new(&v, &[[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]]).unwrap();
    /// // Exactly through the shared centre, along the shared edges, inside: once each.
    /// for (x, y) in [(0.5, 0.5), (0.25, 0.25), (0.75, 0.75), (0.5, 0.25)] {
    ///     let ray = Ray::new(Vec3::new(x, y, 1.0), Vec3::new(0.0, 0.0, -1.0));
    ///     assert_eq!(square.hit_count(&ray, Interval::FORWARD), 1);
    /// }
    /// ```
    #[must_use]
    pub fn hit_count(&self, ray: &Ray<S>, interval: Interval<S>) -> usize {
        WatertightRay::prepare(ray).map_or(0, |prepared| {
            self.triangles()
                .filter(|tri| prepared.any_hit(tri, interval))
                .count()
        })
    }

    /// Whether `point` is inside the mesh, by the parity of the crossings of the ray from it
    /// along `+x` at exact `t ≥ 0` (as [`Mesh::hit_count`] counts them, save that a crossing
    /// whose `t` only rounds to zero is left out). The mesh must be closed (every edge shared
    /// by two triangles, as a watertight solid's is); its winding does not matter. Exact in
    /// fixed point within [`Scalar::DOMAIN`], a point on the surface excepted, which may be
    /// either.
    /// Floats: exact for the mesh with its vertices rounded relative to `point` (the
    /// watertight test's frame), so right wherever `point` is farther than the rounding of
    /// those differences from the surface; `tests/contains.rs` measures how far.
    ///
    /// ```
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// // An octahedron, |x| + |y| + |z| ≤ 1.
    /// let v = [(1.0f32, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.0, -1.0)];
    /// let v = v.map(|(x, y, z)| Vec3::new(x, y, z));
    /// let faces = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
    /// let solid = Mesh::try_new(&v, &faces).unwrap();
    /// assert!(solid.contains(Vec3::new(0.1, 0.2, 0.3)));
    /// // Their rays leave exactly through a vertex and through an edge: counted once.
    /// assert!(solid.contains(Vec3::ZERO));
    /// assert!(solid.contains(Vec3::new(0.0, 0.25, 0.0)));
    /// // This one crosses two edges.
    /// assert!(!solid.contains(Vec3::new(-2.0, 0.5, 0.0)));
    /// assert!(!solid.contains(Vec3::new(0.0, 0.0, 2.0)));
    /// ```
    #[must_use]
    pub fn contains(&self, point: Vec3<S>) -> bool {
        WatertightRay::prepare(&probe(point)).is_some_and(|prepared| {
            self.triangles()
                .filter(|tri| crosses_ahead(&prepared, tri))
                .count()
                % 2
                == 1
        })
    }

    /// The closest hit in `interval` and the index of the triangle it is on. Each triangle
    /// crossed narrows the interval, and only the closest builds its full hit (weights and
    /// unit normal); on equal `t`, the earlier triangle.
    #[must_use]
    pub fn closest_hit_indexed(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<(Hit<S>, usize)> {
        WatertightRay::prepare(ray)?.closest_of(self.triangles().enumerate(), interval)
    }
}

/// The ray [`Mesh::contains`] and [`Bvh::contains`](crate::bvh::Bvh::contains) count
/// crossings along: from `point` along `+x`, whose shear is exact for floats.
#[inline]
pub(crate) fn probe<S: Scalar>(point: Vec3<S>) -> Ray<S> {
    Ray::new(point, Vec3::new(S::ONE, S::ZERO, S::ZERO))
}

/// Whether the ray [`probe`] crosses `tri` at an exact `t ≥ 0`: a crossing in `[0, ∞)` whose
/// exact `t` is not below zero (fixed point's interval test takes one half a step below).
#[inline]
pub(crate) fn crosses_ahead<S: Scalar>(prepared: &WatertightRay<S>, tri: &Triangle<S>) -> bool {
    prepared
        .resolved(tri, Interval::FORWARD)
        .is_some_and(|candidate| candidate.ahead())
}

/// `all_hits` over any walk that offers every hit to `visit`: `hits` cleared, then kept to the
/// nearest ([`keep_nearest`]); returns how many hits were offered.
#[cfg(feature = "heapless")]
pub(crate) fn nearest_hits<S: Scalar, const N: usize>(
    hits: &mut heapless::Vec<(Hit<S>, usize), N>,
    walk: impl FnOnce(&mut dyn FnMut(Hit<S>, usize)),
) -> usize {
    hits.clear();
    let mut count = 0;
    walk(&mut |hit, i| {
        count += 1;
        keep_nearest(hits, hit, i);
    });
    count
}

/// Keeps `hits` sorted by `t` (then by index) with the nearest of all offered: `hit` goes in
/// its place, and when `hits` is full the farthest is dropped (which may be `hit`). One pass:
/// the entry in hand swaps with each later one, so the farthest is in hand at the end.
#[cfg(feature = "heapless")]
fn keep_nearest<S: Scalar, const N: usize>(
    hits: &mut heapless::Vec<(Hit<S>, usize), N>,
    hit: Hit<S>,
    index: usize,
) {
    let later =
        |a: &(Hit<S>, usize), b: &(Hit<S>, usize)| a.0.t > b.0.t || (a.0.t == b.0.t && a.1 > b.1);
    let mut in_hand = (hit, index);
    for slot in hits.iter_mut() {
        if later(slot, &in_hand) {
            core::mem::swap(slot, &mut in_hand);
        }
    }
    // Full: the farthest of them all is dropped.
    let _ = hits.push(in_hand);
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
        WatertightRay::prepare(ray)
            .is_some_and(|p| self.triangles().any(|t| p.any_hit(&t, interval)))
    }
}
