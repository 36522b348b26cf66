//! `Mesh::contains` and `Bvh::contains` against an exact count, and the parity of the
//! crossings of rays aimed exactly at edges and vertices.
//!
//! The reference decides each point on the mesh as the tested type rounds it (its vertices and
//! the point converted to `f64` exactly): the parity of the crossings of a segment from the point
//! to a far point, each crossing decided by exact orientation signs
//! ([`isect::reference::orientation`]), the far point drawn again until no sign is zero. A point
//! exactly on the surface is left out (it may be either). The meshes are closed but not all
//! convex: an icosphere, a hollow shell (an icosphere inside a larger one) and a tube around a
//! torus knot.
//!
//! Float answers may differ only for points within [`BAND`] of the surface: the watertight test
//! sees the vertices rounded relative to the point, a mesh moved by up to `ε/2` of each
//! difference. Fixed point rounds nothing and must agree everywhere.

mod common;

#[path = "../benches/support/torus_knot.rs"]
#[allow(dead_code)]
mod torus_knot;

use common::meshes::{Mesh as TestMesh, icosphere};
use common::*;
use isect::bvh::{Bvh, Node};
use isect::reference::orientation;
use isect::scene::Mesh;
use isect::{Interval, Ray, Vec3};

/// Points per mesh and type, through the BVH; every tenth also through `Mesh::contains`.
const POINTS: usize = 400_000;

/// How far from the surface a float answer may be wrong, in units of `ε·(|p| + R)` for a point
/// `p` and the largest vertex coordinate `R`: the rounding of the vertices relative to the point
/// (`ε/2` per coordinate, so `√3·ε/2` of their distance) and of the depth's sign.
const BAND: f64 = 4.0;

/// A test mesh in the type under test: its vertices rounded, and the same values in `f64`.
struct Rounded<S> {
    vertices: Vec<Vec3<S>>,
    exact: Vec<[f64; 3]>,
    indices: Vec<[u16; 3]>,
    boxes: Vec<[[f64; 3]; 2]>,
    radius: f64,
}

impl<S: Float> Rounded<S> {
    fn new(vertices: &[[f64; 3]], triangles: &[[usize; 3]], unit: f64) -> Self {
        let vertices: Vec<Vec3<S>> = vertices.iter().map(|&v| vec(scale(v, unit))).collect();
        let exact: Vec<[f64; 3]> = vertices.iter().map(|&v| exact(v)).collect();
        let indices: Vec<[u16; 3]> = triangles.iter().map(|t| t.map(|i| i as u16)).collect();
        let boxes = indices
            .iter()
            .map(|t| {
                let p = t.map(|i| exact[i as usize]);
                let lo = [0, 1, 2].map(|k| p[0][k].min(p[1][k]).min(p[2][k]));
                let hi = [0, 1, 2].map(|k| p[0][k].max(p[1][k]).max(p[2][k]));
                [lo, hi]
            })
            .collect();
        let radius = exact.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
        Self {
            vertices,
            exact,
            indices,
            boxes,
            radius,
        }
    }

    fn triangle(&self, k: usize) -> [[f64; 3]; 3] {
        self.indices[k].map(|i| self.exact[i as usize])
    }

    /// Whether the segment `p → q` crosses triangle `k`: `None` if an orientation is zero.
    fn crosses(&self, k: usize, p: [f64; 3], q: [f64; 3]) -> Option<bool> {
        let [a, b, c] = self.triangle(k);
        let (sp, sq) = (orientation(a, b, c, p), orientation(a, b, c, q));
        if sp == 0 || sq == 0 {
            return None;
        }
        if sp == sq {
            return Some(false);
        }
        let s = [
            orientation(p, q, a, b),
            orientation(p, q, b, c),
            orientation(p, q, c, a),
        ];
        if s.contains(&0) {
            return None;
        }
        Some(s[0] == s[1] && s[1] == s[2])
    }

    /// The exact answer for `p`; `None` for a point on the surface.
    fn inside(&self, p: [f64; 3], rng: &mut Rng) -> Option<bool> {
        'draw: for _ in 0..8 {
            // Nearly along +x, to a point outside every box: few triangles to decide.
            let far = 4.0 * self.radius + 1.0;
            let q = [
                far,
                p[1] + rng.range(-1.0, 1.0) * self.radius * 0.1,
                p[2] + rng.range(-1.0, 1.0) * self.radius * 0.1,
            ];
            let mut parity = false;
            for (k, [lo, hi]) in self.boxes.iter().enumerate() {
                let outside = (1..3).any(|i| hi[i] < p[i].min(q[i]) || lo[i] > p[i].max(q[i]))
                    || hi[0] < p[0];
                if outside {
                    continue;
                }
                match self.crosses(k, p, q) {
                    Some(c) => parity ^= c,
                    None => continue 'draw,
                }
            }
            return Some(parity);
        }
        None
    }

    /// The distance from `p` to the surface (only asked of the rare disagreements).
    fn distance(&self, p: [f64; 3]) -> f64 {
        (0..self.indices.len())
            .map(|k| point_triangle_distance(p, self.triangle(k)))
            .fold(f64::INFINITY, f64::min)
    }
}

/// A BVH's buffers for `n` triangles.
fn buffers<S: Float>(n: usize) -> (Vec<Node<S>>, Vec<u32>) {
    (vec![Node::EMPTY; Bvh::<S>::nodes_needed(n)], vec![0; n])
}

fn point_segment_distance(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let ab = sub(b, a);
    let t = (dot(sub(p, a), ab) / dot(ab, ab)).clamp(0.0, 1.0);
    norm(sub(p, add(a, scale(ab, t))))
}

fn point_triangle_distance(p: [f64; 3], [a, b, c]: [[f64; 3]; 3]) -> f64 {
    let n = cross(sub(b, a), sub(c, a));
    let inside_edge = |u: [f64; 3], v: [f64; 3]| dot(cross(sub(v, u), sub(p, u)), n) >= 0.0;
    if inside_edge(a, b) && inside_edge(b, c) && inside_edge(c, a) {
        return dot(sub(p, a), n).abs() / norm(n);
    }
    point_segment_distance(p, a, b)
        .min(point_segment_distance(p, b, c))
        .min(point_segment_distance(p, c, a))
}

/// A point near the mesh: in its box, or on a triangle (at a vertex, on an edge, inside) and
/// moved off it along the normal by up to a tenth of the mesh's size, down to `10⁻¹²` of it.
fn point_near<S: Float>(mesh: &Rounded<S>, rng: &mut Rng) -> Vec3<S> {
    let r = mesh.radius;
    if rng.chance(0.3) {
        return vec([0; 3].map(|_| rng.range(-1.1 * r, 1.1 * r)));
    }
    let k = (rng.next_u64() % mesh.indices.len() as u64) as usize;
    let [a, b, c] = mesh.triangle(k);
    let on = match rng.next_u64() % 4 {
        0 => a,
        1 => scale(add(a, b), 0.5),
        _ => {
            let (u, v) = (rng.range(0.0, 1.0), rng.range(0.0, 1.0));
            let (u, v) = if u + v > 1.0 {
                (1.0 - u, 1.0 - v)
            } else {
                (u, v)
            };
            add(a, add(scale(sub(b, a), u), scale(sub(c, a), v)))
        }
    };
    let n = cross(sub(b, a), sub(c, a));
    let h = rng.log_range(1e-12, 0.1) * r * if rng.chance(0.5) { 1.0 } else { -1.0 };
    vec(add(on, scale(n, h / norm(n))))
}

#[derive(Default)]
struct Tally {
    points: usize,
    on_surface: usize,
    wrong: usize,
    widest: f64,
    mesh_checked: usize,
}

fn check_mesh<S: Float>(name: &str, mesh: &Rounded<S>, seed: u64) -> Tally {
    let isect_mesh = Mesh::try_new(&mesh.vertices, &mesh.indices).unwrap();
    let (mut nodes, mut order) = buffers::<S>(mesh.indices.len());
    let bvh = Bvh::build(isect_mesh, &mut nodes, &mut order).unwrap();
    let mut rng = Rng::new(seed);
    let mut tally = Tally::default();
    for n in 0..POINTS {
        let p = point_near(mesh, &mut rng);
        let Some(expected) = mesh.inside(exact(p), &mut rng) else {
            tally.on_surface += 1;
            continue;
        };
        tally.points += 1;
        let got = bvh.contains(p);
        if n % 10 == 0 {
            assert_eq!(
                isect_mesh.contains(p),
                got,
                "{name}: Mesh and Bvh differ at {p:?}"
            );
            tally.mesh_checked += 1;
        }
        if got != expected {
            let scale_of = norm(exact(p)) + mesh.radius;
            let relative = mesh.distance(exact(p)) / (S::EPSILON * scale_of);
            tally.wrong += 1;
            tally.widest = tally.widest.max(relative);
            assert!(
                !S::FIXED && relative <= BAND,
                "{} {name}: contains({p:?}) = {got}, exactly {expected}, {relative:.2}ε·(|p| + R) from the surface",
                S::NAME
            );
        }
    }
    println!(
        "{} {name:<28} points {:>7} (on the surface, left out: {:>5}; also through Mesh: {:>6})  wrong {:>4}, the farthest {:.2}ε·(|p| + R) from the surface",
        S::NAME,
        tally.points,
        tally.on_surface,
        tally.mesh_checked,
        tally.wrong,
        tally.widest
    );
    tally
}

fn meshes<S: Float>() -> Vec<(&'static str, Rounded<S>)> {
    let unit = S::UNIT;
    let sphere = icosphere(3);
    let (outer, inner) = (icosphere(2), icosphere(1));
    let mut shell_vertices = outer.vertices.clone();
    shell_vertices.extend(inner.vertices.iter().map(|&v| scale(v, 0.5)));
    let offset = outer.vertices.len();
    let mut shell_triangles = outer.triangles.clone();
    shell_triangles.extend(inner.triangles.iter().map(|t| t.map(|i| i + offset)));
    let shell = TestMesh {
        name: "shell".into(),
        vertices: shell_vertices,
        triangles: shell_triangles,
    };
    shell.assert_closed();
    let (knot_vertices, knot_indices) = torus_knot::torus_knot(64, 16);
    let knot_vertices: Vec<[f64; 3]> = knot_vertices
        .iter()
        .map(|v| v.map(|x| f64::from(x) / 3.5))
        .collect();
    let knot_triangles: Vec<[usize; 3]> = knot_indices.iter().map(|t| t.map(usize::from)).collect();
    vec![
        (
            "icosphere of 1,280",
            Rounded::new(&sphere.vertices, &sphere.triangles, unit),
        ),
        (
            "hollow shell of 400",
            Rounded::new(&shell.vertices, &shell.triangles, unit),
        ),
        (
            "torus knot of 2,048",
            Rounded::new(&knot_vertices, &knot_triangles, unit),
        ),
    ]
}

fn contains<S: Float>(seed: u64) {
    let mut total = Tally::default();
    for (k, (name, mesh)) in meshes::<S>().iter().enumerate() {
        let t = check_mesh(name, mesh, seed + k as u64);
        total.points += t.points;
        total.wrong += t.wrong;
    }
    println!(
        "{}: {} points decided, {} wrong (all within the band)",
        S::NAME,
        total.points,
        total.wrong
    );
    assert!(total.points >= 1_000_000);
}

#[test]
fn contains_f32() {
    contains::<f32>(131);
}

#[test]
fn contains_f64() {
    contains::<f64>(141);
}

#[test]
fn contains_q16() {
    contains::<isect::fixed_point::Q16>(151);
}

/// Rays from random points aimed exactly at vertices and edge points (interpolated in the type)
/// of the non-convex meshes: the number of crossings the BVH reports on `[0, ∞)` must have the
/// parity of the origin's exact answer, since the ray ends outside. Fixed point leaves out the
/// rays with a crossing at `t` = 0, which the interval test takes when its exact `t` rounds to
/// zero from below.
fn aimed_parity<S: Float>(seed: u64) {
    let mut rng = Rng::new(seed);
    let (mut rays, mut wrong, mut widest, mut at_origin) = (0usize, 0usize, 0.0f64, 0usize);
    for (name, mesh) in meshes::<S>().iter().skip(1) {
        let isect_mesh = Mesh::try_new(&mesh.vertices, &mesh.indices).unwrap();
        let (mut nodes, mut order) = buffers::<S>(mesh.indices.len());
        let bvh = Bvh::build(isect_mesh, &mut nodes, &mut order).unwrap();
        for _ in 0..POINTS {
            let origin = point_near(mesh, &mut rng);
            let Some(expected) = mesh.inside(exact(origin), &mut rng) else {
                continue;
            };
            let k = (rng.next_u64() % mesh.indices.len() as u64) as usize;
            let [a, b, c] = mesh.indices[k].map(|i| mesh.vertices[i as usize]);
            let aim = match rng.next_u64() % 3 {
                0 => a,
                1 => a + (b - a) * S::round(0.5),
                _ => b + (c - b) * S::round(rng.range(0.01, 0.99)),
            };
            let ray = Ray::new(origin, aim - origin);
            // The ray must leave the mesh's box before its last representable `t` (fixed
            // point: a direction of a few steps ends at `t` = 2¹⁵ inside).
            let reach = norm(exact(ray.direction)) * S::INFINITY.to_f64();
            if reach <= 4.0 * mesh.radius {
                continue;
            }
            let (mut count, mut nearest) = (0, S::INFINITY);
            bvh.for_each_hit(&ray, Interval::new(S::ZERO, S::INFINITY), |hit, _| {
                count += 1;
                nearest = if hit.t < nearest { hit.t } else { nearest };
            });
            assert_eq!(
                count,
                bvh.hit_count(&ray, Interval::new(S::ZERO, S::INFINITY))
            );
            if S::FIXED && nearest == S::ZERO {
                // A crossing at `t` that rounds to zero may lie up to half a step behind the
                // origin: the interval test takes it (`contains` does not).
                at_origin += 1;
                continue;
            }
            rays += 1;
            if (count % 2 == 1) != expected {
                let unit = S::EPSILON * (norm(exact(origin)) + mesh.radius);
                let relative = mesh.distance(exact(origin)) / unit;
                wrong += 1;
                widest = widest.max(relative);
                assert!(
                    !S::FIXED && relative <= BAND,
                    "{} {name}: {count} crossings from {origin:?} towards {aim:?}, exactly inside: {expected}",
                    S::NAME
                );
            }
        }
    }
    println!(
        "{}: {rays} rays aimed at edges and vertices, {wrong} with the wrong parity (origins within {widest:.2}ε·(|p| + R) of the surface); {at_origin} left out with a crossing at t = 0",
        S::NAME
    );
    assert!(rays >= 500_000);
}

#[test]
fn aimed_parity_f32() {
    aimed_parity::<f32>(161);
}

#[test]
fn aimed_parity_f64() {
    aimed_parity::<f64>(171);
}

#[test]
fn aimed_parity_q16() {
    aimed_parity::<isect::fixed_point::Q16>(181);
}

/// `all_hits` keeps the nearest `N` of `for_each_hit`'s hits, sorted by `t` then index, and
/// counts them all, on the Mesh and the BVH alike.
#[test]
fn all_hits_are_the_nearest_sorted() {
    let (_, mesh) = meshes::<f32>().into_iter().nth(2).unwrap();
    let isect_mesh = Mesh::try_new(&mesh.vertices, &mesh.indices).unwrap();
    let (mut nodes, mut order) = buffers::<f32>(mesh.indices.len());
    let bvh = Bvh::build(isect_mesh, &mut nodes, &mut order).unwrap();
    let mut rng = Rng::new(191);
    let mut most = 0;
    for _ in 0..20_000 {
        let ray = Ray::new(vec(rng.in_ball(1.5)), vec(rng.unit_vector()));
        let mut every = Vec::new();
        isect_mesh.for_each_hit(&ray, Interval::FORWARD, |hit, i| every.push((hit, i)));
        every.sort_by(|a, b| a.0.t.total_cmp(&b.0.t).then(a.1.cmp(&b.1)));
        most = most.max(every.len());
        let mut four = heapless::Vec::<_, 4>::new();
        let mut many = heapless::Vec::<_, 64>::new();
        assert_eq!(
            isect_mesh.all_hits(&ray, Interval::FORWARD, &mut four),
            every.len()
        );
        assert_eq!(
            bvh.all_hits(&ray, Interval::FORWARD, &mut many),
            every.len()
        );
        assert_eq!(four.as_slice(), &every[..every.len().min(4)]);
        assert_eq!(many.as_slice(), &every[..]);
    }
    assert!(most > 4, "no ray crossed the knot more than four times");
}
