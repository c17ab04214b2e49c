//! gaitsim: predictive gait simulation with a planar musculoskeletal model, reflex control
//! and CMA-ES. See docs/architecture.md for where things live and how data flows.

// `!(x > 0.0)` is deliberate throughout: it rejects NaN together with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// the public API (what main.rs, the tests and the Python package use) is documented, item by item
#![deny(missing_docs)]

pub mod contact;
pub mod convert;
pub mod control;
pub mod engine;
pub mod error;
pub mod fastmath;
pub mod fuzz;
pub mod import;
pub mod io;
pub mod model;
pub mod muscle;
pub mod objective;
pub mod optim;
pub mod param;
pub mod results;
pub mod rollout;
pub mod scenario;
pub mod simulate;
pub mod spline;
pub mod sweep;
pub mod analysis;
pub mod cli;

/// Crate version and the git commit it was built from; written into every summary.yaml.
pub const VERSION: &str = concat!(env!("CARGO_PKG_VERSION"), " (git ", env!("GAITSIM_COMMIT"), ")");
