//! Speed of the sphere and plane kernels in every numeric type: nanoseconds per test.
//!
//! ```text
//! cargo bench --bench shapes
//! ```
//!
//! 4,096 (ray, shape) pairs per workload: *hits* (rays aimed inside the sphere, or at a point of
//! the plane in front of them) and *misses* (rays aimed at random points of a box around the
//! sphere, or away from the plane), unit-length directions so that the fixed-point types see
//! the same scenes. Each figure is the best of 7 timed runs of at least 20 ms.

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "support/timing.rs"]
mod timing;

use common::{Float, Rng, add, norm, scale, sub, vec};
use isect::{Interval, Plane, Ray, Shape, Sphere};
use std::hint::black_box;

const PAIRS: usize = 4096;

fn unit(v: [f64; 3]) -> [f64; 3] {
    scale(v, 1.0 / norm(v))
}

/// Nanoseconds per test over the workload.
fn time(pass: impl FnMut() -> usize) -> (f64, usize) {
    timing::per_test(PAIRS, pass)
}

fn report<S: Float>(shape: &str, workload: &str, query: &str, (ns, hits): (f64, usize)) {
    println!(
        "{:<4} {:<7} {:<7} {:<12} {:>7.2} ns/test  ({:.0} % hits)",
        S::NAME,
        shape,
        workload,
        query,
        ns,
        100.0 * hits as f64 / PAIRS as f64
    );
}

fn bench<S: Float>() {
    let i = Interval::FORWARD;
    for (workload, aim) in [("hits", true), ("misses", false)] {
        let mut rng = Rng::new(if aim { 11 } else { 12 });
        let spheres: Vec<(Sphere<S>, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.in_cube(10.0);
                let r = rng.range(0.5, 3.0);
                let o = add(c, scale(rng.unit_vector(), rng.range(5.0, 30.0)));
                let target = add(c, rng.in_ball(if aim { 0.5 * r } else { 12.0 }));
                let ray = Ray::new(vec(o), vec(unit(sub(target, o))));
                (Sphere::new(vec(c), S::round(r)), ray)
            })
            .collect();
        let planes: Vec<(Plane<S>, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let n = rng.unit_vector();
                let at = rng.in_cube(10.0);
                let o = add(at, rng.in_cube(20.0));
                let towards = sub(add(at, rng.in_cube(5.0)), o);
                let d = if aim { towards } else { scale(towards, -1.0) };
                let offset = -common::dot(n, at);
                (
                    Plane::new(vec(n), S::round(offset)),
                    Ray::new(vec(o), vec(unit(d))),
                )
            })
            .collect();
        let spheres = &spheres;
        let planes = &planes;
        let closest = time(|| {
            spheres
                .iter()
                .filter(|(s, r)| black_box(s).closest_hit(r, i).is_some())
                .count()
        });
        report::<S>("sphere", workload, "closest_hit", closest);
        let any = time(|| {
            spheres
                .iter()
                .filter(|(s, r)| black_box(s).any_hit(r, i))
                .count()
        });
        report::<S>("sphere", workload, "any_hit", any);
        let closest = time(|| {
            planes
                .iter()
                .filter(|(p, r)| black_box(p).closest_hit(r, i).is_some())
                .count()
        });
        report::<S>("plane", workload, "closest_hit", closest);
        let any = time(|| {
            planes
                .iter()
                .filter(|(p, r)| black_box(p).any_hit(r, i))
                .count()
        });
        report::<S>("plane", workload, "any_hit", any);
    }
}

fn main() {
    bench::<f32>();
    bench::<f64>();
    bench::<isect::fixed_point::Q16>();
    bench::<isect::fixed_point::Q24>();
}
