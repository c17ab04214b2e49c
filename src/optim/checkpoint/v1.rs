//! checkpoint.txt, the text checkpoint of builds before checkpoint.yaml: `key value` lines,
//! a head, then one `=== run <i>` section per run. Read (never written) so that result
//! folders of those builds, the committed ones under results/ among them, still resume;
//! each value keeps its line, so the checks of `super::check` name it.

use super::{CheckpointFile, Lined, RunFile, VERSION};
use crate::error::InputError;
use serde_saphyr::FlowSeq;
use std::collections::HashMap;

/// One section of a checkpoint: each key's line (1-based, in the whole file) and value.
struct Fields<'a> {
    file: &'a str,
    map: HashMap<&'a str, (u64, &'a str)>,
    /// Line of the section's start, for keys it lacks.
    start: u64,
}

impl<'a> Fields<'a> {
    /// `text` starts at line `first_line` of `file`.
    fn parse(file: &'a str, text: &'a str, first_line: u64) -> Fields<'a> {
        let mut map = HashMap::new();
        for (i, l) in text.lines().enumerate() {
            let (k, v) = l.split_once(' ').unwrap_or((l.trim(), ""));
            if !k.is_empty() {
                map.insert(k, (first_line + i as u64, v));
            }
        }
        Fields { file, map, start: first_line }
    }

    fn err(&self, key: &str, message: impl Into<String>) -> InputError {
        InputError::new(self.file, Some(self.line(key)), key, message)
    }

    fn line(&self, key: &str) -> u64 {
        self.map.get(key).map(|(l, _)| *l).unwrap_or(self.start)
    }

    fn has(&self, key: &str) -> bool {
        self.map.contains_key(key)
    }

    fn text(&self, key: &str) -> Result<&'a str, InputError> {
        self.map.get(key).map(|(_, v)| v.trim()).ok_or_else(|| self.err(key, "missing"))
    }

    fn lined<T>(&self, key: &str, value: T) -> Lined<T> {
        Lined { value, line: self.line(key) }
    }

    fn num(&self, key: &str) -> Result<Lined<f64>, InputError> {
        let v = self.text(key)?.parse().map_err(|e| self.err(key, format!("not a number: {e}")))?;
        Ok(self.lined(key, v))
    }

    fn int(&self, key: &str) -> Result<Lined<u64>, InputError> {
        let v = self.text(key)?.parse().map_err(|e| self.err(key, format!("not a whole number: {e}")))?;
        Ok(self.lined(key, v))
    }

    /// A `1` flag, absent meaning off.
    fn flag(&self, key: &str) -> Result<Lined<bool>, InputError> {
        Ok(self.lined(key, self.has(key) && self.text(key)? == "1"))
    }

    /// Numbers separated by spaces (their count and range are `super::check`'s).
    fn numbers(&self, key: &str) -> Result<Lined<FlowSeq<Vec<f64>>>, InputError> {
        let v: Vec<f64> = self.text(key)?.split_whitespace().map(|t| t.parse::<f64>())
            .collect::<Result<_, _>>().map_err(|e| self.err(key, format!("not a number: {e}")))?;
        Ok(self.lined(key, FlowSeq(v)))
    }
}

/// checkpoint.txt's text as a checkpoint.yaml's fields, each with its line.
pub(super) fn parse(file: &str, text: &str) -> Result<CheckpointFile, InputError> {
    let mut parts = text.split("=== run ");
    let head_text = parts.next().unwrap_or("");
    if !head_text.starts_with("gaitsim-checkpoint 1") {
        return Err(InputError::new(file, Some(1), "gaitsim-checkpoint", "not a gaitsim checkpoint"));
    }
    let head = Fields::parse(file, head_text, 1);
    let parameters = head.text("parameters")?.split_whitespace().map(str::to_string).collect();
    let set = head.int("set")?;
    let mut runs = Vec::new();
    let mut line = 1 + head_text.lines().count() as u64;
    for p in parts {
        let body = p.split_once('\n').map(|(_, b)| b).unwrap_or("");
        runs.push(run(&Fields::parse(file, body, line + 1))?);
        line += 1 + body.lines().count() as u64;
    }
    Ok(CheckpointFile {
        gaitsim_checkpoint: Lined { value: VERSION, line: 1 },
        parameters: head.lined("parameters", FlowSeq(parameters)),
        set,
        previous_set_best: head.num("previous_set_best")?,
        best_f: head.num("best_f")?,
        best_run: head.int("best_run")?,
        evaluations: head.int("evaluations")?,
        finished: head.lined("finished", head.text("finished")? == "true"),
        best_x: head.numbers("best_x")?,
        // a checkpoint without run sections ends here
        runs: Lined { value: runs, line },
    })
}

/// One `=== run` section: the CMA-ES state, then the run's best (`run_best_f`,
/// `run_best_x`), which a checkpoint of a build that did not keep them lacks.
fn run(f: &Fields) -> Result<RunFile, InputError> {
    if f.has("run_best_x") && !f.has("run_best_f") {
        return Err(f.err("run_best_x", "given without run_best_f"));
    }
    Ok(RunFile {
        n: f.int("n")?,
        lambda: f.int("lambda")?,
        mu: f.int("mu")?,
        seed: f.int("seed")?,
        generation: f.int("generation")?,
        sigma: f.num("sigma")?,
        active: f.flag("active")?,
        halted: f.flag("halted")?,
        mean: f.numbers("mean")?,
        p_sigma: f.numbers("p_sigma")?,
        p_c: f.numbers("p_c")?,
        lower: f.numbers("lower")?,
        upper: f.numbers("upper")?,
        cov: f.numbers("cov")?,
        best_f: if f.has("run_best_f") { Some(f.num("run_best_f")?) } else { None },
        best_x: if f.has("run_best_x") { Some(f.numbers("run_best_x")?) } else { None },
    })
}
