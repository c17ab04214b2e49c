//! Ong et al. 2019's published files read natively, checked against OpenSim 4.6's own
//! numbers for the same .osim (tests/data/opensim46/, written by tools/opensim_reference.py),
//! and the SCONE scenario against its published parameter names.

use gaitsim::contact::{friction_force, hunt_crossley};
use gaitsim::engine::{equilibrate_fibers, kinematics, ligament_torque, muscle_geometry, State};
use gaitsim::model::compile::{compile_model_any, load_model};
use gaitsim::model::Model;
use std::collections::HashMap;

const OSIM: &str = "scenarios/ong2019/published/import/models/gait9dof18musc_Thelen_20170320.osim";
const SCONE: &str = "scenarios/ong2019/published/Unimpaired_model.scone";
const PAR: &str = "scenarios/ong2019/published/import/initializations/SpecifiedSpeed-125.par";

fn root(p: &str) -> String {
    format!("{}/{p}", env!("CARGO_MANIFEST_DIR"))
}

fn model() -> Model {
    load_model(&root(OSIM)).expect("published model loads")
}

/// Rows of an OpenSim reference CSV as name -> text.
fn rows(name: &str) -> Vec<HashMap<String, String>> {
    rows_in("tests/data/opensim46", name)
}

/// Rows of the reference CSV `name` in `dir`.
fn rows_in(dir: &str, name: &str) -> Vec<HashMap<String, String>> {
    let mut r = csv::Reader::from_path(root(&format!("{dir}/{name}"))).unwrap();
    let head: Vec<String> = r.headers().unwrap().iter().map(str::to_string).collect();
    r.records().map(|rec| head.iter().cloned().zip(rec.unwrap().iter().map(str::to_string)).collect()).collect()
}

fn f(row: &HashMap<String, String>, k: &str) -> f64 {
    row[k].parse().unwrap()
}

#[test]
fn total_mass_matches_opensim() {
    let m = model();
    let total = rows("mass.csv").into_iter().find(|r| r["body"] == "total").map(|r| f(&r, "mass")).unwrap();
    assert!((m.total_mass - total).abs() < 1e-9, "{} vs OpenSim {total}", m.total_mass);
    assert_eq!(m.ndof(), 9, "lumbar locked: 9 dof");
    assert_eq!((m.muscles.len(), m.spheres.len(), m.ligaments.len()), (18, 6, 6));
}

#[test]
fn muscle_lengths_and_moment_arms_match_opensim_at_poses() {
    check_geometry(&model(), "tests/data/opensim46");
}

/// Muscle lengths and moment arms at the poses of `dir`/geometry.csv, to 1e-9 m.
fn check_geometry(m: &Model, dir: &str) {
    let mut st = State::new(m);
    let mut checked = 0;
    for row in rows_in(dir, "geometry.csv") {
        for (i, c) in m.coordinates.iter().enumerate() {
            st.q[i] = f(&row, &c.name);
        }
        kinematics(m, &mut st);
        muscle_geometry(m, &mut st);
        for (mi, mu) in m.muscles.iter().enumerate() {
            let l = f(&row, &format!("{}.length", mu.name));
            assert!((st.mtu_length[mi] - l).abs() < 1e-9, "{dir}: {} length {} vs {l}", mu.name, st.mtu_length[mi]);
            for (ci, c) in m.coordinates.iter().enumerate() {
                if let Some(v) = row.get(&format!("{}.moment_arm.{}", mu.name, c.name)) {
                    let r: f64 = v.parse().unwrap();
                    assert!((-st.dl_dq[mi][ci] - r).abs() < 1e-9, "{dir}: {} moment arm about {}: {} vs {r}", mu.name, c.name, -st.dl_dq[mi][ci]);
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 288, "only {checked} moment arms compared");
}

/// Contact sphere centres and body origins in ground at the poses of `dir`/points.csv, to
/// 1e-9 m (the head is a massless body; gaitsim keeps it as the head point).
fn check_points(m: &Model, dir: &str) {
    let mut st = State::new(m);
    let mut checked = 0;
    for row in rows_in(dir, "points.csv") {
        for (i, c) in m.coordinates.iter().enumerate() {
            st.q[i] = f(&row, &c.name);
        }
        kinematics(m, &mut st);
        let mut near = |what: &str, p: nalgebra::Vector2<f64>| {
            let want = [f(&row, &format!("{what}.x")), f(&row, &format!("{what}.y"))];
            assert!((p.x - want[0]).abs() < 1e-9 && (p.y - want[1]).abs() < 1e-9, "{dir} pose {}: {what} at {p:?}, OpenSim {want:?}", row["pose"]);
            checked += 1;
        };
        for s in &m.spheres {
            near(&s.name, st.seg[s.segment].point(&s.pos));
        }
        for (bi, b) in m.bodies.iter().enumerate() {
            near(&format!("{}.origin", b.name), gaitsim::engine::body_point(m, &st, bi, nalgebra::Vector2::zeros()));
        }
    }
    assert!(checked >= 12 * (6 + 12), "only {checked} points compared");
}

/// Fiber lengths after equilibrium against OpenSim's, to 1e-4 optimal fiber lengths.
fn check_equilibrium(m: &Model, dir: &str) {
    let mut worst = 0.0f64;
    for row in rows_in(dir, "equilibrium.csv") {
        let mut st = State::new(m);
        for (i, c) in m.coordinates.iter().enumerate() {
            st.q[i] = f(&row, &c.name);
            st.u[i] = f(&row, &format!("{}.u", c.name));
        }
        let mi = m.muscle_index(&row["muscle"]).unwrap();
        st.activation.iter_mut().for_each(|a| *a = f(&row, "activation"));
        equilibrate_fibers(m, &mut st);
        let want = f(&row, "fiber_length");
        worst = worst.max((st.fiber_length[mi] - want).abs() / m.muscles[mi].optimal_fiber_length);
    }
    assert!(worst < 1e-4, "{dir}: worst fiber length difference {worst} l_opt");
}

#[test]
fn body_and_sphere_positions_match_opensim_at_poses() {
    check_points(&model(), "tests/data/opensim46");
}

/// Models written by OpenSim 4.6's Scale tool (tools/scale_model.py: every body x 0.9 and
/// x 1.1; the knee's splines and the moving points wrapped in MultiplierFunction) load and
/// match OpenSim's own numbers for them (tests/data/opensim46/scaled_*).
#[test]
fn models_scaled_by_opensim_match_opensim() {
    let generic = model();
    for factor in ["0.9", "1.1"] {
        let m = load_model(&root(&format!("tests/data/opensim_models/gait9dof18musc_scaled_{factor}.osim"))).expect("scaled model loads");
        let dir = format!("tests/data/opensim46/scaled_{factor}");
        let total = rows_in(&dir, "mass.csv").into_iter().find(|r| r["body"] == "total").map(|r| f(&r, "mass")).unwrap();
        assert!((m.total_mass - total).abs() < 1e-9, "{factor}: {} vs OpenSim {total}", m.total_mass);
        let k: f64 = factor.parse().unwrap();
        let l_opt = |m: &Model| m.muscles[m.muscle_index("vasti_r").unwrap()].optimal_fiber_length;
        assert!((l_opt(&m) / l_opt(&generic) - k).abs() < 1e-12, "optimal fiber lengths scale with the body");
        check_geometry(&m, &dir);
        check_points(&m, &dir);
        check_equilibrium(&m, &dir);
    }
    // a broken MultiplierFunction names its line and field
    let good = std::fs::read_to_string(root("tests/data/opensim_models/gait9dof18musc_scaled_0.9.osim")).unwrap();
    let line = good.lines().position(|l| l.contains("<scale>0.9")).unwrap() + 1;
    let e = err_of(&good.replacen("<scale>0.90000000000000002<", "<scale>ninety<", 1), "s.osim");
    assert!(e.starts_with(&format!("s.osim:{line}:")) && e.contains("scale"), "{e}");
    // the first MultiplierFunction's inner function, two lines below it
    let line = good.lines().position(|l| l.contains("<MultiplierFunction")).unwrap() + 1 + 2;
    let e = err_of(&good.replacen("<SimmSpline name=\"function\">", "<StepFunction name=\"function\">", 1)
        .replacen("</SimmSpline>", "</StepFunction>", 1), "t.osim");
    assert!(e.starts_with(&format!("t.osim:{line}:")) && e.contains("StepFunction"), "{e}");
}

#[test]
fn coordinate_limit_torques_match_opensim() {
    let m = model();
    let mut n = 0;
    for row in rows("limits.csv") {
        let ci = m.coordinate_index(&row["coordinate"]).unwrap();
        let l = m.ligaments.iter().find(|l| l.coordinate == ci).unwrap();
        let (t, _, _) = ligament_torque(l, f(&row, "q"), f(&row, "u"));
        let want = f(&row, "generalized_force");
        assert!((t - want).abs() < 1e-9 * want.abs().max(1.0), "{} at q {} u {}: {t} vs {want}", row["force"], row["q"], row["u"]);
        n += 1;
    }
    assert!(n > 100);
}

/// One sphere on the half-space: Simbody's Hunt-Crossley normal force and friction.
#[test]
fn single_sphere_contact_follows_simbody() {
    let m = model();
    let mat = m.spheres[0].material;
    let k_eff = 500000.0 / 2f64.powf(1.5);
    let mut n = 0;
    for row in rows("contact.csv") {
        let (r, d, vx, vy) = (f(&row, "radius"), f(&row, "depth"), f(&row, "vx"), f(&row, "vy"));
        let k = 4.0 / 3.0 * r.sqrt() * k_eff;
        let (fy, _, _) = hunt_crossley(k, mat.dissipation, d, -vy);
        let (fx, _) = friction_force(&mat, vx, fy);
        let (wy, wx) = (f(&row, "force_y"), f(&row, "force_x"));
        assert!((fy - wy).abs() < 1e-9 * wy.abs().max(1.0), "R {r} d {d} vy {vy}: {fy} vs {wy}");
        assert!((fx - wx).abs() < 1e-9 * wx.abs().max(1.0), "R {r} d {d} vx {vx}: {fx} vs {wx}");
        n += 1;
    }
    assert!(n > 100);
    // the model's own spheres carry the same law
    let heel = m.spheres.iter().find(|s| s.radius == 0.05).unwrap();
    assert!((heel.stiffness - 4.0 / 3.0 * 0.05f64.sqrt() * k_eff).abs() < 1e-6);
}

/// OpenSim's equilibrateMuscles shares the MTU speed between fiber and tendon (Thelen).
#[test]
fn fiber_equilibrium_matches_opensim_with_and_without_speeds() {
    check_equilibrium(&model(), "tests/data/opensim46");
}

#[test]
fn published_scone_has_the_published_90_parameters() {
    let sc = gaitsim::scenario::load(&root(SCONE)).expect("published .scone loads");
    let ours: Vec<String> = sc.params.names();
    let text = std::fs::read_to_string(root(PAR)).unwrap();
    let mut theirs: Vec<String> = text.lines().filter_map(|l| l.split_whitespace().next().map(str::to_string)).collect();
    let mut sorted = ours.clone();
    sorted.sort();
    theirs.sort();
    assert_eq!(ours.len(), 90);
    assert_eq!(sorted, theirs);
}

#[test]
fn scone_convert_round_trip_is_bit_identical() {
    let scratch = crate::common::Scratch::new("convert");
    let dir = scratch.join("convert");
    gaitsim::convert::convert(&root(SCONE), &dir, false).expect("convert");
    let a = gaitsim::scenario::load(&root(SCONE)).unwrap();
    let b = gaitsim::scenario::load(&dir.join("Unimpaired_model.yaml").display().to_string()).unwrap();
    let text = std::fs::read_to_string(root(PAR)).unwrap();
    let entries = gaitsim::io::par::parse_par(PAR, &text).unwrap();
    let x = gaitsim::io::par::values_from_par(PAR, &entries, &a.params).unwrap().0;
    let ra = gaitsim::rollout::rollout(&a, &x);
    let rb = gaitsim::rollout::rollout(&b, &x);
    assert!(ra.duration > 0.5);
    assert_eq!(ra.duration.to_bits(), rb.duration.to_bits());
    assert_eq!(ra.terms.total.to_bits(), rb.terms.total.to_bits());
    assert_eq!(ra.distance.to_bits(), rb.distance.to_bits());
    // converting again refuses to overwrite
    assert!(gaitsim::convert::convert(&root(SCONE), &dir, false).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

fn err_of(text: &str, name: &str) -> String {
    compile_model_any(text, name).unwrap_err().to_string()
}

#[test]
fn bad_osim_files_name_their_line() {
    let e = err_of("<OpenSimDocument Version=\"30000\">\n<Model>\n<BodySet>\n</Model>", "bad.osim");
    assert!(e.starts_with("bad.osim:4:"), "{e}");
    let good = std::fs::read_to_string(root(OSIM)).unwrap();
    let line = good.lines().position(|l| l.contains("<PinJoint name=\"hip_r\">")).unwrap() + 1;
    let bad = good.replacen("<PinJoint name=\"hip_r\">", "<UniversalJoint name=\"hip_r\">", 1).replacen("</PinJoint>", "</UniversalJoint>", 1);
    let e = err_of(&bad, "x.osim");
    assert!(e.starts_with(&format!("x.osim:{line}:")) && e.contains("UniversalJoint"), "{e}");
    let line = good.lines().position(|l| l.contains("<max_isometric_force>4105")).unwrap() + 1;
    let e = err_of(&good.replacen("<max_isometric_force>4105.465574<", "<max_isometric_force>-1<", 1), "y.osim");
    assert!(e.starts_with(&format!("y.osim:{line}:")) && e.contains("max_isometric_force"), "{e}");
    let e = err_of(&good.replacen("<PathWrapSet>", "<PathWrapSet><objects><WrapCylinder/></objects>", 1), "w.osim");
    assert!(e.contains("w.osim:") && e.contains("not supported"), "{e}");
}

/// SCONE's fixed_measure_step_size reaches the scenario as `measure_step`.
#[test]
fn scone_measure_step_is_read() {
    let top = root("scenarios/ong2019/published/import/ModelAndIntegrationSettings.scone");
    let read = |p: &std::path::Path| {
        let text = std::fs::read_to_string(p)?;
        Ok(if p == std::path::Path::new(&top) { text.replacen("fixed_control_step_size = 0.001", "fixed_control_step_size = 0.001\nfixed_measure_step_size = 0.005", 1) } else { text })
    };
    let full = root(SCONE);
    let yaml = gaitsim::import::scone_to_yaml(std::path::Path::new(&full), &read).expect("converts");
    assert!(yaml.text.contains("measure_step: 0.005"), "{}", yaml.text);
}

fn scone_err(files: &[(&str, &str)], top: &str) -> String {
    let map: HashMap<String, String> = files.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
    let read = |p: &std::path::Path| map.get(&p.display().to_string()).cloned()
        .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "no"));
    gaitsim::import::scone_to_yaml(std::path::Path::new(top), &read).unwrap_err().to_string()
}

#[test]
fn bad_scone_and_sto_files_name_their_line() {
    let e = scone_err(&[("a.scone", "CmaOptimizer {\n  lambda = 16\n  colour = red\n}\n")], "a.scone");
    assert!(e.starts_with("a.scone:3:") && e.contains("colour"), "{e}");
    // an include that opens a block and never closes it (the brace as \u{7b}, so that this
    // file's own braces stay balanced for tools that count them)
    let e = scone_err(&[("a.scone", "CmaOptimizer {\n  << b.scone >>\n}\n"), ("b.scone", "\nmu = \u{7b}\n")], "a.scone");
    assert!(e.starts_with("b.scone:") && e.contains('\u{7d}'), "{e}");
    let e = scone_err(&[("a.scone", "CmaOptimizer {\n  << missing.scone >>\n}\n")], "a.scone");
    assert!(e.starts_with("a.scone:2:"), "{e}");
    let m = model();
    let sto = "x\nversion=1\nendheader\ntime\tpelvis_tilt\tbogus\n0\t0.1\t0.2\n";
    let e = gaitsim::scenario::start::load_init_str(&m, "s.sto", sto).err().unwrap().to_string();
    assert!(e.starts_with("s.sto:5:") && e.contains("bogus"), "{e}");
    let e = gaitsim::scenario::start::load_init_str(&m, "s.sto", "x\nendheader\ntime\tpelvis_tilt\n0\tnan\n").err().unwrap().to_string();
    assert!(e.starts_with("s.sto:4:"), "{e}");
}

/// A property given twice in one block is read as SCONE reads it: the first counts (xo's
/// prop_node::try_get_child), the repeat is named in the converted file. (Found by the
/// property test of convert: our YAML had the key twice and was refused.)
#[test]
fn a_repeated_scone_property_is_read_as_scone_reads_it() {
    let scratch = crate::common::Scratch::new("repeat");
    let dir = scratch.join("published");
    crate::common::copy_tree(std::path::Path::new(&root("scenarios/ong2019/published")), &dir);
    let top = std::fs::read_to_string(dir.join("Unimpaired_model.scone")).unwrap();
    let include = "<< import/ModelAndIntegrationSettings.scone >>";
    for (text, want) in [(top.replace(include, &format!("{include}\ninitial_load = 0.9")), 0.5),
        (top.replace(include, &format!("initial_load = 0.9\n{include}")), 0.9)] {
        let path = dir.join("repeat.scone");
        std::fs::write(&path, &text).unwrap();
        let sc = gaitsim::scenario::load(path.to_str().unwrap()).unwrap();
        assert_eq!(sc.initial.ground_load, Some(want));
        let read = |p: &std::path::Path| std::fs::read_to_string(p);
        let yaml = gaitsim::import::scone_to_yaml(&path, &read).unwrap();
        assert!(yaml.text.contains("`initial_load` given again here is not used: SCONE reads the first"), "{}", yaml.text);
    }
}

/// The OpenSim 4 reader (JointSet, offset frames, sockets) gives the same geometry and mass as
/// our transcription of the same file, models/gait10dof18musc.yaml.
#[test]
fn opensim4_document_reads_like_its_transcription() {
    let a = load_model(&root("tests/data/opensim_models/gait10dof18musc.osim")).expect("4.0 document loads");
    let b = load_model(&root("models/gait10dof18musc.yaml")).unwrap();
    assert_eq!(a.ndof(), 10);
    assert!((a.total_mass - b.total_mass).abs() < 1e-9);
    let (mut sa, mut sb) = (State::new(&a), State::new(&b));
    for pose in [[0.3, -0.5, 0.1], [-0.2, -1.2, -0.3], [0.9, -0.1, 0.25]] {
        for (c, v) in ["hip_flexion", "knee_angle", "ankle_angle"].iter().zip(pose) {
            for s in ["r", "l"] {
                sa.q[a.coordinate_index(&format!("{c}_{s}")).unwrap()] = v;
                sb.q[b.coordinate_index(&format!("{c}_{s}")).unwrap()] = v;
            }
        }
        kinematics(&a, &mut sa);
        muscle_geometry(&a, &mut sa);
        kinematics(&b, &mut sb);
        muscle_geometry(&b, &mut sb);
        for (mi, m) in a.muscles.iter().enumerate() {
            let mj = b.muscle_index(&m.name).unwrap();
            assert!((sa.mtu_length[mi] - sb.mtu_length[mj]).abs() < 1e-12, "{}", m.name);
        }
    }
}

/// The published scenario, with parameters of the published solution, evaluated with the
/// given accuracy (None: the file's); returns the fall time and the rollout.
fn published_fall(integrator: Option<gaitsim::model::Integrator>, accuracy: Option<f64>) -> gaitsim::rollout::RolloutSummary {
    let mut sc = gaitsim::scenario::load(&root(SCONE)).unwrap();
    sc.override_integration(integrator, None, accuracy).unwrap();
    let text = std::fs::read_to_string(root(PAR)).unwrap();
    let entries = gaitsim::io::par::parse_par(PAR, &text).unwrap();
    let x = gaitsim::io::par::values_from_par(PAR, &entries, &sc.params).unwrap().0;
    gaitsim::rollout::rollout(&sc, &x)
}

/// The .scone file names SemiExplicitEuler2 at integration_accuracy 0.001 with a 1 ms control
/// step: it runs Simbody's integrator at that accuracy, the control step its maximum step,
/// and the osim's locked lumbar counted in its error norm.
#[test]
fn published_scone_runs_semi_explicit_euler2_at_its_accuracy() {
    let sc = gaitsim::scenario::load(&root(SCONE)).unwrap();
    assert_eq!(sc.model.integrator, gaitsim::model::Integrator::SemiExplicitEuler2);
    assert_eq!(sc.model.integration_accuracy, 0.001);
    assert_eq!((sc.simulation.step, sc.simulation.control_every()), (0.001, 1));
    let top = root("scenarios/ong2019/published/import/ModelAndIntegrationSettings.scone");
    let read = |p: &std::path::Path| {
        let text = std::fs::read_to_string(p)?;
        Ok(if p == std::path::Path::new(&top) { text.replacen("integration_accuracy = 0.001", "integration_accuracy = 0.0002", 1) } else { text })
    };
    let yaml = gaitsim::import::scone_to_yaml(std::path::Path::new(&root(SCONE)), &read).unwrap();
    assert!(yaml.text.contains("integrator: semi_explicit_euler2\n  step: 0.001\n  accuracy: 0.0002"), "{}", yaml.text);
    let osim = gaitsim::import::osim_to_yaml(&std::fs::read_to_string(root(OSIM)).unwrap(), OSIM).unwrap();
    assert!(osim.text.contains("locked_coordinates: [\"lumbar_extension\"]"), "{}", osim.text);
}

/// Case (a), the published solution: SCONE 2.4.4 (OpenSim 3.3, Simbody 3.5.4) falls at
/// 1.345 s at the published accuracy 1e-3 and at 1.304 s at 1e-5. Ours must agree within our
/// own floor, the difference between 1e-5 and 1e-6. Our fixed 1 ms semi-implicit Euler,
/// which stood in for it before, falls at 1.333 s.
#[test]
fn published_solution_falls_when_scone_falls() {
    let fall = |acc: Option<f64>| published_fall(None, acc).fall_time.expect("the published solution falls");
    let (t3, t5, t6) = (fall(None), fall(Some(1e-5)), fall(Some(1e-6)));
    let floor = (t5 - t6).abs();
    assert!(floor < 0.01, "accuracy floor {floor} s (1e-5: {t5}, 1e-6: {t6})");
    assert!((t3 - 1.345).abs() <= floor, "at 1e-3: falls at {t3} s, SCONE at 1.345 s (floor {floor} s)");
    assert!((t5 - 1.304).abs() <= floor, "at 1e-5: falls at {t5} s, SCONE at 1.304 s (floor {floor} s)");
    let fixed = published_fall(Some(gaitsim::model::Integrator::SemiImplicitEuler), None);
    assert!((fixed.fall_time.unwrap() - 1.333).abs() < 5e-4 && fixed.substeps == 0, "{fixed:?}");
}

/// Accuracies outside [1e-8, 1] are refused naming the .scone file, line and field; so is
/// an accuracy for a fixed-step integrator in a YAML scenario.
#[test]
fn bad_accuracies_name_their_file_and_line() {
    /// The files on disk, one line of one file replaced.
    struct Patched(String, String);
    impl gaitsim::scenario::Files for Patched {
        fn read(&self, p: &std::path::Path) -> Result<String, gaitsim::io::ReadError> {
            let text = gaitsim::scenario::Disk.read(p)?;
            Ok(if p == std::path::Path::new(&self.0) { text.replacen("integration_accuracy = 0.001", &self.1, 1) } else { text })
        }
    }
    let top = root("scenarios/ong2019/published/import/ModelAndIntegrationSettings.scone");
    for bad in ["0", "-0.001", "2", "1e-9", "nan"] {
        let fs = Patched(top.clone(), format!("integration_accuracy = {bad}"));
        let e = gaitsim::scenario::load_from(&root(SCONE), &fs).expect_err("refused").to_string();
        assert!(e.starts_with(&format!("{top}:6:")) && e.contains("accuracy"), "{bad}: {e}");
    }
}

/// Case (a) scored by SCONE's own measures (`objective.measures`, read from the .scone)
/// against what sconecmd 2.4.4 prints for the same files (`sconecmd -e`, 6 digits): J 9917.8,
/// the sum of Gait 9731.78, Effort 43.7037, AnkleLimits 2.94e-9, KneeLimits 34.0251,
/// HipLimits 106.732, HeadStabilityY 0.363736 and HeadStabilityX 1.1947, with 5 steps counted
/// by its GaitMeasure (docs/scone.md, "SCONE's objective"). J and the gait measure agree within
/// 1e-3 relative, the effort within 2e-3 (SCONE falls 2 ms later: more effort, and more
/// distance); the limit and head measures are averages dominated by the last tens of
/// milliseconds of the fall, where the two trajectories part, so they agree within 10 % here.
#[test]
fn published_solution_scores_what_sconecmd_prints() {
    let r = published_fall(None, None);
    let sc = gaitsim::scenario::load(&root(SCONE)).unwrap();
    let names: Vec<&str> = sc.objective.measures.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["Gait", "Effort", "AnkleLimits", "KneeLimits", "HipLimits", "HeadStabilityY", "HeadStabilityX"]);
    let part = |n: &str| r.terms.parts[names.iter().position(|x| *x == n).unwrap()];
    let sum: f64 = r.terms.parts.iter().sum();
    assert!((sum - r.terms.total).abs() < 1e-9 * sum, "J {} is the parts' sum {sum}", r.terms.total);
    for (n, scone, rel) in [("Gait", 9731.78, 1e-3), ("Effort", 43.7037, 2e-3), ("KneeLimits", 34.0251, 0.1),
        ("HipLimits", 106.732, 0.1), ("HeadStabilityY", 0.363736, 0.1), ("HeadStabilityX", 1.1947, 0.1)] {
        let got = part(n);
        assert!((got - scone).abs() <= rel * scone, "{n}: {got} against SCONE's {scone}");
    }
    assert!((r.terms.total - 9917.8).abs() <= 1e-3 * 9917.8, "J {} against SCONE's 9917.8", r.terms.total);
    assert!(part("AnkleLimits") < 1e-6, "the ankles stay within their limits: {}", part("AnkleLimits"));
    assert_eq!(r.terms.gait.map(|g| g.step_count), Some(5), "{:?}", r.terms.gait);
}

/// Case (a) through tools/scone_side_by_side.py against SCONE itself, when
/// `GAITSIM_SCONECMD` names a sconecmd built by tools/scone/build.sh (CI builds none: the
/// test then says it did not run). At the published settings the two fall within our
/// accuracy floor of each other (6 ms, `published_solution_falls_when_scone_falls`), keep every
/// coordinate within 5e-3 rad (5 mm) for 0.1 s, count the same steps, and score J and the
/// GaitMeasure within 1e-3; both at accuracy 1e-5, no coordinate parts by 1e-3 rad before the
/// fall and every part of SCONE's objective agrees within 1e-3.
#[test]
fn case_a_agrees_with_sconecmd_when_it_is_built() {
    let Ok(sconecmd) = std::env::var("GAITSIM_SCONECMD") else {
        eprintln!("case_a_agrees_with_sconecmd_when_it_is_built: NOT RUN, GAITSIM_SCONECMD names no sconecmd (tools/scone/build.sh)");
        return;
    };
    let out = crate::common::Scratch::new("side-by-side");
    let o = std::process::Command::new("python3").current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["tools/scone_side_by_side.py", SCONE, PAR, "--json", "--sconecmd", &sconecmd, "--out"]).arg(out.path())
        .env("GAITSIM_BIN", env!("CARGO_BIN_EXE_gaitsim")).output().expect("python3 runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("report.json")).unwrap()).unwrap();
    let (s, g) = (&r["scone"], &r["gaitsim"]);
    let num = |v: &serde_json::Value| v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"));
    assert!((num(&s["time"]) - num(&g["duration_s"])).abs() <= 0.006, "falls at {} s in SCONE, {} s here", s["time"], g["duration_s"]);
    assert_eq!(s["steps"], g["steps"]);
    for (a, b) in [(num(&s["J"]), num(&g["J"])), (num(&s["parts"]["Gait"]), num(&g["parts"]["Gait"]))] {
        assert!((a - b).abs() <= 1e-3 * a.abs(), "SCONE {a} against {b}");
    }
    for (c, w) in r["largest"].as_object().unwrap() {
        if !c.ends_with("_u") && !c.contains('.') {
            assert!(num(&w[0]) < 5e-3, "{c} differs by {} within 0.1 s", w[0]);
        }
    }
    // converged (both at accuracy 1e-5): the same fall, and SCONE's objective on the same
    // trajectory, every part within 1e-3 (item 6 of issue 31)
    let out5 = crate::common::Scratch::new("side-by-side-1e-5");
    let o = std::process::Command::new("python3").current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["tools/scone_side_by_side.py", SCONE, PAR, "--json", "--accuracy", "1e-5", "--sconecmd", &sconecmd, "--out"]).arg(out5.path())
        .env("GAITSIM_BIN", env!("CARGO_BIN_EXE_gaitsim")).output().expect("python3 runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r: serde_json::Value = serde_json::from_slice(&std::fs::read(out5.join("report.json")).unwrap()).unwrap();
    let (s, g) = (&r["scone"], &r["gaitsim"]);
    assert!(r["first"].is_null(), "no coordinate beyond 1e-3 rad or 1 mm: {}", r["first"]);
    for (k, v) in s["parts"].as_object().unwrap() {
        let (a, b) = (num(v), num(&g["parts"][k]));
        assert!((a - b).abs() <= 1e-3 * a.abs() + 1e-9, "{k}: SCONE {a} against {b}");
    }
}

/// SCONE's objective on SCONE's own trajectory (issue 31 item 6): at accuracy 1e-5 gaitsim's
/// rollout of case (a) is SCONE's to the fall (docs/scone.md, cases (a) and (d)), so every
/// measure must equal what `sconecmd -e` prints for it at that accuracy (6 digits, property
/// override `CmaOptimizer.SimulationObjective.OpenSimModel.integration_accuracy=1e-5`):
/// J 9981.81 = Gait 9795.15 + Effort 43.6256 + AnkleLimits 7.52577e-9 + KneeLimits 32.3064 +
/// HipLimits 109.039 + HeadStabilityY 0.364553 + HeadStabilityX 1.33114, 4 steps, fall at
/// 1.304 s. Each within 1e-3 relative.
#[test]
fn converged_case_a_scores_sconecmds_objective_part_by_part() {
    let r = published_fall(None, Some(1e-5));
    let sc = gaitsim::scenario::load(&root(SCONE)).unwrap();
    let names: Vec<&str> = sc.objective.measures.iter().map(|m| m.name.as_str()).collect();
    let part = |n: &str| r.terms.parts[names.iter().position(|x| *x == n).unwrap()];
    for (n, scone) in [("Gait", 9795.15), ("Effort", 43.6256), ("AnkleLimits", 7.52577e-9), ("KneeLimits", 32.3064),
        ("HipLimits", 109.039), ("HeadStabilityY", 0.364553), ("HeadStabilityX", 1.33114)] {
        let got = part(n);
        assert!((got - scone).abs() <= 1e-3 * scone, "{n}: {got} against SCONE's {scone}");
    }
    assert!((r.terms.total - 9981.81).abs() <= 1e-3 * 9981.81, "J {}", r.terms.total);
    assert_eq!(r.terms.gait.map(|g| g.step_count), Some(4));
    assert!((r.fall_time.unwrap() - 1.304).abs() < 1.5e-3, "falls at {:?}", r.fall_time);
}
