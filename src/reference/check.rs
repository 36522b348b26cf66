//! The checks any ray-casting routine should pass, judged by the oracle: the ones this crate's
//! differential tests and fuzz targets run, public so that other crates can run them on their
//! own routines.
//!
//! [`check`] takes a routine's [`Answer`] (closest hit and any-hit) and the oracle's
//! [`Outcome`] for the same query, and fails with a [`Failure`] that names the wrong side if:
//! - `any_hit` disagrees with `closest_hit`;
//! - a hit has a non-finite field, a `t` outside the interval, a normal that is not unit
//!   length, or barycentric weights outside `[0, 1]` or not summing to one;
//! - outside the [`ErrorBound`]'s band (for fixed point also outside half a step of `t` from an
//!   interval end, where its rounded `t` decides: [`Outcome::end_gap`]), hit or miss, `front_face`, `t` (whose error measure
//!   is the hit's distance from the surface, relative to the scene), the normal or the weights
//!   disagree with the oracle beyond the bound, or the front-face flag disagrees with the sign
//!   of `normal · direction` (inside the band, a sliver's normal may be too inaccurate to
//!   tell).
//!
//! ```
//! use isect::reference::check::{Answer, Measures, check};
//! use isect::reference::{Query, ray_sphere};
//! use isect::{Interval, Measured, Ray, Shape, Sphere, Vec3};
//!
//! let ball = Sphere::new(Vec3::new(0.0f32, 0.0, -4.0), 1.0);
//! let ray = Ray::new(Vec3::ZERO, Vec3::new(0.1, 0.0, -1.0));
//! let interval = Interval::FORWARD;
//! // Your routine here; this one is the crate's.
//! let (closest, any) = (ball.closest_hit(&ray, interval), ball.any_hit(&ray, interval));
//! let outcome = ray_sphere(&Query::from((ray, interval)), [0.0, 0.0, -4.0], 1.0);
//! let answer = Answer { ray, interval, closest, any };
//! let shape = Measures::Sphere { radius: 1.0 };
//! let verdict = check(&answer, &outcome, shape, &Sphere::<f32>::ERROR_BOUND);
//! assert!(verdict.unwrap().errors.is_some());
//! ```

use super::{Outcome, RefHit};
use crate::bound::ErrorBound;
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::triangle::Triangle;
use crate::vec3::Vec3;
use std::format;
use std::string::{String, ToString};

/// A scalar the checks can judge: its precision, and whether its errors are absolute.
///
/// ```
/// use isect::reference::check::Checked;
///
/// assert_eq!(<f32 as Checked>::EPSILON, f32::EPSILON as f64);
/// assert!(!<f64 as Checked>::FIXED);
/// ```
pub trait Checked: Scalar + Into<f64> {
    /// Machine epsilon for floats; the step for fixed point.
    const EPSILON: f64;
    /// Fixed point: band and errors in absolute units rather than relative to the scene.
    const FIXED: bool;
    /// Whether `x` lies within the type's range (fixed point only has a finite one).
    ///
    /// ```
    /// use isect::reference::check::Checked;
    ///
    /// assert!(f32::representable(1e38));
    /// assert!(!f32::representable(1e39));
    /// ```
    fn representable(x: f64) -> bool;
}

impl Checked for f32 {
    const EPSILON: f64 = f32::EPSILON as f64;
    const FIXED: bool = false;
    fn representable(x: f64) -> bool {
        x.abs() < f32::MAX as f64
    }
}

impl Checked for f64 {
    const EPSILON: f64 = f64::EPSILON;
    const FIXED: bool = false;
    fn representable(x: f64) -> bool {
        x.is_finite()
    }
}

#[cfg(feature = "fixed")]
impl Checked for crate::fixed_point::Q16 {
    const EPSILON: f64 = 1.0 / 65536.0;
    const FIXED: bool = true;
    fn representable(x: f64) -> bool {
        x.abs() < 32767.0
    }
}

#[cfg(feature = "fixed")]
impl Checked for crate::fixed_point::Q24 {
    const EPSILON: f64 = 1.0 / 256.0;
    const FIXED: bool = true;
    fn representable(x: f64) -> bool {
        x.abs() < 8_388_607.0
    }
}

/// What the error measures need to know of the shape.
///
/// ```
/// use isect::reference::check::{Answer, Measures, check};
/// use isect::reference::{Query, ray_sphere};
/// use isect::{Interval, Measured, Ray, Shape, Sphere, Vec3};
///
/// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0f32, 0.0, -1.0));
/// let ball = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
/// let query = Query { origin: [0.0; 3], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: f64::INFINITY };
/// let outcome = ray_sphere(&query, [0.0, 0.0, -5.0], 1.0);
/// let hit = ball.closest_hit(&ray, Interval::FORWARD);
/// let answer = Answer { ray, interval: Interval::FORWARD, closest: hit, any: hit.is_some() };
/// let shape = Measures::Sphere { radius: 1.0 };
/// let verdict = check(&answer, &outcome, shape, &Sphere::<f32>::ERROR_BOUND).unwrap();
/// assert!(!verdict.in_band);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Measures {
    /// A fixed-point sphere normal errs by its own step plus its point's step over `r`, so its
    /// error is weighed by `r / (r + 1)`.
    Sphere {
        /// The sphere's radius.
        radius: f64,
    },
    /// A surface whose normal turns with its point at a local radius that may be far below the
    /// shape's size (a [cone](crate::cone::Cone) near its apex): a fixed-point normal errs by
    /// its point's step over that radius at the hit's incidence, so its error is weighed by
    /// `k / (k + 1)`, `k = scale / condition` from the oracle's [`Outcome`] (`r·cos θ` at a
    /// local radius `r`).
    Curved,
    /// A plane.
    Plane,
    /// A box ([`Cuboid`](crate::cuboid::Cuboid), or an
    /// [`OrientedBox`](crate::oriented_box::OrientedBox)): its normal is a stored axis, its
    /// weights none.
    Cuboid,
    /// A triangle, with its heights over the edges opposite each vertex (for the weights).
    Triangle {
        /// Heights over the edges opposite `v0`, `v1`, `v2`.
        heights: [f64; 3],
    },
}

impl Measures {
    /// The measures of `triangle`: its heights over the edges opposite each vertex, in `f64`
    /// (infinite or `NaN` for a degenerate one, which no check of weights then passes).
    ///
    /// ```
    /// use isect::reference::check::Measures;
    /// use isect::triangle::Triangle;
    /// use isect::Vec3;
    ///
    /// let tri = Triangle::new(Vec3::ZERO, Vec3::new(2.0f32, 0.0, 0.0), Vec3::new(0.0, 2.0, 0.0));
    /// let Measures::Triangle { heights } = Measures::triangle(&tri) else { unreachable!() };
    /// assert_eq!(heights[1], 2.0); // v1 over the edge v0–v2
    /// ```
    pub fn triangle<S: Checked>(triangle: &Triangle<S>) -> Self {
        let [a, b, c] = [triangle.v0, triangle.v1, triangle.v2].map(exact);
        let (e1, e2) = (sub(b, a), sub(c, a));
        let n = cross(e1, e2);
        let twice_area = dot(n, n).sqrt();
        let length = |e: [f64; 3]| dot(e, e).sqrt();
        Measures::Triangle {
            heights: [sub(c, b), e2, e1].map(|e| twice_area / length(e)),
        }
    }
}

/// The errors of one hit that both the routine and the oracle reported, in the units of
/// [`ErrorBound`].
///
/// ```
/// use isect::reference::check::{Answer, Measures, check};
/// use isect::reference::{Query, ray_sphere};
/// use isect::{Interval, Measured, Ray, Shape, Sphere, Vec3};
///
/// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0f32, 0.0, -1.0));
/// let ball = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
/// let query = Query { origin: [0.0; 3], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: f64::INFINITY };
/// let outcome = ray_sphere(&query, [0.0, 0.0, -5.0], 1.0);
/// let hit = ball.closest_hit(&ray, Interval::FORWARD);
/// let answer = Answer { ray, interval: Interval::FORWARD, closest: hit, any: hit.is_some() };
/// let shape = Measures::Sphere { radius: 1.0 };
/// let verdict = check(&answer, &outcome, shape, &Sphere::<f32>::ERROR_BOUND).unwrap();
/// // An exact hit: no error at all.
/// assert_eq!(verdict.errors.unwrap().t, 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Errors {
    /// `t` error.
    pub t: f64,
    /// Normal error.
    pub normal: f64,
    /// Largest barycentric weight error (zero for other shapes).
    pub weights: f64,
}

/// A passed check: where the case lay, and the errors if both reported a hit outside the band.
///
/// ```
/// use isect::reference::check::{Answer, Measures, check};
/// use isect::reference::{Query, ray_sphere};
/// use isect::{Interval, Measured, Ray, Shape, Sphere, Vec3};
///
/// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0f32, 0.0, -1.0));
/// let ball = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
/// let query = Query { origin: [0.0; 3], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: f64::INFINITY };
/// let outcome = ray_sphere(&query, [0.0, 0.0, -5.0], 1.0);
/// let hit = ball.closest_hit(&ray, Interval::FORWARD);
/// let answer = Answer { ray, interval: Interval::FORWARD, closest: hit, any: hit.is_some() };
/// let shape = Measures::Sphere { radius: 1.0 };
/// let verdict = check(&answer, &outcome, shape, &Sphere::<f32>::ERROR_BOUND).unwrap();
/// assert!(!verdict.in_band && !verdict.disagreed);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Verdict {
    /// The margin the band was compared with (relative, or absolute for fixed point; zero for
    /// a hit the type cannot represent).
    pub margin: f64,
    /// `true` if the case lay inside the band, where only the invariants were checked.
    pub in_band: bool,
    /// `true` if routine and oracle disagreed on hit or miss (only possible in the band).
    pub disagreed: bool,
    /// The errors, when both hit outside the band.
    pub errors: Option<Errors>,
}

fn exact<S: Checked>(v: Vec3<S>) -> [f64; 3] {
    [v.x.into(), v.y.into(), v.z.into()]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = sub(a, b);
    dot(d, d).sqrt()
}

/// What every hit must satisfy, whatever the input: finite fields, `t` in the interval, a unit
/// normal, weights in `[0, 1]` summing to one.
///
/// ```
/// use isect::reference::check::hit_invariants;
/// use isect::{Hit, Interval, Vec3};
///
/// let mut hit = Hit { t: 1.0f32, point: Vec3::ZERO, normal: Vec3::new(0.0, 0.0, 1.0), front_face: true, barycentric: None };
/// assert!(hit_invariants(Interval::FORWARD, &hit).is_ok());
/// hit.normal = Vec3::new(0.0, 0.0, 2.0);
/// assert!(hit_invariants(Interval::FORWARD, &hit).is_err());
/// ```
pub fn hit_invariants<S: Checked>(interval: Interval<S>, hit: &Hit<S>) -> Result<(), String> {
    if !(hit.t.is_finite() && hit.point.is_finite() && hit.normal.is_finite()) {
        return Err("non-finite field".to_string());
    }
    if !interval.contains(hit.t) {
        return Err("t outside the interval".to_string());
    }
    let n2: f64 = hit.normal.length_squared().into();
    if !((n2 - 1.0).abs() <= 8.0 * S::EPSILON) {
        return Err(format!("normal length² {n2}"));
    }
    if let Some(w) = hit.barycentric {
        let w: [f64; 3] = w.map(Into::into);
        if !w.iter().all(|w| (0.0..=1.0).contains(w)) {
            return Err("weight outside [0, 1]".to_string());
        }
        if !((w.iter().sum::<f64>() - 1.0).abs() <= 4.0 * S::EPSILON) {
            return Err("weights do not sum to 1".to_string());
        }
    }
    Ok(())
}

/// The front-face flag agrees with the sign of `normal · direction` wherever that sign is
/// clear: the cosine beyond 10⁻³, or 16 steps of a coarse fixed-point normal (a grazing hit
/// may go either way).
///
/// ```
/// use isect::reference::check::front_face_matches;
/// use isect::{Hit, Ray, Vec3};
///
/// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0f32, 0.0, -1.0));
/// let hit = Hit { t: 1.0, point: Vec3::new(0.0, 0.0, -1.0), normal: Vec3::new(0.0, 0.0, 1.0), front_face: true, barycentric: None };
/// assert!(front_face_matches(&ray, &hit).is_ok());
/// assert!(front_face_matches(&ray, &Hit { front_face: false, ..hit }).is_err());
/// ```
pub fn front_face_matches<S: Checked>(ray: &Ray<S>, hit: &Hit<S>) -> Result<(), String> {
    let d = exact(ray.direction);
    let cos = dot(exact(hit.normal), d) / dot(d, d).sqrt();
    if cos.abs() > 1e-3f64.max(16.0 * S::EPSILON) && (cos < 0.0) != hit.front_face {
        return Err(format!(
            "front_face {} against normal · direction {cos:e}",
            hit.front_face
        ));
    }
    Ok(())
}

/// The margin of `outcome` that a routine in `S` is judged by, to compare with the band of its
/// [`ErrorBound`]: relative, or absolute for fixed point; zero for a fixed-point case whose
/// root lies within half a step outside an interval end (the routine decides on its rounded
/// `t`: [`Outcome::end_gap`]) and for a hit the type cannot represent (a documented miss, and
/// near the edge of the range either answer is right).
///
/// ```
/// use isect::reference::check::band_margin;
/// use isect::reference::{Query, ray_sphere};
///
/// let query = Query { origin: [0.0; 3], direction: [0.0, 0.0, -1.0], t_min: 0.0, t_max: 4.0 };
/// let outcome = ray_sphere(&query, [0.0, 0.0, -5.0], 1.0);
/// // The root t = 4 is on the interval's end.
/// assert_eq!(band_margin::<f32>(&outcome), 0.0);
/// ```
#[must_use]
pub fn band_margin<S: Checked>(outcome: &Outcome) -> f64 {
    let mut margin = if S::FIXED {
        outcome.margin * outcome.scale
    } else {
        outcome.margin
    };
    if S::FIXED && outcome.end_gap <= 0.5 * S::EPSILON * (1.0 + 1e-9) {
        margin = 0.0;
    }
    if let Some(r) = &outcome.hit {
        let fits = |x: f64| S::representable(x * 1.01);
        if !(fits(r.t) && r.point.iter().all(|&x| fits(x))) {
            margin = 0.0;
        }
    }
    margin
}

/// A routine's answer to one query, as [`check`] judges it: the query (`ray`, `interval`) and
/// what the routine said (`closest`, from its `closest_hit`, and `any`, from its `any_hit`).
///
/// ```
/// use isect::reference::check::Answer;
/// use isect::{Interval, Ray, Shape, Sphere, Vec3};
///
/// let (ray, interval) = (Ray::new(Vec3::ZERO, Vec3::new(0.0f32, 0.0, -1.0)), Interval::FORWARD);
/// let ball = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
/// let answer = Answer { ray, interval, closest: ball.closest_hit(&ray, interval), any: ball.any_hit(&ray, interval) };
/// assert_eq!(answer.closest.map(|h| h.t), Some(4.0));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Answer<S> {
    /// The query's ray.
    pub ray: Ray<S>,
    /// The query's interval.
    pub interval: Interval<S>,
    /// The routine's closest hit.
    pub closest: Option<Hit<S>>,
    /// The routine's any-hit answer.
    pub any: bool,
}

/// Why [`check`] failed an answer, naming the side that is wrong: the routine against itself
/// (`AnyHitDisagrees`, `InvalidHit`), or the routine against the oracle (the others), outside
/// the band where both are to be trusted.
///
/// ```
/// use isect::reference::check::Failure;
///
/// let failure = Failure::HitWhereOracleMisses { margin: 0.5 };
/// assert!(failure.to_string().starts_with("hit/miss disagrees: the routine hits"));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Failure {
    /// The routine's `any_hit` (`any`) disagrees with its own `closest_hit`.
    AnyHitDisagrees {
        /// What `any_hit` said.
        any: bool,
    },
    /// The routine's hit breaks an invariant: a non-finite field, a `t` outside the interval,
    /// a normal not of unit length, weights outside `[0, 1]`, or a front-face flag against the
    /// sign of `normal · direction`.
    InvalidHit(String),
    /// The routine reports a hit where the oracle says a miss, `margin` from any boundary.
    HitWhereOracleMisses {
        /// The oracle's margin.
        margin: f64,
    },
    /// The routine misses where the oracle says a hit, `margin` from any boundary.
    MissWhereOracleHits {
        /// The oracle's margin.
        margin: f64,
    },
    /// The routine's front-face flag (`routine`) is not the oracle's.
    FrontFace {
        /// The routine's flag.
        routine: bool,
    },
    /// One of the hit's errors against the oracle's hit is above the bound.
    AboveBound {
        /// Which: `"t"`, `"normal"` or `"weights"`.
        measure: &'static str,
        /// The error, in the units of [`ErrorBound`].
        error: f64,
        /// The bound.
        bound: f64,
    },
}

impl core::fmt::Display for Failure {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Failure::AnyHitDisagrees { any } => {
                write!(f, "any_hit = {any} disagrees with closest_hit")
            }
            Failure::InvalidHit(what) => write!(f, "invalid hit: {what}"),
            Failure::HitWhereOracleMisses { margin } => write!(
                f,
                "hit/miss disagrees: the routine hits where the oracle misses, at margin {margin:e}"
            ),
            Failure::MissWhereOracleHits { margin } => write!(
                f,
                "hit/miss disagrees: the routine misses where the oracle hits, at margin {margin:e}"
            ),
            Failure::FrontFace { routine } => {
                write!(f, "front_face disagrees: the routine says {routine}")
            }
            Failure::AboveBound {
                measure,
                error,
                bound,
            } => write!(f, "{measure} error {error:e} above bound {bound:e}"),
        }
    }
}

impl std::error::Error for Failure {}

/// Judges a routine's `answer` against the oracle's `outcome` for the same query, with the
/// measures of the `shape` and the routine's `bound`.
///
/// ```
/// use isect::reference::check::{Answer, Failure, Measures, check};
/// use isect::reference::{Query, ray_sphere};
/// use isect::{Interval, Measured, Ray, Shape, Sphere, Vec3};
///
/// let (ray, interval) = (Ray::new(Vec3::ZERO, Vec3::new(0.0f32, 0.0, -1.0)), Interval::FORWARD);
/// let ball = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
/// let outcome = ray_sphere(&Query::from((ray, interval)), [0.0, 0.0, -5.0], 1.0);
/// let closest = ball.closest_hit(&ray, interval);
/// let answer = Answer { ray, interval, closest, any: closest.is_some() };
/// let (shape, bound) = (Measures::Sphere { radius: 1.0 }, Sphere::<f32>::ERROR_BOUND);
/// assert!(check(&answer, &outcome, shape, &bound).is_ok());
/// // A routine that misses this clear hit fails the check, and the error says so.
/// let missed = Answer { closest: None, any: false, ..answer };
/// let failure = check(&missed, &outcome, shape, &bound).unwrap_err();
/// assert!(matches!(failure, Failure::MissWhereOracleHits { .. }));
/// ```
pub fn check<S: Checked>(
    answer: &Answer<S>,
    outcome: &Outcome,
    shape: Measures,
    bound: &ErrorBound,
) -> Result<Verdict, Failure> {
    let Answer {
        ray,
        interval,
        closest,
        any,
    } = *answer;
    if any != closest.is_some() {
        return Err(Failure::AnyHitDisagrees { any });
    }
    if let Some(hit) = &closest {
        hit_invariants(interval, hit).map_err(Failure::InvalidHit)?;
    }
    let margin = band_margin::<S>(outcome);
    let disagreed = closest.is_some() != outcome.hit.is_some();
    if !(margin >= bound.band) {
        let verdict = Verdict {
            margin,
            in_band: true,
            disagreed,
            errors: None,
        };
        return Ok(verdict);
    }
    let (hit, reference) = match (&closest, &outcome.hit) {
        (None, None) => {
            return Ok(Verdict {
                margin,
                in_band: false,
                disagreed,
                errors: None,
            });
        }
        (Some(h), Some(r)) => (h, r),
        (Some(_), None) => {
            return Err(Failure::HitWhereOracleMisses {
                margin: outcome.margin,
            });
        }
        (None, Some(_)) => {
            return Err(Failure::MissWhereOracleHits {
                margin: outcome.margin,
            });
        }
    };
    if hit.front_face != reference.front_face {
        return Err(Failure::FrontFace {
            routine: hit.front_face,
        });
    }
    // Outside the band only: there the normal is as accurate as its bound says.
    front_face_matches(&ray, hit).map_err(Failure::InvalidHit)?;
    let errors = errors(&ray, hit, reference, outcome, shape);
    for (measure, error, bound) in [
        ("t", errors.t, bound.t),
        ("normal", errors.normal, bound.normal),
        ("weights", errors.weights, bound.weights),
    ] {
        if !(error <= bound) {
            return Err(Failure::AboveBound {
                measure,
                error,
                bound,
            });
        }
    }
    Ok(Verdict {
        margin,
        in_band: false,
        disagreed,
        errors: Some(errors),
    })
}

fn errors<S: Checked>(
    ray: &Ray<S>,
    hit: &Hit<S>,
    reference: &RefHit,
    outcome: &Outcome,
    shape: Measures,
) -> Errors {
    let d = exact(ray.direction);
    let d_len = dot(d, d).sqrt();
    let t: f64 = hit.t.into();
    let cos = dot(reference.normal, d).abs() / d_len;
    let normal_diff = distance(exact(hit.normal), reference.normal);
    // An error of zero is zero at any scale, even a degenerate one.
    let over = |err: f64, scale: f64| if err == 0.0 { 0.0 } else { err / scale };
    let (t, normal) = if S::FIXED {
        let weight = match shape {
            Measures::Sphere { radius: r } => r / (r + 1.0),
            Measures::Curved => {
                let k = outcome.scale / outcome.condition;
                k / (k + 1.0)
            }
            _ => 1.0,
        };
        ((t - reference.t).abs(), normal_diff * weight)
    } else {
        let t = over((t - reference.t).abs() * d_len * cos, outcome.scale);
        (t, over(normal_diff, outcome.condition))
    };
    let mut weights = 0.0f64;
    if let (Measures::Triangle { heights }, Some(w), Some(w_ref)) =
        (shape, hit.barycentric, reference.barycentric)
    {
        for i in 0..3 {
            let diff = (Into::<f64>::into(w[i]) - w_ref[i]).abs();
            let err = if S::FIXED {
                diff
            } else {
                diff * heights[i] * cos / outcome.scale
            };
            weights = weights.max(err);
        }
    }
    Errors { t, normal, weights }
}
