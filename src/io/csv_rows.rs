//! CSV output through the csv crate: a header of names, then rows of numbers (and labels).

use std::fmt::Write as _;
use std::io::Write;

/// A CSV file of numbers being written: the csv crate does the delimiters, line ends and
/// the check that every row has the header's columns; each number is written in Rust's
/// shortest round-trip form (`{x}`), so a value read back is the value written.
/// Writing a row allocates nothing once the text buffer has room (the rollout loop writes
/// through it).
pub(crate) struct CsvRows<W: Write> {
    csv: csv::Writer<W>,
    /// One number's text, reused.
    number: String,
}

impl<W: Write> CsvRows<W> {
    /// Rows into `out`, starting with the `header` line.
    pub(crate) fn new<S: AsRef<str>>(out: W, header: &[S]) -> std::io::Result<CsvRows<W>> {
        let mut csv = csv::WriterBuilder::new().has_headers(false).from_writer(out);
        csv.write_record(header.iter().map(|h| h.as_ref())).map_err(io_error)?;
        Ok(CsvRows { csv, number: String::with_capacity(32) })
    }

    /// The next field of the row.
    #[inline]
    pub(crate) fn number(&mut self, x: f64) -> csv::Result<()> {
        self.number.clear();
        let _ = write!(self.number, "{x}");
        self.csv.write_field(self.number.as_bytes())
    }

    /// The next field of the row, a label (quoted by the csv crate if it must be).
    pub(crate) fn text(&mut self, s: &str) -> csv::Result<()> {
        self.csv.write_field(s)
    }

    /// Ends the row (an error if it has not the header's columns).
    pub(crate) fn end_row(&mut self) -> csv::Result<()> {
        self.csv.write_record(None::<&[u8]>)
    }

    /// Everything written handed on to `out`, which is returned.
    pub(crate) fn finish(self) -> std::io::Result<W> {
        self.csv.into_inner().map_err(|e| e.into_error())
    }
}

/// A whole table as CSV text: `fill` writes the rows after the header.
pub(crate) fn table<S: AsRef<str>>(header: &[S], fill: impl FnOnce(&mut CsvRows<Vec<u8>>) -> csv::Result<()>) -> std::io::Result<String> {
    let mut rows = CsvRows::new(Vec::new(), header)?;
    fill(&mut rows).map_err(io_error)?;
    String::from_utf8(rows.finish()?).map_err(std::io::Error::other)
}

/// A csv error as the I/O error it carries (a failed write names its cause as any other
/// write's does), or as an error of its own (a row of the wrong length).
pub(crate) fn io_error(e: csv::Error) -> std::io::Error {
    if !e.is_io_error() {
        return std::io::Error::other(e);
    }
    match e.into_kind() {
        csv::ErrorKind::Io(e) => e,
        other => std::io::Error::other(format!("{other:?}")),
    }
}
