//! SCONE scenario files (`.scone`) read natively: the property tree (ptree.rs) is translated
//! key by key into our YAML scenario format, each YAML line remembering the `.scone` file and
//! line it came from. Relative paths stay relative to the `.scone` file, as in SCONE. Every
//! key of the covered subset (docs/scone.md) is translated or is an error naming file, line
//! and key; nothing is silently ignored.

use super::ptree::{parse_file, strtod_prefix, PNode};
use super::yaml_out::{num, quoted, Yaml};
use crate::error::InputError;
use std::path::Path;

type R<T> = Result<T, InputError>;

/// Convert a `.scone` file (and its includes) to a YAML scenario.
pub fn scone_to_yaml(path: &Path, read: &dyn Fn(&Path) -> std::io::Result<String>) -> R<Yaml> {
    let nodes = parse_file(path, read)?;
    let mut y = Yaml::default();
    let top = path.display().to_string();
    y.line_in(&top, 1, format!("# SCONE scenario {}, converted by gaitsim.", top));
    let opt = match nodes.as_slice() {
        [n] if n.key == "CmaOptimizer" => n,
        _ => return Err(InputError::new(&top, Some(1), "CmaOptimizer", "expected a single CmaOptimizer block at the top")),
    };
    // the file's name, made a plain folder name (`Unimpaired_model%5` -> `Unimpaired_model_5`)
    let stem = crate::io::plain_name(&path.file_stem().map(|s| s.to_string_lossy()).unwrap_or("scenario".into()));
    y.line_in(&top, opt.line, format!("name: {}", quoted(&stem)));
    let mut s = Scenario::default();
    optimizer(opt, &mut s)?;
    for (again, first) in &s.ignored {
        y.line_in(&again.file.display().to_string(), again.line, format!("# `{}` given again here is not used: SCONE reads the first, at {}:{}",
            again.key, first.file.display(), first.line));
    }
    s.write(&mut y);
    Ok(y)
}

/// The sections as they are gathered (SCONE nests them differently from our file).
#[derive(Default)]
struct Scenario {
    model: Vec<(PNode, String)>,
    initial_state: Vec<(PNode, String)>,
    simulation: Vec<(PNode, String)>,
    controller: Vec<(PNode, String)>,
    objective: Vec<(PNode, String)>,
    optimizer: Vec<(PNode, String)>,
    /// Properties given again in the same block: SCONE reads the first (xo's
    /// prop_node::try_get_child) and leaves the others unused; named in the converted file.
    ignored: Vec<(PNode, PNode)>,
}

/// The children of a SCONE block whose key has not appeared before in it; the repeats go
/// into `ignored` with the first of their key. SCONE reads a property by its key and gets
/// the first child with that key, so a repeated setting changes nothing in SCONE either.
fn first_of_each<'a>(block: &'a PNode, ignored: &mut Vec<(PNode, PNode)>) -> Vec<&'a PNode> {
    let mut kept: Vec<&PNode> = Vec::new();
    for c in &block.children {
        match kept.iter().find(|k| k.key == c.key) {
            Some(first) => ignored.push((c.clone(), (*first).clone())),
            None => kept.push(c),
        }
    }
    kept
}

impl Scenario {
    fn write(&self, y: &mut Yaml) {
        let sections: [(&str, &Vec<(PNode, String)>); 6] = [("", &self.model), ("initial_state", &self.initial_state),
            ("simulation", &self.simulation), ("controller", &self.controller), ("objective", &self.objective),
            ("optimizer", &self.optimizer)];
        for (name, lines) in sections {
            if lines.is_empty() {
                continue;
            }
            let indent = if name.is_empty() { "" } else { "  " };
            if !name.is_empty() {
                y.line_in(&lines[0].0.file.display().to_string(), lines[0].0.line, format!("{name}:"));
            }
            for (n, text) in lines {
                for l in text.lines() {
                    y.line_in(&n.file.display().to_string(), n.line, format!("{indent}{l}"));
                }
            }
        }
    }
}

fn no_children(n: &PNode) -> R<()> {
    if !n.children.is_empty() {
        return Err(n.err(format!("`{}` takes a value, not a block", n.key)));
    }
    Ok(())
}

fn number(n: &PNode) -> R<f64> {
    no_children(n)?;
    strtod_prefix(&n.value).ok_or_else(|| n.err(format!("`{}` is not a number", n.value)))
}

fn flag(n: &PNode) -> R<bool> {
    match number(n)? {
        0.0 => Ok(false),
        1.0 => Ok(true),
        _ => Err(n.err("expected 0 or 1")),
    }
}

fn unsupported(n: &PNode, block: &str) -> InputError {
    n.err(format!("`{}` in {block} is not supported (docs/scone.md lists what is)", n.key))
}

/// A SCONE parameter: a plain number, `mean~std<min,max>`, or an init_mean/init_std/min/max block.
pub(crate) fn param(n: &PNode) -> R<String> {
    if n.children.is_empty() {
        if let Ok(v) = n.value.trim().parse::<f64>() {
            return Ok(num(v));
        }
        return Ok(quoted(n.value.trim()));
    }
    let (mut mean, mut std, mut lo, mut hi) = (None, None, None, None);
    for c in &n.children {
        let v = number(c)?;
        match c.key.as_str() {
            "init_mean" | "mean" => mean = Some(v),
            "init_std" | "std" => std = Some(v),
            "min" => lo = Some(v),
            "max" => hi = Some(v),
            _ => return Err(unsupported(c, &format!("parameter `{}`", n.key))),
        }
    }
    let mean = mean.ok_or_else(|| n.err("a parameter block needs init_mean"))?;
    let mut s = match std {
        Some(sd) => format!("{mean}~{sd}"),
        None => format!("~{mean}"),
    };
    match (lo, hi) {
        (Some(a), Some(b)) => s.push_str(&format!("<{a},{b}>")),
        (None, None) => {}
        _ => return Err(n.err("give both min and max")),
    }
    Ok(quoted(&s))
}

fn optimizer(opt: &PNode, s: &mut Scenario) -> R<()> {
    let mut use_init = true;
    let mut init: Option<&PNode> = None;
    let mut objective = None;
    let (mut use_std, mut factor) = (true, None);
    for c in first_of_each(opt, &mut s.ignored) {
        let line = |t: String| (c.clone(), t);
        match c.key.as_str() {
            "lambda" => s.optimizer.push(line(format!("lambda: {}", number(c)? as u64))),
            "mu" => {
                let mu = number(c)? as u64;
                if mu > 0 {
                    s.optimizer.push(line(format!("mu: {mu}")));
                }
            }
            "sigma" => {
                if number(c)? != 1.0 {
                    return Err(c.err("only sigma = 1 (the declared std as the initial width) is supported"));
                }
            }
            "max_generations" => s.optimizer.push(line(format!("max_generations: {}", number(c)? as u64))),
            "random_seed" => s.optimizer.push(line(format!("seed: {}", number(c)? as u64))),
            "init_file" => init = Some(c),
            "use_init_file" => use_init = flag(c)?,
            // SCONE's seeding keys (Optimizer.cpp): the file's std (x factor + offset), mean column
            "use_init_file_std" => {
                use_std = flag(c)?;
                s.optimizer.push(line(format!("init_std: {}", if use_std { "file" } else { "scenario" })));
            }
            "init_file_std_factor" => {
                factor = Some(c);
                s.optimizer.push(line(format!("init_std_factor: {}", num(number(c)?))));
            }
            "init_file_std_offset" => s.optimizer.push(line(format!("init_std_offset: {}", num(number(c)?)))),
            "use_init_file_best_as_mean" => s.optimizer.push(line(format!("init_mean: {}", if flag(c)? { "best" } else { "mean" }))),
            "SimulationObjective" => objective = Some(c),
            "thread_priority" | "min_improvement_factor_for_file_output" | "output_objective_result_files"
            | "max_threads" => {}
            _ => return Err(unsupported(c, "CmaOptimizer")),
        }
    }
    if let (false, Some(f)) = (use_std, factor)
        && number(f)? != 1.0 {
            return Err(f.err("init_file_std_factor with use_init_file_std = 0 (SCONE: std = factor x |mean|) is not supported"));
        }
    if let (Some(i), true) = (init, use_init) {
        s.optimizer.push((i.clone(), format!("init_file: {}", quoted(&i.value))));
    }
    s.optimizer.push((opt.clone(), "runs: 1\nmax_sets: 1".to_string()));
    let so = objective.ok_or_else(|| opt.err("CmaOptimizer needs a SimulationObjective"))?;
    simulation_objective(so, s)
}

fn simulation_objective(so: &PNode, s: &mut Scenario) -> R<()> {
    let mut model = None;
    for c in first_of_each(so, &mut s.ignored) {
        match c.key.as_str() {
            "max_duration" => s.simulation.push((c.clone(), format!("duration: {}", num(number(c)?)))),
            "signature_prefix" | "signature_postfix" => {}
            "OpenSimModel" | "Model" => model = Some(c),
            _ => return Err(unsupported(c, "SimulationObjective")),
        }
    }
    let m = model.ok_or_else(|| so.err("SimulationObjective needs an OpenSimModel"))?;
    opensim_model(m, s)
}

fn opensim_model(m: &PNode, s: &mut Scenario) -> R<()> {
    let (mut integration, mut accuracy, mut control_step) = (None, None, None);
    // a SCONE model is always initialised as SCONE's ModelOpenSim3 does (docs/scone.md)
    s.initial_state.push((m.clone(), "scone: true".to_string()));
    for c in first_of_each(m, &mut s.ignored) {
        let l = |t: String| (c.clone(), t);
        match c.key.as_str() {
            "model_file" => s.model.push(l(format!("model: {}", quoted(&c.value)))),
            "state_init_file" => s.initial_state.push(l(format!("file: {}", quoted(&c.value)))),
            "initial_state_offset" => s.initial_state.push(l(format!("offset: {}", param(c)?))),
            "initial_state_offset_exclude" => s.initial_state.push(l(format!("offset_exclude: {}", quoted(&c.value)))),
            "initial_load" => s.initial_state.push(l(format!("ground_load: {}", num(number(c)?)))),
            "integration_method" => integration = Some(c),
            "integration_accuracy" => accuracy = Some((c, number(c)?)),
            "use_fixed_control_step_size" => {
                if !flag(c)? {
                    return Err(c.err("only a fixed control step is supported"));
                }
            }
            "fixed_control_step_size" => {
                let v = number(c)?;
                control_step = Some((c, v));
                s.simulation.push(l(format!("control_step: {}", num(v))));
            }
            "fixed_measure_step_size" => s.simulation.push(l(format!("measure_step: {}", num(number(c)?)))),
            "sensor_delay_scaling_factor" => {
                if number(c)? != 1.0 {
                    return Err(c.err("only sensor_delay_scaling_factor = 1 is supported"));
                }
            }
            "Controllers" | "Controller" => super::scone_controller::controllers(c, &mut s.controller)?,
            "Measure" => super::scone_measures::measure(c, &mut s.objective, &mut s.simulation)?,
            _ => return Err(unsupported(c, "OpenSimModel")),
        }
    }
    // SCONE's default method is SemiExplicitEuler2 at accuracy 1e-3 (ModelOpenSim3.cpp)
    let method = integration.map(|i| i.value.as_str()).unwrap_or("SemiExplicitEuler2");
    let at = integration.unwrap_or(m);
    match method {
        "SemiExplicitEuler2" => {
            // Simbody's variable-step integrator (src/engine/semi_explicit_euler2.rs): its
            // maximum step is SCONE's max_integration_step_size, the control step
            // (scone Model.cpp), and each control interval is integrated adaptively
            let h = control_step.map(|c| c.1).unwrap_or(SCONE_CONTROL_STEP);
            s.simulation.push((at.clone(), format!("integrator: semi_explicit_euler2\nstep: {}", num(h))));
            let (node, a) = accuracy.unwrap_or((at, SCONE_ACCURACY));
            s.simulation.push((node.clone(), format!("accuracy: {}", num(a))));
        }
        "SemiExplicitEuler" => s.simulation.push((at.clone(),
            format!("integrator: semi_implicit_euler\nstep: {}", num(SEMI_EXPLICIT_STEP)))),
        "RungeKuttaMerson" | "RungeKutta4" => s.simulation.push((at.clone(), "integrator: rk4".to_string())),
        o => return Err(at.err(format!("integration_method `{o}` is not supported"))),
    }
    Ok(())
}

/// SCONE's defaults: fixed_control_step_size (scone Model.cpp) and integration_accuracy
/// (ModelOpenSim3.cpp, as Simbody's own default).
const SCONE_CONTROL_STEP: f64 = 0.001;
const SCONE_ACCURACY: f64 = 0.001;

/// The fixed step of our semi-implicit Euler for SCONE's fixed-step SemiExplicitEuler, and of
/// `--integrator semi_implicit_euler` on a .scone file (docs/scone.md).
pub(crate) const SEMI_EXPLICIT_STEP: f64 = 0.001;
