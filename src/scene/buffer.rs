//! A scene filled at run time, with its capacity in its type.

use super::{Object, Scene};
use crate::scalar::Scalar;

/// Up to `N` objects, filled at run time without an allocator.
///
/// ```
/// use isect::scene::{Object, SceneBuffer};
/// use isect::{Interval, Ray, Sphere, Vec3};
///
/// let mut buffer: SceneBuffer<f32, 2> = SceneBuffer::new();
/// let ball = |x| Object::Sphere(Sphere::new(Vec3::new(x, 0.0, -5.0), 1.0));
/// assert!(buffer.push(ball(0.0)).is_ok());
/// assert!(buffer.push(ball(3.0)).is_ok());
/// // Full: the object comes back, nothing is lost.
/// let refused = buffer.push(ball(6.0)).unwrap_err();
/// assert!(matches!(refused, Object::Sphere(s) if s.center.x == 6.0));
///
/// let ray = Ray::new(Vec3::new(3.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -1.0));
/// assert_eq!(buffer.scene().closest_hit(&ray, Interval::FORWARD).unwrap().object, 1);
/// ```
#[derive(Clone, Debug)]
pub struct SceneBuffer<'a, S: Scalar, const N: usize> {
    objects: heapless::Vec<Object<'a, S>, N>,
}

impl<'a, S: Scalar, const N: usize> SceneBuffer<'a, S, N> {
    /// An empty buffer.
    #[must_use]
    pub const fn new() -> Self {
        Self {
            objects: heapless::Vec::new(),
        }
    }

    /// Appends `object`, or hands it back if the buffer is full.
    pub fn push(&mut self, object: Object<'a, S>) -> Result<(), Object<'a, S>> {
        self.objects.push(object)
    }

    /// Removes and returns the last object.
    pub fn pop(&mut self) -> Option<Object<'a, S>> {
        self.objects.pop()
    }

    /// Removes every object.
    pub fn clear(&mut self) {
        self.objects.clear();
    }

    /// The number of objects.
    pub fn len(&self) -> usize {
        self.objects.len()
    }

    /// `true` if there are no objects.
    pub fn is_empty(&self) -> bool {
        self.objects.is_empty()
    }

    /// The buffer's objects as a scene.
    pub fn scene(&self) -> Scene<'_, S> {
        Scene::new(&self.objects)
    }
}

impl<S: Scalar, const N: usize> Default for SceneBuffer<'_, S, N> {
    fn default() -> Self {
        Self::new()
    }
}
