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
