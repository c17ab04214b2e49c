//! SCONE's parameter files (`.par`): one line per free parameter with columns
//! name, best, mean, std (whitespace separated). SCONE names are kept as they are, so
//! published SCONE results load into gaitsim scenarios that declare the same parameters.

use crate::error::InputError;
use crate::io::write_atomic;
use crate::param::{Alias, ParamSet};
use std::path::Path;

/// One line of a SCONE `.par` file: `name best [mean [std]]`.
#[derive(Debug, Clone, PartialEq)]
pub struct ParEntry {
    /// Parameter name as SCONE writes it (e.g. `hip_flexion_r.offset`).
    pub name: String,
    /// Best value found (first column).
    pub best: f64,
    /// Distribution mean at the end of the optimization (second column), if present.
    pub mean: Option<f64>,
    /// Distribution std at the end of the optimization (third column), if present.
    pub std: Option<f64>,
    pub(crate) line: u64,
}

/// Parse `.par` text; `path` names the file in errors. Blank and `#` lines are skipped; a
/// name given twice, a non-number or a non-finite value is refused with its line.
pub fn parse_par(path: &str, text: &str) -> Result<Vec<ParEntry>, InputError> {
    let mut out: Vec<ParEntry> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i as u64 + 1;
        let l = raw.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let mut cols = l.split_whitespace();
        let name = cols.next().unwrap_or_default().to_string();
        let nums: Vec<&str> = cols.collect();
        if nums.is_empty() || nums.len() > 3 {
            return Err(InputError::new(path, Some(line), name, "expected `name best [mean [std]]`"));
        }
        let mut vals = [None; 3];
        for (k, t) in nums.iter().enumerate() {
            let v: f64 = t.parse().map_err(|_| InputError::new(path, Some(line), name.clone(), format!("`{t}` is not a number")))?;
            if !v.is_finite() {
                return Err(InputError::new(path, Some(line), name.clone(), "value must be finite"));
            }
            vals[k] = Some(v);
        }
        if let Some(prev) = out.iter().find(|e| e.name == name) {
            return Err(InputError::new(path, Some(line), name, format!("defined twice (first on line {})", prev.line)));
        }
        out.push(ParEntry { name, best: vals[0].unwrap(), mean: vals[1], std: vals[2], line });
    }
    Ok(out)
}

/// Read and parse the `.par` file at `path`.
pub fn read_par(path: &str) -> Result<Vec<ParEntry>, InputError> {
    let text = crate::io::read_input(std::path::Path::new(path))?;
    parse_par(path, &text)
}

/// How a `.par` file met a scenario's free parameters: SCONE's "Imported N of M, skipped K
/// parameters" (scone-core Optimizer.cpp line 88, from spot's objective_info::import_mean_std).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ParCoverage {
    /// How many free parameters the file set.
    pub imported: usize,
    /// File entries that name no free parameter of the scenario, skipped as SCONE skips them
    /// (a published deficit solution carries `S00011.ankle_angle.C0` and the like).
    pub skipped: Vec<String>,
    /// Free parameters the file lacks: they keep the scenario's declared mean (and std).
    pub missing: Vec<String>,
    /// Per-leg parameters set from their symmetric name (a symmetric controller's file),
    /// counted in `imported`.
    pub from_symmetric: usize,
}

/// Names shown in a note: the first few, then how many more.
const NAMES_SHOWN: usize = 12;

fn listed(names: &[String]) -> String {
    let mut s = names.iter().take(NAMES_SHOWN).cloned().collect::<Vec<_>>().join(", ");
    if names.len() > NAMES_SHOWN {
        s.push_str(&format!(", ... ({} more)", names.len() - NAMES_SHOWN));
    }
    s
}

impl ParCoverage {
    /// The counts as printed (`kept`: what a missing parameter keeps, "mean" or "mean and std").
    pub fn describe(&self, path: &str, kept: &str) -> Vec<String> {
        let mut out = vec![format!("{path}: imported {} of {} parameters, skipped {}", self.imported,
            self.imported + self.missing.len(), self.skipped.len())];
        if !self.skipped.is_empty() {
            out.push(format!("note: skipped {} (not free parameters of this scenario): {}", self.skipped.len(), listed(&self.skipped)));
        }
        if !self.missing.is_empty() {
            out.push(format!("note: {} not in {path} keep the scenario's {kept}: {}", self.missing.len(), listed(&self.missing)));
        }
        if self.from_symmetric > 0 {
            out.push(format!("note: {} per-leg parameters start from their symmetric value in {path}, the same on both legs",
                self.from_symmetric));
        }
        out
    }

    /// The file names exactly the scenario's free parameters.
    pub fn exact(&self) -> bool {
        self.skipped.is_empty() && self.missing.is_empty()
    }
}

/// Entries of a file with the free parameter each one sets.
type Assigned<'e> = Vec<(&'e ParEntry, usize)>;

/// Which free parameter each entry of a file sets: the one of its name, else, for per-leg
/// parameters the file does not name, those its symmetric name stands for (a symmetric
/// controller's file seeds both legs alike). Entries that name no parameter are skipped, as
/// SCONE does; a per-leg name of a symmetric scenario's parameter is an error.
fn assign<'e>(path: &str, entries: &'e [ParEntry], set: &ParamSet) -> Result<(Assigned<'e>, ParCoverage), InputError> {
    let mut out = Vec::new();
    let mut seen = vec![false; set.len()];
    let mut cov = ParCoverage::default();
    let mut symmetric = Vec::new();
    for e in entries {
        match (set.index_of(&e.name), set.alias(&e.name)) {
            (Some(i), _) => {
                out.push((e, i));
                seen[i] = true;
            }
            (None, Some(Alias::Symmetric(list))) => symmetric.push((e, list)),
            (None, Some(Alias::PerLeg(i))) => return Err(InputError::new(path, Some(e.line), e.name.clone(), format!(
                "is a per-leg parameter, and this scenario's controller is symmetric (its `{}` serves both legs): seed it \
                 from a symmetric .par, or make the controller per-leg (`symmetric: false`)", set.params[*i].name))),
            (None, None) => cov.skipped.push(e.name.clone()),
        }
    }
    for (e, list) in symmetric {
        for &i in list {
            if seen[i] {
                continue;
            }
            out.push((e, i));
            seen[i] = true;
            cov.from_symmetric += 1;
        }
    }
    cov.imported = out.len();
    cov.missing = set.params.iter().zip(&seen).filter(|(_, s)| !**s).map(|(p, _)| p.name.clone()).collect();
    Ok((out, cov))
}

/// Values for every free parameter of `set`: the file's `best` where it names the
/// parameter (`assign`), the declared mean otherwise. Entries that name no parameter are
/// skipped, as SCONE does (spot search_point::import_values, objective_info::import_mean_std);
/// a value outside the declared bounds is an error, and so is a file none of whose entries
/// is a parameter of the scenario (it belongs to another controller: the run would silently
/// be the declared means). docs/scone.md, "Parameter files".
pub fn values_from_par(path: &str, entries: &[ParEntry], set: &ParamSet) -> Result<(Vec<f64>, ParCoverage), InputError> {
    let mut x = set.means();
    let (assigned, cov) = assign(path, entries, set)?;
    for &(e, i) in &assigned {
        let p = &set.params[i];
        if e.best < p.min || e.best > p.max {
            return Err(InputError::new(path, Some(e.line), e.name.clone(),
                format!("value {} lies outside the declared range [{}, {}]", e.best, p.min, p.max)));
        }
        x[i] = e.best;
    }
    if let (0, Some(first)) = (cov.imported, entries.first()) {
        return Err(InputError::new(path, Some(first.line), first.name.clone(), format!(
            "none of the file's {} parameters is a free parameter of this scenario (see `gaitsim check`)", entries.len())));
    }
    Ok((x, cov))
}

/// Text of a .par file in SCONE's layout.
pub fn format_par(set: &ParamSet, best: &[f64], mean: &[f64], std: &[f64]) -> String {
    let w = set.params.iter().map(|p| p.name.len()).max().unwrap_or(0);
    let mut s = String::new();
    for (i, p) in set.params.iter().enumerate() {
        s.push_str(&format!("{:<w$}\t{}\t{}\t{}\n", p.name, best[i], mean[i], std[i]));
    }
    s
}

/// Write `best`, `mean` and `std` of every parameter of `set` as a `.par` file, atomically.
pub fn write_par(path: &Path, set: &ParamSet, best: &[f64], mean: &[f64], std: &[f64]) -> std::io::Result<()> {
    write_atomic(path, format_par(set, best, mean, std).as_bytes())
}

/// Which column of a seeding `.par` becomes the initial mean. SCONE takes the `mean`
/// column unless `use_init_file_best_as_mean` (spot objective_info.cpp import_mean_std).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum InitMean {
    /// The `best` column.
    Best,
    /// The `mean` column (SCONE's default).
    Mean,
}

/// Where the initial per-parameter width of a seeded optimization comes from: the
/// scenario's declared std, or the seeding file's std column (SCONE's default,
/// `use_init_file_std = 1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum InitStd {
    /// The std declared in the scenario.
    Scenario,
    /// The file's std column, scaled by `std_factor` and shifted by `std_offset`.
    File,
}

/// Width of a set after the first, which restarts at the previous set's best
/// (docs/optimization.md, "Seeding and restarting").
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum RestartStd {
    /// The std declared in the scenario.
    Scenario,
    /// The std the previous set's best run ended with (the default).
    Previous,
}

/// How an optimization seeded from a `.par` starts (SCONE's init_file keys).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeedOptions {
    /// Which column becomes the initial mean (SCONE's use_init_file_best_as_mean).
    pub mean: InitMean,
    /// Where the initial std comes from (SCONE's use_init_file_std).
    pub std: InitStd,
    /// File std x factor + offset (SCONE's init_file_std_factor, init_file_std_offset).
    pub std_factor: f64,
    /// Added to the scaled file std (SCONE's init_file_std_offset).
    pub std_offset: f64,
}

impl Default for SeedOptions {
    /// SCONE's defaults: the mean column, the file's std x 1 + 0.
    fn default() -> Self {
        SeedOptions { mean: InitMean::Mean, std: InitStd::File, std_factor: 1.0, std_offset: 0.0 }
    }
}

/// The starting distribution of an optimization: a mean and a per-parameter std.
#[derive(Debug, Clone, PartialEq)]
pub struct Seed {
    /// Initial mean per free parameter.
    pub mean: Vec<f64>,
    /// Initial std per free parameter.
    pub std: Vec<f64>,
}

impl Seed {
    /// The scenario's declared means and stds (an unseeded optimization).
    pub fn declared(set: &ParamSet) -> Seed {
        Seed { mean: set.means(), std: set.stds() }
    }

    /// The median over the parameters of this seed's std / the declared std: far below 1 for
    /// a seed that converged long ago, whose runs barely move (CMA-ES steps scale with it).
    pub fn width_ratio(&self, set: &ParamSet) -> f64 {
        let mut r: Vec<f64> = self.std.iter().zip(set.stds()).filter(|(_, d)| *d > 0.0).map(|(s, d)| s / d).collect();
        if r.is_empty() {
            return 1.0;
        }
        r.sort_by(f64::total_cmp);
        r[r.len() / 2]
    }
}

/// Below this median width ratio a seeded optimization is warned that it may barely move.
/// Measured against healthy_self_selected.yaml's declared stds: init/healthy.par starts at 1/4,
/// the committed 1500-generation results at 1/12 to 1/40, the paper-budget healthy solution
/// (3000 generations) at 1/625; a unilateral deficit seeded that narrow stayed a fall for 300
/// generations (docs/optimization.md, "Seeding from a .par").
pub const NARROW_SEED: f64 = 1.0 / 200.0;

/// A warning for a seed narrower than `NARROW_SEED` times the declared width, else None.
pub fn narrow_seed_warning(seed: &Seed, set: &ParamSet, file: &str) -> Option<String> {
    let r = seed.width_ratio(set);
    (r < NARROW_SEED).then(|| format!("warning: {file} starts the runs {:.0}x narrower than the scenario's declared std (median over the \
        parameters): CMA-ES steps scale with it, so the runs may barely move; --init-std scenario or --init-std-factor widens them", 1.0 / r))
}

/// The starting distribution from a seeding file, after SCONE's import_mean_std: each
/// named parameter starts at the chosen column (`best` where a file has no mean column)
/// and, with `InitStd::File`, at std x factor + offset; parameters the file lacks, or
/// lines without a std column, keep the scenario's mean or std, and entries that name no
/// parameter are skipped (`values_from_par`). A resulting std of 0 or
/// less is an error naming the line (SCONE would lock the parameter; gaitsim declares
/// fixed values in the scenario instead).
pub(crate) fn seed_from_par(path: &str, entries: &[ParEntry], set: &ParamSet, opt: &SeedOptions) -> Result<(Seed, ParCoverage), InputError> {
    let (best, coverage) = values_from_par(path, entries, set)?;
    let mut seed = Seed { mean: best, std: set.stds() };
    for (e, i) in assign(path, entries, set)?.0 {
        let p = &set.params[i];
        if let (InitMean::Mean, Some(m)) = (opt.mean, e.mean) {
            if m < p.min || m > p.max {
                return Err(InputError::new(path, Some(e.line), e.name.clone(),
                    format!("mean {m} lies outside the declared range [{}, {}]", p.min, p.max)));
            }
            seed.mean[i] = m;
        }
        if let (InitStd::File, Some(s)) = (opt.std, e.std) {
            let s = s * opt.std_factor + opt.std_offset;
            if !(s > 0.0) {
                return Err(InputError::new(path, Some(e.line), e.name.clone(), format!(
                    "initial std {s} (file std x {} + {}) must be > 0; use --init-std scenario, or fix the parameter in the scenario",
                    opt.std_factor, opt.std_offset)));
            }
            seed.std[i] = s;
        }
    }
    if let Some(pair) = crate::param::std_ratio_violation(&seed.std) {
        let names = set.names();
        let line = entries.iter().find(|e| e.name == names[pair.0]).map(|e| e.line);
        return Err(InputError::new(path, line, names[pair.0].clone(), crate::param::std_ratio_message(&names, &seed.std, pair)));
    }
    Ok((seed, coverage))
}

/// `seed_from_par` on a file's text (`label` names it in errors).
pub fn seed_from_text(label: &str, text: &str, set: &ParamSet, opt: &SeedOptions) -> Result<(Seed, ParCoverage), InputError> {
    seed_from_par(label, &parse_par(label, text)?, set, opt)
}

/// `seed_from_par` on a file.
pub fn read_seed(path: &str, set: &ParamSet, opt: &SeedOptions) -> Result<(Seed, ParCoverage), InputError> {
    seed_from_par(path, &read_par(path)?, set, opt)
}
