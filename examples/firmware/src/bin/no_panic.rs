//! The link-time no-panic proof: every public query of the crate, on inputs the compiler cannot
//! see through, in `f32` and Q16.16, with a panic handler that calls a function no library
//! defines. If any panic is reachable from these calls, the link fails.
//!
//! ```text
//! cargo build --release --bin no_panic
//! cargo build --release --bin no_panic --target thumbv6m-none-eabi --features no-panic-f32-only
//! cargo build --release --bin no_panic --target thumbv6m-none-eabi --features no-panic-q16-only
//! ```
//!
//! The Cortex-M0's 256 KiB of flash holds one type's half at a time.

#![no_std]
#![no_main]
// Each half for the Cortex-M0 leaves the other type's imports unused.
#![cfg_attr(
    any(feature = "no-panic-f32-only", feature = "no-panic-q16-only"),
    allow(unused_imports)
)]

use core::hint::black_box;
use cortex_m_rt::entry;
use isect::aabb::{Aabb, SlabRay};
use isect::bilinear::BilinearPatch;
use isect::bvh::{Bvh, Node, SceneBvh};
use isect::capsule::Capsule;
use isect::cone::Cone;
use isect::cuboid::Cuboid;
use isect::cylinder::Cylinder;
use isect::disc::Disc;
use isect::fixed_point::Q16;
use isect::implicit::{Implicit, Search};
use isect::oriented_box::OrientedBox;
use isect::parametric::{Parametric, Subdivision};
use isect::scene::{Mesh, Object, QuadMesh, Scene};
use isect::triangle::{
    Cramer, MollerTrumbore, PreparedTriangle, Projection, RayBatch, Triangle, TriangleBatch,
    Watertight, WatertightRay,
};
use isect::{Arithmetic, Axis, Interval, Plane, Ray, Scalar, Shape, Sphere, Vec3};

fn v<S: Scalar>(seed: S) -> Vec3<S> {
    Vec3::new(black_box(seed), black_box(seed), black_box(seed))
}

/// A unit sphere, as an implicit surface, in each type.
#[cfg(not(feature = "no-panic-q16-only"))]
fn ball_f32(p: Vec3<f32>) -> f32 {
    p.length_squared() - 1.0
}
#[cfg(not(feature = "no-panic-f32-only"))]
fn ball_q16(p: Vec3<Q16>) -> Q16 {
    p.length_squared() - Q16::ONE
}

/// A saddle, as a parametric surface, in each type.
fn saddle<S: Scalar>(u: S, v: S) -> Vec3<S> {
    Vec3::new(u, v, u * v)
}

fn exercise<S: Scalar>(
    x: S,
    f: fn(Vec3<S>) -> S,
    vertices: &[Vec3<S>],
    prepared: PreparedTriangle<S>,
) -> usize {
    let ray = Ray::new(v(x), v(x));
    let interval = Interval::new(black_box(x), black_box(S::INFINITY));
    let tri = Triangle::new(v(x), v(x), v(x));
    let mut hits = 0;
    let mut count = |hit: bool| hits += usize::from(black_box(hit));
    let sphere = Sphere::new(v(x), x);
    count(sphere.closest_hit(&ray, interval).is_some());
    count(sphere.any_hit(&ray, interval));
    let plane = Plane::new(v(x), x);
    count(plane.closest_hit(&ray, interval).is_some());
    count(plane.any_hit(&ray, interval));
    let cuboid = Cuboid::new(v(x), v(x));
    count(cuboid.closest_hit(&ray, interval).is_some());
    count(cuboid.closest_hit_face(&ray, interval).is_some());
    count(cuboid.any_hit(&ray, interval));
    let disc = Disc::new(v(x), v(x), x);
    count(disc.closest_hit(&ray, interval).is_some());
    count(disc.any_hit(&ray, interval));
    let cylinder = Cylinder::new(v(x), Axis::ALL[black_box(1) % 3], x, x);
    count(cylinder.closest_hit(&ray, interval).is_some());
    count(cylinder.any_hit(&ray, interval));
    let capsule = Capsule::new(v(x), Axis::ALL[black_box(2) % 3], x, x);
    count(capsule.closest_hit(&ray, interval).is_some());
    count(capsule.any_hit(&ray, interval));
    let cone = Cone::new(v(x), Axis::ALL[black_box(2) % 3], x, x);
    count(cone.closest_hit(&ray, interval).is_some());
    count(cone.any_hit(&ray, interval));
    let turned = OrientedBox::new(v(x), [v(x), v(x), v(x)], v(x));
    count(turned.closest_hit(&ray, interval).is_some());
    count(turned.closest_hit_face(&ray, interval).is_some());
    count(turned.any_hit(&ray, interval));
    count(tri.closest_hit(&ray, interval).is_some());
    count(tri.any_hit(&ray, interval));
    count(
        tri.closest_hit_with::<MollerTrumbore>(&ray, interval)
            .is_some(),
    );
    count(tri.any_hit_with::<MollerTrumbore>(&ray, interval));
    count(tri.closest_hit_with::<Cramer>(&ray, interval).is_some());
    count(tri.any_hit_with::<Cramer>(&ray, interval));
    count(tri.closest_hit_with::<Projection>(&ray, interval).is_some());
    count(tri.any_hit_with::<Projection>(&ray, interval));
    count(tri.closest_hit_with::<Watertight>(&ray, interval).is_some());
    count(tri.any_hit_with::<Watertight>(&ray, interval));
    if let Ok(w) = WatertightRay::try_new(&ray) {
        count(w.closest_hit(&tri, interval).is_some());
        count(w.any_hit(&tri, interval));
    }
    count(prepared.closest_hit(&ray, interval).is_some());
    if let Some(hit) = sphere.closest_hit(&ray, interval) {
        let (spawned, clear) = hit.spawn(&ray, black_box(x), v(x));
        count(sphere.any_hit(&spawned, clear));
    }
    count(prepared.any_hit(&ray, interval));
    // Unchecked and u32 meshes: a bad index is a missing triangle, not a panic.
    let wide = [[0u32, 1, 2], [black_box(0), black_box(7), black_box(1)]];
    let unchecked = Mesh::new_u32(vertices, &wide);
    count(unchecked.closest_hit_indexed(&ray, interval).is_some());
    count(unchecked.contains(v(x)));
    let mut point = v(x);
    let axis = black_box(isect::Axis::Y);
    point[axis] = point[axis] + x;
    point += v(x);
    count(Mesh::try_new_u32(vertices, &wide).is_ok() && point.x > x);
    let faces = [[0u16, 1, 2], [black_box(0), black_box(2), black_box(1)]];
    if let Ok(mesh) = Mesh::try_new(vertices, &faces) {
        count(mesh.closest_hit_indexed(&ray, interval).is_some());
        count(mesh.any_hit(&ray, interval));
        count(mesh.triangle(black_box(1)).is_some());
        count(mesh.contains(v(x)));
        count(mesh.hit_count(&ray, interval) > black_box(1));
        mesh.for_each_hit(&ray, interval, |hit, i| count(hit.t > x && i > 0));
        let mut all = heapless::Vec::<_, 2>::new();
        count(mesh.all_hits(&ray, interval, &mut all) > all.len());
        let mut nodes = [Node::EMPTY; 3];
        let mut order = [0u32; 2];
        let nodes = nodes.get_mut(..black_box(3)).unwrap_or(&mut []);
        if let Ok(bvh) = Bvh::build(mesh, nodes, &mut order) {
            count(bvh.closest_hit_indexed(&ray, interval).is_some());
            count(bvh.any_hit(&ray, interval));
            count(bvh.contains(v(x)));
            count(bvh.hit_count(&ray, interval) > black_box(1));
            bvh.for_each_hit(&ray, interval, |hit, i| count(hit.t > x && i > 0));
            count(bvh.all_hits(&ray, interval, &mut all) > all.len());
        }
        let implicit = Implicit::new(
            f,
            Search {
                reach: x,
                steps: black_box(16),
                refinements: black_box(16),
            },
            x,
        );
        count(implicit.closest_hit(&ray, interval).is_some());
        count(implicit.any_hit(&ray, interval));
        let search = Subdivision {
            levels: black_box(30),
            boxes: black_box(64),
            newton: black_box(8),
            tolerance: x,
        };
        let patch = Parametric::new(saddle, [Interval::new(x, x); 2], [x, x], search, x);
        count(patch.closest_hit_uv(&ray, interval).is_some());
        count(patch.any_hit(&ray, interval));
        count(patch.bounding_box().contains(v(x)));
        let patch_checked =
            Parametric::try_new(saddle, [Interval::new(x, x); 2], [x, x], search, x);
        count(patch_checked.is_ok());
        let objects = [
            Object::Sphere(sphere),
            Object::Plane(plane),
            Object::Cuboid(cuboid),
            Object::Disc(disc),
            Object::Cylinder(cylinder),
            Object::Capsule(capsule),
            Object::Custom(&cone),
            Object::OrientedBox(&turned),
            Object::Triangle(tri),
            Object::PreparedTriangle(&prepared),
            Object::Mesh(mesh),
            Object::Implicit(implicit),
            Object::Custom(&patch),
        ];
        let scene = Scene::new(&objects);
        count(scene.closest_hit(&ray, interval).is_some());
        count(scene.any_hit(&ray, interval));
        // Enough for every object (earlier, too few: the build failed, so the traversal was not
        // linked into the proof).
        let mut nodes = [Node::EMPTY; SceneBvh::<f32>::nodes_needed(13)];
        let mut order = [0u32; 13];
        let nodes = nodes.get_mut(..black_box(25)).unwrap_or(&mut []);
        if let Ok(tree) = SceneBvh::build(scene, nodes, &mut order) {
            count(tree.closest_hit(&ray, interval).is_some());
            count(tree.any_hit(&ray, interval));
        }
    }
    let mut batch: TriangleBatch<S, 4> = TriangleBatch::new();
    for _ in 0..black_box(5) {
        count(batch.push(Triangle::new(v(x), v(x), v(x))).is_ok());
    }
    count(batch.get(black_box(2)).is_some());
    count(batch.closest_hit_indexed(&ray, interval).is_some());
    count(batch.any_hit(&ray, interval));
    let mut rays: RayBatch<S, 4> = RayBatch::new();
    for _ in 0..black_box(5) {
        count(rays.push(Ray::new(v(x), v(x))).is_ok());
    }
    count(rays.get(black_box(3)).is_some());
    count(rays.closest_hits(&tri, interval)[black_box(1) & 3].is_some());
    count(rays.any_hits(&tri, interval)[black_box(2) & 3]);
    let boxed = Aabb::new(v(x), v(x)).union(sphere.bounding_box());
    count(boxed.hits(&SlabRay::new(&ray), interval));
    count(boxed.include(v(x)).union(tri.bounding_box()).contains(v(x)));
    count(Ray::try_new(v(x), v(x)).is_ok());
    count(Sphere::try_new(v(x), x).is_ok());
    count(Plane::try_new(v(x), x).is_ok());
    count(Cuboid::try_new(v(x), v(x)).is_ok());
    count(Disc::try_new(v(x), v(x), x).is_ok());
    count(Cylinder::try_new(v(x), Axis::Z, x, x).is_ok());
    count(Capsule::try_new(v(x), Axis::Z, x, x).is_ok());
    count(Cone::try_new(v(x), Axis::Z, x, x).is_ok());
    count(OrientedBox::try_new(v(x), [v(x), v(x), v(x)], v(x)).is_ok());
    count(Triangle::try_new(v(x), v(x), v(x)).is_ok());
    count(
        Implicit::try_new(
            f,
            Search {
                reach: x,
                steps: black_box(8),
                refinements: black_box(8),
            },
            x,
        )
        .is_ok(),
    );
    hits
}

/// The bilinear patch and quad meshes in type `$t`: alone, in a quad mesh (checked and
/// unchecked indices) and in a scene with its BVH (`closest_hit_uv` and
/// `closest_hit_indexed` are each type's own, so a function per type).
macro_rules! exercise_bilinear {
    ($name:ident, $t:ty, $skip:literal) => {
        #[cfg(not(feature = $skip))]
        fn $name(x: $t) -> usize {
            let mut hits = 0;
            let mut count = |hit: bool| hits += usize::from(hit);
            let ray = Ray::new(v(x), v(x));
            let interval = Interval::new(black_box(x), black_box(<$t as Arithmetic>::INFINITY));
            let patch = BilinearPatch::new(v(x), v(x), v(x), v(x));
            count(patch.closest_hit_uv(&ray, interval).is_some());
            count(patch.any_hit(&ray, interval));
            count(patch.bounding_box().contains(v(x)));
            let vertices = [v(x), v(x), v(x), v(x)];
            let quads = [[0u16, 1, 2, 3], [black_box(0), black_box(9), 1, 2]];
            let unchecked = QuadMesh::new(&vertices, &quads);
            count(unchecked.closest_hit_indexed(&ray, interval).is_some());
            count(unchecked.patch(black_box(1)).is_some());
            let first = quads.get(..black_box(1)).unwrap_or(&[]);
            if let Ok(mesh) = QuadMesh::try_new(&vertices, first) {
                count(mesh.closest_hit_indexed(&ray, interval).is_some());
                count(mesh.any_hit(&ray, interval));
                let objects = [Object::Custom(&patch), Object::Custom(&mesh)];
                let scene = Scene::new(&objects);
                count(scene.closest_hit(&ray, interval).is_some());
                count(scene.any_hit(&ray, interval));
                let mut nodes = [Node::EMPTY; SceneBvh::<$t>::nodes_needed(2)];
                let mut order = [0u32; 2];
                if let Ok(tree) = SceneBvh::build(scene, &mut nodes, &mut order) {
                    count(tree.closest_hit(&ray, interval).is_some());
                    count(tree.any_hit(&ray, interval));
                }
            }
            hits
        }
    };
}

exercise_bilinear!(exercise_bilinear_f32, f32, "no-panic-q16-only");
exercise_bilinear!(exercise_bilinear_q16, Q16, "no-panic-f32-only");

#[entry]
fn main() -> ! {
    #[cfg(not(feature = "no-panic-q16-only"))]
    {
        let f = black_box(0.5f32);
        let vertices_f32 = [v(f), v(f), v(f)];
        let prepared_f32 = PreparedTriangle::new(v(f), v(f), v(f));
        black_box(exercise(f, ball_f32, &vertices_f32, prepared_f32));
        black_box(exercise_bilinear_f32(f));
    }
    #[cfg(not(feature = "no-panic-f32-only"))]
    {
        let q = Q16::from_bits(black_box(32768));
        let vertices_q16 = [v(q), v(q), v(q)];
        let prepared_q16 = PreparedTriangle::from(Triangle::new(v(q), v(q), v(q)));
        let conversions = usize::from(Q16::from_f64(black_box(0.25)).is_some())
            + usize::from(Q16::from_f32(black_box(0.5)).is_some());
        black_box(exercise(q, ball_q16, &vertices_q16, prepared_q16));
        black_box(exercise_bilinear_q16(q));
        black_box(conversions);
    }
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    unsafe extern "C" {
        /// Defined nowhere: a reachable panic fails the link.
        fn isect_reachable_panic() -> !;
    }
    // SAFETY: never called in a linked binary; if a panic were reachable, the link would fail.
    unsafe { isect_reachable_panic() }
}
