//! The `f32` workloads, against parry3d.

pub use parry3d as parry;
pub type S = f32;

#[path = "suite.rs"]
pub mod suite;
