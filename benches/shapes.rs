//! Speed of the sphere, plane, box, disc, cylinder, capsule, cone and oriented box kernels in every
//! numeric type, and of the bilinear patch in the floats beside the same quad as two triangles:
//! nanoseconds per test.
//!
//! ```text
//! cargo bench --bench shapes
//! ```
//!
//! 4,096 (ray, shape) pairs per workload: *hits* (rays aimed inside the sphere, the box, the
//! disc, the cylinder, the capsule, the cone or the turned box, or at a point of the plane in front of
//! them) and *misses* (rays aimed at random points
//! of a region around the shape, or away from the plane), unit-length directions so that the
//! fixed-point types see the same scenes. Each figure is the best of 7 timed runs of at least 20 ms.

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "support/tables.rs"]
mod tables;
#[path = "support/timing.rs"]
mod timing;

use common::{Float, Rng, add, norm, rotation, scale, sub, vec};
use isect::bilinear::BilinearPatch;
use isect::capsule::Capsule;
use isect::cone::Cone;
use isect::cuboid::Cuboid;
use isect::cylinder::Cylinder;
use isect::disc::Disc;
use isect::oriented_box::OrientedBox;
use isect::scene::Mesh;
use isect::{Axis, Interval, Plane, Ray, Shape, Sphere, Vec3};
use std::hint::black_box;

const PAIRS: usize = 4096;

fn unit(v: [f64; 3]) -> [f64; 3] {
    scale(v, 1.0 / norm(v))
}

/// Nanoseconds per test over the workload.
fn time(pass: impl FnMut() -> usize) -> (f64, usize) {
    timing::per_test(PAIRS, pass)
}

/// One figure: type, shape, workload, query and nanoseconds per test.
type Figure = (&'static str, &'static str, &'static str, &'static str, f64);

fn report<S: Float>(
    figures: &mut Vec<Figure>,
    shape: &'static str,
    workload: &'static str,
    query: &'static str,
    (ns, hits): (f64, usize),
) {
    figures.push((S::NAME, shape, workload, query, ns));
    println!(
        "{:<4} {:<7} {:<7} {:<12} {:>7.2} ns/test  ({:.0} % hits)",
        S::NAME,
        shape,
        workload,
        query,
        ns,
        100.0 * hits as f64 / PAIRS as f64
    );
}

fn bench<S: Float>(figures: &mut Vec<Figure>) {
    for (workload, aim) in [("hits", true), ("misses", false)] {
        let mut rng = Rng::new(if aim { 11 } else { 12 });
        let spheres: Vec<(Sphere<S>, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.in_cube(10.0);
                let r = rng.range(0.5, 3.0);
                let o = add(c, scale(rng.unit_vector(), rng.range(5.0, 30.0)));
                let target = add(c, rng.in_ball(if aim { 0.5 * r } else { 12.0 }));
                let ray = Ray::new(vec(o), vec(unit(sub(target, o))));
                (Sphere::new(vec(c), S::round(r)), ray)
            })
            .collect();
        let planes: Vec<(Plane<S>, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let n = rng.unit_vector();
                let at = rng.in_cube(10.0);
                let o = add(at, rng.in_cube(20.0));
                let towards = sub(add(at, rng.in_cube(5.0)), o);
                let d = if aim { towards } else { scale(towards, -1.0) };
                let offset = -common::dot(n, at);
                (
                    Plane::new(vec(n), S::round(offset)),
                    Ray::new(vec(o), vec(unit(d))),
                )
            })
            .collect();
        let boxes: Vec<(Cuboid<S>, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.in_cube(10.0);
                let h = [0; 3].map(|_| rng.range(0.5, 3.0));
                let o = add(c, scale(rng.unit_vector(), rng.range(8.0, 30.0)));
                let inside = [0, 1, 2].map(|k| h[k] * rng.range(-0.9, 0.9));
                let target = add(c, if aim { inside } else { rng.in_cube(12.0) });
                let ray = Ray::new(vec(o), vec(unit(sub(target, o))));
                (Cuboid::new(vec(sub(c, h)), vec(add(c, h))), ray)
            })
            .collect();
        let discs: Vec<(Disc<S>, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.in_cube(10.0);
                let n = rng.unit_vector();
                let r = rng.range(0.5, 3.0);
                let o = add(c, scale(rng.unit_vector(), rng.range(5.0, 30.0)));
                let in_plane = common::perpendicular(&mut rng, n);
                let reach = if aim {
                    0.9 * r * rng.unit()
                } else {
                    12.0 * rng.unit()
                };
                let target = add(c, scale(in_plane, reach));
                let ray = Ray::new(vec(o), vec(unit(sub(target, o))));
                (Disc::new(vec(c), vec(n), S::round(r)), ray)
            })
            .collect();
        pass(figures, "sphere", workload, &spheres);
        pass(figures, "plane", workload, &planes);
        pass(figures, "box", workload, &boxes);
        let cylinders: Vec<(Cylinder<S>, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.in_cube(10.0);
                let k = (rng.next_u64() % 3) as usize;
                let (h, r) = (rng.range(0.5, 3.0), rng.range(0.5, 3.0));
                let o = add(c, scale(rng.unit_vector(), rng.range(8.0, 30.0)));
                // Inside: within 0.9 of the radius across the axis and of h along it.
                let mut axis = [0.0; 3];
                axis[k] = 1.0;
                let across = common::perpendicular(&mut rng, axis);
                let mut inside = scale(across, 0.9 * r * rng.unit());
                inside[k] = h * rng.range(-0.9, 0.9);
                let target = add(c, if aim { inside } else { rng.in_cube(12.0) });
                let ray = Ray::new(vec(o), vec(unit(sub(target, o))));
                let cylinder = Cylinder::new(vec(c), Axis::ALL[k], S::round(h), S::round(r));
                (cylinder, ray)
            })
            .collect();
        pass(figures, "disc", workload, &discs);
        pass(figures, "cylinder", workload, &cylinders);
        // The same sizes as capsules: the cylinder's targets are inside them too.
        let capsules: Vec<(Capsule<S>, Ray<S>)> = cylinders
            .iter()
            .map(|(c, ray)| {
                (
                    Capsule::new(c.center, c.axis, c.half_height, c.radius),
                    *ray,
                )
            })
            .collect();
        pass(figures, "capsule", workload, &capsules);
        // The same sizes as cones, apex up the axis: the cylinder's targets within 0.9 of the
        // cone's radius at their height.
        let cones: Vec<(Cone<S>, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.in_cube(10.0);
                let k = (rng.next_u64() % 3) as usize;
                let (h, r) = (rng.range(0.5, 3.0), rng.range(0.5, 3.0));
                let o = add(c, scale(rng.unit_vector(), rng.range(8.0, 30.0)));
                let mut axis = [0.0; 3];
                axis[k] = 1.0;
                let across = common::perpendicular(&mut rng, axis);
                let z = h * rng.range(-0.9, 0.9);
                let mut inside = scale(across, 0.9 * r * (h - z) / (2.0 * h) * rng.unit());
                inside[k] = z;
                let target = add(c, if aim { inside } else { rng.in_cube(12.0) });
                let ray = Ray::new(vec(o), vec(unit(sub(target, o))));
                (
                    Cone::new(vec(c), Axis::ALL[k], S::round(h), S::round(r)),
                    ray,
                )
            })
            .collect();
        pass(figures, "cone", workload, &cones);
        // Boxes as above, turned at random about their centres, the targets turned with them.
        let turned: Vec<(OrientedBox<S>, Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.in_cube(10.0);
                let h = [0; 3].map(|_| rng.range(0.5, 3.0));
                let rows = rotation(&mut rng, false);
                let o = add(c, scale(rng.unit_vector(), rng.range(8.0, 30.0)));
                let local = [0, 1, 2].map(|k| h[k] * rng.range(-0.9, 0.9));
                let inside = (0..3).fold([0.0; 3], |p, k| add(p, scale(rows[k], local[k])));
                let target = add(c, if aim { inside } else { rng.in_cube(12.0) });
                let ray = Ray::new(vec(o), vec(unit(sub(target, o))));
                (OrientedBox::new(vec(c), rows.map(vec), vec(h)), ray)
            })
            .collect();
        pass(figures, "oriented box", workload, &turned);
    }
}

/// The bilinear patch (floats only): twisted quads of the boxes' sizes, rays aimed at a point
/// of the patch or anywhere around it, and the same four corners as a two-triangle mesh on the
/// watertight test, the peer a user without patches reaches for.
fn bench_patches<S: Float>(figures: &mut Vec<Figure>)
where
    BilinearPatch<S>: Shape<S>,
{
    for (workload, aim) in [("hits", true), ("misses", false)] {
        let mut rng = Rng::new(if aim { 13 } else { 14 });
        let quads: Vec<([Vec3<S>; 4], Ray<S>)> = (0..PAIRS)
            .map(|_| {
                let c = rng.in_cube(10.0);
                let size = rng.range(1.0, 6.0);
                let (s1, s2) = (
                    rng.unit_vector(),
                    common::perpendicular(&mut rng, [0.0, 0.0, 1.0]),
                );
                let corner = |a: f64, b: f64, rng: &mut Rng| {
                    let lift = scale(rng.unit_vector(), 0.3 * size * rng.unit());
                    add(add(c, scale(s1, a * size)), add(scale(s2, b * size), lift))
                };
                let p = [
                    corner(-0.5, -0.5, &mut rng),
                    corner(0.5, -0.5, &mut rng),
                    corner(-0.5, 0.5, &mut rng),
                    corner(0.5, 0.5, &mut rng),
                ];
                let (u, w) = (rng.range(0.1, 0.9), rng.range(0.1, 0.9));
                let lerp = |a: [f64; 3], b: [f64; 3], t: f64| add(scale(a, 1.0 - t), scale(b, t));
                let on = lerp(lerp(p[0], p[1], u), lerp(p[2], p[3], u), w);
                let o = add(c, scale(rng.unit_vector(), rng.range(8.0, 30.0)));
                let target = if aim { on } else { add(c, rng.in_cube(12.0)) };
                (p.map(vec), Ray::new(vec(o), vec(unit(sub(target, o)))))
            })
            .collect();
        let patches: Vec<(BilinearPatch<S>, Ray<S>)> = quads
            .iter()
            .map(|&([p00, p10, p01, p11], ray)| (BilinearPatch::new(p00, p10, p01, p11), ray))
            .collect();
        pass(figures, "bilinear patch", workload, &patches);
        // Around the border p00, p10, p11, p01, as the quad mesh has it.
        const FACES: [[u16; 3]; 2] = [[0, 1, 3], [0, 3, 2]];
        let meshes: Vec<(Mesh<'_, S>, Ray<S>)> = quads
            .iter()
            .map(|(corners, ray)| (Mesh::new(corners, &FACES), *ray))
            .collect();
        pass(figures, "two triangles", workload, &meshes);
    }
}

/// Times `closest_hit` and `any_hit` over the pairs.
fn pass<S: Float, T: Shape<S>>(
    figures: &mut Vec<Figure>,
    shape: &'static str,
    workload: &'static str,
    pairs: &[(T, Ray<S>)],
) {
    let i = Interval::FORWARD;
    let closest = time(|| {
        pairs
            .iter()
            .filter(|(s, r)| black_box(s).closest_hit(r, i).is_some())
            .count()
    });
    report::<S>(figures, shape, workload, "closest_hit", closest);
    let any = time(|| {
        pairs
            .iter()
            .filter(|(s, r)| black_box(s).any_hit(r, i))
            .count()
    });
    report::<S>(figures, shape, workload, "any_hit", any);
}

/// The figures as a table: a row per shape and workload, `closest / any` per type.
fn table(figures: &[Figure]) -> String {
    let ns = |ty: &str, shape: &str, workload: &str, query: &str| {
        figures
            .iter()
            .find(|f| f.0 == ty && f.1 == shape && f.2 == workload && f.3 == query)
            .map_or(f64::NAN, |f| f.4)
    };
    let mut table = String::from(
        "| shape, workload | f32 closest / any | f64 closest / any | Q16.16 closest / any | Q24.8 closest / any |\n|---|---|---|---|---|\n",
    );
    for shape in [
        "sphere",
        "plane",
        "box",
        "disc",
        "cylinder",
        "capsule",
        "cone",
        "oriented box",
        "bilinear patch",
        "two triangles",
    ] {
        for workload in ["hits", "misses"] {
            table += &format!("| {shape}, {workload} |");
            for ty in ["f32", "f64", "q16", "q24"] {
                let closest = ns(ty, shape, workload, "closest_hit");
                let any = ns(ty, shape, workload, "any_hit");
                if closest.is_nan() {
                    // A kernel not measured in the type.
                    table += " — |";
                    continue;
                }
                table += &format!(" {} / {} |", tables::ns(closest), tables::ns(any));
            }
            table += "\n";
        }
    }
    table
}

fn main() {
    let mut figures = Vec::new();
    bench::<f32>(&mut figures);
    bench::<f64>(&mut figures);
    bench_patches::<f32>(&mut figures);
    bench_patches::<f64>(&mut figures);
    bench::<isect::fixed_point::Q16>(&mut figures);
    bench::<isect::fixed_point::Q24>(&mut figures);
    bench_patches::<isect::fixed_point::Q16>(&mut figures);
    bench_patches::<isect::fixed_point::Q24>(&mut figures);
    tables::keep(
        "--md",
        "cargo bench --bench shapes -- --md benches/shapes.md",
        ": ns per test, one run",
        &table(&figures),
    );
}
