scenario: speed_1.25
scenario_file: scenarios/ong2019/../../results/ong2019/speeds/speed_0.75/inputs/scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 7.54882240967798
speed_m_s: 0.7548822409677973
steps: 9
initial_com_height_m: 0.9708737836459741
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 4463.887683945693
  cost_of_transport: {value: 12.683802281197426, weight: 1, unit: J/(kg m)}
  speed: {value: 0.4451177590322021, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.10516536990229833, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 7196.842900607263
  step_speeds_m_s: [0.7157, 0.7873, 0.7556, 0.7569, 0.7555, 0.7520, 0.7543, 0.7571, 0.7496, 0.7568]
