//! `optimizer:`: CMA-ES and protocol settings. Each setting is declared once, in the
//! `optimizer_settings!` list below (key, type, limits, default, doc, and the field of
//! `Settings` that records it), as SCONE's `INIT_PAR_MEMBER` and pycma's options table do.
//! That one declaration makes:
//! - `OptimizerBlock`, the scenario's block (a sweep's `optimize:` too), checked when the
//!   scenario loads with the line of every key kept for later refusals;
//! - `OptimizerSpec`, the settings one source gives (file, sweep, command line);
//! - `OptimizerFlags`, the command-line flags (`--max-generations`), with the same limits;
//! - `Settings::resolve` (flags over the file over the defaults) and `Settings::changed`,
//!   the check that a resumed optimization keeps its recorded settings;
//! - `reference_table`, the table of docs/optimization.md (a test keeps it current).
//!
//! Adding a setting: one entry in the list and its field in `Settings`, the layout of the
//! settings.yaml every result folder records (a test checks that each field has its entry).

use crate::error::InputError;
use crate::io::par::{InitMean, InitStd, RestartStd, SeedOptions};
use serde::Deserialize;
use serde_saphyr::Spanned;

/// Limits on the protocol's sizes: far above the paper's protocol (10 runs, lambda 16,
/// 1500 generations, a few sets), low enough that a typo is refused rather than allocated.
pub const MAX_RUNS: usize = 1000;
/// Most candidates per generation (lambda) and parents (mu).
pub const MAX_LAMBDA: usize = 10_000;
pub(crate) const MAX_GENERATIONS: usize = 10_000_000;
pub(crate) const MAX_SETS: usize = 10_000;

/// How a setting's value is bounded; one check serves the file's key and the flag.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Limit {
    /// A whole number within [lo, hi].
    Count(usize, usize),
    /// A number within [0, 1).
    Fraction,
    /// A finite number above 0.
    Positive,
    /// A finite number.
    Finite,
    /// Any value of the type (seeds, switches, choices).
    Any,
}

impl Limit {
    /// The limit as the reference table states it.
    fn describe(self) -> String {
        match self {
            Limit::Count(lo, hi) => format!("{lo} to {hi}"),
            Limit::Fraction => "[0, 1)".into(),
            Limit::Positive => "> 0".into(),
            Limit::Finite => "finite".into(),
            Limit::Any => "any".into(),
        }
    }
}

/// A setting's value type: how a flag's text reads as one, how its limit is checked and how
/// it is shown (the resume check compares shown values, as settings.yaml records them).
pub(crate) trait SettingValue: Sized + Copy + PartialEq + Send + Sync + 'static {
    /// The value if within `limit`, else why not ("must be within [1, 1000], not 0").
    fn check(self, limit: Limit) -> Result<Self, String>;
    /// A flag's text as a value, before its limit is checked.
    fn parse(s: &str) -> Result<Self, String>;
    fn show(&self) -> String;
    /// The values a choice takes, for the reference table (None: not a choice).
    fn choices() -> Option<String> {
        None
    }
    /// The flag's value parser: read, then checked against `limit`, so clap refuses a bad
    /// value naming the flag before the command runs.
    fn flag_parser(limit: Limit) -> clap::builder::ValueParser {
        clap::builder::ValueParser::new(move |s: &str| Self::parse(s).and_then(|v| v.check(limit)))
    }
}

impl SettingValue for usize {
    fn check(self, limit: Limit) -> Result<usize, String> {
        match limit {
            Limit::Count(lo, hi) if self < lo || self > hi => Err(format!("must be within [{lo}, {hi}], not {self}")),
            _ => Ok(self),
        }
    }
    fn parse(s: &str) -> Result<usize, String> {
        s.trim().parse().map_err(|_| format!("`{s}` is not a whole number"))
    }
    fn show(&self) -> String {
        self.to_string()
    }
}

impl SettingValue for f64 {
    fn check(self, limit: Limit) -> Result<f64, String> {
        let (ok, what) = match limit {
            Limit::Fraction => ((0.0..1.0).contains(&self), "within [0, 1)"),
            Limit::Positive => (self.is_finite() && self > 0.0, "a positive number"),
            Limit::Finite => (self.is_finite(), "finite"),
            Limit::Count(..) | Limit::Any => (!self.is_nan(), "a number"),
        };
        if ok { Ok(self) } else { Err(format!("must be {what}, not {self}")) }
    }
    fn parse(s: &str) -> Result<f64, String> {
        s.trim().parse().map_err(|_| format!("`{s}` is not a number"))
    }
    fn show(&self) -> String {
        self.to_string()
    }
}

/// A setting that takes any value of its type (a seed, a switch).
macro_rules! unbounded_setting {
    ($t:ty, $what:literal, $choices:expr) => {
        impl SettingValue for $t {
            fn check(self, _: Limit) -> Result<$t, String> {
                Ok(self)
            }
            fn parse(s: &str) -> Result<$t, String> {
                s.trim().parse().map_err(|_| format!(concat!("`{}` is not ", $what), s))
            }
            fn show(&self) -> String {
                self.to_string()
            }
            fn choices() -> Option<String> {
                $choices
            }
        }
    };
}
unbounded_setting!(u64, "a whole number", None);
unbounded_setting!(bool, "true or false", Some("true, false".into()));

/// A choice among named values: written as in settings.yaml (`file`, `scenario`), and a flag
/// whose help lists them.
macro_rules! choice_setting {
    ($($t:ty),+) => {$(
        impl SettingValue for $t {
            fn check(self, _: Limit) -> Result<$t, String> {
                Ok(self)
            }
            fn parse(s: &str) -> Result<$t, String> {
                <$t as clap::ValueEnum>::from_str(s.trim(), false)
            }
            fn show(&self) -> String {
                clap::ValueEnum::to_possible_value(self).map(|p| p.get_name().to_string()).unwrap_or_default()
            }
            fn choices() -> Option<String> {
                let names: Vec<String> = <$t as clap::ValueEnum>::value_variants().iter().map(|v| v.show()).collect();
                Some(names.join(", "))
            }
            fn flag_parser(_: Limit) -> clap::builder::ValueParser {
                clap::builder::EnumValueParser::<$t>::new().into()
            }
        }
    )+};
}
choice_setting!(InitStd, InitMean, RestartStd);

/// A recorded setting as the resume check shows it: a value, or `default` for a setting
/// recorded as unset (lambda and mu, whose defaults depend on the parameter count).
pub(crate) trait Recorded {
    fn shown(&self) -> String;
}

impl<T: SettingValue> Recorded for T {
    fn shown(&self) -> String {
        self.show()
    }
}

impl<T: SettingValue> Recorded for Option<T> {
    fn shown(&self) -> String {
        self.as_ref().map(|v| v.show()).unwrap_or_else(|| "default".into())
    }
}

/// One row of the reference table.
#[derive(Debug, Clone)]
pub(crate) struct Setting {
    pub(crate) key: &'static str,
    pub(crate) doc: String,
    pub(crate) limit: Limit,
    /// The values a choice takes (None: not a choice; `limit` bounds it).
    pub(crate) choices: Option<String>,
    /// None: decided from the problem (lambda and mu, CMA-ES tutorial Table 1).
    pub(crate) default: Option<String>,
}

/// Protocol settings as an optimization runs them and its folder records them
/// (settings.yaml, read back by `--resume`; the layout of the committed result folders).
/// Every serialised field is set by `resolve` from its declaration below; threads, quiet and
/// stop_after do not change results and are not recorded.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Settings {
    /// Parallel CMA-ES runs per set (Ong 2019: 10).
    pub runs: usize,
    /// Most generations per set.
    pub max_generations: usize,
    /// Most sets.
    pub max_sets: usize,
    /// Least fractional improvement of a set's best over the previous set's for another set to
    /// start (Ong 2019: 0.05).
    pub min_improvement: f64,
    /// Candidates per generation; None: CMA-ES tutorial Table 1, 4 + floor(3 ln n).
    pub lambda: Option<usize>,
    /// Parents per generation; None: floor(lambda / 2).
    pub mu: Option<usize>,
    /// Random seed of the optimization; each run of each set draws its own stream from it.
    pub seed: u64,
    /// Worker threads evaluating rollouts (not recorded: results do not depend on it).
    #[serde(skip)]
    pub threads: usize,
    /// No progress output (not recorded).
    #[serde(skip)]
    pub quiet: bool,
    /// Return after this many generations in this call, as if the process were stopped
    /// right after a checkpoint (tests of resuming use it).
    #[serde(skip)]
    pub stop_after: Option<u64>,
    /// How a run seeded from a `.par` takes its mean and width.
    pub seeding: SeedOptions,
    /// Width of the second and later sets.
    pub restart_std: RestartStd,
    /// Active CMA-ES (docs/optimization.md).
    pub active_cma: bool,
}

/// A protocol setting that cannot be used: its key, whether the overriding settings (command
/// line, sweep file) or the scenario's `optimizer:` block set it, and why.
#[derive(Debug, Clone)]
pub struct SettingsError {
    pub(crate) key: &'static str,
    pub(crate) overridden: bool,
    pub(crate) message: String,
}

/// A declared default: `none` leaves the recorded field unset.
macro_rules! declared_default {
    ($given:expr, none) => { $given };
    ($given:expr, ($default:expr)) => { $given.unwrap_or($default) };
}

macro_rules! declared_default_text {
    ($ty:ty, none) => { None };
    ($ty:ty, ($default:expr)) => { Some(<$ty as SettingValue>::show(&$default)) };
}

/// The settings, each once: doc, `key: type, limit, default (value) | none, => field of Settings`.
macro_rules! optimizer_settings {
    ($( $(#[doc = $doc:literal])+ $key:ident: $ty:ty, $limit:expr, default $default:tt => $($at:ident).+; )+) => {
        /// The block as written, with the line of every key.
        #[derive(Debug, Deserialize, Default)]
        #[serde(deny_unknown_fields)]
        pub struct OptimizerBlock {
            $( $(#[doc = $doc])+ pub $key: Option<Spanned<$ty>>, )+
            /// Initial guess (.par, relative to the scenario file) when no `--init` is given
            /// (SCONE's init_file with use_init_file).
            pub(crate) init_file: Option<Spanned<String>>,
        }

        /// CMA-ES and protocol settings as one source gives them (the scenario's block, a
        /// sweep's `optimize:`, the command line); unset keys are None.
        #[derive(Debug, Default, Clone)]
        pub struct OptimizerSpec {
            $( $(#[doc = $doc])+ pub $key: Option<$ty>, )+
            /// Initial guess (.par, relative to the scenario file) when no `--init` is given.
            pub(crate) init_file: Option<String>,
            /// Where the block was written: file, and the line of each key given.
            pub(crate) origin: Option<(String, Vec<(&'static str, u64)>)>,
        }

        /// The command-line flags, one per setting (`--max-generations`); a flag wins over
        /// the scenario's key.
        #[derive(Debug, Default, Clone, clap::Args)]
        pub struct OptimizerFlags {
            $( $(#[doc = $doc])+ #[arg(long, value_parser = <$ty as SettingValue>::flag_parser($limit))] pub $key: Option<$ty>, )+
        }

        impl OptimizerFlags {
            /// The flags as overriding settings.
            pub(crate) fn spec(&self) -> OptimizerSpec {
                OptimizerSpec { $( $key: self.$key, )+ ..Default::default() }
            }
        }

        impl OptimizerBlock {
            /// Each key checked against its limit, the line of each key kept.
            fn checked(self, file: &str) -> Result<OptimizerSpec, InputError> {
                let mut spec = OptimizerSpec::default();
                let mut lines = Vec::new();
                $( if let Some(v) = self.$key {
                    let line = v.referenced.line();
                    lines.push((stringify!($key), line));
                    spec.$key = Some(v.value.check($limit)
                        .map_err(|m| InputError::new(file, Some(line), concat!("optimizer.", stringify!($key)), m))?);
                } )+
                if let Some(f) = self.init_file {
                    lines.push(("init_file", f.referenced.line()));
                    spec.init_file = Some(f.value);
                }
                spec.origin = Some((file.to_string(), lines));
                Ok(spec)
            }
        }

        impl Settings {
            /// Each setting from `over`, else `base`, else its declared default, checked
            /// against its limit (the refusal says whether `over` set it).
            fn declared(over: &OptimizerSpec, base: &OptimizerSpec, threads: usize, quiet: bool) -> Result<Settings, SettingsError> {
                // every recorded field is assigned below; these are only placeholders
                let mut st = Settings { runs: 0, max_generations: 0, max_sets: 0, min_improvement: 0.0, lambda: None, mu: None, seed: 0,
                    threads, quiet, stop_after: None, seeding: SeedOptions::default(), restart_std: RestartStd::Previous, active_cma: false };
                $( {
                    let given = over.$key.or(base.$key);
                    if let Some(v) = given {
                        v.check($limit).map_err(|message| SettingsError { key: stringify!($key), overridden: over.$key.is_some(), message })?;
                    }
                    st.$($at).+ = declared_default!(given, $default);
                } )+
                Ok(st)
            }

            /// The first setting `over` gives that differs from this record: key, given
            /// value, recorded value.
            pub(crate) fn changed(&self, over: &OptimizerSpec) -> Option<(&'static str, String, String)> {
                $( if let Some(g) = over.$key {
                    let (given, recorded) = (g.show(), Recorded::shown(&self.$($at).+));
                    if given != recorded {
                        return Some((stringify!($key), given, recorded));
                    }
                } )+
                None
            }

            /// The recorded field each declared setting sets (`seeding.std`), in declaration order.
            #[cfg(test)]
            pub(crate) fn declared_fields() -> Vec<(&'static str, String)> {
                vec![ $( (stringify!($key), stringify!($($at).+).replace(' ', "")), )+ ]
            }
        }

        /// Every setting: key, doc, limit, default, in declaration order.
        pub(crate) fn settings() -> Vec<Setting> {
            vec![ $( Setting {
                key: stringify!($key),
                doc: [$($doc),+].iter().map(|l| l.trim()).collect::<Vec<_>>().join(" "),
                limit: $limit,
                choices: <$ty as SettingValue>::choices(),
                default: declared_default_text!($ty, $default),
            }, )+ ]
        }
    };
}

optimizer_settings! {
    /// Parallel optimizations per set.
    runs: usize, Limit::Count(1, MAX_RUNS), default (4) => runs;
    /// Generations per set.
    max_generations: usize, Limit::Count(1, MAX_GENERATIONS), default (200) => max_generations;
    /// Maximum number of sets.
    max_sets: usize, Limit::Count(1, MAX_SETS), default (3) => max_sets;
    /// A set must improve the previous set's best by more than this fraction for another
    /// set to start (Ong et al.'s 5 %).
    min_improvement: f64, Limit::Fraction, default (0.05) => min_improvement;
    /// Candidates per generation (default: CMA-ES tutorial Table 1, 4 + floor(3 ln n)).
    lambda: usize, Limit::Count(2, MAX_LAMBDA), default none => lambda;
    /// Parents per generation (default: floor(lambda / 2)).
    mu: usize, Limit::Count(1, MAX_LAMBDA), default none => mu;
    /// Random seed; each run of each set draws from its own stream of it.
    seed: u64, Limit::Any, default (1) => seed;
    /// Initial mean of a seeded run: the .par's `mean` column (as SCONE) or `best`
    /// (SCONE's use_init_file_best_as_mean).
    init_mean: InitMean, Limit::Any, default (InitMean::Mean) => seeding.mean;
    /// Initial width of a seeded run: `file` (the .par's std column, SCONE's
    /// use_init_file_std) or `scenario` (the declared std).
    init_std: InitStd, Limit::Any, default (InitStd::File) => seeding.std;
    /// A seeded run's width: file std x init_std_factor + init_std_offset (SCONE's
    /// init_file_std_factor).
    init_std_factor: f64, Limit::Positive, default (1.0) => seeding.std_factor;
    /// See init_std_factor (SCONE's init_file_std_offset).
    init_std_offset: f64, Limit::Finite, default (0.0) => seeding.std_offset;
    /// Width of the second and later sets, which restart from the previous set's best:
    /// `scenario` (the declared std) or `previous` (the std the previous set's best run ended
    /// with, as a SCONE run seeded from that set's .par would start; measured in
    /// docs/optimization.md).
    restart_std: RestartStd, Limit::Any, default (RestartStd::Previous) => restart_std;
    /// Active CMA-ES: negative recombination weights for the covariance update (measured in
    /// docs/optimization.md).
    active_cma: bool, Limit::Any, default (false) => active_cma;
}

impl OptimizerSpec {
    /// The file and line that set `key`, for a refusal that depends on other settings
    /// (None: the block was not read from a file).
    pub(crate) fn blame(&self, key: &str) -> Option<(&str, Option<u64>)> {
        let (f, lines) = self.origin.as_ref()?;
        Some((f.as_str(), lines.iter().find(|(k, _)| *k == key).map(|(_, l)| *l)))
    }
}

impl OptimizerBlock {
    /// Check every key and return the plain settings; `file` names the block's file.
    pub(crate) fn validate(self, file: &str) -> Result<OptimizerSpec, InputError> {
        let spec = self.checked(file)?;
        if let (Some(l), Some(m), Some((_, Some(line)))) = (spec.lambda, spec.mu, spec.blame("mu"))
            && m > l {
                return Err(InputError::new(file, Some(line), "optimizer.mu", format!("mu ({m}) must not exceed lambda ({l})")));
            }
        Ok(spec)
    }
}

impl Settings {
    /// `over` (command line, sweep file) wins over `base` (the scenario's `optimizer:`
    /// block), then the declared defaults. Refuses mu > lambda. A refusal names the key
    /// (`mu`, `init_std_factor`) and whether `over` set it, so the caller can blame the flag
    /// or the file.
    pub fn resolve(over: &OptimizerSpec, base: &OptimizerSpec, threads: usize, quiet: bool) -> Result<Settings, SettingsError> {
        let st = Settings::declared(over, base, threads, quiet)?;
        match (st.lambda, st.mu) {
            (Some(l), Some(m)) if m > l => Err(SettingsError { key: "mu", overridden: over.mu.is_some() || over.lambda.is_some(),
                message: format!("mu ({m}) must not exceed lambda ({l})") }),
            _ => Ok(st),
        }
    }
}

/// The settings as docs/optimization.md tabulates them (markdown rows with their header).
pub fn reference_table() -> String {
    let mut t = String::from("| key | command line | limits | default | what |\n|---|---|---|---|---|\n");
    for s in settings() {
        let default = s.default.unwrap_or_else(|| "Table 1".into());
        t += &format!("| `{}` | `--{}` | {} | {} | {} |\n", s.key, s.key.replace('_', "-"),
            s.choices.unwrap_or_else(|| s.limit.describe()), default, s.doc);
    }
    t
}

#[cfg(test)]
mod tests {
    use super::{settings, Limit, OptimizerBlock, OptimizerFlags, OptimizerSpec, Settings};
    use clap::{Args, Command};

    /// The leaf keys of a serialised value (`seeding.std`), from its YAML text.
    fn leaf_keys(yaml: &str) -> Vec<String> {
        let mut keys = Vec::new();
        let mut parent = String::new();
        for line in yaml.lines() {
            let (indent, body) = (line.len() - line.trim_start().len(), line.trim());
            let Some((k, v)) = body.split_once(':') else { continue };
            if indent == 0 {
                parent.clear();
            }
            if v.trim().is_empty() {
                parent = k.to_string();
            } else if indent == 0 {
                keys.push(k.to_string());
            } else {
                keys.push(format!("{parent}.{k}"));
            }
        }
        keys
    }

    #[test]
    fn every_recorded_setting_has_its_declaration() {
        let st = Settings::resolve(&OptimizerSpec::default(), &OptimizerSpec { lambda: Some(8), mu: Some(4), ..Default::default() }, 1, true).unwrap();
        let mut recorded = leaf_keys(&serde_saphyr::to_string(&st).unwrap());
        let mut declared: Vec<String> = Settings::declared_fields().into_iter().map(|(_, at)| at).collect();
        recorded.sort();
        declared.sort();
        assert_eq!(recorded, declared, "a field of settings.yaml without an entry in optimizer_settings!, or the reverse");
    }

    /// A value outside each setting's limit, as a flag's text (None: any value is allowed).
    fn outside(limit: Limit) -> Option<String> {
        match limit {
            Limit::Count(lo, hi) => Some(if lo > 0 { (lo - 1).to_string() } else { (hi + 1).to_string() }),
            Limit::Fraction => Some("1".into()),
            Limit::Positive => Some("0".into()),
            Limit::Finite => Some("inf".into()),
            Limit::Any => None,
        }
    }

    #[test]
    fn a_flag_and_a_scenario_key_refuse_the_same_values_alike() {
        let cmd = OptimizerFlags::augment_args(Command::new("optimize"));
        let mut checked = 0;
        for s in settings() {
            let Some(bad) = outside(s.limit) else { continue };
            let flag = format!("--{}", s.key.replace('_', "-"));
            let e = cmd.clone().try_get_matches_from(["optimize", flag.as_str(), bad.as_str()]).expect_err(&flag).to_string();
            let yaml = format!("{}: {}\n", s.key, if bad == "inf" { ".inf" } else { &bad });
            let block: OptimizerBlock = serde_saphyr::from_str(&yaml).unwrap();
            let f = block.validate("scenario.yaml").expect_err(s.key);
            assert_eq!((f.line, f.field.as_str()), (Some(1), format!("optimizer.{}", s.key).as_str()));
            assert!(e.contains(&flag) && e.contains(&f.message), "{flag}: the flag says {e:?}, the file {:?}", f.message);
            checked += 1;
        }
        assert!(checked >= 7, "only {checked} bounded settings");
    }

    #[test]
    fn flags_reach_the_settings_and_win_over_the_file() {
        let cmd = OptimizerFlags::augment_args(Command::new("optimize"));
        let m = cmd.try_get_matches_from(["optimize", "--runs", "3", "--init-std", "scenario", "--active-cma", "true", "--min-improvement", "0.1"]).unwrap();
        let flags = <OptimizerFlags as clap::FromArgMatches>::from_arg_matches(&m).unwrap();
        let file = OptimizerSpec { runs: Some(7), max_sets: Some(5), ..Default::default() };
        let st = Settings::resolve(&flags.spec(), &file, 1, true).unwrap();
        assert_eq!((st.runs, st.max_sets, st.seeding.std, st.active_cma, st.min_improvement), (3, 5, crate::io::par::InitStd::Scenario, true, 0.1));
        assert_eq!(st.changed(&flags.spec()), None);
        let other = OptimizerSpec { init_std: Some(crate::io::par::InitStd::File), ..Default::default() };
        assert_eq!(st.changed(&other), Some(("init_std", "file".into(), "scenario".into())));
    }
}
