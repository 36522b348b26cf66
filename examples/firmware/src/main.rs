//! The demo scene on a microcontroller: a 64×32 frame in `f32` and in Q16.16, printed over
//! semihosting as ASCII art with its checksum; the exit status says whether both checksums
//! match the host's for the same scene and type.
//!
//! ```text
//! cargo run --release                               # Cortex-M4F, QEMU mps2-an386
//! cargo run --release --target thumbv6m-none-eabi   # Cortex-M0, QEMU microbit (soft-float f32)
//! ```

#![no_std]
#![no_main]
#![allow(dead_code)] // the shared demo files carry what only the host renderer uses

#[macro_use]
#[path = "../../demo/scene.rs"]
mod scene;
mod halt;
#[path = "../../demo/shade.rs"]
mod shade;

use cortex_m_rt::entry;
use cortex_m_semihosting::{hprint, hprintln};
use isect::fixed_point::Q16;
use isect::scene::Scene;
use isect::{Ray, Scalar, Vec3};
use shade::{ascii, c32, checksum, cq16, shade};

demo_scene!(scene_f32, f32, c32, 1.0);
demo_scene!(scene_q16, Q16, cq16, 1.0);

const WIDTH: usize = 64;
const HEIGHT: usize = 32;

/// The host's checksums of the same frames, from
/// `cargo run --release --example render -- --type f32|q16 --width 64 --height 32 --checksum`.
const EXPECTED_F32: u32 = 0xf677_0860;
const EXPECTED_Q16: u32 = 0xc418_8b60;

type Primary<S> = fn(usize, usize, usize, usize, f64) -> Ray<S>;

/// Renders the frame into `frame` and returns its checksum.
fn render<S: Scalar>(
    scene: &Scene<'_, S>,
    light: Vec3<S>,
    primary: Primary<S>,
    frame: &mut [u8],
) -> u32 {
    let mut shadow_rays = 0;
    for (k, pixel) in frame.iter_mut().enumerate() {
        let ray = primary(k % WIDTH, k / WIDTH, WIDTH, HEIGHT, 2.0);
        *pixel = shade(scene, light, &ray, &mut shadow_rays);
    }
    checksum(frame)
}

/// Prints the frame (every other row: terminal cells are twice as tall as wide) and its
/// checksum; `true` if the checksum is the host's.
fn report(name: &str, frame: &[u8], got: u32, expected: u32) -> bool {
    hprintln!("{} frame, {}x{}:", name, WIDTH, HEIGHT);
    for row in frame.chunks(WIDTH).step_by(2) {
        let mut line = [b' '; WIDTH];
        for (c, &level) in line.iter_mut().zip(row) {
            *c = ascii(level) as u8;
        }
        hprintln!("{}", core::str::from_utf8(&line).unwrap_or(""));
    }
    let ok = got == expected;
    hprintln!(
        "{} checksum {:08x}, host {:08x}: {}",
        name,
        got,
        expected,
        if ok { "match" } else { "MISMATCH" }
    );
    ok
}

/// What a scene costs on this target, per object and in all.
fn sizes() {
    use core::mem::size_of;
    use isect::scene::{Mesh, Object};
    use isect::triangle::{PreparedTriangle, Triangle};
    use isect::{Plane, Sphere};
    hprintln!(
        "sizes on this target (bytes): Object<f32> {}, Object<Q16> {}; f32 sphere {}, plane {}, triangle {}, prepared triangle {}, mesh {}; Q16 prepared triangle {}",
        size_of::<Object<'static, f32>>(),
        size_of::<Object<'static, Q16>>(),
        size_of::<Sphere<f32>>(),
        size_of::<Plane<f32>>(),
        size_of::<Triangle<f32>>(),
        size_of::<PreparedTriangle<f32>>(),
        size_of::<Mesh<'static, f32>>(),
        size_of::<PreparedTriangle<Q16>>()
    );
}

/// The crate's `f32` square root under the active backend against `libm`'s correctly rounded
/// one, on every 4,099th `f32` from zero to infinity (about 520,000 values): the
/// `hardware-sqrt` instruction must give the same bits, micromath's refinement at most one
/// ulp off. Returns whether it held.
fn sqrt_backend() -> bool {
    use isect::Arithmetic;
    let allowed = isect::sqrt::MAX_ERROR_ULPS;
    let mut worst = 0;
    for bits in (0..=0x7f80_0000u32).step_by(4099) {
        let x = f32::from_bits(bits);
        let got = <f32 as Arithmetic>::sqrt(x).to_bits();
        worst = worst.max(got.abs_diff(libm::sqrtf(x).to_bits()));
    }
    hprintln!("f32 square root: worst {} ulp (allowed {})", worst, allowed);
    worst <= allowed
}

#[entry]
fn main() -> ! {
    sizes();
    let sqrt_ok = sqrt_backend();
    let mut frame = [0u8; WIDTH * HEIGHT];
    let f32_sum = render(
        &scene_f32::SCENE,
        scene_f32::LIGHT,
        scene_f32::primary,
        &mut frame,
    );
    let f32_ok = report("f32", &frame, f32_sum, EXPECTED_F32);
    let q16_sum = render(
        &scene_q16::SCENE,
        scene_q16::LIGHT,
        scene_q16::primary,
        &mut frame,
    );
    let q16_ok = report("Q16.16", &frame, q16_sum, EXPECTED_Q16);
    hprint!("");
    halt::exit(f32_ok && q16_ok && sqrt_ok)
}
