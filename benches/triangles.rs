//! Speed of the five triangle tests: nanoseconds per ray–triangle test.
//!
//! ```text
//! cargo bench --bench triangles
//! ```
//!
//! Two workloads of 4,096 (ray, triangle) pairs each: *hits*, rays aimed inside their triangle
//! (all hit), and *misses*, rays aimed anywhere in a box five times its size (2 % hit). Each figure is
//! the best of 7 timed runs of at least 20 ms. The watertight test is timed twice: with its
//! per-ray setup in every query (`Watertight`), and with the setup done once per ray outside the
//! loop (`WatertightRay`), as a scene that tests one ray against many triangles would.
//!
//! The batch rows test ray `j` against the `N` triangles of its group of `N` pairs (one of them
//! the triangle it was aimed at), and triangle `k` against the `N` rays of its group, with the
//! batch types and with the scalar Cramer test in a loop; figures are per ray–triangle test.

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "support/tables.rs"]
mod tables;
#[path = "support/timing.rs"]
mod timing;

use common::{Float, Rng, add, scale, sub, vec};
use isect::triangle::{
    Cramer, MollerTrumbore, PreparedTriangle, Projection, RayBatch, Triangle, TriangleBatch,
    TriangleTest, Watertight, WatertightRay,
};
use isect::{Interval, Ray, Shape};
use std::hint::black_box;

const PAIRS: usize = 4096;

/// One timed pass over the workload, returning the number of hits.
type Pass<'a> = Box<dyn FnMut() -> usize + 'a>;

fn workload<S: Float>(seed: u64, aim_inside: bool) -> (Vec<Triangle<S>>, Vec<Ray<S>>) {
    let mut rng = Rng::new(seed);
    let mut tris = Vec::with_capacity(PAIRS);
    let mut rays = Vec::with_capacity(PAIRS);
    for _ in 0..PAIRS {
        let c = rng.in_cube(10.0);
        let v = [0; 3].map(|_| add(c, rng.in_ball(2.0)));
        let (a, b) = if aim_inside {
            let (a, b) = (rng.unit(), rng.unit());
            if a + b > 1.0 {
                (1.0 - a, 1.0 - b)
            } else {
                (a, b)
            }
        } else {
            (rng.range(-2.0, 3.0), rng.range(-2.0, 3.0))
        };
        let target = add(
            v[0],
            add(scale(sub(v[1], v[0]), a), scale(sub(v[2], v[0]), b)),
        );
        let origin = add(target, scale(rng.unit_vector(), rng.range(2.0, 20.0)));
        tris.push(Triangle::new(vec(v[0]), vec(v[1]), vec(v[2])));
        rays.push(Ray::new(vec(origin), vec(sub(target, origin))));
    }
    (tris, rays)
}

/// Nanoseconds per test over the workload.
fn time(pass: impl FnMut() -> usize) -> (f64, usize) {
    timing::per_test(PAIRS, pass)
}

fn by<S: Float, M: TriangleTest>(tris: &[Triangle<S>], rays: &[Ray<S>], full: bool) -> usize {
    let i = Interval::FORWARD;
    let hit = |(t, r): (&Triangle<S>, &Ray<S>)| {
        if full {
            black_box(t)
                .closest_hit_with::<M>(black_box(r), i)
                .is_some()
        } else {
            black_box(t).any_hit_with::<M>(black_box(r), i)
        }
    };
    tris.iter().zip(rays).filter(|&p| hit(p)).count()
}

/// One figure: type, workload, query, test and nanoseconds per test.
type Figure = (&'static str, &'static str, &'static str, &'static str, f64);

fn bench<S: Float>(figures: &mut Vec<Figure>)
where
    PreparedTriangle<S>: From<Triangle<S>>,
{
    for (name, aim_inside) in [("hits", true), ("misses", false)] {
        let (tris, rays) = workload::<S>(7, aim_inside);
        let prepared: Vec<PreparedTriangle<S>> = tris.iter().map(|&t| t.into()).collect();
        let shear: Vec<_> = rays
            .iter()
            .map(|r| WatertightRay::try_new(r).unwrap())
            .collect();
        let i = Interval::FORWARD;
        for full in [true, false] {
            let query = if full { "closest_hit" } else { "any_hit" };
            let rows: [(&str, Pass); 6] = [
                (
                    "MollerTrumbore",
                    Box::new(|| by::<S, MollerTrumbore>(&tris, &rays, full)),
                ),
                ("Cramer", Box::new(|| by::<S, Cramer>(&tris, &rays, full))),
                (
                    "Projection",
                    Box::new(|| by::<S, Projection>(&tris, &rays, full)),
                ),
                (
                    "Watertight",
                    Box::new(|| by::<S, Watertight>(&tris, &rays, full)),
                ),
                (
                    "WatertightRay",
                    Box::new(|| {
                        let hit = |(t, w): (&Triangle<S>, &WatertightRay<S>)| {
                            let w = black_box(w);
                            if full {
                                w.closest_hit(t, i).is_some()
                            } else {
                                w.any_hit(t, i)
                            }
                        };
                        tris.iter().zip(&shear).filter(|&p| hit(p)).count()
                    }),
                ),
                (
                    "PreparedTriangle",
                    Box::new(|| {
                        let hit = |(t, r): (&PreparedTriangle<S>, &Ray<S>)| {
                            let t = black_box(t);
                            if full {
                                t.closest_hit(r, i).is_some()
                            } else {
                                t.any_hit(r, i)
                            }
                        };
                        prepared.iter().zip(&rays).filter(|&p| hit(p)).count()
                    }),
                ),
            ];
            for (method, mut pass) in rows {
                let (ns, hits) = time(&mut pass);
                figures.push((S::NAME, name, query, method, ns));
                println!(
                    "{:<4} {:<7} {:<12} {:<17} {:>6.2} ns/test  ({:.0} % hits)",
                    S::NAME,
                    name,
                    query,
                    method,
                    ns,
                    100.0 * hits as f64 / PAIRS as f64
                );
            }
        }
    }
}

/// One ray against `N` triangles and `N` rays against one triangle, batched and scalar: ray `j`
/// meets the `N` triangles of its group of `N` (one of them aimed at), and so on.
fn bench_batches<S: Float, const N: usize>(table: &mut Vec<(String, String, f64, f64)>) {
    let interval = Interval::FORWARD;
    for (name, aim_inside) in [("hits", true), ("misses", false)] {
        let (tris, rays) = workload::<S>(7, aim_inside);
        let batches: Vec<TriangleBatch<S, N>> = tris
            .chunks_exact(N)
            .map(|group| {
                let mut batch = TriangleBatch::new();
                for &t in group {
                    batch.push(t).unwrap();
                }
                batch
            })
            .collect();
        let ray_batches: Vec<RayBatch<S, N>> = rays
            .chunks_exact(N)
            .map(|group| {
                let mut batch = RayBatch::new();
                for &r in group {
                    batch.push(r).unwrap();
                }
                batch
            })
            .collect();
        let tests = PAIRS * N;
        let rows: [(&str, Pass); 8] = [
            (
                "1 ray, N triangles: closest, scalar",
                Box::new(|| {
                    rays.iter()
                        .enumerate()
                        .filter(|(j, r)| {
                            let group = &tris[j / N * N..][..N];
                            let mut best = None;
                            for (k, t) in black_box(group).iter().enumerate() {
                                if let Some(h) = t.closest_hit_with::<Cramer>(r, interval) {
                                    if best.is_none_or(|(_, b)| h.t < b) {
                                        best = Some((k, h.t));
                                    }
                                }
                            }
                            best.is_some()
                        })
                        .count()
                }),
            ),
            (
                "1 ray, N triangles: closest, batch",
                Box::new(|| {
                    rays.iter()
                        .enumerate()
                        .filter(|(j, r)| {
                            black_box(&batches[j / N])
                                .closest_hit_indexed(r, interval)
                                .is_some()
                        })
                        .count()
                }),
            ),
            (
                "N rays, 1 triangle: closest, scalar",
                Box::new(|| {
                    tris.iter()
                        .enumerate()
                        .map(|(k, t)| {
                            let group = &rays[k / N * N..][..N];
                            black_box(group)
                                .iter()
                                .filter(|r| t.closest_hit_with::<Cramer>(r, interval).is_some())
                                .count()
                        })
                        .sum()
                }),
            ),
            (
                "N rays, 1 triangle: closest, batch",
                Box::new(|| {
                    tris.iter()
                        .enumerate()
                        .map(|(k, t)| {
                            black_box(&ray_batches[k / N])
                                .closest_hits(t, interval)
                                .iter()
                                .filter(|h| h.is_some())
                                .count()
                        })
                        .sum()
                }),
            ),
            (
                "1 ray, N triangles: any, scalar",
                Box::new(|| {
                    rays.iter()
                        .enumerate()
                        .filter(|(j, r)| {
                            black_box(&tris[j / N * N..][..N])
                                .iter()
                                .any(|t| t.any_hit_with::<Cramer>(r, interval))
                        })
                        .count()
                }),
            ),
            (
                "1 ray, N triangles: any, batch",
                Box::new(|| {
                    rays.iter()
                        .enumerate()
                        .filter(|(j, r)| black_box(&batches[j / N]).any_hit(r, interval))
                        .count()
                }),
            ),
            (
                "N rays, 1 triangle: any, scalar",
                Box::new(|| {
                    tris.iter()
                        .enumerate()
                        .map(|(k, t)| {
                            black_box(&rays[k / N * N..][..N])
                                .iter()
                                .filter(|r| t.any_hit_with::<Cramer>(r, interval))
                                .count()
                        })
                        .sum()
                }),
            ),
            (
                "N rays, 1 triangle: any, batch",
                Box::new(|| {
                    tris.iter()
                        .enumerate()
                        .map(|(k, t)| {
                            black_box(&ray_batches[k / N])
                                .any_hits(t, interval)
                                .iter()
                                .filter(|h| **h)
                                .count()
                        })
                        .sum()
                }),
            ),
        ];
        for (method, mut pass) in rows {
            let (ns, _) = timing::per_test(tests, &mut pass);
            println!(
                "{:<4} {:<7} N = {:<2} {:<36} {:>6.2} ns/test",
                S::NAME,
                name,
                N,
                method,
                ns,
            );
            let case = if aim_inside {
                "one aimed at"
            } else {
                "all missing"
            };
            let (kind, how) = method.rsplit_once(", ").unwrap_or((method, ""));
            let key = format!("{kind}, {case}");
            let column = format!("{} N = {N}", S::NAME);
            match table.iter_mut().find(|r| r.0 == key && r.1 == column) {
                Some(row) if how == "batch" => row.3 = ns,
                _ => table.push((key, column, ns, f64::NAN)),
            }
        }
    }
}

/// The batch rows as a Markdown table, `scalar → batch (ratio)` per column.
fn batch_table(table: &[(String, String, f64, f64)]) -> String {
    let mut columns: Vec<&str> = Vec::new();
    let mut keys: Vec<&str> = Vec::new();
    for (key, column, _, _) in table {
        if !columns.contains(&column.as_str()) {
            columns.push(column);
        }
        if !keys.contains(&key.as_str()) {
            keys.push(key);
        }
    }
    let mut out = format!(
        "| ns per test: scalar → batch | {} |\n",
        columns.join(" | ")
    );
    out += &format!("|---|{}\n", "---|".repeat(columns.len()));
    for key in keys {
        let cells: Vec<String> = columns
            .iter()
            .map(|c| {
                table
                    .iter()
                    .find(|r| r.0 == key && r.1 == *c)
                    .map_or(String::new(), |r| {
                        format!("{:.1} → {:.1} ({:.1}×)", r.2, r.3, r.2 / r.3)
                    })
            })
            .collect();
        out += &format!("| {key} | {} |\n", cells.join(" | "));
    }
    out
}

/// The closest-hit figures as a table: a row per test, `miss / hit` per type.
fn test_table(figures: &[Figure]) -> String {
    let tests = [
        ("Cramer", "Cramer"),
        ("MollerTrumbore", "Möller–Trumbore"),
        ("Projection", "projection"),
        ("PreparedTriangle", "prepared triangle"),
        ("Watertight", "watertight"),
        ("WatertightRay", "watertight, ray prepared once"),
    ];
    let ns = |ty: &str, workload: &str, test: &str| {
        figures
            .iter()
            .find(|f| f.0 == ty && f.1 == workload && f.2 == "closest_hit" && f.3 == test)
            .map_or(f64::NAN, |f| f.4)
    };
    let mut table = String::from(
        "| test | f32 miss / hit | f64 miss / hit | Q16.16 miss / hit | Q24.8 miss / hit |\n|---|---|---|---|---|\n",
    );
    for (test, label) in tests {
        table += &format!("| {label} |");
        for ty in ["f32", "f64", "q16", "q24"] {
            let (miss, hit) = (ns(ty, "misses", test), ns(ty, "hits", test));
            table += &format!(" {} / {} |", tables::ns(miss), tables::ns(hit));
        }
        table += "\n";
    }
    table
}

fn main() {
    let mut figures = Vec::new();
    bench::<f32>(&mut figures);
    bench::<f64>(&mut figures);
    bench::<isect::fixed_point::Q16>(&mut figures);
    bench::<isect::fixed_point::Q24>(&mut figures);
    tables::keep(
        "--md",
        "cargo bench --bench triangles -- --md benches/triangles.md",
        ": closest_hit, ns per test, one run",
        &test_table(&figures),
    );
    let mut table = Vec::new();
    bench_batches::<f32, 8>(&mut table);
    bench_batches::<f32, 16>(&mut table);
    bench_batches::<f64, 8>(&mut table);
    tables::keep(
        "--batches",
        "cargo bench --bench triangles -- --batches benches/batches.md",
        "",
        &batch_table(&table),
    );
}
