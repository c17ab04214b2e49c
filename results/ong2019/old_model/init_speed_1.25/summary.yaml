scenario: speed_1.25
scenario_file: scenarios/ong2019/speed_1.25.yaml
model: ong2019
parameters: best.par
duration_s: 10.000000000000009
fell: false
fall_time_s: null
diverged: false
distance_m: 12.541012338604316
speed_m_s: 1.2541012338604305
steps: 13
initial_com_height_m: 0.9836300542372218
integration_step_s: 0.002
integration_steps: 5000
objective:
  J: 9.533464266564188
  cost_of_transport: {value: 8.357889706637122, weight: 1, unit: J/(kg m)}
  speed: {value: 0, weight: 10000}
  ligament_injury: {value: 11.036372450833879, weight: 0.1, unit: N^2 m^2 s}
  head_acceleration: {value: 0.2877492593747123, weight: 0.25, unit: g^2 s}
  metabolic_energy_J: 7878.482624272466
  step_speeds_m_s: [1.2374, 1.2560, 1.2218, 1.2476, 1.2310, 1.2618, 1.2689, 1.2592, 1.2652, 1.2649, 1.2676, 1.2657, 1.2668, 1.2176]
