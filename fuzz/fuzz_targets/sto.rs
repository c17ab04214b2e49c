//! Fuzz target `sto`: gaitsim::fuzz::run("sto", ..) on each input (docs/fuzzing.md).
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let root = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    gaitsim::fuzz::run("sto", root, data);
});
