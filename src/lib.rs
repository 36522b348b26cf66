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
//! # Guide
//!
//! ## Choosing a numeric type
//!
//! | type | for | precision | cost |
//! |------|-----|-----------|------|
//! | `f32` | anything with an FPU (Cortex-M4F and up, desktop) | 24 bits; errors of a few ε, see each kernel | the fastest wherever there is hardware float |
//! | `f64` | host tools, very large or very small scenes | 53 bits | like `f32` on a desktop; software on Cortex-M |
//! | [`fixed_point::Q16`] (feature `fixed`) | integer-only targets (Cortex-M0, RISC-V without F) | step 2⁻¹⁶, coordinates below ±8,192 | exact hit/miss decisions and leak-free meshes; on a Cortex-M0 or RISC-V core, several times fewer instructions than soft-float `f32` (the README's tables) |
//! | [`fixed_point::Q24`] | the same for worlds kilometres across | step 2⁻⁸, below ±1,048,576 | as `Q16` |
//!
//! Every kernel is generic over [`Scalar`], so a scene written for one type is written for all;
//! only the literals change (`q16!(0.5)` in a `static`, `Q16::from_f32` at run time). On a
//! Cortex-M4F, use `f32` with `hardware-sqrt`.
//!
//! **On a Cortex-M0** (no FPU, no 64-bit multiply, no divide) or an FPU-less RISC-V core, use
//! `Q16`, or `Q24` for worlds of kilometres (the same cost but for the sphere's full hit):
//! every decision is exact, every `any_hit` is decided on integers without a division (the
//! sphere's without its square root), and a query runs several times fewer instructions than
//! soft-float `f32` (the README's tables, from `.ci/count-instructions`). For meshes take
//! [`triangle::Watertight`] (leak-free); for single triangles [`triangle::Cramer`] or
//! [`triangle::MollerTrumbore`], whose full hits cost the least; use `any_hit` wherever the
//! hit's fields are not needed, since most of a full hit's cost is its quotient and unit
//! normal.
//!
//! ## Choosing a triangle test
//!
//! [`Triangle`] uses [`triangle::Cramer`] (the lecture's solve, accurate `t`, no division on a
//! miss). For a mesh, where rays must not slip between triangles that share an edge, use
//! [`triangle::Watertight`] with one [`triangle::WatertightRay`] per ray, as
//! [`scene::Mesh`] does. For the fewest instructions per test in flash, a
//! [`triangle::PreparedTriangle`] (`const`, 52 bytes in `f32`). For one ray against many
//! triangles on a desktop CPU, [`triangle::TriangleBatch`]. The [`triangle`] module has the
//! measured table.
//!
//! ## Accuracy and domains
//!
//! Each kernel module states its method, its exit order and its measured [`ErrorBound`] per
//! type, held once as the kernel's [`Measured`] implementation (for example
//! `<Sphere<f32> as Measured<f32>>::ERROR_BOUND`), measured by the differential tests against
//! [`reference`](mod@reference) outside a narrow band around hit/miss boundaries. Inside the
//! band (a ray grazing a silhouette, a hit on an edge) the answer may go either way; outside it,
//! hit or miss is always right. Each module also states its domain: where the products stay in
//! range (floats) or within [`Scalar::DOMAIN`] (fixed point). Outside the domain a query
//! misses; it never returns a wrong or non-finite hit. The `try_new` constructors of [`Ray`],
//! [`Sphere`], [`Plane`] and [`Triangle`] check values against [`Scalar::DOMAIN`] and return an
//! [`InputError`]:
//!
//! ```
//! use isect::{InputError, Sphere, Vec3};
//!
//! assert_eq!(Sphere::try_new(Vec3::ZERO, -1.0f32), Err(InputError::NonPositiveRadius));
//! assert!(Sphere::try_new(Vec3::new(f32::NAN, 0.0, 0.0), 1.0).is_err());
//! ```
//!
//! ## Static scenes
//!
//! [`scene::Scene`] answers the same two queries over a borrowed slice of objects (spheres,
//! planes, [boxes](cuboid::Cuboid), [discs](disc::Disc), [cylinders](cylinder::Cylinder),
//! [capsules](capsule::Capsule), [oriented boxes](oriented_box::OrientedBox), triangles, prepared
//! triangles, indexed [`scene::Mesh`]es,
//! [`implicit::Implicit`] surfaces, and shapes of your own, [cones](cone::Cone),
//! [bilinear patches](bilinear::BilinearPatch), [quad meshes](scene::QuadMesh) and
//! [parametric surfaces](parametric::Parametric) among them, as [`scene::Object::Custom`]), so that a firmware scene is a `static` in flash, built by `const fn`s and checked
//! at compile time; [`scene::SceneBuffer`] (feature `heapless`) is filled at run time.
//!
//! ```
//! use isect::scene::{Object, Scene};
//! use isect::{Interval, Plane, Ray, Sphere, Vec3};
//!
//! static OBJECTS: [Object<'static, f32>; 2] = [
//!     Object::Plane(Plane::new(Vec3::new(0.0, 1.0, 0.0), 1.0)), // the floor, y = -1
//!     Object::Sphere(Sphere::new(Vec3::new(0.0, 0.0, -4.0), 1.0)),
//! ];
//! static SCENE: Scene<'static, f32> = Scene::new(&OBJECTS);
//!
//! let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
//! let hit = SCENE.closest_hit(&ray, Interval::FORWARD).unwrap();
//! assert_eq!((hit.object, hit.hit.t), (1, 3.0));
//! // A shadow ray from the floor up to a light above.
//! let shadow = Ray::new(Vec3::new(3.0, -1.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
//! assert!(!SCENE.any_hit(&shadow, Interval::new(1e-4, 10.0)));
//! ```
//!
//! ## Fuzzing your own routine
//!
//! With the features `reference` and `arbitrary` (dev-dependency only: both use `std`), the
//! checks behind the crate's own fuzz targets are public: [`reference::check::check`] takes
//! your routine's answer for a query and the oracle's [`reference::Outcome`] and reports any
//! broken invariant (non-finite field, `t` outside the interval, non-unit normal) or any
//! disagreement with the oracle outside your stated [`ErrorBound`]. A fuzz target is then a
//! few lines: decode a shape, a ray and an interval with `arbitrary`, ask the oracle, ask your
//! routine, call `check`. The README has a complete target; [`reference::fuzz`] (which also
//! needs `fixed`) holds the crate's own.
//!
//! # The lecture
//!
//! The crate grew from S. Krupiński, *Lecture 21: Geometry 2*, Computer Graphics (CO19-320322),
//! Spring 2019: the ray `R(t) = A + tD` on `[t_min, t_max]`, the sphere's quadratic, the
//! implicit plane, the triangle's barycentric system with its two methods (project to 2D, or
//! edge normals) and implicit surfaces. "The lecture" in these docs is that text. Where the
//! kernels depart from it (a sign slip in its sphere discriminant, a unit direction it assumes,
//! the cancellation in its edge normals), the kernel's documentation says so.
//!
//! # Features
//!
//! - `libm` (default): square roots for `f32` and `f64` without `std`. Without it neither
//!   float implements [`Scalar`] (fixed point needs no `libm`).
//! - `micromath`: the `f32` square root from micromath's estimate refined by Newton steps,
//!   within one ulp; slightly faster than `libm`'s on a Cortex-M4F without `hardware-sqrt`,
//!   slower elsewhere (see [`sqrt`] for the counts).
//! - `hardware-sqrt`: the FPU's `VSQRT.F32` on 32-bit Arm hard-float targets (Cortex-M4F and
//!   up), where `libm`'s square root is software; `libm` elsewhere. It is the crate's only
//!   `unsafe` code: one inline-assembly instruction, tested under QEMU. See [`sqrt`].
//! - `fixed`: the fixed-point scalars [`fixed_point::Q16`] (Q16.16) and [`fixed_point::Q24`]
//!   (Q24.8), on the `fixed` crate.
//! - `heapless`: [`scene::SceneBuffer`], a scene with its capacity in its type.
//! - `glam`, `nalgebra`, `mint`, `bytemuck`: conversions between [`Vec3`] and those crates'
//!   vectors, and `Pod` for loader buffers in place ([`interop`]).
//! - `defmt`: `defmt::Format` for the value types, shapes, hits and errors, for firmware that
//!   logs with defmt.
//! - `reference`: the `f64` test oracle, which uses `std`.
//! - `arbitrary`: `Arbitrary` for the value types and shapes (uses `std`); with `reference`
//!   and `fixed`, [`reference::fuzz`], the bodies of the crate's fuzz targets.
#![no_std]
// The one exception is the `hardware-sqrt` instruction in `sqrt`.
#![deny(unsafe_code)]
#![deny(missing_docs)]
// The docs link to feature-gated items (the oracle, fixed point, the scene buffer); CI checks
// every link with all features, as docs.rs builds them. Without those features the links have
// nothing to point to, which is not an error.
#![cfg_attr(
    not(all(feature = "reference", feature = "fixed", feature = "heapless")),
    allow(rustdoc::broken_intra_doc_links)
)]
// Every rejection is written `!(accept)`, so that a NaN anywhere rejects.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[cfg(any(test, feature = "reference", feature = "arbitrary"))]
extern crate std;

pub mod aabb;
#[cfg(any(feature = "libm", feature = "fixed"))]
pub mod bilinear;
mod bound;
pub mod bvh;
pub mod capsule;
pub mod cone;
pub mod cuboid;
pub mod cylinder;
pub mod disc;
mod error;
#[cfg(feature = "fixed")]
pub mod fixed_point;
mod hit;
pub mod implicit;
pub mod interop;
mod interval;
pub mod parametric;
mod ray;
mod shape;
#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod testing;
mod vec3;

pub mod oriented_box;
pub mod plane;
#[cfg(feature = "reference")]
pub mod reference;
pub mod scalar;
pub mod scene;
pub mod sphere;
#[cfg(feature = "libm")]
pub mod sqrt;
pub mod triangle;

pub use bound::{ErrorBound, Measured};
pub use error::InputError;
pub use hit::Hit;
pub use interval::Interval;
pub use plane::Plane;
pub use ray::Ray;
pub use scalar::{Arithmetic, Exact, Scalar};
pub use shape::Shape;
pub use sphere::Sphere;
pub use triangle::Triangle;
pub use vec3::{Axis, Vec3};

/// The README's examples, run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
