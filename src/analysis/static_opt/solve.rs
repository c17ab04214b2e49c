//! One frame's static optimization: the criterion's recruitment as a QP (or, for min-max,
//! an LP) solved with clarabel.

use super::{Criterion, FrameProblem, MuscleAtFrame, MIN_MAX_MARGIN, RESERVE_WEIGHT, RESERVE_WEIGHT_LINEAR, SPECIFIC_TENSION_PA};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT};

/// One frame's static-optimization result.
#[derive(Debug, Clone)]
pub struct FrameSolution {
    /// Tendon force of each muscle (N), model order.
    pub force: Vec<f64>,
    /// Activation of each muscle: the unknowns of the activation criteria, else the activation that
    /// makes the force at the frame's fiber state.
    pub activation: Vec<f64>,
    /// Per problem row: the moment no muscle supplied (N m), moments - R F exactly.
    pub reserve: Vec<f64>,
    /// Largest |reserve| (N m).
    pub max_reserve: f64,
    /// false when the solver did not converge: then each unknown sits at its lower bound
    /// and the reserves carry the moments, so the frame is still finite and reported.
    pub solved: bool,
}

/// A criterion as a QP with one unknown y per muscle and F = scale y + offset:
/// minimise sum weight y^2 + linear y subject to lower <= y <= upper.
struct Recruitment {
    scale: Vec<f64>,
    offset: Vec<f64>,
    weight: Vec<f64>,
    linear: Vec<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

fn recruitment(muscles: &[MuscleAtFrame], c: Criterion) -> Recruitment {
    let mean_f0 = muscles.iter().map(|m| m.max_isometric_force).sum::<f64>() / muscles.len().max(1) as f64;
    let mut r = Recruitment { scale: vec![], offset: vec![], weight: vec![], linear: vec![], lower: vec![], upper: vec![] };
    for m in muscles {
        let f0 = m.max_isometric_force;
        let (lo, hi) = m.activation_bounds;
        // The force criteria solve for F/F0, so every unknown is of order one; dividing a
        // criterion by a constant (I by the mean F0 squared, III by sigma squared) keeps its
        // minimiser and puts all criteria on the scale the reserve weight refers to.
        let (scale, offset, weight, linear, lower, upper) = match c {
            Criterion::I => (f0, 0.0, (f0 / mean_f0).powi(2), 0.0, 0.0, f64::INFINITY),
            Criterion::II | Criterion::IV => (f0, 0.0, 1.0, 0.0, 0.0, f64::INFINITY),
            Criterion::III => {
                let pcsa = f0 / SPECIFIC_TENSION_PA;
                (f0, 0.0, (f0 / (pcsa * SPECIFIC_TENSION_PA)).powi(2), 0.0, 0.0, f64::INFINITY)
            }
            Criterion::Physiological => {
                // (F/Fmax)^2 with F = Fa a + Fp: (Fa/Fmax)^2 a^2 + 2 Fa Fp / Fmax^2 a + const
                let fmax = m.full_activation_force();
                let k = m.active_force / fmax;
                (m.active_force, m.passive_force, k * k, 2.0 * k * m.passive_force / fmax, lo, hi)
            }
            Criterion::OpenSim => (m.active_force, m.passive_force, 1.0, 0.0, lo, hi),
        };
        r.scale.push(scale);
        r.offset.push(offset);
        r.weight.push(weight);
        r.linear.push(linear);
        r.lower.push(lower);
        r.upper.push(upper);
    }
    r
}

/// Share the frame's moments among the muscles by criterion `c`.
pub fn solve_frame(p: &FrameProblem, muscles: &[MuscleAtFrame], c: Criterion) -> FrameSolution {
    let rec = recruitment(muscles, c);
    let solved = if c == Criterion::IV { solve_min_max(p, &rec) } else { solve_quadratic(p, &rec) };
    let ok = solved.is_some();
    let y = solved.unwrap_or_else(|| rec.lower.iter().map(|l| if l.is_finite() { *l } else { 0.0 }).collect());
    // interior-point iterates sit a hair inside or outside the bounds
    let y: Vec<f64> = y.iter().enumerate().map(|(i, v)| v.clamp(rec.lower[i], rec.upper[i])).collect();
    let force: Vec<f64> = (0..muscles.len()).map(|i| rec.scale[i] * y[i] + rec.offset[i]).collect();
    let activation = if c.uses_activation() { y } else { muscles.iter().zip(&force).map(|(m, f)| m.activation_for(*f)).collect() };
    let reserve: Vec<f64> = p.moments.iter().zip(&p.moment_arms)
        .map(|(tau, arms)| tau - arms.iter().zip(&force).map(|(r, f)| r * f).sum::<f64>()).collect();
    let max_reserve = reserve.iter().fold(0.0f64, |a, r| a.max(r.abs()));
    FrameSolution { force, activation, reserve, max_reserve, solved: ok }
}

/// Right-hand sides of the equality rows: moments minus what the offsets already make.
fn equality_rhs(p: &FrameProblem, rec: &Recruitment) -> Vec<f64> {
    p.moments.iter().zip(&p.moment_arms).map(|(tau, arms)| tau - arms.iter().zip(&rec.offset).map(|(r, o)| r * o).sum::<f64>()).collect()
}

/// Unknowns [y, reserves]: min sum weight y^2 + linear y + RESERVE_WEIGHT sum r^2 subject to
/// R scale y + r = moments - R offset and the bounds on y.
fn solve_quadratic(p: &FrameProblem, rec: &Recruitment) -> Option<Vec<f64>> {
    let (n, k) = (rec.scale.len(), p.moments.len());
    let nv = n + k;
    // a floor on the weights keeps the minimiser unique where a muscle can make no force
    let mut p_diag: Vec<f64> = rec.weight.iter().map(|w| 2.0 * w.max(1e-9)).collect();
    p_diag.extend(std::iter::repeat_n(2.0 * RESERVE_WEIGHT, k));
    let mut q = rec.linear.clone();
    q.extend(std::iter::repeat_n(0.0, k));
    let mut eq = Vec::with_capacity(k);
    for (c, arms) in p.moment_arms.iter().enumerate() {
        let mut row = vec![0.0; nv];
        for i in 0..n {
            row[i] = arms[i] * rec.scale[i];
        }
        row[n + c] = 1.0;
        eq.push(row);
    }
    let (ineq, ineq_b) = bound_rows(rec, nv);
    let x = solve_conic(&p_diag, &q, &eq, &equality_rhs(p, rec), &ineq, &ineq_b)?;
    Some(x[..n].to_vec())
}

/// Rows `a x <= b` for the finite bounds on the first unknowns.
fn bound_rows(rec: &Recruitment, nv: usize) -> (Vec<Vec<f64>>, Vec<f64>) {
    let (mut rows, mut b) = (Vec::new(), Vec::new());
    for i in 0..rec.scale.len() {
        if rec.lower[i].is_finite() {
            let mut row = vec![0.0; nv];
            row[i] = -1.0;
            rows.push(row);
            b.push(-rec.lower[i]);
        }
        if rec.upper[i].is_finite() {
            let mut row = vec![0.0; nv];
            row[i] = 1.0;
            rows.push(row);
            b.push(rec.upper[i]);
        }
    }
    (rows, b)
}

/// Criterion IV, the LP min t subject to F/F0 <= t, R F + r+ - r- = moments, F >= 0, with
/// reserves at a linear cost. The min-max minimiser is not unique (muscles below the
/// maximum may take any share), so a second stage picks, among the solutions within
/// MIN_MAX_MARGIN of the minimum t and with the first stage's reserves, the one with the
/// least sum (F/F0)^2 (Rasmussen et al. 2001's auxiliary criterion, lexicographically).
fn solve_min_max(p: &FrameProblem, rec: &Recruitment) -> Option<Vec<f64>> {
    let (n, k) = (rec.scale.len(), p.moments.len());
    let nv = n + 1 + 2 * k;
    let mut q = vec![0.0; nv];
    q[n] = 1.0;
    q[n + 1..].iter_mut().for_each(|v| *v = RESERVE_WEIGHT_LINEAR);
    let mut eq = Vec::with_capacity(k);
    for (c, arms) in p.moment_arms.iter().enumerate() {
        let mut row = vec![0.0; nv];
        for i in 0..n {
            row[i] = arms[i] * rec.scale[i];
        }
        row[n + 1 + c] = 1.0;
        row[n + 1 + k + c] = -1.0;
        eq.push(row);
    }
    let (mut ineq, mut ineq_b) = bound_rows(rec, nv);
    for i in 0..n {
        let mut row = vec![0.0; nv];
        row[i] = 1.0;
        row[n] = -1.0;
        ineq.push(row);
        ineq_b.push(0.0);
    }
    for v in n + 1..nv {
        let mut row = vec![0.0; nv];
        row[v] = -1.0;
        ineq.push(row);
        ineq_b.push(0.0);
    }
    let x = solve_conic(&vec![0.0; nv], &q, &eq, &equality_rhs(p, rec), &ineq, &ineq_b)?;
    let t = x[..n].iter().fold(x[n], |a, v| a.max(*v));
    let reserves: Vec<f64> = (0..k).map(|c| x[n + 1 + c] - x[n + 1 + k + c]).collect();
    let second = FrameProblem { coordinates: p.coordinates.clone(), moment_arms: p.moment_arms.clone(),
        moments: p.moments.iter().zip(&reserves).map(|(m, r)| m - r).collect() };
    let bound = t * (1.0 + MIN_MAX_MARGIN) + 1e-9;
    let capped = Recruitment { upper: vec![bound; n], weight: vec![1.0; n], linear: vec![0.0; n], scale: rec.scale.clone(),
        offset: rec.offset.clone(), lower: rec.lower.clone() };
    Some(solve_quadratic(&second, &capped).unwrap_or_else(|| x[..n].to_vec()))
}

/// min 1/2 x' diag(p_diag) x + q' x subject to eq x = eq_b, ineq x <= ineq_b, by clarabel.
/// None unless it converged (to full or reduced accuracy) to a finite point.
fn solve_conic(p_diag: &[f64], q: &[f64], eq: &[Vec<f64>], eq_b: &[f64], ineq: &[Vec<f64>], ineq_b: &[f64]) -> Option<Vec<f64>> {
    let nv = q.len();
    let nz: Vec<usize> = (0..nv).filter(|&i| p_diag[i] != 0.0).collect();
    let p = CscMatrix::new(nv, nv, (0..=nv).map(|j| nz.partition_point(|&i| i < j)).collect(), nz.clone(), nz.iter().map(|&i| p_diag[i]).collect());
    let rows: Vec<&Vec<f64>> = eq.iter().chain(ineq).collect();
    let a = dense_to_csc(&rows, nv);
    let b: Vec<f64> = eq_b.iter().chain(ineq_b).copied().collect();
    let cones = [ZeroConeT(eq.len()), NonnegativeConeT(ineq.len())];
    let settings = DefaultSettings { verbose: false, ..DefaultSettings::default() };
    let mut solver = DefaultSolver::new(&p, q, &a, &b, &cones, settings).ok()?;
    solver.solve();
    let ok = matches!(solver.solution.status, SolverStatus::Solved | SolverStatus::AlmostSolved);
    (ok && solver.solution.x.iter().all(|v| v.is_finite())).then(|| solver.solution.x.clone())
}

fn dense_to_csc(rows: &[&Vec<f64>], ncols: usize) -> CscMatrix<f64> {
    let (mut colptr, mut rowval, mut nzval) = (vec![0], Vec::new(), Vec::new());
    for j in 0..ncols {
        for (i, row) in rows.iter().enumerate() {
            if row[j] != 0.0 {
                rowval.push(i);
                nzval.push(row[j]);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(rows.len(), ncols, colptr, rowval, nzval)
}
