//! summary.yaml: what one rollout did and what it cost, written and read with the YAML crate.

use indexmap::IndexMap;
use crate::rollout::RolloutSummary;
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// One term of J as reported: its unweighted value, weight and unit. Summaries written
/// before units were recorded (results/ of 2026-11) lack `unit`, or give `1` as a number.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(default)]
pub(crate) struct TermSummary {
    pub(crate) value: f64,
    pub(crate) weight: f64,
    #[serde(deserialize_with = "text_or_number")]
    pub(crate) unit: String,
}

fn text_or_number<'de, D: serde::Deserializer<'de>>(d: D) -> Result<String, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Scalar {
        Text(String),
        Number(f64),
    }
    Ok(match Scalar::deserialize(d)? {
        Scalar::Text(t) => t,
        Scalar::Number(x) => x.to_string(),
    })
}

/// Fields missing from an older summary.yaml read as their defaults (0, false, empty).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct ObjectiveSummary {
    #[serde(rename = "J")]
    pub total: f64,
    /// Every reported term (`Objective::reported`), in order.
    #[serde(flatten)]
    pub(crate) terms: IndexMap<String, TermSummary>,
    #[serde(rename = "metabolic_energy_J")]
    pub(crate) metabolic_energy: f64,
    pub(crate) step_speeds_m_s: Vec<f64>,
    /// SCONE's measures (a `.scone` objective): each one's weighted result by its SCONE
    /// name, as `sconecmd` prints them; they sum to J.
    #[serde(default, skip_serializing_if = "IndexMap::is_empty")]
    pub(crate) measures: IndexMap<String, f64>,
    /// The first GaitMeasure's steps (SCONE's step_count) and their mean velocity.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) gait_measure: Option<GaitMeasureSummary>,
}

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(default)]
pub(crate) struct GaitMeasureSummary {
    pub(crate) step_count: usize,
    pub(crate) step_velocity_m_s: f64,
}

/// summary.yaml of a result folder: the rollout of its parameters (how it walked, how it was
/// integrated), its objective terms and, for an optimization, its convergence and spread.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct Summary {
    /// gaitsim version and commit that wrote it.
    pub(crate) gaitsim: String,
    /// The scenario's name.
    pub scenario: String,
    pub(crate) scenario_file: String,
    pub(crate) model: String,
    /// The parameter file evaluated: relative to this summary, or absolute for an
    /// evaluation cached by `analyze` (none: the declared means).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) parameters: Option<String>,
    /// Digest of the parameter file and the scenario's files, so a cached evaluation is
    /// reused only for the same inputs (`io::digest`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) inputs_digest: Option<String>,
    pub(crate) duration_s: f64,
    pub(crate) fell: bool,
    pub(crate) fall_time_s: Option<f64>,
    pub(crate) diverged: bool,
    pub(crate) distance_m: f64,
    pub(crate) speed_m_s: f64,
    pub(crate) steps: u32,
    pub(crate) initial_com_height_m: f64,
    pub(crate) integration_step_s: f64,
    /// Controller update and objective sampling intervals (absent in summaries written
    /// before 2026-12-17, which sampled the objective at every step).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) control_step_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) measure_step_s: Option<f64>,
    pub(crate) integration_steps: u64,
    /// The integrator (absent in summaries written before 2026-12-22), semi_explicit_euler2's
    /// accuracy and its accepted and rejected steps, and why a diverged rollout diverged
    /// when the integrator gave up.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) integrator: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) integration_accuracy: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) integration_substeps: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) rejected_substeps: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) diverged_reason: Option<String>,
    /// J and its terms: each one's value, weight and unit (`ObjectiveSummary`).
    pub objective: ObjectiveSummary,
    /// An optimization's runs: each one's final best and the generation it came within 1 %
    /// of it (`results::convergence`); empty for an evaluation.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub convergence: Vec<super::convergence::RunConvergence>,
    /// A finished optimization's run-to-run spread of the gait (`results::spread`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spread: Option<crate::analysis::spread::Spread>,
}

impl Summary {
    /// The summary of rollout `s` of scenario `sc`, with `par` the parameter file evaluated (None:
    /// the declared means).
    pub fn new(sc: &Scenario, s: &RolloutSummary, par: Option<&str>) -> Summary {
        let (t, o) = (&s.terms, &sc.objective);
        let se2 = sc.model.integrator == crate::model::Integrator::SemiExplicitEuler2;
        let terms: IndexMap<String, TermSummary> = o.reported().map(|(i, term)| (term.key().to_string(),
            TermSummary { value: t.values[i], weight: term.weight(), unit: o.unit(term).to_string() })).collect();
        Summary {
            gaitsim: crate::VERSION.to_string(),
            scenario: sc.name.clone(),
            scenario_file: sc.file.display().to_string(),
            model: sc.model.name.clone(),
            parameters: par.map(str::to_string),
            inputs_digest: None,
            duration_s: s.duration,
            fell: s.fell,
            fall_time_s: s.fall_time,
            diverged: s.diverged,
            distance_m: s.distance,
            speed_m_s: s.speed,
            steps: s.steps,
            initial_com_height_m: s.initial_com_height,
            integration_step_s: sc.simulation.step,
            control_step_s: Some(sc.simulation.step * sc.simulation.control_every as f64),
            measure_step_s: Some(sc.simulation.step * sc.simulation.measure_every as f64),
            integration_steps: s.integration_steps,
            integrator: Some(sc.model.integrator.name().to_string()),
            integration_accuracy: se2.then_some(sc.model.integration_accuracy),
            integration_substeps: se2.then_some(s.substeps),
            rejected_substeps: se2.then_some(s.rejected_substeps),
            diverged_reason: s.diverged_reason.map(str::to_string),
            objective: ObjectiveSummary { total: t.total, terms, metabolic_energy: t.metabolic_energy,
                step_speeds_m_s: t.step_speeds.clone(),
                measures: o.measures.iter().zip(&t.parts).map(|(m, p)| (m.name.clone(), *p)).collect(),
                gait_measure: t.gait.map(|g| GaitMeasureSummary { step_count: g.step_count, step_velocity_m_s: g.step_velocity }) },
            convergence: Vec::new(),
            spread: None,
        }
    }

    /// summary.yaml's text; an error instead of a file that is not the summary.
    pub fn to_yaml(&self) -> Result<String, serde_saphyr::SerializeError> {
        serde_saphyr::to_string(self)
    }

    /// Read a summary.yaml; errors name the file and line.
    pub fn read(path: &std::path::Path) -> Result<Summary, crate::error::InputError> {
        let label = path.display().to_string();
        let text = crate::io::read_input(path)?;
        serde_saphyr::from_str(&text).map_err(|e| crate::error::yaml_error(&label, &text, &e))
    }

    /// The unweighted value of a reported term, by its key.
    pub(crate) fn term(&self, key: &str) -> Option<f64> {
        self.objective.terms.get(key).map(|t| t.value)
    }
}
