//! File helpers: atomic writes (temp file in the same folder, then rename) and CSV input
//! with errors that name file, line and column.

use crate::error::InputError;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Write `contents` to `path` atomically: readers see the old file or the new one, never
/// half of one. A failed write leaves no temporary file behind.
pub(crate) fn write_atomic(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    let tmp = temporary_for(path)?;
    let written = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()
    })();
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(with_path(e, path));
    }
    fault_point();
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        with_path(e, path)
    })
}

/// A file written in pieces and put in place atomically by `finish`: until then it is a
/// temporary file next to `path`, removed if the writer is dropped unfinished.
pub(crate) struct AtomicFile {
    path: PathBuf,
    tmp: PathBuf,
    file: Option<std::io::BufWriter<std::fs::File>>,
}

impl AtomicFile {
    pub(crate) fn create(path: &Path) -> std::io::Result<AtomicFile> {
        let tmp = temporary_for(path)?;
        let f = std::fs::File::create(&tmp).map_err(|e| with_path(e, &tmp))?;
        Ok(AtomicFile { path: path.to_path_buf(), tmp, file: Some(std::io::BufWriter::new(f)) })
    }

    pub(crate) fn finish(mut self) -> std::io::Result<()> {
        let f = self.file.take().ok_or_else(|| std::io::Error::other("finished twice"))?;
        let done = f.into_inner().map_err(|e| e.into_error()).and_then(|f| f.sync_all()).and_then(|()| {
            fault_point();
            std::fs::rename(&self.tmp, &self.path)
        });
        if done.is_err() {
            let _ = std::fs::remove_file(&self.tmp);
        }
        done.map_err(|e| with_path(e, &self.path))
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.file.as_mut().ok_or_else(|| std::io::Error::other("finished"))?.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.file.as_mut().map(|f| f.flush()).unwrap_or(Ok(()))
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.is_some() {
            self.file = None;
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// The temporary file next to `path` that is renamed onto it; creates the folder. Refuses a
/// `path` that is a directory.
fn temporary_for(path: &Path) -> std::io::Result<PathBuf> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if path.is_dir() {
        return Err(std::io::Error::other(format!("{} is a directory", path.display())));
    }
    std::fs::create_dir_all(dir).map_err(|e| with_path(e, dir))?;
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("out");
    Ok(dir.join(format!("{TMP_PREFIX}{name}{TMP_INFIX}{}", std::process::id())))
}

/// Temporary files of `write_atomic` are `.<name>.tmp<pid>`.
pub(crate) const TMP_PREFIX: &str = ".";
pub(crate) const TMP_INFIX: &str = ".tmp";

/// Whether `name` is a temporary file of `write_atomic` (left by a process that was killed).
pub fn is_temporary(name: &str) -> bool {
    name.strip_prefix(TMP_PREFIX).and_then(|r| r.rsplit_once(TMP_INFIX))
        .is_some_and(|(_, pid)| !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit()))
}

/// Remove the temporary files killed writers left in `dir` (not recursive).
pub(crate) fn remove_temporaries(dir: &Path) -> std::io::Result<usize> {
    let mut n = 0;
    for e in std::fs::read_dir(dir)?.flatten() {
        if e.file_name().to_str().is_some_and(is_temporary) && e.path().is_file() {
            std::fs::remove_file(e.path())?;
            n += 1;
        }
    }
    Ok(n)
}

/// Append `contents` to the file at `path` in one write (an append-only log such as
/// history.csv: its reader drops what lies past the last checkpoint).
pub(crate) fn append(path: &Path, contents: &[u8]) -> std::io::Result<()> {
    let mut f = std::fs::OpenOptions::new().append(true).open(path).map_err(|e| with_path(e, path))?;
    f.write_all(contents).map_err(|e| with_path(e, path))
}

/// What a command would replace at its output path.
pub(crate) enum Replacing<'a> {
    /// The file itself.
    File,
    /// Any of these files inside the folder; `what` names them in messages ("an analysis").
    AnyOf { files: &'a [&'a str], what: &'a str },
    /// Anything inside the folder; `what` names the command's files.
    Contents { what: &'a str },
}

/// The one overwrite guard of every command (nothing is overwritten unasked): an error
/// naming `flag` when `path` holds what the command would replace and `force` is not
/// given; with `force`, a line on stderr says what is replaced.
pub(crate) fn guard_overwrite(path: &Path, replacing: Replacing, force: bool, flag: &str) -> Result<(), InputError> {
    let err = |m: String| InputError::new("command line", None, flag, m);
    let shown = path.display();
    let found = match replacing {
        Replacing::File if path.is_dir() => return Err(err(format!("{shown} is a directory; name a file"))),
        Replacing::File => path.exists().then(|| format!("{shown} exists")),
        _ if path.exists() && !path.is_dir() => return Err(err(format!("{shown} exists and is not a folder"))),
        Replacing::AnyOf { files, what } => files.iter().any(|f| path.join(f).exists()).then(|| format!("{shown} already holds {what}")),
        Replacing::Contents { what } => std::fs::read_dir(path).is_ok_and(|mut d| d.next().is_some())
            .then(|| format!("{shown} already holds {what}")),
    };
    match found {
        Some(m) if !force => Err(err(format!("{m}; pass --force to replace it"))),
        Some(m) => {
            eprintln!("replacing: {m}");
            Ok(())
        }
        None => Ok(()),
    }
}

/// An OS error with the path it concerns (the bare error does not say which file).
pub(crate) fn with_path(e: std::io::Error, path: &Path) -> std::io::Error {
    std::io::Error::new(e.kind(), format!("{}: {e}", path.display()))
}

/// Fault injection for the kill-at-every-rename test: with GAITSIM_FAULT_KILL_AT_RENAME=N
/// the process aborts (as a kill -9 would stop it) just before its N-th atomic rename.
fn fault_point() {
    use std::sync::atomic::{AtomicU64, Ordering};
    static KILL_AT: std::sync::OnceLock<u64> = std::sync::OnceLock::new();
    static RENAMES: AtomicU64 = AtomicU64::new(0);
    let at = *KILL_AT.get_or_init(|| std::env::var("GAITSIM_FAULT_KILL_AT_RENAME").ok().and_then(|v| v.parse().ok()).unwrap_or(0));
    if at > 0 && RENAMES.fetch_add(1, Ordering::SeqCst) + 1 == at {
        std::process::abort();
    }
}

/// Largest input text file read (model, scenario, state, parameters, CSV): far above any
/// real one (the largest, a 30 s trajectory, is tens of MB), low enough that `/dev/zero`
/// is refused at once.
pub(crate) const MAX_INPUT_BYTES: u64 = 512 << 20;

/// Why an input file could not be read as text.
#[derive(Debug)]
pub enum ReadError {
    /// No file at the path.
    NotFound,
    /// The path is a directory.
    IsDirectory,
    /// Larger than `MAX_INPUT_BYTES` (512 MiB), or endless such as `/dev/zero`.
    TooLarge,
    /// Not UTF-8 from this line (1-based) on.
    NotUtf8 {
        /// First line that is not UTF-8 (1-based).
        line: u64,
    },
    /// Any other I/O failure (permissions, a device error).
    Other(std::io::Error),
}

impl ReadError {
    /// What is wrong with `path`, for an error message that names it.
    pub(crate) fn describe(&self, path: &Path) -> String {
        let p = path.display();
        match self {
            ReadError::NotFound => format!("{p} not found"),
            ReadError::IsDirectory => format!("{p} is a directory, not a file"),
            ReadError::TooLarge => format!("{p} is larger than {} MiB (or endless), not an input file", MAX_INPUT_BYTES >> 20),
            ReadError::NotUtf8 { line } => format!("{p}:{line} is not UTF-8 text"),
            ReadError::Other(e) => format!("cannot read {p}: {e}"),
        }
    }
    /// The line where the problem is, if it has one.
    pub(crate) fn line(&self) -> Option<u64> {
        match self { ReadError::NotUtf8 { line } => Some(*line), _ => None }
    }
    /// As an `InputError` on the file itself.
    pub fn on(&self, path: &Path) -> InputError {
        InputError::new(&path.display().to_string(), self.line(), "-", self.describe(path))
    }
    pub(crate) fn into_io(self) -> std::io::Error {
        use std::io::ErrorKind;
        match self {
            ReadError::Other(e) => e,
            ReadError::NotFound => std::io::Error::new(ErrorKind::NotFound, "not found"),
            ReadError::IsDirectory => std::io::Error::other("is a directory, not a file"),
            ReadError::TooLarge => std::io::Error::other(format!("larger than {} MiB (or endless)", MAX_INPUT_BYTES >> 20)),
            ReadError::NotUtf8 { line } => std::io::Error::new(ErrorKind::InvalidData, format!("not UTF-8 text from line {line}")),
        }
    }
}

/// Read an input text file: refused if it is a directory, larger than `MAX_INPUT_BYTES`
/// (a device such as /dev/zero never ends) or not UTF-8 (with the line where it stops).
pub(crate) fn read_text(path: &Path) -> Result<String, ReadError> {
    use std::io::Read;
    let f = std::fs::File::open(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => ReadError::NotFound,
        _ => ReadError::Other(e),
    })?;
    if f.metadata().map(|m| m.is_dir()).unwrap_or(false) {
        return Err(ReadError::IsDirectory);
    }
    let mut bytes = Vec::new();
    f.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes).map_err(ReadError::Other)?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(ReadError::TooLarge);
    }
    String::from_utf8(bytes).map_err(|e| {
        let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        ReadError::NotUtf8 { line: 1 + good.iter().filter(|b| **b == b'\n').count() as u64 }
    })
}

/// `read_text` with the error on the file itself (file, line when it has one).
pub(crate) fn read_input(path: &Path) -> Result<String, InputError> {
    read_text(path).map_err(|e| e.on(path))
}

/// A numeric CSV table: header names and rows of numbers.
pub(crate) struct Table {
    pub(crate) columns: Vec<String>,
    pub(crate) rows: Vec<Vec<f64>>,
}

pub(crate) fn read_numeric_csv(path: &str) -> Result<Table, InputError> {
    parse_numeric_csv(path, &read_input(Path::new(path))?)
}

/// A numeric CSV table from its text; `path` names it in errors.
pub(crate) fn parse_numeric_csv(path: &str, text: &str) -> Result<Table, InputError> {
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let columns: Vec<String> = rdr
        .headers()
        .map_err(|e| InputError::new(path, Some(1), "header", e.to_string()))?
        .iter()
        .map(|s| s.to_string())
        .collect();
    for (i, c) in columns.iter().enumerate() {
        if columns[..i].contains(c) {
            return Err(InputError::new(path, Some(1), c.clone(), "column given twice"));
        }
    }
    let mut rows = Vec::new();
    for rec in rdr.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map(|p| p.line());
            InputError::new(path, line, "-", e.to_string())
        })?;
        let line = rec.position().map(|p| p.line());
        let mut row = Vec::with_capacity(columns.len());
        for (i, v) in rec.iter().enumerate() {
            let x: f64 = v.parse().map_err(|_| {
                InputError::new(path, line, columns.get(i).cloned().unwrap_or_default(), format!("`{v}` is not a number"))
            })?;
            if !x.is_finite() {
                return Err(InputError::new(path, line, columns[i].clone(), "value must be finite"));
            }
            row.push(x);
        }
        rows.push(row);
    }
    Ok(Table { columns, rows })
}

/// A 64-bit FNV-1a digest of `data` as 16 hex digits: enough to tell whether the inputs of
/// a cached result changed (not a security measure).
pub(crate) fn digest(data: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in data {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

pub(crate) mod csv_rows;
pub mod par;

/// A file stem made a plain name for folders (`scenario::check_name`'s letters, digits and
/// `. _ - +`): every other character becomes `_`. Published SCONE setups are named like
/// `Unimpaired_model%5.scone`, and the name becomes results/<name>/; `%` is a pattern
/// character in Slurm's file names and shells and URLs treat others specially. `.` and `..`
/// are left as they are, for `check_name` to refuse.
pub(crate) fn plain_name(stem: &str) -> String {
    stem.chars().map(|c| if c.is_alphanumeric() || "._-+".contains(c) { c } else { '_' }).collect()
}

/// Lexical normalisation (`a/b/../c` -> `a/c`), no file-system access.
pub(crate) fn normalize_path(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            std::path::Component::ParentDir => {
                if !out.pop() {
                    out.push("..");
                }
            }
            std::path::Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    out
}
