//! OpenSim joints -> our joint kinds. A planar model moves in x-y and rotates about z, so:
//! PlanarJoint (and a CustomJoint that rotates about z and translates along x and y by its
//! three coordinates) is our `planar` root; PinJoint (and a CustomJoint that rotates about z
//! by one coordinate, with x/y translations that are functions of it, such as the coupled
//! knee) is `revolute` with translation splines; WeldJoint, and any joint whose coordinates
//! are all locked, is `weld` at the locked values. Everything else is an error.

use super::osim::{Axis, Coord, Func, Joint};
use super::xml::{Xml, R};
use super::yaml_out::{num, nums, quoted, Yaml};
use crate::error::InputError;
use crate::spline::Spline;

const X: [f64; 3] = [1.0, 0.0, 0.0];
const Y: [f64; 3] = [0.0, 1.0, 0.0];
const Z: [f64; 3] = [0.0, 0.0, 1.0];

/// What a joint becomes.
enum Kind<'a> {
    Planar { rotation: &'a Coord, tx: &'a Coord, ty: &'a Coord },
    Revolute { coordinate: &'a Coord, tx: Option<&'a Func>, ty: Option<&'a Func> },
    Weld { angle: f64 },
}

fn err(x: &Xml, j: &Joint, line: u64, field: &str, msg: String) -> InputError {
    InputError::new(x.file, Some(line), field, format!("joint `{}`: {msg}", j.name))
}

pub(super) fn write_joint(x: &Xml, j: &Joint, y: &mut Yaml) -> R<()> {
    let mut offset = j.parent_pos;
    let kind = classify(x, j, &mut offset)?;
    let src = Some(j.line);
    let parent = if j.parent == "ground" { "ground".to_string() } else { j.parent.clone() };
    y.line(src, format!("  - name: {}  # <{}> line {}", quoted(&j.name), j.tag, j.line));
    let ty = match kind { Kind::Planar { .. } => "planar", Kind::Revolute { .. } => "revolute", Kind::Weld { .. } => "weld" };
    y.line(src, format!("    type: {ty}"));
    y.line(src, format!("    parent: {}", quoted(&parent)));
    y.line(src, format!("    child: {}", quoted(&j.child)));
    if !matches!(kind, Kind::Planar { .. }) {
        y.line(src, format!("    parent_offset: {}", nums(&offset)));
        y.line(src, format!("    child_offset: {}", nums(&j.child_pos)));
    }
    match kind {
        Kind::Planar { rotation, tx, ty } => {
            if offset.iter().chain(j.child_pos.iter()).any(|v| *v != 0.0) {
                return Err(err(x, j, j.line, "location", "a planar root joint with offset frames is not supported".into()));
            }
            y.line(src, "    coordinates:  # rotation, x, y");
            for c in [rotation, tx, ty] {
                y.line(Some(c.line), format!("      - {}", coord_yaml(c)));
            }
        }
        Kind::Revolute { coordinate, tx, ty } => {
            y.line(Some(coordinate.line), format!("    coordinate: {}", coord_yaml(coordinate)));
            for (k, f) in [("translation_x", tx), ("translation_y", ty)] {
                if let Some(f) = f {
                    y.line(src, format!("    {k}: {}", spline_yaml(f)));
                }
            }
        }
        Kind::Weld { angle } => {
            if angle != 0.0 {
                y.line(src, format!("    angle: {}  # locked coordinate at its default_value", num(angle)));
            }
        }
    }
    Ok(())
}

fn coord_yaml(c: &Coord) -> String {
    format!("{{name: {}, default: {}, range: {}}}", quoted(&c.name), num(c.default), nums(&c.range))
}

fn spline_yaml(f: &Func) -> String {
    let (xs, ys) = f.knots();
    format!("{{x: {}, y: {}}}", nums(&xs), nums(&ys))
}

fn eval(f: &Func, q: f64) -> f64 {
    match f {
        Func::Constant(c) => *c,
        Func::Linear(s, i) => s * q + i,
        Func::Spline(xs, ys) => Spline::new(xs, ys).eval(q).0,
    }
}

fn classify<'a>(x: &Xml, j: &'a Joint, offset: &mut [f64; 3]) -> R<Kind<'a>> {
    let coord = |name: &str, line: u64| -> R<&'a Coord> {
        j.coords.iter().find(|c| c.name == name)
            .ok_or_else(|| err(x, j, line, "coordinates", format!("transform axis names unknown coordinate `{name}`")))
    };
    match j.tag.as_str() {
        "WeldJoint" => Ok(Kind::Weld { angle: 0.0 }),
        "PinJoint" => {
            let [c] = j.coords.as_slice() else {
                return Err(err(x, j, j.line, "coordinates", "a PinJoint needs exactly one coordinate".into()));
            };
            Ok(if c.locked { Kind::Weld { angle: c.default } } else { Kind::Revolute { coordinate: c, tx: None, ty: None } })
        }
        "PlanarJoint" => {
            let [r, tx, ty] = j.coords.as_slice() else {
                return Err(err(x, j, j.line, "coordinates", "a PlanarJoint needs three coordinates".into()));
            };
            planar_root(x, j, r, tx, ty)
        }
        "CustomJoint" => custom(x, j, offset, &coord),
        t => Err(err(x, j, j.line, t, format!("<{t}> is not supported (PinJoint, WeldJoint, PlanarJoint, CustomJoint)"))),
    }
}

fn planar_root<'a>(x: &Xml, j: &'a Joint, r: &'a Coord, tx: &'a Coord, ty: &'a Coord) -> R<Kind<'a>> {
    if j.parent != "ground" {
        return Err(err(x, j, j.line, "parent", "a planar joint must have ground as its parent".into()));
    }
    if let Some(c) = [r, tx, ty].into_iter().find(|c| c.locked) {
        return Err(err(x, j, c.line, "locked", format!("locking `{}` of a planar root is not supported", c.name)));
    }
    Ok(Kind::Planar { rotation: r, tx, ty })
}

fn is_identity(f: &Func) -> bool {
    matches!(f, Func::Linear(s, i) if *s == 1.0 && *i == 0.0)
}

/// A CustomJoint's SpatialTransform, reduced to one of our kinds.
fn custom<'a>(x: &Xml, j: &'a Joint, offset: &mut [f64; 3], coord: &dyn Fn(&str, u64) -> R<&'a Coord>) -> R<Kind<'a>> {
    let mut rotation: Option<&'a Coord> = None;
    let mut trans: [Option<(&'a Axis, Option<&'a Coord>)>; 3] = [None, None, None];
    for a in &j.axes {
        let c = a.coordinate.as_deref().map(|n| coord(n, a.line)).transpose()?;
        if a.name.starts_with("rotation") {
            match c {
                None if matches!(a.func, Func::Constant(v) if v == 0.0) => {}
                Some(c) if a.axis == Z && is_identity(&a.func) && rotation.is_none() => rotation = Some(c),
                _ => return Err(err(x, j, a.line, "SpatialTransform",
                    format!("{}: only one rotation, about z, equal to its coordinate, is supported", a.name))),
            }
        } else {
            let k = [X, Y, Z].iter().position(|v| *v == a.axis).ok_or_else(|| err(x, j, a.line, "axis",
                format!("{}: translation axes must be x, y or z", a.name)))?;
            if trans[k].is_some() {
                return Err(err(x, j, a.line, "axis", format!("{}: two translations along one axis", a.name)));
            }
            trans[k] = Some((a, c));
        }
    }
    let root_like = trans[0].is_some_and(|(a, c)| c.is_some() && is_identity(&a.func))
        && trans[1].is_some_and(|(a, c)| c.is_some() && is_identity(&a.func));
    if let (Some(r), true) = (rotation, root_like) {
        return planar_root(x, j, r, trans[0].unwrap().1.unwrap(), trans[1].unwrap().1.unwrap());
    }
    let mut funcs: [Option<&'a Func>; 2] = [None, None];
    for (k, t) in trans.iter().enumerate() {
        let Some((a, c)) = t else { continue };
        match (c, rotation) {
            (None, _) => offset[k] += eval(&a.func, 0.0),
            (Some(c), Some(r)) if c.name == r.name && k < 2 => funcs[k] = Some(&a.func),
            (Some(c), None) if c.locked => offset[k] += eval(&a.func, c.default),
            _ => return Err(err(x, j, a.line, "SpatialTransform",
                format!("{}: a translation must be constant or a function of the joint's rotation coordinate", a.name))),
        }
    }
    match rotation {
        None => Ok(Kind::Weld { angle: 0.0 }),
        Some(r) if r.locked => {
            for (k, f) in funcs.iter().enumerate() {
                if let Some(f) = f { offset[k] += eval(f, r.default); }
            }
            Ok(Kind::Weld { angle: r.default })
        }
        Some(r) => Ok(Kind::Revolute { coordinate: r, tx: funcs[0], ty: funcs[1] }),
    }
}
