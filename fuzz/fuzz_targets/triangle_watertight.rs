//! Fuzz target `triangle_watertight`: see `isect::reference::fuzz`.

#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(failure) = isect::reference::fuzz::run("triangle_watertight", data) {
        panic!("{failure}");
    }
});
