//! Fuzz target `bilinear_f64`: see `isect::reference::fuzz`.

#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(failure) = isect::reference::fuzz::run("bilinear_f64", data) {
        panic!("{failure}");
    }
});
