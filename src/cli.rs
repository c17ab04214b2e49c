//! Command-line interface. Every command returns a Result; main prints the error and
//! exits non-zero, so bad input never panics.

use crate::dynamics::{self, State};
use crate::error::InputError;
use crate::io::{push_num, read_numeric_csv, write_atomic};
use crate::model::compile::{embedded_default_model, load_model};
use crate::model::Model;
use crate::io::par::{read_par, values_from_par};
use crate::rollout::{self, RolloutSummary};
use crate::optim::protocol::{optimize, Progress, Settings};
use crate::scenario::{self, Scenario};
use crate::simulate::{self, Excitation, SimOptions};
use clap::{Parser, Subcommand};

/// println! without the panic when stdout is closed early (`gaitsim ... | head -1`).
macro_rules! outln {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}
use std::path::PathBuf;
use std::time::Instant;

#[derive(Parser)]
#[command(name = "gaitsim", version = crate::VERSION, about = "Predictive gait simulation: planar musculoskeletal model, reflex control, CMA-ES")]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Open-loop forward simulation of a model under given excitations.
    Simulate {
        /// Model file (default: the embedded models/ong2019.yaml).
        #[arg(long)]
        model: Option<String>,
        /// Simulated time in seconds.
        #[arg(long, default_value_t = 1.0)]
        duration: f64,
        /// Constant excitation for every muscle (default: a demo pattern).
        #[arg(long, conflicts_with = "excitation_csv")]
        excitation: Option<f64>,
        /// CSV with a `time` column and one column per muscle.
        #[arg(long)]
        excitation_csv: Option<String>,
        /// Initial state YAML (coordinates, speeds, activations by name).
        #[arg(long)]
        init: Option<String>,
        /// Comma-separated coordinates held at their initial value.
        #[arg(long, value_delimiter = ',')]
        lock: Vec<String>,
        /// Integration step (default: the model's).
        #[arg(long)]
        step: Option<f64>,
        /// Output row interval in seconds.
        #[arg(long, default_value_t = 0.001)]
        output_interval: f64,
        /// Output CSV.
        #[arg(long, default_value = "run.csv")]
        out: PathBuf,
        /// Replace an existing output file.
        #[arg(long)]
        force: bool,
    },
    /// Muscle lengths and moment arms at given poses.
    Geometry {
        #[arg(long)]
        model: Option<String>,
        /// CSV with one row per pose and a column per coordinate (rad, m).
        #[arg(long)]
        poses: String,
        #[arg(long)]
        out: PathBuf,
        #[arg(long)]
        force: bool,
    },
    /// Single-threaded rollout speed of the full model.
    Bench {
        #[arg(long)]
        model: Option<String>,
        #[arg(long, default_value_t = 10.0)]
        duration: f64,
        #[arg(long)]
        step: Option<f64>,
        /// Integrator override: semi_implicit_euler or rk4.
        #[arg(long)]
        integrator: Option<String>,
        /// Timed repetitions; the median is reported.
        #[arg(long, default_value_t = 5)]
        repeats: usize,
        /// Closed-loop mode: time rollouts of this scenario (controller, objective) instead.
        #[arg(long, conflicts_with = "model")]
        scenario: Option<String>,
        /// Parameters for the closed-loop rollouts (default: the scenario's means).
        #[arg(long, requires = "scenario")]
        par: Option<String>,
        /// Thread counts to time in closed-loop mode.
        #[arg(long, value_delimiter = ',', default_value = "1,2")]
        threads: Vec<usize>,
    },
    /// Optimize a scenario's free parameters with CMA-ES (sets of parallel runs).
    Optimize {
        /// Scenario file (default: the built-in scenarios/ong2019/healthy_self_selected.yaml).
        scenario: Option<String>,
        /// Initial guess: a .par file (default: the scenario's init_file or means; for the
        /// built-in scenario, the built-in scenarios/ong2019/init/healthy.par).
        #[arg(long)]
        init: Option<String>,
        /// Initial width of a seeded run: `file` (the .par's std column, as SCONE) or
        /// `scenario` (the declared std). Default: the scenario's optimizer.init_std, else file.
        #[arg(long, value_parser = ["file", "scenario"])]
        init_std: Option<String>,
        /// Initial mean of a seeded run: the .par's `mean` column (as SCONE) or `best`.
        #[arg(long, value_parser = ["mean", "best"])]
        init_mean: Option<String>,
        /// Parallel optimizations per set.
        #[arg(long)]
        runs: Option<usize>,
        /// Generations per set.
        #[arg(long)]
        max_generations: Option<usize>,
        /// Maximum number of sets.
        #[arg(long)]
        max_sets: Option<usize>,
        #[arg(long)]
        lambda: Option<usize>,
        #[arg(long)]
        mu: Option<usize>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        #[arg(long)]
        seed: Option<u64>,
        /// Result folder (default: results/<scenario name>/<date-time>-s<seed>); must not exist.
        #[arg(long, conflicts_with = "resume")]
        out: Option<PathBuf>,
        /// Continue the optimization in this result folder from its last checkpoint.
        #[arg(long)]
        resume: Option<PathBuf>,
        /// No progress bar; a line every 10 generations.
        #[arg(long)]
        quiet: bool,
    },
    /// Gait analysis of a result against normative data (Schwartz et al. 2008).
    Analyze {
        /// An evaluate folder (trajectory.csv, summary.yaml) or an optimize folder (best.par, inputs/).
        #[arg(required_unless_present = "compare")]
        result: Option<String>,
        /// Overlay several results in the same plots, with a table of differences.
        #[arg(long, num_args = 2.., conflicts_with = "result")]
        compare: Vec<String>,
        /// Normative group (VerySlow, Slow, Free, Fast, VeryFast); default: nearest in dimensionless speed.
        #[arg(long)]
        reference: Option<String>,
        /// Output folder (default: RESULT/analysis, or compare/ for --compare).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Vertical ground reaction threshold for contact, in body weights.
        #[arg(long, default_value_t = 0.02)]
        grf_threshold: f64,
        /// Degrees added to hip flexion (Ong et al. 2019 used 11.6 for the pelvis definition).
        #[arg(long, default_value_t = 0.0)]
        hip_offset: f64,
        /// Steps skipped at the start.
        #[arg(long, default_value_t = 2)]
        skip_steps: usize,
        /// Replace an existing analysis folder.
        #[arg(long)]
        force: bool,
    },
    /// Run a sweep of optimizations (cases seeded from each other), then summarise them.
    Sweep {
        sweep: String,
        /// Print the plan (order, seeds, which results exist) and stop.
        #[arg(long)]
        dry_run: bool,
        /// Only analyse the finished cases and write the summary (run nothing).
        #[arg(long, conflicts_with = "dry_run")]
        summarise_only: bool,
        #[arg(long)]
        threads: Option<usize>,
        #[arg(long)]
        quiet: bool,
    },
    /// Validate a scenario and the model it names; list its free parameters.
    Check {
        scenario: String,
    },
    /// Write a SCONE scenario (.scone) or OpenSim model (.osim) in our YAML formats.
    Convert {
        file: String,
        /// Output folder (created); the scenario, its model and its state and .par files go here.
        #[arg(long)]
        out: PathBuf,
        /// Replace existing files.
        #[arg(long)]
        force: bool,
    },
    /// One closed-loop rollout of a scenario (parameter means, or a .par file's best values).
    Evaluate {
        scenario: String,
        /// SCONE-format parameter file (name best mean std).
        #[arg(long)]
        par: Option<String>,
        /// Output folder for trajectory.csv and summary.yaml.
        #[arg(long, default_value = "evaluate")]
        out: PathBuf,
        /// Trajectory row interval in seconds (rounded to whole integration steps).
        #[arg(long, default_value_t = 0.01)]
        output_interval: f64,
        /// Replace existing output files.
        #[arg(long)]
        force: bool,
    },
}

fn model_arg(m: &Option<String>) -> Result<Model, InputError> {
    match m {
        Some(p) => load_model(p),
        None => Ok(embedded_default_model()),
    }
}

fn parse_integrator(s: &str) -> Result<crate::model::Integrator, InputError> {
    match s {
        "semi_implicit_euler" => Ok(crate::model::Integrator::SemiImplicitEuler),
        "rk4" => Ok(crate::model::Integrator::Rk4),
        _ => Err(InputError::new("command line", None, "--integrator", format!("unknown integrator `{s}` (semi_implicit_euler or rk4)"))),
    }
}

fn positive_arg(v: f64, name: &str) -> Result<f64, InputError> {
    if !(v.is_finite() && v > 0.0) {
        return Err(InputError::new("command line", None, name, format!("must be a positive number, got {v}")));
    }
    Ok(v)
}

fn check_overwrite(path: &std::path::Path, force: bool) -> Result<(), InputError> {
    if path.exists() && !force {
        return Err(InputError::new("command line", None, "--out",
            format!("{} exists; pass --force to replace it", path.display())));
    }
    if path.exists() {
        eprintln!("replacing existing {}", path.display());
    }
    Ok(())
}

/// Parameter vector of a scenario: declared means, or a .par file's best values.
pub fn scenario_values(sc: &Scenario, par: &Option<String>) -> Result<Vec<f64>, InputError> {
    match par {
        None => Ok(sc.params.means()),
        Some(p) => {
            let entries = read_par(p)?;
            let (x, missing) = values_from_par(p, &entries, &sc.params)?;
            eprintln!("{p}: {} of {} parameters set", sc.params.len() - missing.len(), sc.params.len());
            if !missing.is_empty() {
                eprintln!("note: not in {p}, declared mean used: {}", missing.join(", "));
            }
            Ok(x)
        }
    }
}

/// The starting distribution of an optimization seeded from the .par at `p`.
fn scenario_seed(sc: &Scenario, p: &str, st: &Settings) -> Result<crate::io::par::Seed, InputError> {
    let (seed, missing) = crate::io::par::read_seed(p, &sc.params, &st.seeding)?;
    eprintln!("{p}: {} of {} parameters set (mean from the {} column, width from the {})", sc.params.len() - missing.len(), sc.params.len(),
        st.seeding.mean.name(), if st.seeding.std == crate::io::par::InitStd::File { "file's std column" } else { "scenario" });
    if !missing.is_empty() {
        eprintln!("note: not in {p}, declared mean and std used: {}", missing.join(", "));
    }
    Ok(seed)
}

/// One recorded rollout into `dir`: trajectory.csv (a row every `output_interval` s,
/// rounded to whole steps) and summary.yaml. Returns the summary and the wall time.
fn evaluate_into(sc: &Scenario, x: &[f64], dir: &std::path::Path, output_interval: f64, par: Option<&str>) -> std::io::Result<(RolloutSummary, f64)> {
    let every = ((output_interval / sc.simulation.step).round() as u64).max(1);
    let mut table = rollout::header(&sc.model);
    table.push('\n');
    let t0 = Instant::now();
    let s = rollout::rollout(sc, x, Some((&mut table, every)));
    let wall = t0.elapsed().as_secs_f64();
    write_atomic(&dir.join("trajectory.csv"), table.as_bytes())?;
    write_atomic(&dir.join("summary.yaml"), summary_yaml(sc, &s, par).as_bytes())?;
    Ok((s, wall))
}

/// Run the optimization protocol into `dir` and keep its files current: `set<N>.par` and
/// summary.yaml whenever a set ends, and summary.yaml of the best rollout at the end when no
/// set ended with the run finished (resuming an optimization that had already finished).
pub fn optimize_into(sc: &Scenario, st: &Settings, dir: &std::path::Path, progress: Progress) -> std::io::Result<crate::optim::protocol::Outcome> {
    let mut summary_is_final = false;
    let outcome = optimize(sc, st, dir, progress, |set, p, s| {
        write_atomic(&dir.join(format!("set{set}.par")), std::fs::read(dir.join("best.par"))?.as_slice())?;
        write_atomic(&dir.join("summary.yaml"), summary_yaml(sc, s, Some("best.par")).as_bytes())?;
        summary_is_final = p.finished;
        Ok(())
    })?;
    if let (false, Some(b)) = (summary_is_final, &outcome.best) {
        write_atomic(&dir.join("summary.yaml"), summary_yaml(sc, b, Some("best.par")).as_bytes())?;
    }
    Ok(outcome)
}

/// `--threads`, by default every core.
fn thread_count(threads: Option<usize>) -> Result<usize, InputError> {
    Ok(count_arg(threads, "--threads")?.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)))
}

/// summary.yaml of a rollout.
pub fn summary_yaml(sc: &Scenario, s: &RolloutSummary, par: Option<&str>) -> String {
    let mut y = String::new();
    y.push_str(&format!("gaitsim: {}\n", crate::VERSION));
    y.push_str(&format!("scenario: {}\n", sc.name));
    y.push_str(&format!("scenario_file: {}\n", sc.file.display()));
    y.push_str(&format!("model: {}\n", sc.model.name));
    if let Some(p) = par {
        y.push_str(&format!("parameters: {p}\n"));
    }
    y.push_str(&format!("duration_s: {}\n", s.duration));
    y.push_str(&format!("fell: {}\n", s.fell));
    match s.fall_time {
        Some(t) => y.push_str(&format!("fall_time_s: {t}\n")),
        None => y.push_str("fall_time_s: null\n"),
    }
    y.push_str(&format!("diverged: {}\n", s.diverged));
    y.push_str(&format!("distance_m: {}\n", s.distance));
    y.push_str(&format!("speed_m_s: {}\n", s.speed));
    y.push_str(&format!("steps: {}\n", s.steps));
    y.push_str(&format!("initial_com_height_m: {}\n", s.initial_com_height));
    y.push_str(&format!("integration_step_s: {}\n", sc.simulation.step));
    y.push_str(&format!("integration_steps: {}\n", s.integration_steps));
    let t = &s.terms;
    let o = &sc.objective;
    y.push_str("objective:\n");
    y.push_str(&format!("  J: {}\n", t.total));
    y.push_str(&format!("  cost_of_transport: {{value: {}, weight: {}, unit: J/(kg m)}}\n", t.cost_of_transport, o.w_cot));
    y.push_str(&format!("  speed: {{value: {}, weight: {}}}\n", t.speed, o.w_speed));
    y.push_str(&format!("  ligament_injury: {{value: {}, weight: {}, unit: N^2 m^2 s}}\n", t.ligament_injury, o.w_injury));
    y.push_str(&format!("  head_acceleration: {{value: {}, weight: {}, unit: g^2 s}}\n", t.head_acceleration, o.w_head));
    if o.w_effort > 0.0 {
        y.push_str(&format!("  effort: {{value: {}, weight: {}}}\n", t.effort, o.w_effort));
    }
    y.push_str(&format!("  metabolic_energy_J: {}\n", t.metabolic_energy));
    let sp: Vec<String> = t.step_speeds.iter().map(|v| format!("{v:.4}")).collect();
    y.push_str(&format!("  step_speeds_m_s: [{}]\n", sp.join(", ")));
    y
}

/// UTC date-time `YYYYMMDD-HHMMSS` from the system clock (civil-from-days, H. Hinnant).
fn timestamp() -> String {
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs()).unwrap_or(0) as i64;
    let (days, rem) = (secs.div_euclid(86400), secs.rem_euclid(86400));
    let z = days + 719468;
    let era = z.div_euclid(146097);
    let doe = z - era * 146097;
    let yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + if m <= 2 { 1 } else { 0 };
    format!("{y:04}{m:02}{d:02}-{:02}{:02}{:02}", rem / 3600, rem % 3600 / 60, rem % 60)
}

fn count_arg(v: Option<usize>, name: &str) -> Result<Option<usize>, InputError> {
    match v {
        Some(0) => Err(InputError::new("command line", None, name, "must be at least 1")),
        v => Ok(v),
    }
}

/// Value of `key: X` or `key: {value: X` in a summary.yaml (top level or nested).
pub fn summary_value(text: &str, key: &str) -> Option<String> {
    text.lines().find_map(|l| {
        let l = l.trim();
        let rest = l.strip_prefix(key)?.strip_prefix(':')?.trim();
        let rest = rest.strip_prefix("{value:").map(|r| r.split(',').next().unwrap_or("").trim()).unwrap_or(rest);
        Some(rest.trim_matches('"').to_string())
    })
}

/// Find the trajectory, the scenario (for the model) and the cost of transport of a result
/// folder; an optimize folder is evaluated first (into RESULT/evaluate/).
pub fn resolve_result(dir: &str) -> Result<(crate::analysis::Trajectory, Scenario, Option<f64>), Box<dyn std::error::Error>> {
    let d = std::path::Path::new(dir);
    let (eval_dir, sc) = if d.join("trajectory.csv").exists() && d.join("summary.yaml").exists() {
        let text = std::fs::read_to_string(d.join("summary.yaml"))?;
        let sf = summary_value(&text, "scenario_file").ok_or_else(|| InputError::new(&d.join("summary.yaml").display().to_string(), None,
            "scenario_file", "summary names no scenario"))?;
        let cands = [std::path::PathBuf::from(&sf), d.join(&sf)];
        let p = cands.iter().find(|p| p.exists()).ok_or_else(|| InputError::new(&d.join("summary.yaml").display().to_string(), None,
            "scenario_file", format!("scenario {sf} not found")))?;
        (d.to_path_buf(), scenario::load(&p.display().to_string())?)
    } else if d.join("best.par").exists() {
        // the scenario copy in inputs/ whose free parameters match best.par
        let entries = read_par(&d.join("best.par").display().to_string())?;
        let mut found = None;
        let mut stack = vec![d.join("inputs")];
        while let Some(p) = stack.pop() {
            let Ok(rd) = std::fs::read_dir(&p) else { continue };
            let mut items: Vec<_> = rd.filter_map(|e| e.ok()).map(|e| e.path()).collect();
            items.sort();
            for q in items {
                if q.is_dir() {
                    stack.push(q);
                } else if q.extension().is_some_and(|e| e == "yaml")
                    && let Ok(sc) = scenario::load(&q.display().to_string())
                        && values_from_par("best.par", &entries, &sc.params).is_ok() && sc.params.len() == entries.len() {
                            found = Some(sc);
                        }
            }
        }
        let sc = found.ok_or_else(|| InputError::new(&d.display().to_string(), None, "inputs", "no scenario in inputs/ matches best.par"))?;
        let ev = d.join("evaluate");
        if ev.join("trajectory.csv").exists() {
            eprintln!("using the existing evaluation in {}", ev.display());
        } else {
            let x = values_from_par("best.par", &entries, &sc.params)?.0;
            evaluate_into(&sc, &x, &ev, 0.01, Some("../best.par"))?;
            eprintln!("evaluated best.par into {}", ev.display());
        }
        (ev, sc)
    } else {
        return Err(InputError::new(dir, None, "RESULT", "neither an evaluate folder (trajectory.csv, summary.yaml) nor an optimize folder (best.par)").into());
    };
    let text = std::fs::read_to_string(eval_dir.join("summary.yaml"))?;
    let cot = summary_value(&text, "cost_of_transport").and_then(|v| v.parse().ok());
    let tr = crate::analysis::Trajectory::read(&eval_dir.join("trajectory.csv").display().to_string())?;
    Ok((tr, sc, cot))
}

fn prepare_out(out: &std::path::Path, force: bool) -> Result<(), InputError> {
    if out.join("analysis.json").exists() || out.join("compare.json").exists() {
        if !force {
            return Err(InputError::new("command line", None, "--out", format!("{} already holds an analysis; pass --force to replace it", out.display())));
        }
        eprintln!("replacing the analysis in {}", out.display());
    }
    Ok(())
}

pub fn run(cli: Cli) -> Result<(), Box<dyn std::error::Error>> {
    match cli.command {
        Command::Sweep { sweep, dry_run, summarise_only, threads, quiet } => {
            let sw = crate::sweep::load(&sweep)?;
            outln!("sweep {} -> {} ({} cases, {} at a time)", sw.name, sw.out.display(), sw.cases.len(), sw.parallel);
            for l in crate::sweep::plan(&sw) {
                outln!("  {l}");
            }
            if dry_run {
                return Ok(());
            }
            let threads = thread_count(threads)?;
            if !summarise_only {
                crate::sweep::run(&sw, threads, quiet)?;
            }
            let n = crate::sweep::summarise(&sw)?;
            outln!("wrote {} ({} cases analysed)", sw.out.join("sweep_summary.csv").display(), n);
            Ok(())
        }
        Command::Analyze { result, compare, reference, out, grf_threshold, hip_offset, skip_steps, force } => {
            if !(grf_threshold > 0.0 && grf_threshold < 1.0) {
                return Err(InputError::new("command line", None, "--grf-threshold", "must be within (0, 1) body weights").into());
            }
            let opts = crate::analysis::Options { grf_threshold, hip_offset_deg: hip_offset, skip_steps, reference };
            if let Some(r) = result {
                let (tr, sc, cot) = resolve_result(&r)?;
                let a = crate::analysis::analyse(&tr, &sc.model, &opts, cot)?;
                let out = out.unwrap_or_else(|| PathBuf::from(&r).join("analysis"));
                prepare_out(&out, force)?;
                let files = crate::analysis::output::write_all(&out, &a, &sc.model, &tr)?;
                outln!("reference: {}, dimensionless speed {:.3}", a.reference.as_ref().map(|g| g.name.as_str()).unwrap_or("-"), a.dimensionless_speed);
                for (k, v, u) in &a.spatiotemporal {
                    outln!("{k}: {v:.3} {u}");
                }
                outln!("{:<28} {:>8} {:>6}", "curve", "RMSE/SD", "NCC");
                for (k, r, c) in &a.comparison {
                    outln!("{k:<28} {r:>8.2} {c:>6.2}");
                }
                outln!("wrote {} files to {}", files.len(), out.display());
            } else {
                let mut items = Vec::new();
                for r in &compare {
                    let (tr, sc, cot) = resolve_result(r)?;
                    let a = crate::analysis::analyse(&tr, &sc.model, &opts, cot)?;
                    items.push((r.clone(), a));
                }
                let out = out.unwrap_or_else(|| PathBuf::from("compare"));
                prepare_out(&out, force)?;
                std::fs::create_dir_all(&out)?;
                let list: Vec<(&str, &crate::analysis::Analysis)> = items.iter().map(|(l, a)| (l.as_str(), a)).collect();
                crate::analysis::output::figures(&out, &list)?;
                let html = crate::analysis::output::report_html(&out, "Gait comparison", &list, None)?;
                write_atomic(&out.join("report.html"), html.as_bytes())?;
                let json = serde_json::json!({ "results": items.iter().map(|(l, a)| serde_json::json!({"result": l, "analysis": a.to_json()})).collect::<Vec<_>>() });
                write_atomic(&out.join("compare.json"), serde_json::to_string_pretty(&json)?.as_bytes())?;
                outln!("{:<34} {}", "measure", compare.join("  "));
                for (i, (k, _, u)) in items[0].1.discrete.iter().enumerate() {
                    let vals: Vec<String> = items.iter().map(|(_, a)| format!("{:.3}", a.discrete[i].1)).collect();
                    outln!("{:<34} {}", format!("{k} ({u})"), vals.join("  "));
                }
                outln!("wrote {}", out.display());
            }
            Ok(())
        }
        Command::Optimize { scenario, init, init_std, init_mean, runs, max_generations, max_sets, lambda, mu, threads, seed, out, resume, quiet } => {
            let embedded = scenario.is_none();
            let sc = match &scenario {
                Some(p) => scenario::load(p)?,
                None => scenario::load_embedded()?,
            };
            let over = scenario::OptimizerSpec {
                runs: count_arg(runs, "--runs")?,
                max_generations: count_arg(max_generations, "--max-generations")?,
                max_sets: count_arg(max_sets, "--max-sets")?,
                lambda: count_arg(lambda, "--lambda")?,
                mu: count_arg(mu, "--mu")?,
                seed,
                init_std: init_std.as_deref().and_then(crate::io::par::InitStd::parse),
                init_mean: init_mean.as_deref().and_then(crate::io::par::InitMean::parse),
                ..Default::default()
            };
            let threads = thread_count(threads)?;
            let st = Settings::resolve(&over, &sc.optimizer, threads, quiet).map_err(|e| InputError::new("command line", None, "--mu", e))?;
            let names: Vec<String> = sc.params.params.iter().map(|p| p.name.clone()).collect();
            let (dir, progress) = match &resume {
                Some(d) => {
                    let ck = d.join("checkpoint.txt");
                    let text = std::fs::read_to_string(&ck).map_err(|e| InputError::new(&ck.display().to_string(), None, "--resume",
                        format!("no checkpoint to resume from: {e}")))?;
                    let p = Progress::from_text(&text, &names).map_err(|e| InputError::new(&ck.display().to_string(), None, "--resume", e))?;
                    if p.finished {
                        eprintln!("{}: this optimization already finished (set {}, best J {:.4})", d.display(), p.set, p.best_f);
                    } else {
                        eprintln!("resuming {} at set {} generation {} (best J {:.4})", d.display(), p.set, p.generation(), p.best_f);
                    }
                    (d.clone(), p)
                }
                None => {
                    let dir = out.clone().unwrap_or_else(|| PathBuf::from("results").join(&sc.name).join(format!("{}-s{}", timestamp(), st.seed)));
                    if dir.exists() && std::fs::read_dir(&dir).map(|mut r| r.next().is_some()).unwrap_or(true) {
                        return Err(InputError::new("command line", None, "--out", format!(
                            "{} exists and is not empty; pass --resume {} to continue it, or another --out", dir.display(), dir.display())).into());
                    }
                    std::fs::create_dir_all(&dir)?;
                    let seed = match (&init, embedded) {
                        (Some(p), _) => scenario_seed(&sc, p, &st)?,
                        (None, true) => {
                            let text = scenario::Embedded::get(std::path::Path::new(scenario::EMBEDDED_INIT_PAR)).unwrap_or("");
                            crate::io::par::seed_from_text(scenario::EMBEDDED_INIT_PAR, text, &sc.params, &st.seeding)?.0
                        }
                        (None, false) => match &sc.optimizer.init_file {
                            // the scenario's own initial guess (SCONE's init_file), relative to it
                            Some(f) => scenario_seed(&sc, &scenario::rel(&sc.file, f).display().to_string(), &st)?,
                            None => crate::io::par::Seed::declared(&sc.params),
                        },
                    };
                    if embedded {
                        for (k, v) in scenario::embedded_files() {
                            write_atomic(&dir.join("inputs").join(k), v.as_bytes())?;
                        }
                    } else {
                        crate::optim::protocol::copy_inputs(&sc, &dir)?;
                    }
                    (dir, Progress::start(&sc, &st, &seed))
                }
            };
            eprintln!("optimizing {} ({} parameters): {} runs x lambda {} per generation, up to {} generations x {} sets, {} threads; results in {}",
                sc.name, sc.params.len(), st.runs, progress.runs[0].p.lambda, st.max_generations, st.max_sets, st.threads, dir.display());
            let outcome = optimize_into(&sc, &st, &dir, progress)?;
            if let Some(b) = &outcome.best {
                outln!("best J {:.4}: {}", outcome.progress.best_f, crate::optim::protocol::terms_line(&b.terms));
                outln!("best rollout: {} {:.2} s, {:.3} m/s, {} steps", if b.fell { "fell after" } else { "walked" }, b.duration, b.speed, b.steps);
            }
            outln!("{} rollouts in {:.1} s wall ({:.1} rollouts/s, {} threads); {} sets, {} evaluations in total",
                outcome.rollouts, outcome.wall, outcome.rollouts as f64 / outcome.wall.max(1e-9), st.threads, outcome.progress.set, outcome.progress.evaluations);
            outln!("wrote {}", dir.join("best.par").display());
            Ok(())
        }
        Command::Convert { file, out, force } => {
            for p in crate::import::convert::convert(&file, &out, force)? {
                outln!("wrote {}", p.display());
            }
            Ok(())
        }
        Command::Check { scenario } => {
            let sc = scenario::load(&scenario)?;
            let m = &sc.model;
            outln!("scenario: {} ({})", sc.name, sc.file.display());
            outln!("model: {} ({} dof, {} muscles, {} contact spheres)", m.name, m.ndof(), m.muscles.len(), m.spheres.len());
            outln!("controller: {} laws on {} sensor channels, {}, max delay {} s", sc.controller.laws.len(),
                sc.controller.channels.len(), if sc.controller.symmetric { "symmetric" } else { "per-leg parameters" }, sc.controller.max_delay);
            outln!("legs: foot {} and {}, reference {}, leg length {:.4} m", m.bodies[sc.controller.legs[0].foot_body].name,
                m.bodies[sc.controller.legs[1].foot_body].name, m.bodies[sc.controller.legs[0].base_body].name, sc.controller.legs[0].length);
            outln!("simulation: {} s, step {} s, control every {} step(s)", sc.simulation.duration, sc.simulation.step, sc.simulation.control_every);
            let w = sc.params.params.iter().map(|p| p.name.len()).max().unwrap_or(4).max(4);
            outln!("{:<w$}  {:>12} {:>12} {:>12} {:>12}", "name", "mean", "std", "min", "max");
            for p in &sc.params.params {
                outln!("{:<w$}  {:>12.6} {:>12.6} {:>12} {:>12}", p.name, p.mean, p.std, p.min, p.max);
            }
            outln!("parameters: {}", sc.params.len());
            Ok(())
        }
        Command::Evaluate { scenario, par, out, output_interval, force } => {
            let sc = scenario::load(&scenario)?;
            let output_interval = positive_arg(output_interval, "--output-interval")?;
            let x = scenario_values(&sc, &par)?;
            let traj = out.join("trajectory.csv");
            let summ = out.join("summary.yaml");
            for f in [&traj, &summ] {
                if f.exists() && !force {
                    return Err(InputError::new("command line", None, "--out", format!("{} exists; pass --force to replace it", f.display())).into());
                }
            }
            if traj.exists() || summ.exists() {
                eprintln!("replacing existing results in {}", out.display());
            }
            let (s, wall) = evaluate_into(&sc, &x, &out, output_interval, par.as_deref())?;
            match s.fall_time {
                Some(t) => outln!("fell at {t:.3} s{}", if s.diverged { " (simulation diverged)" } else { "" }),
                None => outln!("walked the full {:.3} s", s.duration),
            }
            outln!("distance {:.3} m, speed {:.3} m/s, {} steps; {:.2} s wall (real-time factor {:.0})", s.distance, s.speed, s.steps,
                wall, s.duration / wall.max(1e-9));
            let t = &s.terms;
            outln!("J {:.4} = cot {:.4} + {} x speed {:.4} + {} x injury {:.4} + {} x head {:.4}", t.total, t.cost_of_transport,
                sc.objective.w_speed, t.speed, sc.objective.w_injury, t.ligament_injury, sc.objective.w_head, t.head_acceleration);
            outln!("wrote {} and {}", traj.display(), summ.display());
            Ok(())
        }
        Command::Simulate { model, duration, excitation, excitation_csv, init, lock, step, output_interval, out, force } => {
            let model = model_arg(&model)?;
            let duration = positive_arg(duration, "--duration")?;
            let step = positive_arg(step.unwrap_or(model.step), "--step")?;
            let output_interval = positive_arg(output_interval, "--output-interval")?;
            // Rows must fall on steps: use the largest step <= the requested one that divides
            // the output interval (a 2 ms model step with 1 ms output runs at 1 ms).
            let substeps = (output_interval / step - 1e-9).ceil().max(1.0);
            let effective = output_interval / substeps;
            if (effective - step).abs() > 1e-12 * step {
                eprintln!("note: integration step {step} s reduced to {effective} s so rows fall every {output_interval} s");
            }
            let step = effective;
            check_overwrite(&out, force)?;
            let exc = match (excitation, excitation_csv) {
                (Some(v), _) => {
                    if !(0.0..=1.0).contains(&v) {
                        return Err(InputError::new("command line", None, "--excitation", "must be within [0, 1]").into());
                    }
                    Excitation::Constant(v)
                }
                (None, Some(p)) => Excitation::from_csv(&model, &p)?,
                (None, None) => Excitation::Demo,
            };
            let mut st = match &init {
                Some(p) => simulate::load_init(&model, p)?,
                None => {
                    let mut st = State::new(&model);
                    simulate::place_on_ground(&model, &mut st);
                    st
                }
            };
            for name in &lock {
                let i = model.coordinate_index(name).ok_or_else(|| InputError::new("command line", None, "--lock",
                    format!("unknown coordinate `{name}` in model {}", model.name)))?;
                st.locked[i] = true;
                st.u[i] = 0.0;
            }
            let mut table = simulate::header(&model);
            table.push('\n');
            let t0 = Instant::now();
            let s = simulate::run(&model, &mut st, &exc, &SimOptions { duration, step, output_interval }, Some(&mut table));
            write_atomic(&out, table.as_bytes())?;
            eprintln!("simulated {:.3} s in {} steps of {} s ({:.2} s wall){}; wrote {}", s.simulated_time, s.steps, step,
                t0.elapsed().as_secs_f64(), if s.diverged { "; SIMULATION DIVERGED and was stopped" } else { "" }, out.display());
            Ok(())
        }
        Command::Geometry { model, poses, out, force } => {
            let model = model_arg(&model)?;
            check_overwrite(&out, force)?;
            let t = read_numeric_csv(&poses)?;
            let mut idx = Vec::new();
            for c in &t.columns {
                let i = model.coordinate_index(c).ok_or_else(|| InputError::new(&poses, Some(1), c.clone(),
                    format!("`{c}` is not a coordinate of model {}", model.name)))?;
                idx.push(i);
            }
            let mut header: Vec<String> = t.columns.clone();
            for m in &model.muscles {
                header.push(format!("{}.length", m.name));
                for &j in &m.crossed {
                    header.push(format!("{}.moment_arm.{}", m.name, model.coordinates[j].name));
                }
            }
            let mut text = header.join(",");
            text.push('\n');
            let mut st = State::new(&model);
            for r in &t.rows {
                st.q = model.default_q();
                for (k, &i) in idx.iter().enumerate() {
                    st.q[i] = r[k];
                }
                dynamics::kinematics(&model, &mut st);
                dynamics::muscle_geometry(&model, &mut st);
                let mut first = true;
                for v in r {
                    if !first { text.push(','); }
                    first = false;
                    push_num(&mut text, *v);
                }
                for (mi, m) in model.muscles.iter().enumerate() {
                    text.push(',');
                    push_num(&mut text, st.mtu_length[mi]);
                    for &j in &m.crossed {
                        text.push(',');
                        push_num(&mut text, -st.dl_dq[mi][j]);
                    }
                }
                text.push('\n');
            }
            write_atomic(&out, text.as_bytes())?;
            eprintln!("wrote {} poses to {}", t.rows.len(), out.display());
            Ok(())
        }
        Command::Bench { scenario: Some(path), par, threads, repeats, .. } => {
            // Closed-loop rollouts as the optimizer runs them: a batch of 16 identical
            // rollouts per thread count; rollouts/s is what one generation sees.
            use rayon::prelude::*;
            let sc = scenario::load(&path)?;
            let x = scenario_values(&sc, &par)?;
            let one = rollout::rollout(&sc, &x, None);
            outln!("scenario: {} ({} parameters), rollout {} {:.2} s of {} s, {} integration steps",
                sc.name, sc.params.len(), if one.fell { "falls after" } else { "walks" }, one.duration, sc.simulation.duration, one.integration_steps);
            for &t in &threads {
                let t = t.max(1);
                let pool = rayon::ThreadPoolBuilder::new().num_threads(t).build()?;
                let batch = 16 * t;
                let mut walls = Vec::new();
                for _ in 0..repeats.max(1) {
                    let t0 = Instant::now();
                    let n: u64 = pool.install(|| (0..batch).into_par_iter().map(|_| rollout::rollout(&sc, &x, None).integration_steps).sum());
                    walls.push((t0.elapsed().as_secs_f64(), n));
                }
                walls.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
                let (wall, steps) = walls[walls.len() / 2];
                outln!("threads {t}: {:.1} rollouts/s, {:.3} us/step/thread, real-time factor {:.0} per thread",
                    batch as f64 / wall, wall * t as f64 / steps as f64 * 1e6, one.duration * batch as f64 / wall / t as f64);
            }
            Ok(())
        }
        Command::Bench { model, duration, step, integrator, repeats, .. } => {
            let mut model = model_arg(&model)?;
            if let Some(i) = integrator {
                model.integrator = parse_integrator(&i)?;
            }
            let duration = positive_arg(duration, "--duration")?;
            let step = positive_arg(step.unwrap_or(model.step), "--step")?;
            let exc = Excitation::Demo;
            let fresh = || {
                let mut st = State::new(&model);
                simulate::place_on_ground(&model, &mut st);
                st
            };
            let mut walls = Vec::new();
            let mut last = None;
            for _ in 0..repeats.max(1) {
                let mut st = fresh();
                let t0 = Instant::now();
                let s = simulate::run(&model, &mut st, &exc, &SimOptions { duration, step, output_interval: duration }, None);
                walls.push(t0.elapsed().as_secs_f64());
                last = Some(s);
            }
            walls.sort_by(|a, b| a.partial_cmp(b).unwrap());
            let wall = walls[walls.len() / 2];
            let s = last.unwrap();
            // Integration error: the same start and excitation at step/10, compared every 10 ms
            // over the first second (before the open-loop model has fallen).
            let window = duration.min(1.0);
            let trace = |h: f64| -> Vec<(State, f64)> {
                let mut st = fresh();
                let mut out = Vec::new();
                let n = (window / h).round() as usize;
                let every = ((0.01 / h).round() as usize).max(1);
                let mut exc_buf = vec![0.0; model.muscles.len()];
                for k in 0..=n {
                    if k % every == 0 {
                        dynamics::evaluate(&model, &mut st, 0.0, false);
                        let g = st.grf[0].y + st.grf[1].y;
                        out.push((st.clone(), g));
                    }
                    if k == n { break; }
                    exc.eval(&model, st.time, &mut exc_buf);
                    st.excitation.copy_from_slice(&exc_buf);
                    dynamics::step(&model, &mut st, h);
                }
                out
            };
            let coarse = trace(step);
            let fine = trace(step / 10.0);
            let (mut ang, mut lin, mut grf) = (0.0f64, 0.0f64, 0.0f64);
            for ((a, ga), (b, gb)) in coarse.iter().zip(fine.iter()) {
                for (i, c) in model.coordinates.iter().enumerate() {
                    let d = (a.q[i] - b.q[i]).abs();
                    if c.rotational { ang = ang.max(d.to_degrees()) } else { lin = lin.max(d * 1000.0) }
                }
                grf = grf.max((ga - gb).abs() / (model.total_mass * -model.gravity.y) * 100.0);
            }
            outln!("model: {} ({} dof, {} muscles, {} contact spheres, {} ligaments)", model.name, model.ndof(),
                model.muscles.len(), model.spheres.len(), model.ligaments.len());
            outln!("integrator: {:?}, step: {} s", model.integrator, step);
            outln!("simulated: {:.3} s in {} steps{} (median of {} runs)", s.simulated_time, s.steps,
                if s.diverged { " (diverged)" } else { "" }, walls.len());
            outln!("wall: {:.4} s, {:.3} us/step", wall, wall / s.steps.max(1) as f64 * 1e6);
            outln!("error_vs_step/10 over first {window} s: max joint angle {ang:.3} deg, max pelvis translation {lin:.3} mm, max vertical GRF {grf:.2} %BW");
            outln!("rollouts_per_second ({duration} s rollout, 1 thread): {:.2}", 1.0 / wall);
            outln!("real_time_factor: {:.1}", s.simulated_time / wall);
            Ok(())
        }
    }
}
