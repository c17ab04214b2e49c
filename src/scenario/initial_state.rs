//! `initial_state:`: the state file, free offsets on its values and speeds, and the ground
//! load that sets the pelvis height.

use super::base::Sourced;
use super::files::Files;
use super::rel;
use crate::error::InputError;
use crate::model::Model;
use crate::param::{parse_decl, Decl, ParamRef, ParamSet, ParamValue};
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::path::PathBuf;

/// Largest ground load, in body weights: the initial pelvis height search has no solution
/// far above the load of a single stance.
const MAX_GROUND_LOAD: f64 = 3.0;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct InitialStateSpec {
    /// STATE.yaml (coordinates, speeds, activations), relative to the scenario file.
    pub(crate) file: Option<Spanned<String>>,
    /// Free offset added to every state variable not excluded (SCONE's
    /// initial_state_offset); parameter `<coordinate>.offset` or `<coordinate>_u.offset`.
    pub(crate) offset: Option<Spanned<ParamValue>>,
    /// Offset for speeds, if different from `offset`.
    pub(crate) speed_offset: Option<Spanned<ParamValue>>,
    /// `;`-separated patterns with `*` (SCONE's initial_state_offset_exclude); speeds are
    /// named `<coordinate>_u`.
    pub(crate) offset_exclude: Option<Spanned<String>>,
    /// Set pelvis_ty so the ground carries this fraction of body weight (SCONE's
    /// initial_load); absent: keep the file's height.
    pub(crate) ground_load: Option<Spanned<f64>>,
    /// Initialise as SCONE does (ground load search and activations from the controller's
    /// first output); default false. `.scone` files set it.
    pub(crate) scone: Option<bool>,
}

/// An initial state variable: coordinate value or speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum StateVar {
    Position(usize),
    Speed(usize),
}

#[derive(Debug, Clone)]
pub struct InitialState {
    pub(crate) q: Vec<f64>,
    pub(crate) u: Vec<f64>,
    pub(crate) activation: Vec<f64>,
    pub(crate) offsets: Vec<(StateVar, ParamRef)>,
    pub ground_load: Option<f64>,
    /// SCONE's initialisation: ground load found as ModelOpenSim3::FixTkState does, and
    /// activations from the controller's first output (start.rs).
    pub(crate) scone_init: bool,
}

impl InitialState {
    /// The model's default pose at rest with minimum activations.
    fn default_for(model: &Model) -> InitialState {
        let n = model.ndof();
        InitialState {
            q: model.default_q().iter().take(n).copied().collect(),
            u: vec![0.0; n],
            activation: model.muscles.iter().map(|m| m.params.minimum_activation).collect(),
            offsets: Vec::new(),
            ground_load: None,
            scone_init: false,
        }
    }
}

/// The initial state, its offset parameters declared in `params`; files read are added to `sources`.
pub(super) fn compile(init_s: Option<&Sourced<InitialStateSpec>>, model: &Model, fs: &dyn Files, params: &mut ParamSet,
    sources: &mut Vec<PathBuf>) -> Result<InitialState, InputError> {
    let mut initial = InitialState::default_for(model);
    let Some(init_from) = init_s else { return Ok(initial) };
    let is = &init_from.value;
    let path = &init_from.file.display().to_string();
    let n = model.ndof();
    if let Some(f) = &is.file {
        let ip = rel(&init_from.file, &f.value);
        let ips = ip.display().to_string();
        let itext = fs.read(&ip).map_err(|e| InputError::new(path, Some(f.referenced.line()), "initial_state.file", e.describe(&ip)))?;
        let st = super::start::load_init_str(model, &ips, &itext)?;
        initial.q = st.q.iter().take(n).copied().collect();
        initial.u = st.u.iter().take(n).copied().collect();
        initial.activation = st.activation.clone();
        sources.push(ip);
    }
    declare_offsets(is, model, path, params, &mut initial)?;
    initial.scone_init = is.scone.unwrap_or(false);
    if let Some(g) = &is.ground_load {
        if !(0.0..=MAX_GROUND_LOAD).contains(&g.value) || model.coordinate_index("pelvis_ty").is_none() {
            return Err(InputError::new(path, Some(g.referenced.line()), "initial_state.ground_load",
                format!("must be within [0, {MAX_GROUND_LOAD}] body weights and needs a pelvis_ty coordinate")));
        }
        initial.ground_load = Some(g.value);
    }
    Ok(initial)
}

/// The `<name>.offset` parameters of every coordinate and speed not excluded.
fn declare_offsets(is: &InitialStateSpec, model: &Model, path: &str, params: &mut ParamSet, initial: &mut InitialState) -> Result<(), InputError> {
    let exclude = exclude_patterns(is, model, path)?;
    let decl = |v: &Spanned<ParamValue>, field: &str| -> Result<Decl, InputError> {
        match &v.value {
            ParamValue::Number(x) => Ok(Decl::Fixed(*x)),
            ParamValue::Text(t) => parse_decl(t, crate::param::DEFAULT_AUTO_STD_FACTOR).map_err(|e| InputError::new(path, Some(v.referenced.line()), field, e)),
        }
    };
    let qd = is.offset.as_ref().map(|v| decl(v, "initial_state.offset")).transpose()?;
    let ud = match &is.speed_offset {
        Some(v) => Some(decl(v, "initial_state.speed_offset")?),
        None => qd,
    };
    for (speed, d) in [(false, qd), (true, ud)] {
        let Some(d) = d else { continue };
        for (ci, c) in model.coordinates.iter().enumerate() {
            let name = if speed { format!("{}_u", c.name) } else { c.name.clone() };
            if exclude.iter().any(|p| super::glob_match(p, &name)) {
                continue;
            }
            let r = params.declare(&format!("{name}.offset"), d);
            if r != ParamRef::Fixed(0.0) {
                initial.offsets.push((if speed { StateVar::Speed(ci) } else { StateVar::Position(ci) }, r));
            }
        }
    }
    Ok(())
}

/// The exclusion patterns. A plain name must be a coordinate (or `<coordinate>_u`); a
/// pattern with `*` may match nothing, as SCONE's do (Ong et al.'s `lumbar*` names a
/// coordinate our model locks away).
fn exclude_patterns(is: &InitialStateSpec, model: &Model, path: &str) -> Result<Vec<String>, InputError> {
    let Some(ex) = &is.offset_exclude else { return Ok(Vec::new()) };
    let pats: Vec<String> = ex.value.split(';').map(str::trim).filter(|s| !s.is_empty()).map(str::to_string).collect();
    for p in pats.iter().filter(|p| !p.contains('*')) {
        let known = model.coordinates.iter().any(|c| c.name == *p || format!("{}_u", c.name) == *p);
        if !known {
            return Err(InputError::new(path, Some(ex.referenced.line()), "initial_state.offset_exclude",
                format!("`{p}` is not a coordinate of model {} (nor its speed `<coordinate>_u`)", model.name)));
        }
    }
    Ok(pats)
}
