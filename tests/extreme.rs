//! "A returned hit is right", across the whole exponent range: every kernel in `f32` on cases
//! whose components take any exponent the type has (subnormals included), checked against the
//! oracle, which is exact enough there (an `f32` product of four factors stays inside `f64`'s
//! normal range); in `f64` on cases scaled across its exponent range; in `Q16` and `Q24` on
//! cases across their whole bit range. 10⁶ cases per kernel and type, seeded; the figures are
//! printed. CI runs this file in debug and in release builds.
//!
//! Three families of cases:
//! - **scaled**: a unit-scale query aimed near the shape (about half of them hit), its lengths
//!   multiplied by `2^a` and its direction by `2^b`, `a` and `b` uniform over the exponent
//!   range: the geometry is the same, only its products underflow or overflow;
//! - **mixed**: a scaled case with some components replaced by values of any exponent;
//! - **wild**: every component of any sign and exponent.
//!
//! Per kernel it counts: wrong hits (a hit where the oracle says miss, outside the band),
//! wrong misses (the other way round) and those of them inside the kernel's documented domain
//! (its module's *Domain*, written out here as a predicate on the case: for floats, with a
//! factor of two from `MIN_POSITIVE` and sixteen from `MAX`), `closest_hit`/`any_hit`
//! disagreements, hits at `T` that the same query on `[T, T]` misses, and hits whose point lies
//! off the shape's surface by more than its rounding, whatever the oracle's margin (a
//! triangle's surface here is its plane). Wrong hits, wrong misses inside the domain,
//! disagreements, `[T, T]` misses and hits off the surface fail the test.

mod common;

use common::*;
use isect::capsule::Capsule;
use isect::cone::Cone;
use isect::cuboid::Cuboid;
use isect::cylinder::Cylinder;
use isect::disc::Disc;
use isect::oriented_box::OrientedBox;
use isect::reference::check::band_margin;
use isect::reference::{
    Outcome, Query, ray_capsule, ray_cone, ray_cuboid, ray_cylinder, ray_disc, ray_oriented_box,
    ray_plane, ray_sphere, ray_triangle,
};
use isect::triangle::{
    Cramer, MollerTrumbore, PreparedTriangle, Projection, Triangle, TriangleTest, Watertight,
};
use isect::{Axis, ErrorBound, Hit, Interval, Measured, Plane, Ray, Shape, Sphere, Vec3};

const CASES: usize = 1_000_000;

/// A value of any exponent of `f32`, subnormals included, or zero.
fn any_exponent(rng: &mut Rng) -> f32 {
    if rng.chance(0.03) {
        return 0.0;
    }
    // Exponents −149 (the smallest subnormal) to 127, mantissa random.
    let e = (rng.next_u64() % 277) as i32 - 149;
    let m = 1.0 + rng.unit();
    let x = (m * 2f64.powi(e)) as f32;
    if rng.chance(0.5) { -x } else { x }
}

/// `2^e` as an `f64`, for `e` uniform in the `f32` exponent range.
fn any_power(rng: &mut Rng) -> f64 {
    2f64.powi((rng.next_u64() % 277) as i32 - 149)
}

#[derive(Clone, Copy, Debug)]
enum Family {
    Scaled,
    Mixed,
    Wild,
}

/// One query: origin, direction, interval and the shape's points and lengths, in `f64`
/// before rounding to `f32`.
struct Raw {
    origin: [f64; 3],
    direction: [f64; 3],
    t: (f64, f64),
    points: [[f64; 3]; 3],
    length: f64,
}

/// A unit-scale query near a shape around the coordinate origin: the shape's points within
/// one unit, the ray from a few units away aimed within ±1.5 units of the centre.
fn unit_case(rng: &mut Rng) -> Raw {
    let points = [rng.in_cube(1.0), rng.in_cube(1.0), rng.in_cube(1.0)];
    let origin = scale(rng.unit_vector(), rng.range(2.0, 6.0));
    let target = rng.in_cube(1.5);
    let speed = rng.log_range(0.1, 10.0);
    let direction = scale(sub(target, origin), speed);
    let t = match rng.next_u64() % 4 {
        0 | 1 => (0.0, f64::INFINITY),
        2 => (rng.range(0.0, 1.0) / speed, rng.range(0.5, 2.0) / speed),
        _ => (-rng.range(0.0, 1.0) / speed, f64::INFINITY),
    };
    Raw {
        origin,
        direction,
        t,
        points,
        length: rng.range(0.2, 1.0),
    }
}

fn draw(rng: &mut Rng, family: Family) -> Raw {
    draw_scaled(rng, family, &any_power, &|rng| any_exponent(rng).into())
}

/// A [`unit_case`] scaled by `power()` in length and in direction, in the mixed and wild
/// families with some or all components replaced by `any()`.
fn draw_scaled(
    rng: &mut Rng,
    family: Family,
    power: &dyn Fn(&mut Rng) -> f64,
    any: &dyn Fn(&mut Rng) -> f64,
) -> Raw {
    let mut raw = unit_case(rng);
    let (a, b) = (power(rng), power(rng));
    raw.origin = scale(raw.origin, a);
    raw.points = raw.points.map(|p| scale(p, a));
    raw.length *= a;
    raw.direction = scale(raw.direction, b);
    raw.t = (raw.t.0 * a / b, raw.t.1 * a / b);
    let p = match family {
        Family::Scaled => return raw,
        Family::Mixed => 0.15,
        Family::Wild => 1.0,
    };
    for x in raw
        .origin
        .iter_mut()
        .chain(raw.direction.iter_mut())
        .chain(raw.points.iter_mut().flatten())
        .chain([&mut raw.length])
    {
        if rng.chance(p) {
            *x = any(rng);
        }
    }
    if matches!(family, Family::Wild) && rng.chance(0.5) {
        raw.t = (any(rng), f64::INFINITY);
    }
    raw
}

/// Counts per kernel.
#[derive(Default)]
struct Count {
    cases: usize,
    hits: usize,
    unclear: usize,
    wrong_hits: usize,
    far_wrong_hits: usize,
    wrong_misses: usize,
    /// Wrong misses inside the kernel's documented domain (by a factor of two from each of
    /// its limits).
    misses_in_domain: usize,
    disagreements: usize,
    requery_failures: usize,
    /// Hits whose point lies off the shape's surface by more than the point's rounding,
    /// whatever the oracle's margin: a check that no band can hide.
    off_surface: usize,
    first: Vec<String>,
}

impl Count {
    fn note(&mut self, what: String) {
        if self.first.len() < 3 {
            self.first.push(what);
        }
    }
}

type Run<S> = dyn Fn(&Ray<S>, Interval<S>) -> (Option<Hit<S>>, bool);

/// Checks one kernel's answer on one case against the oracle's `outcome`.
fn classify<S: Float>(
    count: &mut Count,
    run: &Run<S>,
    case: &Case<S>,
    outcome: &Outcome,
    band: f64,
    in_domain: bool,
    shape: &dyn Fn() -> String,
) -> Option<Hit<S>> {
    let (closest, any) = run(&case.ray, case.interval);
    count.cases += 1;
    count.hits += usize::from(closest.is_some());
    if any != closest.is_some() {
        count.disagreements += 1;
        count.note(format!("any {any} vs {closest:?}: {:?}", case.query()));
    }
    if let Some(hit) = closest {
        let again = run(&case.ray, Interval::new(hit.t, hit.t)).0;
        if again.is_none() {
            count.requery_failures += 1;
            if std::env::var("SHOW_TT").is_ok() && count.requery_failures <= 2 {
                println!(
                    "  [T,T] miss at t = {:e}: {:?} {}",
                    Into::<f64>::into(hit.t),
                    case.query(),
                    shape()
                );
            }
        }
    }
    let clear = outcome.invalid || band_margin::<S>(outcome) >= band;
    if !clear {
        count.unclear += 1;
        return closest;
    }
    match (closest, outcome.hit) {
        (Some(hit), None) => {
            count.wrong_hits += 1;
            if outcome.invalid || outcome.margin >= 1000.0 * band {
                count.far_wrong_hits += 1;
            }
            count.note(format!(
                "wrong hit t = {:e} (margin {:.1e}): {:?} {}",
                Into::<f64>::into(hit.t),
                outcome.margin,
                case.query(),
                shape()
            ));
        }
        (None, Some(r)) => {
            count.wrong_misses += 1;
            if in_domain {
                count.misses_in_domain += 1;
                count.note(format!(
                    "wrong miss in the domain, t = {:e} (margin {:.1e}): {:?} {}",
                    r.t,
                    outcome.margin,
                    case.query(),
                    shape()
                ));
            }
        }
        _ => {}
    }
    closest
}

/// The limits of a float kernel's type, for its domain, by a margin (a factor of two from
/// `MIN_POSITIVE`, sixteen from `MAX`): a quantity computed in `f64` of
/// degree `(lengths, direction, normal)`, from a case scaled by `2^scale` in each (zero when
/// the quantity is computed from the case itself).
struct Limits {
    max: f64,
    min_positive: f64,
    epsilon: f64,
    scale: (i32, i32, i32),
}

impl Limits {
    fn of<S: Float>() -> Self {
        let (max, min_positive) = if S::NAME == "f32" {
            (f32::MAX.into(), f32::MIN_POSITIVE.into())
        } else {
            (f64::MAX, f64::MIN_POSITIVE)
        };
        Self {
            max,
            min_positive,
            epsilon: S::EPSILON,
            scale: (0, 0, 0),
        }
    }

    fn exponent(&self, v: f64, (l, d, n): (i32, i32, i32)) -> f64 {
        v.abs().log2() + f64::from(l * self.scale.0 + d * self.scale.1 + n * self.scale.2)
    }

    /// Finite in the type, by a factor of sixteen (room for the sums and reciprocals a kernel
    /// forms of it).
    fn finite(&self, v: f64, degree: (i32, i32, i32)) -> bool {
        v == 0.0 || self.exponent(v, degree) < self.max.log2() - 4.0
    }

    /// Normal in the type, by a factor of two.
    fn normal(&self, v: f64, degree: (i32, i32, i32)) -> bool {
        v != 0.0 && self.exponent(v, degree) >= self.min_positive.log2() + 1.0
    }

    /// Zero or normal.
    fn kept(&self, v: f64, degree: (i32, i32, i32)) -> bool {
        v == 0.0 || self.normal(v, degree)
    }

    /// Every product of `a × b` (or `a·b` if not `cross`) zero or normal: none lost digits to
    /// underflow.
    fn products_kept(
        &self,
        a: [f64; 3],
        b: [f64; 3],
        cross: bool,
        degree: (i32, i32, i32),
    ) -> bool {
        let pairs: &[(usize, usize)] = if cross {
            &[(1, 2), (2, 1), (2, 0), (0, 2), (0, 1), (1, 0)]
        } else {
            &[(0, 0), (1, 1), (2, 2)]
        };
        pairs.iter().all(|&(i, j)| self.kept(a[i] * b[j], degree))
    }

    fn all_finite(&self, v: [f64; 3], degree: (i32, i32, i32)) -> bool {
        v.iter().all(|&x| self.finite(x, degree))
    }

    /// A dot product `a·b` (or `value`, a sum it is part of) from which no digit was lost to
    /// underflow: large enough (`Scalar::dot_resolved`'s `2²⁴·MIN_POSITIVE`), or no non-zero
    /// product below `MIN_POSITIVE`.
    fn resolved(&self, a: [f64; 3], b: [f64; 3], value: f64, degree: (i32, i32, i32)) -> bool {
        self.normal(value / 2f64.powi(24), degree)
            || (0..3).all(|i| a[i] * b[i] == 0.0 || self.normal(a[i] * b[i], degree))
    }

    /// A root `t` normal or zero and finite, and its point and `t·D` finite.
    fn root(&self, t: f64, origin: [f64; 3], direction: [f64; 3]) -> bool {
        let travel = scale(direction, t);
        (t == 0.0 || self.normal(t, T))
            && self.finite(t, T)
            && self.all_finite(travel, L)
            && self.all_finite(add(origin, travel), L)
    }
}

const L: (i32, i32, i32) = (1, 0, 0);
const T: (i32, i32, i32) = (1, -1, 0);

/// The sphere's float domain (its module's *Domain*): `f = O − C`, `a = D·D`, `r²`, `a·r²`,
/// `b = f·D`, `f·f` and `|f × D|²` finite, `a·r²` normal, and a root normal or zero with a
/// finite point.
fn sphere_domain(lim: &Limits, o: [f64; 3], d: [f64; 3], c: [f64; 3], r: f64, t: f64) -> bool {
    let f = sub(o, c);
    let (a, r2) = (dot(d, d), r * r);
    let fd = cross(f, d);
    lim.all_finite(f, L)
        && lim.finite(a, (0, 2, 0))
        && lim.finite(r2, (2, 0, 0))
        && lim.finite(a * r2, (2, 2, 0))
        && lim.normal(a * r2, (2, 2, 0))
        && lim.finite(dot(f, d), (1, 1, 0))
        && lim.finite(dot(f, f), (2, 0, 0))
        && lim.finite(dot(fd, fd), (2, 2, 0))
        && lim.root(t, o, d)
}

/// The plane's float domain: `n·D` normal and finite, `n·O`, `d` and `n·O + d` finite, `n·D`
/// and `n·O + d` resolved (no digit lost to underflow), and a root normal or zero with a finite
/// point.
fn plane_domain(lim: &Limits, o: [f64; 3], d: [f64; 3], n: [f64; 3], off: f64, t: f64) -> bool {
    let nd = (0, 1, 1);
    let no = (1, 0, 1);
    lim.all_finite([n[0] * d[0], n[1] * d[1], n[2] * d[2]], nd)
        && lim.normal(dot(n, d), nd)
        && lim.finite(dot(n, d), nd)
        && lim.all_finite([n[0] * o[0], n[1] * o[1], n[2] * o[2]], no)
        && lim.finite(off, no)
        && lim.finite(dot(n, o) + off, no)
        && lim.resolved(n, d, dot(n, d), nd)
        && lim.resolved(n, o, dot(n, o) + off, no)
        && lim.root(t, o, d)
}

/// The box's float domain: for each axis the ray is not parallel to, a finite inverse
/// direction, finite differences `min_i − O_i` and `max_i − O_i`, and slab ends (the
/// differences over `D_i`) zero from a zero difference, normal, or clearly beyond the largest
/// value; and a root normal or zero with a finite point.
fn cuboid_domain(lim: &Limits, o: [f64; 3], d: [f64; 3], b: [[f64; 3]; 2], t: f64) -> bool {
    let inverse = (0, -1, 0);
    (0..3).all(|i| {
        if d[i] == 0.0 {
            return true;
        }
        let ends = [b[0][i] - o[i], b[1][i] - o[i]];
        let beyond = |x: f64| lim.exponent(x, T) > lim.max.log2() + 4.0;
        lim.finite(1.0 / d[i], inverse)
            && ends.iter().all(|&e| lim.finite(e, L))
            && ends.iter().all(|&e| {
                e == 0.0
                    || (lim.normal(e / d[i], T) && (lim.finite(e / d[i], T) || beyond(e / d[i])))
            })
    }) && lim.root(t, o, d)
}

/// The disc's float domain: the plane's with `f = C − O` in place of `O` and the offset
/// (`n·D` normal and finite, `f`, `n·f` finite, both resolved), a finite radius, a root
/// normal or zero with a finite point, and `P − C` finite.
fn disc_domain(
    lim: &Limits,
    o: [f64; 3],
    d: [f64; 3],
    (c, n, r): ([f64; 3], [f64; 3], f64),
    t: f64,
) -> bool {
    let nd = (0, 1, 1);
    let nf = (1, 0, 1);
    let f = sub(c, o);
    let p = add(o, scale(d, t));
    lim.all_finite([n[0] * d[0], n[1] * d[1], n[2] * d[2]], nd)
        && lim.normal(dot(n, d), nd)
        && lim.finite(dot(n, d), nd)
        && lim.all_finite(f, L)
        && lim.all_finite([n[0] * f[0], n[1] * f[1], n[2] * f[2]], nf)
        && lim.finite(dot(n, f), nf)
        && lim.resolved(n, d, dot(n, d), nd)
        && lim.resolved(n, f, dot(n, f), nf)
        && lim.finite(r, L)
        && lim.root(t, o, d)
        && lim.all_finite(sub(p, c), L)
}

/// The cylinder's float domain: finite centre, half-height, radius and `f = O − C`, a finite
/// cap plane on either side, and a root normal or zero with a finite point.
fn cylinder_domain(lim: &Limits, o: [f64; 3], d: [f64; 3], cyl: CylinderParts, t: f64) -> bool {
    let (c, k, h, r) = cyl;
    let f = sub(o, c);
    lim.all_finite(f, L)
        && lim.all_finite(c, L)
        && lim.finite(h, L)
        && lim.finite(r, L)
        && lim.finite(c[k].abs() + h, L)
        && lim.root(t, o, d)
}

/// The capsule's float domain: finite centre, half-length, radius and `f = O − C`, `f_k ± h`
/// finite, and a root normal or zero with a finite point.
fn capsule_domain(lim: &Limits, o: [f64; 3], d: [f64; 3], cap: CylinderParts, t: f64) -> bool {
    let (c, k, h, r) = cap;
    let f = sub(o, c);
    lim.all_finite(f, L)
        && lim.all_finite(c, L)
        && lim.finite(h, L)
        && lim.finite(r, L)
        && lim.finite(f[k].abs() + h, L)
        && lim.root(t, o, d)
}

/// The oriented box's float domain: `f = O − C` and `D` each zero or with a component of at
/// least `2⁸·MIN_POSITIVE` (here `2⁹`, a factor of two from it), each axis with a component
/// of at least `1/16`, every product `a_ij·f_j`, `a_ij·D_j` finite, and the box's domain for
/// the ray in its frame on `[−h, h]`.
fn oriented_domain(lim: &Limits, o: [f64; 3], d: [f64; 3], obb: OrientedParts, t: f64) -> bool {
    let (c, axes, h) = obb;
    let f = sub(o, c);
    let big = |v: [f64; 3]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let resolved = |v: [f64; 3], degree| {
        v == [0.0; 3] || lim.exponent(big(v), degree) >= lim.min_positive.log2() + 9.0
    };
    let products =
        |a: [f64; 3], x: [f64; 3], degree| (0..3).all(|j| lim.finite(a[j] * x[j], degree));
    let local_o = axes.map(|a| dot(a, f));
    let local_d = axes.map(|a| dot(a, d));
    let ends = [h.map(|x| -x), h];
    lim.all_finite(f, L)
        && resolved(f, L)
        && resolved(d, (0, 1, 0))
        && axes.iter().all(|&a| big(a) >= 1.0 / 8.0)
        && axes
            .iter()
            .all(|&a| products(a, f, L) && products(a, d, (0, 1, 0)))
        && lim.all_finite(local_o, L)
        && lim.all_finite(local_d, (0, 1, 0))
        && cuboid_domain(lim, local_o, local_d, ends, t)
        && lim.root(t, o, d)
}

/// An oriented box's centre, axes (rows) and half extents, in `f64`.
type OrientedParts = ([f64; 3], [[f64; 3]; 3], [f64; 3]);

/// The oriented box of a case: the box the first two points span ([`cuboid_of`]), turned
/// about its centre by one radian about the third point's direction (unturned if it has
/// none), its axes normalised in `f64`.
fn oriented_of(points: &[[f64; 3]; 3]) -> OrientedParts {
    let [lo, hi] = cuboid_of(points);
    let c = [0, 1, 2].map(|i| lo[i] * 0.5 + hi[i] * 0.5);
    let h = [0, 1, 2].map(|i| hi[i] * 0.5 - lo[i] * 0.5);
    (c, rotation_of(points[2]), h)
}

/// The rotation by one radian about `p`'s direction (Rodrigues' formula), as rows normalised
/// in `f64`; the identity for a zero or non-finite `p`.
fn rotation_of(p: [f64; 3]) -> [[f64; 3]; 3] {
    let n = length(p);
    let mut rows = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    if !(n > 0.0 && n.is_finite()) {
        return rows;
    }
    let u = p.map(|x| x / n);
    let (sin, cos) = 1f64.sin_cos();
    for (i, row) in rows.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            let identity = if i == j { cos } else { 0.0 };
            // [u]× of the row-vector convention: R·v = v·cos + (u × v)·sin + u(u·v)(1 − cos).
            let skew = match (i, j) {
                (0, 1) => -u[2],
                (0, 2) => u[1],
                (1, 0) => u[2],
                (1, 2) => -u[0],
                (2, 0) => -u[1],
                (2, 1) => u[0],
                _ => 0.0,
            };
            *x = identity + sin * skew + (1.0 - cos) * u[i] * u[j];
        }
        let r = norm(*row);
        *row = row.map(|x| x / r);
    }
    rows
}

fn oriented<S: Float>((c, axes, h): OrientedParts) -> OrientedBox<S> {
    OrientedBox::new(vec(c), axes.map(vec), vec(h))
}

/// The oriented box's oracle outcome.
fn oriented_outcome<S: Float>(q: &Query, obb: &OrientedBox<S>) -> Outcome {
    let axes = obb.axes.map(exact);
    ray_oriented_box(q, exact(obb.center), axes, exact(obb.half_extents))
}

/// A cylinder's (or capsule's) centre, axis index, half-height and radius, in `f64`.
type CylinderParts = ([f64; 3], usize, f64, f64);

/// The cylinder of a case: about the first point, along the axis on which the second point is
/// farthest from it, half as wide as it is high.
fn cylinder_of(points: &[[f64; 3]; 3], length: f64) -> CylinderParts {
    let e = sub(points[1], points[0]);
    let k = (0..3).fold(0, |k, i| if e[i].abs() > e[k].abs() { i } else { k });
    (points[0], k, length, length * 0.5)
}

fn cylinder<S: Float>((c, k, h, r): CylinderParts) -> Cylinder<S> {
    Cylinder::new(vec(c), Axis::ALL[k], S::round(h), S::round(r))
}

/// The capsule of a case: the cylinder's parts ([`cylinder_of`]), its half-height the
/// segment's half-length.
fn capsule<S: Float>((c, k, h, r): CylinderParts) -> Capsule<S> {
    Capsule::new(vec(c), Axis::ALL[k], S::round(h), S::round(r))
}

/// The capsule's oracle outcome.
fn capsule_outcome<S: Float>(q: &Query, cap: &Capsule<S>) -> Outcome {
    ray_capsule(
        q,
        exact(cap.center),
        cap.axis as usize,
        cap.half_length.into(),
        cap.radius.into(),
    )
}

/// The cone of a case: the cylinder's parts ([`cylinder_of`]), its apex on the top cap's
/// centre and its base the bottom cap.
fn cone<S: Float>((c, k, h, r): CylinderParts) -> Cone<S> {
    Cone::new(vec(c), Axis::ALL[k], S::round(h), S::round(r))
}

/// The cone's oracle outcome.
fn cone_outcome<S: Float>(q: &Query, cone: &Cone<S>) -> Outcome {
    ray_cone(
        q,
        exact(cone.center),
        cone.axis as usize,
        cone.half_height.into(),
        cone.radius.into(),
    )
}

/// The cylinder's oracle outcome.
fn cylinder_outcome<S: Float>(q: &Query, cyl: &Cylinder<S>) -> Outcome {
    ray_cylinder(
        q,
        exact(cyl.center),
        cyl.axis as usize,
        cyl.half_height.into(),
        cyl.radius.into(),
    )
}

/// A triangle test's float domain: the edges and `s = O − v0` finite, their cross products and
/// triple products with each other and `D` (`n = e1 × e2`, `p = D × e2`, `q = s × e1`, `n·D`,
/// `n·s`, `s·p`, `D·q`) finite, each of their products zero or normal, the determinant `n·D`
/// normal, and a root normal or zero with a finite point.
fn triangle_domain(lim: &Limits, o: [f64; 3], d: [f64; 3], v: [[f64; 3]; 3], t: f64) -> bool {
    let (e1, e2, s) = (sub(v[1], v[0]), sub(v[2], v[0]), sub(o, v[0]));
    let (n, p, q) = (cross(e1, e2), cross(d, e2), cross(s, e1));
    lim.all_finite(e1, L)
        && lim.all_finite(e2, L)
        && lim.all_finite(s, L)
        && lim.all_finite(n, (2, 0, 0))
        && lim.all_finite(p, (1, 1, 0))
        && lim.all_finite(q, (2, 0, 0))
        && lim.finite(dot(n, d), (2, 1, 0))
        && lim.normal(dot(n, d), (2, 1, 0))
        && lim.finite(dot(n, s), (3, 0, 0))
        && lim.finite(dot(s, p), (2, 1, 0))
        && lim.finite(dot(d, q), (2, 1, 0))
        && lim.products_kept(e1, e2, true, (2, 0, 0))
        && lim.products_kept(d, e2, true, (1, 1, 0))
        && lim.products_kept(s, e1, true, (2, 0, 0))
        && lim.products_kept(n, d, false, (2, 1, 0))
        && lim.products_kept(n, s, false, (3, 0, 0))
        && lim.products_kept(s, p, false, (2, 1, 0))
        && lim.products_kept(d, q, false, (2, 1, 0))
        && lim.root(t, o, d)
}

/// The watertight test's float domain (Woop et al.'s shear, its module's *Method*): the
/// vertices relative to the origin, `Sz = 1/D[kz]` and the sheared coordinates finite and
/// their products zero or normal, likewise the edge functions and `T = U·Az + V·Bz + W·Cz`,
/// `det = U + V + W` normal, the normal `e1 × e2` finite, and a root normal or zero with a
/// finite point.
fn watertight_domain(lim: &Limits, o: [f64; 3], d: [f64; 3], v: [[f64; 3]; 3], t: f64) -> bool {
    let kz = (0..3).fold(0, |k, i| if d[i].abs() > d[k].abs() { i } else { k });
    let (kx, ky) = ((kz + 1) % 3, (kz + 2) % 3);
    let sz = 1.0 / d[kz];
    let (sx, sy) = (d[kx] * sz, d[ky] * sz);
    let mut ok = lim.finite(sz, (0, -1, 0)) && lim.normal(sz, (0, -1, 0));
    let sheared = v.map(|p| {
        let a = sub(p, o);
        ok &= lim.all_finite(a, L)
            && lim.kept(sx * a[kz], L)
            && lim.kept(sy * a[kz], L)
            && lim.kept(sz * a[kz], (1, -1, 0));
        [a[kx] - sx * a[kz], a[ky] - sy * a[kz], sz * a[kz]]
    });
    let [a, b, c] = sheared;
    let edge = |p: [f64; 3], q: [f64; 3], ok: &mut bool| {
        *ok &= lim.kept(p[0] * q[1], (2, 0, 0)) && lim.kept(p[1] * q[0], (2, 0, 0));
        p[0] * q[1] - p[1] * q[0]
    };
    let (u, vv, w) = (
        edge(c, b, &mut ok),
        edge(a, c, &mut ok),
        edge(b, a, &mut ok),
    );
    let depth = [u * a[2], vv * b[2], w * c[2]];
    let n = cross(sub(v[1], v[0]), sub(v[2], v[0]));
    ok && lim.all_finite([u, vv, w], (2, 0, 0))
        && lim.normal(u + vv + w, (2, 0, 0))
        && depth
            .iter()
            .all(|&x| lim.kept(x, (3, -1, 0)) && lim.finite(x, (3, -1, 0)))
        && lim.all_finite(n, (2, 0, 0))
        && lim.root(t, o, d)
}

/// The prepared triangle's float domain ([`PreparedTriangle`]'s module): its stored
/// normal `n` (of the edges scaled to a largest component of one) and edge normals `a`, `b`
/// zero or normal and finite, their sum `a + b` (the weight of `v0`) keeping at least eight
/// bits beside them; `det = n·D` normal, `n·D`, `n·s` and the weight numerators'
/// `a·s`, `a·D`, `det·(a·s)`, `t·(a·D)` (and `b`'s) finite with every product zero or normal;
/// a root normal or zero with a finite point.
fn prepared_domain(lim: &Limits, o: [f64; 3], d: [f64; 3], v: [[f64; 3]; 3], t: f64) -> bool {
    let (e1, e2, s) = (sub(v[1], v[0]), sub(v[2], v[0]), sub(o, v[0]));
    let size = |v: [f64; 3]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let k = 1.0 / size(e1).max(size(e2));
    let (e1, e2) = (scale(e1, k), scale(e2, k));
    let n = cross(e1, e2);
    let inv = k / dot(n, n);
    let (a, b) = (scale(cross(e2, n), inv), scale(cross(n, e1), inv));
    // The stored vectors' degrees: `n` none, the edge normals one over a length.
    let (none, per_length) = ((0, 0, 0), (-1, 0, 0));
    let stored = |v: [f64; 3], deg| v.iter().all(|&x| lim.kept(x, deg) && lim.finite(x, deg));
    let det = dot(n, d);
    let t_num = dot(n, s);
    let weights_kept = [a, b].iter().all(|&e| {
        lim.products_kept(e, s, false, none)
            && lim.products_kept(e, d, false, (-1, 1, 0))
            && lim.kept(det * dot(e, s), (0, 1, 0))
            && lim.kept(t_num * dot(e, d), (0, 1, 0))
            && lim.finite(dot(e, s), none)
            && lim.finite(dot(e, d), (-1, 1, 0))
    });
    stored(n, none)
        && stored(a, per_length)
        && stored(b, per_length)
        && size(add(a, b)) >= 2f64.powi(8) * lim.epsilon * size(a)
        && lim.all_finite(s, L)
        && lim.normal(det, (0, 1, 0))
        && lim.finite(det, (0, 1, 0))
        && lim.products_kept(n, d, false, (0, 1, 0))
        && lim.products_kept(n, s, false, L)
        && lim.finite(t_num, L)
        && weights_kept
        && lim.root(t, o, d)
}

/// Whether a case lies in each kernel's float domain ([`measured!`]'s order), for the oracle's
/// root `t` (`NaN` without one).
#[allow(clippy::too_many_arguments)]
fn float_domains(
    lim: &Limits,
    o: [f64; 3],
    d: [f64; 3],
    (c, r): ([f64; 3], f64),
    (n, off): ([f64; 3], f64),
    v: [[f64; 3]; 3],
    b: [[f64; 3]; 2],
    disc: ([f64; 3], [f64; 3], f64),
    cyl: CylinderParts,
    obb: OrientedParts,
    t: [f64; 9],
) -> [bool; 13] {
    let tri = triangle_domain(lim, o, d, v, t[2]);
    [
        sphere_domain(lim, o, d, c, r, t[0]),
        plane_domain(lim, o, d, n, off, t[1]),
        tri,
        tri,
        tri,
        watertight_domain(lim, o, d, v, t[2]),
        prepared_domain(lim, o, d, v, t[2]),
        cuboid_domain(lim, o, d, b, t[3]),
        disc_domain(lim, o, d, disc, t[4]),
        cylinder_domain(lim, o, d, cyl, t[5]),
        capsule_domain(lim, o, d, cyl, t[6]),
        oriented_domain(lim, o, d, obb, t[7]),
        cylinder_domain(lim, o, d, cyl, t[8]),
    ]
}

/// The oracle's root of each outcome (`NaN` without a hit).
fn roots(outcomes: &[&Outcome; 13]) -> [f64; 9] {
    [0, 1, 2, 7, 8, 9, 10, 11, 12].map(|k| outcomes[k].hit.map_or(f64::NAN, |h| h.t))
}

struct Kernel {
    name: &'static str,
    band: f64,
    counts: [Count; 3],
}

fn triangle_of<S: Float>(raw: &Raw) -> Triangle<S> {
    let [a, b, c] = raw.points;
    Triangle::new(vec(a), vec(b), vec(c))
}

fn triangle_outcome<S: Float>(q: &Query, tri: &Triangle<S>) -> Outcome {
    ray_triangle(
        q,
        [tri.v0, tri.v1, tri.v2].map(exact),
        isect::triangle::Culling::Off,
    )
}

fn by<M: TriangleTest, S: Float>(
    tri: Triangle<S>,
) -> impl Fn(&Ray<S>, Interval<S>) -> (Option<Hit<S>>, bool) {
    move |ray, i| {
        (
            tri.closest_hit_with::<M>(ray, i),
            tri.any_hit_with::<M>(ray, i),
        )
    }
}

fn shape<S: Float, T: Shape<S>>(s: T) -> impl Fn(&Ray<S>, Interval<S>) -> (Option<Hit<S>>, bool) {
    move |ray, i| (s.closest_hit(ray, i), s.any_hit(ray, i))
}

/// Each kernel's name and measured bound in type `$t` ([`Measured`]), in one order: the
/// sphere, the plane, the five triangle tests on `tri`, the box, the disc, the cylinder, the
/// capsule, the oriented box and the cone.
macro_rules! measured {
    ($t:ty) => {{
        fn of<K: Measured<$t>>() -> (&'static str, ErrorBound) {
            (K::NAME, K::ERROR_BOUND)
        }
        [
            of::<Sphere<$t>>(),
            of::<Plane<$t>>(),
            of::<Cramer>(),
            of::<MollerTrumbore>(),
            of::<Projection>(),
            of::<Watertight>(),
            of::<PreparedTriangle<$t>>(),
            of::<Cuboid<$t>>(),
            of::<Disc<$t>>(),
            of::<Cylinder<$t>>(),
            of::<Capsule<$t>>(),
            of::<OrientedBox<$t>>(),
            of::<Cone<$t>>(),
        ]
    }};
}

/// The kernels' names, in [`measured!`]'s order (the same in every type).
fn kernel_names() -> [&'static str; 13] {
    measured!(f64).map(|(name, _)| name)
}

fn kernels_on<S: Float>(
    (sphere, plane, tri, cuboid, disc, cyl, cap, obb, cone): Shapes<S>,
) -> [Box<Run<S>>; 13]
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    [
        Box::new(shape(sphere)),
        Box::new(shape(plane)),
        Box::new(by::<Cramer, S>(tri)),
        Box::new(by::<MollerTrumbore, S>(tri)),
        Box::new(by::<Projection, S>(tri)),
        Box::new(by::<Watertight, S>(tri)),
        Box::new(shape(PreparedTriangle::from(tri))),
        Box::new(shape(cuboid)),
        Box::new(shape(disc)),
        Box::new(shape(cyl)),
        Box::new(shape(cap)),
        Box::new(shape(obb)),
        Box::new(shape(cone)),
    ]
}

/// The sphere's, the plane's, the triangle's, the box's, the disc's, the cylinder's, the
/// capsule's, the oriented box's and the cone's outcome, one per kernel in [`measured!`]'s
/// order.
fn per_kernel(
    [sphere, plane, tri, cuboid, disc, cyl, cap, obb, cone]: [&Outcome; 9],
) -> [&Outcome; 13] {
    [
        sphere, plane, tri, tri, tri, tri, tri, cuboid, disc, cyl, cap, obb, cone,
    ]
}

/// One case's shapes: a sphere, a plane, a triangle, a box, a disc, a cylinder, a capsule, an
/// oriented box and a cone.
type Shapes<S> = (
    Sphere<S>,
    Plane<S>,
    Triangle<S>,
    Cuboid<S>,
    Disc<S>,
    Cylinder<S>,
    Capsule<S>,
    OrientedBox<S>,
    Cone<S>,
);

/// The disc's oracle outcome.
fn disc_outcome<S: Float>(q: &Query, disc: &Disc<S>) -> Outcome {
    ray_disc(
        q,
        exact(disc.center),
        exact(disc.normal),
        disc.radius.into(),
    )
}

/// The box spanned by the case's first two points.
fn cuboid_of(points: &[[f64; 3]; 3]) -> [[f64; 3]; 2] {
    let [a, b, _] = *points;
    [
        [0, 1, 2].map(|i| a[i].min(b[i])),
        [0, 1, 2].map(|i| a[i].max(b[i])),
    ]
}

/// A drawn case's shapes in type `S`: the sphere about the first point; the plane through it,
/// its normal towards the second point; the triangle of the three points; the box the first
/// two span; the disc in the plane, with the sphere's centre and radius; the cylinder and the
/// capsule of [`cylinder_of`]; the oriented box of [`oriented_of`]; the cone in the cylinder.
fn shapes_of<S: Float>(raw: &Raw) -> Shapes<S> {
    let sphere = Sphere::new(vec::<S>(raw.points[0]), S::round(raw.length));
    let normal: Vec3<S> = vec(sub(raw.points[1], raw.points[0]));
    let offset = S::round(-dot(exact(normal), exact(sphere.center)));
    let [lo, hi] = cuboid_of(&raw.points);
    (
        sphere,
        Plane::new(normal, offset),
        triangle_of::<S>(raw),
        Cuboid::new(vec::<S>(lo), vec(hi)),
        Disc::new(sphere.center, normal, sphere.radius),
        cylinder::<S>(cylinder_of(&raw.points, raw.length)),
        capsule::<S>(cylinder_of(&raw.points, raw.length)),
        oriented::<S>(oriented_of(&raw.points)),
        cone::<S>(cylinder_of(&raw.points, raw.length)),
    )
}

/// The oracle's outcome for each of a case's shapes.
fn outcomes_of<S: Float>(q: &Query, shapes: &Shapes<S>) -> [Outcome; 9] {
    let (sphere, plane, tri, cuboid, disc, cyl, cap, obb, cone) = shapes;
    [
        ray_sphere(q, exact(sphere.center), sphere.radius.into()),
        ray_plane(q, exact(plane.normal), plane.offset.into()),
        triangle_outcome(q, tri),
        ray_cuboid(q, exact(cuboid.min), exact(cuboid.max)),
        disc_outcome(q, disc),
        cylinder_outcome(q, cyl),
        capsule_outcome(q, cap),
        oriented_outcome(q, obb),
        cone_outcome(q, cone),
    ]
}

/// Runs every kernel on one case and tallies each in its family's `slot`.
fn tally_case<S: Float>(
    kernels: &mut [Kernel],
    slot: usize,
    case: &Case<S>,
    shapes: Shapes<S>,
    outcomes: [&Outcome; 13],
    domains: [bool; 13],
) where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    let runs = kernels_on(shapes).into_iter().zip(outcomes);
    let shape = || format!("{shapes:?}");
    let surfaces = surfaces(&shapes);
    let kinds = kernels.iter_mut().zip(runs).zip(domains).zip(surfaces);
    for (((kernel, (run, outcome)), in_domain), surface) in kinds {
        let band = kernel.band;
        let count = &mut kernel.counts[slot];
        let Some(hit) = classify(count, &*run, case, outcome, band, in_domain, &shape) else {
            continue;
        };
        if let Some(off) = off_surface(case, &hit, &surface) {
            count.off_surface += 1;
            count.note(format!(
                "hit {off:e} off the surface: {:?} {}",
                case.query(),
                shape()
            ));
        }
    }
}

/// A shape's surface for [`off_surface`], in `f64`: the distance of a point from it, the
/// shape's own length (its largest coordinate and size) and the condition its kernel's `t`
/// bound carries (a triangle's `κ`, one elsewhere).
struct Surface {
    distance: Box<dyn Fn([f64; 3]) -> f64>,
    reach: f64,
    condition: f64,
}

/// The surfaces of a case's shapes, one per kernel in [`measured!`]'s order: a triangle's is
/// its plane (the point's distance from it; its edges are the weights' concern).
fn surfaces<S: Float>(shapes: &Shapes<S>) -> [Surface; 13] {
    let (sphere, plane, tri, cuboid, disc, cyl, cap, obb, cone) = shapes;
    let big = |v: [f64; 3]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (c, r): ([f64; 3], f64) = (exact(sphere.center), sphere.radius.into());
    let sphere = Surface {
        distance: Box::new(move |p| (length(sub(p, c)) - r).abs()),
        reach: big(c) + r,
        condition: 1.0,
    };
    let (n, off): ([f64; 3], f64) = (exact(plane.normal), plane.offset.into());
    let unit = |n: [f64; 3]| scale(n, 1.0 / length(n));
    let plane = {
        let (u, d) = (unit(n), off / length(n));
        Surface {
            distance: Box::new(move |p| (dot(u, p) + d).abs()),
            reach: d.abs(),
            condition: 1.0,
        }
    };
    let [a, b, v2] = [tri.v0, tri.v1, tri.v2].map(exact);
    let (e1, e2) = (sub(b, a), sub(v2, a));
    let normal = cross(scale(e1, 1.0 / big(e1)), scale(e2, 1.0 / big(e2)));
    let kappa = length(e1) * length(e2) / (length(cross(e1, e2)));
    let tri = || {
        let u = unit(normal);
        Surface {
            distance: Box::new(move |p| dot(u, sub(p, a)).abs()),
            reach: big(a).max(big(b)).max(big(v2)),
            condition: kappa,
        }
    };
    let (lo, hi) = (exact(cuboid.min), exact(cuboid.max));
    let cuboid = Surface {
        distance: Box::new(move |p| {
            let outside = [0, 1, 2].map(|i| (lo[i] - p[i]).max(p[i] - hi[i]).max(0.0));
            let inside = (0..3).all(|i| lo[i] <= p[i] && p[i] <= hi[i]);
            if inside {
                (0..3).fold(f64::INFINITY, |m, i| m.min(p[i] - lo[i]).min(hi[i] - p[i]))
            } else {
                length(outside)
            }
        }),
        reach: big(lo).max(big(hi)),
        condition: 1.0,
    };
    let (dc, dn, dr): ([f64; 3], [f64; 3], f64) =
        (exact(disc.center), exact(disc.normal), disc.radius.into());
    let disc = {
        let u = unit(dn);
        Surface {
            distance: Box::new(move |p| {
                let q = sub(p, dc);
                let height = dot(u, q);
                let rho = length(sub(q, scale(u, height)));
                if rho <= dr {
                    height.abs()
                } else {
                    length([height, rho - dr, 0.0])
                }
            }),
            reach: big(dc) + dr,
            condition: 1.0,
        }
    };
    let (k, cc): (usize, [f64; 3]) = (cyl.axis as usize, exact(cyl.center));
    let (h, cr): (f64, f64) = (cyl.half_height.into(), cyl.radius.into());
    let cylinder = Surface {
        distance: Box::new(move |p| {
            let rel = sub(p, cc);
            let z = rel[k].abs();
            let mut across = rel;
            across[k] = 0.0;
            let rho = length(across);
            match (z <= h, rho <= cr) {
                (true, true) => (cr - rho).min(h - z),
                (true, false) => rho - cr,
                (false, true) => z - h,
                (false, false) => length([rho - cr, z - h, 0.0]),
            }
        }),
        reach: big(cc) + h + cr,
        condition: 1.0,
    };
    let (k, pc): (usize, [f64; 3]) = (cap.axis as usize, exact(cap.center));
    let (h, pr): (f64, f64) = (cap.half_length.into(), cap.radius.into());
    let capsule = Surface {
        distance: Box::new(move |p| {
            let mut rel = sub(p, pc);
            rel[k] -= rel[k].clamp(-h, h);
            (length(rel) - pr).abs()
        }),
        reach: big(pc) + h + pr,
        condition: 1.0,
    };
    let (oc, axes, oh) = (
        exact(obb.center),
        obb.axes.map(exact),
        exact(obb.half_extents),
    );
    let oriented = Surface {
        distance: Box::new(move |p| {
            // In the box's frame, scaled by its largest value so that no square underflows.
            let rel = sub(p, oc);
            let q = axes.map(|a| dot(a, rel));
            let outside = [0, 1, 2].map(|i| (q[i].abs() - oh[i]).max(0.0));
            if outside == [0.0; 3] {
                (0..3).fold(f64::INFINITY, |m, i| m.min(oh[i] - q[i].abs()))
            } else {
                length(outside)
            }
        }),
        reach: big(oc) + big(oh) * 3.0,
        condition: 1.0,
    };
    [
        sphere,
        plane,
        tri(),
        tri(),
        tri(),
        tri(),
        tri(),
        cuboid,
        disc,
        cylinder,
        capsule,
        oriented,
        cone_surface(cone),
    ]
}

/// A cone's surface for [`off_surface`]: in the half-plane of the axis and the point, the
/// distance from the side (apex to rim) or the base (rim to axis), whichever is nearer.
fn cone_surface<S: Float>(cone: &Cone<S>) -> Surface {
    let big = |v: [f64; 3]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (k, c): (usize, [f64; 3]) = (cone.axis as usize, exact(cone.center));
    let (h, r): (f64, f64) = (cone.half_height.into(), cone.radius.into());
    // The distance from (x, y) to the segment from a to b.
    let segment = |(x, y): (f64, f64), (ax, ay): (f64, f64), (bx, by): (f64, f64)| {
        let (ex, ey) = (bx - ax, by - ay);
        let s = (((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey)).clamp(0.0, 1.0);
        length([x - ax - s * ex, y - ay - s * ey, 0.0])
    };
    Surface {
        distance: Box::new(move |p| {
            let rel = sub(p, c);
            let z = rel[k];
            let mut across = rel;
            across[k] = 0.0;
            // In units of the cone's size: its squares would underflow or overflow.
            let size = h + r;
            let (x, y, hs, rs) = (length(across) / size, z / size, h / size, r / size);
            let side = segment((x, y), (0.0, hs), (rs, -hs));
            size * side.min(segment((x, y), (0.0, -hs), (rs, -hs)))
        }),
        reach: big(c) + h + r,
        condition: 1.0,
    }
}

/// `|v|`, scaled by its largest component first: `f64` squares of `f32` or scaled `f64` values
/// would underflow or overflow.
fn length(v: [f64; 3]) -> f64 {
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * norm(v.map(|x| x / m))
}

/// How far a hit's point lies from its shape's surface, if farther than its rounding allows:
/// floats 64ε of `|O| + |tD|` and the shape's reach (times a triangle's `κ`), and a few
/// `MIN_POSITIVE`: beyond every kernel's `t` bound and band, at any margin; fixed point two
/// steps and two per unit of `|D|`.
fn off_surface<S: Float>(case: &Case<S>, hit: &Hit<S>, surface: &Surface) -> Option<f64> {
    let distance = (surface.distance)(exact(hit.point));
    let (o, d) = (exact(case.ray.origin), exact(case.ray.direction));
    let t: f64 = hit.t.into();
    let allowed = if S::FIXED {
        S::EPSILON * (2.0 + 2.0 * d.iter().fold(0.0f64, |m, x| m.max(x.abs())))
    } else {
        let scale = length(o) + length(d) * t.abs() + surface.reach;
        let tiny = if S::NAME == "f32" {
            f64::from(f32::MIN_POSITIVE)
        } else {
            f64::MIN_POSITIVE
        };
        64.0 * S::EPSILON * scale * surface.condition.max(1.0) + 4.0 * tiny
    };
    // A `NaN` distance (a degenerate shape's plane) checks nothing.
    (distance > allowed).then_some(distance)
}

/// A tally per kernel, each with its band for the type (in [`measured!`]'s order).
fn tallies(bounds: [(&'static str, ErrorBound); 13]) -> Vec<Kernel> {
    bounds
        .into_iter()
        .map(|(name, bound)| Kernel {
            name,
            band: bound.band,
            counts: Default::default(),
        })
        .collect()
}

fn run_all(seed: u64, cases: usize) -> Vec<Kernel> {
    let mut kernels = tallies(measured!(f32));
    let mut rng = Rng::new(seed);
    for k in 0..cases {
        let family = [Family::Scaled, Family::Mixed, Family::Wild][k % 3];
        let raw = draw(&mut rng, family);
        let case = Case::<f32>::new(raw.origin, raw.direction, raw.t.0, raw.t.1);
        let q = case.query();
        let shapes = shapes_of::<f32>(&raw);
        let each = outcomes_of(&q, &shapes);
        let outcomes = per_kernel(each.each_ref());
        let (sphere, plane, tri, cuboid, disc, cyl, cap, obb, cone) = shapes;
        let domains = float_domains(
            &Limits::of::<f32>(),
            exact(case.ray.origin),
            exact(case.ray.direction),
            (exact(sphere.center), sphere.radius.into()),
            (exact(plane.normal), plane.offset.into()),
            [tri.v0, tri.v1, tri.v2].map(exact),
            [cuboid.min, cuboid.max].map(exact),
            (exact(disc.center), exact(disc.normal), disc.radius.into()),
            (
                exact(cyl.center),
                cyl.axis as usize,
                cyl.half_height.into(),
                cyl.radius.into(),
            ),
            (
                exact(obb.center),
                obb.axes.map(exact),
                exact(obb.half_extents),
            ),
            roots(&outcomes),
        );
        let shapes = (sphere, plane, tri, cuboid, disc, cyl, cap, obb, cone);
        tally_case(&mut kernels, k % 3, &case, shapes, outcomes, domains);
    }
    kernels
}

#[test]
fn f32_across_the_exponent_range() {
    let kernels = run_all(0x5eed_0001, CASES);
    let wrong = report("f32", &kernels);
    assert_eq!(
        wrong, 0,
        "wrong hits or misses, disagreements, [T, T] misses"
    );
}

/// `f64` across its exponent range: the oracle's double-double would overflow there, so the
/// cases are the **scaled** family only, whose truth is the unit-scale case's. Each case's
/// lengths are multiplied by `2^a`, its direction by `2^b` and the plane's normal by `2^c`
/// (`a`, `b`, `c` uniform over `f64`'s exponents); a case whose scaling is not exact (it
/// overflowed or fell into the subnormals) is skipped, since its geometry changed.
#[test]
fn f64_scaled_across_the_exponent_range() {
    use isect::Scalar;
    let mut kernels = tallies(measured!(f64));
    let mut rng = Rng::new(0x5eed_0064);
    let mut skipped = 0;
    let exponent = |rng: &mut Rng| (rng.next_u64() % 2098) as i32 - 1074;
    let mut case_number = 0;
    while case_number < CASES {
        let unit = unit_case(&mut rng);
        let (a, b, c) = (exponent(&mut rng), exponent(&mut rng), exponent(&mut rng));
        let exact = |x: f64, k: i32| {
            let y = x.scale_pow2(k);
            (y.is_finite() && y.scale_pow2(-k) == x).then_some(y)
        };
        let scaled = |v: [f64; 3], k: i32| -> Option<[f64; 3]> {
            Some([exact(v[0], k)?, exact(v[1], k)?, exact(v[2], k)?])
        };
        let normal = sub(unit.points[1], unit.points[0]);
        let offset = -dot(normal, unit.points[0]);
        let parts = (|| {
            Some((
                scaled(unit.origin, a)?,
                scaled(unit.direction, b)?,
                [
                    scaled(unit.points[0], a)?,
                    scaled(unit.points[1], a)?,
                    scaled(unit.points[2], a)?,
                ],
                exact(unit.length, a)?,
                (scaled(normal, c)?, exact(offset, a + c)?),
                (exact(unit.t.0, a - b)?, exact(unit.t.1, a - b)?),
            ))
        })();
        let Some((origin, direction, points, radius, (n, d), (t0, t1))) = parts else {
            skipped += 1;
            continue;
        };
        case_number += 1;
        let q = Case::<f64>::new(unit.origin, unit.direction, unit.t.0, unit.t.1).query();
        let case = Case::<f64>::new(origin, direction, t0, t1);
        let sphere = Sphere::new(vec(points[0]), radius);
        let sphere_out = ray_sphere(&q, unit.points[0], unit.length);
        let plane = Plane::new(vec(n), d);
        let plane_out = ray_plane(&q, normal, offset);
        let tri = Triangle::new(vec(points[0]), vec(points[1]), vec(points[2]));
        let tri_out = ray_triangle(&q, unit.points, isect::triangle::Culling::Off);
        let [lo, hi] = cuboid_of(&points);
        let cuboid = Cuboid::new(vec(lo), vec(hi));
        let unit_box = cuboid_of(&unit.points);
        let cuboid_out = ray_cuboid(&q, unit_box[0], unit_box[1]);
        let disc = Disc::new(vec(points[0]), vec(n), radius);
        let disc_out = ray_disc(&q, unit.points[0], normal, unit.length);
        let unit_cyl = cylinder_of(&unit.points, unit.length);
        let cyl = cylinder::<f64>(cylinder_of(&points, radius));
        let cyl_out = ray_cylinder(&q, unit_cyl.0, unit_cyl.1, unit_cyl.2, unit_cyl.3);
        let cap = capsule::<f64>(cylinder_of(&points, radius));
        let cap_out = ray_capsule(&q, unit_cyl.0, unit_cyl.1, unit_cyl.2, unit_cyl.3);
        // The unit case's oriented box, its centre and half extents scaled (the axes are
        // scale-free): skipped unless exact, as the points are.
        let unit_obb = oriented_of(&unit.points);
        let Some((obb_c, obb_h)) = scaled(unit_obb.0, a).zip(scaled(unit_obb.2, a)) else {
            skipped += 1;
            continue;
        };
        let obb = oriented::<f64>((obb_c, unit_obb.1, obb_h));
        let obb_out = ray_oriented_box(&q, unit_obb.0, unit_obb.1, unit_obb.2);
        let cone = cone::<f64>(cylinder_of(&points, radius));
        let cone_out = ray_cone(&q, unit_cyl.0, unit_cyl.1, unit_cyl.2, unit_cyl.3);
        let outcomes = per_kernel([
            &sphere_out,
            &plane_out,
            &tri_out,
            &cuboid_out,
            &disc_out,
            &cyl_out,
            &cap_out,
            &obb_out,
            &cone_out,
        ]);
        // The domains from the unit case, its quantities scaled by the case's exponents.
        let limits = Limits {
            scale: (a, b, c),
            ..Limits::of::<f64>()
        };
        let domains = float_domains(
            &limits,
            unit.origin,
            unit.direction,
            (unit.points[0], unit.length),
            (normal, offset),
            unit.points,
            unit_box,
            (unit.points[0], normal, unit.length),
            unit_cyl,
            unit_obb,
            roots(&outcomes),
        );
        tally_case(
            &mut kernels,
            0,
            &case,
            (sphere, plane, tri, cuboid, disc, cyl, cap, obb, cone),
            outcomes,
            domains,
        );
    }
    println!(
        "f64 scaled: {CASES} cases; {skipped} more drawn and skipped (their scaling was not exact)"
    );
    let wrong = report("f64", &kernels);
    assert!(kernels.iter().all(|k| k.counts[0].hits > 1000));
    assert_eq!(
        wrong, 0,
        "wrong hits or misses, disagreements, [T, T] misses"
    );
}

/// A value of any bit length the fixed-point type `S` holds, either sign (steps `2^k` to
/// `2^31`, the top ones beyond the domain), or zero, or now and then the invalid value.
fn any_bits<S: Float>(rng: &mut Rng) -> f64 {
    if rng.chance(0.03) {
        return 0.0;
    }
    if rng.chance(0.01) {
        return f64::NAN;
    }
    let k = (rng.next_u64() % 32) as i32;
    let steps = ((1.0 + rng.unit()) * 2f64.powi(k)).floor();
    steps * S::EPSILON * rng.sign()
}

/// The three families for a fixed-point type: a unit case scaled by `2^a` in length and `2^b`
/// in direction for `a`, `b` across the type's bit range (then rounded to it, so the geometry
/// is whatever the rounding left), with some or all components replaced by [`any_bits`].
fn draw_fixed<S: Float>(rng: &mut Rng, family: Family) -> Raw {
    let bits = -S::EPSILON.log2() as i32;
    let power = |rng: &mut Rng| 2f64.powi((rng.next_u64() % 32) as i32 - bits);
    draw_scaled(rng, family, &power, &any_bits::<S>)
}

/// Every kernel in a fixed-point type on 10⁶ cases across its whole bit range, checked against
/// the oracle (exact there: the type's values convert exactly and its range is small); the
/// same counts and assertions as for `f32`.
fn fixed_across_the_bit_range<S: Float>(
    seed: u64,
    bounds: [(&'static str, ErrorBound); 13],
) -> Vec<Kernel>
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    let mut kernels = tallies(bounds);
    let mut rng = Rng::new(seed);
    for k in 0..CASES {
        let family = [Family::Scaled, Family::Mixed, Family::Wild][k % 3];
        let raw = draw_fixed::<S>(&mut rng, family);
        let case = Case::<S>::new(raw.origin, raw.direction, raw.t.0, raw.t.1);
        let q = case.query();
        let shapes = shapes_of::<S>(&raw);
        let each = outcomes_of(&q, &shapes);
        let outcomes = per_kernel(each.each_ref());
        let (sphere, plane, tri, cuboid, disc, cyl, cap, obb, cone) = shapes;
        let normal = plane.normal;
        // The fixed-point domain: coordinates, direction and radius within `DOMAIN`, the
        // plane's coefficients and the interval valid.
        let inside =
            |v: Vec3<S>| (v.x.outside_domain() | v.y.outside_domain() | v.z.outside_domain()) == 0;
        let valid = |x: S| x.outside_range() == 0;
        let ray_in = inside(case.ray.origin)
            && inside(case.ray.direction)
            && valid(case.interval.min)
            && valid(case.interval.max);
        let sphere_in = inside(sphere.center) && sphere.radius.outside_domain() == 0;
        let plane_in = [plane.normal.x, plane.normal.y, plane.normal.z, plane.offset]
            .into_iter()
            .all(valid);
        let tri_in = inside(tri.v0) && inside(tri.v1) && inside(tri.v2);
        let cuboid_in = inside(cuboid.min) && inside(cuboid.max);
        let normal_valid = [normal.x, normal.y, normal.z].into_iter().all(valid);
        let disc_in = sphere_in && normal_valid;
        let cyl_in = inside(cyl.center)
            && cyl.half_height.outside_domain() == 0
            && cyl.radius.outside_domain() == 0;
        // The capsule's segment ends too: its balls' centres.
        let end = |top: bool| {
            let mut e = cap.center;
            let k = cap.axis;
            e[k] = if top {
                e[k] + cap.half_length
            } else {
                e[k] - cap.half_length
            };
            e
        };
        let cap_in = inside(cap.center)
            && cap.half_length.outside_domain() == 0
            && cap.radius.outside_domain() == 0
            && inside(end(true))
            && inside(end(false));
        let obb_in =
            inside(obb.center) && inside(obb.half_extents) && obb.axes.into_iter().all(inside);
        // The cone has the cylinder's parts.
        let cone_in = cyl_in;
        let domains = [
            sphere_in, plane_in, tri_in, tri_in, tri_in, tri_in, tri_in, cuboid_in, disc_in,
            cyl_in, cap_in, obb_in, cone_in,
        ]
        .map(|d| d && ray_in);
        let shapes = (sphere, plane, tri, cuboid, disc, cyl, cap, obb, cone);
        tally_case(&mut kernels, k % 3, &case, shapes, outcomes, domains);
    }
    kernels
}

/// Prints the families' counts per kernel and returns the number of failures: wrong hits,
/// wrong misses inside the domain, disagreements and `[T, T]` misses.
fn report(type_name: &str, kernels: &[Kernel]) -> usize {
    let mut wrong = 0;
    for kernel in kernels {
        let families = ["scaled", "mixed", "wild"].iter().zip(&kernel.counts);
        for (family, c) in families.filter(|(_, c)| c.cases > 0) {
            println!(
                "{type_name} {:<16} {family:<7} cases {:>7} hits {:>7} unclear {:>6} wrong hits {:>5} (≥1000 bands {:>5}) wrong misses {:>6} (in the domain {}) disagreements {} [T,T] misses {}",
                kernel.name,
                c.cases,
                c.hits,
                c.unclear,
                c.wrong_hits,
                c.far_wrong_hits,
                c.wrong_misses,
                c.misses_in_domain,
                c.disagreements,
                c.requery_failures
            );
            for f in &c.first {
                println!("    {f}");
            }
            if c.off_surface > 0 {
                println!("    {} hits off the surface", c.off_surface);
            }
            wrong += c.wrong_hits
                + c.misses_in_domain
                + c.disagreements
                + c.requery_failures
                + c.off_surface;
        }
        // One line per kernel for `.ci/extreme-table`, which writes the README's table.
        let sum = |f: fn(&Count) -> usize| kernel.counts.iter().map(f).sum::<usize>();
        println!(
            "table {type_name} {} {} {} {} {}",
            kernel.name,
            sum(|c| c.cases),
            sum(|c| c.wrong_hits),
            sum(|c| c.wrong_misses),
            sum(|c| c.misses_in_domain)
        );
    }
    wrong
}

/// Runs [`fixed_across_the_bit_range`] and asserts as the `f32` test does.
fn fixed_test<S: Float>(seed: u64, bounds: [(&'static str, ErrorBound); 13])
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    let kernels = fixed_across_the_bit_range::<S>(seed, bounds);
    let hits = |k: &Kernel| k.counts.iter().all(|c| c.hits > 100);
    assert!(kernels.iter().all(hits));
    let wrong = report(S::NAME, &kernels);
    assert_eq!(
        wrong, 0,
        "wrong hits or misses, disagreements, [T, T] misses"
    );
}

#[test]
fn q16_across_the_bit_range() {
    fixed_test::<isect::fixed_point::Q16>(0x5eed_0016, measured!(isect::fixed_point::Q16));
}

#[test]
fn q24_across_the_bit_range() {
    fixed_test::<isect::fixed_point::Q24>(0x5eed_0024, measured!(isect::fixed_point::Q24));
}

/// At ordinary scales, 10⁵ cases per type: a hit at `t = T` is also a hit on `[T, T]`, on
/// `[min, T]` and on `[T, ∞)`, in every type (fixed point decides the interval exactly on the
/// root rounded to its step, the `t` it reports).
#[test]
fn requery_at_ordinary_scales() {
    use isect::fixed_point::{Q16, Q24};
    fn run<S: Float>(seed: u64) -> Vec<(&'static str, usize, usize)>
    where
        PreparedTriangle<S>: From<Triangle<S>>,
    {
        let mut rng = Rng::new(seed);
        let mut out: Vec<(&'static str, usize, usize)> =
            kernel_names().iter().map(|n| (*n, 0, 0)).collect();
        for _ in 0..100_000 {
            let raw = unit_case(&mut rng);
            let u = S::UNIT;
            let s3 = |p: [f64; 3]| scale(p, 4.0 * u);
            let case = Case::<S>::new(
                s3(raw.origin),
                scale(raw.direction, 1.0 / norm(raw.direction)),
                raw.t.0.max(0.0) * 4.0 * u,
                f64::INFINITY,
            );
            let sphere = Sphere::new(vec(s3(raw.points[0])), S::round(raw.length * 4.0 * u));
            let plane = Plane::new(
                vec(sub(raw.points[1], raw.points[0])),
                S::round(-dot(sub(raw.points[1], raw.points[0]), s3(raw.points[0]))),
            );
            let tri = Triangle::new(
                vec(s3(raw.points[0])),
                vec(s3(raw.points[1])),
                vec(s3(raw.points[2])),
            );
            let [lo, hi] = cuboid_of(&raw.points.map(s3));
            let cuboid = Cuboid::new(vec(lo), vec(hi));
            let disc = Disc::new(sphere.center, plane.normal, sphere.radius);
            let parts = cylinder_of(&raw.points.map(s3), raw.length * 4.0 * u);
            let runs = kernels_on((
                sphere,
                plane,
                tri,
                cuboid,
                disc,
                cylinder(parts),
                capsule(parts),
                oriented(oriented_of(&raw.points.map(s3))),
                cone(parts),
            ));
            for (slot, run) in out.iter_mut().zip(runs) {
                if let Some(hit) = run(&case.ray, case.interval).0 {
                    slot.1 += 1;
                    let containing = [
                        Interval::new(hit.t, hit.t),
                        Interval::new(case.interval.min, hit.t),
                        Interval::new(hit.t, Interval::<S>::FORWARD.max),
                    ];
                    if containing.iter().any(|&i| run(&case.ray, i).0.is_none()) {
                        slot.2 += 1;
                    }
                }
            }
        }
        out
    }
    for (name, r) in [
        ("q16", run::<Q16>(1)),
        ("q24", run::<Q24>(2)),
        ("f32", run::<f32>(3)),
        ("f64", run::<f64>(4)),
    ] {
        for (k, hits, fails) in r {
            println!("{name} {k:<16} hits {hits:>6} re-query misses {fails}");
            assert!(hits > 1000);
            assert_eq!(fails, 0, "{name} {k}");
        }
    }
}
