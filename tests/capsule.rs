//! Differential tests: the capsule kernel against the reference oracle.

mod common;

use common::*;
use isect::capsule::Capsule;
use isect::fixed_point::{Q16, Q24};
use isect::reference::ray_capsule;
use isect::{ErrorBound, Measured};

#[derive(Clone, Copy, Debug)]
enum Distribution {
    /// Capsules and rays spread over a region, aimed near the capsule or anywhere.
    Uniform,
    /// Rays aimed at the silhouette of the side or of a ball, a rim circle or a pole, moved
    /// off it by 10⁻¹ down to the type's precision of the capsule's size.
    Edges,
    /// Origins inside the capsule or on its surface.
    Inside,
    /// Rays along the axis or across it (a zero direction component or two); short capsules.
    Axes,
    /// Uniform cases scaled by a random power of ten.
    Scaled,
}

/// A point at distance `rho` from the end `c ± h·e_k` of the segment, on that end's side.
fn on_ball(rng: &mut Rng, c: [f64; 3], k: usize, h: f64, rho: f64) -> [f64; 3] {
    let top = rng.chance(0.5);
    let mut u = rng.unit_vector();
    if (u[k] < 0.0) == top {
        u[k] = -u[k];
    }
    let mut end = c;
    end[k] += if top { h } else { -h };
    add(end, scale(u, rho))
}

fn generate<S: Float>(rng: &mut Rng, dist: Distribution) -> (Capsule<S>, Case<S>) {
    use Distribution::*;
    let mut scale_by = S::UNIT;
    let c = rng.in_cube(10.0);
    let (ax, k) = random_axis(rng);
    let mut h = rng.log_range(0.05, 5.0);
    let r = rng.log_range(0.05, 5.0);
    let size = h + r;
    let (origin, aim) = match dist {
        Uniform | Scaled | Axes => {
            let o = add(c, rng.in_cube(30.0));
            let aim = if rng.chance(0.6) {
                let (rho, z) = (r * rng.range(0.0, 1.3), size * rng.range(-1.3, 1.3));
                across_axis(rng, c, k, rho, z)
            } else {
                rng.in_cube(30.0)
            };
            if matches!(dist, Scaled) {
                scale_by *= 10f64.powf(rng.range(-S::SCALE_EXPONENT, S::SCALE_EXPONENT));
            }
            (o, aim)
        }
        Edges => {
            let off = size * 10f64.powf(-rng.range(1.0, S::digits() + 0.5));
            // Off a ball's surface by less than its radius: still beyond the segment's end.
            let off_ball = off.min(0.5 * r);
            let target = match rng.next_u64() % 4 {
                // A rim circle, where the side meets a ball.
                0 => {
                    let (rho, z) = (r + off * rng.sign(), h * rng.sign());
                    across_axis(rng, c, k, rho, z)
                }
                // A ball's surface, near a pole or anywhere.
                1 => {
                    let rho = r + off_ball * rng.sign();
                    on_ball(rng, c, k, h, rho)
                }
                // A pole.
                2 => {
                    let mut p = c;
                    p[k] += (h + r + off_ball * rng.sign()) * rng.sign();
                    p
                }
                // The side.
                _ => {
                    let (rho, z) = (r + off * rng.sign(), h * rng.range(-1.0, 1.0));
                    across_axis(rng, c, k, rho, z)
                }
            };
            let o = if rng.chance(0.5) {
                // Grazing: across the segment's nearest point's offset, tilted.
                let mut nearest = c;
                nearest[k] = target[k].clamp(c[k] - h, c[k] + h);
                let radial = sub(target, nearest);
                let tangent = perpendicular(rng, scale(radial, 1.0 / norm(radial)));
                sub(target, scale(tangent, size * rng.range(1.5, 30.0)))
            } else {
                add(
                    target,
                    scale(rng.unit_vector(), size * rng.range(1.5, 30.0)),
                )
            };
            (o, target)
        }
        Inside => {
            let o = if rng.chance(0.3) {
                // On the surface: the side or a ball.
                if rng.chance(0.5) {
                    let (rho, z) = (r, h * rng.range(-1.0, 1.0));
                    across_axis(rng, c, k, rho, z)
                } else {
                    on_ball(rng, c, k, h, r)
                }
            } else if rng.chance(0.5) {
                let (rho, z) = (r * rng.range(0.0, 0.999), h * rng.range(-0.999, 0.999));
                across_axis(rng, c, k, rho, z)
            } else {
                let rho = r * rng.range(0.0, 0.999);
                on_ball(rng, c, k, h, rho)
            };
            (o, add(o, rng.unit_vector()))
        }
    };
    let s = |a: [f64; 3]| scale(a, scale_by);
    let (mut direction, t_aim) = S::aim(rng, sub(aim, origin), scale_by);
    let mut origin = s(origin);
    if matches!(dist, Axes) {
        if rng.chance(0.5) {
            // Along the axis, from within the radius or near it.
            let keep = direction[k];
            direction = [0.0; 3];
            direction[k] = if keep == 0.0 { 1.0 } else { keep };
            if rng.chance(0.8) {
                let rho = r * rng.range(0.0, 1.1);
                let inside = across_axis(rng, c, k, rho, 0.0);
                for i in (0..3).filter(|&i| i != k) {
                    origin[i] = inside[i] * scale_by;
                }
            }
        } else {
            // Perpendicular to the axis, within the segment's reach or near it.
            direction[k] = 0.0;
            if rng.chance(0.8) {
                origin[k] = (c[k] + (h + r) * rng.range(-1.1, 1.1)) * scale_by;
            }
        }
        if rng.chance(0.2) {
            h = 0.0;
        }
    }
    let (t_min, t_max) = interval_near(rng, t_aim);
    let capsule = Capsule::new(
        vec(s(c)),
        ax,
        S::round(h * scale_by),
        S::round(r * scale_by),
    );
    (capsule, Case::new(origin, direction, t_min, t_max))
}

fn run<S: Float>(dist: Distribution, seed: u64, bound: ErrorBound) {
    let share = match dist {
        Distribution::Edges => 0.75,
        Distribution::Inside | Distribution::Axes => 0.3,
        _ => 0.05,
    };
    differential::<S, _>(
        ("capsule", &format!("{dist:?}")),
        (seed, share),
        bound,
        |rng| generate::<S>(rng, dist),
        |shape, query| {
            ray_capsule(
                query,
                exact(shape.center),
                shape.axis as usize,
                shape.half_length.into(),
                shape.radius.into(),
            )
        },
        |shape| Measures::Sphere {
            radius: shape.radius.into(),
        },
    );
}

shape_tests! {
    Capsule;
    f32_uniform: f32, Uniform, 221;
    f32_edges: f32, Edges, 222;
    f32_inside: f32, Inside, 223;
    f32_axes: f32, Axes, 224;
    f32_scaled: f32, Scaled, 225;
    f64_uniform: f64, Uniform, 231;
    f64_edges: f64, Edges, 232;
    f64_inside: f64, Inside, 233;
    f64_axes: f64, Axes, 234;
    f64_scaled: f64, Scaled, 235;
    q16_uniform: Q16, Uniform, 241;
    q16_edges: Q16, Edges, 242;
    q16_inside: Q16, Inside, 243;
    q16_axes: Q16, Axes, 244;
    q24_uniform: Q24, Uniform, 251;
    q24_edges: Q24, Edges, 252;
    q24_inside: Q24, Inside, 253;
    q24_axes: Q24, Axes, 254;
}
