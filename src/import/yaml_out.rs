//! Line-by-line YAML writer that remembers, for every line it writes, the line of the source
//! file it came from. Importers write our YAML formats through it; when the YAML is then
//! compiled, an error on a YAML line is reported at the source file's line instead.

use crate::error::InputError;

#[derive(Debug, Default, Clone)]
pub struct Yaml {
    pub text: String,
    /// Source of each written line (index = YAML line - 1): file (index into `files`) and line.
    source: Vec<Option<(usize, u64)>>,
    files: Vec<String>,
}

impl Yaml {
    /// Write lines that come from line `src` of the main source file (files[0]).
    pub(crate) fn line(&mut self, src: Option<u64>, s: impl AsRef<str>) {
        let at = src.map(|l| (0, l));
        self.push(at, s.as_ref());
    }

    /// Write lines that come from line `line` of `file`.
    pub(crate) fn line_in(&mut self, file: &str, line: u64, s: impl AsRef<str>) {
        let fi = match self.files.iter().position(|f| f == file) {
            Some(i) => i,
            None => {
                if self.files.is_empty() {
                    self.files.push(String::new());
                }
                self.files.push(file.to_string());
                self.files.len() - 1
            }
        };
        self.push(Some((fi, line)), s.as_ref());
    }

    fn push(&mut self, at: Option<(usize, u64)>, s: &str) {
        for l in s.lines() {
            self.text.push_str(l);
            self.text.push('\n');
            self.source.push(at);
        }
    }

    /// Map an error raised while compiling this YAML (reported against `yaml_file`) back to
    /// the file and line the YAML line came from.
    pub(crate) fn remap(&self, mut e: InputError, yaml_file: &str) -> InputError {
        if e.file != yaml_file {
            return e;
        }
        let src = e.line.and_then(|l| self.source.get(l.saturating_sub(1) as usize).copied().flatten());
        e.line = src.map(|(_, l)| l);
        if let Some((fi, _)) = src
            && fi > 0 {
                e.file = self.files[fi].clone();
            }
        e
    }
}

/// A number as YAML: shortest text that reads back to the same f64.
pub(crate) fn num(v: f64) -> String {
    format!("{v:?}")
}

pub(crate) fn nums(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| num(*x)).collect();
    format!("[{}]", parts.join(", "))
}

/// A string as a double-quoted YAML scalar.
pub(crate) fn quoted(s: &str) -> String {
    let mut out = String::from("\"");
    for ch in s.chars() {
        match ch {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\x{:02x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
