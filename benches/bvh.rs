//! The BVH on a closed torus knot of about 1,000, 10,000 and 100,000 triangles (a tube swept
//! along the (2, 3) knot, no asset file): build time, bytes per triangle, and nanoseconds per
//! ray for closest and any hit, on 256 × 256 coherent camera rays looking at the knot and on as
//! many random rays through its box, against testing every triangle (`Mesh`) where that takes
//! less than a few seconds.
//!
//! ```text
//! cargo bench --bench bvh [-- --md benches/bvh.md]
//! ```

#[path = "support/tables.rs"]
mod tables;
#[path = "support/timing.rs"]
mod timing;
#[path = "support/torus_knot.rs"]
mod torus_knot;

use isect::bvh::{Bvh, Node};
use isect::scene::Mesh;
use isect::{Interval, Ray, Shape, Vec3};
use std::hint::black_box;
use std::time::Instant;
use torus_knot::{camera_rays, random_rays, torus_knot};

fn main() {
    let mut table = String::from(
        "| triangles | build ms | bytes per triangle | rays | BVH closest ns/ray | BVH any ns/ray | every triangle, closest ns/ray |\n|---|---|---|---|---|---|---|\n",
    );
    let interval = Interval::FORWARD;
    for (rings, sides) in [(64, 8), (320, 16), (1600, 32)] {
        let (vertices, indices) = torus_knot(rings, sides);
        let vertices: Vec<Vec3<f32>> = vertices.into_iter().map(Vec3::from).collect();
        let mesh = Mesh::try_new(&vertices, &indices).unwrap();
        let n = mesh.len();
        let mut nodes = vec![Node::EMPTY; Bvh::<f32>::nodes_needed(n)];
        let mut order = vec![0u32; n];
        let start = Instant::now();
        let used = Bvh::build(mesh, &mut nodes, &mut order)
            .unwrap()
            .nodes()
            .len();
        let build = start.elapsed().as_secs_f64() * 1e3;
        let bvh = Bvh::from_parts(mesh, &nodes[..used], &order);
        let bytes = (size_of_val(bvh.nodes()) + size_of_val(bvh.order())) as f64 / n as f64;
        for (name, rays) in [("camera", camera_rays()), ("random", random_rays())] {
            let rays: Vec<Ray<f32>> = rays
                .into_iter()
                .map(|(o, d)| Ray::new(Vec3::from(o), Vec3::from(d)))
                .collect();
            let tests = rays.len();
            let (closest, hits) = timing::per_test(tests, || {
                rays.iter()
                    .filter(|r| black_box(&bvh).closest_hit_indexed(r, interval).is_some())
                    .count()
            });
            let (any, _) = timing::per_test(tests, || {
                rays.iter()
                    .filter(|r| black_box(&bvh).any_hit(r, interval))
                    .count()
            });
            // Every triangle, on a sample of the rays where the mesh is large.
            let sample = (tests * 1000 / n).clamp(64, tests);
            let (every, _) = timing::per_test(sample, || {
                rays[..sample]
                    .iter()
                    .filter(|r| black_box(&mesh).closest_hit(r, interval).is_some())
                    .count()
            });
            println!(
                "{n:>7} triangles, {name} rays ({hits} of {tests} hit): build {build:.1} ms, {bytes:.1} B/triangle, closest {closest:.0} ns, any {any:.0} ns, every triangle {every:.0} ns"
            );
            table += &format!(
                "| {n} | {build:.1} | {bytes:.1} | {name} ({:.0} % hit) | {closest:.0} | {any:.0} | {every:.0} |\n",
                100.0 * hits as f64 / tests as f64
            );
        }
    }
    tables::keep(
        "--md",
        "cargo bench --bench bvh -- --md benches/bvh.md",
        "",
        &table,
    );
}
