scenario: speed_1.25
scenario_file: scenarios/ong2019/../../results/ong2019/speeds/speed_0.50/inputs/scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 4.8899322233034885
speed_m_s: 0.4889932223303484
steps: 9
initial_com_height_m: 0.9641415605815074
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 7132.235248304893
  cost_of_transport: {value: 21.3432067362889, weight: 1, unit: J/(kg m)}
  speed: {value: 0.7110067776696511, weight: 10000}
  ligament_injury: {value: 8.239354908188092, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.0013175250880427794, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 7844.6913585675775
  step_speeds_m_s: [0.5018, 0.4714, 0.4855, 0.5015, 0.4944, 0.4855, 0.4843, 0.4862, 0.4889, 0.4966]
