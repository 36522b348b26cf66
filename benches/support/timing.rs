//! The benches' one timer, shared by `benches/*.rs` and `benches/compare`.

use std::hint::black_box;
use std::time::{Duration, Instant};

/// Nanoseconds per test of `pass`, which makes `tests` tests and returns its hit count: the
/// best of 7 runs of at least 20 ms each, with the hit count of the last pass.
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
