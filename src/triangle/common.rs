//! The triangle, and what every triangle test shares: the domain check, the orientation and
//! culling, the crossing of the plane, the acceptance of a candidate hit and the closest of
//! several. The tests (`cramer`, `moller_trumbore`, ...) stand on this module, and the
//! module's public face (`triangle`) on them; nothing here looks up.

use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::vec3::Vec3;

/// Which faces of a triangle a ray can hit.
///
/// ```
/// use isect::triangle::{Culling, Triangle};
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// let up = Ray::new(Vec3::new(0.25, 0.25, -1.0), Vec3::new(0.0, 0.0, 1.0)); // from behind
/// assert!(tri.any_hit(&up, Interval::FORWARD));
/// assert!(!tri.with_culling(Culling::Back).any_hit(&up, Interval::FORWARD));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Culling {
    /// Both faces are hit.
    #[default]
    Off,
    /// Rays reaching the back face (`normal · direction ≥ 0`) miss.
    Back,
}

/// A triangle given by its three vertices.
///
/// ```
/// use isect::triangle::{Cramer, Culling, Triangle};
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// static TRI: Triangle<f32> = Triangle::new(
///     Vec3::new(0.0, 0.0, 0.0),
///     Vec3::new(1.0, 0.0, 0.0),
///     Vec3::new(0.0, 1.0, 0.0),
/// );
///
/// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// let hit = TRI.closest_hit(&down, Interval::FORWARD).unwrap();
/// assert_eq!(hit.t, 1.0);
/// assert_eq!(hit.barycentric, Some([0.5, 0.25, 0.25]));
/// assert_eq!(hit.normal, Vec3::new(0.0, 0.0, 1.0));
/// assert!(hit.front_face);
///
/// // The same query with the lecture's Cramer solve, and from behind with culling.
/// assert_eq!(TRI.closest_hit_with::<Cramer>(&down, Interval::FORWARD), Some(hit));
/// let up = Ray::new(Vec3::new(0.25, 0.25, -1.0), Vec3::new(0.0, 0.0, 1.0));
/// assert!(TRI.any_hit(&up, Interval::FORWARD));
/// assert!(!TRI.with_culling(Culling::Back).any_hit(&up, Interval::FORWARD));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "arbitrary", derive(arbitrary::Arbitrary))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Triangle<S> {
    /// First vertex; the barycentric weight `w0` belongs to it.
    pub v0: Vec3<S>,
    /// Second vertex.
    pub v1: Vec3<S>,
    /// Third vertex.
    pub v2: Vec3<S>,
    /// Which faces can be hit.
    pub culling: Culling,
}

/// What a test computes before the shared acceptance step.
pub trait Solve {
    fn solve<S: Scalar>(
        tri: &Triangle<S>,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<Candidate<S>>;
}

/// An accepted hit, before the work only `closest_hit` needs: the weights' exact
/// numerators over the determinant, the edge cross product, and (where the exact tests
/// decided the hit, see [`Scalar::EXACT_HITS`]) the division itself.
pub struct Candidate<S: Scalar> {
    quotient: Quotient<S>,
    front_face: bool,
    weights: [S::E3; 2],
    normal: Vec3<S::E2>,
    /// Floats: how sure its decisive values are ([`Scalar::value_resolved`]); where they
    /// are not, the query is solved again at a scale where no product underflows
    /// ([`solve_resolved`]).
    sure: Sure,
}

/// Which of a float candidate's decisive values are large enough to be right.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Sure {
    /// All of them (always, in fixed point).
    Both,
    /// `t` (tested against the interval), not a weight: its edges are decided again.
    Time,
    /// Not `t` (nor the interval test on it): all is decided again.
    Neither,
}

/// `t`, the hit point and the determinant's inverse, or the numerator and determinant
/// they come from.
enum Quotient<S: Scalar> {
    Divided {
        t: S,
        point: Vec3<S>,
        inverse: S::Inverse,
    },
    Pending {
        t: S::E3,
        det: S::E3,
    },
}

/// `(v0, e1, e2)` in the exact arithmetic, or `None` if an input is outside what it may
/// take (never, for floats): the domain check of the exact tests, once per query.
#[inline]
#[allow(clippy::type_complexity)]
pub fn edges<S: Scalar>(
    tri: &Triangle<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Option<(Vec3<S::E1>, Vec3<S::E1>, Vec3<S::E1>)> {
    if !admitted(tri, ray, interval) {
        return None;
    }
    let v0 = tri.v0.exact();
    Some((v0, tri.v1.exact() - v0, tri.v2.exact() - v0))
}

/// Whether every input is inside the domain of the exact arithmetic (always, for floats).
#[inline]
pub fn admitted<S: Scalar>(tri: &Triangle<S>, ray: &Ray<S>, interval: Interval<S>) -> bool {
    (tri.v0.outside_domain()
        | tri.v1.outside_domain()
        | tri.v2.outside_domain()
        | ray.outside(interval))
        == 0
}

/// Folds the determinant's sign away: `(|det|, sign, front_face)`, to flip each numerator
/// by `sign`. `None` for a back face under [`Culling::Back`], or a determinant
/// that has lost its precision or overflowed (or is `NaN`): with a finite determinant, the
/// numerators that pass the edge tests are finite too.
#[inline]
pub fn orient<E: Exact>(det: E, culling: Culling) -> Option<(E, E::Sign, bool)> {
    let front_face = det > E::ZERO;
    if culling == Culling::Back && !front_face {
        return None;
    }
    let sign = E::sign(!front_face);
    let det = det.flip(sign);
    det.is_positive_normal().then_some((det, sign, front_face))
}

/// Where a ray crosses a triangle's plane `n·(X − v0) = 0`, as numerators over `det`.
pub struct Crossing<S: Scalar> {
    /// `O − v0`.
    pub s: Vec3<S::E1>,
    /// The ray direction.
    pub d: Vec3<S::E1>,
    /// `|n·D|`.
    pub det: S::E3,
    /// The determinant's sign, folded into `t`.
    pub sign: <S::E3 as Exact>::Sign,
    /// `t·det`.
    pub t: S::E3,
    pub front_face: bool,
}

/// The plane part of [`Cramer`]: `None` for a back face under culling, a determinant
/// without precision, or a crossing outside the interval. Division-free.
#[inline(always)]
pub fn cross_plane<S: Scalar>(
    n: Vec3<S::E2>,
    v0: Vec3<S::E1>,
    culling: Culling,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Option<Crossing<S>> {
    let d = ray.direction.exact();
    let (det, sign, front_face) = orient(-S::dot21(n, d), culling)?;
    let s = ray.origin.exact() - v0;
    let t = S::dot21(n, s).flip(sign);
    S::ratio_within3(t, det, interval).then_some(Crossing {
        s,
        d,
        det,
        sign,
        t,
        front_face,
    })
}

/// The checks every test shares once its edge and interval tests pass ([`accept_by`]),
/// after the one division, `t`; where the exact tests have decided
/// ([`Scalar::EXACT_HITS`]), none, and the division waits for [`Candidate::into_hit`], so
/// that `any_hit` never divides.
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn accept<S: Scalar>(
    ray: &Ray<S>,
    interval: Interval<S>,
    front_face: bool,
    t: S::E3,
    det: S::E3,
    weights: [S::E3; 2],
    normal: Vec3<S::E2>,
) -> Option<Candidate<S>> {
    if S::EXACT_HITS {
        // Decided: `t` rounds into the interval its numerator was tested in, and the point,
        // inside a triangle within the domain, is representable; `det ≠ 0` makes the
        // normal non-zero. The division waits for `into_hit`.
        return Some(Candidate {
            quotient: Quotient::Pending { t, det },
            front_face,
            weights,
            normal,
            sure: Sure::Both,
        });
    }
    let t_sure = S::value_resolved(det) & S::value_resolved(t);
    let weights_sure = S::value_resolved(weights[0]) & S::value_resolved(weights[1]);
    accept_sure(
        ray,
        interval,
        front_face,
        t,
        det,
        (t_sure, weights_sure),
        (weights, normal),
    )
}

/// The float part of [`accept`], with how sure `t` and the weights are given.
#[inline(always)]
pub fn accept_sure<S: Scalar>(
    ray: &Ray<S>,
    interval: Interval<S>,
    front_face: bool,
    t: S::E3,
    det: S::E3,
    (t_sure, weights_sure): (bool, bool),
    (weights, normal): ([S::E3; 2], Vec3<S::E2>),
) -> Option<Candidate<S>> {
    let inverse = S::inverse3(det);
    let quotient = S::ratio3_by(t, det, inverse);
    sure_by(
        ray,
        interval,
        front_face,
        (quotient, inverse),
        t_sure,
        t == S::E3::ZERO,
        weights_sure,
        (weights, normal),
    )
}

/// A float candidate as sure as its values are ([`Sure`]): where `t` is (`t_sure`), the
/// usual checks ([`accept_by`]); where not, whatever the interval, a candidate that
/// [`solve_resolved`] decides again at a safe scale, testing the interval there on the `t`
/// it reports, so that a hit at `t` is one on every interval containing `t`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn sure_by<S: Scalar>(
    ray: &Ray<S>,
    interval: Interval<S>,
    front_face: bool,
    (t, inverse): (S, S::Inverse),
    t_sure: bool,
    zero_numerator: bool,
    weights_sure: bool,
    (weights, normal): ([S::E3; 2], Vec3<S::E2>),
) -> Option<Candidate<S>> {
    if !t_sure {
        return Some(Candidate {
            quotient: Quotient::Divided {
                t,
                point: Vec3::ZERO,
                inverse,
            },
            front_face,
            weights,
            normal,
            sure: Sure::Neither,
        });
    }
    if !S::quotient_resolved(t, zero_numerator) {
        return None;
    }
    let candidate = accept_by(ray, interval, front_face, t, inverse, weights, normal)?;
    let sure = if weights_sure { Sure::Both } else { Sure::Time };
    Some(Candidate { sure, ..candidate })
}

/// The checks every test shares once its edge and interval tests pass, for a `t` already
/// divided and the `inverse` that scales the weights: the triangle is not degenerate
/// (`normal`, its edge cross product, is finite and non-zero; a zero normal has a zero
/// determinant, rejected before any division, but a float watertight test forms its
/// determinant without it), `t` rounded inside the interval, and the hit point is finite.
#[inline(always)]
pub fn accept_by<S: Scalar>(
    ray: &Ray<S>,
    interval: Interval<S>,
    front_face: bool,
    t: S,
    inverse: S::Inverse,
    weights: [S::E3; 2],
    normal: Vec3<S::E2>,
) -> Option<Candidate<S>> {
    if !(normal.is_finite() && normal != Vec3::ZERO) {
        return None;
    }
    let point = ray.at_exact(t);
    (interval.contains(t) && t.is_finite() && point.is_finite()).then_some(Candidate {
        quotient: Quotient::Divided { t, point, inverse },
        front_face,
        weights,
        normal,
        sure: Sure::Both,
    })
}

/// `solve`'s candidate (`fast`, its result on this query), or for a float candidate whose
/// decisive values are too small to be sure of ([`Scalar::value_resolved`]; rare: a
/// triangle or direction near the bottom of the exponent range, or a value that is exactly
/// zero), `solve` again on the same query translated to the ray's origin and scaled by
/// powers of two (exactly) so that its largest length and direction component are about
/// one, where no product of the triangle tests underflows. Its `t` is scaled back and
/// checked against the original interval; a value still small there is one the scale
/// cannot make larger, zero or within the band.
#[inline(always)]
pub fn solve_resolved<S: Scalar>(
    tri: &Triangle<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
    fast: Option<Candidate<S>>,
    solve: impl Fn(&Triangle<S>, &Ray<S>, Interval<S>) -> Option<Candidate<S>>,
) -> Option<Candidate<S>> {
    let candidate = fast?;
    if S::EXACT_HITS || candidate.sure == Sure::Both {
        return Some(candidate);
    }
    // By value: the copies are made on this cold path only.
    rescaled(*tri, *ray, interval, candidate, solve)
}

#[cold]
#[inline(never)]
fn rescaled<S: Scalar>(
    tri: Triangle<S>,
    ray: Ray<S>,
    interval: Interval<S>,
    fast: Candidate<S>,
    solve: impl Fn(&Triangle<S>, &Ray<S>, Interval<S>) -> Option<Candidate<S>>,
) -> Option<Candidate<S>> {
    let o = ray.origin;
    let [a, b, c] = [tri.v0 - o, tri.v1 - o, tri.v2 - o];
    let lengths = S::unit_exponent(&[a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z]);
    let d = ray.direction;
    let speed = S::unit_exponent(&[d.x, d.y, d.z]);
    let scale = |v: Vec3<S>, k: i32| v.map(|x| x.scale_pow2(k));
    let near = Triangle::new(scale(a, lengths), scale(b, lengths), scale(c, lengths))
        .with_culling(tri.culling);
    let scaled = Ray::new(Vec3::ZERO, scale(d, speed));
    // The edges there, on the whole line: the interval is tested here, on the `t` that
    // is reported.
    let line = Interval::new(-S::INFINITY, S::INFINITY);
    // Trusted there, whatever its values: what is still small at this scale is zero or
    // within the band.
    let candidate = solve(&near, &scaled, line)?;
    let (t_scaled, _, inverse) = candidate.quotient(&scaled);
    let normal = candidate.normal;
    if !(t_scaled.is_finite() && normal.is_finite() && normal != Vec3::ZERO) {
        return None;
    }
    let (t, point) = match (fast.sure, fast.quotient) {
        // Sure already, and tested against the interval.
        (Sure::Time, Quotient::Divided { t, point, .. }) => (t, point),
        _ => {
            // t' = t·2^(lengths − speed).
            let t = t_scaled.scale_pow2(speed - lengths);
            let point = ray.at_exact(t);
            let sure = S::quotient_resolved(t, t_scaled == S::ZERO);
            if !(sure && interval.contains(t) && t.is_finite() && point.is_finite()) {
                return None;
            }
            (t, point)
        }
    };
    Some(Candidate {
        quotient: Quotient::Divided { t, point, inverse },
        sure: Sure::Both,
        ..candidate
    })
}

/// The closest hit over indexed `triangles` in `interval` and its index, by `solve` (of
/// the index, the triangle and the interval so far):
/// each crossing found narrows the interval, and only the closest builds its full hit
/// (weights, unit normal). On equal `t`, the earlier triangle.
#[inline]
pub fn closest_of<S: Scalar>(
    triangles: impl Iterator<Item = (usize, Triangle<S>)>,
    ray: &Ray<S>,
    interval: Interval<S>,
    solve: impl Fn(usize, &Triangle<S>, Interval<S>) -> Option<Candidate<S>>,
) -> Option<(Hit<S>, usize)> {
    let mut interval = interval;
    let mut best = None;
    for (i, tri) in triangles {
        if let Some(mut candidate) = solve(i, &tri, interval) {
            let t = candidate.t(ray);
            // Inside the narrowed interval, so never farther; a tie keeps the earlier.
            if best.is_none() || t < interval.max {
                interval.max = t;
                best = Some((candidate, i));
            }
        }
    }
    // A candidate's normal is finite and non-zero, so its full hit exists.
    let (candidate, i) = best?;
    Some((candidate.into_hit(ray)?, i))
}

impl<S: Scalar> Candidate<S> {
    /// Whether its exact `t` is at least zero: the numerator's sign where the division
    /// waits ([`Scalar::EXACT_HITS`], whose interval test accepts an exact `t` half a step
    /// below zero that rounds to it), `t` itself otherwise.
    #[inline]
    pub fn ahead(&self) -> bool {
        match self.quotient {
            Quotient::Divided { t, .. } => t >= S::ZERO,
            Quotient::Pending { t, .. } => t >= S::E3::ZERO,
        }
    }

    /// Whether its `t` is sure ([`Sure`]): the prepared test, which keeps no vertices to
    /// scale, misses where it is not and trusts its weights.
    #[inline]
    pub fn t_is_sure(&self) -> bool {
        self.sure != Sure::Neither
    }

    /// [`Candidate::into_hit`], as a call of its own where the division is still to do
    /// ([`Scalar::EXACT_HITS`]): the prepared triangle's fixed-point query compiles to
    /// about 290 more instructions on a Cortex-M0, on its misses too, with it inlined
    /// (measured with `.ci/count-instructions`); its float query is faster inlined.
    #[inline(always)]
    pub fn into_hit_prepared(self, ray: &Ray<S>) -> Option<Hit<S>> {
        if S::EXACT_HITS {
            self.into_hit_outlined(ray)
        } else {
            self.into_hit(ray)
        }
    }

    #[inline(never)]
    fn into_hit_outlined(self, ray: &Ray<S>) -> Option<Hit<S>> {
        self.into_hit(ray)
    }

    /// Its `t`, divided now if still pending (and kept so): what a search over many
    /// triangles compares, keeping the weights and the unit normal for the one it keeps.
    #[inline]
    pub fn t(&mut self, ray: &Ray<S>) -> S {
        let (t, point, inverse) = self.quotient(ray);
        self.quotient = Quotient::Divided { t, point, inverse };
        t
    }

    /// `t`, the hit point and the determinant's inverse, divided now if still pending.
    #[inline(always)]
    fn quotient(&self, ray: &Ray<S>) -> (S, Vec3<S>, S::Inverse) {
        match self.quotient {
            Quotient::Divided { t, point, inverse } => (t, point, inverse),
            Quotient::Pending { t, det } => {
                let inverse = S::inverse3(det);
                let t = S::ratio3_by(t, det, inverse);
                (t, ray.at_exact(t), inverse)
            }
        }
    }

    /// The full hit. The weights are rounded into `[0, 1]`: the numerators were checked
    /// exactly against their denominator, so only the last rounding can push them out.
    #[inline(always)]
    pub fn into_hit(self, ray: &Ray<S>) -> Option<Hit<S>> {
        let (t, point, inverse) = self.quotient(ray);
        let [a, b] = self.weights;
        let [w1, w2] = [S::weight_by(a, inverse), S::weight_by(b, inverse)];
        let normal = S::unit2(self.normal)?;
        // Plain compares: the weights are finite here (finite numerators over a finite,
        // normal determinant), so the NaN-aware `min` and `max` would only cost.
        let at_most_one = |w: S| if w > S::ONE { S::ONE } else { w };
        let (w1, w2) = (at_most_one(w1), at_most_one(w2));
        let w0 = S::ONE - w1 - w2;
        let w0 = if w0 < S::ZERO { S::ZERO } else { w0 };
        Some(Hit {
            t,
            point,
            normal,
            front_face: self.front_face,
            barycentric: Some([w0, w1, w2]),
        })
    }
}
