//! The implicit-surface search against an independent f64 oracle on a torus: a dense march of
//! 100,000 steps refined by 200 bisections.

mod common;

use common::*;
use isect::implicit::{Implicit, Search};
use isect::{Interval, Ray, Shape, Vec3};

const R: f64 = 2.0;
const TUBE: f64 = 0.5;

fn torus(p: Vec3<f64>) -> f64 {
    let ring = (p.x * p.x + p.y * p.y).sqrt() - R;
    ring * ring + p.z * p.z - TUBE * TUBE
}

fn torus32(p: Vec3<f32>) -> f32 {
    let ring = (p.x * p.x + p.y * p.y).sqrt() - R as f32;
    ring * ring + p.z * p.z - (TUBE * TUBE) as f32
}

/// The first root of `torus` along the ray in `[0, reach]`, and the length of the chord of the
/// tube it enters (so grazing rays, whose chord is shorter than a search step, can be told).
fn oracle(o: [f64; 3], d: [f64; 3], reach: f64) -> Option<(f64, f64)> {
    let g = |t: f64| torus(Vec3::from(add(o, scale(d, t))));
    let steps = 100_000;
    let mut a = (0.0, g(0.0));
    for k in 1..=steps {
        let t = reach * k as f64 / steps as f64;
        let b = (t, g(t));
        if a.1.signum() != b.1.signum() {
            let (mut lo, mut hi) = (a.0, b.0);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if g(mid).signum() == a.1.signum() {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            let root = 0.5 * (lo + hi);
            // March on to the exit, for the chord.
            let mut exit = root;
            while exit < reach && g(exit + reach / steps as f64).signum() == b.1.signum() {
                exit += reach / steps as f64;
            }
            return Some((root, exit - root));
        }
        a = b;
    }
    None
}

#[test]
fn torus_against_a_dense_f64_search() {
    let reach = 20.0;
    let steps = 400;
    let surface = Implicit::new(
        torus,
        Search {
            reach,
            steps,
            refinements: 80,
        },
        1e-6,
    );
    let surface32 = Implicit::new(
        torus32,
        Search {
            reach: reach as f32,
            steps,
            refinements: 80,
        },
        1e-3,
    );
    let step = reach / steps as f64;
    let mut rng = Rng::new(121);
    let (mut hits, mut grazing, mut checked) = (0, 0, 0);
    let (mut worst64, mut worst32) = (0.0f64, 0.0f64);
    for _ in 0..2_000 {
        let o = scale(rng.unit_vector(), rng.range(4.0, 8.0));
        let target = add(rng.in_ball(2.5), [0.0; 3]);
        let d = scale(sub(target, o), 1.0 / norm(sub(target, o)));
        let ray = Ray::new(Vec3::from(o), Vec3::from(d));
        let got = surface.closest_hit(&ray, Interval::FORWARD);
        assert_eq!(surface.any_hit(&ray, Interval::FORWARD), got.is_some());
        let want = oracle(o, d, reach);
        // A chord shorter than two steps may be stepped over: the documented miss.
        if want.is_some_and(|(_, chord)| chord < 2.0 * step) {
            grazing += 1;
            continue;
        }
        checked += 1;
        match (got, want) {
            (None, None) => {}
            (Some(h), Some((t, _))) => {
                hits += 1;
                assert!((h.t - t).abs() < 1e-9, "{} against {t}", h.t);
                worst64 = worst64.max((h.t - t).abs() / t);
                assert!((h.normal.length() - 1.0).abs() < 1e-12 && h.front_face);
                let ray32 = Ray::new(vec::<f32>(o), vec::<f32>(d));
                let h32 = surface32
                    .closest_hit(&ray32, Interval::FORWARD)
                    .expect("f32 finds it too");
                let err32 = (f64::from(h32.t) - t).abs() / t;
                assert!(err32 < 1e-4, "f32 {} against {t}", h32.t);
                worst32 = worst32.max(err32);
            }
            (g, w) => panic!("implicit {g:?}, oracle {w:?}"),
        }
    }
    println!(
        "torus: {checked} rays checked ({hits} hits), {grazing} grazing rays skipped; worst relative t error f64 {worst64:.1e}, f32 {worst32:.1e}"
    );
    assert!(hits > 500 && checked > 1500);
}
