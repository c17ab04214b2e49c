//! Path geometry: analytic moment arms against finite differences of path length.

use crate::common::model;
use gaitsim::engine::{kinematics, muscle_geometry, State};

fn check_model(name: &str) {
    let m = model(name);
    let mut st = State::new(&m);
    let poses = [
        [("hip_flexion", 0.3), ("knee_angle", -0.5), ("ankle_angle", 0.1)],
        [("hip_flexion", -0.2), ("knee_angle", -1.2), ("ankle_angle", -0.3)],
        [("hip_flexion", 0.9), ("knee_angle", -0.1), ("ankle_angle", 0.25)],
    ];
    let mut checked = 0;
    for pose in poses {
        st.q = m.default_q();
        for (c, v) in pose {
            for s in ["r", "l"] {
                st.q[m.coordinate_index(&format!("{c}_{s}")).unwrap()] = v;
            }
        }
        kinematics(&m, &mut st);
        muscle_geometry(&m, &mut st);
        let base_dl = st.dl_dq.clone();
        let q0 = st.q;
        for (mi, mu) in m.muscles.iter().enumerate() {
            for &j in &mu.crossed {
                let h = 1e-6;
                st.q = q0;
                st.q[j] += h;
                kinematics(&m, &mut st);
                muscle_geometry(&m, &mut st);
                let lp = st.mtu_length[mi];
                st.q = q0;
                st.q[j] -= h;
                kinematics(&m, &mut st);
                muscle_geometry(&m, &mut st);
                let lm = st.mtu_length[mi];
                let fd = (lp - lm) / (2.0 * h);
                assert!((fd - base_dl[mi][j]).abs() < 1e-6, "{name} {}: d l/d {} analytic {} vs fd {fd}", mu.name, m.coordinates[j].name, base_dl[mi][j]);
                checked += 1;
            }
        }
        // lengths do not depend on the pelvis (internal forces only)
        st.q = q0;
        kinematics(&m, &mut st);
        muscle_geometry(&m, &mut st);
        let l0 = st.mtu_length.clone();
        for c in ["pelvis_tx", "pelvis_ty", "pelvis_tilt"] {
            st.q[m.coordinate_index(c).unwrap()] += 0.3;
        }
        kinematics(&m, &mut st);
        muscle_geometry(&m, &mut st);
        for (a, b) in l0.iter().zip(st.mtu_length.iter()) {
            assert!((a - b).abs() < 1e-12);
        }
    }
    assert!(checked >= 3 * 24, "{name}: only {checked} moment arms checked");
}

#[test]
fn moment_arms_match_finite_differences_gait10dof18musc() {
    check_model("gait10dof18musc");
}

#[test]
fn moment_arms_match_finite_differences_ong2019() {
    check_model("ong2019");
}

#[test]
fn moment_arms_match_finite_differences_h0918v3() {
    check_model("h0918v3");
}

#[test]
fn moment_arm_signs_follow_anatomy() {
    // OpenSim convention: moment arm = -dl/dq; hip flexion positive, knee flexion negative,
    // ankle dorsiflexion positive.
    let m = model("ong2019");
    let mut st = State::new(&m);
    kinematics(&m, &mut st);
    muscle_geometry(&m, &mut st);
    let r = |mus: &str, c: &str| -st.dl_dq[m.muscle_index(mus).unwrap()][m.coordinate_index(c).unwrap()];
    assert!(r("iliopsoas_r", "hip_flexion_r") > 0.0);
    assert!(r("glut_max_r", "hip_flexion_r") < 0.0);
    assert!(r("vasti_r", "knee_angle_r") > 0.0, "vasti extend the knee (knee_angle positive = extension)");
    assert!(r("bifemsh_r", "knee_angle_r") < 0.0);
    assert!(r("soleus_r", "ankle_angle_r") < 0.0, "soleus plantarflexes");
    assert!(r("tib_ant_r", "ankle_angle_r") > 0.0);
    let soleus_ma = r("soleus_r", "ankle_angle_r").abs();
    assert!(soleus_ma > 0.03 && soleus_ma < 0.07, "soleus moment arm {soleus_ma} m");
}
