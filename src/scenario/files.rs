//! Where scenario files come from: the file system, or the copies built into the binary.

use crate::io::ReadError;
use std::path::Path;

/// A source of scenario, model, state and parameter files.
pub trait Files {
    /// The text of the file at `path`.
    fn read(&self, path: &Path) -> Result<String, ReadError>;
}

/// Files on disk, read with `io::read_text`'s size cap and UTF-8 check.
pub struct Disk;
impl Files for Disk {
    fn read(&self, path: &Path) -> Result<String, ReadError> {
        crate::io::read_text(path)
    }
}

/// The default scenario and everything it names, built into the binary, so the main job
/// runs from the binary alone. Paths are the repository's.
pub struct Embedded;
/// Repository path of the built-in default scenario (Ong 2019 healthy, self-selected speed).
pub const EMBEDDED_SCENARIO: &str = "scenarios/ong2019/healthy_self_selected.yaml";
/// Repository path of the built-in initial guess for that scenario.
pub const EMBEDDED_INIT_PAR: &str = "scenarios/ong2019/init/healthy.par";
const EMBEDDED_FILES: &[(&str, &str)] = &[
    ("scenarios/ong2019/healthy_self_selected.yaml", include_str!("../../scenarios/ong2019/healthy_self_selected.yaml")),
    ("scenarios/ong2019/controller.yaml", include_str!("../../scenarios/ong2019/controller.yaml")),
    ("scenarios/ong2019/published/import/initializations/f0918_init_walk_20170205.sto",
        include_str!("../../scenarios/ong2019/published/import/initializations/f0918_init_walk_20170205.sto")),
    ("scenarios/ong2019/init/healthy.par", include_str!("../../scenarios/ong2019/init/healthy.par")),
    ("models/ong2019.yaml", include_str!("../../models/ong2019.yaml")),
];
/// The built-in files (repository path, content).
pub fn embedded_files() -> &'static [(&'static str, &'static str)] {
    EMBEDDED_FILES
}

impl Embedded {
    pub(crate) fn get(path: &Path) -> Option<&'static str> {
        let p = crate::io::normalize_path(path);
        EMBEDDED_FILES.iter().find(|(k, _)| Path::new(k) == p).map(|(_, v)| *v)
    }
}
impl Files for Embedded {
    fn read(&self, path: &Path) -> Result<String, ReadError> {
        Embedded::get(path).map(str::to_string).ok_or(ReadError::NotFound)
    }
}

/// `base`, with the one file at `path` served from memory instead: a scenario derived in
/// memory (the Python package's `set`) or a fuzzed one, whose includes, bases and models
/// still come from `base`.
pub struct Overlay<'a> {
    /// Where every other file comes from.
    pub base: &'a dyn Files,
    /// Path of the file served from memory.
    pub path: &'a Path,
    /// That file's text.
    pub text: &'a str,
}

impl Files for Overlay<'_> {
    fn read(&self, path: &Path) -> Result<String, ReadError> {
        if crate::io::normalize_path(path) == crate::io::normalize_path(self.path) {
            return Ok(self.text.to_string());
        }
        self.base.read(path)
    }
}
