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

use common::meshes::*;
use common::*;
use isect::triangle::{
    Cramer, MollerTrumbore, PreparedTriangle, Projection, Triangle, Watertight, WatertightRay,
};
use isect::{Interval, Measured, Ray, Vec3};

/// Rays per mesh and type: 7 meshes make 1,050,000 per method and type.
const RAYS: usize = 150_000;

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

/// Every triangle test's counter of hits over a subset of `triangles`, with its name
/// ([`Measured::NAME`]). One implementation per type, so that each test's name and kernel
/// come from the same type.
trait Counters: Float {
    /// The names of the tests the checks single out.
    const WATERTIGHT: &'static str;
    const CRAMER: &'static str;
    const MOLLER_TRUMBORE: &'static str;
    fn counters(triangles: &[Triangle<Self>]) -> Vec<(&'static str, Box<Count<Self>>)>;
}

/// A counter from a kernel's any-hit answers.
fn by<S: Float, K: TriangleKernel<S>>(tris: Vec<Triangle<S>>) -> (&'static str, Box<Count<S>>) {
    let count = move |ray: &Ray<S>, i: Interval<S>, subset: &[usize]| {
        subset
            .iter()
            .filter(|&&k| K::answer(&tris[k], ray, i).1)
            .count()
    };
    (K::NAME, Box::new(count))
}

macro_rules! counters {
    ($($t:ty),*) => {$(
        impl Counters for $t {
            const WATERTIGHT: &'static str = <Watertight as Measured<$t>>::NAME;
            const CRAMER: &'static str = <Cramer as Measured<$t>>::NAME;
            const MOLLER_TRUMBORE: &'static str = <MollerTrumbore as Measured<$t>>::NAME;
            fn counters(triangles: &[Triangle<$t>]) -> Vec<(&'static str, Box<Count<$t>>)> {
                let tris = triangles.to_vec();
                let watertight = tris.clone();
                vec![
                    by::<$t, MollerTrumbore>(tris.clone()),
                    by::<$t, Cramer>(tris.clone()),
                    by::<$t, Projection>(tris.clone()),
                    by::<$t, PreparedTriangle<$t>>(tris),
                    // The watertight test as meshes run it: one prepared ray for all.
                    (
                        <Watertight as Measured<$t>>::NAME,
                        Box::new(move |ray, i, subset| match WatertightRay::try_new(ray) {
                            Ok(prepared) => subset
                                .iter()
                                .filter(|&&k| prepared.any_hit(&watertight[k], i))
                                .count(),
                            Err(_) => 0,
                        }),
                    ),
                ]
            }
        }
    )*};
}

counters!(f32, f64, isect::fixed_point::Q16, isect::fixed_point::Q24);

/// What an aimed ray is aimed at: a point on the edge `a–b`, interpolated in the tested type,
/// or the vertex `v`.
enum Target<S> {
    Edge(Vec3<S>, usize, usize),
    Vertex(usize),
}

/// An edge point (six times in ten; its middle one time in five) or a vertex, at random.
fn aim_target<S: Float>(
    rng: &mut Rng,
    edges: &[(usize, usize)],
    vertices: &[Vec3<S>],
) -> Target<S> {
    if rng.chance(0.6) {
        let (a, b) = edges[(rng.next_u64() % edges.len() as u64) as usize];
        let lambda = if rng.chance(0.2) {
            S::round(0.5)
        } else {
            S::round(rng.range(0.01, 0.99))
        };
        Target::Edge(vertices[a] + (vertices[b] - vertices[a]) * lambda, a, b)
    } else {
        Target::Vertex((rng.next_u64() % vertices.len() as u64) as usize)
    }
}

/// Runs every method on the same rays through `mesh`; returns the tallies in
/// [`Counters::counters`]' order, with the names.
fn shoot<S: Counters>(mesh: &Mesh, seed: u64) -> Vec<(&'static str, Leaks)> {
    // Meshes at the type's scene scale, so a coarse fixed-point format sees as many steps.
    let unit = S::UNIT;
    let vertices: Vec<Vec3<S>> = mesh.vertices.iter().map(|&v| vec(scale(v, unit))).collect();
    let triangles: Vec<Triangle<S>> = mesh
        .triangles
        .iter()
        .map(|t| Triangle::new(vertices[t[0]], vertices[t[1]], vertices[t[2]]))
        .collect();
    let counters = S::counters(&triangles);
    let edges = mesh.edges();
    let rings = mesh.rings();
    let all: Vec<usize> = (0..triangles.len()).collect();
    let centroid = scale(mesh.centroid(), S::UNIT);
    let mut rng = Rng::new(seed);
    let mut tallies: Vec<Leaks> = counters.iter().map(|_| Leaks::default()).collect();
    for _ in 0..RAYS {
        let inside = vec::<S>(add(centroid, rng.in_ball(0.2 * unit)));
        let target = aim_target(&mut rng, &edges, &vertices);
        let on_edge = matches!(target, Target::Edge(..));
        let (aim, candidates): (Vec3<S>, Vec<usize>) = match target {
            Target::Edge(p, a, b) => {
                let mut ring = rings[a].clone();
                ring.extend(&rings[b]);
                // The two triangles on the edge are in both rings: count each once.
                ring.sort_unstable();
                ring.dedup();
                (p, ring)
            }
            Target::Vertex(v) => (vertices[v], rings[v].clone()),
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
        for (tally, (_, count)) in tallies.iter_mut().zip(&counters) {
            let n = count(&ray, interval, subset);
            tally.rays += 1;
            tally.leaks[kind as usize] += usize::from(n == 0);
            tally.double_reports[kind as usize] += usize::from(n > 1);
        }
    }
    counters
        .iter()
        .map(|(name, _)| *name)
        .zip(tallies)
        .collect()
}

fn leak_table<S: Counters>(seed: u64) -> Vec<(String, Leaks)> {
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
    let mut totals: Vec<(String, Leaks)> = Vec::new();
    for (k, mesh) in meshes.iter().enumerate() {
        let tallies = shoot::<S>(mesh, seed + k as u64);
        if totals.is_empty() {
            totals = tallies
                .iter()
                .map(|(name, _)| (name.to_string(), Leaks::default()))
                .collect();
        }
        for ((method, t), (_, total)) in tallies.iter().zip(totals.iter_mut()) {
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
    totals
}

fn check_table<S: Counters>(seed: u64) {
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
    assert_eq!(leaks(S::WATERTIGHT), 0, "the watertight test leaked");
    let watertight = &table.iter().find(|(m, _)| m == S::WATERTIGHT).unwrap().1;
    assert_eq!(
        watertight.double_reports, [0; 4],
        "the watertight test reported a crossing twice"
    );
    if S::FIXED {
        // Exact integer edge functions: the numerator tests are watertight by construction.
        assert_eq!(leaks(S::CRAMER), 0, "the fixed-point Cramer test leaked");
        assert_eq!(
            leaks(S::MOLLER_TRUMBORE),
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

/// Rays through fans of four triangles around a vertex, one of them a sliver whose angle at
/// the vertex is `10⁻⁴` down to a tenth of the type's `ε`, aimed at the vertex from a random
/// slant, within a random distance `r` of it and within `4ε·r` of the sliver's spokes.
/// Every ray crosses the fan once: it must be taken by an odd number of triangles (more than
/// one only where rounding folds the sliver over its neighbour). Before the watertight test
/// fell back to an exact cross product for a sliver whose rounded one is zero, 29 of these
/// `f32` rays and 22 of the `f64` ones passed through a hole.
fn sliver_fans<S: Float>(seed: u64) {
    let mut rng = Rng::new(seed);
    let (mut holes, mut folds) = (0, 0);
    const FANS: usize = 1_000_000;
    let thinnest = S::EPSILON.log10() - 1.0;
    for _ in 0..FANS {
        let v = rng.in_ball(1.0);
        let angle = rng.range(0.0, std::f64::consts::TAU);
        let spoke = |a: f64, length: f64| {
            add(
                v,
                scale([(angle + a).cos(), (angle + a).sin(), 0.0], length),
            )
        };
        let sliver = 10f64.powf(rng.range(thinnest, -4.0));
        let rim = [
            spoke(0.0, rng.range(0.5, 2.0)),
            spoke(sliver, rng.range(0.5, 2.0)),
            spoke(2.0, rng.range(0.5, 2.0)),
            spoke(4.0, rng.range(0.5, 2.0)),
        ]
        .map(vec::<S>);
        let centre = vec::<S>(v);
        let fan: [Triangle<S>; 4] =
            std::array::from_fn(|k| Triangle::new(centre, rim[k], rim[(k + 1) % 4]));
        let r = 10f64.powf(rng.range(-7.0, -1.0));
        let along = [angle.cos(), angle.sin(), 0.0];
        let across = [-angle.sin(), angle.cos(), 0.0];
        let target = add(
            add(v, scale(along, rng.range(-1.0, 1.0) * r)),
            scale(across, rng.range(-4.0, 4.0) * r * S::EPSILON),
        );
        let d = [rng.range(-0.3, 0.3), rng.range(-0.3, 0.3), -1.0];
        let ray = Ray::new(vec::<S>(sub(target, d)), vec::<S>(d));
        let Some(prepared) = WatertightRay::try_new(&ray).ok() else {
            continue;
        };
        let claims = fan
            .iter()
            .filter(|tri| prepared.any_hit(tri, Interval::new(S::ZERO, S::INFINITY)))
            .count();
        holes += usize::from(claims % 2 == 0);
        folds += usize::from(claims > 1);
    }
    println!(
        "{}: {FANS} rays through sliver fans: {holes} with an even number of claims, {folds} taken by three triangles",
        S::NAME
    );
    assert_eq!(
        holes,
        0,
        "{}: a ray crossed a fan an even number of times",
        S::NAME
    );
}

#[test]
fn sliver_fans_f32() {
    sliver_fans::<f32>(111);
}

#[test]
fn sliver_fans_f64() {
    sliver_fans::<f64>(121);
}

/// The same kinds of rays through a BVH over each whole mesh, the leak test's seven and a cube
/// of 101,568 grid triangles: every ray crosses once (from inside; from outside, on an interval
/// that ends before it leaves), so `Bvh::hit_count` must be exactly one.
fn through_bvh<S: Float>(seed: u64) {
    use isect::bvh::{Bvh, Node};
    let meshes = [
        icosphere(0),
        icosphere(1),
        icosphere(2),
        icosphere(3),
        cube(),
        double_cone(1000),
        nested_tetrahedron(if S::FIXED { 0.05 } else { 1e-3 }),
        grid_cube(92),
    ];
    let per_mesh = 1_000_000 / meshes.len() + 1;
    let mut rng = Rng::new(seed);
    let (mut rays, mut leaks, mut doubles) = (0usize, 0usize, 0usize);
    for mesh in &meshes {
        let unit = S::UNIT;
        let vertices: Vec<Vec3<S>> = mesh.vertices.iter().map(|&v| vec(scale(v, unit))).collect();
        let indices: Vec<[u16; 3]> = mesh.triangles.iter().map(|t| t.map(|i| i as u16)).collect();
        let plain = isect::scene::Mesh::try_new(&vertices, &indices).unwrap();
        let mut nodes = vec![Node::EMPTY; Bvh::<S>::nodes_needed(indices.len())];
        let mut order = vec![0u32; indices.len()];
        let bvh = Bvh::build(plain, &mut nodes, &mut order).unwrap();
        let edges = mesh.edges();
        let centroid = scale(mesh.centroid(), unit);
        let (mut mesh_leaks, mut mesh_doubles) = (0, 0);
        for _ in 0..per_mesh {
            let inside = vec::<S>(add(centroid, rng.in_ball(0.2 * unit)));
            let aim = match aim_target(&mut rng, &edges, &vertices) {
                Target::Edge(p, ..) => p,
                Target::Vertex(v) => vertices[v],
            };
            let (ray, interval) = if rng.chance(0.25) {
                let out = scale(sub(exact(aim), centroid), rng.range(0.5, 3.0));
                let origin = aim + vec(out);
                (
                    Ray::new(origin, aim - origin),
                    Interval::new(S::ZERO, S::round(1.1)),
                )
            } else {
                (
                    Ray::new(inside, aim - inside),
                    Interval::new(S::ZERO, S::INFINITY),
                )
            };
            let n = bvh.hit_count(&ray, interval);
            rays += 1;
            mesh_leaks += usize::from(n == 0);
            mesh_doubles += usize::from(n > 1);
        }
        println!(
            "{} {:<40} through its BVH: rays {per_mesh:>7}  leaks {mesh_leaks}  double reports {mesh_doubles}",
            S::NAME,
            mesh.name
        );
        leaks += mesh_leaks;
        doubles += mesh_doubles;
    }
    assert!(rays >= 1_000_000);
    assert_eq!(
        (leaks, doubles),
        (0, 0),
        "{}: leaks and double reports through the BVH",
        S::NAME
    );
}

#[test]
fn through_bvh_f32() {
    through_bvh::<f32>(231);
}

#[test]
fn through_bvh_f64() {
    through_bvh::<f64>(241);
}

#[test]
fn through_bvh_q16() {
    through_bvh::<isect::fixed_point::Q16>(251);
}
