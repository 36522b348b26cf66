//! The workloads of one scalar type `S` against the parry3d build of the same precision
//! (`parry3d` for `f32`, `parry3d-f64` for `f64`), both named by the including module.

// Written once for both types: a cast or conversion that is a no-op in `f64` is not in `f32`.
#![allow(clippy::unnecessary_cast, clippy::useless_conversion)]

use super::{S, parry};
use crate::{Row, timing};
use isect::capsule::Capsule;
use isect::cone::Cone;
use isect::cuboid::Cuboid;
use isect::cylinder::Cylinder;
use isect::oriented_box::OrientedBox;
use isect::reference::{
    Query, ray_capsule, ray_cone, ray_cuboid, ray_cylinder, ray_oriented_box, ray_plane,
    ray_sphere, ray_triangle,
};
use isect::triangle::{
    Cramer, MollerTrumbore, PreparedTriangle, Projection, Triangle, Watertight, WatertightRay,
};
use isect::{Axis, Interval, Plane, Ray, Shape, Sphere, Vec3};
use parry::math::{Pose, Vector};
use parry::query::{Ray as PRay, RayCast};
use parry::shape::{
    Ball, Capsule as PCapsule, Cone as PCone, Cuboid as PCuboid, Cylinder as PCylinder, HalfSpace,
    Triangle as PTriangle,
};
use std::hint::black_box;

const PAIRS: usize = 4096;
/// The hit/miss band, as the crate's differential tests use it.
const BAND: f64 = 16.0 * S::EPSILON as f64;
const MAX: S = 1e30;
const INTERVAL: Interval<S> = Interval::new(0.0, MAX);

struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> S {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 40) as S) / (1u64 << 24) as S
    }
    fn range(&mut self, lo: S, hi: S) -> S {
        lo + (hi - lo) * self.unit()
    }
    fn v(&mut self, half: S) -> Vec3<S> {
        Vec3::new(
            self.range(-half, half),
            self.range(-half, half),
            self.range(-half, half),
        )
    }
}

fn p(v: Vec3<S>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

fn e(v: Vec3<S>) -> [f64; 3] {
    [v.x.into(), v.y.into(), v.z.into()]
}

fn query(ray: &Ray<S>) -> Query {
    Query {
        origin: e(ray.origin),
        direction: e(ray.direction),
        t_min: 0.0,
        t_max: f64::INFINITY,
    }
}

/// One workload of one shape: the oracle's answers outside the band and the implementations
/// to time on it, parry3d's first.
struct Table<'a> {
    label: String,
    truth: Vec<Option<bool>>,
    /// Each row's key, its pass over the cases (returning the hit count) and its
    /// disagreements.
    passes: Vec<(String, Pass<'a>, usize)>,
}

type Pass<'a> = Box<dyn Fn() -> usize + 'a>;

impl<'a> Table<'a> {
    fn new(label: String, truth: Vec<Option<bool>>) -> Self {
        Table {
            label,
            truth,
            passes: Vec::new(),
        }
    }

    /// Adds `answer` over `cases`, counting its disagreements with the oracle. Every
    /// implementation is called through the same opaque function pointer, so that no inlining
    /// decision (which moved parry3d's triangle between 15 and 28 ns from one build to the
    /// next) favours either side; the call costs both the same.
    fn add<T>(&mut self, query: &str, who: &str, cases: &'a [T], answer: fn(&T) -> bool) {
        let answer = black_box(answer);
        let wrong = cases
            .iter()
            .zip(&self.truth)
            .filter(|(c, truth)| truth.is_some_and(|t| t != answer(c)))
            .count();
        let pass = move || cases.iter().filter(|c| answer(c)).count();
        self.passes.push((
            format!("{} | {query} | {who}", self.label),
            Box::new(pass),
            wrong,
        ));
    }

    /// Times every pass, interleaved, into `rows`: the time over parry3d's is per query kind,
    /// against the parry3d row added before it.
    fn time(self, rows: &mut Vec<Row>) {
        let passes: Vec<&dyn Fn() -> usize> = self.passes.iter().map(|(_, p, _)| &**p).collect();
        let times = timing::interleaved(PAIRS, &passes);
        let mut parry = f64::NAN;
        for ((key, _, wrong), (ns, hits)) in self.passes.into_iter().zip(times) {
            if key.ends_with("| parry3d") {
                parry = ns;
            }
            rows.push(Row {
                key,
                ns,
                ratio: ns / parry,
                hits: hits as f64 / PAIRS as f64,
                wrong,
            });
        }
    }
}

/// A textbook sphere test: the school formula, any direction length.
fn textbook_sphere(c: Vec3<S>, r: S, ray: &Ray<S>) -> Option<S> {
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
        .find(|&t| (0.0..=MAX).contains(&t))
}

/// Möller and Trumbore's published code, with its `|det| < 1e-6`.
fn textbook_triangle(t: &Triangle<S>, ray: &Ray<S>) -> Option<S> {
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
    (0.0..=MAX).contains(&tt).then_some(tt)
}

/// Every workload of this type, one row per implementation and query.
pub fn run(ty: &str) -> Vec<Row> {
    let mut rows = Vec::new();
    for (workload, aim) in [("hits", true), ("misses", false)] {
        let mut rng = Rng(if aim { 1 } else { 2 });
        let label = |shape: &str| format!("{ty} | {shape} | {workload}");

        let cases: Vec<(Vec3<S>, S, Ray<S>)> = (0..PAIRS)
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
        let spheres: Vec<(Sphere<S>, Ray<S>)> = cases
            .iter()
            .map(|&(c, r, ray)| (Sphere::new(c, r), ray))
            .collect();
        let balls: Vec<(Ball, PRay)> = cases
            .iter()
            .map(|&(c, r, ray)| (Ball::new(r), PRay::new(p(ray.origin - c), p(ray.direction))))
            .collect();
        let truth = cases
            .iter()
            .map(|&(c, r, ray)| {
                let o = ray_sphere(&query(&ray), e(c), r.into());
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let mut table = Table::new(label("sphere"), truth);
        // parry3d's `solid = true` hits at t = 0 from inside where isect reports the exit.
        table.add("closest", "parry3d", &balls, |(b, r)| {
            b.cast_local_ray_and_get_normal(r, MAX, true).is_some()
        });
        table.add("closest", "isect", &spheres, |(s, r)| {
            s.closest_hit(r, INTERVAL).is_some()
        });
        table.add("closest", "textbook", &cases, |&(c, r, ray)| {
            textbook_sphere(c, r, &ray).is_some()
        });
        table.add("any", "parry3d", &balls, |(b, r)| {
            b.intersects_local_ray(r, MAX)
        });
        table.add("any", "isect", &spheres, |(s, r)| s.any_hit(r, INTERVAL));

        table.time(&mut rows);

        // Planes through a point with a unit normal (parry3d's half-space needs one).
        let cases: Vec<(Vec3<S>, Vec3<S>, Ray<S>)> = (0..PAIRS)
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
        let planes: Vec<(Plane<S>, Ray<S>)> = cases
            .iter()
            .map(|&(at, n, ray)| (Plane::from_point_normal(at, n), ray))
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
        let truth = planes
            .iter()
            .map(|(pl, ray)| {
                let o = ray_plane(&query(ray), e(pl.normal), pl.offset.into());
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let mut table = Table::new(label("plane"), truth);
        // parry3d's half-space is solid: `solid = false` for the crossing, but its
        // `intersects_local_ray` counts rays starting inside as hits (its disagreements).
        table.add("closest", "parry3d", &halves, |(h, r)| {
            h.cast_local_ray_and_get_normal(r, MAX, false).is_some()
        });
        table.add("closest", "isect", &planes, |(pl, r)| {
            pl.closest_hit(r, INTERVAL).is_some()
        });
        table.add("any", "parry3d", &halves, |(h, r)| {
            h.intersects_local_ray(r, MAX)
        });
        table.add("any", "isect", &planes, |(pl, r)| pl.any_hit(r, INTERVAL));

        table.time(&mut rows);

        // Boxes of half extents 0.5 to 3, rays from outside aimed inside them for hits.
        let cases: Vec<(Vec3<S>, Vec3<S>, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.v(10.0);
                let h = Vec3::new(
                    rng.range(0.5, 3.0),
                    rng.range(0.5, 3.0),
                    rng.range(0.5, 3.0),
                );
                let o = c + rng.v(20.0) * 1.5;
                let target = if aim {
                    c + Vec3::new(
                        h.x * rng.range(-0.9, 0.9),
                        h.y * rng.range(-0.9, 0.9),
                        h.z * rng.range(-0.9, 0.9),
                    )
                } else {
                    c + rng.v(12.0)
                };
                (c, h, Ray::new(o, target - o))
            })
            .collect();
        let boxes: Vec<(Cuboid<S>, Ray<S>)> = cases
            .iter()
            .map(|&(c, h, ray)| (Cuboid::centered(c, h), ray))
            .collect();
        let cuboids: Vec<(PCuboid, PRay)> = cases
            .iter()
            .map(|&(c, h, ray)| {
                (
                    PCuboid::new(p(h)),
                    PRay::new(p(ray.origin - c), p(ray.direction)),
                )
            })
            .collect();
        let truth = boxes
            .iter()
            .map(|(b, ray)| {
                let o = ray_cuboid(&query(ray), e(b.min), e(b.max));
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let mut table = Table::new(label("box"), truth);
        table.add("closest", "parry3d", &cuboids, |(b, r)| {
            b.cast_local_ray_and_get_normal(r, MAX, true).is_some()
        });
        table.add("closest", "isect", &boxes, |(b, r)| {
            b.closest_hit(r, INTERVAL).is_some()
        });
        table.add("any", "parry3d", &cuboids, |(b, r)| {
            b.intersects_local_ray(r, MAX)
        });
        table.add("any", "isect", &boxes, |(b, r)| b.any_hit(r, INTERVAL));
        table.time(&mut rows);

        // The same boxes turned about their centres by a random rotation (axis-angle, up to
        // π), the rays turned with them: parry3d's cuboid under a pose (its query turns the
        // ray into the box's frame), isect's oriented box with the rotation's columns as axes.
        let turned: Vec<(Pose, Vec3<S>, Ray<S>)> = cases
            .iter()
            .map(|&(c, h, ray)| {
                let axis = rng.v(1.0);
                let angle = rng.range(0.0, std::f64::consts::PI as S);
                let pose = Pose::new(p(c), p(axis) * (angle / axis.length().max(1e-6)));
                let local = |v: Vec3<S>| pose.rotation * p(v);
                let back = |v: Vector| Vec3::new(v.x, v.y, v.z);
                let (o, d) = (ray.origin - c, ray.direction);
                (pose, h, Ray::new(c + back(local(o)), back(local(d))))
            })
            .collect();
        let oriented: Vec<(OrientedBox<S>, Ray<S>)> = cases
            .iter()
            .zip(&turned)
            .map(|(&(c, h, _), &(pose, _, ray))| {
                let axis = |v: Vector| {
                    let w = pose.rotation * v;
                    Vec3::new(w.x, w.y, w.z)
                };
                let axes = [axis(Vector::X), axis(Vector::Y), axis(Vector::Z)];
                (OrientedBox::new(c, axes, h), ray)
            })
            .collect();
        let parry_turned: Vec<(PCuboid, Pose, PRay)> = turned
            .iter()
            .map(|&(pose, h, ray)| {
                (
                    PCuboid::new(p(h)),
                    pose,
                    PRay::new(p(ray.origin), p(ray.direction)),
                )
            })
            .collect();
        let truth = oriented
            .iter()
            .map(|(b, ray)| {
                let o =
                    ray_oriented_box(&query(ray), e(b.center), b.axes.map(e), e(b.half_extents));
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let mut table = Table::new(label("oriented box"), truth);
        table.add("closest", "parry3d", &parry_turned, |(b, pose, r)| {
            b.cast_ray_and_get_normal(pose, r, MAX, true).is_some()
        });
        table.add("closest", "isect", &oriented, |(b, r)| {
            b.closest_hit(r, INTERVAL).is_some()
        });
        table.add("any", "parry3d", &parry_turned, |(b, pose, r)| {
            b.intersects_ray(pose, r, MAX)
        });
        table.add("any", "isect", &oriented, |(b, r)| b.any_hit(r, INTERVAL));
        table.time(&mut rows);

        // Upright cylinders (parry3d's are along y) of half-height and radius 0.5 to 3, rays
        // from outside aimed inside them for hits.
        let cases: Vec<(Vec3<S>, S, S, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.v(10.0);
                let (h, r) = (rng.range(0.5, 3.0), rng.range(0.5, 3.0));
                let o = c + rng.v(20.0) * 1.5;
                let target = if aim {
                    let (x, z) = loop {
                        let (x, z) = (rng.range(-0.9, 0.9), rng.range(-0.9, 0.9));
                        if x * x + z * z <= 0.81 {
                            break (x, z);
                        }
                    };
                    c + Vec3::new(r * x, h * rng.range(-0.9, 0.9), r * z)
                } else {
                    c + rng.v(12.0)
                };
                (c, h, r, Ray::new(o, target - o))
            })
            .collect();
        let posts: Vec<(Cylinder<S>, Ray<S>)> = cases
            .iter()
            .map(|&(c, h, r, ray)| (Cylinder::new(c, Axis::Y, h, r), ray))
            .collect();
        let parry_posts: Vec<(PCylinder, PRay)> = cases
            .iter()
            .map(|&(c, h, r, ray)| {
                (
                    PCylinder::new(h, r),
                    PRay::new(p(ray.origin - c), p(ray.direction)),
                )
            })
            .collect();
        let truth = posts
            .iter()
            .map(|(c, ray)| {
                let o = ray_cylinder(
                    &query(ray),
                    e(c.center),
                    1,
                    c.half_height.into(),
                    c.radius.into(),
                );
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let mut table = Table::new(label("cylinder"), truth);
        table.add("closest", "parry3d", &parry_posts, |(c, r)| {
            c.cast_local_ray_and_get_normal(r, MAX, true).is_some()
        });
        table.add("closest", "isect", &posts, |(c, r)| {
            c.closest_hit(r, INTERVAL).is_some()
        });
        table.add("any", "parry3d", &parry_posts, |(c, r)| {
            c.intersects_local_ray(r, MAX)
        });
        table.add("any", "isect", &posts, |(c, r)| c.any_hit(r, INTERVAL));
        table.time(&mut rows);

        // Upright capsules of the same sizes and rays (parry3d's along y too): the cylinders'
        // targets are inside them.
        let pills: Vec<(Capsule<S>, Ray<S>)> = cases
            .iter()
            .map(|&(c, h, r, ray)| (Capsule::new(c, Axis::Y, h, r), ray))
            .collect();
        let parry_pills: Vec<(PCapsule, PRay)> = cases
            .iter()
            .map(|&(c, h, r, ray)| {
                (
                    PCapsule::new_y(h, r),
                    PRay::new(p(ray.origin - c), p(ray.direction)),
                )
            })
            .collect();
        let truth = pills
            .iter()
            .map(|(c, ray)| {
                let o = ray_capsule(
                    &query(ray),
                    e(c.center),
                    1,
                    c.half_length.into(),
                    c.radius.into(),
                );
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let mut table = Table::new(label("capsule"), truth);
        table.add("closest", "parry3d", &parry_pills, |(c, r)| {
            c.cast_local_ray_and_get_normal(r, MAX, true).is_some()
        });
        table.add("closest", "isect", &pills, |(c, r)| {
            c.closest_hit(r, INTERVAL).is_some()
        });
        table.add("any", "parry3d", &parry_pills, |(c, r)| {
            c.intersects_local_ray(r, MAX)
        });
        table.add("any", "isect", &pills, |(c, r)| c.any_hit(r, INTERVAL));
        table.time(&mut rows);

        // Upright cones (parry3d's along y, apex up) of the cylinders' sizes, rays aimed inside
        // them for hits: within 0.9 of the radius at the target's height.
        let cases: Vec<(Vec3<S>, S, S, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.v(10.0);
                let (h, r) = (rng.range(0.5, 3.0), rng.range(0.5, 3.0));
                let o = c + rng.v(20.0) * 1.5;
                let target = if aim {
                    let (x, z) = loop {
                        let (x, z) = (rng.range(-0.9, 0.9), rng.range(-0.9, 0.9));
                        if x * x + z * z <= 0.81 {
                            break (x, z);
                        }
                    };
                    let y = h * rng.range(-0.9, 0.9);
                    let w = r * (h - y) / (h + h);
                    c + Vec3::new(w * x, y, w * z)
                } else {
                    c + rng.v(12.0)
                };
                (c, h, r, Ray::new(o, target - o))
            })
            .collect();
        let markers: Vec<(Cone<S>, Ray<S>)> = cases
            .iter()
            .map(|&(c, h, r, ray)| (Cone::new(c, Axis::Y, h, r), ray))
            .collect();
        let parry_markers: Vec<(PCone, PRay)> = cases
            .iter()
            .map(|&(c, h, r, ray)| {
                (
                    PCone::new(h, r),
                    PRay::new(p(ray.origin - c), p(ray.direction)),
                )
            })
            .collect();
        let truth = markers
            .iter()
            .map(|(c, ray)| {
                let o = ray_cone(
                    &query(ray),
                    e(c.center),
                    1,
                    c.half_height.into(),
                    c.radius.into(),
                );
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let mut table = Table::new(label("cone"), truth);
        table.add("closest", "parry3d", &parry_markers, |(c, r)| {
            c.cast_local_ray_and_get_normal(r, MAX, true).is_some()
        });
        table.add("closest", "isect", &markers, |(c, r)| {
            c.closest_hit(r, INTERVAL).is_some()
        });
        table.add("any", "parry3d", &parry_markers, |(c, r)| {
            c.intersects_local_ray(r, MAX)
        });
        table.add("any", "isect", &markers, |(c, r)| c.any_hit(r, INTERVAL));
        table.time(&mut rows);

        // Triangles, each ray through a point of its plane, inside the triangle for hits.
        let cases: Vec<(Triangle<S>, Ray<S>)> = (0..PAIRS)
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
        // Prepared once, as a `static` mesh or a ray traced through many triangles would be.
        let prepared: Vec<(PreparedTriangle<S>, Ray<S>)> = cases
            .iter()
            .map(|&(t, r)| (PreparedTriangle::from(t), r))
            .collect();
        let rays: Vec<(Triangle<S>, Option<WatertightRay<S>>)> = cases
            .iter()
            .map(|&(t, r)| (t, WatertightRay::try_new(&r).ok()))
            .collect();
        let truth = cases
            .iter()
            .map(|(t, ray)| {
                let o = ray_triangle(
                    &query(ray),
                    [t.v0, t.v1, t.v2].map(e),
                    isect::triangle::Culling::Off,
                );
                (o.margin >= BAND).then_some(o.hit.is_some())
            })
            .collect();
        let mut table = Table::new(label("triangle"), truth);
        table.add("closest", "parry3d", &parry, |(t, r)| {
            t.cast_local_ray_and_get_normal(r, MAX, true).is_some()
        });
        table.add("closest", "isect Cramer (default)", &cases, |(t, r)| {
            t.closest_hit_with::<Cramer>(r, INTERVAL).is_some()
        });
        table.add("closest", "isect Möller–Trumbore", &cases, |(t, r)| {
            t.closest_hit_with::<MollerTrumbore>(r, INTERVAL).is_some()
        });
        table.add("closest", "isect projection", &cases, |(t, r)| {
            t.closest_hit_with::<Projection>(r, INTERVAL).is_some()
        });
        table.add("closest", "isect watertight", &cases, |(t, r)| {
            t.closest_hit_with::<Watertight>(r, INTERVAL).is_some()
        });
        table.add(
            "closest",
            "isect watertight, prepared ray",
            &rays,
            |(t, r)| r.is_some_and(|r| r.closest_hit(t, INTERVAL).is_some()),
        );
        table.add("closest", "isect prepared triangle", &prepared, |(t, r)| {
            t.closest_hit(r, INTERVAL).is_some()
        });
        table.add("closest", "textbook", &cases, |(t, r)| {
            textbook_triangle(t, r).is_some()
        });
        table.add("any", "parry3d", &parry, |(t, r)| {
            t.intersects_local_ray(r, MAX)
        });
        table.add("any", "isect Cramer (default)", &cases, |(t, r)| {
            t.any_hit_with::<Cramer>(r, INTERVAL)
        });
        table.add("any", "isect Möller–Trumbore", &cases, |(t, r)| {
            t.any_hit_with::<MollerTrumbore>(r, INTERVAL)
        });
        table.add("any", "isect projection", &cases, |(t, r)| {
            t.any_hit_with::<Projection>(r, INTERVAL)
        });
        table.add("any", "isect watertight", &cases, |(t, r)| {
            t.any_hit_with::<Watertight>(r, INTERVAL)
        });
        table.add("any", "isect watertight, prepared ray", &rays, |(t, r)| {
            r.is_some_and(|r| r.any_hit(t, INTERVAL))
        });
        table.add("any", "isect prepared triangle", &prepared, |(t, r)| {
            t.any_hit(r, INTERVAL)
        });
        table.time(&mut rows);
    }
    rows
}
