//! Acceleration stage: the joint-space mass matrix from segment Jacobians and the
//! Cholesky solve for u'. Reads `seg`, `rhs`; writes `udot`.

use super::*;

/// In-place Cholesky solve of the leading n x n block of `a` (symmetric positive definite).
/// Returns false if the matrix is not positive definite.
pub(crate) fn cholesky_solve(a: &mut MatN, b: &mut VecN, n: usize) -> bool {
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
/// Each segment's Jacobian columns are computed once, and only the lower triangle is summed,
/// then mirrored: each upper entry would receive the same terms in the same order (the
/// angular Jacobian entries are 0 or 1, so the inertia products are exact either way).
pub fn mass_matrix(model: &Model, st: &mut State) -> MatN {
    let mut m = MatN::zeros();
    let g = model.gravity;
    let mut jc = [Vector2::zeros(); MAX_DOF];
    for (si, s) in model.segments.iter().enumerate() {
        let k = &st.seg[si];
        let r = k.rot * s.com;
        let bc = k.bias - k.omega * k.omega * r;
        let deps = &s.dependencies;
        for (a, &i) in deps.iter().enumerate() {
            jc[a] = k.offset_jacobian(&r, i);
            st.rhs[i] += s.mass * jc[a].dot(&(g - bc));
        }
        for (a, &i) in deps.iter().enumerate() {
            for (b, &j) in deps.iter().enumerate().skip(a) {
                let translational = s.mass * jc[a].dot(&jc[b]);
                let (row, col) = if i > j { (i, j) } else { (j, i) };
                m[(row, col)] += translational + s.inertia * k.jt[i] * k.jt[j];
            }
        }
    }
    for i in 0..model.ndof() {
        for j in 0..i {
            m[(j, i)] = m[(i, j)];
        }
    }
    m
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
