//! Shading shared by the host renderer and the firmware: the same code in every numeric type,
//! so a frame's checksum is the same on every machine that runs it.

use isect::fixed_point::{Q16, Q24};
use isect::scene::Scene;
use isect::{Interval, Ray, Scalar, Vec3};

/// `const` conversions for the scene statics, rounding to nearest.
pub const fn c32(x: f64) -> f32 {
    x as f32
}

/// The identity, for `f64` scenes.
pub const fn c64(x: f64) -> f64 {
    x
}

/// To Q16.16, rounding to nearest (`INVALID` out of range).
pub const fn cq16(x: f64) -> Q16 {
    match Q16::from_f64(x) {
        Some(q) => q,
        None => Q16::INVALID,
    }
}

/// To Q24.8, rounding to nearest (`INVALID` out of range).
pub const fn cq24(x: f64) -> Q24 {
    match Q24::from_f64(x) {
        Some(q) => q,
        None => Q24::INVALID,
    }
}

/// The brightness of the first surface `ray` meets, `1..=255`, or `0` for the sky: Lambert
/// shading from a point light, with a hard shadow from an any-hit ray. Counts the shadow rays.
pub fn shade<S: Scalar>(
    scene: &Scene<'_, S>,
    light: Vec3<S>,
    ray: &Ray<S>,
    shadow_rays: &mut u32,
) -> u8 {
    let Some(hit) = scene.closest_hit(ray, Interval::new(S::ZERO, S::from_f64(100.0))) else {
        return 0;
    };
    let hit = hit.hit;
    let normal = if hit.front_face {
        hit.normal
    } else {
        -hit.normal
    };
    // The shadow ray leaves the surface by the kernels' own error bounds (no epsilon): the
    // scene lies within 10 units of the origin.
    let (to_light, clear) = hit.spawn(ray, S::from_f64(10.0), light - hit.point);
    *shadow_rays += 1;
    let blocked = scene.any_hit(&to_light, Interval::new(clear.min, S::ONE));
    let distance = to_light.direction.length().to_f64();
    let lambert = if distance > 0.0 {
        normal.dot(to_light.direction).to_f64() / distance
    } else {
        0.0
    };
    let lit = if blocked { 0.0 } else { lambert.max(0.0) };
    (1.0 + 254.0 * (0.08 + 0.92 * lit)) as u8
}

/// FNV-1a, 32 bits, over the frame's bytes.
pub fn checksum(frame: &[u8]) -> u32 {
    frame.iter().fold(0x811c_9dc5, |h, &b| {
        (h ^ u32::from(b)).wrapping_mul(0x0100_0193)
    })
}

/// One ASCII character per brightness level.
pub fn ascii(level: u8) -> char {
    const RAMP: &[u8] = b" .,:;=+*#%@";
    if level == 0 {
        ' '
    } else {
        RAMP[1 + (usize::from(level) * (RAMP.len() - 1) / 256).min(RAMP.len() - 2)] as char
    }
}
