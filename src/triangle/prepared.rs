//! [The lecture](crate#the-lecture)'s second method: a prepared triangle whose edge normals give the barycentric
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
//! flag, **52 bytes in `f32`, 104 in `f64`**, against 40 (80) for a
//! [`Triangle`](super::Triangle). Its constructors are `const fn` in every numeric type, so a
//! firmware scene can keep prepared triangles in a `static` in flash.
//!
//! In fixed point, the edge normals `(e2 × n)/|n|²` are not integers of any bounded degree
//! (as numerators they are of degree five). A fixed-point `PreparedTriangle` stores the exact
//! `n = e1 × e2` (three `i64`), `e2` and `−e1` instead, **64 bytes in Q16.16 and Q24.8**, and
//! decides on the exact edge numerators `(D × e2)·s` and `(D × −e1)·s` over the same
//! determinant, which are what the edge normals' weights are times `det`
//! ([`Scalar::prepared_weights`]: as `e2·(s × D)` and `−e1·(s × D)`, one cross product for
//! both). Its decisions are exact, like Cramer's, and it saves the
//! normal's cross product and the triangle's domain check per query (the constructor makes a
//! triangle with a vertex outside the domain one that is never hit).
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
//! the relative units of [`ErrorBound`](crate::ErrorBound); the rounding of the precomputed edge normals is part
//! of it:
//!
//! | type | band | t | normal | weights |
//! |------|------|---|--------|---------|
//! | f32 | 16ε | 4ε | 2ε | 16ε |
//! | f64 | 16ε | 4ε | 2ε | 16ε |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured in `f32` and `f64` are in the README's
//! accuracy table, which `.ci/accuracy-table` writes from this test's output.
//!
//! The edge normals are the lecture's vectors, but computed as `(e2 × n)/|n|²` and
//! `(n × e1)/|n|²`: on slivers the lecture's `e1 − (e1·e2/|e2|²)·e2` subtracts nearly equal
//! vectors, and with it the widest hit/miss disagreement measured 40ε in both types, outside
//! the 16ε band.
//!
//! # Domain
//!
//! In fixed point, the vertices and the ray's origin and direction within
//! [`Scalar::DOMAIN`], as for every exact test; decisions are exact there.
//!
//! In floats: the stored normal `n` (of the edges rescaled to a largest component of one) and
//! edge normals `a`, `b` normal and finite, with their sum `a + b` (the weight of `v0`, which
//! on a sliver is far shorter than either) keeping at least eight bits against the same vector
//! formed directly from `v2 − v1` (where not, the triangle prepares to one that is never hit:
//! in `f32` a sliver whose condition number is beyond about 2¹⁵, in `f64` about 2⁴⁴);
//! `det = n·D` normal and finite; `n·D`, `n·s` and the weight numerators' `a·s`, `a·D`,
//! `det·(a·s)`, `t·(a·D)` (and `b`'s) finite with every product zero or normal
//! ([`Scalar::prepared_weights`]: the query misses where one lost digits to underflow); a root
//! normal or zero with a finite point. The weight of `v0`, `1 − α − β`, is formed from the
//! other two, whose rounding its own height (on a sliver far longer than theirs) can magnify
//! beyond the band when the ray comes from far away: where it is within that rounding of zero,
//! it is formed again in twice the type's precision from the stored edge normals, and the
//! query misses only if that cannot tell either. Edges of any representable length work.
//! `tests/extreme.rs` finds no wrong hit and no wrong miss inside this domain (10⁶ `f32` cases
//! across the exponent range, 10⁶ `f64` scaled across it).

use super::common::Culling;
use super::common::{Candidate, Crossing, accept, accept_sure, cross_plane};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::shape::Shape;
use crate::vec3::Vec3;

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(shape PreparedTriangle, "prepared",
    f32: [16.0, 4.0, 2.0, 16.0], f64: [16.0, 4.0, 2.0, 16.0], Q16: [1.0, 1.0, 2.0, 2.0], Q24: [1.0, 1.0, 2.0, 2.0]);

/// A triangle prepared for the prepared test.
///
/// ```
/// use isect::triangle::PreparedTriangle;
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// static TRI: PreparedTriangle<f32> = PreparedTriangle::<f32>::const_new(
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
    /// `e1 × e2` (of the rescaled edges for floats, exact for fixed point).
    normal: Vec3<S::E2>,
    /// For the weight of `v1` ([`Scalar::prepared_weights`]): the scaled edge normal for floats,
    /// `e2` for fixed point.
    alpha: Vec3<S::E1>,
    /// For the weight of `v2`: the scaled edge normal for floats, `−e1` for fixed point.
    beta: Vec3<S::E1>,
    culling: Culling,
    /// Floats: `v0`'s height is over four times another's (`|a + b| < max(|a|, |b|)/4`), so
    /// the rounding of the other weights, which `v0`'s is formed from, is magnified in it
    /// ([`Scalar::prepared_weights`] then bounds it). In the padding: no larger.
    sliver: bool,
}

#[cfg(feature = "libm")]
macro_rules! impl_prepare {
    ($t:ty) => {
        impl PreparedTriangle<$t> {
            /// [`PreparedTriangle::new`] as a `const fn`, for a `static`.
            ///
            /// ```
            /// use isect::triangle::PreparedTriangle;
            /// use isect::{Interval, Ray, Shape, Vec3};
            ///
            /// static TRI: PreparedTriangle<f32> =
            ///     PreparedTriangle::<f32>::const_new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
            /// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
            /// assert_eq!(TRI.closest_hit(&down, Interval::FORWARD).unwrap().t, 1.0);
            /// let flat = PreparedTriangle::new(Vec3::ZERO, Vec3::new(1.0f32, 1.0, 1.0), Vec3::new(2.0, 2.0, 2.0));
            /// assert!(!flat.any_hit(&down, Interval::FORWARD));
            /// ```
            pub const fn const_new(v0: Vec3<$t>, v1: Vec3<$t>, v2: Vec3<$t>) -> Self {
                Self::prepare(v0, v1, v2)
            }
        }
    };
}

/// The precomputation, in the type itself.
#[cfg(feature = "libm")]
macro_rules! impl_prepare_here {
    ($t:ty) => {
        impl PreparedTriangle<$t> {
            /// The weight of `v0` is `1 − α − β`, from the stored edge normals' sum, which on a
            /// sliver is far shorter than either (by about the condition number): where that
            /// sum, against the same vector formed directly from `v2 − v1`, keeps fewer than
            /// eight bits, a distant ray would find the weight as 1 whatever its true value, so
            /// the triangle prepares to one that is never hit (a zero normal), like a
            /// degenerate one.
            const fn prepare(v0: Vec3<$t>, v1: Vec3<$t>, v2: Vec3<$t>) -> Self {
                // Edges scaled to a largest component of one, so that |n|², quartic in the
                // lengths, neither underflows nor overflows.
                let (e1, e2) = (v1.const_sub(v0), v2.const_sub(v0));
                let k = 1.0 / e1.const_max_abs().max(e2.const_max_abs());
                let (e1, e2) = (e1.const_scale(k), e2.const_scale(k));
                let n = e1.const_cross(e2);
                let inv = k / n.const_dot(n);
                let alpha = e2.const_cross(n).const_scale(inv);
                let beta = n.const_cross(e1).const_scale(inv);
                // α + β, without the cancellation: (e2 − e1) × n, from v2 − v1.
                let direct = v2
                    .const_sub(v1)
                    .const_scale(k)
                    .const_cross(n)
                    .const_scale(inv);
                let error = alpha.const_add(beta).const_sub(direct).const_max_abs();
                let kept = error <= direct.const_max_abs() / 256.0;
                let longest = alpha.const_max_abs().max(beta.const_max_abs());
                Self {
                    v0,
                    // Not for NaN (a degenerate triangle) either: never hit.
                    normal: if kept { n } else { Vec3::new(0.0, 0.0, 0.0) },
                    alpha,
                    beta,
                    culling: Culling::Off,
                    sliver: direct.const_max_abs() < longest / 4.0,
                }
            }
        }
    };
}

#[cfg(feature = "libm")]
impl_prepare_here!(f32);
#[cfg(feature = "libm")]
impl_prepare_here!(f64);

#[cfg(feature = "libm")]
impl_prepare!(f32);
#[cfg(feature = "libm")]
impl_prepare!(f64);

impl<S: Scalar> From<super::common::Triangle<S>> for PreparedTriangle<S> {
    fn from(tri: super::common::Triangle<S>) -> Self {
        Self::new(tri.v0, tri.v1, tri.v2).with_culling(tri.culling)
    }
}

/// The first vertex and the culling; the prepared vectors are of no use in a log.
#[cfg(feature = "defmt")]
impl<S: Scalar + defmt::Format> defmt::Format for PreparedTriangle<S> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(
            f,
            "PreparedTriangle {{ v0: {}, culling: {} }}",
            self.v0,
            self.culling
        )
    }
}

impl<S: Scalar> PreparedTriangle<S> {
    /// A prepared triangle from its stored parts, hit from both sides: for a scalar type's own
    /// preparation (fixed point's, in its module).
    #[cfg(feature = "fixed")]
    pub(crate) const fn from_parts(
        v0: Vec3<S>,
        normal: Vec3<S::E2>,
        [alpha, beta]: [Vec3<S::E1>; 2],
        sliver: bool,
    ) -> Self {
        Self {
            v0,
            normal,
            alpha,
            beta,
            culling: Culling::Off,
            sliver,
        }
    }

    /// Prepares the triangle `v0, v1, v2`, hit from both sides. A degenerate triangle
    /// prepares to one that is never hit. In a `static`, use the type's `const fn`
    /// `PreparedTriangle::<T>::const_new`.
    ///
    /// ```
    /// use isect::triangle::PreparedTriangle;
    /// use isect::{Interval, Ray, Shape, Vec3};
    ///
    /// let tri = PreparedTriangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// assert_eq!(tri.closest_hit(&down, Interval::FORWARD).unwrap().t, 1.0);
    /// ```
    #[must_use]
    pub fn new(v0: Vec3<S>, v1: Vec3<S>, v2: Vec3<S>) -> Self {
        S::prepare_triangle(v0, v1, v2)
    }

    /// The same triangle with another culling mode.
    ///
    /// ```
    /// use isect::triangle::{Culling, PreparedTriangle};
    /// use isect::{Interval, Ray, Shape, Vec3};
    ///
    /// let tri = PreparedTriangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let up = Ray::new(Vec3::new(0.25, 0.25, -1.0), Vec3::new(0.0, 0.0, 1.0));
    /// assert!(tri.any_hit(&up, Interval::FORWARD));
    /// assert!(!tri.with_culling(Culling::Back).any_hit(&up, Interval::FORWARD));
    /// ```
    #[must_use]
    pub const fn with_culling(self, culling: Culling) -> Self {
        Self { culling, ..self }
    }

    /// The first vertex, the one prepared triangle keeps.
    ///
    /// ```
    /// use isect::triangle::PreparedTriangle;
    /// use isect::Vec3;
    ///
    /// let tri = PreparedTriangle::new(Vec3::new(1.0f32, 0.0, 0.0), Vec3::new(2.0, 0.0, 0.0), Vec3::new(1.0, 1.0, 0.0));
    /// assert_eq!(tri.v0(), Vec3::new(1.0, 0.0, 0.0));
    /// ```
    #[must_use]
    pub const fn v0(&self) -> Vec3<S> {
        self.v0
    }

    /// [`PreparedTriangle::solve`], a miss where its `t` numerator or determinant lost digits to
    /// underflow (floats; a ray that starts on its plane included; its weights are checked in
    /// [`Scalar::prepared_weights`]): it keeps no vertices to solve again at a safer scale.
    #[inline]
    fn resolved(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Candidate<S>> {
        self.solve(ray, interval).filter(Candidate::t_is_sure)
    }

    #[inline]
    fn solve(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Candidate<S>> {
        let zero = S::E3::ZERO;
        if !ray.admitted(interval) {
            return None;
        }
        let n = self.normal;
        let Crossing {
            s,
            d,
            det,
            sign,
            t,
            front_face,
        } = cross_plane(n, self.v0.exact(), self.culling, ray, interval)?;
        let edges = [self.alpha, self.beta];
        let [alpha, beta] = S::prepared_weights(edges, s, d, (det, t, sign), self.sliver)?;
        if !(beta >= zero && alpha + beta <= det) {
            return None;
        }
        if S::EXACT_HITS {
            return accept(ray, interval, front_face, t, det, [alpha, beta], n);
        }
        // `t·det` and `det` are dot products with the stored normal, the weights of the
        // stored edge normals: sure unless one of their products underflowed.
        let t_sure = S::dot21_resolved(n, d, det) & S::dot21_resolved(n, s, t);
        accept_sure(
            ray,
            interval,
            front_face,
            t,
            det,
            (t_sure, true),
            ([alpha, beta], n),
        )
    }
}

impl<S: Scalar> Shape<S> for PreparedTriangle<S> {
    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        self.resolved(ray, interval)?.into_hit_prepared(ray)
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.resolved(ray, interval).is_some()
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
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
            64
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
            PreparedTriangle::new(p, p, p),
            PreparedTriangle::new(Vec3::ZERO, p, p * 2.0),
            PreparedTriangle::new(Vec3::ZERO, Vec3::ZERO, p),
        ] {
            assert_eq!(tri.closest_hit(&ray, Interval::FORWARD), None);
            assert!(!tri.any_hit(&ray, Interval::FORWARD));
        }
    }
}
