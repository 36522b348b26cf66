//! The slab test against the exact oracle (`reference::ray_box`): rays aimed at points on and
//! near a box's faces, edges and corners, from near and far, some along the axes, some with
//! subnormal or zero direction components, over the whole exponent range of each float type and
//! the domain of each fixed-point type, with intervals that end just before or after the box.
//!
//! Floats must never miss an exact hit (the test is conservative); fixed point must agree with
//! the exact answer on every case inside its domain (the others are left out). Run with `--show-output` for the figures the module
//! documentation cites.

mod common;

use common::{Float, Rng, add, exact, scale, sub, vec};
use isect::aabb::{Aabb, SlabRay};
use isect::reference::{Query, ray_box};
use isect::{Interval, Ray};

const CASES: usize = 200_000;

struct Tally {
    cases: usize,
    exact_hits: usize,
    missed: usize,
    extra: usize,
    /// The first case the test got wrong, for the failure message.
    first: Option<String>,
}

/// A scale for one case: floats anywhere in `[2^lo, 2^hi]`, fixed point one (its boxes span a
/// sixteenth of its domain).
fn scale_for<S: Float>(rng: &mut Rng, (lo, hi): (i32, i32)) -> f64 {
    if S::EXACT_HITS {
        1.0
    } else {
        2f64.powi(rng.range(lo as f64, hi as f64) as i32)
    }
}

fn run<S: Float>(exponents: (i32, i32), seed: u64) -> Tally {
    let mut rng = Rng::new(seed);
    let mut tally = Tally {
        cases: 0,
        exact_hits: 0,
        missed: 0,
        extra: 0,
        first: None,
    };
    let domain: f64 = S::DOMAIN.into();
    let (room, reach) = if S::EXACT_HITS {
        (domain / 16.0, 4.0)
    } else {
        (1.0, 1e2)
    };
    for k in 0..CASES {
        let unit = scale_for::<S>(&mut rng, exponents);
        let mut center = scale(rng.in_cube(room), unit);
        // A tenth of the float cases get a direction component whose inverse overflows, along
        // an axis where the box starts at zero, so that the ray can still enter it.
        let (tiny_axis, tiny) = (k % 3, !S::EXACT_HITS && rng.chance(0.1));
        // Flat boxes (zero thickness on an axis) a tenth of the time.
        let half = [0; 3].map(|_| {
            if rng.chance(0.1) {
                0.0
            } else {
                rng.log_range(1e-3, 1.0) * room * unit / 4.0
            }
        });
        if tiny {
            center[tiny_axis] = half[tiny_axis];
        }
        let min = vec::<S>(sub(center, half));
        let max = vec::<S>(add(center, half));
        let (lo, hi) = (exact(min), exact(max));
        // A point on the surface: each coordinate at a face or inside, nudged in or out.
        let mut target = [0; 3].map(|_| 0.0);
        for i in 0..3 {
            let t = rng.unit();
            target[i] = match rng.next_u64() % 3 {
                0 => lo[i],
                1 => hi[i],
                _ => lo[i] + (hi[i] - lo[i]) * t,
            };
            if rng.chance(0.5) {
                target[i] += rng.sign() * rng.log_range(1e-9, 1e-2) * (hi[i] - lo[i] + unit);
            }
        }
        let distance = rng.log_range(1e-2, reach) * room * unit;
        let mut offset = scale(rng.unit_vector(), distance);
        // Along an axis or in a face's plane a quarter of the time.
        for v in offset.iter_mut() {
            if rng.chance(0.15) {
                *v = 0.0;
            }
        }
        let mut origin = vec::<S>(add(target, offset));
        let speed = if S::EXACT_HITS {
            1.0 / distance.max(1e-9)
        } else {
            rng.log_range(1e-3, 1e3) / distance.max(f64::MIN_POSITIVE)
        };
        let mut direction = scale(sub(target, exact(origin)), speed);
        let t_aim = 1.0 / speed;
        if tiny {
            // At the bottom of the exponent range; the origin moved on that axis so that the
            // ray reaches the face at zero near `t_aim`.
            let axis = tiny_axis;
            let d = S::MIN_POSITIVE.into() * rng.log_range(1e-6, 4.0);
            direction[axis] = exact(vec::<S>([d; 3]))[0];
            let mut o = exact(origin);
            o[axis] = -direction[axis] * t_aim * rng.range(0.0, 2.0);
            origin = vec::<S>(o);
        }
        let direction = vec::<S>(direction);
        let ray = Ray::new(origin, direction);
        let (t_min, t_max) = match rng.next_u64() % 4 {
            0 => (0.0, f64::INFINITY),
            1 => (0.0, t_aim * (1.0 + rng.sign() * rng.log_range(1e-8, 1e-1))),
            2 => (
                t_aim * (1.0 + rng.sign() * rng.log_range(1e-8, 1e-1)),
                f64::INFINITY,
            ),
            _ => (-t_aim, t_aim * rng.range(0.0, 2.0)),
        };
        // Empty intervals now and then.
        let (t_min, t_max) = if rng.chance(0.02) {
            (t_max, t_min)
        } else {
            (t_min, t_max)
        };
        let interval = Interval::new(S::round(t_min), S::round(t_max));
        let query = Query::from((ray, interval));
        let Some(truth) = ray_box(&query, lo, hi) else {
            continue;
        };
        // Fixed point is exact inside its domain (and says "may hit" outside it).
        let coordinates = [lo, hi, query.origin, query.direction];
        if S::EXACT_HITS && coordinates.iter().flatten().any(|x| x.abs() > domain) {
            continue;
        }
        let answer = Aabb::new(min, max).hits(&SlabRay::new(&ray), interval);
        tally.cases += 1;
        tally.exact_hits += truth as usize;
        let wrong_miss = truth && !answer;
        let wrong_hit = answer && !truth;
        tally.missed += wrong_miss as usize;
        tally.extra += wrong_hit as usize;
        let wrong = wrong_miss || (S::EXACT_HITS && wrong_hit);
        if wrong && tally.first.is_none() {
            tally.first = Some(format!("{truth}: {min:?}..{max:?}, {ray:?}, {interval:?}"));
        }
    }
    println!(
        "{:<4} cases {:>7}  exact hits {:>7}  missed {}  reported where the exact test misses {} ({:.3} %)",
        S::NAME,
        tally.cases,
        tally.exact_hits,
        tally.missed,
        tally.extra,
        100.0 * tally.extra as f64 / tally.cases as f64
    );
    tally
}

#[test]
fn f32_never_misses_an_exact_hit() {
    let tally = run::<f32>((-140, 120), 1);
    assert_eq!(tally.missed, 0, "{:?}", tally.first);
    assert!(tally.cases > CASES / 2 && tally.exact_hits > tally.cases / 4);
}

#[test]
fn f64_never_misses_an_exact_hit() {
    let tally = run::<f64>((-1000, 1000), 2);
    assert_eq!(tally.missed, 0, "{:?}", tally.first);
    assert!(tally.cases > CASES / 2 && tally.exact_hits > tally.cases / 4);
}

#[test]
fn q16_is_exact() {
    let tally = run::<isect::fixed_point::Q16>((0, 0), 3);
    assert_eq!((tally.missed, tally.extra), (0, 0), "{:?}", tally.first);
    assert!(tally.cases > CASES / 2 && tally.exact_hits > tally.cases / 4);
}

#[test]
fn q24_is_exact() {
    let tally = run::<isect::fixed_point::Q24>((0, 0), 4);
    assert_eq!((tally.missed, tally.extra), (0, 0), "{:?}", tally.first);
    assert!(tally.cases > CASES / 2 && tally.exact_hits > tally.cases / 4);
}
