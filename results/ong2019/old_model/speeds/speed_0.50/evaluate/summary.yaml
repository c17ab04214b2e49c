gaitsim: 0.1.0 (git 989463af9c)
scenario: speed_1.25
scenario_file: results/ong2019/speeds/speed_0.50/inputs/scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 4.762205697622764
speed_m_s: 0.47622056976227595
steps: 12
initial_com_height_m: 0.9877847883953427
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 7250.373585255018
  cost_of_transport: {value: 11.710110540685266, weight: 1, unit: J/(kg m)}
  speed: {value: 0.7237794302377238, weight: 10000}
  ligament_injury: {value: 8.409529320272922, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.1128776202678817, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 4191.625711463773
  step_speeds_m_s: [0.4936, 0.4778, 0.4562, 0.4628, 0.4830, 0.4859, 0.4794, 0.4786, 0.4767, 0.4791, 0.4772, 0.4781, 0.4661]
