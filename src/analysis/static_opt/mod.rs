//! Static optimization of a simulated gait (docs/static_optimization.md). Per frame, the
//! joint moments from an inverse dynamics of the frame's kinematics, accelerations and
//! ground reactions are shared among the muscles by one of Ravera et al. 2016's recruitment
//! criteria, or by OpenSim's StaticOptimization default, solved as a QP or LP with clarabel.
//! A predictive simulation knows the true tendon forces and excitations, so the result is
//! scored against them, which no gait lab can do.
//!
//! `mod.rs`: the criteria and each frame's problem (inverse dynamics, muscle states);
//! `solve.rs`: a frame's QP or LP; `score.rs`: the frames of a gait and their agreement
//! with the simulation; `output.rs`: the table, CSV, figures and JSON.

mod output;
mod score;
mod solve;

pub(crate) use output::{table_rows, write_outputs, TABLE_COLUMNS};
pub use score::{analysed_frames, onoff_agreement, on_off, pearson, reserve_summary, run_criterion, score_muscle, solve_frames,
    CriterionResult, FrameData, MuscleScore, ReserveSummary};
pub use solve::{solve_frame, FrameSolution};

use crate::engine::{self, State};
use crate::model::{Model, VecN};
use crate::muscle;

/// Specific tension for criterion III's PCSA, A = F0 / sigma: the one the metabolic model
/// uses (OpenSim's default, 0.25 MPa).
pub(crate) const SPECIFIC_TENSION_PA: f64 = crate::objective::SPECIFIC_TENSION;
/// Weight of each reserve's squared moment, per (N m)^2, in the units of the normalised
/// criterion (whose muscle terms are of order one): a reserve costs about a million times
/// more than a muscle making the same moment, so it only acts where the muscles cannot.
pub(crate) const RESERVE_WEIGHT: f64 = 1e3;
/// Criterion IV's reserves enter its LP linearly: weight per N m of |reserve|.
pub(crate) const RESERVE_WEIGHT_LINEAR: f64 = 1e3;
/// A signal is "on" above this fraction of its range over the analysed frames, counted
/// from its own minimum (the excitation's floor is the minimum activation, not zero).
pub(crate) const ONOFF_FRACTION: f64 = 0.2;
/// Criterion IV's second stage keeps max F/F0 within this relative margin of the minimum.
const MIN_MAX_MARGIN: f64 = 1e-6;

/// The recruitment criteria (Ravera et al. 2016) and OpenSim's StaticOptimization default.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Criterion {
    /// Criterion I: min sum F^2 (muscle forces, N).
    I,
    /// Criterion II: min sum (F/F0)^2, forces relative to maximum isometric force.
    II,
    /// Criterion III: min sum (F/A)^2, muscle stress with A = F0/sigma the PCSA.
    III,
    /// Criterion IV: min max F/F0 (the min-max criterion, an LP).
    IV,
    /// min sum (F/Fmax)^2, Fmax the force at full activation, with each activation reachable
    /// from the previous frame through activation dynamics.
    Physiological,
    /// OpenSim's StaticOptimization default: min sum a^2, F = a F0 fl fv cos(pennation) + passive,
    /// a in [0, 1].
    OpenSim,
}

impl Criterion {
    /// Every criterion, in the order `all` runs them.
    pub const ALL: [Criterion; 6] = [Criterion::I, Criterion::II, Criterion::III, Criterion::IV, Criterion::Physiological, Criterion::OpenSim];
    pub(crate) const NAMES: &'static str = "I, II, III, IV, physiological, opensim or all";

    /// The criterion's name for `--criterion` and the reports (I, II, III, IV, physiological, opensim).
    pub fn name(self) -> &'static str {
        match self {
            Criterion::I => "I",
            Criterion::II => "II",
            Criterion::III => "III",
            Criterion::IV => "IV",
            Criterion::Physiological => "physiological",
            Criterion::OpenSim => "opensim",
        }
    }

    /// Case-insensitive, by name.
    pub(crate) fn from_name(s: &str) -> Option<Criterion> {
        Criterion::ALL.into_iter().find(|c| c.name().eq_ignore_ascii_case(s.trim()))
    }

    pub(crate) fn formula(self) -> &'static str {
        match self {
            Criterion::I => "min sum F^2",
            Criterion::II => "min sum (F/F0)^2",
            Criterion::III => "min sum (F/A)^2, A = F0/sigma",
            Criterion::IV => "min max F/F0",
            Criterion::Physiological => "min sum (F/Fmax)^2, activation reachable from the previous frame",
            Criterion::OpenSim => "min sum a^2, F = a F0 fl fv cos(pennation) + passive, a in [0, 1]",
        }
    }

    /// Whether the unknowns are activations mapped to force through the frame's fiber state.
    fn uses_activation(self) -> bool {
        matches!(self, Criterion::Physiological | Criterion::OpenSim)
    }
}

/// Inverse dynamics at the state last evaluated in `st` (`Frame::evaluate`, `engine::forward`):
/// the generalized forces that must act besides gravity, the velocity terms, the ground and
/// the ligaments to give the frame's accelerations u'. Each segment's inertial force from its
/// mass-centre acceleration a_s and angular acceleration alpha_s (both from u'):
/// tau = sum_s [Jc_s^T m_s (a_s - g) + jt_s I_s alpha_s] - sum_c J_c^T f_c - Q_ligament,
/// which is M u' - Q_gravity - Q_velocity - Q_contact - Q_ligament. At the muscle-driven
/// coordinates it is the net muscle moment; at the pelvis, the residual (zero for a
/// forward simulation).
pub fn inverse_dynamics(model: &Model, st: &State) -> VecN {
    let mut tau = VecN::zeros();
    for (si, s) in model.segments.iter().enumerate() {
        let k = &st.seg[si];
        let r = k.rot * s.com;
        let inertial = s.mass * (engine::point_acceleration(model, st, si, &s.com) - model.gravity);
        let alpha: f64 = s.dependencies.iter().map(|&j| k.jt[j] * st.udot[j]).sum();
        for &j in &s.dependencies {
            tau[j] += k.offset_jacobian(&r, j).dot(&inertial) + k.jt[j] * s.inertia * alpha;
        }
    }
    for ci in 0..model.spheres.len() {
        engine::add_sphere_generalized_force(model, st, ci, -1.0, &mut tau);
    }
    tau - st.ligament_torque
}

/// The engine's own muscle generalized forces of the last evaluation (sum of tendon force
/// times moment arm), which the inverse dynamics of a forward simulation must reproduce.
pub fn muscle_generalized_forces(st: &State) -> VecN {
    st.muscle_torque
}

/// The coordinates the muscles must balance: every one some muscle crosses and that is not
/// locked (the pelvis has no muscle; a locked coordinate's force is a constraint force).
pub fn actuated_coordinates(model: &Model, st: &State) -> Vec<usize> {
    (0..model.ndof()).filter(|&j| !st.locked[j] && model.muscles.iter().any(|m| m.crossed.contains(&j))).collect()
}

/// One muscle at one frame: what static optimization may use (its strength and, for the
/// criteria with muscle physiology, its force per unit activation and its passive force at
/// the frame's fiber length and velocity) and the simulation's truth.
#[derive(Debug, Clone, Copy)]
pub struct MuscleAtFrame {
    /// Maximum isometric force F0 (N).
    pub max_isometric_force: f64,
    /// F0 fl fv cos(pennation): active force along the tendon per unit activation (N).
    pub active_force: f64,
    /// Tendon force at zero activation: passive fiber force (and fiber damping) along the tendon (N).
    pub passive_force: f64,
    /// Activation bounds of the criteria whose unknowns are activations.
    pub activation_bounds: (f64, f64),
    /// The simulation's tendon force at this frame (N).
    pub true_force: f64,
    /// The simulation's activation at this frame.
    pub true_activation: f64,
    /// The controller's excitation at this frame (the simulated EMG).
    pub excitation: f64,
}

impl MuscleAtFrame {
    /// Tendon force at activation `a`, through this frame's fiber length and velocity.
    pub fn force_at(&self, a: f64) -> f64 {
        self.passive_force + a * self.active_force
    }
    /// The activation that makes force `f` here (never negative; 0 where no active force is possible).
    pub fn activation_for(&self, f: f64) -> f64 {
        if self.active_force > 1e-6 * self.max_isometric_force { ((f - self.passive_force) / self.active_force).max(0.0) } else { 0.0 }
    }
    /// Criterion physiological's Fmax: the force at full activation (at least 1e-6 F0).
    pub(crate) fn full_activation_force(&self) -> f64 {
        self.force_at(1.0).max(1e-6 * self.max_isometric_force)
    }
}

/// Every muscle's terms at the evaluated state in `st`.
pub fn muscle_states(model: &Model, st: &State) -> Vec<MuscleAtFrame> {
    model.muscles.iter().enumerate().map(|(mi, m)| {
        let fe = &st.fiber[mi];
        let l = st.fiber_length[mi].max(muscle::min_fiber_length(m));
        // fv as the evaluation has it: Thelen's velocity law makes it depend a little on
        // activation, and taking it at the simulated state makes the force-activation map
        // exact at the true activation, so errors come from the recruitment, not the map.
        let active = m.max_isometric_force * fe.active_fl * fe.force_velocity.max(0.0) * muscle::cos_pennation(m, l);
        let a = st.activation[mi];
        MuscleAtFrame {
            max_isometric_force: m.max_isometric_force,
            active_force: active,
            passive_force: fe.tendon_force - a * active,
            activation_bounds: (0.0, 1.0),
            true_force: fe.tendon_force,
            true_activation: a,
            excitation: st.excitation[mi],
        }
    }).collect()
}

/// The equations of one frame: moment_arms[c][m] * F[m] summed over m = moments[c].
#[derive(Debug, Clone)]
pub struct FrameProblem {
    /// Model coordinate of each row.
    pub coordinates: Vec<usize>,
    /// Moment arm (m, OpenSim's -dl/dq) of each muscle about each row's coordinate.
    pub moment_arms: Vec<Vec<f64>>,
    /// Joint moments the muscles must supply (N m), from inverse dynamics.
    pub moments: Vec<f64>,
}

/// The frame's problem at `coordinates` from the evaluated state in `st`.
pub fn frame_problem(model: &Model, st: &State, coordinates: &[usize]) -> FrameProblem {
    problem_with_moments(model, st, coordinates, &inverse_dynamics(model, st))
}

/// `frame_problem` with the inverse-dynamics forces `tau` already computed.
pub(super) fn problem_with_moments(model: &Model, st: &State, coordinates: &[usize], tau: &VecN) -> FrameProblem {
    let arm = |mi: usize, j: usize| if model.muscles[mi].crossed.contains(&j) { -st.dl_dq[mi][j] } else { 0.0 };
    FrameProblem {
        coordinates: coordinates.to_vec(),
        moment_arms: coordinates.iter().map(|&j| (0..model.muscles.len()).map(|mi| arm(mi, j)).collect()).collect(),
        moments: coordinates.iter().map(|&j| tau[j]).collect(),
    }
}
