//! Executed instructions per test, for `.ci/count-instructions`: every kernel in f32, Q16.16
//! and Q24.8, on one hit and one miss each (triangles: on an axis-aligned and on a skewed
//! triangle), between two marker calls.
//!
//! QEMU runs it one instruction per translation block (`-singlestep -d exec,nochain`) and logs
//! every block it executes with its symbol; the script counts the log lines between entering
//! `count_begin` and entering `count_end` and subtracts the same count for an empty test. The
//! counts include the soft-float or fixed-point helpers a kernel calls, and are the same on
//! every run. The names of the tests come out over semihosting, in the same order.

#![no_std]
#![no_main]
// The knot-only build of the Cortex-M0 leaves the kernel suite out, the kernels-only build
// the knot.
#![cfg_attr(feature = "count-knot-only", allow(dead_code))]
#![cfg_attr(feature = "count-kernels-only", allow(dead_code, unused_imports))]

use core::arch::asm;
use core::hint::black_box;
#[cfg(target_arch = "arm")]
use cortex_m_semihosting::{debug, hprintln};
use isect::aabb::{Aabb, SlabRay};
use isect::bilinear::BilinearPatch;
use isect::bvh::{Bvh, Node};
use isect::capsule::Capsule;
use isect::cone::Cone;
use isect::cuboid::Cuboid;
use isect::cylinder::Cylinder;
use isect::disc::Disc;
use isect::fixed_point::{Q16, Q24};
use isect::oriented_box::OrientedBox;
use isect::parametric::{Parametric, Subdivision};
use isect::scene::Mesh;
use isect::triangle::{
    Cramer, MollerTrumbore, PreparedTriangle, Projection, Triangle, TriangleBatch, Watertight,
    WatertightRay,
};
use isect::{Axis, Interval, Plane, Ray, Scalar, Shape, Sphere, Vec3};
#[cfg(target_arch = "riscv32")]
use riscv_semihosting::{debug, hprintln};

#[unsafe(no_mangle)]
#[inline(never)]
extern "C" fn count_begin() {
    // An instruction the compiler cannot remove; the two markers differ so they are not merged.
    unsafe { asm!("nop") };
}

#[unsafe(no_mangle)]
#[inline(never)]
extern "C" fn count_end() {
    unsafe { asm!("nop", "nop") };
}

#[inline(never)]
fn measure<T>(kind: &str, name: &str, case: &str, test: impl FnOnce() -> T) {
    measure2(kind, (name, ""), case, test);
}

/// The name of a type in the test names, and the constants of the parametric saddle.
trait Make: Scalar {
    const KIND: &'static str;
    const EIGHTH: Self;
    const DEPTH: Self;
    /// The saddle's search tolerance: a few roundings of its coordinates.
    const TOLERANCE: Self;
    fn v(x: f64, y: f64, z: f64) -> Vec3<Self> {
        Vec3::new(Self::from_f64(x), Self::from_f64(y), Self::from_f64(z))
    }
}

impl Make for f32 {
    const KIND: &'static str = "f32";
    const EIGHTH: Self = 0.125;
    const DEPTH: Self = -5.0;
    const TOLERANCE: Self = 1e-5;
}

impl Make for Q16 {
    const KIND: &'static str = "q16";
    const EIGHTH: Self = isect::q16!(0.125);
    const DEPTH: Self = isect::q16!(-5.0);
    const TOLERANCE: Self = isect::q16!(4.0 / 65536.0);
}

impl Make for Q24 {
    const KIND: &'static str = "q24";
    const EIGHTH: Self = isect::q24!(0.125);
    const DEPTH: Self = isect::q24!(-5.0);
    const TOLERANCE: Self = isect::q24!(4.0 / 256.0);
}

/// The parametric test's surface: the saddle `z = −5 + (u² − v²)/8` over `[−1, 1]²`.
fn saddle<S: Make>(u: S, v: S) -> Vec3<S> {
    Vec3::new(u, v, S::DEPTH + S::EIGHTH * (u * u - v * v))
}

fn saddle_partials<S: Make>(u: S, v: S) -> [Vec3<S>; 2] {
    let quarter = S::EIGHTH + S::EIGHTH;
    [
        Vec3::new(S::ONE, S::ZERO, quarter * u),
        Vec3::new(S::ZERO, S::ONE, -(quarter * v)),
    ]
}

fn suite<S: Make>()
where
    PreparedTriangle<S>: From<Triangle<S>>,
    BilinearPatch<S>: Shape<S>,
{
    let k = S::KIND;
    let i = black_box(Interval::FORWARD);
    let origin = S::v(0.0, 0.0, 0.0);
    let ray = |x, y, z| black_box(Ray::new(origin, S::v(x, y, z)));
    measure(k, "empty", "-", || ());

    if S::KIND == "f32" {
        let x = black_box(S::from_f64(1234.5678));
        measure(k, "sqrt", "-", || x.sqrt());
    }

    let sphere = black_box(Sphere::new(S::v(0.0, 0.0, -5.0), S::from_f64(1.0)));
    for (case, r) in [("hit", ray(0.1, 0.05, -1.0)), ("miss", ray(0.5, 0.5, -1.0))] {
        measure(k, "sphere", case, || sphere.closest_hit(&r, i));
        measure(k, "sphere-any", case, || sphere.any_hit(&r, i));
    }

    // The slab test with a prepared ray, as a BVH traversal makes it per node.
    let cube = black_box(Aabb::new(S::v(-1.0, -1.0, -6.0), S::v(1.0, 1.0, -4.0)));
    for (case, r) in [("hit", ray(0.1, 0.05, -1.0)), ("miss", ray(0.5, 0.5, -1.0))] {
        let slab = black_box(SlabRay::new(&r));
        measure(k, "aabb", case, || cube.hits(&slab, i));
    }

    let solid = black_box(Cuboid::new(S::v(-1.0, -1.0, -6.0), S::v(1.0, 1.0, -4.0)));
    for (case, r) in [("hit", ray(0.1, 0.05, -1.0)), ("miss", ray(0.5, 0.5, -1.0))] {
        measure(k, "cuboid", case, || solid.closest_hit(&r, i));
        measure(k, "cuboid-any", case, || solid.any_hit(&r, i));
    }

    // The disc of radius 1 in the plane z = -5, facing the rays.
    let disc = black_box(Disc::new(
        S::v(0.0, 0.0, -5.0),
        S::v(0.0, 0.0, 1.0),
        S::from_f64(1.0),
    ));
    for (case, r) in [("hit", ray(0.1, 0.05, -1.0)), ("miss", ray(0.5, 0.5, -1.0))] {
        measure(k, "disc", case, || disc.closest_hit(&r, i));
        measure(k, "disc-any", case, || disc.any_hit(&r, i));
    }

    // An upright post of radius 1 and height 2 about (0, 0, −5): the hit is on its side.
    let post = black_box(Cylinder::new(
        S::v(0.0, 0.0, -5.0),
        Axis::Y,
        S::from_f64(1.0),
        S::from_f64(1.0),
    ));
    for (case, r) in [("hit", ray(0.1, 0.05, -1.0)), ("miss", ray(0.5, 0.5, -1.0))] {
        measure(k, "cylinder", case, || post.closest_hit(&r, i));
        measure(k, "cylinder-any", case, || post.any_hit(&r, i));
    }

    // A capsule along x about (0, 0, −5), radius 1, its segment 2 long: the hit is on its side.
    let pill = black_box(Capsule::new(
        S::v(0.0, 0.0, -5.0),
        Axis::X,
        S::from_f64(1.0),
        S::from_f64(1.0),
    ));
    for (case, r) in [("hit", ray(0.1, 0.05, -1.0)), ("miss", ray(0.5, 0.5, -1.0))] {
        measure(k, "capsule", case, || pill.closest_hit(&r, i));
        measure(k, "capsule-any", case, || pill.any_hit(&r, i));
    }

    // An upright cone about (0, 0, −5), apex at y = 1, base radius 1 at y = −1: the hit is on
    // its side (radius about 0.48 at the ray's height).
    let peak = black_box(Cone::new(
        S::v(0.0, 0.0, -5.0),
        Axis::Y,
        S::from_f64(1.0),
        S::from_f64(1.0),
    ));
    for (case, r) in [("hit", ray(0.1, 0.05, -1.0)), ("miss", ray(0.5, 0.5, -1.0))] {
        measure(k, "cone", case, || peak.closest_hit(&r, i));
        measure(k, "cone-any", case, || peak.any_hit(&r, i));
    }

    // A twisted square about (0, 0, −5), its corners 1/2 in front of and behind that plane: the
    // hit near its middle, the miss beside it.
    let twisted = black_box(BilinearPatch::new(
        S::v(-1.0, -1.0, -5.0),
        S::v(1.0, -1.0, -5.5),
        S::v(-1.0, 1.0, -4.5),
        S::v(1.0, 1.0, -5.0),
    ));
    for (case, r) in [("hit", ray(0.1, 0.05, -1.0)), ("miss", ray(0.5, 0.5, -1.0))] {
        measure(k, "bilinear", case, || twisted.closest_hit(&r, i));
        measure(k, "bilinear-any", case, || twisted.any_hit(&r, i));
    }

    // A unit-half-extent box about (0, 0, −5) turned 30° about y: the hit is on its front face.
    let (cos, sin) = (0.866_025_403_784_438_6, 0.5);
    let turned = black_box(OrientedBox::new(
        S::v(0.0, 0.0, -5.0),
        [
            S::v(cos, 0.0, -sin),
            S::v(0.0, 1.0, 0.0),
            S::v(sin, 0.0, cos),
        ],
        S::v(1.0, 1.0, 1.0),
    ));
    for (case, r) in [("hit", ray(0.1, 0.05, -1.0)), ("miss", ray(0.5, 0.5, -1.0))] {
        measure(k, "oriented-box", case, || turned.closest_hit(&r, i));
        measure(k, "oriented-box-any", case, || turned.any_hit(&r, i));
    }

    // The saddle in front of the rays, 6 levels, at most 64 boxes, 8 Newton steps, exact
    // partial derivatives: the hit is near (0.5, 0.25); the miss passes beside the rectangle.
    let search = Subdivision {
        levels: 6,
        boxes: 64,
        newton: 8,
        tolerance: S::TOLERANCE,
    };
    let side = Interval::new(-S::ONE, S::ONE);
    let saddle = black_box(
        Parametric::new(
            saddle::<S>,
            [side, side],
            [S::ONE, S::ONE],
            search,
            S::TOLERANCE,
        )
        .with_partials(saddle_partials::<S>),
    );
    for (case, r) in [("hit", ray(0.1, 0.05, -1.0)), ("miss", ray(0.5, 0.5, -1.0))] {
        measure(k, "parametric", case, || saddle.closest_hit(&r, i));
        measure(k, "parametric-any", case, || saddle.any_hit(&r, i));
    }

    let plane = black_box(Plane::new(S::v(0.0, 1.0, 0.0), S::from_f64(1.0)));
    for (case, r) in [("hit", ray(0.1, -0.5, -1.0)), ("miss", ray(0.1, 0.5, -1.0))] {
        measure(k, "plane", case, || plane.closest_hit(&r, i));
        measure(k, "plane-any", case, || plane.any_hit(&r, i));
    }

    // An axis-aligned triangle facing the rays, and a skewed one (no edge or normal along an
    // axis), each with a ray through its inside and one that crosses its plane outside it.
    let square = [
        S::v(-1.0, -1.0, -3.0),
        S::v(1.0, -1.0, -3.0),
        S::v(0.0, 1.0, -3.0),
    ];
    let skewed = [
        S::v(-1.3, -0.6, -2.7),
        S::v(1.1, -0.9, -3.6),
        S::v(0.2, 1.4, -2.9),
    ];
    for (shape, vertices, hit, miss) in [
        ("", square, ray(0.05, 0.02, -1.0), ray(0.5, 0.5, -1.0)),
        (
            "-skewed",
            skewed,
            ray(0.03, 0.04, -1.0),
            ray(-0.45, 0.5, -1.0),
        ),
    ] {
        let [v0, v1, v2] = vertices;
        let tri = black_box(Triangle::new(v0, v1, v2));
        let prepared = black_box(PreparedTriangle::from(tri));
        let mut batch: TriangleBatch<S, 8> = TriangleBatch::new();
        for _ in 0..8 {
            let _ = batch.push(tri);
        }
        let batch = black_box(batch);
        for (case, r) in [("hit", hit), ("miss", miss)] {
            let name = |test: &'static str| (test, shape);
            measure2(k, name("cramer"), case, || {
                tri.closest_hit_with::<Cramer>(&r, i)
            });
            measure2(k, name("cramer-any"), case, || {
                tri.any_hit_with::<Cramer>(&r, i)
            });
            measure2(k, name("moller-trumbore"), case, || {
                tri.closest_hit_with::<MollerTrumbore>(&r, i)
            });
            measure2(k, name("moller-trumbore-any"), case, || {
                tri.any_hit_with::<MollerTrumbore>(&r, i)
            });
            measure2(k, name("projection"), case, || {
                tri.closest_hit_with::<Projection>(&r, i)
            });
            measure2(k, name("watertight"), case, || {
                tri.closest_hit_with::<Watertight>(&r, i)
            });
            let sheared = black_box(WatertightRay::try_new(&r).ok());
            measure2(k, name("watertight-ray"), case, || {
                sheared.map(|w| w.closest_hit(&tri, i))
            });
            measure2(k, name("prepared"), case, || prepared.closest_hit(&r, i));
            measure2(k, name("batch-of-8-any"), case, || batch.any_hit(&r, i));
        }
    }
}

/// [`measure`] for a test name with a suffix (the skewed triangle's).
#[inline(never)]
fn measure2<T>(kind: &str, (test, suffix): (&str, &str), case: &str, run: impl FnOnce() -> T) {
    hprintln!("{} {}{} {}", kind, test, suffix, case);
    count_begin();
    black_box(run());
    count_end();
}

// The knot of the `knot` binary: 1,024 triangles and their BVH as `static`s.
#[allow(dead_code)]
mod knot {
    use super::{Aabb, Node, Q16, Vec3};
    include!(concat!(env!("OUT_DIR"), "/knot.rs"));
}

/// One ray through the flash BVH of the knot, in `f32` and Q16.16: a hit near the middle of
/// the frame and a miss beside the knot (rays of the `knot` binary's frame).
fn bvh_knot() {
    #[path = "../knot/frame.rs"]
    #[allow(dead_code)] // the renderer is the `knot` binary's
    mod frame;
    let i = black_box(Interval::FORWARD);
    if let Ok(mesh) = Mesh::try_new(&knot::VERTICES_F32, &knot::INDICES_F32) {
        let bvh = black_box(Bvh::from_parts(mesh, &knot::NODES_F32, &knot::ORDER_F32));
        for (case, (x, y)) in [("hit", (20, 12)), ("miss", (60, 30))] {
            let r = black_box(frame::primary::<f32>(x, y));
            measure("f32", "bvh-knot", case, || bvh.closest_hit_indexed(&r, i));
        }
    }
    if let Ok(mesh) = Mesh::try_new(&knot::VERTICES_Q16, &knot::INDICES_Q16) {
        let bvh = black_box(Bvh::from_parts(mesh, &knot::NODES_Q16, &knot::ORDER_Q16));
        for (case, (x, y)) in [("hit", (20, 12)), ("miss", (60, 30))] {
            let r = black_box(frame::primary::<Q16>(x, y));
            let i = black_box(Interval::FORWARD);
            measure("q16", "bvh-knot", case, || bvh.closest_hit_indexed(&r, i));
        }
    }
}

#[cfg_attr(target_arch = "arm", cortex_m_rt::entry)]
#[cfg_attr(target_arch = "riscv32", riscv_rt::entry)]
fn main() -> ! {
    // The M0's 256 KiB of flash hold the f32 and Q16.16 kernels, or the Q24.8 kernels and the
    // knot, not all: there the script runs the binary twice, with one of these features each.
    #[cfg(not(feature = "count-knot-only"))]
    {
        suite::<f32>();
        suite::<Q16>();
    }
    #[cfg(not(feature = "count-kernels-only"))]
    suite::<Q24>();
    #[cfg(feature = "count-knot-only")]
    for kind in ["f32", "q16"] {
        measure(kind, "empty", "-", || ());
    }
    #[cfg(not(feature = "count-kernels-only"))]
    bvh_knot();
    hprintln!("done");
    debug::exit(debug::EXIT_SUCCESS);
    loop {
        unsafe { asm!("wfi") };
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    hprintln!("panic");
    debug::exit(debug::EXIT_FAILURE);
    loop {
        unsafe { asm!("wfi") };
    }
}
