//! SCONE's parameter files (`.par`): one line per free parameter with columns
//! name, best, mean, std (whitespace separated). SCONE names are kept as they are, so
//! published SCONE results load into gaitsim scenarios that declare the same parameters.

use crate::error::InputError;
use crate::io::write_atomic;
use crate::scenario::param::ParamSet;
use std::path::Path;

#[derive(Debug, Clone, PartialEq)]
pub struct ParEntry {
    pub name: String,
    pub best: f64,
    pub mean: Option<f64>,
    pub std: Option<f64>,
    pub line: u64,
}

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

pub fn read_par(path: &str) -> Result<Vec<ParEntry>, InputError> {
    let text = std::fs::read_to_string(path).map_err(|e| InputError::new(path, None, "-", format!("cannot read parameter file: {e}")))?;
    parse_par(path, &text)
}

/// Values for every free parameter of `set`: the file's `best` where it names the
/// parameter, the declared mean otherwise. A file entry that matches no parameter, or a
/// value outside the declared bounds, is an error (it means the file belongs to another
/// controller). Returns the values and the names that kept their mean.
pub fn values_from_par(path: &str, entries: &[ParEntry], set: &ParamSet) -> Result<(Vec<f64>, Vec<String>), InputError> {
    let mut x = set.means();
    let mut seen = vec![false; set.len()];
    for e in entries {
        let i = set.index_of(&e.name).ok_or_else(|| {
            InputError::new(path, Some(e.line), e.name.clone(), "is not a free parameter of this scenario (see `gaitsim check`)")
        })?;
        let p = &set.params[i];
        if e.best < p.min || e.best > p.max {
            return Err(InputError::new(path, Some(e.line), e.name.clone(),
                format!("value {} lies outside the declared range [{}, {}]", e.best, p.min, p.max)));
        }
        x[i] = e.best;
        seen[i] = true;
    }
    let missing = set.params.iter().zip(&seen).filter(|(_, s)| !**s).map(|(p, _)| p.name.clone()).collect();
    Ok((x, missing))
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

pub fn write_par(path: &Path, set: &ParamSet, best: &[f64], mean: &[f64], std: &[f64]) -> std::io::Result<()> {
    write_atomic(path, format_par(set, best, mean, std).as_bytes())
}
