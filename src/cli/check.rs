//! `gaitsim check`: Validate a scenario and the model it names; list its free parameters.

use crate::scenario;
use super::CmdResult;
use super::integration_label;


#[derive(clap::Args)]
// negative numbers parse as values, so `--duration -1` is refused by name
#[command(allow_negative_numbers = true)]
pub struct Args {
    pub(crate) scenario: String,
}

pub(crate) fn run(a: Args) -> CmdResult {
    let Args { scenario } = a;
    let sc = scenario::load(&scenario)?;
    let m = &sc.model;
    outln!("scenario: {} ({})", sc.name, sc.file.display());
    outln!("model: {} ({} dof, {} muscles, {} contact spheres)", m.name, m.ndof(), m.muscles.len(), m.spheres.len());
    outln!("controller: {} laws on {} sensor channels, {}, max delay {} s", sc.controller.laws.len(),
        sc.controller.channels.len(), if sc.controller.symmetric { "symmetric" } else { "per-leg parameters" }, sc.controller.max_delay);
    outln!("legs: foot {} and {}, reference {}, leg length {:.4} m", m.bodies[sc.controller.legs[0].foot_body].name,
        m.bodies[sc.controller.legs[1].foot_body].name, m.bodies[sc.controller.legs[0].base_body].name, sc.controller.legs[0].length);
    outln!("simulation: {} s, step {} s, control every {} step(s), objective sampled every {} step(s)", sc.simulation.duration, sc.simulation.step,
        sc.simulation.control_every, sc.simulation.measure_every);
    outln!("integration: {}", integration_label(&sc.model));
    for d in &m.deficits {
        outln!("deficit: {} {} x {} ({}:{})", d.muscle, d.property, d.factor, d.file, d.line);
    }
    let w = sc.params.params.iter().map(|p| p.name.len()).max().unwrap_or(4).max(4);
    outln!("{:<w$}  {:>12} {:>12} {:>12} {:>12}", "name", "mean", "std", "min", "max");
    for p in &sc.params.params {
        outln!("{:<w$}  {:>12.6} {:>12.6} {:>12} {:>12}", p.name, p.mean, p.std, p.min, p.max);
    }
    outln!("parameters: {}", sc.params.len());
    Ok(())
}
