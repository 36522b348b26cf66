//! Differential tests: the sphere kernel against the reference oracle.

mod common;

use common::*;
use isect::fixed_point::{Q16, Q24};
use isect::reference::ray_sphere;
use isect::{ErrorBound, Hit, Interval, Measured, Shape, Sphere, Vec3};

#[derive(Clone, Copy, Debug)]
enum Distribution {
    /// Spheres and rays spread over a box, aimed near the sphere or anywhere.
    Uniform,
    /// Small spheres 10 to 10⁴ radii from the origin.
    Far,
    /// Rays passing within 10⁻¹ radii of the silhouette, down to the type's precision.
    Grazing,
    /// Origins on the surface (as close as the type allows) or inside.
    Inside,
    /// Uniform cases scaled by a random power of ten.
    Scaled,
}

fn generate<S: Float>(rng: &mut Rng, dist: Distribution) -> (Sphere<S>, Case<S>) {
    use Distribution::*;
    let mut scale_by = S::UNIT;
    let (center, radius, origin, aim) = match dist {
        Uniform | Scaled => {
            let c = rng.in_cube(10.0);
            let r = rng.log_range(0.1, 5.0);
            let o = rng.in_cube(30.0);
            let aim = if rng.chance(0.6) {
                add(c, rng.in_ball(1.3 * r))
            } else {
                rng.in_cube(30.0)
            };
            if matches!(dist, Scaled) {
                scale_by *= 10f64.powf(rng.range(-S::SCALE_EXPONENT, S::SCALE_EXPONENT));
            }
            (c, r, o, aim)
        }
        Far => {
            let c = rng.in_cube(10.0);
            let r = rng.log_range(1e-3, 10.0);
            let o = add(
                c,
                scale(
                    rng.unit_vector(),
                    // Within the fixed-point domain, where the exact kernels answer.
                    (r * rng.log_range(10.0, 1e4))
                        .min(S::RANGE)
                        .min(within_domain::<S>(20.0)),
                ),
            );
            (c, r, o, add(c, rng.in_ball(1.2 * r)))
        }
        Grazing => {
            let c = rng.in_cube(10.0);
            let r = rng.log_range(0.1, 5.0);
            let u = rng.unit_vector();
            let w = perpendicular(rng, u);
            let p = r * (1.0 + rng.sign() * 10f64.powf(-rng.range(1.0, S::digits() + 0.5)));
            let touch = add(c, scale(w, p));
            (c, r, sub(touch, scale(u, r * rng.range(2.0, 100.0))), touch)
        }
        Inside => {
            let c = rng.in_cube(10.0);
            let r = rng.log_range(0.1, 5.0);
            let o = if rng.chance(0.5) {
                add(c, scale(rng.unit_vector(), r))
            } else {
                add(c, rng.in_ball(0.999 * r))
            };
            (c, r, o, add(o, rng.unit_vector()))
        }
    };
    let s = |a: [f64; 3]| scale(a, scale_by);
    let (direction, t_aim) = S::aim(rng, sub(aim, origin), scale_by);
    let (t_min, t_max) = interval_near(rng, t_aim);
    let sphere = Sphere::new(vec(s(center)), S::round(radius * scale_by));
    (sphere, Case::new(s(origin), direction, t_min, t_max))
}

/// A sphere kernel under test: `(closest_hit, any_hit)` for one case.
type Kernel<S> = fn(&Sphere<S>, &Case<S>) -> (Option<Hit<S>>, bool);

fn crate_kernel<S: Float>(sphere: &Sphere<S>, case: &Case<S>) -> (Option<Hit<S>>, bool) {
    (
        sphere.closest_hit(&case.ray, case.interval),
        sphere.any_hit(&case.ray, case.interval),
    )
}

/// Checks `kernel` on one distribution: the first failure, if any.
fn check<S: Float>(
    dist: Distribution,
    seed: u64,
    bound: ErrorBound,
    kernel: Kernel<S>,
) -> Result<(), String> {
    let mut rng = Rng::new(seed);
    let share = match dist {
        Distribution::Grazing | Distribution::Inside => 0.75,
        _ => 0.05,
    };
    let mut tally = Tally::new::<S>("sphere", &format!("{dist:?}"), bound).allow_band(share);
    for _ in 0..CASES {
        let (sphere, case) = generate::<S>(&mut rng, dist);
        let outcome = ray_sphere(&case.query(), exact(sphere.center), sphere.radius.into());
        let (closest, any) = kernel(&sphere, &case);
        let describe = || format!("{sphere:?} {:?} {:?}", case.ray, case.interval);
        let shape = Measures::Sphere {
            radius: sphere.radius.into(),
        };
        tally.check(&case, closest, any, &outcome, shape, &describe)?;
    }
    tally.finish();
    Ok(())
}

macro_rules! differential {
    ($($name:ident: $t:ty, $dist:ident, $seed:expr, $bound:expr;)*) => {$(
        #[test]
        fn $name() {
            if let Err(e) = check::<$t>(Distribution::$dist, $seed, $bound, crate_kernel) {
                panic!("{e}");
            }
        }
    )*};
}

differential! {
    f32_uniform: f32, Uniform, 1, Sphere::<f32>::ERROR_BOUND;
    f32_far: f32, Far, 2, Sphere::<f32>::ERROR_BOUND;
    f32_grazing: f32, Grazing, 3, Sphere::<f32>::ERROR_BOUND;
    f32_inside: f32, Inside, 4, Sphere::<f32>::ERROR_BOUND;
    f32_scaled: f32, Scaled, 5, Sphere::<f32>::ERROR_BOUND;
    f64_uniform: f64, Uniform, 11, Sphere::<f64>::ERROR_BOUND;
    f64_far: f64, Far, 12, Sphere::<f64>::ERROR_BOUND;
    f64_grazing: f64, Grazing, 13, Sphere::<f64>::ERROR_BOUND;
    f64_inside: f64, Inside, 14, Sphere::<f64>::ERROR_BOUND;
    f64_scaled: f64, Scaled, 15, Sphere::<f64>::ERROR_BOUND;
    q16_uniform: Q16, Uniform, 16, Sphere::<Q16>::ERROR_BOUND;
    q16_far: Q16, Far, 17, Sphere::<Q16>::ERROR_BOUND;
    q16_grazing: Q16, Grazing, 18, Sphere::<Q16>::ERROR_BOUND;
    q16_inside: Q16, Inside, 19, Sphere::<Q16>::ERROR_BOUND;
    q24_uniform: Q24, Uniform, 26, Sphere::<Q24>::ERROR_BOUND;
    q24_far: Q24, Far, 27, Sphere::<Q24>::ERROR_BOUND;
    q24_grazing: Q24, Grazing, 28, Sphere::<Q24>::ERROR_BOUND;
    q24_inside: Q24, Inside, 29, Sphere::<Q24>::ERROR_BOUND;
}

/// The first root in the interval of `a t² + 2b t + c = 0`, by the school formula, as an f32
/// hit on `sphere`: the textbook kernel the negative controls below feed to the harness.
fn school_formula(
    sphere: &Sphere<f32>,
    case: &Case<f32>,
    a: f32,
    b: f32,
    disc: f32,
) -> (Option<Hit<f32>>, bool) {
    let i: Interval<f32> = case.interval;
    let hit = (disc >= 0.0)
        .then(|| [(-b - disc.sqrt()) / a, (-b + disc.sqrt()) / a])
        .and_then(|roots| {
            roots
                .into_iter()
                .zip([true, false])
                .find(|&(t, _)| i.contains(t))
        })
        .and_then(|(t, front_face)| {
            let point = case.ray.at(t);
            Some(Hit {
                t,
                point,
                normal: (point - sphere.center).try_normalize()?,
                front_face,
                barycentric: None,
            })
        });
    (hit, hit.is_some())
}

/// The lecture's formula as printed: `|D| = 1` assumed and `Δ = 4[(A−C)·D]² − 4(A−C)² + r²`.
fn lecture_kernel(sphere: &Sphere<f32>, case: &Case<f32>) -> (Option<Hit<f32>>, bool) {
    let f: Vec3<f32> = case.ray.origin - sphere.center;
    let b = f.dot(case.ray.direction);
    let delta = 4.0 * b * b - 4.0 * f.length_squared() + sphere.radius * sphere.radius;
    // Δ is the full discriminant: halve its root for the quarter form used above.
    school_formula(sphere, case, 1.0, b, delta / 4.0)
}

/// The textbook form with the sign fixed and any direction length, but the naive `b² − ac`.
fn naive_kernel(sphere: &Sphere<f32>, case: &Case<f32>) -> (Option<Hit<f32>>, bool) {
    let d = case.ray.direction;
    let f = case.ray.origin - sphere.center;
    let (a, b) = (d.length_squared(), f.dot(d));
    let c = f.length_squared() - sphere.radius * sphere.radius;
    school_formula(sphere, case, a, b, b * b - a * c)
}

/// Runs the harness on `kernel` and returns its failure message, if it failed.
fn failure(dist: Distribution, kernel: Kernel<f32>) -> Option<String> {
    check::<f32>(dist, 1, Sphere::<f32>::ERROR_BOUND, kernel).err()
}

#[test]
fn the_harness_rejects_the_lecture_formula_as_printed() {
    let message =
        failure(Distribution::Uniform, lecture_kernel).expect("the sign slip went unnoticed");
    assert!(message.contains("disagrees"), "{message}");
}

#[test]
fn the_harness_rejects_the_naive_discriminant_on_far_spheres() {
    let message =
        failure(Distribution::Far, naive_kernel).expect("the cancellation went unnoticed");
    assert!(
        message.contains("disagrees") || message.contains("above bound"),
        "{message}"
    );
    // On nearby spheres its errors are larger than the crate's bound, not its hit/miss.
    assert!(failure(Distribution::Uniform, naive_kernel).is_some());
}
