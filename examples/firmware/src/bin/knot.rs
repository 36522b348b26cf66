//! A mesh from flash through its BVH: a torus knot of 1,024 triangles whose vertices, indices,
//! nodes and triangle order are `static`s written by the build script (which built the BVH on
//! the host), rendered as a 64 × 32 frame in `f32` and in Q16.16 and printed over semihosting;
//! the exit status says whether both checksums match the frames the host rendered.
//!
//! ```text
//! cargo run --release --bin knot                               # Cortex-M4F
//! cargo run --release --bin knot --target thumbv6m-none-eabi   # Cortex-M0
//! ```

#![no_std]
#![no_main]

#[path = "../knot/frame.rs"]
mod frame;
#[path = "../halt.rs"]
mod halt;

use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use isect::Vec3;
use isect::aabb::Aabb;
use isect::bvh::{Bvh, Node};
use isect::fixed_point::Q16;
use isect::scene::Mesh;

include!(concat!(env!("OUT_DIR"), "/knot.rs"));

const SHADES: &[u8; 10] = b" .:-=+*#%@";

fn show(name: &str, frame: &[u8], got: u32, expected: u32) -> bool {
    hprintln!("{} knot, {}x{}:", name, frame::WIDTH, frame::HEIGHT);
    for row in frame.chunks(frame::WIDTH).step_by(2) {
        let mut line = [b' '; frame::WIDTH];
        for (c, &p) in line.iter_mut().zip(row) {
            *c = SHADES[usize::from(p).min(SHADES.len() - 1)];
        }
        hprintln!("{}", core::str::from_utf8(&line).unwrap_or(""));
    }
    hprintln!("{} checksum {:08x}, host {:08x}", name, got, expected);
    got == expected
}

#[entry]
fn main() -> ! {
    let mut frame = [0u8; frame::WIDTH * frame::HEIGHT];
    let f32_ok = Mesh::try_new(&VERTICES_F32, &INDICES_F32).is_ok_and(|mesh| {
        let bvh = Bvh::from_parts(mesh, &NODES_F32, &ORDER_F32);
        let got = frame::render(&bvh, &mut frame);
        show("f32", &frame, got, EXPECTED_F32)
    });
    let q16_ok = Mesh::try_new(&VERTICES_Q16, &INDICES_Q16).is_ok_and(|mesh| {
        let bvh = Bvh::from_parts(mesh, &NODES_Q16, &ORDER_Q16);
        let got = frame::render(&bvh, &mut frame);
        show("q16", &frame, got, EXPECTED_Q16)
    });
    halt::exit(f32_ok && q16_ok)
}
