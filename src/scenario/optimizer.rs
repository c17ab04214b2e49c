//! `optimizer:`: CMA-ES and protocol settings. The block is checked when the scenario loads
//! (so `gaitsim check` refuses what `optimize` would), with the line of every key kept for
//! later refusals that depend on other settings.

use crate::error::InputError;
use crate::io::par::{InitMean, InitStd, RestartStd};
use serde::Deserialize;
use serde_saphyr::Spanned;

/// Limits on the protocol's sizes: far above the paper's protocol (10 runs, lambda 16,
/// 1500 generations, a few sets), low enough that a typo is refused rather than allocated.
pub const MAX_RUNS: usize = 1000;
pub const MAX_LAMBDA: usize = 10_000;
pub const MAX_GENERATIONS: usize = 10_000_000;
pub const MAX_SETS: usize = 10_000;

/// The block as written, with the line of every key.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct OptimizerBlock {
    pub lambda: Option<Spanned<usize>>,
    pub mu: Option<Spanned<usize>>,
    pub runs: Option<Spanned<usize>>,
    pub max_generations: Option<Spanned<usize>>,
    pub max_sets: Option<Spanned<usize>>,
    pub min_improvement: Option<Spanned<f64>>,
    pub seed: Option<Spanned<u64>>,
    pub(crate) init_file: Option<Spanned<String>>,
    pub init_std: Option<Spanned<InitStd>>,
    pub init_std_factor: Option<Spanned<f64>>,
    pub init_std_offset: Option<Spanned<f64>>,
    pub init_mean: Option<Spanned<InitMean>>,
    pub restart_std: Option<Spanned<RestartStd>>,
    pub active_cma: Option<Spanned<bool>>,
}

/// CMA-ES and protocol settings; command-line options override them.
#[derive(Debug, Default, Clone)]
pub struct OptimizerSpec {
    pub lambda: Option<usize>,
    pub mu: Option<usize>,
    /// Parallel optimizations per set.
    pub runs: Option<usize>,
    /// Generations per set.
    pub max_generations: Option<usize>,
    /// Maximum number of sets.
    pub max_sets: Option<usize>,
    /// A set must improve the previous set's best by more than this fraction to continue.
    pub min_improvement: Option<f64>,
    pub seed: Option<u64>,
    /// Initial guess (.par, relative to the scenario file) when no `--init` is given
    /// (SCONE's init_file with use_init_file).
    pub(crate) init_file: Option<String>,
    /// Initial width of a run seeded from a `.par`: `file` (its std column, SCONE's
    /// use_init_file_std) or `scenario` (the declared std).
    pub init_std: Option<InitStd>,
    /// File std x init_std_factor + init_std_offset (SCONE's init_file_std_factor/offset).
    pub init_std_factor: Option<f64>,
    pub init_std_offset: Option<f64>,
    /// Seeding column: `mean` (SCONE's default) or `best` (use_init_file_best_as_mean).
    pub init_mean: Option<InitMean>,
    /// Width of the second and later sets, which restart from the previous set's best:
    /// `scenario` (the declared std) or `previous` (the std the previous set's best run
    /// ended with, as a SCONE run seeded from that set's .par would start).
    pub restart_std: Option<RestartStd>,
    /// Active CMA-ES (negative recombination weights for the covariance update).
    pub active_cma: Option<bool>,
    /// Where the block was written: file, and the line of each key given.
    pub origin: Option<(String, Vec<(&'static str, u64)>)>,
}

impl OptimizerSpec {
    /// The file and line that set `key`, for a refusal that depends on other settings
    /// (None: the block was not read from a file).
    pub fn blame(&self, key: &str) -> Option<(&str, Option<u64>)> {
        let (f, lines) = self.origin.as_ref()?;
        Some((f.as_str(), lines.iter().find(|(k, _)| *k == key).map(|(_, l)| *l)))
    }
}

/// A count setting's bounds, shared by the file check and the command-line flags.
pub fn count_limit(key: &str) -> (usize, usize) {
    match key {
        "lambda" => (2, MAX_LAMBDA),
        "mu" => (1, MAX_LAMBDA),
        "runs" => (1, MAX_RUNS),
        "max_generations" => (1, MAX_GENERATIONS),
        "max_sets" => (1, MAX_SETS),
        _ => (1, usize::MAX),
    }
}

/// Check a count against `count_limit`: the message, if out of bounds.
pub fn check_count(key: &str, v: usize) -> Result<usize, String> {
    let (lo, hi) = count_limit(key);
    if v < lo || v > hi {
        return Err(format!("must be within [{lo}, {hi}], not {v}"));
    }
    Ok(v)
}

impl OptimizerBlock {
    /// Check every key and return the plain settings; `file` names the block's file.
    pub fn validate(self, file: &str) -> Result<OptimizerSpec, InputError> {
        let mut lines = Vec::new();
        let err = |key: &str, line: u64, msg: String| InputError::new(file, Some(line), format!("optimizer.{key}"), msg);
        let mut count = |key: &'static str, v: Option<Spanned<usize>>| -> Result<Option<usize>, InputError> {
            let Some(v) = v else { return Ok(None) };
            lines.push((key, v.referenced.line()));
            check_count(key, v.value).map(Some).map_err(|m| err(key, v.referenced.line(), m))
        };
        let lambda = count("lambda", self.lambda)?;
        let mu_line = self.mu.as_ref().map(|m| m.referenced.line());
        let mu = count("mu", self.mu)?;
        let runs = count("runs", self.runs)?;
        let max_generations = count("max_generations", self.max_generations)?;
        let max_sets = count("max_sets", self.max_sets)?;
        if let (Some(l), Some(m), Some(ml)) = (lambda, mu, mu_line)
            && m > l {
                return Err(err("mu", ml, format!("mu ({m}) must not exceed lambda ({l})")));
            }
        let mut real = |key: &'static str, v: Option<Spanned<f64>>, ok: fn(f64) -> bool, what: &str| -> Result<Option<f64>, InputError> {
            let Some(v) = v else { return Ok(None) };
            lines.push((key, v.referenced.line()));
            if !ok(v.value) {
                return Err(err(key, v.referenced.line(), format!("must be {what}, not {}", v.value)));
            }
            Ok(Some(v.value))
        };
        let min_improvement = real("min_improvement", self.min_improvement, |x| (0.0..1.0).contains(&x), "within [0, 1)")?;
        let init_std_factor = real("init_std_factor", self.init_std_factor, |x| x.is_finite() && x > 0.0, "a positive number")?;
        let init_std_offset = real("init_std_offset", self.init_std_offset, f64::is_finite, "finite")?;
        let mut note = |key: &'static str, line: Option<u64>| if let Some(l) = line { lines.push((key, l)) };
        note("seed", self.seed.as_ref().map(|s| s.referenced.line()));
        note("init_file", self.init_file.as_ref().map(|s| s.referenced.line()));
        Ok(OptimizerSpec {
            lambda, mu, runs, max_generations, max_sets, min_improvement, init_std_factor, init_std_offset,
            seed: self.seed.map(|s| s.value),
            init_file: self.init_file.map(|s| s.value),
            init_std: self.init_std.map(|s| s.value),
            init_mean: self.init_mean.map(|s| s.value),
            restart_std: self.restart_std.map(|s| s.value),
            active_cma: self.active_cma.map(|s| s.value),
            origin: Some((file.to_string(), lines)),
        })
    }
}
