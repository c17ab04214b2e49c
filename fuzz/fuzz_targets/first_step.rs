//! Fuzz target `first_step`: gaitsim::fuzz::run("first_step", ..) on each input (docs/fuzzing.md).
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let root = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    gaitsim::fuzz::run("first_step", root, data);
});
