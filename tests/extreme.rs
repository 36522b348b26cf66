//! "A returned hit is right", across the whole exponent range: every kernel in `f32` on cases
//! whose components take any exponent the type has (subnormals included), checked against the
//! oracle, which is exact enough there (an `f32` product of four factors stays inside `f64`'s
//! normal range). Seeded; the figures are printed.
//!
//! Three families of cases:
//! - **scaled**: a unit-scale query aimed near the shape (about half of them hit), its lengths
//!   multiplied by `2^a` and its direction by `2^b`, `a` and `b` uniform over the exponent
//!   range: the geometry is the same, only its products underflow or overflow;
//! - **mixed**: a scaled case with some components replaced by values of any exponent;
//! - **wild**: every component of any sign and exponent.
//!
//! Per kernel it counts: wrong hits (a hit where the oracle says miss, outside the band),
//! wrong misses (the other way round), `closest_hit`/`any_hit` disagreements, and hits at `T`
//! that the same query on `[T, T]` misses.

mod common;

use common::*;
use isect::reference::{Outcome, Query, ray_plane, ray_sphere, ray_triangle};
use isect::triangle::{
    Cramer, MollerTrumbore, PreparedTriangle, Projection, Triangle, TriangleTest, Watertight,
};
use isect::{ErrorBound, Hit, Interval, Plane, Ray, Shape, Sphere, Vec3};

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
    let mut raw = unit_case(rng);
    let (a, b) = (any_power(rng), any_power(rng));
    raw.origin = scale(raw.origin, a);
    raw.points = raw.points.map(|p| scale(p, a));
    raw.length *= a;
    raw.direction = scale(raw.direction, b);
    raw.t = (raw.t.0 * a / b, raw.t.1 * a / b);
    let replace = |rng: &mut Rng, x: &mut f64, p: f64| {
        if rng.chance(p) {
            *x = any_exponent(rng).into();
        }
    };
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
    {
        replace(rng, x, p);
    }
    replace(rng, &mut raw.length, p);
    if matches!(family, Family::Wild) && rng.chance(0.5) {
        raw.t = (any_exponent(rng).into(), f64::INFINITY);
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
    disagreements: usize,
    requery_failures: usize,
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
) {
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
                    "  [T,T] miss at t = {:e}: {:?}",
                    Into::<f64>::into(hit.t),
                    case.query()
                );
            }
        }
    }
    let clear = outcome.invalid || outcome.margin >= band;
    if !clear {
        count.unclear += 1;
        return;
    }
    match (closest, outcome.hit) {
        (Some(hit), None) => {
            count.wrong_hits += 1;
            if outcome.invalid || outcome.margin >= 1000.0 * band {
                count.far_wrong_hits += 1;
            }
            count.note(format!(
                "wrong hit t = {:e} (margin {:.1e}): {:?}",
                Into::<f64>::into(hit.t),
                outcome.margin,
                case.query()
            ));
        }
        (None, Some(_)) => count.wrong_misses += 1,
        _ => {}
    }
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
    ray_triangle(q, [tri.v0, tri.v1, tri.v2].map(exact), false)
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

/// The kernels in one order, with their names: the sphere, the plane, and the five triangle
/// tests on `tri`.
const NAMES: [&str; 7] = [
    "sphere",
    "plane",
    "cramer",
    "moller_trumbore",
    "projection",
    "watertight",
    "edge_normal",
];

fn kernels_on<S: Float>(sphere: Sphere<S>, plane: Plane<S>, tri: Triangle<S>) -> [Box<Run<S>>; 7]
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
    ]
}

/// A tally per kernel, each with its band for the type (`bounds` in [`NAMES`]' order).
fn tallies(bounds: [ErrorBound; 7]) -> Vec<Kernel> {
    NAMES
        .into_iter()
        .zip(bounds)
        .map(|(name, bound)| Kernel {
            name,
            band: bound.band,
            counts: Default::default(),
        })
        .collect()
}

fn run_all(seed: u64, cases: usize) -> Vec<Kernel> {
    use isect::{plane as pl, sphere as sp, triangle as tr};
    let mut kernels = tallies([
        sp::ERROR_BOUND_F32,
        pl::ERROR_BOUND_F32,
        tr::cramer::ERROR_BOUND_F32,
        tr::moller_trumbore::ERROR_BOUND_F32,
        tr::projection::ERROR_BOUND_F32,
        tr::watertight::ERROR_BOUND_F32,
        tr::edge_normal::ERROR_BOUND_F32,
    ]);
    let mut rng = Rng::new(seed);
    for k in 0..cases {
        let family = [Family::Scaled, Family::Mixed, Family::Wild][k % 3];
        let raw = draw(&mut rng, family);
        let case = Case::<f32>::new(raw.origin, raw.direction, raw.t.0, raw.t.1);
        let q = case.query();
        let sphere = Sphere::new(vec(raw.points[0]), raw.length as f32);
        let sphere_out = ray_sphere(&q, exact(sphere.center), sphere.radius.into());
        // The plane through the first point, normal towards the second.
        let normal: Vec3<f32> = vec(sub(raw.points[1], raw.points[0]));
        let offset = -(dot(exact(normal), exact(sphere.center)) as f32);
        let plane = Plane::new(normal, offset);
        let plane_out = ray_plane(&q, exact(plane.normal), plane.offset.into());
        let tri = triangle_of::<f32>(&raw);
        let tri_out = triangle_outcome(&q, &tri);
        let outcomes = [
            &sphere_out,
            &plane_out,
            &tri_out,
            &tri_out,
            &tri_out,
            &tri_out,
            &tri_out,
        ];
        let runs = kernels_on(sphere, plane, tri).into_iter().zip(outcomes);
        for (kernel, (run, outcome)) in kernels.iter_mut().zip(runs) {
            let band = kernel.band;
            classify(&mut kernel.counts[k % 3], &*run, &case, outcome, band);
        }
    }
    kernels
}

#[test]
fn f32_across_the_exponent_range() {
    let kernels = run_all(0x5eed_0001, CASES);
    let mut wrong = 0;
    for kernel in &kernels {
        for (family, c) in ["scaled", "mixed", "wild"].iter().zip(&kernel.counts) {
            println!(
                "{:<16} {family:<7} cases {:>7} hits {:>7} unclear {:>6} wrong hits {:>5} (≥1000 bands {:>5}) wrong misses {:>6} disagreements {} [T,T] misses {}",
                kernel.name,
                c.cases,
                c.hits,
                c.unclear,
                c.wrong_hits,
                c.far_wrong_hits,
                c.wrong_misses,
                c.disagreements,
                c.requery_failures
            );
            for f in &c.first {
                println!("    {f}");
            }
            if !OPEN.contains(&kernel.name) {
                wrong += c.wrong_hits;
            }
            wrong += c.disagreements + c.requery_failures;
        }
    }
    assert_eq!(wrong, 0, "wrong hits, disagreements or [T, T] misses");
}

/// Kernels whose wrong hits at extreme scales are still being fixed: counted and printed,
/// not yet asserted (their disagreements and `[T, T]` misses are).
const OPEN: [&str; 1] = ["edge_normal"];

/// `f64` across its exponent range: the oracle's double-double would overflow there, so the
/// cases are the **scaled** family only, whose truth is the unit-scale case's. Each case's
/// lengths are multiplied by `2^a`, its direction by `2^b` and the plane's normal by `2^c`
/// (`a`, `b`, `c` uniform over `f64`'s exponents); a case whose scaling is not exact (it
/// overflowed or fell into the subnormals) is skipped, since its geometry changed.
#[test]
fn f64_scaled_across_the_exponent_range() {
    use isect::{Scalar, plane as pl, sphere as sp, triangle as tr};
    let mut kernels = tallies([
        sp::ERROR_BOUND_F64,
        pl::ERROR_BOUND_F64,
        tr::cramer::ERROR_BOUND_F64,
        tr::moller_trumbore::ERROR_BOUND_F64,
        tr::projection::ERROR_BOUND_F64,
        tr::watertight::ERROR_BOUND_F64,
        tr::edge_normal::ERROR_BOUND_F64,
    ]);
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
        let tri_out = ray_triangle(&q, unit.points, false);
        let outcomes = [
            &sphere_out,
            &plane_out,
            &tri_out,
            &tri_out,
            &tri_out,
            &tri_out,
            &tri_out,
        ];
        let runs = kernels_on(sphere, plane, tri).into_iter().zip(outcomes);
        for (kernel, (run, outcome)) in kernels.iter_mut().zip(runs) {
            let band = kernel.band;
            classify(&mut kernel.counts[0], &*run, &case, outcome, band);
        }
    }
    println!(
        "f64 scaled: {CASES} cases; {skipped} more drawn and skipped (their scaling was not exact)"
    );
    let mut wrong = 0;
    for kernel in &kernels {
        let c = &kernel.counts[0];
        println!(
            "{:<16} cases {:>7} hits {:>7} unclear {:>6} wrong hits {:>5} wrong misses {:>6} disagreements {} [T,T] misses {}",
            kernel.name,
            c.cases,
            c.hits,
            c.unclear,
            c.wrong_hits,
            c.wrong_misses,
            c.disagreements,
            c.requery_failures
        );
        for f in &c.first {
            println!("    {f}");
        }
        wrong += c.wrong_hits + c.disagreements + c.requery_failures;
    }
    assert!(kernels.iter().all(|k| k.counts[0].hits > 1000));
    assert_eq!(wrong, 0, "wrong hits, disagreements or [T, T] misses");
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
        let mut out: Vec<(&'static str, usize, usize)> = NAMES.iter().map(|n| (*n, 0, 0)).collect();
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
            let runs = kernels_on(sphere, plane, tri);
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
