//! The test oracle: every query written the plain textbook way, in high precision.
//!
//! These functions answer the same questions as the kernels, independently of them: plain
//! `[f64; 3]` arrays instead of [`Vec3`], the textbook formulas instead of the
//! kernels' robust ones (the full quadratic formula for the sphere, Cramer's rule on the
//! lecture's 3×3 system for the triangle), and every intermediate in double-double arithmetic
//! (about 106 bits), so that their own rounding is far below that of the `f64` kernels they
//! check. The triangle's determinant and numerators, whose signs decide its answer, are exact
//! (dyadic rationals): its edge cross product can cancel in more than 106 bits. Inputs and
//! outputs are `f64`; an `f32` input converts exactly.
//!
//! Each answer comes with a [`margin`](Outcome::margin): how far, relative to the scene's
//! length scale, the ray is from changing the answer (grazing a silhouette, crossing an edge, a
//! root at an interval end, a parallel ray). A kernel in a type with relative precision `ε`
//! cannot be expected to agree with the oracle when the margin is below a small multiple of
//! `ε`: those cases are the boundary band of each kernel's [`ErrorBound`](crate::ErrorBound).
//!
//! Downstream crates can use the oracle to check their own intersection routines:
//!
//! ```
//! use isect::reference::{Query, ray_sphere};
//!
//! let query = Query { origin: [0.0, 0.0, 0.0], direction: [0.0, 0.0, 2.0], t_min: 0.0, t_max: f64::INFINITY };
//! let outcome = ray_sphere(&query, [0.0, 0.0, 10.0], 1.0);
//! let hit = outcome.hit.unwrap();
//! assert_eq!(hit.t, 4.5);
//! assert_eq!(hit.normal, [0.0, 0.0, -1.0]);
//! assert!(outcome.margin > 0.01); // far from any boundary
//! // Compare your routine's t with hit.t here, whenever outcome.margin exceeds your band.
//! ```
//!
//! Conventions match the kernels': closed intervals, any direction length, normals not flipped,
//! `front_face` when `normal · direction < 0`. Invalid input (a non-finite value, a direction
//! or plane normal whose components are all zero, a radius that is not positive) is a miss with
//! margin `+∞`:
//! every kernel must miss too. A degenerate triangle or a ray exactly parallel to a plane or
//! triangle is a miss with margin `0`, since rounding in the kernel's type may make it a hit.
//! The oracle is accurate while no intermediate overflows or underflows `f64` (coordinates
//! between about `1e-70` and `1e70` in magnitude).

pub mod check;
mod dd;
mod dyadic;
#[cfg(all(feature = "arbitrary", feature = "fixed"))]
pub mod fuzz;

use crate::interval::Interval;
use crate::ray::Ray;
use crate::triangle::Culling;
use crate::vec3::Vec3;
use dd::Dd;
use dyadic::Dyadic;
use dyadic::{Dyadic3, cross3, dot3, exact3, sub3};

/// A ray and the interval of `t` it accepts.
///
/// ```
/// use isect::reference::{Query, ray_sphere};
///
/// let query = Query { origin: [0.0, 0.0, 0.0], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: f64::INFINITY };
/// assert_eq!(ray_sphere(&query, [0.0, 0.0, -5.0], 1.0).hit.unwrap().t, 4.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Query {
    /// Ray origin.
    pub origin: [f64; 3],
    /// Ray direction, any non-zero length.
    pub direction: [f64; 3],
    /// Smallest accepted `t` (inclusive).
    pub t_min: f64,
    /// Largest accepted `t` (inclusive).
    pub t_max: f64,
}

/// The query of `ray` on `interval`, exactly in `f64`.
///
/// ```
/// use isect::reference::Query;
/// use isect::{Interval, Ray, Vec3};
///
/// let ray = Ray::new(Vec3::new(1.0f32, 2.0, 3.0), Vec3::new(0.0, 0.0, -1.0));
/// let query = Query::from((ray, Interval::new(0.0, 10.0)));
/// assert_eq!((query.origin, query.t_max), ([1.0, 2.0, 3.0], 10.0));
/// ```
impl<S: check::Checked> From<(Ray<S>, Interval<S>)> for Query {
    fn from((ray, interval): (Ray<S>, Interval<S>)) -> Self {
        let exact = |v: Vec3<S>| [v.x.into(), v.y.into(), v.z.into()];
        Query {
            origin: exact(ray.origin),
            direction: exact(ray.direction),
            t_min: interval.min.into(),
            t_max: interval.max.into(),
        }
    }
}

/// The oracle's answer to one query.
///
/// ```
/// use isect::reference::{Query, ray_sphere};
///
/// let query = Query { origin: [0.0, 0.0, 0.0], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: f64::INFINITY };
/// let outcome = ray_sphere(&query, [0.0, 3.0, -5.0], 1.0);
/// assert!(outcome.hit.is_none());
/// // Three units off against a radius of one: far from the boundary, relative to |O − C| + r.
/// assert!(outcome.margin > 0.1 && !outcome.invalid);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// The closest hit in the interval, rounded to `f64`.
    pub hit: Option<RefHit>,
    /// Relative distance to the nearest hit/miss boundary; `0` on a boundary, `+∞` for input
    /// every routine must miss.
    pub margin: f64,
    /// The query's length scale `L`, which the margin and the error measures are relative to:
    /// `|O − C| + r` for a sphere; `|O| + |d|/|n| + |t·D|` for a plane (`t = 0` on a miss);
    /// `|O − v0| + κ(|v1 − v0| + |v2 − v0|)` for a triangle, `κ` its `condition`. `NaN` for
    /// invalid input.
    pub scale: f64,
    /// How much the input's rounding is amplified in the normal: `L / (r·cos θ)` for a sphere
    /// hit at incidence `θ` (`L / r` on a miss), since the hit point's error along a grazing ray
    /// turns its normal; `1` for a plane; `|e1||e2| / |e1 × e2|` (one over the sine of the
    /// angle at `v0`) for a triangle.
    pub condition: f64,
    /// The input is one every routine must miss: a non-finite value, a zero direction or plane
    /// normal, a radius that is not positive.
    pub invalid: bool,
    /// How far, in units of `t`, the nearest root is from a finite interval end (`+∞` without
    /// either). A fixed-point routine reports `t` rounded to its step and decides the interval
    /// on that value, so a root within half a step outside an end may be reported on it:
    /// [`check`] counts those cases in the band.
    pub end_gap: f64,
}

impl Outcome {
    /// `true` for input every routine must miss (non-finite values, a zero direction or plane
    /// normal, a radius that is not positive).
    ///
    /// ```
    /// use isect::reference::{Query, ray_sphere};
    ///
    /// let query = Query { origin: [0.0, 0.0, 0.0], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: f64::INFINITY };
    /// assert!(ray_sphere(&query, [0.0, 0.0, -5.0], -1.0).must_miss());
    /// assert!(!ray_sphere(&query, [0.0, 0.0, -5.0], 1.0).must_miss());
    /// ```
    #[must_use]
    pub fn must_miss(&self) -> bool {
        self.invalid
    }
}

/// A hit as the oracle reports it.
///
/// ```
/// use isect::reference::{Query, ray_sphere};
///
/// let query = Query { origin: [0.0, 0.0, 0.0], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: f64::INFINITY };
/// let hit = ray_sphere(&query, [0.0, 0.0, -5.0], 1.0).hit.unwrap();
/// assert_eq!((hit.point, hit.normal, hit.front_face), ([0.0, 0.0, -4.0], [0.0, 0.0, 1.0], true));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefHit {
    /// Ray parameter.
    pub t: f64,
    /// `origin + t·direction`.
    pub point: [f64; 3],
    /// Unit geometric normal (outward, plane coefficients' side, counter-clockwise side).
    pub normal: [f64; 3],
    /// `normal · direction < 0`.
    pub front_face: bool,
    /// Triangle vertex weights `[w0, w1, w2]`; `None` for other shapes.
    pub barycentric: Option<[f64; 3]>,
}

type V = [Dd; 3];

fn v(a: [f64; 3]) -> V {
    a.map(Dd::from)
}

fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale(a: V, s: Dd) -> V {
    a.map(|x| x * s)
}

fn dot(a: V, b: V) -> Dd {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: V) -> Dd {
    dot(a, a).sqrt()
}

fn out(a: V) -> [f64; 3] {
    a.map(Dd::to_f64)
}

fn finite(values: &[[f64; 3]], scalars: &[f64]) -> bool {
    values
        .iter()
        .flatten()
        .chain(scalars)
        .all(|x| x.is_finite())
}

/// `min(|t − end|)·speed / length` over the finite interval ends: how close a root at `t`
/// is to entering or leaving the interval.
fn end_margin(q: &Query, roots: &[Dd], speed: Dd, length: Dd) -> f64 {
    if length.is_zero() {
        // A query of zero length scale (the origin on a plane through the coordinate origin)
        // sits on every boundary.
        return 0.0;
    }
    let mut m = f64::INFINITY;
    for &t in roots {
        for end in [q.t_min, q.t_max] {
            if end.is_finite() {
                m = m.min(((t - Dd::from(end)).abs() * speed / length).to_f64());
            }
        }
    }
    m
}

/// `min(|t − end|)` over the finite interval ends: [`Outcome::end_gap`].
fn end_gap(q: &Query, roots: &[Dd]) -> f64 {
    let mut gap = f64::INFINITY;
    for &t in roots {
        for end in [q.t_min, q.t_max] {
            if end.is_finite() {
                gap = gap.min((t - Dd::from(end)).abs().to_f64());
            }
        }
    }
    gap
}

/// `t_min ≤ t ≤ t_max`. Infinite ends are compared in `f64`: double-double sums with an
/// infinity are `NaN`.
fn in_interval(q: &Query, t: Dd) -> bool {
    let above_min = q.t_min == f64::NEG_INFINITY || Dd::from(q.t_min) <= t;
    let below_max = q.t_max == f64::INFINITY || t <= Dd::from(q.t_max);
    above_min && below_max
}

/// The largest power of two at most `x` (positive and finite; zero for zero), subnormal ones
/// included: `x` with its significand's bits below the leading one cleared (`log2` can round
/// up to the next power, and `powi` forms `2^−1024` and below as the reciprocal of an
/// overflow).
fn power_of_two_below(x: f64) -> f64 {
    let bits = x.to_bits();
    if bits == 0 {
        0.0
    } else if bits >> 52 == 0 {
        // Subnormal: its leading bit alone.
        f64::from_bits(1 << (63 - bits.leading_zeros()))
    } else {
        f64::from_bits(bits & (0x7ff << 52))
    }
}

/// `solve` on `query` with its lengths divided by `lengths` and its direction by the power of
/// two below its largest component (both exact), its outcome scaled back. `t` scales by
/// `speed / lengths`, which alone may leave `f64`'s range: by its exponent, in steps that stay
/// inside it (an end beyond the range becomes infinite, on its side).
fn rescaled(query: &Query, lengths: f64, solve: impl FnOnce(&Query) -> Outcome) -> Outcome {
    let big = query.direction.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let speed = power_of_two_below(big);
    let k = (speed.log2() - lengths.log2()) as i32;
    let (to_t, from_t) = (|t: f64| times_pow2(t, -k), |t: f64| times_pow2(t, k));
    let scaled = Query {
        origin: query.origin.map(|x| x / lengths),
        direction: query.direction.map(|x| x / speed),
        t_min: from_t(query.t_min),
        t_max: from_t(query.t_max),
    };
    let mut outcome = solve(&scaled);
    if let Some(hit) = &mut outcome.hit {
        hit.t = to_t(hit.t);
        hit.point = hit.point.map(|x| x * lengths);
    }
    outcome.scale *= lengths;
    outcome.end_gap = to_t(outcome.end_gap);
    outcome
}

/// `x · 2^k` for any `k`, in factors of at most `2^±1000` (each a normal power).
fn times_pow2(mut x: f64, mut k: i32) -> f64 {
    while k != 0 {
        let step = k.clamp(-1000, 1000);
        x *= 2f64.powi(step);
        k -= step;
    }
    x
}

const INVALID: Outcome = Outcome {
    hit: None,
    margin: f64::INFINITY,
    scale: f64::NAN,
    condition: f64::NAN,
    invalid: true,
    end_gap: f64::INFINITY,
};

/// The first hit of `query` on the sphere with `center` and `radius`.
///
/// Solves `a t² + b t + c = 0`, `a = D·D`, `b = 2(O − C)·D`, `c = |O − C|² − r²`, with
/// `t = (−b ± √(b² − 4ac)) / 2a`. Margin: the ray's perpendicular distance from the centre
/// against `r`, and each root against the interval ends times the cosine of incidence, both
/// relative to `|O − C| + r`.
///
/// ```
/// use isect::reference::{Query, ray_sphere};
///
/// let query = Query { origin: [0.0, 0.0, 0.0], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: f64::INFINITY };
/// let outcome = ray_sphere(&query, [0.0, 0.0, -5.0], 1.0);
/// assert_eq!(outcome.hit.unwrap().t, 4.0);
/// ```
#[must_use]
pub fn ray_sphere(query: &Query, center: [f64; 3], radius: f64) -> Outcome {
    if !finite(&[query.origin, query.direction, center], &[radius]) || !(radius > 0.0) {
        return INVALID;
    }
    let d = v(query.direction);
    let a = dot(d, d);
    if query.direction == [0.0; 3] {
        return INVALID;
    }
    let r = Dd::from(radius);
    let f = sub(v(query.origin), v(center));
    let b = Dd::from(2.0) * dot(f, d);
    let c = dot(f, f) - r * r;
    let length = norm(f) + r;
    let half_b = dot(f, d);
    let perpendicular = (dot(f, f) - half_b * half_b / a).sqrt();
    let silhouette = ((perpendicular - r).abs() / length).to_f64();
    let miss = Outcome {
        hit: None,
        margin: silhouette,
        scale: length.to_f64(),
        condition: (length / r).to_f64(),
        invalid: false,
        end_gap: f64::INFINITY,
    };

    let disc = b * b - Dd::from(4.0) * a * c;
    if disc < Dd::ZERO {
        return miss;
    }
    let root = disc.sqrt();
    let two_a = Dd::from(2.0) * a;
    let near = (-b - root) / two_a;
    let far = (-b + root) / two_a;
    // The cosine of incidence: a root's error along the ray grows as it shrinks.
    let cos = (r * r - perpendicular * perpendicular).sqrt() / r;
    let ends = end_margin(query, &[near, far], a.sqrt() * cos, length);
    let margin = silhouette.min(ends);
    let pick = if in_interval(query, near) {
        Some((near, true))
    } else if in_interval(query, far) {
        Some((far, false))
    } else {
        None
    };
    let condition = (length / (r * cos)).to_f64();
    let hit = pick.map(|(t, front_face)| {
        let radial = add(f, scale(d, t));
        RefHit {
            t: t.to_f64(),
            point: out(add(v(query.origin), scale(d, t))),
            normal: out(scale(radial, Dd::ONE / norm(radial))),
            front_face,
            barycentric: None,
        }
    });
    Outcome {
        hit,
        margin,
        end_gap: end_gap(query, &[near, far]),
        condition: if hit.is_some() {
            condition
        } else {
            miss.condition
        },
        ..miss
    }
}

/// The hit of `query` on the plane `normal · X + offset = 0`.
///
/// `t = −(n·O + d) / (n·D)`. Margin: the cosine between ray and plane (zero when parallel), and
/// the root against the interval ends relative to `|O| + |d|/|n| + |tD|`, scaled by that cosine.
///
/// ```
/// use isect::reference::{Query, ray_plane};
///
/// let query = Query { origin: [0.0, 2.0, 0.0], direction: [0.0, -1.0, 0.0], t_min: 0.0, t_max: f64::INFINITY };
/// // The floor y = 0.
/// assert_eq!(ray_plane(&query, [0.0, 1.0, 0.0], 0.0).hit.unwrap().t, 2.0);
/// // A parallel ray is on the boundary: margin zero.
/// let level = Query { direction: [1.0, 0.0, 0.0], ..query };
/// assert_eq!(ray_plane(&level, [0.0, 1.0, 0.0], 0.0).margin, 0.0);
/// ```
#[must_use]
pub fn ray_plane(query: &Query, normal: [f64; 3], offset: f64) -> Outcome {
    if !finite(&[query.origin, query.direction, normal], &[offset]) {
        return INVALID;
    }
    let n = v(normal);
    let d = v(query.direction);
    let (n_len, d_len) = (norm(n), norm(d));
    if normal == [0.0; 3] || query.direction == [0.0; 3] {
        return INVALID;
    }
    let o = v(query.origin);
    let denom = dot(n, d);
    if denom.is_zero() {
        return Outcome {
            hit: None,
            margin: 0.0,
            scale: (norm(o) + Dd::from(offset).abs() / n_len).to_f64(),
            condition: 1.0,
            invalid: false,
            end_gap: f64::INFINITY,
        };
    }
    let t = -(dot(n, o) + Dd::from(offset)) / denom;
    let cos = denom.abs() / (n_len * d_len);
    let length = norm(o) + Dd::from(offset).abs() / n_len + t.abs() * d_len;
    let margin = cos
        .to_f64()
        .min(end_margin(query, &[t], d_len * cos, length));
    let hit = in_interval(query, t).then(|| RefHit {
        t: t.to_f64(),
        point: out(add(o, scale(d, t))),
        normal: out(scale(n, Dd::ONE / n_len)),
        front_face: denom < Dd::ZERO,
        barycentric: None,
    });
    Outcome {
        hit,
        margin,
        scale: length.to_f64(),
        condition: 1.0,
        invalid: false,
        end_gap: end_gap(query, &[t]),
    }
}

/// The hit of `query` on the disc of `center`, `normal` (any non-zero length) and `radius`.
///
/// `t = n·(C − O) / (n·D)`, a hit if in the interval and `|P − C| ≤ r` for `P = O + tD`.
/// Margin, relative to `L = |O − C| + r + |tD|`:
/// the cosine between ray and plane (zero when parallel), the hit point's distance from the
/// rim `|(|P − C| − r)|` and the root's distance from the interval's ends (times `|D|`), both
/// times that cosine.
///
/// ```
/// use isect::reference::{Query, ray_disc};
///
/// let query = Query { origin: [0.5, 0.0, 2.0], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: f64::INFINITY };
/// let outcome = ray_disc(&query, [0.0; 3], [0.0, 0.0, 2.0], 1.0);
/// assert_eq!(outcome.hit.unwrap().t, 2.0);
/// // Half a unit inside the rim, against L = |O − C| + r + |tD| = √4.25 + 1 + 2.
/// assert!((outcome.margin - 0.5 / (4.25f64.sqrt() + 3.0)).abs() < 1e-15);
/// ```
#[must_use]
pub fn ray_disc(query: &Query, center: [f64; 3], normal: [f64; 3], radius: f64) -> Outcome {
    if !finite(&[query.origin, query.direction, center, normal], &[radius])
        || normal == [0.0; 3]
        || query.direction == [0.0; 3]
        || !(radius > 0.0)
    {
        return INVALID;
    }
    let (n, d, o, c) = (v(normal), v(query.direction), v(query.origin), v(center));
    let (n_len, d_len) = (norm(n), norm(d));
    let r = Dd::from(radius);
    let denom = dot(n, d);
    if denom.is_zero() {
        return Outcome {
            hit: None,
            margin: 0.0,
            scale: (norm(sub(o, c)) + r).to_f64(),
            condition: 1.0,
            invalid: false,
            end_gap: f64::INFINITY,
        };
    }
    let t = dot(n, sub(c, o)) / denom;
    let point = add(o, scale(d, t));
    let rho = norm(sub(point, c));
    let cos = denom.abs() / (n_len * d_len);
    let length = norm(sub(o, c)) + r + t.abs() * d_len;
    let rim = ((rho - r).abs() * cos / length).to_f64();
    let margin = cos
        .to_f64()
        .min(rim)
        .min(end_margin(query, &[t], d_len * cos, length));
    let hit = (in_interval(query, t) && rho <= r).then(|| RefHit {
        t: t.to_f64(),
        point: out(point),
        normal: out(scale(n, Dd::ONE / n_len)),
        front_face: denom < Dd::ZERO,
        barycentric: None,
    });
    Outcome {
        hit,
        margin,
        scale: length.to_f64(),
        condition: 1.0,
        invalid: false,
        end_gap: end_gap(query, &[t]),
    }
}

/// What an end of a solid's crossing is on: the side, or a cap (the top one, on the axis's
/// positive side, if `top`; a cone's apex is its top cap, of radius zero).
#[derive(Clone, Copy, PartialEq)]
enum On {
    Side,
    Cap { top: bool },
}

/// An end of a crossing of an axial solid (the cylinder, the cone): its `t` (`None`:
/// unbounded), its speed along the ray and what it is on.
#[derive(Clone, Copy)]
struct End {
    t: Option<Dd>,
    speed: Dd,
    on: On,
}

impl End {
    /// The side's end of an unbounded interval.
    const OPEN: End = End {
        t: None,
        speed: Dd::ZERO,
        on: On::Side,
    };

    /// The gap in `t` to `other`, weighed by both ends' speeds, relative to `length`: where
    /// the part entered (left) changes.
    fn gap(self, other: End, length: Dd) -> f64 {
        match (self.t, other.t) {
            (Some(a), Some(b)) => ((a - b).abs() * self.speed * other.speed
                / (length * (self.speed + other.speed)))
                .to_f64(),
            _ => f64::INFINITY,
        }
    }

    /// The later of two starts (an unbounded one is the earliest).
    fn later(self, other: End) -> End {
        match (self.t, other.t) {
            (Some(a), Some(b)) if b > a => other,
            (None, Some(_)) => other,
            _ => self,
        }
    }

    /// The earlier of two ends (an unbounded one is the latest).
    fn earlier(self, other: End) -> End {
        match (self.t, other.t) {
            (Some(a), Some(b)) if b < a => other,
            (None, Some(_)) => other,
            _ => self,
        }
    }
}

/// The crossing `[t_in, t_out]` from `entry` to `exit` against the interval: the entry if it
/// is in it (a front-face hit), else the exit; `margin` lowered to both ends' distances from
/// the interval's ends.
fn first_end(
    query: &Query,
    (entry, exit): (End, End),
    (t_in, t_out): (Dd, Dd),
    length: Dd,
    margin: &mut f64,
) -> Option<(End, Dd, bool)> {
    for end in [entry, exit] {
        let t = [end.t.unwrap_or(Dd::ZERO)];
        *margin = margin.min(end_margin(query, &t, end.speed, length));
    }
    if in_interval(query, t_in) {
        Some((entry, t_in, true))
    } else if in_interval(query, t_out) {
        Some((exit, t_out, false))
    } else {
        None
    }
}

/// Whether a query on a shape along an axis (a cylinder, a capsule) is valid: finite values,
/// a positive radius, a half-height of at least zero, a non-zero direction, interval ends that
/// are not `NaN` and an axis index below 3.
fn axial_valid(query: &Query, center: [f64; 3], axis: usize, half: f64, radius: f64) -> bool {
    let ends_valid = !query.t_min.is_nan() && !query.t_max.is_nan();
    finite(&[query.origin, query.direction, center], &[half, radius])
        && radius > 0.0
        && half >= 0.0
        && query.direction != [0.0; 3]
        && ends_valid
        && axis <= 2
}

/// The first hit of `query` on the solid capped cylinder of `center`, axis `axis` (0, 1, 2 for
/// x, y, z), `half_height` and `radius`.
///
/// The side's roots `t₁ ≤ t₂` of `|f' + tD'|² = r²` by the full quadratic formula (`f = O − C`,
/// `'` dropping the axial component), the caps' slab `[s₁, s₂]` by division: the solid is
/// crossed over `[max(t₁, s₁), min(t₂, s₂)]`, entered on the part of the larger and left on
/// the part of the smaller. Margin, relative to `L = |O − C| + r + h`: the ray's distance from
/// the axis against `r` (for a ray along the axis, its origin's), a ray parallel to the caps
/// against their slab, and the gaps between entry and exit and between each side root and
/// the cap beside it (where the part hit changes: the rim), each weighted by the speeds along
/// the ray of the two ends (`|D_k|` for a cap, `|D'|·cos θ` for the side at incidence `θ`),
/// and the entry and exit against the interval's ends.
///
/// ```
/// use isect::reference::{Query, ray_cylinder};
///
/// let query = Query { origin: [0.0, 5.0, 0.25], direction: [0.0, -1.0, 0.0], t_min: 0.0, t_max: f64::INFINITY };
/// let hit = ray_cylinder(&query, [0.0; 3], 1, 1.0, 0.5).hit.unwrap();
/// assert_eq!((hit.t, hit.normal), (4.0, [0.0, 1.0, 0.0]));
/// // Along the side's surface, 0.5 from the axis: on the boundary.
/// let along = Query { origin: [0.5, 5.0, 0.0], ..query };
/// assert_eq!(ray_cylinder(&along, [0.0; 3], 1, 1.0, 0.5).margin, 0.0);
/// ```
#[must_use]
pub fn ray_cylinder(
    query: &Query,
    center: [f64; 3],
    axis: usize,
    half_height: f64,
    radius: f64,
) -> Outcome {
    if !axial_valid(query, center, axis, half_height, radius) {
        return INVALID;
    }
    let (o, d) = (v(query.origin), v(query.direction));
    let f = sub(o, v(center));
    let (r, h) = (Dd::from(radius), Dd::from(half_height));
    let length = norm(f) + r + h;
    let (mut fp, mut dp) = (f, d);
    fp[axis] = Dd::ZERO;
    dp[axis] = Dd::ZERO;
    let (fk, dk) = (f[axis], d[axis]);
    let (a, b, c) = (dot(dp, dp), dot(fp, dp), dot(fp, fp) - r * r);
    let relative = |x: Dd| (x.abs() / length).to_f64();
    let miss = |margin: f64| Outcome {
        hit: None,
        margin,
        scale: length.to_f64(),
        condition: (length / r).to_f64(),
        invalid: false,
        end_gap: f64::INFINITY,
    };
    let mut margin;
    let (side_in, side_out) = if a.is_zero() {
        margin = relative(norm(fp) - r);
        if c > Dd::ZERO {
            return miss(margin);
        }
        (End::OPEN, End::OPEN)
    } else {
        let p2 = dot(fp, fp) - b * b / a;
        let p = if p2 > Dd::ZERO { p2.sqrt() } else { Dd::ZERO };
        margin = relative(p - r);
        let disc = b * b - a * c;
        if disc < Dd::ZERO {
            return miss(margin);
        }
        let root = disc.sqrt();
        let cos2 = (r * r - p * p) / (r * r);
        let cos = if cos2 > Dd::ZERO {
            cos2.sqrt()
        } else {
            Dd::ZERO
        };
        let speed = a.sqrt() * cos;
        let end = |t: Dd| End {
            t: Some(t),
            speed,
            on: On::Side,
        };
        (end((-b - root) / a), end((-b + root) / a))
    };
    let (slab_in, slab_out) = if dk.is_zero() {
        margin = margin.min(relative(h - fk.abs()));
        if fk.abs() > h {
            return miss(margin);
        }
        let open = End {
            on: On::Cap { top: false },
            ..End::OPEN
        };
        (open, open)
    } else {
        let (low, high) = ((-h - fk) / dk, (h - fk) / dk);
        let down = dk < Dd::ZERO;
        let end = |t: Dd, top: bool| End {
            t: Some(t),
            speed: dk.abs(),
            on: On::Cap { top },
        };
        if down {
            (end(high, true), end(low, false))
        } else {
            (end(low, false), end(high, true))
        }
    };
    margin = margin
        .min(side_in.gap(slab_in, length))
        .min(side_out.gap(slab_out, length));
    let (entry, exit) = (side_in.later(slab_in), side_out.earlier(slab_out));
    margin = margin.min(entry.gap(exit, length));
    let (Some(t_in), Some(t_out)) = (entry.t, exit.t) else {
        // Only where `|D'|²` underflowed in a direction parallel to the caps: beyond the
        // oracle's range.
        return miss(0.0);
    };
    if t_in > t_out {
        return miss(margin);
    }
    let pick = first_end(query, (entry, exit), (t_in, t_out), length, &mut margin);
    let hit = pick.map(|(end, t, front_face)| {
        let mut point = out(add(o, scale(d, t)));
        let mut normal = [0.0; 3];
        if let On::Cap { top } = end.on {
            let offset = if top { h } else { -h };
            point[axis] = (Dd::from(center[axis]) + offset).to_f64();
            normal[axis] = if top { 1.0 } else { -1.0 };
        } else {
            let radial = add(fp, scale(dp, t));
            normal = out(scale(radial, Dd::ONE / norm(radial)));
        }
        (
            RefHit {
                t: t.to_f64(),
                point,
                normal,
                front_face,
                barycentric: None,
            },
            if end.on != On::Side {
                1.0
            } else {
                (length / (r * end.speed / a.sqrt())).to_f64()
            },
        )
    });
    Outcome {
        hit: hit.map(|(h, _)| h),
        margin,
        scale: length.to_f64(),
        condition: hit.map_or((length / r).to_f64(), |(_, k)| k),
        invalid: false,
        end_gap: end_gap(query, &[t_in, t_out]),
    }
}

/// The first hit of `query` on the solid cone of `center`, axis `axis` (0, 1, 2 for x, y, z),
/// `half_height` and `radius`: apex at `center + half_height·e_axis`, a base of `radius` at
/// `center − half_height·e_axis`.
///
/// The double cone `H²|f' + tD'|² = r²a(t)²` (`f = O − C`, `'` dropping the axial component,
/// `H = 2h`, `a(t) = h − f_k − tD_k` the depth below the apex) by the full quadratic formula:
/// inside it over `[t₁, t₂]` (a leading coefficient `A > 0`), outside it (`A < 0`: both
/// nappes) or from one root on (`A = 0`); each of those pieces cut to the slab `0 ≤ a ≤ H`
/// by division, and the cone crossed over the piece that is left (the upper nappe lies
/// outside the slab). Entered on the part of the later start, left on the part of the earlier
/// end. Margin, relative to `L = |O − C| + r + h`: the ray's distance from grazing the side,
/// `|r·|u| − H·|w|| / (2(r + H)·|D|)` (`u = a(0)·D' + D_k·f'`, `w = (f' × D')_k`: the
/// discriminant is `H²(r²|u|² − H²w²)`); a ray parallel to the base against the slab; the
/// gaps between each end of the crossing and the other part's (the rim, the apex) and
/// between entry and exit, each weighted by the speeds along the ray of the two ends; and the
/// entry and exit against the interval's ends.
///
/// ```
/// use isect::reference::{Query, ray_cone};
///
/// let query = Query { origin: [0.0, -5.0, 0.25], direction: [0.0, 1.0, 0.0], t_min: 0.0, t_max: f64::INFINITY };
/// let hit = ray_cone(&query, [0.0; 3], 1, 1.0, 0.5).hit.unwrap();
/// assert_eq!((hit.t, hit.normal), (4.0, [0.0, -1.0, 0.0]));
/// // Straight down onto the apex: a boundary.
/// let apex = Query { origin: [0.0, 5.0, 0.0], direction: [0.0, -1.0, 0.0], ..query };
/// assert_eq!(ray_cone(&apex, [0.0; 3], 1, 1.0, 0.5).margin, 0.0);
/// ```
#[must_use]
pub fn ray_cone(
    query: &Query,
    center: [f64; 3],
    axis: usize,
    half_height: f64,
    radius: f64,
) -> Outcome {
    if !axial_valid(query, center, axis, half_height, radius) || !(half_height > 0.0) {
        return INVALID;
    }
    // The discriminant is of degree eight: solved with lengths and the direction scaled by
    // powers of two (exactly) to about one, so that no intermediate leaves `f64`'s range.
    let big = |v: [f64; 3]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let lengths = power_of_two_below(
        big(query.origin)
            .max(big(center))
            .max(half_height)
            .max(radius),
    );
    rescaled(query, lengths, |scaled| {
        ray_cone_scaled(
            scaled,
            center.map(|x| x / lengths),
            axis,
            half_height / lengths,
            radius / lengths,
        )
    })
}

/// [`ray_cone`] on a query scaled to about one.
fn ray_cone_scaled(
    query: &Query,
    center: [f64; 3],
    axis: usize,
    half_height: f64,
    radius: f64,
) -> Outcome {
    let (o, d) = (v(query.origin), v(query.direction));
    let f = sub(o, v(center));
    let (r, h) = (Dd::from(radius), Dd::from(half_height));
    let height = h + h;
    let length = norm(f) + r + h;
    let (mut fp, mut dp) = (f, d);
    fp[axis] = Dd::ZERO;
    dp[axis] = Dd::ZERO;
    let (y, e) = (h - f[axis], -d[axis]);
    // The quadric divided by `m²`, `m` the power of two nearest `max(H, r)` (exactly): its
    // coefficients of the lengths' size, so that the discriminant (of degree eight) neither
    // underflows nor overflows for a cone far smaller or larger than its distance.
    let m = Dd::from(power_of_two_below((2.0 * half_height).max(radius)));
    let (hq, rq) = (height / m, r / m);
    let (h2, r2) = (hq * hq, rq * rq);
    let a = h2 * dot(dp, dp) - r2 * e * e;
    let b = h2 * dot(fp, dp) - r2 * y * e;
    let c = h2 * dot(fp, fp) - r2 * y * y;
    let relative = |x: Dd| (x.abs() / length).to_f64();
    let miss = |margin: f64| Outcome {
        hit: None,
        margin,
        scale: length.to_f64(),
        condition: (length / r).to_f64(),
        invalid: false,
        end_gap: f64::INFINITY,
    };
    let u = sub(scale(dp, y), scale(fp, e));
    let w = cross(fp, dp)[axis];
    let speed = norm(d);
    let mut margin = relative((rq * norm(u) - hq * w.abs()) / (Dd::from(2.0) * (rq + hq) * speed));
    // The base is the bottom cap, the apex the top one.
    let (base, apex, open) = (On::Cap { top: false }, On::Cap { top: true }, End::OPEN);
    let disc = b * b - a * c;
    // The side's pieces, each an interval of `t` inside the double cone.
    let side_end = |t: Dd| {
        // The speed at which the ray crosses the side: `|Q'(t)| / |∇Q|`.
        let q = add(fp, scale(dp, t));
        let depth = y + t * e;
        let mut gradient = scale(q, h2);
        gradient[axis] = r2 * depth;
        End {
            t: Some(t),
            speed: (Dd::from(2.0) * (a * t + b)).abs() / (Dd::from(2.0) * norm(gradient)),
            on: On::Side,
        }
    };
    let mut pieces: [Option<(End, End)>; 2] = [None, None];
    if a.is_zero() {
        if b.is_zero() {
            if c <= Dd::ZERO {
                pieces[0] = Some((open, open));
            }
        } else {
            let t = -c / (Dd::from(2.0) * b);
            pieces[0] = Some(if b > Dd::ZERO {
                (open, side_end(t))
            } else {
                (side_end(t), open)
            });
        }
    } else if disc >= Dd::ZERO {
        let root = disc.sqrt();
        let (t1, t2) = ((-b - root) / a, (-b + root) / a);
        let (lo, hi) = if t1 < t2 { (t1, t2) } else { (t2, t1) };
        if a > Dd::ZERO {
            pieces[0] = Some((side_end(lo), side_end(hi)));
        } else {
            pieces[0] = Some((open, side_end(lo)));
            pieces[1] = Some((side_end(hi), open));
        }
    } else if a < Dd::ZERO {
        // Outside the double cone nowhere: the whole line is inside it.
        pieces[0] = Some((open, open));
    }
    // The slab `0 ≤ a(t) ≤ H`.
    let (slab_in, slab_out) = if e.is_zero() {
        margin = margin.min(relative(h - f[axis].abs()));
        if f[axis].abs() > h {
            return miss(margin);
        }
        let open = End { on: base, ..open };
        (open, open)
    } else {
        // a(t) = 0 at the apex, H at the base.
        let (at_apex, at_base) = (-y / e, (height - y) / e);
        let end = |t: Dd, on: On| End {
            t: Some(t),
            speed: e.abs(),
            on,
        };
        if at_apex < at_base {
            (end(at_apex, apex), end(at_base, base))
        } else {
            (end(at_base, base), end(at_apex, apex))
        }
    };
    let mut crossing = None;
    for (side_in, side_out) in pieces.into_iter().flatten() {
        margin = margin
            .min(side_in.gap(slab_in, length))
            .min(side_out.gap(slab_out, length));
        let (entry, exit) = (side_in.later(slab_in), side_out.earlier(slab_out));
        margin = margin.min(entry.gap(exit, length));
        if let (Some(t_in), Some(t_out)) = (entry.t, exit.t) {
            if t_in <= t_out {
                crossing = Some((entry, exit, t_in, t_out));
            }
        }
    }
    let Some((entry, exit, t_in, t_out)) = crossing else {
        return miss(margin);
    };
    let pick = first_end(query, (entry, exit), (t_in, t_out), length, &mut margin);
    let hit = pick.map(|(end, t, front_face)| {
        let mut point = out(add(o, scale(d, t)));
        let mut normal = [0.0; 3];
        let mut condition = 1.0;
        match end.on {
            On::Cap { top } => {
                let offset = if top { h } else { -h };
                point[axis] = (Dd::from(center[axis]) + offset).to_f64();
                normal[axis] = if top { 1.0 } else { -1.0 };
            }
            On::Side => {
                let q = add(fp, scale(dp, t));
                let mut gradient = scale(q, h2);
                gradient[axis] = r2 * (y + t * e);
                let n = norm(gradient);
                normal = out(scale(gradient, Dd::ONE / n));
                // The normal turns with the point about the axis at the local radius.
                let cos = (dot(gradient, d) / (n * speed)).abs();
                condition = (length / (norm(q) * cos)).to_f64();
            }
        }
        (
            RefHit {
                t: t.to_f64(),
                point,
                normal,
                front_face,
                barycentric: None,
            },
            condition,
        )
    });
    Outcome {
        hit: hit.map(|(h, _)| h),
        margin,
        scale: length.to_f64(),
        condition: hit.map_or((length / r).to_f64(), |(_, k)| k),
        invalid: false,
        end_gap: end_gap(query, &[t_in, t_out]),
    }
}

/// The first hit of `query` on the bilinear patch of `corners` `[p00, p10, p01, p11]`.
///
/// The algebraic elimination (S. D. Ramsey, K. Potter and C. Hansen, "Ray Bilinear Patch
/// Intersections", *Journal of Graphics Tools* 9(3), 2004), not the kernel's geometric one:
/// `E(u, v) = P(u, v) − O` is parallel to `D`, so its components along two directions across
/// `D` vanish, two bilinear equations whose difference (weighed to cancel `uv`) is linear; the
/// other is then a quadratic in one parameter, solved by the full quadratic formula (where
/// neither equation has a `uv` term, as for a parallelogram, the two are linear and solved by
/// Cramer's rule), `t` from `E·D/|D|²`. The query is scaled by powers of two to about one
/// first, as for [`ray_cone`].
///
/// Margin, relative to `L = |P₀₀ − O| + the edges' lengths`: each root's distance from the
/// patch's edges along the surface, times the cosine of incidence and the sine of the angle
/// between `∂P/∂u` and `∂P/∂v` there (a skewed patch's parameters, and so the test against its
/// edges, are that much more sensitive); the ray's nearness to tangency (where two hits merge
/// at a silhouette, or the ray lies in the surface along a ruling): the discriminant of the
/// kernel's quadratic in `u` against its terms, where its double root is near the patch;
/// the gap between the roots along the ray; the ray's distance from a collapsed side (two
/// neighbouring corners the same point: a singular point, where the roots form a curve),
/// squared, or times its length for a side under 1/64 of the sides', and from a side it runs
/// along; and
/// the roots against the interval's ends.
///
/// ```
/// use isect::reference::{Query, ray_bilinear};
///
/// let query = Query { origin: [0.25, 0.5, 2.0], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: f64::INFINITY };
/// let square = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]];
/// let hit = ray_bilinear(&query, square).hit.unwrap();
/// assert_eq!((hit.t, hit.normal), (2.0, [0.0, 0.0, 1.0]));
/// // Straight down onto an edge: a boundary.
/// let edge = Query { origin: [1.0, 0.5, 2.0], ..query };
/// assert_eq!(ray_bilinear(&edge, square).margin, 0.0);
/// ```
#[must_use]
pub fn ray_bilinear(query: &Query, corners: [[f64; 3]; 4]) -> Outcome {
    let ends_valid = !query.t_min.is_nan() && !query.t_max.is_nan();
    if !finite(&[query.origin, query.direction], &[])
        || !finite(&corners, &[])
        || !ends_valid
        || query.direction == [0.0; 3]
    {
        return INVALID;
    }
    let big = |v: [f64; 3]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let lengths = power_of_two_below(
        corners
            .iter()
            .fold(big(query.origin), |m, c| m.max(big(*c))),
    );
    if lengths == 0.0 {
        // Every corner and the origin at zero: a point, on every boundary.
        return ray_bilinear_scaled(query, corners);
    }
    rescaled(query, lengths, |scaled| {
        ray_bilinear_scaled(scaled, corners.map(|c| c.map(|x| x / lengths)))
    })
}

/// [`ray_bilinear`] on a query scaled to about one.
fn ray_bilinear_scaled(query: &Query, corners: [[f64; 3]; 4]) -> Outcome {
    let (o, d) = (v(query.origin), v(query.direction));
    let [p00, p10, p01, p11] = corners.map(v);
    let a = add(sub(p11, p10), sub(p00, p01));
    let (b, c, e) = (sub(p10, p00), sub(p01, p00), sub(p00, o));
    let spread = norm(b) + norm(c) + norm(sub(p11, p10)) + norm(sub(p11, p01));
    let length = norm(e) + spread;
    // A collapsed side (two neighbouring corners the same point) is a singular point of the
    // surface, where the elimination's roots degenerate into a curve: a ray through it lies on
    // a boundary. Near it the coefficients' sensitivity grows as one over the ray's distance
    // `ρ` from it, so a decision is sure only from `ρ/L` above about `√ε`: the margin is
    // `(ρ/L)²`.
    let mut singular = f64::INFINITY;
    for [a, b] in [[p00, p10], [p10, p11], [p11, p01], [p01, p00]] {
        let side = sub(b, a);
        if side.iter().all(|x| x.is_zero()) {
            let away = (norm(cross(sub(a, o), d)) / norm(d) / length).to_f64();
            singular = singular.min(away * away);
        } else if (norm(side) / spread).to_f64() < 1.0 / 64.0 {
            // Near a short side (under 1/64 of the sides' lengths) the patch is near that
            // singular point:
            // `ρ(ρ + |side|)/L²`, `ρ` the ray's distance from the nearer of the side's ends.
            let rho = |c: V| (norm(cross(sub(c, o), d)) / norm(d) / length).to_f64();
            let away = rho(a).min(rho(b));
            let short = (norm(side) / length).to_f64();
            singular = singular.min(away * (away + short));
        }
        if norm(cross(side, d)) <= Dd::from(2f64.powi(-80)) * norm(side) * norm(d) {
            // A ray along a side (parallel to it within double-double's precision) meets its
            // line everywhere or nowhere, and the elimination degenerates too: the distance
            // between the two lines (the corner's from the ray's).
            let away = norm(cross(sub(a, o), d)) / norm(d);
            singular = singular.min((away / length).to_f64());
        }
    }
    let miss = |margin: f64| Outcome {
        hit: None,
        margin: margin.min(singular),
        scale: length.to_f64(),
        condition: 1.0,
        invalid: false,
        end_gap: f64::INFINITY,
    };
    if spread.is_zero() {
        // A point: every ray passes on a boundary.
        return miss(0.0);
    }
    // The ray's nearness to tangency: Reshetov's quadratic in u (the kernel's) has a double
    // root where the ray touches the surface or lies in it along a ruling. Its discriminant
    // against the coefficients' terms (each of the size |D|·L·spread) falls linearly with
    // the ray's distance from tangency, where the gap between two roots falls only as its
    // square root. Counted where the double root is near the patch.
    let tangency = {
        let (q10, e11, w) = (add(e, b), sub(p11, p10), sub(p01, p11));
        let ra = dot(cross(e, d), c);
        let rc = dot(cross(b, w), d);
        let rb = dot(cross(q10, d), e11) - ra - rc;
        let disc = rb * rb - Dd::from(4.0) * ra * rc;
        let terms = norm(d) * length * spread * (ra.abs() + rb.abs() + rc.abs());
        let vertex = if rc.is_zero() {
            None
        } else {
            Some((-rb / (Dd::from(2.0) * rc)).to_f64())
        };
        match vertex {
            Some(u) if (-0.25..=1.25).contains(&u) && !terms.is_zero() => {
                (disc.abs() / terms).to_f64()
            }
            _ => f64::INFINITY,
        }
    };
    // Two directions across D: D × e_k for the axis k where D is smallest, and D × that.
    let k = (0..3).fold(0, |k, i| {
        if query.direction[i].abs() < query.direction[k].abs() {
            i
        } else {
            k
        }
    });
    let mut axis = [Dd::ZERO; 3];
    axis[k] = Dd::ONE;
    let n1 = cross(d, axis);
    let n2 = cross(d, n1);
    // E(u, v)·n = (a·n) uv + (b·n) u + (c·n) v + e·n = 0 for n = n1, n2.
    let coefficients = |n: V| [dot(a, n), dot(b, n), dot(c, n), dot(e, n)];
    let ([a1, b1, c1, d1], [a2, b2, c2, d2]) = (coefficients(n1), coefficients(n2));
    let mut roots: [Option<(Dd, Dd)>; 2] = [None, None];
    if a1.is_zero() && a2.is_zero() {
        // Both linear: Cramer's rule; a singular system is a ray in a plane of the rulings.
        let det = b1 * c2 - b2 * c1;
        if det.is_zero() {
            return miss(0.0);
        }
        roots[0] = Some(((c1 * d2 - c2 * d1) / det, (b2 * d1 - b1 * d2) / det));
    } else {
        // a1·eq2 − a2·eq1: lu·u + lv·v + l0 = 0.
        let (lu, lv, l0) = (a1 * b2 - a2 * b1, a1 * c2 - a2 * c1, a1 * d2 - a2 * d1);
        let (eq_a, eq_b, eq_c, eq_d) = if a1.abs() >= a2.abs() {
            (a1, b1, c1, d1)
        } else {
            (a2, b2, c2, d2)
        };
        if lu.is_zero() && lv.is_zero() {
            // The two equations are one: the ray lies in a plane of the rulings, a boundary.
            return miss(0.0);
        }
        // One parameter as a line in the other (the better conditioned way), then the
        // quadratic: w = alpha·s + beta, with (s, w) = (u, v) if solve_v else (v, u).
        let solve_v = lv.abs() >= lu.abs();
        let (alpha, beta) = if solve_v {
            (-lu / lv, -l0 / lv)
        } else {
            (-lv / lu, -l0 / lu)
        };
        let (qa, qb, qc) = if solve_v {
            (
                eq_a * alpha,
                eq_a * beta + eq_b + eq_c * alpha,
                eq_c * beta + eq_d,
            )
        } else {
            (
                eq_a * alpha,
                eq_a * beta + eq_c + eq_b * alpha,
                eq_b * beta + eq_d,
            )
        };
        let pair = |s: Dd| {
            let w = alpha * s + beta;
            if solve_v { (s, w) } else { (w, s) }
        };
        if qa.is_zero() {
            if !qb.is_zero() {
                roots[0] = Some(pair(-qc / qb));
            }
        } else {
            let disc = qb * qb - Dd::from(4.0) * qa * qc;
            if disc < Dd::ZERO {
                return miss(tangency);
            }
            let root = disc.sqrt();
            let two = Dd::from(2.0);
            roots = [
                Some(pair((-qb - root) / (two * qa))),
                Some(pair((-qb + root) / (two * qa))),
            ];
        }
    }
    let speed = norm(d);
    let mut margin = tangency.min(singular);
    let mut best: Option<(Dd, V, f64)> = None;
    let mut ts = [Dd::ZERO; 2];
    let mut count = 0;
    for (u, w) in roots.into_iter().flatten() {
        let one = Dd::ONE;
        let point = add(add(add(e, scale(b, u)), scale(c, w)), scale(a, u * w));
        let t = dot(point, d) / (speed * speed);
        let (pu, pv) = (add(b, scale(a, w)), add(c, scale(a, u)));
        let normal = cross(pu, pv);
        let nn = norm(normal);
        let (cos, sin) = if nn.is_zero() {
            (Dd::ZERO, Dd::ZERO)
        } else {
            (
                (dot(normal, d) / (nn * speed)).abs(),
                nn / (norm(pu) * norm(pv)),
            )
        };
        let edge_u = (if u < one - u { u } else { one - u }).abs() * norm(pu);
        let edge_v = (if w < one - w { w } else { one - w }).abs() * norm(pv);
        let edge = if edge_u < edge_v { edge_u } else { edge_v };
        margin = margin.min((edge * cos * sin / length).to_f64());
        let inside = Dd::ZERO <= u && u <= one && Dd::ZERO <= w && w <= one;
        if inside {
            margin = margin.min(end_margin(query, &[t], speed * cos, length));
            ts[count] = t;
            count += 1;
            if in_interval(query, t) && best.is_none_or(|(bt, ..)| t < bt) {
                // The normal turns with (u, v) by |a| over |∂P/∂u||∂P/∂v| per unit of
                // distance along the surface, where the parameters' error lies.
                let turn = norm(a) / (norm(pu) * norm(pv));
                best = Some((t, normal, (sin / (Dd::ONE + spread * turn)).to_f64()));
            }
        }
    }
    if count == 2 {
        margin = margin.min(((ts[0] - ts[1]).abs() * speed / length).to_f64());
    }
    let end_gap = end_gap(query, &ts[..count]);
    let Some((t, normal, sin_over_turn)) = best else {
        return Outcome {
            end_gap,
            ..miss(margin)
        };
    };
    let unit = scale(normal, Dd::ONE / norm(normal));
    let hit = RefHit {
        t: t.to_f64(),
        point: out(add(o, scale(d, t))),
        normal: out(unit),
        front_face: dot(normal, d) < Dd::ZERO,
        barycentric: None,
    };
    let cos = (dot(unit, d) / speed).abs().to_f64();
    Outcome {
        hit: Some(hit),
        margin,
        scale: length.to_f64(),
        condition: (length.to_f64() / (spread.to_f64() * cos * sin_over_turn)).max(1.0),
        invalid: false,
        end_gap,
    }
}

/// The first hit of `query` on the capsule of `center`, axis `axis` (0, 1, 2 for x, y, z),
/// `half_length` and `radius`: the points within `radius` of the segment
/// `center ± half_length·e_axis`.
///
/// The line meets the union of the capsule's three parts, the cylinder between the segment's
/// ends (its side's roots by the full quadratic formula, its slab by division) and a ball on
/// each end (the sphere's formula), over the union of their intervals: entered at the least
/// entry, left at the greatest exit. The normal is the hit point's offset from its nearest
/// point on the segment. Margin, relative to `L = |O − C| + r + h`: the line's distance from
/// the segment against `r` (the only hit/miss boundary: the surface is smooth), and the entry
/// and exit against the interval's ends, weighted by the cosine of incidence.
///
/// ```
/// use isect::reference::{Query, ray_capsule};
///
/// let query = Query { origin: [0.0, 5.0, 0.0], direction: [0.0, -1.0, 0.0], t_min: 0.0, t_max: f64::INFINITY };
/// let hit = ray_capsule(&query, [0.0; 3], 1, 1.0, 0.5).hit.unwrap();
/// assert_eq!((hit.t, hit.normal), (3.5, [0.0, 1.0, 0.0]));
/// // Along the side's surface, 0.5 from the axis: on the boundary.
/// let along = Query { origin: [0.5, 5.0, 0.0], ..query };
/// assert_eq!(ray_capsule(&along, [0.0; 3], 1, 1.0, 0.5).margin, 0.0);
/// ```
#[must_use]
pub fn ray_capsule(
    query: &Query,
    center: [f64; 3],
    axis: usize,
    half_length: f64,
    radius: f64,
) -> Outcome {
    if !axial_valid(query, center, axis, half_length, radius) {
        return INVALID;
    }
    let (o, d) = (v(query.origin), v(query.direction));
    let f = sub(o, v(center));
    let (r, h) = (Dd::from(radius), Dd::from(half_length));
    let length = norm(f) + r + h;
    let a = dot(d, d);
    let mut e = [Dd::ZERO; 3];
    e[axis] = Dd::ONE;
    // The line's distance from the segment: from the segment's point `s·e` nearest the line.
    let perpendicular = |w: V| sub(w, scale(d, dot(w, d) / a));
    let (g, k) = (perpendicular(scale(f, -Dd::ONE)), perpendicular(e));
    let kk = dot(k, k);
    let s = if kk > Dd::ZERO {
        let s = -dot(g, k) / kk;
        if s > h {
            h
        } else if s < -h {
            -h
        } else {
            s
        }
    } else {
        Dd::ZERO
    };
    let rho = norm(add(g, scale(k, s)));
    let margin = ((rho - r).abs() / length).to_f64();
    let miss = Outcome {
        hit: None,
        margin,
        scale: length.to_f64(),
        condition: (length / r).to_f64(),
        invalid: false,
        end_gap: f64::INFINITY,
    };
    // Each part's interval on the line.
    let ball = |z: Dd| {
        let g = sub(f, scale(e, z));
        let (b, c) = (dot(g, d), dot(g, g) - r * r);
        let disc = b * b - a * c;
        (disc >= Dd::ZERO).then(|| {
            let root = disc.sqrt();
            ((-b - root) / a, (-b + root) / a)
        })
    };
    let body = || {
        let (mut fp, mut dp) = (f, d);
        fp[axis] = Dd::ZERO;
        dp[axis] = Dd::ZERO;
        let (ap, bp, cp) = (dot(dp, dp), dot(fp, dp), dot(fp, fp) - r * r);
        let (fk, dk) = (f[axis], d[axis]);
        // Bounded: `a' = 0` only with `D_k ≠ 0`, and the other way round.
        let side = if ap.is_zero() {
            (cp <= Dd::ZERO).then_some((None, None))
        } else {
            let disc = bp * bp - ap * cp;
            (disc >= Dd::ZERO).then(|| {
                let root = disc.sqrt();
                (Some((-bp - root) / ap), Some((-bp + root) / ap))
            })
        }?;
        let slab = if dk.is_zero() {
            (fk.abs() <= h).then_some((None, None))
        } else {
            let (low, high) = ((-h - fk) / dk, (h - fk) / dk);
            Some(if dk < Dd::ZERO {
                (Some(high), Some(low))
            } else {
                (Some(low), Some(high))
            })
        }?;
        let pick = |x: Option<Dd>, y: Option<Dd>, later: bool| match (x, y) {
            (Some(x), Some(y)) => {
                if (y > x) == later {
                    y
                } else {
                    x
                }
            }
            (Some(x), None) | (None, Some(x)) => x,
            (None, None) => Dd::ZERO,
        };
        let (entry, exit) = (pick(side.0, slab.0, true), pick(side.1, slab.1, false));
        (entry <= exit).then_some((entry, exit))
    };
    let mut crossed: Option<(Dd, Dd)> = None;
    for part in [ball(h), ball(-h), body()].into_iter().flatten() {
        crossed = Some(match crossed {
            None => part,
            Some((entry, exit)) => (
                if part.0 < entry { part.0 } else { entry },
                if part.1 > exit { part.1 } else { exit },
            ),
        });
    }
    let Some((t_in, t_out)) = crossed else {
        return miss;
    };
    // The normal at a point: its offset from the segment's nearest point.
    let normal_at = |t: Dd| {
        let mut w = add(f, scale(d, t));
        let z = w[axis];
        w[axis] = if z > h {
            z - h
        } else if z < -h {
            z + h
        } else {
            Dd::ZERO
        };
        scale(w, Dd::ONE / norm(w))
    };
    let cos = |t: Dd| dot(normal_at(t), d).abs() / a.sqrt();
    let mut margin = margin;
    for t in [t_in, t_out] {
        margin = margin.min(end_margin(query, &[t], a.sqrt() * cos(t), length));
    }
    let pick = if in_interval(query, t_in) {
        Some((t_in, true))
    } else if in_interval(query, t_out) {
        Some((t_out, false))
    } else {
        None
    };
    let hit = pick.map(|(t, front_face)| RefHit {
        t: t.to_f64(),
        point: out(add(o, scale(d, t))),
        normal: out(normal_at(t)),
        front_face,
        barycentric: None,
    });
    Outcome {
        hit,
        margin,
        condition: pick.map_or(miss.condition, |(t, _)| (length / (r * cos(t))).to_f64()),
        end_gap: end_gap(query, &[t_in, t_out]),
        ..miss
    }
}

/// Whether the segment of `query`'s ray over its interval meets the closed box from `min` to
/// `max`, decided exactly over the whole `f64` range, subnormals included: each slab's entry
/// and exit as numerators over `|D_i|`, compared by cross-multiplication in exact dyadic
/// rationals. `None` for input with a `NaN` or an infinity other than the interval's ends,
/// where no exact answer is asked of the kernels.
///
/// ```
/// use isect::reference::{Query, ray_box};
///
/// let query = Query { origin: [0.5, 0.5, 3.0], direction: [0.0, 0.0, -2.0], t_min: 0.0, t_max: 1.0 };
/// assert_eq!(ray_box(&query, [0.0; 3], [1.0; 3]), Some(true)); // enters at t = 1
/// let short = Query { t_max: 0.99, ..query };
/// assert_eq!(ray_box(&short, [0.0; 3], [1.0; 3]), Some(false));
/// ```
#[must_use]
pub fn ray_box(query: &Query, min: [f64; 3], max: [f64; 3]) -> Option<bool> {
    if [query.t_min, query.t_max].iter().any(|t| t.is_nan()) {
        return None;
    }
    let exact = |x: f64| Dyadic::from_f64(x);
    let at_most = |a: &Dyadic, b: &Dyadic| (b - a).signum() >= 0;
    let zero = exact(0.0)?;
    let mut axes = std::vec::Vec::with_capacity(3);
    for i in 0..3 {
        // Entry and exit numerators over |D_i|, folded by the sign of D_i.
        let o = exact(query.origin[i])?;
        let (lo, hi) = (&exact(min[i])? - &o, &exact(max[i])? - &o);
        let d = query.direction[i];
        axes.push(if d < 0.0 {
            (-&hi, -&lo, exact(-d)?)
        } else {
            (lo, hi, exact(d)?)
        });
    }
    let mut inside = query.t_min <= query.t_max;
    for (near, far, speed) in &axes {
        if speed.signum() == 0 {
            inside &= at_most(near, &zero) && at_most(&zero, far);
            continue;
        }
        // near/speed ≤ t_max and t_min ≤ far/speed; an infinite end bounds nothing.
        if let Some(t_max) = exact(query.t_max) {
            inside &= at_most(near, &(&t_max * speed));
        }
        if let Some(t_min) = exact(query.t_min) {
            inside &= at_most(&(&t_min * speed), far);
        }
        for (other_near, _, other_speed) in &axes {
            if other_speed.signum() != 0 {
                inside &= at_most(&(other_near * speed), &(far * other_speed));
            }
        }
    }
    Some(inside)
}

/// One axis of a box query: the slab's near and far ends as numerators over `speed = |D_i|`
/// (exact), their `t` (double-double), and whether the near end is the `max` face.
struct Slab {
    near: Dyadic,
    far: Dyadic,
    speed: Dyadic,
    t_near: Dd,
    t_far: Dd,
    speed_dd: Dd,
    near_is_max: bool,
}

/// The first hit of `query` on the solid box from `min` to `max` (closed faces, edges and
/// corners included): the entry face at the largest near slab end `t_in` if it is in the
/// interval, else the exit face at the smallest far end `t_out`; a hit only if
/// `t_in ≤ t_out` and the origin is inside every slab the ray is parallel to.
///
/// Every decision is exact, on dyadic rationals (the slab ends compared by
/// cross-multiplication, as in [`ray_box`]); `t` is the decisive end in double-double. Margin,
/// relative to `L = |O − C| + |h|` (`C` the centre, `h` the half extents): two slab ends
/// `t_a`, `t_b` on axes of speeds `|D_a|`, `|D_b|` are `|t_a − t_b| / (L/|D_a| + L/|D_b|)`
/// apart (an end's distance along its axis is at most `L`), taken between `t_in` and `t_out`
/// (an edge or corner grazed), for a hit between every slab's near end and every other's far
/// end (a hit becomes a miss as soon as one pair crosses), and between the hit's end and the
/// next of its kind (an edge hit, where the face changes); a parallel slab's origin distance from its bounds over `L`;
/// each end's distance from the interval's finite ends times its axis's speed, over `L`.
/// An empty box (`min > max` on an axis) is input every routine must miss.
///
/// ```
/// use isect::reference::{Query, ray_cuboid};
///
/// let query = Query { origin: [0.5, 0.5, 3.0], direction: [0.0, 0.0, -2.0], t_min: 0.0, t_max: f64::INFINITY };
/// let hit = ray_cuboid(&query, [0.0; 3], [1.0; 3]).hit.unwrap();
/// assert_eq!((hit.t, hit.normal, hit.front_face), (1.0, [0.0, 0.0, 1.0], true));
/// // Along the edge x = 1, y = 1: a hit on the boundary.
/// let edge = Query { origin: [1.0, 1.0, 3.0], ..query };
/// let outcome = ray_cuboid(&edge, [0.0; 3], [1.0; 3]);
/// assert!(outcome.hit.is_some() && outcome.margin == 0.0);
/// ```
#[must_use]
pub fn ray_cuboid(query: &Query, min: [f64; 3], max: [f64; 3]) -> Outcome {
    let empty = (0..3).any(|i| !(min[i] <= max[i]));
    if !finite(&[query.origin, query.direction, min, max], &[])
        || query.direction == [0.0; 3]
        || query.t_min.is_nan()
        || query.t_max.is_nan()
        || empty
    {
        return INVALID;
    }
    let exact = |x: f64| Dyadic::from_f64(x).expect("finite");
    let center = sub(v(min), scale(sub(v(min), v(max)), Dd::from(0.5)));
    let half = scale(sub(v(max), v(min)), Dd::from(0.5));
    let length = norm(sub(v(query.origin), center)) + norm(half);
    let slabs = [0, 1, 2].map(|i| {
        let o = exact(query.origin[i]);
        (
            &exact(min[i]) - &o,
            &exact(max[i]) - &o,
            exact(query.direction[i]),
        )
    });
    slab_outcome(query, slabs, length, |axis, on_max, t| {
        let mut point = out(add(v(query.origin), scale(v(query.direction), t)));
        point[axis] = if on_max { max[axis] } else { min[axis] };
        let mut normal = [0.0; 3];
        normal[axis] = if on_max { 1.0 } else { -1.0 };
        (point, normal)
    })
}

/// The first hit of `query` on the solid box of `center`, `half_extents` along `axes` (the
/// set `|a_i · (p − C)| ≤ h_i`, whatever the axes; a box if they are orthonormal): the
/// [`ray_cuboid`] oracle on the ray in the box's frame, `o_i = a_i · (O − C)` and
/// `d_i = a_i · D` exact (dyadic), so that every decision is exact. Margins as the box's,
/// relative to `L = max_i |a_i|·|O − C| + |h|` in the box's frame; the normal is `±a_i`
/// normalised, the point `O + tD`. A negative half extent is input every routine must miss.
///
/// ```
/// use isect::reference::{Query, ray_oriented_box};
///
/// let s = std::f64::consts::FRAC_1_SQRT_2;
/// let axes = [[s, s, 0.0], [-s, s, 0.0], [0.0, 0.0, 1.0]];
/// let query = Query { origin: [3.0, 0.0, 0.0], direction: [-1.0, 0.0, 0.0], t_min: 0.0, t_max: f64::INFINITY };
/// // The unit cube turned 45° about z: its edge at x = √½ met head on.
/// let outcome = ray_oriented_box(&query, [0.0; 3], axes, [0.5; 3]);
/// assert!((outcome.hit.unwrap().t - (3.0 - s)).abs() < 1e-15);
/// assert!(outcome.margin < 1e-15); // on the edge
/// ```
#[must_use]
pub fn ray_oriented_box(
    query: &Query,
    center: [f64; 3],
    axes: [[f64; 3]; 3],
    half_extents: [f64; 3],
) -> Outcome {
    let (o, d) = (query.origin, query.direction);
    if !finite(&[o, d, center, half_extents], &[])
        || !finite(&axes, &[])
        || d == [0.0; 3]
        || query.t_min.is_nan()
        || query.t_max.is_nan()
        || half_extents.iter().any(|&h| h < 0.0)
    {
        return INVALID;
    }
    let exact = |x: [f64; 3]| exact3(x).expect("finite");
    let f = sub3(&exact(o), &exact(center));
    let direction = exact(d);
    let widest = axes
        .iter()
        .map(|&a| norm(v(a)))
        .fold(Dd::from(0.0), |a, b| if b > a { b } else { a });
    let length = widest * norm(sub(v(o), v(center))) + norm(v(half_extents));
    let slabs = [0, 1, 2].map(|i| {
        let a = exact(axes[i]);
        let local = dot3(&a, &f);
        let h = Dyadic::from_f64(half_extents[i]).expect("finite");
        (&(-&h) - &local, &h - &local, dot3(&a, &direction))
    });
    slab_outcome(query, slabs, length, |axis, on_max, t| {
        let point = out(add(v(o), scale(v(d), t)));
        let a = v(axes[axis]);
        let sign = Dd::from(if on_max { 1.0 } else { -1.0 });
        (point, out(scale(a, sign / norm(a))))
    })
}

/// The slab oracle on three axes' exact `(min − o, max − o, d)` (a box's, or an oriented
/// box's in its frame), with the query's length scale and the hit point and normal of the
/// face on `axis` (its `max` side or not) at `t`.
fn slab_outcome(
    query: &Query,
    axes: [(Dyadic, Dyadic, Dyadic); 3],
    length: Dd,
    face: impl Fn(usize, bool, Dd) -> ([f64; 3], [f64; 3]),
) -> Outcome {
    let at_most = |a: &Dyadic, b: &Dyadic| (b - a).signum() >= 0;
    let dd = |x: &Dyadic| x.to_dd().unwrap_or(Dd::from(f64::NAN));
    let mut margin = f64::INFINITY;
    let mut inside = true;
    let mut slabs: std::vec::Vec<(usize, Slab)> = std::vec::Vec::new();
    for (i, (below, above, d)) in axes.into_iter().enumerate() {
        if d.signum() == 0 {
            inside &= below.signum() <= 0 && above.signum() >= 0;
            let nearest = dd(&below).abs().to_f64().min(dd(&above).abs().to_f64());
            margin = margin.min(nearest / length.to_f64());
            continue;
        }
        let negative = d.signum() < 0;
        let (near, far, speed) = if negative {
            (-&above, -&below, -&d)
        } else {
            (below, above, d)
        };
        let speed_dd = dd(&speed);
        slabs.push((
            i,
            Slab {
                t_near: dd(&near) / speed_dd,
                t_far: dd(&far) / speed_dd,
                near,
                far,
                speed,
                speed_dd,
                near_is_max: negative,
            },
        ));
    }
    // The entry: the latest near end; the exit: the earliest far end (exact comparisons).
    let later = |a: &Slab, b: &Slab| !at_most(&(&a.near * &b.speed), &(&b.near * &a.speed));
    let earlier = |a: &Slab, b: &Slab| !at_most(&(&b.far * &a.speed), &(&a.far * &b.speed));
    let mut entry = 0;
    let mut exit = 0;
    for k in 1..slabs.len() {
        if later(&slabs[k].1, &slabs[entry].1) {
            entry = k;
        }
        if earlier(&slabs[k].1, &slabs[exit].1) {
            exit = k;
        }
    }
    let (n, f) = (&slabs[entry].1, &slabs[exit].1);
    let meets = inside && at_most(&(&n.near * &f.speed), &(&f.far * &n.speed));
    let gap = |ta: Dd, sa: Dd, tb: Dd, sb: Dd| {
        ((ta - tb).abs() * sa * sb / (length * (sa + sb))).to_f64()
    };
    margin = margin.min(gap(n.t_near, n.speed_dd, f.t_far, f.speed_dd));
    if meets {
        // A hit turns into a miss as soon as any slab's far end passes another's near end,
        // not only the exit the entry: a slow slab's far end, later than the exit in `t`,
        // may be the nearest in distance.
        for (j, (_, a)) in slabs.iter().enumerate() {
            for (k, (_, b)) in slabs.iter().enumerate() {
                if j != k {
                    margin = margin.min(gap(a.t_near, a.speed_dd, b.t_far, b.speed_dd));
                }
            }
        }
    }
    let within = |num: &Dyadic, speed: &Dyadic| {
        let above_min = Dyadic::from_f64(query.t_min).is_none_or(|t| at_most(&(&t * speed), num));
        let below_max = Dyadic::from_f64(query.t_max).is_none_or(|t| at_most(num, &(&t * speed)));
        // An infinite end bounds only on its own side.
        let min_ok = query.t_min != f64::INFINITY && above_min;
        let max_ok = query.t_max != f64::NEG_INFINITY && below_max;
        min_ok && max_ok
    };
    let pick = if !meets {
        None
    } else if within(&n.near, &n.speed) {
        Some((entry, true))
    } else if within(&f.far, &f.speed) {
        Some((exit, false))
    } else {
        None
    };
    let mut end_gap_value = f64::INFINITY;
    if meets {
        for (t, speed) in [(n.t_near, n.speed_dd), (f.t_far, f.speed_dd)] {
            margin = margin.min(end_margin(query, &[t], speed, length));
        }
        end_gap_value = end_gap(query, &[n.t_near, f.t_far]);
    }
    let hit = pick.map(|(k, front_face)| {
        let (axis, slab) = (&slabs[k].0, &slabs[k].1);
        let (t, on_max) = if front_face {
            (slab.t_near, slab.near_is_max)
        } else {
            (slab.t_far, !slab.near_is_max)
        };
        // The face changes where another slab's end of the same kind comes as close.
        for (j, (_, other)) in slabs.iter().enumerate() {
            if j != k {
                let t_other = if front_face {
                    other.t_near
                } else {
                    other.t_far
                };
                margin = margin.min(gap(t, slab.speed_dd, t_other, other.speed_dd));
            }
        }
        let (point, normal) = face(*axis, on_max, t);
        RefHit {
            t: t.to_f64(),
            point,
            normal,
            front_face,
            barycentric: None,
        }
    });
    Outcome {
        hit,
        margin,
        scale: length.to_f64(),
        condition: 1.0,
        invalid: false,
        end_gap: end_gap_value,
    }
}

/// Cramer's rule on [the lecture](crate#the-lecture)'s system `[e1, e2, −D]·(α, β, t) = s` with `e1 = v1 − v0`,
/// `e2 = v2 − v0`, `s = O − v0`: `[n·D, α·n·D, β·n·D, γ·n·D, t·n·D]` with `n = e1 × e2` and
/// `γ = 1 − α − β`, each with its exact sign. In double-double where every value is far from
/// zero against its rounding (at most `2^-99` of its terms' magnitude: a few dozen operations of
/// `2^-104` each), else in exact dyadic rationals, where `e1 × e2` may cancel in more than 106
/// bits (an `f32` coordinate mixing `1e-6` and `1e-43`). With them `n` itself, as accurate; `None`
/// for a zero determinant or an intermediate that overflowed.
fn cramer(vertices: [[f64; 3]; 3], query: &Query) -> (V, Option<[Dd; 5]>) {
    let [v0, v1, v2] = vertices.map(v);
    let (e1, e2, s, d) = (
        sub(v1, v0),
        sub(v2, v0),
        sub(v(query.origin), v0),
        v(query.direction),
    );
    let triple = |a: V, b: V, c: V| dot(a, cross(b, c));
    let n = cross(e1, e2);
    // n·D = −det[e1, e2, −D]; α·(n·D) = (s × e2)·D, β·(n·D) = (e1 × s)·D, t·(n·D) = −n·s.
    let denom = dot(n, d);
    let (alpha, beta) = (triple(d, s, e2), triple(d, e1, s));
    let values = [denom, alpha, beta, denom - alpha - beta, -dot(n, s)];
    let size = |x: V| norm(x).to_f64();
    let (e1n, e2n, sn, dn) = (size(e1), size(e2), size(s), size(d));
    let terms = [
        e1n * e2n * dn,
        sn * e2n * dn,
        e1n * sn * dn,
        0.0,
        e1n * e2n * sn,
    ];
    let mut bounds = terms.map(|t| 2.0 * t * 2f64.powi(-99));
    bounds[3] = bounds[0] + bounds[1] + bounds[2];
    let clear = values
        .iter()
        .zip(bounds)
        .all(|(x, bound)| x.to_f64().abs() > bound && bound.is_finite())
        && size(n) > e1n * e2n * 2f64.powi(-98);
    if clear {
        return (n, Some(values));
    }
    let exact = || -> Option<(V, [Dd; 5])> {
        let [v0, v1, v2] = [vertices[0], vertices[1], vertices[2]].map(exact3);
        let (v0, v1, v2) = (v0?, v1?, v2?);
        let (e1, e2) = (sub3(&v1, &v0), sub3(&v2, &v0));
        let (s, d) = (sub3(&exact3(query.origin)?, &v0), exact3(query.direction)?);
        let triple = |a: &Dyadic3, b: &Dyadic3, c: &Dyadic3| dot3(a, &cross3(b, c));
        let n = cross3(&e1, &e2);
        let denom = dot3(&n, &d);
        if denom.signum() == 0 {
            return None;
        }
        let (alpha, beta) = (triple(&d, &s, &e2), triple(&d, &e1, &s));
        let gamma = &(&denom - &alpha) - &beta;
        let t_num = -&dot3(&n, &s);
        let [a, b, c] = [&n[0], &n[1], &n[2]].map(|x| x.to_dd());
        let [w, x, y, z, u] = [&denom, &alpha, &beta, &gamma, &t_num].map(|x| x.to_dd());
        Some(([a?, b?, c?], [w?, x?, y?, z?, u?]))
    };
    match exact() {
        Some((n, values)) => (n, Some(values)),
        None => (n, None),
    }
}

/// The exact sign of `(b − a) × (c − a) · (p − a)`: `1` if `p` is on the side of the plane
/// through `a`, `b`, `c` that its normal (counter-clockwise winding) points to, `-1` on the
/// other side, `0` on the plane or for non-finite input. Decided in `f64` where the result
/// clears Shewchuk's error bound for the orientation determinant (1997: `(7ε + 56ε²)` times
/// its permanent), otherwise on exact dyadic rationals.
///
/// ```
/// use isect::reference::orientation;
///
/// let [a, b, c] = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
/// assert_eq!(orientation(a, b, c, [0.3, 0.3, 1e-300]), 1);
/// assert_eq!(orientation(a, b, c, [5.0, -7.0, 0.0]), 0);
/// assert_eq!(orientation(a, b, c, [0.0, 0.0, -1.0]), -1);
/// ```
#[must_use]
pub fn orientation(a: [f64; 3], b: [f64; 3], c: [f64; 3], p: [f64; 3]) -> i32 {
    let d = |u: [f64; 3]| [u[0] - p[0], u[1] - p[1], u[2] - p[2]];
    let (ad, bd, cd) = (d(a), d(b), d(c));
    // det(a − p, b − p, c − p) is the orientation of p below the plane: the opposite sign.
    let minor = |u: [f64; 3], v: [f64; 3], i: usize, j: usize| u[i] * v[j] - u[j] * v[i];
    let perm =
        |u: [f64; 3], v: [f64; 3], i: usize, j: usize| (u[i] * v[j]).abs() + (u[j] * v[i]).abs();
    let det =
        ad[0] * minor(bd, cd, 1, 2) + bd[0] * minor(cd, ad, 1, 2) + cd[0] * minor(ad, bd, 1, 2);
    let permanent = ad[0].abs() * perm(bd, cd, 1, 2)
        + bd[0].abs() * perm(cd, ad, 1, 2)
        + cd[0].abs() * perm(ad, bd, 1, 2);
    let epsilon = f64::EPSILON / 2.0;
    let bound = (7.0 * epsilon + 56.0 * epsilon * epsilon) * permanent;
    if det.is_finite() && permanent.is_finite() && det.abs() > bound && bound > f64::MIN_POSITIVE {
        return -(det.signum() as i32);
    }
    let (Some(a), Some(b), Some(c), Some(p)) = (
        dyadic::exact3(a),
        dyadic::exact3(b),
        dyadic::exact3(c),
        dyadic::exact3(p),
    ) else {
        return 0;
    };
    let n = dyadic::cross3(&dyadic::sub3(&b, &a), &dyadic::sub3(&c, &a));
    dyadic::dot3(&n, &dyadic::sub3(&p, &a)).signum()
}

/// The hit of `query` on the triangle `vertices`, optionally culling its back face.
///
/// Solves the lecture's system `[v1 − v0, v2 − v0, −D]·(α, β, t) = O − v0` by Cramer's rule,
/// the determinant and numerators exact, and accepts `α, β ≥ 0`, `α + β ≤ 1`, `t` in the
/// interval. Margin: the distance of the plane hit from the
/// triangle's boundary (inside: the nearest edge; outside: the farthest edge line it is beyond),
/// and the root against the interval ends, both relative to the [`scale`](Outcome::scale) and
/// multiplied by the cosine between ray and plane; with culling, also that cosine itself.
///
/// ```
/// use isect::reference::{Query, ray_triangle};
/// use isect::triangle::Culling;
///
/// let query = Query { origin: [0.25, 0.25, 1.0], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: 10.0 };
/// let tri = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
/// let hit = ray_triangle(&query, tri, Culling::Off).hit.unwrap();
/// assert_eq!((hit.t, hit.barycentric), (1.0, Some([0.5, 0.25, 0.25])));
/// // From below, with culling: a miss.
/// let below = Query { origin: [0.25, 0.25, -1.0], direction: [0.0, 0.0, 1.0], ..query };
/// assert!(ray_triangle(&below, tri, Culling::Back).hit.is_none());
/// ```
pub fn ray_triangle(query: &Query, vertices: [[f64; 3]; 3], culling: Culling) -> Outcome {
    let cull_back = culling == Culling::Back;
    let [a, b, c] = vertices;
    if !finite(&[query.origin, query.direction, a, b, c], &[]) {
        return INVALID;
    }
    let d = v(query.direction);
    let d_len = norm(d);
    if query.direction == [0.0; 3] {
        return INVALID;
    }
    let (v0, v1, v2) = (v(a), v(b), v(c));
    let (e1, e2, s) = (sub(v1, v0), sub(v2, v0), sub(v(query.origin), v0));
    let (n, decisive) = cramer(vertices, query);
    let n_len = norm(n);
    let condition = (norm(e1) * norm(e2) / n_len).to_f64();
    let length = norm(s) + Dd::from(condition) * (norm(e1) + norm(e2));
    let on_boundary = Outcome {
        hit: None,
        margin: 0.0,
        scale: length.to_f64(),
        condition,
        invalid: false,
        end_gap: f64::INFINITY,
    };
    let Some([denom, alpha, beta, gamma, t_num]) = decisive else {
        return on_boundary;
    };
    let inside = [gamma, alpha, beta]
        .iter()
        .all(|&w| (w >= Dd::ZERO) == (denom > Dd::ZERO) || w.is_zero());
    let weights = [gamma, alpha, beta].map(|w| w / denom);
    let t = t_num / denom;
    let heights = [
        n_len / norm(sub(v2, v1)),
        n_len / norm(e2),
        n_len / norm(e1),
    ];
    let distances = weights
        .iter()
        .zip(heights)
        .map(|(&w, h)| (w * h).abs().to_f64());
    let edge = if inside {
        distances.fold(f64::INFINITY, f64::min)
    } else {
        distances
            .zip(weights)
            .filter(|&(_, w)| w < Dd::ZERO)
            .fold(0.0, |m: f64, (x, _)| m.max(x))
    };
    let cos = denom.abs() / (n_len * d_len);
    let mut margin =
        (edge * (cos / length).to_f64()).min(end_margin(query, &[t], d_len * cos, length));
    if cull_back {
        margin = margin.min(cos.to_f64());
    }
    let culled = cull_back && denom > Dd::ZERO;
    let hit = (inside && !culled && in_interval(query, t)).then(|| RefHit {
        t: t.to_f64(),
        point: out(add(v(query.origin), scale(d, t))),
        normal: out(scale(n, Dd::ONE / n_len)),
        front_face: denom < Dd::ZERO,
        barycentric: Some(weights.map(Dd::to_f64)),
    });
    Outcome {
        hit,
        margin,
        end_gap: end_gap(query, &[t]),
        ..on_boundary
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn query(origin: [f64; 3], direction: [f64; 3]) -> Query {
        Query {
            origin,
            direction,
            t_min: 0.0,
            t_max: f64::INFINITY,
        }
    }

    #[test]
    fn powers_of_two_at_every_exponent() {
        assert_eq!(power_of_two_below(6.0), 4.0);
        assert_eq!(power_of_two_below(f64::MAX), 2f64.powi(1023));
        assert_eq!(power_of_two_below(7e-309), f64::MIN_POSITIVE / 4.0);
        assert_eq!(power_of_two_below(5e-324), 5e-324);
        assert_eq!(power_of_two_below(0.0), 0.0);
        assert_eq!(times_pow2(1.0, -1076), 0.0);
        assert_eq!(times_pow2(3.0, -1075), 2.0 * 5e-324);
        assert_eq!(times_pow2(2f64.powi(-1000), 2000), 2f64.powi(1000));
        assert_eq!(times_pow2(1.5, 1500), f64::INFINITY);
    }

    #[test]
    fn sphere_roots_and_faces() {
        let q = query([0.0, 0.0, -5.0], [0.0, 0.0, 0.5]);
        let hit = ray_sphere(&q, [0.0; 3], 1.0).hit.unwrap();
        assert_eq!((hit.t, hit.front_face), (8.0, true));
        let inside = query([0.0; 3], [0.0, 2.0, 0.0]);
        let hit = ray_sphere(&inside, [0.0; 3], 1.0).hit.unwrap();
        assert_eq!(
            (hit.t, hit.front_face, hit.normal),
            (0.5, false, [0.0, 1.0, 0.0])
        );
        let tangent = ray_sphere(&query([1.0, 0.0, -5.0], [0.0, 0.0, 1.0]), [0.0; 3], 1.0);
        assert_eq!(tangent.margin, 0.0);
        assert_eq!(tangent.hit.unwrap().t, 5.0);
        let miss = ray_sphere(&query([2.0, 0.0, -5.0], [0.0, 0.0, 1.0]), [0.0; 3], 1.0);
        assert!(miss.hit.is_none() && (miss.margin - 1.0 / (29f64.sqrt() + 1.0)).abs() < 1e-15);
    }

    #[test]
    fn plane_and_parallel() {
        let q = query([0.0, 3.0, 0.0], [1.0, -1.0, 0.0]);
        let hit = ray_plane(&q, [0.0, 2.0, 0.0], 2.0).hit.unwrap();
        assert_eq!(
            (hit.t, hit.point, hit.front_face),
            (4.0, [4.0, -1.0, 0.0], true)
        );
        let level = ray_plane(&query([0.0; 3], [1.0, 0.0, 0.0]), [0.0, 1.0, 0.0], 1.0);
        assert_eq!((level.hit, level.margin), (None, 0.0));
        let zero = ray_plane(&q, [0.0; 3], 1.0);
        assert!(zero.hit.is_none() && zero.margin == f64::INFINITY && zero.scale.is_nan());
    }

    #[test]
    fn triangle_weights_and_margins() {
        let tri = [[0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [0.0, 4.0, 0.0]];
        let q = query([1.0, 1.0, 2.0], [0.0, 0.0, -1.0]);
        let outcome = ray_triangle(&q, tri, Culling::Off);
        let hit = outcome.hit.unwrap();
        assert_eq!(hit.t, 2.0);
        assert_eq!(hit.barycentric, Some([0.5, 0.25, 0.25]));
        // Nearest edges are 1 away; right angle at v0, so scale |s| + |e1| + |e2| = √6 + 8.
        assert!(
            (outcome.margin - 1.0 / (6f64.sqrt() + 8.0)).abs() < 1e-15,
            "{}",
            outcome.margin
        );
        assert!(ray_triangle(&q, tri, Culling::Back).hit.is_some());
        let up = query([1.0, 1.0, -2.0], [0.0, 0.0, 1.0]);
        assert!(ray_triangle(&up, tri, Culling::Back).hit.is_none());
        assert!(!ray_triangle(&up, tri, Culling::Off).hit.unwrap().front_face);
        let degenerate = [[0.0; 3], [1.0, 1.0, 0.0], [2.0, 2.0, 0.0]];
        assert_eq!(ray_triangle(&q, degenerate, Culling::Off).margin, 0.0);
        let nan = ray_triangle(&query([f64::NAN; 3], [0.0, 0.0, 1.0]), tri, Culling::Off);
        assert!(nan.hit.is_none() && nan.margin == f64::INFINITY);
    }

    /// Finite input whose intermediates overflow double-double: no panic (the pivot search
    /// once unwrapped a comparison with `NaN`), and no hit with a margin to trust.
    #[test]
    fn overflowing_triangles_do_not_panic() {
        let q = query([0.0; 3], [0.0, 0.0, 1.0]);
        let tri = [[0.0, 1e292, 0.0], [0.0, 0.0, -1.0], [1.0, -f64::MAX, 0.0]];
        let outcome = ray_triangle(&q, tri, Culling::Off);
        assert!(
            outcome.hit.is_none() || !(outcome.margin > 0.0),
            "{outcome:?}"
        );
        let huge = [
            [f64::MAX, 0.0, 0.0],
            [0.0, f64::MAX, 0.0],
            [-f64::MAX, -f64::MAX, 1.0],
        ];
        let _ = ray_triangle(&q, huge, Culling::Back);
    }
}
