//! Ray–triangle intersection: one triangle type, five tests.
//!
//! | test | source | per-triangle data | notes |
//! |------|--------|-------------------|-------|
//! | [`Cramer`] | [the lecture](crate#the-lecture)'s 3×3 solve | vertices | `t` first, then `α`, then `β`; **the default** |
//! | [`MollerTrumbore`] | Möller and Trumbore 1997 | vertices | `u`, then `v`, then `t` |
//! | [`Projection`] | Badouel 1990, the lecture's first method | vertices | divides before its edge tests |
//! | [`PreparedTriangle`] | the lecture's edge normals; Havel and Herout 2010 | 52 bytes (f32), `const` | no cross products per query |
//! | [`Watertight`] | Woop, Benthin and Wald 2013 | vertices, plus a [`WatertightRay`] per ray | no ray slips between triangles that share an edge |
//!
//! # Choosing a test
//!
//! The figures live in one place each, written from the tests, benches and reports that
//! measure them: each test's error bound is its [`Measured`](crate::Measured) implementation;
//! the README's tables give the differential tests' widest errors, the leaks through closed
//! meshes (`.ci/leak-table`), host times against parry3d (`benches/compare/RESULTS.md`), and
//! executed instructions and flash on the Cortex-M0 and M4F (`.ci/count-instructions`,
//! `.ci/size-report`). In short:
//!
//! | test | leaks through shared edges (floats) | `t` error | cost |
//! |------|-------------------------------------|-----------|------|
//! | Cramer | yes | accurate (the normal is shared by numerator and determinant) | no division on a miss |
//! | MollerTrumbore | yes | an order of magnitude above Cramer's on slivers | rejects an edge miss soonest |
//! | Projection | yes | accurate | divides before its edge tests |
//! | PreparedTriangle | yes | accurate | no cross product per query: the fewest instructions on the Cortex-M0 and in fixed point, not on an FPU; 52 bytes per triangle |
//! | Watertight | **none** (and each crossing is claimed once) | accurate | the most per miss; one division per ray with a [`WatertightRay`] |
//!
//! In fixed point every test decides on exact integers and none leaks.
//!
//! [`DefaultTest`] is [`Cramer`]: about the hit cost of Möller–Trumbore, with the accurate `t`
//! of the tests that share the plane normal between numerator and determinant (compare their
//! [`Measured`](crate::Measured) bounds), and no division on a miss; Möller–Trumbore rejects an
//! edge miss a little sooner. Leaks only matter where triangles share edges: a
//! mesh wants [`Watertight`] with one [`WatertightRay`] per ray, which no other test matches for
//! leaks or hit/miss accuracy but which costs more per miss, and one division per ray.
//! Firmware without an FPU that can spend 52 bytes of flash per triangle executes the fewest
//! instructions with [`PreparedTriangle`] (the README's counts); with an FPU, Cramer's are fewer.
//! One ray against many triangles on a desktop CPU: [`TriangleBatch`].
//!
//! Every test answers the same question with the same conventions, so they can be swapped
//! freely:
//!
//! - **Winding.** The front face is the one from which `v0, v1, v2` run counter-clockwise; the
//!   geometric normal is `(v1 − v0) × (v2 − v0)`, normalised.
//! - **Culling.** With [`Culling::Back`], a ray that reaches the back face misses.
//! - **Edges.** A hit exactly on an edge or a vertex counts (the barycentric tests are `≥ 0`).
//! - **Degenerate triangles.** A triangle whose edge cross product is zero (collinear or
//!   coincident vertices) or not finite is never hit, whatever a test's determinant rounds to.
//! - **No absolute epsilon.** Each test compares its numerators against its determinant. A
//!   determinant below [`MIN_POSITIVE`](crate::Exact::MIN_POSITIVE), where a float has lost
//!   its precision, is a miss: a ray parallel to the triangle, or a product that underflowed.
//! - **Any scale (floats).** A candidate whose determinant, `t` numerator or weight numerator
//!   is below `2²⁴·MIN_POSITIVE` ([`Scalar::value_resolved`]: a product inside it may have
//!   lost its digits to underflow; exact zeros, a ray through an edge or from the plane, are
//!   among them) is solved again translated to the ray's origin and scaled by powers of two,
//!   exactly, to a largest length and direction component of about one (rare; the prepared
//!   test, which keeps no vertices, checks its dot products instead and misses where they
//!   lost digits). A `t` that underflows to a subnormal or zero with a non-zero numerator is a
//!   miss. So a triangle of size `1e-20` is hit like one of size `1`, and no hit is ever
//!   reported from digits lost to underflow: `tests/extreme.rs` (10⁶ `f32` cases across the
//!   whole exponent range, 10⁶ `f64` cases scaled across it) finds no wrong hit.
//! - **Division on hits only.** The tests reject on numerators compared with `det·t_min`,
//!   `det·t_max` and `det`; the one division (`1/det`) is paid only by a hit.
//! - **Re-asking agrees.** A hit at `T` is a hit on every interval that contains `T`, `[T, T]`
//!   included. Floats widen the interval test on numerators by four units in the last place
//!   and decide on the rounded `t` they report; fixed point decides exactly whether the
//!   quotient, rounded to the nearest step as it is reported (ties away from zero), lies in
//!   the interval: its band at the interval's ends is half a step of `t`.
//!
//! # Domain
//!
//! Floats, for the numerator tests ([`Cramer`], [`MollerTrumbore`], [`Projection`]): the edges
//! `e1`, `e2` and `s = O − v0` finite; their cross products `n = e1 × e2`, `D × e2`, `s × e1`
//! and the triple products `n·D`, `n·s`, `s·(D × e2)`, `D·(s × e1)` finite, with each of
//! their products zero or normal (a product that lost digits to underflow inside a value that
//! did not, e.g. a subnormal cross product times a huge direction, is outside); the
//! determinant `n·D` normal; a root normal or zero with finite `t·D` and point. The watertight
//! and prepared tests state their own. `tests/extreme.rs` finds no wrong hit and no wrong miss
//! inside these domains (10⁶ `f32` cases across the exponent range, 10⁶ `f64` scaled across
//! it; its predicates keep a factor of two from `MIN_POSITIVE` and sixteen from `MAX`). Fixed
//! point: vertices, origin and direction within [`Scalar::DOMAIN`], for every test.
//!
//! [`Triangle`] implements [`Shape`] with [`DefaultTest`]; `closest_hit_with` and
//! `any_hit_with` pick a test by type. [`PreparedTriangle`] is its own [`Shape`].

pub mod batch;
pub(crate) mod common;
pub mod cramer;
pub mod moller_trumbore;
pub mod prepared;
pub mod projection;
pub mod watertight;

pub use batch::{RayBatch, TriangleBatch};
pub use common::{Culling, Triangle};
pub use cramer::Cramer;
pub use moller_trumbore::MollerTrumbore;
pub use prepared::PreparedTriangle;
pub use projection::Projection;
pub use watertight::{Watertight, WatertightRay};

use crate::aabb::Aabb;
use crate::error::{InputError, vec_in_domain};
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::shape::Shape;
use crate::vec3::Vec3;

/// The test [`Triangle`]'s [`Shape`] implementation uses; see *Choosing a test* above.
pub type DefaultTest = Cramer;

impl<S> Triangle<S> {
    /// A triangle hit from both sides.
    ///
    /// ```
    /// use isect::triangle::{Culling, Triangle};
    /// use isect::Vec3;
    ///
    /// static TRI: Triangle<f32> = Triangle::new(Vec3::ZERO, Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// assert_eq!(TRI.culling, Culling::Off);
    /// ```
    #[inline]
    pub const fn new(v0: Vec3<S>, v1: Vec3<S>, v2: Vec3<S>) -> Self {
        Self {
            v0,
            v1,
            v2,
            culling: Culling::Off,
        }
    }
}

impl<S: Copy> Triangle<S> {
    /// The same triangle with another culling mode.
    ///
    /// ```
    /// use isect::triangle::{Culling, Triangle};
    /// use isect::Vec3;
    ///
    /// let tri = Triangle::new(Vec3::ZERO, Vec3::new(1.0f32, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// assert_eq!(tri.with_culling(Culling::Back).culling, Culling::Back);
    /// ```
    #[inline]
    #[must_use]
    pub const fn with_culling(self, culling: Culling) -> Self {
        Self { culling, ..self }
    }
}

impl<S: Scalar> Triangle<S> {
    /// The triangle, checked: finite vertices within [`Scalar::DOMAIN`], edges that are
    /// representable, not collinear.
    ///
    /// ```
    /// use isect::triangle::Triangle;
    /// use isect::{InputError, Vec3};
    ///
    /// let a = Vec3::new(1.0f32, 1.0, 1.0);
    /// assert_eq!(Triangle::try_new(Vec3::ZERO, a, a * 2.0), Err(InputError::Degenerate));
    /// assert!(Triangle::try_new(Vec3::ZERO, a, Vec3::new(0.0, 1.0, 0.0)).is_ok());
    /// // Any size whose edges are representable: 1e-23 and 3e19 (whose edges' squares would
    /// // underflow or overflow) too; ±3e38, whose edges overflow, is outside the domain.
    /// let (x, y) = (Vec3::new(1.0f32, 0.0, 0.0), Vec3::new(0.0f32, 1.0, 0.0));
    /// assert!(Triangle::try_new(Vec3::ZERO, x * 1e-23, y * 1e-23).is_ok());
    /// assert!(Triangle::try_new(Vec3::ZERO, x * 3e19, y * 3e19).is_ok());
    /// assert_eq!(Triangle::try_new(x * -3e38, x * 3e38, y), Err(InputError::OutOfDomain));
    /// ```
    pub fn try_new(v0: Vec3<S>, v1: Vec3<S>, v2: Vec3<S>) -> Result<Self, InputError> {
        let (v0, v1, v2) = (vec_in_domain(v0)?, vec_in_domain(v1)?, vec_in_domain(v2)?);
        let collinear = if S::EXACT_HITS {
            let e0 = v0.exact();
            (v1.exact() - e0).cross(v2.exact() - e0) == Vec3::ZERO
        } else {
            // Floats: edges that overflow cannot be formed; the cross product of edges
            // scaled by a power of two (exactly) to a largest component near one neither
            // underflows for a tiny triangle nor overflows for a huge one.
            let (e1, e2) = (v1 - v0, v2 - v0);
            if !(e1.is_finite() && e2.is_finite()) {
                return Err(InputError::OutOfDomain);
            }
            let k = S::unit_exponent(&[e1.x, e1.y, e1.z, e2.x, e2.y, e2.z]);
            let scaled = |e: Vec3<S>| e.map(|x| x.scale_pow2(k)).exact();
            scaled(e1).cross(scaled(e2)) == Vec3::ZERO
        };
        if collinear {
            return Err(InputError::Degenerate);
        }
        Ok(Self::new(v0, v1, v2))
    }

    /// The closest hit in `interval`, found with the test `M`.
    ///
    /// ```
    /// use isect::triangle::Triangle;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// use isect::triangle::Watertight;
    ///
    /// let hit = tri.closest_hit_with::<Watertight>(&down, Interval::FORWARD).unwrap();
    /// assert_eq!(hit.barycentric, Some([0.5, 0.25, 0.25]));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn closest_hit_with<M: TriangleTest>(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<Hit<S>> {
        self.candidate_with::<M>(ray, interval)?.into_hit(ray)
    }

    /// Whether any hit lies in `interval`, found with the test `M`.
    ///
    /// ```
    /// use isect::triangle::Triangle;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// use isect::triangle::MollerTrumbore;
    ///
    /// assert!(tri.any_hit_with::<MollerTrumbore>(&down, Interval::FORWARD));
    /// assert!(!tri.any_hit_with::<MollerTrumbore>(&down, Interval::new(2.0, 3.0)));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn any_hit_with<M: TriangleTest>(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.candidate_with::<M>(ray, interval).is_some()
    }

    /// The test `M`'s candidate, solved again at a safe scale where it needs to be.
    #[inline(always)]
    fn candidate_with<M: TriangleTest>(
        &self,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<common::Candidate<S>> {
        let fast = M::solve(self, ray, interval);
        common::solve_resolved(self, ray, interval, fast, M::solve)
    }
}

impl<S: Scalar> Shape<S> for Triangle<S> {
    /// The box of the three vertices.
    #[inline]
    fn bounding_box(&self) -> Aabb<S> {
        Aabb::from_points(&[self.v0, self.v1, self.v2])
    }

    #[inline]
    fn closest_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<Hit<S>> {
        self.closest_hit_with::<DefaultTest>(ray, interval)
    }

    #[inline]
    fn any_hit(&self, ray: &Ray<S>, interval: Interval<S>) -> bool {
        self.any_hit_with::<DefaultTest>(ray, interval)
    }
}

/// A ray–triangle test on a [`Triangle`]: [`MollerTrumbore`], [`Cramer`], [`Projection`] or
/// [`Watertight`].
///
/// Sealed: the tests are the crate's, so each is covered by its differential tests.
///
/// ```
/// use isect::triangle::Triangle;
/// use isect::{Interval, Ray, Vec3};
///
/// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// use isect::triangle::{Cramer, MollerTrumbore, Projection, TriangleTest, Watertight};
///
/// fn t_by<M: TriangleTest>(tri: &Triangle<f32>, ray: &Ray<f32>) -> Option<f32> {
///     tri.closest_hit_with::<M>(ray, Interval::FORWARD).map(|h| h.t)
/// }
/// assert_eq!(t_by::<Cramer>(&tri, &down), Some(1.0));
/// assert_eq!(t_by::<MollerTrumbore>(&tri, &down), t_by::<Watertight>(&tri, &down));
/// assert_eq!(t_by::<Projection>(&tri, &down), Some(1.0));
/// ```
pub trait TriangleTest: common::Solve {}

impl<M: common::Solve> TriangleTest for M {}

#[cfg(all(test, feature = "libm"))] // the tests compare with floats
mod tests {
    use super::*;
    use crate::testing::{consistent, poisoned};

    #[test]
    fn bounding_boxes_are_the_vertices_boxes() {
        let t = Triangle::new(
            Vec3::new(1.0, -2.0, 0.5),
            Vec3::new(-1.0, 0.0, 0.0),
            Vec3::new(0.0, 3.0, -4.0),
        );
        let b = t.bounding_box();
        assert_eq!(
            (b.min, b.max),
            (Vec3::new(-1.0, -2.0, -4.0), Vec3::new(1.0, 3.0, 0.5))
        );
        let vertices = [t.v0, t.v1, t.v2, Vec3::new(9.0, 9.0, 9.0)];
        // The fourth vertex is used by no triangle.
        let mesh = crate::scene::Mesh::try_new(&vertices, &[[0, 1, 2]]).unwrap();
        assert_eq!(mesh.bounding_box(), b);
        let empty = crate::scene::Mesh::<f64>::try_new(&[], &[]).unwrap();
        assert!(empty.bounding_box().is_empty());
    }

    fn unit_triangle() -> Triangle<f64> {
        Triangle::new(
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        )
    }

    fn by<M: TriangleTest>(
        tri: &Triangle<f64>,
        ray: &Ray<f64>,
        i: Interval<f64>,
    ) -> Option<Hit<f64>> {
        consistent(
            tri.closest_hit_with::<M>(ray, i),
            tri.any_hit_with::<M>(ray, i),
            i,
        )
    }

    /// Asserts that the tests with a cubic determinant miss where the watertight and the
    /// prepared test, whose determinants are of lower degree, still hit and agree; returns the
    /// watertight hit.
    fn only_low_degree_tests_hit(
        tri: &Triangle<f64>,
        ray: &Ray<f64>,
        i: Interval<f64>,
    ) -> Hit<f64> {
        assert_eq!(by::<MollerTrumbore>(tri, ray, i), None);
        assert_eq!(by::<Cramer>(tri, ray, i), None);
        assert_eq!(by::<Projection>(tri, ray, i), None);
        let prepared = PreparedTriangle::from(*tri);
        let p = consistent(prepared.closest_hit(ray, i), prepared.any_hit(ray, i), i);
        let p = p.expect("the prepared test hits");
        let w = by::<Watertight>(tri, ray, i).expect("the watertight test hits");
        assert!((p.t - w.t).abs() <= 1e-15 * w.t.abs());
        let (pw, ww) = (p.barycentric.unwrap(), w.barycentric.unwrap());
        assert!(
            pw.iter().zip(ww).all(|(a, b)| (a - b).abs() < 1e-15),
            "{pw:?} {ww:?}"
        );
        w
    }

    /// Every test must give `expected`, each consistently (see [`consistent`]).
    fn check(tri: &Triangle<f64>, ray: &Ray<f64>, interval: Interval<f64>, expected: bool) {
        let prepared = PreparedTriangle::from(*tri);
        let answers = [
            ("moller_trumbore", by::<MollerTrumbore>(tri, ray, interval)),
            ("cramer", by::<Cramer>(tri, ray, interval)),
            ("projection", by::<Projection>(tri, ray, interval)),
            ("watertight", by::<Watertight>(tri, ray, interval)),
            (
                "prepared",
                consistent(
                    prepared.closest_hit(ray, interval),
                    prepared.any_hit(ray, interval),
                    interval,
                ),
            ),
        ];
        for (name, hit) in answers {
            assert_eq!(
                hit.is_some(),
                expected,
                "{name}: {tri:?} {ray:?} {interval:?}"
            );
            assert!(hit.iter().all(|h| h.barycentric.is_some()));
        }
    }

    fn down_at(x: f64, y: f64) -> Ray<f64> {
        Ray::new(Vec3::new(x, y, 1.0), Vec3::new(0.0, 0.0, -1.0))
    }

    #[test]
    fn edges_and_vertices_count() {
        let tri = unit_triangle();
        let prepared = PreparedTriangle::from(tri);
        for (x, y) in [
            (0.0, 0.0),
            (1.0, 0.0),
            (0.0, 1.0),
            (0.5, 0.0),
            (0.0, 0.5),
            (0.5, 0.5),
        ] {
            // The watertight test gives a boundary point to one triangle of those that share
            // it (`watertight_claims_each_point_once`); the other tests to all of them.
            let ray = down_at(x, y);
            let i = Interval::FORWARD;
            assert!(by::<MollerTrumbore>(&tri, &ray, i).is_some(), "{x} {y}");
            assert!(by::<Cramer>(&tri, &ray, i).is_some(), "{x} {y}");
            assert!(by::<Projection>(&tri, &ray, i).is_some(), "{x} {y}");
            assert!(prepared.any_hit(&ray, i), "{x} {y}");
        }
        for (x, y) in [(-1e-12, 0.5), (0.5, -1e-12), (0.5, 0.5 + 1e-12), (1.5, 0.0)] {
            check(&tri, &down_at(x, y), Interval::FORWARD, false);
        }
    }

    /// A hexagon of six triangles around the origin, crossed by rays in four directions at
    /// its centre and on its spokes: the watertight test gives every such point to exactly one
    /// triangle, whichever way the ray runs and however the triangles are wound.
    fn claims_each_point_once<S: Scalar>(name: &str, unit: f64) {
        let at = |x: f64, y: f64, z: f64| {
            Vec3::new(
                S::from_f64(x * unit),
                S::from_f64(y * unit),
                S::from_f64(z * unit),
            )
        };
        const SPOKES: [[f64; 2]; 6] = [
            [2.0, 0.0],
            [1.0, 2.0],
            [-1.0, 2.0],
            [-2.0, 0.0],
            [-1.0, -2.0],
            [1.0, -2.0],
        ];
        let rim = SPOKES.map(|[x, y]| at(x, y, 0.0));
        let centre = at(0.0, 0.0, 0.0);
        for reversed in [false, true] {
            let fan: [Triangle<S>; 6] = core::array::from_fn(|k| {
                let (a, b) = (rim[k], rim[(k + 1) % 6]);
                if reversed {
                    Triangle::new(centre, b, a)
                } else {
                    Triangle::new(centre, a, b)
                }
            });
            // The centre, then a point in the middle of each spoke and one a quarter along it.
            let points: [(f64, f64); 13] = core::array::from_fn(|k| {
                let [x, y] = SPOKES[k / 2 % 6];
                match k {
                    12 => (0.0, 0.0),
                    _ if k % 2 == 0 => (x / 2.0, y / 2.0),
                    _ => (x / 4.0, y / 4.0),
                }
            });
            for (x, y) in points {
                for (dx, dy, dz) in [
                    (0.0, 0.0, -1.0),
                    (0.0, 0.0, 1.0),
                    (0.25, -0.5, -1.0),
                    (-1.0, 0.5, 0.25),
                ] {
                    let target = at(x, y, 0.0);
                    let direction = at(dx, dy, dz);
                    let ray = Ray::new(target - direction, direction);
                    let prepared = crate::triangle::WatertightRay::try_new(&ray).unwrap();
                    let claims = fan
                        .iter()
                        .filter(|tri| prepared.any_hit(tri, Interval::FORWARD))
                        .count();
                    assert_eq!(
                        claims, 1,
                        "{name} ({x}, {y}) along ({dx}, {dy}, {dz}), reversed {reversed}"
                    );
                }
            }
        }
    }

    #[test]
    fn watertight_claims_each_point_once() {
        claims_each_point_once::<f32>("f32", 1.0);
        claims_each_point_once::<f64>("f64", 1e-3);
        #[cfg(feature = "fixed")]
        {
            claims_each_point_once::<crate::fixed_point::Q16>("Q16", 1.0);
            claims_each_point_once::<crate::fixed_point::Q24>("Q24", 16.0);
        }
    }

    #[test]
    fn interval_ends_are_inclusive() {
        let tri = unit_triangle();
        let ray = down_at(0.25, 0.25);
        check(&tri, &ray, Interval::new(1.0, 1.0), true);
        check(&tri, &ray, Interval::new(0.0, 1.0 - 1e-12), false);
        check(&tri, &ray, Interval::new(1.0 + 1e-12, 5.0), false);
        check(&tri, &ray, Interval::new(2.0, 0.0), false);
        check(&tri, &ray, Interval::new(f64::NAN, 5.0), false);
        check(&tri, &ray, Interval::new(0.0, f64::NAN), false);
        // Behind the origin only with a negative t_min.
        let away = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, 1.0));
        check(&tri, &away, Interval::FORWARD, false);
        check(&tri, &away, Interval::new(-2.0, 0.0), true);
    }

    #[test]
    fn parallel_and_in_plane_rays_miss() {
        let tri = unit_triangle();
        let along = Ray::new(Vec3::new(-1.0, 0.25, 0.0), Vec3::new(1.0, 0.0, 0.0));
        check(&tri, &along, Interval::FORWARD, false);
        let above = Ray::new(Vec3::new(-1.0, 0.25, 1.0), Vec3::new(1.0, 0.0, 0.0));
        check(&tri, &above, Interval::FORWARD, false);
    }

    #[test]
    fn degenerate_triangles_miss() {
        let p = Vec3::new(0.25, 0.25, 0.0);
        let ray = down_at(0.25, 0.25);
        let collinear = Triangle::new(Vec3::ZERO, Vec3::new(1.0, 1.0, 0.0), p);
        let coincident = Triangle::new(p, p, p);
        let two_equal = Triangle::new(Vec3::ZERO, Vec3::new(1.0, 0.0, 0.0), Vec3::ZERO);
        for tri in [collinear, coincident, two_equal] {
            check(&tri, &ray, Interval::FORWARD, false);
        }
        // Exactly collinear in 3D (power-of-two multiples), with rounding in the determinant.
        let a = Vec3::new(0.1, 0.2, 0.3);
        let skew = Triangle::new(Vec3::ZERO, a, a * 4.0);
        for d in [Vec3::new(0.3, -0.7, 0.11), Vec3::new(-1.0, 2.0, -3.5)] {
            let ray = Ray::new(a * 2.0 - d, d);
            check(&skew, &ray, Interval::FORWARD, false);
        }
    }

    #[test]
    fn tiny_and_huge_triangles_hit() {
        // The determinant is cubic in the scale: f64 keeps it normal from 1e-102 to 1e102.
        for scale in [1e-100, 1e-20, 1e-6, 1.0, 1e6, 1e20, 1e100] {
            let s = |v: Vec3<f64>| v * scale;
            let tri = Triangle::new(
                s(Vec3::new(0.0, 0.0, 0.0)),
                s(Vec3::new(1.0, 0.0, 0.0)),
                s(Vec3::new(0.0, 1.0, 0.0)),
            );
            let ray = Ray::new(s(Vec3::new(0.25, 0.25, 1.0)), s(Vec3::new(0.0, 0.0, -1.0)));
            check(&tri, &ray, Interval::FORWARD, true);
            let hit = tri.closest_hit(&ray, Interval::FORWARD).unwrap();
            assert!((hit.t - 1.0).abs() < 1e-15, "{scale}: {}", hit.t);
        }
    }

    #[test]
    fn culling_drops_only_back_faces() {
        let tri = unit_triangle().with_culling(Culling::Back);
        check(&tri, &down_at(0.25, 0.25), Interval::FORWARD, true);
        let up = Ray::new(Vec3::new(0.25, 0.25, -1.0), Vec3::new(0.0, 0.0, 1.0));
        check(&tri, &up, Interval::FORWARD, false);
        let hit = unit_triangle().closest_hit(&up, Interval::FORWARD).unwrap();
        assert!(!hit.front_face);
        assert_eq!(hit.normal, Vec3::new(0.0, 0.0, 1.0));
    }

    #[test]
    fn bad_input_misses() {
        let tri = unit_triangle();
        let good = down_at(0.25, 0.25);
        let wide = Interval::new(-f64::INFINITY, f64::INFINITY);
        for o in poisoned(good.origin) {
            check(&tri, &Ray::new(o, good.direction), wide, false);
        }
        for d in poisoned(good.direction) {
            check(&tri, &Ray::new(good.origin, d), wide, false);
        }
        for bad in poisoned(tri.v0) {
            check(&Triangle::new(bad, tri.v1, tri.v2), &good, wide, false);
            check(&Triangle::new(tri.v0, bad, tri.v2), &good, wide, false);
            check(&Triangle::new(tri.v0, tri.v1, bad), &good, wide, false);
        }
        check(
            &tri,
            &Ray::new(good.origin, Vec3::ZERO),
            Interval::FORWARD,
            false,
        );
        // A determinant that overflows is a documented miss. Without that rule this ray, with
        // det = ∞ and u = ∞, passed the edge tests and came out at t = 0 with weights [0, 1, 0].
        // The watertight and prepared tests form no such product and find the true hit.
        let double = Triangle::new(tri.v0, tri.v1 * 2.0, tri.v2 * 2.0);
        // (From z = 4, so that t stays above MIN_POSITIVE: a quotient that underflows to a
        // subnormal has lost digits, and every test misses it.)
        let ray = Ray::new(
            Vec3::new(0.5, 0.5, 4.0),
            Vec3::new(0.0, 0.0, -f64::MAX / 2.0),
        );
        let hit = only_low_degree_tests_hit(&double, &ray, Interval::new(-1.0, 1.0));
        assert_eq!(hit.barycentric, Some([0.5, 0.25, 0.25]));
        assert!(hit.t > 0.0 && hit.t < 1e-307);
        // A determinant below MIN_POSITIVE is a documented miss; the watertight and prepared
        // tests' determinants are of lower degree and still normal.
        let tiny = Triangle::new(tri.v0 * 1e-110, tri.v1 * 1e-110, tri.v2 * 1e-110);
        let ray = Ray::new(good.origin * 1e-110, good.direction * 1e-110);
        let hit = only_low_degree_tests_hit(&tiny, &ray, Interval::FORWARD);
        assert_eq!((hit.t, hit.barycentric), (1.0, Some([0.5, 0.25, 0.25])));
        let short = Ray::new(good.origin, Vec3::new(0.0, 0.0, -1e-310));
        check(&tri, &short, Interval::FORWARD, false);
    }

    /// Mesh and batch searches keep only their closest candidate's full hit: the same hit and
    /// index as a scan of whole hits that keeps the first closest, in every type.
    fn searches_match_a_scan_of_full_hits<S: Scalar>() {
        use crate::scene::Mesh;
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let s = S::from_f64;
        let mut hits = 0;
        for _ in 0..400 {
            // Eight triangles crossing one another near the origin, sharing edges.
            let vertices: [Vec3<S>; 12] =
                core::array::from_fn(|_| Vec3::new(s(4.0 * next()), s(4.0 * next()), s(next())));
            // The last repeats the first: a tie whenever that one is the closest.
            let indices: [[u16; 3]; 8] =
                core::array::from_fn(|k| [k as u16 % 7, k as u16 % 7 + 1, (k as u16 % 7 + 4) % 12]);
            let mesh = Mesh::try_new(&vertices, &indices).unwrap();
            let mut batch: TriangleBatch<S, 8> = TriangleBatch::new();
            for k in 0..8 {
                assert!(batch.push(mesh.triangle(k).unwrap()).is_ok());
            }
            let origin = Vec3::new(s(2.0 * next()), s(2.0 * next()), s(3.0));
            let ray = Ray::new(origin, Vec3::new(s(next()), s(next()), s(-1.0)));
            let interval = Interval::new(s(0.5 + next()), s(6.0));
            let first_closest = |hits: &mut dyn Iterator<Item = Option<Hit<S>>>| {
                let mut best: Option<(Hit<S>, usize)> = None;
                for (k, hit) in hits.enumerate() {
                    if let Some(hit) = hit {
                        if best.is_none_or(|(b, _)| hit.t < b.t) {
                            best = Some((hit, k));
                        }
                    }
                }
                best
            };
            let prepared = WatertightRay::try_new(&ray).unwrap();
            let scan = first_closest(
                &mut (0..8).map(|k| prepared.closest_hit(&mesh.triangle(k).unwrap(), interval)),
            );
            hits += usize::from(scan.is_some());
            assert_eq!(mesh.closest_hit_indexed(&ray, interval), scan);
            let scan = first_closest(&mut (0..8).map(|k| {
                batch
                    .get(k)
                    .unwrap()
                    .closest_hit_with::<Cramer>(&ray, interval)
            }));
            assert_eq!(batch.closest_hit_indexed(&ray, interval), scan);
        }
        assert!(hits > 150, "{hits} of 400 rays hit");
    }

    #[test]
    fn searches_keep_the_first_closest_full_hit() {
        searches_match_a_scan_of_full_hits::<f32>();
        searches_match_a_scan_of_full_hits::<f64>();
        #[cfg(feature = "fixed")]
        {
            searches_match_a_scan_of_full_hits::<crate::fixed_point::Q16>();
            searches_match_a_scan_of_full_hits::<crate::fixed_point::Q24>();
        }
    }
}
