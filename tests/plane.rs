//! Differential tests: the plane kernel against the reference oracle.

mod common;

use common::*;
use isect::fixed_point::{Q16, Q24};
use isect::reference::ray_plane;
use isect::{ErrorBound, Measured, Plane};

#[derive(Clone, Copy, Debug)]
enum Distribution {
    /// Planes and rays spread over a box, non-unit normals.
    Uniform,
    /// Rays within 10⁻¹ radians of parallel, down to the type's precision.
    Grazing,
    /// Origins on the plane (as close as the type allows).
    OnPlane,
    /// Planes and origins 10 to 10⁴ units from the coordinate origin.
    Far,
    /// Uniform cases scaled by a random power of ten.
    Scaled,
}

fn generate<S: Float>(rng: &mut Rng, dist: Distribution) -> (Plane<S>, Case<S>) {
    use Distribution::*;
    let unit = rng.unit_vector();
    let normal = scale(unit, rng.log_range(0.1, 10.0));
    let anchor = match dist {
        // Within the fixed-point domain, where the exact kernels answer (beyond it they miss).
        Far => scale(
            rng.unit_vector(),
            rng.log_range(10.0, 1e4)
                .min(S::RANGE)
                .min(within_domain::<S>(40.0)),
        ),
        _ => rng.in_cube(10.0),
    };
    let scale_by = match dist {
        Scaled => S::UNIT * 10f64.powf(rng.range(-S::SCALE_EXPONENT, S::SCALE_EXPONENT)),
        _ => S::UNIT,
    };
    let target = add(
        anchor,
        scale(perpendicular(rng, unit), rng.range(0.0, 20.0)),
    );
    let (origin, aim) = match dist {
        Grazing => {
            // Leave the plane at a tiny angle from a point 1 to 100 units away along it.
            let along = perpendicular(rng, unit);
            let angle = 10f64.powf(-rng.range(1.0, S::digits() + 0.5));
            let dir = add(along, scale(unit, angle * rng.sign()));
            (sub(target, scale(dir, rng.range(1.0, 100.0))), target)
        }
        OnPlane => (target, add(target, rng.unit_vector())),
        Far => (add(anchor, rng.in_cube(30.0)), target),
        _ => {
            let o = add(anchor, rng.in_cube(30.0));
            let aim = if rng.chance(0.7) {
                target
            } else {
                add(o, rng.unit_vector())
            };
            (o, aim)
        }
    };
    let s = |a: [f64; 3]| scale(a, scale_by);
    let (direction, t_aim) = S::aim(rng, sub(aim, origin), scale_by);
    let (t_min, t_max) = interval_near(rng, t_aim);
    let offset = -dot(normal, s(anchor));
    let plane = Plane::new(vec(normal), S::round(offset));
    (plane, Case::new(s(origin), direction, t_min, t_max))
}

fn run<S: Float>(dist: Distribution, seed: u64, bound: ErrorBound) {
    let share = match dist {
        Distribution::Grazing | Distribution::OnPlane => 0.75,
        _ => 0.05,
    };
    differential::<S, _>(
        ("plane", &format!("{dist:?}")),
        (seed, share),
        bound,
        |rng| generate::<S>(rng, dist),
        |shape, query| ray_plane(query, exact(shape.normal), shape.offset.into()),
        |_| Measures::Plane,
    );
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
    f32_uniform: f32, Uniform, 21, Plane::<f32>::ERROR_BOUND;
    f32_grazing: f32, Grazing, 22, Plane::<f32>::ERROR_BOUND;
    f32_on_plane: f32, OnPlane, 23, Plane::<f32>::ERROR_BOUND;
    f32_far: f32, Far, 24, Plane::<f32>::ERROR_BOUND;
    f32_scaled: f32, Scaled, 25, Plane::<f32>::ERROR_BOUND;
    f64_uniform: f64, Uniform, 31, Plane::<f64>::ERROR_BOUND;
    f64_grazing: f64, Grazing, 32, Plane::<f64>::ERROR_BOUND;
    f64_on_plane: f64, OnPlane, 33, Plane::<f64>::ERROR_BOUND;
    f64_far: f64, Far, 34, Plane::<f64>::ERROR_BOUND;
    f64_scaled: f64, Scaled, 35, Plane::<f64>::ERROR_BOUND;
    q16_uniform: Q16, Uniform, 36, Plane::<Q16>::ERROR_BOUND;
    q16_grazing: Q16, Grazing, 37, Plane::<Q16>::ERROR_BOUND;
    q16_on_plane: Q16, OnPlane, 38, Plane::<Q16>::ERROR_BOUND;
    q16_far: Q16, Far, 39, Plane::<Q16>::ERROR_BOUND;
    q24_uniform: Q24, Uniform, 46, Plane::<Q24>::ERROR_BOUND;
    q24_grazing: Q24, Grazing, 47, Plane::<Q24>::ERROR_BOUND;
    q24_on_plane: Q24, OnPlane, 48, Plane::<Q24>::ERROR_BOUND;
    q24_far: Q24, Far, 49, Plane::<Q24>::ERROR_BOUND;
}
