//! Differential tests: the sphere kernel against the reference oracle.

mod common;

use common::*;
use isect::reference::ray_sphere;
use isect::{ErrorBound, Shape, Sphere, sphere};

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
    let mut scale_by = 1.0;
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
                scale_by = 10f64.powf(rng.range(-S::SCALE_EXPONENT, S::SCALE_EXPONENT));
            }
            (c, r, o, aim)
        }
        Far => {
            let c = rng.in_cube(10.0);
            let r = rng.log_range(1e-3, 10.0);
            let o = add(c, scale(rng.unit_vector(), r * rng.log_range(10.0, 1e4)));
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
    // Positions and direction share the scale, so t does not change with it.
    let speed = rng.log_range(1e-2, 1e2);
    let s = |a: [f64; 3]| scale(a, scale_by);
    let direction = s(scale(sub(aim, origin), speed));
    let (t_min, t_max) = interval_near(rng, 1.0 / speed);
    let sphere = Sphere::new(vec(s(center)), S::round(radius * scale_by));
    (sphere, Case::new(s(origin), direction, t_min, t_max))
}

fn run<S: Float>(dist: Distribution, seed: u64, bound: ErrorBound) {
    let mut rng = Rng::new(seed);
    let share = match dist {
        Distribution::Grazing | Distribution::Inside => 0.75,
        _ => 0.05,
    };
    let mut tally = Tally::new::<S>("sphere", &format!("{dist:?}"), bound).allow_band(share);
    for _ in 0..CASES {
        let (sphere, case) = generate::<S>(&mut rng, dist);
        let outcome = ray_sphere(&case.query(), exact(sphere.center), sphere.radius.into());
        let closest = sphere.closest_hit(&case.ray, case.interval);
        let any = sphere.any_hit(&case.ray, case.interval);
        let describe = || format!("{sphere:?} {:?} {:?}", case.ray, case.interval);
        tally.check(&case, closest, any, &outcome, None, &describe);
    }
    tally.finish();
}

macro_rules! differential {
    ($($name:ident: $t:ty, $dist:ident, $seed:expr, $bound:expr;)*) => {$(
        #[test]
        fn $name() {
            run::<$t>(Distribution::$dist, $seed, $bound);
        }
    )*};
}

differential! {
    f32_uniform: f32, Uniform, 1, sphere::ERROR_BOUND_F32;
    f32_far: f32, Far, 2, sphere::ERROR_BOUND_F32;
    f32_grazing: f32, Grazing, 3, sphere::ERROR_BOUND_F32;
    f32_inside: f32, Inside, 4, sphere::ERROR_BOUND_F32;
    f32_scaled: f32, Scaled, 5, sphere::ERROR_BOUND_F32;
    f64_uniform: f64, Uniform, 11, sphere::ERROR_BOUND_F64;
    f64_far: f64, Far, 12, sphere::ERROR_BOUND_F64;
    f64_grazing: f64, Grazing, 13, sphere::ERROR_BOUND_F64;
    f64_inside: f64, Inside, 14, sphere::ERROR_BOUND_F64;
    f64_scaled: f64, Scaled, 15, sphere::ERROR_BOUND_F64;
}
