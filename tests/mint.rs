//! The `mint` feature with a real vector library: a glam user's vectors go in and come back out
//! without touching isect's own type.

use isect::triangle::Triangle;
use isect::{Interval, Ray, Shape, Sphere, Vec3};

fn v(g: glam::Vec3) -> Vec3<f32> {
    mint::Vector3::from(g).into()
}

fn g(v: Vec3<f32>) -> glam::Vec3 {
    mint::Vector3::from(v).into()
}

#[test]
fn glam_vectors_in_and_out() {
    let eye = glam::Vec3::new(0.0, 1.0, 5.0);
    let forward = glam::Vec3::NEG_Z * 2.0;
    let ray = Ray::new(v(eye), v(forward));

    let ball = Sphere::new(v(glam::Vec3::new(0.0, 1.0, 0.0)), 1.0);
    let hit = ball.closest_hit(&ray, Interval::FORWARD).unwrap();
    assert_eq!(hit.t, 2.0);
    assert_eq!(g(hit.point), glam::Vec3::new(0.0, 1.0, 1.0));
    assert_eq!(g(hit.normal), glam::Vec3::Z);
    // The same point from glam's own arithmetic.
    assert_eq!(g(hit.point), eye + forward * hit.t);

    let [a, b, c] = [glam::Vec3::X, glam::Vec3::Y, glam::Vec3::Z].map(v);
    let tri = Triangle::new(a, b, c);
    let diagonal = Ray::new(Vec3::ZERO, v(glam::Vec3::ONE));
    let hit = tri.closest_hit(&diagonal, Interval::FORWARD).unwrap();
    let expected = glam::Vec3::splat(1.0 / 3.0);
    assert!((g(hit.point) - expected).length() < 1e-6);
    assert!((g(hit.normal) - glam::Vec3::ONE.normalize()).length() < 1e-6);
}

#[test]
fn points_convert_too() {
    let p: mint::Point3<f32> = glam::Vec3::new(1.0, -2.0, 3.5).into();
    let ours: Vec3<f32> = p.into();
    assert_eq!(ours, Vec3::new(1.0, -2.0, 3.5));
    let back: mint::Point3<f32> = ours.into();
    assert_eq!(glam::Vec3::from(back), glam::Vec3::new(1.0, -2.0, 3.5));
}
