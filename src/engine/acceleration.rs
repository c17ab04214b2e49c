//! Acceleration stage: the joint-space mass matrix from segment Jacobians and the
//! Cholesky solve for u'. Reads `seg`, `rhs`; writes `udot`.

use super::position::kinematics;
use super::{perp, State};
use crate::model::{MatN, Model, VecN, MAX_DOF};
use nalgebra::Vector2;

/// In-place Cholesky solve of the leading n x n block of `a` (symmetric positive definite),
/// reading only its lower triangle (j <= i): the implicit contact terms fill no more.
/// Returns false if the matrix is not positive definite. (Featherstone's tree-sparse L^T L
/// factorisation, which skips the zero blocks between the legs, was measured slower at 9
/// coordinates: its index lists cost more than the multiplications they save.)
pub(crate) fn cholesky_solve(a: &mut MatN, b: &mut VecN, n: usize) -> bool {
    // A constant size lets the compiler unroll the short triangular loops, whose varying
    // trip counts otherwise cost branches; the operations and their order are the same.
    match n {
        9 => cholesky_in_place(a, b, 9),
        10 => cholesky_in_place(a, b, 10),
        _ => cholesky_in_place(a, b, n),
    }
}

/// `cholesky_solve`'s factorisation and both substitutions, inlined into each size.
#[inline(always)]
fn cholesky_in_place(a: &mut MatN, b: &mut VecN, n: usize) -> bool {
    let mut inv_diag = [0.0; MAX_DOF];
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
        inv_diag[j] = 1.0 / d;
        for i in (j + 1)..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= a[(i, k)] * a[(j, k)];
            }
            a[(i, j)] = s * inv_diag[j];
        }
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= a[(i, k)] * b[k];
        }
        b[i] = s * inv_diag[i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in (i + 1)..n {
            s -= a[(k, i)] * b[k];
        }
        b[i] = s * inv_diag[i];
    }
    true
}

/// A subtree's mass, first and second moments about the world origin (m, h = m c,
/// J = I + m |c|^2), and the gravity-minus-bias force on it with its moment about the origin.
#[derive(Clone, Copy, Default)]
struct Composite {
    mass: f64,
    first: Vector2<f64>,
    second: f64,
    force: Vector2<f64>,
    moment: f64,
}

impl std::ops::AddAssign for Composite {
    fn add_assign(&mut self, o: Composite) {
        self.mass += o.mass;
        self.first += o.first;
        self.second += o.second;
        self.force += o.force;
        self.moment += o.moment;
    }
}

/// Mass matrix by the composite-rigid-body algorithm in world coordinates, and the gravity
/// and velocity-product forces, added to `rhs`. Coordinate j moves its segment's subtree
/// rigidly with the planar twist (w_j, V_j): a point p moves at V_j + w_j perp(p). So
/// M_ij = m V_i.V_j + (w_i V_j + w_j V_i).perp(h) + w_i w_j J over the composite of the
/// deeper coordinate's subtree, and the force on coordinate i is V_i.F + w_i N over its own.
pub(crate) fn mass_matrix(model: &Model, st: &mut State) -> MatN {
    let mut m = MatN::zeros();
    write_mass_matrix(model, st, &mut m);
    m
}

/// `mass_matrix` written into the coupled entries of `m`; the rest are left as they are, so
/// callers pass a zero matrix (the step builds its iteration matrix in place this way:
/// returning the 12 x 12 matrix cost a copy per step).
pub(crate) fn write_mass_matrix(model: &Model, st: &mut State, m: &mut MatN) {
    let g = model.gravity;
    let mut comp = [Composite::default(); MAX_DOF];
    for (si, s) in model.segments.iter().enumerate() {
        let k = &st.seg[si];
        let r = k.rot * s.com;
        let c = k.origin + r;
        let force = s.mass * (g - (k.bias - k.omega * k.omega * r));
        comp[si] = Composite { mass: s.mass, first: s.mass * c, second: s.inertia + s.mass * c.norm_squared(), force, moment: perp(c).dot(&force) };
    }
    // children come after their parents
    for si in (0..model.segments.len()).rev() {
        if let Some(p) = model.segments[si].parent {
            let c = comp[si];
            comp[p] += c;
        }
    }
    let tree = &model.tree;
    let mut twist = [(0.0, Vector2::zeros()); MAX_DOF];
    for (j, t) in twist.iter_mut().enumerate().take(model.ndof()) {
        // V_j: the velocity of the subtree's material point at the world origin
        let k = &st.seg[tree.segment[j]];
        *t = (k.jt[j], k.offset_jacobian(&-k.origin, j));
    }
    for j in 0..model.ndof() {
        let c = &comp[tree.segment[j]];
        let (wj, vj) = twist[j];
        st.rhs[j] += vj.dot(&c.force) + wj * c.moment;
        let ph = perp(c.first);
        for &i in std::iter::once(&j).chain(&tree.ancestors[j]) {
            let (wi, vi) = twist[i];
            let mij = c.mass * vi.dot(&vj) + (wi * vj + wj * vi).dot(&ph) + wi * wj * c.second;
            m[(j, i)] = mij;
            m[(i, j)] = mij;
        }
    }
}

/// Solve the iteration matrix `a` (the mass matrix, plus implicit terms) for u' = a^-1 rhs,
/// with locked coordinates held (their rows and columns made identity, their force zero).
/// A matrix that is not positive definite marks the state as diverged.
pub(crate) fn solve(model: &Model, st: &mut State, a: &mut MatN) {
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
    if cholesky_solve(a, &mut x, n) {
        st.udot = x;
    } else {
        st.udot = VecN::zeros();
        st.diverged = true;
    }
}

/// The mass matrix with the gravity and the velocity-product (Coriolis, centripetal)
/// generalized forces apart, at the state's q and u, for analyses that attribute
/// accelerations to their causes. Gravity is the force at zero speeds (the velocity terms
/// vanish there); `st` keeps its kinematics at q, u.
pub(crate) fn mass_matrix_and_forces(model: &Model, st: &mut State) -> (MatN, VecN, VecN) {
    let u = std::mem::replace(&mut st.u, VecN::zeros());
    kinematics(model, st);
    st.rhs = VecN::zeros();
    mass_matrix(model, st);
    let gravity = st.rhs;
    // M depends on q only; the second pass, at the real speeds, leaves the kinematics at q, u
    st.u = u;
    kinematics(model, st);
    st.rhs = VecN::zeros();
    let m = mass_matrix(model, st);
    (m, gravity, st.rhs - gravity)
}
