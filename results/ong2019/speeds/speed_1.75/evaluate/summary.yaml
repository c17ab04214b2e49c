scenario: speed_1.75
scenario_file: scenarios/ong2019/../../results/ong2019/speeds/speed_1.75/inputs/scenarios/ong2019/speed_1.75.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 17.476687990332625
speed_m_s: 1.747668799033261
steps: 17
initial_com_height_m: 0.9929276487167129
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 41.2928482610199
  cost_of_transport: {value: 8.228217390382355, weight: 1, unit: J/(kg m)}
  speed: {value: 0.0006913869716312915, weight: 10000}
  ligament_injury: {value: 258.85838546220197, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 1.059690432417717, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 10808.818910858357
  step_speeds_m_s: [1.7798, 1.6868, 1.7524, 1.7192, 1.7131, 1.7278, 1.7519, 1.7680, 1.7489, 1.7762, 1.7813, 1.7597, 1.7521, 1.7687, 1.7273, 1.7467, 1.7622, 1.7418]
