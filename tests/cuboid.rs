//! Differential tests: the box kernel against the reference oracle.

mod common;

use common::*;
use isect::cuboid::Cuboid;
use isect::fixed_point::{Q16, Q24};
use isect::reference::ray_cuboid;
use isect::{ErrorBound, Measured};

#[derive(Clone, Copy, Debug)]
enum Distribution {
    /// Boxes and rays spread over a region, aimed near the box or anywhere.
    Uniform,
    /// Rays aimed at a point on an edge or a corner, moved off it by 10⁻¹ down to the type's
    /// precision of the box's size.
    Edges,
    /// Origins inside the box or on its faces.
    Inside,
    /// Axis-aligned rays and rays with one or two zero direction components; flat boxes.
    Axes,
    /// Uniform cases scaled by a random power of ten.
    Scaled,
}

/// A point of the box `c ± h` on an edge (two coordinates on their bounds) or a corner.
fn on_edge(rng: &mut Rng, c: [f64; 3], h: [f64; 3]) -> [f64; 3] {
    let free = if rng.chance(0.3) {
        3
    } else {
        (rng.next_u64() % 3) as usize
    };
    let mut p = [0.0; 3];
    for i in 0..3 {
        p[i] = if i == free {
            c[i] + h[i] * rng.range(-1.0, 1.0)
        } else {
            c[i] + h[i] * rng.sign()
        };
    }
    p
}

fn generate<S: Float>(rng: &mut Rng, dist: Distribution) -> (Cuboid<S>, Case<S>) {
    use Distribution::*;
    let mut scale_by = S::UNIT;
    let c = rng.in_cube(10.0);
    let mut h = [0; 3].map(|_| rng.log_range(0.05, 5.0));
    let (origin, aim) = match dist {
        Uniform | Scaled | Axes => {
            let o = rng.in_cube(30.0);
            let aim = if rng.chance(0.6) {
                add(c, [0, 1, 2].map(|i| h[i] * rng.range(-1.3, 1.3)))
            } else {
                rng.in_cube(30.0)
            };
            if matches!(dist, Scaled) {
                scale_by *= 10f64.powf(rng.range(-S::SCALE_EXPONENT, S::SCALE_EXPONENT));
            }
            (o, aim)
        }
        Edges => {
            let size = norm(h);
            let off = scale(
                rng.unit_vector(),
                size * 10f64.powf(-rng.range(1.0, S::digits() + 0.5)),
            );
            let target = add(on_edge(rng, c, h), off);
            let o = add(
                target,
                scale(rng.unit_vector(), size * rng.range(1.5, 30.0)),
            );
            (o, target)
        }
        Inside => {
            let o = if rng.chance(0.3) {
                // On a face.
                let mut p = add(c, [0, 1, 2].map(|i| h[i] * rng.range(-1.0, 1.0)));
                let axis = (rng.next_u64() % 3) as usize;
                p[axis] = c[axis] + h[axis] * rng.sign();
                p
            } else {
                add(c, [0, 1, 2].map(|i| h[i] * rng.range(-0.999, 0.999)))
            };
            (o, add(o, rng.unit_vector()))
        }
    };
    let s = |a: [f64; 3]| scale(a, scale_by);
    let (mut direction, t_aim) = S::aim(rng, sub(aim, origin), scale_by);
    let mut origin = s(origin);
    if matches!(dist, Axes) {
        // Zero one or two direction components; start inside the slabs they leave, or not.
        let keep = (rng.next_u64() % 3) as usize;
        for i in 0..3 {
            if i != keep && rng.chance(0.7) {
                direction[i] = 0.0;
                if rng.chance(0.8) {
                    origin[i] = (c[i] + h[i] * rng.range(-1.1, 1.1)) * scale_by;
                }
            }
        }
        if rng.chance(0.2) {
            h[(rng.next_u64() % 3) as usize] = 0.0;
        }
    }
    let (t_min, t_max) = interval_near(rng, t_aim);
    let cuboid = Cuboid::new(vec(s(sub(c, h))), vec(s(add(c, h))));
    (cuboid, Case::new(origin, direction, t_min, t_max))
}

fn run<S: Float>(dist: Distribution, seed: u64, bound: ErrorBound) {
    let share = match dist {
        Distribution::Edges => 0.75,
        Distribution::Inside | Distribution::Axes => 0.3,
        _ => 0.05,
    };
    differential::<S, _>(
        ("cuboid", &format!("{dist:?}")),
        (seed, share),
        bound,
        |rng| generate::<S>(rng, dist),
        |shape, query| ray_cuboid(query, exact(shape.min), exact(shape.max)),
        |_| Measures::Cuboid,
    );
}

shape_tests! {
    Cuboid;
    f32_uniform: f32, Uniform, 51;
    f32_edges: f32, Edges, 52;
    f32_inside: f32, Inside, 53;
    f32_axes: f32, Axes, 54;
    f32_scaled: f32, Scaled, 55;
    f64_uniform: f64, Uniform, 61;
    f64_edges: f64, Edges, 62;
    f64_inside: f64, Inside, 63;
    f64_axes: f64, Axes, 64;
    f64_scaled: f64, Scaled, 65;
    q16_uniform: Q16, Uniform, 66;
    q16_edges: Q16, Edges, 67;
    q16_inside: Q16, Inside, 68;
    q16_axes: Q16, Axes, 69;
    q24_uniform: Q24, Uniform, 76;
    q24_edges: Q24, Edges, 77;
    q24_inside: Q24, Inside, 78;
    q24_axes: Q24, Axes, 79;
}
