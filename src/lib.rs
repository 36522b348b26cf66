//! Where does this ray first hit this sphere, plane or triangle?
//!
//! `isect` answers that in `f32`, `f64` or fixed point on anything from a Cortex-M0 to a
//! desktop CPU: `#![no_std]`, no allocation, no panics. Every kernel is written
//! once, generic over [`Scalar`], and checked by the crate's tests against an independent high-precision
//! [`reference`](mod@reference) on hundreds of thousands of ordinary and adversarial cases.
//!
//! ```
//! use isect::{Interval, Plane, Ray, Shape, Sphere, Vec3};
//! use isect::triangle::Triangle;
//!
//! let ray = Ray::new(Vec3::new(0.0f32, 1.0, 5.0), Vec3::new(0.0, 0.0, -1.0));
//!
//! let ball = Sphere::new(Vec3::new(0.0, 1.0, 0.0), 1.0);
//! let hit = ball.closest_hit(&ray, Interval::FORWARD).unwrap();
//! assert_eq!((hit.t, hit.point), (4.0, Vec3::new(0.0, 1.0, 1.0)));
//!
//! let wall = Plane::new(Vec3::new(0.0, 0.0, 1.0), 3.0); // z = -3
//! assert_eq!(wall.closest_hit(&ray, Interval::FORWARD).unwrap().t, 8.0);
//!
//! let tri = Triangle::new(
//!     Vec3::new(-1.0, 0.0, 0.0),
//!     Vec3::new(1.0, 0.0, 0.0),
//!     Vec3::new(0.0, 2.0, 0.0),
//! );
//! // A shadow ray only asks whether anything is in the way.
//! assert!(tri.any_hit(&ray, Interval::new(0.0, 10.0)));
//! ```
//!
//! # Conventions
//!
//! - A [`Ray`]'s direction need not be unit length; `t` is in units of it.
//! - An [`Interval`] is closed: hits at its ends, tangent hits and hits on triangle edges count.
//! - [`Shape::closest_hit`] returns the hit with the smallest `t` in the interval;
//!   [`Shape::any_hit`] only says whether there is one, and always agrees with it.
//! - Every field of a [`Hit`] is finite. Bad input (`NaN`, infinities, zero directions,
//!   non-positive radii, degenerate triangles) never panics: it is a miss, as each kernel's
//!   documentation states.
//!
//! # Scenes and other surfaces
//!
//! [`scene::Scene`] answers the same two queries over a borrowed slice of objects (spheres,
//! planes, triangles, prepared triangles, indexed [`scene::Mesh`]es, [`implicit::Implicit`]
//! surfaces), so that a firmware scene is a `static`; [`scene::SceneBuffer`] (feature
//! `heapless`) is filled at run time.
//!
//! # Accuracy
//!
//! Each kernel module states its method, its exit order and its measured [`ErrorBound`] per
//! type (for example [`sphere::ERROR_BOUND_F32`]), measured by the differential tests against
//! [`reference`](mod@reference) outside a narrow band around hit/miss boundaries.
//!
//! # Features
//!
//! - `libm` (default): square roots for `f32` and `f64` without `std`. Without it neither
//!   float implements [`Scalar`] (fixed point needs no `libm`).
//! - `micromath`: the `f32` square root from micromath's estimate refined by Newton steps,
//!   within one ulp; faster than `libm`'s on soft-float targets. See [`sqrt`].
//! - `hardware-sqrt`: the FPU's `VSQRT.F32` on 32-bit Arm hard-float targets (Cortex-M4F and
//!   up), where `libm`'s square root is software; `libm` elsewhere. It is the crate's only
//!   `unsafe` code: one inline-assembly instruction, tested under QEMU. See [`sqrt`].
//! - `fixed`: the fixed-point scalars [`fixed_point::Q16`] (Q16.16) and [`fixed_point::Q24`]
//!   (Q24.8), on the `fixed` crate.
//! - `heapless`: [`scene::SceneBuffer`], a scene with its capacity in its type.
//! - `reference`: the `f64` test oracle, which uses `std`.
//! - `arbitrary`: `Arbitrary` for the value types and shapes (uses `std`); with `reference`,
//!   [`reference::fuzz`], the bodies of the crate's fuzz targets.
#![no_std]
// The one exception is the `hardware-sqrt` instruction in `sqrt`.
#![deny(unsafe_code)]
#![deny(missing_docs)]
// Every rejection is written `!(accept)`, so that a NaN anywhere rejects.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[cfg(any(feature = "reference", feature = "arbitrary"))]
extern crate std;

mod bound;
mod error;
#[cfg(feature = "fixed")]
pub mod fixed_point;
mod hit;
pub mod implicit;
mod interval;
mod ray;
mod shape;
#[cfg(test)]
mod testing;
mod vec3;

pub mod plane;
#[cfg(feature = "reference")]
pub mod reference;
pub mod scalar;
pub mod scene;
pub mod sphere;
#[cfg(feature = "libm")]
pub mod sqrt;
pub mod triangle;

pub use bound::ErrorBound;
pub use error::InputError;
pub use hit::Hit;
pub use interval::Interval;
pub use plane::Plane;
pub use ray::Ray;
pub use scalar::{Arithmetic, Scalar};
pub use shape::Shape;
pub use sphere::Sphere;
pub use triangle::Triangle;
pub use vec3::Vec3;

/// The README's examples, run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
