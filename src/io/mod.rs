//! File helpers: atomic writes (temp file in the same folder, then rename) and CSV input
//! with errors that name file, line and column.

use crate::error::InputError;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Write `contents` to `path` atomically: readers see the old file or the new one, never
/// half of one.
pub fn write_atomic(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)?;
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    let tmp = dir.join(format!(".{name}.tmp{}", std::process::id()));
    {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
    }
    std::fs::rename(&tmp, path)
}

/// A numeric CSV table: header names and rows of numbers.
pub struct Table {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

pub fn read_numeric_csv(path: &str) -> Result<Table, InputError> {
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_path(path)
        .map_err(|e| InputError::new(path, None, "-", format!("cannot read CSV: {e}")))?;
    let columns: Vec<String> = rdr
        .headers()
        .map_err(|e| InputError::new(path, Some(1), "header", e.to_string()))?
        .iter()
        .map(|s| s.to_string())
        .collect();
    let mut rows = Vec::new();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map(|p| p.line());
            InputError::new(path, line, "-", e.to_string())
        })?;
        let line = rec.position().map(|p| p.line());
        let mut row = Vec::with_capacity(columns.len());
        for (i, v) in rec.iter().enumerate() {
            let x: f64 = v.parse().map_err(|_| {
                InputError::new(path, line, columns.get(i).cloned().unwrap_or_default(), format!("`{v}` is not a number"))
            })?;
            if !x.is_finite() {
                return Err(InputError::new(path, line, columns[i].clone(), "value must be finite"));
            }
            row.push(x);
        }
        rows.push(row);
    }
    Ok(Table { columns, rows })
}

/// Format a float compactly for CSV output (shortest representation that round-trips).
#[inline]
pub fn push_num(out: &mut String, x: f64) {
    use std::fmt::Write as _;
    let _ = write!(out, "{}", x);
}

pub mod ordered;
pub mod par;

/// Lexical normalisation (`a/b/../c` -> `a/c`), no file-system access.
pub fn normalize_path(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            std::path::Component::ParentDir => {
                if !out.pop() {
                    out.push("..");
                }
            }
            std::path::Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    out
}
