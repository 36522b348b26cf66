//! Scenes: the scene's answer against a brute-force loop over its objects (with the crate's own
//! kernels, exactly, and with the oracle, outside the boundary band), index correctness,
//! interval semantics, and the degenerate scenes.

mod common;

use common::*;
use isect::bilinear::BilinearPatch;
use isect::bvh::{Node, SceneBvh};
use isect::capsule::Capsule;
use isect::cone::Cone;
use isect::cuboid::Cuboid;
use isect::cylinder::Cylinder;
use isect::disc::Disc;
use isect::oriented_box::OrientedBox;
use isect::reference::{
    Outcome, Query, ray_bilinear, ray_capsule, ray_cone, ray_cuboid, ray_cylinder, ray_disc,
    ray_oriented_box, ray_plane, ray_sphere, ray_triangle,
};
use isect::scene::{Mesh, Object, Scene};
use isect::triangle::{PreparedTriangle, Triangle};
use isect::{Axis, Hit, Interval, Plane, Ray, Shape, Sphere, Vec3};

const SCENES: usize = 400;
const RAYS_PER_SCENE: usize = 250;

/// A small closed mesh: an octahedron of radius `r` around `c`.
fn octahedron(c: [f64; 3], r: f64) -> (Vec<[f64; 3]>, Vec<[u16; 3]>) {
    let mut v = Vec::new();
    for axis in 0..3 {
        for sign in [1.0, -1.0] {
            let mut p = c;
            p[axis] += sign * r;
            v.push(p);
        }
    }
    let mut faces = Vec::new();
    for x in [0u16, 1] {
        for y in [2u16, 3] {
            for z in [4u16, 5] {
                let [a, b, d] = [x, y, z].map(|i| v[usize::from(i)]);
                // Counter-clockwise seen from outside: the normal points away from the centre.
                let outward = dot(cross(sub(b, a), sub(d, a)), sub(a, c)) > 0.0;
                faces.push(if outward { [x, y, z] } else { [x, z, y] });
            }
        }
    }
    (v, faces)
}

/// The objects of one random scene, with the storage its meshes borrow.
struct Built<S: Float> {
    vertices: Vec<Vec<Vec3<S>>>,
    indices: Vec<Vec<[u16; 3]>>,
    kinds: Vec<u64>,
    plain: Vec<Object<'static, S>>,
    /// The triangle each prepared triangle was made from, for the oracle.
    sources: Vec<Triangle<S>>,
    /// The prepared triangles the objects borrow.
    prepared: Vec<PreparedTriangle<S>>,
    /// The oriented boxes the objects borrow.
    boxes: Vec<OrientedBox<S>>,
    cones: Vec<Cone<S>>,
    patches: Vec<BilinearPatch<S>>,
}

fn random_scene<S: Float>(rng: &mut Rng) -> Built<S>
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    let n = 1 + (rng.next_u64() % 12) as usize;
    let mut built = Built {
        vertices: Vec::new(),
        indices: Vec::new(),
        kinds: Vec::new(),
        plain: Vec::new(),
        sources: Vec::new(),
        prepared: Vec::new(),
        boxes: Vec::new(),
        cones: Vec::new(),
        patches: Vec::new(),
    };
    for _ in 0..n {
        let kind = rng.next_u64() % 12;
        let c = rng.in_cube(10.0);
        let object = match kind {
            0 => Object::Sphere(Sphere::new(vec(c), S::round(rng.range(0.3, 3.0)))),
            1 => {
                let normal = rng.unit_vector();
                Object::Plane(Plane::new(vec(normal), S::round(-dot(normal, c) - 12.0)))
            }
            2 | 3 => {
                let [a, b, d] = [0; 3].map(|_| vec(add(c, rng.in_ball(3.0))));
                let tri = Triangle::new(a, b, d);
                if kind == 2 {
                    Object::Triangle(tri)
                } else {
                    built.sources.push(tri);
                    built.prepared.push(tri.into());
                    // A placeholder: prepared triangles are borrowed once the storage stops moving.
                    Object::Triangle(tri)
                }
            }
            5 => {
                let half = [0; 3].map(|_| rng.range(0.1, 2.0));
                Object::Cuboid(Cuboid::new(vec(sub(c, half)), vec(add(c, half))))
            }
            6 => Object::Disc(Disc::new(
                vec(c),
                vec(rng.unit_vector()),
                S::round(rng.range(0.3, 3.0)),
            )),
            7 => Object::Cylinder(Cylinder::new(
                vec(c),
                Axis::ALL[(rng.next_u64() % 3) as usize],
                S::round(rng.range(0.1, 2.0)),
                S::round(rng.range(0.3, 3.0)),
            )),
            8 => Object::Capsule(Capsule::new(
                vec(c),
                Axis::ALL[(rng.next_u64() % 3) as usize],
                S::round(rng.range(0.1, 2.0)),
                S::round(rng.range(0.3, 3.0)),
            )),
            10 => {
                built.cones.push(Cone::new(
                    vec(c),
                    Axis::ALL[(rng.next_u64() % 3) as usize],
                    S::round(rng.range(0.1, 2.0)),
                    S::round(rng.range(0.3, 3.0)),
                ));
                // A placeholder: cones are borrowed (as `Object::Custom`) once the storage
                // stops moving.
                Object::Sphere(Sphere::new(vec(c), S::ZERO))
            }
            11 => {
                let corner = |rng: &mut Rng| vec(add(c, rng.in_cube(2.0)));
                let [p00, p10, p01, p11] = [0; 4].map(|_| corner(rng));
                built.patches.push(BilinearPatch::new(p00, p10, p01, p11));
                // A placeholder: patches are borrowed (as `Object::Custom`) once the storage
                // stops moving.
                Object::Sphere(Sphere::new(vec(c), S::ZERO))
            }
            9 => {
                let half = [0; 3].map(|_| rng.range(0.1, 2.0));
                let quarter = rng.chance(0.2);
                let axes = rotation(rng, quarter).map(vec);
                built.boxes.push(OrientedBox::new(vec(c), axes, vec(half)));
                // A placeholder: oriented boxes are borrowed once the storage stops moving.
                Object::Sphere(Sphere::new(vec(c), S::ZERO))
            }
            _ => {
                let (v, f) = octahedron(c, rng.range(0.5, 3.0));
                built.vertices.push(v.into_iter().map(vec).collect());
                built.indices.push(f);
                // A placeholder: meshes are made once the storage stops moving.
                Object::Sphere(Sphere::new(vec(c), S::ZERO))
            }
        };
        built.kinds.push(kind);
        built.plain.push(object);
    }
    built
}

impl<S: Float> Built<S>
where
    BilinearPatch<S>: Shape<S>,
{
    /// The objects, meshes included, borrowing this storage.
    fn objects(&self) -> Vec<Object<'_, S>> {
        let mut meshes = self.vertices.iter().zip(&self.indices);
        let mut prepared = self.prepared.iter();
        let mut boxes = self.boxes.iter();
        let mut cones = self.cones.iter();
        let mut patches = self.patches.iter();
        self.kinds
            .iter()
            .zip(&self.plain)
            .enumerate()
            .map(|(k, (&kind, object))| match (kind, object) {
                (3, _) => Object::PreparedTriangle(prepared.next().unwrap()),
                (9, _) => Object::OrientedBox(boxes.next().unwrap()),
                (10, _) => Object::Custom(cones.next().unwrap()),
                (11, _) => Object::Custom(patches.next().unwrap()),
                (4, _) => {
                    let (v, f) = meshes.next().unwrap();
                    Object::Mesh(Mesh::try_new(v, f).unwrap())
                }
                // Every other sphere as a shape of the user's own.
                (_, Object::Sphere(s)) if k % 2 == 0 => Object::Custom(s),
                _ => *object,
            })
            .collect()
    }
}

/// The crate's own answer per object: the closest hit and, for a mesh, its triangle.
fn per_object<S: Float>(
    o: &Object<'_, S>,
    ray: &Ray<S>,
    i: Interval<S>,
) -> Option<(Hit<S>, Option<usize>)> {
    match o {
        Object::Sphere(s) => s.closest_hit(ray, i).map(|h| (h, None)),
        Object::Plane(p) => p.closest_hit(ray, i).map(|h| (h, None)),
        Object::Cuboid(c) => c.closest_hit(ray, i).map(|h| (h, None)),
        Object::Disc(d) => d.closest_hit(ray, i).map(|h| (h, None)),
        Object::Cylinder(c) => c.closest_hit(ray, i).map(|h| (h, None)),
        Object::Capsule(c) => c.closest_hit(ray, i).map(|h| (h, None)),
        Object::OrientedBox(b) => b.closest_hit(ray, i).map(|h| (h, None)),
        Object::Triangle(t) => t.closest_hit(ray, i).map(|h| (h, None)),
        Object::PreparedTriangle(t) => t.closest_hit(ray, i).map(|h| (h, None)),
        Object::Mesh(m) => m.closest_hit_indexed(ray, i).map(|(h, k)| (h, Some(k))),
        Object::Implicit(f) => f.closest_hit(ray, i).map(|h| (h, None)),
        Object::Custom(c) => c.closest_hit(ray, i).map(|h| (h, None)),
        _ => unreachable!("a kind of object this test does not know"),
    }
}

/// The oracle's answer on an object (per triangle for a mesh); `source` is the triangle a
/// prepared triangle was made from.
fn reference<S: Float>(o: &Object<'_, S>, source: Option<Triangle<S>>, q: &Query) -> Vec<Outcome> {
    let tri = |t: Triangle<S>| {
        ray_triangle(
            q,
            [t.v0, t.v1, t.v2].map(exact),
            isect::triangle::Culling::Off,
        )
    };
    match o {
        Object::Sphere(s) => {
            vec![ray_sphere(q, exact(s.center), s.radius.into())]
        }
        Object::Plane(p) => {
            vec![ray_plane(q, exact(p.normal), p.offset.into())]
        }
        Object::Cuboid(c) => {
            vec![ray_cuboid(q, exact(c.min), exact(c.max))]
        }
        Object::Disc(d) => {
            vec![ray_disc(
                q,
                exact(d.center),
                exact(d.normal),
                d.radius.into(),
            )]
        }
        Object::Cylinder(c) => {
            vec![ray_cylinder(
                q,
                exact(c.center),
                c.axis as usize,
                c.half_height.into(),
                c.radius.into(),
            )]
        }
        Object::Capsule(c) => {
            vec![ray_capsule(
                q,
                exact(c.center),
                c.axis as usize,
                c.half_length.into(),
                c.radius.into(),
            )]
        }
        Object::OrientedBox(b) => {
            let axes = b.axes.map(exact);
            vec![ray_oriented_box(
                q,
                exact(b.center),
                axes,
                exact(b.half_extents),
            )]
        }
        Object::Triangle(t) => vec![tri(*t)],
        Object::PreparedTriangle(_) => vec![tri(source.expect("a prepared triangle has a source"))],
        Object::Mesh(m) => (0..m.len()).map(|k| tri(m.triangle(k).unwrap())).collect(),
        _ => unreachable!("random scenes hold no implicit or custom surfaces"),
    }
}

fn random_scenes<S: Float>(seed: u64, band: f64)
where
    PreparedTriangle<S>: From<Triangle<S>>,
    BilinearPatch<S>: Shape<S>,
{
    let mut rng = Rng::new(seed);
    let (mut checked, mut ambiguous, mut hits, mut tests_run, mut tests_cut) = (0, 0, 0, 0, 0);
    let (mut shadow_tests, mut objects_seen) = (0, 0);
    for _ in 0..SCENES {
        let built = random_scene::<S>(&mut rng);
        let objects = built.objects();
        let scene = Scene::new(&objects);
        let mut nodes = vec![Node::EMPTY; SceneBvh::<S>::nodes_needed(objects.len())];
        let mut order = vec![0u32; objects.len()];
        let bvh = SceneBvh::build(scene, &mut nodes, &mut order).unwrap();
        for _ in 0..RAYS_PER_SCENE {
            let origin = rng.in_cube(20.0);
            let target = rng.in_cube(10.0);
            let ray = Ray::new(vec(origin), vec(sub(target, origin)));
            let interval = if rng.chance(0.7) {
                Interval::FORWARD
            } else {
                Interval::new(S::round(0.2), S::round(rng.range(0.3, 2.0)))
            };
            let got = scene.closest_hit(&ray, interval);
            assert_eq!(scene.any_hit(&ray, interval), got.is_some());
            assert_eq!(bvh.closest_hit(&ray, interval), got, "the scene's BVH");
            assert_eq!(
                bvh.any_hit(&ray, interval),
                got.is_some(),
                "the scene's BVH"
            );
            // any_hit stops at the first object hit: how many it tested.
            let first = objects
                .iter()
                .position(|o| per_object(o, &ray, interval).is_some());
            shadow_tests += first.map_or(objects.len(), |k| k + 1);
            objects_seen += objects.len();

            // Exactly the brute-force minimum over the crate's own per-object answers, with
            // the first object winning a tie.
            let mut best: Option<(Hit<S>, usize, Option<usize>)> = None;
            for (k, o) in objects.iter().enumerate() {
                if let Some((h, tri)) = per_object(o, &ray, interval) {
                    tests_cut += usize::from(best.is_some_and(|(b, _, _)| h.t >= b.t));
                    if best.is_none_or(|(b, _, _)| h.t < b.t) {
                        best = Some((h, k, tri));
                    }
                }
            }
            tests_run += objects.len();
            let expected = best;
            assert_eq!(got.map(|g| (g.hit, g.object, g.triangle)), expected);

            // The same answer as the oracle, where the oracle is unambiguous.
            let q = Case { ray, interval }.query();
            let speed = norm(q.direction);
            let mut ts: Vec<(f64, usize, f64)> = Vec::new();
            let mut unclear = false;
            let mut sources = built.sources.iter();
            let mut cones = built.cones.iter();
            let mut patches = built.patches.iter();
            for (k, o) in objects.iter().enumerate() {
                let source =
                    matches!(o, Object::PreparedTriangle(_)).then(|| *sources.next().unwrap());
                // A custom object is the sphere it was made from, a cone or a patch.
                let outcomes = if built.kinds[k] == 10 {
                    let c = cones.next().unwrap();
                    let (center, axis) = (exact(c.center), c.axis as usize);
                    let (h, r) = (c.half_height.into(), c.radius.into());
                    vec![ray_cone(&q, center, axis, h, r)]
                } else if built.kinds[k] == 11 {
                    let p = patches.next().unwrap();
                    vec![ray_bilinear(&q, [p.p00, p.p10, p.p01, p.p11].map(exact))]
                } else if matches!(o, Object::Custom(_)) {
                    reference(&built.plain[k], source, &q)
                } else {
                    reference(o, source, &q)
                };
                for out in outcomes {
                    unclear |= out.margin.is_nan() || out.margin < band;
                    if let Some(hit) = out.hit {
                        // A kernel's `t` errs by its bound times `L / (|D|·cos θ)`, and the
                        // margin is at most the cosine of a flat surface's incidence.
                        let conditioned = out.scale / (speed * out.margin);
                        ts.push((hit.t, k, hit.t.abs().max(1.0).max(conditioned)));
                    }
                }
            }
            ts.sort_by(|a, b| a.0.total_cmp(&b.0));
            // Two objects closer in t than the type can tell apart: either may be reported.
            let close = 1e4 * S::EPSILON * ts.first().map_or(1.0, |t| t.2);
            let tie = ts.len() > 1 && ts[1].0 - ts[0].0 <= close && ts[1].1 != ts[0].1;
            if unclear || tie {
                ambiguous += 1;
                continue;
            }
            checked += 1;
            match (got, ts.first()) {
                (None, None) => {}
                (Some(g), Some(&(t, k, _))) => {
                    hits += 1;
                    assert_eq!(g.object, k, "closest object");
                    // The kernels' accuracy is measured by their own differential tests; here
                    // t only has to name the same surface.
                    let t_got: f64 = g.hit.t.into();
                    assert!((t_got - t).abs() <= close, "t {t_got} against {t}");
                }
                (g, r) => panic!("scene says {g:?}, oracle says {r:?}"),
            }
        }
    }
    let rays = SCENES * RAYS_PER_SCENE;
    println!(
        "{}: {rays} rays over {SCENES} scenes; {checked} checked against the oracle ({hits} hits), {ambiguous} within a boundary band or a near tie; closest_hit: {tests_run} object tests, of which {tests_cut} hit something but were cut by the shrunk interval; any_hit: {shadow_tests} object tests of {objects_seen}",
        S::NAME
    );
    assert!(checked > rays / 2 && hits > rays / 20);
}

#[test]
fn random_scenes_f32() {
    random_scenes::<f32>(111, 16.0 * f32::EPSILON as f64);
}

#[test]
fn random_scenes_f64() {
    random_scenes::<f64>(112, 16.0 * f64::EPSILON);
}

fn ball(z: f32) -> Object<'static, f32> {
    Object::Sphere(Sphere::new(Vec3::new(0.0, 0.0, z), 1.0))
}

#[test]
fn every_shape_hit_picks_the_nearest_and_ties_go_to_the_first() {
    static VERTICES: [Vec3<f32>; 3] = [
        Vec3::new(-1.0, -1.0, -12.0),
        Vec3::new(1.0, -1.0, -12.0),
        Vec3::new(0.0, 1.0, -12.0),
    ];
    static FACES: [[u16; 3]; 1] = [[0, 1, 2]];
    let mesh = Mesh::try_new(&VERTICES, &FACES).unwrap();
    let tri = Triangle::new(
        Vec3::new(-1.0, -1.0, -8.0),
        Vec3::new(1.0, -1.0, -8.0),
        Vec3::new(0.0, 1.0, -8.0),
    );
    let prepared = PreparedTriangle::from(tri);
    let objects = [
        Object::Mesh(mesh),
        ball(-20.0),
        Object::Triangle(tri),
        Object::PreparedTriangle(&prepared),
        Object::Plane(Plane::new(Vec3::new(0.0, 0.0, 1.0), 30.0)),
        ball(-5.0),
    ];
    let scene = Scene::new(&objects);
    let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
    let hit = scene.closest_hit(&ray, Interval::FORWARD).unwrap();
    assert_eq!((hit.object, hit.hit.t, hit.triangle), (5, 4.0, None));
    // Beyond the nearest ball: the triangle and the prepared triangle tie at t = 8, the first wins.
    let hit = scene.closest_hit(&ray, Interval::new(6.1, 100.0)).unwrap();
    assert_eq!((hit.object, hit.hit.t), (2, 8.0));
    // The mesh's triangle index, and a hit exactly at the interval's end.
    let hit = scene.closest_hit(&ray, Interval::new(9.0, 12.0)).unwrap();
    assert_eq!((hit.object, hit.hit.t, hit.triangle), (0, 12.0, Some(0)));
    assert!(scene.closest_hit(&ray, Interval::new(9.0, 11.9)).is_none());
    assert!(scene.any_hit(&ray, Interval::new(25.0, 30.0)));
    assert!(!scene.any_hit(&ray, Interval::new(30.5, 100.0)));
}

#[test]
fn an_empty_scene_hits_nothing() {
    let scene: Scene<'_, f32> = Scene::new(&[]);
    let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
    assert!(scene.closest_hit(&ray, Interval::FORWARD).is_none());
    assert!(!scene.any_hit(&ray, Interval::FORWARD));
}

#[test]
fn mesh_triangle_indices_name_the_triangle_that_was_hit() {
    let (v, f) = octahedron([0.0, 0.0, 0.0], 2.0);
    let vertices: Vec<Vec3<f64>> = v.into_iter().map(vec).collect();
    let mesh = Mesh::try_new(&vertices, &f).unwrap();
    let mut rng = Rng::new(5);
    let mut hits = 0;
    for _ in 0..10_000 {
        let origin = vec::<f64>(rng.in_ball(0.5));
        let ray = Ray::new(origin, vec(rng.unit_vector()));
        let (hit, k) = mesh
            .closest_hit_indexed(&ray, Interval::FORWARD)
            .expect("closed mesh, origin inside");
        let alone = mesh.triangle(k).unwrap();
        assert_eq!(
            isect::triangle::WatertightRay::try_new(&ray)
                .ok()
                .unwrap()
                .closest_hit(&alone, Interval::FORWARD),
            Some(hit)
        );
        assert!(!hit.front_face, "leaving the mesh from inside");
        hits += 1;
    }
    assert_eq!(hits, 10_000);
}

#[test]
fn sizes_per_object_kind() {
    use std::mem::size_of;
    println!(
        "host sizes (bytes): Object<f32> {}, Sphere {}, Plane {}, Triangle {}, PreparedTriangle {}, Mesh {}; per mesh triangle 6 + 12 per vertex",
        size_of::<Object<'_, f32>>(),
        size_of::<Sphere<f32>>(),
        size_of::<Plane<f32>>(),
        size_of::<Triangle<f32>>(),
        size_of::<PreparedTriangle<f32>>(),
        size_of::<Mesh<'_, f32>>()
    );
    assert_eq!(size_of::<Sphere<f32>>(), 16);
    assert_eq!(size_of::<Plane<f32>>(), 16);
    assert!(size_of::<Object<'_, f32>>() <= 48);
}

/// A thin implicit shell in front of a plane: the scene's closest hit is the nearest over its
/// objects. (The plane, tested first, shrinks the interval; with a sample grid spread over the
/// interval, the shell's thin sign change was lost on the shrunk one, 428 times in 2,000 rays.)
#[test]
fn an_implicit_surface_behind_the_first_hit_is_still_found() {
    use isect::implicit::{Implicit, Search};
    fn shell(p: Vec3<f64>) -> f64 {
        // Between radii 1 and 1.01, thinner than a step of 20/800.
        let r = p.length();
        (r - 1.0) * (r - 1.01)
    }
    let objects = [
        Object::Plane(Plane::new(Vec3::new(0.0, 0.0, 1.0), 5.0)),
        Object::Implicit(Implicit::new(
            shell,
            Search {
                reach: 20.0,
                steps: 800,
                refinements: 80,
            },
            1e-6,
        )),
    ];
    let scene = Scene::new(&objects);
    let mut rng = Rng::new(404);
    let (mut shell_hits, mut checked) = (0, 0);
    for _ in 0..2000 {
        let origin = Vec3::new(rng.range(-0.5, 0.5), rng.range(-0.5, 0.5), 2.0);
        let ray = Ray::new(origin, Vec3::new(0.0, 0.0, -1.0));
        let each: Vec<Option<Hit<f64>>> = objects
            .iter()
            .map(|o| match o {
                Object::Plane(p) => p.closest_hit(&ray, Interval::FORWARD),
                Object::Implicit(f) => f.closest_hit(&ray, Interval::FORWARD),
                _ => None,
            })
            .collect();
        let nearest = each
            .iter()
            .enumerate()
            .filter_map(|(k, h)| h.map(|h| (k, h.t)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let got = scene
            .closest_hit(&ray, Interval::FORWARD)
            .map(|h| (h.object, h.hit.t));
        shell_hits += usize::from(nearest.is_some_and(|(k, _)| k == 1));
        match (got, nearest) {
            (Some((k, t)), Some((k_ref, t_ref))) => {
                assert_eq!(k, k_ref, "{ray:?}");
                assert!(
                    (t - t_ref).abs() <= 1e-12 * t_ref,
                    "{ray:?}: {t} against {t_ref}"
                );
            }
            (g, r) => panic!("{ray:?}: scene {g:?}, objects {r:?}"),
        }
        checked += 1;
    }
    assert!(
        checked == 2000 && shell_hits > 200,
        "{shell_hits} shell hits"
    );
}

/// A scene of 3,000 spheres and triangles (and two planes, outside the tree) at random, in
/// every type: `SceneBvh` gives `Scene`'s answers, bit for bit, on 20,000 rays.
fn large_scene<S: Float>(seed: u64)
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    let mut rng = Rng::new(seed);
    let unit = S::UNIT;
    let mut objects: Vec<Object<'_, S>> = (0..3_000)
        .map(|_| {
            let c = rng.in_cube(10.0 * unit);
            if rng.chance(0.5) {
                Object::Sphere(Sphere::new(vec(c), S::round(rng.range(0.05, 0.5) * unit)))
            } else {
                let p = |rng: &mut Rng| vec::<S>(add(c, rng.in_ball(0.5 * unit)));
                Object::Triangle(Triangle::new(p(&mut rng), p(&mut rng), p(&mut rng)))
            }
        })
        .collect();
    objects.insert(
        17,
        Object::Plane(Plane::new(vec([0.0, 1.0, 0.0]), S::round(12.0 * unit))),
    );
    objects.push(Object::Plane(Plane::new(
        vec([1.0, 0.0, 0.0]),
        S::round(-12.0 * unit),
    )));
    let scene = Scene::new(&objects);
    let mut nodes = vec![Node::EMPTY; SceneBvh::<S>::nodes_needed(objects.len())];
    let mut order = vec![0u32; objects.len()];
    let bvh = SceneBvh::build(scene, &mut nodes, &mut order).unwrap();
    let mut hits = 0;
    for _ in 0..20_000 {
        let origin = rng.in_cube(15.0 * unit);
        let target = rng.in_cube(10.0 * unit);
        let (d, _) = S::aim(&mut rng, sub(target, origin), 1.0);
        let ray = Ray::new(vec(origin), vec(d));
        let interval = Interval::FORWARD;
        let want = scene.closest_hit(&ray, interval);
        assert_eq!(
            bvh.closest_hit(&ray, interval),
            want,
            "{}: {ray:?}",
            S::NAME
        );
        assert_eq!(bvh.any_hit(&ray, interval), want.is_some());
        hits += usize::from(want.is_some());
    }
    assert!(hits > 5_000, "{}: only {hits} hits", S::NAME);
}

#[test]
fn scene_bvh_answers_as_the_scene() {
    large_scene::<f32>(261);
    large_scene::<f64>(262);
    large_scene::<isect::fixed_point::Q16>(263);
}

/// Parametric spheres by their angles among analytic ones, in a scene (as `Object::Custom`)
/// and in its BVH (which culls them on the boxes their slope gives): both report the nearest object's hit.
#[test]
fn parametric_surfaces_in_a_scene_and_its_bvh() {
    use isect::bvh::{Node, SceneBvh};
    use isect::parametric::{Parametric, Subdivision};
    use std::f64::consts::PI;
    fn ball(u: f64, v: f64) -> Vec3<f64> {
        let c = Vec3::new(0.0, 0.0, -4.0);
        c + Vec3::new(u.sin() * v.cos(), u.sin() * v.sin(), u.cos()) * 0.75
    }
    fn far_ball(u: f64, v: f64) -> Vec3<f64> {
        ball(u, v) + Vec3::new(1.5, 0.5, -3.0)
    }
    let search = Subdivision {
        levels: 10,
        boxes: 1000,
        newton: 10,
        tolerance: 1e-12,
    };
    let angles = [Interval::new(0.0, PI), Interval::new(0.0, 2.0 * PI)];
    let near = Parametric::new(ball, angles, [0.75, 0.75], search, 1e-7);
    let far = Parametric::new(far_ball, angles, [0.75, 0.75], search, 1e-7);
    let objects = [
        Object::Sphere(Sphere::new(Vec3::new(-1.0, 0.25, -6.0), 0.5)),
        Object::Custom(&near),
        Object::Custom(&far),
        Object::Sphere(Sphere::new(Vec3::new(1.0, -1.0, -5.0), 0.5)),
    ];
    let scene = Scene::new(&objects);
    let mut nodes = vec![Node::EMPTY; SceneBvh::<f64>::nodes_needed(objects.len())];
    let mut order = vec![0u32; objects.len()];
    let bvh = SceneBvh::build(scene, &mut nodes, &mut order).unwrap();
    let analytic = [
        Sphere::new(Vec3::new(-1.0, 0.25, -6.0), 0.5),
        Sphere::new(Vec3::new(0.0, 0.0, -4.0), 0.75),
        Sphere::new(Vec3::new(1.5, 0.5, -7.0), 0.75),
        Sphere::new(Vec3::new(1.0, -1.0, -5.0), 0.5),
    ];
    let mut rng = Rng::new(405);
    let (mut hits, mut parametric) = (0, 0);
    for _ in 0..2000 {
        let target = Vec3::new(rng.range(-2.0, 2.5), rng.range(-1.5, 1.5), -5.0);
        let ray = Ray::through(Vec3::new(0.0, 0.0, 2.0), target);
        let nearest = analytic
            .iter()
            .enumerate()
            .filter_map(|(k, s)| s.closest_hit(&ray, Interval::FORWARD).map(|h| (k, h)))
            .min_by(|a, b| a.1.t.total_cmp(&b.1.t));
        // Grazing rays are where Newton's method may lose a root: left out.
        let grazing = nearest.is_some_and(|(_, h)| {
            h.normal.dot(ray.direction).abs() < 0.05 * ray.direction.length()
        });
        if grazing {
            continue;
        }
        for got in [
            scene.closest_hit(&ray, Interval::FORWARD),
            bvh.closest_hit(&ray, Interval::FORWARD),
        ] {
            match (got, nearest) {
                (Some(g), Some((k, h))) => {
                    assert_eq!(g.object, k, "{ray:?}");
                    assert!(
                        (g.hit.t - h.t).abs() <= 1e-9,
                        "{ray:?}: {} against {}",
                        g.hit.t,
                        h.t
                    );
                }
                (None, None) => {}
                (g, r) => panic!("{ray:?}: {g:?} against {r:?}"),
            }
        }
        assert_eq!(bvh.any_hit(&ray, Interval::FORWARD), nearest.is_some());
        hits += usize::from(nearest.is_some());
        parametric += usize::from(nearest.is_some_and(|(k, _)| k == 1 || k == 2));
    }
    assert!(hits > 500 && parametric > 300, "{hits} {parametric}");
}
