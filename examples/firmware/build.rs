//! Picks the memory map for the target: `memory.x` for cortex-m-rt or riscv-rt.

use std::{env, fs, path::PathBuf};

fn main() {
    let target = env::var("TARGET").unwrap_or_default();
    let map = if target.starts_with("thumbv6m") {
        "memory/microbit.x"
    } else if target.starts_with("riscv32") {
        "memory/virt.x"
    } else {
        "memory/mps2-an386.x"
    };
    let out = PathBuf::from(env::var("OUT_DIR").unwrap());
    fs::copy(map, out.join("memory.x")).unwrap();
    println!("cargo:rustc-link-search={}", out.display());
    // defmt's linker script, for the one binary that logs with defmt.
    println!("cargo:rustc-link-arg-bin=log=-Tdefmt.x");
    println!("cargo:rerun-if-changed={map}");
    println!("cargo:rerun-if-changed=build.rs");
}
