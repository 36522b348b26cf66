//! The typed error of the checked constructors.

use crate::scalar::Scalar;
use crate::vec3::Vec3;
use core::fmt;

/// Why a checked constructor (`try_new`) rejected its input.
///
/// The unchecked `const fn` constructors accept anything, and a query on bad input is a miss;
/// the checked ones say which input was bad before any query runs.
///
/// ```
/// use isect::{InputError, Ray, Sphere, Vec3};
///
/// assert_eq!(Sphere::try_new(Vec3::ZERO, -1.0f32), Err(InputError::NonPositiveRadius));
/// let nan = Vec3::new(f32::NAN, 0.0, 0.0);
/// assert_eq!(Ray::try_new(nan, Vec3::new(1.0, 0.0, 0.0)), Err(InputError::NotFinite));
/// assert_eq!(Ray::try_new(Vec3::ZERO, Vec3::<f32>::ZERO), Err(InputError::Zero));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum InputError {
    /// A value is `NaN`, infinite, or a fixed-point `INVALID`.
    NotFinite,
    /// A value's magnitude exceeds the scalar's [`DOMAIN`](Scalar::DOMAIN), beyond which a
    /// fixed-point intermediate could overflow.
    OutOfDomain,
    /// A sphere's radius is not positive.
    NonPositiveRadius,
    /// A ray's direction or a plane's normal is zero.
    Zero,
    /// A triangle's vertices are collinear or coincide.
    Degenerate,
    /// An implicit surface's reach, step count or difference step is not positive.
    NonPositiveStep,
    /// A box's `min` exceeds its `max` on an axis.
    Empty,
    /// An oriented box's axes are not orthonormal.
    NotOrthonormal,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            InputError::NotFinite => "a value is not finite",
            InputError::OutOfDomain => "a value is outside the scalar's domain",
            InputError::NonPositiveRadius => "the radius is not positive",
            InputError::Zero => "a direction or normal is zero",
            InputError::Degenerate => "the triangle is degenerate",
            InputError::NonPositiveStep => "a reach, step count or step is not positive",
            InputError::Empty => "the box is empty: min above max on an axis",
            InputError::NotOrthonormal => "the axes are not orthonormal",
        })
    }
}

impl core::error::Error for InputError {}

/// `x` if it is finite and within the scalar's domain.
#[inline]
pub(crate) fn in_domain<S: Scalar>(x: S) -> Result<S, InputError> {
    if !x.is_finite() {
        Err(InputError::NotFinite)
    } else if x.abs() > S::DOMAIN {
        Err(InputError::OutOfDomain)
    } else {
        Ok(x)
    }
}

/// `v` if each component is finite and within the scalar's domain.
#[inline]
pub(crate) fn vec_in_domain<S: Scalar>(v: Vec3<S>) -> Result<Vec3<S>, InputError> {
    Ok(Vec3::new(in_domain(v.x)?, in_domain(v.y)?, in_domain(v.z)?))
}

/// `v` if it is in the domain and not zero.
#[inline]
pub(crate) fn nonzero_in_domain<S: Scalar>(v: Vec3<S>) -> Result<Vec3<S>, InputError> {
    let v = vec_in_domain(v)?;
    if v == Vec3::ZERO {
        Err(InputError::Zero)
    } else {
        Ok(v)
    }
}
