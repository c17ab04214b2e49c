//! Small helpers over roxmltree for reading OpenSim documents: line numbers, typed
//! property reads, and the check that an element holds nothing we would silently ignore.

use crate::error::InputError;
use roxmltree::{Document, Node};

pub(crate) type R<T> = Result<T, InputError>;

/// Elements that only draw the model (OpenSim's visualisation); skipping them cannot change
/// the dynamics.
pub(crate) const DISPLAY_ONLY: &[&str] = &[
    "VisibleObject", "attached_geometry", "FrameGeometry", "frame_geometry", "Appearance",
    "display_preference", "color", "geometry_file", "texture_file", "scale_factors",
    "show_axes", "opacity", "DisplayGeometry", "GeometrySet", "transform",
];

pub(crate) struct Xml<'a> {
    pub(crate) doc: &'a Document<'a>,
    pub(crate) file: &'a str,
}

impl<'a> Xml<'a> {
    pub(crate) fn line(&self, n: Node) -> u64 {
        self.doc.text_pos_at(n.range().start).row as u64
    }

    pub(crate) fn err(&self, n: Node, field: &str, msg: impl Into<String>) -> InputError {
        InputError::new(self.file, Some(self.line(n)), field, msg)
    }

    /// The first element child with tag `name`.
    pub(crate) fn child<'b>(&self, n: Node<'b, 'b>, name: &str) -> Option<Node<'b, 'b>> {
        n.children().find(|c| c.is_element() && c.tag_name().name() == name)
    }

    pub(crate) fn elements<'b>(&self, n: Node<'b, 'b>) -> impl Iterator<Item = Node<'b, 'b>> {
        n.children().filter(|c| c.is_element())
    }

    /// Trimmed text of child `name`, if present.
    pub(crate) fn text<'b>(&self, n: Node<'b, 'b>, name: &str) -> Option<&'b str> {
        self.child(n, name).map(|c| c.text().unwrap_or("").trim())
    }

    pub(crate) fn name_attr(&self, n: Node) -> String {
        n.attribute("name").unwrap_or("").to_string()
    }

    /// Numbers of child `name` (whitespace-separated), or None if absent.
    pub(crate) fn nums(&self, n: Node, name: &str) -> R<Option<Vec<f64>>> {
        let Some(c) = self.child(n, name) else { return Ok(None) };
        parse_nums(c.text().unwrap_or("")).map(Some).map_err(|t| {
            self.err(c, &format!("{}.{name}", n.tag_name().name()), format!("`{t}` is not a finite number"))
        })
    }

    pub(crate) fn vec_n(&self, n: Node, name: &str, len: usize) -> R<Option<Vec<f64>>> {
        match self.nums(n, name)? {
            Some(v) if v.len() != len => Err(self.err(self.child(n, name).unwrap_or(n),
                &format!("{}.{name}", n.tag_name().name()), format!("expected {len} numbers, found {}", v.len()))),
            other => Ok(other),
        }
    }

    /// A single number, or None if the property is absent.
    pub(crate) fn num(&self, n: Node, name: &str) -> R<Option<f64>> {
        Ok(self.vec_n(n, name, 1)?.map(|v| v[0]))
    }

    pub(crate) fn num_req(&self, n: Node, name: &str) -> R<f64> {
        self.num(n, name)?.ok_or_else(|| self.err(n, name, format!("<{}> needs <{name}>", n.tag_name().name())))
    }

    pub(crate) fn bool(&self, n: Node, name: &str) -> R<Option<bool>> {
        match self.text(n, name) {
            None => Ok(None),
            Some("true") | Some("1") => Ok(Some(true)),
            Some("false") | Some("0") => Ok(Some(false)),
            Some(o) => Err(self.err(self.child(n, name).unwrap_or(n), name, format!("`{o}`: expected true or false"))),
        }
    }

    /// Every element child of `n` must be in `known` or display-only; anything else could
    /// change the dynamics, so it is an error rather than silently ignored.
    pub(crate) fn only(&self, n: Node, known: &[&str]) -> R<()> {
        for c in self.elements(n) {
            let t = c.tag_name().name();
            if !known.contains(&t) && !DISPLAY_ONLY.contains(&t) {
                return Err(self.err(c, t, format!("<{t}> in <{}> is not supported (it may change the dynamics)",
                    n.tag_name().name())));
            }
        }
        Ok(())
    }

    /// `<X><objects>...</objects><groups/></X>`: the element children of `objects`.
    pub(crate) fn objects<'b>(&self, set: Node<'b, 'b>) -> Vec<Node<'b, 'b>> {
        match self.child(set, "objects") {
            Some(o) => self.elements(o).collect(),
            None => Vec::new(),
        }
    }
}

pub(crate) fn parse_nums(s: &str) -> Result<Vec<f64>, String> {
    s.split_whitespace()
        .map(|t| match t.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(t.to_string()),
        })
        .collect()
}

/// Last component of an OpenSim 4 socket path (`/bodyset/pelvis` -> `pelvis`).
pub(crate) fn path_leaf(p: &str) -> &str {
    p.trim().rsplit('/').next().unwrap_or("")
}
