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
