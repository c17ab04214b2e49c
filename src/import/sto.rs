//! OpenSim storage files (`.sto`) as initial states: the header up to `endheader`, a row of
//! column names, then rows of numbers; the first row is the state. Columns are coordinates,
//! speeds (`<coordinate>_u`) and activations (`<muscle>.activation`); `inDegrees=yes` turns
//! rotational values into radians. SCONE's state files are of this kind.

use crate::error::InputError;
use std::collections::BTreeMap;

type R<T> = Result<T, InputError>;

/// One state: column name -> (value, line).
pub(crate) struct StoState {
    pub(crate) values: BTreeMap<String, (f64, u64)>,
    pub(crate) in_degrees: bool,
}

pub(crate) fn read_first_row(text: &str, file: &str) -> R<StoState> {
    let mut lines = text.lines().enumerate().map(|(i, l)| (i as u64 + 1, l));
    let mut in_degrees = false;
    let mut header_end = false;
    for (ln, l) in lines.by_ref() {
        let l = l.trim();
        if let Some(v) = l.strip_prefix("inDegrees=") {
            in_degrees = match v.trim() {
                "yes" => true,
                "no" => false,
                o => return Err(InputError::new(file, Some(ln), "inDegrees", format!("`{o}`: expected yes or no"))),
            };
        }
        if l == "endheader" {
            header_end = true;
            break;
        }
    }
    if !header_end {
        return Err(InputError::new(file, None, "endheader", "no `endheader` line: not an OpenSim storage file"));
    }
    let (name_line, names) = lines.by_ref().find(|(_, l)| !l.trim().is_empty())
        .ok_or_else(|| InputError::new(file, None, "-", "no column names after endheader"))?;
    let names: Vec<&str> = names.split_whitespace().collect();
    let (row_line, row) = lines.find(|(_, l)| !l.trim().is_empty())
        .ok_or_else(|| InputError::new(file, Some(name_line), "-", "no data row"))?;
    let vals: Vec<&str> = row.split_whitespace().collect();
    if vals.len() != names.len() {
        return Err(InputError::new(file, Some(row_line), "-", format!("{} values for {} columns", vals.len(), names.len())));
    }
    let mut values = BTreeMap::new();
    for (n, v) in names.iter().zip(vals) {
        let x = v.parse::<f64>().ok().filter(|x| x.is_finite())
            .ok_or_else(|| InputError::new(file, Some(row_line), *n, format!("`{v}` is not a finite number")))?;
        if values.insert(n.to_string(), (x, row_line)).is_some() {
            return Err(InputError::new(file, Some(name_line), *n, "column given twice"));
        }
    }
    Ok(StoState { values, in_degrees })
}
