//! Gait analysis: event detection on a synthetic ground reaction, the RMSE and NCC
//! definitions on hand-made curves, and the sign conventions of angles and moments.

use crate::common;

use gaitsim::analysis::{self, contacts, events, ncc, rmse_sd, Options, Trajectory};
use std::collections::HashMap;

/// Vertical GRF of a foot: contact from strike to strike + stance, a heel bump that drops
/// below threshold for 10 ms in mid-stance (must not count as a step).
fn synthetic_grf(t: &[f64], period: f64, phase: f64, stance: f64) -> Vec<f64> {
    t.iter().map(|&x| {
        let c = ((x - phase) / period).rem_euclid(1.0) * period;
        if c < stance {
            let mid = (c - 0.3 * stance).abs() < 0.005;
            if mid { 1.0 } else { 600.0 }
        } else {
            0.0
        }
    }).collect()
}

#[test]
fn events_on_a_synthetic_ground_reaction() {
    let dt = 0.001;
    let t: Vec<f64> = (0..10000).map(|i| i as f64 * dt).collect();
    let (period, stance) = (1.1, 0.66);
    let r = synthetic_grf(&t, period, 0.2, stance);
    let l = synthetic_grf(&t, period, 0.2 + period / 2.0, stance);
    let ev = events(&t, [&r, &l], 15.0, 2);
    // strikes at 0.2 + k period (right), first strike after t = 0
    for (k, s) in ev[0].strikes.iter().enumerate() {
        assert!((s - (0.2 + k as f64 * period)).abs() < 1.5 * dt, "strike {k} at {s}");
    }
    for (k, o) in ev[0].offs.iter().enumerate() {
        let expected = 0.2 + stance + k as f64 * period;
        assert!((o - expected).abs() < 1.5 * dt, "foot off {k} at {o}, expected {expected}");
    }
    assert_eq!(ev[0].strikes.len(), 9, "the 10 ms dip in stance is not a step");
    // skipping 2 steps: cycles start at the third strike of either leg (right at 1.3 s)
    assert!((ev[0].cycles[0].strike - 1.3).abs() < 2.0 * dt, "{:?}", ev[0].cycles[0]);
    assert!(ev[0].cycles.iter().all(|c| ((c.off - c.strike) / (c.next - c.strike) - 0.6).abs() < 0.01));
    // contacts: the dip is merged, a 20 ms touch is dropped
    let mut y = vec![0.0; 1000];
    for v in y.iter_mut().take(520).skip(500) { *v = 100.0; }
    for v in y.iter_mut().take(900).skip(600) { *v = 100.0; }
    let tt: Vec<f64> = (0..1000).map(|i| i as f64 * dt).collect();
    let c = contacts(&tt, &y, 10.0, 0.05, 0.05);
    assert_eq!(c.len(), 1, "{c:?}");
    assert!((c[0].0 - 0.6).abs() < 2.0 * dt && (c[0].1 - 0.9).abs() < 2.0 * dt, "an isolated 20 ms touch is no contact: {c:?}");
    // a 30 ms lift inside a contact is merged into it
    for v in y.iter_mut().take(730).skip(700) { *v = 0.0; }
    let c = contacts(&tt, &y, 10.0, 0.05, 0.05);
    assert_eq!(c.len(), 1, "{c:?}");
}

#[test]
fn rmse_in_sd_units_and_ncc() {
    let n = 101;
    let mean: Vec<f64> = (0..n).map(|i| (i as f64 / 100.0 * std::f64::consts::TAU).sin()).collect();
    let sd = vec![0.5; n];
    // offset by one SD everywhere: RMSE exactly 1, NCC exactly 1 (shape identical)
    let sim: Vec<f64> = mean.iter().map(|v| v + 0.5).collect();
    assert!((rmse_sd(&sim, &mean, &sd) - 1.0).abs() < 1e-12);
    assert!((ncc(&sim, &mean) - 1.0).abs() < 1e-12);
    // scaled copy: NCC 1; inverted: -1; RMSE of a perfect match 0
    let scaled: Vec<f64> = mean.iter().map(|v| 3.0 * v).collect();
    assert!((ncc(&scaled, &mean) - 1.0).abs() < 1e-12);
    let inv: Vec<f64> = mean.iter().map(|v| -v).collect();
    assert!((ncc(&inv, &mean) + 1.0).abs() < 1e-12);
    assert_eq!(rmse_sd(&mean, &mean, &sd), 0.0);
    // a quarter-cycle shift of a sine: NCC 0 (orthogonal over a full period)
    let shifted: Vec<f64> = (0..n).map(|i| (i as f64 / 100.0 * std::f64::consts::TAU).cos()).collect();
    assert!(ncc(&shifted[..100], &mean[..100]).abs() < 1e-9);
    // Z = 2 over half the cycle, 0 elsewhere: RMSE = sqrt(0.5 * 4)
    let half: Vec<f64> = (0..100).map(|i| if i < 50 { mean[i] + 1.0 } else { mean[i] }).collect();
    assert!((rmse_sd(&half, &mean[..100], &sd[..100]) - 2f64.sqrt()).abs() < 1e-12);
}

/// A trajectory of the model standing still in a chosen pose, with chosen joint moments, and
/// 1 s strides with foot strikes at 0.05 s (right) and 0.55 s (left) and stance `stance`
/// (right, left) seconds long.
fn standing_trajectory(model: &gaitsim::model::Model, stance: [f64; 2]) -> Trajectory {
    let dt = 0.002;
    let n = 3000;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let mut cols: HashMap<String, Vec<f64>> = HashMap::new();
    cols.insert("time".into(), t.clone());
    let konst = |v: f64| vec![v; n];
    for c in &model.coordinates {
        cols.insert(c.name.clone(), konst(0.0));
    }
    // 20 deg hip flexion, 30 deg knee flexion (knee_angle negative), 10 deg dorsiflexion,
    // pelvis tilted 5 deg forward (pelvis_tilt negative)
    for s in ["r", "l"] {
        cols.insert(format!("hip_flexion_{s}"), konst(20f64.to_radians()));
        cols.insert(format!("knee_angle_{s}"), konst(-30f64.to_radians()));
        cols.insert(format!("ankle_angle_{s}"), konst(10f64.to_radians()));
        // generalized forces: hip flexor -> negative extension moment; knee extensor;
        // ankle plantarflexor (negative ankle_angle force)
        cols.insert(format!("hip_flexion_{s}.moment"), konst(-0.5 * model.total_mass));
        cols.insert(format!("knee_angle_{s}.moment"), konst(0.25 * model.total_mass));
        cols.insert(format!("ankle_angle_{s}.moment"), konst(-1.5 * model.total_mass));
        cols.insert(format!("grf_{s}.x"), konst(0.1 * model.total_mass * 9.80665));
    }
    cols.insert("pelvis_tilt".into(), konst(-5f64.to_radians()));
    cols.insert("com.x".into(), t.iter().map(|x| 1.2 * x).collect());
    let bw = model.total_mass * model.gravity.norm();
    let gait = |phase: f64, stance: f64| -> Vec<f64> { t.iter().map(|x| if ((x - phase) / 1.0).rem_euclid(1.0) < stance { bw } else { 0.0 }).collect() };
    cols.insert("grf_r.y".into(), gait(0.05, stance[0]));
    cols.insert("grf_l.y".into(), gait(0.55, stance[1]));
    Trajectory { file: "synthetic".into(), columns: cols }
}

/// Units and signs end to end, on the standing trajectory with 60 % stance on both sides.
#[test]
fn unit_and_sign_conventions() {
    let model = common::model("ong2019");
    let tr = standing_trajectory(&model, [0.6, 0.6]);
    let a = analysis::analyse(&tr, &model, &Options { skip_steps: 1, ..Default::default() }, None).unwrap();
    let at = |name: &str, i: usize| a.curves[name][2].0[i];
    assert!((at("hip_flexion", 50) - 20.0).abs() < 1e-9);
    assert!((at("knee_flexion", 50) - 30.0).abs() < 1e-9, "knee flexion positive");
    assert!((at("ankle_dorsiflexion", 50) - 10.0).abs() < 1e-9);
    assert!((at("pelvic_tilt", 50) - 5.0).abs() < 1e-9, "anterior tilt positive");
    assert!((at("hip_extension_moment", 50) - 0.5).abs() < 1e-9, "internal hip extensor moment positive, N m/kg");
    assert!((at("knee_extension_moment", 50) - 0.25).abs() < 1e-9);
    assert!((at("ankle_plantarflexion_moment", 50) - 1.5).abs() < 1e-9, "plantarflexor positive");
    assert!((at("grf_vertical", 10) - 1.0).abs() < 1e-9, "body weights");
    let st: HashMap<_, _> = a.spatiotemporal.iter().map(|(k, v, _)| (k.as_str(), *v)).collect();
    assert!((st["speed"] - 1.2).abs() < 1e-6, "{}", st["speed"]);
    assert!((st["stride_time"] - 1.0).abs() < 0.02);
    assert!((st["stance"] - 60.0).abs() < 2.0);
    assert!((st["double_support"] - 20.0).abs() < 2.0, "{}", st["double_support"]);
    assert!((st["cadence"] - 120.0).abs() < 3.0);
    // Ong's hip offset is an option, not hidden
    let b = analysis::analyse(&tr, &model, &Options { skip_steps: 1, hip_offset_deg: 11.6, ..Default::default() }, None).unwrap();
    assert!((b.curves["hip_flexion"][2].0[50] - 31.6).abs() < 1e-9);
    // the nearest normative group for 1.2 m/s on this leg is the free-speed group
    assert_eq!(a.reference.as_ref().unwrap().name, "Free");
}

/// Each side on its own: with 0.6 s of stance on the right and 0.5 s on the left, the
/// right's stance, the left's swing and the right's single support (the left's swing) come
/// out per side, and Robinson et al.'s symmetry index is 100 (R - L) / (0.5 (R + L)); the
/// plantarflexion moment, equal on both sides, has index 0, and the heels, side by side,
/// make no step.
#[test]
fn each_side_is_measured_on_its_own() {
    let model = common::model("ong2019");
    let tr = standing_trajectory(&model, [0.6, 0.5]);
    let a = analysis::analyse(&tr, &model, &Options { skip_steps: 1, ..Default::default() }, None).unwrap();
    let side = |k: &str| a.sides.iter().find(|m| m.measure == k).unwrap_or_else(|| panic!("no {k}"));
    let means = |k: &str| (side(k).right.as_ref().unwrap().mean, side(k).left.as_ref().unwrap().mean);
    let close = |(r, l): (f64, f64), (er, el): (f64, f64), tol: f64, k: &str| {
        assert!((r - er).abs() < tol && (l - el).abs() < tol, "{k}: right {r}, left {l}; expected {er}, {el}");
    };
    close(means("stance_time"), (0.6, 0.5), 0.005, "stance");
    close(means("swing_time"), (0.4, 0.5), 0.005, "swing");
    close(means("single_support_time"), (0.5, 0.4), 0.005, "single support");
    // 0.1 BW forward over each stance
    close(means("push_off_impulse"), (0.06, 0.05), 0.001, "push-off impulse");
    close(means("step_length"), (0.0, 0.0), 1e-12, "step length");
    let si = side("stance_time").symmetry_index.unwrap();
    let (r, l) = means("stance_time");
    assert!((si - 100.0 * (r - l) / (0.5 * (r + l))).abs() < 1e-12 && (si - 18.18).abs() < 1.0, "stance SI {si} %");
    assert!(side("peak_ankle_plantarflexion_moment").symmetry_index.unwrap().abs() < 1e-9);
    // angles are on an interval scale: a difference, no index
    let knee = side("peak_knee_flexion_stance");
    assert!(knee.symmetry_index.is_none() && knee.difference.unwrap().abs() < 1e-9);
}

/// The healthy self-selected result, a symmetric controller on a symmetric model, walks
/// with every side difference within its cycle-to-cycle spread.
#[test]
fn a_symmetric_gait_has_no_asymmetry_beyond_its_cycle_spread() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = common::Scratch::new("symmetric-gait");
    let result = root.join("results/ong2019/healthy_self_selected").display().to_string();
    let (tr, sc, cot) = gaitsim::results::resolve_result(&result, &dir.join("evaluate"), &|_| {}).unwrap();
    let a = analysis::analyse(&tr, &sc.model, &Options::default(), cot).unwrap();
    assert_eq!(a.sides.len(), gaitsim::analysis::asymmetry::SIDE_MEASURES.len());
    for m in &a.sides {
        let (d, spread) = (m.difference.unwrap(), m.difference_spread.unwrap());
        assert!(m.right.as_ref().unwrap().n >= 10 && m.left.as_ref().unwrap().n >= 10, "{}: too few cycles", m.measure);
        assert!(d.abs() <= spread, "{}: right - left = {d} {}, beyond the cycle spread {spread}", m.measure, m.unit);
        if let Some(si) = m.symmetry_index {
            assert!(si.abs() < 5.0, "{}: symmetry index {si} %", m.measure);
        }
    }
}
