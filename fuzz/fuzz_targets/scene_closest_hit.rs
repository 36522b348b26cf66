//! Fuzz target `scene_closest_hit`: see `isect::reference::fuzz`.

#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Err(failure) = isect::reference::fuzz::run("scene_closest_hit", data) {
        panic!("{failure}");
    }
});
