//! Induced acceleration analysis of a simulated gait (docs/analysis.md): at each frame the
//! generalized force of every source (each muscle, gravity, the velocity products, the
//! ligaments, the rest) is turned into accelerations with the loaded feet held by kinematic
//! constraints, so each contribution includes the ground's reaction to it. Contributions are
//! linear in their sources, so they add up to the constrained model's acceleration.

use crate::engine::{self, State};
use crate::error::InputError;
use crate::model::{Model, VecN};
use nalgebra::{DMatrix, DVector, Vector2};

/// How a loaded foot is held while its contributions are computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Constraint {
    /// Every loaded contact sphere's lowest point has zero acceleration (no slip, no
    /// penetration), so a foot with two loaded spheres is held flat (Anderson & Pandy 2003).
    Point,
    /// One rolling-without-slip constraint at the foot's centre of pressure: the foot may
    /// pivot about it (Hamner et al. 2010, OpenSim's RollingOnSurfaceConstraint in the plane).
    Rolling,
}

impl Constraint {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Constraint::Point => "point",
            Constraint::Rolling => "rolling",
        }
    }
}

/// Targets per leg, in output order: mass-centre accelerations (m/s^2), the leg's joint
/// angular accelerations with the lab's signs (rad/s^2), and the foot's ground reaction (N).
pub const TARGETS: [&str; 7] = ["com_forward", "com_vertical", "hip_flexion", "knee_flexion", "ankle_dorsiflexion", "grf_forward", "grf_vertical"];
pub(crate) const TARGET_UNITS: [&str; 7] = ["m/s^2", "m/s^2", "rad/s^2", "rad/s^2", "rad/s^2", "N", "N"];
/// Number of targets per leg (`TARGETS`).
pub const NT: usize = TARGETS.len();

/// Vertical force (N) above which a foot is held: OpenSim's InducedAccelerations examples
/// use 5 to 20 N; 10 N is above the contact model's light touches and far below a step's load.
pub(crate) const DEFAULT_THRESHOLD_N: f64 = 10.0;

/// Sources after the muscles, in output order.
pub(crate) const OTHER_SOURCES: [&str; 4] = ["gravity", "velocity", "ligaments", "other"];

/// One frame's contributions: `[source][leg][target]`, sources being the muscles in model
/// order then `OTHER_SOURCES`; the muscles' contributions per newton; the model's actual
/// values of the targets and the sum of the contributions.
#[derive(Debug, Clone)]
pub struct FrameInduced {
    pub(crate) contribution: Vec<[[f64; NT]; 2]>,
    pub(crate) per_newton: Vec<[[f64; NT]; 2]>,
    /// The model's own values of the targets, `[leg][target]` (units of `TARGETS`).
    pub actual: [[f64; NT]; 2],
    /// Sum of all sources' contributions, `[leg][target]`; equals `actual` up to round-off.
    pub sum: [[f64; NT]; 2],
}

/// The model's pieces the targets refer to, found once.
pub struct Targets {
    /// hip, knee, ankle coordinate per leg (r, l), with the lab's sign.
    joints: [[(usize, f64); 3]; 2],
    /// Contact spheres per leg.
    spheres: [Vec<usize>; 2],
}

impl Targets {
    /// Find each leg's hip, knee and ankle coordinates and contact spheres; refuses a model
    /// without them.
    pub fn find(model: &Model) -> Result<Targets, InputError> {
        let mut joints = [[(0, 1.0); 3]; 2];
        for (leg, s) in ["r", "l"].iter().enumerate() {
            for (k, (name, sign)) in [("hip_flexion", 1.0), ("knee_angle", -1.0), ("ankle_angle", 1.0)].iter().enumerate() {
                let c = format!("{name}_{s}");
                let i = model.coordinate_index(&c).ok_or_else(|| InputError::new(&model.name, None, "coordinates",
                    format!("induced accelerations need coordinate `{c}`")))?;
                joints[leg][k] = (i, *sign);
            }
        }
        let side = |leg: usize| if leg == 0 { 1 } else { -1 };
        let spheres = [0, 1].map(|leg| model.spheres.iter().enumerate().filter(|(_, s)| s.side == side(leg)).map(|(i, _)| i).collect::<Vec<_>>());
        if spheres.iter().any(|s| s.is_empty()) {
            return Err(InputError::new(&model.name, None, "contact", "induced accelerations need contact spheres on both feet (_r and _l bodies)"));
        }
        Ok(Targets { joints, spheres })
    }
}

/// Constraint rows: per row the world direction (x or y) of a material point's acceleration,
/// the point's segment and world position, the leg, and the row's velocity-dependent part.
struct Rows {
    jac: Vec<DVector<f64>>,
    bias: Vec<f64>,
    leg: Vec<usize>,
    /// Axis of the row: 0 x (forward), 1 y (vertical).
    axis: Vec<usize>,
}

impl Rows {
    /// One row per locked coordinate (u'_c = 0), belonging to no leg.
    fn locked(model: &Model, st: &State) -> Rows {
        let n = model.ndof();
        let locked: Vec<usize> = (0..n).filter(|&c| st.locked[c]).collect();
        Rows {
            jac: locked.iter().map(|&c| DVector::from_fn(n, |i, _| if i == c { 1.0 } else { 0.0 })).collect(),
            bias: vec![0.0; locked.len()],
            leg: vec![usize::MAX; locked.len()],
            axis: vec![0; locked.len()],
        }
    }
}

/// The constraint rows of the locked coordinates and the loaded feet (a foot is loaded above
/// `threshold_n` newtons, a sphere, for point constraints, likewise).
fn constraint_rows(model: &Model, st: &State, tg: &Targets, constraint: Constraint, threshold_n: f64) -> Rows {
    let n = model.ndof();
    let mut rows = Rows::locked(model, st);
    let mut push = |seg: usize, p: Vector2<f64>, extra: Vector2<f64>, leg: usize| {
        let k = &st.seg[seg];
        let r = p - k.origin;
        // the point's acceleration with u' = 0; the constraint asks for `extra` in its place
        let a0 = k.bias - k.omega * k.omega * r - extra;
        for axis in 0..2 {
            let mut j = DVector::zeros(n);
            for &c in &model.segments[seg].dependencies {
                j[c] = k.point_jacobian(&p, c)[axis];
            }
            rows.jac.push(j);
            rows.bias.push(a0[axis]);
            rows.leg.push(leg);
            rows.axis.push(axis);
        }
    };
    for leg in 0..2 {
        let loaded: Vec<(usize, Vector2<f64>, f64)> = tg.spheres[leg].iter().filter_map(|&si| {
            let s = &model.spheres[si];
            engine::sphere_contact(model, st, s).map(|(_, p)| (si, p, st.sphere_force[si].y))
        }).filter(|c| c.2 > 0.0).collect();
        let total: f64 = loaded.iter().map(|c| c.2).sum();
        if total <= threshold_n {
            continue;
        }
        match constraint {
            Constraint::Point => {
                for &(si, p, fy) in &loaded {
                    if fy > threshold_n {
                        push(model.spheres[si].segment, p, Vector2::zeros(), leg);
                    }
                }
            }
            Constraint::Rolling => {
                let cop = loaded.iter().fold(Vector2::zeros(), |a, c| a + c.1 * c.2) / total;
                let radius = loaded.iter().map(|c| model.spheres[c.0].radius * c.2).sum::<f64>() / total;
                let main = loaded.iter().max_by(|a, b| a.2.total_cmp(&b.2)).map(|c| model.spheres[c.0].segment).unwrap_or(0);
                // rolling on flat ground: the contact point accelerates toward the centre of
                // curvature at omega^2 rho, the rest of its acceleration is zero
                let omega = st.seg[main].omega;
                push(main, cop, Vector2::new(0.0, omega * omega * radius), leg);
            }
        }
    }
    rows
}

/// Generalized force of every source, as columns: muscles (model order), gravity, velocity,
/// ligaments, other (the contact of feet that are not constrained); and the muscles per newton.
fn source_forces(model: &Model, st: &State, gravity: &VecN, velocity: &VecN, free_spheres: &[usize]) -> (DMatrix<f64>, DMatrix<f64>) {
    let (n, nm) = (model.ndof(), model.muscles.len());
    let mut q = DMatrix::zeros(n, nm + OTHER_SOURCES.len());
    let mut unit = DMatrix::zeros(n, nm);
    for (mi, m) in model.muscles.iter().enumerate() {
        for &j in &m.crossed {
            unit[(j, mi)] = -st.dl_dq[mi][j];
            q[(j, mi)] = -st.fiber[mi].tendon_force * st.dl_dq[mi][j];
        }
    }
    for j in 0..n {
        q[(j, nm)] = gravity[j];
        q[(j, nm + 1)] = velocity[j];
        q[(j, nm + 2)] = st.ligament_torque[j];
    }
    let mut contact = VecN::zeros();
    for &si in free_spheres {
        engine::add_sphere_generalized_force(model, st, si, 1.0, &mut contact);
    }
    for j in 0..n {
        q[(j, nm + 3)] = contact[j];
    }
    (q, unit)
}

/// Accelerations u' of each column of `q` under the constraints `rows` (the velocity
/// source, column `velocity_col`, also carries the constraints' velocity terms), and the
/// constraint forces (ground reaction per row) of each.
fn constrained_solve(m: &DMatrix<f64>, rows: &Rows, q: &DMatrix<f64>, velocity_col: Option<usize>) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
    let chol = m.clone().cholesky()?;
    let minv_q = chol.solve(q);
    let k = rows.jac.len();
    if k == 0 {
        return Some((minv_q, DMatrix::zeros(0, q.ncols())));
    }
    let g = DMatrix::from_fn(k, m.nrows(), |r, c| rows.jac[r][c]);
    let minv_gt = chol.solve(&g.transpose());
    let a = &g * &minv_gt;
    let mut rhs = -(&g * &minv_q);
    if let Some(vc) = velocity_col {
        for r in 0..k {
            rhs[(r, vc)] -= rows.bias[r];
        }
    }
    // Redundant rows (a flat foot held at three points) make `a` singular: the least-norm
    // reaction gives the same accelerations.
    let tol = 1e-10 * a.amax().max(1e-300);
    let lambda = a.svd(true, true).solve(&rhs, tol).ok()?;
    Some((minv_q + minv_gt * &lambda, lambda))
}

/// Mass-centre Jacobian (2 x n) and its velocity-dependent acceleration.
fn com_jacobian(model: &Model, st: &State) -> (DMatrix<f64>, Vector2<f64>) {
    let n = model.ndof();
    let mut j = DMatrix::zeros(2, n);
    let mut bias = Vector2::zeros();
    for (si, s) in model.segments.iter().enumerate() {
        let k = &st.seg[si];
        let p = k.point(&s.com);
        for &c in &s.dependencies {
            let col = k.point_jacobian(&p, c) * (s.mass / model.total_mass);
            j[(0, c)] += col.x;
            j[(1, c)] += col.y;
        }
        bias += (k.bias - k.omega * k.omega * (p - k.origin)) * (s.mass / model.total_mass);
    }
    (j, bias)
}

/// The targets of both legs for accelerations `udot` (columns) and reactions `lambda`.
fn targets_of(tg: &Targets, rows: &Rows, jcom: &DMatrix<f64>, udot: &DMatrix<f64>, lambda: &DMatrix<f64>, col: usize) -> [[f64; NT]; 2] {
    let mut out = [[0.0; NT]; 2];
    let a = jcom * udot.column(col);
    for (leg, t) in out.iter_mut().enumerate() {
        t[0] = a[0];
        t[1] = a[1];
        for k in 0..3 {
            let (c, sign) = tg.joints[leg][k];
            t[2 + k] = sign * udot[(c, col)];
        }
        for r in 0..rows.leg.len() {
            if rows.leg[r] == leg {
                t[5 + rows.axis[r]] += lambda[(r, col)];
            }
        }
    }
    out
}

/// Induced accelerations at one evaluated frame (`st` after `Frame::evaluate`). None if the
/// mass matrix is singular (a diverged state).
pub fn frame_induced(model: &Model, st: &mut State, tg: &Targets, constraint: Constraint, threshold_n: f64) -> Option<FrameInduced> {
    let n = model.ndof();
    let nm = model.muscles.len();
    let actual_udot = st.udot;
    let (mm, gravity, velocity) = engine::mass_matrix_and_forces(model, st);
    let m = DMatrix::from_fn(n, n, |i, j| mm[(i, j)]);
    let rows = constraint_rows(model, st, tg, constraint, threshold_n);
    let mut constraint_rows = [0; 2];
    rows.leg.iter().filter(|&&l| l < 2).for_each(|&l| constraint_rows[l] += 1);
    let free: Vec<usize> = (0..2).filter(|&l| constraint_rows[l] == 0).flat_map(|l| tg.spheres[l].iter().copied()).collect();
    let (q, unit) = source_forces(model, st, &gravity, &velocity, &free);
    let (udot, lambda) = constrained_solve(&m, &rows, &q, Some(nm + 1))?;
    let (udot_unit, lambda_unit) = constrained_solve(&m, &rows, &unit, None)?;
    let (jcom, com_bias) = com_jacobian(model, st);
    let mut contribution: Vec<[[f64; NT]; 2]> = (0..q.ncols()).map(|c| targets_of(tg, &rows, &jcom, &udot, &lambda, c)).collect();
    // the velocity source owns the mass centre's velocity-dependent acceleration, and the
    // unconstrained feet's contact force is part of `other`'s ground reaction
    for t in contribution[nm + 1].iter_mut() {
        t[0] += com_bias.x;
        t[1] += com_bias.y;
    }
    for leg in 0..2 {
        if constraint_rows[leg] == 0 {
            contribution[nm + 3][leg][5] += st.grf[leg].x;
            contribution[nm + 3][leg][6] += st.grf[leg].y;
        }
    }
    let per_newton = (0..nm).map(|c| targets_of(tg, &rows, &jcom, &udot_unit, &lambda_unit, c)).collect();
    let mut sum = [[0.0; NT]; 2];
    for c in &contribution {
        for leg in 0..2 {
            for t in 0..NT {
                sum[leg][t] += c[leg][t];
            }
        }
    }
    let actual = actual_targets(model, tg, st, &jcom, com_bias, &actual_udot);
    Some(FrameInduced { contribution, per_newton, actual, sum })
}

/// The targets as the simulation has them (compliant contact, its own u').
fn actual_targets(model: &Model, tg: &Targets, st: &State, jcom: &DMatrix<f64>, com_bias: Vector2<f64>, udot: &VecN) -> [[f64; NT]; 2] {
    let n = model.ndof();
    let u = DVector::from_fn(n, |i, _| udot[i]);
    let a = jcom * u;
    let mut out = [[0.0; NT]; 2];
    for (leg, t) in out.iter_mut().enumerate() {
        t[0] = a[0] + com_bias.x;
        t[1] = a[1] + com_bias.y;
        for k in 0..3 {
            let (c, sign) = tg.joints[leg][k];
            t[2 + k] = sign * udot[c];
        }
        t[5] = st.grf[leg].x;
        t[6] = st.grf[leg].y;
    }
    out
}

/// u' of every source (columns in `source_names` order) with no contact constraint (locked
/// coordinates stay held): every contact force counts under `other`. At an evaluated state (`engine::forward`) the columns add up
/// to the state's own u'. None if the mass matrix is singular.
pub fn unconstrained_accelerations(model: &Model, st: &mut State) -> Option<DMatrix<f64>> {
    let n = model.ndof();
    let (mm, gravity, velocity) = engine::mass_matrix_and_forces(model, st);
    let m = DMatrix::from_fn(n, n, |i, j| mm[(i, j)]);
    let all: Vec<usize> = (0..model.spheres.len()).collect();
    let (q, _) = source_forces(model, st, &gravity, &velocity, &all);
    Some(constrained_solve(&m, &Rows::locked(model, st), &q, None)?.0)
}

/// Source names: the muscles (model order), then `OTHER_SOURCES`.
pub fn source_names(model: &Model) -> Vec<String> {
    model.muscles.iter().map(|m| m.name.clone()).chain(OTHER_SOURCES.iter().map(|s| s.to_string())).collect()
}
