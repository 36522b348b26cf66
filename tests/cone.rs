//! Differential tests: the cone kernel against the reference oracle.

mod common;

use common::*;
use isect::cone::Cone;
use isect::fixed_point::{Q16, Q24};
use isect::reference::ray_cone;
use isect::{ErrorBound, Measured};

#[derive(Clone, Copy, Debug)]
enum Distribution {
    /// Cones and rays spread over a region, aimed near the cone or anywhere.
    Uniform,
    /// Rays aimed at the side's silhouette, the rim, the apex or the base's plane, moved off it
    /// by 10⁻¹ down to the type's precision of the cone's size.
    Edges,
    /// Origins inside the cone or on its surface.
    Inside,
    /// Rays along the axis or across it (a zero direction component or two), or along the
    /// side's slope.
    Axes,
    /// Uniform cases scaled by a random power of ten.
    Scaled,
    /// Small cones (down to a few fixed-point steps) and short directions (down to a few
    /// steps a unit of `t`): the side's roots of few digits.
    Short,
}

fn generate<S: Float>(rng: &mut Rng, dist: Distribution) -> (Cone<S>, Case<S>) {
    use Distribution::*;
    let mut scale_by = S::UNIT;
    let c = rng.in_cube(10.0);
    let (ax, k) = random_axis(rng);
    let h = rng.log_range(0.05, 5.0);
    let r = rng.log_range(0.05, 5.0);
    let size = h + r;
    let (origin, aim) = match dist {
        Uniform | Scaled | Axes | Short => {
            let o = add(c, rng.in_cube(30.0));
            let aim = if rng.chance(0.6) {
                let z = h * rng.range(-1.3, 1.3);
                let rho = width(r, h, z) * rng.range(0.0, 1.3);
                across_axis(rng, c, k, rho, z)
            } else {
                rng.in_cube(30.0)
            };
            if matches!(dist, Scaled) {
                scale_by *= 10f64.powf(rng.range(-S::SCALE_EXPONENT, S::SCALE_EXPONENT));
            }
            if matches!(dist, Short) {
                scale_by *= 10f64.powf(-rng.range(0.0, 2.5));
            }
            (o, aim)
        }
        Edges => {
            let off = size * 10f64.powf(-rng.range(1.0, S::digits() + 0.5));
            let target = match rng.next_u64() % 4 {
                // The rim.
                0 => {
                    let (rho, z) = (r + off * rng.sign(), -h + off * rng.sign());
                    across_axis(rng, c, k, rho, z)
                }
                // The base's plane, inside the rim.
                1 => {
                    let (rho, z) = (r * rng.range(0.0, 1.0), -h + off * rng.sign());
                    across_axis(rng, c, k, rho, z)
                }
                // The apex.
                2 => {
                    let (rho, z) = (off * rng.range(0.0, 1.0), h + off * rng.sign());
                    across_axis(rng, c, k, rho, z)
                }
                // The side.
                _ => {
                    let z = h * rng.range(-1.0, 1.0);
                    let rho = width(r, h, z) + off * rng.sign();
                    across_axis(rng, c, k, rho, z)
                }
            };
            let o = if rng.chance(0.5) {
                // Across the axis: grazing the side where the target is on it.
                let mut e = [0.0; 3];
                e[k] = 1.0;
                let radial = sub(target, c);
                let mut tangent = [
                    e[1] * radial[2] - e[2] * radial[1],
                    e[2] * radial[0] - e[0] * radial[2],
                    e[0] * radial[1] - e[1] * radial[0],
                ];
                tangent = scale(tangent, 1.0 / norm(tangent));
                let tilt = add(tangent, scale(e, rng.range(-1.0, 1.0)));
                sub(target, scale(tilt, size * rng.range(1.5, 30.0)))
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
                // On the surface: the side or a cap.
                if rng.chance(0.5) {
                    let z = h * rng.range(-1.0, 1.0);
                    across_axis(rng, c, k, width(r, h, z), z)
                } else {
                    let rho = r * rng.range(0.0, 1.0);
                    across_axis(rng, c, k, rho, -h)
                }
            } else {
                let z = h * rng.range(-0.999, 0.999);
                let rho = width(r, h, z) * rng.range(0.0, 0.999);
                across_axis(rng, c, k, rho, z)
            };
            (o, add(o, rng.unit_vector()))
        }
    };
    let s = |a: [f64; 3]| scale(a, scale_by);
    let (mut direction, t_aim) = S::aim(rng, sub(aim, origin), scale_by);
    if matches!(dist, Distribution::Short) {
        // Down to eight steps a unit of `t` (a direction of about unit length before).
        let most = (0.5 / (8.0 * S::EPSILON)).log10().min(3.5);
        direction = scale(direction, 10f64.powf(-rng.range(0.0, most)));
    }
    let mut origin = s(origin);
    if matches!(dist, Axes) {
        let pick = rng.next_u64() % 3;
        if pick == 2 {
            // Along the side's slope (a leading coefficient near zero), from anywhere.
            let mut e = [0.0; 3];
            e[(k + 1) % 3] = r;
            e[k] = -2.0 * h * rng.sign();
            let speed = norm(direction);
            direction = scale(e, speed / norm(e));
        } else if pick == 0 {
            // Along the axis, from within the rim or near it.
            let keep = direction[k];
            direction = [0.0; 3];
            direction[k] = if keep == 0.0 { 1.0 } else { keep };
            if rng.chance(0.8) {
                let inside = {
                    let (rho, z) = (r * rng.range(0.0, 1.1), 0.0);
                    across_axis(rng, c, k, rho, z)
                };
                for i in (0..3).filter(|&i| i != k) {
                    origin[i] = inside[i] * scale_by;
                }
            }
        } else {
            // Parallel to the caps, within their slab or near it.
            direction[k] = 0.0;
            if rng.chance(0.8) {
                origin[k] = (c[k] + h * rng.range(-1.1, 1.1)) * scale_by;
            }
        }
    }
    let (t_min, t_max) = interval_near(rng, t_aim);
    let cone = Cone::new(
        vec(s(c)),
        ax,
        S::round(h * scale_by),
        S::round(r * scale_by),
    );
    (cone, Case::new(origin, direction, t_min, t_max))
}

/// The cone's radius at `z` along the axis from the centre (zero beyond the apex, `r` beyond
/// the base).
fn width(r: f64, h: f64, z: f64) -> f64 {
    r * ((h - z) / (2.0 * h)).clamp(0.0, 1.0)
}

fn run<S: Float>(dist: Distribution, seed: u64, bound: ErrorBound) {
    let share = match dist {
        Distribution::Edges => 0.75,
        Distribution::Inside | Distribution::Axes => 0.3,
        _ => 0.05,
    };
    differential::<S, _>(
        ("cone", &format!("{dist:?}")),
        (seed, share),
        bound,
        |rng| generate::<S>(rng, dist),
        |shape, query| {
            ray_cone(
                query,
                exact(shape.center),
                shape.axis as usize,
                shape.half_height.into(),
                shape.radius.into(),
            )
        },
        |_| Measures::Curved,
    );
}

shape_tests! {
    Cone;
    f32_uniform: f32, Uniform, 321;
    f32_edges: f32, Edges, 322;
    f32_inside: f32, Inside, 323;
    f32_axes: f32, Axes, 324;
    f32_scaled: f32, Scaled, 325;
    f32_short: f32, Short, 326;
    f64_uniform: f64, Uniform, 331;
    f64_edges: f64, Edges, 332;
    f64_inside: f64, Inside, 333;
    f64_axes: f64, Axes, 334;
    f64_scaled: f64, Scaled, 335;
    f64_short: f64, Short, 336;
    q16_uniform: Q16, Uniform, 341;
    q16_edges: Q16, Edges, 342;
    q16_inside: Q16, Inside, 343;
    q16_axes: Q16, Axes, 344;
    q16_short: Q16, Short, 345;
    q24_uniform: Q24, Uniform, 351;
    q24_edges: Q24, Edges, 352;
    q24_inside: Q24, Inside, 353;
    q24_axes: Q24, Axes, 354;
    q24_short: Q24, Short, 355;
}
