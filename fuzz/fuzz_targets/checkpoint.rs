//! Fuzz target `checkpoint`: gaitsim::fuzz::run("checkpoint", ..) on each input (docs/fuzzing.md).
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let root = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    gaitsim::fuzz::run("checkpoint", root, data);
});
