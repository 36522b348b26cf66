//! Differential tests: the oriented box kernel against the reference oracle.

mod common;

use common::*;
use isect::fixed_point::{Q16, Q24};
use isect::oriented_box::OrientedBox;
use isect::reference::ray_oriented_box;
use isect::{ErrorBound, Measured};

#[derive(Clone, Copy, Debug)]
enum Distribution {
    /// Turned boxes and rays spread over a region, aimed near the box or anywhere.
    Uniform,
    /// Rays aimed at a point on an edge or a corner, moved off it by 10⁻¹ down to the type's
    /// precision of the box's size.
    Edges,
    /// Origins inside the box or on its faces.
    Inside,
    /// Quarter turns (the axes a signed permutation) with rays along them, flat boxes.
    Axes,
    /// Uniform cases scaled by a random power of ten.
    Scaled,
}

/// The world point of local coordinates `p` in the frame of centre `c` and rows `r`.
fn world(c: [f64; 3], r: [[f64; 3]; 3], p: [f64; 3]) -> [f64; 3] {
    (0..3).fold(c, |w, i| add(w, scale(r[i], p[i])))
}

/// A local point on an edge (two coordinates on their bounds) or a corner of `±h`.
fn on_edge(rng: &mut Rng, h: [f64; 3]) -> [f64; 3] {
    let free = if rng.chance(0.3) {
        3
    } else {
        (rng.next_u64() % 3) as usize
    };
    let mut p = [0.0; 3];
    for i in 0..3 {
        p[i] = h[i]
            * if i == free {
                rng.range(-1.0, 1.0)
            } else {
                rng.sign()
            };
    }
    p
}

fn generate<S: Float>(rng: &mut Rng, dist: Distribution) -> (OrientedBox<S>, Case<S>) {
    use Distribution::*;
    let mut scale_by = S::UNIT;
    let c = rng.in_cube(10.0);
    let mut h = [0; 3].map(|_| rng.log_range(0.05, 5.0));
    let quarter = matches!(dist, Axes) && rng.chance(0.8);
    let r = rotation(rng, quarter);
    let local = |rng: &mut Rng, h: [f64; 3], k: f64| [0, 1, 2].map(|i| h[i] * rng.range(-k, k));
    let (origin, aim) = match dist {
        Uniform | Scaled | Axes => {
            let o = rng.in_cube(30.0);
            let aim = if rng.chance(0.6) {
                world(c, r, local(rng, h, 1.3))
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
            let target = add(world(c, r, on_edge(rng, h)), off);
            let o = add(
                target,
                scale(rng.unit_vector(), size * rng.range(1.5, 30.0)),
            );
            (o, target)
        }
        Inside => {
            let mut p = local(rng, h, 0.999);
            if rng.chance(0.3) {
                let axis = (rng.next_u64() % 3) as usize;
                p[axis] = h[axis] * rng.sign();
            }
            let o = world(c, r, p);
            (o, add(o, rng.unit_vector()))
        }
    };
    let s = |a: [f64; 3]| scale(a, scale_by);
    let (mut direction, t_aim) = S::aim(rng, sub(aim, origin), scale_by);
    let origin = s(origin);
    if matches!(dist, Axes) {
        // Along one or two of the box's axes, or across them; sometimes a flat box.
        let keep = (rng.next_u64() % 3) as usize;
        let length = norm(direction);
        let mut along = [0.0; 3];
        for (i, a) in along.iter_mut().enumerate() {
            if i == keep || rng.chance(0.3) {
                *a = rng.range(-1.0, 1.0);
            }
        }
        if rng.chance(0.7) {
            direction = scale(world([0.0; 3], r, along), length / norm(along).max(1e-300));
        }
        if rng.chance(0.2) {
            h[(rng.next_u64() % 3) as usize] = 0.0;
        }
    }
    let (t_min, t_max) = interval_near(rng, t_aim);
    let axes = r.map(vec::<S>);
    let shape = OrientedBox::new(vec(s(c)), axes, vec(s(h)));
    (shape, Case::new(origin, direction, t_min, t_max))
}

fn run<S: Float>(dist: Distribution, seed: u64, bound: ErrorBound) {
    let share = match dist {
        Distribution::Edges => 0.75,
        Distribution::Inside | Distribution::Axes => 0.3,
        _ => 0.05,
    };
    differential::<S, _>(
        ("oriented_box", &format!("{dist:?}")),
        (seed, share),
        bound,
        |rng| generate::<S>(rng, dist),
        |shape, query| {
            let axes = shape.axes.map(exact);
            ray_oriented_box(query, exact(shape.center), axes, exact(shape.half_extents))
        },
        |_| Measures::Cuboid,
    );
}

shape_tests! {
    OrientedBox;
    f32_uniform: f32, Uniform, 151;
    f32_edges: f32, Edges, 152;
    f32_inside: f32, Inside, 153;
    f32_axes: f32, Axes, 154;
    f32_scaled: f32, Scaled, 155;
    f64_uniform: f64, Uniform, 161;
    f64_edges: f64, Edges, 162;
    f64_inside: f64, Inside, 163;
    f64_axes: f64, Axes, 164;
    f64_scaled: f64, Scaled, 165;
    q16_uniform: Q16, Uniform, 166;
    q16_edges: Q16, Edges, 167;
    q16_inside: Q16, Inside, 168;
    q16_axes: Q16, Axes, 169;
    q24_uniform: Q24, Uniform, 176;
    q24_edges: Q24, Edges, 177;
    q24_inside: Q24, Inside, 178;
    q24_axes: Q24, Axes, 179;
}
