//! Test folders: shared by the suite and the Slurm tests (a folder cargo does not build as a test).

/// A fresh folder of the test's own under the system's temporary folder, removed when the
/// test passes and kept (its path printed) when it fails, so a failure can be inspected and a
/// passing suite leaves nothing behind.
pub struct Scratch(Option<tempfile::TempDir>);

impl Scratch {
    pub fn new(tag: &str) -> Scratch {
        Scratch(Some(tempfile::Builder::new().prefix(&format!("gaitsim-{tag}-")).tempdir().expect("a temporary folder")))
    }

    pub fn path(&self) -> &std::path::Path {
        self.0.as_ref().expect("held until drop").path()
    }
}

impl std::ops::Deref for Scratch {
    type Target = std::path::Path;

    fn deref(&self) -> &std::path::Path {
        self.path()
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if std::thread::panicking()
            && let Some(dir) = self.0.take()
        {
            eprintln!("test failed: its folder is kept at {}", dir.keep().display());
        }
    }
}
