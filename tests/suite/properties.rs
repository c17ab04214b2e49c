//! Property tests: the engine's invariants over random states, not a few chosen ones, and
//! the files' round trips over random values. Each property draws its cases afresh per run
//! (proptest shrinks a failure to a minimal case and prints it).

use crate::common;

use gaitsim::engine::{self, mechanical_energy, State};
use gaitsim::model::{Integrator, Model};
use proptest::prelude::*;

/// The ong2019 model with nothing that adds or removes energy: no muscles, no contact, no
/// ligaments (their springs are conservative, but their damping is not).
fn conservative_model() -> Model {
    let mut m = common::model("ong2019");
    m.muscles.clear();
    m.spheres.clear();
    m.ligaments.clear();
    m.integrator = Integrator::Rk4;
    m
}

/// A state from `unit` numbers in [0, 1): each coordinate within its range, each speed
/// within +-`speed` (rad/s or m/s).
fn state_from(m: &Model, unit_q: &[f64], unit_u: &[f64], speed: f64) -> State {
    let mut st = State::new(m);
    for (i, c) in m.coordinates.iter().enumerate() {
        st.q[i] = c.range[0] + unit_q[i] * (c.range[1] - c.range[0]);
        st.u[i] = (2.0 * unit_u[i] - 1.0) * speed;
    }
    st
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// With damping, contact and muscles off, total mechanical energy stays within RK4's
    /// error over 1 s from a random state within the joint ranges: at 0.5 ms the error is
    /// O(h^4), far below 1e-6 of the energy that moves.
    #[test]
    fn energy_is_conserved_from_random_states(unit_q in prop::collection::vec(0.0..1.0f64, 9), unit_u in prop::collection::vec(0.0..1.0f64, 9)) {
        let m = conservative_model();
        let mut st = state_from(&m, &unit_q, &unit_u, 2.0);
        let (k0, p0) = mechanical_energy(&m, &mut st);
        let dt = 0.0005;
        let (mut k, mut p) = (k0, p0);
        let mut swing: f64 = 0.0;
        for _ in 0..2000 {
            engine::step(&m, &mut st, dt);
            (k, p) = mechanical_energy(&m, &mut st);
            swing = swing.max((k - k0).abs());
        }
        let scale = k0 + swing + 1.0;
        prop_assert!(!st.diverged);
        prop_assert!(((k + p) - (k0 + p0)).abs() < 1e-6 * scale, "energy {} -> {} (kinetic {k0} -> {k})", k0 + p0, k + p);
    }

    /// The model's equations are mirror-symmetric: the accelerations of a random state with
    /// its left and right swapped (coordinates, speeds, muscle activations and fiber lengths)
    /// are the accelerations of the state, swapped. Contact and muscles included.
    #[test]
    fn swapping_left_and_right_swaps_the_accelerations(unit_q in prop::collection::vec(0.0..1.0f64, 9), unit_u in prop::collection::vec(0.0..1.0f64, 9),
        act in prop::collection::vec(0.01..1.0f64, 18), drop in 0.0..0.1f64) {
        let m = common::model("ong2019");
        let mut st = state_from(&m, &unit_q, &unit_u, 1.0);
        gaitsim::scenario::start::place_on_ground(&m, &mut st);
        // lowered into the ground a little, so that both feet may carry load
        st.q[m.coordinate_index("pelvis_ty").unwrap()] -= drop;
        st.activation.copy_from_slice(&act);
        st.excitation.copy_from_slice(&act);
        engine::equilibrate_fibers(&m, &mut st);
        let cpair = pairs(m.coordinates.iter().map(|c| c.name.as_str()).collect());
        let mpair = pairs(m.muscles.iter().map(|c| c.name.as_str()).collect());
        let mut mirrored = st.clone();
        for (i, &j) in cpair.iter().enumerate() {
            mirrored.q[i] = st.q[j];
            mirrored.u[i] = st.u[j];
        }
        for (i, &j) in mpair.iter().enumerate() {
            mirrored.activation[i] = st.activation[j];
            mirrored.excitation[i] = st.excitation[j];
            mirrored.fiber_length[i] = st.fiber_length[j];
        }
        engine::forward(&m, &mut st);
        engine::forward(&m, &mut mirrored);
        let (a, b) = (st.accelerations(), mirrored.accelerations());
        let scale = 1.0 + a.iter().take(m.ndof()).map(|x| x.abs()).fold(0.0, f64::max);
        for (i, &j) in cpair.iter().enumerate() {
            prop_assert!((b[i] - a[j]).abs() < 1e-9 * scale, "{}: {} mirrored, {} of {}", m.coordinates[i].name, b[i], a[j], m.coordinates[j].name);
        }
    }

    /// A .par file written with random values reads back exactly, bit for bit.
    #[test]
    fn par_files_round_trip_exactly(unit in prop::collection::vec(0.0..1.0f64, 90), std in prop::collection::vec(1e-9..10.0f64, 90)) {
        let sc = healthy();
        let set = &sc.params;
        let x: Vec<f64> = set.params.iter().zip(&unit).map(|(p, u)| p.min + u * (p.max - p.min)).collect();
        let text = gaitsim::io::par::format_par(set, &x, &x, &std);
        let entries = gaitsim::io::par::parse_par("random.par", &text).unwrap();
        let (back, _) = gaitsim::io::par::values_from_par("random.par", &entries, set).unwrap();
        prop_assert_eq!(back.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), x.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
        let stds: Vec<u64> = entries.iter().map(|e| e.std.unwrap().to_bits()).collect();
        prop_assert_eq!(stds, std.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
    }

    /// A deficit within its allowed range on any muscle and side loads, and the scenario then
    /// runs without a panic to a defined J (a fall is fine: the deficit may be severe).
    #[test]
    fn any_allowed_deficit_loads_and_runs(muscle in 0usize..9, side in 0usize..3, property in 0usize..3, unit in 0.0..1.0f64) {
        let muscles = ["hamstrings", "bifemsh", "glut_max", "iliopsoas", "rect_fem", "vasti", "gastroc", "soleus", "tib_ant"];
        let (name, lo, hi) = [("max_isometric_force", 1e-3, 10.0), ("optimal_fiber_length", 0.1, 2.0), ("tendon_slack_length", 0.5, 2.0)][property];
        let factor = lo + unit * (hi - lo);
        let dir = common::Scratch::new("random-deficit");
        let root = env!("CARGO_MANIFEST_DIR");
        let text = format!("base: {root}/scenarios/ong2019/healthy_self_selected.yaml\nname: d\nsimulation: {{duration: 0.3}}\n\
            deficits:\n  - {{muscle: {}, side: {}, {name}: {factor}}}\n", muscles[muscle], ["right", "left", "both"][side]);
        let path = dir.join("d.yaml");
        std::fs::write(&path, text).unwrap();
        let sc = gaitsim::scenario::load(path.to_str().unwrap());
        prop_assert!(sc.is_ok(), "refused: {:?}", sc.err().map(|e| e.to_string()));
        let sc = sc.unwrap();
        let r = gaitsim::rollout::rollout(&sc, &sc.params.means());
        prop_assert!(r.terms.total.is_finite() && r.duration > 0.0, "{factor} x {name}: J {} after {} s", r.terms.total, r.duration);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 8, ..ProptestConfig::default() })]

    /// `convert` of a `.scone` and loading the YAML it writes gives a bit-identical rollout,
    /// for random variants of the published top file (duration, initial load, offsets, the
    /// integrator's accuracy) and random parameters within their bounds.
    #[test]
    fn converted_scone_rolls_out_bit_identically(duration in 0.2..0.5f64, load in 0.2..1.0f64, offset_std in 0.0..0.05f64,
        accuracy_exp in -4.0..-2.0f64, unit in prop::collection::vec(0.0..1.0f64, 90)) {
        let dir = common::Scratch::new("convert-property");
        let published = dir.join("published");
        common::copy_tree(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/ong2019/published"), &published);
        let top = std::fs::read_to_string(published.join("Unimpaired_model.scone")).unwrap()
            .replace("max_duration = 20", &format!("max_duration = {duration}"))
            .replace("<< import/ModelAndIntegrationSettings.scone >>", &format!("<< import/ModelAndIntegrationSettings.scone >>\n\
                initial_load = {load}\ninitial_state_offset = 0~{offset_std}<-0.5,0.5>\nintegration_accuracy = {}", 10f64.powf(accuracy_exp)));
        let scone = published.join("variant.scone");
        std::fs::write(&scone, top).unwrap();
        let out = dir.join("converted");
        gaitsim::convert::convert(scone.to_str().unwrap(), &out, false).unwrap();
        let a = gaitsim::scenario::load(scone.to_str().unwrap()).unwrap();
        let b = gaitsim::scenario::load(out.join("variant.yaml").to_str().unwrap()).unwrap();
        prop_assert_eq!(a.params.names(), b.params.names());
        let x: Vec<f64> = a.params.params.iter().zip(&unit).map(|(p, u)| p.min + u * (p.max - p.min)).collect();
        let (ra, rb) = (gaitsim::rollout::rollout(&a, &x), gaitsim::rollout::rollout(&b, &x));
        prop_assert!(ra.duration > 0.0);
        prop_assert_eq!(ra.duration.to_bits(), rb.duration.to_bits());
        prop_assert_eq!(ra.terms.total.to_bits(), rb.terms.total.to_bits());
        prop_assert_eq!(ra.distance.to_bits(), rb.distance.to_bits());
    }
}

/// The healthy self-selected scenario (90 parameters).
fn healthy() -> gaitsim::scenario::Scenario {
    gaitsim::scenario::load(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/ong2019/healthy_self_selected.yaml")).unwrap()
}

/// For each name, the index of its mirror (`_r` and `_l` swapped; itself without a side).
fn pairs(names: Vec<&str>) -> Vec<usize> {
    names.iter().map(|n| {
        let mirror = if let Some(b) = n.strip_suffix("_r") { format!("{b}_l") } else if let Some(b) = n.strip_suffix("_l") { format!("{b}_r") } else { n.to_string() };
        names.iter().position(|m| *m == mirror).unwrap_or_else(|| panic!("{n} has no mirror"))
    }).collect()
}
