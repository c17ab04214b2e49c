//! SCONE's property-tree syntax (`.scone`, zml): `key = value`, `key { children }`,
//! `key = [ a b c ]`, quoted strings, `#` and `//` line comments, `/* */` block comments and
//! `<< file >>` includes resolved relative to the including file. Every node keeps the file
//! and line it was written on, so later errors can point at it.

use crate::error::InputError;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone)]
pub(crate) struct PNode {
    pub(crate) key: String,
    /// Empty for blocks.
    pub(crate) value: String,
    pub(crate) children: Vec<PNode>,
    pub(crate) file: PathBuf,
    pub(crate) line: u64,
}

impl PNode {
    pub(crate) fn get(&self, key: &str) -> Option<&PNode> {
        self.children.iter().find(|c| c.key == key)
    }
    pub(crate) fn err(&self, msg: impl Into<String>) -> InputError {
        InputError::new(&self.file.display().to_string(), Some(self.line), &self.key, msg)
    }
}

/// Largest include depth (a cycle otherwise recurses forever).
const MAX_INCLUDE_DEPTH: usize = 8;

/// Deepest nesting of `{ }` blocks: SCONE's scenarios nest about 6 deep; a limit keeps a
/// damaged or hostile file from exhausting the stack (the parser recurses per block).
const MAX_NESTING: usize = 256;

/// Parse a file and its includes.
pub(crate) fn parse_file(path: &Path, read: &dyn Fn(&Path) -> std::io::Result<String>) -> Result<Vec<PNode>, InputError> {
    parse_file_depth(path, read, 0)
}

fn parse_file_depth(path: &Path, read: &dyn Fn(&Path) -> std::io::Result<String>, depth: usize) -> Result<Vec<PNode>, InputError> {
    let label = path.display().to_string();
    let text = read(path).map_err(|e| InputError::new(&label, None, "-", format!("cannot read: {e}")))?;
    let mut p = Parser { s: text.as_bytes(), i: 0, line: 1, file: path, read, depth, nesting: 0 };
    let nodes = p.block(false)?;
    Ok(nodes)
}

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
    line: u64,
    file: &'a Path,
    read: &'a dyn Fn(&Path) -> std::io::Result<String>,
    depth: usize,
    /// `{ }` blocks open at the cursor.
    nesting: usize,
}

impl Parser<'_> {
    fn err(&self, key: &str, msg: impl Into<String>) -> InputError {
        InputError::new(&self.file.display().to_string(), Some(self.line), key, msg)
    }

    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn bump(&mut self) {
        if self.peek() == Some(b'\n') {
            self.line += 1;
        }
        self.i += 1;
    }

    /// Skip white space and comments.
    fn skip(&mut self) -> Result<(), InputError> {
        while let Some(c) = self.peek() {
            if c.is_ascii_whitespace() {
                self.bump();
            } else if c == b'#' || (c == b'/' && self.s.get(self.i + 1) == Some(&b'/')) {
                while self.peek().is_some_and(|c| c != b'\n') {
                    self.bump();
                }
            } else if c == b'/' && self.s.get(self.i + 1) == Some(&b'*') {
                let start = self.line;
                self.i += 2;
                while !(self.peek() == Some(b'*') && self.s.get(self.i + 1) == Some(&b'/')) {
                    if self.peek().is_none() {
                        return Err(InputError::new(&self.file.display().to_string(), Some(start), "-", "unterminated /* comment"));
                    }
                    self.bump();
                }
                self.i += 2;
            } else {
                break;
            }
        }
        Ok(())
    }

    fn word(&mut self) -> String {
        let start = self.i;
        while self.peek().is_some_and(|c| !c.is_ascii_whitespace() && !b"={}[]\"#".contains(&c)) {
            self.bump();
        }
        String::from_utf8_lossy(&self.s[start..self.i]).to_string()
    }

    /// Children until `}` (nested) or the end of the file (top level).
    fn block(&mut self, nested: bool) -> Result<Vec<PNode>, InputError> {
        if nested {
            self.nesting += 1;
            if self.nesting > MAX_NESTING {
                return Err(self.err("{", format!("blocks nest deeper than {MAX_NESTING}")));
            }
        }
        let out = self.block_items(nested);
        if nested {
            self.nesting -= 1;
        }
        out
    }

    fn block_items(&mut self, nested: bool) -> Result<Vec<PNode>, InputError> {
        let mut out = Vec::new();
        loop {
            self.skip()?;
            match self.peek() {
                None if nested => return Err(self.err("-", "missing `}` at the end of the file")),
                None => return Ok(out),
                Some(b'}') if nested => {
                    self.bump();
                    return Ok(out);
                }
                Some(b'}') => return Err(self.err("-", "`}` without a matching `{`")),
                Some(b'<') if self.s.get(self.i + 1) == Some(&b'<') => out.extend(self.include()?),
                Some(_) => out.push(self.node()?),
            }
        }
    }

    fn include(&mut self) -> Result<Vec<PNode>, InputError> {
        let line = self.line;
        self.i += 2;
        let start = self.i;
        while !(self.peek() == Some(b'>') && self.s.get(self.i + 1) == Some(&b'>')) {
            if self.peek().is_none_or(|c| c == b'\n') {
                return Err(self.err("<<", "an include `<< file >>` must close on its line"));
            }
            self.bump();
        }
        let name = String::from_utf8_lossy(&self.s[start..self.i]).trim().to_string();
        self.i += 2;
        if self.depth >= MAX_INCLUDE_DEPTH {
            return Err(InputError::new(&self.file.display().to_string(), Some(line), "<<", "includes nest too deep (a cycle?)"));
        }
        let path = self.file.parent().unwrap_or(Path::new(".")).join(&name);
        if (self.read)(&path).is_err() {
            return Err(InputError::new(&self.file.display().to_string(), Some(line), "<<", format!("included file {} not found", path.display())));
        }
        parse_file_depth(&path, self.read, self.depth + 1)
    }

    fn node(&mut self) -> Result<PNode, InputError> {
        let line = self.line;
        let key = self.word();
        if key.is_empty() {
            let c = self.peek().map(|c| c as char).unwrap_or(' ');
            return Err(self.err("-", format!("expected a key, found `{c}`")));
        }
        self.skip()?;
        let mut n = PNode { key: key.clone(), value: String::new(), children: vec![], file: self.file.to_path_buf(), line };
        match self.peek() {
            Some(b'{') => {
                self.bump();
                n.children = self.block(true)?;
            }
            Some(b'=') => {
                self.bump();
                self.skip()?;
                match self.peek() {
                    Some(b'{') => {
                        self.bump();
                        n.children = self.block(true)?;
                    }
                    Some(b'"') => n.value = self.quoted(&key)?,
                    Some(b'[') => n.value = self.array(&key)?,
                    _ => {
                        n.value = self.word();
                        if n.value.is_empty() {
                            return Err(self.err(&key, format!("`{key} =` has no value")));
                        }
                    }
                }
            }
            _ => return Err(self.err(&key, format!("expected `=` or `{{` after `{key}`"))),
        }
        Ok(n)
    }

    fn quoted(&mut self, key: &str) -> Result<String, InputError> {
        self.bump();
        let start = self.i;
        while self.peek() != Some(b'"') {
            if self.peek().is_none() {
                return Err(self.err(key, "unterminated string"));
            }
            self.bump();
        }
        let v = String::from_utf8_lossy(&self.s[start..self.i]).to_string();
        self.bump();
        Ok(v)
    }

    fn array(&mut self, key: &str) -> Result<String, InputError> {
        let start = self.i;
        while self.peek() != Some(b']') {
            if self.peek().is_none() {
                return Err(self.err(key, "unterminated `[`"));
            }
            self.bump();
        }
        self.bump();
        Ok(String::from_utf8_lossy(&self.s[start..self.i]).to_string())
    }
}

/// SCONE reads numbers with strtod: the numeric prefix counts and the rest is ignored
/// (`-4.903325*1` is -4.903325). Returns None if there is no numeric prefix.
pub(crate) fn strtod_prefix(s: &str) -> Option<f64> {
    let s = s.trim();
    let mut best = None;
    for end in (1..=s.len()).rev() {
        if !s.is_char_boundary(end) {
            continue;
        }
        if let Ok(v) = s[..end].parse::<f64>() {
            best = Some(v);
            break;
        }
    }
    best.filter(|v| v.is_finite())
}
