//! The BVH on a closed torus knot of about 1,000, 10,000 and 100,000 triangles (a tube swept
//! along the (2, 3) knot, no asset file): build time, bytes per triangle, and nanoseconds per
//! ray for closest and any hit, on 256 × 256 coherent camera rays looking at the knot and on as
//! many random rays through its box, against testing every triangle (`Mesh`) where that takes
//! less than a few seconds.
//!
//! ```text
//! cargo bench --bench bvh [-- --md benches/bvh.md]
//! ```

#[path = "support/timing.rs"]
mod timing;

use isect::bvh::{Bvh, Node};
use isect::scene::Mesh;
use isect::{Interval, Ray, Shape, Vec3};
use std::hint::black_box;
use std::time::Instant;

/// A tube of `rings × sides` quads (two triangles each) around the (2, 3) torus knot.
fn torus_knot(rings: usize, sides: usize) -> (Vec<Vec3<f32>>, Vec<[u16; 3]>) {
    use std::f64::consts::TAU;
    let curve = |s: f64| {
        let (p, q) = (2.0, 3.0);
        let r = 2.0 + (q * s).cos();
        [r * (p * s).cos(), r * (p * s).sin(), -(q * s).sin()]
    };
    let mut vertices = Vec::with_capacity(rings * sides);
    for i in 0..rings {
        let s = TAU * i as f64 / rings as f64;
        let (a, b) = (curve(s), curve(s + 1e-4));
        let t = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let norm = |v: [f64; 3]| {
            let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            v.map(|x| x / l)
        };
        let t = norm(t);
        let cross = |u: [f64; 3], v: [f64; 3]| {
            [
                u[1] * v[2] - u[2] * v[1],
                u[2] * v[0] - u[0] * v[2],
                u[0] * v[1] - u[1] * v[0],
            ]
        };
        let n = norm(cross(t, [0.0, 0.0, 1.0]));
        let m = cross(t, n);
        for j in 0..sides {
            let phi = TAU * j as f64 / sides as f64;
            let (c, s) = (0.4 * phi.cos(), 0.4 * phi.sin());
            let v = [0, 1, 2].map(|k| a[k] + c * n[k] + s * m[k]);
            vertices.push(Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32));
        }
    }
    let id = |i: usize, j: usize| ((i % rings) * sides + j % sides) as u16;
    let mut indices = Vec::with_capacity(2 * rings * sides);
    for i in 0..rings {
        for j in 0..sides {
            let [a, b, c, d] = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
            indices.push([a, b, c]);
            indices.push([a, c, d]);
        }
    }
    (vertices, indices)
}

struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f32 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 40) as f32) / (1u64 << 24) as f32
    }
}

const SIDE: usize = 256;

fn camera_rays() -> Vec<Ray<f32>> {
    let eye = Vec3::new(0.0, -9.0, 4.0);
    (0..SIDE * SIDE)
        .map(|k| {
            let (x, y) = ((k % SIDE) as f32, (k / SIDE) as f32);
            let (u, v) = (x / SIDE as f32 - 0.5, y / SIDE as f32 - 0.5);
            let target = Vec3::new(7.0 * u, 0.0, -7.0 * v);
            Ray::new(eye, target - eye)
        })
        .collect()
}

fn random_rays() -> Vec<Ray<f32>> {
    let mut rng = Rng(7);
    let mut point = |half: f32| {
        Vec3::new(
            (rng.unit() - 0.5) * 2.0 * half,
            (rng.unit() - 0.5) * 2.0 * half,
            (rng.unit() - 0.5) * half,
        )
    };
    (0..SIDE * SIDE)
        .map(|_| {
            let (a, b) = (point(4.0), point(4.0));
            Ray::new(a, b - a)
        })
        .collect()
}

fn main() {
    let mut table = String::from(
        "| triangles | build ms | bytes per triangle | rays | BVH closest ns/ray | BVH any ns/ray | every triangle, closest ns/ray |\n|---|---|---|---|---|---|---|\n",
    );
    let interval = Interval::FORWARD;
    for (rings, sides) in [(64, 8), (320, 16), (1600, 32)] {
        let (vertices, indices) = torus_knot(rings, sides);
        let mesh = Mesh::new(&vertices, &indices).unwrap();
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
    println!("\n{table}");
    let mut args = std::env::args().skip_while(|a| a != "--md");
    if let Some(path) = args.nth(1) {
        let header = "<!-- Written by `cargo bench --bench bvh -- --md benches/bvh.md`. -->";
        std::fs::write(&path, format!("{header}\n\n{table}")).expect("the table is written");
    }
}
