//! The bodies of the crate's fuzz targets, one per routine, shared by `fuzz/` (cargo-fuzz) and
//! by `tests/fuzz_replay.rs`, which replays the kept corpus on stable Rust.
//!
//! [`run`] decodes `data` the way `libfuzzer-sys`'s `fuzz_target!` does
//! ([`Arbitrary::arbitrary_take_rest`]), so a corpus file means the same case in both, and runs
//! the [`check`](super::check) of that routine: no panic, consistent queries, valid hits, and,
//! inside the domain where both the kernel and the oracle are exact to their bounds, agreement
//! with the oracle. Outside that domain (values whose products could leave the type's range),
//! only the invariants are checked: there a miss is a documented answer.
//!
//! ```
//! use isect::reference::fuzz::{TARGETS, run};
//!
//! for target in TARGETS {
//!     run(target, &[0x3f; 64]).unwrap();
//! }
//! ```

use super::check::{Answer, Checked, Measures, check, hit_invariants};
use super::{
    Outcome, Query, ray_bilinear, ray_box, ray_capsule, ray_cone, ray_cuboid, ray_cylinder,
    ray_disc, ray_oriented_box, ray_plane, ray_sphere, ray_triangle,
};
use crate::aabb::{Aabb, SlabRay};
use crate::bilinear::BilinearPatch;
use crate::bound::{ErrorBound, Measured};
use crate::capsule::Capsule;
use crate::cone::Cone;
use crate::cuboid::Cuboid;
use crate::cylinder::Cylinder;
use crate::disc::Disc;
use crate::hit::Hit;
use crate::implicit::{Implicit, Search};
use crate::interval::Interval;
use crate::oriented_box::OrientedBox;
use crate::parametric::{Parametric, Subdivision};
use crate::plane::Plane;
use crate::ray::Ray;
use crate::scene::{Object, Scene};
use crate::shape::Shape;
use crate::sphere::Sphere;
use crate::triangle::{
    self, Cramer, MollerTrumbore, PreparedTriangle, Projection, Triangle, TriangleTest, Watertight,
};
use crate::vec3::{Axis, Vec3};
use arbitrary::{Arbitrary, Unstructured};
use std::format;
use std::string::String;
use std::vec::Vec;

/// Every target [`run`] knows.
pub const TARGETS: &[&str] = &[
    "sphere_f32",
    "sphere_f64",
    "plane_f32",
    "plane_f64",
    "cuboid_f32",
    "cuboid_f64",
    "disc_f32",
    "disc_f64",
    "cylinder_f32",
    "cylinder_f64",
    "capsule_f32",
    "capsule_f64",
    "cone_f32",
    "cone_f64",
    "bilinear_f32",
    "bilinear_f64",
    "oriented_box_f32",
    "oriented_box_f64",
    "triangle_cramer",
    "triangle_moller_trumbore",
    "triangle_projection",
    "triangle_watertight",
    "triangle_prepared",
    "fixed_q16",
    "fixed_q24",
    "scene_closest_hit",
    "scene_any_hit",
    "implicit",
    "parametric_f32",
    "parametric_f64",
    "triangle_batch",
    "aabb_f32",
    "aabb_f64",
    "bvh",
];

/// Runs fuzz target `target` on `data`; `Err` describes the first failed check.
///
/// ```
/// use isect::reference::fuzz::{TARGETS, run};
///
/// for target in TARGETS {
///     assert!(run(target, &[0; 64]).is_ok(), "{target}");
/// }
/// assert!(run("no_such_target", &[]).is_err());
/// ```
pub fn run(target: &str, data: &[u8]) -> Result<(), String> {
    let u = Unstructured::new(data);
    match target {
        "sphere_f32" => decode(u).map_or(Ok(()), sphere_case::<f32>),
        "sphere_f64" => decode(u).map_or(Ok(()), sphere_case::<f64>),
        "plane_f32" => decode(u).map_or(Ok(()), plane_case::<f32>),
        "plane_f64" => decode(u).map_or(Ok(()), plane_case::<f64>),
        "cuboid_f32" => decode(u).map_or(Ok(()), cuboid_case::<f32>),
        "cuboid_f64" => decode(u).map_or(Ok(()), cuboid_case::<f64>),
        "disc_f32" => decode(u).map_or(Ok(()), disc_case::<f32>),
        "disc_f64" => decode(u).map_or(Ok(()), disc_case::<f64>),
        "cylinder_f32" => decode(u).map_or(Ok(()), cylinder_case::<f32>),
        "cylinder_f64" => decode(u).map_or(Ok(()), cylinder_case::<f64>),
        "capsule_f32" => decode(u).map_or(Ok(()), capsule_case::<f32>),
        "cone_f32" => decode(u).map_or(Ok(()), cone_case::<f32>),
        "cone_f64" => decode(u).map_or(Ok(()), cone_case::<f64>),
        "bilinear_f32" => decode(u).map_or(Ok(()), bilinear_case::<f32>),
        "bilinear_f64" => decode(u).map_or(Ok(()), bilinear_case::<f64>),
        "capsule_f64" => decode(u).map_or(Ok(()), capsule_case::<f64>),
        "oriented_box_f32" => decode(u).map_or(Ok(()), oriented_box_case::<f32>),
        "oriented_box_f64" => decode(u).map_or(Ok(()), oriented_box_case::<f64>),
        "triangle_cramer" => decode(u).map_or(Ok(()), triangle_case::<f32, Cramer>),
        "triangle_moller_trumbore" => {
            decode(u).map_or(Ok(()), triangle_case::<f32, MollerTrumbore>)
        }
        "triangle_projection" => decode(u).map_or(Ok(()), triangle_case::<f32, Projection>),
        "triangle_watertight" => decode(u).map_or(Ok(()), triangle_case::<f32, Watertight>),
        "triangle_prepared" => decode(u).map_or(Ok(()), prepared_case),
        "fixed_q16" => fixed::<crate::fixed_point::Q16>(u),
        "fixed_q24" => fixed::<crate::fixed_point::Q24>(u),
        "scene_closest_hit" | "scene_any_hit" => decode(u).map_or(Ok(()), scene_case),
        "implicit" => decode(u).map_or(Ok(()), implicit_case),
        "parametric_f32" => decode(u).map_or(Ok(()), parametric_case::<f32>),
        "parametric_f64" => decode(u).map_or(Ok(()), parametric_case::<f64>),
        "triangle_batch" => decode(u).map_or(Ok(()), batch_case),
        "aabb_f32" => decode(u).map_or(Ok(()), box_case::<f32>),
        "aabb_f64" => decode(u).map_or(Ok(()), box_case::<f64>),
        "bvh" => decode(u).map_or(Ok(()), bvh_case),
        _ => Err(format!("no fuzz target {target}")),
    }
}

fn decode<'a, T: Arbitrary<'a>>(u: Unstructured<'a>) -> Option<T> {
    T::arbitrary_take_rest(u).ok()
}

/// A scalar type's domain for the differential part: every magnitude, zero aside, within
/// `[2^-k, 2^k]` so that no product of up to five inputs leaves the normal range. Beyond it,
/// up to `2^±HIT_EXPONENT` (where the oracle's own products stay in `f64`'s normal range:
/// all of `f32`), a hit must still be right: no hit where the oracle says a miss outside the
/// band.
trait Fuzzed: Checked {
    const EXPONENT: i32;
    const HIT_EXPONENT: i32;
    /// The [bilinear patch](crate::bilinear)'s domain for both parts: its oracle's
    /// elimination is of degree six, and double-double resolves it only where the inputs'
    /// exponents lie this close together.
    const PATCH_EXPONENT: i32;
}

impl Fuzzed for f32 {
    const EXPONENT: i32 = 24;
    const HIT_EXPONENT: i32 = 160;
    const PATCH_EXPONENT: i32 = 12;
}

impl Fuzzed for f64 {
    const EXPONENT: i32 = 200;
    const HIT_EXPONENT: i32 = 230;
    const PATCH_EXPONENT: i32 = 12;
}

fn exact<S: Checked>(v: Vec3<S>) -> [f64; 3] {
    [v.x.into(), v.y.into(), v.z.into()]
}

/// Whether every value lies in the type's differential domain (interval ends may be
/// infinite), and whether in the wider one where hits are checked.
fn in_domain<S: Fuzzed>(values: &[f64]) -> Domain {
    let within = |k: i32| {
        let (lo, hi) = (2f64.powi(-k), 2f64.powi(k));
        values
            .iter()
            .all(|&x| x == 0.0 || (lo..=hi).contains(&x.abs()))
    };
    Domain {
        differential: within(S::EXPONENT),
        hits: within(S::HIT_EXPONENT),
    }
}

/// Where a case lies: inside the differential domain everything is compared with the oracle;
/// inside the hit domain, that a hit is right.
#[derive(Clone, Copy)]
struct Domain {
    differential: bool,
    hits: bool,
}

/// The check, with the band widened to everything outside the domain.
#[allow(clippy::too_many_arguments)]
fn judge<S: Checked>(
    ray: &Ray<S>,
    interval: Interval<S>,
    answer: (Option<Hit<S>>, bool),
    outcome: &Outcome,
    shape: Measures,
    bound: ErrorBound,
    domain: Domain,
    what: &str,
) -> Result<(), String> {
    // A hit is right wherever the oracle can tell: not a miss there outside the band.
    let clear_miss = outcome.hit.is_none() && outcome.margin >= bound.band;
    if domain.hits && answer.0.is_some() && clear_miss {
        return Err(format!(
            "{what}: a hit where the oracle says a miss {:.1e} from any boundary: {ray:?} \
             {interval:?} {:?}",
            outcome.margin, answer.0
        ));
    }
    // Outside the domain every case is in the band (no margin compares true with NaN, not
    // even an infinite one): only consistency and the hit invariants are checked, and that
    // input every routine must miss is missed.
    let band = if domain.differential {
        bound.band
    } else {
        f64::NAN
    };
    let bound = ErrorBound { band, ..bound };
    if outcome.must_miss() && answer.0.is_some() {
        return Err(format!(
            "{what}: a hit on input every routine must miss: {ray:?} {interval:?}"
        ));
    }
    let answer = Answer {
        ray: *ray,
        interval,
        closest: answer.0,
        any: answer.1,
    };
    check(&answer, outcome, shape, &bound)
        .map(|_| ())
        .map_err(|e| format!("{what}: {e} for {ray:?} {interval:?}"))
}

fn ray_values<S: Checked>(ray: &Ray<S>, interval: Interval<S>) -> Vec<f64> {
    let mut v = Vec::from(exact(ray.origin));
    v.extend(exact(ray.direction));
    for end in [interval.min.into(), interval.max.into()] {
        let end: f64 = end;
        if end.is_finite() {
            v.push(end);
        }
    }
    v
}

fn sphere_case<S: Fuzzed>(
    (s, ray, interval): (Sphere<S>, Ray<S>, Interval<S>),
) -> Result<(), String>
where
    Sphere<S>: Measured<S>,
{
    let outcome = ray_sphere(
        &Query::from((ray, interval)),
        exact(s.center),
        s.radius.into(),
    );
    let mut values = ray_values(&ray, interval);
    values.extend(exact(s.center));
    values.push(s.radius.into());
    let answer = (s.closest_hit(&ray, interval), s.any_hit(&ray, interval));
    let shape = Measures::Sphere {
        radius: s.radius.into(),
    };
    judge(
        &ray,
        interval,
        answer,
        &outcome,
        shape,
        Sphere::<S>::ERROR_BOUND,
        in_domain::<S>(&values),
        Sphere::<S>::NAME,
    )
}

fn plane_case<S: Fuzzed>((p, ray, interval): (Plane<S>, Ray<S>, Interval<S>)) -> Result<(), String>
where
    Plane<S>: Measured<S>,
{
    let outcome = ray_plane(
        &Query::from((ray, interval)),
        exact(p.normal),
        p.offset.into(),
    );
    let mut values = ray_values(&ray, interval);
    values.extend(exact(p.normal));
    values.push(p.offset.into());
    let answer = (p.closest_hit(&ray, interval), p.any_hit(&ray, interval));
    judge(
        &ray,
        interval,
        answer,
        &outcome,
        Measures::Plane,
        Plane::<S>::ERROR_BOUND,
        in_domain::<S>(&values),
        Plane::<S>::NAME,
    )
}

fn cuboid_case<S: Fuzzed>(
    (b, ray, interval): (Cuboid<S>, Ray<S>, Interval<S>),
) -> Result<(), String>
where
    Cuboid<S>: Measured<S>,
{
    let outcome = ray_cuboid(&Query::from((ray, interval)), exact(b.min), exact(b.max));
    let mut values = ray_values(&ray, interval);
    values.extend(exact(b.min));
    values.extend(exact(b.max));
    let answer = (b.closest_hit(&ray, interval), b.any_hit(&ray, interval));
    judge(
        &ray,
        interval,
        answer,
        &outcome,
        Measures::Cuboid,
        Cuboid::<S>::ERROR_BOUND,
        in_domain::<S>(&values),
        Cuboid::<S>::NAME,
    )
    .map_err(|e| format!("{e} on {b:?}"))
}

fn disc_case<S: Fuzzed>((c, ray, interval): (Disc<S>, Ray<S>, Interval<S>)) -> Result<(), String>
where
    Disc<S>: Measured<S>,
{
    let outcome = ray_disc(
        &Query::from((ray, interval)),
        exact(c.center),
        exact(c.normal),
        c.radius.into(),
    );
    let mut values = ray_values(&ray, interval);
    values.extend(exact(c.center));
    values.extend(exact(c.normal));
    values.push(c.radius.into());
    let answer = (c.closest_hit(&ray, interval), c.any_hit(&ray, interval));
    judge(
        &ray,
        interval,
        answer,
        &outcome,
        Measures::Plane,
        Disc::<S>::ERROR_BOUND,
        in_domain::<S>(&values),
        Disc::<S>::NAME,
    )
    .map_err(|e| format!("{e} on {c:?}"))
}

/// The oracle on a cylinder.
fn cylinder_outcome<S: Checked>(c: &Cylinder<S>, ray: &Ray<S>, interval: Interval<S>) -> Outcome {
    ray_cylinder(
        &Query::from((*ray, interval)),
        exact(c.center),
        c.axis as usize,
        c.half_height.into(),
        c.radius.into(),
    )
}

fn cylinder_case<S: Fuzzed>(
    (c, ray, interval): (Cylinder<S>, Ray<S>, Interval<S>),
) -> Result<(), String>
where
    Cylinder<S>: Measured<S>,
{
    let outcome = cylinder_outcome(&c, &ray, interval);
    axial_case(
        &c,
        (c.center, c.half_height, c.radius),
        &outcome,
        ray,
        interval,
    )
}

/// The oracle on a cone.
fn cone_outcome<S: Checked>(c: &Cone<S>, ray: &Ray<S>, interval: Interval<S>) -> Outcome {
    ray_cone(
        &Query::from((*ray, interval)),
        exact(c.center),
        c.axis as usize,
        c.half_height.into(),
        c.radius.into(),
    )
}

fn cone_case<S: Fuzzed>((c, ray, interval): (Cone<S>, Ray<S>, Interval<S>)) -> Result<(), String>
where
    Cone<S>: Measured<S>,
{
    let outcome = cone_outcome(&c, &ray, interval);
    axial_case(
        &c,
        (c.center, c.half_height, c.radius),
        &outcome,
        ray,
        interval,
    )
}

/// `closest_hit_uv` of the float patches, for [`bilinear_case`].
trait WithUv<S> {
    fn hit_uv(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<(Hit<S>, [S; 2])>;
}

impl WithUv<f32> for BilinearPatch<f32> {
    fn hit_uv(&self, ray: &Ray<f32>, interval: Interval<f32>) -> Option<(Hit<f32>, [f32; 2])> {
        self.closest_hit_uv(ray, interval)
    }
}

impl WithUv<f64> for BilinearPatch<f64> {
    fn hit_uv(&self, ray: &Ray<f64>, interval: Interval<f64>) -> Option<(Hit<f64>, [f64; 2])> {
        self.closest_hit_uv(ray, interval)
    }
}

/// A bilinear patch: every hit's `(u, v)` names a point of the patch on the ray's line (within
/// 64ε of the case's largest coordinate and `|t·D|`, over the sine of the ray's angle with
/// the nearer ruling there), whatever the oracle says; inside
/// [`Fuzzed::PATCH_EXPONENT`], the oracle's check.
fn bilinear_case<S: Fuzzed>(
    (p, ray, interval): (BilinearPatch<S>, Ray<S>, Interval<S>),
) -> Result<(), String>
where
    BilinearPatch<S>: Shape<S> + Measured<S> + WithUv<S>,
{
    let corners = [p.p00, p.p10, p.p01, p.p11].map(exact);
    let outcome = ray_bilinear(&Query::from((ray, interval)), corners);
    let with_uv = p.hit_uv(&ray, interval);
    if let Some((hit, [u, v])) = with_uv {
        let (u, v, t): (f64, f64, f64) = (u.into(), v.into(), hit.t.into());
        // A quarter of every value, so that no difference below overflows.
        let q = |p: [f64; 3]| p.map(|x| x / 4.0);
        let [p00, p10, p01, p11] = corners.map(q);
        let lerp =
            |a: [f64; 3], b: [f64; 3], s: f64| [0, 1, 2].map(|i| a[i] * (1.0 - s) + b[i] * s);
        let on = lerp(lerp(p00, p10, u), lerp(p01, p11, u), v);
        let (o, d) = (q(exact(ray.origin)), exact(ray.direction));
        let big = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let reach = big(&[p00, p10, p01, p11, o].concat()) + big(&d) * t.abs() / 4.0;
        let off = [0, 1, 2].map(|i| on[i] - (o[i] + d[i] * t / 4.0));
        // The unit direction, formed without squaring components of any exponent.
        let unit = |w: [f64; 3]| {
            let w = w.map(|x| x / big(&w));
            let length = w.iter().map(|x| x * x).sum::<f64>().sqrt();
            w.map(|x| x / length)
        };
        let ud = unit(d);
        let along = (0..3).map(|i| off[i] * ud[i]).sum::<f64>();
        let across = big(&[0, 1, 2].map(|i| off[i] - along * ud[i]));
        // Where the ray runs nearly along a ruling, the point's place on it is that much less
        // determined: the sine of its angle with the nearer of the two rulings at (u, v).
        let sub = |a: [f64; 3], b: [f64; 3]| [0, 1, 2].map(|i| a[i] - b[i]);
        let pu = lerp(sub(p10, p00), sub(p11, p01), v);
        let pv = lerp(sub(p01, p00), sub(p11, p10), u);
        let sine = |w: [f64; 3]| {
            let w = unit(w);
            let c = [0, 1, 2]
                .map(|i| ud[(i + 1) % 3] * w[(i + 2) % 3] - ud[(i + 2) % 3] * w[(i + 1) % 3]);
            c.iter().map(|x| x * x).sum::<f64>().sqrt()
        };
        let steep = sine(pu).min(sine(pv)).min(1.0);
        // Plus the rounding of a subnormal result, which no relative bound covers.
        let tiny: f64 = <S as crate::scalar::Exact>::MIN_POSITIVE.into();
        let allowed = reach / steep * (64.0 * S::EPSILON) + 4.0 * tiny;
        let inside = (0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v);
        if !(inside && (across == 0.0 || across <= allowed)) {
            let off = big(&off) * 4.0;
            return Err(format!(
                "bilinear: a hit {off:e} off the patch at (u, v) = ({u}, {v}): {ray:?} {interval:?} {p:?}"
            ));
        }
    }
    let mut values = ray_values(&ray, interval);
    values.extend(corners.concat());
    let within = in_domain::<S>(&values);
    let close = values.iter().all(|&x| {
        let k = S::PATCH_EXPONENT;
        x == 0.0 || (2f64.powi(-k)..=2f64.powi(k)).contains(&x.abs())
    });
    let domain = Domain {
        differential: within.differential && close,
        hits: close,
    };
    let answer = (with_uv.map(|(hit, _)| hit), p.any_hit(&ray, interval));
    judge(
        &ray,
        interval,
        answer,
        &outcome,
        Measures::Curved,
        BilinearPatch::<S>::ERROR_BOUND,
        domain,
        BilinearPatch::<S>::NAME,
    )
    .map_err(|e| format!("{e} on {p:?}"))
}

/// A shape along an axis (the cylinder, the capsule, the cone) of centre, half-height and radius `parts`
/// against the oracle's `outcome`: the float targets' shared check.
fn axial_case<S: Fuzzed, K: Shape<S> + Measured<S> + core::fmt::Debug>(
    shape: &K,
    (center, half, radius): (Vec3<S>, S, S),
    outcome: &Outcome,
    ray: Ray<S>,
    interval: Interval<S>,
) -> Result<(), String> {
    let mut values = ray_values(&ray, interval);
    values.extend(exact(center));
    values.extend([half.into(), radius.into()]);
    let answer = (
        shape.closest_hit(&ray, interval),
        shape.any_hit(&ray, interval),
    );
    judge(
        &ray,
        interval,
        answer,
        outcome,
        Measures::Sphere {
            radius: radius.into(),
        },
        K::ERROR_BOUND,
        in_domain::<S>(&values),
        K::NAME,
    )
    .map_err(|e| format!("{e} on {shape:?}"))
}

/// The oracle on a capsule.
fn capsule_outcome<S: Checked>(c: &Capsule<S>, ray: &Ray<S>, interval: Interval<S>) -> Outcome {
    ray_capsule(
        &Query::from((*ray, interval)),
        exact(c.center),
        c.axis as usize,
        c.half_length.into(),
        c.radius.into(),
    )
}

fn capsule_case<S: Fuzzed>(
    (c, ray, interval): (Capsule<S>, Ray<S>, Interval<S>),
) -> Result<(), String>
where
    Capsule<S>: Measured<S>,
{
    let outcome = capsule_outcome(&c, &ray, interval);
    axial_case(
        &c,
        (c.center, c.half_length, c.radius),
        &outcome,
        ray,
        interval,
    )
}

/// The rotation by `angle` radians about `axis`'s direction (Rodrigues' formula), its rows
/// normalised in `f64` and rounded to `S`: axes as orthonormal as the type holds, from any
/// bits; the identity for a zero or non-finite axis or angle.
fn rotation<S: Checked>(axis: Vec3<S>, angle: S) -> [Vec3<S>; 3] {
    let a = exact(axis);
    let big = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let angle: f64 = angle.into();
    let identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let rows = if big > 0.0 && big.is_finite() && angle.is_finite() {
        let a = a.map(|x| x / big);
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        let u = a.map(|x| x / n);
        let (sin, cos) = angle.rem_euclid(core::f64::consts::TAU).sin_cos();
        let skew = [[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]];
        core::array::from_fn(|i| {
            let row: [f64; 3] = core::array::from_fn(|j| {
                identity[i][j] * cos + skew[i][j] * sin + (1.0 - cos) * u[i] * u[j]
            });
            let n = (row[0] * row[0] + row[1] * row[1] + row[2] * row[2]).sqrt();
            row.map(|x| x / n)
        })
    } else {
        identity
    };
    rows.map(|r| Vec3::new(S::from_f64(r[0]), S::from_f64(r[1]), S::from_f64(r[2])))
}

/// The oracle on an oriented box, its axes as they are.
fn oriented_box_outcome<S: Checked>(
    b: &OrientedBox<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Outcome {
    ray_oriented_box(
        &Query::from((*ray, interval)),
        exact(b.center),
        b.axes.map(exact),
        exact(b.half_extents),
    )
}

/// An oriented box two ways: turned by the rotation its first axis and an angle (its second
/// axis's `x`) make, judged as every shape is; and with its arbitrary axes as they are (a
/// parallelepiped, whose normals need not be unit), where a hit must still be right, the two
/// queries agree and a hit's fields are finite and its `t` in the interval.
fn oriented_box_case<S: Fuzzed>(
    (raw, ray, interval): (OrientedBox<S>, Ray<S>, Interval<S>),
) -> Result<(), String>
where
    OrientedBox<S>: Measured<S>,
{
    let b = OrientedBox {
        axes: rotation(raw.axes[0], raw.axes[1].x),
        ..raw
    };
    let mut values = ray_values(&ray, interval);
    values.extend(exact(b.center));
    values.extend(exact(b.half_extents));
    values.extend(b.axes.iter().flat_map(|&a| exact(a)));
    let answer = (b.closest_hit(&ray, interval), b.any_hit(&ray, interval));
    judge(
        &ray,
        interval,
        answer,
        &oriented_box_outcome(&b, &ray, interval),
        Measures::Cuboid,
        OrientedBox::<S>::ERROR_BOUND,
        in_domain::<S>(&values),
        OrientedBox::<S>::NAME,
    )
    .map_err(|e| format!("{e} on {b:?}"))?;
    let (closest, any) = (raw.closest_hit(&ray, interval), raw.any_hit(&ray, interval));
    if any != closest.is_some() {
        return Err(format!(
            "oriented_box: any_hit = {any} against {closest:?} on {raw:?} {ray:?} {interval:?}"
        ));
    }
    let Some(hit) = closest else {
        return Ok(());
    };
    if !(hit.t.is_finite()
        && hit.point.is_finite()
        && hit.normal.is_finite()
        && interval.contains(hit.t))
    {
        return Err(format!(
            "oriented_box: an invalid hit {hit:?} on {raw:?} {ray:?} {interval:?}"
        ));
    }
    let outcome = oriented_box_outcome(&raw, &ray, interval);
    let mut values = ray_values(&ray, interval);
    values.extend(exact(raw.center));
    values.extend(exact(raw.half_extents));
    values.extend(raw.axes.iter().flat_map(|&a| exact(a)));
    let band = OrientedBox::<S>::ERROR_BOUND.band;
    if in_domain::<S>(&values).hits && outcome.hit.is_none() && outcome.margin >= band {
        return Err(format!(
            "oriented_box: a hit where the oracle says a miss {:.1e} from any boundary: {raw:?} {ray:?} {interval:?} {hit:?}",
            outcome.margin
        ));
    }
    Ok(())
}

fn triangle_outcome<S: Checked>(
    t: &Triangle<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> (Outcome, Vec<f64>) {
    let outcome = ray_triangle(
        &Query::from((*ray, interval)),
        [t.v0, t.v1, t.v2].map(exact),
        t.culling,
    );
    let mut values = ray_values(ray, interval);
    for v in [t.v0, t.v1, t.v2] {
        values.extend(exact(v));
    }
    (outcome, values)
}

fn triangle_case<S: Fuzzed, M: TriangleTest + Measured<S>>(
    (t, ray, interval): (Triangle<S>, Ray<S>, Interval<S>),
) -> Result<(), String> {
    let (outcome, values) = triangle_outcome(&t, &ray, interval);
    let answer = (
        t.closest_hit_with::<M>(&ray, interval),
        t.any_hit_with::<M>(&ray, interval),
    );
    judge(
        &ray,
        interval,
        answer,
        &outcome,
        Measures::triangle(&t),
        M::ERROR_BOUND,
        in_domain::<S>(&values),
        M::NAME,
    )
    .map_err(|e| format!("{e} on {t:?}"))
}

fn prepared_case(
    (t, ray, interval): (Triangle<f32>, Ray<f32>, Interval<f32>),
) -> Result<(), String> {
    let (outcome, values) = triangle_outcome(&t, &ray, interval);
    let p = PreparedTriangle::from(t);
    let answer = (p.closest_hit(&ray, interval), p.any_hit(&ray, interval));
    judge(
        &ray,
        interval,
        answer,
        &outcome,
        Measures::triangle(&t),
        PreparedTriangle::<f32>::ERROR_BOUND,
        in_domain::<f32>(&values),
        PreparedTriangle::<f32>::NAME,
    )
    .map_err(|e| format!("{e} on {t:?}"))
}

/// The slab test against the exact one: never a missed exact hit; in fixed point, inside the
/// domain, the exact answer.
fn box_case<S: Checked>((b, ray, interval): (Aabb<S>, Ray<S>, Interval<S>)) -> Result<(), String> {
    let Some(truth) = ray_box(&Query::from((ray, interval)), exact(b.min), exact(b.max)) else {
        return Ok(());
    };
    let answer = b.hits(&SlabRay::new(&ray), interval);
    let in_domain = b.min.in_domain() & b.max.in_domain() & ray.admitted(interval);
    let exact_here = S::EXACT_HITS && in_domain;
    if (truth && !answer) || (exact_here && answer != truth) {
        return Err(format!(
            "aabb: {answer} where the exact test says {truth}: {b:?} {ray:?} {interval:?}"
        ));
    }
    Ok(())
}

/// A hierarchy over up to 64 arbitrary triangles gives the answers of testing every one.
fn bvh_case(
    (tris, rays, interval): (Vec<Triangle<f32>>, Vec<Ray<f32>>, Interval<f32>),
) -> Result<(), String> {
    use crate::bvh::{Bvh, Node};
    use crate::scene::Mesh;
    let tris = &tris[..tris.len().min(64)];
    let vertices: Vec<Vec3<f32>> = tris.iter().flat_map(|t| [t.v0, t.v1, t.v2]).collect();
    let indices: Vec<[u16; 3]> = (0..tris.len() as u16)
        .map(|k| [3 * k, 3 * k + 1, 3 * k + 2])
        .collect();
    let mesh = Mesh::try_new(&vertices, &indices).map_err(|e| format!("{e}"))?;
    let mut nodes = std::vec![Node::EMPTY; Bvh::<f32>::nodes_needed(tris.len())];
    let mut order = std::vec![0u32; tris.len()];
    let bvh = Bvh::build(mesh, &mut nodes, &mut order).map_err(|e| format!("{e:?}"))?;
    for ray in rays.iter().take(8) {
        let (got, want) = (
            bvh.closest_hit_indexed(ray, interval),
            mesh.closest_hit_indexed(ray, interval),
        );
        if got != want || bvh.any_hit(ray, interval) != want.is_some() {
            return Err(format!(
                "bvh {got:?}, every triangle {want:?}: {ray:?} {interval:?}"
            ));
        }
        // Every hit, their count and the parity test agree with the mesh's, whatever the
        // order of the walk.
        let (mut from_bvh, mut from_mesh) = (Vec::new(), Vec::new());
        bvh.for_each_hit(ray, interval, |hit, i| from_bvh.push((hit.t.to_bits(), i)));
        mesh.for_each_hit(ray, interval, |hit, i| from_mesh.push((hit.t.to_bits(), i)));
        from_bvh.sort_unstable();
        from_mesh.sort_unstable();
        let counts = (bvh.hit_count(ray, interval), mesh.hit_count(ray, interval));
        if from_bvh != from_mesh || counts != (from_mesh.len(), from_mesh.len()) {
            return Err(format!(
                "bvh hits {from_bvh:?} ({}), every triangle {from_mesh:?} ({}): {ray:?} {interval:?}",
                counts.0, counts.1
            ));
        }
        if bvh.contains(ray.origin) != mesh.contains(ray.origin) {
            return Err(format!("contains({:?}) differs", ray.origin));
        }
    }
    Ok(())
}

/// Fixed point: every kernel on one arbitrary case; overflow anywhere must be a miss; the slab
/// test on the sphere's and the triangle's boxes exact inside the domain, and the box shape on
/// the triangle's box against the oracle (exact decisions inside the domain).
fn fixed<'a, S>(u: Unstructured<'a>) -> Result<(), String>
where
    S: Checked + Arbitrary<'a>,
    PreparedTriangle<S>: From<Triangle<S>>,
    Cuboid<S>: Measured<S>,
    Disc<S>: Measured<S>,
    Cylinder<S>: Measured<S>,
    Capsule<S>: Measured<S>,
    OrientedBox<S>: Measured<S>,
    Cone<S>: Measured<S>,
    BilinearPatch<S>: Shape<S> + Measured<S>,
{
    let Some((s, p, t, ray, interval)) =
        decode::<(Sphere<S>, Plane<S>, Triangle<S>, Ray<S>, Interval<S>)>(u)
    else {
        return Ok(());
    };
    for b in [s.bounding_box(), t.bounding_box()] {
        box_case((b, ray, interval))?;
    }
    let solid = Cuboid::new(t.bounding_box().min, t.bounding_box().max);
    fixed_cuboid(&solid, &ray, interval)?;
    // The disc in the plane's normal around the sphere: decided exactly inside the domain.
    let disc = Disc::new(s.center, p.normal, s.radius);
    fixed_disc(&disc, &ray, interval)?;
    // The cylinder about the sphere, along the axis the plane's normal is largest on.
    let n = p.normal;
    let k = [n.x.abs(), n.y.abs(), n.z.abs()];
    let axis = if k[0] >= k[1] && k[0] >= k[2] {
        Axis::X
    } else if k[1] >= k[2] {
        Axis::Y
    } else {
        Axis::Z
    };
    let cylinder = Cylinder::new(s.center, axis, p.offset.abs(), s.radius);
    fixed_cylinder(&cylinder, &ray, interval)?;
    // The capsule of the same parts.
    let capsule = Capsule::new(s.center, axis, p.offset.abs(), s.radius);
    fixed_capsule(&capsule, &ray, interval)?;
    // The cone in that cylinder.
    let cone = Cone::new(s.center, axis, p.offset.abs(), s.radius);
    fixed_cone(&cone, &ray, interval)?;
    // The triangle's box about the sphere's centre, turned about the plane's normal.
    let extent = t.bounding_box().max - t.bounding_box().min;
    let turned = OrientedBox::new(s.center, rotation(p.normal, p.offset), extent);
    fixed_oriented_box(&turned, &ray, interval)?;
    // The patch of the triangle's corners and the sphere's centre (twisted unless coplanar).
    let patch = BilinearPatch::new(t.v0, t.v1, t.v2, s.center);
    fixed_patch(&patch, &ray, interval)?;
    let prepared = PreparedTriangle::from(t);
    let kernels: [(&str, Option<Hit<S>>, bool); 14] = [
        (
            "sphere",
            s.closest_hit(&ray, interval),
            s.any_hit(&ray, interval),
        ),
        (
            "plane",
            p.closest_hit(&ray, interval),
            p.any_hit(&ray, interval),
        ),
        (
            "cramer",
            t.closest_hit_with::<Cramer>(&ray, interval),
            t.any_hit_with::<Cramer>(&ray, interval),
        ),
        (
            "moller_trumbore",
            t.closest_hit_with::<MollerTrumbore>(&ray, interval),
            t.any_hit_with::<MollerTrumbore>(&ray, interval),
        ),
        (
            "projection",
            t.closest_hit_with::<Projection>(&ray, interval),
            t.any_hit_with::<Projection>(&ray, interval),
        ),
        (
            "watertight",
            t.closest_hit_with::<Watertight>(&ray, interval),
            t.any_hit_with::<Watertight>(&ray, interval),
        ),
        (
            "prepared",
            prepared.closest_hit(&ray, interval),
            prepared.any_hit(&ray, interval),
        ),
        (
            "cuboid",
            solid.closest_hit(&ray, interval),
            solid.any_hit(&ray, interval),
        ),
        (
            "disc",
            disc.closest_hit(&ray, interval),
            disc.any_hit(&ray, interval),
        ),
        (
            "cylinder",
            cylinder.closest_hit(&ray, interval),
            cylinder.any_hit(&ray, interval),
        ),
        (
            "capsule",
            capsule.closest_hit(&ray, interval),
            capsule.any_hit(&ray, interval),
        ),
        (
            "oriented_box",
            turned.closest_hit(&ray, interval),
            turned.any_hit(&ray, interval),
        ),
        (
            "cone",
            cone.closest_hit(&ray, interval),
            cone.any_hit(&ray, interval),
        ),
        (
            "bilinear",
            patch.closest_hit(&ray, interval),
            patch.any_hit(&ray, interval),
        ),
    ];
    for (name, closest, any) in kernels {
        if any != closest.is_some() {
            return Err(format!("{name}: any_hit disagrees"));
        }
        if let Some(hit) = closest {
            hit_invariants(interval, &hit).map_err(|e| format!("{name}: {e}"))?;
        }
    }
    Ok(())
}

/// A fixed-point shape against the oracle's `outcome`, for a query inside the domain: hit or
/// miss exactly its answer outside the band, `t` and the normal within the shape's bound.
fn fixed_shape<S: Checked, K: Shape<S> + Measured<S> + core::fmt::Debug>(
    shape: &K,
    ray: &Ray<S>,
    interval: Interval<S>,
    outcome: impl FnOnce() -> Outcome,
    measures: Measures,
) -> Result<(), String> {
    let answer = Answer {
        ray: *ray,
        interval,
        closest: shape.closest_hit(ray, interval),
        any: shape.any_hit(ray, interval),
    };
    check(&answer, &outcome(), measures, &K::ERROR_BOUND)
        .map(|_| ())
        .map_err(|e| format!("{}: {e} for {shape:?} {ray:?} {interval:?}", K::NAME))
}

/// The fixed-point box against the oracle inside the domain: exact decisions and the face's
/// normal, `t` within half a step (its rounding) outside the oracle's band.
fn fixed_cuboid<S: Checked>(
    b: &Cuboid<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Result<(), String>
where
    Cuboid<S>: Measured<S>,
{
    if !(b.min.in_domain() & b.max.in_domain() & ray.admitted(interval)) {
        return Ok(());
    }
    let outcome = || ray_cuboid(&Query::from((*ray, interval)), exact(b.min), exact(b.max));
    fixed_shape(b, ray, interval, outcome, Measures::Cuboid)
}

/// The fixed-point disc against the oracle inside the domain (its centre, radius and ray).
fn fixed_disc<S: Checked>(c: &Disc<S>, ray: &Ray<S>, interval: Interval<S>) -> Result<(), String>
where
    Disc<S>: Measured<S>,
{
    let n = c.normal;
    let valid = (n.x.outside_range() | n.y.outside_range() | n.z.outside_range()) == 0;
    if !(c.center.in_domain() & c.radius.in_domain() & ray.admitted(interval) & valid) {
        return Ok(());
    }
    let outcome = || {
        ray_disc(
            &Query::from((*ray, interval)),
            exact(c.center),
            exact(c.normal),
            c.radius.into(),
        )
    };
    fixed_shape(c, ray, interval, outcome, Measures::Plane)
}

/// The fixed-point cylinder against the oracle inside the domain (its centre, half-height,
/// radius and ray), its normal weighed by its radius as the sphere's.
fn fixed_cylinder<S: Checked>(
    c: &Cylinder<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Result<(), String>
where
    Cylinder<S>: Measured<S>,
{
    let sizes = c.radius.in_domain() & c.half_height.in_domain();
    if !(c.center.in_domain() & sizes & ray.admitted(interval)) {
        return Ok(());
    }
    let measures = Measures::Sphere {
        radius: c.radius.into(),
    };
    fixed_shape(
        c,
        ray,
        interval,
        || cylinder_outcome(c, ray, interval),
        measures,
    )
}

/// The fixed-point cone against the oracle inside the domain (its centre, half-height, radius
/// and ray), its normal weighed by the local radius and incidence ([`Measures::Curved`]).
fn fixed_cone<S: Checked>(c: &Cone<S>, ray: &Ray<S>, interval: Interval<S>) -> Result<(), String>
where
    Cone<S>: Measured<S>,
{
    let sizes = c.radius.in_domain() & c.half_height.in_domain();
    if !(c.center.in_domain() & sizes & ray.admitted(interval)) {
        return Ok(());
    }
    let outcome = || cone_outcome(c, ray, interval);
    fixed_shape(c, ray, interval, outcome, Measures::Curved)
}

/// The fixed-point patch against the oracle inside the domain (its corners and ray).
fn fixed_patch<S: Checked>(
    p: &BilinearPatch<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Result<(), String>
where
    BilinearPatch<S>: Shape<S> + Measured<S>,
{
    let corners = [p.p00, p.p10, p.p01, p.p11];
    if !(corners.iter().all(|c| c.in_domain()) & ray.admitted(interval)) {
        return Ok(());
    }
    let outcome = || ray_bilinear(&Query::from((*ray, interval)), corners.map(exact));
    fixed_shape(p, ray, interval, outcome, Measures::Curved)
}

/// The fixed-point capsule against the oracle inside the domain (its centre, half-length,
/// radius, segment ends and ray), its normal weighed by its radius as the sphere's.
fn fixed_capsule<S: Checked>(
    c: &Capsule<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Result<(), String>
where
    Capsule<S>: Measured<S>,
{
    // `try_new` checks the segment's ends as well.
    let valid = Capsule::try_new(c.center, c.axis, c.half_length, c.radius).is_ok();
    if !(valid & ray.admitted(interval)) {
        return Ok(());
    }
    let measures = Measures::Sphere {
        radius: c.radius.into(),
    };
    fixed_shape(
        c,
        ray,
        interval,
        || capsule_outcome(c, ray, interval),
        measures,
    )
}

/// The fixed-point oriented box against the oracle inside the domain (its centre, axes, half
/// extents and ray; a point out of range is a miss, which the check allows).
fn fixed_oriented_box<S: Checked>(
    b: &OrientedBox<S>,
    ray: &Ray<S>,
    interval: Interval<S>,
) -> Result<(), String>
where
    OrientedBox<S>: Measured<S>,
{
    let axes = b.axes.iter().all(|a| a.in_domain());
    if !(b.center.in_domain() & b.half_extents.in_domain() & axes & ray.admitted(interval)) {
        return Ok(());
    }
    let outcome = || oriented_box_outcome(b, ray, interval);
    fixed_shape(b, ray, interval, outcome, Measures::Cuboid)
}

/// A small scene of arbitrary spheres, planes, triangles, boxes, discs and cylinders.
#[derive(Arbitrary, Debug)]
enum SceneObject {
    Sphere(Sphere<f32>),
    Plane(Plane<f32>),
    Triangle(Triangle<f32>),
    Cuboid(Cuboid<f32>),
    Disc(Disc<f32>),
    Cylinder(Cylinder<f32>),
}

fn scene_case(
    (objects, ray, interval): (Vec<SceneObject>, Ray<f32>, Interval<f32>),
) -> Result<(), String> {
    let objects: Vec<Object<'_, f32>> = objects
        .iter()
        .take(16)
        .map(|o| match *o {
            SceneObject::Sphere(s) => Object::Sphere(s),
            SceneObject::Plane(p) => Object::Plane(p),
            SceneObject::Triangle(t) => Object::Triangle(t),
            SceneObject::Cuboid(c) => Object::Cuboid(c),
            SceneObject::Disc(d) => Object::Disc(d),
            SceneObject::Cylinder(c) => Object::Cylinder(c),
        })
        .collect();
    let scene = Scene::new(&objects);
    let got = scene.closest_hit(&ray, interval);
    if scene.any_hit(&ray, interval) != got.is_some() {
        return Err("scene: any_hit disagrees with closest_hit".into());
    }
    // The brute-force minimum over the objects, first object winning ties.
    let mut best: Option<(Hit<f32>, usize)> = None;
    for (k, o) in objects.iter().enumerate() {
        let hit = match o {
            Object::Sphere(s) => s.closest_hit(&ray, interval),
            Object::Plane(p) => p.closest_hit(&ray, interval),
            Object::Triangle(t) => t.closest_hit(&ray, interval),
            Object::Cuboid(c) => c.closest_hit(&ray, interval),
            Object::Disc(d) => d.closest_hit(&ray, interval),
            Object::Cylinder(c) => c.closest_hit(&ray, interval),
            _ => None,
        };
        if let Some(h) = hit {
            if best.is_none_or(|(b, _)| h.t < b.t) {
                best = Some((h, k));
            }
        }
    }
    if got.map(|g| (g.hit, g.object)) != best {
        return Err(format!(
            "scene: {got:?} is not the brute-force minimum {best:?} of {objects:?} for {ray:?} {interval:?}"
        ));
    }
    if let Some(g) = got {
        hit_invariants(interval, &g.hit).map_err(|e| format!("scene: {e}"))?;
    }
    Ok(())
}

/// An implicit sphere against the analytic one: consistent, valid hits on the surface.
fn implicit_case(
    (s, ray, interval, steps): (Sphere<f64>, Ray<f64>, Interval<f64>, u8),
) -> Result<(), String> {
    fn ball(p: Vec3<f64>) -> f64 {
        p.length_squared() - 1.0
    }
    // The unit sphere, searched with a reach and a step count from the input.
    let reach = s.radius.abs().min(1e6);
    let implicit = Implicit::new(
        ball,
        Search {
            reach,
            steps: u32::from(steps % 64) + 1,
            refinements: 60,
        },
        1e-6,
    );
    let closest = implicit.closest_hit(&ray, interval);
    if implicit.any_hit(&ray, interval) != closest.is_some() {
        return Err("implicit: any_hit disagrees with closest_hit".into());
    }
    if let Some(hit) = closest {
        hit_invariants(interval, &hit).map_err(|e| format!("implicit: {e}"))?;
        // The point lies on the sphere, to the precision the march and refinement allow.
        let off = (hit.point.length() - 1.0).abs();
        let scale = 1.0 + ray.origin.length() + hit.t.abs() * ray.direction.length();
        if !(off <= 1e-6 * scale) {
            return Err(format!(
                "implicit: hit {off:e} off the surface: {hit:?} for {ray:?} {interval:?}, reach {reach}, {steps} steps"
            ));
        }
    }
    Ok(())
}

/// The parametric search's surfaces: a unit sphere by its angles, a ring torus and a bumpy
/// sheet (polynomial, evaluated in the type itself).
fn parametric_surface<S: Checked>(kind: u8) -> fn(S, S) -> Vec3<S> {
    fn round<S: Checked>(p: [f64; 3]) -> Vec3<S> {
        Vec3::new(S::from_f64(p[0]), S::from_f64(p[1]), S::from_f64(p[2]))
    }
    fn ball<S: Checked>(u: S, v: S) -> Vec3<S> {
        let (u, v): (f64, f64) = (u.into(), v.into());
        round([u.sin() * v.cos(), u.sin() * v.sin(), u.cos()])
    }
    fn torus<S: Checked>(u: S, v: S) -> Vec3<S> {
        let (u, v): (f64, f64) = (u.into(), v.into());
        let ring = 1.0 + 0.25 * v.cos();
        round([ring * u.cos(), ring * u.sin(), 0.25 * v.sin()])
    }
    fn sheet<S: Checked>(u: S, v: S) -> Vec3<S> {
        let quarter = S::from_f64(0.25);
        Vec3::new(u, v, quarter * u * v - u * u * quarter)
    }
    match kind % 3 {
        0 => ball::<S>,
        1 => torus::<S>,
        _ => sheet::<S>,
    }
}

/// A parametric surface of the input's rectangle, slope and search (true or not): the two
/// queries agree, a hit's fields are finite with its `t` in the interval and its `(u, v)` in
/// the rectangle, and its residual `|O + tD − X(u, v)|` within the tolerance (up to the
/// rounding of that difference), whatever the input.
#[allow(clippy::type_complexity)]
fn parametric_case<S: Checked>(
    (kind, params, slope, (levels, boxes, newton, tolerance), (ray, interval)): (
        u8,
        [Interval<S>; 2],
        [S; 2],
        (u8, u16, u8, S),
        (Ray<S>, Interval<S>),
    ),
) -> Result<(), String> {
    let search = Subdivision {
        levels: u32::from(levels % 32),
        boxes: u32::from(boxes % 2048),
        newton: u32::from(newton % 32),
        tolerance,
    };
    let x = parametric_surface::<S>(kind);
    let surface = Parametric::new(x, params, slope, search, S::from_f64(1e-4));
    let closest = surface.closest_hit_uv(&ray, interval);
    if surface.any_hit(&ray, interval) != closest.is_some() {
        return Err("parametric: any_hit disagrees with closest_hit".into());
    }
    let Some((hit, [u, v])) = closest else {
        return Ok(());
    };
    hit_invariants(interval, &hit).map_err(|e| format!("parametric: {e}"))?;
    let inside = |p: Interval<S>, x: S| p.min <= x && x <= p.max;
    if !(inside(params[0], u) && inside(params[1], v)) {
        return Err(format!("parametric: ({u:?}, {v:?}) outside {params:?}"));
    }
    let (point, at) = (exact(ray.at(hit.t)), exact(x(u, v)));
    // The kernel's difference is rounded once in the type.
    let residual = (0..3).fold(0f64, |m, i| {
        let rounding = S::EPSILON * point[i].abs().max(at[i].abs());
        m.max((point[i] - at[i]).abs() - rounding)
    });
    let tolerance: f64 = tolerance.into();
    if !(residual <= tolerance) {
        return Err(format!(
            "parametric: residual {residual:e} above the tolerance {tolerance:e}: {hit:?} at ({u:?}, {v:?}) for {ray:?} {interval:?}"
        ));
    }
    Ok(())
}

/// Up to eight triangles and eight rays: [`TriangleBatch`](triangle::TriangleBatch) and
/// [`RayBatch`](triangle::RayBatch) must give exactly the scalar Cramer test's answers.
fn batch_case(
    (tris, rays, interval): (Vec<Triangle<f32>>, Vec<Ray<f32>>, Interval<f32>),
) -> Result<(), String> {
    use triangle::{RayBatch, TriangleBatch};
    let mut batch: TriangleBatch<f32, 8> = TriangleBatch::new();
    let tris: Vec<Triangle<f32>> = tris.into_iter().take(8).collect();
    for &tri in &tris {
        batch
            .push(tri)
            .map_err(|_| String::from("a batch of eight refused a triangle"))?;
    }
    for ray in rays.iter().take(8) {
        let mut expected: Option<(usize, Hit<f32>)> = None;
        for (k, tri) in tris.iter().enumerate() {
            if let Some(hit) = tri.closest_hit_with::<Cramer>(ray, interval) {
                if expected.is_none_or(|(_, best)| hit.t < best.t) {
                    expected = Some((k, hit));
                }
            }
        }
        let got = batch
            .closest_hit_indexed(ray, interval)
            .map(|(hit, k)| (k, hit));
        if got != expected {
            return Err(format!("batch closest hit {got:?}, scalar {expected:?}"));
        }
        if batch.any_hit(ray, interval) != expected.is_some() {
            return Err(format!("batch any hit disagrees with {expected:?}"));
        }
    }
    let mut ray_batch: RayBatch<f32, 8> = RayBatch::new();
    let rays: Vec<Ray<f32>> = rays.into_iter().take(8).collect();
    for &ray in &rays {
        ray_batch
            .push(ray)
            .map_err(|_| String::from("a batch of eight refused a ray"))?;
    }
    for tri in &tris {
        let (closest, any) = (
            ray_batch.closest_hits(tri, interval),
            ray_batch.any_hits(tri, interval),
        );
        for (k, ray) in rays.iter().enumerate() {
            let scalar = tri.closest_hit_with::<Cramer>(ray, interval);
            if closest[k] != scalar || any[k] != scalar.is_some() {
                return Err(format!(
                    "ray batch lane {k}: {:?} / {}, scalar {scalar:?}",
                    closest[k], any[k]
                ));
            }
        }
    }
    Ok(())
}
