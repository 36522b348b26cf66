//! Fuzz target `triangle_prepared`: see `isect::reference::fuzz`.

#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(failure) = isect::reference::fuzz::run("triangle_prepared", data) {
        panic!("{failure}");
    }
});
