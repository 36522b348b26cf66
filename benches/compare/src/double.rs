//! The `f64` workloads, against parry3d-f64.

pub use parry3d_f64 as parry;
pub type S = f64;

#[path = "suite.rs"]
pub mod suite;
