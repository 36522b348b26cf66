//! Fuzz target `triangle_projection`: see `isect::reference::fuzz`.

#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(failure) = isect::reference::fuzz::run("triangle_projection", data) {
        panic!("{failure}");
    }
});
