//! The knot frame, shared by the firmware's `knot` binary and its build script (which renders
//! it on the host to embed the expected checksum): a 64 × 32 view of the torus knot through
//! its BVH, one byte of shade per pixel, and the frame's FNV-1a checksum.

use isect::bvh::Bvh;
use isect::{Interval, Ray, Scalar, Vec3};

pub const WIDTH: usize = 64;
pub const HEIGHT: usize = 32;

/// The ray through pixel `(x, y)`: from the eye `(0, −9, 4)` towards the plane `y = 0`.
pub fn primary<S: Scalar>(x: usize, y: usize) -> Ray<S> {
    let u = (x as f64 + 0.5) / WIDTH as f64 - 0.5;
    let v = (y as f64 + 0.5) / HEIGHT as f64 - 0.5;
    let (eye, target) = ([0.0, -9.0, 4.0], [8.0 * u, 0.0, -4.0 * v]);
    let vec = |p: [f64; 3]| Vec3::new(S::from_f64(p[0]), S::from_f64(p[1]), S::from_f64(p[2]));
    let d = [0, 1, 2].map(|k| target[k] - eye[k]);
    Ray::new(vec(eye), vec(d))
}

/// Renders into `frame` (`WIDTH·HEIGHT` bytes): 0 for the background, else 1 + the triangle's
/// facing towards the light in eight steps. Returns the checksum.
pub fn render<S: Scalar>(bvh: &Bvh<'_, S>, frame: &mut [u8]) -> u32 {
    let light = Vec3::new(S::from_f64(0.48), S::from_f64(-0.64), S::from_f64(0.6));
    for (k, pixel) in frame.iter_mut().enumerate() {
        let ray = primary::<S>(k % WIDTH, k / WIDTH);
        *pixel = match bvh.closest_hit_indexed(&ray, Interval::FORWARD) {
            None => 0,
            Some((hit, _)) => {
                let n = hit.normal;
                let facing = (n.x * light.x + n.y * light.y + n.z * light.z)
                    .to_f64()
                    .abs();
                1 + (facing * 7.99) as u8
            }
        };
    }
    checksum(frame)
}

/// FNV-1a over the bytes.
pub fn checksum(frame: &[u8]) -> u32 {
    frame.iter().fold(0x811c_9dc5, |h, &b| {
        (h ^ u32::from(b)).wrapping_mul(0x0100_0193)
    })
}
