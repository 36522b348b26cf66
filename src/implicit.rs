//! Implicit surfaces `f(X) = 0`: march to a sign change, then refine it.
//!
//! # Method
//!
//! [The lecture](crate#the-lecture)'s rule for implicit surfaces: substitute the ray into `f` and search for the
//! first root of `g(t) = f(O + tD)`. The search runs over `[t_min, t_max]` clipped to
//! `[−reach, reach]`, sampling its ends and the points of a grid fixed on the ray,
//! `t = reach·k/steps` (so `steps` equal steps over `[0, reach]`, as many below zero), that lie
//! between them: a narrower interval sees the same grid, so a scene that shrinks its interval
//! to its closest hit so far finds the same first root. The first step whose ends have
//! opposite signs (or an end that is exactly zero) brackets the root, which the Illinois
//! variant of regula falsi
//! (Dowell and Jarratt, "A modified regula falsi method for computing the root of an
//! equation", *BIT* 11, 1971) refines within the bracket, falling back to bisection whenever
//! an iterate would leave it, for at most `refinements` evaluations. Every query evaluates `f`
//! at most `steps + 1 + refinements` times on an interval within `[0, reach]` (up to `steps`
//! more for one reaching below zero), and 6 more for a normal by central differences (none
//! with a gradient given), and always terminates; the grid is exact in fixed point for any
//! step count.
//!
//! The normal is the gradient, given or estimated by central differences with step `h`, and
//! points to where `f` grows; `front_face` is `gradient · D < 0`. A hit where the gradient is
//! zero or not finite has no normal and is reported as a miss.
//!
//! # When it misses a root
//!
//! - A root where `g` touches zero without changing sign (a grazing ray, a double root) is
//!   found only if a step lands exactly on it.
//! - Two roots within one step cancel: a thin shell or a ray that enters and leaves within a
//!   step is missed. Use more steps, or a smaller `reach`.
//! - Roots beyond `reach`, or of a `g` that is `NaN` at the step ends, are not seen.
//! - A root that `refinements` evaluations do not close in on (the bracket still has
//!   representable values of `t` inside), or next to which `g` is not finite, is not reported:
//!   a miss rather than an imprecise hit.
//!
//! # Exit order
//!
//! 1. An empty or non-finite search range (interval clipped to `reach`): miss.
//! 2. The march: the first bracketing step; none: miss.
//! 3. The refinement; then the normal, which must be finite and non-zero.
//!
//! # Error bound
//!
//! `t` is refined until no representable value lies inside the bracket. Against a torus
//! solved by a dense f64 search (100,000 steps and 200 bisections; `tests/implicit.rs`, 1,997
//! rays, 999 hits, 400 steps and 80 iterations) the worst relative `t` error was 6.1e-16 in
//! f64 and 4.4e-7 in f32; against the analytic sphere and plane (tests below) `t` agrees within
//! 1e-10 and the difference normal within 1e-6.

use crate::error::{InputError, in_domain};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::shape::Shape;
use crate::vec3::Vec3;

/// A surface `f(X) = 0` searched along each ray.
///
/// `f` and the optional gradient are plain function pointers, so an implicit surface is
/// `Copy` and can sit in a `static` scene.
///
/// ```
/// use isect::implicit::{Implicit, Search};
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// // A unit sphere at the origin: f = |X|² − 1, negative inside.
/// fn ball(p: Vec3<f64>) -> f64 {
///     p.length_squared() - 1.0
/// }
/// static BALL: Implicit<f64> = Implicit::new(ball, Search { reach: 10.0, steps: 64, refinements: 60 }, 1e-6);
///
/// let ray = Ray::new(Vec3::new(0.0, 0.0, -3.0), Vec3::new(0.0, 0.0, 1.0));
/// let hit = BALL.closest_hit(&ray, Interval::FORWARD).unwrap();
/// assert!((hit.t - 2.0).abs() < 1e-12);
/// assert!((hit.normal.z + 1.0).abs() < 1e-6 && hit.front_face);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Implicit<S> {
    f: fn(Vec3<S>) -> S,
    gradient: Option<fn(Vec3<S>) -> Vec3<S>>,
    search: Search<S>,
    h: S,
}

/// How far and how hard a ray is searched for an [`Implicit`] surface: up to `t = reach`, in
/// `steps` equal steps, then at most `refinements` more evaluations to close in on the first
/// sign change. Named fields, so that the two counts cannot be swapped.
///
/// ```
/// use isect::implicit::Search;
///
/// let search = Search { reach: 5.0f32, steps: 16, refinements: 30 };
/// assert_eq!(search.steps + search.refinements, 46);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Search<S> {
    /// The largest `t` searched (in units of the direction).
    pub reach: S,
    /// The number of equal steps up to `reach`.
    pub steps: u32,
    /// At most this many evaluations refine a bracketed root.
    pub refinements: u32,
}

/// The search and step, not the function.
#[cfg(feature = "defmt")]
impl<S: defmt::Format> defmt::Format for Implicit<S> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(f, "Implicit {{ search: {}, h: {} }}", self.search, self.h)
    }
}

impl<S> Implicit<S> {
    /// The surface `f = 0`, searched as `search` says; its normal is estimated by central
    /// differences of step `h` (in the units of `X`).
    ///
    /// ```
    /// use isect::implicit::{Implicit, Search};
    /// use isect::{Interval, Ray, Shape, Vec3};
    ///
    /// // The plane z = 1 as an implicit surface: found by marching and refining.
    /// let wall = Implicit::new(|p: Vec3<f32>| p.z - 1.0, Search { reach: 5.0, steps: 16, refinements: 30 }, 1e-3);
    /// let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0));
    /// let hit = wall.closest_hit(&ray, Interval::FORWARD).unwrap();
    /// assert!((hit.t - 1.0).abs() < 1e-6);
    /// // Beyond `reach` it is not searched.
    /// assert!(!wall.any_hit(&Ray::new(Vec3::new(0.0, 0.0, -10.0), ray.direction), Interval::FORWARD));
    /// ```
    pub const fn new(f: fn(Vec3<S>) -> S, search: Search<S>, h: S) -> Self {
        Self {
            f,
            gradient: None,
            search,
            h,
        }
    }
}

impl<S: Scalar> Implicit<S> {
    /// [`Implicit::new`], checked: a positive, finite `reach` within [`Scalar::DOMAIN`], at
    /// least one step, and a positive, finite `h` (with `h = 0` or `NaN` every normal, and so
    /// every hit, would be lost).
    ///
    /// ```
    /// use isect::implicit::{Implicit, Search};
    /// use isect::{InputError, Vec3};
    ///
    /// let f = |p: Vec3<f32>| p.z - 1.0;
    /// assert!(Implicit::try_new(f, Search { reach: 5.0, steps: 16, refinements: 30 }, 1e-3).is_ok());
    /// assert_eq!(Implicit::try_new(f, Search { reach: 5.0, steps: 16, refinements: 30 }, 0.0).err(), Some(InputError::NonPositiveStep));
    /// assert_eq!(Implicit::try_new(f, Search { reach: 5.0, steps: 0, refinements: 30 }, 1e-3).err(), Some(InputError::NonPositiveStep));
    /// assert_eq!(Implicit::try_new(f, Search { reach: f32::NAN, steps: 16, refinements: 30 }, 1e-3).err(), Some(InputError::NotFinite));
    /// ```
    pub fn try_new(f: fn(Vec3<S>) -> S, search: Search<S>, h: S) -> Result<Self, InputError> {
        let (reach, h) = (in_domain(search.reach)?, in_domain(h)?);
        if !(reach > S::ZERO && h > S::ZERO && search.steps > 0) {
            return Err(InputError::NonPositiveStep);
        }
        Ok(Self::new(f, Search { reach, ..search }, h))
    }
}

impl<S: Copy> Implicit<S> {
    /// The same surface with an exact gradient for its normals.
    ///
    /// ```
    /// use isect::implicit::{Implicit, Search};
    /// use isect::{Interval, Ray, Shape, Vec3};
    ///
    /// fn ball(p: Vec3<f64>) -> f64 {
    ///     p.length_squared() - 1.0
    /// }
    /// fn gradient(p: Vec3<f64>) -> Vec3<f64> {
    ///     p * 2.0
    /// }
    /// let exact = Implicit::new(ball, Search { reach: 10.0, steps: 64, refinements: 60 }, 1e-6).with_gradient(gradient);
    /// let ray = Ray::new(Vec3::new(0.0, 0.0, -3.0), Vec3::new(0.0, 0.0, 1.0));
    /// assert_eq!(exact.closest_hit(&ray, Interval::FORWARD).unwrap().normal, Vec3::new(0.0, 0.0, -1.0));
    /// ```
    #[must_use]
    pub const fn with_gradient(self, gradient: fn(Vec3<S>) -> Vec3<S>) -> Self {
        Self {
            gradient: Some(gradient),
            ..self
        }
    }
}

impl<S: Scalar> Implicit<S> {
    #[inline]
    fn g(&self, ray: &Ray<S>, t: S) -> S {
        (self.f)(ray.at(t))
    }

    /// Whether `a` and `b` bracket a root: opposite signs, or `b` exactly zero.
    #[inline]
    fn brackets(a: S, b: S) -> bool {
        b == S::ZERO || (a < S::ZERO && b > S::ZERO) || (a > S::ZERO && b < S::ZERO)
    }

    /// The first bracketing step `[lo, hi]` with `g(lo)` and `g(hi)`: the samples are the
    /// interval's ends and the points of a grid fixed on the ray, `t_k = reach·k/steps` for
    /// `|k| ≤ steps`, between them. The grid does not move with the interval, so a search on
    /// a narrower interval (a scene's, shrunk to its closest hit so far) sees the same
    /// brackets inside it and finds the same first root.
    fn bracket(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<[S; 4]> {
        let reach = self.search.reach;
        let lo = interval.min.max(-reach);
        let hi = interval.max.min(reach);
        let n = self.search.steps.min(i32::MAX as u32 / 2);
        if !(lo <= hi && lo.is_finite() && hi.is_finite() && n > 0 && reach > S::ZERO) {
            return None;
        }
        let point = |k: i32| reach.fraction_of(k, n);
        let mut a = (lo, self.g(ray, lo));
        if a.1 == S::ZERO {
            return Some([lo, lo, a.1, a.1]);
        }
        // The first grid point above `lo`, by bisection over k (the grid is monotone).
        let (mut first, mut last) = (-(n as i32), n as i32 + 1);
        while first < last {
            let mid = first + (last - first) / 2;
            if point(mid) > lo {
                last = mid;
            } else {
                first = mid + 1;
            }
        }
        let mut k = first;
        loop {
            let t = if k <= n as i32 && point(k) < hi {
                point(k)
            } else {
                hi
            };
            let b = (t, self.g(ray, t));
            if Self::brackets(a.1, b.1) {
                return Some([a.0, b.0, a.1, b.1]);
            }
            if t == hi {
                return None;
            }
            a = b;
            k += 1;
        }
    }

    /// Illinois regula falsi inside `[a, b]`, bisection when an iterate leaves the bracket;
    /// `None` if the evaluations run out before the bracket has closed.
    fn refine(&self, ray: &Ray<S>, [mut a, mut b, mut ga, mut gb]: [S; 4]) -> Option<S> {
        let two = S::ONE + S::ONE;
        let mut side = 0i8;
        for _ in 0..self.search.refinements {
            if gb == S::ZERO {
                return Some(b);
            }
            let secant = b - gb * (b - a) / (gb - ga);
            let mid = a + (b - a) / two;
            let inside = (secant > a.min(b) && secant < a.max(b)) && secant.is_finite();
            let c = if inside { secant } else { mid };
            if c == a || c == b {
                // No representable t between the bracket's ends: converged.
                return Some(b);
            }
            let gc = self.g(ray, c);
            if !gc.is_finite() {
                return None;
            }
            if Self::brackets(gc, gb) || gc == S::ZERO {
                // The root lies in [c, b]: c replaces a.
                (a, ga) = (b, gb);
                (b, gb) = (c, gc);
                side = 0;
            } else {
                // Same side as b: keep a, and halve its value after two such steps (Illinois).
                (b, gb) = (c, gc);
                if side == 1 {
                    ga = ga / two;
                }
                side = 1;
            }
        }
        (gb == S::ZERO).then_some(b)
    }

    fn normal_at(&self, p: Vec3<S>) -> Option<Vec3<S>> {
        let g = match self.gradient {
            Some(gradient) => gradient(p),
            None => {
                let (f, h) = (self.f, self.h);
                let diff = |d: Vec3<S>| f(p + d) - f(p - d);
                Vec3::new(
                    diff(Vec3::new(h, S::ZERO, S::ZERO)),
                    diff(Vec3::new(S::ZERO, h, S::ZERO)),
                    diff(Vec3::new(S::ZERO, S::ZERO, h)),
                )
            }
        };
        // Through the scalar's own unit vector: fixed point's `try_normalize` (a square root
        // and a division in Q16) leaves lengths from 0.78 to 1.17; this is within a step.
        S::unit2(g.exact().lift())
    }

    fn solve(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<(S, Vec3<S>, Vec3<S>)> {
        let t = self.refine(ray, self.bracket(ray, interval)?)?;
        let point = ray.at(t);
        let normal = self.normal_at(point)?;
        let ok = interval.contains(t) && t.is_finite() && point.is_finite();
        ok.then_some((t, point, normal))
    }
}

impl<S: Scalar> Shape<S> for Implicit<S> {
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        let (t, point, normal) = self.solve(ray, interval)?;
        Some(Hit {
            t,
            point,
            normal,
            front_face: normal.dot(ray.direction) < S::ZERO,
            barycentric: None,
        })
    }

    /// Runs the same search as `closest_hit` (the normal decides whether a hit counts).
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.solve(ray, interval).is_some()
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;

    /// The search most tests use: 200 steps to `t = 50`, 80 refinements.
    const SEARCH: Search<f64> = Search {
        reach: 50.0,
        steps: 200,
        refinements: 80,
    };
    use crate::testing::query;
    use crate::{Plane, Sphere};

    fn ball(p: Vec3<f64>) -> f64 {
        (p - Vec3::new(0.5, -0.25, 4.0)).length_squared() - 1.5 * 1.5
    }

    fn floor(p: Vec3<f64>) -> f64 {
        p.y + 1.0
    }

    fn shell(p: Vec3<f64>) -> f64 {
        // Two concentric spheres 1e-3 apart: f < 0 only inside the thin shell.
        let r = p.length();
        (r - 1.0) * (r - 1.001)
    }

    #[test]
    fn matches_the_analytic_sphere_and_plane() {
        let sphere = Sphere::new(Vec3::new(0.5, -0.25, 4.0), 1.5);
        let plane = Plane::new(Vec3::new(0.0, 1.0, 0.0), 1.0);
        let implicit_ball = Implicit::new(ball, SEARCH, 1e-6);
        let implicit_floor = Implicit::new(floor, SEARCH, 1e-6);
        let mut checked = 0;
        for i in 0..400 {
            let a = i as f64 * 0.1;
            let ray = Ray::new(
                Vec3::new(a.sin(), 0.5, -2.0),
                Vec3::new(0.1 * a.cos(), -0.2, 1.0),
            );
            for (exact, approx) in [
                (
                    query(&sphere, &ray, Interval::FORWARD),
                    query(&implicit_ball, &ray, Interval::FORWARD),
                ),
                (
                    query(&plane, &ray, Interval::FORWARD),
                    query(&implicit_floor, &ray, Interval::FORWARD),
                ),
            ] {
                // A grazing ray's chord can be shorter than a step: a documented miss.
                let grazing = exact.is_some_and(|e| {
                    e.normal.dot(ray.direction).abs() < 0.3 * ray.direction.length()
                });
                if grazing {
                    continue;
                }
                match (exact, approx) {
                    (Some(e), Some(h)) => {
                        assert!((e.t - h.t).abs() < 1e-10, "{} {}", e.t, h.t);
                        assert!((e.normal - h.normal).length() < 1e-6);
                        assert_eq!(e.front_face, h.front_face);
                        checked += 1;
                    }
                    (None, None) => {}
                    (e, h) => panic!("{e:?} {h:?}"),
                }
            }
        }
        assert!(checked > 200, "{checked}");
    }

    #[test]
    fn interval_and_reach_bound_the_search() {
        let ball = Implicit::new(ball, SEARCH, 1e-6);
        let ray = Ray::new(Vec3::new(0.5, -0.25, 0.0), Vec3::new(0.0, 0.0, 1.0));
        assert!((query(&ball, &ray, Interval::FORWARD).unwrap().t - 2.5).abs() < 1e-12);
        let far = query(&ball, &ray, Interval::new(3.0, 10.0)).unwrap();
        assert!((far.t - 5.5).abs() < 1e-12 && !far.front_face);
        assert!(query(&ball, &ray, Interval::new(0.0, 2.4)).is_none());
        let short = Implicit::new(
            super::tests::ball,
            Search {
                reach: 2.0,
                steps: 200,
                refinements: 80,
            },
            1e-6,
        );
        assert!(query(&short, &ray, Interval::FORWARD).is_none());
        assert!(query(&ball, &ray, Interval::new(f64::NAN, 1.0)).is_none());
    }

    #[test]
    fn a_shell_thinner_than_a_step_is_missed_as_documented() {
        let ray = Ray::new(Vec3::new(0.0, 0.0, -3.0), Vec3::new(0.0, 0.0, 1.0));
        let coarse = Implicit::new(
            shell,
            Search {
                reach: 10.3,
                steps: 10,
                refinements: 80,
            },
            1e-6,
        );
        assert!(query(&coarse, &ray, Interval::FORWARD).is_none());
        let fine = Implicit::new(
            shell,
            Search {
                reach: 10.0,
                steps: 20_000,
                refinements: 80,
            },
            1e-7,
        );
        let hit = query(&fine, &ray, Interval::FORWARD).unwrap();
        assert!((hit.t - 1.999).abs() < 1e-9, "{}", hit.t);
    }

    #[test]
    fn a_given_gradient_is_used_and_a_zero_one_is_a_miss() {
        fn gradient(p: Vec3<f64>) -> Vec3<f64> {
            (p - Vec3::new(0.5, -0.25, 4.0)) * 2.0
        }
        fn flat(_: Vec3<f64>) -> Vec3<f64> {
            Vec3::ZERO
        }
        let ray = Ray::new(Vec3::new(0.5, -0.25, 0.0), Vec3::new(0.0, 0.0, 1.0));
        let surface = Implicit::new(
            ball,
            Search {
                steps: 100,
                ..SEARCH
            },
            1e-6,
        );
        let exact = surface.with_gradient(gradient);
        assert_eq!(
            query(&exact, &ray, Interval::FORWARD).unwrap().normal,
            Vec3::new(0.0, 0.0, -1.0)
        );
        let broken = surface.with_gradient(flat);
        assert!(query(&broken, &ray, Interval::FORWARD).is_none());
    }

    /// Fixed-point normals are unit vectors to within a few steps (`try_normalize` in Q16 left
    /// them from 0.78 to 1.17 long).
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_normals_are_unit() {
        use crate::fixed_point::Q16;
        use crate::{Arithmetic, Exact};
        // (The trait's conversion: the inherent `Q16::from_f64` returns an `Option`.)
        let q = <Q16 as Arithmetic>::from_f64;
        fn ball(p: Vec3<Q16>) -> Q16 {
            p.length_squared() - Q16::from_int(4)
        }
        let surface = Implicit::new(
            ball,
            Search {
                reach: Q16::from_int(20),
                steps: 100,
                refinements: 40,
            },
            Q16::from_bits(1 << 8),
        );
        let mut hits = 0;
        for i in 0..200 {
            let a = i as f64 * 0.03 - 3.0;
            let origin = Vec3::new(q(a * 0.5), q(0.3), Q16::from_int(-6));
            let ray = Ray::new(
                origin,
                Vec3::new(
                    <Q16 as Exact>::ZERO,
                    <Q16 as Exact>::ZERO,
                    <Q16 as Arithmetic>::ONE,
                ),
            );
            if let Some(hit) = surface.closest_hit(&ray, Interval::FORWARD) {
                hits += 1;
                let n = hit.normal.map(|x| x.to_f64());
                let length = (n.x * n.x + n.y * n.y + n.z * n.z).sqrt();
                assert!((length - 1.0).abs() < 4.0 / 65536.0, "{length} at {hit:?}");
            }
        }
        assert!(hits > 100, "{hits}");
    }

    /// The grid is fixed on the ray: on any narrower interval that still holds the first root,
    /// the search finds the same root (a scene shrinks its interval to its closest hit so
    /// far; with a grid spread over the interval, a thin shell was lost behind a plane).
    #[test]
    fn a_narrower_interval_finds_the_same_root() {
        fn thin(p: Vec3<f64>) -> f64 {
            // A shell 0.01 thick, thinner than a step of the grid below (0.025): found only
            // where a grid point falls inside it, which must not depend on the interval.
            let r = p.length();
            (r - 1.0) * (r - 1.01)
        }
        let surface = Implicit::new(
            thin,
            Search {
                reach: 20.0,
                steps: 800,
                refinements: 80,
            },
            1e-6,
        );
        let (mut hits, mut narrowed) = (0, 0);
        for i in 0..400 {
            let a = i as f64 * 0.0157;
            let ray = Ray::new(
                Vec3::new(0.3 * a.sin(), 0.2 * a.cos(), -3.0),
                Vec3::new(0.0, 0.0, 1.0),
            );
            let Some(full) = surface.closest_hit(&ray, Interval::FORWARD) else {
                continue;
            };
            hits += 1;
            for end in [full.t * 1.5, full.t + 0.01, 7.0, 19.0] {
                // The same root; refined from another last bracket, to its last few bits.
                let narrow = surface.closest_hit(&ray, Interval::new(0.0, end));
                let t = narrow.map(|h| h.t);
                assert!(
                    t.is_some_and(|t| (t - full.t).abs() <= 1e-12 * full.t),
                    "{ray:?} up to {end}: {t:?} against {}",
                    full.t
                );
                narrowed += 1;
            }
        }
        assert!(hits > 50 && narrowed > 200, "{hits} {narrowed}");
    }

    /// Fixed point counts any number of steps: its grid is computed in integers (the steps'
    /// fractions once went through `from_int`, out of Q16's range from 32,768 on, and every
    /// surface was missed).
    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_takes_any_step_count() {
        use crate::fixed_point::Q16;
        use crate::{Arithmetic, Exact};
        fn wall(p: Vec3<Q16>) -> Q16 {
            p.z - Q16::from_int(3)
        }
        let one = <Q16 as Arithmetic>::ONE;
        let ray = Ray::new(
            Vec3::new(
                <Q16 as Exact>::ZERO,
                <Q16 as Exact>::ZERO,
                <Q16 as Exact>::ZERO,
            ),
            Vec3::new(<Q16 as Exact>::ZERO, <Q16 as Exact>::ZERO, one),
        );
        for steps in [16, 40_000, 100_000] {
            let surface = Implicit::new(
                wall,
                Search {
                    reach: Q16::from_int(10),
                    steps,
                    refinements: 40,
                },
                Q16::from_bits(1 << 8),
            );
            let hit = surface.closest_hit(&ray, Interval::FORWARD);
            assert_eq!(hit.map(|h| h.t), Some(Q16::from_int(3)), "{steps} steps");
        }
    }
}
