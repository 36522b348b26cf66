//! Parametric surfaces `X(u, v)`: subdivide the parameter rectangle, then refine by Newton.
//!
//! # Method
//!
//! [The lecture](crate#the-lecture)'s third kind of geometry, after meshes and implicit
//! surfaces: a surface given as a map `X(u, v)` over a rectangle of parameters, hit where
//! `O + tD = X(u, v)`. The rectangle is split in halves, depth first, the half whose box lies
//! nearer along the ray first, as Bézier clipping and Whitted's bounding-volume subdivision do
//! for patches (T. Nishita, T. W. Sederberg and M. Kakimoto, "Ray Tracing Trimmed Rational
//! Surface Patches", *SIGGRAPH* 1990; J. T. Kajiya, "Ray Tracing Parametric Patches",
//! *SIGGRAPH* 1982, for the `(t, u, v)` system). A piece whose box the ray misses is dropped.
//! The boxes come from a bound the caller states, the [`slope`](Parametric::new): no
//! coordinate of `X_u` (of `X_v`) exceeds `slope[0]` (`slope[1]`) in magnitude on the
//! rectangle, so by the mean value theorem the piece of centre `(u_c, v_c)` and half-sizes
//! `(Δu, Δv)` lies within `slope[0]·Δu + slope[1]·Δv` of `X(u_c, v_c)` in every coordinate.
//!
//! A piece at the deepest level is refined by Newton's method on the three equations
//! `F(t, u, v) = O + tD − X(u, v) = 0`, from its centre and the `t` nearest to it on the ray,
//! each step solving the system of Jacobian `[D, −X_u, −X_v]` by Cramer's rule
//! (determinant `D·(X_u × X_v)`), a step longer than the piece in `u` or `v` cut to it (near a
//! fold or for a grazing ray the system is nearly singular, and a full step would leap to a
//! root far away, often a farther one), with `(u, v)` kept in the rectangle. An iterate counts
//! as a hit when its residual is within the [`tolerance`](Subdivision::tolerance) in every
//! coordinate, its `(u, v)` in the rectangle and its `t` in the interval; the interval then
//! shrinks to it, and the search goes on where a nearer hit can still be.
//!
//! The normal is `X_u × X_v` normalised (the partial derivatives given, or differences of step
//! `h` in the parameters: central, or one-sided on three points at the rectangle's edges, both
//! of second order); `front_face` is `normal · D < 0`. A hit where that cross
//! product is zero or not finite (a sphere's pole) has no normal and is reported as a miss.
//!
//! # What it guarantees
//!
//! - A hit it returns is a root: `|O + tD − X(u, v)| ≤ tolerance` in every coordinate as
//!   computed, so within `tolerance` plus the rounding of `O + tD` and of `X` itself, with
//!   `(u, v)` in the rectangle and `t` in the interval. This holds for any `X` and any slope,
//!   true or not.
//! - With a true slope, a piece that holds a root on the ray is never dropped (up to the
//!   rounding of its box, which the tolerance widens), so the roots it can miss are: those
//!   Newton's method does not reach from the centre of their deepest piece within
//!   [`newton`](Subdivision::newton) steps (more levels make the pieces smaller and the start
//!   closer); roots where the Jacobian is singular (a ray grazing the surface); and roots the
//!   box budget did not reach. With a slope that is too small, roots whose piece was dropped.
//! - Among the roots found, the one with the smallest `t`; Newton started in a piece may
//!   converge to a root in another, a farther one, and a nearer root in that piece is then
//!   missed.
//!
//! # Work
//!
//! Bounded: at most [`boxes`](Subdivision::boxes) pieces are made per query, each evaluating
//! `X` once at its centre for its box (tested when the piece is made, and again against the
//! shrunk interval, without `X`, when its turn comes). Each piece at the deepest level runs
//! at most `newton` Newton steps, each one evaluation of `X` and one of its partial
//! derivatives (four to six of `X` by differences), plus one for the normal of a root. When the
//! budget runs out, the nearest root found so far is the answer. `any_hit` stops at the first
//! root found; it finds one exactly when `closest_hit` does, since both visit the pieces in
//! the same order until then. The stack holds one pending piece per level
//! ([`MAX_LEVELS`] + 1 pieces of four scalars, a point and a level: 800 bytes in `f32`).
//!
//! # Exit order
//!
//! 1. A direction that is zero or not finite, a tolerance that is not positive, an empty or
//!    non-finite rectangle or interval: miss.
//! 2. The whole rectangle's box missed: miss, with one evaluation of `X`.
//! 3. The subdivision, then Newton's method in each piece at the deepest level, until the
//!    budget runs out.
//!
//! # Error bound
//!
//! A hit's residual is within the tolerance (above); its `t` error is the tolerance's. Measured
//! by `tests/parametric.rs` against the analytic sphere
//! ([`reference::ray_sphere`](crate::reference::ray_sphere)) on a sphere parametrised by its
//! angles, in f32, f64, Q16 and Q24: no root missed, none on another root than the first, every
//! hit within the tolerance (the figures: the README's *Parametric surfaces*).
//!
//! # Domain
//!
//! Any input never panics and never yields a wrong or non-finite hit. Roots are found where
//! the type holds `t` and rounds `O + tD` and `X` by less than the tolerance, and where
//! Newton's system is not singular: floats scale each vector of a Newton step by a power of two
//! (exactly), so the step neither overflows nor underflows at any scale; fixed point forms its
//! numerators exactly. Fixed point's parameters have its step too: give them ranges of as many
//! steps as the surface is wide. `tests/parametric.rs` checks rays of any bit pattern against
//! spheres of radius `10^±30` (f32) and `10^±300` (f64), and across Q16's range.

use crate::aabb::{Aabb, SlabRay};
use crate::error::{InputError, in_domain};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::{Exact, Scalar};
use crate::shape::Shape;
use crate::vec3::Vec3;

/// The deepest subdivision a query runs: `Subdivision::levels` above it count as this. Each
/// level halves one parameter; the search keeps one pending piece per level on its stack.
pub const MAX_LEVELS: u32 = 24;

/// How a [`Parametric`] surface is searched: `levels` halvings of the rectangle, at most
/// `boxes` pieces tested, `newton` steps in each deepest piece, and the residual a root may
/// have. Named fields, so that the counts cannot be swapped.
///
/// ```
/// use isect::parametric::Subdivision;
///
/// let search = Subdivision { levels: 8, boxes: 200, newton: 8, tolerance: 1e-5f32 };
/// assert_eq!(search.levels, 8);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Subdivision<S> {
    /// The number of halvings down to the pieces Newton's method starts in (at most
    /// [`MAX_LEVELS`]).
    pub levels: u32,
    /// At most this many pieces are tested per query.
    pub boxes: u32,
    /// At most this many Newton steps per deepest piece.
    pub newton: u32,
    /// The largest residual `|O + tD − X(u, v)|` (in every coordinate) a root may have.
    pub tolerance: S,
}

/// The partial derivatives `[X_u, X_v]` at `(u, v)`.
pub type Partials<S> = fn(S, S) -> [Vec3<S>; 2];

/// A surface `X(u, v)` over the rectangle `u ∈ params[0]`, `v ∈ params[1]`, searched along
/// each ray.
///
/// `X` and its optional partial derivatives are plain function pointers, so a parametric
/// surface is `Copy` and `Sync`, and can sit in a `static` scene as
/// [`Object::Custom`](crate::scene::Object::Custom), which costs a scene's flash nothing
/// unless it holds one:
///
/// ```
/// use isect::parametric::{Parametric, Subdivision};
/// use isect::scene::{Object, Scene};
/// use isect::{Interval, Ray, Vec3};
///
/// // The square [-1, 1]² at z = -3.
/// fn square(u: f32, v: f32) -> Vec3<f32> {
///     Vec3::new(u, v, -3.0)
/// }
/// const SEARCH: Subdivision<f32> = Subdivision { levels: 4, boxes: 50, newton: 4, tolerance: 1e-5 };
/// const SIDE: Interval<f32> = Interval::new(-1.0, 1.0);
/// static SHEET: Parametric<f32> = Parametric::new(square, [SIDE, SIDE], [1.0, 1.0], SEARCH, 1e-3);
/// static SCENE: Scene<'static, f32> = Scene::new(&[Object::Custom(&SHEET)]);
/// let ray = Ray::new(Vec3::new(0.5, 0.0, 0.0), Vec3::new(0.0, 0.0, -1.0));
/// assert!((SCENE.closest_hit(&ray, Interval::FORWARD).unwrap().hit.t - 3.0).abs() < 1e-5);
/// ```
///
/// A sphere by its angles:
///
/// ```
/// use isect::parametric::{Parametric, Subdivision};
/// use isect::{Interval, Ray, Shape, Vec3};
///
/// // A unit sphere by its angles: u from pole to pole, v around.
/// fn ball(u: f64, v: f64) -> Vec3<f64> {
///     Vec3::new(u.sin() * v.cos(), u.sin() * v.sin(), u.cos())
/// }
/// const PI: f64 = core::f64::consts::PI;
/// let search = Subdivision { levels: 8, boxes: 400, newton: 12, tolerance: 1e-12 };
/// let params = [Interval::new(0.0, PI), Interval::new(0.0, 2.0 * PI)];
/// // No coordinate of X_u or X_v exceeds 1 in magnitude.
/// let sphere = Parametric::new(ball, params, [1.0, 1.0], search, 1e-6);
///
/// let ray = Ray::new(Vec3::new(0.3, 0.2, -3.0), Vec3::new(0.0, 0.0, 1.0));
/// let (hit, [u, v]) = sphere.closest_hit_uv(&ray, Interval::FORWARD).unwrap();
/// assert!((hit.t - (3.0 - (1.0f64 - 0.13).sqrt())).abs() < 1e-9);
/// assert!(hit.front_face && hit.normal.z < -0.9);
/// assert!((ball(u, v) - hit.point).max_abs() <= 1e-12);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Parametric<S> {
    surface: fn(S, S) -> Vec3<S>,
    partials: Option<Partials<S>>,
    params: [Interval<S>; 2],
    slope: [S; 2],
    search: Subdivision<S>,
    h: S,
}

/// The search, rectangle and slope, not the functions.
#[cfg(feature = "defmt")]
impl<S: defmt::Format> defmt::Format for Parametric<S> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(
            f,
            "Parametric {{ u: {}, v: {}, slope: {}, search: {} }}",
            self.params[0],
            self.params[1],
            self.slope,
            self.search
        )
    }
}

impl<S> Parametric<S> {
    /// The surface `X = surface(u, v)` over `params = [u range, v range]`, whose partial
    /// derivatives no coordinate of which exceeds `slope` in magnitude there, searched as
    /// `search` says; its partial derivatives are estimated by central differences of step
    /// `h` (in the units of the parameters).
    ///
    /// ```
    /// use isect::parametric::{Parametric, Subdivision};
    /// use isect::{Interval, Ray, Shape, Vec3};
    ///
    /// // The square [0, 2] × [0, 2] in the plane z = 1, with a gentle bump.
    /// fn sheet(u: f32, v: f32) -> Vec3<f32> {
    ///     Vec3::new(u, v, 1.0 + 0.1 * u * v)
    /// }
    /// let search = Subdivision { levels: 6, boxes: 100, newton: 10, tolerance: 1e-5 };
    /// let unit = Interval::new(0.0, 2.0);
    /// // |X_u| ≤ max(1, 0.1·v) = 1, |X_v| ≤ 1 on the square.
    /// let sheet = Parametric::new(sheet, [unit, unit], [1.0, 1.0], search, 1e-3);
    /// let ray = Ray::new(Vec3::new(1.0, 1.0, 5.0), Vec3::new(0.0, 0.0, -1.0));
    /// let hit = sheet.closest_hit(&ray, Interval::FORWARD).unwrap();
    /// assert!((hit.t - 3.9).abs() < 1e-5);
    /// // Outside the square: missed.
    /// let past = Ray::new(Vec3::new(2.5, 1.0, 5.0), ray.direction);
    /// assert!(!sheet.any_hit(&past, Interval::FORWARD));
    /// ```
    pub const fn new(
        surface: fn(S, S) -> Vec3<S>,
        params: [Interval<S>; 2],
        slope: [S; 2],
        search: Subdivision<S>,
        h: S,
    ) -> Self {
        Self {
            surface,
            partials: None,
            params,
            slope,
            search,
            h,
        }
    }

    /// The same surface with exact partial derivatives `[X_u, X_v]`, for Newton's method and
    /// the normal.
    ///
    /// ```
    /// use isect::parametric::{Parametric, Subdivision};
    /// use isect::{Interval, Ray, Shape, Vec3};
    ///
    /// fn tilted(u: f64, v: f64) -> Vec3<f64> {
    ///     Vec3::new(u, v, 0.5 * u)
    /// }
    /// fn partials(_: f64, _: f64) -> [Vec3<f64>; 2] {
    ///     [Vec3::new(1.0, 0.0, 0.5), Vec3::new(0.0, 1.0, 0.0)]
    /// }
    /// let search = Subdivision { levels: 4, boxes: 50, newton: 4, tolerance: 1e-12 };
    /// let square = [Interval::new(-1.0, 1.0), Interval::new(-1.0, 1.0)];
    /// let plane = Parametric::new(tilted, square, [1.0, 1.0], search, 1e-6).with_partials(partials);
    /// let ray = Ray::new(Vec3::new(0.5, 0.0, -2.0), Vec3::new(0.0, 0.0, 1.0));
    /// let hit = plane.closest_hit(&ray, Interval::FORWARD).unwrap();
    /// assert!((hit.t - 2.25).abs() < 1e-12);
    /// // X_u × X_v = (−0.5, 0, 1), normalised.
    /// assert!((hit.normal.x + 0.5 / 1.25f64.sqrt()).abs() < 1e-12 && !hit.front_face);
    /// ```
    #[must_use]
    pub const fn with_partials(self, partials: Partials<S>) -> Self
    where
        S: Copy,
    {
        Self {
            partials: Some(partials),
            ..self
        }
    }
}

impl<S: Scalar> Parametric<S> {
    /// [`Parametric::new`], checked: a rectangle, slope, tolerance and `h` that are finite and
    /// within [`Scalar::DOMAIN`], the rectangle not empty (`InputError::Empty`), the slope not
    /// negative, and the tolerance, `h` and every count positive
    /// (`InputError::NonPositiveStep`).
    ///
    /// ```
    /// use isect::parametric::{Parametric, Subdivision};
    /// use isect::{InputError, Interval, Vec3};
    ///
    /// let x = |u: f32, v: f32| Vec3::new(u, v, 0.0);
    /// let search = Subdivision { levels: 4, boxes: 50, newton: 4, tolerance: 1e-5 };
    /// let square = [Interval::new(0.0, 1.0), Interval::new(0.0, 1.0)];
    /// assert!(Parametric::try_new(x, square, [1.0, 1.0], search, 1e-3).is_ok());
    /// let backwards = [Interval::new(1.0, 0.0), Interval::new(0.0, 1.0)];
    /// assert_eq!(Parametric::try_new(x, backwards, [1.0, 1.0], search, 1e-3).err(), Some(InputError::Empty));
    /// let sloppy = Subdivision { tolerance: 0.0, ..search };
    /// assert_eq!(Parametric::try_new(x, square, [1.0, 1.0], sloppy, 1e-3).err(), Some(InputError::NonPositiveStep));
    /// assert_eq!(Parametric::try_new(x, square, [f32::NAN, 1.0], search, 1e-3).err(), Some(InputError::NotFinite));
    /// ```
    pub fn try_new(
        surface: fn(S, S) -> Vec3<S>,
        params: [Interval<S>; 2],
        slope: [S; 2],
        search: Subdivision<S>,
        h: S,
    ) -> Result<Self, InputError> {
        for p in params {
            if in_domain(p.min)? > in_domain(p.max)? {
                return Err(InputError::Empty);
            }
        }
        let (tolerance, h) = (in_domain(search.tolerance)?, in_domain(h)?);
        let slope = [in_domain(slope[0])?, in_domain(slope[1])?];
        let counts = search.levels > 0 && search.boxes > 0 && search.newton > 0;
        if !(tolerance > S::ZERO && h > S::ZERO && counts) {
            return Err(InputError::NonPositiveStep);
        }
        if slope[0] < S::ZERO || slope[1] < S::ZERO {
            return Err(InputError::NonPositiveStep);
        }
        Ok(Self::new(surface, params, slope, search, h))
    }

    /// [`Shape::closest_hit`], with the hit's parameters `[u, v]`.
    ///
    /// ```
    /// use isect::parametric::{Parametric, Subdivision};
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let x = |u: f64, v: f64| Vec3::new(u, v, 0.0);
    /// let search = Subdivision { levels: 4, boxes: 50, newton: 4, tolerance: 1e-12 };
    /// let square = [Interval::new(0.0, 1.0), Interval::new(0.0, 1.0)];
    /// let floor = Parametric::new(x, square, [1.0, 1.0], search, 1e-6);
    /// let ray = Ray::new(Vec3::new(0.25, 0.75, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// let (_, [u, v]) = floor.closest_hit_uv(&ray, Interval::FORWARD).unwrap();
    /// assert!((u - 0.25).abs() < 1e-12 && (v - 0.75).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn closest_hit_uv(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<(Hit<S>, [S; 2])> {
        let root = self.search(ray, interval, false)?;
        let point = ray.at(root.t);
        Some((
            Hit {
                t: root.t,
                point,
                normal: root.normal,
                front_face: root.normal.dot(ray.direction) < S::ZERO,
                barycentric: None,
            },
            root.uv,
        ))
    }

    fn partials_at(&self, u: S, v: S) -> [Vec3<S>; 2] {
        if let Some(partials) = self.partials {
            return partials(u, v);
        }
        let (du, dv) = (self.derivative(u, v, 0), self.derivative(u, v, 1));
        [du, dv]
    }

    /// `∂X/∂u` (`k = 0`) or `∂X/∂v` (`k = 1`) at `(u, v)` by differences of step `h` within
    /// the rectangle (`X` may not be defined outside it): central where the rectangle allows,
    /// else one-sided on three points, both of second order; across the whole rectangle if it
    /// is narrower than two steps. Not inlined: one copy serves both parameters.
    #[inline(never)]
    fn derivative(&self, u: S, v: S, k: usize) -> Vec3<S> {
        let (at, range) = if k == 0 {
            (u, self.params[0])
        } else {
            (v, self.params[1])
        };
        let g = |s: S| {
            if k == 0 {
                (self.surface)(s, v)
            } else {
                (self.surface)(u, s)
            }
        };
        let h = self.h;
        let (below, above) = (at - h, at + h);
        if below >= range.min && above <= range.max {
            return (g(above) - g(below)) * (S::ONE / (h + h));
        }
        // Inward: f′ ≈ (4f(a + s) − 3f(a) − f(a + 2s)) / 2s = (3(f₁ − f₀) + f₁ − f₂) / 2s.
        let s = if above <= range.max { h } else { -h };
        let (near, far) = (at + s, at + s + s);
        if !(far >= range.min && far <= range.max && at >= range.min && at <= range.max) {
            return (g(range.max) - g(range.min)) * (S::ONE / (range.max - range.min));
        }
        let (f0, f1, f2) = (g(at), g(near), g(far));
        let rise = f1 - f0;
        (rise + rise + rise + (f1 - f2)) * (S::ONE / (s + s))
    }

    fn normal_at(&self, u: S, v: S) -> Option<Vec3<S>> {
        let [xu, xv] = self.partials_at(u, v);
        S::unit2(unit_scaled(xu).0.cross(unit_scaled(xv).0))
    }

    /// The piece of centre `centre` and half-sizes `half`, with `X` at its centre; `None` if
    /// its box is not finite.
    fn piece(&self, centre: [S; 2], half: [S; 2], level: u32) -> Option<Piece<S>> {
        let x = (self.surface)(centre[0], centre[1]);
        let piece = Piece {
            centre,
            half,
            level,
            x,
        };
        let b = self.bounds(&piece);
        (b.min.is_finite() && b.max.is_finite()).then_some(piece)
    }

    /// The box that holds `piece` by the slope, widened by the tolerance: a root (within the
    /// tolerance) on the piece lies in it.
    #[inline]
    fn bounds(&self, piece: &Piece<S>) -> Aabb<S> {
        let [su, sv] = self.slope;
        let reach = su * piece.half[0] + sv * piece.half[1] + self.search.tolerance;
        Aabb::new(piece.x - Vec3::splat(reach), piece.x + Vec3::splat(reach))
    }

    /// Newton's method from `(u, v)` and the `t` nearest to `X(u, v)` on the ray: the root,
    /// if its residual comes within the tolerance in `interval`.
    fn newton(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
        [mut u, mut v]: [S; 2],
        x: Vec3<S>,
        reach: [S; 2],
    ) -> Option<Root<S>> {
        let [pu, pv] = self.params;
        let (o, d) = (ray.origin, ray.direction);
        let mut x = x;
        // By the direction scaled to about one (floats), so that |D|² neither overflows nor
        // underflows.
        let k = S::unit_exponent(&[d.x, d.y, d.z]);
        let unit = d.map(|c| c.scale_pow2(k));
        let mut t = ((x - o).dot(unit) / unit.dot(unit)).scale_pow2(k);
        let tolerance = self.search.tolerance;
        for step in 0..=self.search.newton {
            if !t.is_finite() {
                return None;
            }
            let f = ray.at(t) - x;
            if !f.is_finite() {
                return None;
            }
            if f.max_abs() <= tolerance {
                if !interval.contains(t) {
                    return None;
                }
                let normal = self.normal_at(u, v)?;
                return Some(Root {
                    t,
                    uv: [u, v],
                    normal,
                });
            }
            if step == self.search.newton {
                return None;
            }
            // Each vector scaled by a power of two to about one (floats; exact), then the
            // numerators and determinant exactly (fixed point: in 96 bits), one rounding per
            // quotient: products of a residual and a partial derivative would overflow or
            // underflow at extreme scales, and vanish near a pole or a fold if rounded.
            let [xu, xv] = self.partials_at(u, v);
            let ((de, kd), (fe, kf)) = (unit_scaled(d), unit_scaled(f));
            let ((xu, ku), (xv, kv)) = (unit_scaled(xu), unit_scaled(xv));
            let n = xu.cross(xv);
            let det = S::dot21(n, de);
            let flip = det < Exact::ZERO;
            let det = det.negate_if(flip);
            if !(det > Exact::ZERO && det.is_finite()) {
                return None;
            }
            let inverse = S::inverse3(det);
            let quotient =
                |num: S::E3, k: i32| S::ratio3_by(num.negate_if(flip), det, inverse).scale_pow2(k);
            let mut dt = -quotient(S::dot21(n, fe), kd - kf);
            let mut du = quotient(S::dot21(fe.cross(xv), de), ku - kf);
            let mut dv = quotient(S::dot21(xu.cross(fe), de), kv - kf);
            // A step longer than the piece in a parameter is cut to it, the others with it:
            // near a fold or a grazing ray the system is nearly singular, and a full step
            // would jump to a root far from this piece (a farther one on the ray, often).
            let cut = |d: S, r: S| if d.abs() > r { r / d.abs() } else { S::ONE };
            let shorten = cut(du, reach[0]).min(cut(dv, reach[1]));
            if shorten < S::ONE {
                (dt, du, dv) = (dt * shorten, du * shorten, dv * shorten);
            }
            t = t + dt;
            u = (u + du).max(pu.min).min(pu.max);
            v = (v + dv).max(pv.min).min(pv.max);
            x = (self.surface)(u, v);
        }
        None
    }

    /// The subdivision: depth first, nearer half first, Newton's method at the deepest level;
    /// with `first`, the first root found, else the nearest one.
    fn search(&self, ray: &Ray<S>, interval: Interval<S>, first: bool) -> Option<Root<S>> {
        let [pu, pv] = self.params;
        let (o, d) = (ray.origin, ray.direction);
        let valid = d.is_finite()
            && o.is_finite()
            && d != Vec3::ZERO
            && self.search.tolerance > S::ZERO
            && pu.min <= pu.max
            && pv.min <= pv.max
            && interval.min <= interval.max
            && self.slope[0].is_finite()
            && self.slope[1].is_finite();
        if !valid {
            return None;
        }
        let two = S::ONE + S::ONE;
        let levels = self.search.levels.min(MAX_LEVELS);
        let slab = SlabRay::new(ray);
        let mut window = interval;
        let mut best: Option<Root<S>> = None;
        let mut budget = self.search.boxes;
        let centre = [
            pu.min + (pu.max - pu.min) / two,
            pv.min + (pv.max - pv.min) / two,
        ];
        let half = [(pu.max - pu.min) / two, (pv.max - pv.min) / two];
        // Each piece on the stack keeps X at its centre; its box is tested when it is made and
        // again, without evaluating X, against the window as it is when popped.
        budget = budget.checked_sub(1)?;
        let whole = self.piece(centre, half, 0)?;
        let mut stack = [whole; MAX_LEVELS as usize + 1];
        let mut len = 1;
        while len > 0 {
            len -= 1;
            let Some(&piece) = stack.get(len) else {
                break;
            };
            if !self.bounds(&piece).hits(&slab, window) {
                continue;
            }
            if piece.level >= levels {
                if let Some(root) = self.newton(
                    ray,
                    window,
                    piece.centre,
                    piece.x,
                    [piece.half[0] + piece.half[0], piece.half[1] + piece.half[1]],
                ) {
                    if first {
                        return Some(root);
                    }
                    window.max = root.t;
                    best = Some(root);
                }
                continue;
            }
            if budget < 2 {
                break;
            }
            budget -= 2;
            // Halve the parameter whose half spans more of the box.
            let k = usize::from(self.slope[1] * piece.half[1] > self.slope[0] * piece.half[0]);
            let mut half = piece.half;
            half[k] = half[k] / two;
            let (mut low, mut high) = (piece.centre, piece.centre);
            low[k] = low[k] - half[k];
            high[k] = high[k] + half[k];
            let level = piece.level + 1;
            let mut children = [self.piece(low, half, level), self.piece(high, half, level)];
            // Nearer along the ray first: pushed last.
            let along = |p: &Option<Piece<S>>| p.map(|p| (p.x - o).dot(d));
            if let (Some(a), Some(b)) = (along(&children[0]), along(&children[1])) {
                if a < b {
                    children.swap(0, 1);
                }
            }
            for child in children.into_iter().flatten() {
                if !self.bounds(&child).hits(&slab, window) {
                    continue;
                }
                if let Some(slot) = stack.get_mut(len) {
                    *slot = child;
                    len += 1;
                }
            }
        }
        best
    }
}

/// `v` scaled by the power of two `2^k` that brings its largest component to about one
/// (floats; fixed point: `v` itself), exactly, and `k`.
#[inline]
fn unit_scaled<S: Scalar>(v: Vec3<S>) -> (Vec3<S::E1>, i32) {
    let k = S::unit_exponent(&[v.x, v.y, v.z]);
    (v.map(|x| x.scale_pow2(k)).exact(), k)
}

/// A root Newton's method accepted.
#[derive(Clone, Copy)]
struct Root<S> {
    t: S,
    uv: [S; 2],
    normal: Vec3<S>,
}

/// A piece of the parameter rectangle, with `X` at its centre.
#[derive(Clone, Copy)]
struct Piece<S> {
    centre: [S; 2],
    half: [S; 2],
    level: u32,
    x: Vec3<S>,
}

impl<S: Scalar> Shape<S> for Parametric<S> {
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        self.closest_hit_uv(ray, interval).map(|(hit, _)| hit)
    }

    /// Stops at the first root found (module docs, *Work*).
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.search(ray, interval, true).is_some()
    }

    /// The whole rectangle's box from the slope, rounded outward: exact when the slope is
    /// true.
    fn bounding_box(&self) -> Aabb<S> {
        let [pu, pv] = self.params;
        let two = S::ONE + S::ONE;
        let centre = [
            pu.min + (pu.max - pu.min) / two,
            pv.min + (pv.max - pv.min) / two,
        ];
        let half = [(pu.max - pu.min) / two, (pv.max - pv.min) / two];
        match self.piece(centre, half, 0) {
            Some(p) => self.bounds(&p).rounded_outward(),
            None => Aabb::everything(),
        }
    }
}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::Sphere;
    use crate::testing::query;
    use core::f64::consts::PI;

    /// The search most tests use.
    const SEARCH: Subdivision<f64> = Subdivision {
        levels: 10,
        boxes: 2000,
        newton: 12,
        tolerance: 1e-12,
    };
    const ANGLES: [Interval<f64>; 2] = [Interval::new(0.0, PI), Interval::new(0.0, 2.0 * PI)];

    fn ball(u: f64, v: f64) -> Vec3<f64> {
        Vec3::new(u.sin() * v.cos(), u.sin() * v.sin(), u.cos())
    }

    fn ball_partials(u: f64, v: f64) -> [Vec3<f64>; 2] {
        [
            Vec3::new(u.cos() * v.cos(), u.cos() * v.sin(), -u.sin()),
            Vec3::new(-u.sin() * v.sin(), u.sin() * v.cos(), 0.0),
        ]
    }

    fn sphere() -> Parametric<f64> {
        Parametric::new(ball, ANGLES, [1.0, 1.0], SEARCH, 1e-7)
    }

    #[test]
    fn matches_the_analytic_sphere_from_outside_and_inside() {
        let analytic = Sphere::new(Vec3::ZERO, 1.0);
        let exact = sphere().with_partials(ball_partials);
        let mut checked = 0;
        for i in 0..300 {
            let a = i as f64 * 0.37;
            let inside = i % 3 == 0;
            let origin = if inside {
                Vec3::new(0.3 * a.sin(), 0.2, -0.1 * a.cos())
            } else {
                Vec3::new(0.5 * a.sin(), 0.4 * a.cos(), -3.0)
            };
            let ray = Ray::new(origin, Vec3::new(0.2 * a.cos(), 0.1, 1.0));
            let reference = query(&analytic, &ray, Interval::FORWARD);
            for surface in [sphere(), exact] {
                let hit = query(&surface, &ray, Interval::FORWARD);
                match (reference, hit) {
                    (Some(e), Some(h)) => {
                        assert!((e.t - h.t).abs() < 1e-10, "{} {}", e.t, h.t);
                        assert!((e.normal - h.normal).length() < 1e-6);
                        assert_eq!(e.front_face, h.front_face);
                        assert_eq!(h.front_face, !inside);
                        checked += 1;
                    }
                    (None, None) => {}
                    (e, h) => panic!("{e:?} {h:?}"),
                }
            }
        }
        assert!(checked > 400, "{checked}");
    }

    #[test]
    fn the_interval_picks_the_root() {
        let ball = sphere();
        let ray = Ray::new(Vec3::new(0.0, 0.6, -5.0), Vec3::new(0.0, 0.0, 2.0));
        // Roots at z = ∓0.8: t = 2.1 and 2.9.
        let near = query(&ball, &ray, Interval::FORWARD).unwrap();
        assert!((near.t - 2.1).abs() < 1e-12 && near.front_face);
        let far = query(&ball, &ray, Interval::new(2.2, 10.0)).unwrap();
        assert!((far.t - 2.9).abs() < 1e-12 && !far.front_face);
        assert!(query(&ball, &ray, Interval::new(0.0, 2.0)).is_none());
        assert!(query(&ball, &ray, Interval::new(2.2, 2.8)).is_none());
    }

    #[test]
    fn a_hit_is_within_the_tolerance_and_the_rectangle() {
        // Half the sphere: v ∈ [0, π], y ≥ 0.
        let half = Parametric::new(
            ball,
            [ANGLES[0], Interval::new(0.0, PI)],
            [1.0, 1.0],
            SEARCH,
            1e-7,
        );
        let down = |y: f64| Ray::new(Vec3::new(0.1, y, 5.0), Vec3::new(0.0, 0.0, -1.0));
        let (hit, [u, v]) = half.closest_hit_uv(&down(0.3), Interval::FORWARD).unwrap();
        assert!((ball(u, v) - hit.point).max_abs() <= SEARCH.tolerance);
        assert!((0.0..=PI).contains(&v));
        assert!(!half.any_hit(&down(-0.3), Interval::FORWARD));
    }

    #[test]
    fn bad_input_misses() {
        let ball = sphere();
        let good = Ray::new(Vec3::new(0.0, 0.0, -3.0), Vec3::new(0.0, 0.0, 1.0));
        assert!(query(&ball, &good, Interval::FORWARD).is_some());
        let nan = f64::NAN;
        for ray in [
            Ray::new(Vec3::new(nan, 0.0, -3.0), good.direction),
            Ray::new(good.origin, Vec3::ZERO),
            Ray::new(good.origin, Vec3::new(0.0, 0.0, f64::INFINITY)),
        ] {
            assert!(query(&ball, &ray, Interval::FORWARD).is_none());
        }
        assert!(query(&ball, &good, Interval::new(nan, 10.0)).is_none());
        assert!(query(&ball, &good, Interval::new(5.0, 1.0)).is_none());
        let loose = |search| Parametric::new(super::tests::ball, ANGLES, [1.0, 1.0], search, 1e-7);
        for search in [
            Subdivision {
                tolerance: 0.0,
                ..SEARCH
            },
            Subdivision {
                tolerance: nan,
                ..SEARCH
            },
            Subdivision { boxes: 0, ..SEARCH },
        ] {
            assert!(query(&loose(search), &good, Interval::FORWARD).is_none());
        }
        let backwards = Parametric::new(
            super::tests::ball,
            [Interval::new(PI, 0.0), ANGLES[1]],
            [1.0, 1.0],
            SEARCH,
            1e-7,
        );
        assert!(query(&backwards, &good, Interval::FORWARD).is_none());
    }

    #[test]
    fn a_surface_without_normal_is_missed() {
        // A segment of the x axis written as a surface: X_v = 0 everywhere, so the ray through
        // it has a root, but Newton's system is singular and no point has a normal.
        let segment = |u: f64, _: f64| Vec3::new(u, 0.0, 0.0);
        let flat = Parametric::new(
            segment,
            [Interval::new(-1.0, 1.0); 2],
            [1.0, 0.0],
            SEARCH,
            1e-7,
        );
        let ray = Ray::new(Vec3::new(0.25, 0.0, -3.0), Vec3::new(0.0, 0.0, 1.0));
        assert!(query(&flat, &ray, Interval::FORWARD).is_none());
        // Near the pole, where X_v shrinks with sin u, the root still has a normal.
        let near_pole = Ray::new(Vec3::new(1e-4, 0.0, -3.0), ray.direction);
        let hit = query(
            &sphere().with_partials(ball_partials),
            &near_pole,
            Interval::FORWARD,
        );
        assert!(hit.unwrap().normal.z < -0.99);
    }

    #[test]
    fn the_budget_and_levels_bound_the_work() {
        let ray = Ray::new(Vec3::new(0.2, 0.1, -3.0), Vec3::new(0.0, 0.0, 1.0));
        // Too few boxes to reach the deepest level: no root.
        let short = Parametric::new(
            ball,
            ANGLES,
            [1.0, 1.0],
            Subdivision { boxes: 5, ..SEARCH },
            1e-7,
        );
        assert!(query(&short, &ray, Interval::FORWARD).is_none());
        // Levels beyond the stack run as MAX_LEVELS, without overflowing it.
        let deep = Subdivision {
            levels: 1000,
            boxes: 20_000,
            ..SEARCH
        };
        let deep = Parametric::new(ball, ANGLES, [1.0, 1.0], deep, 1e-7);
        assert!(query(&deep, &ray, Interval::FORWARD).is_some());
    }

    #[test]
    fn a_slope_too_small_only_loses_roots() {
        let ray = Ray::new(Vec3::new(0.2, 0.1, -3.0), Vec3::new(0.0, 0.0, 1.0));
        let wrong = Parametric::new(ball, ANGLES, [1e-6, 1e-6], SEARCH, 1e-7);
        // Boxes a millionth of the pieces' true size: any hit still has a residual within the
        // tolerance.
        if let Some((hit, [u, v])) = wrong.closest_hit_uv(&ray, Interval::FORWARD) {
            assert!((ball(u, v) - hit.point).max_abs() <= SEARCH.tolerance);
        }
    }

    #[cfg(feature = "fixed")]
    #[test]
    fn fixed_point_finds_the_sphere() {
        use crate::fixed_point::Q16;
        fn ball16(u: Q16, v: Q16) -> Vec3<Q16> {
            let p = ball(u.to_f64(), v.to_f64());
            p.map(|x| Q16::from_f64(x).unwrap_or(Q16::INVALID))
        }
        let q = |x: f64| Q16::from_f64(x).unwrap();
        let search = Subdivision {
            levels: 10,
            boxes: 2000,
            newton: 12,
            tolerance: q(1.5e-4),
        };
        let angles = [
            Interval::new(q(0.0), q(PI)),
            Interval::new(q(0.0), q(2.0 * PI)),
        ];
        let ball = Parametric::new(ball16, angles, [q(1.0), q(1.0)], search, q(1e-3));
        let ray = Ray::new(
            Vec3::new(q(0.0), q(0.6), q(-5.0)),
            Vec3::new(q(0.0), q(0.0), q(1.0)),
        );
        let hit = ball.closest_hit(&ray, Interval::FORWARD).unwrap();
        assert!(ball.any_hit(&ray, Interval::FORWARD));
        assert!((hit.t.to_f64() - 4.2).abs() < 2e-4, "{}", hit.t);
        assert!(hit.front_face && hit.normal.z.to_f64() < -0.79);
    }
}
