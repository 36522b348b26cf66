//! Traces the demo scene (two spheres, a floor plane, a triangle-mesh pyramid, a box, a disc
//! and a cylinder) from its `static` scene, with Lambert shading and hard shadows from any-hit rays;
//! writes a greyscale PNG and prints an ASCII preview, the rays traced, the time and the rays
//! per second.
//! `--scene knot` traces a closed torus knot of 102,400 triangles through a BVH built at start
//! instead, over a floor, with shadow rays spawned from each hit (`Hit::spawn`).
//!
//! ```text
//! cargo run --release --example render -- [--scene demo|knot] [--type f32|f64|q16|q24]
//!                                         [--width N] [--height N] [--output FILE.png]
//!                                         [--checksum]
//! ```
//!
//! `--checksum` prints only the frame's FNV-1a checksum, which the firmware compares with its
//! own frame of the same scene and type.

#[macro_use]
#[path = "demo/scene.rs"]
mod scene;
#[path = "demo/shade.rs"]
mod shade;
#[path = "../benches/support/torus_knot.rs"]
#[allow(dead_code)]
mod torus_knot;

use isect::Scalar;
use isect::fixed_point::{Q16, Q24};
use shade::{ascii, c32, c64, checksum, cq16, cq24, shade};
use std::time::Instant;

demo_scene!(scene_f32, f32, c32, 1.0);
demo_scene!(scene_f64, f64, c64, 1.0);
demo_scene!(scene_q16, Q16, cq16, 1.0);
demo_scene!(scene_q24, Q24, cq24, 64.0);

struct Frame {
    width: usize,
    height: usize,
    pixels: Vec<u8>,
    shadow_rays: u32,
    seconds: f64,
}

/// Renders one frame; `aspect` is the pixels' height over their width.
fn render<S: Scalar>(
    scene: &isect::scene::Scene<'_, S>,
    light: isect::Vec3<S>,
    primary: fn(usize, usize, usize, usize, f64) -> isect::Ray<S>,
    width: usize,
    height: usize,
    aspect: f64,
) -> Frame {
    let start = Instant::now();
    let mut shadow_rays = 0;
    let mut pixels = Vec::with_capacity(width * height);
    for j in 0..height {
        for i in 0..width {
            let ray = primary(i, j, width, height, aspect);
            pixels.push(shade(scene, light, &ray, &mut shadow_rays));
        }
    }
    Frame {
        width,
        height,
        pixels,
        shadow_rays,
        seconds: start.elapsed().as_secs_f64(),
    }
}

/// The knot scene: a torus knot of 102,400 triangles through its BVH, on a floor, lit by a point
/// light with shadows from spawned rays. Returns the frame and the BVH's build time.
fn render_knot<S: Scalar>(width: usize, height: usize, aspect: f64) -> (Frame, f64) {
    use isect::bvh::{Bvh, Node};
    use isect::scene::Mesh;
    use isect::{Interval, Plane, Ray, Shape, Vec3};
    let c = |x: f64| S::from_f64(x);
    let v = |x: f64, y: f64, z: f64| Vec3::new(c(x), c(y), c(z));
    let (points, indices) = torus_knot::torus_knot(1600, 32);
    let vertices: Vec<Vec3<S>> = points
        .iter()
        .map(|p| v(f64::from(p[0]), f64::from(p[1]), f64::from(p[2])))
        .collect();
    let mesh = Mesh::try_new(&vertices, &indices).expect("the knot's indices are in range");
    let mut nodes = vec![Node::EMPTY; Bvh::<S>::nodes_needed(mesh.len())];
    let mut order = vec![0u32; mesh.len()];
    let start = Instant::now();
    let bvh = Bvh::build(mesh, &mut nodes, &mut order).expect("buffers of the sizes asked for");
    let build = start.elapsed().as_secs_f64();
    let floor = Plane::new(v(0.0, 0.0, 1.0), c(1.6));
    let (eye, light) = (v(0.0, -9.0, 4.5), v(5.0, -6.0, 9.0));
    let reach = c(10.0);
    let far = Interval::new(S::ZERO, c(100.0));
    let start = Instant::now();
    let (mut pixels, mut shadow_rays) = (Vec::with_capacity(width * height), 0);
    for j in 0..height {
        for i in 0..width {
            let x = (i as f64 + 0.5) / width as f64 * 2.0 - 1.0;
            let y = 1.0 - (j as f64 + 0.5) / height as f64 * 2.0;
            let wide = width as f64 / height as f64 / aspect;
            // Looking at the knot's centre, down by a quarter.
            let ray = Ray::new(eye, v(x * wide * 0.45, 1.0, y * 0.45 - 0.45));
            let on_knot = bvh.closest_hit_indexed(&ray, far).map(|(hit, _)| hit);
            let on_floor = floor.closest_hit(&ray, far);
            let hit = match (on_knot, on_floor) {
                (Some(k), Some(f)) => Some(if f.t < k.t { f } else { k }),
                (k, f) => k.or(f),
            };
            let Some(hit) = hit else {
                pixels.push(0);
                continue;
            };
            let (to_light, clear) = hit.spawn(&ray, reach, light - hit.point);
            shadow_rays += 1;
            let segment = Interval::new(clear.min, S::ONE);
            let blocked = bvh.any_hit(&to_light, segment) || floor.any_hit(&to_light, segment);
            let normal = if hit.front_face {
                hit.normal
            } else {
                -hit.normal
            };
            let distance = to_light.direction.length().to_f64();
            let lambert = normal.dot(to_light.direction).to_f64() / distance;
            let lit = if blocked { 0.0 } else { lambert.max(0.0) };
            pixels.push((1.0 + 254.0 * (0.08 + 0.92 * lit)) as u8);
        }
    }
    let frame = Frame {
        width,
        height,
        pixels,
        shadow_rays,
        seconds: start.elapsed().as_secs_f64(),
    };
    (frame, build)
}

/// A greyscale PNG with stored (uncompressed) deflate blocks: no encoder dependency.
fn png(frame: &Frame) -> Vec<u8> {
    fn crc(data: &[u8]) -> u32 {
        let mut c = !0u32;
        for &b in data {
            c ^= u32::from(b);
            for _ in 0..8 {
                c = if c & 1 == 1 {
                    0xedb8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
        }
        !c
    }
    fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
        out.extend((data.len() as u32).to_be_bytes());
        let start = out.len();
        out.extend(kind);
        out.extend(data);
        let c = crc(&out[start..]);
        out.extend(c.to_be_bytes());
    }
    let mut raw = Vec::with_capacity((frame.width + 1) * frame.height);
    for row in frame.pixels.chunks(frame.width) {
        raw.push(0); // filter: none
        raw.extend(row);
    }
    let mut zlib = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = raw.chunks(65_535).collect();
    for (k, block) in blocks.iter().enumerate() {
        zlib.push(u8::from(k + 1 == blocks.len()));
        let n = block.len() as u16;
        zlib.extend(n.to_le_bytes());
        zlib.extend((!n).to_le_bytes());
        zlib.extend(*block);
    }
    let (mut a, mut b) = (1u32, 0u32);
    for &x in &raw {
        a = (a + u32::from(x)) % 65_521;
        b = (b + a) % 65_521;
    }
    zlib.extend(((b << 16) | a).to_be_bytes());
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut header = Vec::new();
    header.extend((frame.width as u32).to_be_bytes());
    header.extend((frame.height as u32).to_be_bytes());
    header.extend([8, 0, 0, 0, 0]); // 8-bit greyscale
    chunk(&mut out, b"IHDR", &header);
    chunk(&mut out, b"IDAT", &zlib);
    chunk(&mut out, b"IEND", &[]);
    out
}

fn preview(frame: &Frame) {
    let columns = frame.width.min(78);
    let rows = (frame.height * columns / frame.width / 2).max(1);
    for r in 0..rows {
        let line: String = (0..columns)
            .map(|c| {
                let (i, j) = (c * frame.width / columns, r * frame.height / rows);
                ascii(frame.pixels[j * frame.width + i])
            })
            .collect();
        println!("{line}");
    }
}

fn usage() -> ! {
    eprintln!(
        "usage: render [--scene demo|knot] [--type f32|f64|q16|q24] [--width N] [--height N] [--output FILE.png] [--checksum]"
    );
    std::process::exit(2);
}

fn main() {
    let mut args = std::env::args().skip(1);
    let (mut ty, mut width, mut height) = (String::from("f32"), 320, 240);
    let (mut output, mut only_checksum) = (String::from("render.png"), false);
    let mut scene = String::from("demo");
    while let Some(flag) = args.next() {
        let mut value = || args.next().unwrap_or_else(|| usage());
        match flag.as_str() {
            "--type" => ty = value(),
            "--scene" => scene = value(),
            "--width" => width = value().parse().unwrap_or_else(|_| usage()),
            "--height" => height = value().parse().unwrap_or_else(|_| usage()),
            "--output" => output = value(),
            "--checksum" => only_checksum = true,
            _ => usage(),
        }
    }
    if width == 0 || height == 0 {
        usage();
    }
    // Square pixels for the picture; the checksum frame matches the firmware's 2:1 cells.
    let aspect = if only_checksum { 2.0 } else { 1.0 };
    let mut build = None;
    let frame = match (scene.as_str(), ty.as_str()) {
        ("knot", ty) => {
            let (frame, seconds) = match ty {
                "f32" => render_knot::<f32>(width, height, aspect),
                "f64" => render_knot::<f64>(width, height, aspect),
                "q16" => render_knot::<Q16>(width, height, aspect),
                _ => usage(),
            };
            build = Some(seconds);
            frame
        }
        ("demo", "f32") => render(
            &scene_f32::SCENE,
            scene_f32::LIGHT,
            scene_f32::primary,
            width,
            height,
            aspect,
        ),
        ("demo", "f64") => render(
            &scene_f64::SCENE,
            scene_f64::LIGHT,
            scene_f64::primary,
            width,
            height,
            aspect,
        ),
        ("demo", "q16") => render(
            &scene_q16::SCENE,
            scene_q16::LIGHT,
            scene_q16::primary,
            width,
            height,
            aspect,
        ),
        ("demo", "q24") => render(
            &scene_q24::SCENE,
            scene_q24::LIGHT,
            scene_q24::primary,
            width,
            height,
            aspect,
        ),
        _ => usage(),
    };
    if only_checksum {
        println!("{:08x}", checksum(&frame.pixels));
        return;
    }
    preview(&frame);
    std::fs::write(&output, png(&frame)).unwrap_or_else(|e| {
        eprintln!("cannot write {output}: {e}");
        std::process::exit(1);
    });
    let primary = width * height;
    let rays = primary as u64 + u64::from(frame.shadow_rays);
    if let Some(seconds) = build {
        println!(
            "{ty}: BVH over 102,400 triangles built in {:.1} ms",
            seconds * 1e3
        );
    }
    println!(
        "{ty}: {rays} rays ({primary} primary, {} shadow) in {:.1} ms, {:.2} Mrays/s; wrote {output}",
        frame.shadow_rays,
        frame.seconds * 1e3,
        rays as f64 / frame.seconds / 1e6
    );
}
