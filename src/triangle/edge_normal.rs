//! The lecture's second method: a prepared triangle whose edge normals give the barycentric
//! weights as dot products.
//!
//! # Method
//!
//! For the edge `e2 = v2 − v0`, the lecture's in-plane normal `n = e1 − (e1·e2/|e2|²)·e2` is
//! orthogonal to `e2` and points towards `v1`, so `(P − v0)·n ≥ 0` says that `P` lies on
//! `v1`'s side of that edge. Scaled by `1/(n·e1)`, `(P − v0)·n` is the barycentric weight of
//! `v1` itself; the same construction on `e1` gives the weight of `v2`. Havel and Herout
//! ("Yet Faster Ray-Triangle Intersection (Using SSE4)", *IEEE TVCG* 16(3), 2010) publish the
//! same precomputation, written as `(e2 × n)/|n|²`, the form used here (see *Error bound*).
//!
//! A [`PreparedTriangle`] stores `v0`, the plane normal `n = e1 × e2` (of the edges rescaled
//! to a largest component of one) and the two scaled edge normals: 12 scalars and the culling
//! flag, **52 bytes in `f32`, 104 in `f64`**, against 40
//! (80) for a [`Triangle`](super::Triangle). The three vectors are kept in the scalar's wide type, which for
//! floats is the type itself and for fixed point keeps the test exact: 160 bytes in Q16.16. Its constructors are `const fn`, so a firmware
//! scene can keep prepared triangles in a `static` in flash.
//!
//! Per query, `t = n·s / −n·D` with `s = O − v0`, and with `P − v0 = s + tD` the weights are
//! `α = n_α·s + t·(n_α·D)`. Multiplied through by the determinant `−n·D`, every test is a
//! comparison of numerators, so no miss divides, and no cross product is computed at all.
//! With `n` rescaled, the determinant is linear in `|D|` rather than cubic in the lengths, so
//! this test, like the watertight one, keeps working where the others' determinants underflow
//! or overflow.
//!
//! # Exit order
//!
//! 1. `det = −n·D`: back face under [`Culling::Back`], or `|det|` below
//!    `MIN_POSITIVE` or not finite (parallel ray, degenerate triangle, `NaN`): miss.
//! 2. `t` outside `[det·t_min, det·t_max]`: miss.
//! 3. `α` outside `[0, det]`: miss.
//! 4. `β < 0` or `α + β > det`: miss.
//! 5. Shared acceptance, one division.
//!
//! Cost: 22 multiplications for the tests (6 dot products and 4 products), plus sign and
//! interval products; a hit adds one division and the normal's normalisation.
//!
//! # Error bound
//!
//! Measured by `tests/triangle.rs` on the same 700,000 cases per type as the other tests, in
//! the relative units of [`ErrorBound`]; the rounding of the precomputed edge normals is part
//! of it:
//!
//! | type | band | widest disagreement | t: measured, bound | normal | weights |
//! |------|------|---------------------|--------------------|--------|---------|
//! | f32  | 16ε  | 1.0ε                | 1.9ε, 4ε           | 1.1ε, 2ε | 9.5ε, 16ε |
//! | f64  | 16ε  | 0.99ε               | 2.1ε, 4ε           | 1.3ε, 2ε | 9.1ε, 16ε |
//!
//! The edge normals are the lecture's vectors, but computed as `(e2 × n)/|n|²` and
//! `(n × e1)/|n|²`: on slivers the lecture's `e1 − (e1·e2/|e2|²)·e2` subtracts nearly equal
//! vectors, and with it the widest hit/miss disagreement measured 40ε in both types, outside
//! the 16ε band.
//!
//! # Domain
//!
//! In fixed point the edge normals, of size `1/length`, keep the wide type's fractional bits
//! (64 for Q16.16, 32 for Q24.8): in Q24.8 the test holds its bounds on triangles up to about
//! 2¹² units, and at the corners of the full domain (edges of 2²¹) its hit/miss decisions were
//! measured to err by up to 1,000 units. For large Q24.8 scenes, use [`Cramer`](super::Cramer)
//! or [`Watertight`](super::Watertight), whose decisions are exact there.
//!
//! The direction's component along the (rescaled, roughly unit) normal at least
//! `MIN_POSITIVE`, and the products of the rescaled quantities finite: edges of any
//! representable length work.

use super::Culling;
use super::sealed::{Candidate, Quotients, accept_wide, cross_plane_wide};
use crate::bound::ErrorBound;
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Arithmetic, Exact, Scalar};
use crate::shape::Shape;
use crate::vec3::Vec3;

/// Measured error of the `f32` test, with the band it holds outside of.
pub const ERROR_BOUND_F32: ErrorBound =
    ErrorBound::in_units(f32::EPSILON as f64, 16.0, 4.0, 2.0, 16.0);

/// Measured error of the `f64` test, with the band it holds outside of.
pub const ERROR_BOUND_F64: ErrorBound = ErrorBound::in_units(f64::EPSILON, 16.0, 4.0, 2.0, 16.0);

/// Measured error of the [`Q16`](crate::fixed_point::Q16) kernel, in absolute units (see
/// [`ErrorBound`]), with the band it holds outside of.
#[cfg(feature = "fixed")]
pub const ERROR_BOUND_Q16: ErrorBound = ErrorBound::in_units(1.0 / 65536.0, 1.0, 1.0, 2.0, 2.0);

/// Measured error of the [`Q24`](crate::fixed_point::Q24) kernel, in absolute units (see
/// [`ErrorBound`]), with the band it holds outside of.
#[cfg(feature = "fixed")]
pub const ERROR_BOUND_Q24: ErrorBound = ErrorBound::in_units(1.0 / 256.0, 1.0, 1.0, 2.0, 2.0);

/// A triangle prepared for the edge-normal test.
///
/// ```
/// use isect::triangle::PreparedTriangle;
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// static TRI: PreparedTriangle<f32> = PreparedTriangle::<f32>::new(
///     Vec3::new(0.0, 0.0, 0.0),
///     Vec3::new(2.0, 0.0, 0.0),
///     Vec3::new(0.0, 2.0, 0.0),
/// );
/// assert_eq!(core::mem::size_of::<PreparedTriangle<f32>>(), 52);
///
/// let ray = Ray::new(Vec3::new(0.5, 0.5, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// let hit = TRI.closest_hit(&ray, Interval::FORWARD).unwrap();
/// assert_eq!((hit.t, hit.barycentric), (1.0, Some([0.5, 0.25, 0.25])));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PreparedTriangle<S: Scalar> {
    v0: Vec3<S>,
    /// `e1 × e2` (rescaled for floats, unit length for fixed point).
    normal: Vec3<S::Wide>,
    /// Dotted with `P − v0`, the weight of `v1`.
    alpha: Vec3<S::Wide>,
    /// Dotted with `P − v0`, the weight of `v2`.
    beta: Vec3<S::Wide>,
    culling: Culling,
}

#[cfg(feature = "libm")]
macro_rules! impl_prepare {
    ($t:ty) => {
        impl PreparedTriangle<$t> {
            /// Prepares the triangle `v0, v1, v2`, hit from both sides. A degenerate triangle
            /// prepares to one that is never hit.
            ///
            /// ```
            /// use isect::triangle::PreparedTriangle;
            /// use isect::{Interval, Ray, Shape, Vec3};
            ///
            /// static TRI: PreparedTriangle<f32> =
            ///     PreparedTriangle::<f32>::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
            /// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
            /// assert_eq!(TRI.closest_hit(&down, Interval::FORWARD).unwrap().t, 1.0);
            /// let flat = PreparedTriangle::<f32>::new(Vec3::ZERO, Vec3::new(1.0f32, 1.0, 1.0), Vec3::new(2.0, 2.0, 2.0));
            /// assert!(!flat.any_hit(&down, Interval::FORWARD));
            /// ```
            pub const fn new(v0: Vec3<$t>, v1: Vec3<$t>, v2: Vec3<$t>) -> Self {
                // Edges scaled to a largest component of one, so that |n|², quartic in the
                // lengths, neither underflows nor overflows.
                let (e1, e2) = (v1.const_sub(v0), v2.const_sub(v0));
                let k = 1.0 / e1.const_max_abs().max(e2.const_max_abs());
                let (e1, e2) = (e1.const_scale(k), e2.const_scale(k));
                let n = e1.const_cross(e2);
                let inv = k / n.const_dot(n);
                Self {
                    v0,
                    normal: n,
                    alpha: e2.const_cross(n).const_scale(inv),
                    beta: n.const_cross(e1).const_scale(inv),
                    culling: Culling::Off,
                }
            }

            /// The same triangle with another culling mode.
            ///
            /// ```
            /// use isect::triangle::{Culling, PreparedTriangle};
            /// use isect::{Interval, Ray, Shape, Vec3};
            ///
            /// let tri = PreparedTriangle::<f32>::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
            /// let up = Ray::new(Vec3::new(0.25, 0.25, -1.0), Vec3::new(0.0, 0.0, 1.0));
            /// assert!(tri.any_hit(&up, Interval::FORWARD));
            /// assert!(!tri.with_culling(Culling::Back).any_hit(&up, Interval::FORWARD));
            /// ```
            pub const fn with_culling(self, culling: Culling) -> Self {
                Self { culling, ..self }
            }
        }

        impl From<super::Triangle<$t>> for PreparedTriangle<$t> {
            fn from(tri: super::Triangle<$t>) -> Self {
                Self::new(tri.v0, tri.v1, tri.v2).with_culling(tri.culling)
            }
        }
    };
}

#[cfg(feature = "libm")]
impl_prepare!(f32);
#[cfg(feature = "libm")]
impl_prepare!(f64);

/// Fixed-point arithmetic cannot run in a `const fn` (its operators are trait methods), so
/// fixed-point triangles are prepared at run time. The wide type makes `n`, `e2 × n`, `n × e1`
/// and `|n|²` exact, so no rescaling is needed, and the prepared vectors are kept in it: rounded
/// to the narrow type, they cost the test its exactness (measured: hit/miss disagreements 72
/// steps from the boundary in Q16.16).
#[cfg(feature = "fixed")]
macro_rules! impl_prepare_at_run_time {
    ($t:ty) => {
        impl From<super::Triangle<$t>> for PreparedTriangle<$t> {
            fn from(tri: super::Triangle<$t>) -> Self {
                let e1 = (tri.v1 - tri.v0).widen();
                let e2 = (tri.v2 - tri.v0).widen();
                let n = e1.cross(e2);
                let n2 = n.length_squared();
                Self {
                    v0: tri.v0,
                    normal: n,
                    alpha: e2.cross(n) / n2,
                    beta: n.cross(e1) / n2,
                    culling: tri.culling,
                }
            }
        }
    };
}

#[cfg(feature = "fixed")]
impl_prepare_at_run_time!(crate::fixed_point::Q16);
#[cfg(feature = "fixed")]
impl_prepare_at_run_time!(crate::fixed_point::Q24);

impl<S: Scalar> PreparedTriangle<S> {
    #[inline]
    fn solve(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Candidate<S, Quotients<S>>> {
        let zero = S::Wide::ZERO;
        let n = self.normal;
        let (s, d, det, t, front_face) = cross_plane_wide(n, self.v0, self.culling, ray, interval)?;
        let (na, nb) = (self.alpha, self.beta);
        let alpha = det * na.dot(s) + t * na.dot(d);
        if !(alpha >= zero && alpha <= det) {
            return None;
        }
        let beta = det * nb.dot(s) + t * nb.dot(d);
        if !(beta >= zero && alpha + beta <= det) {
            return None;
        }
        let [t, alpha, beta] = S::Wide::quotients([t, alpha, beta], det);
        accept_wide(ray, interval, front_face, t, [alpha, beta], n)
    }
}

impl<S: Scalar> Shape<S> for PreparedTriangle<S> {
    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        self.solve(ray, interval)?.into_hit()
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.solve(ray, interval).is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::triangle::Triangle;

    #[test]
    fn prepared_size_is_as_documented() {
        assert_eq!(core::mem::size_of::<PreparedTriangle<f32>>(), 52);
        assert_eq!(core::mem::size_of::<PreparedTriangle<f64>>(), 104);
        assert_eq!(core::mem::size_of::<Triangle<f32>>(), 40);
        assert_eq!(core::mem::size_of::<Triangle<f64>>(), 80);
        #[cfg(feature = "fixed")]
        assert_eq!(
            core::mem::size_of::<PreparedTriangle<crate::fixed_point::Q16>>(),
            160
        );
    }

    #[test]
    fn edge_normals_are_the_barycentric_weights() {
        let (v0, v1, v2) = (
            Vec3::new(1.0, 1.0, 0.0),
            Vec3::new(4.0, 2.0, 0.0),
            Vec3::new(2.0, 5.0, 1.0),
        );
        let p = PreparedTriangle::<f64>::new(v0, v1, v2);
        assert!((p.alpha.dot(v1 - v0) - 1.0).abs() < 1e-15);
        assert!(p.alpha.dot(v2 - v0).abs() < 1e-15);
        assert!((p.beta.dot(v2 - v0) - 1.0).abs() < 1e-15);
        assert!(p.beta.dot(v1 - v0).abs() < 1e-15);
    }

    #[test]
    fn degenerate_triangles_prepare_to_misses() {
        let p = Vec3::new(1.0f32, 1.0, 1.0);
        let ray = Ray::new(Vec3::new(1.0, 1.0, 3.0), Vec3::new(0.0, 0.0, -1.0));
        for tri in [
            PreparedTriangle::<f32>::new(p, p, p),
            PreparedTriangle::<f32>::new(Vec3::ZERO, p, p * 2.0),
            PreparedTriangle::<f32>::new(Vec3::ZERO, Vec3::ZERO, p),
        ] {
            assert_eq!(tri.closest_hit(&ray, Interval::FORWARD), None);
            assert!(!tri.any_hit(&ray, Interval::FORWARD));
        }
    }
}
