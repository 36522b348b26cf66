//! Differential tests: the parametric search on a sphere given by its angles, against the
//! analytic sphere of the reference oracle.
//!
//! Every hit is checked against what the search guarantees (its residual within the
//! tolerance, so its point on the sphere within the tolerance and the rounding); hits the
//! oracle has that the search misses, and hits on another root than the first, are counted
//! by the oracle's margin and printed, and must not occur outside the grazing band below.

mod common;

use common::*;
use isect::fixed_point::{Q16, Q24};
use isect::parametric::{Parametric, Subdivision};
use isect::reference::ray_sphere;
use isect::{Interval, Shape, Vec3};
use std::f64::consts::PI;

/// Outside this margin (the ray's distance from the silhouette relative to `|O| + r`, or a
/// root's from an interval end), the search must find the oracle's first root with the
/// settings below. Measured: none missed at any margin (each run prints the widest).
const BAND: f64 = 1e-4;

/// The sphere `|X| = UNIT` (the type's unit scene scale) by its angles (see [`angles`]), evaluated in `f64` and rounded to the type: `X` as
/// accurate as the type holds it.
fn ball<S: Float>(u: S, v: S) -> Vec3<S> {
    let (u, v) = angles::<S>(u, v);
    vec(scale(
        [u.sin() * v.cos(), u.sin() * v.sin(), u.cos()],
        S::UNIT,
    ))
}

fn ball_partials<S: Float>(u: S, v: S) -> [Vec3<S>; 2] {
    let (u, v) = angles::<S>(u, v);
    // d/du of UNIT·f(u/UNIT) is f′.
    [
        vec([u.cos() * v.cos(), u.cos() * v.sin(), -u.sin()]),
        vec([-u.sin() * v.sin(), u.sin() * v.cos(), 0.0]),
    ]
}

/// The angles of parameters `(u, v)`: the parameters run over `UNIT` times the angles' ranges,
/// so that a coarse fixed-point type (`Q24`, step 1/256) has as many steps across them as the
/// sphere of radius `UNIT` has across itself, as the module's docs advise.
fn angles<S: Float>(u: S, v: S) -> (f64, f64) {
    let (u, v): (f64, f64) = (u.into(), v.into());
    (u / S::UNIT, v / S::UNIT)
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
    let params = [
        Interval::new(S::round(0.0), S::round(PI * S::UNIT)),
        Interval::new(S::round(0.0), S::round(2.0 * PI * S::UNIT)),
    ];
    let one = S::round(1.0);
    let h = S::round(S::UNIT * if S::NAME == "f64" { 1e-7 } else { 1e-3 });
    let s = Parametric::new(ball::<S>, params, [one, one], search, h);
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
                // Relative to the query's length for floats, in the scene's units for fixed
                // point (whose step is absolute), as the crate's error bounds are.
                let along = (t - r.t).abs() * norm(q.direction) * cos;
                if along / scale_l > 1e-3 {
                    // Another root than the first.
                    other_root += 1;
                    widest_other = widest_other.max(outcome.margin);
                    if std::env::var("SHOW").is_ok() {
                        println!(
                            "other root {} got {t} margin {} L {} {}",
                            r.t,
                            outcome.margin,
                            outcome.scale,
                            describe()
                        );
                    } else {
                        assert!(outcome.margin < BAND, "other root {} {}", r.t, describe());
                    }
                    continue;
                }
                agreed += 1;
                max_t = max_t.max(if S::EXACT_HITS {
                    along
                } else {
                    along / scale_l
                });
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
    q24_outside: Q24, Outside, 531;
    q24_inside: Q24, Inside, 532;
    q24_grazing: Q24, Grazing, 533;
}

/// The sphere of radius `10^E` by its angles.
fn ball_at<S: Float, const E: i32>(u: S, v: S) -> Vec3<S> {
    let (u, v): (f64, f64) = (u.into(), v.into());
    let r = 10f64.powi(E);
    vec(scale([u.sin() * v.cos(), u.sin() * v.sin(), u.cos()], r))
}

/// A value of the type from 64 random bits: mostly any bit pattern (`NaN`, infinities,
/// subnormals, every exponent), sometimes a friendly value at the surface's scale.
fn wild<S: Float>(rng: &mut Rng, scale: f64) -> f64 {
    match rng.next_u64() % 4 {
        0 if S::NAME == "f32" => f64::from(f32::from_bits(rng.next_u64() as u32)),
        0 => f64::from_bits(rng.next_u64()),
        1 => 0.0,
        _ => rng.range(-3.0, 3.0) * scale,
    }
}

/// Rays across the whole exponent and bit range against spheres from `10^-E` to `10^E`: no
/// panic, `any_hit` agreeing, and every hit within its tolerance of the surface, so on the
/// sphere.
fn extreme<S: Float>(seed: u64, exponents: [i32; 3], surfaces: [fn(S, S) -> Vec3<S>; 3]) {
    let mut rng = Rng::new(seed);
    let eps = S::EPSILON;
    let (mut hits, mut missed) = ([0usize; 3], [0usize; 3]);
    let cases = 300_000;
    for i in 0..cases {
        let k = i % 3;
        let r = 10f64.powi(exponents[k]);
        let tol = r * 1e3 * eps;
        let search = Subdivision {
            levels: 8,
            boxes: 300,
            newton: 8,
            tolerance: S::round(tol),
        };
        let angles = [
            Interval::new(S::round(0.0), S::round(PI)),
            Interval::new(S::round(0.0), S::round(2.0 * PI)),
        ];
        let slope = S::round(r);
        let surface = Parametric::new(surfaces[k], angles, [slope, slope], search, S::round(1e-3));
        let mut v3 = |s: f64| {
            [
                wild::<S>(&mut rng, s),
                wild::<S>(&mut rng, s),
                wild::<S>(&mut rng, s),
            ]
        };
        let origin = v3(r);
        let direction = v3(1.0);
        let (t_min, t_max) = match rng.next_u64() % 4 {
            0 => (wild::<S>(&mut rng, 1.0), wild::<S>(&mut rng, 10.0)),
            _ => (0.0, f64::INFINITY),
        };
        let case = Case::<S>::new(origin, direction, t_min, t_max);
        let q = case.query();
        let closest = surface.closest_hit_uv(&case.ray, case.interval);
        assert_eq!(surface.any_hit(&case.ray, case.interval), closest.is_some());
        let Some((hit, [u, v])) = closest else {
            let outcome = ray_sphere(&q, [0.0; 3], S::round(r).into());
            if outcome.hit.is_some() && outcome.margin > 1e-3 {
                missed[k] += 1;
            }
            continue;
        };
        hits[k] += 1;
        let describe = || format!("{:?} {:?} r {r:e}", case.ray, case.interval);
        let t: f64 = hit.t.into();
        assert!(t >= q.t_min && t <= q.t_max, "{}", describe());
        assert!(
            exact(hit.point)
                .iter()
                .chain(&exact(hit.normal))
                .all(|x| x.is_finite())
        );
        assert!(
            (norm(exact(hit.normal)) - 1.0).abs() < 1e-4,
            "{}",
            describe()
        );
        let point = exact(case.ray.at(hit.t));
        let x = exact(surfaces[k](u, v));
        let residual = sub(point, x).iter().fold(0f64, |m, c| m.max(c.abs()));
        let rounding = 4.0 * eps * (norm(q.origin) + t.abs() * norm(q.direction) + r);
        assert!(
            residual <= tol + rounding,
            "residual {residual:e} {}",
            describe()
        );
        let off = (norm(scale(point, 1.0 / r)) - 1.0).abs() * r;
        assert!(
            off <= 2.0 * (tol + rounding) + 4.0 * eps * r,
            "off {off:e} {}",
            describe()
        );
    }
    println!(
        "parametric sphere extreme {}: {cases} rays, hits at radius 1e{} / 1e{} / 1e{}: {:?}, \
         every one within its tolerance of the sphere; missed where the oracle's margin \
         exceeds 10⁻³: {:?}",
        S::NAME,
        exponents[0],
        exponents[1],
        exponents[2],
        hits,
        missed
    );
}

#[test]
fn f32_at_every_scale() {
    extreme::<f32>(
        541,
        [-30, 0, 30],
        [ball_at::<f32, -30>, ball_at::<f32, 0>, ball_at::<f32, 30>],
    );
}

#[test]
fn f64_at_every_scale() {
    extreme::<f64>(
        542,
        [-300, 0, 300],
        [ball_at::<f64, -300>, ball_at::<f64, 0>, ball_at::<f64, 300>],
    );
}

#[test]
fn q16_across_the_bit_range() {
    extreme::<Q16>(
        543,
        [0, 1, 3],
        [ball_at::<Q16, 0>, ball_at::<Q16, 1>, ball_at::<Q16, 3>],
    );
}
