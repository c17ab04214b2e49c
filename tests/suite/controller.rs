//! Reflex controller: state-machine transitions, every law with its delay, clipping, and
//! delays that do not depend on the sampling interval.

use crate::common;

use gaitsim::control::{self, next_states, ControllerState, GaitController, GaitState, Thresholds};
use gaitsim::engine::State;
use gaitsim::param::ParamSet;

use GaitState::*;

fn th(stance: f64, swing: f64, late: f64, landing: f64) -> Thresholds<f64> {
    Thresholds { stance_load: stance, swing_load: swing, late_stance: late, liftoff: -1.0, landing }
}

#[test]
fn state_machine_walks_through_a_cycle() {
    let t = [th(0.2, 0.1, 0.0, 0.1), th(0.2, 0.1, 0.0, 0.1)];
    let len = [0.9, 0.9];
    // leg 0 lands in front and carries the body; leg 1 is behind, loaded.
    let mut s = next_states([None, None], [1.0, 0.5], [0.2, -0.3], &t, len);
    assert_eq!(s, [Some(EarlyStance), Some(PreSwing)], "start-up from load and position");
    // leg 1 unloads (0.1 is not below swing threshold 0.1? it is equal: <= counts) -> swing
    s = next_states(s, [1.0, 0.1], [0.15, -0.35], &t, len);
    assert_eq!(s, [Some(EarlyStance), Some(Swing)]);
    // foot of leg 0 still ahead of the pelvis: stays ES; passes it: MS
    s = next_states(s, [1.0, 0.0], [0.01, -0.2], &t, len);
    assert_eq!(s[0], Some(EarlyStance));
    s = next_states(s, [1.0, 0.0], [-0.01, 0.0], &t, len);
    assert_eq!(s[0], Some(MidStance), "ES -> MS when the foot passes behind the pelvis");
    // swing foot passes landing threshold 0.1 x 0.9 = 0.09 m
    s = next_states(s, [1.0, 0.0], [-0.1, 0.089], &t, len);
    assert_eq!(s[1], Some(Swing));
    s = next_states(s, [1.0, 0.0], [-0.15, 0.091], &t, len);
    assert_eq!(s[1], Some(LandingPreparation), "S -> LP beyond the landing threshold");
    // leg 1 touches down in front: it enters ES, and leg 0 in MS goes to PS in the same update
    s = next_states(s, [0.8, 0.25], [-0.3, 0.3], &t, len);
    assert_eq!(s, [Some(PreSwing), Some(EarlyStance)], "contralateral ES entry moves MS to PS");
    // leg 0 stays in PS until its load drops to the swing threshold
    s = next_states(s, [0.11, 0.9], [-0.3, 0.25], &t, len);
    assert_eq!(s[0], Some(PreSwing));
    s = next_states(s, [0.1, 0.9], [-0.3, 0.25], &t, len);
    assert_eq!(s[0], Some(Swing), "PS -> S when the load drops to the threshold");
    // a swing leg that is loaded behind the other foot (scuffing) does not enter stance
    s = next_states(s, [0.3, 0.9], [-0.2, 0.2], &t, len);
    assert_eq!(s[0], Some(Swing));
    // LP -> ES needs load above the stance threshold
    s = next_states([Some(LandingPreparation), Some(MidStance)], [0.2, 0.9], [0.3, -0.1], &t, len);
    assert_eq!(s[0], Some(LandingPreparation));
    s = next_states(s, [0.21, 0.9], [0.3, -0.1], &t, len);
    assert_eq!(s[0], Some(EarlyStance));
    // start-up without load: landing or swing by position
    assert_eq!(next_states([None, None], [0.0, 0.0], [0.2, 0.0], &t, len), [Some(LandingPreparation), Some(Swing)]);
}

const LAWS: &str = r#"
symmetric: true
minimum_excitation: 0.01
conditional:
  - states: ES MS PS S LP
    reflexes:
      - {target: vasti, C0: 0.05}
      - {target: vasti, delay: 0.010, KL: 2.0, L0: 0.5}
      - {target: soleus, delay: 0.020, KV: 1.5}
      - {target: gastroc, delay: 0.010, KF: 0.7, C0: 0.05}
      - {target: tib_ant, source: soleus, delay: 0.040, KF: -1.0, C0: 0.6}
      - {target: hamstrings, source: pelvis_tilt, delay: 0.005, KP: 2.0, KV: 0.5, P0: -0.1}
      - {target: iliopsoas, C0: 0.3}
      - {target: rect_fem, delay: 0.010, KL: 1.0, L0: 1.5, allow_neg_L: true, C0: 0.8}
      - {target: iliopsoas, C0: 0.1}
      - {target: gastroc, C0: 0.02}
"#;

/// Drive the controller with linear ramps of every sensor, sampled every `dt`, and compare
/// each muscle's excitation with its law evaluated at t - delay. Constant laws before,
/// after and beside the feedback laws on a muscle all add (the controller folds some of
/// them into a start value, which must not change the sums).
fn check_laws(dt: f64) {
    let model = common::model("ong2019");
    let mut set = ParamSet::default();
    let c = GaitController::from_yaml(&model, "laws.yaml", LAWS, &mut set).unwrap();
    assert!(set.is_empty(), "only fixed values");
    let p = c.params(&[]);
    let mut cs = ControllerState::new(&model, &c, dt);
    let mut st = State::new(&model);
    let m = |n: &str| model.muscle_index(n).unwrap();
    let (vas, sol, gas, ta, ham, ilp, rf) = (m("vasti_r"), m("soleus_r"), m("gastroc_r"), m("tib_ant_r"), m("hamstrings_r"), m("iliopsoas_r"), m("rect_fem_r"));
    let tilt = model.coordinate_index("pelvis_tilt").unwrap();
    let lopt = |i: usize| model.muscles[i].optimal_fiber_length;
    let fmax = |i: usize| model.muscles[i].max_isometric_force;
    // sensor signals (normalised units) as functions of time
    let l_vas = |t: f64| 0.4 + 2.0 * t;
    let v_sol = |t: f64| -0.2 + 3.0 * t;
    let f_gas = |t: f64| 0.1 + 1.5 * t;
    let f_sol = |t: f64| 0.05 + 2.5 * t;
    let q_tilt = |t: f64| 0.1 - 1.0 * t;
    let u_tilt = |t: f64| -0.3 + 0.5 * t;
    let l_rf = |t: f64| 1.2 + 1.0 * t;
    let n = (0.3 / dt).round() as usize;
    for k in 0..=n {
        let t = k as f64 * dt;
        st.time = t;
        st.fiber_length[vas] = l_vas(t) * lopt(vas);
        st.fiber[sol].fiber_velocity = v_sol(t) * lopt(sol);
        st.fiber[gas].tendon_force = f_gas(t) * fmax(gas);
        st.fiber[sol].tendon_force = f_sol(t) * fmax(sol);
        st.q[tilt] = q_tilt(t);
        st.u[tilt] = u_tilt(t);
        st.fiber_length[rf] = l_rf(t) * lopt(rf);
        control::update(&model, &c, &p, &mut cs, &mut st);
        if t < 0.05 {
            continue; // histories not yet longer than the longest delay
        }
        let clamp = |u: f64| u.clamp(0.01, 1.0);
        let expect = [
            (vas, clamp(0.05 + 2.0 * (l_vas(t - 0.010) - 0.5)), "vasti length law after a constant"),
            (sol, clamp(1.5 * v_sol(t - 0.020).max(0.0)), "soleus velocity law (clipped)"),
            (gas, clamp(0.05 + 0.7 * f_gas(t - 0.010) + 0.02), "gastroc force law, then a constant"),
            (ta, clamp(0.6 - 1.0 * f_sol(t - 0.040)), "soleus -> tib_ant force law"),
            (ham, clamp(2.0 * (-0.1 - q_tilt(t - 0.005)) + 0.5 * (0.0 - u_tilt(t - 0.005))), "pelvis PD law"),
            (ilp, 0.3 + 0.1, "two constants"),
            (rf, clamp(0.8 + 1.0 * (l_rf(t - 0.010) - 1.5)), "length law allowed negative"),
        ];
        for (i, e, what) in expect {
            assert!((st.excitation[i] - e).abs() < 1e-9, "dt {dt}, t {t:.3}: {what}: {} vs {e}", st.excitation[i]);
        }
        // the left leg has its own laws reading left sensors, which stay at rest
        assert_eq!(st.excitation[m("iliopsoas_l")], 0.3 + 0.1);
    }
}

#[test]
fn every_law_uses_its_own_delay() {
    check_laws(0.001);
}

#[test]
fn delays_do_not_depend_on_the_sampling_interval() {
    // 3 ms and 7 ms do not divide the delays: interpolation between samples must still
    // give the signal at exactly t - delay.
    check_laws(0.003);
    check_laws(0.007);
}

#[test]
fn length_and_force_terms_clip_at_zero_when_asked() {
    let model = common::model("ong2019");
    let yaml = "reflex_defaults: {allow_neg_L: false}\nconditional:\n  - states: ES MS PS S LP\n    reflexes:\n      - {target: vasti, KL: 1.0, L0: 2.0, C0: 0.5}\n";
    let mut set = ParamSet::default();
    let c = GaitController::from_yaml(&model, "clip.yaml", yaml, &mut set).unwrap();
    let p = c.params(&[]);
    let mut cs = ControllerState::new(&model, &c, 0.001);
    let mut st = State::new(&model);
    control::update(&model, &c, &p, &mut cs, &mut st);
    // fiber length ~1 l_opt is below L0 = 2: the clipped law adds nothing
    assert_eq!(st.excitation[model.muscle_index("vasti_r").unwrap()], 0.5);
    let yaml_neg = yaml.replace("reflex_defaults: {allow_neg_L: false}\n", "");
    let c = GaitController::from_yaml(&model, "clip.yaml", &yaml_neg, &mut set).unwrap();
    let mut cs = ControllerState::new(&model, &c, 0.001);
    control::update(&model, &c, &c.params(&[]), &mut cs, &mut st);
    assert!(st.excitation[model.muscle_index("vasti_r").unwrap()] < 0.5, "SCONE default: length term may be negative");
}

#[test]
fn per_leg_parameters_double_the_controller() {
    let model = common::model("ong2019");
    let yaml = "symmetric: SYM\nstance_load_threshold: \"~0.2<0,1>\"\nconditional:\n  - states: ES MS\n    reflexes:\n      - {target: soleus, KF: \"~1.2<0,10>\"}\n      - {target: tib_ant, source: soleus, KF: \"~-0.3<-2,0>\"}\n";
    let names = |sym: &str| {
        let mut set = ParamSet::default();
        GaitController::from_yaml(&model, "c.yaml", &yaml.replace("SYM", sym), &mut set).unwrap();
        set.params.iter().map(|p| p.name.clone()).collect::<Vec<_>>()
    };
    assert_eq!(names("true"), ["stance_load_threshold", "S00011.soleus.KF", "S00011.tib_ant-soleus.KF"]);
    assert_eq!(names("false"), ["leg1_r.stance_load_threshold", "leg0_l.stance_load_threshold", "S00011.soleus_r.KF",
        "S00011.soleus_l.KF", "S00011.tib_ant_r-soleus_r.KF", "S00011.tib_ant_l-soleus_l.KF"]);
}

#[test]
fn leg_length_follows_scone() {
    // SCONE sums body-origin distances from the foot up to the femur: for gait10dof18musc
    // calcn -> talus -> tibia -> femur at the default pose.
    let model = common::model("ong2019");
    let mut set = ParamSet::default();
    let c = GaitController::from_yaml(&model, "c.yaml", "conditional: []\n", &mut set).unwrap();
    // expected from the model file: knee translation splines at 0 (x -0.0031..-0.005227,
    // y -0.3966..-0.395264 around 0 rad), ankle 0.43 below the knee, talus -> calcn offset
    // (-0.04877, -0.04195) in gait10dof18musc.osim
    let st = State::new(&model);
    let femur = model.body_index("femur_r").unwrap();
    let calcn = model.body_index("calcn_r").unwrap();
    let direct = (gaitsim::engine::body_point(&model, &st, calcn, nalgebra::Vector2::zeros())
        - gaitsim::engine::body_point(&model, &st, femur, nalgebra::Vector2::zeros())).norm();
    let knee = (0.0040f64.powi(2) + 0.3960f64.powi(2)).sqrt();
    let expected = knee + 0.43 + (0.04877f64.powi(2) + 0.04195f64.powi(2)).sqrt();
    for leg in &c.legs {
        assert!((leg.length - expected).abs() < 2e-3, "leg length {} vs {expected}", leg.length);
        assert!(leg.length >= direct, "a path along the chain is never shorter than the straight line");
    }
    assert!((c.legs[0].length - c.legs[1].length).abs() < 1e-12);
}

/// A law's range with free bounds may be sampled the wrong way round. Its output is then
/// held as SCONE's clamped holds it, the lower bound tested first (below it: the lower
/// bound; else above the upper: the upper), for a folded constant and a feedback law alike,
/// instead of a panic. Fixed bounds the wrong way round are refused where they are written.
#[test]
fn a_law_range_sampled_upside_down_is_held_as_scone_holds_it() {
    let model = common::model("ong2019");
    let yaml = r#"
conditional:
  - states: ES MS PS S LP
    reflexes:
      - {target: iliopsoas, C0: 0.3, min_control_value: 0.5, max_control_value: "~0.6<0,1>"}
      - {target: vasti, delay: 0.01, KL: 2.0, L0: 0.5, min_control_value: 0.4, max_control_value: "~0.6<0,1>"}
"#;
    let mut set = ParamSet::default();
    let c = GaitController::from_yaml(&model, "range.yaml", yaml, &mut set).unwrap();
    assert_eq!(set.len(), 2, "two free upper bounds");
    let (ilp, vas) = (model.muscle_index("iliopsoas_r").unwrap(), model.muscle_index("vasti_r").unwrap());
    // vasti's normalised fiber length held at `l`: its law's output is 2 (l - 0.5)
    let run = |x: &[f64], l: f64| {
        let p = c.params(x);
        let mut cs = ControllerState::new(&model, &c, 0.002);
        let mut st = State::new(&model);
        for k in 0..20 {
            st.time = k as f64 * 0.002;
            st.fiber_length[vas] = l * model.muscles[vas].optimal_fiber_length;
            control::update(&model, &c, &p, &mut cs, &mut st);
        }
        (st.excitation[ilp], st.excitation[vas])
    };
    let close = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12;
    // ordered bounds: 0.3 raised to 0.5; 2 (0.7 - 0.5) = 0.4 kept
    assert!(close(run(&[0.6, 0.6], 0.7), (0.5, 0.4)), "{:?}", run(&[0.6, 0.6], 0.7));
    // upper bounds 0.2 and 0.1 below the lower ones: 0.3 and 2 (0.6 - 0.5) = 0.2 are below
    // their lower bounds (0.5, 0.4), 2 (0.9 - 0.5) = 0.8 is not and meets the upper 0.1
    assert!(close(run(&[0.2, 0.1], 0.6), (0.5, 0.4)), "{:?}", run(&[0.2, 0.1], 0.6));
    assert!(close(run(&[0.2, 0.1], 0.9), (0.5, 0.1)), "{:?}", run(&[0.2, 0.1], 0.9));
    let fixed = yaml.replace("\"~0.6<0,1>\"}\n      - {target: vasti", "0.2}\n      - {target: vasti");
    let Err(e) = GaitController::from_yaml(&model, "range.yaml", &fixed, &mut ParamSet::default()) else { panic!("an upside-down fixed range loads") };
    let e = e.to_string();
    assert!(e.contains("range.yaml:5") && e.contains("max_control_value") && e.contains("below min_control_value 0.5"), "{e}");
}

/// The published setup copied into `dir`, its controller file passed through `edit`.
fn published_copy(dir: &std::path::Path, edit: impl Fn(&str) -> String) -> std::path::PathBuf {
    fn copy(from: &std::path::Path, to: &std::path::Path) {
        std::fs::create_dir_all(to).unwrap();
        for e in std::fs::read_dir(from).unwrap() {
            let e = e.unwrap();
            if e.file_type().unwrap().is_dir() { copy(&e.path(), &to.join(e.file_name())) } else { std::fs::copy(e.path(), to.join(e.file_name())).unwrap(); }
        }
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    copy(&root.join("scenarios/ong2019/published"), dir);
    let ctrl = dir.join("import/GaitController.scone");
    let text = std::fs::read_to_string(&ctrl).unwrap();
    std::fs::write(&ctrl, edit(&text)).unwrap();
    dir.join("Unimpaired_model.scone")
}

fn per_leg(text: &str) -> String {
    text.replacen("type = GaitStateController", "type = GaitStateController\n\t\tsymmetric = 0", 1).replace("symmetric = 1", "symmetric = 0")
}

/// The published controller with `symmetric = 0` on the GaitStateController and its child
/// controllers loads with SCONE's per-leg names (`S00110.soleus_r.KF`, the coordinate sided
/// too in `S00011.hamstrings_r-pelvis_tilt_r.KP`, `leg0_l.` and `leg1_r.` thresholds) and
/// count: the 16 initial-state offsets, and every one of the 74 controller parameters twice.
/// The published (symmetric) solution seeds it, the same value on both legs, and gives a
/// bit-identical rollout; a per-leg file is refused by the symmetric scenario.
#[test]
fn an_asymmetric_scone_controller_has_scones_per_leg_parameters_and_a_symmetric_seed_rolls_out_the_same() {
    let dir = common::Scratch::new("per-leg-scone");
    let asym = gaitsim::scenario::load(published_copy(&dir.join("asym"), per_leg).to_str().unwrap()).unwrap();
    let sym = gaitsim::scenario::load(published_copy(&dir.join("sym"), str::to_string).to_str().unwrap()).unwrap();
    assert_eq!((sym.params.len(), asym.params.len()), (90, 16 + 2 * 74));
    assert!(sym.controller.symmetric && !asym.controller.symmetric);
    let names = asym.params.names();
    for n in ["leg0_l.stance_load_threshold", "leg1_r.stance_load_threshold", "S00110.soleus_r.KF", "S00110.soleus_l.KF",
        "S00011.hamstrings_r-pelvis_tilt_r.KP", "S00011.hamstrings_l-pelvis_tilt_l.KP", "S11111.tib_ant_r-soleus_r.KF", "S00011.glut_max_r.C0"] {
        assert!(names.iter().any(|x| x == n), "{n} missing from {names:?}");
    }
    // the published symmetric solution seeds both legs of the per-leg controller
    let par = dir.join("sym/import/initializations/SpecifiedSpeed-125.par");
    let entries = gaitsim::io::par::read_par(par.to_str().unwrap()).unwrap();
    let (xs, cs) = gaitsim::io::par::values_from_par("sym.par", &entries, &sym.params).unwrap();
    let (xa, ca) = gaitsim::io::par::values_from_par("sym.par", &entries, &asym.params).unwrap();
    assert_eq!((cs.imported, cs.from_symmetric), (90, 0));
    assert_eq!((ca.imported, ca.from_symmetric, ca.missing.len()), (164, 148, 0), "{ca:?}");
    assert!(ca.describe("sym.par", "mean").iter().any(|l| l.contains("148 per-leg parameters start from their symmetric value")));
    let a = gaitsim::rollout::rollout(&asym, &xa);
    let s = gaitsim::rollout::rollout(&sym, &xs);
    assert_eq!((a.duration.to_bits(), a.distance.to_bits(), a.terms.total.to_bits()), (s.duration.to_bits(), s.distance.to_bits(), s.terms.total.to_bits()),
        "per-leg copy of the symmetric solution: {} s {} m J {} against {} s {} m J {}", a.duration, a.distance, a.terms.total, s.duration, s.distance, s.terms.total);
    // the reverse: a per-leg file into the symmetric scenario names the file's line
    let text = gaitsim::io::par::format_par(&asym.params, &xa, &xa, &asym.params.stds());
    let e = gaitsim::io::par::values_from_par("asym.par", &gaitsim::io::par::parse_par("asym.par", &text).unwrap(), &sym.params).unwrap_err();
    assert!(e.line.is_some() && e.to_string().contains("per-leg parameter") && e.to_string().contains("symmetric: false"), "{e}");
}

/// An asymmetric GaitStateController whose child controllers keep `symmetric = 1` (as the
/// published ones state it) has per-leg thresholds only: SCONE's children keep their own.
#[test]
fn child_controllers_keep_their_own_symmetry() {
    let dir = common::Scratch::new("per-leg-child");
    let only_gsc = |t: &str| t.replacen("type = GaitStateController", "type = GaitStateController\n\t\tsymmetric = 0", 1);
    let sc = gaitsim::scenario::load(published_copy(&dir, only_gsc).to_str().unwrap()).unwrap();
    let thresholds = sc.params.names().iter().filter(|n| n.starts_with("leg0_l.") || n.starts_with("leg1_r.")).count();
    assert!(thresholds >= 2 && thresholds % 2 == 0, "{thresholds}");
    assert_eq!(sc.params.len(), 90 + thresholds / 2, "the reflexes stay shared");
    assert!(sc.params.names().iter().any(|n| n == "S00110.soleus.KF"));
}

/// Our healthy scenario written with `symmetric: false` and seeded from its symmetric
/// solution (each parameter copied to both legs) walks the same 30 s bit for bit.
#[test]
fn a_per_leg_copy_of_a_symmetric_solution_walks_bit_identically() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = common::Scratch::new("per-leg-yaml");
    let ctrl = std::fs::read_to_string(root.join("scenarios/ong2019/controller.yaml")).unwrap();
    let ctrl = if ctrl.contains("\nsymmetric: true") { ctrl.replace("\nsymmetric: true", "\nsymmetric: false") } else { format!("symmetric: false\n{ctrl}") };
    std::fs::write(dir.join("controller.yaml"), ctrl).unwrap();
    let sym_path = root.join("scenarios/ong2019/healthy_self_selected.yaml");
    let text = std::fs::read_to_string(&sym_path).unwrap()
        .replace("../../models/ong2019.yaml", &root.join("models/ong2019.yaml").display().to_string())
        .replace("file: published/", &format!("file: {}/", root.join("scenarios/ong2019/published").display()))
        .replace("include: controller.yaml", &format!("include: {}", dir.join("controller.yaml").display()));
    std::fs::write(dir.join("per_leg.yaml"), text).unwrap();
    let sym = gaitsim::scenario::load(sym_path.to_str().unwrap()).unwrap();
    let asym = gaitsim::scenario::load(dir.join("per_leg.yaml").to_str().unwrap()).unwrap();
    assert_eq!(asym.params.len(), 16 + 2 * 74);
    let par = root.join("results/ong2019/healthy_self_selected/best.par");
    let entries = gaitsim::io::par::read_par(par.to_str().unwrap()).unwrap();
    let xs = gaitsim::io::par::values_from_par("best.par", &entries, &sym.params).unwrap().0;
    let (xa, cov) = gaitsim::io::par::values_from_par("best.par", &entries, &asym.params).unwrap();
    assert_eq!(cov.from_symmetric, 148);
    let (a, s) = (gaitsim::rollout::rollout(&asym, &xa), gaitsim::rollout::rollout(&sym, &xs));
    assert!(!s.fell && s.steps > 20, "the symmetric solution walks: {s:?}");
    assert_eq!((a.distance.to_bits(), a.steps, a.terms.total.to_bits()), (s.distance.to_bits(), s.steps, s.terms.total.to_bits()),
        "{} m J {} against {} m J {}", a.distance, a.terms.total, s.distance, s.terms.total);
}

/// `name` with its sides swapped: `_r`/`_l` where a name part ends (before `.`, `-`, `_` or
/// the end) and SCONE's leg prefixes `leg1_r.`/`leg0_l.`.
fn mirrored(name: &str) -> String {
    let s = name.replace("leg1_r.", "\u{1}").replace("leg0_l.", "\u{2}");
    let b = s.as_bytes();
    let mut out = String::new();
    let mut i = 0;
    while i < b.len() {
        let ends = |j: usize| j >= b.len() || matches!(b[j], b'.' | b'-' | b'_');
        if b[i] == b'_' && i + 1 < b.len() && (b[i + 1] == b'r' || b[i + 1] == b'l') && ends(i + 2) {
            out.push_str(if b[i + 1] == b'r' { "_l" } else { "_r" });
            i += 2;
        } else {
            out.push(b[i] as char);
            i += 1;
        }
    }
    out.replace('\u{1}', "leg0_l.").replace('\u{2}', "leg1_r.")
}

/// Mirror symmetry of model, controller and deficits: a weak right soleus with per-leg
/// parameters that differ between the legs, and its mirror (the weakness on the left, every
/// per-leg parameter and the initial state with its sides swapped), give the same rollout
/// with left and right swapped: every coordinate, speed and activation to 1e-9 over 2 s.
#[test]
fn a_unilateral_deficit_and_its_mirror_give_mirrored_gaits() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = common::Scratch::new("mirror");
    let ctrl = std::fs::read_to_string(root.join("scenarios/ong2019/controller.yaml")).unwrap().replace("\nsymmetric: true", "\nsymmetric: false");
    std::fs::write(dir.join("controller.yaml"), ctrl).unwrap();
    let sto = std::fs::read_to_string(root.join("scenarios/ong2019/published/import/initializations/f0918_init_walk_20170205.sto")).unwrap();
    let mut lines: Vec<String> = sto.lines().map(str::to_string).collect();
    let h = lines.iter().position(|l| l.starts_with("time")).unwrap();
    lines[h] = lines[h].split('\t').map(|c| mirrored(c.trim())).collect::<Vec<_>>().join("\t");
    std::fs::write(dir.join("init_mirrored.sto"), lines.join("\n") + "\n").unwrap();
    let scenario = |side: &str, init: &str| {
        let text = std::fs::read_to_string(root.join("scenarios/ong2019/healthy_self_selected.yaml")).unwrap()
            .replace("../../models/ong2019.yaml", &root.join("models/ong2019.yaml").display().to_string())
            .replace("file: published/import/initializations/f0918_init_walk_20170205.sto", &format!("file: {init}"))
            .replace("include: controller.yaml", &format!("include: {}", dir.join("controller.yaml").display()))
            .replace("initial_state:", &format!("deficits:\n  - {{muscle: soleus, side: {side}, max_isometric_force: 0.5}}\ninitial_state:"))
            .replace("duration: 30", "duration: 2");
        let p = dir.join(format!("{side}.yaml"));
        std::fs::write(&p, text).unwrap();
        gaitsim::scenario::load(p.to_str().unwrap()).unwrap()
    };
    let original = root.join("scenarios/ong2019/published/import/initializations/f0918_init_walk_20170205.sto").display().to_string();
    let (a, b) = (scenario("right", &original), scenario("left", &dir.join("init_mirrored.sto").display().to_string()));
    let par = root.join("results/ong2019/healthy_self_selected/best.par");
    let entries = gaitsim::io::par::read_par(par.to_str().unwrap()).unwrap();
    let mut xa = gaitsim::io::par::values_from_par("best.par", &entries, &a.params).unwrap().0;
    let names = a.params.names();
    for (i, n) in names.iter().enumerate() {
        if mirrored(n) != *n && (n.contains("_r.") || n.contains("_r-") || n.ends_with("_r")) {
            let p = &a.params.params[i];
            xa[i] = (xa[i] + 0.05 * p.std).clamp(p.min, p.max); // the right leg's own values
        }
    }
    let xb: Vec<f64> = names.iter().map(|n| xa[a.params.index_of(&mirrored(n)).unwrap_or_else(|| panic!("{n} has no mirror"))]).collect();
    let run = |sc: &gaitsim::scenario::Scenario, x: &[f64]| {
        let mut rows: Vec<Vec<f64>> = Vec::new();
        let mut r = gaitsim::rollout::Rollout::new(sc, x);
        let n = sc.model.ndof();
        let mut see = |st: &State, _: &ControllerState| rows.push(st.q.iter().take(n).chain(st.u.iter().take(n)).chain(st.activation.iter()).copied().collect());
        while r.step_observed(&mut see) {}
        (rows, r.summary())
    };
    let ((ra, sa), (rb, sb)) = (run(&a, &xa), run(&b, &xb));
    assert!(sa.steps >= 2 && ra.len() == rb.len() && sa.fell == sb.fell, "{sa:?} against {sb:?}");
    let m = &a.model;
    let cols: Vec<String> = m.coordinates.iter().map(|c| c.name.clone()).chain(m.coordinates.iter().map(|c| format!("{}_u", c.name)))
        .chain(m.muscles.iter().map(|x| x.name.clone())).collect();
    let mirror_col: Vec<usize> = cols.iter().map(|c| cols.iter().position(|d| *d == mirrored(c)).unwrap()).collect();
    let mut worst = (0.0f64, String::new());
    for (k, (ya, yb)) in ra.iter().zip(&rb).enumerate() {
        for (j, &mj) in mirror_col.iter().enumerate() {
            let d = (ya[j] - yb[mj]).abs();
            if d > worst.0 {
                worst = (d, format!("{} at step {k}", cols[j]));
            }
        }
    }
    assert!(worst.0 < 1e-9, "largest mirror difference {} ({})", worst.0, worst.1);
    // and the deficit made the gait asymmetric: the mirror is not the identity
    let hip = cols.iter().position(|c| c == "hip_flexion_r").unwrap();
    assert!(ra.iter().zip(&rb).any(|(x, y)| (x[hip] - y[hip]).abs() > 1e-3), "the two gaits differ");
}
