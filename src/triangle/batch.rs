//! Batch queries: one ray against up to `N` triangles ([`TriangleBatch`]) and up to `N` rays
//! against one triangle ([`RayBatch`]), in structure-of-arrays form.
//!
//! # Method
//!
//! The [`Cramer`](super::Cramer) test, split in two passes. The first runs the test's whole rejection part
//! (orientation, culling, the determinant's precision, the interval, both edge tests) on every
//! lane without a branch, each value in its own array, so that the compiler turns the loop into
//! SIMD instructions for `f32` and `f64` (SSE2 on x86-64 gives four `f32` lanes, with no
//! `unsafe` and no target feature). The operations are those of the scalar test in the same
//! order, so a lane passes exactly when the scalar test would reach its acceptance step. The
//! second pass computes a passing lane's values again (scalar; storing every lane's values in
//! pass one slowed the `f64` misses by a third) and runs the scalar test's acceptance step on
//! them: the answers are the scalar test's answers, bit for bit, and a miss never divides.
//!
//! The structure-of-arrays layout follows Wald et al., "Interactive Rendering with Coherent Ray
//! Tracing" (*Computer Graphics Forum*, 2001), which tests four rays at once against one
//! triangle; here the lanes are either triangles or rays.
//!
//! # Exit order
//!
//! Pass one never exits; pass two is [`Cramer`](super::Cramer)'s order on each passing lane. [`TriangleBatch`]
//! reports the hit with the smallest `t` over all lanes, ties going to the lower index, exactly
//! the minimum of the scalar `closest_hit_with::<Cramer>` results.
//!
//! # Error bound
//!
//! [`Cramer`](super::Cramer)'s: the answers are identical (checked by `tests/robustness.rs` on 2,000,000
//! triangle–ray pairs per type in f32, f64 and Q16.16, a tenth of the vectors hostile). Speed: `cargo bench --bench
//! triangles`, reported in the README.
//!
//! Fixed-point types work too, with the same exact answers, but their wide arithmetic does not
//! vectorise and pass one does the work the scalar test skips: for them the scalar test is the
//! faster choice.

use super::common::{Candidate, closest_of};
use super::common::{Culling, Triangle};
use super::cramer::{self, Lane};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::vec3::Vec3;

/// Three coordinate arrays: lane `k` is the vector `(x[k], y[k], z[k])`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Lanes<T, const N: usize> {
    x: [T; N],
    y: [T; N],
    z: [T; N],
}

impl<T: Copy, const N: usize> Lanes<T, N> {
    const fn splat(value: T) -> Self {
        Self {
            x: [value; N],
            y: [value; N],
            z: [value; N],
        }
    }

    #[inline(always)]
    fn get(&self, k: usize) -> Vec3<T> {
        Vec3::new(self.x[k], self.y[k], self.z[k])
    }

    #[inline]
    fn set(&mut self, k: usize, v: Vec3<T>) {
        (self.x[k], self.y[k], self.z[k]) = (v.x, v.y, v.z);
    }
}

/// Up to `N` triangles in structure-of-arrays form, for one ray against all of them.
///
/// Each lane stores its triangle's vertices, edges and normal (15 values, 60 bytes in `f32`)
/// and its culling mode. `N = 8` or `16` suits `f32` on x86-64.
///
/// ```
/// use isect::triangle::{Triangle, TriangleBatch};
/// use isect::{Interval, Ray, Vec3};
///
/// let mut batch: TriangleBatch<f32, 8> = TriangleBatch::new();
/// for z in [-3.0, -1.0, -2.0] {
///     let tri = Triangle::new(
///         Vec3::new(-1.0, -1.0, z),
///         Vec3::new(1.0, -1.0, z),
///         Vec3::new(0.0, 1.0, z),
///     );
///     assert!(batch.push(tri).is_ok());
/// }
/// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
/// let (hit, index) = batch.closest_hit_indexed(&ray, Interval::FORWARD).unwrap();
/// assert_eq!((hit.t, index), (1.0, 1));
/// assert!(batch.any_hit(&ray, Interval::new(0.0, 1.5)));
/// assert!(!batch.any_hit(&ray, Interval::new(0.0, 0.5)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleBatch<S: Scalar, const N: usize> {
    v0: Lanes<S, N>,
    v1: Lanes<S, N>,
    v2: Lanes<S, N>,
    e1: Lanes<S::E1, N>,
    e2: Lanes<S::E1, N>,
    normal: Lanes<S::E2, N>,
    back_culled: [bool; N],
    len: usize,
}

impl<S: Scalar, const N: usize> Default for TriangleBatch<S, N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<S: Scalar, const N: usize> TriangleBatch<S, N> {
    /// An empty batch. Empty lanes are zero-area triangles, which pass one rejects.
    ///
    /// ```
    /// use isect::triangle::TriangleBatch;
    ///
    /// static EMPTY: TriangleBatch<f32, 8> = TriangleBatch::new();
    /// assert!(EMPTY.is_empty());
    /// ```
    pub const fn new() -> Self {
        Self {
            v0: Lanes::splat(S::ZERO),
            v1: Lanes::splat(S::ZERO),
            v2: Lanes::splat(S::ZERO),
            e1: Lanes::splat(S::E1::ZERO),
            e2: Lanes::splat(S::E1::ZERO),
            normal: Lanes::splat(S::E2::ZERO),
            back_culled: [false; N],
            len: 0,
        }
    }

    /// Appends `triangle`, or hands it back if the batch is full.
    ///
    /// ```
    /// use isect::triangle::{Triangle, TriangleBatch};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let mut batch: TriangleBatch<f32, 1> = TriangleBatch::new();
    /// assert_eq!(batch.push(tri), Ok(()));
    /// assert_eq!(batch.push(tri), Err(tri));
    /// ```
    pub fn push(&mut self, triangle: Triangle<S>) -> Result<(), Triangle<S>> {
        let k = self.len;
        // `>=`, not `==`: it proves `k < N` to the compiler, so the stores below carry no
        // bounds check (and no reachable panic).
        if k >= N {
            return Err(triangle);
        }
        // A triangle outside the domain keeps zero edges, which pass one rejects.
        let (mut e1, mut e2) = (Vec3::ZERO, Vec3::ZERO);
        if triangle.v0.in_domain() & triangle.v1.in_domain() & triangle.v2.in_domain() {
            let v0 = triangle.v0.exact();
            (e1, e2) = (triangle.v1.exact() - v0, triangle.v2.exact() - v0);
        }
        self.v0.set(k, triangle.v0);
        self.v1.set(k, triangle.v1);
        self.v2.set(k, triangle.v2);
        self.e1.set(k, e1);
        self.e2.set(k, e2);
        self.normal.set(k, e1.cross(e2));
        self.back_culled[k] = triangle.culling == Culling::Back;
        self.len = k + 1;
        Ok(())
    }

    /// The number of triangles.
    ///
    /// ```
    /// use isect::triangle::{Triangle, TriangleBatch};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let mut batch: TriangleBatch<f32, 4> = TriangleBatch::new();
    /// batch.push(tri).unwrap();
    /// assert_eq!(batch.len(), 1);
    /// ```
    pub const fn len(&self) -> usize {
        self.len
    }

    /// `true` if there are no triangles.
    ///
    /// ```
    /// use isect::triangle::{Triangle, TriangleBatch};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let mut batch: TriangleBatch<f32, 4> = TriangleBatch::new();
    /// assert!(batch.is_empty());
    /// batch.push(tri).unwrap();
    /// assert!(!batch.is_empty());
    /// ```
    pub const fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Triangle `index`, as pushed.
    ///
    /// ```
    /// use isect::triangle::{Triangle, TriangleBatch};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let mut batch: TriangleBatch<f32, 4> = TriangleBatch::new();
    /// batch.push(tri).unwrap();
    /// assert_eq!(batch.get(0), Some(tri));
    /// assert_eq!(batch.get(1), None);
    /// ```
    pub fn get(&self, index: usize) -> Option<Triangle<S>> {
        // `index < N` too: `len ≤ N` is an invariant the compiler cannot see.
        (index < self.len && index < N).then(|| {
            let culling = if self.back_culled[index] {
                Culling::Back
            } else {
                Culling::Off
            };
            Triangle::new(self.v0.get(index), self.v1.get(index), self.v2.get(index))
                .with_culling(culling)
        })
    }

    /// Pass one: lane `k` set if it may hit.
    #[inline(always)]
    fn candidates(&self, ray: &Ray<S>, interval: Interval<S>) -> [bool; N] {
        let mut pass = [false; N];
        if !ray.admitted(interval) {
            return pass;
        }
        let (o, d) = (ray.origin.exact(), ray.direction.exact());
        for (k, lane) in pass.iter_mut().enumerate() {
            *lane = self.lane(k, o, d, interval).passes;
        }
        pass
    }

    /// Lane `k`'s [`Lane`] for the ray `o + tD`: in pass one for every lane, in pass two again
    /// for a lane that passed (recomputing beats storing every lane's values in pass one,
    /// which slowed the `f64` misses by a third).
    #[inline(always)]
    fn lane(&self, k: usize, o: Vec3<S::E1>, d: Vec3<S::E1>, interval: Interval<S>) -> Lane<S> {
        // A lane outside the domain has zero edges; any in-domain `v0` keeps `s` in range.
        let v0 = self.v0.get(k);
        let v0 = if v0.in_domain() { v0.exact() } else { o };
        cramer::lane(
            self.normal.get(k),
            self.e1.get(k),
            self.e2.get(k),
            o - v0,
            d,
            self.back_culled[k],
            interval,
        )
    }

    /// Pass two on lane `k`, which passed pass one: [`Lane::accept`].
    #[inline(always)]
    fn accept(&self, k: usize, ray: &Ray<S>, interval: Interval<S>) -> Option<Candidate<S>> {
        let tri = self.get(k)?;
        let (o, d) = (ray.origin.exact(), ray.direction.exact());
        self.lane(k, o, d, interval)
            .accept(&tri, self.normal.get(k), ray, interval)
    }

    /// The closest hit in `interval` and the index of its triangle (as
    /// [`Mesh::closest_hit_indexed`](crate::scene::Mesh::closest_hit_indexed)); ties go to the
    /// lower index. The same answer as the smallest `t` of each triangle's
    /// `closest_hit_with::<Cramer>`, but only the closest builds its full hit.
    ///
    /// ```
    /// use isect::triangle::{Triangle, TriangleBatch};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let mut batch: TriangleBatch<f32, 4> = TriangleBatch::new();
    /// batch.push(tri).unwrap();
    /// let ray = Ray::new(Vec3::new(0.2, 0.2, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let (hit, index) = batch.closest_hit_indexed(&ray, Interval::FORWARD).unwrap();
    /// assert_eq!((hit.t, index), (1.0, 0));
    /// ```
    #[must_use]
    pub fn closest_hit_indexed(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<(Hit<S>, usize)> {
        let pass = self.candidates(ray, interval);
        let lanes = (0..N)
            .filter(|&k| pass[k])
            .filter_map(|k| Some((k, self.get(k)?)));
        let accept = |k, _: &Triangle<S>, interval| self.accept(k, ray, interval);
        closest_of(lanes, ray, interval, accept)
    }

    /// Whether any triangle is hit in `interval`: the same answer as any triangle's
    /// `any_hit_with::<Cramer>`.
    ///
    /// ```
    /// use isect::triangle::{Triangle, TriangleBatch};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let mut batch: TriangleBatch<f32, 4> = TriangleBatch::new();
    /// batch.push(tri).unwrap();
    /// let ray = Ray::new(Vec3::new(0.2, 0.2, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// assert!(batch.any_hit(&ray, Interval::FORWARD));
    /// assert!(!batch.any_hit(&ray, Interval::new(0.0, 0.5)));
    /// ```
    #[must_use]
    pub fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        let pass = self.candidates(ray, interval);
        if S::EXACT_HITS {
            // The pass is Cramer's exact decision, and in fixed point a decided crossing is a
            // hit: nothing to confirm.
            return pass.contains(&true);
        }
        (0..N).any(|k| pass[k] && self.accept(k, ray, interval).is_some())
    }
}

/// A triangle as [`RayBatch`] tests it: `v0`, its edges and their cross product, in the exact
/// arithmetic.
#[derive(Clone, Copy)]
struct Edges<S: Scalar> {
    v0: Vec3<S::E1>,
    e1: Vec3<S::E1>,
    e2: Vec3<S::E1>,
    n: Vec3<S::E2>,
    back_culled: bool,
}

impl<S: Scalar> Edges<S> {
    /// A triangle that nothing hits.
    const NONE: Self = Self {
        v0: Vec3::ZERO,
        e1: Vec3::ZERO,
        e2: Vec3::ZERO,
        n: Vec3::ZERO,
        back_culled: false,
    };

    /// `triangle`'s, or `None` if a vertex is outside the domain.
    #[inline(always)]
    fn of(triangle: &Triangle<S>) -> Option<Self> {
        let inside = triangle.v0.in_domain() & triangle.v1.in_domain() & triangle.v2.in_domain();
        inside.then(|| {
            let v0 = triangle.v0.exact();
            let (e1, e2) = (triangle.v1.exact() - v0, triangle.v2.exact() - v0);
            Self {
                v0,
                e1,
                e2,
                n: e1.cross(e2),
                back_culled: triangle.culling == Culling::Back,
            }
        })
    }
}

/// Up to `N` rays in structure-of-arrays form, for all of them against one triangle.
///
/// ```
/// use isect::triangle::{RayBatch, Triangle};
/// use isect::{Interval, Ray, Vec3};
///
/// let tri = Triangle::new(
///     Vec3::new(-1.0f32, -1.0, -2.0),
///     Vec3::new(1.0, -1.0, -2.0),
///     Vec3::new(0.0, 1.0, -2.0),
/// );
/// let mut rays: RayBatch<f32, 4> = RayBatch::new();
/// for x in [0.0, 5.0] {
///     rays.push(Ray::new(Vec3::new(x, 0.0, 0.0), Vec3::new(0.0, 0.0, -1.0))).unwrap();
/// }
/// assert_eq!(rays.any_hits(&tri, Interval::FORWARD), [true, false, false, false]);
/// let hits = rays.closest_hits(&tri, Interval::FORWARD);
/// assert_eq!(hits[0].unwrap().t, 2.0);
/// assert!(hits[1].is_none());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayBatch<S: Scalar, const N: usize> {
    origin: Lanes<S, N>,
    direction: Lanes<S, N>,
    len: usize,
}

impl<S: Scalar, const N: usize> Default for RayBatch<S, N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<S: Scalar, const N: usize> RayBatch<S, N> {
    /// An empty batch. Empty lanes hold zero directions, which pass one rejects.
    ///
    /// ```
    /// use isect::triangle::{RayBatch, Triangle};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let down = Ray::new(Vec3::new(0.2, 0.2, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let rays: RayBatch<f32, 4> = RayBatch::new();
    /// assert_eq!(rays.any_hits(&tri, Interval::FORWARD), [false; 4]);
    /// ```
    pub const fn new() -> Self {
        Self {
            origin: Lanes::splat(S::ZERO),
            direction: Lanes::splat(S::ZERO),
            len: 0,
        }
    }

    /// Appends `ray`, or hands it back if the batch is full.
    ///
    /// ```
    /// use isect::triangle::{RayBatch, Triangle};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let down = Ray::new(Vec3::new(0.2, 0.2, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let mut rays: RayBatch<f32, 1> = RayBatch::new();
    /// assert_eq!(rays.push(down), Ok(()));
    /// assert_eq!(rays.push(down), Err(down));
    /// ```
    pub fn push(&mut self, ray: Ray<S>) -> Result<(), Ray<S>> {
        let k = self.len;
        if k >= N {
            return Err(ray);
        }
        self.origin.set(k, ray.origin);
        self.direction.set(k, ray.direction);
        self.len = k + 1;
        Ok(())
    }

    /// The number of rays.
    ///
    /// ```
    /// use isect::triangle::{RayBatch, Triangle};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let down = Ray::new(Vec3::new(0.2, 0.2, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let mut rays: RayBatch<f32, 4> = RayBatch::new();
    /// rays.push(down).unwrap();
    /// assert_eq!(rays.len(), 1);
    /// ```
    pub const fn len(&self) -> usize {
        self.len
    }

    /// `true` if there are no rays.
    ///
    /// ```
    /// use isect::triangle::{RayBatch, Triangle};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let down = Ray::new(Vec3::new(0.2, 0.2, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let mut rays: RayBatch<f32, 4> = RayBatch::new();
    /// assert!(rays.is_empty());
    /// rays.push(down).unwrap();
    /// assert!(!rays.is_empty());
    /// ```
    pub const fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Ray `index`, as pushed.
    ///
    /// ```
    /// use isect::triangle::{RayBatch, Triangle};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let down = Ray::new(Vec3::new(0.2, 0.2, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let mut rays: RayBatch<f32, 4> = RayBatch::new();
    /// rays.push(down).unwrap();
    /// assert_eq!(rays.get(0), Some(down));
    /// assert_eq!(rays.get(1), None);
    /// ```
    pub fn get(&self, index: usize) -> Option<Ray<S>> {
        (index < self.len && index < N)
            .then(|| Ray::new(self.origin.get(index), self.direction.get(index)))
    }

    /// Pass one against `triangle`.
    /// Pass one: lane `k` set if it may hit `triangle`, whose [`Edges`] it returns.
    #[inline(always)]
    fn candidates(&self, triangle: &Triangle<S>, interval: Interval<S>) -> ([bool; N], Edges<S>) {
        let mut pass = [false; N];
        let edges = Edges::of(triangle);
        let admitted = edges.is_some() & interval.min.in_range() & interval.max.in_range();
        let Some(edges) = edges.filter(|_| admitted) else {
            return (pass, Edges::NONE);
        };
        for (k, lane) in pass.iter_mut().enumerate() {
            *lane = self.lane(k, &edges, interval).passes;
        }
        (pass, edges)
    }

    /// Lane `k`'s [`Lane`] on the triangle with `edges` (see [`TriangleBatch::lane`]).
    #[inline(always)]
    fn lane(&self, k: usize, edges: &Edges<S>, interval: Interval<S>) -> Lane<S> {
        // A ray outside the domain becomes a zero direction from `v0`, which pass one rejects.
        let (o, d) = (self.origin.get(k), self.direction.get(k));
        let (s, d) = if o.in_domain() & d.in_domain() {
            (o.exact() - edges.v0, d.exact())
        } else {
            (Vec3::ZERO, Vec3::ZERO)
        };
        let Edges { e1, e2, n, .. } = *edges;
        cramer::lane(n, e1, e2, s, d, edges.back_culled, interval)
    }

    /// Pass two on lane `k`, which passed pass one: [`Lane::accept`].
    #[inline(always)]
    fn accept(
        &self,
        k: usize,
        triangle: &Triangle<S>,
        edges: &Edges<S>,
        interval: Interval<S>,
    ) -> Option<(Ray<S>, Candidate<S>)> {
        let ray = self.get(k)?;
        let lane = self.lane(k, edges, interval);
        Some((ray, lane.accept(triangle, edges.n, &ray, interval)?))
    }

    /// Each ray's closest hit on `triangle` in `interval` (`None` past [`len`](Self::len)):
    /// the same answers as `triangle.closest_hit_with::<Cramer>` ray by ray.
    ///
    /// ```
    /// use isect::triangle::{RayBatch, Triangle};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let down = Ray::new(Vec3::new(0.2, 0.2, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let mut rays: RayBatch<f32, 2> = RayBatch::new();
    /// rays.push(down).unwrap();
    /// let hits = rays.closest_hits(&tri, Interval::FORWARD);
    /// assert_eq!(hits[0].unwrap().t, 1.0);
    /// assert_eq!(hits[1], None);
    /// ```
    #[must_use]
    pub fn closest_hits(
        &self,
        triangle: &Triangle<S>,
        interval: Interval<S>,
    ) -> [Option<Hit<S>>; N] {
        let (pass, edges) = self.candidates(triangle, interval);
        let mut hits = [None; N];
        // Zipped, not indexed: the compiler proves no index out of bounds, so no panic.
        for (k, (hit, passed)) in hits.iter_mut().zip(pass).enumerate() {
            if passed {
                *hit = self
                    .accept(k, triangle, &edges, interval)
                    .and_then(|(ray, candidate)| candidate.into_hit(&ray));
            }
        }
        hits
    }

    /// Whether each ray hits `triangle` in `interval` (`false` past [`len`](Self::len)): the
    /// same answers as `triangle.any_hit_with::<Cramer>` ray by ray.
    ///
    /// ```
    /// use isect::triangle::{RayBatch, Triangle};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0));
    /// let down = Ray::new(Vec3::new(0.2, 0.2, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let mut rays: RayBatch<f32, 2> = RayBatch::new();
    /// rays.push(down).unwrap();
    /// rays.push(Ray::new(Vec3::new(5.0, 5.0, 0.0), Vec3::new(0.0, 0.0, -1.0))).unwrap();
    /// assert_eq!(rays.any_hits(&tri, Interval::FORWARD), [true, false]);
    /// ```
    #[must_use]
    pub fn any_hits(&self, triangle: &Triangle<S>, interval: Interval<S>) -> [bool; N] {
        let (pass, edges) = self.candidates(triangle, interval);
        if S::EXACT_HITS {
            // As in `TriangleBatch::any_hit`: the pass decides.
            return core::array::from_fn(|k| pass[k] && k < self.len);
        }
        core::array::from_fn(|k| pass[k] && self.accept(k, triangle, &edges, interval).is_some())
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;

    fn unit() -> Triangle<f64> {
        Triangle::new(
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        )
    }

    fn down(x: f64, y: f64) -> Ray<f64> {
        Ray::new(Vec3::new(x, y, 1.0), Vec3::new(0.0, 0.0, -1.0))
    }

    #[test]
    fn a_full_batch_hands_the_triangle_back() {
        let mut batch: TriangleBatch<f64, 2> = TriangleBatch::new();
        assert!(batch.is_empty());
        assert!(batch.push(unit()).is_ok());
        assert!(batch.push(unit().with_culling(Culling::Back)).is_ok());
        let third = unit();
        assert_eq!(batch.push(third), Err(third));
        assert_eq!(batch.len(), 2);
        assert_eq!(batch.get(1), Some(unit().with_culling(Culling::Back)));
        assert_eq!(batch.get(2), None);
        let mut rays: RayBatch<f64, 1> = RayBatch::new();
        assert!(rays.push(down(0.0, 0.0)).is_ok());
        assert_eq!(rays.push(down(1.0, 1.0)), Err(down(1.0, 1.0)));
        assert_eq!(rays.get(0), Some(down(0.0, 0.0)));
    }

    #[test]
    fn empty_lanes_never_hit() {
        let batch: TriangleBatch<f32, 4> = TriangleBatch::new();
        let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(batch.closest_hit_indexed(&ray, Interval::FORWARD), None);
        assert!(!batch.any_hit(&ray, Interval::FORWARD));
        let rays: RayBatch<f32, 4> = RayBatch::new();
        let tri = Triangle::new(
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        );
        assert_eq!(rays.any_hits(&tri, Interval::FORWARD), [false; 4]);
    }

    #[test]
    fn edges_culling_and_interval_ends_follow_the_scalar_test() {
        let mut batch: TriangleBatch<f64, 4> = TriangleBatch::new();
        batch.push(unit().with_culling(Culling::Back)).unwrap();
        // An edge and a vertex count, as in the scalar test.
        for (x, y) in [(0.5, 0.0), (0.0, 0.0), (0.5, 0.5)] {
            assert_eq!(
                batch
                    .closest_hit_indexed(&down(x, y), Interval::FORWARD)
                    .unwrap()
                    .1,
                0
            );
        }
        // From below the culled triangle misses.
        let up = Ray::new(Vec3::new(0.2, 0.2, -1.0), Vec3::new(0.0, 0.0, 1.0));
        assert!(!batch.any_hit(&up, Interval::FORWARD));
        // The interval is closed.
        assert!(batch.any_hit(&down(0.2, 0.2), Interval::new(1.0, 1.0)));
        assert!(!batch.any_hit(&down(0.2, 0.2), Interval::new(0.0, 0.999)));
    }

    #[test]
    fn ties_go_to_the_lower_index() {
        let mut batch: TriangleBatch<f64, 4> = TriangleBatch::new();
        for _ in 0..3 {
            batch.push(unit()).unwrap();
        }
        assert_eq!(
            batch
                .closest_hit_indexed(&down(0.1, 0.1), Interval::FORWARD)
                .unwrap()
                .1,
            0
        );
    }

    #[test]
    fn bad_input_misses() {
        let mut batch: TriangleBatch<f32, 2> = TriangleBatch::new();
        let nan = Vec3::new(f32::NAN, 0.0, 0.0);
        batch
            .push(Triangle::new(
                nan,
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ))
            .unwrap();
        let ray = Ray::new(Vec3::new(0.2, 0.2, 1.0), Vec3::new(0.0, 0.0, -1.0));
        assert!(!batch.any_hit(&ray, Interval::FORWARD));
        let flat = Vec3::new(1.0, 1.0, 0.0);
        batch
            .push(Triangle::new(Vec3::ZERO, flat, flat * 2.0))
            .unwrap();
        assert!(!batch.any_hit(&ray, Interval::FORWARD));
        for bad in [Vec3::ZERO, Vec3::new(f32::INFINITY, 0.0, -1.0)] {
            assert!(!batch.any_hit(&Ray::new(ray.origin, bad), Interval::FORWARD));
        }
    }
}
