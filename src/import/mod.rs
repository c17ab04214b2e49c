//! Readers for other tools' files: OpenSim models (`.osim`), SCONE scenarios (`.scone`, with
//! their `.par` and OpenSim `.sto` initial states). Each reader translates into our YAML
//! formats, remembering the source line of every YAML line, so the rest of gaitsim compiles
//! one format and errors still point into the file the user wrote.

pub(crate) mod osim;
pub(crate) mod ptree;
pub(crate) mod scone;
mod scone_controller;
mod scone_measures;
pub(crate) mod sto;
mod osim_forces;
mod osim_joint;
mod osim_muscles;
pub(crate) mod xml;
pub(crate) mod yaml_out;

pub use osim::osim_to_yaml;
pub use scone::scone_to_yaml;
