//! Optimization: CMA-ES (`cmaes`) and the protocol that turns a scenario into a gait
//! (`protocol`: sets of parallel runs, checkpoints, result folders).

pub mod checkpoint;
pub mod cmaes;
pub(crate) mod history;
pub mod parallel;
pub mod protocol;
pub mod stop;
