//! `gaitsim convert`: Write a SCONE scenario (.scone) or OpenSim model (.osim) in our YAML formats.

use std::path::PathBuf;
use super::CmdResult;


#[derive(clap::Args)]
// negative numbers parse as values, so `--duration -1` is refused by name
#[command(allow_negative_numbers = true)]
pub struct Args {
    pub(crate) file: String,
    /// Output folder (created); the scenario, its model and its state and .par files go here.
    #[arg(long)]
    pub(crate) out: PathBuf,
    /// Replace existing files.
    #[arg(long)]
    pub(crate) force: bool,
}

pub(crate) fn run(a: Args) -> CmdResult {
    let Args { file, out, force } = a;
    for p in crate::convert::convert(&file, &out, force)? {
        outln!("wrote {}", p.display());
    }
    Ok(())
}
