//! Fuzz target `fixed_q16`: see `isect::reference::fuzz`.

#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(failure) = isect::reference::fuzz::run("fixed_q16", data) {
        panic!("{failure}");
    }
});
