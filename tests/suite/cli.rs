//! The binary: bad input exits non-zero with file, line and field; results are not
//! overwritten silently; a simulate run writes the documented columns.

use std::process::Command;

fn gaitsim(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_gaitsim")).args(args).output().expect("binary runs");
    (out.status.success(), String::from_utf8_lossy(&out.stderr).to_string())
}

#[test]
fn bad_excitation_csv_names_file_line_and_column() {
    let scratch = crate::common::Scratch::new("cli");
    let dir = scratch.join("cli");
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("exc.csv");
    std::fs::write(&csv, "time,soleus_r\n0,0.1\n1,oops\n").unwrap();
    let out = dir.join("run.csv");
    let (ok, err) = gaitsim(&["simulate", "--excitation-csv", csv.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(!ok);
    assert!(err.contains(&format!("{}:3:", csv.display())) && err.contains("soleus_r"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn simulate_writes_columns_and_refuses_to_overwrite() {
    let scratch = crate::common::Scratch::new("cli2");
    let dir = scratch.join("cli2");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("run.csv");
    let _ = std::fs::remove_file(&out);
    let o = out.to_str().unwrap();
    let (ok, err) = gaitsim(&["simulate", "--duration", "0.05", "--excitation", "0.2", "--out", o]);
    assert!(ok, "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    let header = text.lines().next().unwrap();
    for col in ["time", "knee_angle_r", "knee_angle_r_u", "soleus_l.tendon_force", "vasti_r.fiber_length", "grf_r.y", "com.x"] {
        assert!(header.split(',').any(|c| c == col), "missing column {col}");
    }
    assert_eq!(text.lines().count(), 1 + 51, "one row per ms plus header");
    let (ok, err) = gaitsim(&["simulate", "--duration", "0.05", "--out", o]);
    assert!(!ok && err.contains("--force"), "{err}");
    let (ok, _) = gaitsim(&["simulate", "--duration", "0.05", "--lock", "no_such_coordinate", "--out", o, "--force"]);
    assert!(!ok);
}

fn gaitsim_out(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_gaitsim")).args(args).current_dir(env!("CARGO_MANIFEST_DIR")).output().expect("binary runs");
    (out.status.success(), String::from_utf8_lossy(&out.stdout).to_string(), String::from_utf8_lossy(&out.stderr).to_string())
}

#[test]
fn check_lists_the_free_parameters() {
    let (ok, out, err) = gaitsim_out(&["check", "scenarios/ong2019/healthy_self_selected.yaml"]);
    assert!(ok, "{err}");
    assert_eq!(out.lines().last().unwrap(), "parameters: 90");
    assert!(out.lines().any(|l| l.starts_with("S00011.hamstrings-pelvis_tilt.KP")), "{out}");
    let (ok, _, err) = gaitsim_out(&["check", "scenarios/no_such.yaml"]);
    assert!(!ok && err.contains("no_such.yaml") && !err.contains("panicked"), "{err}");
}

#[test]
fn evaluate_writes_trajectory_and_summary() {
    let scratch = crate::common::Scratch::new("eval");
    let dir = scratch.join("eval");
    let d = dir.to_str().unwrap();
    let par = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/reference/scone/H0918GaitRS2Hfd4.par");
    let mut args = vec!["evaluate", "scenarios/scone/h0918_rs2.yaml", "--out", d];
    if std::path::Path::new(par).exists() {
        args.extend(["--par", par]);
    }
    let (ok, out, err) = gaitsim_out(&args);
    assert!(ok, "{err}");
    assert!(out.contains("speed"), "{out}");
    let traj = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    let header: Vec<&str> = traj.lines().next().unwrap().split(',').collect();
    for col in ["time", "pelvis_tilt", "state_r", "state_l", "soleus_r.excitation", "tib_ant_l.excitation", "grf_l.y"] {
        assert!(header.contains(&col), "missing {col}");
    }
    let summary = std::fs::read_to_string(dir.join("summary.yaml")).unwrap();
    for key in ["duration_s:", "fell:", "fall_time_s:", "distance_m:", "speed_m_s:", "steps:"] {
        assert!(summary.lines().any(|l| l.starts_with(key)), "summary lacks {key}:\n{summary}");
    }
    // leg states are the documented codes
    let si = header.iter().position(|c| *c == "state_r").unwrap();
    for row in traj.lines().skip(1) {
        let v: f64 = row.split(',').nth(si).unwrap().parse().unwrap();
        assert!([0.0, 1.0, 2.0, 3.0, 4.0].contains(&v), "state {v}");
    }
    let (ok, _, err) = gaitsim_out(&args);
    assert!(!ok && err.contains("--force"), "re-running must not overwrite silently: {err}");
}

#[test]
fn closed_loop_bench_reports_the_median_and_the_fastest_repeat() {
    let (ok, out, err) = gaitsim_out(&["bench", "--scenario", "scenarios/smoke.yaml", "--threads", "1,2", "--repeats", "3"]);
    assert!(ok, "{err}");
    let lines: Vec<&str> = out.lines().filter(|l| l.starts_with("threads ")).collect();
    assert_eq!(lines.len(), 2, "{out}");
    for l in lines {
        // "... real-time factor M per thread (median of 3; fastest F)"
        let num = |after: &str| -> f64 {
            let rest = &l[l.find(after).unwrap_or_else(|| panic!("no `{after}` in {l}")) + after.len()..];
            rest.split(|c: char| !(c.is_ascii_digit() || c == '.')).next().unwrap().parse().unwrap()
        };
        let (median, fastest) = (num("real-time factor "), num("fastest "));
        assert!(l.contains("(median of 3;"), "{l}");
        assert!(median > 0.0 && fastest >= median, "{l}");
    }
}

#[test]
fn open_loop_bench_reports_the_median_and_the_fastest_run() {
    let (ok, out, err) = gaitsim_out(&["bench", "--model", "models/gait10dof18musc.yaml", "--duration", "0.1", "--repeats", "3"]);
    assert!(ok, "{err}");
    let value = |key: &str| -> f64 {
        let line = out.lines().find(|l| l.starts_with(key)).unwrap_or_else(|| panic!("no `{key}` in {out}"));
        line[key.len()..].trim().parse().unwrap_or_else(|_| panic!("not a number: {line}"))
    };
    let (median, fastest) = (value("real_time_factor:"), value("real_time_factor_fastest:"));
    assert!(out.contains("(median of 3 runs)") && median > 0.0 && fastest >= median, "{out}");
}

#[test]
fn optimize_writes_results_and_never_overwrites() {
    let scratch = crate::common::Scratch::new("optcli");
    let dir = scratch.join("optcli");
    let d = dir.to_str().unwrap();
    let args = ["optimize", "scenarios/smoke.yaml", "--max-generations", "2", "--threads", "2", "--quiet", "--out", d];
    let (ok, out, err) = gaitsim_out(&args);
    assert!(ok, "{err}");
    assert!(out.contains("rollouts/s"), "{out}");
    for f in ["best.par", "history.csv", "checkpoint.yaml", "summary.yaml", "inputs/scenarios/smoke.yaml", "inputs/models/ong2019.yaml",
        "inputs/scenarios/ong2019/controller.yaml"] {
        assert!(dir.join(f).exists(), "missing {f}");
    }
    // the copied inputs are a loadable scenario
    let (ok, _, err) = gaitsim_out(&["check", dir.join("inputs/scenarios/smoke.yaml").to_str().unwrap()]);
    assert!(ok, "{err}");
    // best.par loads back into the scenario
    let (ok, _, err) = gaitsim_out(&["evaluate", "scenarios/smoke.yaml", "--par", dir.join("best.par").to_str().unwrap(), "--out",
        dir.join("eval").to_str().unwrap()]);
    assert!(ok, "{err}");
    let (ok, _, err) = gaitsim_out(&args);
    assert!(!ok && err.contains("--resume"), "must refuse to overwrite: {err}");
    let (ok, _, err) = gaitsim_out(&["optimize", "scenarios/smoke.yaml", "--quiet", "--resume", d]);
    assert!(ok && err.contains("already finished"), "{err}");
    let (ok, _, err) = gaitsim_out(&["optimize", "scenarios/smoke.yaml", "--runs", "0", "--out", d]);
    assert!(!ok && err.contains("--runs"), "{err}");
}

#[test]
fn analyze_writes_every_output_and_compares() {
    let scratch = crate::common::Scratch::new("an");
    let base = scratch.join("an");
    // a gait long enough to analyse: SCONE's starting guess with its published offsets
    // walks 20 s on H0918
    let par = base.join("offsets.par");
    std::fs::create_dir_all(&base).unwrap();
    std::fs::write(&par, "pelvis_tilt.offset -0.023923001\nhip_flexion_r.offset 0.0015020252\nknee_angle_r.offset 0.026946966\n\
ankle_angle_r.offset -0.0089391041\nhip_flexion_l.offset 0.049424631\nknee_angle_l.offset -0.0071028657\nankle_angle_l.offset -0.053023954\n").unwrap();
    let ev = base.join("ev");
    let (ok, _, err) = gaitsim_out(&["evaluate", "scenarios/scone/h0918_rs2.yaml", "--par", par.to_str().unwrap(), "--out", ev.to_str().unwrap()]);
    assert!(ok, "{err}");
    let (ok, out, err) = gaitsim_out(&["analyze", ev.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(out.contains("hip_flexion") && out.contains("reference: "), "{out}");
    for f in ["analysis.json", "curves.csv", "curves_51.csv", "angles.png", "angles.svg", "moments.png", "grf.svg", "report.html", "animation.svg", "motion.mot"] {
        let p = ev.join("analysis").join(f);
        assert!(p.exists() && std::fs::metadata(&p).unwrap().len() > 100, "missing or empty {f}");
    }
    let json = std::fs::read_to_string(ev.join("analysis/analysis.json")).unwrap();
    for key in ["\"rmse_sd\"", "\"ncc\"", "\"peak_ankle_plantarflexion_moment\"", "\"cadence\"", "\"unit\"", "\"Schwartz et al. 2008\""] {
        assert!(json.contains(key), "analysis.json lacks {key}");
    }
    let html = std::fs::read_to_string(ev.join("analysis/report.html")).unwrap();
    assert!(html.contains("<svg") && html.contains("<animate") && !html.contains("src=\""), "report must be self-contained");
    let mot = std::fs::read_to_string(ev.join("analysis/motion.mot")).unwrap();
    assert!(mot.contains("inDegrees=yes") && mot.contains("knee_angle_r"));
    let (ok, _, err) = gaitsim_out(&["analyze", ev.to_str().unwrap()]);
    assert!(!ok && err.contains("--force"), "{err}");
    let cmp = base.join("cmp");
    let (ok, out, err) = gaitsim_out(&["analyze", "--compare", ev.to_str().unwrap(), ev.to_str().unwrap(), "--out", cmp.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(out.contains("peak_knee_flexion_stance"), "{out}");
    assert!(cmp.join("compare.json").exists() && cmp.join("report.html").exists() && cmp.join("angles.png").exists());
    // a walk that is too short gives a clear error
    let short = base.join("short");
    let (ok, _, _) = gaitsim_out(&["evaluate", "scenarios/smoke.yaml", "--out", short.to_str().unwrap()]);
    assert!(ok);
    let (ok, _, err) = gaitsim_out(&["analyze", short.to_str().unwrap()]);
    assert!(!ok && err.contains("cycle") && !err.contains("panicked"), "{err}");
}

#[test]
fn mu_larger_than_lambda_is_refused() {
    let (ok, err) = gaitsim(&["optimize", "scenarios/smoke.yaml", "--lambda", "4", "--mu", "6", "--out", "/nonexistent/never-written"]);
    assert!(!ok && err.contains("--mu") && err.contains("must not exceed lambda"), "{err}");
}

#[test]
fn conflicting_optimizer_settings_blame_the_flag_or_the_file() {
    let root = env!("CARGO_MANIFEST_DIR");
    let scratch = crate::common::Scratch::new("cli-opt");
    let dir = scratch.join("cli-opt");
    std::fs::create_dir_all(&dir).unwrap();
    let smoke = format!("{root}/scenarios/smoke.yaml");
    let (ok, err) = gaitsim(&["optimize", &smoke, "--lambda", "4", "--mu", "8", "--out", dir.join("a").to_str().unwrap()]);
    assert!(!ok && err.contains("--mu") && err.contains("must not exceed"), "{err}");
    let s = dir.join("s.yaml");
    std::fs::write(&s, format!("base: {smoke}\nname: t\noptimizer: {{lambda: 4, mu: 8}}\n")).unwrap();
    let (ok, err) = gaitsim(&["optimize", s.to_str().unwrap(), "--out", dir.join("b").to_str().unwrap()]);
    assert!(!ok && err.contains("s.yaml") && err.contains("optimizer.mu") && !err.contains("--mu"), "{err}");
    assert!(!dir.join("a").exists() && !dir.join("b").exists(), "nothing written for refused settings");
}

#[test]
fn a_diverged_simulation_keeps_the_rows_it_computed() {
    // a 20 ms step with full excitation diverges within a few steps (docs/engine.md step study)
    let scratch = crate::common::Scratch::new("diverge");
    let dir = scratch.join("diverge");
    let out = dir.join("run.csv");
    let (ok, err) = gaitsim(&["simulate", "--duration", "2", "--step", "0.02", "--output-interval", "0.02", "--excitation", "1",
        "--out", out.to_str().unwrap()]);
    assert!(ok && err.contains("DIVERGED"), "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    let rows = text.lines().count() - 1;
    let steps: usize = err.split(" in ").nth(1).and_then(|s| s.split(' ').next()).and_then(|n| n.parse().ok()).unwrap();
    assert!(rows >= 2 && rows >= steps, "{rows} rows for {steps} steps");
}
