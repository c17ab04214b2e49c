//! `cost_of_transport`: gross metabolic energy per body mass and distance (Ong 2019 eq. 7-8),
//! muscle by muscle after Umberger et al. 2003 with Uchida et al. 2016's modifications.

use super::*;

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct CotSpec {
    pub weight: Option<Spanned<f64>>,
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
pub const MUSCLE_DENSITY: f64 = 1059.7;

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

/// Whole-body metabolic power (W) at an evaluated state: the basal rate plus every muscle.
pub fn metabolic_power(model: &Model, obj: &Objective, st: &State) -> f64 {
    let mut power = obj.basal_rate * model.total_mass;
    for (i, m) in model.muscles.iter().enumerate() {
        let f = &st.fiber[i];
        let inv_lopt = m.inv_optimal_fiber_length;
        let a = st.activation[i];
        let f_active = m.max_isometric_force * a * f.active_fl * f.force_velocity;
        let u = st.excitation[i];
        let slow = if obj.bhargava_recruitment { recruited_slow_fraction(obj.slow_twitch[i], u) } else { obj.slow_twitch[i] };
        let c = &obj.metabolic_constants[i];
        power += heat_and_work(c, slow, u, a, st.fiber_length[i] * inv_lopt, f.fiber_velocity * inv_lopt, f.active_fl,
            f_active, f.fiber_velocity);
    }
    power
}

/// Per-muscle constants of `umberger_power`, computed once per scenario.
#[derive(Debug, Clone, Copy)]
pub(crate) struct MetabolicConstants {
    mass: f64,
    inv_mass: f64,
    /// Shortening heat coefficients of slow and fast fibers (W/kg per l_opt/s).
    alpha_slow: f64,
    alpha_fast: f64,
}

impl MetabolicConstants {
    /// Umberger 2003: alpha_S,FT = 153 / v_max, alpha_S,ST = 100 / (v_max / 2.5).
    pub(crate) fn new(mass: f64, vmax: f64) -> MetabolicConstants {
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
