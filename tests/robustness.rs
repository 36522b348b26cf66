//! Hostile input for every kernel: random bit patterns, infinities, `NaN`, zeros, subnormals
//! and extremes in every field. Whatever comes in, no query may panic, `any_hit` must agree
//! with `closest_hit`, and every hit must satisfy the hit invariants.

mod common;

use common::*;
use isect::fixed_point::{Q16, Q24};
use isect::triangle::{
    Cramer, Culling, MollerTrumbore, PreparedTriangle, Projection, Triangle, TriangleTest,
    Watertight,
};
use isect::{Arithmetic, Hit, Interval, Plane, Ray, Scalar, Shape, Sphere, Vec3};

const ROUNDS: usize = 1_000_000;

/// A value drawn to break things.
trait Wild: Float {
    const SPECIAL: [Self; 12];
    fn from_random_bits(bits: u64) -> Self;

    fn wild(rng: &mut Rng) -> Self {
        match rng.next_u64() % 10 {
            0..=2 => Self::SPECIAL[(rng.next_u64() % 12) as usize],
            3..=5 => Self::from_random_bits(rng.next_u64()),
            _ => Self::round(rng.sign() * rng.log_range(1e-3, 1e3)),
        }
    }
}

impl Wild for f32 {
    const SPECIAL: [Self; 12] = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
        f32::MAX,
        f32::MIN,
        f32::MIN_POSITIVE,
        1e-45,
        -1e-45,
    ];
    fn from_random_bits(bits: u64) -> Self {
        f32::from_bits(bits as u32)
    }
}

impl Wild for f64 {
    const SPECIAL: [Self; 12] = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        f64::MAX,
        f64::MIN,
        f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
    ];
    fn from_random_bits(bits: u64) -> Self {
        f64::from_bits(bits)
    }
}

macro_rules! wild_fixed {
    ($t:ty) => {
        impl Wild for $t {
            const SPECIAL: [Self; 12] = [
                <$t>::from_bits(0),
                <$t>::from_bits(1),
                <$t>::from_bits(-1),
                <$t>::from_bits(i32::MAX),
                <$t>::from_bits(-i32::MAX),
                <$t>::INVALID,
                <$t>::DOMAIN,
                <$t>::from_bits(-<$t>::DOMAIN.to_bits()),
                <$t>::from_bits(<$t>::DOMAIN.to_bits() + 1),
                <$t>::ONE,
                <$t>::from_bits(-<$t>::ONE.to_bits()),
                <$t>::from_bits(i32::MAX / 2),
            ];
            fn from_random_bits(bits: u64) -> Self {
                <$t>::from_bits(bits as i32)
            }
        }
    };
}

wild_fixed!(Q16);
wild_fixed!(Q24);

fn wild_vec<S: Wild>(rng: &mut Rng) -> Vec3<S> {
    Vec3::new(S::wild(rng), S::wild(rng), S::wild(rng))
}

fn check<S: Wild>(what: &str, case: &Case<S>, closest: Option<Hit<S>>, any: bool) {
    assert_eq!(
        any,
        closest.is_some(),
        "{what}: any_hit disagrees: {:?} {:?}",
        case.ray,
        closest
    );
    if let Some(hit) = closest {
        if let Err(e) = hit_invariants(case.interval, &hit) {
            panic!("{what}: {e}: {:?} {:?} {hit:?}", case.ray, case.interval);
        }
    }
}

fn by<S: Wild, M: TriangleTest>(tri: &Triangle<S>, case: &Case<S>) -> (Option<Hit<S>>, bool) {
    (
        tri.closest_hit_with::<M>(&case.ray, case.interval),
        tri.any_hit_with::<M>(&case.ray, case.interval),
    )
}

fn hostile<S: Wild>(seed: u64)
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    let mut rng = Rng::new(seed);
    let mut hits = 0;
    for _ in 0..ROUNDS {
        let case = Case {
            ray: Ray::new(wild_vec(&mut rng), wild_vec(&mut rng)),
            interval: if rng.chance(0.5) {
                Interval::FORWARD
            } else {
                Interval::new(S::wild(&mut rng), S::wild(&mut rng))
            },
        };
        let (ray, interval) = (&case.ray, case.interval);
        let sphere = Sphere::new(wild_vec(&mut rng), S::wild(&mut rng));
        let plane = Plane::new(wild_vec(&mut rng), S::wild(&mut rng));
        let culling = if rng.chance(0.5) {
            Culling::Back
        } else {
            Culling::Off
        };
        let tri = Triangle::new(wild_vec(&mut rng), wild_vec(&mut rng), wild_vec(&mut rng))
            .with_culling(culling);
        let prepared = PreparedTriangle::from(tri);
        let answers = [
            (
                "sphere",
                (
                    sphere.closest_hit(ray, interval),
                    sphere.any_hit(ray, interval),
                ),
            ),
            (
                "plane",
                (
                    plane.closest_hit(ray, interval),
                    plane.any_hit(ray, interval),
                ),
            ),
            ("moller_trumbore", by::<S, MollerTrumbore>(&tri, &case)),
            ("cramer", by::<S, Cramer>(&tri, &case)),
            ("projection", by::<S, Projection>(&tri, &case)),
            ("watertight", by::<S, Watertight>(&tri, &case)),
            (
                "prepared",
                (
                    prepared.closest_hit(ray, interval),
                    prepared.any_hit(ray, interval),
                ),
            ),
        ];
        for (what, (closest, any)) in answers {
            hits += usize::from(any);
            check(what, &case, closest, any);
        }
    }
    println!(
        "hostile {}: {} queries, {hits} hits, all consistent",
        S::NAME,
        7 * ROUNDS
    );
    assert!(
        hits > ROUNDS / 100,
        "the hostile inputs should still produce some hits"
    );
}

#[test]
fn hostile_f32() {
    hostile::<f32>(61);
}

#[test]
fn hostile_f64() {
    hostile::<f64>(62);
}

#[test]
fn hostile_q16() {
    hostile::<Q16>(63);
}

#[test]
fn hostile_q24() {
    hostile::<Q24>(64);
}

/// A vector near `scale`-sized geometry, or a wild one.
fn sometimes_wild<S: Wild>(rng: &mut Rng, scale: f64) -> Vec3<S> {
    if rng.chance(0.1) {
        wild_vec(rng)
    } else {
        vec(rng.in_cube(scale))
    }
}

/// The batch queries against the scalar Cramer test they must equal, bit for bit: 125,000
/// batches of eight triangles per ray and eight rays per triangle (1,000,000 pairs each), a
/// tenth of their vectors wild, most rays aimed at or near a triangle.
fn batches_equal_the_scalar_test<S: Wild>(seed: u64) {
    use isect::triangle::{RayBatch, TriangleBatch};
    let mut rng = Rng::new(seed);
    let (mut hits, mut pairs) = (0usize, 0usize);
    let triangle = |rng: &mut Rng| {
        let culling = if rng.chance(0.3) {
            Culling::Back
        } else {
            Culling::Off
        };
        Triangle::new(
            sometimes_wild(rng, 10.0),
            sometimes_wild(rng, 10.0),
            sometimes_wild(rng, 10.0),
        )
        .with_culling(culling)
    };
    let aimed = |rng: &mut Rng, tri: &Triangle<S>| {
        let (u, v) = (rng.range(-0.2, 1.2), rng.range(-0.2, 1.2));
        let [a, b, c] = [tri.v0, tri.v1, tri.v2].map(exact);
        let target = add(a, add(scale(sub(b, a), u), scale(sub(c, a), v)));
        let origin = add(target, rng.in_cube(20.0));
        if target.iter().chain(&origin).all(|x| x.is_finite()) && rng.chance(0.9) {
            Ray::new(vec(origin), vec(sub(target, origin)))
        } else {
            Ray::new(wild_vec(rng), wild_vec(rng))
        }
    };
    for _ in 0..ROUNDS / 8 {
        let interval = if rng.chance(0.7) {
            Interval::FORWARD
        } else {
            Interval::new(S::wild(&mut rng), S::wild(&mut rng))
        };
        // One ray, eight triangles.
        let mut batch: TriangleBatch<S, 8> = TriangleBatch::new();
        let tris: [Triangle<S>; 8] = core::array::from_fn(|_| triangle(&mut rng));
        for tri in tris {
            batch.push(tri).unwrap();
        }
        let pick = (rng.next_u64() % 8) as usize;
        let ray = aimed(&mut rng, &tris[pick]);
        let scalar: Vec<Option<Hit<S>>> = tris
            .iter()
            .map(|t| t.closest_hit_with::<Cramer>(&ray, interval))
            .collect();
        let mut expected: Option<(usize, Hit<S>)> = None;
        for (k, hit) in scalar.iter().enumerate() {
            if let Some(h) = hit {
                if expected.is_none_or(|(_, b)| h.t < b.t) {
                    expected = Some((k, *h));
                }
            }
        }
        assert_eq!(
            batch.closest_hit_indexed(&ray, interval),
            expected.map(|(k, hit)| (hit, k)),
            "{ray:?} {tris:?}"
        );
        assert_eq!(batch.any_hit(&ray, interval), expected.is_some());
        // One triangle, eight rays.
        let tri = tris[0];
        let mut rays: RayBatch<S, 8> = RayBatch::new();
        let list: [Ray<S>; 8] = core::array::from_fn(|_| aimed(&mut rng, &tri));
        for r in list {
            rays.push(r).unwrap();
        }
        let closest = rays.closest_hits(&tri, interval);
        let any = rays.any_hits(&tri, interval);
        for k in 0..8 {
            let scalar = tri.closest_hit_with::<Cramer>(&list[k], interval);
            assert_eq!(closest[k], scalar, "{:?} {tri:?}", list[k]);
            assert_eq!(any[k], scalar.is_some());
            hits += usize::from(any[k]);
        }
        hits += scalar.iter().filter(|h| h.is_some()).count();
        pairs += 16;
    }
    println!(
        "batches {}: {pairs} pairs, {hits} hits, all equal to the scalar test",
        S::NAME
    );
    assert!(
        hits > pairs / 20,
        "the cases should hit often: {hits} of {pairs}"
    );
}

#[test]
fn batches_f32() {
    batches_equal_the_scalar_test::<f32>(71);
}

#[test]
fn batches_f64() {
    batches_equal_the_scalar_test::<f64>(72);
}

#[test]
fn batches_q16() {
    batches_equal_the_scalar_test::<Q16>(73);
}
