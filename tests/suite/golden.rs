//! Behaviour is pinned: the same seed gives a bit-identical best.par and history.csv to the
//! recorded ones, for the smoke scenario and for two generations of the built-in scenario
//! (the README's main job, shortened). A refactoring must keep them; a deliberate change of
//! the physics, controller, objective or optimizer regenerates them, and says so in its commit:
//!
//!     gaitsim optimize scenarios/smoke.yaml --quiet --out DIR1
//!     gaitsim optimize --runs 2 --max-generations 2 --max-sets 1 --quiet --out DIR2
//!     cp DIR1/{best.par,history.csv} tests/data/golden/smoke/
//!     cp DIR2/{best.par,history.csv} tests/data/golden/healthy_2gen/
//!     gaitsim evaluate scenarios/smoke.yaml --par tests/data/golden/smoke/best.par --output-interval 0.1 --out DIR3
//!     cp DIR3/trajectory.csv tests/data/golden/smoke_evaluate/
//!     gaitsim evaluate scenarios/ong2019/published/Unimpaired_model.scone \
//!         --par scenarios/ong2019/published/import/initializations/SpecifiedSpeed-125.par --output-interval 0.1 --out DIR4
//!     cp DIR4/trajectory.csv tests/data/golden/published_evaluate/
//!     awk '/^objective:/{on=1; print; next} on && /^[ -]/{print; next} {on=0}' DIR4/summary.yaml \
//!         > tests/data/golden/published_evaluate/objective.yaml
//!
//! and then updates `gaitsim::results::BEHAVIOUR` to the digest the last test here prints.
//! The evaluation's trajectory also pins what the optimizations do not see: every output
//! column and its formatting, which analyses read from cached evaluations.

use crate::common::Scratch;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn optimize(args: &[&str], tag: &str) -> Scratch {
    let out = Scratch::new(&format!("golden-{tag}"));
    let o = Command::new(env!("CARGO_BIN_EXE_gaitsim")).current_dir(root()).args(args)
        .args(["--quiet", "--threads", "2", "--out"]).arg(out.path()).output().expect("binary runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

/// `files` of `got` byte for byte those of tests/data/golden/`want`, or the first line that differs.
fn same_files(got: &Path, want: &str, files: &[&str]) {
    for f in files {
        let a = std::fs::read_to_string(got.join(f)).unwrap();
        let b = std::fs::read_to_string(root().join("tests/data/golden").join(want).join(f)).unwrap();
        if a != b {
            let line = a.lines().zip(b.lines()).position(|(x, y)| x != y).unwrap_or(a.lines().count().min(b.lines().count()));
            panic!("{want}/{f} differs from the recorded run at line {}:\n got  {:?}\n want {:?}", line + 1,
                a.lines().nth(line), b.lines().nth(line));
        }
    }
}

#[test]
fn smoke_optimization_is_bit_identical_to_the_recorded_run() {
    let out = optimize(&["optimize", "scenarios/smoke.yaml"], "smoke");
    same_files(out.path(), "smoke", &["best.par", "history.csv"]);
}

#[test]
fn main_job_generations_are_bit_identical_to_the_recorded_run() {
    let out = optimize(&["optimize", "--runs", "2", "--max-generations", "2", "--max-sets", "1"], "main");
    same_files(out.path(), "healthy_2gen", &["best.par", "history.csv"]);
}

#[test]
fn smoke_evaluation_is_bit_identical_to_the_recorded_trajectory() {
    let out = Scratch::new("golden-evaluate");
    let o = Command::new(env!("CARGO_BIN_EXE_gaitsim")).current_dir(root())
        .args(["evaluate", "scenarios/smoke.yaml", "--par", "tests/data/golden/smoke/best.par", "--output-interval", "0.1", "--out"])
        .arg(out.join("evaluation")).output().expect("binary runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    same_files(&out.join("evaluation"), "smoke_evaluate", &["trajectory.csv"]);
}

/// The published .scone file's solution under Simbody's SemiExplicitEuler2 at the file's
/// accuracy 1e-3 (src/engine/semi_explicit_euler2.rs): the replay SCONE shows, falling at 1.343 s.
#[test]
fn published_scone_evaluation_is_bit_identical_to_the_recorded_trajectory() {
    let out = Scratch::new("golden-published");
    let o = Command::new(env!("CARGO_BIN_EXE_gaitsim")).current_dir(root())
        .args(["evaluate", "scenarios/ong2019/published/Unimpaired_model.scone", "--par",
            "scenarios/ong2019/published/import/initializations/SpecifiedSpeed-125.par", "--output-interval", "0.1", "--out"])
        .arg(out.join("evaluation")).output().expect("binary runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    same_files(&out.join("evaluation"), "published_evaluate", &["trajectory.csv"]);
    // and its objective, SCONE's measures by name (summary.yaml's `objective:` block)
    let summary = std::fs::read_to_string(out.join("evaluation/summary.yaml")).unwrap();
    let block: String = summary.lines().skip_while(|l| !l.starts_with("objective:")).enumerate()
        .take_while(|(i, l)| *i == 0 || l.starts_with(' ') || l.starts_with('-')).map(|(_, l)| format!("{l}\n")).collect();
    std::fs::write(out.join("objective.yaml"), block).unwrap();
    same_files(out.path(), "published_evaluate", &["objective.yaml"]);
}

/// The build's behaviour mark, which keys cached evaluations, is the digest of the recorded
/// runs: regenerating them (a change of results) fails this until the mark follows, so no
/// evaluation cached by an earlier build is reused.
#[test]
fn the_behaviour_mark_is_the_digest_of_the_recorded_runs() {
    let files: Vec<Vec<u8>> = ["healthy_2gen/best.par", "healthy_2gen/history.csv", "smoke/best.par", "smoke/history.csv",
        "smoke_evaluate/trajectory.csv", "published_evaluate/trajectory.csv",
        "published_evaluate/objective.yaml"].iter()
        .map(|f| std::fs::read(root().join("tests/data/golden").join(f)).unwrap()).collect();
    let digest = gaitsim::results::behaviour_digest(&files);
    assert_eq!(gaitsim::results::BEHAVIOUR, digest,
        "the recorded runs changed: set gaitsim::results::BEHAVIOUR (src/results/mod.rs) to \"{digest}\"");
}
