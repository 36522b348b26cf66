//! Rays `R(t) = origin + t·direction`.

use crate::error::{InputError, nonzero_in_domain, vec_in_domain};
use crate::interval::Interval;
use crate::scalar::{Arithmetic, Scalar};
use crate::vec3::Vec3;

/// A ray `R(t) = origin + t·direction`.
///
/// The direction need not have unit length: `t` is measured in units of the direction, as in
/// the parametric form `R(t) = E + t(P − E)` where `P` is a pixel and `E` the eye, so `t = 1` is
/// the pixel itself. No query normalises it. A zero or non-finite direction hits nothing;
/// how short or long a direction may be is each kernel's domain (the float sphere and
/// triangle tests take any, solving a query whose products underflow again at a safe scale).
///
/// ```
/// use isect::{Ray, Vec3};
///
/// let eye = Vec3::new(0.0f32, 0.0, 0.0);
/// let pixel = Vec3::new(0.5, 0.25, -1.0);
/// let ray = Ray::through(eye, pixel);
/// assert_eq!(ray.at(1.0), pixel);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Ray<T> {
    /// Where the ray starts (`t = 0`).
    pub origin: Vec3<T>,
    /// How far the ray moves per unit of `t`.
    pub direction: Vec3<T>,
}

impl<T> Ray<T> {
    /// A ray from its origin and direction.
    #[inline]
    pub const fn new(origin: Vec3<T>, direction: Vec3<T>) -> Self {
        Self { origin, direction }
    }
}

impl<S: Scalar> Ray<S> {
    /// The point at `t`, formed in the scalar's exact arithmetic and rounded once: for fixed
    /// point, `t·direction` may leave the type's range where the point does not.
    #[inline]
    pub fn at_exact(&self, t: S) -> Vec3<S> {
        let o: Vec3<S::E2> = self.origin.exact().lift();
        (o + self.direction.exact().scale(t.exact())).map(S::round2)
    }

    /// Whether the exact arithmetic may take this ray and `interval` (always, for floats):
    /// origin and direction within the domain, the interval's ends any value.
    #[inline]
    pub(crate) fn admitted(&self, interval: Interval<S>) -> bool {
        self.outside(interval) == 0
    }

    /// [`Ray::admitted`] as a mask to OR with a shape's: zero if admitted.
    #[inline]
    pub(crate) fn outside(&self, interval: Interval<S>) -> u32 {
        self.origin.outside_domain()
            | self.direction.outside_domain()
            | interval.min.outside_range()
            | interval.max.outside_range()
    }

    /// The ray from `origin` along `direction`, checked: every component finite and within
    /// [`Scalar::DOMAIN`], and the direction not zero.
    pub fn try_new(origin: Vec3<S>, direction: Vec3<S>) -> Result<Self, InputError> {
        Ok(Self::new(
            vec_in_domain(origin)?,
            nonzero_in_domain(direction)?,
        ))
    }
}

impl<T: Arithmetic> Ray<T> {
    /// The ray from `from` that reaches `to` at `t = 1`.
    #[inline]
    pub fn through(from: Vec3<T>, to: Vec3<T>) -> Self {
        Self::new(from, to - from)
    }

    /// The point `origin + t·direction`.
    #[inline]
    pub fn at(&self, t: T) -> Vec3<T> {
        self.origin + self.direction * t
    }
}
