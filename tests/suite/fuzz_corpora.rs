//! The fuzz targets' committed corpora (fuzz/corpus/<target>/) and the inputs the fuzzers
//! found (tests/data/fuzz/<target>/), replayed on stable Rust through the same entry points
//! the targets call (gaitsim::fuzz, docs/fuzzing.md): a reader that panics on any of them,
//! or lets a non-finite state through, fails here without nightly.

use std::path::{Path, PathBuf};

fn inputs(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir).map(|d| d.flatten().map(|e| e.path()).filter(|p| p.is_file()).collect())
        .unwrap_or_default();
    v.sort();
    v
}

/// Every input of every target through its entry point; the failures are named by file.
fn replay(folder: &str) -> usize {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut failed = Vec::new();
    let mut count = 0;
    for t in gaitsim::fuzz::TARGETS {
        for f in inputs(&root.join(folder).join(t)) {
            let data = std::fs::read(&f).unwrap();
            count += 1;
            let r = std::panic::catch_unwind(|| gaitsim::fuzz::run(t, root, &data).expect("a known target"));
            if let Err(p) = r {
                let msg = p.downcast_ref::<String>().cloned().or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()));
                failed.push(format!("{}: {}", f.display(), msg.unwrap_or_default()));
            }
        }
    }
    assert!(failed.is_empty(), "fuzz inputs that fail:\n{}", failed.join("\n"));
    count
}

#[test]
fn committed_corpora_pass() {
    let n = replay("fuzz/corpus");
    // every target has a committed corpus (fuzz/run.sh writes it)
    for t in gaitsim::fuzz::TARGETS {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus").join(t);
        assert!(!inputs(&dir).is_empty(), "fuzz/corpus/{t} is empty");
    }
    assert!(n >= gaitsim::fuzz::TARGETS.len());
}

#[test]
fn fuzzer_findings_stay_fixed() {
    replay("tests/data/fuzz");
}

/// The entry points do refuse: a corrupted file of each kind is an error, not accepted.
#[test]
fn entry_points_refuse_garbage() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for t in gaitsim::fuzz::TARGETS.iter().filter(|t| **t != "first_step") {
        let out = gaitsim::fuzz::run(t, root, b"\x00garbage: [\n<").unwrap();
        assert!(matches!(out, gaitsim::fuzz::Outcome::Refused(_)), "{t} accepted garbage: {out:?}");
    }
    assert!(gaitsim::fuzz::run("no_such_target", root, b"").is_none());
}

/// The published files the seeds start from are accepted and step (a target that refused
/// its own seeds would fuzz nothing but the error paths).
#[test]
fn entry_points_accept_the_repository_files() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let read = |p: &str| std::fs::read(root.join(p)).unwrap();
    let accepted = |t: &str, p: &str| {
        let out = gaitsim::fuzz::run(t, root, &read(p)).unwrap();
        assert!(matches!(out, gaitsim::fuzz::Outcome::Accepted { .. }), "{t} refused {p}: {out:?}");
    };
    accepted("scone", "scenarios/ong2019/published/Unimpaired_model.scone");
    accepted("osim", "scenarios/ong2019/published/import/models/gait9dof18musc_Thelen_20170320.osim");
    accepted("scenario_yaml", "scenarios/ong2019/healthy_self_selected.yaml");
    accepted("model_yaml", "models/ong2019.yaml");
    accepted("par", "scenarios/ong2019/init/healthy.par");
    accepted("sto", "scenarios/ong2019/published/import/initializations/f0918_init_walk_20170205.sto");
    let csv = b"time,vasti_r,vasti_l,glut_max_r,glut_max_l\n0,0.3,0.3,0.2,0.2\n1,0.3,0.3,0.2,0.2\n";
    let out = gaitsim::fuzz::run("excitation", root, csv).unwrap();
    assert!(matches!(out, gaitsim::fuzz::Outcome::Accepted { .. }), "excitation: {out:?}");
    let ok = gaitsim::fuzz::run("first_step", root, &[7u8; 300]).unwrap();
    assert!(matches!(ok, gaitsim::fuzz::Outcome::Accepted { .. }), "first_step: {ok:?}");
}

/// The checkpoint target's seed (tests/data/fuzz/checkpoint/example.yaml) is what
/// `gaitsim::fuzz::example_checkpoint` writes, and the target accepts it. After a change of
/// the checkpoint format, write it again with GAITSIM_WRITE_FUZZ_SEED=1. (example.txt, the
/// same checkpoint in the checkpoint.txt format of earlier builds, seeds that reader.)
#[test]
fn the_checkpoint_seed_is_the_example_and_is_accepted() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let path = root.join("tests/data/fuzz/checkpoint/example.yaml");
    let text = gaitsim::fuzz::example_checkpoint();
    if std::env::var_os("GAITSIM_WRITE_FUZZ_SEED").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &text).unwrap();
    }
    assert_eq!(std::fs::read_to_string(&path).unwrap(), text, "the seed differs from example_checkpoint()");
    for seed in [text.into_bytes(), std::fs::read(root.join("tests/data/fuzz/checkpoint/example.txt")).unwrap()] {
        let out = gaitsim::fuzz::run("checkpoint", root, &seed).unwrap();
        assert!(matches!(out, gaitsim::fuzz::Outcome::Accepted { .. }), "{out:?}");
    }
}
