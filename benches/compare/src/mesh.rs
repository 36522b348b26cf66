//! isect's `Bvh` (with the watertight test) against parry3d's `TriMesh` (its own BVH) on the
//! torus knot of about 1,000, 10,000 and 100,000 triangles, `f32`, single rays: build time per
//! triangle, and closest and any hit on camera and random rays. The disagreements column of
//! these rows counts rays where the implementation's hit/miss differs from isect's answer by
//! testing every triangle (`Mesh`), on the first 512 rays.

#[path = "../../support/torus_knot.rs"]
mod torus_knot;

use crate::{Row, timing};
use isect::bvh::{Bvh, Node};
use isect::scene::Mesh;
use isect::{Interval, Ray, Shape, Vec3};
use parry3d::math::Vector;
use parry3d::query::{Ray as PRay, RayCast};
use parry3d::shape::TriMesh;
use std::hint::black_box;
use std::time::Instant;
use torus_knot::{camera_rays, random_rays, torus_knot};

const MAX: f32 = 1e30;

/// One timed pass over the rays, returning its hit count.
type Pass<'a> = Box<dyn Fn() -> usize + 'a>;
const CHECKED: usize = 512;

pub fn run() -> Vec<Row> {
    let mut rows = Vec::new();
    let interval = Interval::new(0.0, MAX);
    for (rings, sides) in [(64, 8), (320, 16), (1600, 32)] {
        let (points, indices) = torus_knot(rings, sides);
        let vertices: Vec<Vec3<f32>> = points.iter().map(|&p| Vec3::from(p)).collect();
        let mesh = Mesh::try_new(&vertices, &indices).unwrap();
        let n = mesh.len();
        let mut nodes = vec![Node::EMPTY; Bvh::<f32>::nodes_needed(n)];
        let mut order = vec![0u32; n];
        let start = Instant::now();
        let built = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
        let ours_build = start.elapsed().as_nanos() as f64 / n as f64;
        let bvh = Bvh::from_parts(mesh, built.nodes(), built.order());
        let parry_vertices: Vec<Vector> = points
            .iter()
            .map(|p| Vector::new(p[0], p[1], p[2]))
            .collect();
        let parry_indices: Vec<[u32; 3]> = indices.iter().map(|t| t.map(u32::from)).collect();
        let start = Instant::now();
        let trimesh = TriMesh::new(parry_vertices, parry_indices).unwrap();
        let parry_build = start.elapsed().as_nanos() as f64 / n as f64;
        let label = format!("f32 | mesh of {n}");
        for (who, ns) in [("parry3d", parry_build), ("isect BVH", ours_build)] {
            rows.push(Row {
                key: format!("{label} | - | build, ns per triangle | {who}"),
                ns,
                ratio: ns / parry_build,
                hits: 0.0,
                wrong: 0,
            });
        }
        for (workload, rays) in [("camera", camera_rays()), ("random", random_rays())] {
            let ours: Vec<Ray<f32>> = rays
                .iter()
                .map(|&(o, d)| Ray::new(Vec3::from(o), Vec3::from(d)))
                .collect();
            let theirs: Vec<PRay> = rays
                .iter()
                .map(|&(o, d)| {
                    PRay::new(Vector::new(o[0], o[1], o[2]), Vector::new(d[0], d[1], d[2]))
                })
                .collect();
            let truth: Vec<bool> = ours[..CHECKED]
                .iter()
                .map(|r| mesh.closest_hit(r, interval).is_some())
                .collect();
            let wrong = |answer: &dyn Fn(usize) -> bool| {
                (0..CHECKED).filter(|&k| answer(k) != truth[k]).count()
            };
            // Each query through an opaque function pointer, as in `suite.rs`.
            let parry_closest: fn(&TriMesh, &PRay) -> bool =
                black_box(|m, r| m.cast_local_ray_and_get_normal(r, MAX, true).is_some());
            let parry_any: fn(&TriMesh, &PRay) -> bool =
                black_box(|m, r| m.intersects_local_ray(r, MAX));
            let ours_closest: fn(&Bvh<f32>, &Ray<f32>) -> bool =
                black_box(|b, r| b.closest_hit_indexed(r, Interval::new(0.0, MAX)).is_some());
            let ours_any: fn(&Bvh<f32>, &Ray<f32>) -> bool =
                black_box(|b, r| b.any_hit(r, Interval::new(0.0, MAX)));
            let passes: [(&str, &str, Pass, usize); 4] = [
                (
                    "closest",
                    "parry3d",
                    Box::new(|| theirs.iter().filter(|r| parry_closest(&trimesh, r)).count()),
                    wrong(&|k| {
                        trimesh
                            .cast_local_ray_and_get_normal(&theirs[k], MAX, true)
                            .is_some()
                    }),
                ),
                (
                    "closest",
                    "isect BVH",
                    Box::new(|| ours.iter().filter(|r| ours_closest(&bvh, r)).count()),
                    wrong(&|k| bvh.closest_hit_indexed(&ours[k], interval).is_some()),
                ),
                (
                    "any",
                    "parry3d",
                    Box::new(|| theirs.iter().filter(|r| parry_any(&trimesh, r)).count()),
                    wrong(&|k| trimesh.intersects_local_ray(&theirs[k], MAX)),
                ),
                (
                    "any",
                    "isect BVH",
                    Box::new(|| ours.iter().filter(|r| ours_any(&bvh, r)).count()),
                    wrong(&|k| bvh.any_hit(&ours[k], interval)),
                ),
            ];
            let runs: Vec<&dyn Fn() -> usize> = passes.iter().map(|p| &*p.2).collect();
            let times = timing::interleaved(ours.len(), &runs);
            let mut parry = f64::NAN;
            for ((query, who, _, wrong), (ns, hits)) in passes.iter().zip(times) {
                if *who == "parry3d" {
                    parry = ns;
                }
                rows.push(Row {
                    key: format!("{label} | {workload} | {query} | {who}"),
                    ns,
                    ratio: ns / parry,
                    hits: hits as f64 / ours.len() as f64,
                    wrong: *wrong,
                });
            }
        }
    }
    rows
}
