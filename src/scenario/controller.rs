//! `controller:`: the gait controller, written here or in another file (`include:`).

use super::base::Sourced;
use super::files::Files;
use super::rel;
use crate::control::format::GaitStateSpec;
use crate::error::{yaml_error, InputError};
use std::path::PathBuf;

/// The controller block and the file it is in: an `include:` is read relative to the file
/// that names it, and added to `sources`.
pub(super) fn resolve(ctrl_s: Sourced<GaitStateSpec>, fs: &dyn Files, sources: &mut Vec<PathBuf>) -> Result<(GaitStateSpec, PathBuf), InputError> {
    let Some(inc) = ctrl_s.value.include.clone() else { return Ok((ctrl_s.value, ctrl_s.file)) };
    let path = &ctrl_s.file.display().to_string();
    let line = Some(inc.referenced.line());
    let c = &ctrl_s.value;
    // `symmetric` may stand beside the include: the same controller, per leg (issue 33)
    if !c.conditional.is_empty() || c.stance_load_threshold.is_some() || !c.parameters.is_empty() {
        return Err(InputError::new(path, line, "controller.include", "an included controller takes no other keys here but `symmetric`"));
    }
    let symmetric = c.symmetric;
    let ip = rel(&ctrl_s.file, &inc.value);
    let it = fs.read(&ip).map_err(|e| InputError::new(path, line, "controller.include", e.describe(&ip)))?;
    let ips = ip.display().to_string();
    let spec: GaitStateSpec = serde_saphyr::from_str(&it)
        .map_err(|e| yaml_error(&ips, &it, &e).referenced_from(path, line, "controller.include"))?;
    if spec.include.is_some() {
        return Err(InputError::new(&ips, spec.include.as_ref().map(|s| s.referenced.line()), "include", "nested includes are not supported"));
    }
    sources.push(ip.clone());
    let mut spec = spec;
    if symmetric.is_some() {
        spec.symmetric = symmetric;
    }
    Ok((spec, ip))
}
