//! `cost_of_transport`: gross metabolic energy per body mass and distance (Ong 2019 eq. 7-8),
//! muscle by muscle after Umberger et al. 2003 with Uchida et al. 2016's modifications.

use super::{non_negative, field_error, Declaration, Walk};
use crate::engine::State;
use crate::error::InputError;
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::collections::HashMap;

/// The scenario's `objective.cost_of_transport` block: weight and metabolic-model options.
#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct CotSpec {
    pub(crate) weight: Option<Spanned<f64>>,
    /// Basal rate coefficient (W/kg of body mass); OpenSim default 1.2.
    pub(crate) basal_rate: Option<Spanned<f64>>,
    /// Fraction of slow-twitch fibers by muscle name without side; default 0.5.
    #[serde(default)]
    pub(crate) slow_twitch: HashMap<Spanned<String>, f64>,
    /// Orderly recruitment, slow fibers first (Bhargava et al. 2004, as Uchida et al. 2016,
    /// OpenSim's UchidaUmbergerMuscleMetabolics and SCONE's Uchida2016 measure); default true.
    pub(crate) bhargava_recruitment: Option<bool>,
    /// Pa, for muscle mass = F_max / tension * density * l_opt; default 0.25e6 (OpenSim).
    pub(crate) specific_tension: Option<Spanned<f64>>,
}

/// OpenSim Umberger2010MuscleMetabolicsProbe defaults: specific tension and density.
pub const SPECIFIC_TENSION: f64 = 0.25e6;
/// Muscle density (kg/m^3) for muscle mass (OpenSim's default 1059.7).
pub const MUSCLE_DENSITY: f64 = 1059.7;
/// Ong et al. 2019's weight (eq. 6).
const WEIGHT: f64 = 1.0;
/// Basal metabolic rate (W/kg) added to the muscles' heat and work (OpenSim default, Umberger 2003).
const BASAL_RATE: f64 = 1.2;
/// Slowest average speed (m/s) the cost of transport divides by, so standing still or
/// walking backwards cannot make it small or negative.
pub const MIN_COT_SPEED: f64 = 0.1;

/// J_cot: gross metabolic energy over body mass and distance, J/(kg m).
#[derive(Debug, Clone)]
pub struct CostOfTransport {
    /// Weight w_cot of the term in J (Ong 2019 eq. 6; default 1).
    pub weight: f64,
    basal_rate: f64,
    /// Per muscle: mass (kg) and the metabolic model's constants, and slow-twitch fraction.
    metabolic_constants: Vec<MetabolicConstants>,
    slow_twitch: Vec<f64>,
    bhargava_recruitment: bool,
}

impl Declaration for CostOfTransport {
    type Spec = CotSpec;
    const LABEL: &'static str = "cot";
    const DIGITS: usize = 3;

    fn compile(model: &Model, file: &str, cot: Option<&CotSpec>) -> Result<CostOfTransport, InputError> {
        let slow_twitch = slow_twitch_fractions(model, file, cot)?;
        let weight = non_negative(file, cot.and_then(|c| c.weight.as_ref()), WEIGHT, "cost_of_transport.weight")?;
        let basal_rate = non_negative(file, cot.and_then(|c| c.basal_rate.as_ref()), BASAL_RATE, "cost_of_transport.basal_rate")?;
        let given_tension = cot.and_then(|c| c.specific_tension.as_ref());
        let tension = given_tension.map_or(SPECIFIC_TENSION, |v| v.value);
        if !(tension > 0.0 && tension.is_finite()) {
            return Err(field_error(file, given_tension, "cost_of_transport.specific_tension", "must be positive"));
        }
        Ok(CostOfTransport { weight, basal_rate, metabolic_constants: metabolic_constants(model, tension), slow_twitch,
            bhargava_recruitment: cot.and_then(|c| c.bhargava_recruitment).unwrap_or(true) })
    }

    fn unit(&self) -> &'static str {
        "J/(kg m)"
    }

    fn rate(&self, model: &Model, st: &State) -> f64 {
        self.metabolic_power(model, st)
    }

    fn value(&self, energy: f64, walk: &Walk) -> f64 {
        // An average speed below 0.1 m/s is scored as 0.1 m/s, so standing still or walking
        // backwards cannot make the cost of transport small or negative.
        let d_eff = walk.distance.max(MIN_COT_SPEED * walk.duration).max(1e-3);
        energy / (walk.total_mass * d_eff)
    }
}

impl CostOfTransport {
    /// The metabolic model of a SCONE uchida2016 effort measure: its specific tension and
    /// slow-twitch fractions.
    pub(crate) fn set_metabolics(&mut self, model: &Model, tension: f64, slow_twitch: Vec<f64>) {
        self.slow_twitch = slow_twitch;
        self.metabolic_constants = metabolic_constants(model, tension);
    }

    /// Whole-body metabolic power (W) at an evaluated state: the basal rate plus every muscle.
    pub fn metabolic_power(&self, model: &Model, st: &State) -> f64 {
        let mut power = self.basal_rate * model.total_mass;
        for (i, m) in model.muscles.iter().enumerate() {
            let f = &st.fiber[i];
            let inv_lopt = m.inv_optimal_fiber_length;
            let a = st.activation[i];
            let f_active = m.max_isometric_force * a * f.active_fl * f.force_velocity;
            let u = st.excitation[i];
            let slow = if self.bhargava_recruitment { recruited_slow_fraction(self.slow_twitch[i], u) } else { self.slow_twitch[i] };
            let c = &self.metabolic_constants[i];
            power += heat_and_work(c, slow, u, a, st.fiber_length[i] * inv_lopt, f.fiber_velocity * inv_lopt, f.active_fl,
                f_active, f.fiber_velocity);
        }
        power
    }
}

/// Each muscle's metabolic constants, its mass from F_max / `tension` x density x l_opt.
fn metabolic_constants(model: &Model, tension: f64) -> Vec<MetabolicConstants> {
    model.muscles.iter().map(|m| MetabolicConstants::new(m.max_isometric_force / tension * MUSCLE_DENSITY * m.optimal_fiber_length,
        m.params.max_contraction_velocity)).collect()
}

/// Slow-twitch fraction per muscle (default 0.5), from the scenario's per-muscle names
/// without side.
pub(crate) fn slow_twitch_fractions(model: &Model, file: &str, cot: Option<&CotSpec>) -> Result<Vec<f64>, InputError> {
    let mut slow_twitch = vec![0.5; model.muscles.len()];
    let Some(c) = cot else { return Ok(slow_twitch) };
    for (k, v) in &c.slow_twitch {
        if !(0.0..=1.0).contains(v) {
            return Err(InputError::new(file, Some(k.referenced.line()), format!("objective.cost_of_transport.slow_twitch.{}", k.value), "must be within [0, 1]"));
        }
        let mut found = false;
        for (i, m) in model.muscles.iter().enumerate() {
            if m.name == k.value || m.name.strip_suffix("_r").or(m.name.strip_suffix("_l")) == Some(k.value.as_str()) {
                slow_twitch[i] = *v;
                found = true;
            }
        }
        if !found {
            return Err(InputError::new(file, Some(k.referenced.line()), "objective.cost_of_transport.slow_twitch",
                format!("model {} has no muscle `{}`", model.name, k.value)));
        }
    }
    Ok(slow_twitch)
}

/// Per-muscle constants of `umberger_power`, computed once per scenario.
#[derive(Debug, Clone, Copy)]
struct MetabolicConstants {
    mass: f64,
    inv_mass: f64,
    /// Shortening heat coefficients of slow and fast fibers (W/kg per l_opt/s).
    alpha_slow: f64,
    alpha_fast: f64,
}

impl MetabolicConstants {
    /// Umberger 2003: alpha_S,FT = 153 / v_max, alpha_S,ST = 100 / (v_max / 2.5).
    fn new(mass: f64, vmax: f64) -> MetabolicConstants {
        MetabolicConstants { mass, inv_mass: 1.0 / mass, alpha_slow: 100.0 / (vmax / 2.5), alpha_fast: 153.0 / vmax }
    }
}

/// Fraction of the active fibers that are slow-twitch at excitation `u` when slow fibers are
/// recruited first (Bhargava et al. 2004): at low excitation nearly all active fibers are
/// slow, at full excitation the muscle's own fraction `slow`.
#[inline]
pub fn recruited_slow_fraction(slow: f64, u: f64) -> f64 {
    if u <= 0.0 {
        return 1.0;
    }
    let (sin, versine) = crate::fastmath::quarter_turn_sin_versine(u.min(1.0));
    let us = slow * sin;
    let uf = (1.0 - slow) * versine;
    us / (us + uf)
}

/// Metabolic power of one muscle (W): Umberger et al. 2003 as in OpenSim's
/// Umberger2010MuscleMetabolicsProbe, with the modifications of Uchida et al. 2016
/// (lengthening heat 4 alpha_S,ST as in Umberger 2003, negative mechanical work included,
/// total power not negative), then the 1 W/kg minimum heat rate.
///
/// `u` excitation, `a` activation, `l` fiber length / l_opt, `v` fiber velocity in
/// l_opt/s (lengthening positive), `f_iso` active force-length multiplier, `f_active`
/// active fiber force (N), `v_fiber` fiber velocity (m/s), `vmax` in l_opt/s.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn umberger_power(mass: f64, slow: f64, u: f64, a: f64, l: f64, v: f64, f_iso: f64, f_active: f64, v_fiber: f64, vmax: f64) -> f64 {
    heat_and_work(&MetabolicConstants::new(mass, vmax), slow, u, a, l, v, f_iso, f_active, v_fiber)
}

/// `umberger_power` with its per-muscle constants computed beforehand.
#[allow(clippy::too_many_arguments)]
#[inline]
fn heat_and_work(c: &MetabolicConstants, slow: f64, u: f64, a: f64, l: f64, v: f64, f_iso: f64, f_active: f64, v_fiber: f64) -> f64 {
    const S: f64 = 1.5; // aerobic
    let big_a = if u > a { u } else { 0.5 * (u + a) };
    let h_am = 128.0 * (1.0 - slow) + 25.0;
    let am = S * crate::fastmath::pow_0_6(big_a) * if l <= 1.0 { h_am } else { 0.4 * h_am + 0.6 * h_am * f_iso };
    let (alpha_ft, alpha_st) = (c.alpha_fast, c.alpha_slow);
    let mut sl = if v <= 0.0 {
        let st = (-alpha_st * v).min(100.0);
        let ft = -alpha_ft * v;
        S * big_a * big_a * (st * slow + ft * (1.0 - slow))
    } else {
        S * big_a * 4.0 * alpha_st * v
    };
    if l > 1.0 {
        sl *= f_iso;
    }
    let w = -f_active.max(0.0) * v_fiber * c.inv_mass;
    // Uchida 2016 / OpenSim: the total may not be negative; raise the heat to make it zero
    if am + sl + w < 0.0 {
        sl = -am - w;
    }
    let heat = (am + sl).max(1.0);
    ((heat + w) * c.mass).max(0.0)
}
