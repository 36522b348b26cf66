//! Differential tests: the disc kernel against the reference oracle.

mod common;

use common::*;
use isect::disc::Disc;
use isect::fixed_point::{Q16, Q24};
use isect::reference::ray_disc;
use isect::{ErrorBound, Measured};

#[derive(Clone, Copy, Debug)]
enum Distribution {
    /// Discs and rays spread over a region, aimed near the disc or anywhere.
    Uniform,
    /// Rays within 10⁻¹ radians of the disc's plane, down to the type's precision.
    Grazing,
    /// Rays aimed at the rim, moved off it by 10⁻¹ down to the type's precision of the radius.
    Rim,
    /// Uniform cases scaled by a random power of ten.
    Scaled,
}

fn generate<S: Float>(rng: &mut Rng, dist: Distribution) -> (Disc<S>, Case<S>) {
    use Distribution::*;
    let mut scale_by = S::UNIT;
    let c = rng.in_cube(10.0);
    let unit = rng.unit_vector();
    let normal = scale(unit, rng.log_range(0.1, 10.0));
    let r = rng.log_range(0.1, 5.0);
    let in_plane = |rng: &mut Rng, distance: f64| add(c, scale(perpendicular(rng, unit), distance));
    let (origin, aim) = match dist {
        Uniform | Scaled => {
            let aim = if rng.chance(0.6) {
                {
                    let k = r * rng.range(0.0, 1.3);
                    in_plane(rng, k)
                }
            } else {
                rng.in_cube(30.0)
            };
            if matches!(dist, Scaled) {
                scale_by *= 10f64.powf(rng.range(-S::SCALE_EXPONENT, S::SCALE_EXPONENT));
            }
            (add(c, rng.in_cube(30.0)), aim)
        }
        Grazing => {
            let target = {
                let k = r * rng.range(0.0, 1.3);
                in_plane(rng, k)
            };
            let along = perpendicular(rng, unit);
            let angle = 10f64.powf(-rng.range(1.0, S::digits() + 0.5));
            let dir = add(along, scale(unit, angle * rng.sign()));
            (sub(target, scale(dir, rng.range(1.0, 100.0))), target)
        }
        Rim => {
            let off = 1.0 + rng.sign() * 10f64.powf(-rng.range(1.0, S::digits() + 0.5));
            let target = in_plane(rng, r * off);
            (
                add(target, scale(rng.unit_vector(), rng.range(2.0, 30.0))),
                target,
            )
        }
    };
    let s = |a: [f64; 3]| scale(a, scale_by);
    let (direction, t_aim) = S::aim(rng, sub(aim, origin), scale_by);
    let (t_min, t_max) = interval_near(rng, t_aim);
    let disc = Disc::new(vec(s(c)), vec(normal), S::round(r * scale_by));
    (disc, Case::new(s(origin), direction, t_min, t_max))
}

fn run<S: Float>(dist: Distribution, seed: u64, bound: ErrorBound) {
    let share = match dist {
        Distribution::Grazing | Distribution::Rim => 0.75,
        _ => 0.05,
    };
    differential::<S, _>(
        ("disc", &format!("{dist:?}")),
        (seed, share),
        bound,
        |rng| generate::<S>(rng, dist),
        |shape, query| {
            ray_disc(
                query,
                exact(shape.center),
                exact(shape.normal),
                shape.radius.into(),
            )
        },
        |_| Measures::Plane,
    );
}

shape_tests! {
    Disc;
    f32_uniform: f32, Uniform, 81;
    f32_grazing: f32, Grazing, 82;
    f32_rim: f32, Rim, 83;
    f32_scaled: f32, Scaled, 84;
    f64_uniform: f64, Uniform, 91;
    f64_grazing: f64, Grazing, 92;
    f64_rim: f64, Rim, 93;
    f64_scaled: f64, Scaled, 94;
    q16_uniform: Q16, Uniform, 96;
    q16_grazing: Q16, Grazing, 97;
    q16_rim: Q16, Rim, 98;
    q24_uniform: Q24, Uniform, 106;
    q24_grazing: Q24, Grazing, 107;
    q24_rim: Q24, Rim, 108;
}
