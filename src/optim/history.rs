//! history.csv: one row per run and generation (the generation's best and median J, the
//! run's sigma, the best rollout's duration, speed and terms), appended generation by
//! generation and trimmed to the checkpoint when an optimization starts or resumes.
//! Written and read through the `csv` crate; numbers are written in Rust's `Display` form
//! (never an exponent), as every build has written them.

use crate::objective::KEYS;
use crate::rollout::RolloutSummary;

/// history.csv's header: the protocol's columns, then every term of J (`objective::KEYS`).
pub(crate) fn header() -> String {
    format!("set,run,generation,evaluations,best,median,sigma,best_duration_s,best_speed_m_s,{}", KEYS.join(","))
}

/// Where a row belongs: set, run, generation, evaluations so far.
pub(crate) struct RowKey(pub usize, pub usize, pub u64, pub u64);

fn writer() -> csv::Writer<Vec<u8>> {
    // flexible: a trimmed file keeps rows as they are, whatever their length
    csv::WriterBuilder::new().flexible(true).from_writer(Vec::new())
}

/// The bytes a csv writer into memory holds (flushing into memory cannot fail).
fn bytes(w: csv::Writer<Vec<u8>>) -> Vec<u8> {
    w.into_inner().expect("flushing into memory")
}

/// Rows of the generation being run, kept until it ends and they are appended to the file.
pub(crate) struct Rows(csv::Writer<Vec<u8>>);

impl Rows {
    pub(crate) fn new() -> Rows {
        Rows(writer())
    }

    /// One row: the generation's best and median J, the run's sigma, and the generation's
    /// best rollout (zeros when there is none).
    pub(crate) fn push(&mut self, RowKey(set, run, generation, evals): RowKey, [best, median, sigma]: [f64; 3], s: Option<&RolloutSummary>) {
        let values = s.map(|s| s.terms.values).unwrap_or_default();
        let (d, v) = s.map(|s| (s.duration, s.speed)).unwrap_or((0.0, 0.0));
        let head = [set.to_string(), run.to_string(), generation.to_string(), evals.to_string()];
        let numbers = [best, median, sigma, d, v].into_iter().chain(values).map(|x| x.to_string());
        self.0.write_record(head.into_iter().chain(numbers)).expect("writing to memory");
    }

    /// The rows so far, emptied.
    pub(crate) fn take(&mut self) -> Vec<u8> {
        bytes(std::mem::replace(&mut self.0, writer()))
    }
}

/// history.csv's records, header first, each with its line (a row cut short by a stop is
/// a short record; a byte that cannot be read ends the file there).
pub(crate) fn records(text: &str) -> impl Iterator<Item = (u64, csv::StringRecord)> + '_ {
    let reader = csv::ReaderBuilder::new().has_headers(false).flexible(true).from_reader(text.as_bytes());
    reader.into_records().map_while(Result::ok).map(|r| (r.position().map(|p| p.line()).unwrap_or(0), r))
}

/// (set, generation) of a row; None for a row that does not parse.
fn position(r: &csv::StringRecord) -> Option<(usize, u64)> {
    Some((r.get(0)?.parse().ok()?, r.get(2)?.parse().ok()?))
}

/// (set, run, best J of the generation) of each row that parses and holds a finite J.
pub(crate) fn run_bests(text: &str) -> impl Iterator<Item = (usize, usize, f64)> + '_ {
    records(text).skip(1).filter_map(|(_, r)| {
        let (set, run, best): (usize, usize, f64) = (r.get(0)?.parse().ok()?, r.get(1)?.parse().ok()?, r.get(4)?.parse().ok()?);
        best.is_finite().then_some((set, run, best))
    })
}

/// (set, generation) of the last row that parses: how far an optimization got.
pub(crate) fn last_position(text: &str) -> Option<(usize, u64)> {
    records(text).skip(1).filter_map(|(_, r)| position(&r)).last()
}

/// The header and the rows up to the checkpoint's generation (rows of a generation that
/// was running when the process stopped are dropped; that generation is redone).
pub(crate) fn trim(text: &str, set: usize, generation: u64) -> String {
    let mut w = writer();
    for (i, (_, r)) in records(text).enumerate() {
        let (s, g) = position(&r).unwrap_or((usize::MAX, u64::MAX));
        if i == 0 || s < set || (s == set && g <= generation) {
            w.write_record(&r).expect("writing to memory");
        }
    }
    String::from_utf8(bytes(w)).expect("records read from a str are UTF-8")
}
