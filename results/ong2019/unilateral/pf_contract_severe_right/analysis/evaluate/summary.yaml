gaitsim: 0.1.0 (git 0b97101827)
scenario: pf_contract_severe_right
scenario_file: >-
  results/ong2019/unilateral/pf_contract_severe_right/inputs/scenarios/ong2019/unilateral/pf_contract_severe_right.yaml
model: ong2019
parameters: /work/main/results/ong2019/unilateral/pf_contract_severe_right/best.par
inputs_digest: 01d000aa0fd47691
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
