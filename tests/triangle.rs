//! Differential tests: every triangle test against the reference oracle.

mod common;

use common::*;
use isect::fixed_point::{Q16, Q24};
use isect::reference::ray_triangle;
use isect::triangle::{
    Cramer, Culling, MollerTrumbore, PreparedTriangle, Projection, Triangle, Watertight,
};
use isect::{Hit, Measured, Vec3};

#[derive(Clone, Copy, Debug)]
enum Distribution {
    /// Triangles and rays spread over a box, aimed inside or near.
    Uniform,
    /// Slivers: the third vertex 10⁻¹ edge lengths off the opposite edge, down to 10 times the
    /// type's precision.
    Thin,
    /// Triangles of size 10⁻⁸ to 10⁻³ units with origins 1 to 10³ sizes away.
    Tiny,
    /// Rays aimed at points on edges and vertices, or 10⁻¹ edge lengths off them down to the
    /// type's precision.
    Edges,
    /// Origins on or within 10⁻¹ sizes of the triangle's plane, down to the type's precision.
    NearPlane,
    /// Rays within 10⁻¹ radians of the plane, down to the type's precision.
    Grazing,
    /// Uniform cases scaled by a random power of ten.
    Scaled,
}

/// The point with barycentric weights `(1 − a − b, a, b)`.
fn at(v: [[f64; 3]; 3], a: f64, b: f64) -> [f64; 3] {
    add(
        v[0],
        add(scale(sub(v[1], v[0]), a), scale(sub(v[2], v[0]), b)),
    )
}

fn generate<S: Float>(rng: &mut Rng, dist: Distribution) -> (Triangle<S>, Case<S>) {
    use Distribution::*;
    let size = match dist {
        Tiny => rng.log_range(S::TINY.0, S::TINY.1),
        _ => rng.log_range(0.1, 10.0),
    };
    let center = match dist {
        Tiny => rng.in_cube(10.0 * size),
        _ => rng.in_cube(10.0),
    };
    let mut v = [0; 3].map(|_| add(center, rng.in_ball(size)));
    if matches!(dist, Thin) {
        let lambda = rng.range(-0.2, 1.2);
        let along = at(v, lambda, 0.0);
        let e = norm(sub(v[1], v[0]));
        let off = scale(
            rng.unit_vector(),
            e * 10f64.powf(-rng.range(1.0, S::digits() - 1.0)),
        );
        v[2] = add(along, off);
    }
    let (a, b) = match dist {
        Edges => {
            let off = if rng.chance(0.3) {
                0.0
            } else {
                rng.sign() * 10f64.powf(-rng.range(1.0, S::digits() + 0.5))
            };
            let s = rng.unit();
            match rng.next_u64() % 4 {
                0 => (s, off),
                1 => (off, s),
                2 => (s + off, 1.0 - s),
                _ => {
                    [(off, off), (1.0 + off, 0.0), (0.0, 1.0 + off)][(rng.next_u64() % 3) as usize]
                }
            }
        }
        _ => (rng.range(-0.3, 1.3), rng.range(-0.3, 1.3)),
    };
    let target = at(v, a, b);
    let n = cross(sub(v[1], v[0]), sub(v[2], v[0]));
    let unit_n = scale(n, 1.0 / norm(n).max(f64::MIN_POSITIVE));
    let reach = match dist {
        Tiny => size * rng.log_range(1.0, 1e3),
        _ => rng.range(1.0, 30.0),
    };
    let origin = match dist {
        NearPlane => {
            let lift = size * rng.sign() * 10f64.powf(-rng.range(1.0, S::digits() + 0.5));
            let o = at(v, rng.range(-0.5, 1.5), rng.range(-0.5, 1.5));
            add(o, scale(unit_n, if rng.chance(0.3) { 0.0 } else { lift }))
        }
        Grazing => {
            let along = perpendicular(rng, unit_n);
            let angle = 10f64.powf(-rng.range(1.0, S::digits() + 0.5));
            let dir = add(along, scale(unit_n, angle * rng.sign()));
            sub(target, scale(dir, reach))
        }
        _ => add(target, scale(rng.unit_vector(), reach)),
    };
    let aim = match dist {
        NearPlane if rng.chance(0.5) => add(origin, rng.unit_vector()),
        _ => target,
    };
    let scale_by = match dist {
        Scaled => S::UNIT * 10f64.powf(rng.range(-S::SCALE_EXPONENT, S::SCALE_EXPONENT)),
        _ => S::UNIT,
    };
    let s = |p: [f64; 3]| scale(p, scale_by);
    let (direction, t_aim) = S::aim(rng, sub(aim, origin), scale_by);
    let (t_min, t_max) = interval_near(rng, t_aim);
    let culling = if rng.chance(0.25) {
        Culling::Back
    } else {
        Culling::Off
    };
    let tri = Triangle::new(vec(s(v[0])), vec(s(v[1])), vec(s(v[2]))).with_culling(culling);
    (tri, Case::new(s(origin), direction, t_min, t_max))
}

/// A triangle kernel under test: `(closest_hit, any_hit)` for one case.
type Kernel<S> = fn(&Triangle<S>, &Case<S>) -> (Option<Hit<S>>, bool);

/// A kernel's answers as a [`Kernel`].
fn kernel<S: Float, K: TriangleKernel<S>>(
    tri: &Triangle<S>,
    case: &Case<S>,
) -> (Option<Hit<S>>, bool) {
    K::answer(tri, &case.ray, case.interval)
}

/// Checks `kernel` on one distribution: the first failure, if any.
fn check<S: Float, K: Measured<S>>(
    dist: Distribution,
    seed: u64,
    kernel: Kernel<S>,
) -> Result<(), String> {
    let mut rng = Rng::new(seed);
    let bound = K::ERROR_BOUND;
    let share = match dist {
        // Fixed point's band is absolute: a tiny triangle is mostly band.
        Distribution::Tiny if S::FIXED => 0.5,
        Distribution::Uniform | Distribution::Scaled | Distribution::Tiny => 0.05,
        _ => 0.75,
    };
    let mut tally = Tally::new::<S>(K::NAME, &format!("{dist:?}"), bound).allow_band(share);
    for _ in 0..CASES {
        let (tri, case) = generate::<S>(&mut rng, dist);
        let vertices = [tri.v0, tri.v1, tri.v2].map(exact);
        let outcome = ray_triangle(&case.query(), vertices, tri.culling);
        let (closest, any) = kernel(&tri, &case);
        let describe = || format!("{tri:?} {:?} {:?}", case.ray, case.interval);
        tally.check(
            &case,
            closest,
            any,
            &outcome,
            Measures::triangle(&tri),
            &describe,
        )?;
    }
    tally.finish();
    Ok(())
}

macro_rules! differential {
    ($($name:ident: $t:ty, $kernel:expr, $method:ty, $dist:ident, $seed:expr;)*) => {$(
        #[test]
        fn $name() {
            if let Err(e) = check::<$t, $method>(Distribution::$dist, $seed, $kernel) {
                panic!("{e}");
            }
        }
    )*};
}

differential! {
    mt_f32_uniform: f32, kernel::<f32, MollerTrumbore>, MollerTrumbore, Uniform, 41;
    mt_f32_thin: f32, kernel::<f32, MollerTrumbore>, MollerTrumbore, Thin, 42;
    mt_f32_tiny: f32, kernel::<f32, MollerTrumbore>, MollerTrumbore, Tiny, 43;
    mt_f32_edges: f32, kernel::<f32, MollerTrumbore>, MollerTrumbore, Edges, 44;
    mt_f32_near_plane: f32, kernel::<f32, MollerTrumbore>, MollerTrumbore, NearPlane, 45;
    mt_f32_grazing: f32, kernel::<f32, MollerTrumbore>, MollerTrumbore, Grazing, 46;
    mt_f32_scaled: f32, kernel::<f32, MollerTrumbore>, MollerTrumbore, Scaled, 47;
    mt_f64_uniform: f64, kernel::<f64, MollerTrumbore>, MollerTrumbore, Uniform, 51;
    mt_f64_thin: f64, kernel::<f64, MollerTrumbore>, MollerTrumbore, Thin, 52;
    mt_f64_tiny: f64, kernel::<f64, MollerTrumbore>, MollerTrumbore, Tiny, 53;
    mt_f64_edges: f64, kernel::<f64, MollerTrumbore>, MollerTrumbore, Edges, 54;
    mt_f64_near_plane: f64, kernel::<f64, MollerTrumbore>, MollerTrumbore, NearPlane, 55;
    mt_f64_grazing: f64, kernel::<f64, MollerTrumbore>, MollerTrumbore, Grazing, 56;
    mt_f64_scaled: f64, kernel::<f64, MollerTrumbore>, MollerTrumbore, Scaled, 57;
    cramer_f32_uniform: f32, kernel::<f32, Cramer>, Cramer, Uniform, 41;
    cramer_f32_thin: f32, kernel::<f32, Cramer>, Cramer, Thin, 42;
    cramer_f32_tiny: f32, kernel::<f32, Cramer>, Cramer, Tiny, 43;
    cramer_f32_edges: f32, kernel::<f32, Cramer>, Cramer, Edges, 44;
    cramer_f32_near_plane: f32, kernel::<f32, Cramer>, Cramer, NearPlane, 45;
    cramer_f32_grazing: f32, kernel::<f32, Cramer>, Cramer, Grazing, 46;
    cramer_f32_scaled: f32, kernel::<f32, Cramer>, Cramer, Scaled, 47;
    cramer_f64_uniform: f64, kernel::<f64, Cramer>, Cramer, Uniform, 51;
    cramer_f64_thin: f64, kernel::<f64, Cramer>, Cramer, Thin, 52;
    cramer_f64_tiny: f64, kernel::<f64, Cramer>, Cramer, Tiny, 53;
    cramer_f64_edges: f64, kernel::<f64, Cramer>, Cramer, Edges, 54;
    cramer_f64_near_plane: f64, kernel::<f64, Cramer>, Cramer, NearPlane, 55;
    cramer_f64_grazing: f64, kernel::<f64, Cramer>, Cramer, Grazing, 56;
    cramer_f64_scaled: f64, kernel::<f64, Cramer>, Cramer, Scaled, 57;
    projection_f32_uniform: f32, kernel::<f32, Projection>, Projection, Uniform, 41;
    projection_f32_thin: f32, kernel::<f32, Projection>, Projection, Thin, 42;
    projection_f32_tiny: f32, kernel::<f32, Projection>, Projection, Tiny, 43;
    projection_f32_edges: f32, kernel::<f32, Projection>, Projection, Edges, 44;
    projection_f32_near_plane: f32, kernel::<f32, Projection>, Projection, NearPlane, 45;
    projection_f32_grazing: f32, kernel::<f32, Projection>, Projection, Grazing, 46;
    projection_f32_scaled: f32, kernel::<f32, Projection>, Projection, Scaled, 47;
    projection_f64_uniform: f64, kernel::<f64, Projection>, Projection, Uniform, 51;
    projection_f64_thin: f64, kernel::<f64, Projection>, Projection, Thin, 52;
    projection_f64_tiny: f64, kernel::<f64, Projection>, Projection, Tiny, 53;
    projection_f64_edges: f64, kernel::<f64, Projection>, Projection, Edges, 54;
    projection_f64_near_plane: f64, kernel::<f64, Projection>, Projection, NearPlane, 55;
    projection_f64_grazing: f64, kernel::<f64, Projection>, Projection, Grazing, 56;
    projection_f64_scaled: f64, kernel::<f64, Projection>, Projection, Scaled, 57;
    watertight_f32_uniform: f32, kernel::<f32, Watertight>, Watertight, Uniform, 41;
    watertight_f32_thin: f32, kernel::<f32, Watertight>, Watertight, Thin, 42;
    watertight_f32_tiny: f32, kernel::<f32, Watertight>, Watertight, Tiny, 43;
    watertight_f32_edges: f32, kernel::<f32, Watertight>, Watertight, Edges, 44;
    watertight_f32_near_plane: f32, kernel::<f32, Watertight>, Watertight, NearPlane, 45;
    watertight_f32_grazing: f32, kernel::<f32, Watertight>, Watertight, Grazing, 46;
    watertight_f32_scaled: f32, kernel::<f32, Watertight>, Watertight, Scaled, 47;
    watertight_f64_uniform: f64, kernel::<f64, Watertight>, Watertight, Uniform, 51;
    watertight_f64_thin: f64, kernel::<f64, Watertight>, Watertight, Thin, 52;
    watertight_f64_tiny: f64, kernel::<f64, Watertight>, Watertight, Tiny, 53;
    watertight_f64_edges: f64, kernel::<f64, Watertight>, Watertight, Edges, 54;
    watertight_f64_near_plane: f64, kernel::<f64, Watertight>, Watertight, NearPlane, 55;
    watertight_f64_grazing: f64, kernel::<f64, Watertight>, Watertight, Grazing, 56;
    watertight_f64_scaled: f64, kernel::<f64, Watertight>, Watertight, Scaled, 57;
    prepared_f32_uniform: f32, kernel::<f32, PreparedTriangle<f32>>, PreparedTriangle<f32>, Uniform, 41;
    prepared_f32_thin: f32, kernel::<f32, PreparedTriangle<f32>>, PreparedTriangle<f32>, Thin, 42;
    prepared_f32_tiny: f32, kernel::<f32, PreparedTriangle<f32>>, PreparedTriangle<f32>, Tiny, 43;
    prepared_f32_edges: f32, kernel::<f32, PreparedTriangle<f32>>, PreparedTriangle<f32>, Edges, 44;
    prepared_f32_near_plane: f32, kernel::<f32, PreparedTriangle<f32>>, PreparedTriangle<f32>, NearPlane, 45;
    prepared_f32_grazing: f32, kernel::<f32, PreparedTriangle<f32>>, PreparedTriangle<f32>, Grazing, 46;
    prepared_f32_scaled: f32, kernel::<f32, PreparedTriangle<f32>>, PreparedTriangle<f32>, Scaled, 47;
    prepared_f64_uniform: f64, kernel::<f64, PreparedTriangle<f64>>, PreparedTriangle<f64>, Uniform, 51;
    prepared_f64_thin: f64, kernel::<f64, PreparedTriangle<f64>>, PreparedTriangle<f64>, Thin, 52;
    prepared_f64_tiny: f64, kernel::<f64, PreparedTriangle<f64>>, PreparedTriangle<f64>, Tiny, 53;
    prepared_f64_edges: f64, kernel::<f64, PreparedTriangle<f64>>, PreparedTriangle<f64>, Edges, 54;
    prepared_f64_near_plane: f64, kernel::<f64, PreparedTriangle<f64>>, PreparedTriangle<f64>, NearPlane, 55;
    prepared_f64_grazing: f64, kernel::<f64, PreparedTriangle<f64>>, PreparedTriangle<f64>, Grazing, 56;
    prepared_f64_scaled: f64, kernel::<f64, PreparedTriangle<f64>>, PreparedTriangle<f64>, Scaled, 57;
    mt_q16_uniform: Q16, kernel::<Q16, MollerTrumbore>, MollerTrumbore, Uniform, 141;
    mt_q16_thin: Q16, kernel::<Q16, MollerTrumbore>, MollerTrumbore, Thin, 142;
    mt_q16_tiny: Q16, kernel::<Q16, MollerTrumbore>, MollerTrumbore, Tiny, 143;
    mt_q16_edges: Q16, kernel::<Q16, MollerTrumbore>, MollerTrumbore, Edges, 144;
    mt_q16_near_plane: Q16, kernel::<Q16, MollerTrumbore>, MollerTrumbore, NearPlane, 145;
    mt_q16_grazing: Q16, kernel::<Q16, MollerTrumbore>, MollerTrumbore, Grazing, 146;
    mt_q24_uniform: Q24, kernel::<Q24, MollerTrumbore>, MollerTrumbore, Uniform, 151;
    mt_q24_thin: Q24, kernel::<Q24, MollerTrumbore>, MollerTrumbore, Thin, 152;
    mt_q24_tiny: Q24, kernel::<Q24, MollerTrumbore>, MollerTrumbore, Tiny, 153;
    mt_q24_edges: Q24, kernel::<Q24, MollerTrumbore>, MollerTrumbore, Edges, 154;
    mt_q24_near_plane: Q24, kernel::<Q24, MollerTrumbore>, MollerTrumbore, NearPlane, 155;
    mt_q24_grazing: Q24, kernel::<Q24, MollerTrumbore>, MollerTrumbore, Grazing, 156;
    cramer_q16_uniform: Q16, kernel::<Q16, Cramer>, Cramer, Uniform, 141;
    cramer_q16_thin: Q16, kernel::<Q16, Cramer>, Cramer, Thin, 142;
    cramer_q16_tiny: Q16, kernel::<Q16, Cramer>, Cramer, Tiny, 143;
    cramer_q16_edges: Q16, kernel::<Q16, Cramer>, Cramer, Edges, 144;
    cramer_q16_near_plane: Q16, kernel::<Q16, Cramer>, Cramer, NearPlane, 145;
    cramer_q16_grazing: Q16, kernel::<Q16, Cramer>, Cramer, Grazing, 146;
    cramer_q24_uniform: Q24, kernel::<Q24, Cramer>, Cramer, Uniform, 151;
    cramer_q24_thin: Q24, kernel::<Q24, Cramer>, Cramer, Thin, 152;
    cramer_q24_tiny: Q24, kernel::<Q24, Cramer>, Cramer, Tiny, 153;
    cramer_q24_edges: Q24, kernel::<Q24, Cramer>, Cramer, Edges, 154;
    cramer_q24_near_plane: Q24, kernel::<Q24, Cramer>, Cramer, NearPlane, 155;
    cramer_q24_grazing: Q24, kernel::<Q24, Cramer>, Cramer, Grazing, 156;
    projection_q16_uniform: Q16, kernel::<Q16, Projection>, Projection, Uniform, 141;
    projection_q16_thin: Q16, kernel::<Q16, Projection>, Projection, Thin, 142;
    projection_q16_tiny: Q16, kernel::<Q16, Projection>, Projection, Tiny, 143;
    projection_q16_edges: Q16, kernel::<Q16, Projection>, Projection, Edges, 144;
    projection_q16_near_plane: Q16, kernel::<Q16, Projection>, Projection, NearPlane, 145;
    projection_q16_grazing: Q16, kernel::<Q16, Projection>, Projection, Grazing, 146;
    projection_q24_uniform: Q24, kernel::<Q24, Projection>, Projection, Uniform, 151;
    projection_q24_thin: Q24, kernel::<Q24, Projection>, Projection, Thin, 152;
    projection_q24_tiny: Q24, kernel::<Q24, Projection>, Projection, Tiny, 153;
    projection_q24_edges: Q24, kernel::<Q24, Projection>, Projection, Edges, 154;
    projection_q24_near_plane: Q24, kernel::<Q24, Projection>, Projection, NearPlane, 155;
    projection_q24_grazing: Q24, kernel::<Q24, Projection>, Projection, Grazing, 156;
    watertight_q16_uniform: Q16, kernel::<Q16, Watertight>, Watertight, Uniform, 141;
    watertight_q16_thin: Q16, kernel::<Q16, Watertight>, Watertight, Thin, 142;
    watertight_q16_tiny: Q16, kernel::<Q16, Watertight>, Watertight, Tiny, 143;
    watertight_q16_edges: Q16, kernel::<Q16, Watertight>, Watertight, Edges, 144;
    watertight_q16_near_plane: Q16, kernel::<Q16, Watertight>, Watertight, NearPlane, 145;
    watertight_q16_grazing: Q16, kernel::<Q16, Watertight>, Watertight, Grazing, 146;
    watertight_q24_uniform: Q24, kernel::<Q24, Watertight>, Watertight, Uniform, 151;
    watertight_q24_thin: Q24, kernel::<Q24, Watertight>, Watertight, Thin, 152;
    watertight_q24_tiny: Q24, kernel::<Q24, Watertight>, Watertight, Tiny, 153;
    watertight_q24_edges: Q24, kernel::<Q24, Watertight>, Watertight, Edges, 154;
    watertight_q24_near_plane: Q24, kernel::<Q24, Watertight>, Watertight, NearPlane, 155;
    watertight_q24_grazing: Q24, kernel::<Q24, Watertight>, Watertight, Grazing, 156;
    prepared_q16_uniform: Q16, kernel::<Q16, PreparedTriangle<Q16>>, PreparedTriangle<Q16>, Uniform, 141;
    prepared_q16_thin: Q16, kernel::<Q16, PreparedTriangle<Q16>>, PreparedTriangle<Q16>, Thin, 142;
    prepared_q16_tiny: Q16, kernel::<Q16, PreparedTriangle<Q16>>, PreparedTriangle<Q16>, Tiny, 143;
    prepared_q16_edges: Q16, kernel::<Q16, PreparedTriangle<Q16>>, PreparedTriangle<Q16>, Edges, 144;
    prepared_q16_near_plane: Q16, kernel::<Q16, PreparedTriangle<Q16>>, PreparedTriangle<Q16>, NearPlane, 145;
    prepared_q16_grazing: Q16, kernel::<Q16, PreparedTriangle<Q16>>, PreparedTriangle<Q16>, Grazing, 146;
    prepared_q24_uniform: Q24, kernel::<Q24, PreparedTriangle<Q24>>, PreparedTriangle<Q24>, Uniform, 151;
    prepared_q24_thin: Q24, kernel::<Q24, PreparedTriangle<Q24>>, PreparedTriangle<Q24>, Thin, 152;
    prepared_q24_tiny: Q24, kernel::<Q24, PreparedTriangle<Q24>>, PreparedTriangle<Q24>, Tiny, 153;
    prepared_q24_edges: Q24, kernel::<Q24, PreparedTriangle<Q24>>, PreparedTriangle<Q24>, Edges, 154;
    prepared_q24_near_plane: Q24, kernel::<Q24, PreparedTriangle<Q24>>, PreparedTriangle<Q24>, NearPlane, 155;
    prepared_q24_grazing: Q24, kernel::<Q24, PreparedTriangle<Q24>>, PreparedTriangle<Q24>, Grazing, 156;
}

/// Möller and Trumbore's published code: `|det| < 1e-6` is a miss, then divisions.
fn published_moller_trumbore(tri: &Triangle<f32>, case: &Case<f32>) -> (Option<Hit<f32>>, bool) {
    const EPSILON: f32 = 0.000001;
    let (ray, interval) = (case.ray, case.interval);
    let (e1, e2) = (tri.v1 - tri.v0, tri.v2 - tri.v0);
    let p = ray.direction.cross(e2);
    let det = e1.dot(p);
    let culled = tri.culling == Culling::Back && det < 0.0;
    if det.abs() < EPSILON || culled {
        return (None, false);
    }
    let inv = 1.0 / det;
    let s = ray.origin - tri.v0;
    let u = s.dot(p) * inv;
    let q = s.cross(e1);
    let v = ray.direction.dot(q) * inv;
    let t = e2.dot(q) * inv;
    let inside = u >= 0.0 && v >= 0.0 && u + v <= 1.0 && interval.contains(t);
    let hit = inside.then(|| Hit {
        t,
        point: ray.at(t),
        normal: e1.cross(e2).try_normalize().unwrap_or(Vec3::ZERO),
        front_face: det > 0.0,
        barycentric: Some([1.0 - u - v, u, v]),
    });
    (hit, inside)
}

#[test]
fn the_harness_rejects_an_absolute_determinant_epsilon_on_tiny_triangles() {
    let result = check::<f32, MollerTrumbore>(Distribution::Tiny, 43, published_moller_trumbore);
    let message = result.expect_err("the dropped triangles went unnoticed");
    assert!(message.contains("hit/miss disagrees"), "{message}");
}
