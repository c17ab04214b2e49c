//! `gaitsim convert`: a `.scone` scenario or `.osim` model written out in our YAML formats,
//! for anyone who wants to edit them. A converted scenario loads to the same rollout, bit for
//! bit, as the `.scone` it came from (test `scone_convert_round_trip`).

use crate::error::InputError;
use crate::io::write_atomic;
use crate::model::compile::is_osim;
use crate::scenario::{self, Disk, ScenarioFile};
use std::path::{Path, PathBuf};

type R<T> = Result<T, InputError>;

fn read(p: &Path) -> R<String> {
    crate::io::read_input(p)
}

fn write(path: &Path, text: &str, force: bool, written: &mut Vec<PathBuf>) -> R<()> {
    let label = path.display().to_string();
    crate::io::guard_overwrite(path, crate::io::Replacing::File, force, "--out")?;
    write_atomic(path, text.as_bytes()).map_err(|e| InputError::new(&label, None, "--out", format!("cannot write: {e}")))?;
    written.push(path.to_path_buf());
    Ok(())
}

fn stem(p: &Path) -> String {
    p.file_stem().and_then(|s| s.to_str()).unwrap_or("converted").to_string()
}

/// Convert `file` into `out`; returns the files written.
pub fn convert(file: &str, out: &Path, force: bool) -> R<Vec<PathBuf>> {
    let src = Path::new(file);
    let mut written = Vec::new();
    if is_osim(file) {
        let text = read(src)?;
        let yaml = crate::import::osim_to_yaml(&text, file)?;
        crate::model::compile::compile_model_str(&yaml.text, file).map_err(|e| yaml.remap(e, file))?;
        write(&out.join(format!("{}.yaml", stem(src))), &yaml.text, force, &mut written)?;
        return Ok(written);
    }
    if !scenario::is_scone(src) {
        return Err(InputError::new(file, None, "FILE", "convert reads .scone scenarios and .osim models"));
    }
    scenario::load(file)?; // the scenario must be valid before anything is written
    let yaml = scenario::scone_yaml(src, &Disk)?;
    let sf: ScenarioFile = serde_saphyr::from_str(&yaml.text)
        .map_err(|e| crate::error::yaml_error(file, &yaml.text, &e))?;
    let mut text = yaml.text.clone();
    let relink = |key: &str, orig: &str, new_name: String, text: &mut String| {
        *text = text.replacen(&format!("{key}: {}", crate::import::yaml_out::quoted(orig)),
            &format!("{key}: {}", crate::import::yaml_out::quoted(&new_name)), 1);
    };
    if let Some(m) = &sf.model {
        let mp = scenario::rel(src, &m.value);
        let name = format!("{}.yaml", stem(&mp));
        let mtext = read(&mp)?;
        let body = if is_osim(&mp.display().to_string()) { crate::import::osim_to_yaml(&mtext, &mp.display().to_string())?.text } else { mtext };
        write(&out.join(&name), &body, force, &mut written)?;
        relink("model", &m.value, name, &mut text);
    }
    let copies = [("file", sf.initial_state.as_ref().and_then(|i| i.file.as_ref()).map(|f| f.value.clone())),
        ("init_file", sf.optimizer.as_ref().and_then(|o| o.init_file.as_ref().map(|f| f.value.clone())))];
    for (key, orig) in copies {
        let Some(orig) = orig else { continue };
        let p = scenario::rel(src, &orig);
        let name = p.file_name().and_then(|s| s.to_str()).unwrap_or("copy").to_string();
        write(&out.join(&name), &read(&p)?, force, &mut written)?;
        relink(key, &orig, name, &mut text);
    }
    write(&out.join(format!("{}.yaml", stem(src))), &text, force, &mut written)?;
    Ok(written)
}
