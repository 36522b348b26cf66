//! Fuzz target `triangle_moller_trumbore`: see `isect::reference::fuzz`.

#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(failure) = isect::reference::fuzz::run("triangle_moller_trumbore", data) {
        panic!("{failure}");
    }
});
