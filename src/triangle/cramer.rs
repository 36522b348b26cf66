//! [The lecture](crate#the-lecture)'s barycentric solve by Cramer's rule, in its early-exit order.
//!
//! # Method
//!
//! Setting the ray `O + tD` equal to the triangle `v0 + α(v1 − v0) + β(v2 − v0)` gives the
//! 3×3 system `[e1 e2 −D]·(α, β, t) = s` with `e1 = v1 − v0`, `e2 = v2 − v0`, `s = O − v0`.
//! Cramer's rule solves it with scalar triple products (the lecture's "3 equations with 3
//! unknowns"); see e.g. Shirley and Marschner, *Fundamentals of Computer Graphics*, 3rd ed.,
//! §4.4.2. With `n = e1 × e2`: `det = −n·D`, `t = n·s / det`, `α = s·(D × e2) / det`,
//! `β = D·(s × e1) / det`.
//!
//! The lecture's order computes `t` first, then `α`, then `β`, rejecting after each, so a ray
//! whose plane hit is outside the interval costs only `n`, `det` and `t`. The lecture's tests
//! `0 ≤ α ≤ 1` and `0 ≤ β ≤ 1 − α` become `0 ≤ α_num ≤ det` and `0 ≤ β_num ≤ det − α_num`,
//! with the determinant's sign folded in, so no division happens before a hit. The normal `n`
//! it needs first is the one the hit reports, so it is not computed twice.
//!
//! # Exit order
//!
//! 1. `det = −n·D`: back face under [`Culling::Back`](super::Culling::Back), or `|det|` below
//!    `MIN_POSITIVE` (parallel ray, degenerate triangle, `NaN`) or not finite: miss.
//! 2. `t` outside `[det·t_min, det·t_max]`: miss.
//! 3. `α` outside `[0, det]`: miss.
//! 4. `β < 0` or `α + β > det`: miss.
//! 5. Shared acceptance: zero-area or non-finite triangle, `t` rounded out of the interval, or a
//!    non-finite point: miss. One division.
//!
//! In fixed point, whose products are exact, the two weights come from one cross product,
//! `w = s × D`: `α = e2·w`, `β = −e1·w` ([`Scalar::cramer_weights`]), the same exact values.
//!
//! Cost: a miss on the interval costs 16 multiplications (`n` 6, `det` 3, `t` 3, sign 2, ends
//! 2); the edge tests add 9 each for `α` and `β` plus a sign each. A hit then needs no further
//! cross product (its `n` is already there), one division and 6 multiplications.
//!
//! # Error bound
//!
//! Measured by `tests/triangle.rs` on the same 700,000 cases per type as
//! [`MollerTrumbore`](super::MollerTrumbore), in the relative units of [`ErrorBound`](crate::ErrorBound):
//!
//! | type | band | t | normal | weights |
//! |------|------|---|--------|---------|
//! | f32 | 16ε | 4ε | 2ε | 12ε |
//! | f64 | 16ε | 4ε | 2ε | 16ε |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured in `f32` and `f64` are in the README's
//! accuracy table, which `.ci/accuracy-table` writes from this test's output.
//!
//! # Domain
//!
//! The one the module [`triangle`](super) states for the numerator tests (*Domain*).

use super::common::Triangle;
use super::common::{Candidate, Crossing, Solve, accept, cross_plane, edges, solve_resolved};
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::vec3::Vec3;

/// The lecture's Cramer solve: `t`, then `α`, then `β`, each rejected as soon as it is known.
///
/// ```
/// use isect::triangle::Triangle;
/// use isect::{Interval, Ray, Vec3};
///
/// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// use isect::triangle::Cramer;
///
/// let hit = tri.closest_hit_with::<Cramer>(&down, Interval::FORWARD).unwrap();
/// assert_eq!(hit.t, 1.0);
/// assert!(!tri.any_hit_with::<Cramer>(&down, Interval::new(0.0, 0.5)));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Cramer;

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(test Cramer, "cramer",
    f32: [16.0, 4.0, 2.0, 12.0], f64: [16.0, 4.0, 2.0, 16.0], Q16: [1.0, 1.0, 2.0, 2.0], Q24: [1.0, 1.0, 2.0, 2.0]);

impl Solve for Cramer {
    #[inline(always)]
    fn solve<S: Scalar>(
        tri: &Triangle<S>,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<Candidate<S>> {
        let zero = S::E3::ZERO;
        let (v0, e1, e2) = edges(tri, ray, interval)?;
        let n = e1.cross(e2);
        let Crossing {
            s,
            d,
            det,
            sign,
            t,
            front_face,
        } = cross_plane(n, v0, tri.culling, ray, interval)?;
        let [alpha, beta] = S::cramer_weights([e1, e2], s, d, det, sign)?;
        if !(beta >= zero && alpha + beta <= det) {
            return None;
        }
        accept(ray, interval, front_face, t, det, [alpha, beta], n)
    }
}

/// The same rejection tests without a branch, for the batch queries' vectorised pass:
/// [`Lane::passes`] exactly when [`Cramer`]'s `solve` reaches its acceptance step, with the
/// values it would accept there. The same operations in the same order for floats, so the two
/// cannot disagree, and exact values in fixed point, whatever the order (`tests/robustness.rs`
/// checks it). `n = e1 × e2`, `s = O − v0`, `d = D`, all within the domain (a batch zeroes a
/// lane that is not, which this then rejects as degenerate).
#[inline(always)]
#[allow(clippy::too_many_arguments)] // the lanes' values, unpacked so they vectorise
pub(super) fn lane<S: Scalar>(
    n: Vec3<S::E2>,
    e1: Vec3<S::E1>,
    e2: Vec3<S::E1>,
    s: Vec3<S::E1>,
    d: Vec3<S::E1>,
    back_culled: bool,
    interval: Interval<S>,
) -> Lane<S> {
    let zero = S::E3::ZERO;
    let raw = -S::dot21(n, d);
    let front_face = raw > zero;
    let sign = S::E3::sign(!front_face);
    let det = raw.flip(sign);
    let t = S::dot21(n, s).flip(sign);
    let [alpha, beta] = S::cramer_numerators([e1, e2], s, d, sign);
    let passes = (front_face | !back_culled)
        & (det >= S::E3::MIN_POSITIVE)
        & det.is_finite()
        & S::ratio_within3(t, det, interval)
        & (alpha >= zero)
        & (alpha <= det)
        & (beta >= zero)
        & (alpha + beta <= det);
    Lane {
        passes,
        front_face,
        det,
        t,
        weights: [alpha, beta],
    }
}

/// One lane of the batches' first pass: whether [`Cramer`] reaches its acceptance step, and
/// the values it reaches it with (the determinant's sign folded in), so that the second pass
/// accepts without solving again.
#[derive(Clone, Copy)]
pub(super) struct Lane<S: Scalar> {
    pub passes: bool,
    pub front_face: bool,
    pub det: S::E3,
    pub t: S::E3,
    pub weights: [S::E3; 2],
}

impl<S: Scalar> Lane<S> {
    /// [`Cramer`]'s acceptance step on these values ([`accept`]), for the triangle `tri` with
    /// edge cross product `n` in `interval`, solved again where its values are too small to
    /// be sure of ([`solve_resolved`]): the scalar test's candidate, bit for bit, on a lane
    /// that passes.
    #[inline(always)]
    pub fn accept(
        &self,
        tri: &Triangle<S>,
        n: Vec3<S::E2>,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<Candidate<S>> {
        let (t, det) = (self.t, self.det);
        let fast = accept(ray, interval, self.front_face, t, det, self.weights, n);
        solve_resolved(tri, ray, interval, fast, Cramer::solve)
    }
}
