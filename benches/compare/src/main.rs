//! isect against parry3d (`Ball`, `HalfSpace`, `Triangle`: `cast_local_ray_and_get_normal`
//! and `intersects_local_ray`) and a plain textbook implementation, on the same workloads in
//! one run, in `f32` (parry3d) and `f64` (parry3d-f64): nanoseconds per test, isect's time
//! over parry3d's, and hit/miss disagreements with the oracle outside the crate's band; and
//! isect's BVH against parry3d's `TriMesh` on meshes of up to 100,000 triangles (`mesh.rs`).
//!
//! ```text
//! cd benches/compare && cargo run --release > RESULTS.md
//! cd benches/compare && cargo run --release -- --runs 1   # one quick pass
//! ```
//!
//! parry3d's shapes sit at their local origin, so every case is given to it in the shape's
//! frame (the ray origin shifted by the centre or vertex), as a caller of the `local` queries
//! would; isect gets the same numbers in world coordinates. Each implementation's pass over
//! the cases is timed separately, best of seven (`benches/support/timing.rs`); the whole
//! suite runs several times (the machine is noisy) and the table gives each ratio's range over
//! the runs, each time the median.

// `suite.rs` is compiled once per scalar type, by `single` and `double`.
#![allow(clippy::duplicate_mod)]

mod double;
mod mesh;
mod single;
#[path = "../../support/timing.rs"]
mod timing;

/// One implementation's figures on one workload.
pub struct Row {
    /// `type | shape | workload | query | implementation`, as the table prints it.
    key: String,
    ns: f64,
    /// Its time over parry3d's, measured in the same pass.
    ratio: f64,
    /// The share of cases it reports hit.
    hits: f64,
    /// Hit/miss disagreements with the oracle outside the band.
    wrong: usize,
}

fn main() {
    let runs: usize = std::env::args()
        .skip_while(|a| a != "--runs")
        .nth(1)
        .and_then(|n| n.parse().ok())
        .unwrap_or(3);
    let mut all: Vec<Vec<Row>> = Vec::new();
    for _ in 0..runs {
        let mut rows = single::suite::run("f32");
        rows.extend(double::suite::run("f64"));
        rows.extend(mesh::run());
        all.push(rows);
    }
    println!(
        "<!-- Written by `cd benches/compare && cargo run --release > RESULTS.md`; {runs} runs. -->\n"
    );
    println!(
        "| type | shape | workload | query | implementation | ns/test (median) | time over parry3d (range) | hits | disagreements |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (i, first) in all[0].iter().enumerate() {
        let mut ns: Vec<f64> = all.iter().map(|rows| rows[i].ns).collect();
        ns.sort_by(f64::total_cmp);
        let ratios = all.iter().map(|rows| rows[i].ratio);
        let lo = ratios.clone().fold(f64::INFINITY, f64::min);
        let hi = ratios.fold(0.0, f64::max);
        let wrong = all.iter().map(|rows| rows[i].wrong).max().unwrap_or(0);
        let range = if format!("{lo:.2}") == format!("{hi:.2}") {
            format!("{lo:.2}×")
        } else {
            format!("{lo:.2}–{hi:.2}×")
        };
        println!(
            "| {} | {:.1} | {range} | {:.1} % | {wrong} |",
            first.key,
            ns[ns.len() / 2],
            100.0 * first.hits
        );
    }
}
