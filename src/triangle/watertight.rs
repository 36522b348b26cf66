//! Watertight ray–triangle intersection.
//!
//! # Method
//!
//! S. Woop, C. Benthin and I. Wald, "Watertight Ray/Triangle Intersection", *Journal of
//! Computer Graphics Techniques* 2(1), 2013. Once per ray, the dominant axis `kz` of the
//! direction is found and the other two, `kx` and `ky`, are ordered (swapped when `D[kz] < 0`)
//! so that the winding is preserved; the shear `Sx = D[kx]/D[kz]`, `Sy = D[ky]/D[kz]`,
//! `Sz = 1/D[kz]` maps the ray to the `+z` axis through the origin. Per triangle, the vertices
//! relative to the origin are sheared into 2D and three edge functions are computed,
//! `U = Cx·By − Cy·Bx`, `V = Ax·Cy − Ay·Cx`, `W = Bx·Ay − By·Ax`: twice the signed areas that
//! are the barycentric weights of `v0`, `v1`, `v2` scaled by `det = U + V + W`.
//!
//! Two triangles that share an edge compute that edge's function from the same two sheared
//! vertices, with the operands swapped, and IEEE arithmetic makes `x·y − z·w` exactly
//! `−(z·w − x·y)`: a ray cannot slip between them. When an edge function is exactly zero
//! the paper recomputes all three more precisely (in double precision for floats); here
//! [`Arithmetic::difference_of_products`] does that in every type, so a ray through a shared
//! vertex or along an edge is decided by the exact sign wherever it is representable.
//!
//! **Ties.** A ray exactly through an edge or a vertex makes an edge function exactly zero, and
//! a closed test would give the crossing to every triangle there. The test breaks the tie as if
//! the ray's origin had moved by an infinitesimal `δ = (ε, ε², ε³)` (in the sheared frame for
//! floats, in world space for fixed point): a zero edge function `d·(p × q)` takes the sign of
//! `δ·((p − q) × d)`, the first non-zero component of `(p − q) × d`, which the triangle across
//! the edge sees with the opposite sign. Of two triangles a ray crosses between, exactly one
//! takes the crossing, and of the triangles around a vertex exactly one takes it, the
//! half-open rule of rasterisers' top-left convention applied to the exact signs. The exception
//! is a ray that only touches the surface (a silhouette edge or vertex), which both or none of
//! the triangles there take: an even number, as a crossing count needs.
//!
//! The interval test compares `T = U·Az + V·Bz + W·Cz` with `det·t_min` and `det·t_max`; the one
//! division per triangle is paid only by a hit. The per-ray part costs one division and lives
//! in [`WatertightRay`], which a scene can build once and reuse for every triangle.
//!
//! # Exit order
//!
//! Per ray ([`WatertightRay::try_new`]): a zero or non-finite direction is a miss for every
//! triangle. Per triangle:
//! 1. The edge functions have mixed signs (the ray passes outside an edge): miss. One is zero
//!    and its tie is broken towards the other sign (cold path): miss.
//! 2. `|det|` below `MIN_POSITIVE` or not finite (parallel ray, degenerate triangle), or
//!    negative under [`Culling::Back`](super::Culling::Back): miss.
//! 3. `T` outside `[det·t_min, det·t_max]`: miss.
//! 4. Shared acceptance, one division.
//!
//! # Error bound
//!
//! Measured by `tests/triangle.rs` on the same 700,000 cases per type as the other tests, in
//! the relative units of [`ErrorBound`](crate::ErrorBound):
//!
//! | type | band | t | normal | weights |
//! |------|------|---|--------|---------|
//! | f32 | 16ε | 10ε | 2ε | 4ε |
//! | f64 | 16ε | 160ε | 2ε | 4ε |
//!
//! These are the bounds the tests hold the kernel to (its [`Measured`](crate::Measured)
//! implementation, below); the widest errors measured in `f32` and `f64` are in the README's
//! accuracy table, which `.ci/accuracy-table` writes from this test's output.
//!
//! Its hit/miss decisions are the most accurate of the five tests; its `t` on slivers, like
//! Möller–Trumbore's, takes numerator and determinant from different sums.
//! The leak test in `tests/leaks.rs` finds no ray that passes between the triangles of a
//! closed mesh.
//!
//! # Fixed point
//!
//! Exactly, the sheared edge functions are triple products of the vertices relative to the
//! origin divided by `|D[kz]|`: `U·|D[kz]| = D·(C × B)`, and likewise `V` and `W`. Fixed point
//! computes those triple products (two cross products, degree three, in the integers of
//! [`fixed_point`](crate::fixed_point)), and `T` as `n·(O − v0)`, so there is no per-ray
//! division and every sign the test decides on is exact: it agrees with the exact answer
//! everywhere in the domain, as Cramer's test does, and costs about as much. `t` is rounded
//! once, to half a step.
//!
//! # Domain
//!
//! Floats: the vertices relative to the origin, `Sz = 1/D[kz]` and the sheared coordinates
//! finite with each of their products zero or normal (no digit lost to underflow), likewise
//! the edge functions `U`, `V`, `W` and the terms of `T = U·Az + V·Bz + W·Cz`;
//! `det = U + V + W` normal; the edge cross product `e1 × e2` finite; a root normal or zero with
//! finite `t·D` and point. The edge functions are quadratic in lengths measured in the ray's
//! sheared frame, so the test works where the other tests' cubic determinants underflow or
//! overflow, but `T` carries `1/D[kz]`. `tests/extreme.rs` finds no wrong hit and no wrong
//! miss inside this domain (10⁶ `f32` cases across the exponent range, 10⁶ `f64` scaled
//! across it; a factor of two from `MIN_POSITIVE` and sixteen from `MAX`). In fixed point:
//! vertices, origin and direction within [`Scalar::DOMAIN`].

use super::common::Triangle;
use super::common::{Candidate, Solve, accept, admitted, closest_of, orient, solve_resolved};
use crate::error::InputError;
use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
#[cfg(feature = "libm")]
use crate::scalar::Arithmetic;
use crate::scalar::{Exact, Scalar};
#[cfg(feature = "libm")]
use crate::vec3::Axis;
use crate::vec3::Vec3;
use core::ops::Mul;

/// Woop, Benthin and Wald's watertight test (2013), with the per-ray work redone per query.
///
/// To test one ray against many triangles, build a [`WatertightRay`] once instead.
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
/// assert_eq!(hit.t, 1.0);
/// assert!(!tri.any_hit_with::<Watertight>(&down, Interval::new(0.0, 0.5)));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Watertight;

// The measured error bounds ([`Measured`](crate::Measured)): `[band, t, normal, weights]` in
// units of the type's ε or step.
crate::bound::measured!(test Watertight, "watertight",
    f32: [16.0, 10.0, 2.0, 4.0], f64: [16.0, 160.0, 2.0, 4.0], Q16: [1.0, 1.0, 2.0, 2.0], Q24: [1.0, 1.0, 2.0, 2.0]);

/// A ray prepared for the watertight test: its origin and direction, and the per-ray part of the
/// test in the scalar type's form ([`Scalar::Shear`]).
///
/// ```
/// use isect::triangle::{Triangle, WatertightRay};
/// use isect::{Interval, Ray, Vec3};
///
/// let ray = Ray::new(Vec3::new(0.25f32, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
/// let prepared = WatertightRay::try_new(&ray).unwrap();
/// let tri = Triangle::new(Vec3::ZERO, Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// let hit = prepared.closest_hit(&tri, Interval::FORWARD).unwrap();
/// assert_eq!((hit.t, hit.barycentric), (1.0, Some([0.5, 0.25, 0.25])));
///
/// // A zero direction cannot be prepared: it hits nothing.
/// assert!(WatertightRay::try_new(&Ray::new(Vec3::ZERO, Vec3::<f32>::ZERO)).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WatertightRay<S: Scalar> {
    ray: Ray<S>,
    shear: S::Shear,
}

impl<S: Scalar> WatertightRay<S> {
    /// Prepares `ray`; `Err` if its direction is zero or not finite, which no triangle hits.
    ///
    /// ```
    /// use isect::triangle::WatertightRay;
    /// use isect::{InputError, Ray, Vec3};
    ///
    /// let down = Ray::new(Vec3::new(0.25f32, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// assert!(WatertightRay::try_new(&down).is_ok());
    /// let zero = Ray::new(Vec3::ZERO, Vec3::<f32>::ZERO);
    /// assert_eq!(WatertightRay::try_new(&zero), Err(InputError::Zero));
    /// let nan = Ray::new(Vec3::ZERO, Vec3::new(f32::NAN, 0.0, 1.0));
    /// assert_eq!(WatertightRay::try_new(&nan), Err(InputError::NotFinite));
    /// ```
    #[inline]
    pub fn try_new(ray: &Ray<S>) -> Result<Self, InputError> {
        Self::prepare(ray).ok_or(if ray.direction.is_finite() {
            InputError::Zero
        } else {
            InputError::NotFinite
        })
    }

    /// [`WatertightRay::try_new`] without the reason.
    #[inline]
    pub(crate) fn prepare(ray: &Ray<S>) -> Option<Self> {
        Some(Self {
            ray: *ray,
            shear: S::shear(ray.direction)?,
        })
    }

    /// The hit on `tri` in `interval`, with the full [`Hit`].
    ///
    /// ```
    /// use isect::triangle::Triangle;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// use isect::triangle::WatertightRay;
    ///
    /// let prepared = WatertightRay::try_new(&down).unwrap();
    /// let hit = prepared.closest_hit(&tri, Interval::FORWARD).unwrap();
    /// assert_eq!((hit.t, hit.barycentric), (1.0, Some([0.5, 0.25, 0.25])));
    /// ```
    #[inline]
    #[must_use]
    pub fn closest_hit(&self, tri: &Triangle<S>, interval: Interval<S>) -> Option<Hit<S>> {
        self.resolved(tri, interval)?.into_hit(&self.ray)
    }

    /// Whether `tri` is hit in `interval`.
    ///
    /// ```
    /// use isect::triangle::Triangle;
    /// use isect::{Interval, Ray, Vec3};
    ///
    /// let tri = Triangle::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// let down = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.0, 0.0, -1.0));
    /// use isect::triangle::WatertightRay;
    ///
    /// let prepared = WatertightRay::try_new(&down).unwrap();
    /// assert!(prepared.any_hit(&tri, Interval::FORWARD));
    /// assert!(!prepared.any_hit(&tri, Interval::new(2.0, 3.0)));
    /// ```
    #[inline]
    #[must_use]
    pub fn any_hit(&self, tri: &Triangle<S>, interval: Interval<S>) -> bool {
        self.resolved(tri, interval).is_some()
    }

    /// [`WatertightRay::solve`], solved again at a safe scale where it needs to be
    /// ([`solve_resolved`]).
    #[inline(always)]
    pub(crate) fn resolved(
        &self,
        tri: &Triangle<S>,
        interval: Interval<S>,
    ) -> Option<Candidate<S>> {
        let fast = self.solve(tri, interval);
        solve_resolved(tri, &self.ray, interval, fast, |tri, ray, interval| {
            WatertightRay::prepare(ray)?.solve(tri, interval)
        })
    }

    /// The closest hit over indexed `triangles` in `interval` and its index ([`closest_of`]).
    #[inline]
    pub(crate) fn closest_of(
        &self,
        triangles: impl Iterator<Item = (usize, Triangle<S>)>,
        interval: Interval<S>,
    ) -> Option<(Hit<S>, usize)> {
        closest_of(triangles, &self.ray, interval, |_, tri, i| {
            self.resolved(tri, i)
        })
    }

    /// The vertices relative to the origin in the scalar's frame ([`Scalar::sheared`]), or
    /// `None` if an input is outside the domain (never, for floats).
    #[inline(always)]
    fn sheared(&self, tri: &Triangle<S>, interval: Interval<S>) -> Option<[Vec3<S::E1>; 3]> {
        if !admitted(tri, &self.ray, interval) {
            return None;
        }
        let o = self.ray.origin.exact();
        let sheared = |v: Vec3<S>| S::sheared(&self.shear, v.exact() - o);
        Some([sheared(tri.v0), sheared(tri.v1), sheared(tri.v2)])
    }

    #[inline(always)]
    fn solve(&self, tri: &Triangle<S>, interval: Interval<S>) -> Option<Candidate<S>> {
        let zero = S::E3::ZERO;
        let vertices = self.sheared(tri, interval)?;
        let d = self.ray.direction.exact();
        let [u, v, w] = S::edge_functions(&self.shear, d, vertices);
        let negative = u < zero || v < zero || w < zero;
        let positive = u > zero || v > zero || w > zero;
        if negative && positive {
            return None;
        }
        let sheared_d = S::sheared_direction(&self.shear, d);
        if (u == zero || v == zero || w == zero) && !ties_agree(sheared_d, vertices, [u, v, w]) {
            return None;
        }
        let (det, sign, front_face) = orient(u + v + w, tri.culling)?;
        let t = S::sheared_depth(&self.shear, vertices, [u, v, w]).flip(sign);
        if !S::ratio_within3(t, det, interval) {
            return None;
        }
        let v0 = tri.v0.exact();
        let (e1, e2) = (tri.v1.exact() - v0, tri.v2.exact() - v0);
        let mut normal = e1.cross(e2);
        if !S::EXACT_HITS && normal == Vec3::ZERO {
            // A float sliver thinner than the rounding of its world-space cross product, which
            // the sheared edge functions still see: without a normal its hit would be a hole.
            // (Fixed point's cross product is exact already.)
            normal = S::cross_resolved(e1, e2);
        }
        accept(
            &self.ray,
            interval,
            front_face,
            t,
            det,
            [v.flip(sign), w.flip(sign)],
            normal,
        )
    }
}

#[cfg(feature = "libm")]
/// Woop et al.'s shear for the float types ([`Scalar::Shear`] of `f32` and `f64`): the axis
/// `kz` of the direction's largest component, the other two ordered so that the winding is
/// kept, and `(Sx, Sy, Sz) = (D[kx], D[ky], 1) / D[kz]`.
///
/// ```
/// use isect::{Scalar, Vec3};
///
/// let d = Vec3::new(0.0, 0.0, -2.0);
/// let shear = f32::shear(d).unwrap();
/// // The ray passes through the centroid: equal weights.
/// let vertices = [Vec3::new(-1.0, -1.0, -1.0), Vec3::new(2.0, -1.0, -1.0), Vec3::new(-1.0, 2.0, -1.0)];
/// let [u, v, w] = f32::edge_functions(&shear, d, vertices.map(|p| f32::sheared(&shear, p)));
/// assert_eq!((u, v, w), (3.0, 3.0, 3.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shear<T> {
    kx: Axis,
    ky: Axis,
    kz: Axis,
    factors: Vec3<T>,
}

#[cfg(feature = "libm")]
impl<T: Arithmetic> Shear<T> {
    /// The shear of a direction; `None` if it is zero or not finite.
    #[inline]
    pub(crate) fn new(d: Vec3<T>) -> Option<Self> {
        if !d.is_finite() {
            return None;
        }
        let kz = d.dominant_axis();
        let (kx, ky) = if d[kz] < T::ZERO {
            (kz.next().next(), kz.next())
        } else {
            (kz.next(), kz.next().next())
        };
        let dz = d[kz];
        if !(dz.abs() >= T::MIN_POSITIVE) {
            return None;
        }
        let [sx, sy, sz] = T::quotients([d[kx], d[ky], T::ONE], dz);
        Some(Self {
            kx,
            ky,
            kz,
            factors: Vec3::new(sx, sy, sz),
        })
    }

    /// A vertex relative to the origin, sheared: `(x, y, z)` with the ray along `+z`.
    #[inline]
    pub(crate) fn vertex(&self, p: Vec3<T>) -> Vec3<T> {
        let z = p[self.kz];
        Vec3::new(
            p[self.kx] - self.factors.x * z,
            p[self.ky] - self.factors.y * z,
            self.factors.z * z,
        )
    }

    /// `U`, `V`, `W` of the sheared vertices, recomputed with
    /// [`Arithmetic::difference_of_products`] when one is zero.
    #[inline]
    pub(crate) fn edge_functions([a, b, c]: [Vec3<T>; 3]) -> [T; 3] {
        let u = c.x * b.y - c.y * b.x;
        let v = a.x * c.y - a.y * c.x;
        let w = b.x * a.y - b.y * a.x;
        if u == T::ZERO || v == T::ZERO || w == T::ZERO {
            return [
                T::difference_of_products(c.x, b.y, c.y, b.x),
                T::difference_of_products(a.x, c.y, a.y, c.x),
                T::difference_of_products(b.x, a.y, b.y, a.x),
            ];
        }
        [u, v, w]
    }

    /// `T = U·Az + V·Bz + W·Cz` of the sheared vertices, `t·(U + V + W)`.
    #[inline]
    pub(crate) fn depth([a, b, c]: [Vec3<T>; 3], [u, v, w]: [T; 3]) -> T {
        u * a.z + v * b.z + w * c.z
    }
}

/// The watertight test's tie rule: whether every edge function of `[U, V, W]` that is exactly
/// zero takes the sign of the others once the origin moves by an infinitesimal
/// `δ = (ε, ε², ε³)`. The vertices `[a, b, c]` are relative to the origin, in the frame where
/// the ray's direction is `d`; their edge functions share a sign or are zero.
///
/// The edge `p → q` has the function `d·(p × q)` (`U` is `c → b`, `V` is `a → c`, `W` is
/// `b → a`), which `δ` changes by `δ·((p − q) × d)`: its sign is that of the first non-zero
/// component of `(p − q) × d`, exact in every type (for floats, `d = +z` and the components are
/// differences of sheared coordinates). The triangle on the other side of the edge computes it
/// from `q − p`, the opposite sign, so of two triangles that a ray crosses between, exactly one
/// takes the crossing; and since every triangle sees the same `δ`, the triangles around a
/// vertex give it to exactly one of them wherever they cover its neighbourhood once. All three
/// zero is a degenerate projection, which misses whatever this returns.
#[cold]
#[inline(never)]
fn ties_agree<E1, E2, E3>(d: Vec3<E1>, [a, b, c]: [Vec3<E1>; 3], [u, v, w]: [E3; 3]) -> bool
where
    E1: Exact + Mul<Output = E2>,
    E2: Exact,
    E3: Exact,
{
    let zero = E3::ZERO;
    let positive = u > zero || v > zero || w > zero;
    let moves_positive = |p: Vec3<E1>, q: Vec3<E1>| {
        let n: Vec3<E2> = (p - q).cross(d);
        let first = if n.x != E2::ZERO {
            n.x
        } else if n.y != E2::ZERO {
            n.y
        } else {
            n.z
        };
        first > E2::ZERO
    };
    let agrees = |x: E3, p, q| x != zero || moves_positive(p, q) == positive;
    agrees(u, c, b) && agrees(v, a, c) && agrees(w, b, a)
}

#[cfg(feature = "fixed")]
/// The edge functions without a shear, for the exact arithmetic of fixed point: `U = D·(C × B)`,
/// `V = D·(A × C)`, `W = D·(B × A)` of the vertices relative to the origin, which are the
/// sheared ones times `|D[kz]|` and exact. Two cross products: `U = B·(D × C)`,
/// `V = −A·(D × C)`, `W = A·(D × B)`.
#[inline]
pub(crate) fn triple_products<S: Scalar>(
    d: Vec3<S::E1>,
    [a, b, c]: [Vec3<S::E1>; 3],
) -> [S::E3; 3] {
    let dc = d.cross(c);
    [S::dot21(dc, b), -S::dot21(dc, a), S::dot21(d.cross(b), a)]
}

#[cfg(feature = "fixed")]
/// `t·(U + V + W)` for [`triple_products`]: `n·(O − v0) = −A·(B × C)`.
#[inline]
pub(crate) fn triple_depth<S: Scalar>([a, b, c]: [Vec3<S::E1>; 3]) -> S::E3 {
    S::dot21(b.cross(c), -a)
}

impl Solve for Watertight {
    #[inline(always)]
    fn solve<S: Scalar>(
        tri: &Triangle<S>,
        ray: &Ray<S>,
        interval: Interval<S>,
    ) -> Option<Candidate<S>> {
        WatertightRay::prepare(ray)?.solve(tri, interval)
    }
}
