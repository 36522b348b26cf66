//! Speed of the active `f32` square-root backend: nanoseconds per root.
//!
//! ```text
//! cargo bench --bench sqrt                         # libm
//! cargo bench --bench sqrt --features micromath    # micromath, refined
//! ```
//!
//! 4,096 values spread over twenty binades, best of 7 runs of at least 20 ms. `hardware-sqrt`
//! is `libm` on this host (x86-64's libm is already the `sqrtss` instruction).

use isect::Arithmetic;
use std::hint::black_box;
use std::time::{Duration, Instant};

fn main() {
    let values: Vec<f32> = (0..4096)
        .map(|k| 1e-3 * 1.0034f32.powi(k) + k as f32)
        .collect();
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        let start = Instant::now();
        let mut roots = 0usize;
        while start.elapsed() < Duration::from_millis(20) {
            let sum: f32 = black_box(&values)
                .iter()
                .map(|&x| <f32 as Arithmetic>::sqrt(x))
                .sum();
            black_box(sum);
            roots += values.len();
        }
        best = best.min(start.elapsed().as_nanos() as f64 / roots as f64);
    }
    println!(
        "f32 sqrt, {} backend: {best:.2} ns/root (max error {} ulp)",
        if cfg!(feature = "micromath") {
            "micromath"
        } else {
            "libm"
        },
        isect::sqrt::MAX_ERROR_ULPS
    );
}
