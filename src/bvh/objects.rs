//! A hierarchy over a scene's objects: the same binned-SAH build and traversal as the mesh's
//! [`Bvh`](super::Bvh), on the objects' bounding boxes, each object tested by its own kernel.
//! Objects without a finite box (planes, and implicit surfaces, which do not state one) are
//! kept out of the tree and tested on every query.

use super::{BuildError, Bvh, Node, build, check_buffers, slab_ray, walk};
use crate::aabb::Aabb;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::scene::{Object, Scene, SceneHit};

/// A [`Scene`] with a hierarchy over its bounded objects, which answers as
/// [`Scene::closest_hit`] and [`Scene::any_hit`] do (on equal `t`, the object that comes
/// first) without testing every object.
///
/// ```
/// use isect::bvh::{Node, SceneBvh};
/// use isect::scene::{Object, Scene};
/// use isect::{Interval, Plane, Ray, Sphere, Vec3};
///
/// let objects: Vec<Object<'_, f32>> = (0..100)
///     .map(|i| Object::Sphere(Sphere::new(Vec3::new(3.0 * i as f32, 0.0, -5.0), 1.0)))
///     .chain([Object::Plane(Plane::new(Vec3::new(0.0, 1.0, 0.0), 2.0))])
///     .collect();
/// let scene = Scene::new(&objects);
/// let mut nodes = vec![Node::EMPTY; SceneBvh::<f32>::nodes_needed(objects.len())];
/// let mut order = vec![0u32; objects.len()];
/// let bvh = SceneBvh::build(scene, &mut nodes, &mut order).unwrap();
/// let ray = Ray::new(Vec3::new(30.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -1.0));
/// assert_eq!(bvh.closest_hit(&ray, Interval::FORWARD).unwrap().object, 10);
/// let down = Ray::new(Vec3::new(1.5, 0.0, 0.0), Vec3::new(0.0, -1.0, 0.0));
/// assert_eq!(bvh.closest_hit(&down, Interval::FORWARD), scene.closest_hit(&down, Interval::FORWARD));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct SceneBvh<'a, S: Scalar> {
    scene: Scene<'a, S>,
    nodes: &'a [Node<S>],
    /// The bounded objects in the tree's order, then the unbounded ones.
    order: &'a [u32],
    bounded: usize,
}

impl<'a, S: Scalar> SceneBvh<'a, S> {
    /// The nodes a tree over `objects` objects may need, as [`Bvh::nodes_needed`].
    ///
    /// ```
    /// use isect::bvh::SceneBvh;
    ///
    /// assert_eq!(SceneBvh::<f32>::nodes_needed(10), 19);
    /// ```
    #[must_use]
    pub const fn nodes_needed(objects: usize) -> usize {
        Bvh::<S>::nodes_needed(objects)
    }

    /// Builds the hierarchy of `scene`'s bounded objects into `nodes` (at least
    /// [`SceneBvh::nodes_needed`]) and `order` (at least one entry per object), with the
    /// depth bound and the guarantees of [`Bvh::build`]. The builder asks for an object's box
    /// each time it weighs it (no allocation keeps them), and a mesh object's box is a scan of
    /// its triangles: give a large mesh a [`Bvh`] of its own and the scene a few objects.
    ///
    /// ```
    /// use isect::bvh::{BuildError, Node, SceneBvh};
    /// use isect::scene::{Object, Scene};
    /// use isect::{Sphere, Vec3};
    ///
    /// let objects = [Object::Sphere(Sphere::new(Vec3::ZERO, 1.0f32)); 3];
    /// let (mut nodes, mut order) = ([Node::EMPTY; 5], [0u32; 2]);
    /// let error = SceneBvh::build(Scene::new(&objects), &mut nodes, &mut order);
    /// assert_eq!(error.err(), Some(BuildError::TooShortOrder));
    /// ```
    pub fn build(
        scene: Scene<'a, S>,
        nodes: &'a mut [Node<S>],
        order: &'a mut [u32],
    ) -> Result<Self, BuildError> {
        let objects = scene.objects();
        let n = objects.len();
        check_buffers::<S>(n, nodes.len(), order.len())?;
        let bounds = |i: u32| {
            objects
                .get(i as usize)
                .map_or(Aabb::empty(), Object::bounding_box)
        };
        let finite = |b: Aabb<S>| !b.is_empty() && b.reach() < S::INFINITY;
        // The bounded objects first, in index order, then the others.
        let mut bounded = 0;
        for i in 0..n as u32 {
            if finite(bounds(i)) {
                if let Some(slot) = order.get_mut(bounded) {
                    *slot = i;
                }
                bounded += 1;
            }
        }
        let mut next = bounded;
        for i in 0..n as u32 {
            if !finite(bounds(i)) {
                if let Some(slot) = order.get_mut(next) {
                    *slot = i;
                }
                next += 1;
            }
        }
        let order = order.get_mut(..n).unwrap_or(&mut []);
        let used = build::build(bounded, bounds, nodes, order);
        Ok(Self {
            scene,
            nodes: nodes.get(..used).unwrap_or(&[]),
            order,
            bounded,
        })
    }

    /// The scene.
    ///
    /// ```
    /// use isect::bvh::{Node, SceneBvh};
    /// use isect::scene::{Object, Scene};
    /// use isect::{Sphere, Vec3};
    ///
    /// let objects = [Object::Sphere(Sphere::new(Vec3::ZERO, 1.0f32))];
    /// let (mut nodes, mut order) = ([Node::EMPTY; 1], [0u32; 1]);
    /// let bvh = SceneBvh::build(Scene::new(&objects), &mut nodes, &mut order).unwrap();
    /// assert_eq!(bvh.scene().objects().len(), 1);
    /// ```
    #[must_use]
    pub const fn scene(&self) -> Scene<'a, S> {
        self.scene
    }

    /// The closest hit in `interval`, as [`Scene::closest_hit`] finds it.
    ///
    /// ```
    /// use isect::bvh::{Node, SceneBvh};
    /// use isect::scene::{Object, Scene};
    /// use isect::{Interval, Ray, Sphere, Vec3};
    ///
    /// let objects = [1.0f32, 3.0].map(|z| Object::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -z * 3.0), 1.0)));
    /// let (mut nodes, mut order) = ([Node::EMPTY; 3], [0u32; 2]);
    /// let bvh = SceneBvh::build(Scene::new(&objects), &mut nodes, &mut order).unwrap();
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
    /// let found = bvh.closest_hit(&ray, Interval::FORWARD).unwrap();
    /// assert_eq!((found.object, found.hit.t), (0, 2.0));
    /// ```
    #[must_use]
    pub fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<SceneHit<S>> {
        let objects = self.scene.objects();
        let mut interval = interval;
        let mut best: Option<SceneHit<S>> = None;
        let mut consider = |object: u32, interval: &mut Interval<S>| {
            let object = object as usize;
            let Some((hit, triangle)) = objects
                .get(object)
                .and_then(|o| o.closest_hit(ray, *interval))
            else {
                return false;
            };
            let better =
                best.is_none_or(|b| hit.t < b.hit.t || (hit.t == b.hit.t && object < b.object));
            if better {
                // Fixed point: a nearer object whose `t` rounds to this one's must still pass.
                let step = S::EXACT_HITS && hit.t < S::INFINITY;
                interval.max = if step { hit.t + S::MIN_POSITIVE } else { hit.t };
                best = Some(SceneHit {
                    hit,
                    object,
                    triangle,
                });
            }
            false
        };
        for &object in self.unbounded() {
            consider(object, &mut interval);
        }
        let slab = slab_ray(self.nodes, ray);
        walk(
            self.nodes,
            self.tree_order(),
            &slab,
            &mut interval,
            consider,
        );
        best
    }

    /// Whether anything is hit in `interval`.
    ///
    /// ```
    /// use isect::bvh::{Node, SceneBvh};
    /// use isect::scene::{Object, Scene};
    /// use isect::{Interval, Ray, Sphere, Vec3};
    ///
    /// let objects = [Object::Sphere(Sphere::new(Vec3::new(0.0f32, 0.0, -3.0), 1.0))];
    /// let (mut nodes, mut order) = ([Node::EMPTY; 1], [0u32; 1]);
    /// let bvh = SceneBvh::build(Scene::new(&objects), &mut nodes, &mut order).unwrap();
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
    /// assert!(bvh.any_hit(&ray, Interval::FORWARD));
    /// assert!(!bvh.any_hit(&ray, Interval::new(0.0, 1.5)));
    /// ```
    #[must_use]
    pub fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        let objects = self.scene.objects();
        let hits = |object: u32, interval: &mut Interval<S>| {
            objects
                .get(object as usize)
                .is_some_and(|o| o.any_hit(ray, *interval))
        };
        let mut interval = interval;
        if self.unbounded().iter().any(|&o| hits(o, &mut interval)) {
            return true;
        }
        let slab = slab_ray(self.nodes, ray);
        walk(self.nodes, self.tree_order(), &slab, &mut interval, hits)
    }

    fn tree_order(&self) -> &'a [u32] {
        self.order.get(..self.bounded).unwrap_or(&[])
    }

    fn unbounded(&self) -> &'a [u32] {
        self.order.get(self.bounded..).unwrap_or(&[])
    }
}
