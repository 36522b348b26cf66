//! Möller–Trumbore ray–triangle test.
//!
//! # Method
//!
//! T. Möller and B. Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", *Journal of
//! Graphics Tools* 2(1), 1997. With `e1 = v1 − v0`, `e2 = v2 − v0` and `s = O − v0`, Cramer's
//! rule on `O + tD = v0 + u·e1 + v·e2` is written with two cross products that share work:
//! `p = D × e2`, `q = s × e1`, `det = e1·p`, `u = s·p / det`, `v = D·q / det`,
//! `t = e2·q / det`. Nothing is stored per triangle beyond its vertices.
//!
//! Unlike the paper's code, there is no `|det| < ε` test (it drops small triangles) and no
//! early division: the numerators are compared with `det`, `det·t_min` and `det·t_max` after
//! the determinant's sign is folded into them, as Embree's Möller–Trumbore does.
//!
//! # Exit order
//!
//! 1. `det = e1·(D × e2)`: back face under [`Culling::Back`](super::Culling::Back), or
//!    `|det|` below `MIN_POSITIVE` (parallel ray, degenerate triangle, `NaN`): miss.
//! 2. `u` outside `[0, det]`: miss.
//! 3. `v < 0` or `u + v > det`: miss.
//! 4. `t` outside `[det·t_min, det·t_max]`: miss.
//! 5. Shared acceptance: zero-area or non-finite triangle, `t` rounded out of the interval, or a
//!    non-finite point: miss. One division.
//!
//! Cost of a hit: 27 multiplications for the tests, 6 more for the degeneracy check and
//! normal, one division.
//!
//! # Error bound
//!
//! Measured against [`reference::ray_triangle`](crate::reference) by the differential tests;
//! see [`ERROR_BOUND_F32`] and [`ERROR_BOUND_F64`].

use super::Triangle;
use super::sealed::{Candidate, Numerators, Solve, accept, orient};
use crate::bound::ErrorBound;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Arithmetic, Scalar};

/// Möller–Trumbore (1997), division-free until a hit. The default triangle test.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MollerTrumbore;

/// Measured error of the `f32` test, with the band it holds outside of.
pub const ERROR_BOUND_F32: ErrorBound = ErrorBound {
    band: 16.0 * f32::EPSILON as f64,
    t: 40.0 * f32::EPSILON as f64,
    normal: 2.0 * f32::EPSILON as f64,
    weights: 16.0 * f32::EPSILON as f64,
};

/// Measured error of the `f64` test, with the band it holds outside of.
pub const ERROR_BOUND_F64: ErrorBound = ErrorBound {
    band: 16.0 * f64::EPSILON,
    t: 256.0 * f64::EPSILON,
    normal: 2.0 * f64::EPSILON,
    weights: 24.0 * f64::EPSILON,
};

impl Solve for MollerTrumbore {
    #[inline]
    fn solve<S: Scalar>(
        tri: &Triangle<S>,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<Candidate<S>> {
        let zero = S::Wide::ZERO;
        let e1 = (tri.v1 - tri.v0).widen();
        let e2 = (tri.v2 - tri.v0).widen();
        let d = ray.direction.widen();
        let p = d.cross(e2);
        let (det, sign, front_face) = orient(e1.dot(p), tri.culling)?;
        let s = (ray.origin - tri.v0).widen();
        let u = s.dot(p) * sign;
        if !(u >= zero && u <= det) {
            return None;
        }
        let q = s.cross(e1);
        let v = d.dot(q) * sign;
        if !(v >= zero && u + v <= det) {
            return None;
        }
        let t = e2.dot(q) * sign;
        if !(t >= det * interval.min.widen() && t <= det * interval.max.widen()) {
            return None;
        }
        accept(
            ray,
            interval,
            front_face,
            Numerators { det, t, u, v },
            e1.cross(e2),
        )
    }
}
