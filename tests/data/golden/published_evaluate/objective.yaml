objective:
  J: 9923.101181345706
  cost_of_transport:
    value: 3.8220545543789535
    weight: 0.0
    unit: J/(kg m)
  speed:
    value: 0.9734869593757245
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 142.8231336909038
    weight: 1.0
    unit: "1"
  head_acceleration:
    value: 1.6591615093710264
    weight: 1.0
    unit: "1"
  effort:
    value: 43.749292388186696
    weight: 1.0
    unit: "1"
  metabolic_energy_J: 514.9932249510856
  step_speeds_m_s:
  - 1.3560916096169044
  - 1.3272331691627564
  measures:
    Gait: 9734.869593757245
    Effort: 43.749292388186696
    AnkleLimits: 2.8832072302420052e-9
    KneeLimits: 33.60896442913626
    HipLimits: 109.21416925888434
    HeadStabilityY: 0.3574061904995255
    HeadStabilityX: 1.3017553188715008
  gait_measure:
    step_count: 5
    step_velocity_m_s: 0.01978282763171156
