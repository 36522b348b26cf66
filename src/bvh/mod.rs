//! A bounding volume hierarchy over a [`Mesh`]'s triangles, built without allocation into
//! buffers the caller owns (or `static`s), traversed without recursion.
//!
//! # Method
//!
//! A binary tree of [`Aabb`]s ([`build`](mod@build): binned SAH, then halves below a depth, so
//! that no tree is deeper than [`MAX_DEPTH`]). A query walks it depth first with an
//! explicit stack of `MAX_DEPTH + 1` entries: a node's two children are slab-tested when it is
//! reached and stacked with where the ray enters them, the nearer on top; a node the ray
//! enters past the interval, which shrinks to the closest hit found so far, is dropped when it
//! comes off the stack (T. Kay and J. Kajiya, 1986; the slab test and its rounding in
//! [`aabb`](crate::aabb)). The triangles are tested by the watertight test with one prepared
//! ray per query, as [`Mesh`] tests them. [`SceneBvh`] builds and walks the same tree over a
//! scene's objects.
//!
//! # Exit order
//!
//! A query starts with the ray's preparation (its shear and inverse direction): a ray the
//! watertight test cannot prepare (zero or non-finite direction) misses at once. Then per
//! node the slab test, and per triangle the watertight test's own order; `any_hit` returns at
//! the first accepted triangle.
//!
//! # Guarantee
//!
//! Fixed point's tests are exact, and so is its answer: the one [`Mesh`] gives by testing
//! every triangle. Ties go to the lower index here as there; the boxes are tested on the
//! interval one step wider at each end ([`Bvh`]'s `box_interval`), because the watertight test
//! accepts a `t` that rounds into the interval; the interval narrows to one step above the
//! best `t`, so that the order of the walk does not matter.
//!
//! In floats the answer is `Mesh`'s wherever the watertight test accepts only rays that meet
//! a triangle's box grown by the padding, and reports a `t` no further outside the box's
//! slabs than the slab test's widening. The boxes are padded by `16ε·(M + |O|)` (`M` the
//! largest coordinate of the mesh's box, `|O|` the ray origin's): above the test's rounding
//! of the vertices relative to the origin, about `3ε·|v − O|`, by a rounding argument. A
//! near-degenerate sliver's reported `t` can be off by more than the widening, and then the
//! two answers may differ: only inside the kernel's band, where either answer is allowed.
//! `tests/bvh.rs` compares with `Mesh` (slivers, closed meshes, grazing rays, intervals that
//! end exactly at the hit, scales from subnormal to near the top of each type's range) and
//! prints its counts: no difference outside the band. It finds none without the padding
//! either, so the padding's need is argued, not yet demonstrated.
//!
//! # Size
//!
//! `2n − 1` nodes for `n` triangles at most ([`Bvh::nodes_needed`]), each a box and two
//! `u32` (32 bytes in `f32`), and `n` `u32` triangle indices.

pub mod build;
mod objects;

pub use objects::SceneBvh;

use crate::aabb::{Aabb, SlabRay};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::scene::Mesh;
use crate::shape::Shape;
use crate::triangle::WatertightRay;

/// The deepest a tree goes (the builder enforces it), and so the traversal stack's size.
pub const MAX_DEPTH: usize = 64;

/// A node: its box and either two children or a range of triangles.
///
/// ```
/// use isect::bvh::Node;
///
/// assert_eq!(core::mem::size_of::<Node<f32>>(), 32);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Node<S> {
    /// The box of every triangle below it.
    pub bounds: Aabb<S>,
    /// An inner node's first child (the second follows it), or a leaf's first entry in the
    /// triangle order.
    pub first: u32,
    /// A leaf's number of triangles (at least one); zero for an inner node.
    pub count: u32,
}

impl<S: Scalar> Node<S> {
    /// A node with no box yet, for filling buffers (`[Node::EMPTY; N]`).
    ///
    /// ```
    /// use isect::bvh::Node;
    ///
    /// static mut NODES: [Node<f32>; 7] = [Node::EMPTY; 7];
    /// ```
    pub const EMPTY: Self = Self {
        bounds: Aabb::new(crate::vec3::Vec3::ZERO, crate::vec3::Vec3::ZERO),
        first: 0,
        count: 0,
    };

    fn leaf(first: u32, count: u32) -> Self {
        Self {
            bounds: Aabb::empty(),
            first,
            count,
        }
    }

    fn inner(first: u32) -> Self {
        Self {
            bounds: Aabb::empty(),
            first,
            count: 0,
        }
    }
}

/// Why a [`Bvh`] could not be built.
///
/// ```
/// use isect::bvh::{BuildError, Bvh, Node};
/// use isect::scene::Mesh;
/// use isect::Vec3;
///
/// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
/// let mesh = Mesh::try_new(&v, &[[0, 1, 2]]).unwrap();
/// let mut nodes = [Node::EMPTY; 1];
/// assert_eq!(Bvh::build(mesh, &mut nodes, &mut []).err(), Some(BuildError::TooShortOrder));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum BuildError {
    /// The node buffer holds fewer than [`Bvh::nodes_needed`] nodes.
    TooFewNodes,
    /// The order buffer holds fewer entries than the mesh has triangles.
    TooShortOrder,
    /// More triangles than a `u32` counts.
    TooManyTriangles,
}

/// A mesh with its hierarchy: the mesh, the nodes (root first) and the triangle order the
/// leaves index.
///
/// ```
/// use isect::bvh::{Bvh, Node};
/// use isect::scene::Mesh;
/// use isect::{Interval, Ray, Vec3};
///
/// // A strip of 8 triangles along x.
/// let vertices: Vec<Vec3<f32>> = (0..10)
///     .map(|i| Vec3::new((i / 2) as f32, (i % 2) as f32, -2.0))
///     .collect();
/// let indices: Vec<[u16; 3]> = (0..8).map(|i| [i, i + 1, i + 2]).collect();
/// let mesh = Mesh::try_new(&vertices, &indices).unwrap();
/// let mut nodes = [Node::EMPTY; Bvh::<f32>::nodes_needed(8)];
/// let mut order = [0u32; 8];
/// let bvh = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
/// let ray = Ray::new(Vec3::new(2.25, 0.5, 0.0), Vec3::new(0.0, 0.0, -1.0));
/// let (hit, triangle) = bvh.closest_hit_indexed(&ray, Interval::FORWARD).unwrap();
/// assert_eq!(hit.t, 2.0);
/// assert_eq!(Some((hit, triangle)), mesh.closest_hit_indexed(&ray, Interval::FORWARD));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Bvh<'a, S> {
    mesh: Mesh<'a, S>,
    nodes: &'a [Node<S>],
    order: &'a [u32],
}

impl<'a, S: Scalar> Bvh<'a, S> {
    /// The nodes a tree over `triangles` triangles may need: `2·triangles − 1` (one for none).
    ///
    /// ```
    /// use isect::bvh::Bvh;
    ///
    /// assert_eq!(Bvh::<f32>::nodes_needed(1000), 1999);
    /// ```
    #[must_use]
    pub const fn nodes_needed(triangles: usize) -> usize {
        if triangles == 0 { 1 } else { 2 * triangles - 1 }
    }

    /// Builds the hierarchy of `mesh` into `nodes` (at least [`Bvh::nodes_needed`]) and
    /// `order` (at least one entry per triangle). Deterministic: the same input gives the same
    /// tree on every target.
    ///
    /// ```
    /// use isect::bvh::{BuildError, Bvh, Node};
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// let mesh = Mesh::try_new(&v, &[[0, 1, 2]]).unwrap();
    /// let mut order = [0u32; 1];
    /// assert_eq!(Bvh::build(mesh, &mut [], &mut order).err(), Some(BuildError::TooFewNodes));
    /// ```
    pub fn build(
        mesh: Mesh<'a, S>,
        nodes: &'a mut [Node<S>],
        order: &'a mut [u32],
    ) -> Result<Self, BuildError> {
        let n = mesh.len();
        check_buffers::<S>(n, nodes.len(), order.len())?;
        for (i, slot) in order.iter_mut().enumerate().take(n) {
            *slot = i as u32;
        }
        let bounds = |t: u32| {
            mesh.triangle(t as usize)
                .map_or(Aabb::empty(), |t| t.bounding_box())
        };
        let used = build::build(n, bounds, nodes, order);
        Ok(Self {
            mesh,
            nodes: nodes.get(..used).unwrap_or(&[]),
            order: order.get(..n).unwrap_or(&[]),
        })
    }

    /// A hierarchy built before (on the host, into `static`s, say): `nodes` and `order` as
    /// [`Bvh::build`] left them for `mesh`.
    ///
    /// ```
    /// use isect::bvh::{Bvh, Node};
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// let mesh = Mesh::try_new(&v, &[[0, 1, 2]]).unwrap();
    /// let (mut nodes, mut order) = ([Node::EMPTY; 1], [0u32; 1]);
    /// let built = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
    /// let again = Bvh::from_parts(mesh, built.nodes(), built.order());
    /// assert_eq!(again.nodes(), built.nodes());
    /// ```
    #[must_use]
    pub const fn from_parts(mesh: Mesh<'a, S>, nodes: &'a [Node<S>], order: &'a [u32]) -> Self {
        Self { mesh, nodes, order }
    }

    /// The nodes, root first.
    ///
    /// ```
    /// use isect::bvh::{Bvh, Node};
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// let mesh = Mesh::<f32>::try_new(&[], &[]).unwrap();
    /// let (mut nodes, mut order) = ([Node::EMPTY; 1], [0u32; 0]);
    /// assert!(Bvh::build(mesh, &mut nodes, &mut order).unwrap().nodes().is_empty());
    /// ```
    #[must_use]
    pub const fn nodes(&self) -> &'a [Node<S>] {
        self.nodes
    }

    /// The triangle order the leaves index.
    ///
    /// ```
    /// use isect::bvh::{Bvh, Node};
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// let mesh = Mesh::try_new(&v, &[[0, 1, 2]]).unwrap();
    /// let (mut nodes, mut order) = ([Node::EMPTY; 1], [7u32; 1]);
    /// assert_eq!(Bvh::build(mesh, &mut nodes, &mut order).unwrap().order(), [0]);
    /// ```
    #[must_use]
    pub const fn order(&self) -> &'a [u32] {
        self.order
    }

    /// The closest hit in `interval` and the index of its triangle in the mesh (on equal
    /// `t`, the lower index, as [`Mesh::closest_hit_indexed`]).
    ///
    /// ```
    /// use isect::bvh::{Bvh, Node};
    /// use isect::scene::Mesh;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0)];
    /// let mesh = Mesh::try_new(&v, &[[0, 1, 2]]).unwrap();
    /// let (mut nodes, mut order) = ([Node::EMPTY; 1], [0u32; 1]);
    /// let bvh = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
    /// let ray = Ray::new(Vec3::new(0.25, 0.25, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// assert_eq!(bvh.closest_hit_indexed(&ray, Interval::FORWARD).unwrap().1, 0);
    /// ```
    #[must_use]
    pub fn closest_hit_indexed(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<(Hit<S>, usize)> {
        let prepared = WatertightRay::prepare(ray)?;
        let slab = self.slab_ray(ray);
        let mut interval = interval;
        let mut best = None;
        self.walk(&slab, &mut interval, |tri, index, interval| {
            let Some(mut candidate) = prepared.resolved(&tri, *interval) else {
                return false;
            };
            let t = candidate.t(ray);
            // Nearer, or as near with a lower index: the mesh's answer, whatever the order.
            let better = match best {
                None => true,
                Some((_, b, best_t)) => t < best_t || (t == best_t && index < b),
            };
            if better {
                // Fixed point tests the exact `t` against the interval: a triangle whose `t`
                // rounds to this one's must still pass, one step above it.
                let step = S::EXACT_HITS && t < S::INFINITY;
                interval.max = if step { t + S::MIN_POSITIVE } else { t };
                best = Some((candidate, index, t));
            }
            false
        });
        let (candidate, index, _) = best?;
        Some((candidate.into_hit(ray)?, index))
    }

    /// Whether any triangle is hit in `interval`.
    ///
    /// ```
    /// use isect::bvh::{Bvh, Node};
    /// use isect::scene::Mesh;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0)];
    /// let mesh = Mesh::try_new(&v, &[[0, 1, 2]]).unwrap();
    /// let (mut nodes, mut order) = ([Node::EMPTY; 1], [0u32; 1]);
    /// let bvh = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
    /// let ray = Ray::new(Vec3::new(0.25, 0.25, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// assert!(bvh.any_hit(&ray, Interval::FORWARD));
    /// assert!(!bvh.any_hit(&ray, Interval::new(0.0, 0.5)));
    /// ```
    #[must_use]
    pub fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        let Some(prepared) = WatertightRay::prepare(ray) else {
            return false;
        };
        let mut interval = interval;
        let slab = self.slab_ray(ray);
        self.walk(&slab, &mut interval, |tri, _, interval| {
            prepared.resolved(&tri, *interval).is_some()
        })
    }

    /// Every hit in `interval` with the index of its triangle in the mesh, in the order the
    /// walk meets them (not sorted), each crossing once as [`Mesh::for_each_hit`] reports it.
    ///
    /// ```
    /// use isect::bvh::{Bvh, Node};
    /// use isect::scene::Mesh;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let v = [1.0, 2.0].map(|z| [(0.0f32, 0.0), (1.0, 0.0), (0.0, 1.0)].map(|(x, y)| Vec3::new(x, y, -z)));
    /// let vertices = v.concat();
    /// let mesh = Mesh::try_new(&vertices, &[[0, 1, 2], [3, 4, 5]]).unwrap();
    /// let (mut nodes, mut order) = ([Node::EMPTY; 3], [0u32; 2]);
    /// let bvh = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
    /// let ray = Ray::new(Vec3::new(0.25, 0.25, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let mut sum = 0.0;
    /// bvh.for_each_hit(&ray, Interval::FORWARD, |hit, _| sum += hit.t);
    /// assert_eq!(sum, 3.0);
    /// assert_eq!(bvh.hit_count(&ray, Interval::FORWARD), 2);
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
        let mut interval = interval;
        self.walk(
            &self.slab_ray(ray),
            &mut interval,
            |tri, index, interval| {
                if let Some(hit) = prepared.closest_hit(&tri, *interval) {
                    visit(hit, index);
                }
                false
            },
        );
    }

    /// The nearest `N` hits in `interval`, sorted by `t` (then index), into `hits`, and how
    /// many there were in all, as [`Mesh::all_hits`].
    ///
    /// ```
    /// use isect::bvh::{Bvh, Node};
    /// use isect::scene::Mesh;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let v = [2.0, 1.0].map(|z| [(0.0f32, 0.0), (1.0, 0.0), (0.0, 1.0)].map(|(x, y)| Vec3::new(x, y, -z)));
    /// let vertices = v.concat();
    /// let mesh = Mesh::try_new(&vertices, &[[0, 1, 2], [3, 4, 5]]).unwrap();
    /// let (mut nodes, mut order) = ([Node::EMPTY; 3], [0u32; 2]);
    /// let bvh = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
    /// let ray = Ray::new(Vec3::new(0.25, 0.25, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// let mut hits = heapless::Vec::<_, 4>::new();
    /// assert_eq!(bvh.all_hits(&ray, Interval::FORWARD, &mut hits), 2);
    /// assert_eq!((hits[0].0.t, hits[0].1, hits[1].0.t, hits[1].1), (1.0, 1, 2.0, 0));
    /// ```
    #[cfg(feature = "heapless")]
    pub fn all_hits<const N: usize>(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        hits: &mut heapless::Vec<(Hit<S>, usize), N>,
    ) -> usize {
        crate::scene::mesh::nearest_hits(hits, |visit| self.for_each_hit(ray, interval, visit))
    }

    /// The number of hits in `interval`, as [`Bvh::for_each_hit`] reports them, without
    /// building them.
    ///
    /// ```
    /// use isect::bvh::{Bvh, Node};
    /// use isect::scene::Mesh;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let v = [Vec3::new(0.0f32, 0.0, -1.0), Vec3::new(1.0, 0.0, -1.0), Vec3::new(0.0, 1.0, -1.0)];
    /// let mesh = Mesh::try_new(&v, &[[0, 1, 2]]).unwrap();
    /// let (mut nodes, mut order) = ([Node::EMPTY; 1], [0u32; 1]);
    /// let bvh = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
    /// let ray = Ray::new(Vec3::new(0.25, 0.25, 0.0), Vec3::new(0.0, 0.0, -1.0));
    /// assert_eq!(bvh.hit_count(&ray, Interval::FORWARD), 1);
    /// ```
    #[must_use]
    pub fn hit_count(&self, ray: &Ray<S>, interval: Interval<S>) -> usize {
        let Some(prepared) = WatertightRay::prepare(ray) else {
            return 0;
        };
        let mut count = 0;
        let mut interval = interval;
        self.walk(&self.slab_ray(ray), &mut interval, |tri, _, interval| {
            count += usize::from(prepared.resolved(&tri, *interval).is_some());
            false
        });
        count
    }

    /// Whether `point` is inside the (closed) mesh, as [`Mesh::contains`] decides it.
    ///
    /// ```
    /// use isect::bvh::{Bvh, Node};
    /// use isect::scene::Mesh;
    /// use isect::Vec3;
    ///
    /// let v = [(1.0f32, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.0, -1.0)];
    /// let v = v.map(|(x, y, z)| Vec3::new(x, y, z));
    /// let faces = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
    /// let mesh = Mesh::try_new(&v, &faces).unwrap();
    /// let (mut nodes, mut order) = ([Node::EMPTY; Bvh::<f32>::nodes_needed(8)], [0u32; 8]);
    /// let bvh = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
    /// assert!(bvh.contains(Vec3::ZERO));
    /// assert!(!bvh.contains(Vec3::new(-2.0, 0.5, 0.0)));
    /// ```
    #[must_use]
    pub fn contains(&self, point: crate::vec3::Vec3<S>) -> bool {
        let ray = crate::scene::mesh::probe(point);
        let Some(prepared) = WatertightRay::prepare(&ray) else {
            return false;
        };
        let mut odd = false;
        let mut interval = Interval::FORWARD;
        self.walk(&self.slab_ray(&ray), &mut interval, |tri, _, _| {
            odd ^= crate::scene::mesh::crosses_ahead(&prepared, &tri);
            false
        });
        odd
    }

    /// The ray prepared for this tree's boxes ([`slab_ray`]).
    fn slab_ray(&self, ray: &Ray<S>) -> SlabRay<S> {
        slab_ray(self.nodes, ray)
    }

    /// [`walk`] over the mesh's triangles: `visit(triangle, index, interval)`.
    #[inline]
    fn walk(
        &self,
        slab: &SlabRay<S>,
        interval: &mut Interval<S>,
        mut visit: impl FnMut(crate::triangle::Triangle<S>, usize, &mut Interval<S>) -> bool,
    ) -> bool {
        walk(self.nodes, self.order, slab, interval, |t, interval| {
            self.mesh
                .triangle(t as usize)
                .is_some_and(|tri| visit(tri, t as usize, interval))
        })
    }
}

/// Whether buffers of `nodes` nodes and `order` entries hold a tree over `n` primitives.
fn check_buffers<S: Scalar>(n: usize, nodes: usize, order: usize) -> Result<(), BuildError> {
    if n > u32::MAX as usize / 2 {
        Err(BuildError::TooManyTriangles)
    } else if nodes < Bvh::<S>::nodes_needed(n) {
        Err(BuildError::TooFewNodes)
    } else if order < n {
        Err(BuildError::TooShortOrder)
    } else {
        Ok(())
    }
}

/// The ray prepared for the boxes of the tree `nodes`: floats padded by `16ε·(M + |O|)`, where
/// the watertight test's rounding of the vertices relative to the origin stays (module docs,
/// *Guarantee*).
fn slab_ray<S: Scalar>(nodes: &[Node<S>], ray: &Ray<S>) -> SlabRay<S> {
    if S::EXACT_HITS {
        return SlabRay::new(ray);
    }
    let root = nodes.first().map_or(Aabb::empty(), |n| n.bounds);
    let reach = root.reach() + ray.origin.max_abs();
    // Scalar::widened moves `reach` up by 8ε·reach (and MIN_POSITIVE); the difference
    // is exact (Sterbenz), twice it the padding.
    let (_, up) = S::widened(reach, reach);
    SlabRay::padded(ray, (up - reach) + (up - reach))
}

/// The interval a node's box is tested on: in fixed point one step wider at each end
/// than the query's, since the watertight test accepts a triangle whose `t` rounds into
/// the interval while its exact `t`, which the exact slab test sees, lies up to half a step
/// outside (floats: the slab test's own widening covers their rounding).
#[inline(always)]
fn box_interval<S: Scalar>(interval: Interval<S>) -> Interval<S> {
    if !S::EXACT_HITS {
        return interval;
    }
    let step = S::MIN_POSITIVE;
    let min = if interval.min > -S::INFINITY {
        interval.min - step
    } else {
        interval.min
    };
    let max = if interval.max < S::INFINITY {
        interval.max + step
    } else {
        interval.max
    };
    Interval::new(min, max)
}

/// Depth first over the nodes of `nodes` the ray meets in `interval` (which `visit` may
/// shrink), nearer child first; `visit(primitive, interval)` for each primitive of a leaf
/// met (`order`'s entries), returning `true`, ends the walk (and the walk returns `true`). A node's children are tested when it is reached, and
/// stacked with where the ray enters them ([`Aabb::entry`]): one that the ray enters past
/// the end of the interval, as a nearer hit has shrunk it, is passed over unopened.
#[inline]
fn walk<S: Scalar>(
    nodes: &[Node<S>],
    order: &[u32],
    slab: &SlabRay<S>,
    interval: &mut Interval<S>,
    mut visit: impl FnMut(u32, &mut Interval<S>) -> bool,
) -> bool {
    let entry = |i: u32, interval: &Interval<S>| {
        nodes
            .get(i as usize)
            .and_then(|n| n.bounds.entry(slab, box_interval(*interval)))
    };
    let Some(root) = entry(0, interval) else {
        return false;
    };
    // At most one child waits per level, and the node in hand: the depth bound plus one.
    let mut stack = [(0u32, S::ZERO); MAX_DEPTH + 1];
    let mut top = 0;
    let push = |stack: &mut [(u32, S)], top: &mut usize, item: (u32, S)| {
        if let Some(slot) = stack.get_mut(*top) {
            *slot = item;
            *top += 1;
        }
    };
    push(&mut stack, &mut top, (0, root));
    while let Some(&(index, enters)) = top.checked_sub(1).and_then(|t| stack.get(t)) {
        top -= 1;
        if enters > interval.max {
            continue;
        }
        let Some(node) = nodes.get(index as usize) else {
            continue;
        };
        if node.count > 0 {
            let range = node.first as usize..(node.first + node.count) as usize;
            for &t in order.get(range).unwrap_or(&[]) {
                if visit(t, interval) {
                    return true;
                }
            }
            continue;
        }
        // The nearer child last on the stack; on equal entries, the left one.
        let (left, right) = (node.first, node.first + 1);
        match (entry(left, interval), entry(right, interval)) {
            (Some(l), Some(r)) => {
                let (far, near) = if r < l {
                    ((left, l), (right, r))
                } else {
                    ((right, r), (left, l))
                };
                push(&mut stack, &mut top, far);
                push(&mut stack, &mut top, near);
            }
            (Some(l), None) => push(&mut stack, &mut top, (left, l)),
            (None, Some(r)) => push(&mut stack, &mut top, (right, r)),
            (None, None) => {}
        }
    }
    false
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::vec3::Vec3;

    #[test]
    fn buffers_too_short_are_errors() {
        let v = [
            Vec3::new(0.0f32, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        ];
        let mesh = Mesh::try_new(&v, &[[0, 1, 2], [0, 2, 1]]).unwrap();
        let mut nodes = [Node::EMPTY; 3];
        let mut short = [0u32; 1];
        assert_eq!(
            Bvh::build(mesh, &mut nodes, &mut short).err(),
            Some(BuildError::TooShortOrder)
        );
        let mut few = [Node::EMPTY; 2];
        let mut order = [0u32; 2];
        assert_eq!(
            Bvh::build(mesh, &mut few, &mut order).err(),
            Some(BuildError::TooFewNodes)
        );
    }
}
