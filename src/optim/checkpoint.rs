//! The text checkpoint's `key value` lines, read with their line numbers so a damaged
//! checkpoint is refused with the line and key that are wrong.

use crate::error::InputError;
use std::collections::HashMap;

/// One section of a checkpoint: each key's line (1-based, in the whole file) and value.
pub struct Fields<'a> {
    file: &'a str,
    map: HashMap<&'a str, (u64, &'a str)>,
    /// Line of the section's start, for keys it lacks.
    start: u64,
}

impl<'a> Fields<'a> {
    /// `text` starts at line `first_line` of `file`.
    pub fn parse(file: &'a str, text: &'a str, first_line: u64) -> Fields<'a> {
        let mut map = HashMap::new();
        for (i, l) in text.lines().enumerate() {
            let (k, v) = l.split_once(' ').unwrap_or((l.trim(), ""));
            if !k.is_empty() {
                map.insert(k, (first_line + i as u64, v));
            }
        }
        Fields { file, map, start: first_line }
    }

    pub fn err(&self, key: &str, message: impl Into<String>) -> InputError {
        let line = self.map.get(key).map(|(l, _)| *l).unwrap_or(self.start);
        InputError::new(self.file, Some(line), key, message)
    }

    pub fn has(&self, key: &str) -> bool {
        self.map.contains_key(key)
    }

    pub fn text(&self, key: &str) -> Result<&'a str, InputError> {
        self.map.get(key).map(|(_, v)| v.trim()).ok_or_else(|| self.err(key, "missing"))
    }

    /// A finite number.
    pub fn num(&self, key: &str) -> Result<f64, InputError> {
        let v: f64 = self.text(key)?.parse().map_err(|e| self.err(key, format!("not a number: {e}")))?;
        if v.is_nan() {
            return Err(self.err(key, "is NaN"));
        }
        Ok(v)
    }

    pub fn int(&self, key: &str) -> Result<u64, InputError> {
        self.text(key)?.parse().map_err(|e| self.err(key, format!("not a whole number: {e}")))
    }

    /// `n` finite numbers.
    pub fn vec(&self, key: &str, n: usize) -> Result<Vec<f64>, InputError> {
        let v = self.numbers(key, n)?;
        if v.iter().any(|x| !x.is_finite()) {
            return Err(self.err(key, "holds a non-finite value"));
        }
        Ok(v)
    }

    /// `n` numbers that may be infinite (bounds of unbounded parameters), never NaN.
    pub fn bounds(&self, key: &str, n: usize) -> Result<Vec<f64>, InputError> {
        let v = self.numbers(key, n)?;
        if v.iter().any(|x| x.is_nan()) {
            return Err(self.err(key, "holds NaN"));
        }
        Ok(v)
    }

    fn numbers(&self, key: &str, n: usize) -> Result<Vec<f64>, InputError> {
        let v: Vec<f64> = self.text(key)?.split_whitespace().map(|t| t.parse::<f64>())
            .collect::<Result<_, _>>().map_err(|e| self.err(key, format!("not a number: {e}")))?;
        if v.len() != n {
            return Err(self.err(key, format!("has {} values, expected {n}", v.len())));
        }
        Ok(v)
    }
}
