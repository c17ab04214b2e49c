//! Every summary.yaml committed under results/ (some written before units were recorded)
//! reads as a `Summary`, with its scenario and a finite J.

#[test]
fn committed_summaries_read() {
    let mut stack = vec![std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/results"))];
    let mut n = 0;
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("results/ reads").flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.file_name().is_some_and(|f| f == "summary.yaml") {
                let s = gaitsim::results::Summary::read(&p).unwrap_or_else(|e| panic!("{e}"));
                assert!(!s.scenario.is_empty() && s.objective.total.is_finite(), "{}", p.display());
                n += 1;
            }
        }
    }
    assert!(n > 0, "no summary.yaml under results/");
}

/// Files named `name` under results/.
fn committed(name: &str) -> Vec<std::path::PathBuf> {
    let mut stack = vec![std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/results"))];
    let mut found = Vec::new();
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("results/ reads").flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.file_name().is_some_and(|f| f == name) {
                found.push(p);
            }
        }
    }
    found
}

/// A summary writes (an error, not a comment in the file, when it cannot) and reads back
/// to the same text.
#[test]
fn summaries_write_and_read_back() {
    let p = committed("summary.yaml").into_iter().next().expect("a committed summary.yaml");
    let text = gaitsim::results::Summary::read(&p).unwrap().to_yaml().expect("a summary serialises");
    assert!(!text.starts_with('#'), "{text}");
    let dir = crate::common::Scratch::new("summary-round-trip");
    std::fs::write(dir.join("summary.yaml"), &text).unwrap();
    assert_eq!(gaitsim::results::Summary::read(&dir.join("summary.yaml")).unwrap().to_yaml().unwrap(), text);
}

/// Every committed checkpoint.txt (the format of builds before checkpoint.yaml) still reads,
/// with every value checked, and converts to a checkpoint.yaml that reads back the same.
#[test]
fn committed_checkpoints_read() {
    let found = committed("checkpoint.txt");
    assert!(!found.is_empty(), "no checkpoint.txt under results/");
    for p in found {
        let text = std::fs::read_to_string(&p).unwrap();
        let names: Vec<String> = text.lines().find_map(|l| l.strip_prefix("parameters ")).expect("a parameters line")
            .split_whitespace().map(str::to_string).collect();
        let file = p.display().to_string();
        let progress = gaitsim::optim::protocol::Progress::from_v1_text(&file, &text, &names, None).unwrap_or_else(|e| panic!("{e}"));
        let yaml = progress.to_yaml(&names);
        let again = gaitsim::optim::protocol::Progress::from_yaml(&file, &yaml, &names, None).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(again.to_yaml(&names), yaml, "{file}");
        assert_eq!(again.best_f.to_bits(), progress.best_f.to_bits(), "{file}");
    }
}
