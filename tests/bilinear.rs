//! Differential tests: the bilinear patch kernel against the reference oracle.

mod common;

use common::*;
use isect::bilinear::BilinearPatch;
use isect::fixed_point::{Q16, Q24};
use isect::reference::ray_bilinear;
use isect::{ErrorBound, Measured};

#[derive(Clone, Copy, Debug)]
enum Distribution {
    /// Patches of any twist spread over a region; rays aimed near the patch or anywhere.
    Uniform,
    /// Rays aimed at an edge or a corner, moved off it along the surface by 10⁻¹ down to the
    /// type's precision of the patch's size.
    Edges,
    /// Parallelograms, planar quads and nearly planar patches (a twist down to the type's
    /// precision): the quadratic's leading coefficient zero or near it.
    Planar,
    /// Strongly twisted patches, rays near their silhouette (two roots close together) and
    /// origins on the surface.
    Twisted,
    /// Slivers (one side 10⁻¹ to 10⁻⁵ of the other) and patches with a collapsed edge.
    Slivers,
    /// Rays along a ruling (`∂P/∂v` at some `u`) or along an edge, and rays parallel to the
    /// corners' mean plane.
    Rulings,
    /// Uniform cases scaled by a random power of ten.
    Scaled,
}

/// `P(u, v)` of corners `[p00, p10, p01, p11]`.
fn at(p: &[[f64; 3]; 4], u: f64, w: f64) -> [f64; 3] {
    let lerp = |a: [f64; 3], b: [f64; 3], s: f64| add(scale(a, 1.0 - s), scale(b, s));
    lerp(lerp(p[0], p[1], u), lerp(p[2], p[3], u), w)
}

/// `[∂P/∂u, ∂P/∂v]` at `(u, v)`.
fn partials(p: &[[f64; 3]; 4], u: f64, w: f64) -> [[f64; 3]; 2] {
    let pu = add(scale(sub(p[1], p[0]), 1.0 - w), scale(sub(p[3], p[2]), w));
    let pv = add(scale(sub(p[2], p[0]), 1.0 - u), scale(sub(p[3], p[1]), u));
    [pu, pv]
}

/// Corners around `c`: a parallelogram of sides `s1`, `s2` with `p11` moved by `twist`.
fn corners(c: [f64; 3], s1: [f64; 3], s2: [f64; 3], twist: [f64; 3]) -> [[f64; 3]; 4] {
    let p00 = sub(c, scale(add(s1, s2), 0.5));
    let (p10, p01) = (add(p00, s1), add(p00, s2));
    [p00, p10, p01, add(add(p10, s2), twist)]
}

fn generate<S: Float>(rng: &mut Rng, dist: Distribution) -> (BilinearPatch<S>, Case<S>) {
    use Distribution::*;
    let mut scale_by = S::UNIT;
    let c = rng.in_cube(10.0);
    let size = rng.log_range(0.05, 5.0);
    let s1 = scale(rng.unit_vector(), size * rng.range(0.3, 1.0));
    let s2 = scale(rng.unit_vector(), size * rng.range(0.3, 1.0));
    let twist = match dist {
        Planar => match rng.next_u64() % 3 {
            0 => [0.0; 3],
            // In the plane of the sides: a planar quad.
            1 => add(
                scale(s1, rng.range(-0.5, 0.5)),
                scale(s2, rng.range(-0.5, 0.5)),
            ),
            _ => {
                let off = 10f64.powf(-rng.range(1.0, S::digits() + 0.5));
                scale(rng.unit_vector(), size * off)
            }
        },
        Twisted => {
            let n = cross(s1, s2);
            scale(
                n,
                size * rng.range(1.0, 3.0) * rng.sign() / norm(n).max(1e-300),
            )
        }
        _ => scale(rng.unit_vector(), size * rng.range(0.0, 1.5)),
    };
    let mut p = corners(c, s1, s2, twist);
    if matches!(dist, Slivers) {
        if rng.chance(0.3) {
            // A collapsed edge: a triangle.
            let k = (rng.next_u64() % 4) as usize;
            p[k] = p[[1, 0, 3, 2][k]];
        } else {
            let thin = 10f64.powf(-rng.range(1.0, 5.0));
            p = corners(c, s1, scale(s2, thin), scale(twist, thin));
        }
    }
    let inside = |rng: &mut Rng, spill: f64| {
        (
            rng.range(-spill, 1.0 + spill),
            rng.range(-spill, 1.0 + spill),
        )
    };
    let (origin, aim) = match dist {
        Edges => {
            let off = 10f64.powf(-rng.range(1.0, S::digits() + 0.5)) * rng.sign();
            let (u, w) = match rng.next_u64() % 3 {
                0 => (off, rng.unit()),
                1 => (1.0 + off, rng.unit()),
                _ => {
                    let corner = |rng: &mut Rng| if rng.chance(0.5) { -off } else { 1.0 + off };
                    (corner(rng), corner(rng))
                }
            };
            let (u, w) = if rng.chance(0.5) { (u, w) } else { (w, u) };
            let target = at(&p, u, w);
            let o = add(
                target,
                scale(rng.unit_vector(), size * rng.range(1.5, 30.0)),
            );
            (o, target)
        }
        Twisted if rng.chance(0.5) => {
            // Near the silhouette seen from the origin: tangent to the surface at a point.
            let (u, w) = inside(rng, 0.1);
            let target = at(&p, u, w);
            let [pu, pv] = partials(&p, u, w);
            let n = cross(pu, pv);
            let tangent = add(
                scale(pu, rng.range(-1.0, 1.0)),
                scale(pv, rng.range(-1.0, 1.0)),
            );
            let tilt = 10f64.powf(-rng.range(0.0, S::digits() + 0.5)) * rng.sign();
            let along = add(
                scale(tangent, 1.0 / norm(tangent)),
                scale(n, tilt / norm(n)),
            );
            (
                sub(target, scale(along, size * rng.range(1.5, 30.0))),
                target,
            )
        }
        Twisted => {
            // On the surface, or just off it.
            let (u, w) = inside(rng, 0.0);
            let o = at(&p, u, w);
            (o, add(o, rng.unit_vector()))
        }
        Rulings => {
            let (u, w) = inside(rng, 0.2);
            let target = at(&p, u, w);
            let [pu, pv] = partials(&p, u, w);
            let along = match rng.next_u64() % 3 {
                0 => pv,
                1 => sub(p[1], p[0]),
                _ => cross(cross(s1, s2), rng.unit_vector()),
            };
            let along = scale(along, rng.sign() / norm(along).max(1e-300));
            let _ = pu;
            (
                sub(target, scale(along, size * rng.range(1.5, 30.0))),
                target,
            )
        }
        _ => {
            let o = add(c, rng.in_cube(30.0));
            let aim = if rng.chance(0.7) {
                let (u, w) = inside(rng, 0.3);
                at(&p, u, w)
            } else {
                rng.in_cube(30.0)
            };
            (o, aim)
        }
    };
    if matches!(dist, Scaled) {
        scale_by *= 10f64.powf(rng.range(-S::SCALE_EXPONENT, S::SCALE_EXPONENT));
    }
    let s = |a: [f64; 3]| scale(a, scale_by);
    let (direction, t_aim) = S::aim(rng, sub(aim, origin), scale_by);
    let (t_min, t_max) = interval_near(rng, t_aim);
    let patch = BilinearPatch::new(vec(s(p[0])), vec(s(p[1])), vec(s(p[2])), vec(s(p[3])));
    (patch, Case::new(s(origin), direction, t_min, t_max))
}

fn run<S: Float>(dist: Distribution, seed: u64, bound: ErrorBound)
where
    BilinearPatch<S>: isect::Shape<S>,
{
    // Twisted patches put many rays near a silhouette, whose distance from tangency the
    // oracle bounds from below (its discriminant against its terms).
    let share = match dist {
        Distribution::Edges | Distribution::Twisted | Distribution::Rulings => 0.75,
        Distribution::Slivers => 0.5,
        _ => 0.05,
    };
    differential::<S, _>(
        ("bilinear", &format!("{dist:?}")),
        (seed, share),
        bound,
        |rng| generate::<S>(rng, dist),
        |patch, query| {
            ray_bilinear(
                query,
                [patch.p00, patch.p10, patch.p01, patch.p11].map(exact),
            )
        },
        |_| Measures::Curved,
    );
}

shape_tests! {
    BilinearPatch;
    f32_uniform: f32, Uniform, 421;
    f32_edges: f32, Edges, 422;
    f32_planar: f32, Planar, 423;
    f32_twisted: f32, Twisted, 424;
    f32_slivers: f32, Slivers, 425;
    f32_rulings: f32, Rulings, 426;
    f32_scaled: f32, Scaled, 427;
    f64_uniform: f64, Uniform, 431;
    f64_edges: f64, Edges, 432;
    f64_planar: f64, Planar, 433;
    f64_twisted: f64, Twisted, 434;
    f64_slivers: f64, Slivers, 435;
    f64_rulings: f64, Rulings, 436;
    f64_scaled: f64, Scaled, 437;
    q16_uniform: Q16, Uniform, 441;
    q16_edges: Q16, Edges, 442;
    q16_planar: Q16, Planar, 443;
    q16_twisted: Q16, Twisted, 444;
    q16_slivers: Q16, Slivers, 445;
    q16_rulings: Q16, Rulings, 446;
    q24_uniform: Q24, Uniform, 451;
    q24_edges: Q24, Edges, 452;
    q24_planar: Q24, Planar, 453;
    q24_twisted: Q24, Twisted, 454;
    q24_slivers: Q24, Slivers, 455;
    q24_rulings: Q24, Rulings, 456;
}

/// Adversarial cases across the whole exponent range, as `tests/extreme.rs` runs the other
/// kernels (that file's kernel table is per type, fixed point included, where this kernel has
/// none): a unit-scale case near a patch with its lengths scaled by `2^a` and its direction by
/// `2^b` (`a`, `b` over the type's exponent range, subnormals included), some components
/// replaced by values of any exponent (mixed), or all of them (wild). Counted: hits whose
/// `(u, v)` names no point of the patch on the ray's line ([`on_patch`]: none allowed), wrong
/// hits and misses
/// against the oracle outside the band and the misses inside the domain (the oracle's root
/// normal, its `t·D` and its point finite by a factor of sixteen; in the scaled family none
/// of either allowed), `closest_hit`/`any_hit` disagreements and hits at `T` that `[T, T]`
/// misses (none allowed). The oracle's verdicts are figures only where exponents far apart
/// (mixed, wild) leave its degree-six algebra unresolved in 106 bits.
mod extreme {
    use super::*;
    use isect::reference::check::band_margin;
    use isect::{Interval, Ray, Shape};

    /// Fewer in debug builds, which CI also runs.
    const CASES: usize = if cfg!(debug_assertions) {
        30_000
    } else {
        300_000
    };

    /// `closest_hit_uv`, for the float types in turn.
    trait WithUv<S> {
        fn hit_uv(&self, ray: &Ray<S>, interval: Interval<S>) -> Option<(isect::Hit<S>, [S; 2])>;
    }

    macro_rules! with_uv {
        ($($t:ty),*) => {$(
            impl WithUv<$t> for BilinearPatch<$t> {
                fn hit_uv(&self, ray: &Ray<$t>, interval: Interval<$t>) -> Option<(isect::Hit<$t>, [$t; 2])> {
                    self.closest_hit_uv(ray, interval)
                }
            }
        )*};
    }
    with_uv!(f32, f64, Q16, Q24);

    #[derive(Default, Debug)]
    struct Count {
        hits: usize,
        unclear: usize,
        wrong_hits: usize,
        wrong_misses: usize,
        misses_in_domain: usize,
        /// Hits whose point is not the patch's at their own `(u, v)`, whatever the oracle says.
        off_patch: usize,
        examples: Vec<String>,
        disagreements: usize,
        requery_failures: usize,
        first: Vec<String>,
    }

    /// `2^e` for `e` uniform over `exponents`.
    fn power(rng: &mut Rng, (lo, hi): (i32, i32)) -> f64 {
        2f64.powi(lo + (rng.next_u64() % (hi - lo + 1) as u64) as i32)
    }

    /// A value of any exponent in `exponents`, either sign, or zero.
    fn any(rng: &mut Rng, exponents: (i32, i32)) -> f64 {
        if rng.chance(0.03) {
            return 0.0;
        }
        (1.0 + rng.unit()) * power(rng, exponents) * rng.sign()
    }

    fn draw<S: Float>(rng: &mut Rng, exponents: (i32, i32), mix: f64) -> ([[f64; 3]; 4], Case<S>) {
        let c = rng.in_cube(1.0);
        let s1 = scale(rng.unit_vector(), rng.range(0.2, 1.0));
        let s2 = scale(rng.unit_vector(), rng.range(0.2, 1.0));
        let mut p = corners(c, s1, s2, scale(rng.unit_vector(), rng.range(0.0, 1.0)));
        let mut origin = scale(rng.unit_vector(), rng.range(2.0, 6.0));
        let target = at(&p, rng.range(-0.2, 1.2), rng.range(-0.2, 1.2));
        let speed = rng.log_range(0.1, 10.0);
        let mut direction = scale(sub(target, origin), speed);
        let mut t = match rng.next_u64() % 4 {
            0 | 1 => (0.0, f64::INFINITY),
            2 => (rng.range(0.0, 1.0) / speed, rng.range(0.5, 2.0) / speed),
            _ => (-rng.range(0.0, 1.0) / speed, f64::INFINITY),
        };
        let (a, b) = (power(rng, exponents), power(rng, exponents));
        origin = scale(origin, a);
        p = p.map(|q| scale(q, a));
        direction = scale(direction, b);
        t = (t.0 * a / b, t.1 * a / b);
        for x in origin
            .iter_mut()
            .chain(direction.iter_mut())
            .chain(p.iter_mut().flatten())
        {
            if rng.chance(mix) {
                *x = any(rng, exponents);
            }
        }
        if mix == 1.0 && rng.chance(0.5) {
            t = (any(rng, exponents), f64::INFINITY);
        }
        // Rounded to the type here, so that the oracle sees the patch the kernel does.
        let p = p.map(|q| exact::<S>(vec(q)));
        (p, Case::new(origin, direction, t.0, t.1))
    }

    /// The oracle's root representable with room: `t` normal, `t·D` and the point finite by a
    /// factor of sixteen.
    fn in_domain<S: Float>(t: f64, case: &Case<S>, (min, max): (f64, f64)) -> bool {
        let (o, d) = (exact(case.ray.origin), exact(case.ray.direction));
        let fits = |x: f64| x.abs() <= max / 16.0;
        // A zero `t` may be the oracle's underflow of a root the type cannot hold.
        t.abs() >= 2.0 * min && fits(t) && (0..3).all(|i| fits(d[i] * t) && fits(o[i] + d[i] * t))
    }

    /// Whether a hit is a root: the patch's point at the hit's own `(u, v)`, in `[0, 1]²`, lies
    /// on the ray's line within 64ε of the case's largest coordinate and `|t·D|`, over the sine
    /// of the ray's angle with the nearer ruling there (along a ruling, the point's place on it
    /// is that much less determined; along the line, `t`'s error is the oracle's to judge).
    /// Computed on a quarter of every value, so that no difference overflows.
    fn on_patch<S: Float>(
        p: &[[f64; 3]; 4],
        case: &Case<S>,
        (hit, uv): &(isect::Hit<S>, [S; 2]),
    ) -> bool {
        let [u, w]: [f64; 2] = uv.map(Into::into);
        let q = |a: [f64; 3]| scale(a, 0.25);
        let p = p.map(q);
        let (o, d) = (q(exact(case.ray.origin)), exact(case.ray.direction));
        let t: f64 = hit.t.into();
        let big = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let reach = big(&[p.concat(), o.to_vec()].concat()) + big(&d) * t.abs() / 4.0;
        let lerp = |a: [f64; 3], b: [f64; 3], s: f64| add(scale(a, 1.0 - s), scale(b, s));
        let on = lerp(lerp(p[0], p[1], u), lerp(p[2], p[3], u), w);
        let off = sub(on, add(o, scale(d, t / 4.0)));
        // Unit vectors, formed without squaring components of any exponent.
        let unit = |v: [f64; 3]| {
            let v = v.map(|x| x / big(&v));
            scale(v, 1.0 / norm(v))
        };
        let ud = unit(d);
        let across = big(&sub(off, scale(ud, dot(off, ud))));
        let pu = lerp(sub(p[1], p[0]), sub(p[3], p[2]), w);
        let pv = lerp(sub(p[2], p[0]), sub(p[3], p[1]), u);
        let sine = |v: [f64; 3]| norm(cross(ud, unit(v)));
        let steep = sine(pu).min(sine(pv)).min(1.0);
        let inside = (0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&w);
        // Plus the rounding of a subnormal result, which no relative bound covers.
        let tiny: f64 = <S as isect::Exact>::MIN_POSITIVE.into();
        inside && (across == 0.0 || across <= reach / steep * (64.0 * S::EPSILON) + 4.0 * tiny)
    }

    /// Whether a case lies inside a fixed-point type's domain: corners, origin and direction
    /// within `DOMAIN`, the interval's ends valid.
    fn in_fixed_domain<S: Float>(p: &[[f64; 3]; 4], case: &Case<S>) -> bool {
        let d: f64 = S::DOMAIN.into();
        let (o, dir) = (exact(case.ray.origin), exact(case.ray.direction));
        let ends: [f64; 2] = [case.interval.min.into(), case.interval.max.into()];
        let inside = p.iter().chain([&o, &dir]).flatten().all(|x| x.abs() <= d);
        inside && ends.iter().all(|x| !x.is_nan())
    }

    /// The families on `S`, with the wrong misses counted against `domain` (the oracle's
    /// root, the case); `strict`: the mixed and wild families are held to the scaled one's
    /// rule too.
    fn run<S: Float>(
        seed: u64,
        exponents: (i32, i32),
        domain: impl Fn(f64, &[[f64; 3]; 4], &Case<S>) -> bool,
        strict_everywhere: bool,
    ) where
        BilinearPatch<S>: Shape<S> + Measured<S> + WithUv<S>,
    {
        let band = <BilinearPatch<S> as Measured<S>>::ERROR_BOUND.band;
        let mut rng = Rng::new(seed);
        for (family, mix) in [("scaled", 0.0), ("mixed", 0.15), ("wild", 1.0)] {
            let mut n = Count::default();
            for _ in 0..CASES {
                let (p, case) = draw::<S>(&mut rng, exponents, mix);
                let patch = BilinearPatch::new(vec(p[0]), vec(p[1]), vec(p[2]), vec(p[3]));
                let outcome = ray_bilinear(&case.query(), p);
                let with_uv = patch.hit_uv(&case.ray, case.interval);
                let closest = with_uv.map(|(hit, _)| hit);
                let any = patch.any_hit(&case.ray, case.interval);
                n.hits += usize::from(closest.is_some());
                let describe = || format!("{:?} {patch:?}", case.query());
                if any != closest.is_some() {
                    n.disagreements += 1;
                    n.first
                        .push(format!("any {any} vs {closest:?}: {}", describe()));
                }
                if let Some(hit) = closest {
                    let finite =
                        hit.t.is_finite() && hit.point.is_finite() && hit.normal.is_finite();
                    assert!(
                        finite && case.interval.contains(hit.t),
                        "{hit:?}: {}",
                        describe()
                    );
                    let again = patch.closest_hit(&case.ray, Interval::new(hit.t, hit.t));
                    if again.is_none() {
                        n.requery_failures += 1;
                        n.first
                            .push(format!("[T, T] misses {hit:?}: {}", describe()));
                    }
                }
                if !(outcome.invalid || band_margin::<S>(&outcome) >= band) {
                    n.unclear += 1;
                    continue;
                }
                if let Some(found) = &with_uv {
                    if !on_patch(&p, &case, found) {
                        n.off_patch += 1;
                        n.first
                            .push(format!("hit off the patch {found:?}: {}", describe()));
                    }
                }
                match (closest, outcome.hit) {
                    (Some(hit), None) => {
                        n.wrong_hits += 1;
                        n.examples
                            .push(format!("wrong hit {hit:?}: {}", describe()));
                    }
                    (None, Some(r)) => {
                        n.wrong_misses += 1;
                        if domain(r.t, &p, &case) {
                            n.misses_in_domain += 1;
                            n.first
                                .push(format!("wrong miss, t = {:e}: {}", r.t, describe()));
                        }
                    }
                    _ => {}
                }
            }
            println!(
                "bilinear {} extreme {family:<6} cases {CASES} hits {} unclear {} off the patch {} wrong hits {} wrong misses {} (in the domain {}) disagreements {} [T, T] misses {}",
                S::NAME,
                n.hits,
                n.unclear,
                n.off_patch,
                n.wrong_hits,
                n.wrong_misses,
                n.misses_in_domain,
                n.disagreements,
                n.requery_failures
            );
            n.first.truncate(3);
            n.examples.truncate(2);
            if !n.examples.is_empty() {
                println!("  the oracle's misses, first two: {:#?}", n.examples);
            }
            // In the mixed and wild families, exponents far apart leave both the oracle's
            // algebra (106 bits) and the kernel's coefficients unresolved: their wrong misses
            // and the oracle's misses are figures, not failures. A hit off the patch always is.
            let strict = if mix == 0.0 || strict_everywhere {
                n.misses_in_domain + n.wrong_hits
            } else {
                0
            };
            let failures = n.off_patch + strict + n.disagreements + n.requery_failures;
            assert_eq!(failures, 0, "{family}: {:#?}", n.first);
        }
    }

    #[test]
    fn f32_across_its_exponent_range() {
        let limits = (f64::from(f32::MIN_POSITIVE), f64::from(f32::MAX));
        run::<f32>(441, (-149, 127), |t, _, c| in_domain(t, c, limits), false);
    }

    #[test]
    fn f64_across_its_exponent_range() {
        let limits = (f64::MIN_POSITIVE, f64::MAX);
        run::<f64>(442, (-1074, 1023), |t, _, c| in_domain(t, c, limits), false);
    }

    /// The fixed-point types over every bit length they hold, from one step to the range
    /// (beyond the domain, where a query is a miss): every family held to the scaled one's
    /// rule, as the oracle resolves values of 32 bits.
    #[test]
    fn q16_across_its_bit_range() {
        run::<Q16>(443, (-16, 14), |_, p, c| in_fixed_domain(p, c), true);
    }

    #[test]
    fn q24_across_its_bit_range() {
        run::<Q24>(444, (-8, 22), |_, p, c| in_fixed_domain(p, c), true);
    }
}

/// Quad meshes: height fields of `SIDE × SIDE` twisted patches against the oracle's nearest
/// hit over their patches, and rays aimed exactly at the edges and vertices the patches share.
mod quads {
    use super::*;
    use isect::reference::check::Checked;
    use isect::reference::{Outcome, Query};
    use isect::scene::QuadMesh;
    use isect::{Interval, Ray, Shape, Vec3};

    const SIDE: usize = 4;

    /// The quads of a `SIDE × SIDE` grid over vertices numbered row by row.
    fn quads() -> Vec<[u16; 4]> {
        let w = SIDE as u16 + 1;
        let mut q = Vec::new();
        for j in 0..SIDE as u16 {
            for i in 0..SIDE as u16 {
                let a = j * w + i;
                q.push([a, a + 1, a + w + 1, a + w]);
            }
        }
        q
    }

    /// A height field over `[0, SIDE]²` scaled by `size` around `c`, heights up to `relief`
    /// of a cell.
    fn grid(rng: &mut Rng, c: [f64; 3], size: f64, relief: f64) -> Vec<[f64; 3]> {
        let mut v = Vec::new();
        for j in 0..=SIDE {
            for i in 0..=SIDE {
                let z = rng.range(-relief, relief);
                v.push(add(c, scale([i as f64, j as f64, z], size)));
            }
        }
        v
    }

    /// A [`grid`] of random centre, cell size and relief, in the tested type.
    fn random_grid<S: Float>(rng: &mut Rng) -> ([f64; 3], f64, Vec<Vec3<S>>) {
        let size = rng.log_range(0.05, 2.0);
        let c = rng.in_cube(10.0);
        let relief = rng.range(0.0, 1.5);
        let vertices = grid(rng, c, size, relief).into_iter().map(vec).collect();
        (c, size, vertices)
    }

    /// The nearest of the patches' outcomes, with the smallest of their margins (each as a
    /// distance, over the reported outcome's scale).
    fn nearest<S: Float>(query: &Query, patches: &[[[f64; 3]; 4]]) -> Outcome {
        let outcomes: Vec<Outcome> = patches.iter().map(|p| ray_bilinear(query, *p)).collect();
        let t = |o: &Outcome| o.hit.map_or(f64::INFINITY, |h| h.t);
        let pick = outcomes
            .iter()
            .filter(|o| o.hit.is_some())
            .min_by(|a, b| t(a).total_cmp(&t(b)))
            .or_else(|| {
                outcomes
                    .iter()
                    .min_by(|a, b| (a.margin * a.scale).total_cmp(&(b.margin * b.scale)))
            })
            .copied()
            .unwrap();
        let mut closest = outcomes
            .iter()
            .fold(f64::INFINITY, |m, o| m.min(o.margin * o.scale));
        // Two quads crossed at nearly the same `t` (a ray grazing a ridge between them) are
        // two roots near each other, as the oracle counts them within one patch: their
        // distance apart along the ray; in fixed point, where the mesh compares `t` rounded
        // to the step, either is right if they are less than a step apart.
        let mut ts: Vec<f64> = outcomes.iter().filter_map(|o| o.hit.map(|h| h.t)).collect();
        ts.sort_by(f64::total_cmp);
        if let [first, second, ..] = ts[..] {
            let tie = <S as Checked>::FIXED && second - first < S::EPSILON;
            let apart = if tie { 0.0 } else { second - first };
            closest = closest.min(apart * norm(query.direction));
        }
        let gap = outcomes.iter().fold(f64::INFINITY, |m, o| m.min(o.end_gap));
        Outcome {
            margin: closest / pick.scale,
            end_gap: gap,
            ..pick
        }
    }

    fn corners_of(v: &[[f64; 3]], q: [u16; 4]) -> [[f64; 3]; 4] {
        let p = |k: u16| v[usize::from(k)];
        [p(q[0]), p(q[1]), p(q[3]), p(q[2])]
    }

    fn run<S: Float>(seed: u64)
    where
        for<'a> QuadMesh<'a, S>: Shape<S>,
        BilinearPatch<S>: Measured<S>,
    {
        let bound = <BilinearPatch<S> as Measured<S>>::ERROR_BOUND;
        let mut rng = Rng::new(seed);
        let mut tally = Tally::new::<S>("bilinear", "QuadMesh", bound).allow_band(0.3);
        let indices = quads();
        for _ in 0..CASES / 5 {
            let (c, size, vertices) = random_grid::<S>(&mut rng);
            let exact_v: Vec<[f64; 3]> = vertices.iter().map(|&p| exact(p)).collect();
            let mesh = QuadMesh::try_new(&vertices, &indices).unwrap();
            let patches: Vec<_> = indices.iter().map(|&q| corners_of(&exact_v, q)).collect();
            let n = SIDE as f64;
            let target = add(
                c,
                scale(
                    [rng.range(-0.2, n + 0.2), rng.range(-0.2, n + 0.2), 0.0],
                    size,
                ),
            );
            let origin = add(
                target,
                scale(rng.unit_vector(), size * rng.range(2.0, 30.0)),
            );
            let (direction, t_aim) = S::aim(&mut rng, sub(target, origin), 1.0);
            let (t_min, t_max) = interval_near(&mut rng, t_aim);
            let case = Case::<S>::new(origin, direction, t_min, t_max);
            let outcome = nearest::<S>(&case.query(), &patches);
            let closest = mesh.closest_hit(&case.ray, case.interval);
            let any = mesh.any_hit(&case.ray, case.interval);
            let describe = || format!("{:?} {:?}", case.query(), exact_v);
            if let Err(e) = tally.check(&case, closest, any, &outcome, Measures::Curved, &describe)
            {
                panic!("{e}");
            }
        }
        tally.finish();
    }

    #[test]
    fn f32_quad_meshes() {
        run::<f32>(451);
    }

    #[test]
    fn f64_quad_meshes() {
        run::<f64>(452);
    }

    #[test]
    fn q16_quad_meshes() {
        run::<Q16>(455);
    }

    #[test]
    fn q24_quad_meshes() {
        run::<Q24>(456);
    }

    /// Rays from above aimed exactly (in the tested type) at points on the grid's interior
    /// edges and at its interior vertices: the surface is a height field over its square, so a
    /// ray that finds no quad has leaked through it.
    fn leaks<S: Float>(seed: u64)
    where
        for<'a> QuadMesh<'a, S>: Shape<S>,
    {
        let mut rng = Rng::new(seed);
        let indices = quads();
        let (mut rays, mut leaked) = (0, 0);
        for _ in 0..CASES / 10 {
            let (_, size, vertices) = random_grid::<S>(&mut rng);
            let mesh = QuadMesh::try_new(&vertices, &indices).unwrap();
            let w = SIDE + 1;
            let at = |i: usize, j: usize| exact(vertices[j * w + i]);
            for _ in 0..5 {
                // An interior vertex, or a point on an interior edge (the edge is straight).
                let (i, j) = (
                    1 + rng.next_u64() as usize % (SIDE - 1),
                    1 + rng.next_u64() as usize % (SIDE - 1),
                );
                let target = match rng.next_u64() % 3 {
                    0 => at(i, j),
                    1 => {
                        let s = rng.unit();
                        add(scale(at(i, j), 1.0 - s), scale(at(i, j + 1), s))
                    }
                    _ => {
                        let s = rng.unit();
                        add(scale(at(i, j), 1.0 - s), scale(at(i + 1, j), s))
                    }
                };
                let target = exact(vec::<S>(target));
                let above = add(
                    target,
                    scale(
                        add(rng.in_cube(0.5), [0.0, 0.0, 1.0]),
                        size * rng.range(3.0, 30.0),
                    ),
                );
                let ray = Ray::new(vec::<S>(above), vec::<S>(sub(target, above)));
                rays += 1;
                if !mesh.any_hit(&ray, Interval::FORWARD) {
                    leaked += 1;
                }
            }
        }
        println!(
            "{} total bilinear_quads    rays {rays:>8}  leaks {leaked} ({:.3}%)",
            S::NAME,
            100.0 * leaked as f64 / rays as f64
        );
    }

    #[test]
    fn leaks_f32() {
        leaks::<f32>(453);
    }

    #[test]
    fn leaks_f64() {
        leaks::<f64>(454);
    }

    #[test]
    fn leaks_q16() {
        leaks::<Q16>(457);
    }

    #[test]
    fn leaks_q24() {
        leaks::<Q24>(458);
    }
}
