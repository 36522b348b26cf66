//! Differential tests: the parametric search on a sphere given by its angles, against the
//! analytic sphere of the reference oracle.
//!
//! Every hit is checked against what the search guarantees (its residual within the
//! tolerance, so its point on the sphere within the tolerance and the rounding); hits the
//! oracle has that the search misses, and hits on another root than the first, are counted
//! by the oracle's margin and printed, and must not occur outside the grazing band below.

mod common;

use common::*;
use isect::fixed_point::Q16;
use isect::parametric::{Parametric, Subdivision};
use isect::reference::ray_sphere;
use isect::{Interval, Shape, Vec3};
use std::f64::consts::PI;

/// Outside this margin (the ray's distance from the silhouette relative to `|O| + r`, or a
/// root's from an interval end), the search must find the oracle's first root with the
/// settings below. Measured: none missed at any margin (each run prints the widest).
const BAND: f64 = 1e-4;

/// The sphere `|X| = UNIT` (the type's unit scene scale) by its angles, evaluated in `f64` and rounded to the type: `X` as
/// accurate as the type holds it.
fn ball<S: Float>(u: S, v: S) -> Vec3<S> {
    let (u, v): (f64, f64) = (u.into(), v.into());
    vec(scale(
        [u.sin() * v.cos(), u.sin() * v.sin(), u.cos()],
        S::UNIT,
    ))
}

fn ball_partials<S: Float>(u: S, v: S) -> [Vec3<S>; 2] {
    let (u, v): (f64, f64) = (u.into(), v.into());
    [
        vec(scale(
            [u.cos() * v.cos(), u.cos() * v.sin(), -u.sin()],
            S::UNIT,
        )),
        vec(scale([-u.sin() * v.sin(), u.sin() * v.cos(), 0.0], S::UNIT)),
    ]
}

/// The tolerance per type: a few times what rounding `O + tD` and `X` leaves at `|O| ≤ 10`.
fn tolerance<S: Float>() -> f64 {
    match S::NAME {
        "f32" => 2e-5,
        "f64" => 1e-12,
        _ => 8.0 * S::EPSILON,
    }
}

fn surface<S: Float>(exact_partials: bool) -> Parametric<S> {
    let search = Subdivision {
        levels: 10,
        boxes: 1000,
        newton: 10,
        tolerance: S::round(tolerance::<S>()),
    };
    let angles = [
        Interval::new(S::round(0.0), S::round(PI)),
        Interval::new(S::round(0.0), S::round(2.0 * PI)),
    ];
    let one = S::round(S::UNIT);
    let h = S::round(if S::NAME == "f64" { 1e-7 } else { 1e-3 });
    let s = Parametric::new(ball::<S>, angles, [one, one], search, h);
    if exact_partials {
        s.with_partials(ball_partials::<S>)
    } else {
        s
    }
}

#[derive(Clone, Copy, Debug)]
enum Distribution {
    /// Origins outside the sphere, aimed near it or anywhere.
    Outside,
    /// Origins inside: the exit is the hit.
    Inside,
    /// Aimed at the silhouette, moved off it by 10⁻¹ down to the type's precision.
    Grazing,
}

fn generate<S: Float>(rng: &mut Rng, dist: Distribution) -> Case<S> {
    let (origin, aim) = match dist {
        Distribution::Outside => {
            let origin = scale(rng.unit_vector(), rng.range(1.2, 8.0));
            let aim = if rng.chance(0.7) {
                rng.in_ball(1.1)
            } else {
                rng.in_cube(5.0)
            };
            (origin, aim)
        }
        Distribution::Inside => (rng.in_ball(0.95), rng.in_cube(3.0)),
        Distribution::Grazing => {
            let origin = scale(rng.unit_vector(), rng.range(1.5, 8.0));
            let off = 1.0 + rng.sign() * 10f64.powf(-rng.range(1.0, S::digits() + 0.5));
            let aim = scale(perpendicular(rng, scale(origin, 1.0 / norm(origin))), off);
            (origin, aim)
        }
    };
    let (direction, t_aim) = S::aim(rng, sub(aim, origin), S::UNIT);
    let (t_min, t_max) = interval_near(rng, t_aim);
    Case::new(scale(origin, S::UNIT), direction, t_min, t_max)
}

fn run<S: Float>(dist: Distribution, seed: u64) {
    let mut rng = Rng::new(seed);
    let tol = tolerance::<S>();
    let eps = S::EPSILON;
    let (mut hits, mut agreed, mut max_t, mut max_normal, mut max_residual) =
        (0, 0, 0f64, 0f64, 0f64);
    let (mut missed_in_band, mut widest_miss, mut other_root, mut widest_other) =
        (0, 0f64, 0, 0f64);
    let (mut max_normal_differences, mut near_miss) = (0f64, 0);
    let cases = CASES / 5;
    for i in 0..cases {
        let case = generate::<S>(&mut rng, dist);
        let surface = surface::<S>(i % 2 == 0);
        let q = case.query();
        let outcome = ray_sphere(&q, [0.0; 3], S::UNIT);
        let closest = surface.closest_hit_uv(&case.ray, case.interval);
        let any = surface.any_hit(&case.ray, case.interval);
        assert_eq!(any, closest.is_some(), "{:?} {:?}", case.ray, case.interval);
        let describe = || format!("{dist:?} {:?} {:?}", case.ray, case.interval);
        if let Some((hit, [u, v])) = closest {
            hits += 1;
            let t: f64 = hit.t.into();
            assert!(t >= q.t_min && t <= q.t_max, "{}", describe());
            let n = exact(hit.normal);
            assert!(
                (norm(n) - 1.0).abs() < 64.0 * eps.max(1e-9),
                "{}",
                describe()
            );
            // The guarantee: O + tD within the tolerance of X(u, v), up to rounding O + tD.
            let point = add(q.origin, scale(q.direction, t));
            let x = exact(ball::<S>(u, v));
            let residual = sub(point, x).iter().fold(0f64, |m, c| m.max(c.abs()));
            let rounding = 4.0 * eps * (norm(q.origin) + t.abs() * norm(q.direction) + S::UNIT);
            assert!(
                residual <= tol + rounding,
                "residual {residual} {}",
                describe()
            );
            max_residual = max_residual.max(residual);
            // So the point is on the sphere within the tolerance and X's rounding.
            let off = (norm(point) - S::UNIT).abs();
            assert!(
                off <= 3f64.sqrt() * (tol + rounding) + eps,
                "off {off} {}",
                describe()
            );
        }
        let scale_l = outcome.scale;
        match (outcome.hit, closest) {
            (Some(r), Some((hit, _))) => {
                let t: f64 = hit.t.into();
                let cos = dot(r.normal, q.direction).abs() / norm(q.direction);
                let err = (t - r.t).abs() * norm(q.direction) * cos / scale_l;
                if err > 1e-3 {
                    // Another root than the first.
                    other_root += 1;
                    widest_other = widest_other.max(outcome.margin);
                    assert!(outcome.margin < BAND, "other root {} {}", r.t, describe());
                    continue;
                }
                agreed += 1;
                max_t = max_t.max(err);
                let normal_error = norm(sub(exact(hit.normal), r.normal)) / outcome.condition;
                if i % 2 == 0 {
                    max_normal = max_normal.max(normal_error);
                } else {
                    max_normal_differences = max_normal_differences.max(normal_error);
                }
            }
            (Some(_), None) => {
                assert!(
                    outcome.margin < BAND,
                    "missed, margin {} {}",
                    outcome.margin,
                    describe()
                );
                missed_in_band += 1;
                widest_miss = widest_miss.max(outcome.margin);
            }
            (None, Some(_)) => near_miss += 1,
            _ => {}
        }
    }
    let unit = eps;
    println!(
        "parametric sphere {dist:?} {}: {cases} cases, {hits} hits ({near_miss} where the sphere is missed by less than the tolerance), {agreed} on the first root; \
         t {:.2} {u}, normal {:.2} {u} over the condition (by differences {:.2} {u}), residual {:.2} {u} \
         (tolerance {:.0} {u}); {missed_in_band} missed and {other_root} on another root, all \
         with margin below {BAND} (widest at {widest_miss:.1e} and {widest_other:.1e})",
        S::NAME,
        max_t / unit,
        max_normal / unit,
        max_normal_differences / unit,
        max_residual / unit,
        tol / unit,
        u = if S::EXACT_HITS { "steps" } else { "ε" },
    );
}

macro_rules! tests {
    ($($name:ident: $t:ty, $dist:ident, $seed:expr;)*) => {$(
        #[test]
        fn $name() {
            run::<$t>(Distribution::$dist, $seed);
        }
    )*};
}

tests! {
    f32_outside: f32, Outside, 501;
    f32_inside: f32, Inside, 502;
    f32_grazing: f32, Grazing, 503;
    f64_outside: f64, Outside, 511;
    f64_inside: f64, Inside, 512;
    f64_grazing: f64, Grazing, 513;
    q16_outside: Q16, Outside, 521;
    q16_inside: Q16, Inside, 522;
    q16_grazing: Q16, Grazing, 523;
}
