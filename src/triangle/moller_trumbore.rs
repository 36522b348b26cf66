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
//!    `|det|` below `MIN_POSITIVE` (parallel ray, degenerate triangle, `NaN`) or not finite:
//!    miss.
//! 2. `u` outside `[0, det]`: miss.
//! 3. `v < 0` or `u + v > det`: miss.
//! 4. `t` outside `[det·t_min, det·t_max]`: miss.
//! 5. Shared acceptance: zero-area or non-finite triangle, `t` rounded out of the interval, or a
//!    non-finite point: miss. One division.
//!
//! Cost: the tests take 24 multiplications (`p` 6, `det` 3, `u` 3, `q` 6, `v` 3, `t` 3), plus
//! 4 to fold in the determinant's sign and 2 for the interval ends; a hit adds 6 for the
//! degeneracy check (and normal), one division and 6 multiplications for `t` and the point.
//!
//! # Error bound
//!
//! Measured by `tests/triangle.rs` against [`reference::ray_triangle`](crate::reference::ray_triangle) on
//! 700,000 cases per type (uniform, slivers, tiny, on and near edges and vertices, origins near
//! the plane, grazing, scaled; a quarter with back-face culling), in the relative units of
//! [`ErrorBound`](crate::ErrorBound):
//!
//! | type | band | t | normal | weights |
//! |------|------|---|--------|---------|
//! | f32 | 16ε | 40ε | 2ε | 12ε |
//! | f64 | 16ε | 512ε | 2ε | 16ε |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured in `f32` and `f64` are in the README's
//! accuracy table, which `.ci/accuracy-table` writes from this test's output.
//!
//! Its `t` is markedly less accurate than [`Cramer`](super::Cramer)'s on slivers: `t = e2·(s ×
//! e1) / e1·(D × e2)` takes numerator and determinant from different cross products, whose
//! rounding does not cancel, where Cramer's `n·s / −n·D` shares `n`.
//!
//! # Domain
//!
//! The one the module [`triangle`](super) states for the numerator tests (*Domain*). The
//! determinant is cubic in the lengths: f32 handles lengths of about 1e-13 to 1e12 when all
//! are alike. Outside it the query is a miss.

use super::common::Triangle;
use super::common::{Candidate, Solve, accept, edges, orient};
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};

/// Möller–Trumbore (1997), division-free until a hit.
///
/// ```
/// use isect::triangle::Triangle;
/// use isect::{Interval, Ray, Vec3};
///
/// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// use isect::triangle::MollerTrumbore;
///
/// let hit = tri.closest_hit_with::<MollerTrumbore>(&down, Interval::FORWARD).unwrap();
/// assert_eq!(hit.t, 1.0);
/// assert!(!tri.any_hit_with::<MollerTrumbore>(&down, Interval::new(0.0, 0.5)));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MollerTrumbore;

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(test MollerTrumbore, "moller_trumbore",
    f32: [16.0, 40.0, 2.0, 12.0], f64: [16.0, 512.0, 2.0, 16.0], Q16: [1.0, 1.0, 2.0, 2.0], Q24: [1.0, 1.0, 2.0, 2.0]);

impl Solve for MollerTrumbore {
    #[inline(always)]
    fn solve<S: Scalar>(
        tri: &Triangle<S>,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<Candidate<S>> {
        let zero = S::E3::ZERO;
        let (v0, e1, e2) = edges(tri, ray, interval)?;
        let d = ray.direction.exact();
        let p = d.cross(e2);
        let (det, sign, front_face) = orient(S::dot21(p, e1), tri.culling)?;
        let s = ray.origin.exact() - v0;
        let u = S::dot21(p, s).flip(sign);
        if !(u >= zero && u <= det) {
            return None;
        }
        let q = s.cross(e1);
        let v = S::dot21(q, d).flip(sign);
        if !(v >= zero && u + v <= det) {
            return None;
        }
        let t = S::dot21(q, e2).flip(sign);
        if !S::ratio_within3(t, det, interval) {
            return None;
        }
        accept(ray, interval, front_face, t, det, [u, v], e1.cross(e2))
    }
}
