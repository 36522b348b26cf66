//! Scenes: the first hit over many shapes, in one early-exiting pass.
//!
//! A [`Scene`] borrows a slice of [`Object`]s, so a firmware scene is a `static` in flash and a
//! query needs no RAM beyond its stack frame. [`Scene::closest_hit`] tests each object against
//! the interval shrunk to the closest hit so far, so that later objects reject farther hits
//! early; [`Scene::any_hit`] stops at the first hit (a shadow ray needs no more).
//!
//! ```
//! use isect::scene::{Object, Scene};
//! use isect::triangle::Triangle;
//! use isect::{Interval, Plane, Ray, Sphere, Vec3};
//!
//! static SCENE: Scene<'static, f32> = Scene::new(&[
//!     Object::Plane(Plane::new(Vec3::new(0.0, 1.0, 0.0), 0.0)),
//!     Object::Sphere(Sphere::new(Vec3::new(0.0, 1.0, -5.0), 1.0)),
//!     Object::Triangle(Triangle::new(
//!         Vec3::new(-1.0, 0.0, -3.0),
//!         Vec3::new(1.0, 0.0, -3.0),
//!         Vec3::new(0.0, 2.0, -3.0),
//!     )),
//! ]);
//!
//! let ray = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 0.0, -1.0));
//! let hit = SCENE.closest_hit(&ray, Interval::FORWARD).unwrap();
//! assert_eq!((hit.object, hit.hit.t), (2, 3.0)); // the triangle is in front of the sphere
//! assert!(SCENE.any_hit(&ray, Interval::new(0.0, 10.0)));
//! ```
//!
//! The same works in fixed point (feature `fixed`), with the `const` constructors of the
//! fixed-point types:
//!
//! ```
//! # #[cfg(feature = "fixed")] {
//! use isect::fixed_point::Q16;
//! use isect::scene::{Object, Scene};
//! use isect::{Interval, Ray, Sphere, Vec3};
//!
//! const fn q(n: i32) -> Q16 {
//!     Q16::from_int(n)
//! }
//! static SCENE: Scene<'static, Q16> = Scene::new(&[
//!     Object::Sphere(Sphere::new(Vec3::new(q(0), q(0), q(-5)), q(1))),
//!     Object::Sphere(Sphere::new(Vec3::new(q(0), q(0), q(-9)), q(2))),
//! ]);
//! let ray = Ray::new(Vec3::new(q(0), q(0), q(0)), Vec3::new(q(0), q(0), q(-1)));
//! let hit = SCENE.closest_hit(&ray, Interval::FORWARD).unwrap();
//! assert_eq!((hit.object, hit.hit.t.to_f64()), (0, 4.0));
//! # }
//! ```
//!
//! Prepared fixed-point triangles are built at run time (their arithmetic cannot be `const`),
//! so they go into a [`SceneBuffer`] (feature `heapless`) or a slice made at start-up.

#[cfg(feature = "heapless")]
mod buffer;
pub(crate) mod mesh;
#[cfg(any(feature = "libm", feature = "fixed"))]
mod quads;

#[cfg(feature = "heapless")]
pub use buffer::SceneBuffer;
pub use mesh::{IndexOutOfRange, Mesh};
#[cfg(any(feature = "libm", feature = "fixed"))]
pub use quads::{QuadIndexOutOfRange, QuadMesh};

use crate::aabb::Aabb;
use crate::capsule::Capsule;
use crate::cuboid::Cuboid;
use crate::cylinder::Cylinder;
use crate::disc::Disc;
use crate::hit::Hit;
use crate::implicit::Implicit;
use crate::interval::Interval;
use crate::oriented_box::OrientedBox;
use crate::plane::Plane;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::shape::Shape;
use crate::sphere::Sphere;
use crate::triangle::{PreparedTriangle, Triangle};
use core::fmt;

/// One shape of a scene.
///
/// ```
/// use isect::scene::{Object, Scene};
/// use isect::{Interval, Plane, Ray, Sphere, Vec3};
///
/// static OBJECTS: [Object<'static, f32>; 2] = [
///     Object::Plane(Plane::new(Vec3::new(0.0, 1.0, 0.0), 1.0)),
///     Object::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -4.0), 1.0)),
/// ];
/// static SCENE: Scene<'static, f32> = Scene::new(&OBJECTS);
/// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
/// assert!(matches!(SCENE.objects()[1], Object::Sphere(_)));
/// ```
#[derive(Clone, Copy)]
#[non_exhaustive]
pub enum Object<'a, S: Scalar> {
    /// A sphere.
    Sphere(Sphere<S>),
    /// A plane.
    Plane(Plane<S>),
    /// A box ([`Cuboid`]).
    Cuboid(Cuboid<S>),
    /// A disc.
    Disc(Disc<S>),
    /// A cylinder (along x, y or z).
    Cylinder(Cylinder<S>),
    /// A capsule (along x, y or z).
    Capsule(Capsule<S>),
    /// An [`OrientedBox`], borrowed: its axes make it 15 scalars (60 bytes in `f32`), and
    /// every `Object` is as large as its largest kind (48 bytes in `f32` without it).
    ///
    /// ```
    /// use isect::oriented_box::OrientedBox;
    /// use isect::scene::{Object, Scene};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// const AXES: [Vec3<f32>; 3] = [Vec3::new(0.0, 0.0, -1.0), Vec3::new(0.0, 1.0, 0.0), Vec3::new(1.0, 0.0, 0.0)];
    /// static CRATE: OrientedBox<f32> = OrientedBox::new(Vec3::new(0.0, 0.0, -5.0), AXES, Vec3::new(1.0, 1.0, 1.0));
    /// static SCENE: Scene<'static, f32> = Scene::new(&[Object::OrientedBox(&CRATE)]);
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
    /// assert_eq!(SCENE.closest_hit(&ray, Interval::FORWARD).unwrap().hit.t, 4.0);
    /// ```
    OrientedBox(&'a OrientedBox<S>),
    /// A triangle, tested with [`DefaultTest`](crate::triangle::DefaultTest).
    Triangle(Triangle<S>),
    /// A [`PreparedTriangle`] ([the lecture](crate#the-lecture)'s edge-normal test), borrowed: a prepared fixed-point triangle is
    /// 160 bytes, and every `Object` is as large as its largest kind.
    PreparedTriangle(&'a PreparedTriangle<S>),
    /// An indexed mesh (watertight test).
    Mesh(Mesh<'a, S>),
    /// An implicit surface.
    Implicit(Implicit<S>),
    /// A shape of your own, borrowed. `Sync`, so that a scene holding it can be a `static`.
    /// Also the way to put a [`Parametric`](crate::parametric::Parametric) surface or a
    /// [`Cone`](crate::cone::Cone) in a scene: a variant of its own would link its kernel into
    /// every scene, used or not (the README's flash section measures what each would add).
    ///
    /// ```
    /// use isect::scene::{Object, Scene};
    /// use isect::{Hit, Interval, Ray, Shape, Vec3};
    ///
    /// /// The plane `z = -2`, hit from the front only.
    /// struct Wall;
    /// impl Shape<f32> for Wall {
    ///     fn closest_hit(&self, ray: &Ray<f32>, interval: Interval<f32>) -> Option<Hit<f32>> {
    ///         let t = (-2.0 - ray.origin.z) / ray.direction.z;
    ///         (ray.direction.z < 0.0 && interval.contains(t)).then(|| Hit {
    ///             t,
    ///             point: ray.at(t),
    ///             normal: Vec3::new(0.0, 0.0, 1.0),
    ///             front_face: true,
    ///             barycentric: None,
    ///         })
    ///     }
    ///     fn any_hit(&self, ray: &Ray<f32>, interval: Interval<f32>) -> bool {
    ///         self.closest_hit(ray, interval).is_some()
    ///     }
    /// }
    ///
    /// static SCENE: Scene<'static, f32> = Scene::new(&[Object::Custom(&Wall)]);
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
    /// assert_eq!(SCENE.closest_hit(&ray, Interval::FORWARD).unwrap().hit.t, 2.0);
    /// ```
    Custom(&'a (dyn Shape<S> + Sync)),
}

impl<S: Scalar> fmt::Debug for Object<'_, S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Object::Sphere(s) => f.debug_tuple("Sphere").field(s).finish(),
            Object::Plane(p) => f.debug_tuple("Plane").field(p).finish(),
            Object::Cuboid(c) => f.debug_tuple("Cuboid").field(c).finish(),
            Object::Disc(d) => f.debug_tuple("Disc").field(d).finish(),
            Object::Cylinder(c) => f.debug_tuple("Cylinder").field(c).finish(),
            Object::Capsule(c) => f.debug_tuple("Capsule").field(c).finish(),
            Object::OrientedBox(b) => f.debug_tuple("OrientedBox").field(b).finish(),
            Object::Triangle(t) => f.debug_tuple("Triangle").field(t).finish(),
            Object::PreparedTriangle(t) => f.debug_tuple("PreparedTriangle").field(t).finish(),
            Object::Mesh(m) => f.debug_tuple("Mesh").field(m).finish(),
            Object::Implicit(i) => f.debug_tuple("Implicit").field(i).finish(),
            Object::Custom(_) => f.write_str("Custom(..)"),
        }
    }
}

/// The variant and its value (a mesh by its size, a custom shape by name only).
#[cfg(feature = "defmt")]
impl<S: Scalar + defmt::Format> defmt::Format for Object<'_, S> {
    fn format(&self, f: defmt::Formatter<'_>) {
        match self {
            Object::Sphere(s) => defmt::write!(f, "Sphere({})", s),
            Object::Plane(p) => defmt::write!(f, "Plane({})", p),
            Object::Cuboid(c) => defmt::write!(f, "Cuboid({})", c),
            Object::Disc(d) => defmt::write!(f, "Disc({})", d),
            Object::Cylinder(c) => defmt::write!(f, "Cylinder({})", c),
            Object::Capsule(c) => defmt::write!(f, "Capsule({})", c),
            Object::OrientedBox(b) => defmt::write!(f, "OrientedBox({})", b),
            Object::Triangle(t) => defmt::write!(f, "Triangle({})", t),
            Object::PreparedTriangle(t) => defmt::write!(f, "PreparedTriangle({})", t),
            Object::Mesh(m) => defmt::write!(f, "Mesh({})", m),
            Object::Implicit(i) => defmt::write!(f, "Implicit({})", i),
            Object::Custom(_) => defmt::write!(f, "Custom(..)"),
        }
    }
}

impl<S: Scalar> Object<'_, S> {
    /// The closest hit on this object, with the mesh triangle it is on.
    #[inline]
    pub(crate) fn closest_hit(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<(Hit<S>, Option<usize>)> {
        let plain = |hit: Option<Hit<S>>| hit.map(|h| (h, None));
        match self {
            Object::Sphere(s) => plain(s.closest_hit(ray, interval)),
            Object::Plane(p) => plain(p.closest_hit(ray, interval)),
            Object::Cuboid(c) => plain(c.closest_hit(ray, interval)),
            Object::Disc(d) => plain(d.closest_hit(ray, interval)),
            Object::Cylinder(c) => plain(c.closest_hit(ray, interval)),
            Object::Capsule(c) => plain(c.closest_hit(ray, interval)),
            Object::OrientedBox(b) => plain(b.closest_hit(ray, interval)),
            Object::Triangle(t) => plain(t.closest_hit(ray, interval)),
            Object::PreparedTriangle(t) => plain(t.closest_hit(ray, interval)),
            Object::Mesh(m) => m
                .closest_hit_indexed(ray, interval)
                .map(|(h, i)| (h, Some(i))),
            Object::Implicit(f) => plain(f.closest_hit(ray, interval)),
            Object::Custom(c) => plain(c.closest_hit(ray, interval)),
        }
    }

    /// The object's [`Shape::bounding_box`].
    ///
    /// ```
    /// use isect::scene::Object;
    /// use isect::{Sphere, Vec3};
    ///
    /// let ball = Object::Sphere(Sphere::new(Vec3::ZERO, 1.0f32));
    /// assert!(ball.bounding_box().contains(Vec3::new(0.0, 1.0, 0.0)));
    /// ```
    #[must_use]
    pub fn bounding_box(&self) -> Aabb<S> {
        match self {
            Object::Sphere(s) => s.bounding_box(),
            Object::Plane(p) => p.bounding_box(),
            Object::Cuboid(c) => c.bounding_box(),
            Object::Disc(d) => d.bounding_box(),
            Object::Cylinder(c) => c.bounding_box(),
            Object::Capsule(c) => c.bounding_box(),
            Object::OrientedBox(b) => b.bounding_box(),
            Object::Triangle(t) => t.bounding_box(),
            Object::PreparedTriangle(t) => t.bounding_box(),
            Object::Mesh(m) => m.bounding_box(),
            Object::Implicit(f) => f.bounding_box(),
            Object::Custom(c) => c.bounding_box(),
        }
    }

    /// Whether this object is hit in `interval`.
    #[inline]
    pub(crate) fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        match self {
            Object::Sphere(s) => s.any_hit(ray, interval),
            Object::Plane(p) => p.any_hit(ray, interval),
            Object::Cuboid(c) => c.any_hit(ray, interval),
            Object::Disc(d) => d.any_hit(ray, interval),
            Object::Cylinder(c) => c.any_hit(ray, interval),
            Object::Capsule(c) => c.any_hit(ray, interval),
            Object::OrientedBox(b) => b.any_hit(ray, interval),
            Object::Triangle(t) => t.any_hit(ray, interval),
            Object::PreparedTriangle(t) => t.any_hit(ray, interval),
            Object::Mesh(m) => m.any_hit(ray, interval),
            Object::Implicit(f) => f.any_hit(ray, interval),
            Object::Custom(c) => c.any_hit(ray, interval),
        }
    }
}

/// A scene's closest hit: the hit, and which object (and which mesh triangle) it is on.
///
/// ```
/// use isect::scene::{Object, Scene};
/// use isect::{Interval, Plane, Ray, Sphere, Vec3};
///
/// static OBJECTS: [Object<'static, f32>; 2] = [
///     Object::Plane(Plane::new(Vec3::new(0.0, 1.0, 0.0), 1.0)),
///     Object::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -4.0), 1.0)),
/// ];
/// static SCENE: Scene<'static, f32> = Scene::new(&OBJECTS);
/// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
/// let found = SCENE.closest_hit(&ray, Interval::FORWARD).unwrap();
/// assert_eq!((found.object, found.triangle, found.hit.t), (1, None, 3.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SceneHit<S> {
    /// The hit itself.
    pub hit: Hit<S>,
    /// Index of the object in the scene's slice.
    pub object: usize,
    /// For a mesh, the index of the triangle; `None` for other objects.
    pub triangle: Option<usize>,
}

/// A scene over a borrowed slice of objects.
///
/// ```
/// use isect::scene::{Object, Scene};
/// use isect::{Interval, Plane, Ray, Sphere, Vec3};
///
/// static OBJECTS: [Object<'static, f32>; 2] = [
///     Object::Plane(Plane::new(Vec3::new(0.0, 1.0, 0.0), 1.0)),
///     Object::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -4.0), 1.0)),
/// ];
/// static SCENE: Scene<'static, f32> = Scene::new(&OBJECTS);
/// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
/// assert!(SCENE.any_hit(&ray, Interval::FORWARD));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Scene<'a, S: Scalar> {
    objects: &'a [Object<'a, S>],
}

impl<'a, S: Scalar> Scene<'a, S> {
    /// The scene of `objects`.
    ///
    /// ```
    /// use isect::scene::{Object, Scene};
    /// use isect::{Interval, Plane, Ray, Sphere, Vec3};
    ///
    /// static OBJECTS: [Object<'static, f32>; 2] = [
    ///     Object::Plane(Plane::new(Vec3::new(0.0, 1.0, 0.0), 1.0)),
    ///     Object::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -4.0), 1.0)),
    /// ];
    /// static SCENE: Scene<'static, f32> = Scene::new(&OBJECTS);
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
    /// assert_eq!(SCENE.objects().len(), 2);
    /// ```
    pub const fn new(objects: &'a [Object<'a, S>]) -> Self {
        Self { objects }
    }

    /// The objects, in the order their indices refer to.
    ///
    /// ```
    /// use isect::scene::{Object, Scene};
    /// use isect::{Interval, Plane, Ray, Sphere, Vec3};
    ///
    /// static OBJECTS: [Object<'static, f32>; 2] = [
    ///     Object::Plane(Plane::new(Vec3::new(0.0, 1.0, 0.0), 1.0)),
    ///     Object::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -4.0), 1.0)),
    /// ];
    /// static SCENE: Scene<'static, f32> = Scene::new(&OBJECTS);
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
    /// assert!(matches!(SCENE.objects()[0], Object::Plane(_)));
    /// ```
    #[must_use]
    pub const fn objects(&self) -> &'a [Object<'a, S>] {
        self.objects
    }

    /// The closest hit in `interval` over every object. On equal `t`, the object that comes
    /// first wins.
    ///
    /// ```
    /// use isect::scene::{Object, Scene};
    /// use isect::{Interval, Plane, Ray, Sphere, Vec3};
    ///
    /// static OBJECTS: [Object<'static, f32>; 2] = [
    ///     Object::Plane(Plane::new(Vec3::new(0.0, 1.0, 0.0), 1.0)),
    ///     Object::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -4.0), 1.0)),
    /// ];
    /// static SCENE: Scene<'static, f32> = Scene::new(&OBJECTS);
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
    /// // Down towards the floor y = -1: the plane, object 0.
    /// let down = Ray::new(Vec3::ZERO, Vec3::new(0.0, -1.0, 0.0));
    /// assert_eq!(SCENE.closest_hit(&down, Interval::FORWARD).unwrap().object, 0);
    /// assert_eq!(SCENE.closest_hit(&ray, Interval::FORWARD).unwrap().object, 1);
    /// ```
    #[must_use]
    pub fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<SceneHit<S>> {
        let mut interval = interval;
        let mut best: Option<SceneHit<S>> = None;
        for (object, shape) in self.objects.iter().enumerate() {
            if let Some((hit, triangle)) = shape.closest_hit(ray, interval) {
                if best.is_none_or(|b| hit.t < b.hit.t) {
                    interval.max = hit.t;
                    best = Some(SceneHit {
                        hit,
                        object,
                        triangle,
                    });
                }
            }
        }
        best
    }

    /// Whether anything is hit in `interval`; stops at the first object hit.
    ///
    /// ```
    /// use isect::scene::{Object, Scene};
    /// use isect::{Interval, Plane, Ray, Sphere, Vec3};
    ///
    /// static OBJECTS: [Object<'static, f32>; 2] = [
    ///     Object::Plane(Plane::new(Vec3::new(0.0, 1.0, 0.0), 1.0)),
    ///     Object::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -4.0), 1.0)),
    /// ];
    /// static SCENE: Scene<'static, f32> = Scene::new(&OBJECTS);
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
    /// assert!(SCENE.any_hit(&ray, Interval::FORWARD));
    /// assert!(!SCENE.any_hit(&ray, Interval::new(0.0, 2.5)));
    /// ```
    #[must_use]
    pub fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.objects.iter().any(|o| o.any_hit(ray, interval))
    }
}
