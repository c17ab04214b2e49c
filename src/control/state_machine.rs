//! The leg state machine (SCONE's GaitStateController::UpdateLegStates).

use super::{ControllerParams, ControllerState, GaitController, GaitState, Thresholds};
use crate::engine::{body_point, State};
use crate::model::Model;

impl GaitState {
    /// Accepts SCONE's names, Ong et al.'s abbreviations and gaitsim's names.
    pub(crate) fn parse(s: &str) -> Option<GaitState> {
        Some(match s {
            "EarlyStance" | "ES" | "early_stance" => GaitState::EarlyStance,
            "LateStance" | "MS" | "mid_stance" => GaitState::MidStance,
            "Liftoff" | "LiftOff" | "PS" | "pre_swing" => GaitState::PreSwing,
            "Swing" | "S" | "swing" => GaitState::Swing,
            "Landing" | "LP" | "landing_preparation" => GaitState::LandingPreparation,
            _ => return None,
        })
    }
}

/// Sample the state machine's inputs (leg load, foot position) and advance it.
pub fn update_leg_states(model: &Model, c: &GaitController, p: &ControllerParams, cs: &mut ControllerState, st: &State) {
    for (i, leg) in c.legs.iter().enumerate() {
        cs.leg_load[i] = cs.delayed(leg.side, c.leg_load_delay);
        let foot = body_point(model, st, leg.foot_body, model.bodies[leg.foot_body].com);
        let base = body_point(model, st, leg.base_body, model.bodies[leg.base_body].com);
        cs.sagittal_pos[i] = foot.x - base.x;
    }
    let lengths = [c.legs[0].length, c.legs[1].length];
    let new = next_states(cs.leg_state, cs.leg_load, cs.sagittal_pos, &p.thresholds, lengths);
    for ((old, new), strikes) in cs.leg_state.iter().zip(new).zip(&mut cs.strikes) {
        if old.is_some() && new == Some(GaitState::EarlyStance) && *old != new {
            *strikes += 1;
        }
    }
    cs.leg_state = new;
}

/// SCONE's GaitStateController::UpdateLegStates as a pure function of the two legs'
/// loads (body weights) and foot positions (foot minus pelvis x, m). In Ong et al.'s terms:
/// ES -> MS when the foot passes `late_stance` x leg length behind the pelvis;
/// ES or MS -> PS when the other leg takes load in front of this one (it enters ES);
/// MS -> PS also when the foot passes `liftoff` x leg length (off by default);
/// PS -> S when the load drops to `swing_load`; S -> LP when the foot passes `landing`
/// x leg length in front; LP -> ES (or S -> ES, in front of the other foot) when the load
/// exceeds `stance_load`. `None` (start-up) resolves from load and position alone.
pub fn next_states(prev: [Option<GaitState>; 2], load: [f64; 2], pos: [f64; 2], th: &[Thresholds<f64>], leg_length: [f64; 2]) -> [Option<GaitState>; 2] {
    use GaitState::{EarlyStance, LandingPreparation, MidStance, PreSwing, Swing};
    let stance = [load[0] > th[0].stance_load, load[1] > th[1].stance_load];
    let mut out = prev;
    for i in 0..2 {
        let o = i ^ 1;
        let t = &th[i];
        let late = pos[i] < leg_length[i] * t.late_stance;
        let liftoff = pos[i] < leg_length[i] * t.liftoff;
        let landing = pos[i] > leg_length[i] * t.landing;
        let swing = load[i] <= t.swing_load;
        let other_ahead_loaded = stance[o] && pos[i] < pos[o];
        out[i] = Some(match prev[i] {
            None => {
                if stance[i] {
                    if other_ahead_loaded { PreSwing } else if late { MidStance } else { EarlyStance }
                } else if landing {
                    LandingPreparation
                } else {
                    Swing
                }
            }
            Some(EarlyStance) => if other_ahead_loaded { PreSwing } else if late { MidStance } else { EarlyStance },
            Some(MidStance) => if other_ahead_loaded || liftoff { PreSwing } else { MidStance },
            Some(PreSwing) => if swing { Swing } else { PreSwing },
            Some(Swing) => {
                if stance[i] && pos[i] > pos[o] {
                    EarlyStance
                } else if !stance[i] && landing {
                    LandingPreparation
                } else {
                    Swing
                }
            }
            Some(LandingPreparation) => if stance[i] { EarlyStance } else { LandingPreparation },
        });
    }
    out
}
