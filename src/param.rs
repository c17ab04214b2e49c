//! Free parameters, declared inline in scenario files with SCONE's syntax
//! `mean~std<min,max>`, and the ordered set of them that the optimizer searches.

use serde::de::{self, Deserializer, Visitor};
use serde::Deserialize;
use std::collections::HashMap;
use std::fmt;

/// A value as written in a scenario: a number (fixed), a declaration string, or a
/// reference `$name` to a shared value declared under `parameters:`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum ParamValue {
    Number(f64),
    Text(String),
}

impl<'de> Deserialize<'de> for ParamValue {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = ParamValue;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number, a free parameter `mean~std<min,max>`, or `$name`")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<ParamValue, E> {
                Ok(ParamValue::Number(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<ParamValue, E> {
                Ok(ParamValue::Number(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<ParamValue, E> {
                Ok(ParamValue::Number(v as f64))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<ParamValue, E> {
                Ok(ParamValue::Text(v.to_string()))
            }
        }
        d.deserialize_any(V)
    }
}

/// A parsed declaration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Decl {
    Fixed(f64),
    Free { mean: f64, std: f64, min: f64, max: f64 },
}

fn num(s: &str, what: &str) -> Result<f64, String> {
    let t = s.trim();
    let v: f64 = t.parse().map_err(|_| format!("`{t}` is not a number ({what})"))?;
    if !v.is_finite() {
        return Err(format!("{what} must be finite"));
    }
    Ok(v)
}

/// Default auto_std_factor: the std of a `~mean<min,max>` declaration is
/// max(0.1 |mean|, 0.01), a tenth of the starting value, wide enough for CMA-ES to move
/// every parameter and narrow enough to stay near a working gait.
pub(crate) const DEFAULT_AUTO_STD_FACTOR: f64 = 0.1;

/// Parse `mean~std<min,max>`. Forms: `x` (fixed), `mean~std`, `mean~std<min,max>`,
/// `~mean<min,max>` (SCONE: std = max(auto_std_factor |mean|, 0.01)).
pub(crate) fn parse_decl(text: &str, auto_std_factor: f64) -> Result<Decl, String> {
    let s = text.trim();
    let (body, bounds) = match s.find('<') {
        Some(i) => {
            let rest = &s[i + 1..];
            let close = rest.strip_suffix('>').ok_or_else(|| format!("`{s}`: bounds must end with `>`"))?;
            let (lo, hi) = close.split_once(',').ok_or_else(|| format!("`{s}`: bounds must be `<min,max>`"))?;
            (&s[..i], Some((num(lo, "min")?, num(hi, "max")?)))
        }
        None => (s, None),
    };
    let (mean, std) = match body.split_once('~') {
        None => {
            if bounds.is_some() {
                return Err(format!("`{s}`: a bounded parameter needs `~` (mean~std<min,max> or ~mean<min,max>)"));
            }
            return Ok(Decl::Fixed(num(body, "value")?));
        }
        Some(("", m)) => {
            let mean = num(m, "mean")?;
            (mean, (auto_std_factor * mean.abs()).max(0.01))
        }
        Some((m, sd)) => (num(m, "mean")?, num(sd, "std")?),
    };
    if !(std > 0.0) {
        return Err(format!("`{s}`: std must be positive"));
    }
    let (min, max) = bounds.unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
    if !(min <= max) {
        return Err(format!("`{s}`: min must not exceed max"));
    }
    if mean < min || mean > max {
        return Err(format!("`{s}`: mean {mean} lies outside [{min}, {max}]"));
    }
    Ok(Decl::Free { mean, std, min, max })
}

/// Widest initial std over the narrowest that an optimization accepts. CMA-ES starts from
/// the covariance diag(std^2); past a condition number of 1e14 (pycma's tolconditioncov) the
/// eigen decomposition loses the narrow directions to round-off, and the step size then
/// grows without bound.
pub(crate) const MAX_STD_RATIO: f64 = 1e7;

/// The (widest, narrowest) pair of `std` when their ratio exceeds `MAX_STD_RATIO`.
pub(crate) fn std_ratio_violation(std: &[f64]) -> Option<(usize, usize)> {
    let by = |a: &(usize, &f64), b: &(usize, &f64)| a.1.total_cmp(b.1);
    let wide = std.iter().enumerate().max_by(by)?.0;
    let narrow = std.iter().enumerate().min_by(by)?.0;
    (std[wide] > std[narrow] * MAX_STD_RATIO).then_some((wide, narrow))
}

/// The message for `std_ratio_violation`'s pair.
pub(crate) fn std_ratio_message(names: &[String], std: &[f64], (wide, narrow): (usize, usize)) -> String {
    format!("initial std {:e} is {:.1e} times that of `{}` ({:e}); CMA-ES takes at most {:e} times (a covariance condition of 1e14)",
        std[wide], std[wide] / std[narrow], names[narrow], std[narrow], MAX_STD_RATIO)
}

/// A number resolved at run time: fixed, or the value of free parameter `i`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum ParamRef {
    Fixed(f64),
    Free(usize),
}

impl ParamRef {
    #[inline]
    pub(crate) fn get(&self, x: &[f64]) -> f64 {
        match *self {
            ParamRef::Fixed(v) => v,
            ParamRef::Free(i) => x[i],
        }
    }
    /// Largest value this can take (for sizing delay buffers).
    pub(crate) fn upper(&self, set: &ParamSet) -> f64 {
        match *self {
            ParamRef::Fixed(v) => v,
            ParamRef::Free(i) => {
                let p = &set.params[i];
                if p.max.is_finite() { p.max } else { p.mean + 10.0 * p.std }
            }
        }
    }
}

/// One free parameter of the optimization, declared `mean~std<min,max>` (SCONE's syntax).
#[derive(Debug, Clone, PartialEq)]
pub struct FreeParam {
    /// Name, as SCONE names it in `.par` files (e.g. `hip_flexion_r.offset`).
    pub name: String,
    /// Initial mean.
    pub mean: f64,
    /// Initial std of the CMA-ES search (> 0).
    pub std: f64,
    /// Lower bound, to which CMA-ES candidates are clamped (-inf when undeclared).
    pub min: f64,
    /// Upper bound, to which CMA-ES candidates are clamped (+inf when undeclared).
    pub max: f64,
}

/// Another controller form's name for parameters of a set: the name a symmetric controller
/// gives the per-leg parameters of both legs, or a per-leg name of a symmetric controller's
/// parameter (docs/controller.md, "Per-leg controllers").
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Alias {
    /// The symmetric name of these per-leg parameters (one per leg): a symmetric `.par`
    /// seeds each of them.
    Symmetric(Vec<usize>),
    /// A per-leg name of this symmetric parameter: a per-leg `.par` cannot seed it.
    PerLeg(usize),
}

/// Free parameters in declaration order. A name declared twice (e.g. by both legs of a
/// symmetric controller) is one parameter, as in SCONE.
#[derive(Debug, Clone, Default)]
pub struct ParamSet {
    /// The parameters, in declaration order (the order of the optimizer's vector).
    pub params: Vec<FreeParam>,
    index: HashMap<String, usize>,
    aliases: HashMap<String, Alias>,
}

impl ParamSet {
    /// Number of free parameters.
    pub fn len(&self) -> usize {
        self.params.len()
    }
    /// True when the scenario declares no free parameter.
    pub fn is_empty(&self) -> bool {
        self.params.is_empty()
    }
    /// Position of the parameter named `name` in the vector.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.index.get(name).copied()
    }
    /// The parameter names, in order (checkpoints, .par files).
    pub fn names(&self) -> Vec<String> {
        self.params.iter().map(|p| p.name.clone()).collect()
    }

    /// Declared means, in order.
    pub fn means(&self) -> Vec<f64> {
        self.params.iter().map(|p| p.mean).collect()
    }
    /// Declared stds, in order.
    pub fn stds(&self) -> Vec<f64> {
        self.params.iter().map(|p| p.std).collect()
    }
    /// The parameters another controller form names `name` (`Alias`), if any.
    pub(crate) fn alias(&self, name: &str) -> Option<&Alias> {
        self.aliases.get(name)
    }

    /// Record `name` as the other controller form's name of free parameter `p`: its
    /// symmetric name (`per_leg`: p is a per-leg parameter) or one of its per-leg names.
    pub(crate) fn add_alias(&mut self, name: &str, p: ParamRef, per_leg: bool) {
        let ParamRef::Free(i) = p else { return };
        if self.index.contains_key(name) {
            return;
        }
        if per_leg {
            match self.aliases.entry(name.to_string()).or_insert_with(|| Alias::Symmetric(Vec::new())) {
                Alias::Symmetric(list) if !list.contains(&i) => list.push(i),
                _ => {}
            }
        } else {
            self.aliases.entry(name.to_string()).or_insert(Alias::PerLeg(i));
        }
    }

    /// Register a declaration under `name`; fixed values need no entry.
    pub(crate) fn declare(&mut self, name: &str, decl: Decl) -> ParamRef {
        match decl {
            Decl::Fixed(v) => ParamRef::Fixed(v),
            Decl::Free { mean, std, min, max } => {
                if let Some(&i) = self.index.get(name) {
                    return ParamRef::Free(i);
                }
                self.index.insert(name.to_string(), self.params.len());
                self.params.push(FreeParam { name: name.to_string(), mean, std, min, max });
                ParamRef::Free(self.params.len() - 1)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declarations() {
        assert_eq!(parse_decl("0.5", 0.1).unwrap(), Decl::Fixed(0.5));
        assert_eq!(parse_decl("1.0~0.01<0,2>", 0.1).unwrap(), Decl::Free { mean: 1.0, std: 0.01, min: 0.0, max: 2.0 });
        match parse_decl("~0.63<0,10>", 0.02).unwrap() {
            Decl::Free { mean, std, min, max } => {
                assert_eq!((mean, min, max), (0.63, 0.0, 10.0));
                assert!((std - 0.0126).abs() < 1e-12);
            }
            d => panic!("{d:?}"),
        }
        // the 0.01 floor of the automatic std
        assert!(matches!(parse_decl("~0.1<-1,1>", 0.02).unwrap(), Decl::Free { std, .. } if std == 0.01));
        assert!(matches!(parse_decl("0~0.5", 0.1).unwrap(), Decl::Free { min, .. } if min == f64::NEG_INFINITY));
        for bad in ["~", "abc", "~0.5<0,1", "~2<0,1>", "0.5~-1<0,1>", "~0.5<1,0>", "0.5<0,1>", "~nan<0,1>"] {
            assert!(parse_decl(bad, 0.1).is_err(), "{bad} should be rejected");
        }
    }

    #[test]
    fn shared_names_are_one_parameter() {
        let mut s = ParamSet::default();
        let d = Decl::Free { mean: 1.0, std: 0.1, min: 0.0, max: 2.0 };
        let a = s.declare("x", d);
        let b = s.declare("x", d);
        let c = s.declare("y", d);
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_eq!(s.len(), 2);
        assert_eq!(s.declare("z", Decl::Fixed(3.0)), ParamRef::Fixed(3.0));
        assert_eq!(s.len(), 2);
    }
}
