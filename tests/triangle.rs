//! Differential tests: every triangle test against the reference oracle.

mod common;

use common::*;
use isect::fixed_point::{Q16, Q24};
use isect::reference::ray_triangle;
use isect::triangle::{
    Cramer, Culling, MollerTrumbore, PreparedTriangle, Projection, Triangle, TriangleTest,
    Watertight, cramer, moller_trumbore, prepared, projection, watertight,
};
use isect::{ErrorBound, Hit, Shape, Vec3};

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

/// Heights of the triangle over the edges opposite each vertex.
fn heights<S: Float>(tri: &Triangle<S>) -> [f64; 3] {
    let [a, b, c] = [tri.v0, tri.v1, tri.v2].map(exact);
    let twice_area = norm(cross(sub(b, a), sub(c, a)));
    [sub(c, b), sub(c, a), sub(b, a)].map(|e| twice_area / norm(e))
}

struct Method {
    name: &'static str,
    bound_f32: ErrorBound,
    bound_f64: ErrorBound,
    bound_q16: ErrorBound,
    bound_q24: ErrorBound,
}

impl Method {
    fn bound<S: Float>(&self) -> ErrorBound {
        match S::NAME {
            "f32" => self.bound_f32,
            "f64" => self.bound_f64,
            "q16" => self.bound_q16,
            _ => self.bound_q24,
        }
    }
}

/// A triangle kernel under test: `(closest_hit, any_hit)` for one case.
type Kernel<S> = fn(&Triangle<S>, &Case<S>) -> (Option<Hit<S>>, bool);

fn crate_kernel<S: Float, M: TriangleTest>(
    tri: &Triangle<S>,
    case: &Case<S>,
) -> (Option<Hit<S>>, bool) {
    (
        tri.closest_hit_with::<M>(&case.ray, case.interval),
        tri.any_hit_with::<M>(&case.ray, case.interval),
    )
}

fn prepared_kernel<S: Float>(tri: &Triangle<S>, case: &Case<S>) -> (Option<Hit<S>>, bool)
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    let prepared = PreparedTriangle::from(*tri);
    (
        prepared.closest_hit(&case.ray, case.interval),
        prepared.any_hit(&case.ray, case.interval),
    )
}

/// Checks `kernel` on one distribution: the first failure, if any.
fn check<S: Float>(
    method: Method,
    dist: Distribution,
    seed: u64,
    kernel: Kernel<S>,
) -> Result<(), String> {
    let mut rng = Rng::new(seed);
    let bound = method.bound::<S>();
    let share = match dist {
        // Fixed point's band is absolute: a tiny triangle is mostly band.
        Distribution::Tiny if S::FIXED => 0.5,
        Distribution::Uniform | Distribution::Scaled | Distribution::Tiny => 0.05,
        _ => 0.75,
    };
    let mut tally = Tally::new::<S>(method.name, &format!("{dist:?}"), bound).allow_band(share);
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
            Measures::Triangle {
                heights: heights(&tri),
            },
            &describe,
        )?;
    }
    tally.finish();
    Ok(())
}

const MOLLER_TRUMBORE: Method = Method {
    name: "moller_trumbore",
    bound_f32: moller_trumbore::ERROR_BOUND_F32,
    bound_f64: moller_trumbore::ERROR_BOUND_F64,
    bound_q16: moller_trumbore::ERROR_BOUND_Q16,
    bound_q24: moller_trumbore::ERROR_BOUND_Q24,
};

const CRAMER: Method = Method {
    name: "cramer",
    bound_f32: cramer::ERROR_BOUND_F32,
    bound_f64: cramer::ERROR_BOUND_F64,
    bound_q16: cramer::ERROR_BOUND_Q16,
    bound_q24: cramer::ERROR_BOUND_Q24,
};

const PROJECTION: Method = Method {
    name: "projection",
    bound_f32: projection::ERROR_BOUND_F32,
    bound_f64: projection::ERROR_BOUND_F64,
    bound_q16: projection::ERROR_BOUND_Q16,
    bound_q24: projection::ERROR_BOUND_Q24,
};

const PREPARED: Method = Method {
    name: "prepared",
    bound_f32: prepared::ERROR_BOUND_F32,
    bound_f64: prepared::ERROR_BOUND_F64,
    bound_q16: prepared::ERROR_BOUND_Q16,
    bound_q24: prepared::ERROR_BOUND_Q24,
};

const WATERTIGHT: Method = Method {
    name: "watertight",
    bound_f32: watertight::ERROR_BOUND_F32,
    bound_f64: watertight::ERROR_BOUND_F64,
    bound_q16: watertight::ERROR_BOUND_Q16,
    bound_q24: watertight::ERROR_BOUND_Q24,
};

macro_rules! differential {
    ($($name:ident: $t:ty, $kernel:expr, $method:ident, $dist:ident, $seed:expr;)*) => {$(
        #[test]
        fn $name() {
            if let Err(e) = check::<$t>($method, Distribution::$dist, $seed, $kernel) {
                panic!("{e}");
            }
        }
    )*};
}

differential! {
    mt_f32_uniform: f32, crate_kernel::<f32, MollerTrumbore>, MOLLER_TRUMBORE, Uniform, 41;
    mt_f32_thin: f32, crate_kernel::<f32, MollerTrumbore>, MOLLER_TRUMBORE, Thin, 42;
    mt_f32_tiny: f32, crate_kernel::<f32, MollerTrumbore>, MOLLER_TRUMBORE, Tiny, 43;
    mt_f32_edges: f32, crate_kernel::<f32, MollerTrumbore>, MOLLER_TRUMBORE, Edges, 44;
    mt_f32_near_plane: f32, crate_kernel::<f32, MollerTrumbore>, MOLLER_TRUMBORE, NearPlane, 45;
    mt_f32_grazing: f32, crate_kernel::<f32, MollerTrumbore>, MOLLER_TRUMBORE, Grazing, 46;
    mt_f32_scaled: f32, crate_kernel::<f32, MollerTrumbore>, MOLLER_TRUMBORE, Scaled, 47;
    mt_f64_uniform: f64, crate_kernel::<f64, MollerTrumbore>, MOLLER_TRUMBORE, Uniform, 51;
    mt_f64_thin: f64, crate_kernel::<f64, MollerTrumbore>, MOLLER_TRUMBORE, Thin, 52;
    mt_f64_tiny: f64, crate_kernel::<f64, MollerTrumbore>, MOLLER_TRUMBORE, Tiny, 53;
    mt_f64_edges: f64, crate_kernel::<f64, MollerTrumbore>, MOLLER_TRUMBORE, Edges, 54;
    mt_f64_near_plane: f64, crate_kernel::<f64, MollerTrumbore>, MOLLER_TRUMBORE, NearPlane, 55;
    mt_f64_grazing: f64, crate_kernel::<f64, MollerTrumbore>, MOLLER_TRUMBORE, Grazing, 56;
    mt_f64_scaled: f64, crate_kernel::<f64, MollerTrumbore>, MOLLER_TRUMBORE, Scaled, 57;
    cramer_f32_uniform: f32, crate_kernel::<f32, Cramer>, CRAMER, Uniform, 41;
    cramer_f32_thin: f32, crate_kernel::<f32, Cramer>, CRAMER, Thin, 42;
    cramer_f32_tiny: f32, crate_kernel::<f32, Cramer>, CRAMER, Tiny, 43;
    cramer_f32_edges: f32, crate_kernel::<f32, Cramer>, CRAMER, Edges, 44;
    cramer_f32_near_plane: f32, crate_kernel::<f32, Cramer>, CRAMER, NearPlane, 45;
    cramer_f32_grazing: f32, crate_kernel::<f32, Cramer>, CRAMER, Grazing, 46;
    cramer_f32_scaled: f32, crate_kernel::<f32, Cramer>, CRAMER, Scaled, 47;
    cramer_f64_uniform: f64, crate_kernel::<f64, Cramer>, CRAMER, Uniform, 51;
    cramer_f64_thin: f64, crate_kernel::<f64, Cramer>, CRAMER, Thin, 52;
    cramer_f64_tiny: f64, crate_kernel::<f64, Cramer>, CRAMER, Tiny, 53;
    cramer_f64_edges: f64, crate_kernel::<f64, Cramer>, CRAMER, Edges, 54;
    cramer_f64_near_plane: f64, crate_kernel::<f64, Cramer>, CRAMER, NearPlane, 55;
    cramer_f64_grazing: f64, crate_kernel::<f64, Cramer>, CRAMER, Grazing, 56;
    cramer_f64_scaled: f64, crate_kernel::<f64, Cramer>, CRAMER, Scaled, 57;
    projection_f32_uniform: f32, crate_kernel::<f32, Projection>, PROJECTION, Uniform, 41;
    projection_f32_thin: f32, crate_kernel::<f32, Projection>, PROJECTION, Thin, 42;
    projection_f32_tiny: f32, crate_kernel::<f32, Projection>, PROJECTION, Tiny, 43;
    projection_f32_edges: f32, crate_kernel::<f32, Projection>, PROJECTION, Edges, 44;
    projection_f32_near_plane: f32, crate_kernel::<f32, Projection>, PROJECTION, NearPlane, 45;
    projection_f32_grazing: f32, crate_kernel::<f32, Projection>, PROJECTION, Grazing, 46;
    projection_f32_scaled: f32, crate_kernel::<f32, Projection>, PROJECTION, Scaled, 47;
    projection_f64_uniform: f64, crate_kernel::<f64, Projection>, PROJECTION, Uniform, 51;
    projection_f64_thin: f64, crate_kernel::<f64, Projection>, PROJECTION, Thin, 52;
    projection_f64_tiny: f64, crate_kernel::<f64, Projection>, PROJECTION, Tiny, 53;
    projection_f64_edges: f64, crate_kernel::<f64, Projection>, PROJECTION, Edges, 54;
    projection_f64_near_plane: f64, crate_kernel::<f64, Projection>, PROJECTION, NearPlane, 55;
    projection_f64_grazing: f64, crate_kernel::<f64, Projection>, PROJECTION, Grazing, 56;
    projection_f64_scaled: f64, crate_kernel::<f64, Projection>, PROJECTION, Scaled, 57;
    watertight_f32_uniform: f32, crate_kernel::<f32, Watertight>, WATERTIGHT, Uniform, 41;
    watertight_f32_thin: f32, crate_kernel::<f32, Watertight>, WATERTIGHT, Thin, 42;
    watertight_f32_tiny: f32, crate_kernel::<f32, Watertight>, WATERTIGHT, Tiny, 43;
    watertight_f32_edges: f32, crate_kernel::<f32, Watertight>, WATERTIGHT, Edges, 44;
    watertight_f32_near_plane: f32, crate_kernel::<f32, Watertight>, WATERTIGHT, NearPlane, 45;
    watertight_f32_grazing: f32, crate_kernel::<f32, Watertight>, WATERTIGHT, Grazing, 46;
    watertight_f32_scaled: f32, crate_kernel::<f32, Watertight>, WATERTIGHT, Scaled, 47;
    watertight_f64_uniform: f64, crate_kernel::<f64, Watertight>, WATERTIGHT, Uniform, 51;
    watertight_f64_thin: f64, crate_kernel::<f64, Watertight>, WATERTIGHT, Thin, 52;
    watertight_f64_tiny: f64, crate_kernel::<f64, Watertight>, WATERTIGHT, Tiny, 53;
    watertight_f64_edges: f64, crate_kernel::<f64, Watertight>, WATERTIGHT, Edges, 54;
    watertight_f64_near_plane: f64, crate_kernel::<f64, Watertight>, WATERTIGHT, NearPlane, 55;
    watertight_f64_grazing: f64, crate_kernel::<f64, Watertight>, WATERTIGHT, Grazing, 56;
    watertight_f64_scaled: f64, crate_kernel::<f64, Watertight>, WATERTIGHT, Scaled, 57;
    prepared_f32_uniform: f32, prepared_kernel::<f32>, PREPARED, Uniform, 41;
    prepared_f32_thin: f32, prepared_kernel::<f32>, PREPARED, Thin, 42;
    prepared_f32_tiny: f32, prepared_kernel::<f32>, PREPARED, Tiny, 43;
    prepared_f32_edges: f32, prepared_kernel::<f32>, PREPARED, Edges, 44;
    prepared_f32_near_plane: f32, prepared_kernel::<f32>, PREPARED, NearPlane, 45;
    prepared_f32_grazing: f32, prepared_kernel::<f32>, PREPARED, Grazing, 46;
    prepared_f32_scaled: f32, prepared_kernel::<f32>, PREPARED, Scaled, 47;
    prepared_f64_uniform: f64, prepared_kernel::<f64>, PREPARED, Uniform, 51;
    prepared_f64_thin: f64, prepared_kernel::<f64>, PREPARED, Thin, 52;
    prepared_f64_tiny: f64, prepared_kernel::<f64>, PREPARED, Tiny, 53;
    prepared_f64_edges: f64, prepared_kernel::<f64>, PREPARED, Edges, 54;
    prepared_f64_near_plane: f64, prepared_kernel::<f64>, PREPARED, NearPlane, 55;
    prepared_f64_grazing: f64, prepared_kernel::<f64>, PREPARED, Grazing, 56;
    prepared_f64_scaled: f64, prepared_kernel::<f64>, PREPARED, Scaled, 57;
    mt_q16_uniform: Q16, crate_kernel::<Q16, MollerTrumbore>, MOLLER_TRUMBORE, Uniform, 141;
    mt_q16_thin: Q16, crate_kernel::<Q16, MollerTrumbore>, MOLLER_TRUMBORE, Thin, 142;
    mt_q16_tiny: Q16, crate_kernel::<Q16, MollerTrumbore>, MOLLER_TRUMBORE, Tiny, 143;
    mt_q16_edges: Q16, crate_kernel::<Q16, MollerTrumbore>, MOLLER_TRUMBORE, Edges, 144;
    mt_q16_near_plane: Q16, crate_kernel::<Q16, MollerTrumbore>, MOLLER_TRUMBORE, NearPlane, 145;
    mt_q16_grazing: Q16, crate_kernel::<Q16, MollerTrumbore>, MOLLER_TRUMBORE, Grazing, 146;
    mt_q24_uniform: Q24, crate_kernel::<Q24, MollerTrumbore>, MOLLER_TRUMBORE, Uniform, 151;
    mt_q24_thin: Q24, crate_kernel::<Q24, MollerTrumbore>, MOLLER_TRUMBORE, Thin, 152;
    mt_q24_tiny: Q24, crate_kernel::<Q24, MollerTrumbore>, MOLLER_TRUMBORE, Tiny, 153;
    mt_q24_edges: Q24, crate_kernel::<Q24, MollerTrumbore>, MOLLER_TRUMBORE, Edges, 154;
    mt_q24_near_plane: Q24, crate_kernel::<Q24, MollerTrumbore>, MOLLER_TRUMBORE, NearPlane, 155;
    mt_q24_grazing: Q24, crate_kernel::<Q24, MollerTrumbore>, MOLLER_TRUMBORE, Grazing, 156;
    cramer_q16_uniform: Q16, crate_kernel::<Q16, Cramer>, CRAMER, Uniform, 141;
    cramer_q16_thin: Q16, crate_kernel::<Q16, Cramer>, CRAMER, Thin, 142;
    cramer_q16_tiny: Q16, crate_kernel::<Q16, Cramer>, CRAMER, Tiny, 143;
    cramer_q16_edges: Q16, crate_kernel::<Q16, Cramer>, CRAMER, Edges, 144;
    cramer_q16_near_plane: Q16, crate_kernel::<Q16, Cramer>, CRAMER, NearPlane, 145;
    cramer_q16_grazing: Q16, crate_kernel::<Q16, Cramer>, CRAMER, Grazing, 146;
    cramer_q24_uniform: Q24, crate_kernel::<Q24, Cramer>, CRAMER, Uniform, 151;
    cramer_q24_thin: Q24, crate_kernel::<Q24, Cramer>, CRAMER, Thin, 152;
    cramer_q24_tiny: Q24, crate_kernel::<Q24, Cramer>, CRAMER, Tiny, 153;
    cramer_q24_edges: Q24, crate_kernel::<Q24, Cramer>, CRAMER, Edges, 154;
    cramer_q24_near_plane: Q24, crate_kernel::<Q24, Cramer>, CRAMER, NearPlane, 155;
    cramer_q24_grazing: Q24, crate_kernel::<Q24, Cramer>, CRAMER, Grazing, 156;
    projection_q16_uniform: Q16, crate_kernel::<Q16, Projection>, PROJECTION, Uniform, 141;
    projection_q16_thin: Q16, crate_kernel::<Q16, Projection>, PROJECTION, Thin, 142;
    projection_q16_tiny: Q16, crate_kernel::<Q16, Projection>, PROJECTION, Tiny, 143;
    projection_q16_edges: Q16, crate_kernel::<Q16, Projection>, PROJECTION, Edges, 144;
    projection_q16_near_plane: Q16, crate_kernel::<Q16, Projection>, PROJECTION, NearPlane, 145;
    projection_q16_grazing: Q16, crate_kernel::<Q16, Projection>, PROJECTION, Grazing, 146;
    projection_q24_uniform: Q24, crate_kernel::<Q24, Projection>, PROJECTION, Uniform, 151;
    projection_q24_thin: Q24, crate_kernel::<Q24, Projection>, PROJECTION, Thin, 152;
    projection_q24_tiny: Q24, crate_kernel::<Q24, Projection>, PROJECTION, Tiny, 153;
    projection_q24_edges: Q24, crate_kernel::<Q24, Projection>, PROJECTION, Edges, 154;
    projection_q24_near_plane: Q24, crate_kernel::<Q24, Projection>, PROJECTION, NearPlane, 155;
    projection_q24_grazing: Q24, crate_kernel::<Q24, Projection>, PROJECTION, Grazing, 156;
    watertight_q16_uniform: Q16, crate_kernel::<Q16, Watertight>, WATERTIGHT, Uniform, 141;
    watertight_q16_thin: Q16, crate_kernel::<Q16, Watertight>, WATERTIGHT, Thin, 142;
    watertight_q16_tiny: Q16, crate_kernel::<Q16, Watertight>, WATERTIGHT, Tiny, 143;
    watertight_q16_edges: Q16, crate_kernel::<Q16, Watertight>, WATERTIGHT, Edges, 144;
    watertight_q16_near_plane: Q16, crate_kernel::<Q16, Watertight>, WATERTIGHT, NearPlane, 145;
    watertight_q16_grazing: Q16, crate_kernel::<Q16, Watertight>, WATERTIGHT, Grazing, 146;
    watertight_q24_uniform: Q24, crate_kernel::<Q24, Watertight>, WATERTIGHT, Uniform, 151;
    watertight_q24_thin: Q24, crate_kernel::<Q24, Watertight>, WATERTIGHT, Thin, 152;
    watertight_q24_tiny: Q24, crate_kernel::<Q24, Watertight>, WATERTIGHT, Tiny, 153;
    watertight_q24_edges: Q24, crate_kernel::<Q24, Watertight>, WATERTIGHT, Edges, 154;
    watertight_q24_near_plane: Q24, crate_kernel::<Q24, Watertight>, WATERTIGHT, NearPlane, 155;
    watertight_q24_grazing: Q24, crate_kernel::<Q24, Watertight>, WATERTIGHT, Grazing, 156;
    prepared_q16_uniform: Q16, prepared_kernel::<Q16>, PREPARED, Uniform, 141;
    prepared_q16_thin: Q16, prepared_kernel::<Q16>, PREPARED, Thin, 142;
    prepared_q16_tiny: Q16, prepared_kernel::<Q16>, PREPARED, Tiny, 143;
    prepared_q16_edges: Q16, prepared_kernel::<Q16>, PREPARED, Edges, 144;
    prepared_q16_near_plane: Q16, prepared_kernel::<Q16>, PREPARED, NearPlane, 145;
    prepared_q16_grazing: Q16, prepared_kernel::<Q16>, PREPARED, Grazing, 146;
    prepared_q24_uniform: Q24, prepared_kernel::<Q24>, PREPARED, Uniform, 151;
    prepared_q24_thin: Q24, prepared_kernel::<Q24>, PREPARED, Thin, 152;
    prepared_q24_tiny: Q24, prepared_kernel::<Q24>, PREPARED, Tiny, 153;
    prepared_q24_edges: Q24, prepared_kernel::<Q24>, PREPARED, Edges, 154;
    prepared_q24_near_plane: Q24, prepared_kernel::<Q24>, PREPARED, NearPlane, 155;
    prepared_q24_grazing: Q24, prepared_kernel::<Q24>, PREPARED, Grazing, 156;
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
    let result = check::<f32>(
        MOLLER_TRUMBORE,
        Distribution::Tiny,
        43,
        published_moller_trumbore,
    );
    let message = result.expect_err("the dropped triangles went unnoticed");
    assert!(message.contains("hit/miss disagrees"), "{message}");
}
