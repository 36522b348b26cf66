//! Picks the memory map for the target: `memory.x` for cortex-m-rt or riscv-rt; and writes
//! `knot.rs` for the `knot` binary: a torus knot of 1,024 triangles and its BVH as `static`s
//! (built here, on the host, with the same crate), in `f32` and Q16.16, with the checksums of
//! the frames the host renders from them.

#[path = "src/knot/frame.rs"]
mod frame;
#[path = "../../benches/support/torus_knot.rs"]
#[allow(dead_code)]
mod torus_knot;

use isect::bvh::{Bvh, Node};
use isect::fixed_point::Q16;
use isect::scene::Mesh;
use isect::{Scalar, Vec3};
use std::fmt::Write;
use std::{env, fs, path::PathBuf};

/// A value as Rust source of its type.
trait Source: Scalar {
    const TYPE: &'static str;
    fn source(self) -> String;
}

impl Source for f32 {
    const TYPE: &'static str = "f32";
    fn source(self) -> String {
        // `{:?}` round-trips, and always has a decimal point or exponent.
        format!("{self:?}")
    }
}

impl Source for Q16 {
    const TYPE: &'static str = "Q16";
    fn source(self) -> String {
        format!("Q16::from_bits({})", self.to_bits())
    }
}

fn vec3<S: Source>(v: Vec3<S>) -> String {
    format!(
        "Vec3::new({}, {}, {})",
        v.x.source(),
        v.y.source(),
        v.z.source()
    )
}

/// The knot's statics in type `S` (names suffixed `suffix`) and the host frame's checksum.
fn knot<S: Source>(suffix: &str, out: &mut String) {
    let (points, indices) = torus_knot::torus_knot(64, 8);
    let vertices: Vec<Vec3<S>> = points
        .iter()
        .map(|p| {
            Vec3::new(
                S::from_f64(p[0].into()),
                S::from_f64(p[1].into()),
                S::from_f64(p[2].into()),
            )
        })
        .collect();
    let mesh = Mesh::try_new(&vertices, &indices).expect("the knot's indices are in range");
    let n = mesh.len();
    let mut nodes = vec![Node::EMPTY; Bvh::<S>::nodes_needed(n)];
    let mut order = vec![0u32; n];
    let bvh = Bvh::build(mesh, &mut nodes, &mut order).expect("the buffers fit");
    let mut frame = [0u8; frame::WIDTH * frame::HEIGHT];
    let expected = frame::render(&bvh, &mut frame);
    let ty = S::TYPE;
    let _ = writeln!(
        out,
        "pub static VERTICES_{suffix}: [Vec3<{ty}>; {}] = [",
        vertices.len()
    );
    for &v in &vertices {
        let _ = writeln!(out, "    {},", vec3(v));
    }
    let _ = writeln!(
        out,
        "];\npub static INDICES_{suffix}: [[u16; 3]; {n}] = {indices:?};"
    );
    let _ = writeln!(
        out,
        "pub static NODES_{suffix}: [Node<{ty}>; {}] = [",
        bvh.nodes().len()
    );
    for node in bvh.nodes() {
        let b = node.bounds;
        let _ = writeln!(
            out,
            "    Node {{ bounds: Aabb::new({}, {}), first: {}, count: {} }},",
            vec3(b.min),
            vec3(b.max),
            node.first,
            node.count
        );
    }
    let _ = writeln!(
        out,
        "];\npub static ORDER_{suffix}: [u32; {n}] = {:?};",
        bvh.order()
    );
    let _ = writeln!(out, "pub const EXPECTED_{suffix}: u32 = {expected:#010x};");
}

fn main() {
    let target = env::var("TARGET").unwrap_or_default();
    let map = if target.starts_with("thumbv6m") {
        "memory/microbit.x"
    } else if target.starts_with("riscv32") {
        "memory/virt.x"
    } else {
        "memory/mps2-an386.x"
    };
    let out = PathBuf::from(env::var("OUT_DIR").unwrap());
    fs::copy(map, out.join("memory.x")).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    // defmt's linker script, for the one binary that logs with defmt.
    println!("cargo:rustc-link-arg-bin=log=-Tdefmt.x");
    println!("cargo:rerun-if-changed={map}");
    let mut knots = String::from("// Written by build.rs: the torus knot and its BVH.\n");
    knot::<f32>("F32", &mut knots);
    knot::<Q16>("Q16", &mut knots);
    fs::write(out.join("knot.rs"), knots).unwrap();
    println!("cargo:rerun-if-changed=src/knot/frame.rs");
    println!("cargo:rerun-if-changed=../../benches/support/torus_knot.rs");
    println!("cargo:rerun-if-changed=build.rs");
}
