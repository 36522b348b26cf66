//! Fuzz target `scene_any_hit`: see `isect::reference::fuzz`.

#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(failure) = isect::reference::fuzz::run("scene_any_hit", data) {
        panic!("{failure}");
    }
});
