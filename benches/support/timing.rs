//! The benches' one timer, shared by `benches/*.rs` and `benches/compare`.

use std::hint::black_box;
use std::time::{Duration, Instant};

/// Nanoseconds per test of `pass`, which makes `tests` tests and returns its hit count: the
/// best of 7 runs of at least 20 ms each, with the hit count of the last pass.
#[allow(dead_code)]
pub fn per_test(tests: usize, mut pass: impl FnMut() -> usize) -> (f64, usize) {
    let mut best = f64::INFINITY;
    let mut hits = 0;
    for _ in 0..7 {
        let start = Instant::now();
        let mut done = 0;
        while start.elapsed() < Duration::from_millis(20) {
            hits = black_box(pass());
            done += tests;
        }
        best = best.min(start.elapsed().as_nanos() as f64 / done as f64);
    }
    (best, hits)
}

/// [`per_test`] for several `passes` at once, interleaved: seven rounds, each timing every
/// pass for at least 20 ms in turn, so that a burst of noise from the machine falls on all of
/// them alike rather than on one; the best round of each, with its last hit count.
#[allow(dead_code)]
pub fn interleaved(tests: usize, passes: &[&dyn Fn() -> usize]) -> Vec<(f64, usize)> {
    let mut best = vec![(f64::INFINITY, 0); passes.len()];
    for _ in 0..7 {
        for (pass, best) in passes.iter().zip(&mut best) {
            let start = Instant::now();
            let mut done = 0;
            while start.elapsed() < Duration::from_millis(20) {
                best.1 = black_box(pass());
                done += tests;
            }
            best.0 = best.0.min(start.elapsed().as_nanos() as f64 / done as f64);
        }
    }
    best
}
