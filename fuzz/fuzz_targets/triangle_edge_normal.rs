//! Fuzz target `triangle_edge_normal`: see `isect::reference::fuzz`.

#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(failure) = isect::reference::fuzz::run("triangle_edge_normal", data) {
        panic!("{failure}");
    }
});
