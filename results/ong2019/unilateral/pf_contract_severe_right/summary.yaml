gaitsim: 0.1.0 (git 0b97101827)
scenario: pf_contract_severe_right
scenario_file: scenarios/ong2019/unilateral/pf_contract_severe_right.yaml
model: ong2019
parameters: best.par
duration_s: 21.326
fell: true
fall_time_s: 21.326
diverged: false
distance_m: -0.000519816663387504
speed_m_s: -0.000024374784928608456
steps: 0
initial_com_height_m: 0.8880703894141263
integration_step_s: 0.002
control_step_s: 0.002
measure_step_s: 0.01
integration_steps: 10663
integrator: semi_implicit_euler
objective:
  J: 8709.209921498481
  cost_of_transport:
    value: 134.26420147868558
    weight: 1.0
    unit: J/(kg m)
  speed:
    value: 0.8223173272221129
    weight: 10000.0
    unit: "1"
  ligament_injury:
    value: 3517.556788730026
    weight: 0.1
    unit: N^2 m^2 s
  head_acceleration:
    value: 0.0670757026522502
    weight: 0.25
    unit: g^2 s
  metabolic_energy_J: 21522.01792572605
  step_speeds_m_s:
  - -0.000024377071064880133
convergence:
- set: 1
  run: 0
  best: 9388.69850522333
  generations: 300
  within_1_percent_at: 127
- set: 1
  run: 1
  best: 8709.209921498481
  generations: 300
  within_1_percent_at: 251
- set: 1
  run: 2
  best: 9332.84464951909
  generations: 300
  within_1_percent_at: 192
spread:
  set: 1
  runs: 3
  analysed: 0
  J:
    "n": 3
    mean: 9143.584358746966
    sd: 377.2144974685645
    min: 8709.209921498481
    max: 9388.69850522333
  measures:
  - measure: speed
    unit: m/s
    best: null
    runs: null
  - measure: stance
    unit: "% cycle"
    best: null
    runs: null
  - measure: step_length
    unit: m
    best: null
    runs: null
  - measure: peak_ankle_plantarflexion_moment
    unit: N m/kg
    best: null
    runs: null
  - measure: ankle_dorsiflexion_at_contact
    unit: deg
    best: null
    runs: null
  - measure: peak_knee_flexion_stance
    unit: deg
    best: null
    runs: null
  left_out:
  - "run 0: fell after 3.35 s (no full gait cycle after skipping 2 steps (strikes r 0, l 1): the gait is too short to analyse)"
  - "run 1: fell after 21.33 s (no full gait cycle after skipping 2 steps (strikes r 0, l 2): the gait is too short to analyse)"
  - "run 2: fell after 3.93 s (no full gait cycle after skipping 2 steps (strikes r 0, l 1): the gait is too short to analyse)"
