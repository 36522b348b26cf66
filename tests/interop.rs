//! The crate as a glam, nalgebra or OBJ-loader program meets it: their vectors go in and come
//! back out with `.into()`, and a loader's flat buffers become a mesh without a copy.

use isect::bvh::{Bvh, Node};
use isect::scene::Mesh;
use isect::triangle::Triangle;
use isect::{Interval, Ray, Shape, Sphere, Vec3};

#[test]
fn glam_vectors_in_and_out() {
    let eye = glam::Vec3::new(0.0, 1.0, 5.0);
    let forward = glam::Vec3::NEG_Z * 2.0;
    let ray = Ray::new(eye.into(), forward.into());

    let ball = Sphere::new(glam::Vec3::new(0.0, 1.0, 0.0).into(), 1.0);
    let hit = ball.closest_hit(&ray, Interval::FORWARD).unwrap();
    assert_eq!(hit.t, 2.0);
    assert_eq!(glam::Vec3::from(hit.point), glam::Vec3::new(0.0, 1.0, 1.0));
    assert_eq!(glam::Vec3::from(hit.normal), glam::Vec3::Z);
    // The same point from glam's own arithmetic.
    assert_eq!(glam::Vec3::from(hit.point), eye + forward * hit.t);

    let [a, b, c] = [glam::Vec3::X, glam::Vec3::Y, glam::Vec3::Z].map(Vec3::from);
    let diagonal = Ray::new(Vec3::ZERO, glam::Vec3::ONE.into());
    let hit = Triangle::new(a, b, c)
        .closest_hit(&diagonal, Interval::FORWARD)
        .unwrap();
    let point = glam::Vec3::from(hit.point);
    assert!((point - glam::Vec3::splat(1.0 / 3.0)).length() < 1e-6);

    // f64 and the SIMD-aligned type too.
    let d: Vec3<f64> = glam::DVec3::new(1.0, 2.0, 3.0).into();
    assert_eq!(glam::DVec3::from(d), glam::DVec3::new(1.0, 2.0, 3.0));
    let a: Vec3<f32> = glam::Vec3A::new(1.0, 2.0, 3.0).into();
    assert_eq!(glam::Vec3A::from(a), glam::Vec3A::new(1.0, 2.0, 3.0));
}

#[test]
fn nalgebra_points_and_vectors_in_and_out() {
    let eye = nalgebra::Point3::new(0.0f64, 1.0, 5.0);
    let forward = nalgebra::Vector3::new(0.0, 0.0, -2.0);
    let ray = Ray::new(eye.into(), forward.into());
    let ball = Sphere::new(nalgebra::Point3::new(0.0, 1.0, 0.0).into(), 1.0);
    let hit = ball.closest_hit(&ray, Interval::FORWARD).unwrap();
    let point = nalgebra::Point3::from(hit.point);
    assert_eq!(point, eye + forward * hit.t);
    assert_eq!(nalgebra::Vector3::from(hit.normal), nalgebra::Vector3::z());
    let v: Vec3<f32> = nalgebra::Vector3::new(1.0f32, -2.0, 3.5).into();
    assert_eq!(
        nalgebra::Point3::from(v),
        nalgebra::Point3::new(1.0, -2.0, 3.5)
    );
}

#[test]
fn mint_carries_any_other_library() {
    let p: mint::Point3<f32> = glam::Vec3::new(1.0, -2.0, 3.5).into();
    let ours: Vec3<f32> = p.into();
    assert_eq!(ours, Vec3::new(1.0, -2.0, 3.5));
    let back: mint::Vector3<f32> = ours.into();
    assert_eq!(glam::Vec3::from(back), glam::Vec3::new(1.0, -2.0, 3.5));
}

/// A grid of `n × n` vertices as an OBJ loader (`tobj`) hands it over: positions as one flat
/// `f32` list, triangles as one flat `u32` list.
fn loaded_grid(n: u32) -> (Vec<f32>, Vec<u32>) {
    let mut positions = Vec::new();
    for j in 0..n {
        for i in 0..n {
            positions.extend([i as f32, j as f32, -5.0]);
        }
    }
    let mut indices = Vec::new();
    for j in 0..n - 1 {
        for i in 0..n - 1 {
            let k = j * n + i;
            indices.extend([k, k + 1, k + n + 1, k, k + n + 1, k + n]);
        }
    }
    (positions, indices)
}

#[test]
fn a_loaders_flat_buffers_are_a_mesh_in_place() {
    // 90,000 vertices: past what u16 indices can name.
    let (positions, indices) = loaded_grid(300);
    let vertices: &[Vec3<f32>] = bytemuck::cast_slice(&positions);
    let triangles: &[[u32; 3]] = bytemuck::cast_slice(&indices);
    let mesh = Mesh::try_new_u32(vertices, triangles).unwrap();
    assert_eq!(mesh.len(), 2 * 299 * 299);
    // Borrowed, not copied.
    assert_eq!(mesh.vertices().as_ptr().cast::<f32>(), positions.as_ptr());

    let mut nodes = vec![Node::EMPTY; Bvh::<f32>::nodes_needed(mesh.len())];
    let mut order = vec![0u32; mesh.len()];
    let bvh = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
    // A ray at the far corner's cell, whose vertices have indices above 65,535.
    let ray = Ray::new(Vec3::new(298.75, 298.25, 0.0), Vec3::new(0.0, 0.0, -1.0));
    let (hit, triangle) = bvh.closest_hit_indexed(&ray, Interval::FORWARD).unwrap();
    assert_eq!(hit.t, 5.0);
    assert_eq!(
        Some((hit, triangle)),
        mesh.closest_hit_indexed(&ray, Interval::FORWARD)
    );
    let [a, _, _] = triangles[triangle];
    assert!(a > u32::from(u16::MAX));

    // A bad index is refused, and names its triangle.
    let mut bad = indices.clone();
    bad[7] = 90_000;
    let bad: &[[u32; 3]] = bytemuck::cast_slice(&bad);
    assert_eq!(Mesh::try_new_u32(vertices, bad).unwrap_err().triangle, 2);
}
