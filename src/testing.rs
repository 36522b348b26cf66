//! Assertions shared by the kernels' unit tests.

use crate::hit::Hit;
use crate::interval::Interval;
use crate::ray::Ray;
use crate::scalar::Scalar;
use crate::shape::Shape;
use crate::vec3::Vec3;

/// The float types the unit tests run on, seen as `f64`.
pub trait Float: Scalar + Into<f64> {
    const EPSILON: f64;
}

impl Float for f32 {
    const EPSILON: f64 = f32::EPSILON as f64;
}

impl Float for f64 {
    const EPSILON: f64 = f64::EPSILON;
}

/// Checks what every answer must satisfy and returns the hit: `any` agrees with `closest`,
/// and a hit is finite, inside the interval, with a unit normal and weights in `[0, 1]`.
pub fn consistent<S: Float>(
    closest: Option<Hit<S>>,
    any: bool,
    interval: Interval<S>,
) -> Option<Hit<S>> {
    assert_eq!(any, closest.is_some(), "any_hit disagrees with {closest:?}");
    let hit = closest?;
    let v = |x: S| -> f64 { x.into() };
    assert!(interval.contains(hit.t), "{hit:?} outside {interval:?}");
    assert!(
        hit.t.is_finite() && hit.point.is_finite() && hit.normal.is_finite(),
        "{hit:?}"
    );
    let n2 = v(hit.normal.length_squared());
    assert!(
        (n2 - 1.0).abs() <= 8.0 * S::EPSILON,
        "normal not unit: {hit:?}"
    );
    if let Some(w) = hit.barycentric {
        assert!(w.iter().all(|&w| (0.0..=1.0).contains(&v(w))), "{hit:?}");
        let sum: f64 = w.iter().map(|&w| v(w)).sum();
        assert!((sum - 1.0).abs() <= 4.0 * S::EPSILON, "{hit:?}");
    }
    Some(hit)
}

/// Runs both queries of `shape` and checks them with [`consistent`].
pub fn query<S: Float>(
    shape: &impl Shape<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Option<Hit<S>> {
    consistent(
        shape.closest_hit(ray, interval),
        shape.any_hit(ray, interval),
        interval,
    )
}

/// The `f64` ray from `o` along `d`.
pub fn ray(o: [f64; 3], d: [f64; 3]) -> Ray<f64> {
    Ray::new(o.into(), d.into())
}

/// [`query`]'s hit as its `t`, normal and face.
pub fn t_normal_face(
    shape: &impl Shape<f64>,
    r: &Ray<f64>,
    i: Interval<f64>,
) -> Option<(f64, [f64; 3], bool)> {
    query(shape, r, i).map(|h| (h.t, h.normal.into(), h.front_face))
}

/// Every non-finite value a field can take.
pub const NON_FINITE: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

/// The nine copies of `v` with one component replaced by a non-finite value.
pub fn poisoned(v: Vec3<f64>) -> impl Iterator<Item = Vec3<f64>> {
    NON_FINITE.into_iter().flat_map(move |bad| {
        (0..3).map(move |i| {
            let mut a: [f64; 3] = v.into();
            a[i] = bad;
            a.into()
        })
    })
}

/// A shape along an axis (`make(centre, half-height, radius)`, valid for `(ZERO, 1, 1)`) that a
/// ray from `(0, 0, 5)` down z would hit: every invalid size and every non-finite field of
/// the shape or the ray, and a zero direction, miss.
pub fn axial_shape_rejects_bad_input<K: Shape<f64>>(make: impl Fn(Vec3<f64>, f64, f64) -> K) {
    let good = ray([0.0, 0.0, 5.0], [0.0, 0.0, -1.0]);
    let all = Interval::FORWARD;
    let valid = make(Vec3::ZERO, 1.0, 1.0);
    assert!(query(&valid, &good, all).is_some());
    for (h, r) in [
        (1.0, 0.0),
        (1.0, -1.0),
        (-1.0, 1.0),
        (f64::NAN, 1.0),
        (1.0, f64::NAN),
    ] {
        assert_eq!(query(&make(Vec3::ZERO, h, r), &good, all), None);
    }
    for o in poisoned(good.origin) {
        assert_eq!(query(&valid, &Ray::new(o, good.direction), all), None);
    }
    for d in poisoned(good.direction) {
        assert_eq!(query(&valid, &Ray::new(good.origin, d), all), None);
    }
    for c in poisoned(Vec3::ZERO) {
        assert_eq!(query(&make(c, 1.0, 1.0), &good, all), None);
    }
    for b in NON_FINITE {
        assert_eq!(query(&make(Vec3::ZERO, b, 1.0), &good, all), None);
        assert_eq!(query(&make(Vec3::ZERO, 1.0, b), &good, all), None);
    }
    assert_eq!(query(&valid, &ray([0.0, 0.0, 5.0], [0.0; 3]), all), None);
}

/// An axial shape (`make(h, r)`: half-height `h`, radius `r`, about the origin along z) and
/// each of `rays` scaled by `2^k` in length and `2^m` in direction (exactly), out of the
/// moderate range and back: `t·2^(k−m)`, the point times `2^k` and the same normal, bit for bit
/// (the rescaled path gives the moderate path's answer).
pub fn scaled_queries_give_the_same_bits<K: Shape<f32>>(
    make: impl Fn(f32, f32) -> K,
    rays: &[([f32; 3], [f32; 3])],
) {
    let pow2 = |k: i32| 2f32.powi(k);
    for &(origin, direction) in rays {
        let at = |k: i32, m: i32| {
            let shape = make(pow2(k), pow2(k) * 0.75);
            let ray = Ray::new(
                Vec3::from(origin) * pow2(k),
                Vec3::from(direction) * pow2(m),
            );
            shape.closest_hit(&ray, Interval::FORWARD).unwrap()
        };
        let unscaled = at(0, 0);
        for (k, m) in [
            (-100, 0),
            (-40, 3),
            (40, -20),
            (100, 10),
            (-120, -20),
            (60, 60),
        ] {
            let hit = at(k, m);
            assert_eq!(hit.t, unscaled.t * pow2(k - m), "k = {k}, m = {m}");
            assert_eq!(hit.point, unscaled.point * pow2(k), "k = {k}");
            assert_eq!(
                (hit.normal, hit.front_face),
                (unscaled.normal, unscaled.front_face)
            );
        }
    }
}
