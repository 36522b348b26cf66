//! Watertight ray–triangle intersection.
//!
//! # Method
//!
//! S. Woop, C. Benthin and I. Wald, "Watertight Ray/Triangle Intersection", *Journal of
//! Computer Graphics Techniques* 2(1), 2013. Once per ray, the dominant axis `kz` of the
//! direction is found and the other two, `kx` and `ky`, are ordered (swapped when `D[kz] < 0`)
//! so that the winding is preserved; the shear `Sx = D[kx]/D[kz]`, `Sy = D[ky]/D[kz]`,
//! `Sz = 1/D[kz]` maps the ray to the `+z` axis through the origin. Per triangle, the vertices
//! relative to the origin are sheared into 2D and three edge functions are computed,
//! `U = Cx·By − Cy·Bx`, `V = Ax·Cy − Ay·Cx`, `W = Bx·Ay − By·Ax`: twice the signed areas that
//! are the barycentric weights of `v0`, `v1`, `v2` scaled by `det = U + V + W`.
//!
//! Two triangles that share an edge compute that edge's function from the same two sheared
//! vertices, with the operands swapped, and IEEE arithmetic makes `x·y − z·w` exactly
//! `−(z·w − x·y)`: a ray cannot slip between them. When an edge function is exactly zero
//! the paper recomputes all three more precisely (in double precision for floats); here
//! [`Arithmetic::difference_of_products`] does that in every type, so a ray through a shared
//! vertex or along an edge is decided by the exact sign wherever it is representable.
//!
//! The interval test compares `T = U·Az + V·Bz + W·Cz` with `det·t_min` and `det·t_max`; the one
//! division per triangle is paid only by a hit. The per-ray part costs one division and lives
//! in [`WatertightRay`], which a scene can build once and reuse for every triangle.
//!
//! # Exit order
//!
//! Per ray ([`WatertightRay::new`]): a zero or non-finite direction is a miss for every
//! triangle. Per triangle:
//! 1. The edge functions have mixed signs (the ray passes outside an edge), or any is negative
//!    under [`Culling::Back`](super::Culling::Back): miss.
//! 2. `|det|` below `MIN_POSITIVE` or not finite (parallel ray, degenerate triangle): miss.
//! 3. `T` outside `[det·t_min, det·t_max]`: miss.
//! 4. Shared acceptance, one division.
//!
//! # Error bound
//!
//! Measured by `tests/triangle.rs` on the same 700,000 cases per type as the other tests, in
//! the relative units of [`ErrorBound`]:
//!
//! | type | band | widest disagreement | t: measured, bound | normal | weights |
//! |------|------|---------------------|--------------------|--------|---------|
//! | f32  | 16ε  | 0.39ε               | 5.6ε, 10ε          | 1.1ε, 2ε | 1.8ε, 4ε |
//! | f64  | 16ε  | 0.38ε               | 94.4ε, 160ε        | 1.2ε, 2ε | 1.9ε, 4ε |
//!
//! Its hit/miss decisions are the most accurate of the five tests; its `t` on slivers, like
//! Möller–Trumbore's, takes numerator and determinant from different sums.
//! The leak test in `tests/leaks.rs` finds no ray that passes between the triangles of a
//! closed mesh.
//!
//! In fixed point the per-ray shear is a quotient rounded to the wide type (Q96.32 for
//! Q24.8): with directions of the domain's size rather than about unit length, `t` errs by up
//! to 9.4 steps in Q24.8 (measured at the domain's corners in `tests/domain.rs`), against half
//! a step for the other tests.
//!
//! # Domain
//!
//! The edge functions are quadratic in lengths measured in the ray's sheared frame, so the
//! test keeps working where the cubic determinants of the other tests underflow or overflow:
//! a direction is usable if its largest component is at least `MIN_POSITIVE`.

use super::Triangle;
use super::sealed::{Candidate, Quotients, Solve, accept_wide, orient, within_wide};
use crate::bound::ErrorBound;
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Arithmetic, Exact, Scalar};
use crate::vec3::{Axis, Vec3};

/// Woop, Benthin and Wald's watertight test (2013), with the per-ray work redone per query.
///
/// To test one ray against many triangles, build a [`WatertightRay`] once instead.
///
/// ```
/// use isect::triangle::Triangle;
/// use isect::{Interval, Ray, Vec3};
///
/// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// use isect::triangle::Watertight;
///
/// let hit = tri.closest_hit_with::<Watertight>(&down, Interval::FORWARD).unwrap();
/// assert_eq!(hit.t, 1.0);
/// assert!(!tri.any_hit_with::<Watertight>(&down, Interval::new(0.0, 0.5)));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Watertight;

/// Measured error of the `f32` test, with the band it holds outside of.
pub const ERROR_BOUND_F32: ErrorBound =
    ErrorBound::in_units(f32::EPSILON as f64, 16.0, 10.0, 2.0, 4.0);

/// Measured error of the `f64` test, with the band it holds outside of.
pub const ERROR_BOUND_F64: ErrorBound = ErrorBound::in_units(f64::EPSILON, 16.0, 160.0, 2.0, 4.0);

/// Measured error of the [`Q16`](crate::fixed_point::Q16) kernel, in absolute units (see
/// [`ErrorBound`]), with the band it holds outside of.
#[cfg(feature = "fixed")]
pub const ERROR_BOUND_Q16: ErrorBound = ErrorBound::in_units(1.0 / 65536.0, 4.0, 1.0, 2.0, 2.0);

/// Measured error of the [`Q24`](crate::fixed_point::Q24) kernel, in absolute units (see
/// [`ErrorBound`]), with the band it holds outside of.
#[cfg(feature = "fixed")]
pub const ERROR_BOUND_Q24: ErrorBound = ErrorBound::in_units(1.0 / 256.0, 4.0, 1.0, 2.0, 2.0);

/// A ray prepared for the watertight test: its axis permutation and shear.
///
/// ```
/// use isect::triangle::{Triangle, WatertightRay};
/// use isect::{Interval, Ray, Vec3};
///
/// let ray = Ray::new(Vec3::new(0.25f32, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// let prepared = WatertightRay::new(&ray).unwrap();
/// let tri = Triangle::new(Vec3::ZERO, Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// let hit = prepared.closest_hit(&tri, Interval::FORWARD).unwrap();
/// assert_eq!((hit.t, hit.barycentric), (1.0, Some([0.5, 0.25, 0.25])));
///
/// // A zero direction cannot be prepared: it hits nothing.
/// assert!(WatertightRay::new(&Ray::new(Vec3::ZERO, Vec3::<f32>::ZERO)).is_none());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WatertightRay<S: Scalar> {
    ray: Ray<S>,
    kx: Axis,
    ky: Axis,
    kz: Axis,
    /// `(Sx, Sy, Sz) = (D[kx], D[ky], 1) / D[kz]`.
    shear: Vec3<S::Wide>,
}

impl<S: Scalar> WatertightRay<S> {
    /// Prepares `ray`; `None` if its direction is zero or not finite, which no triangle hits.
    ///
    /// ```
    /// use isect::triangle::Triangle;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// use isect::triangle::WatertightRay;
    ///
    /// assert!(WatertightRay::new(&down).is_some());
    /// assert!(WatertightRay::new(&Ray::new(Vec3::ZERO, Vec3::<f32>::ZERO)).is_none());
    /// ```
    #[inline]
    pub fn new(ray: &Ray<S>) -> Option<Self> {
        let d = ray.direction.widen();
        if !d.is_finite() {
            return None;
        }
        let kz = d.dominant_axis();
        let (kx, ky) = if d.get(kz) < S::Wide::ZERO {
            (kz.next().next(), kz.next())
        } else {
            (kz.next(), kz.next().next())
        };
        let dz = d.get(kz);
        if !(dz.abs() >= S::Wide::MIN_POSITIVE) {
            return None;
        }
        let [sx, sy, sz] = S::Wide::quotients([d.get(kx), d.get(ky), S::Wide::ONE], dz);
        let shear = Vec3::new(sx, sy, sz);
        Some(Self {
            ray: *ray,
            kx,
            ky,
            kz,
            shear,
        })
    }

    /// The hit on `tri` in `interval`, with the full [`Hit`].
    ///
    /// ```
    /// use isect::triangle::Triangle;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// use isect::triangle::WatertightRay;
    ///
    /// let prepared = WatertightRay::new(&down).unwrap();
    /// let hit = prepared.closest_hit(&tri, Interval::FORWARD).unwrap();
    /// assert_eq!((hit.t, hit.barycentric), (1.0, Some([0.5, 0.25, 0.25])));
    /// ```
    #[inline]
    pub fn closest_hit(&self, tri: &Triangle<S>, interval: Interval<S>) -> Option<Hit<S>> {
        self.solve(tri, interval)?.into_hit()
    }

    /// Whether `tri` is hit in `interval`.
    ///
    /// ```
    /// use isect::triangle::Triangle;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// use isect::triangle::WatertightRay;
    ///
    /// let prepared = WatertightRay::new(&down).unwrap();
    /// assert!(prepared.any_hit(&tri, Interval::FORWARD));
    /// assert!(!prepared.any_hit(&tri, Interval::new(2.0, 3.0)));
    /// ```
    #[inline]
    pub fn any_hit(&self, tri: &Triangle<S>, interval: Interval<S>) -> bool {
        self.solve(tri, interval).is_some()
    }

    /// A vertex relative to the origin, sheared: `(x, y, z)` with the ray along `+z`.
    #[inline]
    fn shear(&self, vertex: Vec3<S>) -> Vec3<S::Wide> {
        let p = (vertex - self.ray.origin).widen();
        let z = p.get(self.kz);
        Vec3::new(
            p.get(self.kx) - self.shear.x * z,
            p.get(self.ky) - self.shear.y * z,
            self.shear.z * z,
        )
    }

    #[inline]
    fn solve(
        &self,
        tri: &Triangle<S>,
        interval: Interval<S>,
    ) -> Option<Candidate<S, Quotients<S>>> {
        let zero = S::Wide::ZERO;
        let (a, b, c) = (self.shear(tri.v0), self.shear(tri.v1), self.shear(tri.v2));
        let mut u = c.x * b.y - c.y * b.x;
        let mut v = a.x * c.y - a.y * c.x;
        let mut w = b.x * a.y - b.y * a.x;
        if u == zero || v == zero || w == zero {
            u = S::Wide::difference_of_products(c.x, b.y, c.y, b.x);
            v = S::Wide::difference_of_products(a.x, c.y, a.y, c.x);
            w = S::Wide::difference_of_products(b.x, a.y, b.y, a.x);
        }
        let negative = u < zero || v < zero || w < zero;
        let positive = u > zero || v > zero || w > zero;
        if negative && positive {
            return None;
        }
        let (det, sign, front_face) = orient(u + v + w, tri.culling)?;
        let t = (u * a.z + v * b.z + w * c.z).flip(sign);
        if !within_wide(t, det, interval) {
            return None;
        }
        let (v, w) = (v.flip(sign), w.flip(sign));
        let [t, v, w] = S::Wide::quotients([t, v, w], det);
        let normal = (tri.v1 - tri.v0).widen().cross((tri.v2 - tri.v0).widen());
        accept_wide(&self.ray, interval, front_face, t, [v, w], normal)
    }
}

impl Solve for Watertight {
    type Rest<S: Scalar> = Quotients<S>;

    #[inline]
    fn solve<S: Scalar>(
        tri: &Triangle<S>,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<Candidate<S, Quotients<S>>> {
        WatertightRay::new(ray)?.solve(tri, interval)
    }
}
