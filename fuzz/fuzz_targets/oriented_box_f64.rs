//! Fuzz target `oriented_box_f64`: see `isect::reference::fuzz`.

#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(failure) = isect::reference::fuzz::run("oriented_box_f64", data) {
        panic!("{failure}");
    }
});
