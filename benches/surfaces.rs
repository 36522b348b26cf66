//! Speed of the surfaces found by search, beside the closed-form kernel, on one sphere: the
//! analytic `Sphere`, the `Implicit` surface `|X|² − 1` (with its gradient) and the
//! `Parametric` sphere by its angles (with its partial derivatives), in `f32` and `f64`:
//! nanoseconds per test, and the parametric search's time over the implicit one's.
//!
//! ```text
//! cargo bench --bench surfaces
//! ```
//!
//! 4,096 rays per workload from 5 to 30 radii away: *hits* aimed within half a radius of the
//! centre, *misses* aimed at random points of a cube 24 radii wide (most miss). The implicit
//! surface marches 64 steps to `t = 40`, refining 40 times; the parametric one subdivides 10
//! levels, at most 1,000 boxes, 10 Newton steps. Each figure is the best of 7 interleaved
//! runs of at least 20 ms. The last column counts the parametric search's work per query on
//! one pass: evaluations of `X`, plus evaluations of its partial derivatives.

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "support/tables.rs"]
mod tables;
#[path = "support/timing.rs"]
mod timing;

use common::{Float, Rng, norm, scale, sub, vec};
use isect::implicit::{Implicit, Search};
use isect::parametric::{Parametric, Subdivision};
use isect::{Interval, Ray, Shape, Sphere, Vec3};
use std::f64::consts::PI;
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

const PAIRS: usize = 4096;

/// Evaluations of the parametric sphere and of its partial derivatives, for the work columns.
static EVALUATIONS: [AtomicUsize; 2] = [AtomicUsize::new(0), AtomicUsize::new(0)];

fn ball<S: Float>(u: S, v: S) -> Vec3<S> {
    EVALUATIONS[0].fetch_add(1, Relaxed);
    let (u, v): (f64, f64) = (u.into(), v.into());
    vec([u.sin() * v.cos(), u.sin() * v.sin(), u.cos()])
}

fn ball_partials<S: Float>(u: S, v: S) -> [Vec3<S>; 2] {
    EVALUATIONS[1].fetch_add(1, Relaxed);
    let (u, v): (f64, f64) = (u.into(), v.into());
    [
        vec([u.cos() * v.cos(), u.cos() * v.sin(), -u.sin()]),
        vec([-u.sin() * v.sin(), u.sin() * v.cos(), 0.0]),
    ]
}

fn level<S: Float>(p: Vec3<S>) -> S {
    p.length_squared() - S::round(1.0)
}

fn gradient<S: Float>(p: Vec3<S>) -> Vec3<S> {
    p + p
}

/// Nanoseconds per test of each shape's closest and any hit on `rays`, interleaved.
fn run<S: Float>(rays: &[Ray<S>], shapes: &[&dyn Shape<S>]) -> Vec<(f64, usize)> {
    let i = Interval::FORWARD;
    let passes: Vec<Box<dyn Fn() -> usize + '_>> = shapes
        .iter()
        .flat_map(|&shape| {
            let closest: Box<dyn Fn() -> usize> = Box::new(move || {
                rays.iter()
                    .filter(|r| black_box(shape.closest_hit(black_box(r), i)).is_some())
                    .count()
            });
            let any: Box<dyn Fn() -> usize> = Box::new(move || {
                rays.iter()
                    .filter(|r| black_box(shape.any_hit(black_box(r), i)))
                    .count()
            });
            [closest, any]
        })
        .collect();
    let passes: Vec<&dyn Fn() -> usize> = passes.iter().map(|p| p.as_ref()).collect();
    timing::interleaved(PAIRS, &passes)
}

fn bench<S: Float>(table: &mut String) {
    let tolerance = if S::NAME == "f32" { 2e-5 } else { 1e-12 };
    let search = Subdivision {
        levels: 10,
        boxes: 1000,
        newton: 10,
        tolerance: S::round(tolerance),
    };
    let angles = [
        Interval::new(S::round(0.0), S::round(PI)),
        Interval::new(S::round(0.0), S::round(2.0 * PI)),
    ];
    let one = S::round(1.0);
    let parametric = Parametric::new(ball::<S>, angles, [one, one], search, S::round(1e-3))
        .with_partials(ball_partials::<S>);
    let march = Search {
        reach: S::round(40.0),
        steps: 64,
        refinements: 40,
    };
    let implicit = Implicit::new(level::<S>, march, S::round(1e-3)).with_gradient(gradient::<S>);
    let sphere = Sphere::new(Vec3::new(S::round(0.0), S::round(0.0), S::round(0.0)), one);
    for (workload, aim) in [("hits", true), ("misses", false)] {
        let mut rng = Rng::new(if aim { 31 } else { 32 });
        let rays: Vec<Ray<S>> = (0..PAIRS)
            .map(|_| {
                let o = scale(rng.unit_vector(), rng.range(5.0, 30.0));
                let target = rng.in_ball(if aim { 0.5 } else { 12.0 });
                let d = sub(target, o);
                Ray::new(vec(o), vec(scale(d, 1.0 / norm(d))))
            })
            .collect();
        let f = run(&rays, &[&sphere, &implicit, &parametric]);
        // The work per query, counted on one pass of each query.
        let work = |query: &dyn Fn(&Ray<S>)| {
            EVALUATIONS.iter().for_each(|e| e.store(0, Relaxed));
            rays.iter().for_each(query);
            [0, 1].map(|k| EVALUATIONS[k].load(Relaxed) as f64 / PAIRS as f64)
        };
        let closest = work(&|r| {
            black_box(parametric.closest_hit(r, Interval::FORWARD));
        });
        let any = work(&|r| {
            black_box(parametric.any_hit(r, Interval::FORWARD));
        });
        let hits = f[0].1 as f64 / PAIRS as f64 * 100.0;
        let agree = [2, 4].map(|k| f[k].1 == f[0].1);
        println!(
            "{} {workload}: sphere {:.1}/{:.1}, implicit {:.1}/{:.1}, parametric {:.1}/{:.1} ns ({hits:.0} % hits; same hit counts: {agree:?})",
            S::NAME,
            f[0].0,
            f[1].0,
            f[2].0,
            f[3].0,
            f[4].0,
            f[5].0
        );
        *table += &format!(
            "| {}, {workload} ({hits:.0} % hits) | {} / {} | {} / {} | {} / {} | {:.2} / {:.2} | {:.0} + {:.0} / {:.0} + {:.0} |\n",
            S::NAME,
            tables::ns(f[0].0),
            tables::ns(f[1].0),
            tables::ns(f[2].0),
            tables::ns(f[3].0),
            tables::ns(f[4].0),
            tables::ns(f[5].0),
            f[4].0 / f[2].0,
            f[5].0 / f[3].0,
            closest[0],
            closest[1],
            any[0],
            any[1],
        );
    }
}

fn main() {
    let mut table = String::from(
        "| type, workload | sphere closest / any | implicit closest / any | parametric closest / any | parametric / implicit | parametric's evaluations of X + partials, closest / any |\n|---|---|---|---|---|---|\n",
    );
    bench::<f32>(&mut table);
    bench::<f64>(&mut table);
    tables::keep(
        "--md",
        "cargo bench --bench surfaces -- --md benches/surfaces.md",
        ": ns per test, one run",
        &table,
    );
}
