//! The BVH against the mesh it indexes: `Bvh::closest_hit_indexed` and `Bvh::any_hit` must
//! give `Mesh`'s answers (every triangle tested) on triangle soups of many sizes and scales,
//! slivers included, and on closed meshes (a latitude–longitude sphere, a torus) with rays
//! aimed at their vertices, edges and faces, in f32, f64 and Q16.16, each on its interval and
//! on the intervals that end exactly at the hit and hold only the hit.

mod common;

use common::{Float, Rng, add, exact, scale, sub, vec};
use isect::bvh::{Bvh, Node};
use isect::reference::{Query, ray_triangle};
use isect::scene::Mesh;
use isect::{Interval, Ray, Shape, Vec3};

struct Soup {
    vertices: Vec<[f64; 3]>,
    indices: Vec<[u16; 3]>,
}

fn soup(rng: &mut Rng, n: usize, size: f64) -> Soup {
    let mut vertices = Vec::new();
    let mut indices = Vec::new();
    for k in 0..n {
        let c = rng.in_cube(size);
        let edge = size * rng.log_range(1e-3, 0.3);
        let a = add(c, rng.in_cube(edge));
        let b = add(c, rng.in_cube(edge));
        // A sliver now and then: the third vertex near the first edge.
        let d = if rng.chance(0.1) {
            add(scale(add(a, b), 0.5), rng.in_cube(edge * 1e-4))
        } else {
            add(c, rng.in_cube(edge))
        };
        vertices.extend([a, b, d]);
        let i = (3 * k) as u16;
        indices.push([i, i + 1, i + 2]);
    }
    Soup { vertices, indices }
}

/// A closed surface of `rows × cols` quads on the parametrisation `at(u, v)` (periodic in both
/// or pinched at the poles), as two triangles each.
fn grid(rows: usize, cols: usize, at: impl Fn(f64, f64) -> [f64; 3]) -> Soup {
    let mut vertices = Vec::new();
    for r in 0..=rows {
        for c in 0..cols {
            vertices.push(at(r as f64 / rows as f64, c as f64 / cols as f64));
        }
    }
    let id = |r: usize, c: usize| (r * cols + c % cols) as u16;
    let mut indices = Vec::new();
    for r in 0..rows {
        for c in 0..cols {
            let [a, b, d, e] = [id(r, c), id(r, c + 1), id(r + 1, c + 1), id(r + 1, c)];
            indices.push([a, b, d]);
            indices.push([a, d, e]);
        }
    }
    Soup { vertices, indices }
}

fn sphere(size: f64) -> Soup {
    use std::f64::consts::PI;
    grid(30, 40, |u, v| {
        let (theta, phi) = (PI * u, 2.0 * PI * v);
        [
            size * theta.sin() * phi.cos(),
            size * theta.sin() * phi.sin(),
            size * theta.cos(),
        ]
    })
}

/// An axis-aligned cube, two triangles a face: its edges lie on its box's faces, where a
/// slab test without padding would cull rays the watertight test accepts.
fn cube(size: f64) -> Soup {
    let vertices: Vec<[f64; 3]> = (0..8)
        .map(|i| [i & 1, (i >> 1) & 1, (i >> 2) & 1].map(|b| size * (b as f64 - 0.5)))
        .collect();
    let mut indices = Vec::new();
    for axis in 0..3 {
        for side in 0..2 {
            let c: Vec<u16> = (0..8u16).filter(|i| (i >> axis) & 1 == side).collect();
            indices.push([c[0], c[1], c[3]]);
            indices.push([c[0], c[3], c[2]]);
        }
    }
    Soup { vertices, indices }
}

fn torus(size: f64) -> Soup {
    use std::f64::consts::PI;
    // Periodic in u too: the last row meets the first (same positions).
    grid(24, 48, |u, v| {
        let (a, b) = (2.0 * PI * u, 2.0 * PI * v);
        let r = 1.0 + 0.4 * a.cos();
        [size * r * b.cos(), size * r * b.sin(), size * 0.4 * a.sin()]
    })
}

#[derive(Default)]
struct Tally {
    rays: usize,
    hits: usize,
    differ: usize,
    /// Differences where a triangle either side reports is within the watertight test's band
    /// of its boundary (the oracle's margin): near-degenerate slivers whose reported `t` is
    /// off by more than the slab test's widening, allowed by the module's *Guarantee*.
    in_band: usize,
    first: Option<String>,
}

fn compare<S: Float>(soup: &Soup, rng: &mut Rng, rays: usize, size: f64, tally: &mut Tally) {
    let vertices: Vec<Vec3<S>> = soup.vertices.iter().map(|&v| vec::<S>(v)).collect();
    let mesh = Mesh::try_new(&vertices, &soup.indices).unwrap();
    let n = mesh.len();
    let mut nodes = vec![Node::EMPTY; Bvh::<S>::nodes_needed(n)];
    let mut order = vec![0u32; n];
    let bvh = Bvh::build(mesh, &mut nodes, &mut order).unwrap();
    for _ in 0..rays {
        // Aimed at a vertex, an edge's midpoint or a point inside a random triangle.
        let t = soup.indices[(rng.next_u64() % n as u64) as usize];
        let [a, b, c] = t.map(|i| exact(vertices[i as usize]));
        let target = match rng.next_u64() % 4 {
            0 => a,
            1 => scale(add(a, b), 0.5),
            // Just off an edge, by a few units of the type's precision.
            2 => {
                let at = add(a, scale(sub(b, a), rng.unit()));
                let off = size * S::EPSILON * rng.log_range(0.1, 100.0);
                add(at, scale(rng.unit_vector(), off))
            }
            _ => {
                let (u, v) = (rng.unit(), rng.unit());
                let (u, v) = if u + v > 1.0 {
                    (1.0 - u, 1.0 - v)
                } else {
                    (u, v)
                };
                add(a, add(scale(sub(b, a), u), scale(sub(c, a), v)))
            }
        };
        let reach = if S::EXACT_HITS { 20.0 } else { 1e4 };
        let mut away = scale(rng.unit_vector(), size * rng.log_range(0.1, reach));
        if rng.chance(0.3) {
            // Grazing: nearly parallel to an axis plane, where a slab's `t` is most sensitive.
            away[(rng.next_u64() % 3) as usize] *= rng.log_range(1e-7, 1e-2);
        }
        let origin = vec::<S>(add(target, away));
        let direction = vec::<S>(sub(target, exact(origin)));
        let ray = Ray::new(origin, direction);
        let interval = if rng.chance(0.8) {
            Interval::FORWARD
        } else {
            Interval::new(S::round(0.0), S::round(rng.range(0.5, 1.5)))
        };
        let want = mesh.closest_hit_indexed(&ray, interval);
        // Also the intervals that end exactly at the hit, and the one that is only the hit.
        let mut intervals = vec![interval];
        if let Some((hit, _)) = want {
            intervals.extend([
                Interval::new(interval.min, hit.t),
                Interval::new(hit.t, hit.t),
            ]);
        }
        tally.hits += want.is_some() as usize;
        for interval in intervals {
            let want = mesh.closest_hit_indexed(&ray, interval);
            let got = bvh.closest_hit_indexed(&ray, interval);
            let any = (bvh.any_hit(&ray, interval), mesh.any_hit(&ray, interval));
            tally.rays += 1;
            if got != want || any.0 != any.1 {
                // The watertight kernels' band, 16ε (fixed point: none, its answer is exact).
                let band = if S::EXACT_HITS {
                    0.0
                } else {
                    16.0 * S::EPSILON
                };
                let margin = |k: usize| {
                    let tri = soup.indices[k].map(|i| exact(vertices[i as usize]));
                    let q = Query::from((ray, interval));
                    ray_triangle(&q, tri, isect::triangle::Culling::Off).margin
                };
                let involved = [got.map(|g| g.1), want.map(|w| w.1)];
                // A margin that is NaN (an invalid triangle) counts as in the band too.
                let near_boundary = |k: usize| margin(k) < band || margin(k).is_nan();
                if involved.iter().flatten().any(|&k| near_boundary(k)) {
                    tally.in_band += 1;
                    continue;
                }
                tally.differ += 1;
                if tally.first.is_none() {
                    tally.first = Some(format!(
                        "{ray:?} {interval:?}: bvh {got:?} mesh {want:?} any {any:?}"
                    ));
                }
            }
        }
    }
}

fn run<S: Float>(seed: u64, scales: &[f64]) -> Tally {
    let mut rng = Rng::new(seed);
    let mut tally = Tally::default();
    for &size in scales {
        for n in [1, 7, 100, 2000] {
            let soup = soup(&mut rng, n, size);
            compare::<S>(&soup, &mut rng, 2000, size, &mut tally);
        }
        for closed in [sphere(size), torus(size), cube(size)] {
            compare::<S>(&closed, &mut rng, 10_000, size, &mut tally);
        }
    }
    println!(
        "{:<4} queries {:>7}  rays that hit {:>7}  answers that differ from the mesh's {} (and {} in the band)",
        S::NAME,
        tally.rays,
        tally.hits,
        tally.differ,
        tally.in_band
    );
    tally
}

#[test]
fn f32_gives_the_mesh_answer() {
    // Down to subnormal coordinates (1e-40) and up to 1e36.
    let tally = run::<f32>(1, &[1.0, 1e-30, 1e30, 3e-5, 7e4, 1e-40, 1e36]);
    assert_eq!(tally.differ, 0, "{:?}", tally.first);
}

#[test]
fn f64_gives_the_mesh_answer() {
    // Down to subnormal coordinates (1e-310) and up to 1e300.
    let tally = run::<f64>(2, &[1.0, 1e-200, 1e200, 3e-5, 7e4, 1e-310, 1e300]);
    assert_eq!(tally.differ, 0, "{:?}", tally.first);
}

#[test]
fn q16_gives_the_mesh_answer() {
    let tally = run::<isect::fixed_point::Q16>(3, &[10.0, 200.0]);
    assert_eq!(tally.differ, 0, "{:?}", tally.first);
}
