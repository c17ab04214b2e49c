//! Passive stage: sphere-ground contact (Hunt-Crossley, Simbody friction) and joint
//! ligaments. Reads `seg`, q, u; writes `grf`, `sphere_force`, `ligament_torque`, `rhs`
//! and, for an implicit step, the iteration matrix.

use super::State;
use crate::contact::{friction_force, hunt_crossley};
use crate::model::{ContactSphere, Ligament, LigamentLaw, MatN, Model, VecN, MAX_DOF};
use nalgebra::Vector2;

/// A sphere's penetration of the ground and the point where its force acts (the middle of
/// the overlap, as in Simbody's HuntCrossleyForce), or None without contact. Needs kinematics.
#[inline]
pub fn sphere_contact(model: &Model, st: &State, s: &ContactSphere) -> Option<(f64, Vector2<f64>)> {
    let c = st.seg[s.segment].point(&s.pos);
    let depth = s.radius - (c.y - model.ground_height);
    (depth > 0.0).then(|| (depth, Vector2::new(c.x, model.ground_height - 0.5 * depth)))
}

/// Stage 4: sphere-ground contact. Adds generalized forces to `rhs` and, for the
/// linearly implicit step of size `h`, -h dF/dv - h^2 dF/dq to the iteration matrix `a`
/// (and the matching h dF/dq u to `rhs`), in its lower triangle (j <= i), all that the
/// solve reads. Only the dissipative part of dF/dv enters, so `a` stays positive definite.
pub(crate) fn contact_forces(model: &Model, st: &mut State, a: &mut MatN, h: f64) {
    st.grf = [Vector2::zeros(); 2];
    for (ci, s) in model.spheres.iter().enumerate() {
        let Some((depth, p)) = sphere_contact(model, st, s) else {
            st.sphere_force[ci] = Vector2::zeros();
            continue;
        };
        let k = &st.seg[s.segment];
        let v = k.point_velocity(&p);
        let (fn_, dfn_ddepth, dfn_drate) = hunt_crossley(s.stiffness, s.material.dissipation, depth, -v.y);
        let (ft, dft_dv) = friction_force(&s.material, v.x, fn_);
        let f = Vector2::new(ft, fn_);
        st.sphere_force[ci] = f;
        match s.side {
            1 => st.grf[0] += f,
            -1 => st.grf[1] += f,
            _ => {}
        }
        let cxx = dft_dv.min(0.0);
        let cyy = -dfn_drate; // rate = -v.y
        let kyy = -dfn_ddepth; // depth = r - y
        let wx = -h * cxx;
        let wy = -h * cyy - h * h * kyy;
        let deps = &model.segments[s.segment].dependencies;
        let mut jac = [Vector2::zeros(); MAX_DOF];
        for &i in deps {
            jac[i] = k.point_jacobian(&p, i);
        }
        for &i in deps {
            let ji = jac[i];
            st.rhs[i] += ji.dot(&f) + h * ji.y * kyy * v.y;
            if h > 0.0 {
                // the lower triangle only: the Cholesky solve reads nothing above it
                for &j in deps.iter().filter(|&&j| j <= i) {
                    let jj = jac[j];
                    a[(i, j)] += ji.x * wx * jj.x + ji.y * wy * jj.y;
                }
            }
        }
    }
}

/// Adds `sign` times sphere `ci`'s generalized contact force of the last evaluation to `q`:
/// J^T f at the point where `contact_forces` applies it, for analyses that take the contact
/// force apart from the rest (the stage itself also builds the implicit terms).
pub fn add_sphere_generalized_force(model: &Model, st: &State, ci: usize, sign: f64, q: &mut VecN) {
    let s = &model.spheres[ci];
    let Some((_, p)) = sphere_contact(model, st, s) else { return };
    let k = &st.seg[s.segment];
    for &j in &model.segments[s.segment].dependencies {
        q[j] += sign * k.point_jacobian(&p, j).dot(&st.sphere_force[ci]);
    }
}

/// Stage 5: ligament torques beyond coordinate ranges (docs/models.md): reads q, u; writes
/// `ligament_torque`, and the stiffness and damping of the linearly implicit step into `a`
/// and `rhs`.
pub(crate) fn ligament_forces(model: &Model, st: &mut State, a: &mut MatN, h: f64) {
    st.ligament_torque = VecN::zeros();
    for l in &model.ligaments {
        let i = l.coordinate;
        let (q, u) = (st.q[i], st.u[i]);
        if q >= l.range[0] && q <= l.range[1] {
            continue;
        }
        // torque, and its stiffness -dT/dq and damping -dT/du
        let (t, k, c) = ligament_torque(l, q, u);
        st.ligament_torque[i] += t;
        a[(i, i)] += h * c + h * h * k;
        st.rhs[i] -= h * k * u;
    }
}

/// One ligament's torque beyond its range and its stiffness and damping coefficients.
pub fn ligament_torque(l: &Ligament, q: f64, u: f64) -> (f64, f64, f64) {
    let excess = if q > l.range[1] { q - l.range[1] } else if q < l.range[0] { q - l.range[0] } else { return (0.0, 0.0, 0.0) };
    match l.law {
        LigamentLaw::Linear => (-l.stiffness * excess - l.damping * u, l.stiffness, l.damping),
        LigamentLaw::Proportional => {
            // k c |x| so damping grows with the elastic torque and never pulls into the limit
            let f = (1.0 + l.damping * u * excess.signum()).max(0.0);
            (-l.stiffness * excess * f, l.stiffness, if f > 0.0 { l.stiffness * l.damping * excess.abs() } else { 0.0 })
        }
        LigamentLaw::CoordinateLimit { lower_stiffness, transition } => {
            // OpenSim CoordinateLimitForce::calcLimitForce: K(q) = K Step(q) over the
            // transition outside the limit; damping c (K(q)/K) u.
            let (kk, x0) = if excess > 0.0 { (l.stiffness, l.range[1]) } else { (lower_stiffness, l.range[0]) };
            let (s, ds) = quintic_step(excess.abs() / transition);
            let t = -kk * s * (q - x0) - l.damping * s * u;
            (t, kk * (s + ds / transition * excess.abs()), l.damping * s)
        }
    }
}

/// Simbody's Function::Step from 0 to 1 over [0, 1]: 10x^3 - 15x^4 + 6x^5, and its slope.
#[inline]
pub(crate) fn quintic_step(x: f64) -> (f64, f64) {
    if x >= 1.0 {
        return (1.0, 0.0);
    }
    let x2 = x * x;
    (x2 * x * (10.0 + x * (6.0 * x - 15.0)), 30.0 * x2 * (1.0 - x) * (1.0 - x))
}
