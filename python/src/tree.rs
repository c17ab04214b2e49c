//! A scenario's sections as plain YAML trees, for `Scenario.set` on any key of the
//! `objective:`, `controller:` and `optimizer:` sections: the scenario's chain of `base:`
//! files merged section by section (as the library merges them), the controller's
//! `include:` inlined, one value replaced, and the section written back as flow YAML into
//! the derived scenario file. Maps keep their file order (free parameters are numbered in
//! declaration order), so an unchanged section reads back to the same scenario.

use gaitsim::error::InputError;
use gaitsim::scenario::{self, Disk, Files};
use serde::de::{Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use std::fmt;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, PartialEq)]
pub enum Node {
    Null,
    Bool(bool),
    Int(i64),
    Float(f64),
    Text(String),
    Seq(Vec<Node>),
    Map(Vec<(String, Node)>),
}

impl<'de> Deserialize<'de> for Node {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Node, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Node;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a YAML value")
            }
            fn visit_unit<E>(self) -> Result<Node, E> { Ok(Node::Null) }
            fn visit_none<E>(self) -> Result<Node, E> { Ok(Node::Null) }
            fn visit_bool<E>(self, v: bool) -> Result<Node, E> { Ok(Node::Bool(v)) }
            fn visit_i64<E>(self, v: i64) -> Result<Node, E> { Ok(Node::Int(v)) }
            fn visit_u64<E>(self, v: u64) -> Result<Node, E> {
                Ok(i64::try_from(v).map(Node::Int).unwrap_or(Node::Float(v as f64)))
            }
            fn visit_f64<E>(self, v: f64) -> Result<Node, E> { Ok(Node::Float(v)) }
            fn visit_str<E>(self, v: &str) -> Result<Node, E> { Ok(Node::Text(v.to_string())) }
            fn visit_string<E>(self, v: String) -> Result<Node, E> { Ok(Node::Text(v)) }
            fn visit_some<D2: Deserializer<'de>>(self, d: D2) -> Result<Node, D2::Error> { Node::deserialize(d) }
            fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<Node, A::Error> {
                let mut v = Vec::new();
                while let Some(n) = s.next_element()? {
                    v.push(n);
                }
                Ok(Node::Seq(v))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Node, A::Error> {
                let mut v = Vec::new();
                while let Some((k, n)) = m.next_entry::<Node, Node>()? {
                    v.push((k.key_text(), n));
                }
                Ok(Node::Map(v))
            }
        }
        d.deserialize_any(V)
    }
}

impl Node {
    /// A map key as text (YAML allows `1: x`; our files' keys are names).
    fn key_text(&self) -> String {
        match self {
            Node::Text(s) => s.clone(),
            other => other.to_yaml(),
        }
    }

    /// Flow YAML on one line; strings quoted as JSON (valid YAML), floats so they read back
    /// bit for bit.
    pub fn to_yaml(&self) -> String {
        match self {
            Node::Null => "null".into(),
            Node::Bool(b) => b.to_string(),
            Node::Int(i) => i.to_string(),
            Node::Float(f) if f.is_nan() => ".nan".into(),
            Node::Float(f) if f.is_infinite() => if *f > 0.0 { ".inf".into() } else { "-.inf".into() },
            Node::Float(f) => format!("{f:?}"),
            Node::Text(s) => serde_json::to_string(s).unwrap_or_default(),
            Node::Seq(v) => format!("[{}]", v.iter().map(Node::to_yaml).collect::<Vec<_>>().join(", ")),
            Node::Map(v) => format!("{{{}}}", v.iter().map(|(k, n)| format!("{}: {}", Node::Text(k.clone()).to_yaml(), n.to_yaml()))
                .collect::<Vec<_>>().join(", ")),
        }
    }

    fn get_mut(&mut self, key: &str) -> Option<&mut Node> {
        match self {
            Node::Map(v) => v.iter_mut().find(|(k, _)| k == key).map(|(_, n)| n),
            Node::Seq(v) => key.parse::<usize>().ok().and_then(|i| v.get_mut(i)),
            _ => None,
        }
    }

    /// What a path may continue with here (for the error of an unknown key).
    fn keys(&self) -> String {
        match self {
            Node::Map(v) => v.iter().map(|(k, _)| k.as_str()).collect::<Vec<_>>().join(", "),
            Node::Seq(v) => format!("an index below {}", v.len()),
            _ => "nothing (a value)".into(),
        }
    }
}

/// The sections `set` edits through trees.
pub const TREE_SECTIONS: &[&str] = &["objective", "controller", "optimizer"];

fn parse(file: &Path, text: &str) -> Result<Vec<(String, Node)>, InputError> {
    let label = file.display().to_string();
    match serde_saphyr::from_str::<Node>(text) {
        Ok(Node::Map(v)) => Ok(v),
        Ok(_) => Err(InputError::new(&label, Some(1), "", "a scenario file is a mapping of sections")),
        Err(e) => Err(gaitsim::error::yaml_error(&label, text, &e)),
    }
}

/// Section `name` of the scenario at `path` after its `base:` chain, and the file it is
/// written in.
fn section(path: &Path, name: &str, depth: usize) -> Result<Option<(Node, PathBuf)>, InputError> {
    let text = if scenario::is_scone(path) { scenario::scone_yaml(path, &Disk)?.text } else {
        Disk.read(path).map_err(|e| e.on(path))?
    };
    let top = parse(path, &text)?;
    if let Some((_, n)) = top.iter().find(|(k, _)| k == name) {
        return Ok(Some((n.clone(), path.to_path_buf())));
    }
    match top.iter().find(|(k, _)| k == "base") {
        // the library has checked the chain's depth and files when it loaded the scenario
        Some((_, Node::Text(b))) if depth < 8 => section(&scenario::rel(path, b), name, depth + 1),
        _ => Ok(None),
    }
}

/// The controller block with its `include:` read in (relative to the file it is written
/// in); keys beside the include (`symmetric`) win over the included file's.
fn inline_include(node: Node, file: &Path) -> Result<Node, InputError> {
    let Node::Map(entries) = &node else { return Ok(node) };
    let Some((_, Node::Text(inc))) = entries.iter().find(|(k, _)| k == "include") else { return Ok(node) };
    let ip = scenario::rel(file, inc);
    let text = Disk.read(&ip).map_err(|e| e.on(&ip))?;
    let mut base = parse(&ip, &text)?;
    for (k, v) in entries.iter().filter(|(k, _)| k != "include") {
        match base.iter_mut().find(|(bk, _)| bk == k) {
            Some(slot) => slot.1 = v.clone(),
            None => base.push((k.clone(), v.clone())),
        }
    }
    Ok(Node::Map(base))
}

/// Section `name` (one of TREE_SECTIONS) of the scenario at `root` with `rest` (dotted
/// keys, sequence items by index) set to `value`, written as the section's YAML text. A key
/// missing at the last step is added (the library then checks that it is one it knows);
/// one missing before it is an error naming the keys that are there.
pub fn set_in_section(root: &Path, current: Option<&str>, name: &str, rest: &str, value: Node) -> Result<String, InputError> {
    let label = root.display().to_string();
    let mut tree = match current {
        Some(text) => parse(root, text)?.into_iter().find(|(k, _)| k == name).map(|(_, n)| n).unwrap_or(Node::Map(Vec::new())),
        None => match section(root, name, 0)? {
            Some((n, file)) => inline_include(n, &file)?,
            None => Node::Map(Vec::new()),
        },
    };
    let parts: Vec<&str> = rest.split('.').collect();
    let mut at = &mut tree;
    for (i, p) in parts.iter().enumerate() {
        let last = i + 1 == parts.len();
        if at.get_mut(p).is_none() {
            let here = format!("{name}.{}", parts[..i].join("."));
            match at {
                Node::Map(v) if last => v.push((p.to_string(), Node::Null)),
                _ => return Err(InputError::new(&label, None, format!("{name}.{rest}"),
                    format!("`{p}` is not in {}; it holds {}", here.trim_end_matches('.'), at.keys()))),
            }
        }
        at = at.get_mut(p).expect("present or just added");
    }
    *at = value;
    Ok(format!("{name}: {}\n", tree.to_yaml()))
}
