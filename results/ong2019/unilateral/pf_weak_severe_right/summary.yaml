gaitsim: 0.1.0 (git 0b97101827)
scenario: pf_weak_severe_right
scenario_file: scenarios/ong2019/unilateral/pf_weak_severe_right.yaml
model: ong2019
parameters: best.par
duration_s: 30.0
fell: false
fall_time_s: null
diverged: false
distance_m: 32.98306384582556
speed_m_s: 1.0994354615275188
steps: 49
initial_com_height_m: 0.9610532004367498
integration_step_s: 0.002
control_step_s: 0.002
measure_step_s: 0.01
integration_steps: 15000
integrator: semi_implicit_euler
objective:
  J: 183.38719696972902
  cost_of_transport:
    value: 11.220885612604954
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.0
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 1713.9786894052659
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 3.0737696663899174
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 27818.35731865307
  step_speeds_m_s:
  - 1.1064055837513982
  - 0.8735350510288683
  - 1.0660644277676459
  - 0.9208613149921523
  - 1.0918234431510736
  - 0.9745890585437967
  - 1.150230680862971
  - 0.9997506962441207
  - 1.1519725018087685
  - 1.0028077263745645
  - 1.1624873535552607
  - 1.0026600067038807
  - 1.1467809842346464
  - 0.9980247315417833
  - 1.1674218783691883
  - 1.0265974703800953
  - 1.1956154579987173
  - 1.0919670537597541
  - 1.2058833926766037
  - 1.0465482797014694
  - 1.204130563747771
  - 1.0287353377386337
  - 1.1944833569803517
  - 1.11067271429852
  - 1.2038934040700482
  - 1.0261113859925817
  - 1.2059061657652208
  - 1.0524073341438362
  - 1.1839273033909359
  - 1.05603149988649
  - 1.1881949457014263
  - 0.9927554758318685
  - 1.1624463682170607
  - 1.0513193022740064
  - 1.2005185550170399
  - 1.0681746290700276
  - 1.2255163187674205
  - 1.0933326660215432
  - 1.2179190929227235
  - 1.069383721053006
  - 1.241958903728354
  - 1.115845586888614
  - 1.1971664569729856
  - 1.0361202452798193
  - 1.2112721975296286
  - 1.0414708945608102
  - 1.1836772054022702
  - 1.0543143891325466
  - 1.173598610371684
  - 0.9623843829692242
convergence:
- set: 1
  run: 0
  best: 9666.288225917915
  generations: 300
  within_1_percent_at: 2
- set: 1
  run: 1
  best: 8150.732249530362
  generations: 300
  within_1_percent_at: 296
- set: 1
  run: 2
  best: 9776.314881994795
  generations: 300
  within_1_percent_at: 15
spread:
  set: 1
  runs: 3
  analysed: 1
  J:
    "n": 3
    mean: 9197.778452481025
    sd: 908.4358973515486
    min: 8150.732249530362
    max: 9776.314881994795
  measures:
  - measure: speed
    unit: m/s
    best: 1.109099970217882
    runs:
      "n": 1
      mean: 0.011158238149836842
      sd: null
      min: 0.011158238149836842
      max: 0.011158238149836842
  - measure: stance
    unit: "% cycle"
    best: 62.20960100990447
    runs:
      "n": 1
      mean: 98.18051079407356
      sd: null
      min: 98.18051079407356
      max: 98.18051079407356
  - measure: step_length
    unit: m
    best: 0.6729852954903948
    runs:
      "n": 1
      mean: -0.0
      sd: null
      min: -0.0
      max: -0.0
  - measure: peak_ankle_plantarflexion_moment
    unit: N m/kg
    best: 0.788498156030447
    runs:
      "n": 1
      mean: 0.45646933537286866
      sd: null
      min: 0.45646933537286866
      max: 0.45646933537286866
  - measure: ankle_dorsiflexion_at_contact
    unit: deg
    best: 2.655329449120946
    runs:
      "n": 1
      mean: -39.59508315963425
      sd: null
      min: -39.59508315963425
      max: -39.59508315963425
  - measure: peak_knee_flexion_stance
    unit: deg
    best: 40.92915896197796
    runs:
      "n": 1
      mean: 54.83451889710683
      sd: null
      min: 54.83451889710683
      max: 54.83451889710683
  left_out:
  - "run 0: fell after 1.42 s (no full gait cycle after skipping 2 steps (strikes r 0, l 1): the gait is too short to analyse)"
  - "run 2: fell after 0.86 s (no full gait cycle after skipping 2 steps (strikes r 1, l 0): the gait is too short to analyse)"
