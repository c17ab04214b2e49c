//! Hostile and malformed input to the `gaitsim` binary, one table row per case.
//!
//! Every case must end without a panic, an abort or a hang (each runs under a wall-clock
//! limit and a virtual-memory cap), with a non-zero exit and an error on stderr that says
//! where: the file, `:LINE` when the file has lines, and the field, key or flag. All cases
//! run; the failures are printed as one table before the test fails, so one run shows every
//! broken case.
//!
//! Scenario variants are `scenarios/smoke.yaml` copied into a temporary folder (its
//! relative paths made absolute) and edited as text; the expected line numbers are found in
//! the edited text, not written down.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_gaitsim");
const REPO: &str = env!("CARGO_MANIFEST_DIR");
/// Wall-clock limit per case. A refusal takes milliseconds; the slowest case that does real
/// work today (an accepted smoke optimization) takes about 2 s.
const LIMIT: Duration = Duration::from_secs(20);
/// Virtual-memory cap per case (KiB), so runaway allocations abort quickly. A real smoke
/// optimization or a 30 s evaluate of the Ong scenario runs within 1 GB.
const ULIMIT_KB: u64 = 2_000_000;
/// Cases run concurrently (the machine has 2 cores; most cases are a file load and a refusal).
const JOBS: usize = 3;

/// What stderr must (or must not) contain.
#[derive(Clone, Debug)]
enum Want {
    /// This substring.
    Has(String),
    /// Any one of these.
    AnyOf(Vec<String>),
    /// Not this substring.
    Not(String),
}

fn has(s: impl Into<String>) -> Want {
    Want::Has(s.into())
}
fn any_of(v: &[&str]) -> Want {
    Want::AnyOf(v.iter().map(|s| s.to_string()).collect())
}
fn not(s: impl Into<String>) -> Want {
    Want::Not(s.into())
}
/// `file:line`, e.g. `scenario.yaml:27`.
fn at(file: &str, line: usize) -> Want {
    has(format!("{file}:{line}"))
}

impl Want {
    /// None when stderr satisfies it, else what is missing.
    fn missing(&self, err: &str) -> Option<String> {
        match self {
            Want::Has(s) => (!err.contains(s.as_str())).then(|| format!("`{s}`")),
            Want::AnyOf(v) => (!v.iter().any(|s| err.contains(s.as_str()))).then(|| format!("one of {v:?}")),
            Want::Not(s) => err.contains(s.as_str()).then(|| format!("says `{s}`")),
        }
    }
}

type PostCheck = Box<dyn Fn() -> Option<String> + Send + Sync>;

struct Case {
    class: u8,
    name: String,
    args: Vec<String>,
    cwd: PathBuf,
    want: Vec<Want>,
    /// A control that must succeed (exit 0) instead of being refused.
    must_succeed: bool,
    /// Extra check after the run (e.g. nothing created outside the temp dir): Some(problem).
    post: Option<PostCheck>,
    /// A case where doing the job is as good as a refusal: exit 0 passes if this finds no
    /// problem (e.g. the output was written).
    success_ok_if: Option<PostCheck>,
    /// Run alone, after the others (it may load the whole machine, e.g. thousands of threads).
    solo: bool,
}

#[derive(Debug)]
enum Exit {
    Code(i32),
    Signal(i32),
    Hung,
}

struct Outcome {
    exit: Exit,
    stderr: String,
    secs: f64,
}

fn run(c: &Case, logs: &Path) -> Outcome {
    let err_path = logs.join(format!("{}.stderr", c.name));
    let out_path = logs.join(format!("{}.stdout", c.name));
    let err_f = fs::File::create(&err_path).unwrap();
    let out_f = fs::File::create(&out_path).unwrap();
    let t0 = Instant::now();
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {ULIMIT_KB}; exec \"$0\" \"$@\""))
        .arg(BIN)
        .args(&c.args)
        .current_dir(&c.cwd)
        .stdin(Stdio::null())
        .stdout(out_f)
        .stderr(err_f)
        .spawn()
        .expect("sh runs");
    let exit = loop {
        if let Some(st) = child.try_wait().unwrap() {
            use std::os::unix::process::ExitStatusExt;
            break match (st.code(), st.signal()) {
                (Some(code), _) => Exit::Code(code),
                (None, Some(sig)) => Exit::Signal(sig),
                _ => Exit::Code(-1),
            };
        }
        if t0.elapsed() > LIMIT {
            // sh exec'd the binary: this pid is gaitsim itself
            let _ = child.kill();
            let _ = child.wait();
            break Exit::Hung;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let bytes = fs::read(&err_path).unwrap_or_default();
    Outcome { exit, stderr: String::from_utf8_lossy(&bytes).into_owned(), secs: t0.elapsed().as_secs_f64() }
}

#[derive(Default)]
struct Verdict {
    panic: bool,
    abort: bool,
    hang: bool,
    /// Refused cleanly, but the message lacks something wanted (location, field, flag).
    no_location: bool,
    problems: Vec<String>,
}

fn judge(c: &Case, o: &Outcome) -> Verdict {
    let mut v = Verdict::default();
    match o.exit {
        Exit::Hung => {
            v.hang = true;
            v.problems.push(format!("hung: killed after {} s", LIMIT.as_secs()));
        }
        Exit::Signal(s) => {
            v.abort = true;
            v.problems.push(format!("killed by signal {s}"));
        }
        Exit::Code(134) => {
            v.abort = true;
            v.problems.push("aborted (exit 134)".into());
        }
        Exit::Code(101) => {
            v.panic = true;
            v.problems.push("panicked (exit 101)".into());
        }
        Exit::Code(0) if c.success_ok_if.is_some() => {
            if let Some(p) = c.success_ok_if.as_ref().and_then(|f| f()) {
                v.problems.push(format!("exit 0 but {p}"));
            }
        }
        Exit::Code(0) if !c.must_succeed => v.problems.push("accepted (exit 0)".into()),
        Exit::Code(code) if c.must_succeed && code != 0 => v.problems.push(format!("control must succeed, exit {code}")),
        Exit::Code(_) => {}
    }
    if o.stderr.contains("panicked") && !v.panic {
        v.panic = true;
        v.problems.push("`panicked` on stderr".into());
    }
    if o.stderr.contains("memory allocation of") && !v.abort {
        v.abort = true;
        v.problems.push("allocation failure on stderr".into());
    }
    let clean_refusal = matches!(o.exit, Exit::Code(c) if c != 0 && c != 101 && c != 134) && !v.panic && !v.abort;
    // the wants apply to the error itself, not to progress notes printed before it
    let err = error_text(&o.stderr);
    let missing: Vec<String> = c.want.iter().filter(|w| !matches!(w, Want::Not(_))).filter_map(|w| w.missing(err)).collect();
    let forbidden: Vec<String> = c.want.iter().filter(|w| matches!(w, Want::Not(_))).filter_map(|w| w.missing(err)).collect();
    let succeeded = matches!(o.exit, Exit::Code(0));
    if !(c.must_succeed || succeeded && c.success_ok_if.is_some()) {
        if clean_refusal && !missing.is_empty() {
            v.no_location = true;
        }
        if !missing.is_empty() {
            v.problems.push(format!("missing {}", missing.join(", ")));
        }
        if !forbidden.is_empty() {
            v.problems.push(format!("wrong: {}", forbidden.join(", ")));
        }
    }
    if let Some(p) = c.post.as_ref().and_then(|f| f()) {
        v.problems.push(p);
    }
    v
}

/// stderr from the first `error` line on (all of it when there is none).
fn error_text(err: &str) -> &str {
    let mut at = 0;
    for l in err.split_inclusive('\n') {
        if l.starts_with("error") {
            return &err[at..];
        }
        at += l.len();
    }
    err
}

/// The line of stderr worth showing: the error line, or the panic, or the first line.
fn headline(err: &str) -> String {
    let line = err
        .lines()
        .find(|l| l.starts_with("error") || l.contains("panicked") || l.contains("memory allocation"))
        .or_else(|| err.lines().find(|l| !l.trim().is_empty()))
        .unwrap_or("");
    if line.chars().count() > 150 { format!("{}...", line.chars().take(150).collect::<String>()) } else { line.to_string() }
}

// ------------------------------------------------------------------- input builders

/// A copy of scenarios/smoke.yaml with its relative paths made absolute, edited as text.
struct Variant {
    lines: Vec<String>,
}

impl Variant {
    fn smoke() -> Variant {
        let dir = Path::new(REPO).join("scenarios");
        let text = fs::read_to_string(dir.join("smoke.yaml")).expect("scenarios/smoke.yaml");
        let mut v = Variant { lines: text.lines().map(str::to_string).collect() };
        for key in ["model", "file", "include"] {
            let i = v.find(key);
            let value = v.lines[i].split_once(':').unwrap().1.trim().to_string();
            let abs = fs::canonicalize(dir.join(&value)).unwrap_or_else(|e| panic!("smoke.yaml {key}: {value}: {e}"));
            v.set(key, &abs.display().to_string());
        }
        v
    }

    /// Index of the first line whose key is `key`.
    fn find(&self, key: &str) -> usize {
        self.lines
            .iter()
            .position(|l| l.trim_start().strip_prefix(key).is_some_and(|r| r.starts_with(':')))
            .unwrap_or_else(|| panic!("smoke.yaml has no `{key}:` line"))
    }

    /// Replace `key`'s value (same indentation); returns the 1-based line.
    fn set(&mut self, key: &str, value: &str) -> usize {
        let i = self.find(key);
        let indent: String = self.lines[i].chars().take_while(|c| *c == ' ').collect();
        self.lines[i] = format!("{indent}{key}: {value}");
        i + 1
    }

    /// 1-based line of `key`.
    fn line_of(&self, key: &str) -> usize {
        self.find(key) + 1
    }

    /// Insert a line before the first one; returns 1.
    fn prepend(&mut self, line: &str) -> usize {
        self.lines.insert(0, line.to_string());
        1
    }

    fn text(&self) -> String {
        self.lines.join("\n") + "\n"
    }

    /// Write to `dir/file` and return the path as a string.
    fn write(&self, dir: &Path, file: &str) -> String {
        let p = dir.join(file);
        fs::write(&p, self.text()).unwrap();
        p.display().to_string()
    }
}

/// Replace the first line starting with `prefix`; returns the text and the 1-based line.
fn edit_line(text: &str, prefix: &str, f: impl Fn(&str) -> String) -> (String, usize) {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let i = lines.iter().position(|l| l.starts_with(prefix)).unwrap_or_else(|| panic!("no line starting `{prefix}`"));
    lines[i] = f(&lines[i]);
    (lines.join("\n") + "\n", i + 1)
}

/// The file name of every scenario variant. Case folders are numbered and files named
/// neutrally, so that a path in a message never supplies the key a case looks for.
const SCENARIO: &str = "scenario.yaml";

struct Corpus {
    root: PathBuf,
    cases: Vec<Case>,
    dirs: usize,
}

impl Corpus {
    /// A fresh folder for the case (or cases) `what`; `what` is written into it as
    /// `case.txt`, to find a case's files.
    fn dir(&mut self, what: &str) -> PathBuf {
        self.dirs += 1;
        let d = self.root.join("cases").join(format!("c{:02}", self.dirs));
        fs::create_dir_all(&d).unwrap();
        fs::write(d.join("case.txt"), format!("{what}\n")).unwrap();
        d
    }

    fn add(&mut self, class: u8, name: &str, args: Vec<String>, want: Vec<Want>) {
        self.add_in(class, name, args, PathBuf::from(REPO), want, None);
    }

    fn add_in(&mut self, class: u8, name: &str, args: Vec<String>, cwd: PathBuf, want: Vec<Want>, post: Option<PostCheck>) {
        assert!(!self.cases.iter().any(|c| c.name == name), "duplicate case name {name}");
        self.cases.push(Case { class, name: name.to_string(), args, cwd, want, must_succeed: false, post, success_ok_if: None, solo: false });
    }

    fn control_ok(&mut self, name: &str, args: Vec<String>) {
        self.cases.push(Case { class: 0, name: name.to_string(), args, cwd: PathBuf::from(REPO), want: vec![], must_succeed: true, post: None,
            success_ok_if: None, solo: false });
    }
}

fn s(v: &[&str]) -> Vec<String> {
    v.iter().map(|x| x.to_string()).collect()
}

fn p(p: &Path) -> String {
    p.display().to_string()
}

// ------------------------------------------------------------------------ the corpus

/// Class 1: the scenario's `optimizer:` block, through `check` and `optimize`.
fn optimizer_block(c: &mut Corpus) {
    for (key, value, tag) in [
        ("runs", "0", "runs0"),
        ("lambda", "0", "lambda0"),
        ("lambda", "1", "lambda1"),
        ("mu", "99", "mu99"),
        ("max_generations", "0", "maxgen0"),
        ("max_sets", "0", "maxsets0"),
    ] {
        let name = format!("opt_{tag}");
        let d = c.dir(&name);
        let mut v = Variant::smoke();
        let line = v.set(key, value);
        let file = SCENARIO.to_string();
        let f = v.write(&d, &file);
        let mut want = vec![at(&file, line), has(key)];
        if key == "mu" {
            want.push(not("command line"));
        }
        c.add(1, &format!("{name}_check"), s(&["check", &f]), want.clone());
        let out = p(&d.join("out"));
        c.add(1, &format!("{name}_optimize"), s(&["optimize", &f, "--threads", "1", "--quiet", "--out", &out]), want);
    }
}

/// Class 2: sizes that cannot be met (allocation, time, threads).
fn limits(c: &mut Corpus) {
    let d = c.dir("step_1e-12");
    let mut v = Variant::smoke();
    let line = v.set("step", "1.0e-12");
    let file = SCENARIO;
    let f = v.write(&d, file);
    c.add(2, "step_1e-12_check", s(&["check", &f]), vec![at(file, line), has("step")]);
    c.add(2, "step_1e-12_evaluate", s(&["evaluate", &f, "--out", &p(&d.join("ev"))]), vec![at(file, line), has("step")]);

    let d = c.dir("sim_duration_1e9");
    c.add(2, "sim_duration_1e9", s(&["simulate", "--duration", "1e9", "--out", &p(&d.join("x.csv"))]), vec![has("--duration")]);

    let smoke = "scenarios/smoke.yaml";
    for (flag, value, tag) in [("--runs", "100000000", "runs_1e8"), ("--lambda", "100000000", "lambda_1e8"), ("--threads", "0", "threads0")] {
        let name = format!("optimize_{tag}");
        let d = c.dir(&name);
        c.add(2, &name, s(&["optimize", smoke, flag, value, "--quiet", "--out", &p(&d.join("out"))]), vec![has(flag)]);
    }
    // closed-loop mode: the one that builds thread pools
    for (value, tag) in [("100000", "threads_1e5"), ("0", "threads0")] {
        c.add(2, &format!("bench_{tag}"), s(&["bench", "--scenario", smoke, "--repeats", "1", "--threads", value]), vec![has("--threads")]);
    }
    // today it spawns threads until the memory cap stops it, each spinning for work
    c.cases.iter_mut().find(|c| c.name == "bench_threads_1e5").unwrap().solo = true;

    // steps the flags ask for, or imply, outside the scenario's [1e-5, 0.02] s: a 1 ns row
    // interval ran 5e7 steps and wrote gigabytes before it was refused
    let d = c.dir("sim_output_interval_1e-9");
    c.add(2, "sim_output_interval_1e-9", s(&["simulate", "--duration", "0.05", "--output-interval", "1e-9", "--out", &p(&d.join("x.csv"))]),
        vec![has("--output-interval")]);
    let d = c.dir("sim_step_0.5");
    c.add(2, "sim_step_0.5", s(&["simulate", "--duration", "2", "--step", "0.5", "--output-interval", "0.5", "--out", &p(&d.join("x.csv"))]),
        vec![has("--step")]);
    c.add(2, "bench_model_step_1e-9", s(&["bench", "--duration", "0.01", "--step", "1e-9", "--repeats", "1"]), vec![has("--step")]);
    c.add(2, "bench_repeats_0", s(&["bench", "--duration", "0.01", "--repeats", "0"]), vec![has("--repeats")]);
    c.add(2, "bench_model_duration_below_step", s(&["bench", "--duration", "0.001", "--step", "0.005", "--repeats", "1"]), vec![has("--duration")]);

    // integration overrides on the published .scone file (semi_explicit_euler2): accuracies
    // outside [1e-8, 1], an accuracy for a fixed-step integrator, a step that does not divide
    // the 1 ms control interval
    let scone = "scenarios/ong2019/published/Unimpaired_model.scone";
    for (extra, flag, tag) in [(&["--accuracy", "0"][..], "--accuracy", "0"), (&["--accuracy", "1e-20"], "--accuracy", "1e-20"),
        (&["--accuracy", "nan"], "--accuracy", "nan"), (&["--integrator", "rk4", "--accuracy", "0.001"], "--accuracy", "rk4"),
        (&["--step", "0.0015"], "--step", "step_0.0015"), (&["--integrator", "euler"], "--integrator", "unknown")] {
        let name = format!("evaluate_scone_override_{tag}");
        let d = c.dir(&name);
        let mut args = s(&["evaluate", scone, "--out", &p(&d.join("ev"))]);
        args.extend(s(extra));
        c.add(2, &name, args, vec![has(flag)]);
    }
    c.add(2, "bench_scone_accuracy_5", s(&["bench", "--scenario", scone, "--repeats", "1", "--threads", "1", "--accuracy", "5"]), vec![has("--accuracy")]);

    // blocks nested 20 000 deep overflowed the parser's stack (an abort)
    let name = "scone_nesting_20000";
    let d = c.dir(name);
    let f = d.join("deep.scone");
    fs::write(&f, format!("CmaOptimizer {{\n{}{}}}\n", "A {\n".repeat(20_000), "}\n".repeat(20_000))).unwrap();
    c.add(2, name, s(&["check", &p(&f)]), vec![at("deep.scone", 257), has("nest")]);
}

/// Class 3: files without an end, and the wrong kind of file.
fn file_kinds(c: &mut Corpus) {
    let name = "base_dev_zero";
    let d = c.dir(name);
    let mut v = Variant::smoke();
    let line = v.prepend("base: /dev/zero");
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add(3, name, s(&["check", &f]), vec![at(&file, line), has("base"), has("/dev/zero"), not("not found"), not("out of memory")]);

    let name = "model_dev_urandom";
    let d = c.dir(name);
    let mut v = Variant::smoke();
    let line = v.set("model", "/dev/urandom");
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add(3, name, s(&["check", &f]), vec![at(&file, line), has("model"), has("/dev/urandom"), not("not found"), not("out of memory")]);

    let d = c.dir("par_dev_zero");
    c.add(3, "par_dev_zero", s(&["evaluate", "scenarios/smoke.yaml", "--par", "/dev/zero", "--out", &p(&d.join("ev"))]),
        vec![has("/dev/zero"), not("not found"), not("out of memory")]);

    let d = c.dir("scenario_is_dir");
    let sdir = d.join("a_dir.yaml");
    fs::create_dir_all(&sdir).unwrap();
    c.add(3, "scenario_is_dir", s(&["check", &p(&sdir)]), vec![has(p(&sdir)), any_of(&["directory", "Directory", "folder"]), not("not found")]);

    let d = c.dir("par_is_dir");
    let pdir = d.join("a_dir.par");
    fs::create_dir_all(&pdir).unwrap();
    c.add(3, "par_is_dir", s(&["evaluate", "scenarios/smoke.yaml", "--par", &p(&pdir), "--out", &p(&d.join("ev"))]),
        vec![has(p(&pdir)), any_of(&["directory", "Directory", "folder"]), not("not found")]);

    let name = "scenario_not_utf8";
    let d = c.dir(name);
    let v = Variant::smoke();
    let line = v.line_of("name");
    let mut bytes = Vec::new();
    for (i, l) in v.lines.iter().enumerate() {
        bytes.extend_from_slice(l.as_bytes());
        if i + 1 == line {
            bytes.extend_from_slice(&[0xff, 0xfe]);
        }
        bytes.push(b'\n');
    }
    let file = SCENARIO.to_string();
    let f = d.join(&file);
    fs::write(&f, bytes).unwrap();
    c.add(3, name, s(&["check", &p(&f)]), vec![at(&file, line), any_of(&["UTF-8", "utf-8", "UTF8", "utf8"]), not("not found")]);
}

/// Class 4: values accepted today that make no sense (NaN geometry, duplicated columns,
/// unknown names, corrupted checkpoints).
fn invalid_values(c: &mut Corpus, ck_base: &Path) {
    let model_src = fs::read_to_string(Path::new(REPO).join("models/ong2019.yaml")).unwrap();
    let point = "pos: [-0.1192, -0.09747, 0.07151]";
    for (nan, tag) in [(".nan", "dotnan"), ("nan", "nan")] {
        let name = format!("model_path_point_{tag}");
        let d = c.dir(&name);
        let i = model_src.lines().position(|l| l.contains(point)).expect("hamstrings_r's first path point in models/ong2019.yaml");
        let edited: Vec<String> = model_src.lines().enumerate()
            .map(|(k, l)| if k == i { l.replacen("[-0.1192,", &format!("[{nan},"), 1) } else { l.to_string() }).collect();
        let model_file = "m.yaml";
        let mpath = d.join(model_file);
        fs::write(&mpath, edited.join("\n") + "\n").unwrap();
        let mut v = Variant::smoke();
        v.set("model", &p(&mpath));
        let f = v.write(&d, SCENARIO);
        c.add(4, &name, s(&["check", &f]), vec![at(model_file, i + 1), has("pos")]);
    }

    starting_widths(c, ck_base);

    let d = c.dir("analyze_hip_offset_nan");
    c.add(4, "analyze_hip_offset_nan", s(&["analyze", "results/ong2019/healthy_self_selected", "--hip-offset", "nan", "--out", &p(&d.join("a"))]),
        vec![has("--hip-offset")]);

    let d = c.dir("excitation_csv_dup_column");
    let csv = d.join("dup_column.csv");
    fs::write(&csv, "time,soleus_r,tib_ant_r,soleus_r\n0,0.1,0.2,0.9\n1,0.1,0.2,0.9\n").unwrap();
    c.add(4, "excitation_csv_dup_column",
        s(&["simulate", "--duration", "0.01", "--excitation-csv", &p(&csv), "--out", &p(&d.join("x.csv"))]),
        vec![at("dup_column.csv", 1), has("soleus_r")]);

    let name = "offset_exclude_unknown";
    let d = c.dir(name);
    let mut v = Variant::smoke();
    let line = v.set("offset_exclude", "\"*_tx;*_ty;lumbar*;no_such_coordinate\"");
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add(4, name, s(&["check", &f]), vec![at(&file, line), has("offset_exclude")]);

    checkpoint_corruptions(c, ck_base);
}

/// Class 4, starting widths CMA-ES cannot resolve, from the scenario and from a seeding file.
fn starting_widths(c: &mut Corpus, ck_base: &Path) {
    // an initial-state offset 1e10 times wider than the narrowest parameter: CMA-ES's
    // covariance (condition 1e20) sent sigma to infinity and best.par filled with NaN
    let name = "offset_std_1e8";
    let d = c.dir(name);
    let mut v = Variant::smoke();
    let line = v.set("offset", "\"0~1e8<-1e8,1e8>\"");
    let f = v.write(&d, SCENARIO);
    c.add(4, name, s(&["check", &f]), vec![at(SCENARIO, line), has("initial_state.offset"), has("1e7")]);

    // the same width from a seeding file's std column
    let name = "init_par_std_1e8";
    let d = c.dir(name);
    let par_text = fs::read_to_string(ck_base.join("best.par")).unwrap();
    let (text, line) = edit_line(&par_text, "pelvis_tilt.offset", |l| {
        let mut tok: Vec<&str> = l.split_whitespace().collect();
        *tok.last_mut().unwrap() = "1e8";
        tok.join("\t")
    });
    fs::write(d.join("seed.par"), text).unwrap();
    c.add(4, name, s(&["optimize", "scenarios/smoke.yaml", "--init", &p(&d.join("seed.par")), "--quiet", "--out", &p(&d.join("out"))]),
        vec![at("seed.par", line), has("pelvis_tilt.offset"), has("1e7")]);
}

/// The line of checkpoint.yaml whose key (inside a run entry too: `  - n: 90`) is `key`,
/// its value replaced by `f(value)`.
fn edit_key(text: &str, key: &str, f: impl Fn(&str) -> String) -> (String, usize) {
    let prefix = format!("{key}: ");
    edit_line_where(text, |l| l.trim_start().trim_start_matches("- ").starts_with(&prefix), |l| {
        let at = l.find(&prefix).unwrap() + prefix.len();
        format!("{}{}", &l[..at], f(&l[at..]))
    })
}

fn edit_line_where(text: &str, pick: impl Fn(&str) -> bool, f: impl Fn(&str) -> String) -> (String, usize) {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let i = lines.iter().position(|l| pick(l)).expect("a line to edit");
    lines[i] = f(&lines[i]);
    (lines.join("\n") + "\n", i + 1)
}

/// A flow list `[a, b, c]` edited as its items.
fn list(v: &str, f: impl Fn(&mut Vec<&str>)) -> String {
    let mut items: Vec<&str> = v.trim().trim_start_matches('[').trim_end_matches(']').split(", ").collect();
    f(&mut items);
    format!("[{}]", items.join(", "))
}

/// Class 4, checkpoints: each a copy of the base optimization's folder with one entry broken.
fn checkpoint_corruptions(c: &mut Corpus, ck_base: &Path) {
    // checkpoints: copies of the base optimization's folder (a finished one: its resume only
    // reports that, as the control below shows) with one entry of checkpoint.yaml broken; a
    // resume must read the checkpoint and refuse it. The settings are those of the base run.
    let ck_text = fs::read_to_string(ck_base.join("checkpoint.yaml")).unwrap();
    let resume = |dir: &Path| s(&["optimize", "scenarios/smoke.yaml", "--resume", &p(dir), "--threads", "1", "--quiet"]);
    let corruptions: Vec<(&str, String, usize, &str)> = {
        let mut v = Vec::new();
        let mut add = |tag, key, edit: &dyn Fn(&str) -> String, blamed| {
            let (t, l) = edit_key(&ck_text, key, edit);
            v.push((tag, t, l, blamed));
        };
        add("sigma_nan", "sigma", &|_| ".nan".into(), "sigma");
        add("sigma_text", "sigma", &|_| "wide".into(), "sigma");
        add("mean_nan", "mean", &|l| list(l, |v| v[1] = ".nan"), "mean");
        add("best_x_short", "best_x", &|l| list(l, |v| { v.pop(); }), "best_x");
        add("set_0", "set", &|_| "0".into(), "set");
        add("lambda_0", "lambda", &|_| "0".into(), "lambda");
        add("cov_negative", "cov", &|l| list(l, |v| v[0] = "-5"), "cov");
        // values a run can have, but not one with the settings settings.yaml records
        add("mu_not_recorded", "mu", &|_| "3".into(), "mu");
        add("set_past_max_sets", "set", &|_| "99".into(), "set");
        add("generation_past_max", "generation", &|_| "99999999".into(), "generation");
        let cut = ck_text.find("\nruns:").expect("checkpoint has runs") + 1;
        v.push(("runs_removed", format!("{}runs: []\n", &ck_text[..cut]), ck_text[..cut].lines().count() + 1, "runs"));
        v
    };
    for (tag, text, line, key) in corruptions {
        let name = format!("checkpoint_{tag}");
        let d = c.dir(&name).join("result");
        copy_result(ck_base, &d);
        fs::write(d.join("checkpoint.yaml"), text).unwrap();
        c.add(4, &name, resume(&d), vec![at("checkpoint.yaml", line), has(key)]);
    }
    // the checkpoint.txt of an earlier build (tests/data/checkpoint_v1/smoke) is checked as
    // checkpoint.yaml is
    let old = Path::new(REPO).join("tests/data/checkpoint_v1/smoke");
    let (text, line) = edit_line(&fs::read_to_string(old.join("checkpoint.txt")).unwrap(), "sigma ", |_| "sigma -1".into());
    let d = c.dir("checkpoint_txt_sigma").join("result");
    copy_result(&old, &d);
    fs::write(d.join("checkpoint.txt"), text).unwrap();
    c.add(4, "checkpoint_txt_sigma", s(&["optimize", "--resume", &p(&d), "--threads", "1", "--quiet"]), vec![at("checkpoint.txt", line), has("sigma")]);
    let d = c.dir("resume_control").join("result");
    copy_result(ck_base, &d);
    c.control_ok("control_resume_checkpoint", resume(&d));
}

/// Class 5: scenario names that are not folder names.
fn names_as_paths(c: &mut Corpus) {
    let name = "name_dotdot";
    let d = c.dir(name);
    let work = d.join("work");
    fs::create_dir_all(&work).unwrap();
    let mut v = Variant::smoke();
    let line = v.set("name", "\"../../x\"");
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    // results/../../x from `work` is d/x
    let escaped = d.join("x");
    let post: PostCheck = Box::new(move || escaped.exists().then(|| format!("created {} outside the working folder", escaped.display())));
    c.add_in(5, name, s(&["optimize", &f, "--max-generations", "1", "--threads", "1", "--quiet"]), work,
        vec![at(&file, line), has("name")], Some(post));

    let name = "name_absolute";
    let d = c.dir(name);
    let work = d.join("work");
    fs::create_dir_all(&work).unwrap();
    let target = d.join("abs_x");
    let mut v = Variant::smoke();
    let line = v.set("name", &format!("\"{}\"", target.display()));
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    let post: PostCheck = Box::new(move || target.exists().then(|| format!("created {} (outside results/)", target.display())));
    c.add_in(5, name, s(&["optimize", &f, "--max-generations", "1", "--threads", "1", "--quiet"]), work,
        vec![at(&file, line), has("name")], Some(post));

    let name = "name_10mb";
    let d = c.dir(name);
    let work = d.join("work");
    fs::create_dir_all(&work).unwrap();
    let mut v = Variant::smoke();
    let line = v.set("name", &"n".repeat(10 << 20));
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add_in(5, name, s(&["optimize", &f, "--max-generations", "1", "--threads", "1", "--quiet"]), work,
        vec![at(&file, line), has("name")], None);
}

/// Class 6: negative numbers on the command line, and outputs the OS refuses.
fn cli_and_os(c: &mut Corpus) {
    let d = c.dir("sim_duration_negative");
    c.add(6, "sim_duration_negative", s(&["simulate", "--duration", "-1", "--out", &p(&d.join("x.csv"))]), vec![has("--duration")]);

    let d = c.dir("sim_out_is_dir");
    let out = d.join("existing_out");
    fs::create_dir_all(&out).unwrap();
    c.add(6, "sim_out_is_dir", s(&["simulate", "--duration", "0.01", "--out", &p(&out)]),
        vec![has(p(&out)), any_of(&["directory", "Directory", "folder"])]);
    c.add(6, "sim_out_is_dir_force", s(&["simulate", "--duration", "0.01", "--out", &p(&out), "--force"]),
        vec![has(p(&out)), any_of(&["directory", "Directory", "folder"])]);

    // a missing parent: creating it and writing the file is as good as refusing with the path
    let d = c.dir("sim_out_missing_parent");
    let out = d.join("missing").join("deeper").join("x.csv");
    c.add(6, "sim_out_missing_parent", s(&["simulate", "--duration", "0.01", "--out", &p(&out)]), vec![has(p(&out))]);
    let written = out.clone();
    c.cases.last_mut().unwrap().success_ok_if =
        Some(Box::new(move || (!fs::metadata(&written).is_ok_and(|m| m.len() > 0)).then(|| format!("{} was not written", written.display()))));

    // a parent that is a regular file: no folder can be made there
    let d = c.dir("sim_out_parent_is_file");
    fs::write(d.join("plain_file"), "x").unwrap();
    let out = d.join("plain_file").join("deeper").join("x.csv");
    c.add(6, "sim_out_parent_is_file", s(&["simulate", "--duration", "0.01", "--out", &p(&out)]), vec![has(p(&d.join("plain_file")))]);
    // optimize: a result folder that is a file, or below one, or where the OS allows none
    let d = c.dir("opt_out_is_file");
    fs::write(d.join("plain_file"), "x").unwrap();
    for (tag, out) in [("is_file", d.join("plain_file")), ("below_file", d.join("plain_file").join("run")), ("in_proc", PathBuf::from("/proc/gaitsim-x"))] {
        c.add(6, &format!("opt_out_{tag}"), s(&["optimize", "scenarios/smoke.yaml", "--quiet", "--out", &p(&out)]), vec![has("--out"), has(p(&out))]);
    }
    let d = c.dir("eval_out_parent_is_file");
    fs::write(d.join("plain_file"), "x").unwrap();
    let out = d.join("plain_file").join("ev");
    c.add(6, "eval_out_parent_is_file", s(&["evaluate", "scenarios/smoke.yaml", "--out", &p(&out)]), vec![has(p(&d.join("plain_file")))]);
}

/// Class 7: errors whose location is lost (no line, or the pointing file not named).
fn lost_locations(c: &mut Corpus) {
    for (value, tag) in [("-0.5", "negative"), ("7", "too_large")] {
        let name = format!("ground_load_{tag}");
        let d = c.dir(&name);
        let mut v = Variant::smoke();
        let line = v.set("ground_load", value);
        let file = SCENARIO.to_string();
        let f = v.write(&d, &file);
        c.add(7, &name, s(&["check", &f]), vec![at(&file, line), has("ground_load")]);
    }

    let name = "model_is_binary";
    let d = c.dir(name);
    let bin = d.join("blob.bin");
    fs::write(&bin, [0x7fu8, b'E', b'L', b'F', 0, 0, 0xff, 0x01, b'\n', 0x80, 0x90, 0, b'\n']).unwrap();
    let mut v = Variant::smoke();
    let line = v.set("model", &p(&bin));
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add(7, name, s(&["check", &f]), vec![has("blob.bin"), at(&file, line), has("model"), not("not found")]);

    let name = "model_is_csv";
    let d = c.dir(name);
    let csv = d.join("table.csv");
    fs::write(&csv, "time,soleus_r\n0,0.1\n1,0.2\n").unwrap();
    let mut v = Variant::smoke();
    let line = v.set("model", &p(&csv));
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add(7, name, s(&["check", &f]), vec![has("table.csv"), at(&file, line), has("model"), not("not found")]);

    let name = "base_is_csv";
    let d = c.dir(name);
    let csv = d.join("table.csv");
    fs::write(&csv, "time,soleus_r\n0,0.1\n1,0.2\n").unwrap();
    let mut v = Variant::smoke();
    let line = v.prepend(&format!("base: {}", csv.display()));
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add(7, name, s(&["check", &f]), vec![has("table.csv"), at(&file, line), has("base"), not("not found")]);
}

/// Errors that are good today: the harness passes them.
fn good_today(c: &mut Corpus) {
    let name = "unknown_key";
    let d = c.dir(name);
    let mut v = Variant::smoke();
    let line = v.line_of("duration") + 1;
    v.lines.insert(line - 1, "  durration: 3".into());
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add(0, name, s(&["check", &f]), vec![at(&file, line), has("durration")]);

    let name = "duration_wrong_type";
    let d = c.dir(name);
    let mut v = Variant::smoke();
    let line = v.set("duration", "two seconds");
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add(0, name, s(&["check", &f]), vec![at(&file, line), has("duration")]);

    let name = "integrator_unknown";
    let d = c.dir(name);
    let mut v = Variant::smoke();
    let line = v.line_of("step");
    v.lines.insert(line - 1, "  integrator: rk5".into());
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add(0, name, s(&["check", &f]), vec![at(&file, line), has("integrator")]);

    let name = "ground_load_not_a_number";
    let d = c.dir(name);
    let mut v = Variant::smoke();
    let line = v.set("ground_load", "half");
    let file = SCENARIO.to_string();
    let f = v.write(&d, &file);
    c.add(0, name, s(&["check", &f]), vec![at(&file, line), has("ground_load")]);

    let d = c.dir("sim_duration_not_a_number");
    c.add(0, "sim_duration_not_a_number", s(&["simulate", "--duration", "abc", "--out", &p(&d.join("x.csv"))]), vec![has("--duration")]);
    let d = c.dir("optimize_runs0_flag");
    c.add(0, "optimize_runs0_flag", s(&["optimize", "scenarios/smoke.yaml", "--runs", "0", "--out", &p(&d.join("out"))]), vec![has("--runs")]);
    let d = c.dir("par_bad_number");
    let par = d.join("bad.par");
    fs::write(&par, "pelvis_tilt.offset 0.01\nhip_flexion_r.offset zero\n").unwrap();
    c.add(0, "par_bad_number", s(&["evaluate", "scenarios/smoke.yaml", "--par", &p(&par), "--out", &p(&d.join("ev"))]),
        vec![at("bad.par", 2), has("hip_flexion_r.offset")]);
}

/// A copy of a whole result folder (whatever files a resume needs).
fn copy_result(from: &Path, to: &Path) {
    fs::create_dir_all(to).unwrap();
    for e in fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dst = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_result(&e.path(), &dst);
        } else {
            fs::copy(e.path(), &dst).unwrap_or_else(|err| panic!("copy {}: {err}", e.path().display()));
        }
    }
}

#[test]
fn hostile_inputs_are_refused_with_a_location() {
    let scratch = crate::common::Scratch::new("hostile");
    let root = scratch.join("hostile");
    fs::create_dir_all(root.join("logs")).unwrap();
    let logs = root.join("logs");

    // one short real optimization; its checkpoint is what the corruption cases edit
    let ck_base = root.join("checkpoint_base");
    let made = Command::new(BIN)
        .args(["optimize", "scenarios/smoke.yaml", "--max-generations", "2", "--threads", "1", "--quiet", "--out"])
        .arg(&ck_base)
        .current_dir(REPO)
        .output()
        .expect("binary runs");
    assert!(made.status.success(), "the base optimization failed: {}", String::from_utf8_lossy(&made.stderr));

    let mut c = Corpus { root: root.clone(), cases: Vec::new(), dirs: 0 };
    optimizer_block(&mut c);
    limits(&mut c);
    file_kinds(&mut c);
    invalid_values(&mut c, &ck_base);
    names_as_paths(&mut c);
    cli_and_os(&mut c);
    lost_locations(&mut c);
    good_today(&mut c);
    let cases = c.cases;

    // run them, JOBS at a time; the classes whose cases may run into the time or memory
    // limit go first, so those waits overlap
    let mut order: Vec<usize> = (0..cases.len()).filter(|&i| !cases[i].solo).collect();
    order.sort_by_key(|&i| !matches!(cases[i].class, 2 | 3));
    let results: Mutex<Vec<Option<(Outcome, Verdict)>>> = Mutex::new((0..cases.len()).map(|_| None).collect());
    let t0 = Instant::now();
    let run_all = |order: &[usize], jobs: usize| {
        let next = AtomicUsize::new(0);
        std::thread::scope(|scope| {
            for _ in 0..jobs {
                scope.spawn(|| while let Some(&i) = order.get(next.fetch_add(1, Ordering::SeqCst)) {
                    let case = &cases[i];
                    let o = run(case, &logs);
                    let v = judge(case, &o);
                    results.lock().unwrap()[i] = Some((o, v));
                });
            }
        });
    };
    run_all(&order, JOBS);
    let solo: Vec<usize> = (0..cases.len()).filter(|&i| cases[i].solo).collect();
    run_all(&solo, 1);
    let results: Vec<(Outcome, Verdict)> = results.into_inner().unwrap().into_iter().map(|r| r.unwrap()).collect();
    let (table, failed) = report(&cases, &results, t0.elapsed().as_secs_f64(), &logs);
    println!("{table}");
    assert!(failed == 0, "{failed} of {} hostile inputs were not refused cleanly with a location (table above)", cases.len());
}

/// The table of every case (failures marked, with what is wrong) and a summary line; and
/// the number of failed cases.
fn report(cases: &[Case], results: &[(Outcome, Verdict)], secs: f64, logs: &Path) -> (String, usize) {
    let w = cases.iter().map(|c| c.name.len()).max().unwrap_or(4);
    let mut table = format!("\n{:<6} {:<5} {:<w$} {:>7} {:>6}  {}\n", "status", "class", "case", "exit", "secs", "first stderr line / what is wrong");
    let mut failed = 0;
    for (c, (o, v)) in cases.iter().zip(results) {
        let exit = match o.exit {
            Exit::Code(k) => k.to_string(),
            Exit::Signal(s) => format!("sig{s}"),
            Exit::Hung => "timeout".into(),
        };
        let status = if v.problems.is_empty() { "PASS" } else { "FAIL" };
        if !v.problems.is_empty() {
            failed += 1;
        }
        table += &format!("{status:<6} {:<5} {:<w$} {exit:>7} {:>6.1}  {}\n", c.class, c.name, o.secs, headline(&o.stderr));
        if !v.problems.is_empty() {
            table += &format!("{:<6} {:<5} {:<w$} {:>7} {:>6}    -> {}\n", "", "", "", "", "", v.problems.join("; "));
        }
    }
    let classes: BTreeSet<u8> = cases.iter().map(|c| c.class).filter(|&k| k > 0).collect();
    let count = |f: fn(&Verdict) -> bool| results.iter().filter(|(_, v)| f(v)).count();
    table += &format!(
        "\nsummary: {} classes tried ({:?}), {} cases, {} failed, {} panics, {} aborts, {} hangs, {} errors without location; {:.1} s (logs in {})\n",
        classes.len(), classes, cases.len(), failed, count(|v| v.panic), count(|v| v.abort), count(|v| v.hang), count(|v| v.no_location),
        secs, logs.display());
    (table, failed)
}
