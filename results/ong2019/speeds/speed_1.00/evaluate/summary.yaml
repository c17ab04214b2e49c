scenario: speed_1.25
scenario_file: scenarios/ong2019/../../results/ong2019/speeds/speed_1.00/inputs/scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: ../best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 10.36410658417121
speed_m_s: 1.0364106584171202
steps: 12
initial_com_height_m: 0.9842975816691266
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 1646.0708239081287
  cost_of_transport: {value: 10.138186243623302, weight: 1, unit: J/(kg m)}
  speed: {value: 0.1635893415828792, weight: 10000}
  ligament_injury: {value: 0, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.1568873428545081, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 7897.7882656964985
  step_speeds_m_s: [1.0170, 1.0090, 1.0436, 1.0429, 1.0469, 1.0434, 1.0440, 1.0429, 1.0435, 1.0432, 1.0377, 1.0303, 1.0221]
