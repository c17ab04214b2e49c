//! The integration tests, one module per file, in one test binary: the crate is then
//! optimized and linked once rather than once per file, which had made most of CI's time.
//! tests/no_alloc.rs (it installs its own global allocator) and tests/slurm.rs (a real
//! Slurm cluster on localhost) stay binaries of their own. One file's tests:
//! `cargo test --release --test suite engine::`.

mod common;

mod analysis;
mod cli;
mod cmaes;
mod controller;
mod convergence;
mod engine;
mod fastmath;
mod fuzz_corpora;
mod geometry;
mod golden;
mod hostile;
mod induced;
mod kill_resume;
mod layering;
mod model_files;
mod muscle;
mod objective;
mod optimize;
mod properties;
mod published_model;
mod results_files;
mod scenario;
mod seeding;
mod static_opt;
mod sweep;
