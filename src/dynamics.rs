//! Reduced-coordinate planar multibody dynamics and the step loop.
//!
//! Pipeline per evaluation (each a plain function over `Model` and `State`):
//! kinematics -> muscle paths and moment arms -> fiber equilibrium (tendon forces) ->
//! contact -> ligaments -> mass matrix and bias -> solve. Controllers set
//! `State::excitation` before each step. Nothing in here allocates.
//!
//! Equations: M(q) u' = Q_muscle + Q_contact + Q_ligament + Q_gravity - C(q, u) with
//! M = sum_s [ m_s Jc_s^T Jc_s + I_s Jt_s^T Jt_s ] built from analytic segment Jacobians.

use crate::contact::{friction_force, hunt_crossley};
use crate::model::*;
use crate::muscle::{self, FiberEval};
use nalgebra::{Matrix2, Vector2};

#[derive(Debug, Clone, Default)]
pub struct SegmentKin {
    pub origin: Vector2<f64>,
    pub angle: f64,
    pub rot: Matrix2<f64>,
    pub jx: VecN,
    pub jy: VecN,
    pub jt: VecN,
    pub vel: Vector2<f64>,
    pub omega: f64,
    /// Origin acceleration when all generalized accelerations are zero.
    pub bias: Vector2<f64>,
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
    pub fn point_jacobian(&self, p: &Vector2<f64>, j: usize) -> Vector2<f64> {
        let r = p - self.origin;
        Vector2::new(self.jx[j] - self.jt[j] * r.y, self.jy[j] + self.jt[j] * r.x)
    }
}

/// Per-rollout state and preallocated workspace (MuJoCo's `mjData`).
#[derive(Debug, Clone)]
pub struct State {
    pub time: f64,
    pub q: VecN,
    pub u: VecN,
    pub activation: Vec<f64>,
    pub fiber_length: Vec<f64>,
    /// Set by the controller before each step, clamped to [minimum_activation, 1].
    pub excitation: Vec<f64>,
    pub locked: [bool; MAX_DOF],
    pub diverged: bool,
    // --- outputs of the last evaluation ---
    pub seg: Vec<SegmentKin>,
    pub mtu_length: Vec<f64>,
    pub mtu_speed: Vec<f64>,
    /// d(mtu length)/dq; the moment arm is its negative.
    pub dl_dq: Vec<VecN>,
    pub fiber: Vec<FiberEval>,
    fiber_slope: Vec<f64>,
    /// Ground reaction per side: [right, left].
    pub grf: [Vector2<f64>; 2],
    pub sphere_force: Vec<Vector2<f64>>,
    pub ligament_torque: VecN,
    pub muscle_torque: VecN,
    pub udot: VecN,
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
}

impl State {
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
            seg: vec![SegmentKin::default(); model.segments.len()],
            mtu_length: vec![0.0; nm],
            mtu_speed: vec![0.0; nm],
            dl_dq: vec![VecN::zeros(); nm],
            fiber: vec![FiberEval::default(); nm],
            fiber_slope: vec![0.0; nm],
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
        };
        equilibrate_fibers(model, &mut st);
        st
    }
}

#[inline]
fn rot(a: f64) -> Matrix2<f64> {
    let (s, c) = a.sin_cos();
    Matrix2::new(c, -s, s, c)
}

#[inline]
fn perp(v: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-v.y, v.x)
}

/// Stage 1: poses, velocities, Jacobians and bias accelerations of all segments.
pub fn kinematics(model: &Model, st: &mut State) {
    let ground = SegmentKin { rot: Matrix2::identity(), ..Default::default() };
    for (si, s) in model.segments.iter().enumerate() {
        let k = match &s.mobilizer {
            Mobilizer::Planar { rotation, tx, ty } => {
                let mut kin = SegmentKin {
                    origin: Vector2::new(st.q[*tx], st.q[*ty]),
                    angle: st.q[*rotation],
                    rot: rot(st.q[*rotation]),
                    vel: Vector2::new(st.u[*tx], st.u[*ty]),
                    omega: st.u[*rotation],
                    ..Default::default()
                };
                kin.jx[*tx] = 1.0;
                kin.jy[*ty] = 1.0;
                kin.jt[*rotation] = 1.0;
                kin
            }
            Mobilizer::Revolute { coordinate, offset, frame_angle, translation_x, translation_y, child_offset } => {
                let c = *coordinate;
                let qc = st.q[c];
                let uc = st.u[c];
                let (tx, tx1, tx2) = translation_x.as_ref().map(|sp| sp.eval(qc)).unwrap_or((0.0, 0.0, 0.0));
                let (ty, ty1, ty2) = translation_y.as_ref().map(|sp| sp.eval(qc)).unwrap_or((0.0, 0.0, 0.0));
                let rf = rot(*frame_angle);
                let s0 = offset + rf * Vector2::new(tx, ty);
                let s1 = rf * Vector2::new(tx1, ty1);
                let s2 = rf * Vector2::new(tx2, ty2);
                let p = match s.parent {
                    Some(pi) => &st.seg[pi],
                    None => &ground,
                };
                let ws = p.rot * s0;
                let ws1 = p.rot * s1;
                let ws2 = p.rot * s2;
                let pws = perp(ws);
                let mut jx = p.jx + p.jt * pws.x;
                let mut jy = p.jy + p.jt * pws.y;
                jx[c] += ws1.x;
                jy[c] += ws1.y;
                let vj = p.vel + p.omega * pws + ws1 * uc;
                let bj = p.bias - p.omega * p.omega * ws + 2.0 * p.omega * perp(ws1) * uc + ws2 * uc * uc;
                let angle = p.angle + frame_angle + qc;
                let mut jt = p.jt;
                jt[c] += 1.0;
                let omega = p.omega + uc;
                let r = rot(angle);
                let rc = -(r * child_offset);
                let prc = perp(rc);
                let jw = p.origin + ws;
                SegmentKin {
                    origin: jw + rc,
                    angle,
                    rot: r,
                    jx: jx + jt * prc.x,
                    jy: jy + jt * prc.y,
                    jt,
                    vel: vj + omega * prc,
                    omega,
                    bias: bj - omega * omega * rc,
                }
            }
        };
        st.seg[si] = k;
    }
}

/// Tolerance of OpenSim's ConditionalPathPoint range test (ConditionalPathPoint.cpp).
const CONDITIONAL_SLACK: f64 = 1e-5;

/// World position of a path point, and the extra velocity/Jacobian of a moving point.
#[inline]
fn path_point(st: &State, p: &PathPoint) -> (Vector2<f64>, Option<(usize, Vector2<f64>)>) {
    let k = &st.seg[p.segment];
    match &p.kind {
        PathPointKind::Moving { coordinate, x, y, range } => {
            // OpenSim's MovingPathPoint: the location follows the coordinate clamped to its
            // range, while its derivative (which carries the muscle's generalized force) is
            // the spline's slope at the unclamped value (docs/models.md).
            let qc = st.q[*coordinate];
            let ql = qc.clamp(range[0], range[1]);
            let ((vx, mut dx, _), (vy, mut dy, _)) = (x.eval(ql), y.eval(ql));
            if ql != qc {
                dx = x.eval(qc).1;
                dy = y.eval(qc).1;
            }
            let rf = rot(p.frame_angle);
            let local = p.frame_origin + rf * Vector2::new(vx, vy);
            let dlocal = k.rot * (rf * Vector2::new(dx, dy));
            (k.point(&local), Some((*coordinate, dlocal)))
        }
        _ => (k.point(&p.pos), None),
    }
}

#[inline]
fn point_active(st: &State, p: &PathPoint) -> bool {
    match &p.kind {
        PathPointKind::Conditional { coordinate, range } => {
            // OpenSim's ConditionalPathPoint::isActive allows 1e-5 beyond the range.
            let q = st.q[*coordinate];
            q >= range[0] - CONDITIONAL_SLACK && q <= range[1] + CONDITIONAL_SLACK
        }
        _ => true,
    }
}

/// A path point's motion under a coordinate: (coordinate, d position / d coordinate).
type PointMotion = Option<(usize, Vector2<f64>)>;

/// Stage 2: musculotendon lengths, lengthening speeds and dl/dq from the path geometry.
/// dl/dq is exact (sum over segments of the unit vector times the relative point
/// Jacobian), so moment arms need no finite differences.
pub fn muscle_geometry(model: &Model, st: &mut State) {
    for (mi, m) in model.muscles.iter().enumerate() {
        let mut length = 0.0;
        let mut dl = VecN::zeros();
        let mut prev: Option<(usize, Vector2<f64>, PointMotion)> = None;
        for (pi, p) in m.path.iter().enumerate() {
            if !point_active(st, p) {
                continue;
            }
            let (pos, moving) = path_point(st, p);
            if let Some((ppi, ppos, pmoving)) = prev {
                let d = pos - ppos;
                let dz = p.z - m.path[ppi].z;
                let len = (d.norm_squared() + dz * dz).sqrt();
                if len > 1e-12 {
                    // d len / d q = (d_xy / len) . d(d_xy)/dq, since dz is constant.
                    let e = d / len;
                    length += len;
                    let a = &m.path[ppi];
                    let ka = &st.seg[a.segment];
                    let kb = &st.seg[p.segment];
                    // Two points on one segment keep their distance under every coordinate
                    // except through moving points (handled below).
                    let crossed: &[usize] = if a.segment == p.segment { &[] } else { &m.crossed };
                    for &j in crossed {
                        let jb = kb.point_jacobian(&pos, j);
                        let ja = ka.point_jacobian(&ppos, j);
                        dl[j] += e.dot(&(jb - ja));
                    }
                    if let Some((c, v)) = moving {
                        dl[c] += e.dot(&v);
                    }
                    if let Some((c, v)) = pmoving {
                        dl[c] -= e.dot(&v);
                    }
                }
            }
            prev = Some((pi, pos, moving));
        }
        let mut speed = 0.0;
        for &j in &m.crossed {
            speed += dl[j] * st.u[j];
        }
        st.mtu_length[mi] = length;
        st.mtu_speed[mi] = speed;
        st.dl_dq[mi] = dl;
    }
}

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

/// Stage 3: tendon forces and fiber velocities; `slope` also estimates d(velocity)/d(length)
/// for the linearly implicit fiber update.
fn muscle_forces(model: &Model, st: &mut State, slope: bool) {
    st.muscle_torque = VecN::zeros();
    for (mi, m) in model.muscles.iter().enumerate() {
        let a = st.activation[mi];
        let f = if model.rigid_tendon {
            let (f, l) = muscle::eval_rigid(model.muscle_model, m, a, st.mtu_length[mi], st.mtu_speed[mi]);
            st.fiber_length[mi] = l;
            f
        } else {
            let l = st.fiber_length[mi];
            let f = muscle::eval_compliant(model.muscle_model, m, a, l, st.mtu_length[mi]);
            if slope {
                st.fiber_slope[mi] = f.velocity_slope;
            }
            f
        };
        st.fiber[mi] = f;
        for &j in &m.crossed {
            st.muscle_torque[j] -= f.tendon_force * st.dl_dq[mi][j];
        }
    }
}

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
/// (and the matching h dF/dq u to `rhs`). Only the dissipative part of dF/dv enters, so
/// `a` stays positive definite.
fn contact_forces(model: &Model, st: &mut State, a: &mut MatN, h: f64) {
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
                for &j in deps {
                    let jj = jac[j];
                    a[(i, j)] += ji.x * wx * jj.x + ji.y * wy * jj.y;
                }
            }
        }
    }
}

/// Stage 5: ligament torques beyond coordinate ranges (docs/models.md): reads q, u; writes
/// `ligament_torque`, and the stiffness and damping of the linearly implicit step into `a`
/// and `rhs`.
fn ligament_forces(model: &Model, st: &mut State, a: &mut MatN, h: f64) {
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
fn quintic_step(x: f64) -> (f64, f64) {
    if x >= 1.0 {
        return (1.0, 0.0);
    }
    let x2 = x * x;
    (x2 * x * (10.0 + x * (6.0 * x - 15.0)), 30.0 * x2 * (1.0 - x) * (1.0 - x))
}

/// In-place Cholesky solve of the leading n x n block of `a` (symmetric positive definite).
/// Returns false if the matrix is not positive definite.
fn cholesky_solve(a: &mut MatN, b: &mut VecN, n: usize) -> bool {
    for j in 0..n {
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= a[(j, k)] * a[(j, k)];
        }
        if !(d > 0.0) {
            return false;
        }
        let d = d.sqrt();
        a[(j, j)] = d;
        for i in (j + 1)..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= a[(i, k)] * a[(j, k)];
            }
            a[(i, j)] = s / d;
        }
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= a[(i, k)] * b[k];
        }
        b[i] = s / a[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in (i + 1)..n {
            s -= a[(k, i)] * b[k];
        }
        b[i] = s / a[(i, i)];
    }
    true
}

/// Mass matrix and gravity/velocity-product terms; adds the latter to `rhs`.
pub fn mass_matrix(model: &Model, st: &mut State) -> MatN {
    let mut m = MatN::zeros();
    let g = model.gravity;
    for (si, s) in model.segments.iter().enumerate() {
        let k = &st.seg[si];
        let r = k.rot * s.com;
        let bc = k.bias - k.omega * k.omega * r;
        let deps = &s.dependencies;
        for &i in deps {
            let jci = Vector2::new(k.jx[i] - k.jt[i] * r.y, k.jy[i] + k.jt[i] * r.x);
            st.rhs[i] += s.mass * jci.dot(&(g - bc));
            for &j in deps {
                let jcj = Vector2::new(k.jx[j] - k.jt[j] * r.y, k.jy[j] + k.jt[j] * r.x);
                m[(i, j)] += s.mass * jci.dot(&jcj) + s.inertia * k.jt[i] * k.jt[j];
            }
        }
    }
    m
}

/// Evaluate all forces at the current state and solve for accelerations. `h` > 0 makes
/// the contact and ligament forces linearly implicit over a step of that size
/// ((M - h D - h^2 K) u' = f + h K u); h = 0 gives the explicit accelerations.
pub fn evaluate(model: &Model, st: &mut State, h: f64, fiber_slope: bool) {
    kinematics(model, st);
    muscle_geometry(model, st);
    muscle_forces(model, st, fiber_slope);
    st.rhs = VecN::zeros();
    let mut a = mass_matrix(model, st);
    contact_forces(model, st, &mut a, h);
    ligament_forces(model, st, &mut a, h);
    st.rhs += st.muscle_torque + st.ligament_torque;
    let n = model.ndof();
    for i in 0..n {
        if st.locked[i] {
            for j in 0..n {
                a[(i, j)] = 0.0;
                a[(j, i)] = 0.0;
            }
            a[(i, i)] = 1.0;
            st.rhs[i] = 0.0;
        }
    }
    let mut x = st.rhs;
    if cholesky_solve(&mut a, &mut x, n) {
        st.udot = x;
    } else {
        st.udot = VecN::zeros();
        st.diverged = true;
    }
}

fn check_finite(model: &Model, st: &mut State) {
    let n = model.ndof();
    let bad = (0..n).any(|i| !st.q[i].is_finite() || !st.u[i].is_finite() || st.u[i].abs() > 1e4)
        || st.fiber_length.iter().any(|l| !l.is_finite())
        || st.activation.iter().any(|a| !a.is_finite());
    if bad {
        st.diverged = true;
    }
}

/// Advance one step of `dt` with the model's integrator.
pub fn step(model: &Model, st: &mut State, dt: f64) {
    match model.integrator {
        Integrator::SemiImplicitEuler => step_semi_implicit(model, st, dt),
        Integrator::Rk4 => {
            step_rk4(model, st, dt);
            check_finite(model, st);
        }
    }
}

/// Semi-implicit Euler: u from linearly implicit forces, q from the new u, activation by
/// implicit Euler, fibers by exponential Euler on their linearisation (stable for stiff
/// Thelen fibers at low activation). First order; see docs/engine.md for the step-size study.
pub fn step_semi_implicit(model: &Model, st: &mut State, dt: f64) {
    evaluate(model, st, dt, true);
    advance_semi_implicit(model, st, dt);
}

/// The update half of `step_semi_implicit`, using the evaluation already in `st`
/// (`evaluate(model, st, dt, true)`), so output can be read from that same evaluation.
pub fn advance_semi_implicit(model: &Model, st: &mut State, dt: f64) {
    st.u += st.udot * dt;
    st.q += st.u * dt;
    for (mi, m) in model.muscles.iter().enumerate() {
        let a = st.activation[mi];
        st.activation[mi] = muscle::step_activation(&m.params, st.excitation[mi], a, dt);
        if !model.rigid_tendon {
            // Forward Euler while the fiber is soft (most accurate here, see docs/engine.md);
            // exponential Euler on the linearised ODE l' = v + s (l - l_n) once s dt is large,
            // which relaxes stiff low-activation Thelen fibers to equilibrium without overshoot.
            let v = st.fiber[mi].fiber_velocity;
            let z = dt * st.fiber_slope[mi].min(0.0);
            let phi1 = if z > -STIFF_FIBER { 1.0 } else { z.exp_m1() / z };
            let l = st.fiber_length[mi] + dt * v * phi1;
            st.fiber_length[mi] = l.max(muscle::min_fiber_length(m));
        }
    }
    st.time += dt;
    check_finite(model, st);
}

/// |s dt| above which a fiber counts as stiff and gets the exponential update.
const STIFF_FIBER: f64 = 1.5;

fn activation_rate(m: &Muscle, u: f64, a: f64) -> f64 {
    let u = u.clamp(m.params.minimum_activation, 1.0);
    (u - a) / muscle::activation_time_constant(&m.params, u, a)
}

/// Classic RK4 on (q, u, activation, fiber length); explicit, for reference solutions.
pub fn step_rk4(model: &Model, st: &mut State, dt: f64) {
    let nm = model.muscles.len();
    st.rk_q = st.q;
    st.rk_u = st.u;
    st.rk_a.copy_from_slice(&st.activation);
    st.rk_l.copy_from_slice(&st.fiber_length);
    st.rk_acc_q = VecN::zeros();
    st.rk_acc_u = VecN::zeros();
    for i in 0..nm {
        st.rk_acc_a[i] = 0.0;
        st.rk_acc_l[i] = 0.0;
    }
    let weights = [1.0, 2.0, 2.0, 1.0];
    let offsets = [0.5, 0.5, 1.0];
    for stage in 0..4 {
        evaluate(model, st, 0.0, false);
        let w = weights[stage] / 6.0;
        let qdot = st.u;
        let udot = st.udot;
        st.rk_acc_q += qdot * w;
        st.rk_acc_u += udot * w;
        for (i, m) in model.muscles.iter().enumerate() {
            let adot = activation_rate(m, st.excitation[i], st.activation[i]);
            let ldot = if model.rigid_tendon { 0.0 } else { st.fiber[i].fiber_velocity };
            st.rk_acc_a[i] += adot * w;
            st.rk_acc_l[i] += ldot * w;
            if stage < 3 {
                st.activation[i] = st.rk_a[i] + offsets[stage] * dt * adot;
                st.fiber_length[i] = st.rk_l[i] + offsets[stage] * dt * ldot;
            }
        }
        if stage < 3 {
            st.q = st.rk_q + qdot * (offsets[stage] * dt);
            st.u = st.rk_u + udot * (offsets[stage] * dt);
        }
    }
    st.q = st.rk_q + st.rk_acc_q * dt;
    st.u = st.rk_u + st.rk_acc_u * dt;
    for (i, m) in model.muscles.iter().enumerate() {
        st.activation[i] = (st.rk_a[i] + st.rk_acc_a[i] * dt).clamp(m.params.minimum_activation, 1.0);
        st.fiber_length[i] = (st.rk_l[i] + st.rk_acc_l[i] * dt).max(muscle::min_fiber_length(m));
    }
    for i in 0..MAX_DOF {
        if st.locked[i] {
            st.q[i] = st.rk_q[i];
            st.u[i] = 0.0;
        }
    }
    st.time += dt;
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
    st.seg[b.segment].point(&(b.origin + rot(b.angle) * local))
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
