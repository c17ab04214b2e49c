gaitsim: 0.1.0 (git 989463af9c)
scenario: speed_1.50
scenario_file: results/ong2019/speeds/speed_1.50/inputs/scenarios/ong2019/speed_1.50.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 14.893564721107365
speed_m_s: 1.4893564721107353
steps: 15
initial_com_height_m: 0.9978546384149553
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 13.27964231943246
  cost_of_transport: {value: 5.464808142543335, weight: 1, unit: J/(kg m)}
  speed: {value: 0, weight: 10000}
  ligament_injury: {value: 75.87909428711592, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.9076989927101297, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 6117.682403936074
  step_speeds_m_s: [1.5331, 1.5165, 1.4743, 1.4938, 1.5088, 1.4743, 1.4796, 1.4839, 1.5009, 1.5147, 1.4970, 1.4859, 1.4792, 1.4886, 1.4898, 1.4602]
