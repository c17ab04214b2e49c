//! Reduced-coordinate planar multibody dynamics (after MuJoCo's engine_forward): stages
//! that are functions of `(&Model, &mut State)` in their own files, `evaluate` running them
//! in order, and one integrator dispatch (`integrate`).
//!
//! Pipeline per evaluation (each a plain function over `Model` and `State`):
//! kinematics -> muscle paths and moment arms -> fiber equilibrium (tendon forces) ->
//! contact -> ligaments -> mass matrix and bias -> solve. Controllers set
//! `State::excitation` before each step. Nothing in here allocates.
//!
//! Equations: M(q) u' = Q_muscle + Q_contact + Q_ligament + Q_gravity - C(q, u) with
//! M = sum_s [ m_s Jc_s^T Jc_s + I_s Jt_s^T Jt_s ] built from analytic segment Jacobians.

use crate::model::{MatN, Model, VecN, MAX_DOF};
use crate::muscle::FiberEval;
use nalgebra::{Matrix2, Vector2};

mod acceleration;
mod actuation;
pub(crate) mod integrate;
mod passive;
mod position;
pub(crate) mod semi_explicit_euler2;

pub(crate) use acceleration::{mass_matrix, mass_matrix_and_forces};
pub use actuation::equilibrate_fibers;
pub use integrate::{advance, fiber_change, prepare, step, step_rk4};
pub use passive::{add_sphere_generalized_force, ligament_torque, sphere_contact};
pub use position::{kinematics, muscle_geometry};
pub(crate) use actuation::muscle_forces;
pub(crate) use passive::{contact_forces, ligament_forces};

/// Position, orientation, Jacobians and velocities of one rigid segment in ground, as
/// `kinematics` leaves them.
#[derive(Debug, Clone, Default)]
pub struct SegmentKin {
    pub(crate) origin: Vector2<f64>,
    pub(crate) angle: f64,
    pub(crate) rot: Matrix2<f64>,
    pub(crate) jx: VecN,
    pub(crate) jy: VecN,
    pub(crate) jt: VecN,
    pub(crate) vel: Vector2<f64>,
    /// Angular velocity (rad/s, counter-clockwise).
    pub omega: f64,
    /// Origin acceleration when all generalized accelerations are zero.
    pub(crate) bias: Vector2<f64>,
}

impl SegmentKin {
    /// World position of a point given in the segment frame.
    #[inline]
    pub fn point(&self, local: &Vector2<f64>) -> Vector2<f64> {
        self.origin + self.rot * local
    }
    /// World velocity of a material point at world position `p`.
    #[inline]
    pub fn point_velocity(&self, p: &Vector2<f64>) -> Vector2<f64> {
        let r = p - self.origin;
        self.vel + self.omega * Vector2::new(-r.y, r.x)
    }
    /// Column `j` of the Jacobian of a material point at world position `p`.
    #[inline]
    pub(crate) fn point_jacobian(&self, p: &Vector2<f64>, j: usize) -> Vector2<f64> {
        self.offset_jacobian(&(p - self.origin), j)
    }
    /// Column `j` of the Jacobian of the material point at world offset `r` from the origin.
    #[inline]
    pub(crate) fn offset_jacobian(&self, r: &Vector2<f64>, j: usize) -> Vector2<f64> {
        Vector2::new(self.jx[j] - self.jt[j] * r.y, self.jy[j] + self.jt[j] * r.x)
    }
}

/// Per-rollout state and preallocated workspace (MuJoCo's `mjData`).
#[derive(Debug, Clone)]
pub struct State {
    /// Simulated time (s).
    pub time: f64,
    /// Generalized coordinates in model order (rad, or m for translations; OpenSim's Q).
    pub q: VecN,
    /// Generalized speeds, dq/dt (rad/s or m/s; OpenSim's U).
    pub u: VecN,
    /// Activation per muscle, within [minimum_activation, 1].
    pub activation: Vec<f64>,
    /// Fiber length per muscle (m), the state of a compliant tendon.
    pub fiber_length: Vec<f64>,
    /// Set by the controller before each step, clamped to [minimum_activation, 1].
    pub excitation: Vec<f64>,
    /// Coordinates held at their value with zero speed (`simulate --lock`).
    pub locked: [bool; MAX_DOF],
    /// Set once q, u, a fiber or an activation turns non-finite, a speed exceeds 1e4, the mass
    /// matrix is singular or the integrator gives up; a rollout then ends as a fall.
    pub diverged: bool,
    /// Why, when the integrator rather than the state gave up (semi_explicit_euler2's
    /// step limit); None for a non-finite or unbounded state.
    pub(crate) diverged_reason: Option<&'static str>,
    // --- outputs of the last evaluation ---
    /// Per-segment kinematics.
    pub seg: Vec<SegmentKin>,
    /// Musculotendon path length per muscle (m).
    pub mtu_length: Vec<f64>,
    pub(crate) mtu_speed: Vec<f64>,
    /// d(mtu length)/dq; the moment arm is its negative.
    pub dl_dq: Vec<VecN>,
    /// Per-muscle equilibrium: tendon force, fiber velocity and its slopes.
    pub fiber: Vec<FiberEval>,
    /// Scratch of `muscle_forces`: each fiber's pennation and tendon strain.
    pennated: Vec<crate::muscle::Pennated>,
    /// Ground reaction per side: [right, left].
    pub grf: [Vector2<f64>; 2],
    /// Contact force on each sphere in ground (N): x friction, y normal (Hunt-Crossley).
    pub sphere_force: Vec<Vector2<f64>>,
    pub(crate) ligament_torque: VecN,
    pub(crate) muscle_torque: VecN,
    pub(crate) udot: VecN,
    rhs: VecN,
    // --- RK4 scratch ---
    rk_q: VecN,
    rk_u: VecN,
    rk_a: Vec<f64>,
    rk_l: Vec<f64>,
    rk_acc_q: VecN,
    rk_acc_u: VecN,
    rk_acc_a: Vec<f64>,
    rk_acc_l: Vec<f64>,
    /// semi_explicit_euler2's step size, statistics and scratch.
    pub se2: semi_explicit_euler2::Se2,
}

impl State {
    /// The generalized accelerations u' of the last evaluation (`forward`, a step).
    pub fn accelerations(&self) -> &VecN {
        &self.udot
    }

    /// Default coordinates, zero speeds, minimum activations and equilibrium fibers.
    pub fn new(model: &Model) -> State {
        let nm = model.muscles.len();
        let mut st = State {
            time: 0.0,
            q: model.default_q(),
            u: VecN::zeros(),
            activation: model.muscles.iter().map(|m| m.params.minimum_activation).collect(),
            fiber_length: model.muscles.iter().map(|m| m.optimal_fiber_length).collect(),
            excitation: model.muscles.iter().map(|m| m.params.minimum_activation).collect(),
            locked: [false; MAX_DOF],
            diverged: false,
            diverged_reason: None,
            seg: vec![SegmentKin::default(); model.segments.len()],
            mtu_length: vec![0.0; nm],
            mtu_speed: vec![0.0; nm],
            dl_dq: vec![VecN::zeros(); nm],
            fiber: vec![FiberEval::default(); nm],
            pennated: vec![Default::default(); nm],
            grf: [Vector2::zeros(); 2],
            sphere_force: vec![Vector2::zeros(); model.spheres.len()],
            ligament_torque: VecN::zeros(),
            muscle_torque: VecN::zeros(),
            udot: VecN::zeros(),
            rhs: VecN::zeros(),
            rk_q: VecN::zeros(),
            rk_u: VecN::zeros(),
            rk_a: vec![0.0; nm],
            rk_l: vec![0.0; nm],
            rk_acc_q: VecN::zeros(),
            rk_acc_u: VecN::zeros(),
            rk_acc_a: vec![0.0; nm],
            rk_acc_l: vec![0.0; nm],
            se2: semi_explicit_euler2::Se2::new(nm),
        };
        equilibrate_fibers(model, &mut st);
        st
    }
}

#[inline]
pub(crate) fn perp(v: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-v.y, v.x)
}

/// All stages in order, then the accelerations. `h` > 0 (requested by the semi-implicit
/// integrator) makes the contact and ligament forces linearly implicit over a step of that
/// size ((M - h D - h^2 K) u' = f + h K u); h = 0 gives the explicit accelerations.
pub(crate) fn evaluate(model: &Model, st: &mut State, h: f64) {
    kinematics(model, st);
    muscle_geometry(model, st);
    muscle_forces(model, st);
    st.rhs = VecN::zeros();
    let mut a = MatN::zeros();
    acceleration::write_mass_matrix(model, st, &mut a);
    contact_forces(model, st, &mut a, h);
    ligament_forces(model, st, &mut a, h);
    st.rhs += st.muscle_torque + st.ligament_torque;
    acceleration::solve(model, st, &mut a);
}

/// Kinematics and the contact stage alone at the current q and u: writes `seg`, `grf` and
/// `sphere_force`, normal and friction forces at the state's velocities, as a contact force
/// read after realizing Simbody's Dynamics stage gives them (no accelerations).
pub(crate) fn ground_contact(model: &Model, st: &mut State) {
    kinematics(model, st);
    let mut unused = MatN::zeros();
    contact_forces(model, st, &mut unused, 0.0);
}

/// Forces and explicit accelerations at the current state, for reading them out (sensors,
/// output rows, analyses); stepping goes through `integrate`.
pub fn forward(model: &Model, st: &mut State) {
    evaluate(model, st, 0.0);
}

/// Whole-body centre of mass (after `kinematics`).
pub fn center_of_mass(model: &Model, st: &State) -> Vector2<f64> {
    let mut c = Vector2::zeros();
    for (si, s) in model.segments.iter().enumerate() {
        c += s.mass * st.seg[si].point(&s.com);
    }
    c / model.total_mass
}

/// Kinetic and gravitational potential energy (J) of the skeleton.
pub fn mechanical_energy(model: &Model, st: &mut State) -> (f64, f64) {
    kinematics(model, st);
    st.rhs = VecN::zeros();
    let m = mass_matrix(model, st);
    let ke = 0.5 * st.u.dot(&(m * st.u));
    let mut pe = 0.0;
    for (si, s) in model.segments.iter().enumerate() {
        pe -= s.mass * model.gravity.dot(&st.seg[si].point(&s.com));
    }
    (ke, pe)
}

/// World position of a point on a body of the model file (after `kinematics`).
pub fn body_point(model: &Model, st: &State, body: usize, local: Vector2<f64>) -> Vector2<f64> {
    let b = &model.bodies[body];
    st.seg[b.segment].point(&(b.origin + b.frame_rot * local))
}

/// Acceleration of a material point (given in the frame of segment `seg`) from the
/// accelerations of the last evaluation: a = bias + J u' + alpha x r - omega^2 r.
pub fn point_acceleration(model: &Model, st: &State, seg: usize, local: &Vector2<f64>) -> Vector2<f64> {
    let k = &st.seg[seg];
    let p = k.point(local);
    let r = p - k.origin;
    let mut a = k.bias;
    let mut alpha = 0.0;
    for &j in &model.segments[seg].dependencies {
        a += Vector2::new(k.jx[j], k.jy[j]) * st.udot[j];
        alpha += k.jt[j] * st.udot[j];
    }
    a + alpha * perp(r) - k.omega * k.omega * r
}
