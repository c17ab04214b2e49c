//! Fuzz target `scenario_yaml`: gaitsim::fuzz::run("scenario_yaml", ..) on each input (docs/fuzzing.md).
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let root = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    gaitsim::fuzz::run("scenario_yaml", root, data);
});
