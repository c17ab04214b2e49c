//! Actuation stage: tendon forces and fiber velocities of every muscle, and their
//! generalized forces. Reads activations, fiber and MTU lengths; writes `fiber`, `muscle_torque`.

use super::position::{kinematics, muscle_geometry};
use super::State;
use crate::model::{Model, MuscleModel, VecN};
use crate::muscle;

/// Set every fiber to the length that balances its tendon, as OpenSim's equilibrateMuscles:
/// Thelen muscles share the MTU lengthening speed between fiber and tendon, m2012fast
/// (Millard) fibers balance at zero velocity.
pub fn equilibrate_fibers(model: &Model, st: &mut State) {
    kinematics(model, st);
    muscle_geometry(model, st);
    for (mi, m) in model.muscles.iter().enumerate() {
        let (a, l) = (st.activation[mi], st.mtu_length[mi]);
        st.fiber_length[mi] = match model.muscle_model {
            MuscleModel::Thelen2003 => muscle::equilibrium_fiber_length_moving(m, a, l, st.mtu_speed[mi]),
            MuscleModel::M2012Fast => muscle::equilibrium_fiber_length(model.muscle_model, m, a, l),
        };
    }
}

/// Stage 3: tendon forces, fiber velocities and their slopes (for the stiff-fiber update).
pub(crate) fn muscle_forces(model: &Model, st: &mut State) {
    st.muscle_torque = VecN::zeros();
    if !model.rigid_tendon {
        // pennation of every muscle first: short independent chains the core overlaps
        for (mi, m) in model.muscles.iter().enumerate() {
            st.pennated[mi] = muscle::pennate(m, st.fiber_length[mi], st.mtu_length[mi]);
        }
    }
    for (mi, m) in model.muscles.iter().enumerate() {
        let a = st.activation[mi];
        let f = if model.rigid_tendon {
            let (f, l) = muscle::eval_rigid(model.muscle_model, m, a, st.mtu_length[mi], st.mtu_speed[mi]);
            st.fiber_length[mi] = l;
            f
        } else {
            muscle::eval_pennated(model.muscle_model, m, a, st.pennated[mi])
        };
        st.fiber[mi] = f;
        for &j in &m.crossed {
            st.muscle_torque[j] -= f.tendon_force * st.dl_dq[mi][j];
        }
    }
}
