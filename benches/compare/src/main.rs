//! isect against parry3d (`Ball`, `HalfSpace`, `Triangle`: `cast_local_ray_and_get_normal`
//! and `intersects_local_ray`) and a plain textbook implementation, on the same f32 workloads
//! in one run: nanoseconds per test, the ratio to parry3d, and hit/miss disagreements with the
//! oracle outside the crate's boundary band.
//!
//! ```text
//! cd benches/compare && cargo run --release
//! ```
//!
//! parry3d's shapes sit at their local origin, so every case is given to it in the shape's
//! frame (the ray origin shifted by the centre or vertex), as a caller of the `local` queries
//! would; isect gets the same numbers in world coordinates. `solid = true` (a ray starting
//! inside a ball hits at t = 0) where isect reports the exit, so hit counts differ there.

use isect::reference::{Query, ray_plane, ray_sphere, ray_triangle};
use isect::triangle::{Cramer, MollerTrumbore, Triangle, Watertight};
use isect::{Interval, Plane, Ray, Shape, Sphere, Vec3};
use parry3d::math::Vector;
use parry3d::query::{Ray as PRay, RayCast};
use parry3d::shape::{Ball, HalfSpace, Triangle as PTriangle};
use std::hint::black_box;

const PAIRS: usize = 4096;

#[path = "../../support/timing.rs"]
mod timing;

struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 40) as f32) / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
    fn v(&mut self, half: f32) -> Vec3<f32> {
        Vec3::new(
            self.range(-half, half),
            self.range(-half, half),
            self.range(-half, half),
        )
    }
}

fn p(v: Vec3<f32>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

fn e(v: Vec3<f32>) -> [f64; 3] {
    [v.x.into(), v.y.into(), v.z.into()]
}

/// Nanoseconds per call over all pairs.
fn time(pass: impl FnMut() -> usize) -> (f64, usize) {
    timing::per_test(PAIRS, pass)
}

fn row(
    shape: &str,
    workload: &str,
    query: &str,
    who: &str,
    ns: f64,
    parry: f64,
    hits: usize,
    wrong: usize,
) {
    println!(
        "| {shape} | {workload} | {query} | {who} | {ns:.2} | {:.2} | {:.1} % | {wrong} |",
        parry / ns,
        100.0 * hits as f64 / PAIRS as f64
    );
}

/// A textbook sphere test: the school formula, any direction length.
fn textbook_sphere(c: Vec3<f32>, r: f32, ray: &Ray<f32>, max: f32) -> Option<f32> {
    let f = ray.origin - c;
    let (a, b, cc) = (
        ray.direction.dot(ray.direction),
        f.dot(ray.direction),
        f.dot(f) - r * r,
    );
    let disc = b * b - a * cc;
    if disc < 0.0 {
        return None;
    }
    let s = disc.sqrt();
    [(-b - s) / a, (-b + s) / a]
        .into_iter()
        .find(|&t| (0.0..=max).contains(&t))
}

/// Möller and Trumbore's published code, with its `|det| < 1e-6`.
fn textbook_triangle(t: &Triangle<f32>, ray: &Ray<f32>, max: f32) -> Option<f32> {
    let (e1, e2) = (t.v1 - t.v0, t.v2 - t.v0);
    let p = ray.direction.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-6 {
        return None;
    }
    let inv = 1.0 / det;
    let s = ray.origin - t.v0;
    let u = s.dot(p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = ray.direction.dot(q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let tt = e2.dot(q) * inv;
    (0.0..=max).contains(&tt).then_some(tt)
}

const BAND: f64 = 16.0 * f32::EPSILON as f64;

fn main() {
    println!(
        "| shape | workload | query | implementation | ns/test | × faster than parry3d | hits | disagreements |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let max = 1e30f32;
    let interval = Interval::new(0.0, max);
    for (workload, aim) in [("hits", true), ("misses", false)] {
        let mut rng = Rng(if aim { 1 } else { 2 });
        // Spheres.
        let cases: Vec<(Vec3<f32>, f32, Ray<f32>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.v(10.0);
                let r = rng.range(0.5, 3.0);
                let o = c + rng.v(20.0) * 1.5;
                let target = if aim {
                    c + rng.v(r * 0.5)
                } else {
                    c + rng.v(12.0)
                };
                (c, r, Ray::new(o, target - o))
            })
            .collect();
        let spheres: Vec<Sphere<f32>> = cases.iter().map(|&(c, r, _)| Sphere::new(c, r)).collect();
        let balls: Vec<(Ball, PRay)> = cases
            .iter()
            .map(|&(c, r, ray)| (Ball::new(r), PRay::new(p(ray.origin - c), p(ray.direction))))
            .collect();
        let truth: Vec<Option<bool>> = cases
            .iter()
            .map(|&(c, r, ray)| {
                let q = Query {
                    origin: e(ray.origin),
                    direction: e(ray.direction),
                    t_min: 0.0,
                    t_max: f64::INFINITY,
                };
                let o = ray_sphere(&q, e(c), r.into());
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let wrong = |answers: &dyn Fn(usize) -> bool| {
            (0..PAIRS)
                .filter(|&k| truth[k].is_some_and(|t| t != answers(k)))
                .count()
        };
        let (parry_full, ph) = time(|| {
            balls
                .iter()
                .filter(|(b, r)| {
                    black_box(b)
                        .cast_local_ray_and_get_normal(r, max, true)
                        .is_some()
                })
                .count()
        });
        let (ours_full, oh) = time(|| {
            spheres
                .iter()
                .zip(&cases)
                .filter(|(s, c)| black_box(s).closest_hit(&c.2, interval).is_some())
                .count()
        });
        let (book, bh) = time(|| {
            cases
                .iter()
                .filter(|(c, r, ray)| textbook_sphere(*c, *r, black_box(ray), max).is_some())
                .count()
        });
        let w_parry = wrong(&|k| {
            balls[k]
                .0
                .cast_local_ray_and_get_normal(&balls[k].1, max, true)
                .is_some()
        });
        let w_ours = wrong(&|k| spheres[k].closest_hit(&cases[k].2, interval).is_some());
        let w_book =
            wrong(&|k| textbook_sphere(cases[k].0, cases[k].1, &cases[k].2, max).is_some());
        row(
            "sphere", workload, "closest", "parry3d", parry_full, parry_full, ph, w_parry,
        );
        row(
            "sphere", workload, "closest", "isect", ours_full, parry_full, oh, w_ours,
        );
        row(
            "sphere", workload, "closest", "textbook", book, parry_full, bh, w_book,
        );
        let (parry_any, ph) = time(|| {
            balls
                .iter()
                .filter(|(b, r)| black_box(b).intersects_local_ray(r, max))
                .count()
        });
        let (ours_any, oh) = time(|| {
            spheres
                .iter()
                .zip(&cases)
                .filter(|(s, c)| black_box(s).any_hit(&c.2, interval))
                .count()
        });
        row(
            "sphere", workload, "any", "parry3d", parry_any, parry_any, ph, w_parry,
        );
        row(
            "sphere", workload, "any", "isect", ours_any, parry_any, oh, w_ours,
        );

        // Planes through a point with a unit normal (parry's half-space needs one).
        let cases: Vec<(Vec3<f32>, Vec3<f32>, Ray<f32>)> = (0..PAIRS)
            .map(|_| {
                let n = rng
                    .v(1.0)
                    .try_normalize()
                    .unwrap_or(Vec3::new(0.0, 1.0, 0.0));
                let at = rng.v(10.0);
                let o = at + rng.v(20.0);
                let target = if aim { at + rng.v(5.0) } else { o + rng.v(5.0) };
                (at, n, Ray::new(o, target - o))
            })
            .collect();
        let planes: Vec<Plane<f32>> = cases
            .iter()
            .map(|&(at, n, _)| Plane::from_point_normal(at, n))
            .collect();
        let halves: Vec<(HalfSpace, PRay)> = cases
            .iter()
            .map(|&(at, n, ray)| {
                (
                    HalfSpace::new(p(n)),
                    PRay::new(p(ray.origin - at), p(ray.direction)),
                )
            })
            .collect();
        let (parry_full, ph) = time(|| {
            halves
                .iter()
                .filter(|(h, r)| {
                    black_box(h)
                        .cast_local_ray_and_get_normal(r, max, false)
                        .is_some()
                })
                .count()
        });
        let (ours_full, oh) = time(|| {
            planes
                .iter()
                .zip(&cases)
                .filter(|(pl, c)| black_box(pl).closest_hit(&c.2, interval).is_some())
                .count()
        });
        let truth: Vec<Option<bool>> = planes
            .iter()
            .zip(&cases)
            .map(|(pl, c)| {
                let q = Query {
                    origin: e(c.2.origin),
                    direction: e(c.2.direction),
                    t_min: 0.0,
                    t_max: f64::INFINITY,
                };
                let o = ray_plane(&q, e(pl.normal), pl.offset.into());
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let wrong = |answers: &dyn Fn(usize) -> bool| {
            (0..PAIRS)
                .filter(|&k| truth[k].is_some_and(|t| t != answers(k)))
                .count()
        };
        let w_parry = wrong(&|k| {
            halves[k]
                .0
                .cast_local_ray_and_get_normal(&halves[k].1, max, false)
                .is_some()
        });
        let w_ours = wrong(&|k| planes[k].closest_hit(&cases[k].2, interval).is_some());
        row(
            "plane", workload, "closest", "parry3d", parry_full, parry_full, ph, w_parry,
        );
        row(
            "plane", workload, "closest", "isect", ours_full, parry_full, oh, w_ours,
        );
        let (parry_any, ph) = time(|| {
            halves
                .iter()
                .filter(|(h, r)| black_box(h).intersects_local_ray(r, max))
                .count()
        });
        let (ours_any, oh) = time(|| {
            planes
                .iter()
                .zip(&cases)
                .filter(|(pl, c)| black_box(pl).any_hit(&c.2, interval))
                .count()
        });
        row(
            "plane", workload, "any", "parry3d", parry_any, parry_any, ph, w_parry,
        );
        row(
            "plane", workload, "any", "isect", ours_any, parry_any, oh, w_ours,
        );

        // Triangles.
        let cases: Vec<(Triangle<f32>, Ray<f32>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.v(10.0);
                let [a, b, d] = [0; 3].map(|_| c + rng.v(2.0));
                let (u, v) = if aim {
                    let (u, v) = (rng.unit(), rng.unit());
                    if u + v > 1.0 {
                        (1.0 - u, 1.0 - v)
                    } else {
                        (u, v)
                    }
                } else {
                    (rng.range(-2.0, 3.0), rng.range(-2.0, 3.0))
                };
                let target = a + (b - a) * u + (d - a) * v;
                let o = target + rng.v(10.0);
                (Triangle::new(a, b, d), Ray::new(o, target - o))
            })
            .collect();
        let parry: Vec<(PTriangle, PRay)> = cases
            .iter()
            .map(|(t, ray)| {
                (
                    PTriangle::new(p(Vec3::ZERO), p(t.v1 - t.v0), p(t.v2 - t.v0)),
                    PRay::new(p(ray.origin - t.v0), p(ray.direction)),
                )
            })
            .collect();
        let truth: Vec<Option<bool>> = cases
            .iter()
            .map(|(t, ray)| {
                let q = Query {
                    origin: e(ray.origin),
                    direction: e(ray.direction),
                    t_min: 0.0,
                    t_max: f64::INFINITY,
                };
                let o = ray_triangle(&q, [t.v0, t.v1, t.v2].map(e), false);
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let wrong = |answers: &dyn Fn(usize) -> bool| {
            (0..PAIRS)
                .filter(|&k| truth[k].is_some_and(|t| t != answers(k)))
                .count()
        };
        let (parry_full, ph) = time(|| {
            parry
                .iter()
                .filter(|(t, r)| {
                    black_box(t)
                        .cast_local_ray_and_get_normal(r, max, true)
                        .is_some()
                })
                .count()
        });
        let w_parry = wrong(&|k| {
            parry[k]
                .0
                .cast_local_ray_and_get_normal(&parry[k].1, max, true)
                .is_some()
        });
        row(
            "triangle", workload, "closest", "parry3d", parry_full, parry_full, ph, w_parry,
        );
        macro_rules! ours {
            ($name:expr, $m:ty) => {{
                let (ns, hits) = time(|| {
                    cases
                        .iter()
                        .filter(|(t, r)| black_box(t).closest_hit_with::<$m>(r, interval).is_some())
                        .count()
                });
                let w = wrong(&|k| {
                    cases[k]
                        .0
                        .closest_hit_with::<$m>(&cases[k].1, interval)
                        .is_some()
                });
                row(
                    "triangle", workload, "closest", $name, ns, parry_full, hits, w,
                );
            }};
        }
        ours!("isect Cramer (default)", Cramer);
        ours!("isect Möller–Trumbore", MollerTrumbore);
        ours!("isect watertight", Watertight);
        let (book, bh) = time(|| {
            cases
                .iter()
                .filter(|(t, r)| textbook_triangle(black_box(t), r, max).is_some())
                .count()
        });
        let w_book = wrong(&|k| textbook_triangle(&cases[k].0, &cases[k].1, max).is_some());
        row(
            "triangle", workload, "closest", "textbook", book, parry_full, bh, w_book,
        );
        let (parry_any, ph) = time(|| {
            parry
                .iter()
                .filter(|(t, r)| black_box(t).intersects_local_ray(r, max))
                .count()
        });
        let (ours_any, oh) = time(|| {
            cases
                .iter()
                .filter(|(t, r)| black_box(t).any_hit(r, interval))
                .count()
        });
        row(
            "triangle", workload, "any", "parry3d", parry_any, parry_any, ph, w_parry,
        );
        row(
            "triangle",
            workload,
            "any",
            "isect Cramer",
            ours_any,
            parry_any,
            oh,
            wrong(&|k| cases[k].0.any_hit(&cases[k].1, interval)),
        );
    }
}
