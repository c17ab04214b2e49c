//! Errors in user input (model, scenario, CSV, CLI values). They always name the file,
//! the line when known, and the field, so a researcher can fix the file without reading code.

use std::fmt;

/// A refused input, named by file, line and field so the file can be fixed without reading
/// code; it prints as file:line: field `name`: message.
#[derive(Debug, Clone)]
pub struct InputError {
    /// The file (or `command line`) holding the bad value.
    pub file: String,
    /// 1-based line of the value, when known.
    pub line: Option<u64>,
    /// The key at fault (dotted, e.g. `contact.material.dissipation`) or flag; `-` when none.
    pub field: String,
    /// What is wrong, in plain words.
    pub message: String,
    /// The input differs from what a resumed optimization recorded at its start (a flag, a
    /// sweep's settings, the scenario), as opposed to being wrong in itself.
    pub(crate) changed_since_start: bool,
}

impl InputError {
    /// An error at `file`:`line` in `field` (not marked as changed since an optimization started).
    pub fn new(file: &str, line: Option<u64>, field: impl Into<String>, message: impl Into<String>) -> Self {
        InputError { file: file.to_string(), line, field: field.into(), message: message.into(), changed_since_start: false }
    }

    /// Mark this refusal as a change since the optimization started.
    pub(crate) fn changed_since_start(mut self) -> Self {
        self.changed_since_start = true;
        self
    }
}

impl InputError {
    /// This error, found in a file that `file:line` named under `key` (a `base:`, `model:` or
    /// include): the message says which key pointed there, so both ends are named.
    pub(crate) fn referenced_from(mut self, file: &str, line: Option<u64>, key: &str) -> Self {
        if self.file != file {
            let at = match line { Some(l) => format!("{file}:{l}"), None => file.to_string() };
            self.message = format!("{} (read as `{key}` of {at})", self.message);
        }
        self
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{}: field `{}`: {}", self.file, l, self.field, self.message),
            None => write!(f, "{}: field `{}`: {}", self.file, self.field, self.message),
        }
    }
}

impl std::error::Error for InputError {}

/// Turn a serde-saphyr error into an InputError. The library's own message already names
/// the offending key (unknown field, missing field, wrong type); we add file and line.
/// `text` is the file's content: when the message names no field (a bad value), the key
/// written before the error's column on that line is the field.
pub fn yaml_error(file: &str, text: &str, err: &serde_saphyr::Error) -> InputError {
    let loc = err.location();
    let line = loc.as_ref().map(|l| l.line());
    let msg = err.to_string();
    let field = extract_field(&msg)
        .or_else(|| loc.as_ref().and_then(|l| key_before(text, l.line(), l.column())))
        .unwrap_or_else(|| "-".to_string());
    InputError::new(file, line, field, msg.lines().next().unwrap_or("").to_string())
}

/// The mapping key that precedes column `col` (1-based) on line `line` (1-based).
fn key_before(text: &str, line: u64, col: u64) -> Option<String> {
    let l = text.lines().nth(line.checked_sub(1)? as usize)?;
    let upto: String = l.chars().take(col.saturating_sub(1) as usize).collect();
    let colon = upto.rfind(':')?;
    let key: String = upto[..colon].chars().rev().take_while(|c| c.is_alphanumeric() || *c == '_' || *c == '.').collect();
    if key.is_empty() { None } else { Some(key.chars().rev().collect()) }
}

fn extract_field(msg: &str) -> Option<String> {
    // serde's messages quote the field in backticks: "unknown field `foo`", "missing field
    // `bar`"; other backticks quote values ("unknown variant `x`"), whose key precedes them.
    let start = msg.find("field `")? + "field ".len();
    let rest = &msg[start + 1..];
    let end = rest.find('`')?;
    Some(rest[..end].to_string())
}
