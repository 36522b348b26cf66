//! `Hit::spawn`: a secondary ray from a hit never hits the primitive it leaves at the spawn
//! point, in every type and at every scale.
//!
//! Primary rays hit a closed mesh (through its BVH), a sphere, a box, a disc, a cylinder, a
//! capsule, an oriented box or a cone, at scene scales across the type's range; each hit spawns rays in random directions
//! on both sides of the surface and in grazing ones. A spawned ray must miss its own triangle
//! (in the watertight test, as the BVH runs it, and in the default Cramer test); from a
//! sphere, a box, a cylinder, a capsule, an oriented box or a cone, it must miss it going out and hit its far side going
//! in; from a disc, miss it either way. The same rays started at the hit point itself, the
//! naive spawn, re-hit often: the test can fail.

mod common;

#[path = "../benches/support/torus_knot.rs"]
#[allow(dead_code)]
mod torus_knot;

use common::meshes::icosphere;
use common::*;
use isect::bvh::{Bvh, Node};
use isect::capsule::Capsule;
use isect::cone::Cone;
use isect::cuboid::Cuboid;
use isect::cylinder::Cylinder;
use isect::disc::Disc;
use isect::oriented_box::OrientedBox;
use isect::reference::check::band_margin;
use isect::reference::{
    Outcome, Query, ray_capsule, ray_cone, ray_cuboid, ray_cylinder, ray_disc, ray_oriented_box,
    ray_sphere,
};
use isect::scene::Mesh;
use isect::triangle::WatertightRay;
use isect::{Axis, Interval, Ray, Shape, Sphere, Vec3};

/// Primary hits per type, half on meshes and half on spheres; each spawns two rays.
const HITS: usize = 500_000;

/// The solids (and the disc) rays are spawned from, `HITS / 10` hits of each.
const SOLIDS: [&str; 6] = ["box", "disc", "cylinder", "capsule", "oriented box", "cone"];

#[derive(Default)]
struct Tally {
    spawned: usize,
    rehits: usize,
    naive_rehits: usize,
    far_side_missed: usize,
    /// Hits left out for lying on a cylinder's or a cone's rim, a cone's apex or an oriented
    /// box's edge.
    on_rims: usize,
}

/// A direction leaving the surface with normal `n` on a random side: uniform, or grazing.
fn leave(rng: &mut Rng, n: [f64; 3]) -> [f64; 3] {
    let d = rng.unit_vector();
    if rng.chance(0.5) {
        return d;
    }
    // Within 10⁻¹ to 10⁻⁶ radians of the tangent plane.
    let along = dot(d, n);
    let tangent = sub(d, scale(n, along));
    let tilt = rng.log_range(1e-6, 0.1) * if along < 0.0 { -1.0 } else { 1.0 };
    add(scale(tangent, 1.0 / norm(tangent)), scale(n, tilt))
}

/// The scene scales a type is tested at.
fn scene_scale<S: Float>(rng: &mut Rng) -> f64 {
    if S::FIXED {
        S::UNIT * rng.range(0.5, 2.0)
    } else {
        let e = S::SCALE_EXPONENT;
        10f64.powf(rng.range(-e, e))
    }
}

/// A mesh's vertices and indices.
type Indexed = (Vec<[f64; 3]>, Vec<[u16; 3]>);

fn meshes() -> Vec<Indexed> {
    let sphere = icosphere(3);
    let (knot_vertices, knot_indices) = torus_knot::torus_knot(64, 16);
    vec![
        (
            sphere.vertices,
            sphere
                .triangles
                .iter()
                .map(|t| t.map(|i| i as u16))
                .collect(),
        ),
        (
            knot_vertices
                .iter()
                .map(|v| v.map(|x| f64::from(x) / 3.5))
                .collect(),
            knot_indices,
        ),
    ]
}

fn spawn_from_meshes<S: Float>(rng: &mut Rng, tally: &mut Tally) {
    let shapes = meshes();
    let per_scale = 5_000;
    let mut hits = 0;
    while hits < HITS / 2 {
        let (vertices, indices) = &shapes[(hits / per_scale) % shapes.len()];
        let unit = scene_scale::<S>(rng);
        let vertices: Vec<Vec3<S>> = vertices.iter().map(|&v| vec(scale(v, unit))).collect();
        let mesh = Mesh::try_new(&vertices, indices).unwrap();
        let mut nodes = vec![Node::EMPTY; Bvh::<S>::nodes_needed(indices.len())];
        let mut order = vec![0u32; indices.len()];
        let bvh = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
        let reach = bvh.nodes()[0].bounds.reach();
        let mut found = 0;
        while found < per_scale {
            let k = (rng.next_u64() % indices.len() as u64) as usize;
            let tri = mesh.triangle(k).unwrap();
            let (u, v) = (rng.range(0.05, 0.45), rng.range(0.05, 0.45));
            let target = add(
                exact(tri.v0),
                add(
                    scale(sub(exact(tri.v1), exact(tri.v0)), u),
                    scale(sub(exact(tri.v2), exact(tri.v0)), v),
                ),
            );
            let origin = scale(rng.unit_vector(), 2.5 * unit);
            let (d, _) = S::aim(rng, sub(target, origin), 1.0);
            let ray = Ray::new(vec::<S>(origin), vec::<S>(d));
            let Some((hit, index)) = bvh.closest_hit_indexed(&ray, Interval::FORWARD) else {
                continue;
            };
            found += 1;
            let own = mesh.triangle(index).unwrap();
            for _ in 0..2 {
                let direction = vec::<S>(leave(rng, exact(hit.normal)));
                if direction == Vec3::ZERO {
                    continue;
                }
                let (spawned, interval) = hit.spawn(&ray, reach, direction);
                tally.spawned += 1;
                let watertight = WatertightRay::try_new(&spawned)
                    .ok()
                    .is_some_and(|prepared| prepared.any_hit(&own, interval));
                if watertight || own.any_hit(&spawned, interval) {
                    tally.rehits += 1;
                    panic!(
                        "{}: the ray spawned at {:?} along {direction:?} re-hit triangle {index} (scale {unit:e})",
                        S::NAME,
                        hit.point
                    );
                }
                let naive = Ray::new(hit.point, direction);
                let naive_hit = WatertightRay::try_new(&naive)
                    .ok()
                    .is_some_and(|prepared| prepared.any_hit(&own, Interval::FORWARD));
                tally.naive_rehits += usize::from(naive_hit);
            }
        }
        hits += found;
    }
}

fn spawn_from_spheres<S: Float>(rng: &mut Rng, tally: &mut Tally) {
    let mut hits = 0;
    while hits < HITS / 2 {
        let unit = scene_scale::<S>(rng);
        let centre = rng.in_ball(unit);
        let radius = unit * rng.log_range(0.01, 1.0);
        let sphere = Sphere::new(vec::<S>(centre), S::round(radius));
        let reach = sphere.bounding_box().reach();
        let origin = add(centre, scale(rng.unit_vector(), 3.0 * unit));
        let target = add(centre, rng.in_ball(0.9 * radius));
        let (d, _) = S::aim(rng, sub(target, origin), 1.0);
        let ray = Ray::new(vec::<S>(origin), vec::<S>(d));
        let Some(hit) = sphere.closest_hit(&ray, Interval::FORWARD) else {
            continue;
        };
        hits += 1;
        let n = exact(hit.normal);
        for _ in 0..2 {
            let d = leave(rng, n);
            let inward = dot(d, n) < 0.0;
            let direction = vec::<S>(d);
            let (spawned, interval) = hit.spawn(&ray, reach, direction);
            tally.spawned += 1;
            let naive = Ray::new(hit.point, direction);
            // A re-hit is one much nearer than the exact first hit of the spawned ray (the far
            // side going in; none going out, or a real one where the ray, nearly tangent,
            // turns back into the sphere past the normal's rounding).
            let exact_t = |r: &Ray<S>, i: Interval<S>| {
                let query = Query {
                    origin: exact(r.origin),
                    direction: exact(r.direction),
                    t_min: i.min.to_f64(),
                    t_max: i.max.to_f64(),
                };
                ray_sphere(&query, exact(sphere.center), sphere.radius.to_f64())
                    .hit
                    .map(|h| h.t)
            };
            let premature = |h: Option<isect::Hit<S>>, r: &Ray<S>, i: Interval<S>| {
                h.is_some_and(|h| exact_t(r, i).is_none_or(|t| h.t.to_f64() < 0.5 * t))
            };
            let naive_hit = sphere.closest_hit(&naive, Interval::FORWARD);
            tally.naive_rehits += usize::from(premature(naive_hit, &naive, Interval::FORWARD));
            let again = sphere.closest_hit(&spawned, interval);
            // Going in, steeper than a tenth of a radian: the far side is over a tenth of a
            // radius away, far outside any kernel's band.
            if inward && dot(d, n) < -0.1 && again.is_none() {
                tally.far_side_missed += 1;
            }
            let rehit = premature(again, &spawned, interval);
            if rehit {
                tally.rehits += 1;
                panic!(
                    "{}: the ray spawned at {:?} along {direction:?} re-hit its sphere {sphere:?}: {again:?}",
                    S::NAME,
                    hit.point
                );
            }
        }
    }
}

/// Rays spawned from boxes, discs, cylinders, capsules, oriented boxes and cones (`HITS / 10`
/// hits of each): a re-hit
/// is one much nearer than the oracle's first hit of the spawned ray; a solid's far side must
/// be hit going in steeply.
fn spawn_from_solids_and_discs<S: Float>(rng: &mut Rng, tally: &mut Tally) {
    for kind in SOLIDS {
        let mut hits = 0;
        while hits < HITS / 10 {
            let unit = scene_scale::<S>(rng);
            let centre = rng.in_ball(unit);
            let size = unit * rng.log_range(0.01, 1.0);
            let half = [0; 3].map(|_| size * rng.range(0.2, 1.0));
            let cuboid = Cuboid::new(vec::<S>(sub(centre, half)), vec::<S>(add(centre, half)));
            let disc = Disc::new(
                vec::<S>(centre),
                vec::<S>(rng.unit_vector()),
                S::round(size),
            );
            let axis = (rng.next_u64() % 3) as usize;
            let cylinder = Cylinder::new(
                vec::<S>(centre),
                Axis::ALL[axis],
                S::round(half[0]),
                S::round(half[1]),
            );
            let capsule = Capsule::new(
                vec::<S>(centre),
                Axis::ALL[axis],
                S::round(half[0]),
                S::round(half[1]),
            );
            let cone = Cone::new(
                vec::<S>(centre),
                Axis::ALL[axis],
                S::round(half[0]),
                S::round(half[1]),
            );
            let rows = if kind == "oriented box" {
                rotation(rng, false)
            } else {
                [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
            };
            let turned = OrientedBox::new(vec::<S>(centre), rows.map(vec::<S>), vec::<S>(half));
            let (shape, reach): (&dyn Shape<S>, S) = match kind {
                "box" => (&cuboid, cuboid.bounding_box().reach()),
                "oriented box" => (&turned, turned.bounding_box().reach()),
                "disc" => (&disc, disc.bounding_box().reach()),
                "cylinder" => (&cylinder, cylinder.bounding_box().reach()),
                "cone" => (&cone, cone.bounding_box().reach()),
                _ => (&capsule, capsule.bounding_box().reach()),
            };
            let oracle = |q: &Query| -> Outcome {
                match kind {
                    "box" => ray_cuboid(q, exact(cuboid.min), exact(cuboid.max)),
                    "oriented box" => ray_oriented_box(
                        q,
                        exact(turned.center),
                        turned.axes.map(exact),
                        exact(turned.half_extents),
                    ),
                    "disc" => ray_disc(
                        q,
                        exact(disc.center),
                        exact(disc.normal),
                        disc.radius.into(),
                    ),
                    "cylinder" => ray_cylinder(
                        q,
                        exact(cylinder.center),
                        axis,
                        cylinder.half_height.into(),
                        cylinder.radius.into(),
                    ),
                    "cone" => ray_cone(
                        q,
                        exact(cone.center),
                        axis,
                        cone.half_height.into(),
                        cone.radius.into(),
                    ),
                    _ => ray_capsule(
                        q,
                        exact(capsule.center),
                        axis,
                        capsule.half_length.into(),
                        capsule.radius.into(),
                    ),
                }
            };
            let origin = add(centre, scale(rng.unit_vector(), 3.0 * unit));
            let target = if kind != "disc" {
                // Inside the box (turned with it), or the cylinder's (the capsule's) box: the
                // cylinder is hit about as often.
                let local = [0, 1, 2].map(|i| half[i] * rng.range(-0.9, 0.9));
                (0..3).fold(centre, |p, i| add(p, scale(rows[i], local[i])))
            } else {
                let n = exact(disc.normal);
                let n = scale(n, 1.0 / norm(n));
                add(
                    centre,
                    scale(perpendicular(rng, n), 0.9 * size * rng.unit()),
                )
            };
            let (d, _) = S::aim(rng, sub(target, origin), 1.0);
            let ray = Ray::new(vec::<S>(origin), vec::<S>(d));
            let Some(hit) = shape.closest_hit(&ray, Interval::FORWARD) else {
                continue;
            };
            // On a cylinder's rim the surface has two normals, and moving off along one
            // leaves the point on the other within its rounding: hits within two offsets of
            // the rim (a few hundred of 50,000 in fixed point, none in f64) are left out and
            // counted; likewise an oriented box's edges, whose hit point (not snapped onto its
            // face, as the axis-aligned box's is) is a step or two off the face.
            if kind == "cylinder" {
                let p = sub(exact(hit.point), exact(cylinder.center));
                let rho = (0..3)
                    .filter(|&i| i != axis)
                    .map(|i| p[i] * p[i])
                    .sum::<f64>()
                    .sqrt();
                let (r, h): (f64, f64) = (cylinder.radius.into(), cylinder.half_height.into());
                let near = 2.0 * S::spawn_offset(reach, ray.direction.max_abs()).to_f64();
                if ((rho - r).powi(2) + (p[axis].abs() - h).powi(2)).sqrt() < near {
                    tally.on_rims += 1;
                    continue;
                }
            }
            // Likewise a cone's rim and its apex.
            if kind == "cone" {
                let p = sub(exact(hit.point), exact(cone.center));
                let rho = (0..3)
                    .filter(|&i| i != axis)
                    .map(|i| p[i] * p[i])
                    .sum::<f64>()
                    .sqrt();
                let (r, h): (f64, f64) = (cone.radius.into(), cone.half_height.into());
                let near = 2.0 * S::spawn_offset(reach, ray.direction.max_abs()).to_f64();
                let rim = ((rho - r).powi(2) + (p[axis] + h).powi(2)).sqrt();
                let apex = (rho.powi(2) + (p[axis] - h).powi(2)).sqrt();
                if rim.min(apex) < near {
                    tally.on_rims += 1;
                    continue;
                }
            }
            if kind == "oriented box" {
                let p = sub(exact(hit.point), exact(turned.center));
                let near = 2.0 * S::spawn_offset(reach, ray.direction.max_abs()).to_f64();
                let h = exact(turned.half_extents);
                let faces = (0..3)
                    .filter(|&i| dot(exact(turned.axes[i]), p).abs() >= h[i] - near)
                    .count();
                if faces >= 2 {
                    tally.on_rims += 1;
                    continue;
                }
            }
            hits += 1;
            let n = exact(hit.normal);
            for _ in 0..2 {
                let d = leave(rng, n);
                let direction = vec::<S>(d);
                let (spawned, interval) = hit.spawn(&ray, reach, direction);
                tally.spawned += 1;
                let exact_t =
                    |r: &Ray<S>, i: Interval<S>| oracle(&Query::from((*r, i))).hit.map(|h| h.t);
                let premature = |h: Option<isect::Hit<S>>, r: &Ray<S>, i: Interval<S>| {
                    h.is_some_and(|h| exact_t(r, i).is_none_or(|t| h.t.to_f64() < 0.5 * t))
                };
                let naive = Ray::new(hit.point, direction);
                let naive_hit = shape.closest_hit(&naive, Interval::FORWARD);
                tally.naive_rehits += usize::from(premature(naive_hit, &naive, Interval::FORWARD));
                let again = shape.closest_hit(&spawned, interval);
                // Going in, the box's far side must be hit wherever the oracle hits it clear
                // of any boundary (near an edge, the spawned origin may lie beside the box:
                // the hit point is the face's up to its rounding along the face).
                let outcome = oracle(&Query::from((spawned, interval)));
                let clear = band_margin::<S>(&outcome) >= 16.0 * S::EPSILON;
                let inward = dot(d, n) < 0.0;
                let solid = kind != "disc";
                if solid && inward && outcome.hit.is_some() && clear && again.is_none() {
                    tally.far_side_missed += 1;
                }
                if premature(again, &spawned, interval) {
                    tally.rehits += 1;
                    panic!(
                        "{}: the ray spawned at {:?} along {direction:?} re-hit its {kind}: {again:?}",
                        S::NAME,
                        hit.point
                    );
                }
            }
        }
    }
}

fn spawn<S: Float>(seed: u64) {
    let mut rng = Rng::new(seed);
    let mut tally = Tally::default();
    spawn_from_meshes::<S>(&mut rng, &mut tally);
    spawn_from_spheres::<S>(&mut rng, &mut tally);
    spawn_from_solids_and_discs::<S>(&mut rng, &mut tally);
    println!(
        "{}: {} rays spawned from {} hits: {} re-hit their primitive ({} started at the hit point itself did); {} missed the far side of a sphere, a box, a cylinder, a capsule, an oriented box or a cone; {} hits on a cylinder's or a cone's rim, a cone's apex or an oriented box's edge left out",
        S::NAME,
        tally.spawned,
        HITS + SOLIDS.len() * HITS / 10,
        tally.rehits,
        tally.naive_rehits,
        tally.far_side_missed,
        tally.on_rims
    );
    assert!(tally.spawned >= 1_000_000);
    assert_eq!(tally.rehits, 0);
    assert_eq!(
        tally.far_side_missed,
        0,
        "{}: a spawned ray missed the far side",
        S::NAME
    );
    assert!(
        tally.naive_rehits > 0,
        "the naive spawn never re-hit: the test is too easy"
    );
}

#[test]
fn spawn_f32() {
    spawn::<f32>(201);
}

#[test]
fn spawn_f64() {
    spawn::<f64>(211);
}

#[test]
fn spawn_q16() {
    spawn::<isect::fixed_point::Q16>(221);
}
