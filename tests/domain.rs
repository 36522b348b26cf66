//! The fixed-point domains: at their corners no intermediate may overflow, so every query
//! agrees with the oracle exactly as inside; beyond them the checked constructors refuse.
//!
//! CI runs this file in release builds too (`cargo test --release --test domain`), where an
//! unchecked fixed-point overflow would wrap instead of panicking.

mod common;

use common::*;
use isect::bilinear::BilinearPatch;
use isect::capsule::Capsule;
use isect::cone::Cone;
use isect::cuboid::Cuboid;
use isect::cylinder::Cylinder;
use isect::disc::Disc;
use isect::fixed_point::{Q16, Q24};
use isect::oriented_box::OrientedBox;
use isect::reference::{
    ray_bilinear, ray_capsule, ray_cone, ray_cuboid, ray_cylinder, ray_disc, ray_oriented_box,
    ray_plane, ray_sphere, ray_triangle,
};
use isect::triangle::{Cramer, MollerTrumbore, PreparedTriangle, Projection, Triangle, Watertight};
use isect::{ErrorBound, InputError, Measured, Plane, Ray, Scalar, Shape, Sphere};

const CORNER_CASES: usize = 100_000;

/// A value at or near a corner of `[−d, d]`: the ends, one step inside, zero, halves, or any.
fn corner(rng: &mut Rng, d: f64) -> f64 {
    match rng.next_u64() % 6 {
        0 => d * rng.sign(),
        1 => (d - 1.0) * rng.sign(),
        2 => 0.0,
        3 => d / 2.0 * rng.sign(),
        _ => rng.range(-d, d),
    }
}

fn corner_vec(rng: &mut Rng, d: f64) -> [f64; 3] {
    [corner(rng, d), corner(rng, d), corner(rng, d)]
}

fn domain<S: Float>() -> f64 {
    S::DOMAIN.into()
}

/// A ray from a corner towards a point on the shape, with a direction of up to the domain's
/// magnitude per component; `aim` is that point.
fn corner_ray<S: Float>(rng: &mut Rng, aim: [f64; 3], d: f64) -> Case<S> {
    let origin = corner_vec(rng, d);
    let offset = sub(aim, origin);
    let largest = offset.iter().fold(0.0f64, |m, x| m.max(x.abs())).max(1.0);
    // Scale the offset so its largest component is a corner value of the domain.
    let reach = match rng.next_u64() % 3 {
        0 => d,
        1 => 1.0,
        _ => rng.range(1.0, d),
    };
    Case::new(origin, scale(offset, reach / largest), 0.0, f64::INFINITY)
}

fn spheres<S: Float>(seed: u64, bound: ErrorBound) {
    let d = domain::<S>();
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>("sphere", "Corners", bound).allow_band(0.5);
    for _ in 0..CORNER_CASES {
        let radius = match rng.next_u64() % 3 {
            0 => d,
            1 => 1.0,
            _ => rng.range(1.0, d),
        };
        let center = corner_vec(&mut rng, d);
        let sphere = Sphere::try_new(vec(center), S::round(radius)).unwrap();
        let aim = add(
            exact(sphere.center),
            scale(rng.unit_vector(), radius * rng.range(0.0, 1.2)),
        );
        let case = corner_ray::<S>(&mut rng, aim, d);
        let outcome = ray_sphere(&case.query(), exact(sphere.center), sphere.radius.into());
        let closest = sphere.closest_hit(&case.ray, case.interval);
        let any = sphere.any_hit(&case.ray, case.interval);
        let shape = Measures::Sphere {
            radius: sphere.radius.into(),
        };
        let describe = || format!("{sphere:?} {:?}", case.ray);
        tally
            .check(&case, closest, any, &outcome, shape, &describe)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    tally.finish();
}

fn planes<S: Float>(seed: u64, bound: ErrorBound) {
    let d = domain::<S>();
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>("plane", "Corners", bound).allow_band(0.5);
    for _ in 0..CORNER_CASES {
        let normal = corner_vec(&mut rng, d);
        let offset = corner(&mut rng, d);
        let Ok(plane) = Plane::try_new(vec(normal), S::round(offset)) else {
            continue;
        };
        let aim = corner_vec(&mut rng, d);
        let case = corner_ray::<S>(&mut rng, aim, d);
        let outcome = ray_plane(&case.query(), exact(plane.normal), plane.offset.into());
        let closest = plane.closest_hit(&case.ray, case.interval);
        let any = plane.any_hit(&case.ray, case.interval);
        let describe = || format!("{plane:?} {:?}", case.ray);
        tally
            .check(&case, closest, any, &outcome, Measures::Plane, &describe)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    tally.finish();
}

fn cuboids<S: Float>(seed: u64, bound: ErrorBound) {
    let d = domain::<S>();
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>("cuboid", "Corners", bound).allow_band(0.5);
    for _ in 0..CORNER_CASES {
        let (a, b) = (corner_vec(&mut rng, d), corner_vec(&mut rng, d));
        let lo = [0, 1, 2].map(|i| a[i].min(b[i]));
        let hi = [0, 1, 2].map(|i| a[i].max(b[i]));
        let cuboid = Cuboid::try_new(vec(lo), vec(hi)).unwrap();
        let aim = [0, 1, 2].map(|i| lo[i] + (hi[i] - lo[i]) * rng.range(-0.2, 1.2));
        let case = corner_ray::<S>(&mut rng, aim, d);
        let outcome = ray_cuboid(&case.query(), exact(cuboid.min), exact(cuboid.max));
        let closest = cuboid.closest_hit(&case.ray, case.interval);
        let any = cuboid.any_hit(&case.ray, case.interval);
        let describe = || format!("{cuboid:?} {:?}", case.ray);
        tally
            .check(&case, closest, any, &outcome, Measures::Cuboid, &describe)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    tally.finish();
}

fn discs<S: Float>(seed: u64, bound: ErrorBound) {
    let d = domain::<S>();
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>("disc", "Corners", bound).allow_band(0.5);
    for _ in 0..CORNER_CASES {
        let radius = match rng.next_u64() % 3 {
            0 => d,
            1 => 1.0,
            _ => rng.range(1.0, d),
        };
        let (center, normal) = (corner_vec(&mut rng, d), corner_vec(&mut rng, d));
        let Ok(disc) = Disc::try_new(vec(center), vec(normal), S::round(radius)) else {
            continue;
        };
        let n = exact(disc.normal);
        let aim = add(
            exact(disc.center),
            scale(
                perpendicular(&mut rng, scale(n, 1.0 / norm(n))),
                radius * rng.range(0.0, 1.2),
            ),
        );
        let case = corner_ray::<S>(&mut rng, aim, d);
        let outcome = ray_disc(&case.query(), exact(disc.center), n, disc.radius.into());
        let closest = disc.closest_hit(&case.ray, case.interval);
        let any = disc.any_hit(&case.ray, case.interval);
        let describe = || format!("{disc:?} {:?}", case.ray);
        tally
            .check(&case, closest, any, &outcome, Measures::Plane, &describe)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    tally.finish();
}

fn cylinders<S: Float>(seed: u64, bound: ErrorBound) {
    let d = domain::<S>();
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>("cylinder", "Corners", bound).allow_band(0.5);
    let size = |rng: &mut Rng| match rng.next_u64() % 3 {
        0 => d,
        1 => 1.0,
        _ => rng.range(1.0, d),
    };
    for _ in 0..CORNER_CASES {
        let (h, r) = (size(&mut rng), size(&mut rng));
        let axis = isect::Axis::ALL[(rng.next_u64() % 3) as usize];
        let center = corner_vec(&mut rng, d);
        let Ok(cyl) = Cylinder::try_new(vec(center), axis, S::round(h), S::round(r)) else {
            continue;
        };
        let aim = add(
            exact(cyl.center),
            [0; 3].map(|_| r.max(h) * rng.range(-1.2, 1.2)),
        );
        let case = corner_ray::<S>(&mut rng, aim, d);
        let outcome = ray_cylinder(
            &case.query(),
            exact(cyl.center),
            axis as usize,
            cyl.half_height.into(),
            cyl.radius.into(),
        );
        let closest = cyl.closest_hit(&case.ray, case.interval);
        let any = cyl.any_hit(&case.ray, case.interval);
        let describe = || format!("{cyl:?} {:?}", case.ray);
        let measures = Measures::Sphere {
            radius: cyl.radius.into(),
        };
        tally
            .check(&case, closest, any, &outcome, measures, &describe)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    tally.finish();
}

fn cones<S: Float>(seed: u64, bound: ErrorBound) {
    let d = domain::<S>();
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>("cone", "Corners", bound).allow_band(0.5);
    let size = |rng: &mut Rng| match rng.next_u64() % 3 {
        0 => d,
        1 => 1.0,
        _ => rng.range(1.0, d),
    };
    for _ in 0..CORNER_CASES {
        let (h, r) = (size(&mut rng), size(&mut rng));
        let axis = isect::Axis::ALL[(rng.next_u64() % 3) as usize];
        let center = corner_vec(&mut rng, d);
        let Ok(cone) = Cone::try_new(vec(center), axis, S::round(h), S::round(r)) else {
            continue;
        };
        let aim = add(
            exact(cone.center),
            [0; 3].map(|_| r.max(h) * rng.range(-1.2, 1.2)),
        );
        let case = corner_ray::<S>(&mut rng, aim, d);
        let outcome = ray_cone(
            &case.query(),
            exact(cone.center),
            axis as usize,
            cone.half_height.into(),
            cone.radius.into(),
        );
        let closest = cone.closest_hit(&case.ray, case.interval);
        let any = cone.any_hit(&case.ray, case.interval);
        let describe = || format!("{cone:?} {:?}", case.ray);
        let measures = Measures::Curved;
        tally
            .check(&case, closest, any, &outcome, measures, &describe)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    tally.finish();
}

/// Patches of four domain corners (or one corner and sides of up to the domain's size), rays
/// from a corner at a point of the patch or near it.
fn patches<S: Float>(seed: u64, bound: ErrorBound)
where
    BilinearPatch<S>: Shape<S>,
{
    let d = domain::<S>();
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>("bilinear", "Corners", bound).allow_band(0.5);
    for _ in 0..CORNER_CASES {
        let p = if rng.chance(0.5) {
            [0; 4].map(|_| corner_vec(&mut rng, d))
        } else {
            let p00 = corner_vec(&mut rng, d);
            let clamp = |v: [f64; 3]| v.map(|x| x.clamp(-d, d));
            let near =
                |rng: &mut Rng| clamp(add(p00, scale(rng.unit_vector(), rng.log_range(1.0, d))));
            [p00, near(&mut rng), near(&mut rng), near(&mut rng)]
        };
        let p = p.map(|c| exact::<S>(vec(c)));
        let patch = BilinearPatch::new(vec(p[0]), vec(p[1]), vec(p[2]), vec(p[3]));
        let (u, w) = (rng.range(-0.2, 1.2), rng.range(-0.2, 1.2));
        let lerp = |a: [f64; 3], b: [f64; 3], s: f64| add(scale(a, 1.0 - s), scale(b, s));
        let aim = lerp(lerp(p[0], p[1], u), lerp(p[2], p[3], u), w);
        let case = corner_ray::<S>(&mut rng, aim, d);
        let outcome = ray_bilinear(&case.query(), p);
        let closest = patch.closest_hit(&case.ray, case.interval);
        let any = patch.any_hit(&case.ray, case.interval);
        let describe = || format!("{patch:?} {:?}", case.ray);
        tally
            .check(&case, closest, any, &outcome, Measures::Curved, &describe)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    tally.finish();
}

fn capsules<S: Float>(seed: u64, bound: ErrorBound) {
    let d = domain::<S>();
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>("capsule", "Corners", bound).allow_band(0.5);
    let size = |rng: &mut Rng| match rng.next_u64() % 3 {
        0 => d,
        1 => 1.0,
        _ => rng.range(1.0, d),
    };
    let mut built = 0;
    for _ in 0..CORNER_CASES {
        let (h, r) = (size(&mut rng), size(&mut rng));
        let axis = isect::Axis::ALL[(rng.next_u64() % 3) as usize];
        let center = corner_vec(&mut rng, d);
        // `try_new` refuses a segment whose ends leave the domain.
        let Ok(cap) = Capsule::try_new(vec(center), axis, S::round(h), S::round(r)) else {
            continue;
        };
        built += 1;
        let aim = add(
            exact(cap.center),
            [0; 3].map(|_| (r + h) * rng.range(-1.2, 1.2)),
        );
        let case = corner_ray::<S>(&mut rng, aim, d);
        let outcome = ray_capsule(
            &case.query(),
            exact(cap.center),
            axis as usize,
            cap.half_length.into(),
            cap.radius.into(),
        );
        let closest = cap.closest_hit(&case.ray, case.interval);
        let any = cap.any_hit(&case.ray, case.interval);
        let describe = || format!("{cap:?} {:?}", case.ray);
        let measures = Measures::Sphere {
            radius: cap.radius.into(),
        };
        tally
            .check(&case, closest, any, &outcome, measures, &describe)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    assert!(built > CORNER_CASES / 10, "{built} capsules in the domain");
    tally.finish();
}

/// Oriented boxes at the corners: turned at random, the half extents a corner size. Those
/// whose bounding box leaves the domain (`try_new` refuses them) are queried too, built
/// unchecked: their hits may lie out of the type's range, where they must miss.
fn oriented_boxes<S: Float>(seed: u64, bound: ErrorBound) {
    let d = domain::<S>();
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>("oriented_box", "Corners", bound).allow_band(0.5);
    let size = |rng: &mut Rng| match rng.next_u64() % 3 {
        0 => d,
        1 => 1.0,
        _ => rng.range(1.0, d),
    };
    let mut checked = 0;
    for _ in 0..CORNER_CASES {
        let h = [0; 3].map(|_| size(&mut rng));
        let quarter = rng.chance(0.3);
        let axes = rotation(&mut rng, quarter).map(vec::<S>);
        let center = vec(corner_vec(&mut rng, d));
        let half = vec(h);
        let b = match OrientedBox::try_new(center, axes, half) {
            Ok(b) => {
                checked += 1;
                b
            }
            Err(InputError::OutOfDomain) => OrientedBox::new(center, axes, half),
            Err(e) => panic!("{e} for {center:?} {axes:?} {half:?}"),
        };
        let local = [0, 1, 2].map(|i| h[i] * rng.range(-1.2, 1.2));
        let aim = (0..3).fold(exact(b.center), |p, i| {
            add(p, scale(exact(axes[i]), local[i]))
        });
        let case = corner_ray::<S>(&mut rng, aim, d);
        let outcome = ray_oriented_box(
            &case.query(),
            exact(b.center),
            b.axes.map(exact),
            exact(b.half_extents),
        );
        let closest = b.closest_hit(&case.ray, case.interval);
        let any = b.any_hit(&case.ray, case.interval);
        let describe = || format!("{b:?} {:?}", case.ray);
        tally
            .check(&case, closest, any, &outcome, Measures::Cuboid, &describe)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    assert!(
        checked > CORNER_CASES / 40,
        "{checked} boxes accepted by try_new"
    );
    tally.finish();
}

fn triangles<S: Float, K: TriangleKernel<S>>(seed: u64) {
    triangles_within::<S, K>(seed, K::ERROR_BOUND, domain::<S>());
}

/// The triangle corners of `[−d, d]`, for a test whose precision holds on a smaller domain.
fn triangles_within<S: Float, K: TriangleKernel<S>>(seed: u64, bound: ErrorBound, d: f64) {
    let name = K::NAME;
    let mut rng = Rng::new(seed);
    let mut tally = Tally::new::<S>(name, "Corners", bound).allow_band(0.5);
    for _ in 0..CORNER_CASES {
        let [a, b, c] = [0; 3].map(|_| corner_vec(&mut rng, d));
        let Ok(tri) = Triangle::try_new(vec(a), vec(b), vec(c)) else {
            continue;
        };
        let [a, b, c] = [tri.v0, tri.v1, tri.v2].map(exact);
        let (u, v) = (rng.range(-0.2, 1.2), rng.range(-0.2, 1.2));
        let aim = add(a, add(scale(sub(b, a), u), scale(sub(c, a), v)));
        let case = corner_ray::<S>(&mut rng, aim, d);
        let outcome = ray_triangle(&case.query(), [a, b, c], isect::triangle::Culling::Off);
        let (closest, any) = K::answer(&tri, &case.ray, case.interval);
        let describe = || format!("{tri:?} {:?}", case.ray);
        tally
            .check(
                &case,
                closest,
                any,
                &outcome,
                Measures::triangle(&tri),
                &describe,
            )
            .unwrap_or_else(|e| panic!("{e}"));
    }
    tally.finish();
}

#[test]
fn q16_corners() {
    spheres::<Q16>(91, Sphere::<Q16>::ERROR_BOUND);
    planes::<Q16>(92, Plane::<Q16>::ERROR_BOUND);
    cuboids::<Q16>(98, Cuboid::<Q16>::ERROR_BOUND);
    discs::<Q16>(99, Disc::<Q16>::ERROR_BOUND);
    cylinders::<Q16>(100, Cylinder::<Q16>::ERROR_BOUND);
    cones::<Q16>(202, Cone::<Q16>::ERROR_BOUND);
    patches::<Q16>(203, BilinearPatch::<Q16>::ERROR_BOUND);
    capsules::<Q16>(200, Capsule::<Q16>::ERROR_BOUND);
    oriented_boxes::<Q16>(201, OrientedBox::<Q16>::ERROR_BOUND);
    triangles::<Q16, MollerTrumbore>(93);
    triangles::<Q16, Cramer>(94);
    triangles::<Q16, Projection>(95);
    triangles::<Q16, Watertight>(96);
    triangles::<Q16, PreparedTriangle<Q16>>(97);
}

#[test]
fn q24_corners() {
    spheres::<Q24>(101, Sphere::<Q24>::ERROR_BOUND);
    planes::<Q24>(102, Plane::<Q24>::ERROR_BOUND);
    cuboids::<Q24>(108, Cuboid::<Q24>::ERROR_BOUND);
    discs::<Q24>(109, Disc::<Q24>::ERROR_BOUND);
    cylinders::<Q24>(110, Cylinder::<Q24>::ERROR_BOUND);
    cones::<Q24>(212, Cone::<Q24>::ERROR_BOUND);
    patches::<Q24>(213, BilinearPatch::<Q24>::ERROR_BOUND);
    capsules::<Q24>(210, Capsule::<Q24>::ERROR_BOUND);
    oriented_boxes::<Q24>(211, OrientedBox::<Q24>::ERROR_BOUND);
    triangles::<Q24, MollerTrumbore>(103);
    triangles::<Q24, Cramer>(104);
    triangles::<Q24, Projection>(105);
    // The watertight test's per-ray shear is a quotient kept to Q96.32's 32 fractional bits:
    // with directions of domain size (not the unit length the docs ask for) its t errs more.
    let long_directions = ErrorBound {
        t: 13.0 / 256.0,
        ..<Watertight as Measured<Q24>>::ERROR_BOUND
    };
    triangles_within::<Q24, Watertight>(106, long_directions, domain::<Q24>());
    // A prepared Q24 triangle keeps its edge normals, of size 1/length, to 32 fractional
    // bits: its precision holds for triangles up to about 2¹² units (see triangle/prepared.rs).
    let small = 4096.0;
    triangles_within::<Q24, PreparedTriangle<Q24>>(
        107,
        PreparedTriangle::<Q24>::ERROR_BOUND,
        small,
    );
}

#[test]
fn constructors_refuse_values_beyond_the_domain() {
    fn check<S: Float>() {
        let d = domain::<S>();
        let step = S::EPSILON;
        let inside = vec::<S>([d, -d, d]);
        let outside = vec::<S>([d + step, 0.0, 0.0]);
        let one = vec::<S>([1.0, 0.0, 0.0]);
        assert!(Ray::try_new(inside, inside).is_ok());
        assert_eq!(Ray::try_new(outside, one), Err(InputError::OutOfDomain));
        assert_eq!(Ray::try_new(one, outside), Err(InputError::OutOfDomain));
        assert_eq!(Ray::try_new(one, vec([0.0; 3])), Err(InputError::Zero));
        assert!(Sphere::try_new(inside, S::round(d)).is_ok());
        assert_eq!(
            Sphere::try_new(inside, S::round(d + step)),
            Err(InputError::OutOfDomain)
        );
        assert_eq!(
            Sphere::try_new(outside, S::round(1.0)),
            Err(InputError::OutOfDomain)
        );
        assert_eq!(
            Sphere::try_new(inside, S::round(0.0)),
            Err(InputError::NonPositiveRadius)
        );
        assert!(Plane::try_new(inside, S::round(-d)).is_ok());
        assert_eq!(
            Plane::try_new(outside, S::round(0.0)),
            Err(InputError::OutOfDomain)
        );
        assert_eq!(
            Plane::try_new(one, S::round(d + step)),
            Err(InputError::OutOfDomain)
        );
        assert_eq!(
            Plane::try_new(vec([0.0; 3]), S::round(1.0)),
            Err(InputError::Zero)
        );
        let (a, b) = (vec::<S>([-d, -d, -d]), vec::<S>([d, -d, -d]));
        assert!(Triangle::try_new(a, b, vec([-d, d, d])).is_ok());
        assert_eq!(
            Triangle::try_new(a, b, outside),
            Err(InputError::OutOfDomain)
        );
        assert_eq!(
            Triangle::try_new(a, b, vec([0.0, -d, -d])),
            Err(InputError::Degenerate)
        );
        let invalid = S::round(f64::NAN);
        assert_eq!(Sphere::try_new(inside, invalid), Err(InputError::NotFinite));
    }
    check::<Q16>();
    check::<Q24>();
}

#[test]
fn the_q16_domain_is_a_world_of_at_least_a_hundred_units() {
    assert!(domain::<Q16>() >= 100.0 && domain::<Q24>() >= 100.0);
    // One step below 2¹³ and 2²⁰: the kernels' check is a power-of-two range.
    let d: f64 = Q16::DOMAIN.into();
    assert_eq!(d, 8192.0 - 1.0 / 65536.0);
    let d: f64 = Q24::DOMAIN.into();
    assert_eq!(d, 1048576.0 - 1.0 / 256.0);
    assert!(domain::<Q16>() >= 4096.0 && domain::<Q24>() >= 524_288.0);
}
