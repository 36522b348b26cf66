//! The leak test: rays through closed meshes, aimed exactly at shared edges and vertices.
//!
//! A *leak* is a ray that passes through a closed surface and hits none of its triangles. A
//! *double report* is a ray that more than one triangle claims, which matters to code that
//! counts crossings (an inside/outside parity test). The meshes are built here, indexed, so
//! that triangles share their vertices exactly; aim points are interpolated between vertex
//! coordinates in the type under test, as a renderer's would be.
//!
//! Every method runs the same rays: from inside each mesh towards points on its edges and at
//! its vertices, from outside towards the same kind of points, and from inside in random
//! directions. The watertight test must not leak; the other methods' counts are printed.

mod common;

use common::*;
use isect::triangle::{
    Cramer, MollerTrumbore, PreparedTriangle, Projection, Triangle, TriangleTest, WatertightRay,
};
use isect::{Interval, Ray, Shape, Vec3};
use std::collections::HashMap;

/// Rays per mesh and type: 7 meshes make 1,050,000 per method and type.
const RAYS: usize = 150_000;

/// A closed, convex triangle mesh whose triangles wind counter-clockwise seen from outside.
struct Mesh {
    name: String,
    vertices: Vec<[f64; 3]>,
    triangles: Vec<[usize; 3]>,
}

impl Mesh {
    fn new(name: &str, vertices: Vec<[f64; 3]>, mut triangles: Vec<[usize; 3]>) -> Self {
        let centroid = scale(
            vertices.iter().fold([0.0; 3], |a, &v| add(a, v)),
            1.0 / vertices.len() as f64,
        );
        for t in &mut triangles {
            let [a, b, c] = t.map(|i| vertices[i]);
            let outward = dot(cross(sub(b, a), sub(c, a)), sub(a, centroid));
            if outward < 0.0 {
                t.swap(1, 2);
            }
        }
        let mesh = Self {
            name: name.into(),
            vertices,
            triangles,
        };
        mesh.assert_closed();
        mesh
    }

    /// Every directed edge appears once, and its reverse once: a closed, oriented surface.
    fn assert_closed(&self) {
        let mut edges = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
            }
        }
        for (&(a, b), &n) in &edges {
            assert_eq!(n, 1, "{}: edge {a}-{b} used {n} times", self.name);
            assert_eq!(
                edges.get(&(b, a)),
                Some(&1),
                "{}: edge {a}-{b} is open",
                self.name
            );
        }
    }

    fn centroid(&self) -> [f64; 3] {
        let sum = self.vertices.iter().fold([0.0; 3], |a, &v| add(a, v));
        scale(sum, 1.0 / self.vertices.len() as f64)
    }

    /// The edges, each once.
    fn edges(&self) -> Vec<(usize, usize)> {
        let mut edges: Vec<_> = self
            .triangles
            .iter()
            .flat_map(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3])))
            .filter(|&(a, b)| a < b)
            .collect();
        edges.sort_unstable();
        edges
    }

    /// The triangles around each vertex.
    fn rings(&self) -> Vec<Vec<usize>> {
        let mut rings = vec![Vec::new(); self.vertices.len()];
        for (i, t) in self.triangles.iter().enumerate() {
            for &v in t {
                rings[v].push(i);
            }
        }
        rings
    }
}

const PHI: f64 = 1.618_033_988_749_895;

fn icosphere(level: u32) -> Mesh {
    let mut vertices: Vec<[f64; 3]> = [
        [-1.0, PHI, 0.0],
        [1.0, PHI, 0.0],
        [-1.0, -PHI, 0.0],
        [1.0, -PHI, 0.0],
        [0.0, -1.0, PHI],
        [0.0, 1.0, PHI],
        [0.0, -1.0, -PHI],
        [0.0, 1.0, -PHI],
        [PHI, 0.0, -1.0],
        [PHI, 0.0, 1.0],
        [-PHI, 0.0, -1.0],
        [-PHI, 0.0, 1.0],
    ]
    .map(|v| scale(v, 1.0 / norm(v)))
    .to_vec();
    let mut triangles = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        let mut midpoints = HashMap::new();
        let mut midpoint = |a: usize, b: usize, vertices: &mut Vec<[f64; 3]>| {
            *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let m = scale(add(vertices[a], vertices[b]), 0.5);
                vertices.push(scale(m, 1.0 / norm(m)));
                vertices.len() - 1
            })
        };
        triangles = triangles
            .iter()
            .flat_map(|&[a, b, c]| {
                let ab = midpoint(a, b, &mut vertices);
                let bc = midpoint(b, c, &mut vertices);
                let ca = midpoint(c, a, &mut vertices);
                [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
            })
            .collect();
    }
    Mesh::new(&format!("icosphere level {level}"), vertices, triangles)
}

fn cube() -> Mesh {
    let vertices: Vec<[f64; 3]> = (0..8)
        .map(|i| [i & 1, (i >> 1) & 1, (i >> 2) & 1].map(|b| if b == 1 { 1.0 } else { -1.0 }))
        .collect();
    let mut triangles = Vec::new();
    for axis in 0..3 {
        for side in 0..2 {
            let corners: Vec<usize> = (0..8).filter(|i| (i >> axis) & 1 == side).collect();
            // The four corners of a face, in order around it.
            let [a, b, c, d] = [corners[0], corners[1], corners[3], corners[2]];
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    Mesh::new("cube", vertices, triangles)
}

/// Two fans of `n` thin triangles around the apexes of a double cone.
fn double_cone(n: usize) -> Mesh {
    let mut vertices = vec![[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]];
    let angle = |i: usize| 2.0 * std::f64::consts::PI * i as f64 / n as f64;
    vertices.extend((0..n).map(|i| [angle(i).cos(), angle(i).sin(), 0.0]));
    let rim = |i: usize| 2 + i % n;
    let triangles = (0..n)
        .flat_map(|i| [[0, rim(i), rim(i + 1)], [1, rim(i + 1), rim(i)]])
        .collect();
    Mesh::new(
        &format!("double cone of {} thin triangles", 2 * n),
        vertices,
        triangles,
    )
}

/// A tetrahedron with one face split around a triangle `ratio` its size, itself split around
/// one `ratio²` its size: triangles of size 1, `ratio` and `ratio²` side by side.
fn nested_tetrahedron(ratio: f64) -> Mesh {
    let mut vertices = vec![
        [1.0, 1.0, 1.0],
        [1.0, -1.0, -1.0],
        [-1.0, 1.0, -1.0],
        [-1.0, -1.0, 1.0],
    ];
    let mut triangles = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2]];
    let mut outer = [1, 2, 3];
    for _ in 0..2 {
        let [a, b, c] = outer.map(|i| vertices[i]);
        let centre = scale(add(add(a, b), c), 1.0 / 3.0);
        let first = vertices.len();
        for v in [a, b, c] {
            vertices.push(add(centre, scale(sub(v, centre), ratio)));
        }
        let inner = [first, first + 1, first + 2];
        for k in 0..3 {
            let (o0, o1) = (outer[k], outer[(k + 1) % 3]);
            let (i0, i1) = (inner[k], inner[(k + 1) % 3]);
            triangles.push([o0, o1, i0]);
            triangles.push([o1, i1, i0]);
        }
        outer = inner;
    }
    triangles.push(outer);
    Mesh::new(
        "tetrahedron with nested tiny triangles",
        vertices,
        triangles,
    )
}

/// One method's answer to one ray over a set of triangles: how many report a hit.
type Count<S> = dyn Fn(&Ray<S>, Interval<S>, &[usize]) -> usize;

/// What a ray was aimed at, from where.
#[derive(Clone, Copy)]
enum Kind {
    /// From inside, at a point on an edge.
    Edge,
    /// From inside, at a vertex.
    Vertex,
    /// From outside, at a point on an edge or at a vertex.
    Outside,
    /// From inside, in a random direction.
    Random,
}

const KINDS: [&str; 4] = ["edge", "vertex", "outside", "random"];

#[derive(Default, Clone, Copy)]
struct Leaks {
    rays: usize,
    /// Per kind of ray.
    leaks: [usize; 4],
    /// Per kind of ray.
    double_reports: [usize; 4],
}

impl Leaks {
    fn add(&mut self, other: &Leaks) {
        self.rays += other.rays;
        for k in 0..4 {
            self.leaks[k] += other.leaks[k];
            self.double_reports[k] += other.double_reports[k];
        }
    }

    fn total_leaks(&self) -> usize {
        self.leaks.iter().sum()
    }
}

fn method_counts<S: Float>(method: &str, triangles: &[Triangle<S>]) -> Box<Count<S>>
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    let tris = triangles.to_vec();
    fn by<S: Float, M: TriangleTest>(tris: Vec<Triangle<S>>) -> Box<Count<S>> {
        Box::new(move |ray, i, subset| {
            subset
                .iter()
                .filter(|&&k| tris[k].any_hit_with::<M>(ray, i))
                .count()
        })
    }
    match method {
        "moller_trumbore" => by::<S, MollerTrumbore>(tris),
        "cramer" => by::<S, Cramer>(tris),
        "projection" => by::<S, Projection>(tris),
        "edge_normal" => {
            let prepared: Vec<PreparedTriangle<S>> =
                tris.into_iter().map(PreparedTriangle::from).collect();
            Box::new(move |ray, i, subset| {
                subset
                    .iter()
                    .filter(|&&k| prepared[k].any_hit(ray, i))
                    .count()
            })
        }
        "watertight" => Box::new(move |ray, i, subset| match WatertightRay::new(ray) {
            Some(prepared) => subset
                .iter()
                .filter(|&&k| prepared.any_hit(&tris[k], i))
                .count(),
            None => 0,
        }),
        _ => unreachable!(),
    }
}

const METHODS: [&str; 5] = [
    "moller_trumbore",
    "cramer",
    "projection",
    "edge_normal",
    "watertight",
];

/// Runs every method on the same rays through `mesh`; returns the tallies in `METHODS` order.
fn shoot<S: Float>(mesh: &Mesh, seed: u64) -> Vec<Leaks>
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    // Meshes at the type's scene scale, so a coarse fixed-point format sees as many steps.
    let unit = S::UNIT;
    let vertices: Vec<Vec3<S>> = mesh.vertices.iter().map(|&v| vec(scale(v, unit))).collect();
    let triangles: Vec<Triangle<S>> = mesh
        .triangles
        .iter()
        .map(|t| Triangle::new(vertices[t[0]], vertices[t[1]], vertices[t[2]]))
        .collect();
    let counters: Vec<_> = METHODS
        .iter()
        .map(|m| method_counts(m, &triangles))
        .collect();
    let edges = mesh.edges();
    let rings = mesh.rings();
    let all: Vec<usize> = (0..triangles.len()).collect();
    let centroid = scale(mesh.centroid(), S::UNIT);
    let mut rng = Rng::new(seed);
    let mut tallies: Vec<Leaks> = METHODS.iter().map(|_| Leaks::default()).collect();
    for _ in 0..RAYS {
        let inside = vec::<S>(add(centroid, rng.in_ball(0.2 * unit)));
        let on_edge = rng.chance(0.6);
        let (aim, candidates): (Vec3<S>, Vec<usize>) = if on_edge {
            let (a, b) = edges[(rng.next_u64() % edges.len() as u64) as usize];
            let lambda = if rng.chance(0.2) {
                S::round(0.5)
            } else {
                S::round(rng.range(0.01, 0.99))
            };
            let p = vertices[a] + (vertices[b] - vertices[a]) * lambda;
            let mut ring = rings[a].clone();
            ring.extend(&rings[b]);
            // The two triangles on the edge are in both rings: count each once.
            ring.sort_unstable();
            ring.dedup();
            (p, ring)
        } else {
            let v = (rng.next_u64() % vertices.len() as u64) as usize;
            (vertices[v], rings[v].clone())
        };
        let beyond = Interval::new(S::ZERO, S::INFINITY);
        let (kind, ray, interval, subset) = match rng.next_u64() % 20 {
            // A random direction may leave through any triangle.
            0 => (
                Kind::Random,
                Ray::new(inside, vec(rng.unit_vector())),
                beyond,
                &all,
            ),
            1..=5 => {
                // From outside, along the line through the centroid: it enters at `aim`, at
                // `t = 1`, and leaves past `t = 1.1` on every mesh here (the chord through the
                // centroid is longer than a tenth of `|out|`): only the entry is in the interval.
                let out = scale(sub(exact(aim), centroid), rng.range(0.5, 3.0));
                let origin = aim + vec(out);
                let entry = Interval::new(S::ZERO, S::round(1.1));
                (
                    Kind::Outside,
                    Ray::new(origin, aim - origin),
                    entry,
                    &candidates,
                )
            }
            // From inside, a convex mesh is left once, at `aim`: only its ring can be hit.
            _ if on_edge => (
                Kind::Edge,
                Ray::new(inside, aim - inside),
                beyond,
                &candidates,
            ),
            _ => (
                Kind::Vertex,
                Ray::new(inside, aim - inside),
                beyond,
                &candidates,
            ),
        };
        for (tally, count) in tallies.iter_mut().zip(&counters) {
            let n = count(&ray, interval, subset);
            tally.rays += 1;
            tally.leaks[kind as usize] += usize::from(n == 0);
            tally.double_reports[kind as usize] += usize::from(n > 1);
        }
    }
    tallies
}

fn leak_table<S: Float>(seed: u64) -> Vec<(String, Leaks)>
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    let meshes = [
        icosphere(0),
        icosphere(1),
        icosphere(2),
        icosphere(3),
        cube(),
        double_cone(1000),
        // Fixed point keeps the nested triangles a few hundred steps across: smaller ones
        // would round to degenerate triangles, which no test reports as hit.
        nested_tetrahedron(if S::FIXED { 0.05 } else { 1e-3 }),
    ];
    let mut totals: Vec<Leaks> = METHODS.iter().map(|_| Leaks::default()).collect();
    for (k, mesh) in meshes.iter().enumerate() {
        let tallies = shoot::<S>(mesh, seed + k as u64);
        for (method, (total, t)) in METHODS.iter().zip(totals.iter_mut().zip(&tallies)) {
            println!(
                "{} {:<40} {:<16} rays {:>7}  leaks {:>6}",
                S::NAME,
                mesh.name,
                method,
                t.rays,
                t.total_leaks(),
            );
            total.add(t);
        }
    }
    METHODS.iter().map(|m| m.to_string()).zip(totals).collect()
}

fn check_table<S: Float>(seed: u64)
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    let table = leak_table::<S>(seed);
    for (method, t) in &table {
        let by_kind: Vec<String> = (0..4)
            .map(|k| format!("{} {}/{}", KINDS[k], t.leaks[k], t.double_reports[k]))
            .collect();
        println!(
            "{} total {:<16} rays {:>8}  leaks {:>6} ({:.3}%)  leaks/double reports by ray: {}",
            S::NAME,
            method,
            t.rays,
            t.total_leaks(),
            100.0 * t.total_leaks() as f64 / t.rays as f64,
            by_kind.join(", ")
        );
        assert!(t.rays >= 1_000_000);
    }
    let leaks = |name: &str| {
        table
            .iter()
            .find(|(m, _)| m == name)
            .unwrap()
            .1
            .total_leaks()
    };
    assert_eq!(leaks("watertight"), 0, "the watertight test leaked");
    let watertight = &table.iter().find(|(m, _)| m == "watertight").unwrap().1;
    assert_eq!(
        watertight.double_reports, [0; 4],
        "the watertight test reported a crossing twice"
    );
    if S::FIXED {
        // Exact integer edge functions: the numerator tests are watertight by construction.
        assert_eq!(leaks("cramer"), 0, "the fixed-point Cramer test leaked");
        assert_eq!(
            leaks("moller_trumbore"),
            0,
            "the fixed-point Möller–Trumbore test leaked"
        );
    } else {
        // The test must be able to fail: the plain float tests leak on these rays.
        let leaky = table.iter().filter(|(_, t)| t.total_leaks() > 0).count();
        assert!(leaky > 0, "no method leaked: the rays are too easy");
    }
}

#[test]
fn leaks_f32() {
    check_table::<f32>(71);
}

#[test]
fn leaks_f64() {
    check_table::<f64>(81);
}

#[test]
fn leaks_q16() {
    check_table::<isect::fixed_point::Q16>(91);
}

#[test]
fn leaks_q24() {
    check_table::<isect::fixed_point::Q24>(101);
}
